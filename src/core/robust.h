/* Robustness of a design to what changes in service: each absorber's
 * frequency and damping within manufacturing tolerances (independently), the
 * absorbers' temperature (their frequency changes with it, the same for
 * all), every modal frequency of the structure scaled together, and mass
 * added to the structure (passengers). A scenario is one such state: a
 * structure variant (a scenario of the design plan, plan.h: frequency scale
 * and modal mass factors) and a factor on each absorber's frequency and
 * damping ratio. Scenarios come as corners (every combination of the ends,
 * or a bounded set when they are too many) or as seeded samples; the
 * optimiser takes them (optimize.h: scen) and dva_robust_values evaluates a
 * design in each. */
#ifndef DVA_ROBUST_H
#define DVA_ROBUST_H

#include <stddef.h>

#include "absorber.h"
#include "err.h"
#include "optimize.h"
#include "plan.h"

#define DVA_ROBUST_CORNERS  64   /* default bound on the corners taken all together */
#define DVA_ROBUST_MAXNODES 1024 /* nodes of an added mass (the session's bound) */

typedef struct dva_robust {
	double f_tol;    /* each absorber's natural frequency within +-f_tol (fraction) */
	double zeta_tol; /* each absorber's damping ratio within +-zeta_tol (fraction) */
	int temp_on;     /* the absorbers' temperature within temp_lo .. temp_hi, C */
	double temp_lo, temp_hi;
	double temp_ref;    /* the temperature the absorbers are tuned at, C */
	double temp_coef;   /* their frequency's relative change per C (e.g. -0.003) */
	double struct_tol;  /* every modal frequency of the structure within +-struct_tol */
	int mass_on;        /* mass added to the structure from none up to the full load */
	size_t max_corners; /* more corners than this: the bounded set (0: DVA_ROBUST_CORNERS) */
} dva_robust;

/* One state of the design in service. */
typedef struct dva_scenario {
	size_t variant;               /* the plan scenario (dva_robust_variants) */
	double fdev[DVA_PLAN_MAXABS]; /* each absorber's frequency deviation (fraction) */
	double zdev[DVA_PLAN_MAXABS]; /* each absorber's damping deviation (fraction) */
	double temp;                  /* the absorbers' temperature, C (temp_ref: nominal) */
	double sfac;                  /* the structure's frequency factor */
	double load;                  /* the added mass's share of the full load, 0 .. 1 */
} dva_scenario;

/* The nominal scenario: nothing deviates. */
dva_scenario dva_scenario_nominal(const dva_robust *r);

/* Whether anything is toleranced. */
int dva_robust_any(const dva_robust *r);

/* The number of corners for na absorbers when all are taken (saturates at
 * SIZE_MAX / 2). */
size_t dva_robust_full_count(const dva_robust *r, size_t na);

/* The corners, after the nominal scenario (first): every combination of
 * the ends of each tolerance (each absorber's f and zeta, the temperature,
 * the structure, no load and the full load) when there are at most
 * max_corners of them; otherwise (*bounded = 1) the bounded set: the common
 * corners (every absorber's f at the same end, every zeta at the same end)
 * and the one-against-the-rest corners (one absorber's f at one end, every
 * other's at the other, every zeta at its lower end), each with every
 * combination of the shared ends (temperature, structure, load): (4 + 2 na)
 * 2^g scenarios, g the shared tolerances given. *out is malloc'd. */
int dva_robust_corners(const dva_robust *r, size_t na, dva_scenario **out, size_t *ns, int *bounded,
                       dva_err *e);

/* n samples after the nominal scenario (first): every toleranced value drawn
 * uniformly over its range (the load over 0 .. 1) by a generator seeded with
 * seed, the same on every machine. *out is malloc'd (n + 1). */
int dva_robust_samples(const dva_robust *r, size_t na, size_t n, unsigned long seed,
                       dva_scenario **out, dva_err *e);

/* The one-at-a-time ends (the sensitivity): for every tolerance, its lower
 * and its upper end with everything else nominal, in the order of
 * dva_robust_param_name; *out (2 np entries, after none) is malloc'd. */
int dva_robust_ends(const dva_robust *r, size_t na, dva_scenario **out, size_t *np, dva_err *e);
/* The name of parameter i of dva_robust_ends ("a1 f", "temperature", ...);
 * names holds the absorbers' names (na). */
void dva_robust_param_name(const dva_robust *r, size_t na, const char *const *names, size_t i,
                           char *buf, size_t len);

/* The distinct structure states of the scenarios, numbered into their
 * variant fields, as plan scenarios (plan.h): scale (nv) and mass_scale (nv *
 * nm, NULL when no scenario adds mass). dmrel (nm) is the full load's added
 * modal mass over each mode's modal mass (NULL: no load). Both malloc'd. */
int dva_robust_variants(dva_scenario *sc, size_t ns, const dva_robust *r, const double *dmrel,
                        size_t nm, double **scale, double **mass_scale, size_t *nv, dva_err *e);

/* The absorbers a (n) in scenario s: k scaled by the square of the
 * frequency factor (1 + fdev) (1 + temp_coef (temp - temp_ref)), c so that
 * the damping ratio is scaled by (1 + zdev); the mass unchanged. */
void dva_scenario_apply(const dva_scenario *s, const dva_robust *r, const dva_absorber *a, size_t n,
                        dva_absorber *out);

/* "a1 f +3% zeta -20%, temperature 40 C, structure x 0.95, load 100%";
 * names (n) the absorbers' names. */
void dva_scenario_name(const dva_scenario *s, const dva_robust *r, size_t n,
                       const char *const *names, char *buf, size_t len);

/* The objective of the absorbers a (n, all acting) in each scenario into
 * val (ns); -1 when the coupled system is singular or the objective fails. */
int dva_robust_values(const dva_plan *p, const dva_robust *r, const dva_scenario *sc, size_t ns,
                      const dva_absorber *a, size_t n, dva_objective obj, dva_ext_objective ext,
                      void *ext_data, double *val, dva_err *e);

/* The full load's added modal mass over the modal mass of each mode (dmrel,
 * nm) for a mass spread equally over nodes (nn node indices): sum_i (mass /
 * nn) phi_j(i)^2 / M_j, to first order in the added mass (the mode shapes
 * kept: the Rayleigh quotient). */
void dva_added_modal_mass(const dva_model *m, const size_t *nodes, size_t nn, double mass,
                          double *dmrel);

#endif
