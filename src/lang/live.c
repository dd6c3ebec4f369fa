/* The live curve and the live comfort estimate (see live.h): two response
 * plans, each with the inputs it was built for, rebuilt when those change. */
#include "live.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../core/plan.h"
#include "comfort-session.h"

struct dva_live {
	/* the curve over the session's grid */
	dva_plan *plan;
	const dva_model *model;
	unsigned long msig;
	dva_excitation x; /* the plan keeps a pointer to it */
	dva_grid grid;
	double *f;
	size_t nf;
	double complex *bare, *with;

	/* the comfort estimate: the PSD estimator over the comfort grid */
	dva_comfort_est est;
	int est_have;
	unsigned long est_sig, cmsig;
	dva_plan *cplan;
	dva_excitation cx;
	double *cf;
	double complex *cH; /* bare, then with */
	size_t cnf;

	/* the bare response of dva_session_curves: for this model (the cache is
	 * dropped whenever the session's model is set or replaced, so the pointer
	 * cannot name another model), excitation, solver and frequencies */
	const dva_model *bmodel;
	dva_excitation bx;
	dva_solver bsolver;
	double *bf;
	double complex *bH;
	size_t bnf;
};

unsigned long dva_fnv(unsigned long h, const void *p, size_t n)
{
	const unsigned char *b = p;
	for (size_t i = 0; i < n; i++)
		h = (h ^ b[i]) * 1099511628211UL;
	return h;
}

/* A model freed and another made at the same address must not reuse the
 * plan: the pointer and what describes the modes. */
static unsigned long model_sig(const dva_model *m)
{
	unsigned long h = DVA_FNV_SEED;
	h = dva_fnv(h, &m, sizeof m);
	h = dva_fnv(h, &m->nn, sizeof m->nn);
	h = dva_fnv(h, &m->nm, sizeof m->nm);
	h = dva_fnv(h, m->freq, m->nm * sizeof *m->freq);
	h = dva_fnv(h, m->mass, m->nm * sizeof *m->mass);
	h = dva_fnv(h, m->zeta, m->nm * sizeof *m->zeta);
	h = dva_fnv(h, m->source, strlen(m->source));
	return h;
}

static unsigned long signal_sig(const dva_signal *g)
{
	unsigned long h = DVA_FNV_SEED;
	h = dva_fnv(h, &g, sizeof g);
	h = dva_fnv(h, &g->n, sizeof g->n);
	h = dva_fnv(h, &g->rate, sizeof g->rate);
	h = dva_fnv(h, g->source, strlen(g->source));
	return h;
}

/* A plan grown as absorbers arrive (no candidates to start with). */
static dva_plan *live_plan(const dva_model *m, const dva_excitation *x, const double *f, size_t nf,
                           dva_err *e)
{
	dva_plan_spec ps = {.model = m, .x = x, .f_hz = f, .nf = nf};
	return dva_plan_new(&ps, e);
}

static void curve_drop(dva_live *l)
{
	dva_plan_free(l->plan);
	l->plan = NULL;
	l->model = NULL;
	free(l->f);
	free(l->bare);
	free(l->with);
	l->f = NULL;
	l->bare = l->with = NULL;
	l->nf = 0;
}

static void comfort_drop(dva_live *l)
{
	if (l->est_have)
		dva_psd_free(&l->est.psd);
	l->est_have = 0;
	l->est_sig = 0;
	dva_plan_free(l->cplan);
	l->cplan = NULL;
	free(l->cf);
	free(l->cH);
	l->cf = NULL;
	l->cH = NULL;
	l->cnf = 0;
}

static void bare_drop(dva_live *l)
{
	free(l->bf);
	free(l->bH);
	l->bf = NULL;
	l->bH = NULL;
	l->bnf = 0;
	l->bmodel = NULL;
}

void dva_live_free(dva_live *l)
{
	if (!l)
		return;
	curve_drop(l);
	comfort_drop(l);
	bare_drop(l);
	free(l);
}

void dva_live_drop(dva_session *s)
{
	if (s->live) {
		curve_drop(s->live);
		comfort_drop(s->live);
		bare_drop(s->live);
	}
}

int dva_live_bare_get(const dva_session *s, const dva_excitation *x, const double *f, size_t nf,
                      double complex *H)
{
	const dva_live *l = s->live;
	if (!l || !l->bH || !s->model || l->bmodel != s->model || l->bsolver != s->solver ||
	    l->bnf != nf || memcmp(&l->bx, x, sizeof *x) || memcmp(l->bf, f, nf * sizeof *f))
		return 0;
	memcpy(H, l->bH, nf * sizeof *H);
	return 1;
}

/* Up to a million frequencies are kept (32 MB with the grid); a larger grid
 * is computed each time rather than held twice. */
#define BARE_MAX 1000000

void dva_live_bare_put(const dva_session *s, const dva_excitation *x, const double *f, size_t nf,
                       const double complex *H)
{
	dva_live *l = s->live;
	if (!l)
		return;
	bare_drop(l);
	if (!s->model || nf == 0 || nf > BARE_MAX)
		return;
	l->bf = malloc(nf * sizeof *l->bf);
	l->bH = malloc(nf * sizeof *l->bH);
	if (!l->bf || !l->bH) {
		bare_drop(l);
		return;
	}
	memcpy(l->bf, f, nf * sizeof *f);
	memcpy(l->bH, H, nf * sizeof *H);
	l->bnf = nf;
	l->bx = *x;
	l->bsolver = s->solver;
	l->bmodel = s->model;
}

static dva_live *live_of(dva_session *s)
{
	if (!s->live)
		s->live = dva_live_new();
	return s->live;
}

dva_live *dva_live_new(void)
{
	return calloc(1, sizeof(dva_live));
}

static size_t active(const dva_session *s)
{
	size_t non = 0;
	for (size_t i = 0; i < s->na; i++)
		non += s->abs[i].on != 0;
	return non;
}

int dva_live_curves(dva_session *s, const double **f, size_t *nf, const double complex **bare,
                    const double complex **with, dva_err *e)
{
	dva_live *l = live_of(s);
	if (!l)
		return dva_err_set(e, "out of memory");
	if (!s->model) {
		curve_drop(l);
		return dva_err_set(e, "no model");
	}
	dva_excitation x;
	memset(&x, 0, sizeof x);
	if (dva_session_excitation(s, &x, e) < 0)
		return -1;
	unsigned long msig = model_sig(s->model);
	if (!l->plan || l->model != s->model || l->msig != msig || memcmp(&x, &l->x, sizeof x) ||
	    memcmp(&s->grid, &l->grid, sizeof s->grid)) {
		curve_drop(l);
		if (dva_session_freqs(s, &l->f, &l->nf, e) < 0)
			return -1;
		l->x = x;
		l->plan = live_plan(s->model, &l->x, l->f, l->nf, e);
		l->bare = malloc((l->nf ? l->nf : 1) * sizeof *l->bare);
		l->with = malloc((l->nf ? l->nf : 1) * sizeof *l->with);
		if (!l->plan || !l->bare || !l->with ||
		    dva_plan_eval(l->plan, NULL, 0, l->bare, e) < 0) {
			curve_drop(l);
			return -1;
		}
		l->model = s->model;
		l->msig = msig;
		l->grid = s->grid;
	}
	size_t non = active(s);
	if (non && dva_plan_eval(l->plan, s->abs, s->na, l->with, e) < 0)
		return -1;
	*f = l->f;
	*nf = l->nf;
	*bare = l->bare;
	*with = non ? l->with : NULL;
	return 0;
}

void dva_live_comfort(dva_session *s, double *bare, double *with)
{
	*bare = *with = NAN;
	dva_live *l = live_of(s);
	if (!l)
		return;
	const dva_signal *g = s->signal;
	if (!s->model || !g || g->at_output) {
		comfort_drop(l);
		return;
	}
	dva_err e;
	unsigned long gs = signal_sig(g), ms = model_sig(s->model) ^ gs;
	if (!l->est_have || l->est_sig != gs) {
		comfort_drop(l);
		if (dva_comfort_estimator(s, &l->est, &e) < 0)
			return;
		l->est_have = 1;
		l->est_sig = gs;
	}
	dva_excitation x;
	memset(&x, 0, sizeof x);
	if (dva_comfort_excitation(s, &x, &e) < 0)
		return;
	if (!l->cplan || l->cmsig != ms || memcmp(&x, &l->cx, sizeof x)) {
		dva_plan_free(l->cplan);
		l->cplan = NULL;
		free(l->cf);
		free(l->cH);
		l->cf = NULL;
		l->cH = NULL;
		if (dva_comfort_grid(s, &l->cf, &l->cnf, &e) < 0)
			return;
		l->cH = malloc(2 * l->cnf * sizeof *l->cH);
		if (!l->cH)
			return;
		l->cx = x;
		l->cplan = live_plan(s->model, &l->cx, l->cf, l->cnf, &e);
		if (!l->cplan || dva_plan_eval(l->cplan, NULL, 0, l->cH, &e) < 0) {
			dva_plan_free(l->cplan);
			l->cplan = NULL;
			return;
		}
		l->cmsig = ms;
	}
	double v;
	if (dva_comfort_objective(&l->est, l->cf, l->cH, l->cnf, &v, &e) == 0)
		*bare = v;
	if (active(s) && dva_plan_eval(l->cplan, s->abs, s->na, l->cH + l->cnf, &e) == 0 &&
	    dva_comfort_objective(&l->est, l->cf, l->cH + l->cnf, l->cnf, &v, &e) == 0)
		*with = v;
}
