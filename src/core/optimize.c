/* Multi-absorber optimisation through NLopt: a seeded global stage, local
 * refinement and discrete passes over the candidate nodes. See optimize.h. */
#include <math.h>
#include <nlopt.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "optimize.h"
#include "robust.h"

typedef struct job {
	const dva_opt_spec *s;
	size_t nf, nv;
	double complex *H;
	dva_tuning cur[DVA_PLAN_MAXABS]; /* the design being evaluated */
	dva_tuning best[DVA_PLAN_MAXABS];
	double best_val;
	double best_viol;  /* the guard's violation of best (0 without a guard) */
	double cref;       /* the objective's scale: infeasible designs rank above 2 cref */
	double complex *G; /* the guard's scratch */
	double pw;         /* p-norm order for the peak objective, 0: the exact max */
	double mtotal;
	size_t nevals, expect;
	int stopped, failed;
	nlopt_opt opt; /* the running optimiser, for force_stop */
} job;

/* The objective of the design in j->cur, exact (pw 0) or smoothed. */
static double eval_design(job *j, double pw, double *worst, double *mean, double *viol_out)
{
	const dva_opt_spec *s = j->s;
	dva_absorber d[DVA_PLAN_MAXABS];
	for (size_t k = 0; k < s->n; k++)
		d[k] = dva_tuning_absorber(&j->cur[k]);
	for (size_t k = 0; k < s->nfixed; k++)
		d[s->n + k] = s->fixed[k];
	size_t ns = s->scen ? s->nscen : dva_plan_ns(s->plan);
	double wv = -INFINITY, wex = -INFINITY, sum = 0, sumex = 0;
	for (size_t sc = 0; sc < ns; sc++) {
		int fail;
		if (s->scen) {
			dva_absorber dd[DVA_PLAN_MAXABS];
			dva_scenario_apply(&s->scen[sc], s->rob, d, s->n + s->nfixed, dd);
			fail = dva_plan_response(s->plan, s->scen[sc].variant, dd, s->n + s->nfixed,
			                         j->H);
		} else
			fail = dva_plan_response(s->plan, sc, d, s->n + s->nfixed, j->H);
		if (fail)
			return HUGE_VAL;
		double v, vex;
		if (s->obj == DVA_OBJ_COMFORT) {
			v = vex = s->ext(s->ext_data, dva_plan_freqs(s->plan), j->H, j->nf);
			if (!isfinite(v))
				return HUGE_VAL;
		} else {
			v = dva_objective_value(s->obj, j->H, j->nf, pw);
			vex = pw > 0 ? dva_objective_value(s->obj, j->H, j->nf, 0) : v;
			if (!isfinite(v) || !isfinite(vex))
				return HUGE_VAL;
		}
		if (v > wv)
			wv = v;
		if (vex > wex)
			wex = vex;
		sum += v, sumex += vex;
	}
	if (worst)
		*worst = wex;
	if (mean)
		*mean = sumex / (double)ns;
	/* keep the best design by the exact objective, whatever the stage
	 * optimises, feasibility first: the guard's violation decides, then the
	 * objective. While the best keeps the constraints, a design whose
	 * objective is no better cannot replace it, and its violation is not
	 * computed. */
	double exact = s->robust_mean ? sumex / (double)ns : wex;
	double viol = 0;
	int known = 1;
	if (s->guard) {
		if (j->best_viol == 0 && !(exact < j->best_val))
			known = 0;
		else
			viol = dva_guard_violation(s->guard, d, s->n + s->nfixed, j->G, NULL);
	}
	if (known && (viol < j->best_viol || (viol == j->best_viol && exact < j->best_val))) {
		j->best_val = exact, j->best_viol = viol;
		memcpy(j->best, j->cur, s->n * sizeof *j->cur);
	}
	if (viol_out)
		*viol_out = viol;
	j->nevals++;
	if (s->progress && j->nevals % 64 == 0)
		s->progress(s->progress_data,
		            j->expect ? fmin(1.0, (double)j->nevals / (double)j->expect) : 0,
		            j->best_val);
	double v = s->robust_mean ? sum / (double)ns : wv;
	/* what the search stages see: a design that breaks the constraints ranks
	 * above every objective value up to 2 cref, lower the less it breaks them */
	if (viol > 0)
		return 2 * j->cref * (1 + viol) + (isfinite(v) ? fmin(v, j->cref) : j->cref);
	return v;
}

/* The continuous variables: per absorber ln f, ln zeta, a mass weight. */
static void decode(job *j, const double *x)
{
	const dva_opt_spec *s = j->s;
	size_t v = 0;
	double wsum = 0, wt[DVA_PLAN_MAXABS];
	for (size_t k = 0; k < s->n; k++) {
		if (s->vary_freq)
			j->cur[k].f = exp(x[v++]);
		if (s->vary_zeta)
			j->cur[k].zeta = exp(x[v++]);
		if (s->vary_mass)
			wt[k] = x[v++], wsum += wt[k];
	}
	if (s->vary_mass)
		for (size_t k = 0; k < s->n; k++)
			j->cur[k].m = j->mtotal * wt[k] / wsum;
}

static void encode(const job *j, const dva_tuning *a, double *x, double *lo, double *hi)
{
	const dva_opt_spec *s = j->s;
	size_t v = 0;
	double share = j->mtotal / (double)s->n, msh = s->mshare_min > 0 ? s->mshare_min : 0.2;
	for (size_t k = 0; k < s->n; k++) {
		if (s->vary_freq) {
			lo[v] = log(s->fmin), hi[v] = log(s->fmax);
			x[v] = fmin(hi[v], fmax(lo[v], log(a[k].f)));
			v++;
		}
		if (s->vary_zeta) {
			lo[v] = log(s->zmin), hi[v] = log(s->zmax);
			x[v] = fmin(hi[v], fmax(lo[v], log(a[k].zeta)));
			v++;
		}
		if (s->vary_mass) {
			lo[v] = msh, hi[v] = 1.0 / msh;
			x[v] = fmin(hi[v], fmax(lo[v], a[k].m / share));
			v++;
		}
	}
}

static double objfun(unsigned n, const double *x, double *grad, void *data)
{
	job *j = data;
	(void)n, (void)grad;
	if ((j->s->max_evals && j->nevals >= j->s->max_evals) ||
	    (j->s->cancel && j->s->cancel(j->s->cancel_data))) {
		j->stopped = 1;
		if (j->opt)
			nlopt_force_stop(j->opt);
		return HUGE_VAL;
	}
	decode(j, x);
	return eval_design(j, j->pw, NULL, NULL, NULL);
}

/* One NLopt run from x (updated in place to the run's result). */
static void run(job *j, nlopt_algorithm alg, double pw, double *x, const double *lo,
                const double *hi, size_t maxeval, double xtol)
{
	if (j->stopped || j->nv == 0)
		return;
	nlopt_opt o = nlopt_create(alg, (unsigned)j->nv);
	if (!o) {
		j->failed = 1;
		return;
	}
	j->pw = pw;
	j->opt = o;
	nlopt_set_lower_bounds(o, lo);
	nlopt_set_upper_bounds(o, hi);
	nlopt_set_min_objective(o, objfun, j);
	nlopt_set_maxeval(o, (int)maxeval);
	nlopt_set_xtol_rel(o, xtol);
	nlopt_set_ftol_rel(o, 1e-10);
	if (alg == NLOPT_GN_CRS2_LM)
		nlopt_set_population(o, (unsigned)(10 * (j->nv + 1)));
	/* an explicit first step, a tenth of each range: NLopt's default, taken
	 * from x, can leave BOBYQA too little room when x sits on a bound */
	double dx[3 * DVA_PLAN_MAXABS];
	for (size_t v = 0; v < j->nv; v++)
		dx[v] = 0.1 * (hi[v] - lo[v]);
	nlopt_set_initial_step(o, dx);
	double f;
	nlopt_result rc = nlopt_optimize(o, x, &f);
	if (rc < 0 && rc != NLOPT_FORCED_STOP && rc != NLOPT_ROUNDOFF_LIMITED)
		j->failed = 1;
	nlopt_destroy(o);
	j->opt = NULL;
}

/* Short local runs from several starts: the best design so far, the starting
 * design with absorbers of a common frequency spread apart (the shape known
 * optima of several absorbers on one mode have), and seeded random points. */
static void multistart(job *j, double *x, double *lo, double *hi)
{
	const dva_opt_spec *s = j->s;
	const double widths[] = {0.08, 0.16, 0.3};
	size_t nrand = s->n + 1 < 6 ? s->n + 1 : 6;
	dva_tuning st[DVA_PLAN_MAXABS];
	double pw = s->obj == DVA_OBJ_PEAK ? 16 : 0;
	encode(j, j->best, x, lo, hi);
	run(j, NLOPT_LN_BOBYQA, pw, x, lo, hi, 60 * j->nv, 1e-5);
	for (size_t w = 0; w < sizeof widths / sizeof *widths && s->vary_freq; w++) {
		memcpy(st, s->init, s->n * sizeof *st);
		memcpy(j->cur, j->best, s->n * sizeof *j->cur);
		for (size_t k = 0; k < s->n; k++) {
			st[k].node = j->best[k].node;
			/* the group of absorbers that start at this one's frequency */
			size_t g = 0, rank = 0;
			for (size_t q = 0; q < s->n; q++)
				if (fabs(s->init[q].f - s->init[k].f) <= 0.01 * s->init[k].f) {
					if (q < k)
						rank++;
					g++;
				}
			if (g > 1)
				st[k].f = s->init[k].f *
				          (1 + widths[w] * ((double)rank / (double)(g - 1) - 0.5));
			if (s->vary_zeta)
				st[k].zeta = fmin(s->zmax, fmax(s->zmin, widths[w] / 2));
		}
		encode(j, st, x, lo, hi);
		run(j, NLOPT_LN_BOBYQA, pw, x, lo, hi, 60 * j->nv, 1e-5);
	}
	/* splitmix64 from the seed: the starts repeat exactly and do not share state between
	 * threads */
	unsigned long long st64 = (unsigned long long)s->seed * 0x9E3779B97F4A7C15ull + 1;
	for (size_t r = 0; r < nrand; r++) {
		memcpy(j->cur, j->best, s->n * sizeof *j->cur);
		for (size_t v = 0; v < j->nv; v++) {
			unsigned long long z = (st64 += 0x9E3779B97F4A7C15ull);
			z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
			z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
			z ^= z >> 31;
			x[v] = lo[v] + (hi[v] - lo[v]) * (double)(z >> 11) / 9007199254740992.0;
		}
		run(j, NLOPT_LN_BOBYQA, pw, x, lo, hi, 60 * j->nv, 1e-5);
	}
}

/* Local refinement from the best design so far; light: the shorter version
 * used after each pass over the nodes. */
static void refine(job *j, double *x, double *lo, double *hi, int light)
{
	size_t b = (light ? 60 : 150) * j->nv;
	encode(j, j->best, x, lo, hi);
	memcpy(j->cur, j->best, j->s->n * sizeof *j->cur);
	if (j->s->obj == DVA_OBJ_PEAK) {
		if (!light)
			run(j, NLOPT_LN_BOBYQA, 32, x, lo, hi, b, 1e-7);
		run(j, NLOPT_LN_BOBYQA, 128, x, lo, hi, b, 1e-8);
		encode(j, j->best, x, lo, hi);
		run(j, NLOPT_LN_SBPLX, 0, x, lo, hi, b, 1e-9);
	} else {
		run(j, NLOPT_LN_BOBYQA, 0, x, lo, hi, 2 * b, 1e-8);
	}
}

/* Tries every candidate node for each absorber in turn, the others kept;
 * returns whether the best design improved. */
static int node_pass(job *j)
{
	const dva_opt_spec *s = j->s;
	size_t nc = dva_plan_ncand(s->plan);
	double start = j->best_val, start_viol = j->best_viol;
	for (size_t k = 0; k < s->n && !j->stopped; k++) {
		size_t keep = dva_plan_cand(s->plan, j->best[k].node);
		for (size_t c = 0; c < nc; c++) {
			if (c == keep || (s->allowed && !s->allowed[k * nc + c]))
				continue;
			if ((s->max_evals && j->nevals >= s->max_evals) ||
			    (s->cancel && s->cancel(s->cancel_data))) {
				j->stopped = 1;
				break;
			}
			memcpy(j->cur, j->best, s->n * sizeof *j->cur);
			j->cur[k].node = dva_plan_node(s->plan, c);
			eval_design(j, 0, NULL, NULL, NULL);
		}
	}
	memcpy(j->cur, j->best, s->n * sizeof *j->cur);
	return j->best_viol < start_viol || (j->best_viol == start_viol && j->best_val < start);
}

int dva_opt_evaluate(const dva_plan *p, const dva_tuning *a, size_t n, dva_objective obj,
                     dva_ext_objective ext, void *ext_data, double *worst, double *mean, dva_err *e)
{
	dva_opt_spec s = {.plan = p, .n = n, .obj = obj, .ext = ext, .ext_data = ext_data};
	job j = {.s = &s, .nf = dva_plan_nf(p), .best_val = HUGE_VAL, .best_viol = HUGE_VAL};
	if (n > DVA_PLAN_MAXABS)
		return dva_err_set(e, "at most %d absorbers", DVA_PLAN_MAXABS);
	if (obj == DVA_OBJ_COMFORT && !ext)
		return dva_err_set(e, "objective comfort needs a loaded signal");
	j.H = dva_xcalloc(j.nf, sizeof *j.H, e);
	if (!j.H)
		return -1;
	memcpy(j.cur, a, n * sizeof *a);
	double v = eval_design(&j, 0, worst, mean, NULL);
	free(j.H);
	if (!isfinite(v))
		return dva_err_set(e, "the coupled system is singular for this design");
	return 0;
}

int dva_optimize(const dva_opt_spec *s, dva_tuning *out, dva_opt_result *r, dva_err *e)
{
	if (s->n == 0 || s->n + s->nfixed > DVA_PLAN_MAXABS)
		return dva_err_set(e, "optimize: between 1 and %d absorbers in all (got %zu)",
		                   DVA_PLAN_MAXABS, s->n + s->nfixed);
	if (s->obj == DVA_OBJ_COMFORT && !s->ext)
		return dva_err_set(e, "objective comfort needs a loaded signal");
	if (s->vary_freq && !(s->fmin > 0 && s->fmax > s->fmin))
		return dva_err_set(e, "optimize: bad frequency bounds %g..%g Hz", s->fmin, s->fmax);
	if (s->vary_zeta && !(s->zmin > 0 && s->zmax > s->zmin))
		return dva_err_set(e, "optimize: bad damping bounds %g..%g", s->zmin, s->zmax);
	job j = {.s = s, .nf = dva_plan_nf(s->plan), .best_val = HUGE_VAL, .best_viol = HUGE_VAL};
	j.nv = (size_t)(s->vary_freq + s->vary_zeta + s->vary_mass) * s->n;
	for (size_t k = 0; k < s->n; k++)
		j.mtotal += s->init[k].m;
	size_t budget = s->budget ? s->budget : 100 * (j.nv ? j.nv : 1);
	j.expect = budget + 1500 * j.nv + (s->vary_node ? 400 : 0);
	j.H = dva_xcalloc(j.nf, sizeof *j.H, e);
	double *x = dva_xcalloc(3 * (j.nv + 1), sizeof *x, e);
	if (s->guard)
		j.G = dva_xcalloc(dva_guard_work(s->guard), sizeof *j.G, e);
	if (!j.H || !x || (s->guard && !j.G)) {
		free(j.H), free(x), free(j.G);
		return -1;
	}
	double *lo = x + j.nv + 1, *hi = lo + j.nv + 1;
	/* the objective's scale for ranking designs that break the constraints:
	 * the larger of the starting design's and the structure's with the
	 * absorbers to optimise left off (the others acting) */
	j.cref = HUGE_VAL;
	memcpy(j.cur, s->init, s->n * sizeof *s->init);
	eval_design(&j, 0, NULL, NULL, NULL);
	double v0 = j.best_val;
	if (r)
		r->start = j.best_val, r->start_violation = j.best_viol;
	double vb = HUGE_VAL;
	if (s->obj != DVA_OBJ_COMFORT && !dva_plan_response(s->plan, 0, s->fixed, s->nfixed, j.H))
		vb = dva_objective_value(s->obj, j.H, j.nf, 0);
	j.cref = fmax(isfinite(v0) ? v0 : 0, isfinite(vb) ? vb : 0);
	if (!(j.cref > 0))
		j.cref = 1;

	/* global stage on the continuous variables, nodes as given */
	memcpy(j.cur, j.best, s->n * sizeof *j.cur);
	encode(&j, j.best, x, lo, hi);
	nlopt_srand(s->seed);
	run(&j, NLOPT_GN_CRS2_LM, s->obj == DVA_OBJ_PEAK ? 16 : 0, x, lo, hi, budget, 1e-6);
	multistart(&j, x, lo, hi);
	refine(&j, x, lo, hi, 0);

	/* discrete passes over the candidate nodes, each followed by a local refinement */
	if (s->vary_node)
		for (int round = 0; round < 4 && !j.stopped; round++) {
			if (!node_pass(&j))
				break;
			refine(&j, x, lo, hi, 1);
		}

	memcpy(out, j.best, s->n * sizeof *out);
	memcpy(j.cur, j.best, s->n * sizeof *j.cur);
	double worst = 0, mean = 0;
	int stopped = j.stopped;
	double viol = j.best_viol;
	eval_design(&j, 0, &worst, &mean, NULL);
	if (r) {
		r->value = s->robust_mean ? mean : worst;
		r->worst = worst, r->mean = mean;
		r->nevals = j.nevals;
		r->stopped = stopped;
		r->violation = s->guard ? viol : 0;
		r->feasible = r->violation == 0;
		r->outside = (dva_harm){NAN, NAN, 0};
		if (s->guard) {
			dva_absorber d[DVA_PLAN_MAXABS];
			for (size_t k = 0; k < s->n; k++)
				d[k] = dva_tuning_absorber(&j.best[k]);
			for (size_t k = 0; k < s->nfixed; k++)
				d[s->n + k] = s->fixed[k];
			dva_guard_violation(s->guard, d, s->n + s->nfixed, j.G, &r->use);
			r->outside = r->use.outside;
		}
	}
	if (s->progress)
		s->progress(s->progress_data, 1.0, j.best_val);
	free(j.H), free(x), free(j.G);
	/* a stage that NLopt refused leaves the best design of the others */
	if (j.failed && !stopped && j.nevals <= 2)
		return dva_err_set(e, "optimize: NLopt failed");
	return 0;
}

/* ---------- several starts ---------- */

typedef struct starts_job {
	const dva_opt_spec *s;
	unsigned n;
	pthread_mutex_t lock;
	unsigned next, done;
	dva_tuning (*out)[DVA_PLAN_MAXABS];
	dva_opt_result *res;
	int *failed;
	dva_err err;
	int any_failed;
} starts_job;

/* the calling thread's progress over all starts: finished ones plus its own */
typedef struct starts_progress {
	starts_job *j;
	double best;
} starts_progress;

static void starts_report(void *data, double frac, double best)
{
	starts_progress *p = data;
	pthread_mutex_lock(&p->j->lock);
	double done = (double)p->j->done;
	pthread_mutex_unlock(&p->j->lock);
	if (best < p->best)
		p->best = best;
	p->j->s->progress(p->j->s->progress_data, fmin(1.0, (done + frac) / (double)p->j->n),
	                  p->best);
}

static void starts_work(starts_job *j, int calling)
{
	starts_progress pr = {j, INFINITY};
	for (;;) {
		pthread_mutex_lock(&j->lock);
		unsigned k = j->next < j->n && !j->any_failed ? j->next++ : j->n;
		pthread_mutex_unlock(&j->lock);
		if (k >= j->n)
			break;
		dva_opt_spec o = *j->s;
		o.seed = j->s->seed + k;
		o.progress = calling && j->s->progress ? starts_report : NULL;
		o.progress_data = &pr;
		dva_err e;
		int rc = dva_optimize(&o, j->out[k], &j->res[k], &e);
		pthread_mutex_lock(&j->lock);
		j->done++;
		if (rc) {
			j->failed[k] = 1;
			if (!j->any_failed)
				j->err = e;
			j->any_failed = 1;
		}
		pthread_mutex_unlock(&j->lock);
	}
}

static void *starts_worker(void *arg)
{
	starts_work(arg, 0);
	return NULL;
}

int dva_optimize_starts(const dva_opt_spec *s, unsigned starts, unsigned nthreads, dva_tuning *out,
                        dva_opt_result *r, unsigned long *best_seed, dva_err *e)
{
	if (starts == 0)
		starts = 1;
	if (starts == 1) {
		if (best_seed)
			*best_seed = s->seed;
		return dva_optimize(s, out, r, e);
	}
	starts_job j = {.s = s, .n = starts};
	j.out = calloc(starts, sizeof *j.out);
	j.res = calloc(starts, sizeof *j.res);
	j.failed = calloc(starts, sizeof *j.failed);
	if (!j.out || !j.res || !j.failed) {
		free(j.out), free(j.res), free(j.failed);
		return dva_err_set(e, "out of memory");
	}
	pthread_mutex_init(&j.lock, NULL);
	unsigned nt = nthreads > starts ? starts : nthreads;
	pthread_t th[16];
	unsigned started = 0;
	for (unsigned t = 1; t < nt && t < 16; t++)
		if (pthread_create(&th[started], NULL, starts_worker, &j) == 0)
			started++;
	starts_work(&j, 1);
	for (unsigned t = 0; t < started; t++)
		pthread_join(th[t], NULL);
	pthread_mutex_destroy(&j.lock);
	int rc = 0;
	if (j.any_failed) {
		*e = j.err;
		rc = -1;
	} else {
		/* a start stopped by cancel before it evaluated anything has no design */
		unsigned b = 0;
		size_t evals = 0;
		int stopped = 0;
		for (unsigned k = 0; k < starts; k++) {
			evals += j.res[k].nevals;
			stopped |= j.res[k].stopped;
			if (j.res[k].violation < j.res[b].violation ||
			    (j.res[k].violation == j.res[b].violation &&
			     j.res[k].value < j.res[b].value) ||
			    (isnan(j.res[b].value) && !isnan(j.res[k].value)))
				b = k;
		}
		memcpy(out, j.out[b], s->n * sizeof *out);
		*r = j.res[b];
		r->nevals = evals;
		r->stopped = stopped;
		if (best_seed)
			*best_seed = s->seed + b;
	}
	free(j.out), free(j.res), free(j.failed);
	return rc;
}
