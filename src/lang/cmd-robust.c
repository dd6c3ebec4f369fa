/* robust (what changes in service: the tolerances, kept by the session) and
 * robust check (the design's nominal, worst corner, sampled mean and
 * sensitivity); the scenarios and their plan for optimize ... robust.
 * Numerics in src/core/robust.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design.h"
#include "print.h"

/* The full load's added modal mass over each modal mass (nm, malloc'd), or
 * NULL in *dmrel when no mass is added. */
static int robust_dmrel(dva_ctx *c, double **dmrel)
{
	const dva_session *s = c->s;
	const dva_model *m = s->model;
	*dmrel = NULL;
	if (!s->rob.mass_on)
		return 0;
	double *d = calloc(m->nm ? m->nm : 1, sizeof *d);
	size_t *nodes = calloc(s->rob_mass_n ? s->rob_mass_n : 1, sizeof *nodes);
	if (!d || !nodes) {
		free(d), free(nodes);
		return dva_fail(c, NULL, "out of memory");
	}
	if (s->rob_mass_modal > 0)
		for (size_t j = 0; j < m->nm; j++)
			d[j] = s->rob_mass_modal;
	else {
		for (size_t i = 0; i < s->rob_mass_n; i++) {
			long n = dva_model_find(m, s->rob_mass_label[i]);
			if (n < 0) {
				free(d), free(nodes);
				return dva_fail(
				    c, NULL,
				    "robust: the added mass's node %ld is not in the model "
				    "(robust mass KG on NODES again)",
				    s->rob_mass_label[i]);
			}
			nodes[i] = (size_t)n;
		}
		dva_added_modal_mass(m, nodes, s->rob_mass_n, s->rob_mass, d);
	}
	free(nodes);
	*dmrel = d;
	return 0;
}

int dva_design_robust(dva_ctx *c, const dva_dgrid *g, int band, const size_t *cand, size_t nc,
                      size_t na, int mean, dva_scenario *extra, size_t nextra, dva_design_rob *r)
{
	dva_session *s = c->s;
	memset(r, 0, sizeof *r);
	if (!dva_robust_any(&s->rob))
		return dva_fail(c, "robust",
		                "no tolerance is set: robust dva-f PCT dva-zeta PCT, temp LO HI "
		                "temp-coef PCT, structure PCT, mass KG on NODES or modal-mass PCT");
	if (s->rob.struct_tol > 0 || s->rob.mass_on)
		if (dva_need_modes(c, "robust",
		                   "a changed structure (robust structure, mass, modal-mass)"))
			return -1;
	r->mean = mean;
	if (mean)
		r->samples = s->rob_samples, r->seed = s->rob_seed;
	if (mean ? dva_robust_samples(&s->rob, na, s->rob_samples, s->rob_seed, &r->sc, c->e)
	         : dva_robust_corners(&s->rob, na, &r->sc, &r->ns, &r->bounded, c->e))
		return dva_fail(c, "robust", "%s", c->e->msg);
	if (mean)
		r->ns = s->rob_samples + 1;
	r->full = dva_robust_full_count(&s->rob, na);
	double *dm = NULL, *sc = NULL, *ms = NULL;
	size_t nv = 0;
	if (robust_dmrel(c, &dm))
		goto fail;
	/* the extra scenarios' structures join the plan, numbered with the others */
	dva_scenario *all = malloc((r->ns + nextra) * sizeof *all);
	if (!all) {
		dva_fail(c, NULL, "out of memory");
		goto fail;
	}
	memcpy(all, r->sc, r->ns * sizeof *all);
	if (nextra)
		memcpy(all + r->ns, extra, nextra * sizeof *all);
	if (dva_robust_variants(all, r->ns + nextra, &s->rob, dm, s->model->nm, &sc, &ms, &nv,
	                        c->e)) {
		free(all);
		dva_fail(c, NULL, "%s", c->e->msg);
		goto fail;
	}
	memcpy(r->sc, all, r->ns * sizeof *all);
	if (nextra)
		memcpy(extra, all + r->ns, nextra * sizeof *all);
	free(all);
	/* every changed structure is a plan scenario: bound the plan's size */
	if ((double)nv * (double)nc * (double)(band ? g->nb : g->nf) > 4e6) {
		dva_fail(
		    c, "robust",
		    "%zu structures of the tolerances (samples of a changed structure) over %zu "
		    "candidates and %zu frequencies are too many for one plan: fewer samples "
		    "(robust samples N)",
		    nv, nc, band ? g->nb : g->nf);
		goto fail;
	}
	r->plan =
	    dva_design_plan_loaded(c, g, band, cand, nc, nv > 1 || sc[0] != 1 ? sc : NULL, ms, nv);
	free(dm), free(sc), free(ms);
	if (!r->plan)
		goto fail;
	return 0;
fail:
	free(dm), free(sc), free(ms);
	dva_design_rob_free(r);
	return -1;
}

void dva_design_rob_free(dva_design_rob *r)
{
	dva_plan_free(r->plan);
	free(r->sc);
	memset(r, 0, sizeof *r);
}

void dva_design_rob_describe(const dva_session *s, const dva_design_rob *r, char *buf, size_t len)
{
	if (r->mean)
		snprintf(buf, len, "mean of %zu samples, seed %lu", r->ns - 1, r->seed);
	else if (r->bounded)
		snprintf(
		    buf, len,
		    "worst of the nominal and %zu corners: %zu in all, bounded (corners %zu) to "
		    "the common and one-against-the-rest ones",
		    r->ns - 1, r->full,
		    s->rob.max_corners ? s->rob.max_corners : (size_t)DVA_ROBUST_CORNERS);
	else
		snprintf(buf, len, "worst of the nominal and all %zu corners", r->ns - 1);
}

/* ---------- robust ---------- */

static void robust_print(dva_session *s)
{
	const dva_robust *r = &s->rob;
	if (!dva_robust_any(r)) {
		dva_out(s, "robust: no tolerances (robust dva-f PCT dva-zeta PCT ...)\n");
		return;
	}
	dva_out(s, "robust: absorbers f +-%.4g %%, zeta +-%.4g %%", 100 * r->f_tol,
	        100 * r->zeta_tol);
	if (r->temp_on)
		dva_out(s, "; temperature %.4g .. %.4g C (tuned at %.4g C, f %+.4g %% per C)",
		        r->temp_lo, r->temp_hi, r->temp_ref, 100 * r->temp_coef);
	if (r->struct_tol > 0)
		dva_out(s, "; structure frequencies +-%.4g %%", 100 * r->struct_tol);
	if (s->rob_mass_modal > 0)
		dva_out(s, "; added mass up to %.4g %% of every modal mass",
		        100 * s->rob_mass_modal);
	else if (r->mass_on)
		dva_out(s, "; added mass up to %.4g kg on %zu nodes", s->rob_mass, s->rob_mass_n);
	dva_out(s, "; corners up to %zu, samples %zu seed %lu\n",
	        r->max_corners ? r->max_corners : (size_t)DVA_ROBUST_CORNERS, s->rob_samples,
	        s->rob_seed);
}

static int exec_robust(dva_ctx *c)
{
	dva_session *s = c->s;
	dva_robust r = s->rob;
	double mass = s->rob_mass, modal = s->rob_mass_modal;
	size_t nmass = s->rob_mass_n, samples = s->rob_samples;
	unsigned long seed = s->rob_seed;
	static long labels[DVA_ROBUST_MAXNODES];
	int any = 0;
	for (size_t i = 0; i < c->args->nv; i++)
		any |= c->args->v[i].present;
	if (!any) {
		robust_print(s);
		return 0;
	}
	if (dva_has(c, "none")) {
		memset(&r, 0, sizeof r);
		r.temp_ref = 20;
		mass = modal = 0, nmass = 0;
	}
	if (dva_has(c, "dva-f"))
		r.f_tol = dva_num(c, "dva-f", 0);
	if (dva_has(c, "dva-zeta"))
		r.zeta_tol = dva_num(c, "dva-zeta", 0);
	if (dva_has(c, "structure"))
		r.struct_tol = dva_num(c, "structure", 0);
	if (dva_has(c, "temp-ref"))
		r.temp_ref = dva_num(c, "temp-ref", 20);
	if (dva_has(c, "temp-coef"))
		r.temp_coef = dva_num(c, "temp-coef", 0);
	const dva_argval *t = dva_arg(c, "temp");
	if (t && t->present) {
		if (t->n == 1 && t->tok[0]->kind == TOK_WORD && !strcmp(t->tok[0]->text, "none")) {
			r.temp_on = 0;
		} else {
			if (t->n != 2 || t->tok[0]->kind != TOK_NUMBER ||
			    t->tok[1]->kind != TOK_NUMBER || t->tok[0]->unit[0] ||
			    t->tok[1]->unit[0] || !(t->tok[1]->value > t->tok[0]->value))
				return dva_fail(
				    c, "temp",
				    "temp expects LO HI in C (plain numbers) with HI above LO, "
				    "or none");
			r.temp_on = 1, r.temp_lo = t->tok[0]->value, r.temp_hi = t->tok[1]->value;
		}
	}
	if (r.temp_on && r.temp_coef == 0)
		return dva_fail(
		    c, "temp",
		    "a temperature range needs the absorbers' coefficient: temp-coef PCT "
		    "(their frequency's change per C, e.g. -0.3%%)");
	if (dva_has(c, "corners"))
		r.max_corners = (size_t)dva_num(c, "corners", DVA_ROBUST_CORNERS);
	if (dva_has(c, "samples"))
		samples = (size_t)dva_num(c, "samples", 64);
	if (dva_has(c, "seed"))
		seed = (unsigned long)dva_num(c, "seed", 1);
	if (dva_has(c, "modal-mass")) {
		modal = dva_num(c, "modal-mass", 0), mass = 0, nmass = 0;
		if (dva_has(c, "on"))
			return dva_fail(c, "on", "on NODES goes with mass KG, not modal-mass");
	}
	if (dva_has(c, "mass") != dva_has(c, "on"))
		return dva_fail(c, dva_has(c, "mass") ? "mass" : "on",
		                "the added mass needs both: mass KG on NODES");
	if (dva_has(c, "mass")) {
		if (dva_need_modes(c, "mass", "an added mass on nodes (its modal masses)"))
			return -1;
		if (dva_dof_rotation(s->model->dof))
			return dva_fail(
			    c, "mass",
			    "the model's shapes are rotations (%s): an added mass acts on a "
			    "translation",
			    dva_dof_name(s->model->dof));
		const dva_argval *on = dva_arg(c, "on");
		if (on->nlist > DVA_ROBUST_MAXNODES)
			return dva_fail(c, "on", "at most %d nodes", DVA_ROBUST_MAXNODES);
		for (size_t i = 0; i < on->nlist; i++) {
			size_t nd;
			if (dva_label_node(c, "on", on->list[i], &nd))
				return -1;
			labels[i] = s->model->nodes[nd].label;
		}
		mass = dva_num(c, "mass", 0), nmass = on->nlist, modal = 0;
	}
	r.mass_on = modal > 0 || (mass > 0 && nmass > 0);
	s->rob = r;
	s->rob_mass = mass, s->rob_mass_modal = modal, s->rob_samples = samples;
	s->rob_seed = seed;
	if (dva_has(c, "mass")) {
		s->rob_mass_n = nmass;
		memcpy(s->rob_mass_label, labels, nmass * sizeof *labels);
	} else if (!r.mass_on)
		s->rob_mass_n = 0;
	return 0;
}

static const dva_argspec robust_args[] = {
    {.key = "none", .type = ARG_FLAG},
    {.key = "dva-f", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 0.5, .meta = "PCT"},
    {.key = "dva-zeta", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 0.95, .meta = "PCT"},
    {.key = "temp", .type = ARG_WORD, .nmin = 1, .nmax = 2, .meta = "LO HI|none"},
    {.key = "temp-coef", .type = ARG_NUM, .dim = "", .lo = -0.05, .hi = 0.05, .meta = "PCT"},
    {.key = "temp-ref", .type = ARG_NUM, .dim = "", .lo = -273, .hi = 1000, .meta = "C"},
    {.key = "structure", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 0.5, .meta = "PCT"},
    {.key = "mass",
     .type = ARG_NUM,
     .dim = "kg",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .group = "load",
     .meta = "KG"},
    {.key = "on", .type = ARG_LABELS, .meta = "NODES"},
    {.key = "modal-mass",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = 10,
     .group = "load",
     .meta = "PCT"},
    {.key = "corners", .type = ARG_INT, .lo = 1, .hi = 4096, .meta = "N"},
    {.key = "samples", .type = ARG_INT, .lo = 1, .hi = 10000, .meta = "N"},
    {.key = "seed", .type = ARG_INT, .lo = 0, .hi = 4e9, .meta = "S"},
    {0},
};

const dva_cmd_entry cmd_robust_entry = {
    .name = "robust",
    .summary = "what changes in service: absorber tolerances, temperature, structure, added mass",
    .help = "Tolerances kept by the session; robust check and optimize ... robust use them.\n"
            "dva-f PCT, dva-zeta PCT: each absorber's natural frequency and damping ratio within\n"
            "+-PCT of its design, independently (manufacturing). temp LO HI with temp-coef PCT\n"
            "(the absorbers' frequency change per C, e.g. -0.3%) and temp-ref C (where they\n"
            "are tuned, default 20): every absorber's frequency x (1 + coef (T - ref)), T in LO\n"
            "..HI, the same for all. structure PCT: every modal frequency of the structure x\n"
            "(1 +- PCT). mass KG on NODES: up to KG added to the structure, spread equally over\n"
            "the nodes (passengers), or modal-mass PCT: every modal mass x up to (1 + PCT); the\n"
            "stiffness is kept, so mode j's frequency falls by sqrt(1 + dM_j/M_j), dM_j = sum\n"
            "m_i phi_j(i)^2 (first order: the mode shapes are kept). corners N (default 64):\n"
            "all combinations of the ends are taken up to N of them, beyond that the bounded\n"
            "set (see robust check). samples N (default 64) and seed S (default 1): the\n"
            "sampled mean, every value uniform over its range, the same for the same seed.\n"
            "robust none clears them; robust alone prints them.\n"
            "Example: robust dva-f 3% dva-zeta 20% temp -10 40 temp-coef -0.2%",
    .args = robust_args,
    .flags = CMD_DESIGN,
    .exec = exec_robust,
};

/* ---------- robust check ---------- */

static int exec_robust_check(dva_ctx *c)
{
	dva_session *s = c->s;
	dva_dgrid g;
	if (dva_dgrid_get(c, &g))
		return -1;
	int rc = -1;
	dva_objective obj;
	dva_design_objective(c, &obj);
	dva_absorber a[DVA_PLAN_MAXABS];
	const char *names[DVA_PLAN_MAXABS];
	size_t na = 0, cand[DVA_PLAN_MAXABS], nc = 0;
	for (size_t i = 0; i < s->na; i++) {
		if (!s->abs[i].on)
			continue;
		if (na == DVA_PLAN_MAXABS) {
			dva_dgrid_free(&g);
			return dva_fail(c, NULL, "at most %d absorbers", DVA_PLAN_MAXABS);
		}
		names[na] = s->abs[i].name;
		a[na++] = s->abs[i];
		size_t q = 0;
		while (q < nc && cand[q] != s->abs[i].node)
			q++;
		if (q == nc)
			cand[nc++] = s->abs[i].node;
	}
	if (!na) {
		dva_dgrid_free(&g);
		return dva_fail(c, NULL, "no active absorber to check (dva add, dva on)");
	}
	dva_design_rob cr, sr;
	memset(&sr, 0, sizeof sr);
	dva_scenario *ends = NULL;
	double *vc = NULL, *vs = NULL, *ve = NULL;
	size_t np = 0;
	if (dva_robust_ends(&s->rob, na, &ends, &np, c->e)) {
		dva_fail(c, NULL, "%s", c->e->msg);
		goto out0;
	}
	if (dva_design_robust(c, &g, 1, cand, nc, na, 0, ends, 2 * np, &cr))
		goto out0;
	if (dva_design_robust(c, &g, 1, cand, nc, na, 1, NULL, 0, &sr))
		goto out;
	vc = malloc(cr.ns * sizeof *vc), vs = malloc(sr.ns * sizeof *vs);
	ve = malloc((2 * np + 1) * sizeof *ve);
	if (!vc || !vs || !ve) {
		dva_fail(c, NULL, "out of memory");
		goto out;
	}
	if (np &&
	    dva_robust_values(cr.plan, &s->rob, ends, 2 * np, a, na, obj, NULL, NULL, ve, c->e)) {
		dva_fail(c, NULL, "%s", c->e->msg);
		goto out;
	}
	if (dva_robust_values(cr.plan, &s->rob, cr.sc, cr.ns, a, na, obj, NULL, NULL, vc, c->e) ||
	    dva_robust_values(sr.plan, &s->rob, sr.sc, sr.ns, a, na, obj, NULL, NULL, vs, c->e)) {
		dva_fail(c, NULL, "%s", c->e->msg);
		goto out;
	}
	double nom = vc[0];
	size_t wi = 0;
	for (size_t i = 1; i < cr.ns; i++)
		if (vc[i] > vc[wi])
			wi = i;
	double sum = 0, smax = -INFINITY, smin = INFINITY;
	for (size_t i = 1; i < sr.ns; i++)
		sum += vs[i], smax = fmax(smax, vs[i]), smin = fmin(smin, vs[i]);
	double smean = sum / (double)(sr.ns - 1);
	char title[320], desc[200], where[400];
	dva_design_rob_describe(s, &cr, desc, sizeof desc);
	snprintf(title, sizeof title, "robust check: %s over %.6g .. %.6g Hz (%s)",
	         dva_objective_name(obj), g.lo, g.hi, desc);
	static const char *const head[] = {"quantity", "value", "change_pct", "where"};
	dva_table *t = dva_table_new(title, 4, head);
	size_t row = dva_table_row(t);
	dva_table_set(t, row, 0, "nominal");
	dva_table_num(t, row, 1, nom);
	dva_table_set(t, row, 3, "as designed");
	row = dva_table_row(t);
	dva_scenario_name(&cr.sc[wi], &s->rob, na, names, where, sizeof where);
	dva_table_set(t, row, 0, "worst_corner");
	dva_table_num(t, row, 1, vc[wi]);
	dva_table_set(t, row, 2, "%+.2f", 100 * (vc[wi] / nom - 1));
	dva_table_set(t, row, 3, "%s", where);
	const char *q[] = {"sample_mean", "sample_min", "sample_max"};
	double qv[] = {smean, smin, smax};
	for (int k = 0; k < 3; k++) {
		row = dva_table_row(t);
		dva_table_set(t, row, 0, "%s", q[k]);
		dva_table_num(t, row, 1, qv[k]);
		dva_table_set(t, row, 2, "%+.2f", 100 * (qv[k] / nom - 1));
		if (k == 0)
			dva_table_set(t, row, 3, "%zu samples, seed %lu", sr.ns - 1, sr.seed);
	}
	dva_emit_table(s, t);
	dva_table_free(t);
	/* the sensitivity: one tolerance at a time */
	static const char *const h2[] = {
	    "parameter", "low", "high", "at_low", "at_high", "d_per_pct", "worst_change_pct"};
	dva_table *t2 = dva_table_new("sensitivity: one tolerance at a time, the others nominal "
	                              "(d_per_pct: change of the objective per 1 % of the "
	                              "parameter, per 1 C for the temperature)",
	                              7, h2);
	for (size_t i = 0; i < np; i++) {
		char pn[64];
		dva_robust_param_name(&s->rob, na, names, i, pn, sizeof pn);
		const dva_scenario *lo = &ends[2 * i], *hi = &ends[2 * i + 1];
		double plo, phi, scale = 100;
		const char *fmt = "%+.4g%%";
		if (!strcmp(pn, "temperature"))
			plo = lo->temp, phi = hi->temp, scale = 1, fmt = "%.4g C";
		else if (!strcmp(pn, "structure"))
			plo = lo->sfac - 1, phi = hi->sfac - 1;
		else if (!strcmp(pn, "load"))
			plo = lo->load, phi = hi->load;
		else {
			double l2 = 0, h2v = 0;
			for (size_t k = 0; k < na; k++)
				l2 += lo->fdev[k] + lo->zdev[k], h2v += hi->fdev[k] + hi->zdev[k];
			plo = l2, phi = h2v;
		}
		size_t r2 = dva_table_row(t2);
		dva_table_set(t2, r2, 0, "%s", pn);
		dva_table_set(t2, r2, 1, fmt, scale * plo);
		dva_table_set(t2, r2, 2, fmt, scale * phi);
		dva_table_num(t2, r2, 3, ve[2 * i]);
		dva_table_num(t2, r2, 4, ve[2 * i + 1]);
		dva_table_num(t2, r2, 5, (ve[2 * i + 1] - ve[2 * i]) / (scale * (phi - plo)));
		dva_table_set(t2, r2, 6, "%+.2f", 100 * (fmax(ve[2 * i], ve[2 * i + 1]) / nom - 1));
	}
	dva_emit_table(s, t2);
	dva_table_free(t2);
	rc = 0;
out:
	dva_design_rob_free(&sr);
	dva_design_rob_free(&cr);
out0:
	free(ends), free(vc), free(vs), free(ve);
	dva_dgrid_free(&g);
	return rc;
}

static const dva_argspec robust_check_args[] = {
    DVA_ARG_BAND,
    {.key = "objective", .type = ARG_CHOICE, .choices = "mean|peak|rms"},
    {0},
};

const dva_cmd_entry cmd_robust_check_entry = {
    .name = "robust check",
    .summary = "the design in service: nominal, worst corner, sampled mean, sensitivity",
    .help = "The active absorbers under the tolerances of robust, objective (default peak) over\n"
            "the band's grid as optimize computes it. worst_corner: the worst of the nominal and\n"
            "the corners (every tolerance at one of its ends: each absorber's f and zeta, the\n"
            "temperature's ends, the structure's, no load and the full load), named; all\n"
            "combinations when there are at most corners N (robust; default 64) of them, else\n"
            "the bounded set: the common corners (every absorber's f at the same end, every\n"
            "zeta at the same end) and the one-against-the-rest corners (one absorber's f at\n"
            "one end, all others' at the other, every zeta at its low end), each with every\n"
            "combination of the shared ends: (4 + 2 n) 2^g for n absorbers and g shared\n"
            "tolerances. sample_mean, _min, _max: over the seeded samples (robust samples N\n"
            "seed S). Then the sensitivity: each tolerance alone at its low and high end, and\n"
            "the slope between them per 1 % (per 1 C for the temperature).\n"
            "Example: robust check band 30 40 objective mean",
    .args = robust_check_args,
    .flags = CMD_NOJOURNAL | CMD_LONG,
    .exec = exec_robust_check,
};
