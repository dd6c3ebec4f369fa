/* Constraints a design has to keep: a design plan over the grid outside the
 * band and the limits there (guard.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "guard.h"

struct dva_guard {
	dva_plan *plan; /* over the frequencies outside the band; NULL when none */
	size_t nf, ns;
	double margin;
	double *f;    /* nf */
	double *lim2; /* ns * nf: ((1 + margin) env)^2 */
	double *env;  /* ns * nf: the bare envelope */
	/* the limits: the attachment receptances over the whole grid */
	double stroke_max, force_max;
	int motion;
	double *gw; /* nw PSD weights (the limits under a signal), or NULL */
	double duration;
	int rms;
	size_t nw;
	double *fw;     /* nw */
	dva_plan **att; /* nc plans, output at candidate c, or NULL without limits */
	size_t nc;
};

void dva_guard_free(dva_guard *g)
{
	if (!g)
		return;
	dva_plan_free(g->plan);
	if (g->att)
		for (size_t c = 0; c < g->nc; c++)
			dva_plan_free(g->att[c]);
	free(g->att), free(g->fw), free(g->gw);
	free(g->f), free(g->lim2), free(g->env);
	free(g);
}

size_t dva_guard_work(const dva_guard *g)
{
	size_t n = g->nf > g->nw ? g->nf : g->nw;
	return n ? n : 1;
}

/* One plan per candidate with its node as the output, receptance, over the
 * whole grid's positive frequencies fw (nw). */
static int make_att(dva_guard *g, const dva_guard_spec *s, const double *fw, size_t nw, dva_err *e)
{
	g->nc = s->nc, g->nw = nw, g->motion = s->x->motion;
	g->stroke_max = s->stroke_max, g->force_max = s->force_max;
	g->fw = dva_xcalloc(nw ? nw : 1, sizeof *g->fw, e);
	g->att = dva_xcalloc(s->nc, sizeof *g->att, e);
	if (!g->fw || !g->att)
		return -1;
	memcpy(g->fw, fw, nw * sizeof *fw);
	if (s->gw) {
		g->gw = dva_xcalloc(nw ? nw : 1, sizeof *g->gw, e);
		if (!g->gw)
			return -1;
		memcpy(g->gw, s->gw, nw * sizeof *g->gw);
		g->duration = s->duration, g->rms = s->rms;
	}
	for (size_t c = 0; c < s->nc; c++) {
		dva_excitation xa = *s->x;
		xa.out = s->cand[c];
		/* under a signal of input acceleration: the node's motion over the input's */
		xa.kind = s->gw ? DVA_TRANSMISSIBILITY : DVA_RECEPTANCE;
		dva_plan_spec ps = {.model = s->model,
		                    .x = &xa,
		                    .f_hz = fw,
		                    .nf = nw,
		                    .cand = s->cand,
		                    .nc = s->nc,
		                    .scale = s->scale,
		                    .ns = s->ns,
		                    .full_pairs = 0};
		g->att[c] = dva_plan_new(&ps, e);
		if (!g->att[c])
			return -1;
	}
	return 0;
}

double dva_guard_margin(const dva_guard *g)
{
	return g->margin;
}

dva_guard *dva_guard_new(const dva_guard_spec *s, dva_err *e)
{
	dva_guard *g = dva_xcalloc(1, sizeof *g, e);
	if (!g)
		return NULL;
	g->margin = s->margin;
	g->ns = s->ns ? s->ns : 1;
	double *a0 = dva_xcalloc(s->nf ? s->nf : 1, 2 * sizeof *a0, e);
	double complex *H = dva_xcalloc(s->nf ? s->nf : 1, sizeof *H, e);
	g->f = dva_xcalloc(s->nf ? s->nf : 1, sizeof *g->f, e);
	g->lim2 = dva_xcalloc(g->ns * (s->nf ? s->nf : 1), sizeof *g->lim2, e);
	g->env = dva_xcalloc(g->ns * (s->nf ? s->nf : 1), sizeof *g->env, e);
	dva_plan *whole = NULL;
	if (!a0 || !H || !g->f || !g->lim2 || !g->env)
		goto fail;
	/* the bare response over the whole grid (positive frequencies), scenario by
	 * scenario, for the envelope */
	size_t k0 = 0;
	while (k0 < s->nf && !(s->f_hz[k0] > 0))
		k0++;
	const double *fw = s->f_hz + k0;
	size_t nw = s->nf - k0;
	if ((s->stroke_max > 0 || s->force_max > 0) && make_att(g, s, fw, nw, e))
		goto fail;
	if (!isnan(s->margin))
		for (size_t i = 0; i < nw; i++)
			if (dva_harm_is_outside(fw[i], s->lo, s->hi))
				g->f[g->nf++] = fw[i];
	if (g->nf == 0) {
		free(a0), free(H);
		return g;
	}
	dva_plan_spec ws = {.model = s->model,
	                    .x = s->x,
	                    .f_hz = fw,
	                    .nf = nw,
	                    .cand = s->cand,
	                    .nc = s->nc,
	                    .scale = s->scale,
	                    .ns = s->ns,
	                    .full_pairs = -1};
	whole = dva_plan_new(&ws, e);
	if (!whole)
		goto fail;
	double *env = a0 + nw;
	for (size_t sc = 0; sc < g->ns; sc++) {
		if (dva_plan_response(whole, sc, NULL, 0, H)) {
			dva_err_set(e, "the bare response is singular");
			goto fail;
		}
		for (size_t i = 0; i < nw; i++)
			a0[i] = cabs(H[i]);
		dva_harm_envelope(fw, a0, nw, DVA_HARM_OCTAVES, env);
		size_t q = 0;
		for (size_t i = 0; i < nw; i++)
			if (dva_harm_is_outside(fw[i], s->lo, s->hi)) {
				double l = (1 + s->margin) * env[i];
				g->env[sc * g->nf + q] = env[i];
				g->lim2[sc * g->nf + q] = l * l;
				q++;
			}
	}
	dva_plan_free(whole);
	whole = NULL;
	dva_plan_spec os = ws;
	os.f_hz = g->f, os.nf = g->nf, os.full_pairs = 0;
	g->plan = dva_plan_new(&os, e);
	if (!g->plan)
		goto fail;
	free(a0), free(H);
	return g;
fail:
	dva_plan_free(whole);
	free(a0), free(H);
	dva_guard_free(g);
	return NULL;
}

/* The stroke and spring force of every absorber over the whole grid; the
 * worst of each relative to its limit into *viol, the use into u. */
static int limits_of(const dva_guard *g, const dva_absorber *d, size_t n, double complex *X,
                     double *viol, dva_guard_use *u)
{
	double vs = 0;
	for (size_t sc = 0; sc < dva_plan_ns(g->att[0]); sc++)
		for (size_t k = 0; k < n; k++) {
			if (!d[k].on)
				continue;
			size_t c = dva_plan_cand(g->att[0], d[k].node);
			if (c >= g->nc || dva_plan_response(g->att[c], sc, d, n, X))
				return -1;
			if (g->gw) {
				double r, pk;
				dva_spectral_stroke(g->fw, g->gw, g->nw, X, d[k].m, d[k].k, d[k].c,
				                    g->duration, &r, &pk);
				double st = g->rms ? r : pk, fo = d[k].k * st;
				if (g->stroke_max > 0 && st / g->stroke_max - 1 > vs)
					vs = st / g->stroke_max - 1;
				if (g->force_max > 0 && fo / g->force_max - 1 > vs)
					vs = fo / g->force_max - 1;
				if (u && st > u->stroke)
					u->stroke = st, u->stroke_hz = NAN, u->stroke_abs = k;
				if (u && fo > u->force)
					u->force = fo, u->force_hz = NAN, u->force_abs = k;
				continue;
			}
			for (size_t i = 0; i < g->nw; i++) {
				double w = 2 * 3.14159265358979323846 * g->fw[i], w2 = w * w;
				/* relative motion of the mass against its node: X w^2 m / (k - w^2
				 * m + i w c), per unit input acceleration for motion input */
				double complex den = d[k].k - w2 * d[k].m + I * w * d[k].c;
				double st = cabs(X[i]) * w2 * d[k].m / cabs(den);
				if (g->motion)
					st /= w2;
				double fo = d[k].k * st;
				if (g->stroke_max > 0 && st / g->stroke_max - 1 > vs)
					vs = st / g->stroke_max - 1;
				if (g->force_max > 0 && fo / g->force_max - 1 > vs)
					vs = fo / g->force_max - 1;
				if (u && st > u->stroke)
					u->stroke = st, u->stroke_hz = g->fw[i], u->stroke_abs = k;
				if (u && fo > u->force)
					u->force = fo, u->force_hz = g->fw[i], u->force_abs = k;
			}
		}
	*viol = vs;
	return 0;
}

double dva_guard_violation(const dva_guard *g, const dva_absorber *d, size_t n,
                           double complex *work, dva_guard_use *u)
{
	if (u) {
		memset(u, 0, sizeof *u);
		u->outside = (dva_harm){NAN, NAN, g->nf};
		u->stroke = u->force = 0;
	}
	double vl = 0;
	if (g->att && n && limits_of(g, d, n, work, &vl, u))
		return HUGE_VAL;
	if (!g->plan)
		return vl;
	double worst2 = 0, hw = -INFINITY;
	for (size_t sc = 0; sc < g->ns; sc++) {
		if (dva_plan_response(g->plan, sc, d, n, work))
			return HUGE_VAL;
		const double *l2 = g->lim2 + sc * g->nf;
		for (size_t i = 0; i < g->nf; i++) {
			double a2 =
			    creal(work[i]) * creal(work[i]) + cimag(work[i]) * cimag(work[i]);
			double q = a2 / l2[i];
			if (q > worst2)
				worst2 = q;
			if (u) {
				const double *env = g->env + sc * g->nf;
				double c =
				    env[i] > 0 ? sqrt(a2) / env[i] - 1 : (a2 > 0 ? INFINITY : 0);
				if (c > hw)
					hw = c, u->outside.f = g->f[i];
			}
		}
	}
	if (u)
		u->outside.change = hw;
	double v = sqrt(worst2) - 1;
	if (v < vl)
		v = vl;
	return v > 0 ? v : 0;
}

void dva_spectral_stroke(const double *f, const double *gw, size_t n, const double complex *T,
                         double m, double k, double c, double duration, double *rms, double *peak)
{
	double m0 = 0, m2 = 0;
	for (size_t i = 0; i < n; i++) {
		double w = 2 * 3.14159265358979323846 * f[i], w2 = w * w;
		double complex den = k - w2 * m + I * w * c;
		double a = cabs(T[i]) * m / cabs(den), s2 = a * a * gw[i];
		m0 += s2, m2 += w2 * s2;
	}
	*rms = sqrt(m0);
	double nu = m0 > 0 ? sqrt(m2 / m0) / (2 * 3.14159265358979323846) : 0;
	double q = nu * duration > 1 ? sqrt(2 * log(nu * duration)) : 0;
	double pf = q > 0 ? q + 0.5772 / q : 1;
	*peak = *rms * (pf > 1 ? pf : 1);
}
