/* The sweeps: sweep mu (the named absorbers' total mass ratio), sweep n (the
 * number of absorbers sharing a mass on one mode), sweep location (one
 * absorber along a path or over nodes) and sweep map (one absorber at every
 * node, best first). One runner; each kind sets up its candidates, values and
 * starting design, and varies that design per point. Numerics in
 * src/core/sweep.h; the steps shared with optimize in design.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <glob.h>

#include "../core/sweep.h"
#include "../io/sweep-part.h"
#include "design.h"
#include "live.h"
#include "need.h"

typedef enum sweep_kind { SWEEP_MU, SWEEP_N, SWEEP_LOCATION, SWEEP_MAP } sweep_kind;

/* A sweep being set up and run: its points are the values vals (nv), each
 * a variation of the design base over the candidate nodes cand (nc). */
typedef struct sweepctx {
	dva_ctx *c;
	sweep_kind kind;
	size_t *cand, nc;
	double *vals;
	size_t nv;
	size_t idx[DVA_PLAN_MAXABS], n; /* the swept absorbers of the session (none for n) */
	size_t most;                    /* the most absorbers a point designs */
	dva_sweep_design base;
	double mode_mass; /* mu: M_j scaled to max |phi| = 1 */
	double total;     /* n: total mass */
	double base_total;
	double lo, hi; /* the band */
	/* part K of M: this run's point p is the sweep's point p M + K - 1 */
	size_t part_k, part_m;
	/* merge: every point's design as its part ended with it (npoints) */
	const dva_part_row *given;
} sweepctx;

/* What sets one kind apart: its words, its setup and how a point varies the
 * starting design. */
typedef struct sweep_kind_def {
	const char *name;   /* in the title */
	const char *column; /* the table's first column */
	const char *label;  /* a curve's label: "LABEL VALUE" */
	const char *retune; /* the default retune */
	int ranked;         /* the table lists the best first, top K of them */
	int (*setup)(sweepctx *k);
	void (*point)(const sweepctx *k, size_t i, dva_sweep_design *d);
} sweep_kind_def;

static void progress_sweep(void *data, double frac)
{
	dva_session *s = data;
	if (s->fe && s->fe->progress)
		s->fe->progress(s->fe, "sweep", frac);
}

static int no_memory(sweepctx *k)
{
	return dva_fail(k->c, NULL, "out of memory");
}

/* The points are the command's VALUES. */
static int values_of(sweepctx *k)
{
	const dva_argval *v = dva_arg(k->c, "values");
	k->vals = malloc((v->nlist ? v->nlist : 1) * sizeof *k->vals);
	if (!k->vals)
		return no_memory(k);
	memcpy(k->vals, v->list, v->nlist * sizeof *k->vals);
	k->nv = v->nlist;
	return 0;
}

/* The starting design from the swept absorbers; on its own candidate each
 * (mu) or all on the point's candidate (location, map). */
static int base_of_absorbers(sweepctx *k)
{
	const dva_session *s = k->c->s;
	k->base.n = k->n;
	for (size_t q = 0; q < k->n; q++) {
		const dva_absorber *a = &s->abs[k->idx[q]];
		k->base.a[q] =
		    (dva_tuning){a->node, dva_absorber_freq(a), dva_absorber_zeta(a), a->m};
		k->base.mode[q] = a->mode;
		k->base_total += a->m;
		if (k->kind != SWEEP_MU && a->mode < 0 && !s->model->frf)
			return dva_fail(k->c, "for",
			                "absorber %s has no target mode for retuning (dva set %s "
			                "mode J)",
			                a->name, a->name);
	}
	k->most = k->n;
	return 0;
}

/* ---- sweep mu ---- */

static int setup_mu(sweepctx *k)
{
	dva_ctx *c = k->c;
	const dva_session *s = c->s;
	if (dva_design_pick(c, "for", k->idx, &k->n))
		return -1;
	long j = s->abs[k->idx[0]].mode;
	if (s->model->frf) {
		/* no modal mass: the effective mass the driving-point FRF shows */
		size_t p = s->abs[k->idx[0]].node;
		double fr, z, me;
		if (dva_frf_pick(s->model->frf, p, k->lo, k->hi, &fr, &z, &me, c->e))
			return dva_fail(c, "for", "sweep mu on measured FRFs: H_%ld,%ld: %s",
			                s->model->nodes[p].label, s->model->nodes[p].label,
			                c->e->msg);
		k->mode_mass = me;
		dva_out(
		    c->s,
		    "note: mu relative to %.4g kg, the effective mass at node %ld estimated from "
		    "the peak of H_%ld,%ld at %.6g Hz (half-power damping %.3g): an estimate\n",
		    me, s->model->nodes[p].label, s->model->nodes[p].label,
		    s->model->nodes[p].label, fr, z);
	} else if (j < 0)
		return dva_fail(c, "for", "sweep mu needs a target mode on %s",
		                s->abs[k->idx[0]].name);
	else
		k->mode_mass = dva_mu_to_mass(s->model, (size_t)j, 1.0);
	if (values_of(k))
		return -1;
	k->cand = malloc(k->n * sizeof *k->cand);
	if (!k->cand)
		return no_memory(k);
	for (size_t q = 0; q < k->n; q++)
		k->cand[k->nc++] = s->abs[k->idx[q]].node;
	return base_of_absorbers(k);
}

/* The named absorbers' total mass ratio, in proportion to their masses. */
static void point_mu(const sweepctx *k, size_t i, dva_sweep_design *d)
{
	for (size_t q = 0; q < d->n; q++)
		d->a[q].m = k->base.a[q].m / k->base_total * k->vals[i] * k->mode_mass;
}

/* ---- sweep n ---- */

/* sweep n on measured FRFs: the mode the driving-point FRF at node ID shows
 * in the band stands in for mode J (its effective mass for M_j, said as an
 * estimate); the starting design is Den Hartog's on it. */
static int setup_n_frf(sweepctx *k)
{
	dva_ctx *c = k->c;
	if (dva_has(c, "mode"))
		return dva_need_modes(c, "mode", "a mode number");
	if (!dva_has(c, "node"))
		return dva_fail(c, NULL,
		                "sweep n on measured FRFs needs node ID: the attachment point, "
		                "whose driving-point FRF's peak stands for the mode (there is no "
		                "mode J to find the antinode of)");
	size_t node;
	double fr, z, me;
	if (dva_arg_node(c, "node", &node) ||
	    dva_frf_mode(c, node, k->lo, k->hi, "node", &fr, &z, &me))
		return -1;
	k->total = dva_has(c, "total-mass") ? dva_num(c, "total-mass", 0)
	                                    : dva_num(c, "total-mu", 0.05) * me;
	double mu = k->total / me, ratio, za;
	if (dva_rule_params(DVA_RULE_DENHARTOG, mu, z, &ratio, &za, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	dva_out(c->s, "note: the total mass %.4g kg is mu %.4g of that effective mass\n", k->total,
	        mu);
	k->cand = malloc(sizeof *k->cand);
	if (!k->cand)
		return no_memory(k);
	k->cand[0] = node, k->nc = 1;
	k->base.n = 1;
	k->base.a[0] = (dva_tuning){node, ratio * fr, za, k->total};
	k->base.mode[0] = -1;
	return 0;
}

static int setup_n(sweepctx *k)
{
	dva_ctx *c = k->c;
	if (dva_need_model(c))
		return -1;
	const dva_argval *v = dva_arg(c, "values");
	for (size_t q = 0; q < v->nlist; q++)
		if (!(v->list[q] >= 1 && v->list[q] <= DVA_PLAN_MAXABS &&
		      v->list[q] == floor(v->list[q])))
			return dva_fail(c, "values", "numbers of absorbers must be whole, 1..%d",
			                DVA_PLAN_MAXABS);
	if (c->s->model->frf) {
		if (setup_n_frf(k) || values_of(k))
			return -1;
		k->most = 0;
		for (size_t q = 0; q < k->nv; q++)
			k->most = k->vals[q] > (double)k->most ? (size_t)k->vals[q] : k->most;
		return 0;
	}
	if (!dva_has(c, "mode"))
		return dva_fail(c, NULL, "sweep n needs mode J: the mode the absorbers share");
	const dva_model *m = c->s->model;
	size_t j;
	if (dva_arg_mode(c, "mode", &j))
		return -1;
	size_t node = dva_model_antinode(m, j);
	if (dva_has(c, "node") && dva_arg_node(c, "node", &node))
		return -1;
	for (size_t q = 0; q < v->nlist; q++)
		if (!(v->list[q] >= 1 && v->list[q] <= DVA_PLAN_MAXABS &&
		      v->list[q] == floor(v->list[q])))
			return dva_fail(c, "values", "numbers of absorbers must be whole, 1..%d",
			                DVA_PLAN_MAXABS);
	k->cand = malloc(sizeof *k->cand);
	if (!k->cand)
		return no_memory(k);
	k->cand[0] = node, k->nc = 1;
	k->total = dva_has(c, "total-mass") ? dva_num(c, "total-mass", 0)
	                                    : dva_mu_to_mass(m, j, dva_num(c, "total-mu", 0.05));
	k->base.n = 1;
	k->base.a[0] = (dva_tuning){node, m->freq[j], 0.05, k->total};
	k->base.mode[0] = (long)j;
	dva_sweep_tune_rule(m, j, DVA_RULE_DENHARTOG, &k->base.a[0], c->e);
	if (values_of(k))
		return -1;
	k->most = 0;
	for (size_t q = 0; q < k->nv; q++)
		k->most = k->vals[q] > (double)k->most ? (size_t)k->vals[q] : k->most;
	return 0;
}

/* VALUES absorbers sharing the total mass equally. */
static void point_n(const sweepctx *k, size_t i, dva_sweep_design *d)
{
	size_t n = (size_t)k->vals[i];
	d->n = n;
	for (size_t q = 0; q < n; q++) {
		d->a[q] = k->base.a[0];
		d->mode[q] = k->base.mode[0];
		d->a[q].m = k->total / (double)n;
		/* spread the starting frequencies: optimisation separates them further */
		if (n > 1)
			d->a[q].f = k->base.a[0].f * (0.92 + 0.16 * (double)q / (double)(n - 1));
	}
}

/* ---- sweep location, sweep map ---- */

/* The places: the nodes nearest to K+1 points of the line from node A to node B. */
static int path_of(sweepctx *k)
{
	dva_ctx *c = k->c;
	const dva_model *m = c->s->model;
	const dva_argval *p = dva_arg(c, "path");
	size_t a, b, steps = (size_t)dva_num(c, "steps", 4);
	if (dva_label_node(c, "path", p->num[0], &a) || dva_label_node(c, "path", p->num[1], &b))
		return -1;
	k->cand = malloc((steps + 1) * sizeof *k->cand);
	k->vals = malloc((steps + 1) * sizeof *k->vals);
	if (!k->cand || !k->vals)
		return no_memory(k);
	for (size_t q = 0; q <= steps; q++) {
		double t = (double)q / (double)steps;
		const dva_node *na = &m->nodes[a], *nb = &m->nodes[b];
		k->cand[q] =
		    dva_model_nearest(m, na->x + t * (nb->x - na->x), na->y + t * (nb->y - na->y),
		                      na->z + t * (nb->z - na->z), 1);
		k->vals[q] = t;
	}
	k->nc = k->nv = steps + 1;
	return 0;
}

/* The places: the nodes LIST, or every node; the value is the node's label. */
static int nodes_of(sweepctx *k)
{
	dva_ctx *c = k->c;
	const dva_model *m = c->s->model;
	const dva_argval *p = dva_arg(c, "nodes");
	size_t nn = p ? p->nlist : m->nn;
	k->cand = malloc((nn ? nn : 1) * sizeof *k->cand);
	k->vals = malloc((nn ? nn : 1) * sizeof *k->vals);
	if (!k->cand || !k->vals)
		return no_memory(k);
	for (size_t q = 0; q < nn; q++) {
		if (!p)
			k->cand[q] = q;
		else if (dva_label_node(c, "nodes", p->list[q], &k->cand[q]))
			return -1;
		k->vals[q] = (double)m->nodes[k->cand[q]].label;
	}
	k->nc = k->nv = nn;
	return 0;
}

/* One absorber (for NAME, default the first active one). */
static int pick_one(sweepctx *k)
{
	if (dva_design_pick(k->c, "for", k->idx, &k->n))
		return -1;
	k->n = 1;
	return 0;
}

static int setup_location(sweepctx *k)
{
	if (pick_one(k))
		return -1;
	if (dva_has(k->c, "path")) {
		if (path_of(k))
			return -1;
	} else if (!dva_arg(k->c, "nodes")) {
		return dva_fail(k->c, NULL,
		                "sweep location needs path A B [steps K] or nodes LIST");
	} else if (nodes_of(k)) {
		return -1;
	}
	return base_of_absorbers(k);
}

static int setup_map(sweepctx *k)
{
	if (pick_one(k) || nodes_of(k))
		return -1;
	return base_of_absorbers(k);
}

/* The absorber on the candidate of this point. */
static void point_place(const sweepctx *k, size_t i, dva_sweep_design *d)
{
	d->a[0].node = k->cand[i];
}

static const sweep_kind_def sweep_kinds[] = {
    [SWEEP_MU] = {"mu", "mu", "mu", "denhartog", 0, setup_mu, point_mu},
    [SWEEP_N] = {"n", "n", "n", "optimize", 0, setup_n, point_n},
    [SWEEP_LOCATION] = {"location", "t", "t", "denhartog", 0, setup_location, point_place},
    [SWEEP_MAP] = {"map", "rank", "node", "denhartog", 1, setup_map, point_place},
};

static int sweep_setup(void *data, size_t i, dva_sweep_design *d, dva_err *e)
{
	const sweepctx *k = data;
	(void)e;
	if (k->given) {
		*d = k->given[i].d;
		return 0;
	}
	if (k->part_m)
		i = i * k->part_m + k->part_k - 1;
	*d = k->base;
	sweep_kinds[k->kind].point(k, i, d);
	return 0;
}

/* What a sweep's table shows, built from the points finished so far: while
 * the sweep runs (a frontend that shows tables as they fill) and at its end. */
typedef struct sweepview {
	dva_session *s;
	dva_ctx *c;
	const sweep_kind_def *kind;
	const double *vals;
	size_t npts, show;
	const dva_sweep_row *rows;
	unsigned char *ready; /* points reported finished */
	size_t nready;
	double *comfort; /* time-domain comfort of a row, NaN until computed */
	int want_comfort;
	const dva_absorber *fixed;
	size_t nfixed;
	double bare_peak;
	const double *ff;         /* the full grid (of the curves) */
	const double complex *H0; /* the bare response over it */
	size_t nff;
	double lo, hi; /* the band */
	char title[200];
	struct timespec last; /* the last live table */
} sweepview;

static const dva_sweep_row *view_rows;

static int by_peak(const void *a, const void *b)
{
	size_t i = *(const size_t *)a, j = *(const size_t *)b;
	double p = view_rows[i].peak, q = view_rows[j].peak;
	/* NaN last, then by point: the same order as a stable sort */
	int pn = isnan(p), qn = isnan(q);
	if (pn != qn)
		return pn - qn;
	if (!pn && p != q)
		return p < q ? -1 : 1;
	return i < j ? -1 : i > j;
}

/* The finished points in table order: by point, or best first for the map. */
static size_t view_order(const sweepview *v, size_t *order)
{
	size_t n = 0;
	for (size_t i = 0; i < v->npts; i++)
		if (v->ready[i])
			order[n++] = i;
	if (v->kind->ranked) {
		view_rows = v->rows;
		qsort(order, n, sizeof *order, by_peak);
	}
	return n;
}

static double view_comfort(sweepview *v, size_t i)
{
	if (isnan(v->comfort[i])) {
		const dva_sweep_row *r = &v->rows[i];
		v->comfort[i] = dva_design_comfort_of(v->s, r->d.a, r->d.n, v->fixed, v->nfixed);
	}
	return v->comfort[i];
}

/* Was the sweep cut short: points never computed, or an optimisation that
 * Ctrl-C stopped before it was done? */
static int view_interrupted(const sweepview *v)
{
	int stopped = v->nready < v->npts;
	for (size_t i = 0; i < v->npts; i++)
		stopped |= v->ready[i] && v->rows[i].stopped;
	return stopped;
}

/* live: rows not yet computed are left out and, on the map, the comfort
 * column waits for the end (the top rows still change). The finished table
 * of an interrupted sweep gets a status column: done, stopped (the
 * optimiser was cut short: the best design so far, not the optimum); the
 * message after it counts the points never run. */
static dva_table *view_table(sweepview *v, int live)
{
	const char *head[10] = {v->kind->column, "node",        "f_hz",       "peak",   "mean",
	                        "reduction_pct", "outside_pct", "outside_hz", "comfort"};
	size_t ncol = v->want_comfort ? 9 : 8;
	int marks = !live && view_interrupted(v);
	if (marks)
		head[ncol++] = "status";
	dva_table *t = dva_table_new(v->title, ncol, head);
	size_t *order = malloc((v->npts ? v->npts : 1) * sizeof *order);
	if (!t || !order) {
		free(order);
		return t;
	}
	size_t n = view_order(v, order);
	const dva_model *m = v->s->model;
	for (size_t i = 0; i < n && i < v->show; i++) {
		const dva_sweep_row *r = &v->rows[order[i]];
		size_t row = dva_table_row(t);
		if (v->kind->ranked)
			dva_table_set(t, row, 0, "%zu", i + 1);
		else
			dva_table_num(t, row, 0, v->vals[order[i]]);
		dva_table_set(t, row, 1, "%ld", m->nodes[r->d.a[0].node].label);
		dva_table_num(t, row, 2, r->d.a[0].f);
		dva_table_num(t, row, 3, r->peak);
		dva_table_num(t, row, 4, r->mean);
		dva_table_set(t, row, 5, "%.2f", 100 * (1 - r->peak / v->bare_peak));
		dva_harm h;
		if (r->curve && v->H0 &&
		    dva_harm_compare(v->ff, v->H0, r->curve, v->nff, v->lo, v->hi, &h) == 0 &&
		    h.n && isfinite(h.change)) {
			dva_table_set(t, row, 6, "%+.2f", 100 * h.change);
			dva_table_num(t, row, 7, h.f);
		}
		if (v->want_comfort) {
			if (live && v->kind->ranked && isnan(v->comfort[order[i]]))
				dva_table_set(t, row, 8, "...");
			else
				dva_table_set(t, row, 8, "%.4g", view_comfort(v, order[i]));
		}
		if (marks)
			dva_table_set(t, row, ncol - 1, "%s", r->stopped ? "stopped" : "done");
	}
	free(order);
	return t;
}

static void sweep_row_ready(void *data, const dva_sweep_row *row, size_t point)
{
	sweepview *v = data;
	(void)row;
	v->ready[point] = 1;
	v->nready++;
	if (!dva_wants_live_tables(v->s))
		return;
	/* the comfort prediction of a row as it comes, while the workers go on */
	if (v->want_comfort && !v->kind->ranked)
		view_comfort(v, point);
	/* a fresh table at most ten times a second, and for the last point */
	struct timespec now;
	clock_gettime(CLOCK_MONOTONIC, &now);
	double dt =
	    (double)(now.tv_sec - v->last.tv_sec) + 1e-9 * (double)(now.tv_nsec - v->last.tv_nsec);
	if (dt < 0.1 && v->nready < v->npts)
		return;
	v->last = now;
	dva_table *t = view_table(v, 1);
	if (t)
		dva_emit_table_live(v->s, t);
	dva_table_free(t);
}

/* The retune argument into the sweep's spec (default: the kind's). */
static int retune_of(dva_ctx *c, const dva_dgrid *g, const char *rt, dva_sweep_spec *sp,
                     const dva_guard *guard)
{
	if (!strcmp(rt, "optimize")) {
		sp->retune = DVA_RETUNE_OPTIMIZE;
		dva_objective obj;
		dva_design_objective(c, &obj);
		if (obj == DVA_OBJ_COMFORT)
			obj = DVA_OBJ_PEAK;
		sp->opt = (dva_opt_spec){.vary_freq = 1,
		                         .vary_zeta = 1,
		                         .fmin = g->lo * 0.8,
		                         .fmax = g->hi * 1.2,
		                         .zmin = 0.002,
		                         .zmax = 0.5,
		                         .obj = obj,
		                         .guard = guard,
		                         .seed = (unsigned long)dva_num(c, "seed", 1)};
	} else if (!strcmp(rt, "none")) {
		sp->retune = DVA_RETUNE_NONE;
	} else {
		sp->retune = DVA_RETUNE_RULE;
		if (dva_rule_parse(rt, &sp->rule))
			return dva_fail(c, "retune",
			                "unknown rule '%s' (denhartog, hinf, h2, base, stability, "
			                "optimize, none)",
			                rt);
	}
	return 0;
}

/* The finished points' curves, in table order, for plot. */
static void keep_curves(sweepview *v, const dva_plan *full)
{
	dva_session_clear_curves(v->s);
	size_t *order = malloc((v->npts ? v->npts : 1) * sizeof *order);
	size_t nshown = order ? view_order(v, order) : 0;
	for (size_t i = 0; i < nshown && i < v->show; i++) {
		char lab[64];
		snprintf(lab, sizeof lab, "%s %.6g", v->kind->label, v->vals[order[i]]);
		dva_session_add_curve(v->s, lab, dva_plan_freqs(full), v->rows[order[i]].curve,
		                      dva_plan_nf(full), v->c->e);
	}
	free(order);
}

/* The whole placement map, for `plot map` and `export map`. */
static int keep_map(sweepview *v, const dva_dgrid *g, const char *rt)
{
	dva_map *mp = dva_map_new(v->s->model, v->nready);
	if (!mp)
		return dva_fail(v->c, NULL, "out of memory");
	size_t q = 0;
	for (size_t i = 0; i < v->npts; i++) {
		if (!v->ready[i])
			continue;
		const dva_sweep_row *r = &v->rows[i];
		mp->node[q] = r->d.a[0].node;
		mp->value[q] = 100 * (1 - r->peak / v->bare_peak);
		mp->f[q] = r->d.a[0].f;
		if (mp->value[q] > mp->value[mp->best])
			mp->best = q;
		q++;
	}
	snprintf(mp->title, sizeof mp->title, "placement map over %.6g .. %.6g Hz, retune %s",
	         g->lo, g->hi, rt);
	dva_session_set_map(v->s, mp);
	return 0;
}

/* Points retuned by the optimiser keep the out-of-band rule where they can;
 * those that cannot are named. */
static void report_rule(const sweepview *v, double margin)
{
	size_t bad = 0, first = 0;
	for (size_t i = 0; i < v->npts; i++) {
		const dva_sweep_row *r = &v->rows[i];
		dva_harm h;
		if (!v->ready[i] || !r->curve || !v->H0 ||
		    dva_harm_compare(v->ff, v->H0, r->curve, v->nff, v->lo, v->hi, &h) || !h.n)
			continue;
		if (h.change > margin + 1e-9 && bad++ == 0)
			first = i;
	}
	if (bad)
		dva_out(
		    v->s,
		    "outside the band: %zu point%s (the first: %s %.6g) could not keep the rule "
		    "(outside %+.4g %%): the least-bad design is shown for %s\n",
		    bad, bad == 1 ? "" : "s", v->kind->column, v->vals[first], 100 * margin,
		    bad == 1 ? "it" : "each");
}

/* What a sweep's points depend on: the kind, the points, the candidates, the
 * absorbers kept fixed, the model's modes, both grids, the retuning and the
 * optimiser's settings. Parts of one sweep carry it; merge refuses others. */
static unsigned long sweep_sig(dva_ctx *c, const sweep_kind_def *def, const sweepctx *k,
                               const dva_absorber *fixed, size_t nfixed, const dva_plan *band,
                               const dva_plan *full, const char *rt)
{
	const dva_model *m = c->s->model;
	unsigned long h = DVA_FNV_SEED;
	h = dva_fnv(h, def->name, strlen(def->name));
	h = dva_fnv(h, k->vals, k->nv * sizeof *k->vals);
	h = dva_fnv(h, k->cand, k->nc * sizeof *k->cand);
	for (size_t i = 0; i < nfixed; i++) {
		h = dva_fnv(h, &fixed[i].node, sizeof fixed[i].node);
		h = dva_fnv(h, &fixed[i].m, sizeof fixed[i].m);
		h = dva_fnv(h, &fixed[i].k, sizeof fixed[i].k);
		h = dva_fnv(h, &fixed[i].c, sizeof fixed[i].c);
	}
	h = dva_fnv(h, &m->nn, sizeof m->nn);
	h = dva_fnv(h, m->freq, m->nm * sizeof *m->freq);
	h = dva_fnv(h, m->mass, m->nm * sizeof *m->mass);
	h = dva_fnv(h, m->zeta, m->nm * sizeof *m->zeta);
	h = dva_fnv(h, dva_plan_freqs(band), dva_plan_nf(band) * sizeof(double));
	h = dva_fnv(h, dva_plan_freqs(full), dva_plan_nf(full) * sizeof(double));
	h = dva_fnv(h, rt, strlen(rt));
	static const char *const keys[] = {"objective", "outside", "seed"};
	for (size_t i = 0; i < sizeof keys / sizeof *keys; i++) {
		const char *v = dva_has(c, keys[i]) ? dva_arg(c, keys[i])->tok[0]->text : "";
		h = dva_fnv(h, v, strlen(v) + 1);
	}
	h = dva_fnv(h, &c->s->limit_stroke, sizeof c->s->limit_stroke);
	h = dva_fnv(h, &c->s->limit_force, sizeof c->s->limit_force);
	return h & 0xffffffffffffUL;
}

/* Reads the parts named by merge (names or patterns) into given (npts rows,
 * have[i] set for a point read); every point exactly once. */
static int read_parts(dva_ctx *c, const char *kind, size_t npts, unsigned long sig,
                      dva_part_row *given, unsigned char *have)
{
	const dva_argval *v = dva_arg(c, "merge");
	size_t nread = 0, mparts = 0, nfiles = 0;
	for (int q = 0; q < v->n && q < DVA_MAX_VALS; q++) {
		glob_t gl;
		int gr = glob(v->str[q], GLOB_NOCHECK, NULL, &gl);
		if (gr != 0)
			return dva_fail(c, "merge", "%s: no such parts", v->str[q]);
		for (size_t f = 0; f < gl.gl_pathc; f++) {
			const char *path = gl.gl_pathv[f];
			dva_part p;
			if (dva_part_read(path, &p, c->e)) {
				globfree(&gl);
				return dva_fail(c, "merge", "%s", c->e->msg);
			}
			const char *why = strcmp(p.kind, kind) ? "a part of another kind of sweep"
			                  : p.npoints != npts  ? "a part of a sweep of another size"
			                  : p.sig != sig ? "a part of another sweep (model, grids, "
			                                   "points, absorbers or settings differ)"
			                  : mparts && p.m != mparts
			                      ? "a part of a sweep cut in another "
			                        "number of parts"
			                      : NULL;
			if (why) {
				dva_fail(c, "merge", "%s: %s", path, why);
				dva_part_free(&p);
				globfree(&gl);
				return -1;
			}
			mparts = p.m;
			for (size_t r = 0; r < p.nrows; r++) {
				size_t i = p.rows[r].point;
				if (have[i]) {
					dva_fail(c, "merge",
					         "%s: point %zu is in an earlier part too", path,
					         i + 1);
					dva_part_free(&p);
					globfree(&gl);
					return -1;
				}
				have[i] = 1;
				given[i] = p.rows[r];
				nread++;
			}
			nfiles++;
			dva_part_free(&p);
		}
		globfree(&gl);
	}
	if (nread < npts) {
		size_t first = 0;
		while (first < npts && have[first])
			first++;
		return dva_fail(c, "merge",
		                "%zu of %zu points are in no part read (the first: point %zu); %zu "
		                "file%s read",
		                npts - nread, npts, first + 1, nfiles, nfiles == 1 ? "" : "s");
	}
	return 0;
}

/* Writes this run's points (part K of M) to the part file. */
static int write_part(dva_ctx *c, const sweep_kind_def *def, const sweepctx *k, size_t npts,
                      unsigned long sig, const dva_sweep_row *rows, size_t nrun)
{
	dva_part p = {.npoints = npts, .sig = sig, .k = k->part_k, .m = k->part_m, .nrows = nrun};
	snprintf(p.kind, sizeof p.kind, "%s", def->name);
	p.rows = malloc((nrun ? nrun : 1) * sizeof *p.rows);
	if (!p.rows)
		return dva_fail(c, NULL, "out of memory");
	for (size_t i = 0; i < nrun; i++) {
		if (!rows[i].done) {
			free(p.rows);
			return dva_fail(c, NULL, "interrupted: the part was not written");
		}
		p.rows[i].point = i * k->part_m + k->part_k - 1;
		p.rows[i].objective = rows[i].objective;
		p.rows[i].stopped = rows[i].stopped;
		p.rows[i].d = rows[i].d;
	}
	const char *path = dva_str(c, "to", NULL);
	int rc = dva_part_write(path, &p, c->e);
	free(p.rows);
	if (rc)
		return dva_fail(c, "to", "%s", c->e->msg);
	dva_out(c->s, "sweep %s: part %zu of %zu, %zu of %zu points, written to %s\n", def->name,
	        k->part_k, k->part_m, nrun, npts, path);
	return 0;
}

static int run_sweep(dva_ctx *c, sweep_kind kind)
{
	const sweep_kind_def *def = &sweep_kinds[kind];
	dva_dgrid g;
	if (dva_dgrid_get(c, &g))
		return -1;
	dva_session *s = c->s;
	int rc = -1;
	dva_plan *band = NULL, *full = NULL;
	dva_guard *guard = NULL;
	double complex *H0 = NULL;
	dva_sweep_row *rows = NULL;
	dva_part_row *given = NULL;
	unsigned char *have = NULL;
	dva_design_comfort cf;
	memset(&cf, 0, sizeof cf);
	sweepctx k = {.c = c, .kind = kind, .lo = g.lo, .hi = g.hi};
	for (size_t q = 0; q < DVA_PLAN_MAXABS; q++)
		k.base.mode[q] = -1;
	int want_comfort = s->signal && !s->signal->at_output;
	sweepview v = {.s = s, .c = c, .kind = def, .want_comfort = want_comfort};
	dva_absorber fixed[DVA_PLAN_MAXABS];
	size_t nfixed = 0;
	if (def->setup(&k) || dva_design_fixed(c, k.idx, k.n, &k.cand, &k.nc, fixed, &nfixed,
	                                       DVA_PLAN_MAXABS - k.most))
		goto out;
	size_t npts = k.nv;
	if (s->confined && npts > DVA_CONFINED_POINTS) {
		dva_fail(c, NULL, "a confined session sweeps up to %d points (this is %zu)",
		         DVA_CONFINED_POINTS, npts);
		goto out;
	}
	if (dva_has(c, "part") != dva_has(c, "of") || dva_has(c, "part") != dva_has(c, "to")) {
		dva_fail(c,
		         dva_has(c, "part") ? "part"
		         : dva_has(c, "of") ? "of"
		                            : "to",
		         "a part is 'part K of M to FILE', all three");
		goto out;
	}
	if (dva_has(c, "part")) {
		k.part_k = (size_t)dva_num(c, "part", 1);
		k.part_m = (size_t)dva_num(c, "of", 1);
		if (k.part_k > k.part_m) {
			dva_fail(c, "part", "part %zu of %zu: K is at most M", k.part_k, k.part_m);
			goto out;
		}
	}
	/* each point's curve over the whole grid, and the copy kept for plot */
	if (!k.part_m && dva_need(s, c->e, 32.0 * (double)npts * (double)g.nf,
	                          "%zu points x %zu frequencies", npts, g.nf)) {
		dva_fail(c, NULL, "%s", c->e->msg);
		goto out;
	}
	band = dva_design_plan(c, &g, 1, k.cand, k.nc, NULL, 0);
	full = band ? dva_design_plan(c, &g, 0, k.cand, k.nc, NULL, 0) : NULL;
	if (!band || !full)
		goto out;
	/* measured FRFs have no mode for a rule: the optimiser tunes */
	const char *rt = dva_str(c, "retune", s->model->frf ? "optimize" : def->retune);
	if (s->model->frf && strcmp(rt, "optimize") && strcmp(rt, "none")) {
		dva_fail(c, "retune",
		         "retune %s needs a mode: on measured FRFs retune optimize or none", rt);
		goto out;
	}
	dva_sweep_spec sp = {.model = s->model,
	                     .band = band,
	                     .full = full,
	                     .npoints = npts,
	                     .setup = sweep_setup,
	                     .setup_data = &k,
	                     .nthreads = 2,
	                     .cancel = dva_design_cancel,
	                     .cancel_data = s,
	                     .progress = progress_sweep,
	                     .progress_data = s,
	                     .fixed = fixed,
	                     .nfixed = nfixed,
	                     .comfort_data = &cf};
	/* retuning by the optimiser keeps the out-of-band rule */
	double margin = NAN;
	if (!strcmp(rt, "optimize") &&
	    (dva_design_outside(c, "outside", &margin) ||
	     ((!isnan(margin) || s->limit_stroke > 0 || s->limit_force > 0) &&
	      !(guard = dva_design_guard(c, &g, margin, k.cand, k.nc, NULL, 0)))))
		goto out;
	if (retune_of(c, &g, rt, &sp, guard))
		goto out;
	if (s->confined)
		sp.opt.max_evals = dva_confined_evals(dva_plan_nf(band), dva_plan_ns(band), npts);
	unsigned long sig = sweep_sig(c, def, &k, fixed, nfixed, band, full, rt);
	if (k.part_m) {
		/* this run's share: every M-th point from K, so that the parts of a
		 * sweep whose cost grows along it take about as long each */
		size_t nrun = npts / k.part_m + (k.part_k - 1 < npts % k.part_m);
		sp.npoints = nrun;
		sp.full = NULL;
		rows = calloc(nrun ? nrun : 1, sizeof *rows);
		if (!rows) {
			dva_fail(c, NULL, "out of memory");
			goto out;
		}
		if (nrun == 0)
			rc = write_part(c, def, &k, npts, sig, rows, 0);
		else if (dva_sweep_run(&sp, rows, c->e))
			dva_fail(c, NULL, "%s", c->e->msg);
		else
			rc = write_part(c, def, &k, npts, sig, rows, nrun);
		dva_sweep_rows_free(rows, nrun);
		rows = NULL;
		goto out;
	}
	if (dva_has(c, "merge")) {
		given = calloc(npts ? npts : 1, sizeof *given);
		have = calloc(npts ? npts : 1, 1);
		if (!given || !have) {
			dva_fail(c, NULL, "out of memory");
			goto out;
		}
		if (read_parts(c, def->name, npts, sig, given, have))
			goto out;
		/* the designs as the parts ended with them: evaluated, not retuned */
		k.given = given;
		sp.retune = DVA_RETUNE_NONE;
	}
	rows = calloc(npts, sizeof *rows);
	double complex *Hb = malloc(g.nb * sizeof *Hb);
	if (!rows || !Hb || dva_plan_response(band, 0, NULL, 0, Hb)) {
		free(Hb);
		dva_fail(c, NULL, "out of memory");
		goto out;
	}
	double bare_peak = dva_objective_value(DVA_OBJ_PEAK, Hb, dva_plan_nf(band), 0);
	free(Hb);
	v.vals = k.vals, v.npts = npts, v.rows = rows;
	v.fixed = fixed, v.nfixed = nfixed, v.bare_peak = bare_peak;
	/* the bare response over the whole grid, for the change outside the band */
	H0 = malloc(dva_plan_nf(full) * sizeof *H0);
	if (H0 && dva_plan_response(full, 0, NULL, 0, H0) == 0)
		v.H0 = H0;
	v.ff = dva_plan_freqs(full), v.nff = dva_plan_nf(full), v.lo = g.lo, v.hi = g.hi;
	v.show = def->ranked ? (dva_has(c, "top") ? (size_t)dva_num(c, "top", 20) : 20) : npts;
	snprintf(v.title, sizeof v.title,
	         "sweep %s over %.6g .. %.6g Hz (bare peak %.6g), retune %s", def->name, g.lo, g.hi,
	         bare_peak, rt);
	v.ready = calloc(npts ? npts : 1, 1);
	v.comfort = malloc((npts ? npts : 1) * sizeof *v.comfort);
	if (!v.ready || !v.comfort) {
		dva_fail(c, NULL, "out of memory");
		goto out;
	}
	for (size_t i = 0; i < npts; i++)
		v.comfort[i] = NAN;
	sp.row_ready = sweep_row_ready, sp.row_data = &v;
	if (dva_sweep_run(&sp, rows, c->e)) {
		dva_fail(c, NULL, "%s", c->e->msg);
		goto out;
	}
	for (size_t i = 0; given && i < npts; i++)
		rows[i].objective = given[i].objective, rows[i].stopped = given[i].stopped;
	keep_curves(&v, full);
	if (kind == SWEEP_MAP && keep_map(&v, &g, rt))
		goto out;
	dva_table *t = view_table(&v, 0);
	if (t)
		dva_emit_table(s, t);
	dva_table_free(t);
	if (want_comfort)
		dva_out(s, "comfort 6 a_ZP95^Wb at the output, bare: %.4g\n",
		        dva_design_comfort_of(s, NULL, 0, NULL, 0));
	if (view_interrupted(&v)) {
		size_t nstop = 0;
		for (size_t i = 0; i < npts; i++)
			nstop += v.ready[i] && rows[i].stopped;
		dva_out(s,
		        "interrupted: %zu of %zu points done, %zu stopped before the optimiser "
		        "finished (status column), %zu not run\n",
		        v.nready - nstop, npts, nstop, npts - v.nready);
	}
	if (guard && !isnan(margin))
		report_rule(&v, margin);
	rc = 0;
out:
	free(given), free(have);
	free(H0);
	dva_guard_free(guard);
	free(v.ready), free(v.comfort);
	dva_sweep_rows_free(rows, k.nv);
	dva_plan_free(band), dva_plan_free(full);
	dva_design_comfort_free(&cf);
	free(k.cand), free(k.vals);
	dva_dgrid_free(&g);
	return rc;
}

static int exec_sweep_mu(dva_ctx *c)
{
	return run_sweep(c, SWEEP_MU);
}
static int exec_sweep_n(dva_ctx *c)
{
	return run_sweep(c, SWEEP_N);
}
static int exec_sweep_location(dva_ctx *c)
{
	return run_sweep(c, SWEEP_LOCATION);
}
static int exec_sweep_map(dva_ctx *c)
{
	return run_sweep(c, SWEEP_MAP);
}

#define SWEEP_COMMON                                                                               \
	DVA_ARG_BAND, {.key = "retune", .type = ARG_WORD, .meta = "RULE|optimize|none"},           \
	    {.key = "objective", .type = ARG_CHOICE, .choices = "mean|peak|rms"},                  \
	    {.key = "outside", .type = ARG_WORD, .meta = "PCT|free"},                              \
	    {.key = "seed", .type = ARG_INT, .lo = 0, .hi = 4e9, .meta = "S"},                     \
	    {.key = "part", .type = ARG_INT, .lo = 1, .hi = 1e6, .group = "parts", .meta = "K"},   \
	    {.key = "of", .type = ARG_INT, .lo = 1, .hi = 1e6, .meta = "M"},                       \
	    {.key = "to", .type = ARG_FILE, .meta = "FILE"},                                       \
	{                                                                                          \
		.key = "merge", .type = ARG_FILE, .nmin = 1, .nmax = DVA_MAX_VALS,                 \
		.group = "parts", .meta = "FILES"                                                  \
	}

static const dva_argspec sweep_mu_args[] = {
    {.key = "values",
     .type = ARG_LIST,
     .dim = "",
     .flags = ARG_POSITIONAL | ARG_REQUIRED,
     .meta = "VALUES"},
    {.key = "for", .type = ARG_WORD, .nmin = 1, .nmax = 8, .meta = "NAMES"},
    SWEEP_COMMON,
    {0},
};
static const dva_argspec sweep_n_args[] = {
    {.key = "values",
     .type = ARG_LIST,
     .dim = "",
     .flags = ARG_POSITIONAL | ARG_REQUIRED,
     .meta = "VALUES"},
    {.key = "total-mu",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = 10,
     .flags = ARG_EXCL_LO,
     .group = "budget",
     .meta = "MU"},
    {.key = "total-mass",
     .type = ARG_NUM,
     .dim = "kg",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .group = "budget",
     .meta = "KG"},
    {.key = "mode", .type = ARG_INT, .lo = 1, .hi = 1e9, .meta = "J"},
    {.key = "node", .type = ARG_INT, .lo = -1e18, .hi = 1e18, .meta = "ID"},
    SWEEP_COMMON,
    {0},
};
static const dva_argspec sweep_loc_args[] = {
    {.key = "path",
     .type = ARG_INT,
     .lo = -1e18,
     .hi = 1e18,
     .nmin = 2,
     .nmax = 2,
     .group = "where",
     .meta = "A B"},
    {.key = "steps", .type = ARG_INT, .lo = 1, .hi = 100000, .meta = "K"},
    {.key = "nodes", .type = ARG_LABELS, .group = "where", .meta = "LIST"},
    {.key = "for", .type = ARG_WORD, .meta = "NAME"},
    SWEEP_COMMON,
    {0},
};
static const dva_argspec sweep_map_args[] = {
    {.key = "for", .type = ARG_WORD, .meta = "NAME"},
    {.key = "nodes", .type = ARG_LABELS, .meta = "LIST"},
    {.key = "top", .type = ARG_INT, .lo = 1, .hi = 1e9, .meta = "K"},
    SWEEP_COMMON,
    {0},
};

#define SWEEP_HELP_TAIL                                                                            \
	"Each point is re-tuned (retune RULE: denhartog, hinf, h2, base, stability on the\n"       \
	"effective modal mass of the absorber's mode at its node; retune optimize: frequency\n"    \
	"and damping by the optimiser, objective peak by default; retune none). Columns: the\n"    \
	"value, the node and frequency of the (first) absorber, peak and mean of |H| over the\n"   \
	"band, reduction_pct = 100 (1 - peak / bare peak), outside_pct and outside_hz (the\n"      \
	"worst change outside the band against the bare structure's third-octave envelope,\n"      \
	"as optimize shows it), and comfort (6 a_ZP95^Wb) when a signal is loaded at the\n"        \
	"input. retune optimize keeps the out-of-band rule of optimize (outside PCT, default\n"    \
	"5%; outside free) at every point and names the points that cannot. Active absorbers "     \
	"that are not swept act at every\n"                                                        \
	"point unchanged. Every point's curve is kept for plot. Points run on two threads;\n"      \
	"the results do not depend on it.\n"                                                       \
	"part K of M to FILE: this run computes every M-th point from the K-th and writes\n"       \
	"their designs to FILE (one process or machine per part: GNU parallel, a Slurm job\n"      \
	"array); merge FILES (names or patterns, quoted) evaluates the designs of all the\n"       \
	"parts and gives the table, curves and map of one run. A part of another sweep\n"          \
	"(model, grids, points, absorbers or settings), a point twice or a missing one is\n"       \
	"refused."

const dva_cmd_entry cmd_sweep_mu_entry = {
    .name = "sweep mu",
    .summary = "sweep the total mass ratio of absorbers",
    .help = "VALUES: total mass ratios of the named absorbers (for NAMES, default all active),\n"
            "shared in proportion to their masses; mu is relative to the first absorber's mode\n"
            "(m = mu M_j with max |phi_j| = 1).\n" SWEEP_HELP_TAIL,
    .args = sweep_mu_args,
    .flags = CMD_NOJOURNAL | CMD_LONG | CMD_LINES,
    .exec = exec_sweep_mu,
};
const dva_cmd_entry cmd_sweep_n_entry = {
    .name = "sweep n",
    .summary = "sweep the number of absorbers at a fixed total mass",
    .help = "VALUES: numbers of absorbers on mode J, at its antinode (or node ID), sharing\n"
            "total-mu MU (default 0.05) or total-mass KG equally; retune optimize by "
            "default.\n"
            "On measured FRFs (load frf) node ID, not mode J: the peak its driving-point FRF\n"
            "shows in the band stands for the mode, total-mu relative to the effective mass\n"
            "read there (an estimate, said), the start Den Hartog's on it.\n" SWEEP_HELP_TAIL,
    .args = sweep_n_args,
    .flags = CMD_NOJOURNAL | CMD_LONG | CMD_LINES,
    .exec = exec_sweep_n,
};
const dva_cmd_entry cmd_sweep_location_entry = {
    .name = "sweep location",
    .summary = "move one absorber along a path or over a node list",
    .help = "path A B steps K: K+1 places from node A to node B (the nodes nearest to the\n"
            "points of the straight line; t = 0 .. 1), or nodes LIST. for NAME (default the\n"
            "first active absorber) keeps its mass and mode.\n" SWEEP_HELP_TAIL,
    .args = sweep_loc_args,
    .flags = CMD_NOJOURNAL | CMD_LONG | CMD_LINES,
    .exec = exec_sweep_location,
};
const dva_cmd_entry cmd_sweep_map_entry = {
    .name = "sweep map",
    .summary = "placement map: the best reduction for an absorber at every node",
    .help = "The absorber (for NAME) placed at every node (or nodes LIST) and re-tuned there;\n"
            "the table lists the best top K (default 20) places first.\n" SWEEP_HELP_TAIL,
    .args = sweep_map_args,
    .flags = CMD_NOJOURNAL | CMD_LONG | CMD_LINES,
    .exec = exec_sweep_map,
};
