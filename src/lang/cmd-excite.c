/* Excitation and response commands: input and output nodes, the response
 * kind, the frequency grid and the band that reports and objectives use. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"

/* input node ID[,ID...] [force|motion] */
static int exec_input(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	const dva_argval *v = dva_arg(c, "node");
	if (v->nlist > DVA_MAX_INPUTS)
		return dva_fail(c, "node", "at most %d input nodes", DVA_MAX_INPUTS);
	long labels[DVA_MAX_INPUTS];
	for (size_t i = 0; i < v->nlist; i++) {
		size_t k;
		if (dva_label_node(c, "node", v->list[i], &k))
			return -1;
		labels[i] = (long)v->list[i];
		for (size_t q = 0; q < i; q++)
			if (labels[q] == labels[i])
				return dva_fail(c, "node", "node %ld is listed twice", labels[i]);
	}
	/* the load case: one value per input (a single value stands for all) */
	static const char *const keys[] = {"scale", "delay", "positions"};
	double vals[3][DVA_MAX_INPUTS];
	int given[3];
	for (int k = 0; k < 3; k++) {
		const dva_argval *a = dva_arg(c, keys[k]);
		given[k] = a && a->present;
		for (size_t i = 0; i < v->nlist; i++)
			vals[k][i] = k == 0 ? 1 : 0;
		if (!given[k])
			continue;
		if (a->nlist != 1 && a->nlist != v->nlist)
			return dva_fail(c, keys[k],
			                "%s needs one value per input node (%zu), got %zu", keys[k],
			                v->nlist, a->nlist);
		for (size_t i = 0; i < v->nlist; i++) {
			vals[k][i] = a->list[a->nlist == 1 ? 0 : i];
			if (!isfinite(vals[k][i]))
				return dva_fail(c, keys[k], "%s must be finite numbers", keys[k]);
		}
	}
	int speed = dva_has(c, "speed");
	if (speed != given[2])
		return dva_fail(c, speed ? "speed" : "positions",
		                "speed and positions go together (delay = position / speed)");
	if (speed && given[1])
		return dva_fail(c, "delay", "give either delays or a speed and positions");
	int partial = dva_has(c, "coherence") || dva_has(c, "coherence-decay");
	if (dva_has(c, "seed") && !partial)
		return dva_fail(c, "seed",
		                "seed draws the partially coherent inputs: give coherence "
		                "or coherence-decay with it");
	if (partial && v->nlist < 2)
		return dva_fail(c, dva_has(c, "coherence") ? "coherence" : "coherence-decay",
		                "coherence is between inputs: give two or more input nodes");
	dva_session *s = c->s;
	memcpy(s->in_label, labels, v->nlist * sizeof labels[0]);
	s->nin = v->nlist;
	s->motion = dva_has(c, "motion");
	s->lc = speed ? 2 : given[0] || given[1] || partial ? 1 : 0;
	s->lc_partial = partial;
	s->lc_coh = dva_num(c, "coherence", 1);
	s->lc_decay = dva_num(c, "coherence-decay", 0);
	s->lc_seed = (unsigned long)dva_num(c, "seed", 1);
	s->lc_speed = speed ? dva_num(c, "speed", 1) : 0;
	memcpy(s->lc_scale, vals[0], v->nlist * sizeof vals[0][0]);
	memcpy(s->lc_delay, vals[1], v->nlist * sizeof vals[1][0]);
	memcpy(s->lc_pos, vals[2], v->nlist * sizeof vals[2][0]);
	return 0;
}

static const dva_argspec input_args[] = {
    {.key = "node", .type = ARG_LABELS, .flags = ARG_REQUIRED, .meta = "ID[,ID...]"},
    {.key = "force", .type = ARG_FLAG, .group = "how"},
    {.key = "motion", .type = ARG_FLAG, .group = "how"},
    {.key = "scale", .type = ARG_LIST, .meta = "S[,S...]"},
    {.key = "delay", .type = ARG_LIST, .dim = "s", .meta = "T[,T...]"},
    {.key = "speed", .type = ARG_NUM, .lo = 0, .hi = INFINITY, .flags = ARG_EXCL_LO, .meta = "M/S"},
    {.key = "positions", .type = ARG_LIST, .dim = "m", .meta = "P[,P...]"},
    {.key = "coherence", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 1, .meta = "G"},
    {.key = "coherence-decay", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 1e6, .meta = "A"},
    {.key = "seed", .type = ARG_NUM, .dim = "", .lo = 0, .hi = 4294967295.0, .meta = "N"},
    {0},
};

const dva_cmd_entry cmd_input_entry = {
    .name = "input",
    .summary = "where the structure is excited: force or prescribed motion",
    .help = "force (default): a unit harmonic force at each input node.\n"
            "motion: the input nodes move together with a prescribed harmonic motion (the air\n"
            "springs of the paper); the response is then relative to that motion.\n"
            "A load case gives each input its own amplitude and phase, scale_b e^(-i w delay_b):\n"
            "  scale S,...      amplitude per input (default 1)\n"
            "  delay T,...      time delay per input, s (default 0)\n"
            "  speed V positions P,...   delays P_b / V: the same track met at positions P_b\n"
            "                   (m, along the direction of travel) at V m/s\n"
            "With motion the inputs then move by scale_b e^(-i w delay_b) X and the output is\n"
            "x_o = H_ob H_bb^-1 x_b over X (coupled receptances, absorbers included); with force\n"
            "the forces carry the weights. One value stands for every input. A new 'input'\n"
            "without them puts the inputs back in phase. 'sweep speed' varies V.\n"
            "Partially coherent inputs, for comfort from a signal at input: coherence G (0..1)\n"
            "and coherence-decay A make gamma_ab(f) = G exp(-A f |T_a - T_b|) (T the delays);\n"
            "comfort then drives the first input with the signal and the others with seeded\n"
            "copies of its spectrum mixed to that coherence (seed N, default 1). The frequency\n"
            "responses (solve, peaks, the optimiser's band) take the inputs fully coherent.\n"
            "Default input when none is set: the antinode of the first elastic mode.\n"
            "Example: input node 57,449,91,483 motion speed 97.2 positions 0,2.5,17.5,20",
    .args = input_args,
    .flags = CMD_DESIGN,
    .exec = exec_input,
};

/* output node ID */
static int exec_output(dva_ctx *c)
{
	size_t k;
	if (dva_arg_node(c, "node", &k))
		return -1;
	if (dva_arg(c, "node")->nlist != 1)
		return dva_fail(c, "node", "one output node");
	c->s->out_label = c->s->model->nodes[k].label;
	c->s->has_out = 1;
	return 0;
}

static const dva_argspec output_args[] = {
    {.key = "node", .type = ARG_LABELS, .flags = ARG_REQUIRED, .meta = "ID"},
    {0},
};

const dva_cmd_entry cmd_output_entry = {
    .name = "output",
    .summary = "the node whose response is computed",
    .help = "Default output when none is set: the antinode of the first elastic mode.",
    .args = output_args,
    .flags = CMD_DESIGN,
    .exec = exec_output,
};

/* response KIND */
static int exec_response(dva_ctx *c)
{
	const char *k = dva_str(c, "kind", "receptance");
	static const struct {
		const char *name;
		dva_resp_kind kind;
	} kinds[] = {{"receptance", DVA_RECEPTANCE},
	             {"mobility", DVA_MOBILITY},
	             {"accelerance", DVA_ACCELERANCE},
	             {"transmissibility", DVA_TRANSMISSIBILITY},
	             {"relative", DVA_RELATIVE}};
	for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
		if (!strcmp(k, kinds[i].name))
			c->s->kind = kinds[i].kind;
	return 0;
}

static const dva_argspec response_args[] = {
    {.key = "kind",
     .type = ARG_CHOICE,
     .choices = "receptance|mobility|accelerance|transmissibility|relative",
     .flags = ARG_POSITIONAL | ARG_REQUIRED},
    {0},
};

const dva_cmd_entry cmd_response_entry = {
    .name = "response",
    .summary = "the response kind: receptance, mobility, accelerance, transmissibility, relative",
    .help = "receptance m/N, mobility m/(N s), accelerance m/(N s^2): output over input force.\n"
            "transmissibility: output acceleration over input acceleration; with force input\n"
            "H_oi / H_ii (H_ii the mean response of the input nodes under the same forces), with\n"
            "motion input the ratio under the prescribed motion.\n"
            "relative (motion input only): the output's displacement relative to the input's,\n"
            "over the input's, (x_o - x_b) / x_b: the stroke of a base-excited structure (an SDOF\n"
            "on its support: r^2 / (1 - r^2 + 2 i zeta r), r = f / f_n); with a load case,\n"
            "against the reference motion.",
    .args = response_args,
    .flags = CMD_DESIGN,
    .exec = exec_response,
};

/* freq FMIN FMAX [step DF | points N] [log] */
static int exec_freq(dva_ctx *c)
{
	dva_grid g = {0};
	g.fmin = dva_num(c, "fmin", 0);
	g.fmax = dva_num(c, "fmax", 0);
	g.log = dva_has(c, "log");
	if (!(g.fmax > g.fmin))
		return dva_fail(c, "fmax", "FMAX must be above FMIN");
	if (g.log && !(g.fmin > 0))
		return dva_fail(c, "fmin", "a logarithmic grid needs FMIN > 0");
	if (dva_has(c, "step")) {
		if (g.log)
			return dva_fail(c, "step", "a logarithmic grid takes points, not step");
		g.step = dva_num(c, "step", 0);
		double n = floor((g.fmax - g.fmin) / g.step + 1e-9) + 1;
		if (n > 1e7)
			return dva_fail(c, "step", "that makes %.0f frequencies (at most 10000000)",
			                n);
		if (n < 2)
			return dva_fail(c, "step", "the step is larger than the range");
	} else {
		g.points = (size_t)dva_num(c, "points", 2000);
	}
	double *f;
	size_t nf;
	if (dva_grid_make(&g, &f, &nf, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	free(f);
	if (c->s->confined && nf > DVA_CONFINED_GRID)
		return dva_fail(c, NULL,
		                "a confined session takes grids up to %d points (this is %zu)",
		                DVA_CONFINED_GRID, nf);
	c->s->grid = g;
	return 0;
}

static const dva_argspec freq_args[] = {
    {.key = "fmin",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_POSITIONAL | ARG_REQUIRED,
     .meta = "FMIN"},
    {.key = "fmax",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_POSITIONAL | ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "FMAX"},
    {.key = "step",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .group = "spacing",
     .meta = "DF"},
    {.key = "points", .type = ARG_INT, .lo = 2, .hi = 1e7, .group = "spacing", .meta = "N"},
    {.key = "log", .type = ARG_FLAG},
    {0},
};

const dva_cmd_entry cmd_freq_entry = {
    .name = "freq",
    .summary = "the frequency grid",
    .help = "Linear from FMIN to FMAX in steps of DF, or N points (default 2000) including both\n"
            "ends; 'log' spaces N points logarithmically. Without a grid dva uses 2000 points\n"
            "from half the lowest mode to max(1.2 x highest mode, 2 x lowest mode).",
    .args = freq_args,
    .flags = CMD_DESIGN,
    .exec = exec_freq,
};

/* band FLO FHI */
static int exec_band(dva_ctx *c)
{
	double lo = dva_num(c, "flo", 0), hi = dva_num(c, "fhi", 0);
	if (!(hi > lo))
		return dva_fail(c, "fhi", "FHI must be above FLO");
	/* a band without a point of the grid in it leaves every later command
	 * that reads the band to fail: refuse it here, where the cause is */
	dva_grid g = c->s->grid;
	if (!(g.fmax > 0) && c->s->model)
		dva_session_default_grid(c->s, &g);
	if (g.fmax > 0 && (lo > g.fmax || hi < g.fmin))
		return dva_fail(c, "flo",
		                "the band %g .. %g Hz lies outside the frequency grid %g .. %g Hz "
		                "(set the grid with freq first)",
		                lo, hi, g.fmin, g.fmax);
	c->s->band_lo = lo;
	c->s->band_hi = hi;
	return 0;
}

static const dva_argspec band_args[] = {
    {.key = "flo",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_POSITIONAL | ARG_REQUIRED,
     .meta = "FLO"},
    {.key = "fhi",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_POSITIONAL | ARG_REQUIRED | ARG_EXCL_LO,
     .meta = "FHI"},
    {0},
};

const dva_cmd_entry cmd_band_entry = {
    .name = "band",
    .summary = "the band that solve, peaks and the optimiser look at",
    .help = "band FLO FHI: the frequency band (Hz) of reports and objectives; the whole grid\n"
            "when no band is set. The band must overlap the frequency grid (set freq first).",
    .args = band_args,
    .flags = CMD_DESIGN,
    .exec = exec_band,
};
