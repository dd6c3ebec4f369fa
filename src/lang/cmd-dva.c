/* Absorber commands: dva add, set, tune, on, off, del, clear, list.
 * Masses may be given directly or as the mass ratio mu of a target mode
 * (m = mu M_j / max|phi_j|^2, the paper's definition); tuning rules work on
 * the effective modal mass M_j / phi_j(node)^2 seen at the absorber's node. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../core/tuning-rules.h"
#include "../core/tuning.h"
#include "args.h"
#include "design.h"
#include "print.h"

static const char *rule_choices = "denhartog|hinf|h2|base|stability";

/* The mode an absorber at node i most likely targets: with a frequency, the
 * mode nearest to it among those the node sees; otherwise the mode the node
 * sees most strongly (largest phi_j(i)^2 / M_j). */
static long default_mode(const dva_model *m, size_t node, double f_hz)
{
	if (!(f_hz > 0))
		return dva_tune_pick_mode(m, node);
	long best = -1;
	for (size_t j = 0; j < m->nm; j++) {
		double p = dva_model_phi(m, node, j), pm = dva_model_phimax(m, j);
		if (!(pm > 0) || fabs(p) <= DVA_NODE_LINE_TOL * pm || dva_model_rigid(m, j))
			continue;
		if (best < 0 || fabs(log(m->freq[j] / f_hz)) < fabs(log(m->freq[best] / f_hz)))
			best = (long)j;
	}
	return best;
}

/* Sets a's frequency and damping by a rule for mode j at its node. */
static int tune_rule(dva_ctx *c, dva_absorber *a, const char *rule_word, long j, const char *key)
{
	dva_rule r;
	if (dva_rule_parse(rule_word, &r) != 0)
		return dva_fail(c, key, "unknown tuning rule '%s' (%s)", rule_word, rule_choices);
	if (dva_tune(c->s->model, a, r, j, -1, c->e))
		return dva_fail(c, key, "%s", c->e->msg);
	return 0;
}

/* On measured FRFs there is no mode: the one the driving-point FRF at node
 * shows within the band stands in for it (session.h dva_frf_mode). */
static int frf_pick(dva_ctx *c, size_t node, double *fr, double *zs, double *me)
{
	return dva_frf_mode(c, node, 0, 0, "node", fr, zs, me);
}

/* A rule on the picked mode: mu = m / m_eff, f and zeta from the 1-DOF rule. */
static int frf_tune(dva_ctx *c, dva_absorber *a, const char *rule_word, const char *key, double fr,
                    double zs, double me)
{
	dva_rule r;
	double ratio, za;
	if (dva_rule_parse(rule_word, &r) != 0)
		return dva_fail(c, key, "unknown tuning rule '%s' (%s)", rule_word, rule_choices);
	if (dva_rule_params(r, a->m / me, zs, &ratio, &za, c->e))
		return dva_fail(c, key, "%s", c->e->msg);
	dva_absorber_set_tuning(a, ratio * fr, za);
	return 0;
}

static int resolve_mode(dva_ctx *c, size_t node, double f_hz, long *j)
{
	if (dva_has(c, "mode")) {
		size_t k;
		if (dva_arg_mode(c, "mode", &k))
			return -1;
		*j = (long)k;
		return 0;
	}
	*j = default_mode(c->s->model, node, f_hz);
	if (*j < 0)
		return dva_fail(c, "node", "node %ld does not move in any mode",
		                c->s->model->nodes[node].label);
	return 0;
}

static int add_absorber(dva_session *s, const dva_absorber *a, dva_err *e)
{
	if (dva_grow((void **)&s->abs, &s->cap, s->na + 1, sizeof *s->abs, e))
		return -1;
	s->abs[s->na++] = *a;
	return 0;
}

/* dva add NAME node ID (mass KG | mu MU) [mode J] (freq HZ [zeta Z] | tune RULE | k N/m [c Ns/m])
 */
static int exec_add(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	dva_session *s = c->s;
	const dva_model *m = s->model;
	const char *name = dva_str(c, "name", "");
	if (!dva_valid_name(name))
		return dva_fail(
		    c, "name",
		    "bad absorber name '%s': a letter first, then letters, digits, _ - . "
		    "(at most %d; not 'all')",
		    name, DVA_NAMELEN - 1);
	if (dva_session_find_abs(s, name) >= 0)
		return dva_fail(c, "name", "there is already an absorber '%s'", name);
	dva_absorber a = {0};
	snprintf(a.name, sizeof a.name, "%s", name);
	a.on = 1;
	a.mode = -1;
	if (dva_arg_node(c, "node", &a.node))
		return -1;
	if (dva_has(c, "zeta") && !dva_has(c, "freq"))
		return dva_fail(c, "zeta",
		                "zeta goes with freq (a rule sets its own; with k give c)");
	if (dva_has(c, "c") && !dva_has(c, "k"))
		return dva_fail(c, "c", "c goes with k");
	long j = -1;
	int need_mode = dva_has(c, "mu") || dva_has(c, "tune") || dva_has(c, "mode");
	int frf = m->frf != NULL;
	double fr = 0, zs = 0, me = 0;
	if (frf && dva_has(c, "mode"))
		return dva_need_modes(c, "mode",
		                      "a mode number (mu and tune use the peak of the "
		                      "driving-point FRF)");
	if (frf && need_mode && frf_pick(c, a.node, &fr, &zs, &me))
		return -1;
	if (!frf && need_mode && resolve_mode(c, a.node, dva_num(c, "freq", 0), &j))
		return -1;
	a.mode = j;
	if (dva_has(c, "mu")) {
		a.m = frf ? dva_num(c, "mu", 0) * me
		          : dva_mu_to_mass(m, (size_t)j, dva_num(c, "mu", 0));
		if (!(a.m > 0) || !isfinite(a.m))
			return dva_fail(c, "mu", "mode %ld gives no mass for this mu", j + 1);
	} else {
		a.m = dva_num(c, "mass", 0);
	}
	if (dva_has(c, "freq")) {
		dva_absorber_set_tuning(&a, dva_num(c, "freq", 0), dva_num(c, "zeta", 0));
	} else if (dva_has(c, "tune")) {
		if (frf ? frf_tune(c, &a, dva_str(c, "tune", "denhartog"), "tune", fr, zs, me)
		        : tune_rule(c, &a, dva_str(c, "tune", "denhartog"), j, "tune"))
			return -1;
	} else {
		a.k = dva_num(c, "k", 0);
		a.c = dva_num(c, "c", 0);
	}
	if (dva_absorber_check(&a, m, c->e))
		return dva_fail(c, "name", "%s", c->e->msg);
	if (add_absorber(s, &a, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	return 0;
}

static const dva_argspec add_args[] = {
    {.key = "name", .type = ARG_WORD, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "NAME"},
    {.key = "node", .type = ARG_LABELS, .flags = ARG_REQUIRED, .meta = "ID"},
    {.key = "mass",
     .type = ARG_NUM,
     .dim = "kg",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .group = "m",
     .meta = "KG"},
    {.key = "mu",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = 100,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .group = "m",
     .meta = "MU"},
    {.key = "mode", .type = ARG_INT, .lo = 1, .hi = 1e9, .meta = "J"},
    {.key = "freq",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .group = "t",
     .meta = "HZ"},
    {.key = "tune",
     .type = ARG_CHOICE,
     .choices = "denhartog|hinf|h2|base|stability",
     .flags = ARG_REQUIRED,
     .group = "t",
     .meta = "RULE"},
    {.key = "k",
     .type = ARG_NUM,
     .dim = "N/m",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_REQUIRED | ARG_EXCL_LO,
     .group = "t",
     .meta = "N/M"},
    {.key = "zeta", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 10, .meta = "Z"},
    {.key = "c", .type = ARG_NUM, .dim = "Ns/m", .lo = 0, .hi = INFINITY, .meta = "NS/M"},
    {0},
};

const dva_cmd_entry cmd_dva_add_entry = {
    .name = "dva add",
    .summary = "attach an absorber at a node",
    .help = "The mass is KG, or MU times the scaled modal mass of mode J (M_j / max|phi_j|^2,\n"
            "as the paper defines the mass ratio). The tuning is a natural frequency HZ with\n"
            "damping ratio Z (default 0), a rule (tune denhartog|hinf|h2|base|stability) for\n"
            "mode J, or a raw stiffness k and damping c.\n"
            "Without 'mode', J is the mode nearest to HZ, or the one the node sees most\n"
            "strongly (largest phi_j(node)^2 / M_j).\n"
            "Damping convention: zeta = c / (2 m w_a), relative to the absorber's own\n"
            "frequency w_a = sqrt(k/m).\n"
            "Example: dva add a1 node 61 mu 0.05 mode 1 tune denhartog",
    .args = add_args,
    .flags = CMD_DESIGN,
    .exec = exec_add,
};

static dva_absorber *arg_absorber(dva_ctx *c, const char *key)
{
	long i = dva_session_find_abs(c->s, dva_str(c, key, ""));
	if (i < 0) {
		dva_fail(c, key, "no absorber '%s'", dva_str(c, key, ""));
		return NULL;
	}
	return &c->s->abs[i];
}

/* dva set NAME KEY VALUE ... */
static int exec_set(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	const dva_model *m = c->s->model;
	dva_absorber *ap = arg_absorber(c, "name");
	if (!ap)
		return -1;
	dva_absorber a = *ap;
	if ((dva_has(c, "k") || dva_has(c, "c")) && (dva_has(c, "freq") || dva_has(c, "zeta")))
		return dva_fail(c, dva_has(c, "k") ? "k" : "c", "give freq/zeta or k/c, not both");
	if (dva_has(c, "node") && dva_arg_node(c, "node", &a.node))
		return -1;
	if (dva_has(c, "mode")) {
		size_t k;
		if (dva_arg_mode(c, "mode", &k))
			return -1;
		a.mode = (long)k;
	}
	double f = dva_absorber_freq(&a), z = dva_absorber_zeta(&a);
	if (dva_has(c, "mu") && m->frf) {
		double fr, zs, me;
		if (frf_pick(c, a.node, &fr, &zs, &me))
			return -1;
		a.m = dva_num(c, "mu", 0) * me;
	} else if (dva_has(c, "mu")) {
		if (a.mode < 0)
			return dva_fail(c, "mu", "mu needs a target mode: give 'mode J'");
		a.m = dva_mu_to_mass(m, (size_t)a.mode, dva_num(c, "mu", 0));
	}
	if (dva_has(c, "mass"))
		a.m = dva_num(c, "mass", 0);
	/* a new mass keeps the tuning: same frequency and damping ratio */
	f = dva_num(c, "freq", f);
	z = dva_num(c, "zeta", z);
	dva_absorber_set_tuning(&a, f, z);
	if (dva_has(c, "k"))
		a.k = dva_num(c, "k", 0);
	if (dva_has(c, "c"))
		a.c = dva_num(c, "c", 0);
	if (dva_absorber_check(&a, m, c->e))
		return dva_fail(c, "name", "%s", c->e->msg);
	*ap = a;
	return 0;
}

static const dva_argspec set_args[] = {
    {.key = "name", .type = ARG_WORD, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "NAME"},
    {.key = "node", .type = ARG_LABELS, .meta = "ID"},
    {.key = "mass",
     .type = ARG_NUM,
     .dim = "kg",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .group = "m",
     .meta = "KG"},
    {.key = "mu",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = 100,
     .flags = ARG_EXCL_LO,
     .group = "m",
     .meta = "MU"},
    {.key = "mode", .type = ARG_INT, .lo = 1, .hi = 1e9, .meta = "J"},
    {.key = "freq",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .meta = "HZ"},
    {.key = "zeta", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 10, .meta = "Z"},
    {.key = "k",
     .type = ARG_NUM,
     .dim = "N/m",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .meta = "N/M"},
    {.key = "c", .type = ARG_NUM, .dim = "Ns/m", .lo = 0, .hi = INFINITY, .meta = "NS/M"},
    {0},
};

const dva_cmd_entry cmd_dva_set_entry = {
    .name = "dva set",
    .summary = "change an absorber's node, mass, tuning or damping",
    .help = "A new mass (mass or mu) keeps the natural frequency and damping ratio; a new freq\n"
            "or zeta keeps the mass; k and c set the spring and damper directly.\n"
            "Example: dva set a1 freq 9.6Hz zeta 12%",
    .args = set_args,
    .flags = CMD_DESIGN,
    .exec = exec_set,
};

/* dva tune NAME|all [rule R] [mode J] */
static int exec_tune(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	dva_session *s = c->s;
	if (s->model->frf && dva_has(c, "mode"))
		return dva_need_modes(c, "mode",
		                      "a mode number (the rule uses the peak of the "
		                      "driving-point FRF)");
	const char *name = dva_str(c, "name", "");
	const char *rule = dva_str(c, "rule", "denhartog");
	int all = strcmp(name, "all") == 0;
	if (!all && !arg_absorber(c, "name"))
		return -1;
	size_t done = 0;
	for (size_t i = 0; i < s->na; i++) {
		dva_absorber *a = &s->abs[i];
		if (!all && strcmp(a->name, name) != 0)
			continue;
		if (s->model->frf) {
			double fr, zs, me;
			if (frf_pick(c, a->node, &fr, &zs, &me) ||
			    frf_tune(c, a, rule, dva_has(c, "rule") ? "rule" : "name", fr, zs, me))
				return -1;
			dva_out(s,
			        "%s: %.6g Hz, zeta %.4g (%s, mu %.4g of the estimated %.4g kg)\n",
			        a->name, dva_absorber_freq(a), dva_absorber_zeta(a), rule,
			        a->m / me, me);
			done++;
			continue;
		}
		long j = a->mode;
		if (dva_has(c, "mode")) {
			size_t k;
			if (dva_arg_mode(c, "mode", &k))
				return -1;
			j = (long)k;
		} else if (j < 0) {
			j = default_mode(s->model, a->node, dva_absorber_freq(a));
			if (j < 0)
				return dva_fail(c, "name", "absorber %s: its node moves in no mode",
				                a->name);
		}
		if (tune_rule(c, a, rule, j, dva_has(c, "rule") ? "rule" : "name"))
			return -1;
		dva_out(s, "%s: %.6g Hz, zeta %.4g (%s, mode %ld)\n", a->name, dva_absorber_freq(a),
		        dva_absorber_zeta(a), rule, j + 1);
		done++;
	}
	if (!done)
		return dva_fail(c, "name", "no absorbers to tune");
	return 0;
}

static const dva_argspec tune_args[] = {
    {.key = "name", .type = ARG_WORD, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "NAME|all"},
    {.key = "rule",
     .type = ARG_CHOICE,
     .choices = "denhartog|hinf|h2|base|stability",
     .meta = "RULE"},
    {.key = "mode", .type = ARG_INT, .lo = 1, .hi = 1e9, .meta = "J"},
    {0},
};

const dva_cmd_entry cmd_dva_tune_entry = {
    .name = "dva tune",
    .summary = "tune absorbers by a rule on their target mode",
    .help = "Rules (mu = m / (M_j / phi_j(node)^2), the effective mass ratio at the node;\n"
            "f = f_a / f_j; zeta relative to the absorber's own frequency):\n"
            "  denhartog  fixed points: f = 1/(1+mu), zeta = sqrt(3 mu / (8 (1+mu)))\n"
            "  hinf       exact H-infinity (Nishihara-Asami); numerical for a damped mode\n"
            "  h2         white-noise force: f = sqrt(1+mu/2)/(1+mu), zeta = "
            "sqrt(mu(4+3mu)/(8(1+mu)(2+mu)))\n"
            "  base       base excitation (Warburton): f = sqrt(1-mu/2)/(1+mu)\n"
            "  stability  maximum stability (Sadek et al.), uses the mode's damping\n"
            "The paper's Eq. (16) measures damping against the primary's frequency; it\n"
            "differs from dva's zeta by the factor (1+mu).",
    .args = tune_args,
    .flags = CMD_DESIGN,
    .exec = exec_tune,
};

static int set_on(dva_ctx *c, int on)
{
	dva_session *s = c->s;
	const char *name = dva_str(c, "name", "");
	if (strcmp(name, "all") == 0) {
		for (size_t i = 0; i < s->na; i++)
			s->abs[i].on = on;
		return 0;
	}
	dva_absorber *a = arg_absorber(c, "name");
	if (!a)
		return -1;
	a->on = on;
	return 0;
}

static int exec_on(dva_ctx *c)
{
	return set_on(c, 1);
}

static int exec_off(dva_ctx *c)
{
	return set_on(c, 0);
}

static const dva_argspec onoff_args[] = {
    {.key = "name", .type = ARG_WORD, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "NAME|all"},
    {0},
};

const dva_cmd_entry cmd_dva_on_entry = {
    .name = "dva on",
    .summary = "let an absorber (or all) act again",
    .help = "dva on NAME|all",
    .args = onoff_args,
    .flags = CMD_DESIGN,
    .exec = exec_on,
};

const dva_cmd_entry cmd_dva_off_entry = {
    .name = "dva off",
    .summary = "keep an absorber (or all) but leave it out of the response",
    .help = "dva off NAME|all",
    .args = onoff_args,
    .flags = CMD_DESIGN,
    .exec = exec_off,
};

/* dva del NAME ... */
static int exec_del(dva_ctx *c)
{
	dva_session *s = c->s;
	const dva_argval *v = dva_arg(c, "names");
	for (int k = 0; k < v->n; k++)
		if (dva_session_find_abs(s, v->str[k]) < 0) {
			c->where = v->tok[k];
			return dva_err_set(c->e, "no absorber '%s'", v->str[k]);
		}
	for (int k = 0; k < v->n; k++) {
		long i = dva_session_find_abs(s, v->str[k]);
		if (i < 0)
			continue;
		memmove(&s->abs[i], &s->abs[i + 1], (s->na - (size_t)i - 1) * sizeof s->abs[0]);
		s->na--;
	}
	return 0;
}

static const dva_argspec del_args[] = {
    {.key = "names",
     .type = ARG_WORD,
     .flags = ARG_POSITIONAL | ARG_REQUIRED | ARG_REST,
     .meta = "NAME"},
    {0},
};

const dva_cmd_entry cmd_dva_del_entry = {
    .name = "dva del",
    .summary = "remove absorbers",
    .help = "dva del NAME ... (up to 8 names at a time)",
    .args = del_args,
    .flags = CMD_DESIGN,
    .exec = exec_del,
};

static int exec_clear(dva_ctx *c)
{
	c->s->na = 0;
	return 0;
}

static const dva_argspec no_args[] = {{0}};

const dva_cmd_entry cmd_dva_clear_entry = {
    .name = "dva clear",
    .summary = "remove every absorber",
    .help = "dva clear",
    .args = no_args,
    .flags = CMD_DESIGN,
    .exec = exec_clear,
};

/* The absorbers as a table (dva list, export dvas). */
dva_table *dva_absorbers_table(const dva_session *s)
{
	const dva_model *m = s->model;
	static const char *const head[] = {"name",
	                                   "node",
	                                   "mass_kg",
	                                   "freq_hz",
	                                   "zeta",
	                                   "k",
	                                   "c",
	                                   "mode",
	                                   "mu",
	                                   "on",
	                                   "static_defl_mm",
	                                   "stroke_m",
	                                   "spring_force_n",
	                                   "worst_hz",
	                                   "grid_stroke_m",
	                                   "grid_force_n",
	                                   "grid_worst_hz",
	                                   "stroke_use_pct",
	                                   "force_use_pct"};
	char title[256];
	snprintf(
	    title, sizeof title,
	    "absorbers (zeta = c / (2 m w_a), relative to the absorber's own frequency;\n"
	    "stroke and spring force at the frequency of the largest stroke in the band, and over\n"
	    "the whole grid (grid_*), per %s)",
	    s->motion ? "1 m/s^2 of input acceleration" : "1 N at each input");
	/* the use of the limits only when there are limits */
	int use = s->limit_stroke > 0 || s->limit_force > 0;
	/* the catalogue's lines of each absorber's values, last, when there is one */
	int cat = s->cat.path[0] != 0;
	/* under the loaded input signal, with one: the rms and expected peak */
	int sig = m && s->signal && !s->signal->at_output;
	size_t nbase = use ? 19 : 17, nh = nbase + (sig ? 3 : 0) + (size_t)cat;
	const char *hd[24];
	memcpy(hd, head, sizeof head);
	if (sig)
		hd[nbase] = "sig_stroke_rms_m", hd[nbase + 1] = "sig_stroke_peak_m",
		hd[nbase + 2] = "sig_force_peak_n";
	if (cat)
		hd[nh - 1] = "catalogue";
	dva_table *t = dva_table_new(title, nh, hd);
	if (!t)
		return NULL;
	double *f = NULL;
	size_t nf = 0;
	double lo = 0, hi = 0;
	double complex *X = NULL;
	dva_excitation x;
	dva_err e;
	/* the motion of each attachment node with every active absorber in place */
	int have = m && s->na && dva_session_excitation(s, &x, &e) == 0 &&
	           dva_session_freqs(s, &f, &nf, &e) == 0 && (X = malloc(nf * sizeof *X)) != NULL;
	if (have)
		dva_session_band(s, f, nf, &lo, &hi);
	for (size_t i = 0; i < s->na; i++) {
		const dva_absorber *a = &s->abs[i];
		size_t r = dva_table_row(t);
		double wa = 2 * M_PI * dva_absorber_freq(a);
		dva_table_set(t, r, 0, "%s", a->name);
		dva_table_set(t, r, 1, "%ld", m ? m->nodes[a->node].label : 0L);
		dva_table_num(t, r, 2, a->m);
		dva_table_num(t, r, 3, dva_absorber_freq(a));
		dva_table_num(t, r, 4, dva_absorber_zeta(a));
		dva_table_num(t, r, 5, a->k);
		dva_table_num(t, r, 6, a->c);
		if (a->mode >= 0 && m) {
			dva_table_set(t, r, 7, "%ld", a->mode + 1);
			dva_table_num(t, r, 8, dva_mass_to_mu(m, (size_t)a->mode, a->m));
		}
		dva_table_set(t, r, 9, "%s", a->on ? "yes" : "no");
		dva_table_num(t, r, 10, 1e3 * 9.80665 / (wa * wa));
		if (!have || !a->on)
			continue;
		dva_excitation xa = x;
		xa.out = a->node;
		xa.kind = DVA_RECEPTANCE;
		int rc = dva_session_response(s, s->abs, s->na, &xa, f, nf, X,
		                              (double)i / (double)s->na, 1.0 / (double)s->na, &e);
		if (rc == DVA_CANCELLED)
			have = 0; /* Ctrl-C: the callers fail, having seen the flag */
		if (rc != 0)
			continue;
		double best = -1, bf = 0, bforce = 0, gbest = -1, gf = 0;
		for (size_t q = 0; q < nf; q++) {
			double w = 2 * M_PI * f[q];
			/* relative motion of the mass against its node: X w^2 m / (k - w^2 m + i w
			 * c) */
			double complex rel =
			    X[q] * w * w * a->m / (a->k - w * w * a->m + I * w * a->c);
			double st = cabs(rel);
			if (s->motion && w > 0)
				st /=
				    w * w; /* per unit input acceleration instead of displacement */
			if (st > gbest) {
				gbest = st;
				gf = f[q];
			}
			if (f[q] < lo || f[q] > hi)
				continue;
			if (st > best) {
				best = st;
				bf = f[q];
				bforce = a->k * st;
			}
		}
		if (best >= 0) {
			dva_table_num(t, r, 11, best);
			dva_table_num(t, r, 12, bforce);
			dva_table_num(t, r, 13, bf);
		}
		if (gbest >= 0) {
			dva_table_num(t, r, 14, gbest);
			dva_table_num(t, r, 15, a->k * gbest);
			dva_table_num(t, r, 16, gf);
			/* the use of the limits (limit), over the whole grid */
			if (use && s->limit_stroke > 0)
				dva_table_set(t, r, 17, "%.1f", 100 * gbest / s->limit_stroke);
			if (use && s->limit_force > 0)
				dva_table_set(t, r, 18, "%.1f",
				              100 * a->k * gbest / s->limit_force);
		}
		if (sig && rc == 0) {
			/* the node's motion over the input's, through the signal's PSD */
			dva_excitation xt = x;
			xt.out = a->node;
			xt.kind = DVA_TRANSMISSIBILITY;
			double *gw = NULL, dur = 0, srms, speak;
			size_t k0 = 0;
			while (k0 < nf && !(f[k0] > 0))
				k0++;
			if (dva_session_response(s, s->abs, s->na, &xt, f + k0, nf - k0, X, 0, 1,
			                         &e) == 0 &&
			    dva_signal_weights(s, f + k0, nf - k0, &gw, &dur, &e) == 0) {
				dva_spectral_stroke(f + k0, gw, nf - k0, X, a->m, a->k, a->c, dur,
				                    &srms, &speak);
				dva_table_num(t, r, nbase, srms);
				dva_table_num(t, r, nbase + 1, speak);
				dva_table_num(t, r, nbase + 2, a->k * speak);
				double st = s->limit_under == 2 ? srms : speak;
				if (use && s->limit_under && s->limit_stroke > 0)
					dva_table_set(t, r, 17, "%.1f", 100 * st / s->limit_stroke);
				if (use && s->limit_under && s->limit_force > 0)
					dva_table_set(t, r, 18, "%.1f",
					              100 * a->k * st / s->limit_force);
			}
			free(gw);
		}
		if (cat) {
			long jm = dva_catalogue_find(&s->cat, DVA_CAT_M, a->m),
			     jk = dva_catalogue_find(&s->cat, DVA_CAT_K, a->k),
			     jc = dva_catalogue_find(&s->cat, DVA_CAT_C, a->c);
			if (jm < 0 || jk < 0 || (s->cat.n[DVA_CAT_C] && jc < 0))
				dva_table_set(t, r, nh - 1, "none");
			else if (s->cat.n[DVA_CAT_C])
				dva_table_set(
				    t, r, nh - 1, "m:%ld k:%ld c:%ld", s->cat.line[DVA_CAT_M][jm],
				    s->cat.line[DVA_CAT_K][jk], s->cat.line[DVA_CAT_C][jc]);
			else
				dva_table_set(t, r, nh - 1, "m:%ld k:%ld",
				              s->cat.line[DVA_CAT_M][jm],
				              s->cat.line[DVA_CAT_K][jk]);
		}
	}
	free(f);
	free(X);
	return t;
}

static int exec_list(dva_ctx *c)
{
	dva_table *t = dva_absorbers_table(c->s);
	if (!t)
		return dva_fail(c, NULL, "out of memory");
	if (dva_interrupted(c->s)) {
		dva_table_free(t);
		return dva_fail(c, NULL, "interrupted (Ctrl-C) while computing the strokes");
	}
	dva_emit_table(c->s, t);
	dva_table_free(t);
	return 0;
}

const dva_cmd_entry cmd_dva_list_entry = {
    .name = "dva list",
    .summary = "table of absorbers (the paper's Tab. 2 and what it takes to build them)",
    .help = "Columns: name, node, mass_kg, freq_hz, zeta, k (N/m), c (Ns/m), mode (target,\n"
            "from 1), mu (m / (M_j / max|phi_j|^2)), on, static_defl_mm (g / w_a^2: how far the\n"
            "spring sags under the absorber's weight), stroke_m and spring_force_n (the\n"
            "amplitude of the mass's motion relative to its node, and k times it, at worst_hz,\n"
            "the frequency in the band where that stroke is largest; per 1 N at each input\n"
            "node, or per 1 m/s^2 of input acceleration for motion input); grid_stroke_m,\n"
            "grid_force_n and grid_worst_hz the same over the whole frequency grid (a stroke\n"
            "can be largest outside the band, e.g. at a resonance below it); stroke_use_pct and\n"
            "force_use_pct (when limits are set): grid_stroke_m and grid_force_n in per cent of\n"
            "the limits (limit).\n"
            "zeta = c / (2 m w_a), relative to the absorber's own frequency w_a = sqrt(k/m).",
    .args = no_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_list,
};
