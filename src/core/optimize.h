/* Multi-absorber optimisation through NLopt on a design plan (plan.h).
 * Variables per absorber: natural frequency, damping ratio, mass (shares of
 * a fixed total) and the attachment node (a discrete choice among the plan's
 * candidates). Stages: a seeded global search (NLopt GN_CRS2_LM) on the
 * continuous variables, local refinement (LN_BOBYQA, then LN_SBPLX on the
 * exact objective), and passes over the candidate nodes, repeated while they
 * improve. The peak objective is approached through p-norms of rising order
 * (p = 8, 32, 128) because the max of |H| is not smooth at equal peaks. */
#ifndef DVA_OPTIMIZE_H
#define DVA_OPTIMIZE_H

#include <complex.h>
#include <stddef.h>

#include "err.h"
#include "guard.h"
#include "plan.h"

/* An objective computed from the response (used for comfort): f and H hold
 * the plan's nf frequencies. Returns the value to minimise (NaN: failure). */
typedef double (*dva_ext_objective)(void *data, const double *f, const double complex *H,
                                    size_t nf);

typedef struct dva_opt_spec {
	const dva_plan *plan;
	size_t n; /* absorbers, 1..DVA_PLAN_MAXABS */
	/* starting design (n tunings, nodes among the plan's candidates): also the
	 * values of fixed variables */
	const dva_tuning *init;
	/* other absorbers that act but are not optimised (those with on set; nodes
	 * among the plan's candidates) */
	const dva_absorber *fixed;
	size_t nfixed; /* n + nfixed <= DVA_PLAN_MAXABS */
	int vary_freq, vary_zeta, vary_mass, vary_node;
	double fmin, fmax; /* frequency bounds, Hz */
	double zmin, zmax; /* damping bounds */
	double mshare_min; /* smallest mass of one absorber relative to an equal share (0: 0.2) */
	const unsigned char
	    *allowed; /* n * nc flags: candidate c allowed for absorber k (NULL: all) */
	dva_objective obj;
	dva_ext_objective ext; /* for DVA_OBJ_COMFORT */
	void *ext_data;
	int robust_mean; /* over the plan's scenarios: 0 the worst case, 1 the mean */
	/* states in service (robust.h; NULL: each plan scenario with the absorbers
	 * as designed): the objective is taken over these, each absorber (the
	 * optimised ones, then the fixed) detuned as the scenario says */
	const struct dva_robust *rob;
	const struct dva_scenario *scen;
	size_t nscen;
	/* constraints (NULL: none), handled feasibility first: a design that
	 * breaks them never replaces one that keeps them; among designs that
	 * break them the smaller violation wins, so when none keeps them the
	 * least-bad one found is returned (result: feasible 0). The guard's
	 * candidates are the plan's. */
	const dva_guard *guard;
	unsigned long seed;
	size_t budget;    /* global-stage evaluations (0: 150 per variable) */
	size_t max_evals; /* evaluations in all, per start (0: no bound); reaching it stops
	                     the run as cancel does: r->stopped, the best design so far */
	int (*cancel)(
	    void *data); /* polled at every evaluation; non-zero stops and keeps the best */
	void *cancel_data;
	void (*progress)(void *data, double frac, double best);
	void *progress_data;
} dva_opt_spec;

typedef struct dva_opt_result {
	double value; /* the objective of the best design (worst case or mean over scenarios) */
	double worst; /* over the plan's scenarios */
	double mean;
	double start; /* the objective of the starting design */
	size_t nevals;
	int stopped;      /* cancelled: out holds the best design found so far */
	int feasible;     /* keeps the guard's constraints (1 without a guard) */
	double violation; /* the guard's violation of the design (0: feasible) */
	double start_violation;
	dva_harm outside;  /* the worst change outside the band (NaN without a guard) */
	dva_guard_use use; /* what the design uses of the guard's constraints */
} dva_opt_result;

/* Writes the best design found into out (n entries). */
int dva_optimize(const dva_opt_spec *s, dva_tuning *out, dva_opt_result *r, dva_err *e);

/* The same from several starts, seeds s->seed, s->seed + 1, ..., run on up
 * to nthreads threads (the calling thread among them; it alone reports
 * progress); the best result wins, the lowest seed among equals, so the
 * answer depends on the starts and not on the thread count. r->nevals sums
 * the starts'; *best_seed (may be NULL) is the winner's seed. The plan and an
 * ext objective must be safe to share between threads (a plan and the comfort
 * estimate are). */
int dva_optimize_starts(const dva_opt_spec *s, unsigned starts, unsigned nthreads, dva_tuning *out,
                        dva_opt_result *r, unsigned long *best_seed, dva_err *e);

/* The objective of a design: worst and mean over the plan's scenarios. */
int dva_opt_evaluate(const dva_plan *p, const dva_tuning *a, size_t n, dva_objective obj,
                     dva_ext_objective ext, void *ext_data, double *worst, double *mean,
                     dva_err *e);

#endif
