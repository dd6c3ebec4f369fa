/* Measured FRFs as the model: `load frf` (UFF dataset 58 or CSV, through
 * src/io/frf-load.c). The FRF model takes the modal model's place: absorbers
 * at its measured points, solved on its own lines by the same coupling. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../io/io.h"
#include "print.h"

static void on_warn(void *data, const char *msg)
{
	dva_warn((dva_session *)data, "%s", msg);
}

/* The table onto lines df apart from the first measured line to the last
 * (load frf ... interpolate DF). */
static int interpolate(dva_ctx *c, dva_model *m, double df)
{
	const dva_frf *r = m->frf;
	double lo = r->f[0], hi = r->f[r->nf - 1];
	double span = (hi - lo) / df;
	if (span > 2e6)
		return dva_fail(c, "interpolate",
		                "%.6g Hz apart over %.6g .. %.6g Hz is %.3g lines (at most 2e6)",
		                df, lo, hi, span);
	size_t n = (size_t)floor(span * (1 + 1e-12)) + 1;
	double *f = malloc(n * sizeof *f);
	if (!f)
		return dva_fail(c, "interpolate", "out of memory");
	for (size_t i = 0; i < n; i++)
		f[i] = fmin(lo + df * (double)i, hi);
	dva_frf *o = dva_frf_resample(r, f, n, DVA_FRF_CUBIC, c->e);
	free(f);
	if (!o)
		return dva_fail(c, "interpolate", "%s", c->e->msg);
	dva_frf_free(m->frf);
	m->frf = o;
	size_t len = strlen(m->source);
	snprintf(m->source + len, sizeof m->source - len, ", interpolated %g Hz apart", df);
	return 0;
}

static int exec_load_frf(dva_ctx *c)
{
	dva_load_opts o;
	dva_load_opts_init(&o);
	o.format = dva_str(c, "format", NULL);
	const char *dof = dva_str(c, "dof", NULL);
	if (dof) {
		dva_dof_parse(dof, &o.dof);
		o.dof_given = 1;
	}
	o.warn = on_warn;
	o.averages = (long)dva_num(c, "averages", 0);
	o.progress_data = c->s;
	o.cancel = (volatile int *)c->s->interrupt;
	int as = -1;
	const char *k = dva_str(c, "as", NULL);
	if (k)
		as = !strcmp(k, "mobility")      ? DVA_MOBILITY
		     : !strcmp(k, "accelerance") ? DVA_ACCELERANCE
		                                 : DVA_RECEPTANCE;
	const char *path = dva_str(c, "file", "");
	long id = (long)dva_num(c, "id", 0);
	if (id && o.format && !strcmp(o.format, "csv"))
		return dva_fail(c, "id",
		                "id picks datasets 58 of a universal file, not CSV columns");
	dva_model *m = dva_io_load_frf(path, &o, as, id, c->e);
	if (!m)
		return dva_fail(c, "file", "%s", c->e->msg);
	double df = dva_num(c, "interpolate", 0);
	if (df > 0 && interpolate(c, m, df)) {
		dva_model_free(m);
		return -1;
	}
	dva_session_set_model(c->s, m, c->cl->text);
	/* the lines are the measurement's: no grid of another model narrows them */
	memset(&c->s->grid, 0, sizeof c->s->grid);
	c->s->band_lo = c->s->band_hi = 0;
	const dva_frf *r = m->frf;
	size_t meas = 0, rec = 0;
	for (size_t i = 0; i < r->np * r->np; i++)
		meas += r->have[i] == DVA_FRF_MEASURED, rec += r->have[i] == DVA_FRF_RECIPROCAL;
	dva_out(c->s,
	        "model: measured FRFs at %zu points (%zu measured, %zu by reciprocity), %zu "
	        "lines %.6g .. %.6g Hz, dof %s, from %s\n",
	        m->nn, meas, rec, r->nf, r->f[0], r->f[r->nf - 1], dva_dof_name(m->dof), path);
	char line[1024];
	size_t n = 0;
	n += (size_t)snprintf(line, sizeof line, "points:");
	for (size_t p = 0; p < m->nn && n < sizeof line - 40; p++) {
		size_t have = 0;
		for (size_t q = 0; q < m->nn; q++)
			have += r->have[p * m->nn + q] != DVA_FRF_MISSING;
		n += (size_t)snprintf(line + n, sizeof line - n, " %ld (%zu of %zu)",
		                      m->nodes[p].label, have, m->nn);
	}
	if (r->nf_meas)
		dva_out(
		    c->s,
		    "%s; no modes: the response is known inside %.6g .. %.6g Hz only, "
		    "on lines %.6g Hz apart interpolated from the %zu measured (a cubic in H or "
		    "1/H): estimated error up to %.3g %% of |H| (H_%ld,%ld at %.6g Hz)\n",
		    line, r->meas_lo, r->meas_hi, df, r->nf_meas, 100 * r->ierr,
		    m->nodes[r->ierr_a].label, m->nodes[r->ierr_b].label, r->ierr_f);
	else
		dva_out(c->s, "%s; no modes: the response is known on these lines only\n", line);
	return 0;
}

static const dva_argspec load_frf_args[] = {
    {.key = "file",
     .type = ARG_FILE,
     .flags = ARG_POSITIONAL | ARG_REQUIRED | ARG_READ,
     .meta = "FILE"},
    {.key = "format", .type = ARG_CHOICE, .choices = "uff|csv"},
    {.key = "as", .type = ARG_CHOICE, .choices = "receptance|mobility|accelerance"},
    {.key = "dof", .type = ARG_CHOICE, .choices = "z|x|y"},
    {.key = "id", .type = ARG_INT, .lo = 1, .hi = 2e9, .meta = "N"},
    {.key = "averages", .type = ARG_INT, .lo = 1, .hi = 1e9, .meta = "N"},
    {.key = "interpolate",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = 1e9,
     .flags = ARG_EXCL_LO,
     .meta = "DF"},
    {0},
};

const dva_cmd_entry cmd_load_frf_entry = {
    .name = "load frf",
    .summary = "design on measured FRFs (UFF dataset 58 or CSV) instead of a modal model",
    .help =
        "The FRFs between the input, the output and the attachment points take the place\n"
        "of the modal sums: with absorbers the response is H_oi - H_oP (H_PP + diag R)^-1 H_Pi,\n"
        "R = 1/(k + i w c) - 1/(w^2 m), on the file's own frequency lines (no interpolation\n"
        "unless asked: interpolate DF).\n"
        "FILE.unv/.uff: every dataset 58 of function type 4 (FRF), ASCII or binary, its\n"
        "response and reference nodes the points, converted to receptance by its ordinate\n"
        "type (8 displacement, 11 velocity, 12 acceleration over 13 force) and its units;\n"
        "rotational DOFs are neglected (said), one translation is kept (dof, else the\n"
        "first FRF's); a coherence (type 6) is shown and, with the number of averages n_d\n"
        "(averages N, or an ID line's 'averaging-10', '20 avg'), carried as the random\n"
        "error of |H|, sqrt(1 - g2) / (|g| sqrt(2 n_d)) (Bendat & Piersol), into the noise\n"
        "note of solve and peaks. FILE.csv: a header\n"
        "freq_hz,H3_1_re,H3_1_im,... (H<out>_<in>: x at\n"
        "node out per force at node in) with _re/_im or _mag and _deg or _rad columns, SI.\n"
        "  as KIND   the ordinates are receptance (CSV default), mobility or accelerance\n"
        "  dof z|x|y the direction to keep from a universal file\n"
        "  averages N  the averages behind each FRF (for a coherence's random error)\n"
        "  id N      only the datasets 58 of function ID N (export frf writes the bare\n"
        "            response as ID 1, the one with absorbers as ID 2)\n"
        "  interpolate DF  lines DF Hz apart from the first measured line to the last,\n"
        "            each entry interpolated between the measured lines: a cubic through\n"
        "            the four nearest lines in H, or in 1/H where that is smoother (near a\n"
        "            resonance: one mode's 1/H is a quadratic in f, so a peak between lines\n"
        "            is kept, where a straight line through H cuts it). Never outside the\n"
        "            measured band. The estimated error (the cubic against the quadratics\n"
        "            through three of its lines, relative to |H| where |H| is above 1 % of\n"
        "            its largest) is shown, and every result on these lines says so.\n"
        "A missing H_ab is taken as H_ba (reciprocity, said); where both are measured each is\n"
        "used as measured and their largest difference is shown. Lines at 0 Hz are left out.\n"
        "Then input, output, dva add (mass and freq, k and c, or mu and tune on the mode the\n"
        "driving-point FRF shows: the peak line, half-power damping and the effective mass\n"
        "1 / (2 zeta w^2 |Im H|), said as an estimate), dva tune, solve, peaks (on the lines,\n"
        "5 % prominence; a warning where the coupling amplifies the FRFs' errors more than\n"
        "5 times), optimize, sweep mu, export frf, comfort (the FRFs interpolated onto the\n"
        "signal's lines, the input outside their band left out, both said) work as on a modal\n"
        "model; what needs modes\n"
        "(contrib, targets, mode J, robust structure/mass, maps over unmeasured nodes)\n"
        "says so; sweep n (node ID for mode J) and total-mu use the effective mass the\n"
        "driving-point FRF shows, robust's absorber tolerances work as on modes.\n"
        "'freq LO HI' narrows the lines; its spacing is ignored.\n"
        "Example: load frf floor.unv",
    .args = load_frf_args,
    .flags = CMD_DESIGN | CMD_LONG,
    .exec = exec_load_frf,
};
