/* A measured-FRF model: receptances H_ab(f) between a few points of the
 * structure on the measurement's own frequency lines, standing in for the
 * modal sums (structural dynamics modification on test data). The coupling
 * with absorbers is the modal engine's own (response.h, plan.h): only the
 * receptances come from the table instead of from the modes. */
#ifndef DVA_FRF_H
#define DVA_FRF_H

#include <complex.h>
#include <stddef.h>

#include "err.h"

/* What is known of one entry H_ab. */
enum { DVA_FRF_MISSING = 0, DVA_FRF_MEASURED = 1, DVA_FRF_RECIPROCAL = 2 };

typedef struct dva_frf {
	size_t np;           /* points: the model's nodes 0 .. np-1, in the model's order */
	size_t nf;           /* frequency lines */
	double *f;           /* nf lines, Hz, increasing, all > 0 */
	double complex *H;   /* nf * np * np receptances x_a / F_b, m/N: H[(k * np + a) * np + b] */
	unsigned char *have; /* np * np: DVA_FRF_MISSING, _MEASURED or _RECIPROCAL */
	/* Lines interpolated between the measured ones (dva_frf_resample): how
	 * many lines were measured (0: these lines are the measured ones), their
	 * band, and the largest estimated interpolation error relative to |H|
	 * (ierr, at ierr_f Hz in H_ierr_a,ierr_b; point indices). */
	size_t nf_meas;
	double meas_lo, meas_hi;
	double ierr, ierr_f;
	size_t ierr_a, ierr_b;
	/* The normalised random error of |H| per line and entry, from a measured
	 * coherence (dva_frf_random_error), laid out as H; NULL: no coherence. */
	double *eps;
	long averages; /* the n_d eps was computed with (0: none) */
} dva_frf;

dva_frf *dva_frf_new(size_t np, size_t nf, dva_err *e);
void dva_frf_free(dva_frf *r);
dva_frf *dva_frf_copy(const dva_frf *r, dva_err *e);

/* The index of the line at f_hz (within 1e-9 relative), or (size_t)-1: an
 * FRF model answers on its lines only. */
size_t dva_frf_line(const dva_frf *r, double f_hz);

static inline double complex dva_frf_h(const dva_frf *r, size_t k, size_t a, size_t b)
{
	return r->H[(k * r->np + a) * r->np + b];
}

/* The error for an entry the coupling needs and the table lacks (the
 * labels of its two points); returns -1. */
int dva_frf_missing(long a, long b, dva_err *e);

/* Fills each missing H_ab whose H_ba is measured (reciprocity of a linear,
 * passive structure); returns how many entries it filled. */
size_t dva_frf_reciprocity(dva_frf *r);

/* The largest relative difference |H_ab - H_ba| / max(|H_ab|, |H_ba|) over
 * the lines, for a pair measured both ways (0 when it is not). */
double dva_frf_reciprocity_error(const dva_frf *r, size_t a, size_t b);

/* A mode picked from the driving-point FRF H_pp over the lines in [lo, hi]
 * (an estimate, not an identification): the line of largest |H| is the
 * resonance f_r, the half-power points (|H| / sqrt 2, linear between lines)
 * give zeta = (f2 - f1) / (2 f_r), and the quadrature value there the
 * effective mass at p, m_eff = 1 / (2 zeta w_r^2 |Im H(f_r)|). -1 when H_pp
 * is not known, the peak sits on an edge or a half-power point is outside. */
int dva_frf_pick(const dva_frf *r, size_t p, double lo, double hi, double *f_r, double *zeta,
                 double *m_eff, dva_err *e);

/* Interpolation between measured lines (load frf ... interpolate). On the
 * interval [f_k, f_k+1] the four lines k-1 .. k+2 (three or four at an end)
 * carry a cubic through H, or through 1/H where 1/H is the smoother of the
 * two (the smaller third difference relative to the values): near a
 * resonance 1/H of one mode is a quadratic in f, which the cubic holds
 * exactly, so a peak between lines is not cut off as a straight line through
 * H would cut it; near an anti-resonance H itself is smooth. mode
 * DVA_FRF_CUBIC is the interpolant; DVA_FRF_QUAD_LO and _HI the quadratics
 * through the stencil's first and last three lines in the same variable,
 * one degree less, whose distance to the cubic is the error estimate. */
enum { DVA_FRF_CUBIC = 0, DVA_FRF_QUAD_LO = 1, DVA_FRF_QUAD_HI = 2 };

/* H_ab at f_hz (inside the lines' band) and, when est is not NULL, the
 * estimated error max(|c - q_lo|, |c - q_hi|) (0 on a line). */
double complex dva_frf_interp(const dva_frf *r, size_t a, size_t b, double f_hz, int mode,
                              double *est);

/* A new table on the n lines f (increasing, inside r's band: refused
 * outside, where nothing was measured), every entry r has interpolated by
 * mode, eps interpolated linearly. It records the measured lines' count and
 * band and the largest estimated error relative to |H| over the lines where
 * |H| is above DVA_FRF_IERR_FLOOR of its entry's largest (at anti-resonances
 * a relative error of a near-zero value says nothing). Needs 4 lines. */
#define DVA_FRF_IERR_FLOOR 0.01
dva_frf *dva_frf_resample(const dva_frf *r, const double *f, size_t n, int mode, dva_err *e);

/* The normalised random error of |H| from the ordinary coherence g2 (Bendat
 * & Piersol, Random Data: single input, n_d averages): eps = sqrt(1 - g2) / (sqrt(g2) sqrt(2
 * n_d)) for n_d averages; 1 (unknown) for g2 <= 0. */
double dva_frf_coherence_error(double g2, long n_d);

#endif
