/* The plan: the one engine for repeated coupled evaluations with the model,
 * the excitation and the frequency grid fixed while the absorbers change. It
 * keeps the modal receptances among candidate attachment nodes, the output
 * and the inputs over the grid (and over mistuned copies of the structure,
 * every modal frequency scaled, modal masses by factors: the scenarios of
 * the robust design), so that
 * the response of any absorbers (dva_absorber, absorber.h) on those nodes
 * costs O(nf N^3) instead of a modal sum per evaluation. A load case keeps a
 * column per input, weighted by c_b(w) at each frequency.
 *
 * Two ways to use it:
 *  - built with fixed candidates (dva_plan_new with cand), then read-only:
 *    dva_plan_response from several threads at once is safe. The optimiser,
 *    the sweeps, the placement map and the out-of-band guard do this.
 *  - grown on demand: dva_plan_eval adds the nodes and node pairs of the
 *    absorbers it is given (cached up to dva_plan_set_cache bytes), as the
 *    workbench's live curve does with absorbers anywhere. Growing changes the
 *    plan: one thread at a time, and no dva_plan_response meanwhile. A plan
 *    built without candidates answers dva_plan_response after its first
 *    dva_plan_eval (which computes the rows among the points with the
 *    absorbers' own, in one pass).
 *
 * Coupling as in response.h: H_c = H_SS - H_SP (H_PP + diag R)^-1 H_PS with
 * R = dva_absorber_coupling. A lightly damped mode near its frequency
 * (|d_j| <= 1e-3 M_j w_j^2, d_j = M_j (w_j^2 - w^2 + 2 i zeta_j w_j w); an
 * undamped mode exactly on a grid point has d_j = 0) is kept out of the
 * stored receptances at that frequency and carried as an explicit unknown, as
 * the fast solver does: the coupled response there is exact and finite, and
 * the bare one of an undamped mode on a grid point is infinite. */
#ifndef DVA_PLAN_H
#define DVA_PLAN_H

#include <complex.h>
#include <stddef.h>

#include "absorber.h"
#include "err.h"
#include "model.h"
#include "response.h"

/* The most acting absorbers dva_plan_response takes (dva_plan_eval: any). */
#define DVA_PLAN_MAXABS 32

typedef struct dva_plan dva_plan;

typedef struct dva_plan_spec {
	const dva_model *model;  /* must stay alive and unchanged while the plan lives */
	const dva_excitation *x; /* copied */
	const double *f_hz;      /* evaluation frequencies, Hz, all >= 0; copied */
	size_t nf;
	const size_t *cand; /* candidate node indices (none: grown by dva_plan_eval) */
	size_t nc;
	const double
	    *scale; /* factors applied to every modal frequency, one per scenario; NULL: {1} */
	size_t ns;
	/* ns * nm factors on the modal masses, stiffnesses unchanged (added mass:
	 * mode j of scenario s then has M_j mass_scale[s nm + j] and frequency
	 * f_j scale[s] / sqrt(mass_scale[s nm + j])); NULL: none. Needs scale. */
	const double *mass_scale;
	int full_pairs; /* 1: precompute every candidate pair, 0: decide by size, -1: never */
} dva_plan_spec;

dva_plan *dva_plan_new(const dva_plan_spec *s, dva_err *e);
/* The bytes dva_plan_new(s) allocates for its arrays (the plan's own and its
 * scratch), computed from the sizes alone so that a job can be refused
 * before it starts. */
double dva_plan_bytes(const dva_plan_spec *s);
void dva_plan_free(dva_plan *p);

size_t dva_plan_nf(const dva_plan *p);
size_t dva_plan_ns(const dva_plan *p);
const double *dva_plan_freqs(const dva_plan *p);
size_t dva_plan_ncand(const dva_plan *p);
size_t dva_plan_node(const dva_plan *p, size_t cand);
/* The candidate index of a node, or (size_t)-1 when the node is none of them
 * (the first candidate when a node is listed twice). */
size_t dva_plan_cand(const dva_plan *p, size_t node);

/* Response of the structure with the absorbers of a that act (on set; at
 * most DVA_PLAN_MAXABS of them, none: the bare structure) in scenario s, in
 * the excitation's kind, into H (nf). Every acting absorber's node must be a
 * candidate. Returns -1 when one is not, or when the coupled system is
 * singular. A bare undamped resonance on a grid point gives H = inf there. */
int dva_plan_response(const dva_plan *p, size_t s, const dva_absorber *a, size_t n,
                      double complex *H);

/* The workbench's evaluation: scenario 0 with any absorbers (checked; their
 * nodes and pairs are added to the plan when missing), into H (nf); the same
 * result as dva_response with the fast solver. Errors say why and where
 * (a response that is not finite, a transmissibility whose inputs do not
 * move); a bare undamped resonance gives H = inf, as dva_response does. */
int dva_plan_eval(dva_plan *p, const dva_absorber *a, size_t na, double complex *H, dva_err *e);
/* One frequency off the grid, for the plan's model and excitation. */
int dva_plan_eval_at(const dva_plan *p, const dva_absorber *a, size_t na, double f_hz,
                     double complex *H, dva_err *e);
/* Bounds the memory of the rows dva_plan_eval adds (default 256 MiB): past it
 * they are dropped and computed again when needed. */
void dva_plan_set_cache(dva_plan *p, size_t bytes);

/* Objectives over |H| at the plan's frequencies. */
typedef enum dva_objective {
	DVA_OBJ_MEAN,   /* mean |H| over the band (paper Eq. 17) */
	DVA_OBJ_PEAK,   /* max |H| (minimax, H-infinity) */
	DVA_OBJ_RMS,    /* sqrt(mean |H|^2) */
	DVA_OBJ_COMFORT /* an external function of the response (see optimize.h) */
} dva_objective;

const char *dva_objective_name(dva_objective o);
/* Value of a plain objective of |H|; p > 0 replaces the max of DVA_OBJ_PEAK by
 * the smooth p-norm mean (sum |H|^p / nf)^(1/p), which tends to it. */
double dva_objective_value(dva_objective o, const double complex *H, size_t nf, double p);

#endif
