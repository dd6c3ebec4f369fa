/* Model commands: the built-in models (sdof, plate), the summary, the modes
 * table and its truncation and damping overrides, node and antinode queries. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "need.h"
#include "print.h"

/* model sdof freq F mass M [zeta Z] */
static int exec_sdof(dva_ctx *c)
{
	dva_err *e = c->e;
	double f = dva_num(c, "freq", 0), m = dva_num(c, "mass", 0), z = dva_num(c, "zeta", 0);
	int sup = dva_has(c, "support") || dva_has(c, "support-mass");
	double ms = dva_num(c, "support-mass", 1e6 * m);
	dva_model *mod = sup ? dva_model_sdof_support(f, m, z, ms, e) : dva_model_sdof(f, m, z, e);
	if (!mod)
		return dva_fail(c, NULL, "%s", e->msg);
	if (sup)
		snprintf(mod->source, sizeof mod->source,
		         "sdof %.6g Hz, %.6g kg, zeta %.4g, on a support of %.6g kg (node 0)", f, m,
		         z, ms);
	else
		snprintf(mod->source, sizeof mod->source, "sdof %.6g Hz, %.6g kg, zeta %.4g", f, m,
		         z);
	dva_session_set_model(c->s, mod, c->cl->text);
	if (sup)
		dva_out(c->s,
		        "model: %.6g Hz, %.6g kg, zeta %.4g (node 1) on a support of %.6g kg (node "
		        "0): a rigid mode and one at %.9g Hz; 'input node 0 motion' moves the "
		        "support\n",
		        f, m, z, ms, mod->freq[1]);
	else
		dva_out(c->s,
		        "model: one mode at %.6g Hz, modal mass %.6g kg, zeta %.4g (node 1)\n", f,
		        m, z);
	return 0;
}

static const dva_argspec sdof_args[] = {
    {.key = "freq",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "HZ"},
    {.key = "mass",
     .type = ARG_NUM,
     .dim = "kg",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "KG"},
    {.key = "zeta", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 10, .meta = "Z"},
    {.key = "support", .type = ARG_FLAG},
    {.key = "support-mass",
     .type = ARG_NUM,
     .dim = "kg",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .meta = "KG"},
    {0},
};

const dva_cmd_entry cmd_model_sdof_entry = {
    .name = "model sdof",
    .summary = "a one-mode model: one node (label 1), phi = 1",
    .help = "The primary structure of the textbook: one mode of frequency HZ and modal mass KG\n"
            "(so stiffness (2 pi HZ)^2 KG), viscous damping ratio Z (default 0), at node 1.\n"
            "  support       the primary stands on a support, node 0, of mass KG\n"
            "                (support-mass KG, default 1e6 x the mass): the two are free (a\n"
            "                rigid mode and the elastic one).\n"
            "                'input node 0 motion' prescribes the support's motion (base\n"
            "                excitation, exact whatever KG): transmissibility is the absolute\n"
            "                acceleration of node 1 over the support's (dva(5) MODELS).\n"
            "Example: model sdof freq 10Hz mass 100kg zeta 2%\n"
            "         model sdof freq 10 mass 100 support; input node 0 motion",
    .args = sdof_args,
    .flags = CMD_DESIGN,
    .exec = exec_sdof,
};

/* model plate ... */
static int exec_plate(dva_ctx *c)
{
	dva_plate_spec p = {
	    .lx = dva_num(c, "lx", 0),
	    .ly = dva_num(c, "ly", 0),
	    .h = dva_num(c, "thickness", 0),
	    .E = dva_num(c, "E", 70e9),
	    .nu = dva_num(c, "nu", 0.33),
	    .rho = dva_num(c, "rho", 2700),
	    .zeta = dva_num(c, "zeta", 0.01),
	    .nx = (size_t)dva_num(c, "nx", 11),
	    .ny = (size_t)dva_num(c, "ny", 11),
	    .max_modes = (size_t)dva_num(c, "modes", dva_has(c, "fmax") ? 0 : 20),
	    .fmax = dva_num(c, "fmax", 0),
	};
	if (c->s->confined && !p.max_modes)
		p.max_modes = DVA_CONFINED_INT;
	int sup = dva_has(c, "support") || dva_has(c, "support-mass");
	if (sup)
		p.support_mass = dva_num(c, "support-mass", 1e6 * p.rho * p.h * p.lx * p.ly);
	/* the shape values and the nodes (twice on a support: the model is solved
	 * again); with fmax alone the count is known once the modes are listed, and
	 * the builder's own cap (DVA_PLATE_MAXVALS) bounds it */
	double nn = (double)p.nx * (double)p.ny;
	if (p.max_modes && !(p.fmax > 0) &&
	    dva_need(c->s, c->e,
	             (sup ? 2 : 1) * nn * (8.0 * (double)p.max_modes + sizeof(dva_node)),
	             "%zu x %zu nodes x %zu modes", p.nx, p.ny, p.max_modes))
		return dva_fail(c, NULL, "%s", c->e->msg);
	dva_model *m = dva_model_plate(&p, c->e);
	if (!m)
		return dva_fail(c, NULL, "%s", c->e->msg);
	int n = snprintf(m->source, sizeof m->source,
	                 "plate %.6g x %.6g m, %.6g m thick (E %.4g Pa, nu %.4g, rho %.6g kg/m^3)",
	                 p.lx, p.ly, p.h, p.E, p.nu, p.rho);
	if (sup && n > 0 && (size_t)n < sizeof m->source)
		snprintf(m->source + n, sizeof m->source - (size_t)n, ", on a support of %.6g kg",
		         p.support_mass);
	dva_session_set_model(c->s, m, c->cl->text);
	char r[64];
	dva_fmt_modes(m, r, sizeof r);
	if (sup)
		dva_out(
		    c->s,
		    "model: plate on a support (node %ld, edges moving together), %zu nodes, %zu "
		    "modes (%s); 'input node %ld motion' moves the support\n",
		    m->nodes[m->nn - 1].label, m->nn, m->nm, r, m->nodes[m->nn - 1].label);
	else
		dva_out(c->s, "model: simply supported plate, %zu nodes, %zu modes (%s)\n", m->nn,
		        m->nm, r);
	return 0;
}

static const dva_argspec plate_args[] = {
    {.key = "lx",
     .type = ARG_NUM,
     .dim = "m",
     .lo = 0,
     .hi = 1e6,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "M"},
    {.key = "ly",
     .type = ARG_NUM,
     .dim = "m",
     .lo = 0,
     .hi = 1e6,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "M"},
    {.key = "thickness",
     .type = ARG_NUM,
     .dim = "m",
     .lo = 0,
     .hi = 1e3,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "M"},
    {.key = "E",
     .type = ARG_NUM,
     .dim = "Pa",
     .lo = 0,
     .hi = 1e15,
     .flags = ARG_EXCL_LO,
     .meta = "PA"},
    {.key = "nu", .type = ARG_NUM, .dim = "", .lo = -0.99, .hi = 0.4999, .meta = "NU"},
    {.key = "rho",
     .type = ARG_NUM,
     .dim = "kg/m3",
     .lo = 0,
     .hi = 1e6,
     .flags = ARG_EXCL_LO,
     .meta = "KG/M3"},
    {.key = "zeta", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 10, .meta = "Z"},
    {.key = "nx", .type = ARG_INT, .lo = 2, .hi = 2000, .meta = "N"},
    {.key = "ny", .type = ARG_INT, .lo = 2, .hi = 2000, .meta = "N"},
    {.key = "modes", .type = ARG_INT, .lo = 1, .hi = 100000, .meta = "N"},
    {.key = "fmax",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .meta = "HZ"},
    {.key = "support", .type = ARG_FLAG},
    {.key = "support-mass",
     .type = ARG_NUM,
     .dim = "kg",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .meta = "KG"},
    {0},
};

const dva_cmd_entry cmd_model_plate_entry = {
    .name = "model plate",
    .summary = "an analytic simply supported rectangular plate (Kirchhoff)",
    .help = "Modes of a simply supported Kirchhoff plate LX by LY of the given thickness:\n"
            "  w_mn = pi^2 (m^2/LX^2 + n^2/LY^2) sqrt(D / (rho h)),  D = E h^3 / (12 (1 - nu^2)),\n"
            "  phi_mn(x, y) = sin(m pi x / LX) sin(n pi y / LY),  M_mn = rho h LX LY / 4.\n"
            "Nodes on an NX by NY grid including the edges, labelled 1.. row by row (x fastest).\n"
            "Keeps the lowest 'modes N' modes (default 20) or those up to 'fmax HZ'.\n"
            "Defaults: aluminium (E 70GPa, nu 0.33, rho 2700 kg/m3), zeta 1%, 11 x 11 nodes.\n"
            "support [support-mass KG]: the edges on one free support, node 0, of KG (default\n"
            "1e6 x the plate's mass): a rigid mode and the plate's, solved again with the\n"
            "participations rho h int phi_mn; 'input node 0 motion' is base excitation.\n"
            "Example: model plate lx 1.2 ly 0.8 thickness 8mm nx 13 ny 9 modes 12",
    .args = plate_args,
    .flags = CMD_DESIGN,
    .exec = exec_plate,
};

/* model: the summary */
static int exec_model(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	dva_session *s = c->s;
	const dva_model *m = s->model;
	static const char *const head[] = {"key", "value"};
	dva_table *t = dva_table_new("model", 2, head);
	if (!t)
		return dva_fail(c, NULL, "out of memory");
	char buf[256];
	size_t r;
#define KV(k, ...)                                                                                 \
	do {                                                                                       \
		r = dva_table_row(t);                                                              \
		dva_table_set(t, r, 0, "%s", k);                                                   \
		dva_table_set(t, r, 1, __VA_ARGS__);                                               \
	} while (0)
	KV("source", "%s", m->source);
	KV("nodes", "%zu", m->nn);
	dva_fmt_modes(m, buf, sizeof buf);
	KV("modes", "%zu (%s)", m->nm, buf);
	KV("dof", "%s", dva_dof_name(m->dof ? m->dof : 'z'));
	if (m->frf)
		KV("modal masses", "none: measured FRFs (load frf)");
	else
		KV("modal masses", "%s",
		   m->mass_assumed ? "missing in the file: shapes taken as mass-normalised"
		                   : "as given");
	if (m->assumed[0])
		KV("assumed", "%s", m->assumed);
	if (m->nr)
		KV("residual flexibility", "at %zu nodes", m->nr);
	if (m->mesh.nel || m->mesh.ntr) {
		dva_mesh_describe(&m->mesh, buf, sizeof buf);
		KV("mesh", "%s", buf);
	}
	dva_excitation x;
	if (dva_session_excitation(s, &x, c->e) == 0) {
		buf[0] = 0;
		for (size_t i = 0; i < x.nin && strlen(buf) < 200; i++)
			snprintf(buf + strlen(buf), sizeof buf - strlen(buf), "%s%ld", i ? "," : "",
			         m->nodes[x.in[i]].label);
		const char *dflt =
		    m->frf ? " [default: the first point]" : " [default: antinode of mode 1]";
		KV("input", "node %s (%s)%s", buf, x.motion ? "motion" : "force",
		   s->nin ? "" : dflt);
		if (s->lc == 2)
			KV("load case", "speed %.6g m/s (%.6g km/h): delays position / speed",
			   s->lc_speed, 3.6 * s->lc_speed);
		else if (s->lc)
			KV("load case", "scale and delay per input");
		if (s->lc_partial)
			KV("coherence",
			   "%.6g exp(-%.6g f |T_a - T_b|) between inputs, seed %lu "
			   "(comfort)",
			   s->lc_coh, s->lc_decay, s->lc_seed);
		KV("output", "node %ld%s", m->nodes[x.out].label, s->has_out ? "" : dflt);
	}
	if (m && m->nr && m->resid_beta > 0)
		KV("residual", "damped: R / (1 + i w %.6g s)", m->resid_beta);
	KV("response", "%s", dva_kind_name(s->kind));
	dva_grid g = s->grid;
	double *fl;
	size_t nfl;
	if (!(g.fmax > 0))
		dva_session_default_grid(s, &g);
	if (m->frf && dva_session_freqs(s, &fl, &nfl, c->e) == 0) {
		KV("grid", "the measured lines: %zu, %.6g .. %.6g Hz%s", nfl, fl[0], fl[nfl - 1],
		   s->grid.fmax > 0 ? " (within freq)" : "");
		free(fl);
	} else if (m->frf)
		KV("grid", "%s", c->e->msg);
	else if (g.points)
		KV("grid", "%.6g .. %.6g Hz, %zu points%s%s", g.fmin, g.fmax, g.points,
		   g.log ? ", log" : "", s->grid.fmax > 0 ? "" : " [default]");
	else
		KV("grid", "%.6g .. %.6g Hz, step %.6g Hz", g.fmin, g.fmax, g.step);
	if (s->band_hi > s->band_lo)
		KV("band", "%.6g .. %.6g Hz", s->band_lo, s->band_hi);
	else
		KV("band", "the whole grid");
	size_t on = 0;
	for (size_t i = 0; i < s->na; i++)
		on += s->abs[i].on != 0;
	KV("absorbers", "%zu (%zu on)", s->na, on);
#undef KV
	dva_emit_table(s, t);
	dva_table_free(t);
	return 0;
}

static const dva_argspec no_args[] = {{0}};

const dva_cmd_entry cmd_model_entry = {
    .name = "model",
    .summary = "summary of the model, excitation, grid and absorbers",
    .help = "Prints where the model came from, its nodes and modes, the input and output\n"
            "nodes, the response kind, the frequency grid, the band and the absorbers.",
    .args = no_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_model,
};

/* The modes table for mode numbers list[0..n) (1-based), or all when list is NULL. */
dva_table *dva_modes_table(const dva_model *m, const double *list, size_t n)
{
	static const char *const head[] = {"mode",     "freq_hz", "modal_mass", "zeta",
	                                   "antinode", "phi_max", "scaled_mass"};
	dva_table *t = dva_table_new("modes", 7, head);
	if (!t)
		return NULL;
	if (!list)
		n = m->nm;
	for (size_t k = 0; k < n; k++) {
		size_t j = list ? (size_t)list[k] - 1 : k;
		size_t r = dva_table_row(t);
		double pm = dva_model_phimax(m, j);
		dva_table_set(t, r, 0, "%zu", j + 1);
		dva_table_num(t, r, 1, m->freq[j]);
		dva_table_num(t, r, 2, m->mass[j]);
		dva_table_num(t, r, 3, m->zeta[j]);
		dva_table_set(t, r, 4, "%ld", m->nodes[dva_model_antinode(m, j)].label);
		dva_table_num(t, r, 5, pm);
		dva_table_num(t, r, 6, pm > 0 ? m->mass[j] / (pm * pm) : NAN);
	}
	return t;
}

static int exec_modes(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	const dva_model *m = c->s->model;
	const dva_argval *v = dva_arg(c, "range");
	for (size_t k = 0; v && k < v->nlist; k++)
		if (v->list[k] < 1 || v->list[k] > (double)m->nm)
			return dva_fail(c, "range", "no mode %g: the model has modes 1 to %zu",
			                v->list[k], m->nm);
	dva_table *t = dva_modes_table(m, v ? v->list : NULL, v ? v->nlist : 0);
	if (!t)
		return dva_fail(c, NULL, "out of memory");
	dva_emit_table(c->s, t);
	dva_table_free(t);
	return 0;
}

static const dva_argspec modes_args[] = {
    {.key = "range", .type = ARG_LABELS, .flags = ARG_POSITIONAL, .meta = "RANGE"},
    {0},
};

const dva_cmd_entry cmd_modes_entry = {
    .name = "modes",
    .summary = "table of modes: frequency, modal mass, damping, antinode",
    .help = "Columns: mode (from 1), freq_hz, modal_mass (M_j = phi_j' M phi_j), zeta,\n"
            "antinode (the node of largest |phi_j|), phi_max, scaled_mass (M_j / phi_max^2: the\n"
            "modal mass with the shape scaled to max |phi_j| = 1, which 'mu' refers to).\n"
            "RANGE: mode numbers, 1,3,5 or 2..6.",
    .args = modes_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_modes,
};

/* Truncates the model to the modes flagged in keep (which it frees).
 * Absorbers keep their nodes; their target modes are renumbered, and one that
 * targets a dropped mode is an error (key names the argument to blame). The
 * modes dropped above the kept ones leave their static flexibility in the
 * residual: the model's own, or a new one at the nodes given as `residual`. */
static int keep_and_replace(dva_ctx *c, unsigned char *keep, const char *key)
{
	dva_session *s = c->s;
	const dva_model *old = s->model;
	size_t kept = 0;
	double fk = 0;
	for (size_t j = 0; j < old->nm; j++)
		if (keep[j]) {
			kept++;
			fk = fmax(fk, old->freq[j]);
		}
	if (!kept) {
		free(keep);
		return dva_fail(c, key, "that would keep no mode");
	}
	for (size_t i = 0; i < s->na; i++) {
		long j = s->abs[i].mode;
		if (j >= 0 && !keep[j]) {
			free(keep);
			return dva_fail(
			    c, key,
			    "absorber %s targets mode %ld (%.6g Hz): keep it or retarget first",
			    s->abs[i].name, j + 1, old->freq[j]);
		}
	}
	const dva_argval *rv = dva_arg(c, "residual");
	if (rv && old->nr > 0) {
		free(keep);
		return dva_fail(
		    c, "residual",
		    "the model has a residual at %zu nodes already: the dropped modes are "
		    "added to it",
		    old->nr);
	}
	size_t *rn = NULL, nrn = rv ? rv->nlist : 0;
	unsigned char *fold = calloc(old->nm, 1);
	size_t nfold = 0, nbelow = 0;
	if (!fold || (nrn && !(rn = malloc(nrn * sizeof *rn)))) {
		free(keep), free(fold);
		return dva_fail(c, NULL, "out of memory");
	}
	for (size_t q = 0; q < nrn; q++)
		if (dva_label_node(c, "residual", rv->list[q], &rn[q])) {
			free(keep), free(fold), free(rn);
			return -1;
		}
	for (size_t j = 0; j < old->nm; j++)
		if (!keep[j]) {
			if (old->freq[j] > fk)
				fold[j] = 1, nfold++;
			else
				nbelow++;
		}
	int folding = nfold > 0 && (old->nr > 0 || nrn > 0);
	dva_model *m = dva_model_copy(old, c->e);
	if (!m || (folding && dva_model_fold_static(m, fold, rn, nrn, c->e)) ||
	    dva_model_keep_modes(m, keep, c->e)) {
		free(keep), free(fold), free(rn);
		dva_model_free(m);
		return dva_fail(c, rv ? "residual" : NULL, "%s", c->e->msg);
	}
	free(fold), free(rn);
	for (size_t i = 0; i < s->na; i++) {
		long j = s->abs[i].mode, nj = 0;
		if (j < 0)
			continue;
		for (long q = 0; q < j; q++)
			nj += keep[q] != 0;
		s->abs[i].mode = nj;
	}
	free(keep);
	int had = old->nr > 0;
	dva_session_replace_model(s, m);
	dva_session_model_cmd(s, c->cl->text);
	dva_out(s, "modes: %zu kept\n", m->nm);
	if (folding)
		dva_out(s,
		        "modes: the static flexibility of the %zu mode%s dropped above %.6g Hz is "
		        "%s the residual at "
		        "%zu node%s\n",
		        nfold, nfold == 1 ? "" : "s", fk, had ? "added to" : "kept in", m->nr,
		        m->nr == 1 ? "" : "s");
	else if (nfold > 0)
		dva_out(s,
		        "note: the %zu mode%s dropped above %.6g Hz leave%s no residual (add "
		        "'residual NODES': the "
		        "absorbers' and the excitation's nodes)\n",
		        nfold, nfold == 1 ? "" : "s", fk, nfold == 1 ? "s" : "");
	if (folding && nbelow > 0)
		dva_out(s,
		        "note: %zu dropped mode%s below %.6g Hz %s not represented (no static "
		        "correction applies "
		        "below the kept modes)\n",
		        nbelow, nbelow == 1 ? "" : "s", fk, nbelow == 1 ? "is" : "are");
	return 0;
}

/* modes keep RANGE */
static int exec_keep(dva_ctx *c)
{
	if (dva_need_modes(c, NULL, "modes to keep"))
		return -1;
	if (dva_need_model(c))
		return -1;
	const dva_model *m = c->s->model;
	const dva_argval *v = dva_arg(c, "range");
	unsigned char *keep = calloc(m->nm, 1);
	if (!keep)
		return dva_fail(c, NULL, "out of memory");
	for (size_t k = 0; k < v->nlist; k++) {
		double jj = v->list[k];
		if (jj < 1 || jj > (double)m->nm) {
			free(keep);
			return dva_fail(c, "range", "no mode %g: the model has modes 1 to %zu", jj,
			                m->nm);
		}
		keep[(size_t)jj - 1] = 1;
	}
	return keep_and_replace(c, keep, "range");
}

#define RESIDUAL_ARG                                                                               \
	{                                                                                          \
		.key = "residual", .type = ARG_LABELS, .meta = "NODES"                             \
	}

static const dva_argspec keep_args[] = {
    {.key = "range", .type = ARG_LABELS, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "RANGE"},
    RESIDUAL_ARG,
    {0},
};

const dva_cmd_entry cmd_modes_keep_entry = {
    .name = "modes keep",
    .summary = "truncate the model to the listed modes",
    .help = "Keeps the modes numbered in RANGE (1,2,5 or 1..8) and drops the others; modes are\n"
            "numbered afresh from 1. Absorbers stay; one that targets a dropped mode is an error.\n"
            "The modes dropped above the kept ones leave their static flexibility\n"
            "sum phi_j(a) phi_j(b) / (M_j w_j^2) in the residual: added to the model's own\n"
            "residual, or kept in a new one at 'residual NODES' (give the absorbers' and\n"
            "the excitation's nodes). Without either, a note says what is lost.",
    .args = keep_args,
    .flags = CMD_DESIGN,
    .exec = exec_keep,
};

/* modes fmax F */
static int exec_fmax(dva_ctx *c)
{
	if (dva_need_modes(c, NULL, "modes to truncate"))
		return -1;
	if (dva_need_model(c))
		return -1;
	const dva_model *m = c->s->model;
	double f = dva_num(c, "f", 0);
	unsigned char *keep = calloc(m->nm, 1);
	if (!keep)
		return dva_fail(c, NULL, "out of memory");
	for (size_t j = 0; j < m->nm; j++)
		keep[j] = m->freq[j] <= f;
	return keep_and_replace(c, keep, "f");
}

static const dva_argspec fmax_args[] = {
    {.key = "f",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_POSITIONAL | ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "HZ"},
    RESIDUAL_ARG,
    {0},
};

const dva_cmd_entry cmd_modes_fmax_entry = {
    .name = "modes fmax",
    .summary = "truncate the model to the modes up to a frequency",
    .help = "Keeps the modes of frequency up to HZ; 'residual NODES' as for modes keep.",
    .args = fmax_args,
    .flags = CMD_DESIGN,
    .exec = exec_fmax,
};

/* residual damping beta B */
static int exec_resid_damping(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	dva_session *s = c->s;
	if (!s->model->nr)
		return dva_fail(c, NULL,
		                "the model has no residual flexibility ('load residual', or 'modes "
		                "keep ... residual NODES')");
	dva_model *m = dva_model_copy(s->model, c->e);
	if (!m)
		return dva_fail(c, NULL, "%s", c->e->msg);
	m->resid_beta = dva_num(c, "beta", 0);
	dva_session_replace_model(s, m);
	dva_session_model_cmd(s, c->cl->text);
	dva_out(s, "residual: R / (1 + i w %.6g s)%s\n", m->resid_beta,
	        m->resid_beta > 0 ? "" : " (undamped)");
	return 0;
}

static const dva_argspec resid_damping_args[] = {
    {.key = "beta",
     .type = ARG_NUM,
     .dim = "s",
     .lo = 0,
     .hi = 1e3,
     .flags = ARG_REQUIRED,
     .meta = "B"},
    {0},
};

const dva_cmd_entry cmd_residual_damping_entry = {
    .name = "residual damping",
    .summary = "damp the residual flexibility as the truncated modes' Rayleigh damping would",
    .help = "With stiffness-proportional (Rayleigh) damping C = B K the truncated modes' part of\n"
            "the receptance behaves as R / (1 + i w B) below them (their 2 zeta_j w_j = B w_j^2):\n"
            "both solvers and the plans (solve, peaks, plots, export, comfort, the workbench,\n"
            "optimize and the design sweeps) then use it. B in s\n"
            "(zeta_j = B w_j / 2); 0 goes back to the undamped residual.\n"
            "Example: residual damping beta 2e-4",
    .args = resid_damping_args,
    .flags = CMD_DESIGN,
    .exec = exec_resid_damping,
};

/* modes damping Z [RANGE] */
static int exec_damping(dva_ctx *c)
{
	if (dva_need_modes(c, NULL, "modal damping"))
		return -1;
	if (dva_need_model(c))
		return -1;
	dva_session *s = c->s;
	const dva_argval *v = dva_arg(c, "range");
	double z = dva_num(c, "zeta", 0);
	dva_model *m = dva_model_copy(s->model, c->e);
	if (!m)
		return dva_fail(c, NULL, "%s", c->e->msg);
	size_t n = v ? v->nlist : m->nm;
	for (size_t k = 0; k < n; k++) {
		double jj = v ? v->list[k] : (double)k + 1;
		if (jj < 1 || jj > (double)m->nm) {
			size_t nm = m->nm;
			dva_model_free(m);
			return dva_fail(c, "range", "no mode %g: the model has modes 1 to %zu", jj,
			                nm);
		}
		m->zeta[(size_t)jj - 1] = z;
	}
	dva_session_replace_model(s, m);
	dva_session_model_cmd(s, c->cl->text);
	dva_out(s, "modes: damping %.4g on %zu mode%s\n", z, n, n == 1 ? "" : "s");
	return 0;
}

static const dva_argspec damping_args[] = {
    {.key = "zeta",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = 10,
     .flags = ARG_POSITIONAL | ARG_REQUIRED,
     .meta = "Z"},
    {.key = "range", .type = ARG_LABELS, .flags = ARG_POSITIONAL, .meta = "RANGE"},
    {0},
};

const dva_cmd_entry cmd_modes_damping_entry = {
    .name = "modes damping",
    .summary = "override the modal damping ratios",
    .help = "Sets the viscous damping ratio of the modes in RANGE (all when omitted) to Z.\n"
            "Example: modes damping 2% 1..4",
    .args = damping_args,
    .flags = CMD_DESIGN,
    .exec = exec_damping,
};

/* node ID | node near X Y [Z] */
static int exec_node(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	const dva_model *m = c->s->model;
	size_t i;
	double dist = NAN;
	const dva_argval *near = dva_arg(c, "near");
	if (near) {
		double x = near->num[0], y = near->num[1], z = near->n > 2 ? near->num[2] : 0;
		i = dva_model_nearest(m, x, y, z, near->n > 2);
		const dva_node *nd = &m->nodes[i];
		dist = sqrt((nd->x - x) * (nd->x - x) + (nd->y - y) * (nd->y - y) +
		            (near->n > 2 ? (nd->z - z) * (nd->z - z) : 0));
	} else if (dva_arg_node(c, "id", &i)) {
		return -1;
	}
	const dva_node *nd = &m->nodes[i];
	if (isnan(dist))
		dva_out(c->s, "node %ld at (%.6g, %.6g, %.6g) m\n", nd->label, nd->x, nd->y, nd->z);
	else
		dva_out(c->s, "node %ld at (%.6g, %.6g, %.6g) m, %.4g m away\n", nd->label, nd->x,
		        nd->y, nd->z, dist);
	static const char *const head[] = {"mode", "freq_hz", "phi", "phi_rel"};
	dva_table *t = dva_table_new(NULL, 4, head);
	if (!t)
		return dva_fail(c, NULL, "out of memory");
	for (size_t j = 0; j < m->nm; j++) {
		size_t r = dva_table_row(t);
		double pm = dva_model_phimax(m, j);
		dva_table_set(t, r, 0, "%zu", j + 1);
		dva_table_num(t, r, 1, m->freq[j]);
		dva_table_num(t, r, 2, dva_model_phi(m, i, j));
		dva_table_num(t, r, 3, pm > 0 ? dva_model_phi(m, i, j) / pm : NAN);
	}
	dva_emit_table(c->s, t);
	dva_table_free(t);
	return 0;
}

static const dva_argspec node_args[] = {
    {.key = "id",
     .type = ARG_LABELS,
     .flags = ARG_POSITIONAL | ARG_REQUIRED,
     .group = "which",
     .meta = "ID"},
    {.key = "near",
     .type = ARG_NUM,
     .dim = "m",
     .nmin = 2,
     .nmax = 3,
     .flags = ARG_REQUIRED,
     .group = "which",
     .meta = "X Y [Z]"},
    {0},
};

const dva_cmd_entry cmd_node_entry = {
    .name = "node",
    .summary = "coordinates and shape values at a node",
    .help = "node ID prints the node's coordinates and, per mode, phi and phi / max|phi|.\n"
            "node near X Y [Z] finds the node nearest to a point (in the x-y plane without Z).",
    .args = node_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_node,
};

/* antinode MODE */
static int exec_antinode(dva_ctx *c)
{
	if (dva_need_modes(c, NULL, "mode shapes"))
		return -1;
	size_t j;
	if (dva_arg_mode(c, "mode", &j))
		return -1;
	const dva_model *m = c->s->model;
	size_t i = dva_model_antinode(m, j);
	const dva_node *nd = &m->nodes[i];
	dva_out(c->s, "mode %zu (%.6g Hz): antinode node %ld at (%.6g, %.6g, %.6g) m, phi %.6g\n",
	        j + 1, m->freq[j], nd->label, nd->x, nd->y, nd->z, dva_model_phi(m, i, j));
	return 0;
}

static const dva_argspec antinode_args[] = {
    {.key = "mode",
     .type = ARG_INT,
     .lo = 1,
     .hi = 1e9,
     .flags = ARG_POSITIONAL | ARG_REQUIRED,
     .meta = "MODE"},
    {0},
};

const dva_cmd_entry cmd_antinode_entry = {
    .name = "antinode",
    .summary = "the node where a mode's |phi| is largest",
    .help = "antinode MODE: the node where |phi| of mode MODE (from 1) is largest - where an\n"
            "absorber for that mode works best.",
    .args = antinode_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_antinode,
};
