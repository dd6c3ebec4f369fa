/* A plan: the modal receptances between a fixed set of candidate attachment
 * nodes, the output and the inputs, precomputed over a frequency grid (and
 * over mistuned copies of the structure, every modal frequency scaled), so
 * that the response of any absorbers (dva_absorber, absorber.h: the one
 * absorber type) on those candidates costs O(nf N^3) instead of a modal sum
 * per evaluation. The optimiser, the sweeps and the placement map use it.
 * Coupling as in response.h: H_c = H_SS - H_SP (H_PP + diag R)^-1 H_PS with
 * R = dva_absorber_coupling. Immutable once built: evaluations from several
 * threads at once are safe. */
#ifndef DVA_PLAN_H
#define DVA_PLAN_H

#include <complex.h>
#include <stddef.h>

#include "absorber.h"
#include "err.h"
#include "model.h"
#include "response.h"

#define DVA_PLAN_MAXABS 32

typedef struct dva_plan dva_plan;

typedef struct dva_plan_spec {
	const dva_model *model;
	const dva_excitation *x;
	const double *f_hz; /* evaluation frequencies, Hz, all > 0 */
	size_t nf;
	const size_t *cand; /* candidate node indices */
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
 * singular. */
int dva_plan_response(const dva_plan *p, size_t s, const dva_absorber *a, size_t n,
                      double complex *H);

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
