/* The steps the design commands (cmd-design.c: contrib, targets, optimize;
 * cmd-sweep.c: the sweeps) share: the frequency grid and band, the plans
 * over it, the absorbers they act on and the comfort objective. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design.h"
#include "need.h"
#include "print.h"

void dva_dgrid_free(dva_dgrid *g)
{
	free(g->f);
	free(g->fb);
}

int dva_dgrid_get(dva_ctx *c, dva_dgrid *g)
{
	memset(g, 0, sizeof *g);
	if (dva_need_model(c))
		return -1;
	if (dva_session_excitation(c->s, &g->x, c->e) ||
	    dva_session_freqs(c->s, &g->f, &g->nf, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	/* per frequency: the grid, its band part, a response and its plan */
	if (dva_need(c->s, c->e, 56.0 * (double)g->nf, "%zu points", g->nf)) {
		dva_dgrid_free(g);
		return dva_fail(c, NULL, "%s", c->e->msg);
	}
	dva_session_band(c->s, g->f, g->nf, &g->lo, &g->hi);
	const dva_argval *b = dva_arg(c, "band");
	if (b) {
		if (!(b->num[1] > b->num[0])) {
			dva_dgrid_free(g);
			return dva_fail(c, "band", "HI must be above LO");
		}
		g->lo = b->num[0], g->hi = b->num[1];
	}
	g->fb = malloc(g->nf * sizeof *g->fb);
	if (!g->fb) {
		dva_dgrid_free(g);
		return dva_fail(c, NULL, "out of memory");
	}
	for (size_t i = 0; i < g->nf; i++)
		if (g->f[i] >= g->lo * (1 - 1e-12) && g->f[i] <= g->hi * (1 + 1e-12) && g->f[i] > 0)
			g->fb[g->nb++] = g->f[i];
	if (g->nb < 2) {
		dva_dgrid_free(g);
		return dva_fail(c, "band",
		                "fewer than two grid frequencies in the band %g .. %g Hz", g->lo,
		                g->hi);
	}
	return 0;
}

dva_plan *dva_design_plan(dva_ctx *c, const dva_dgrid *g, int band, const size_t *cand, size_t nc,
                          const double *sc, size_t ns)
{
	return dva_design_plan_loaded(c, g, band, cand, nc, sc, NULL, ns);
}

dva_plan *dva_design_plan_loaded(dva_ctx *c, const dva_dgrid *g, int band, const size_t *cand,
                                 size_t nc, const double *sc, const double *ms, size_t ns)
{
	dva_plan_spec ps = {.model = c->s->model,
	                    .x = &g->x,
	                    .f_hz = band ? g->fb : g->f,
	                    .nf = band ? g->nb : g->nf,
	                    .cand = cand,
	                    .nc = nc,
	                    .scale = sc,
	                    .ns = ns,
	                    .mass_scale = ms};
	const double *fz = ps.f_hz;
	size_t k = 0;
	/* the whole grid may start at 0 Hz: plans need positive frequencies */
	while (k < ps.nf && !(fz[k] > 0))
		k++;
	ps.f_hz += k, ps.nf -= k;
	char scen[64] = "";
	if (sc && ns > 1)
		snprintf(scen, sizeof scen, " x %zu scenarios", ns);
	if (dva_need(c->s, c->e, dva_plan_bytes(&ps),
	             "%zu frequencies x %zu candidate nodes x %zu modes%s", ps.nf, nc,
	             c->s->model->nm, scen)) {
		dva_fail(c, NULL, "%s", c->e->msg);
		return NULL;
	}
	dva_plan *p = dva_plan_new(&ps, c->e);
	if (!p)
		dva_fail(c, NULL, "%s", c->e->msg);
	return p;
}

int dva_design_outside(dva_ctx *c, const char *key, double *margin)
{
	*margin = DVA_OUTSIDE_DEFAULT;
	const dva_argval *v = dva_arg(c, key);
	if (!v || !v->present)
		return 0;
	const dva_token *t = v->tok[0];
	if (t->kind == TOK_WORD && !strcmp(t->text, "free")) {
		*margin = NAN;
		return 0;
	}
	double x;
	char unit[16];
	if (dva_parse_number(t->text, &x, unit, sizeof unit) == 0 &&
	    (!unit[0] || !strcmp(unit, "%"))) {
		if (x >= 0 && x <= 10) {
			*margin = x;
			return 0;
		}
	}
	return dva_fail(c, key,
	                "%s expects a rise allowed over the bare structure (5%%, 0.05, 0) or free, "
	                "not '%s'",
	                key, t->text);
}

int dva_signal_weights(const dva_session *s, const double *f, size_t n, double **gw,
                       double *duration, dva_err *e)
{
	const dva_signal *sg = s->signal;
	*gw = NULL;
	if (!sg || sg->at_output)
		return dva_err_set(e,
		                   "the limits under the signal need a signal at the input (load "
		                   "signal FILE at input, signal synth), or limit under unit");
	dva_comfort_est est;
	if (dva_comfort_estimator(s, &est, e))
		return -1;
	double *w = calloc(n ? n : 1, sizeof *w);
	if (!w) {
		dva_psd_free(&est.psd);
		return dva_err_set(e, "out of memory");
	}
	for (size_t i = 0; i < n; i++) {
		double S = dva_psd_at(&est.psd, f[i]);
		double lo = i ? f[i - 1] : f[i], hi = i + 1 < n ? f[i + 1] : f[i];
		w[i] = S * (hi - lo) / 2;
	}
	dva_psd_free(&est.psd);
	*gw = w, *duration = (double)sg->n / sg->rate;
	return 0;
}

int dva_design_signal_weights(dva_ctx *c, const char *key, const double *f, size_t n, double **gw,
                              double *duration)
{
	if (dva_signal_weights(c->s, f, n, gw, duration, c->e))
		return dva_fail(c, key, "%s", c->e->msg);
	return 0;
}

dva_guard *dva_design_guard(dva_ctx *c, const dva_dgrid *g, double margin, const size_t *cand,
                            size_t nc, const double *sc, size_t ns)
{
	dva_guard_spec gs = {.model = c->s->model,
	                     .x = &g->x,
	                     .f_hz = g->f,
	                     .nf = g->nf,
	                     .lo = g->lo,
	                     .hi = g->hi,
	                     .margin = margin,
	                     .stroke_max = c->s->limit_stroke,
	                     .force_max = c->s->limit_force,
	                     .cand = cand,
	                     .nc = nc,
	                     .scale = sc,
	                     .ns = ns};
	double *gw = NULL;
	int limits = c->s->limit_stroke > 0 || c->s->limit_force > 0;
	if (limits && c->s->limit_under) {
		size_t k0 = 0;
		while (k0 < g->nf && !(g->f[k0] > 0))
			k0++;
		if (dva_design_signal_weights(c, NULL, g->f + k0, g->nf - k0, &gw, &gs.duration))
			return NULL;
		gs.gw = gw, gs.rms = c->s->limit_under == 2;
	}
	dva_guard *gd = dva_guard_new(&gs, c->e);
	free(gw);
	if (!gd)
		dva_fail(c, NULL, "%s", c->e->msg);
	return gd;
}

/* One limit's use under the signal: its largest value, the share of the limit. */
static void signal_limit_line(dva_ctx *c, const char *name, const char *what, double use,
                              double limit, const char *unit)
{
	dva_out(c->s, "%s under the signal (%s): at most %.4g %s, %.1f %% of the limit %.4g %s%s\n",
	        name, what, use, unit, 100 * use / limit, limit, unit,
	        use > limit * (1 + 1e-9) ? ": broken" : "");
}

void dva_design_report_limits(dva_ctx *c, const dva_opt_result *r)
{
	const dva_session *s = c->s;
	if (s->limit_under && (s->limit_stroke > 0 || s->limit_force > 0)) {
		const char *what = s->limit_under == 2 ? "rms" : "expected peak";
		if (s->limit_stroke > 0)
			signal_limit_line(c, "stroke", what, r->use.stroke, s->limit_stroke, "m");
		if (s->limit_force > 0)
			signal_limit_line(c, "spring force", what, r->use.force, s->limit_force,
			                  "N");
		return;
	}
	if (s->limit_stroke > 0)
		dva_out(c->s, "stroke: at most %.4g m at %.6g Hz, %.1f %% of the limit %.4g m%s\n",
		        r->use.stroke, r->use.stroke_hz, 100 * r->use.stroke / s->limit_stroke,
		        s->limit_stroke,
		        r->use.stroke > s->limit_stroke * (1 + 1e-9) ? ": broken" : "");
	if (s->limit_force > 0)
		dva_out(c->s,
		        "spring force: at most %.4g N at %.6g Hz, %.1f %% of the limit %.4g N%s\n",
		        r->use.force, r->use.force_hz, 100 * r->use.force / s->limit_force,
		        s->limit_force,
		        r->use.force > s->limit_force * (1 + 1e-9) ? ": broken" : "");
}

void dva_design_report_outside(dva_ctx *c, const dva_dgrid *g, double margin,
                               const dva_opt_result *r)
{
	int limits = c->s->limit_stroke > 0 || c->s->limit_force > 0;
	if (!isnan(margin) && r->outside.n && !isnan(r->outside.change)) {
		char b[96];
		dva_fmt_harm(&r->outside, b, sizeof b);
		dva_out(c->s,
		        "outside %.6g .. %.6g Hz: worst %s against the bare (1/3-octave envelope; "
		        "limit %+.4g %%%s)\n",
		        g->lo, g->hi, b, 100 * margin,
		        r->outside.change > margin + 1e-9 ? ": broken" : "");
	}
	dva_design_report_limits(c, r);
	if (r->feasible)
		return;
	if (isnan(margin))
		dva_out(c->s, "no design found keeps the limits: this is the least-bad one\n");
	else
		dva_out(
		    c->s,
		    "no design found keeps the response outside the band within %+.4g %% of the "
		    "bare structure's%s: this is the least-bad one (a larger margin: outside PCT; "
		    "no rule: outside free)\n",
		    100 * margin, limits ? " and the limits" : "");
}

int dva_design_comfort_init(dva_ctx *c, dva_design_comfort *k)
{
	memset(k, 0, sizeof *k);
	const dva_signal *g = c->s->signal;
	if (!g || g->at_output)
		return dva_fail(c, "objective",
		                "objective comfort needs a signal loaded at the input (load signal "
		                "FILE at input)");
	if (dva_comfort_estimator(c->s, &k->est, c->e))
		return dva_fail(c, "objective", "%s", c->e->msg);
	const dva_frf *r = c->s->model ? c->s->model->frf : NULL;
	if (r)
		dva_out(
		    c->s,
		    "note: objective comfort on measured FRFs: the estimate integrates over the "
		    "FRFs' lines, %.6g .. %.6g Hz; the input outside them is left out\n",
		    r->f[0], r->f[r->nf - 1]);
	k->have = 1;
	return 0;
}

void dva_design_comfort_free(dva_design_comfort *k)
{
	if (k->have)
		dva_psd_free(&k->est.psd);
}

/* The index 6 a_ZP95^Wb for a design (NaN on failure). */
double dva_design_comfort_of(dva_session *s, const dva_tuning *a, size_t n, const dva_absorber *fx,
                             size_t nfx)
{
	dva_absorber ab[DVA_PLAN_MAXABS];
	memset(ab, 0, sizeof ab);
	for (size_t k = 0; k < n; k++)
		ab[k] = dva_tuning_absorber(&a[k]);
	for (size_t k = 0; k < nfx; k++)
		ab[n + k] = fx[k];
	double v;
	dva_err e;
	if (dva_comfort_predict(s, ab, n + nfx, &v, &e))
		return NAN;
	return v;
}

int dva_design_cancel(void *data)
{
	return dva_interrupted(data);
}

/* Absorbers named by the positional list ("all" or names); fills idx. */
int dva_design_pick(dva_ctx *c, const char *key, size_t *idx, size_t *n)
{
	const dva_argval *v = dva_arg(c, key);
	*n = 0;
	if (!v || !v->present || (v->n == 1 && strcmp(v->str[0], "all") == 0)) {
		for (size_t i = 0; i < c->s->na; i++)
			if (c->s->abs[i].on && *n < DVA_PLAN_MAXABS)
				idx[(*n)++] = i;
		if (!*n)
			return dva_fail(c, key, "no active absorbers");
		return 0;
	}
	for (int q = 0; q < v->n; q++) {
		/* a word may hold a comma list */
		char buf[256];
		snprintf(buf, sizeof buf, "%s", v->str[q]);
		for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
			long k = dva_session_find_abs(c->s, tok);
			if (k < 0)
				return dva_fail(c, key, "no absorber named '%s'", tok);
			if (*n >= DVA_PLAN_MAXABS)
				return dva_fail(c, key, "at most %d absorbers", DVA_PLAN_MAXABS);
			idx[(*n)++] = (size_t)k;
		}
	}
	return 0;
}
/* The active absorbers not in idx act as fixed ones: their nodes are appended
 * to the candidates (after the first keep entries, which stay as they are). */
int dva_design_fixed(dva_ctx *c, const size_t *idx, size_t n, size_t **cand, size_t *nc,
                     dva_absorber *fixed, size_t *nfixed, size_t room)
{
	const dva_session *s = c->s;
	*nfixed = 0;
	for (size_t i = 0; i < s->na; i++) {
		int in = 0;
		for (size_t k = 0; k < n; k++)
			in |= idx[k] == i;
		if (in || !s->abs[i].on)
			continue;
		if (*nfixed >= room)
			return dva_fail(c, NULL, "at most %d absorbers in all", DVA_PLAN_MAXABS);
		size_t q = 0;
		while (q < *nc && (*cand)[q] != s->abs[i].node)
			q++;
		if (q == *nc) {
			size_t *nw = realloc(*cand, (*nc + 1) * sizeof *nw);
			if (!nw)
				return dva_fail(c, NULL, "out of memory");
			*cand = nw;
			nw[(*nc)++] = s->abs[i].node;
		}
		fixed[(*nfixed)++] = s->abs[i];
	}
	return 0;
}

int dva_design_objective(dva_ctx *c, dva_objective *o)
{
	const char *w = dva_str(c, "objective", "peak");
	*o = !strcmp(w, "mean")      ? DVA_OBJ_MEAN
	     : !strcmp(w, "rms")     ? DVA_OBJ_RMS
	     : !strcmp(w, "comfort") ? DVA_OBJ_COMFORT
	                             : DVA_OBJ_PEAK;
	return 0;
}