/* The frequency response of the structure with point absorbers, by modal
 * superposition. Two solvers that must agree to rounding:
 *  - fast: receptance coupling at the attachment points,
 *    H_c = H_oi - H_oP (H_PP + diag R)^-1 H_Pi, R_n = 1/(k_n + i w c_n) - 1/(w^2 m_n),
 *    O(J N^2 + N^3) per frequency;
 *  - full: the paper's (J+N) modal system, Eq. (5)-(6), solved with LAPACKE.
 * Modal receptance: H_xy = sum_j phi_j(x) phi_j(y) / (M_j (w_j^2 - w^2 + 2 i zeta_j w_j w)),
 * plus the model's residual flexibility where it has one. */
#ifndef DVA_RESPONSE_H
#define DVA_RESPONSE_H

#include <complex.h>
#include <stddef.h>

#include "absorber.h"
#include "err.h"
#include "model.h"

#define DVA_MAX_INPUTS 64

typedef enum dva_resp_kind {
	DVA_RECEPTANCE,       /* displacement / force, m/N */
	DVA_MOBILITY,         /* velocity / force, m/(N s) */
	DVA_ACCELERANCE,      /* acceleration / force, m/(N s^2) */
	DVA_TRANSMISSIBILITY, /* output acceleration / input acceleration */
	DVA_RELATIVE /* motion input only: (output - input) displacement / input displacement */
} dva_resp_kind;

typedef enum dva_solver { DVA_SOLVER_FAST, DVA_SOLVER_FULL } dva_solver;

typedef struct dva_excitation {
	size_t nin;
	size_t in[DVA_MAX_INPUTS]; /* input node indices */
	int motion;                /* 0: unit harmonic force at every input node;
	                              1: prescribed equal motion at the input nodes */
	size_t out;                /* output node index */
	dva_resp_kind kind;
	/* a load case (loadcase.h): input b carries scale[b] e^(-i w delay[b]),
	 * delay in s; cased 0: every input 1, in phase */
	int cased;
	double scale[DVA_MAX_INPUTS];
	double delay[DVA_MAX_INPUTS];
} dva_excitation;

/* Response at nf frequencies (Hz) into H (nf values). Only absorbers with on
 * set take part. For transmissibility with force input the result is
 * H_oi / H_ii, where H_ii is the mean response of the input nodes under the
 * same forces; with motion input it is the output over the prescribed motion. */
int dva_response(const dva_model *m, const dva_absorber *a, size_t na, const dva_excitation *x,
                 dva_solver solver, const double *f_hz, size_t nf, double complex *H, dva_err *e);

/* Watching a long computation (the full solver takes seconds on a big
 * model). progress(data, frac) is called after each frequency of the full
 * solver and each block of the fast one; cancel(data) is polled as often
 * (before the first frequency too), and a non-zero answer stops the work:
 * the call returns DVA_CANCELLED with a message saying how far it got, and
 * H holds the first `done` values. Either function may be NULL. */
#define DVA_CANCELLED (-2)
typedef struct dva_resp_watch {
	int (*cancel)(void *data);
	void (*progress)(void *data, double frac);
	void *data;
	size_t done; /* out: frequencies computed */
} dva_resp_watch;

/* dva_response under a watch (w may be NULL: the same as dva_response). */
int dva_response_watched(const dva_model *m, const dva_absorber *a, size_t na,
                         const dva_excitation *x, dva_solver solver, const double *f_hz, size_t nf,
                         double complex *H, dva_resp_watch *w, dva_err *e);

/* The same at one frequency (Hz), without any setup over a grid: cheap
 * enough for peak refinement (fast: O(J P^2) for P points involved). */
int dva_response_at(const dva_model *m, const dva_absorber *a, size_t na, const dva_excitation *x,
                    dva_solver solver, double f_hz, double complex *H, dva_err *e);

/* Inputs within the model, distinct, 1..DVA_MAX_INPUTS of them; a known kind. */
int dva_excitation_check(const dva_model *m, const dva_excitation *x, dva_err *e);

/* A mode whose dynamic stiffness d_j = M_j (w_j^2 - w^2 + 2 i zeta_j w_j w)
 * is tiny at a frequency, |d_j| <= DVA_SINGULAR_TOL M_j w_j^2 (an undamped
 * mode exactly at its frequency: d_j = 0), is kept out of the receptance sums
 * there and carried as an explicit unknown, by the fast solver and the plans
 * (plan.h, the engine for repeated evaluations) alike. */
#define DVA_SINGULAR_TOL 1e-3

/* The modal receptances g_j(w) = 1 / (M_j (w_j^2 - w^2 + 2 i zeta_j w_j w))
 * of J modes, real and imaginary parts apart, from wj2 = w_j^2,
 * cj = 2 zeta_j w_j, im = 1 / M_j: a plain loop the compiler vectorises (the
 * inner loop of every batch of receptance rows). */
static inline void dva_modal_row(size_t J, double w, const double *restrict wj2,
                                 const double *restrict cj, const double *restrict im,
                                 double *restrict re, double *restrict ie)
{
	double w2 = w * w;
	for (size_t j = 0; j < J; j++) {
		double a = wj2[j] - w2, b = cj[j] * w, s = im[j] / (a * a + b * b);
		re[j] = a * s;
		ie[j] = -b * s;
	}
}

/* Frequency grids. */
typedef struct dva_grid {
	double fmin, fmax; /* Hz */
	double step;       /* Hz, used when points is 0 and log is 0 */
	size_t points;     /* number of points, inclusive of both ends */
	int log; /* logarithmic spacing (needs points, or step read as points per decade) */
} dva_grid;

/* Allocates *f and fills it; *nf is its length. */
int dva_grid_make(const dva_grid *g, double **f, size_t *nf, dva_err *e);

#endif
