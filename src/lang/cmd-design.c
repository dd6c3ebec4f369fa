/* Design commands: contrib (modal contributions at a frequency), targets (the
 * peaks of the band and the modes behind them) and optimize (NLopt over the
 * absorbers' frequency, damping, mass and node, optionally robust to
 * mistuning). The sweeps are in cmd-sweep.c, the steps both share in
 * design.c; numerics in src/core: contrib.h, plan.h, optimize.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../core/contrib.h"
#include "../core/peaks.h"
#include "design.h"
#include "print.h"

/* ---------- contrib ---------- */

static int exec_contrib(dva_ctx *c)
{
	if (dva_need_modes(c, NULL, "the modal contributions"))
		return -1;
	dva_excitation x;
	if (dva_session_excitation(c->s, &x, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	const dva_model *m = c->s->model;
	double f = dva_num(c, "at", 0);
	size_t top = dva_has(c, "top") ? (size_t)dva_num(c, "top", 10) : m->nm;
	size_t non = 0;
	for (size_t i = 0; i < c->s->na; i++)
		non += c->s->abs[i].on != 0;
	dva_contrib *b = calloc(m->nm, sizeof *b), *d = calloc(m->nm, sizeof *d);
	double complex Tb, Td;
	if (!b || !d) {
		free(b), free(d);
		return dva_fail(c, NULL, "out of memory");
	}
	if (dva_contrib_at(m, NULL, 0, &x, f, b, &Tb, c->e) ||
	    (non && dva_contrib_at(m, c->s->abs, c->s->na, &x, f, d, &Td, c->e))) {
		free(b), free(d);
		return dva_fail(c, "at", "%s", c->e->msg);
	}
	static const char *const head[] = {"mode",          "freq_hz",        "signed_pct",
	                                   "magnitude_pct", "dva_signed_pct", "dva_magnitude_pct"};
	char title[200];
	snprintf(title, sizeof title, "modal contributions at %.6g Hz (|H| bare %.6g%s%.6g)", f,
	         cabs(Tb), non ? ", with absorbers " : "", non ? cabs(Td) : 0.0);
	if (!non)
		snprintf(title, sizeof title, "modal contributions at %.6g Hz (|H| %.6g)", f,
		         cabs(Tb));
	dva_table *t = dva_table_new(title, non ? 6 : 4, head);
	/* top K: the K largest by magnitude, still listed by signed share */
	double cut = -1;
	if (top < m->nm) {
		double *mag = malloc(m->nm * sizeof *mag);
		for (size_t i = 0; i < m->nm; i++)
			mag[i] = b[i].mag_share;
		for (size_t i = 1; i < m->nm; i++)
			for (size_t q = i; q > 0 && mag[q] > mag[q - 1]; q--) {
				double tmp = mag[q];
				mag[q] = mag[q - 1], mag[q - 1] = tmp;
			}
		cut = mag[top - 1];
		free(mag);
	}
	for (size_t i = 0, shown = 0; i < m->nm && shown < top; i++) {
		if (b[i].mag_share < cut)
			continue;
		shown++;
		size_t r = dva_table_row(t);
		dva_table_set(t, r, 0, "%zu", b[i].mode + 1);
		dva_table_num(t, r, 1, m->freq[b[i].mode]);
		dva_table_set(t, r, 2, "%.2f", 100 * b[i].signed_share);
		dva_table_set(t, r, 3, "%.2f", 100 * b[i].mag_share);
		if (non)
			for (size_t q = 0; q < m->nm; q++)
				if (d[q].mode == b[i].mode) {
					dva_table_set(t, r, 4, "%.2f", 100 * d[q].signed_share);
					dva_table_set(t, r, 5, "%.2f", 100 * d[q].mag_share);
				}
	}
	dva_emit_table(c->s, t);
	dva_table_free(t);
	free(b), free(d);
	return 0;
}

static const dva_argspec contrib_args[] = {
    {.key = "at",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "F"},
    {.key = "top", .type = ARG_INT, .lo = 1, .hi = 1e9, .meta = "K"},
    {0},
};

const dva_cmd_entry cmd_contrib_entry = {
    .name = "contrib",
    .summary = "modal contributions to the output at a frequency (paper Eq. 13)",
    .help = "Each mode's contribution c_j = phi_j(o) U_j to the response at the output at F,\n"
            "sorted by its signed share: signed_pct = 100 Re(c_j conj(H)) / |H|^2 (in phase\n"
            "with the total positive, out of phase negative; the column sums to 100),\n"
            "magnitude_pct = 100 |c_j| / sum |c_k|. With active absorbers two more columns\n"
            "give the same for the coupled system's modal coordinates (Eq. 5-8). top K\n"
            "shows the K modes of largest magnitude (still sorted by signed share).\nExample: "
            "contrib at 33.6Hz top 5",
    .args = contrib_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_contrib,
};

/* ---------- targets ---------- */

typedef struct evalctx {
	const dva_session *s;
	const dva_excitation *x;
} evalctx;

static int eval_bare(void *data, double f, double complex *H, dva_err *e)
{
	const evalctx *k = data;
	return dva_response_at(k->s->model, NULL, 0, k->x, k->s->solver, f, H, e);
}

static int exec_targets(dva_ctx *c)
{
	if (dva_need_modes(c, NULL, "naming the modes behind each peak"))
		return -1;
	dva_dgrid g;
	if (dva_dgrid_get(c, &g))
		return -1;
	const dva_model *m = c->s->model;
	double complex *H = malloc(g.nf * sizeof *H);
	dva_contrib *ct = calloc(m->nm, sizeof *ct);
	dva_peak *pk = NULL;
	size_t np = 0;
	evalctx ev = {c->s, &g.x};
	if (!H || !ct || dva_session_response(c->s, NULL, 0, &g.x, g.f, g.nf, H, 0, 1, c->e) ||
	    dva_peaks_find(g.f, H, g.nf, g.lo, g.hi, eval_bare, &ev, &pk, &np, c->e)) {
		free(H), free(ct), free(pk), dva_dgrid_free(&g);
		return dva_fail(c, NULL, "%s", c->e->msg);
	}
	static const char *const head[] = {"peak_hz", "abs", "dominant_modes", "suggested_n"};
	char title[160];
	snprintf(title, sizeof title,
	         "target modes of the peaks in %.6g .. %.6g Hz (dominant: signed share >= 20%%)",
	         g.lo, g.hi);
	dva_table *t = dva_table_new(title, 4, head);
	for (size_t i = 0; i < np; i++) {
		if (dva_contrib_at(m, NULL, 0, &g.x, pk[i].f, ct, NULL, c->e))
			continue;
		char modes[256] = "";
		size_t nd = 0, len = 0;
		for (size_t q = 0; q < m->nm && nd < 6; q++) {
			if (ct[q].signed_share < 0.2)
				break;
			len += (size_t)snprintf(modes + len, sizeof modes - len,
			                        "%s%zu (%.4g Hz, %.1f%%)", nd ? ", " : "",
			                        ct[q].mode + 1, m->freq[ct[q].mode],
			                        100 * ct[q].signed_share);
			nd++;
			if (len >= sizeof modes)
				break;
		}
		size_t r = dva_table_row(t);
		dva_table_num(t, r, 0, pk[i].f);
		dva_table_num(t, r, 1, pk[i].abs);
		dva_table_set(t, r, 2, "%s", nd ? modes : "(none above 20%)");
		/* one mode: one absorber; several: two per mode, which spreads the
		 * absorbers over the band (the paper found 4 enough for 2 modes) */
		dva_table_set(t, r, 3, "%zu", nd <= 1 ? (size_t)1 : 2 * nd);
	}
	dva_emit_table(c->s, t);
	if (!np)
		dva_out(c->s, "no resonance peak in the band\n");
	dva_table_free(t);
	free(H), free(ct), free(pk), dva_dgrid_free(&g);
	return 0;
}

static const dva_argspec targets_args[] = {
    DVA_ARG_BAND,
    {0},
};

const dva_cmd_entry cmd_targets_entry = {
    .name = "targets",
    .summary = "the peaks in the band, the modes behind each and a suggested number of absorbers",
    .help = "For every resonance peak of the bare structure in the band: the modes whose signed\n"
            "contribution there (see contrib) is at least 20 %, and a suggested number of\n"
            "absorbers: 1 when one mode dominates, otherwise two per dominant mode.",
    .args = targets_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_targets,
};

/* ---------- optimize ---------- */
static int parse_vary(dva_ctx *c, int *vf, int *vz, int *vm, int *vn)
{
	*vf = *vz = 1, *vm = *vn = 0;
	const char *v = dva_str(c, "vary", NULL);
	if (!v)
		return 0;
	*vf = *vz = 0;
	char buf[128];
	snprintf(buf, sizeof buf, "%s", v);
	for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
		if (!strcmp(tok, "freq"))
			*vf = 1;
		else if (!strcmp(tok, "zeta"))
			*vz = 1;
		else if (!strcmp(tok, "mass"))
			*vm = 1;
		else if (!strcmp(tok, "node"))
			*vn = 1;
		else
			return dva_fail(c, "vary", "unknown variable '%s' (freq, zeta, mass, node)",
			                tok);
	}
	return 0;
}

/* Candidate nodes for vary node: every node, those within a radius of each
 * absorber, or (default) the 8 nodes of largest |phi_j| of every mode in the
 * band and the absorbers' own nodes. */
static int candidates(dva_ctx *c, const dva_dgrid *g, const size_t *idx, size_t n, int vary_node,
                      size_t **cand, size_t *nc)
{
	const dva_model *m = c->s->model;
	unsigned char *use = calloc(m->nn, 1);
	if (!use)
		return dva_fail(c, NULL, "out of memory");
	for (size_t k = 0; k < n; k++)
		use[c->s->abs[idx[k]].node] = 1;
	const char *mode = dva_str(c, "candidates", "antinodes");
	if (vary_node) {
		if (!strcmp(mode, "all")) {
			memset(use, 1, m->nn);
		} else if (dva_has(c, "radius")) {
			double r = dva_num(c, "radius", 0);
			for (size_t k = 0; k < n; k++) {
				const dva_node *a = &m->nodes[c->s->abs[idx[k]].node];
				for (size_t i = 0; i < m->nn; i++) {
					double dx = m->nodes[i].x - a->x, dy = m->nodes[i].y - a->y,
					       dz = m->nodes[i].z - a->z;
					if (dx * dx + dy * dy + dz * dz <= r * r)
						use[i] = 1;
				}
			}
		} else {
			for (size_t j = 0; j < m->nm; j++) {
				if (m->freq[j] < g->lo * 0.9 || m->freq[j] > g->hi * 1.1)
					continue;
				for (int t = 0; t < 8; t++) {
					size_t best = (size_t)-1;
					for (size_t i = 0; i < m->nn; i++)
						if (use[i] != 2 && use[i] != 3 &&
						    (best == (size_t)-1 ||
						     fabs(dva_model_phi(m, i, j)) >
						         fabs(dva_model_phi(m, best, j))))
							if (!(use[i] & 2))
								best = i;
					if (best == (size_t)-1)
						break;
					use[best] |= 2; /* taken for this mode */
				}
				for (size_t i = 0; i < m->nn; i++)
					if (use[i] & 2)
						use[i] = 1 | 4;
			}
		}
	}
	*nc = 0;
	for (size_t i = 0; i < m->nn; i++)
		*nc += use[i] != 0;
	*cand = malloc(*nc * sizeof **cand);
	if (!*cand) {
		free(use);
		return dva_fail(c, NULL, "out of memory");
	}
	*nc = 0;
	for (size_t i = 0; i < m->nn; i++)
		if (use[i])
			(*cand)[(*nc)++] = i;
	free(use);
	return 0;
}

/* The comfort area's fast PSD estimate as the optimiser's objective. */
static double comfort_fn(void *data, const double *f, const double complex *H, size_t nf)
{
	dva_design_comfort *k = data;
	double v;
	dva_err e;
	if (dva_comfort_objective(&k->est, f, H, nf, &v, &e))
		return NAN;
	return v;
}

static void progress_opt(void *data, double frac, double best)
{
	dva_session *s = data;
	(void)best;
	if (s->fe && s->fe->progress)
		s->fe->progress(s->fe, "optimize", frac);
}

/* Without the rule (outside free) the harm outside the band is still shown. */
static void report_outside_free(dva_ctx *c, const dva_dgrid *g)
{
	double *f = NULL;
	double complex *H0 = NULL, *H = NULL;
	size_t nf = 0;
	if (dva_session_curves(c->s, &f, &nf, &H0, &H, c->e) == 0)
		dva_report_harm(c->s, f, H0, H, nf, g->lo, g->hi);
	free(f), free(H0), free(H);
}

/* robust worst | mean (the session's tolerances) | PCT (every modal frequency
 * x 1-PCT, 1, 1+PCT) */
static int robust_mode(dva_ctx *c, int *mode, double *pct)
{
	const dva_argval *v = dva_arg(c, "robust");
	*mode = 0, *pct = 0;
	if (!v || !v->present)
		return 0;
	const char *w = v->tok[0]->text;
	if (v->tok[0]->kind == TOK_WORD && (!strcmp(w, "worst") || !strcmp(w, "mean"))) {
		*mode = !strcmp(w, "worst") ? 2 : 3;
		return 0;
	}
	double x;
	char unit[16];
	if (dva_parse_number(w, &x, unit, sizeof unit) == 0 && (!unit[0] || !strcmp(unit, "%")) &&
	    x > 0 && x <= 0.5) {
		*mode = 1, *pct = x;
		return 0;
	}
	return dva_fail(c, "robust",
	                "robust expects worst or mean (over the tolerances of the robust command) "
	                "or PCT (0 < PCT <= 50%%: every modal frequency scaled), not '%s'",
	                w);
}

/* After optimize ... robust worst|mean: the design at nominal and in service. */
static void report_robust(dva_ctx *c, const dva_plan *plan, const dva_design_rob *rob,
                          const dva_tuning *best, size_t n, const dva_absorber *fixed,
                          size_t nfixed, dva_objective obj, dva_design_comfort *cf)
{
	dva_session *s = c->s;
	dva_absorber d[DVA_PLAN_MAXABS];
	const char *names[DVA_PLAN_MAXABS];
	size_t idx[DVA_PLAN_MAXABS], m;
	dva_design_pick(c, "names", idx, &m);
	for (size_t k = 0; k < n; k++)
		d[k] = dva_tuning_absorber(&best[k]), names[k] = s->abs[idx[k]].name;
	for (size_t k = 0; k < nfixed; k++)
		d[n + k] = fixed[k], names[n + k] = fixed[k].name;
	double *v = malloc(rob->ns * sizeof *v);
	if (!v || dva_robust_values(plan, &s->rob, rob->sc, rob->ns, d, n + nfixed, obj,
	                            cf->have ? comfort_fn : NULL, cf, v, c->e)) {
		free(v);
		return;
	}
	size_t wi = 0;
	double sum = 0;
	for (size_t i = 0; i < rob->ns; i++) {
		sum += i ? v[i] : 0;
		if (v[i] > v[wi])
			wi = i;
	}
	char where[400];
	dva_scenario_name(&rob->sc[wi], &s->rob, n + nfixed, names, where, sizeof where);
	if (rob->mean)
		dva_out(s, "robust: nominal %.6g, mean %.6g, worst sample %.6g (%s)\n", v[0],
		        sum / (double)(rob->ns - 1), v[wi], where);
	else
		dva_out(s, "robust: nominal %.6g, worst %.6g (%s)\n", v[0], v[wi], where);
	free(v);
}

/* The objective of absorbers d (nd, all acting) as optimize ranks designs:
 * over the session's scenarios (robust worst|mean) or the plan's (worst);
 * -1 when singular. */
static int design_value(const dva_plan *plan, int rmode, const dva_design_rob *rob,
                        const dva_robust *rt, dva_objective obj, dva_design_comfort *cf,
                        const dva_absorber *d, size_t nd, double *H, double *v)
{
	dva_err e;
	if (rmode >= 2) {
		if (dva_robust_values(plan, rt, rob->sc, rob->ns, d, nd, obj,
		                      cf->have ? comfort_fn : NULL, cf, H, &e))
			return -1;
		double w = -INFINITY, sum = 0;
		for (size_t i = 0; i < rob->ns; i++)
			w = fmax(w, H[i]), sum += i ? H[i] : 0;
		*v = rmode == 3 ? sum / (double)(rob->ns - 1) : w;
		return 0;
	}
	size_t nf = dva_plan_nf(plan);
	double complex *X = malloc(nf * sizeof *X);
	double w = -INFINITY;
	if (!X)
		return -1;
	for (size_t sc = 0; sc < dva_plan_ns(plan); sc++) {
		if (dva_plan_response(plan, sc, d, nd, X)) {
			free(X);
			return -1;
		}
		double x = obj == DVA_OBJ_COMFORT ? comfort_fn(cf, dva_plan_freqs(plan), X, nf)
		                                  : dva_objective_value(obj, X, nf, 0);
		w = fmax(w, x);
	}
	free(X);
	*v = w;
	return isfinite(w) ? 0 : -1;
}

#define CAT_MAXCOMB 20000

/* The best catalogue combination near the continuous optimum best (n): per
 * absorber the 2 masses, 3 springs and 2 dampers nearest it (log scale),
 * fewer while the combinations pass CAT_MAXCOMB; combinations over the mass
 * budget are skipped; ranked by the guard's violation, then the objective.
 * The winner into out (n absorbers, on). */
static int snap_catalogue(dva_ctx *c, const dva_plan *plan, int rmode, const dva_design_rob *rob,
                          const dva_guard *guard, dva_objective obj, dva_design_comfort *cf,
                          const dva_tuning *best, size_t n, const dva_absorber *fixed,
                          size_t nfixed, double budget, dva_absorber *out, double *value,
                          double *viol_out, size_t *ncomb, char *how, size_t hlen)
{
	const dva_catalogue *cat = &c->s->cat;
	int hc = cat->n[DVA_CAT_C] > 0;
	size_t want[3] = {2, 3, hc ? 2 : 1};
	/* per absorber its options (m, k, c): each of the masses nearest its
	 * optimum's, the springs nearest that mass times its optimum's w^2 (its
	 * tuning kept), the dampers nearest its damping ratio on that m and k */
	static double opt[DVA_PLAN_MAXABS][12][3];
	size_t nopt[DVA_PLAN_MAXABS];
	for (;;) {
		double total = 1;
		for (size_t a = 0; a < n; a++) {
			double w = 2 * M_PI * best[a].f;
			size_t im[2], ik[3], ic[2], nm, nk, nc;
			nopt[a] = 0;
			nm = dva_catalogue_near(cat, DVA_CAT_M, best[a].m, want[0], im);
			for (size_t x = 0; x < nm; x++) {
				double m = cat->v[DVA_CAT_M][im[x]];
				nk = dva_catalogue_near(cat, DVA_CAT_K, m * w * w, want[1], ik);
				for (size_t y = 0; y < nk; y++) {
					double k = cat->v[DVA_CAT_K][ik[y]],
					       cz = 2 * best[a].zeta * sqrt(k * m);
					nc = hc ? dva_catalogue_near(cat, DVA_CAT_C,
					                             cz > 0 ? cz : 1e-300, want[2],
					                             ic)
					        : 1;
					for (size_t z = 0; z < nc; z++) {
						double *o = opt[a][nopt[a]++];
						o[0] = m, o[1] = k;
						/* no dampers: the optimum's damping ratio on m and
						 * k */
						o[2] = hc ? cat->v[DVA_CAT_C][ic[z]] : cz;
					}
				}
			}
			total *= (double)nopt[a];
		}
		if (total <= CAT_MAXCOMB || (want[0] == 1 && want[1] == 1 && want[2] == 1))
			break;
		if (want[1] > 1)
			want[1]--;
		else if (want[2] > 1)
			want[2]--;
		else
			want[0]--;
	}
	snprintf(how, hlen,
	         "the %zu mass%s nearest each absorber's optimum, the %zu spring%s nearest its "
	         "tuning on each%s",
	         want[0], want[0] > 1 ? "es" : "", want[1], want[1] > 1 ? "s" : "",
	         hc ? (want[2] > 1 ? " and the 2 dampers nearest its damping ratio"
	                           : " and the damper nearest its damping ratio")
	            : "");
	size_t ns = rmode >= 2 ? rob->ns : 1;
	double *vals = malloc((ns ? ns : 1) * sizeof *vals);
	double complex *G = guard ? malloc(dva_guard_work(guard) * sizeof *G) : NULL;
	if (!vals || (guard && !G)) {
		free(vals), free(G);
		return dva_fail(c, NULL, "out of memory");
	}
	size_t pos[DVA_PLAN_MAXABS] = {0};
	dva_absorber d[DVA_PLAN_MAXABS];
	double bv = INFINITY, bviol = INFINITY;
	int found = 0;
	*ncomb = 0;
	for (size_t k = 0; k < nfixed; k++)
		d[n + k] = fixed[k];
	for (;;) {
		double mt = 0;
		for (size_t a = 0; a < n; a++) {
			const double *o = opt[a][pos[a]];
			d[a] = dva_tuning_absorber(&best[a]);
			d[a].m = o[0], d[a].k = o[1], d[a].c = o[2];
			mt += d[a].m;
		}
		if (mt <= budget * (1 + 1e-9)) {
			double v, viol = 0;
			(*ncomb)++;
			if (design_value(plan, rmode, rob, &c->s->rob, obj, cf, d, n + nfixed, vals,
			                 &v) == 0) {
				if (guard)
					viol = dva_guard_violation(guard, d, n + nfixed, G, NULL);
				if (viol < bviol || (viol == bviol && v < bv)) {
					bv = v, bviol = viol, found = 1;
					memcpy(out, d, n * sizeof *d);
				}
			}
		}
		size_t a = 0;
		while (a < n && ++pos[a] == nopt[a])
			pos[a++] = 0;
		if (a == n)
			break;
	}
	free(vals), free(G);
	if (!found)
		return dva_fail(
		    c, NULL,
		    "no combination of the catalogue's values near the optimum keeps the "
		    "mass budget (%.6g kg): %s",
		    budget, how);
	*value = bv, *viol_out = bviol;
	return 0;
}

static int exec_optimize(dva_ctx *c)
{
	dva_dgrid g;
	if (dva_dgrid_get(c, &g))
		return -1;
	dva_session *s = c->s;
	const dva_model *m = s->model;
	size_t idx[DVA_PLAN_MAXABS], n, *cand = NULL, nc = 0;
	int vf, vz, vm, vn, rc = -1;
	dva_objective obj;
	dva_design_comfort cf;
	dva_design_rob rob;
	memset(&rob, 0, sizeof rob);
	dva_plan *plan = NULL;
	dva_guard *guard = NULL;
	memset(&cf, 0, sizeof cf);
	if (dva_design_pick(c, "names", idx, &n) || parse_vary(c, &vf, &vz, &vm, &vn) ||
	    dva_design_objective(c, &obj) ||
	    (obj == DVA_OBJ_COMFORT && dva_design_comfort_init(c, &cf)) ||
	    candidates(c, &g, idx, n, vn, &cand, &nc))
		goto out;
	/* comfort carries the input signal through the transmissibility, whatever the response kind
	 */
	if (obj == DVA_OBJ_COMFORT && dva_comfort_excitation(s, &g.x, c->e)) {
		dva_fail(c, NULL, "%s", c->e->msg);
		goto out;
	}
	dva_absorber fixed[DVA_PLAN_MAXABS];
	size_t nfixed = 0;
	if (dva_design_fixed(c, idx, n, &cand, &nc, fixed, &nfixed, DVA_PLAN_MAXABS - n))
		goto out;
	double total = 0;
	for (size_t k = 0; k < n; k++)
		total += s->abs[idx[k]].m;
	double budget = total;
	if (dva_has(c, "total-mass"))
		budget = dva_num(c, "total-mass", total);
	if (dva_has(c, "total-mu") && m->frf) {
		/* the effective mass the first absorber's driving-point FRF shows */
		double fr, zs, me;
		if (dva_frf_mode(c, s->abs[idx[0]].node, g.lo, g.hi, "total-mu", &fr, &zs, &me))
			goto out;
		budget = dva_num(c, "total-mu", 0) * me;
	} else if (dva_has(c, "total-mu")) {
		long j = s->abs[idx[0]].mode;
		if (j < 0) {
			dva_fail(c, "total-mu",
			         "total-mu needs a target mode on absorber %s (dva set %s mode J)",
			         s->abs[idx[0]].name, s->abs[idx[0]].name);
			goto out;
		}
		budget = dva_mu_to_mass(m, (size_t)j, dva_num(c, "total-mu", 0));
	}
	double pct = 0;
	int rmode = 0; /* robust: 0 none, 1 scaled structure (PCT), 2 worst corner, 3 mean */
	if (robust_mode(c, &rmode, &pct))
		goto out;
	double sc[3] = {1 - pct, 1, 1 + pct};
	size_t ns = rmode == 1 ? 3 : 1;
	/* comfort needs the response over the signal's band: the whole grid */
	if (rmode >= 2) {
		if (dva_design_robust(c, &g, obj != DVA_OBJ_COMFORT, cand, nc, n + nfixed,
		                      rmode == 3, NULL, 0, &rob))
			goto out;
		plan = rob.plan;
		rob.plan = NULL;
	} else if (obj == DVA_OBJ_COMFORT)
		plan = dva_design_plan(c, &g, 0, cand, nc, ns > 1 ? sc : NULL, ns);
	else
		plan = dva_design_plan(c, &g, 1, cand, nc, ns > 1 ? sc : NULL, ns);
	if (!plan)
		goto out;
	double margin;
	if (dva_design_outside(c, "outside", &margin))
		goto out;
	int limits = s->limit_stroke > 0 || s->limit_force > 0;
	/* in service (robust worst|mean) the rule and the limits hold for the design as built */
	if ((!isnan(margin) || limits) &&
	    !(guard = dva_design_guard(c, &g, margin, cand, nc, ns > 1 ? sc : NULL, ns)))
		goto out;
	dva_tuning init[DVA_PLAN_MAXABS], best[DVA_PLAN_MAXABS];
	for (size_t k = 0; k < n; k++) {
		const dva_absorber *a = &s->abs[idx[k]];
		init[k].node = a->node;
		init[k].m = a->m * budget / total;
		init[k].f = dva_absorber_freq(a);
		init[k].zeta = dva_absorber_zeta(a);
		if (!(init[k].zeta > 0))
			init[k].zeta = 0.05;
	}
	dva_opt_spec o = {.plan = plan,
	                  .n = n,
	                  .init = init,
	                  .fixed = fixed,
	                  .nfixed = nfixed,
	                  .vary_freq = vf,
	                  .vary_zeta = vz,
	                  .vary_mass = vm,
	                  .vary_node = vn,
	                  .fmin = g.lo * 0.8,
	                  .fmax = g.hi * 1.2,
	                  .zmin = 0.002,
	                  .zmax = 0.5,
	                  .obj = obj,
	                  .ext = cf.have ? comfort_fn : NULL,
	                  .ext_data = &cf,
	                  .guard = guard,
	                  .rob = &s->rob,
	                  /* the mean over the samples only, the worst over the nominal too */
	                  .scen = rmode == 3   ? rob.sc + 1
	                          : rmode == 2 ? rob.sc
	                                       : NULL,
	                  .nscen = rmode == 3   ? rob.ns - 1
	                           : rmode == 2 ? rob.ns
	                                        : 0,
	                  .robust_mean = rmode == 3,
	                  .seed = (unsigned long)dva_num(c, "seed", 1),
	                  .cancel = dva_design_cancel,
	                  .cancel_data = s,
	                  .progress = progress_opt,
	                  .progress_data = s};
	const dva_argval *fr = dva_arg(c, "freq-range"), *zr = dva_arg(c, "zeta-range");
	if (fr)
		o.fmin = fr->num[0], o.fmax = fr->num[1];
	if (zr)
		o.zmin = zr->num[0], o.zmax = zr->num[1];
	for (size_t k = 0; k < n; k++)
		init[k].f = fmin(o.fmax, fmax(o.fmin, init[k].f));
	dva_opt_result r;
	unsigned starts = (unsigned)dva_num(c, "starts", 2);
	unsigned long won = o.seed;
	if (s->confined)
		o.max_evals = dva_confined_evals(dva_plan_nf(plan), dva_plan_ns(plan), starts);
	/* the starts run on both cores: the second start costs no wall time */
	if (dva_optimize_starts(&o, starts, 2, best, &r, &won, c->e)) {
		dva_fail(c, NULL, "%s", c->e->msg);
		goto out;
	}
	int snapped = 0;
	double cont = r.value, catv = 0, catviol = 0;
	size_t ncomb = 0;
	char chow[160] = "";
	dva_absorber pick[DVA_PLAN_MAXABS];
	if (s->cat.path[0] && !dva_has(c, "continuous")) {
		if (snap_catalogue(c, plan, rmode, &rob, guard, obj, &cf, best, n, fixed, nfixed,
		                   budget, pick, &catv, &catviol, &ncomb, chow, sizeof chow))
			goto out;
		snapped = 1;
		for (size_t k = 0; k < n; k++) {
			best[k].m = pick[k].m;
			best[k].f = dva_absorber_freq(&pick[k]);
			best[k].zeta = dva_absorber_zeta(&pick[k]);
		}
		r.value = catv;
		if (guard) {
			double complex *G = malloc(dva_guard_work(guard) * sizeof *G);
			dva_absorber d[DVA_PLAN_MAXABS];
			memcpy(d, pick, n * sizeof *d);
			memcpy(d + n, fixed, nfixed * sizeof *d);
			if (G) {
				r.violation = dva_guard_violation(guard, d, n + nfixed, G, &r.use);
				r.feasible = r.violation == 0;
				r.outside = r.use.outside;
			}
			free(G);
		}
	}
	for (size_t k = 0; k < n; k++) {
		dva_absorber *a = &s->abs[idx[k]];
		a->node = best[k].node;
		a->m = best[k].m;
		dva_tuning_kc(best[k].m, best[k].f, best[k].zeta, &a->k, &a->c);
		if (snapped) /* the catalogue's values themselves */
			a->m = pick[k].m, a->k = pick[k].k, a->c = pick[k].c;
	}
	static const char *const head[] = {"name", "node", "f_hz", "zeta", "mass_kg"};
	char title[240];
	char from[64] = "";
	if (starts > 1)
		snprintf(from, sizeof from, "; best of %u starts, seed %lu", starts, won);
	char how[240] = "";
	if (ns > 1)
		snprintf(how, sizeof how, " (worst case of 3 mistunings)");
	if (rmode >= 2) {
		char d[200];
		dva_design_rob_describe(s, &rob, d, sizeof d);
		snprintf(how, sizeof how, " (%s)", d);
	}
	snprintf(title, sizeof title,
	         "optimize %s over %.6g .. %.6g Hz%s: %.6g -> %.6g%s (%zu evaluations%s)",
	         dva_objective_name(obj), g.lo, g.hi, how, r.start, r.value,
	         r.stopped ? ", interrupted: best so far" : "", r.nevals, from);
	dva_table *t = dva_table_new(title, 5, head);
	for (size_t k = 0; k < n; k++) {
		size_t row = dva_table_row(t);
		dva_table_set(t, row, 0, "%s", s->abs[idx[k]].name);
		dva_table_set(t, row, 1, "%ld", m->nodes[best[k].node].label);
		dva_table_num(t, row, 2, best[k].f);
		dva_table_num(t, row, 3, best[k].zeta);
		dva_table_num(t, row, 4, best[k].m);
	}
	dva_emit_table(s, t);
	dva_table_free(t);
	if (snapped)
		dva_out(s,
		        "catalogue: %.6g (continuous optimum %.6g, %+.2f %%), the best of %zu "
		        "combinations of %s within the mass budget (%.6g kg)\n",
		        catv, cont, 100 * (catv / cont - 1), ncomb, chow, budget);
	if (isnan(margin))
		report_outside_free(c, &g);
	if (guard)
		dva_design_report_outside(c, &g, margin, &r);
	if (ns > 1)
		dva_out(s, "robust (frequencies x %.4g, 1, %.4g): worst %.6g, mean %.6g\n", 1 - pct,
		        1 + pct, r.worst, r.mean);
	if (rmode >= 2)
		report_robust(c, plan, &rob, best, n, fixed, nfixed, obj, &cf);
	if (s->signal && s->signal->at_output == 0) {
		double cb = dva_design_comfort_of(s, NULL, 0, NULL, 0);
		double c0 = dva_design_comfort_of(s, init, n, fixed, nfixed),
		       c1 = dva_design_comfort_of(s, best, n, fixed, nfixed);
		dva_out(s,
		        "comfort 6 a_ZP95^Wb at the output: bare %.4g, before %.4g, after %.4g\n",
		        cb, c0, c1);
	}
	rc = 0;
out:
	dva_plan_free(plan);
	dva_design_rob_free(&rob);
	dva_guard_free(guard);
	dva_design_comfort_free(&cf);
	free(cand);
	dva_dgrid_free(&g);
	return rc;
}

static const dva_argspec optimize_args[] = {
    {.key = "names",
     .type = ARG_WORD,
     .flags = ARG_POSITIONAL,
     .nmin = 1,
     .nmax = 8,
     .meta = "NAMES|all"},
    DVA_ARG_BAND,
    {.key = "objective", .type = ARG_CHOICE, .choices = "mean|peak|rms|comfort"},
    {.key = "vary", .type = ARG_WORD, .meta = "freq,zeta,mass,node"},
    {.key = "total-mass",
     .type = ARG_NUM,
     .dim = "kg",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .group = "budget",
     .meta = "KG"},
    {.key = "total-mu",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = 10,
     .flags = ARG_EXCL_LO,
     .group = "budget",
     .meta = "MU"},
    {.key = "seed", .type = ARG_INT, .lo = 0, .hi = 4e9, .meta = "S"},
    {.key = "starts", .type = ARG_INT, .lo = 1, .hi = 64, .meta = "K"},
    {.key = "robust", .type = ARG_WORD, .meta = "worst|mean|PCT"},
    {.key = "candidates", .type = ARG_CHOICE, .choices = "antinodes|all"},
    {.key = "continuous", .type = ARG_FLAG},
    {.key = "outside", .type = ARG_WORD, .meta = "PCT|free"},
    {.key = "radius",
     .type = ARG_NUM,
     .dim = "m",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .meta = "R"},
    {.key = "freq-range",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .nmin = 2,
     .nmax = 2,
     .meta = "LO HI"},
    {.key = "zeta-range",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = 2,
     .nmin = 2,
     .nmax = 2,
     .meta = "LO HI"},
    {0},
};

const dva_cmd_entry cmd_optimize_entry = {
    .name = "optimize",
    .summary = "optimise absorbers over the band (NLopt: global search, local refinement)",
    .help = "Objectives over the band's grid frequencies: peak (max |H|, minimax; default),\n"
            "mean (mean |H|, the paper's Eq. 17), rms, comfort (the vertical comfort index\n"
            "6 a_ZP95^Wb predicted from the loaded input signal's PSD; needs response\n"
            "transmissibility). vary (default freq,zeta): freq, zeta, mass (shares of a fixed\n"
            "total: the current one, total-mass KG or total-mu MU of the first absorber's mode;\n"
            "on measured FRFs of the effective mass its driving-point FRF's peak shows),\n"
            "node (among candidates: by default the 8 largest-|phi| nodes of each mode in the\n"
            "band, candidates all for every node, radius R for nodes within R of each absorber).\n"
            "Bounds: freq-range (default 0.8 LO .. 1.2 HI), zeta-range (0.002 .. 0.5).\n"
            "Method: NLopt GN_CRS2_LM seeded by seed S (default 1), short LN_BOBYQA runs from\n"
            "spread and seeded random starts, LN_BOBYQA on p-norms (p 32, 128) and LN_SBPLX on\n"
            "the exact objective, then passes over the candidate nodes. starts K (default 2)\n"
            "runs all that from K seeds S, S+1, ... on both cores and keeps the best (the\n"
            "title names its seed); the same seed and starts repeat exactly. robust PCT: every "
            "modal frequency scaled by 1-PCT, 1 and 1+PCT; the\n"
            "worst case is minimised and the mean reported. robust worst: the worst case over\n"
            "the nominal and the corners of the robust command's tolerances is minimised\n"
            "(robust check names them); robust mean: the mean over its seeded samples. The\n"
            "out-of-band rule and the limits hold at nominal. Ctrl-C stops and keeps the best.\n"
            "Active absorbers not named act unchanged during the optimisation.\n"
            "outside PCT (default 5%): a constraint, not a penalty: at every grid frequency\n"
            "outside the band |H| stays at or below (1+PCT) times the bare structure's largest\n"
            "|H| within a third octave of it; a design that breaks it never beats one that\n"
            "keeps it, and when none is found the least-bad one is returned and said so.\n"
            "outside free drops the rule. The line after the table gives the worst change\n"
            "outside the band and where.\n"
            "Example: optimize all band 30 40 objective peak vary freq,zeta,node total-mu 0.04",
    .args = optimize_args,
    .flags = CMD_DESIGN | CMD_LONG | CMD_LINES,
    .exec = exec_optimize,
};
/* ---------- limit ---------- */

/* A limit given as key: a length or force with its unit, or none (0); 1 when
 * not given, -1 after failing the command. */
static int limit_of(dva_ctx *c, const char *key, const char *dim, double *v)
{
	const dva_argval *a = dva_arg(c, key);
	if (!a || !a->present)
		return 1;
	const dva_token *t = a->tok[0];
	if (t->kind == TOK_WORD && !strcmp(t->text, "none")) {
		*v = 0;
		return 0;
	}
	double x, f;
	char unit[16];
	const char *d = NULL;
	char *end;
	/* forces: N and kN (the lexer knows no force unit) */
	x = strtod(t->text, &end);
	if (end != t->text && (!strcmp(end, "N") || !strcmp(end, "kN")) && x > 0 && isfinite(x)) {
		d = "N";
		x *= *end == 'k' ? 1e3 : 1;
	} else if (dva_parse_number(t->text, &x, unit, sizeof unit) == 0 && x > 0 && isfinite(x))
		d = unit[0] ? dva_unit_dimension(unit, &f) : dim;
	if (!d || strcmp(d, dim)) {
		dva_fail(c, key, "%s expects a positive %s with its unit (%s) or none, not '%s'",
		         key, !strcmp(dim, "m") ? "length" : "force",
		         !strcmp(dim, "m") ? "5mm" : "200N", t->text);
		return -1;
	}
	*v = x;
	return 0;
}

static int exec_limit(dva_ctx *c)
{
	dva_session *s = c->s;
	double st = s->limit_stroke, fo = s->limit_force;
	int a = limit_of(c, "stroke", "m", &st);
	if (a < 0)
		return -1;
	int b = limit_of(c, "force", "N", &fo);
	if (b < 0)
		return -1;
	const char *un = dva_str(c, "under", NULL);
	if (un)
		s->limit_under = !strcmp(un, "unit") ? 0 : !strcmp(un, "signal") ? 1 : 2;
	s->limit_stroke = st, s->limit_force = fo;
	if (a == 1 && b == 1 && !un) {
		char bs[32] = "none", bf[32] = "none";
		if (st > 0)
			snprintf(bs, sizeof bs, "%.4g m", st);
		if (fo > 0)
			snprintf(bf, sizeof bf, "%.4g N", fo);
		if (s->limit_under)
			dva_out(s,
			        "limits under the loaded signal (%s): stroke %s, spring force %s\n",
			        s->limit_under == 2 ? "rms" : "expected peak", bs, bf);
		else
			dva_out(s, "limits per %s: stroke %s, spring force %s\n",
			        s->motion ? "1 m/s^2 of input acceleration" : "1 N at each input",
			        bs, bf);
	}
	return 0;
}

static const dva_argspec limit_args[] = {
    {.key = "stroke", .type = ARG_WORD, .meta = "LEN|none"},
    {.key = "force", .type = ARG_WORD, .meta = "N|none"},
    {.key = "under", .type = ARG_CHOICE, .choices = "unit|signal|signal-rms"},
    {0},
};

const dva_cmd_entry cmd_limit_entry = {
    .name = "limit",
    .summary = "stroke and spring force limits of the absorbers, kept by optimize",
    .help = "limit stroke 5mm, limit force 200N, limit stroke none; limit alone prints them.\n"
            "The stroke is the amplitude of an absorber's mass relative to its node, the\n"
            "spring force k times it, at every frequency of the grid per unit input (1 N at\n"
            "each input node, or 1 m/s^2 of input acceleration for motion input), as dva list\n"
            "shows them (grid_stroke_m, grid_force_n). optimize and the sweeps that retune by\n"
            "optimisation keep them as constraints with the out-of-band rule: a design that\n"
            "breaks one never beats one that keeps them, and when none is found the least-bad\n"
            "one is returned and said so. dva list shows each absorber's use of them.\n"
            "under signal: the limits hold for the loaded input signal instead (a signal at\n"
            "the input: load signal, signal synth): the expected largest stroke over the\n"
            "signal's duration, from its PSD (Welch, 16 s) through the absorber's relative\n"
            "motion per input acceleration over the grid, rms m0 and Davenport's peak factor\n"
            "sqrt(2 ln(nu T)) + 0.5772 / sqrt(2 ln(nu T)), nu = sqrt(m2/m0) / 2 pi; under\n"
            "signal-rms: the rms; under unit: per unit input again. dva list gives both forms\n"
            "with a signal at the input (sig_stroke_rms_m, sig_stroke_peak_m, sig_force_peak_n).",
    .args = limit_args,
    .flags = CMD_DESIGN | CMD_LINES,
    .exec = exec_limit,
};
