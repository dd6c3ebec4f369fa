/* Comfort commands: load signal, signal (summary, synth, save), weighting and
 * comfort (EN 12299 / UIC 513 N_MV, N_VA, N_VD, Cc; Sperling; ISO 2631-1),
 * bare against with absorbers when the signal goes through the model. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../core/fftsize.h"
#include "../io/io.h"
#include "../io/signal-io.h"
#include "args.h"
#include "comfort-session.h"
#include "need.h"

/* ---- load signal ---- */

/* Splits a comma list into at most max words of up to 63 characters. */
static size_t split_list(const char *s, char (*w)[64], size_t max)
{
	size_t n = 0;
	while (s && *s && n < max) {
		size_t l = strcspn(s, ",");
		snprintf(w[n++], 64, "%.*s", (int)(l < 63 ? l : 63), s);
		s += l;
		if (*s == ',')
			s++;
	}
	return n;
}

/* Checks a new signal: every channel long enough, finite, distinct axes per
 * place (at inputs the floor channels along one axis are the inputs'). */
static int check_signal(dva_ctx *c, const dva_signal *g, const char *key)
{
	for (size_t k = 0; k < g->naxes; k++) {
		char what[700];
		snprintf(what, sizeof what, "%s: channel %zu (%s)", g->source, k + 1, g->name[k]);
		if (dva_signal_check(g->data + k * g->n, g->n, g->rate, DVA_SIGNAL_MIN_S, what,
		                     c->e))
			return dva_fail(c, key, "%s", c->e->msg);
		for (size_t q = 0; q < k; q++)
			if (g->axis[q] == g->axis[k] &&
			    dva_signal_place(g, q) == dva_signal_place(g, k) &&
			    !(g->at_inputs && dva_signal_place(g, k) == 'P'))
				return dva_fail(c, key,
				                "%s: channels %zu (%s) and %zu (%s) are both axis "
				                "%c at the same place: give "
				                "each its own axis (axis x,y,z)",
				                g->source, q + 1, g->name[q], k + 1, g->name[k],
				                g->axis[k]);
	}
	return 0;
}

/* The command that made the signal, replayed by save session. */
static void keep_cmd(dva_ctx *c, dva_signal *g)
{
	const char *t = c->cl->text;
	g->cmd[0] = 0;
	if (t && strlen(t) < sizeof g->cmd)
		snprintf(g->cmd, sizeof g->cmd, "%s", t);
}

static void signal_summary(dva_session *s, const char *verb)
{
	const dva_signal *g = s->signal;
	char axes[64] = "";
	for (size_t k = 0; k < g->naxes; k++) {
		char one[16];
		char pl = dva_signal_place(g, k);
		snprintf(one, sizeof one, "%s%s%c", k ? ", " : "",
		         pl == 'A'   ? "seat "
		         : pl == 'D' ? "back "
		                     : "",
		         g->axis[k]);
		strncat(axes, one, sizeof axes - strlen(axes) - 1);
	}
	dva_out(s, "%s %s: %zu channel%s (%s), %.6g Hz, %.6g s, at %s\n", verb, g->source, g->naxes,
	        g->naxes == 1 ? "" : "s", axes, g->rate, (double)g->n / g->rate,
	        g->at_output   ? "output"
	        : g->at_inputs ? "inputs (a channel per input node)"
	                       : "input");
}

/* Warns about each channel whose mean is large against its rms about the mean
 * (more than that rms): a sensor's bias or gravity left on the channel. The
 * weightings start in the steady state of the first sample, so the offset does
 * not enter the indices; the warning says so. Returns how many were warned. */
static size_t offset_warnings(dva_session *s, const dva_signal *g)
{
	size_t nw = 0;
	for (size_t k = 0; k < g->naxes; k++) {
		if (g->axis[k] == 'r')
			continue; /* a roll velocity: no gravity, and P_CT takes it unweighted */
		const double *x = g->data + k * g->n;
		double m = 0, v = 0;
		for (size_t i = 0; i < g->n; i++)
			m += x[i];
		m /= (double)g->n;
		for (size_t i = 0; i < g->n; i++)
			v += (x[i] - m) * (x[i] - m);
		double sd = sqrt(v / (double)g->n);
		if (!(fabs(m) > sd) || m == 0)
			continue;
		int grav = fabs(fabs(m) - 9.80665) < 0.03 * 9.80665;
		dva_warn(s,
		         "channel %zu (%s) carries %.3g m/s^2 of offset%s against %.3g m/s^2 rms "
		         "about its mean; the weighting filters start in the steady state of "
		         "the first sample, so a constant offset does not enter the indices\n",
		         k + 1, g->name[k], m, grav ? " (gravity?)" : "", sd);
		nw++;
	}
	return nw;
}

/* Under a comfort table: one line naming the channels with a large offset. */
static void offset_notes(dva_session *s, const dva_signal *g)
{
	char names[256] = "";
	size_t nw = 0;
	for (size_t k = 0; k < g->naxes; k++) {
		if (g->axis[k] == 'r')
			continue; /* a roll velocity: no gravity, and P_CT takes it unweighted */
		const double *x = g->data + k * g->n;
		double m = 0, v = 0;
		for (size_t i = 0; i < g->n; i++)
			m += x[i];
		m /= (double)g->n;
		for (size_t i = 0; i < g->n; i++)
			v += (x[i] - m) * (x[i] - m);
		if (fabs(m) > sqrt(v / (double)g->n) && m != 0)
			snprintf(names + strlen(names), sizeof names - strlen(names),
			         "%s%zu (%.3g m/s^2)", nw++ ? ", " : "", k + 1, m);
	}
	if (nw)
		dva_out(
		    s,
		    "note: channel%s %s carr%s a large offset; the weighting filters started in "
		    "the steady state of the first sample, so the offset is not in the indices\n",
		    nw == 1 ? "" : "s", names, nw == 1 ? "ies" : "y");
}

/* Makes g (which it takes) the session's signal once it passes the checks
 * (an error names key), and says what it holds. */
static int install_signal(dva_ctx *c, dva_signal *g, const char *key)
{
	if (check_signal(c, g, key)) {
		dva_signal_free(g);
		return -1;
	}
	keep_cmd(c, g);
	dva_session_set_signal(c->s, g);
	signal_summary(c->s, "signal");
	offset_warnings(c->s, c->s->signal);
	double T = (double)g->n / g->rate;
	if (T < DVA_COMFORT_BLOCK)
		dva_out(
		    c->s,
		    "note: %.6g s is shorter than one 5 s block: the EN 12299 methods (nmv, nva, "
		    "nvd, cc) and Sperling need at least 5 s, and 5 min for a complete zone; "
		    "comfort method iso2631, signal bands and signal psd apply\n",
		    T);
	else if (T < DVA_COMFORT_BLOCK * DVA_COMFORT_ZONE)
		dva_out(c->s,
		        "note: %.6g s is shorter than one EN 12299 evaluation zone (5 min): the "
		        "percentiles will rest on %zu blocks of 5 s of a partial zone\n",
		        T, (size_t)(T / DVA_COMFORT_BLOCK + 1e-9));
	return 0;
}

static int exec_load_signal(dva_ctx *c)
{
	dva_signal_opts o;
	dva_signal_opts_init(&o);
	const char *path = dva_str(c, "file", NULL);
	o.format = dva_str(c, "format", NULL);
	char cols[DVA_MAX_AXES][64], axes[DVA_MAX_AXES][64];
	size_t nc = split_list(dva_str(c, "column", NULL), cols, DVA_MAX_AXES);
	for (size_t k = 0; k < nc; k++)
		o.columns[k] = cols[k];
	o.rate = dva_num(c, "rate", 0);
	size_t na = split_list(dva_str(c, "axis", NULL), axes, DVA_MAX_AXES);
	for (size_t k = 0; k < na; k++) {
		if (strlen(axes[k]) != 1 || !strchr("xyzr", axes[k][0]))
			return dva_fail(c, "axis",
			                "axis '%s': give x, y, z or r (roll velocity; a comma list "
			                "for several columns)",
			                axes[k]);
		o.axis[k] = axes[k][0];
	}
	o.at_output = !strcmp(dva_str(c, "at", "input"), "output");
	dva_signal *g = dva_io_load_signal(path, &o, c->e);
	if (!g)
		return dva_fail(c, "file", "%s", c->e->msg);
	g->at_inputs = !strcmp(dva_str(c, "at", "input"), "inputs");
	if (na && na != g->naxes) {
		size_t n = g->naxes;
		dva_signal_free(g);
		return dva_fail(c, "axis", "%zu axes for %zu channels: give one axis per channel",
		                na, n);
	}
	double scale = dva_num(c, "scale", 1);
	for (size_t i = 0; i < g->n * g->naxes; i++)
		g->data[i] *= scale;
	return install_signal(c, g, "file");
}

static const dva_argspec load_signal_args[] = {
    {.key = "file",
     .type = ARG_FILE,
     .flags = ARG_POSITIONAL | ARG_REQUIRED | ARG_READ,
     .meta = "FILE"},
    {.key = "column", .type = ARG_WORD, .meta = "C[,C...]"},
    {.key = "rate",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = 1e9,
     .flags = ARG_EXCL_LO,
     .meta = "HZ"},
    {.key = "axis", .type = ARG_WORD, .meta = "z|y|x|r[,...]"},
    {.key = "at", .type = ARG_CHOICE, .choices = "input|output|inputs"},
    {.key = "format", .type = ARG_CHOICE, .choices = "csv|wav|uff"},
    {.key = "scale",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .meta = "K"},
    {0},
};

const dva_cmd_entry cmd_load_signal_entry = {
    .name = "load signal",
    .summary = "load an acceleration signal (CSV, WAV, UFF 58) for comfort",
    .help =
        "Accelerations in m/s^2 (CSV headers may give a unit: az [mm/s^2], [g]).\n"
        "column: numbers (from 1) or header names, comma-separated: column az or column 2,3,4.\n"
        "rate: the sampling rate when the file has no time column (t, time) and no '# rate HZ'.\n"
        "axis: one per channel; by default from a name ending in x/y/z (az, floor-z), else z for\n"
        "one channel and x,y,z for three. Channels named seat-... are on the seat pan, back-... "
        "on\n"
        "the backrest (for N_VA), all others on the floor. A channel named roll... (or axis r)\n"
        "is a roll velocity in rad/s ([deg/s] converts), for `comfort pct`.\n"
        "at input (default): measured at the input nodes (the air springs); `comfort` carries it\n"
        "through the model to the output node, without and with the absorbers. at output:\n"
        "measured on the floor, evaluated as it is. at inputs: one floor channel along the\n"
        "model's axis per input node, in the order of 'input node ... motion' (the four air\n"
        "springs measured each on its own): `comfort` carries each channel through its own\n"
        "transmissibility, that input moving and the others held, and sums them, so the\n"
        "channels' own phases and partial correlation are kept.\n"
        "scale K multiplies every sample (a WAV file holds +-1 at full scale: K is m/s^2 there).\n"
        "WAV needs dva built with libsndfile; UFF takes the time series of datasets 58/58b.",
    .args = load_signal_args,
    .flags = CMD_LONG,
    .exec = exec_load_signal,
};

/* ---- signal, signal synth, signal save ---- */

static int need_signal(dva_ctx *c)
{
	if (!c->s->signal)
		return dva_fail(c, NULL, "no signal: 'load signal FILE' or 'signal synth ...'");
	return 0;
}

/* On measured FRFs the signal goes through the table interpolated onto its
 * lines inside the measured band, and nothing outside it: a note says so,
 * with the estimated interpolation error and the share of the weighted input
 * left out (comfort-session.h dva_comfort_frf_info); a warning past 5 %. */
static int frf_note(dva_ctx *c, dva_wkind w)
{
	dva_comfort_frfinfo fi;
	if (dva_comfort_frf_info(c->s, w, &fi, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	if (!fi.frf)
		return 0;
	const char *wn = dva_weighting_name(w);
	dva_out(c->s,
	        "note: measured FRFs: the transmissibility interpolated onto the signal's lines "
	        "inside %.6g .. %.6g Hz (a cubic in H or 1/H; estimated error of the %s-weighted "
	        "rms %.3g %% bare, %.3g %% with the absorbers, over %zu PSD lines); outside the "
	        "band it is taken as 0: %.3g %% of the %s-weighted input energy lies there and is "
	        "left out\n",
	        fi.lo, fi.hi, wn, 100 * fi.ierr_bare, 100 * fi.ierr, fi.nlines, 100 * fi.out, wn);
	if (fi.out > 0.05)
		dva_warn(c->s,
		         "%.3g %% of the %s-weighted input energy lies outside the measured FRFs' "
		         "band %.6g .. %.6g Hz and is left out of the comfort prediction",
		         100 * fi.out, wn, fi.lo, fi.hi);
	return 0;
}

static int exec_signal(dva_ctx *c)
{
	if (need_signal(c))
		return -1;
	const dva_signal *g = c->s->signal;
	char title[600];
	snprintf(title, sizeof title, "signal %s: %.6g Hz, %zu samples (%.6g s), at %s", g->source,
	         g->rate, g->n, (double)g->n / g->rate,
	         g->at_output   ? "output"
	         : g->at_inputs ? "inputs"
	                        : "input");
	static const char *const head[] = {"channel", "name", "place", "axis",
	                                   "rms",     "peak", "mean"};
	dva_table *t = dva_table_new(title, 7, head);
	for (size_t k = 0; k < g->naxes; k++) {
		const double *x = g->data + k * g->n;
		double s2 = 0, pk = 0, m = 0;
		for (size_t i = 0; i < g->n; i++) {
			s2 += x[i] * x[i];
			m += x[i];
			pk = fmax(pk, fabs(x[i]));
		}
		size_t r = dva_table_row(t);
		char pl = dva_signal_place(g, k);
		dva_table_set(t, r, 0, "%zu", k + 1);
		dva_table_set(t, r, 1, "%s", g->name[k]);
		dva_table_set(t, r, 2, "%s", pl == 'A' ? "seat" : pl == 'D' ? "backrest" : "floor");
		dva_table_set(t, r, 3, "%c", g->axis[k]);
		dva_table_num(t, r, 4, sqrt(s2 / (double)g->n));
		dva_table_num(t, r, 5, pk);
		dva_table_num(t, r, 6, m / (double)g->n);
	}
	dva_emit_table(c->s, t);
	dva_table_free(t);
	return 0;
}

static const dva_argspec signal_args[] = {{0}};

const dva_cmd_entry cmd_signal_entry = {
    .name = "signal",
    .summary = "the loaded signal: channels, rms, peak",
    .help = "Accelerations in m/s^2. See also 'load signal', 'signal synth', 'signal save'.",
    .args = signal_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_signal,
};

static int exec_signal_synth(dva_ctx *c)
{
	double fs = dva_num(c, "rate", 1024), dur = dva_num(c, "duration", 300);
	double n = floor(dur * fs + 0.5);
	if (n > 1e8)
		return dva_fail(c, "duration", "%.0f samples is too many (at most 1e8)", n);
	dva_psd_shape sh;
	double *tf = NULL, *tS = NULL;
	size_t tn = 0;
	const char *psdfile = dva_str(c, "psd", NULL);
	const char *shape = dva_str(c, "shape", "hsr350");
	if (psdfile) {
		if (dva_io_load_psd_table(psdfile, &tf, &tS, &tn, c->e) ||
		    dva_psd_shape_table(&sh, tf, tS, tn, c->e)) {
			free(tf);
			free(tS);
			return dva_fail(c, "psd", "%s", c->e->msg);
		}
		if (dva_has(c, "rms")) {
			double ms = dva_psd_shape_ms(&sh, fs / 2), r = dva_num(c, "rms", 0);
			if (!(ms > 0)) {
				free(tf);
				free(tS);
				return dva_fail(c, "psd", "the PSD table is zero below %g Hz",
				                fs / 2);
			}
			sh.scale = r * r / ms;
		}
	} else if (strcmp(shape, "band") != 0 && (dva_has(c, "lo") || dva_has(c, "hi"))) {
		return dva_fail(c, dva_has(c, "lo") ? "lo" : "hi",
		                "lo and hi set the band of shape band (this is shape %s)", shape);
	} else if (dva_psd_shape_init(&sh, shape, dva_num(c, "lo", 0.5), dva_num(c, "hi", 80),
	                              dva_num(c, "rms", 0.3), fs, c->e))
		return dva_fail(c, !strcmp(shape, "band") ? "lo" : "shape", "%s", c->e->msg);
	/* the signal, its spectrum and the inverse transform's buffer */
	if (dva_need(c->s, c->e, 8 * n + 16.0 * (double)dva_fft_size((size_t)n), "%.0f samples",
	             n)) {
		free(tf);
		free(tS);
		return dva_fail(c, "duration", "%s", c->e->msg);
	}
	dva_signal *g = dva_signal_new((size_t)n, 1, fs, c->e);
	if (!g ||
	    dva_signal_synth(&sh, fs, (size_t)n, (uint64_t)dva_num(c, "seed", 1), g->data, c->e)) {
		dva_signal_free(g);
		free(tf);
		free(tS);
		return dva_fail(c, NULL, "%s", c->e->msg);
	}
	free(tf);
	free(tS);
	const char *ax = dva_str(c, "axis", "z");
	g->axis[0] = ax[0];
	snprintf(g->name[0], sizeof g->name[0], "a%c", ax[0]);
	g->at_output = !strcmp(dva_str(c, "at", "input"), "output");
	if (psdfile)
		snprintf(g->source, sizeof g->source, "synth psd %s seed %.0f", psdfile,
		         dva_num(c, "seed", 1));
	else
		snprintf(g->source, sizeof g->source, "synth %s seed %.0f", shape,
		         dva_num(c, "seed", 1));
	return install_signal(c, g, "duration");
}

static const dva_argspec signal_synth_args[] = {
    {.key = "shape", .type = ARG_CHOICE, .choices = "hsr350|band", .group = "psd"},
    {.key = "psd", .type = ARG_FILE, .group = "psd", .flags = ARG_READ, .meta = "FILE.csv"},
    {.key = "lo", .type = ARG_NUM, .dim = "Hz", .lo = 0, .hi = INFINITY, .meta = "HZ"},
    {.key = "hi",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = INFINITY,
     .flags = ARG_EXCL_LO,
     .meta = "HZ"},
    {.key = "rms",
     .type = ARG_NUM,
     .dim = "",
     .lo = 0,
     .hi = 1e4,
     .flags = ARG_EXCL_LO,
     .meta = "M/S2"},
    {.key = "duration",
     .type = ARG_NUM,
     .dim = "s",
     .lo = 0,
     .hi = 1e7,
     .flags = ARG_EXCL_LO,
     .meta = "S"},
    {.key = "rate",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = 1e7,
     .flags = ARG_EXCL_LO,
     .meta = "HZ"},
    {.key = "seed", .type = ARG_INT, .lo = 0, .hi = 9e15, .meta = "N"},
    {.key = "axis", .type = ARG_CHOICE, .choices = "z|y|x"},
    {.key = "at", .type = ARG_CHOICE, .choices = "input|output"},
    {0},
};

const dva_cmd_entry cmd_signal_synth_entry = {
    .name = "signal synth",
    .summary = "a seeded Gaussian acceleration from a PSD (table or shape)",
    .help =
        "shape hsr350 (default): car-body vertical acceleration above the air springs at\n"
        "350 km/h, a documented plausible spectrum (see dva(5)); shape band: flat from lo to hi\n"
        "(default 0.5 .. 80 Hz). rms sets the rms in m/s^2 (default 0.3); psd FILE.csv reads a\n"
        "table of f (Hz) and PSD ((m/s^2)^2/Hz), interpolated log-log (rms rescales it).\n"
        "duration (default 300 s), rate (default 1024 Hz), seed (default 1): the same seed\n"
        "gives the same signal. The signal replaces the loaded one, at input unless at output.",
    .args = signal_synth_args,
    .flags = CMD_LONG,
    .exec = exec_signal_synth,
};

static int exec_signal_save(dva_ctx *c)
{
	if (need_signal(c))
		return -1;
	double unit = !strcmp(dva_str(c, "units", "m/s^2"), "mm/s^2") ? 1e-3 : 1;
	int digits = (int)dva_num(c, "digits", 6),
	    decimals = dva_has(c, "decimals") ? (int)dva_num(c, "decimals", 0) : -1;
	if (dva_io_write_signal_csv(c->s->signal, dva_str(c, "file", NULL), digits, decimals, unit,
	                            c->e))
		return dva_fail(c, "file", "%s", c->e->msg);
	return 0;
}

static const dva_argspec signal_save_args[] = {
    {.key = "file", .type = ARG_FILE, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "FILE.csv"},
    {.key = "units", .type = ARG_CHOICE, .choices = "m/s^2|mm/s^2"},
    {.key = "digits", .type = ARG_INT, .lo = 1, .hi = 17, .meta = "N", .group = "precision"},
    {.key = "decimals", .type = ARG_INT, .lo = 0, .hi = 12, .meta = "N", .group = "precision"},
    {0},
};

const dva_cmd_entry cmd_signal_save_entry = {
    .name = "signal save",
    .summary = "write the loaded signal as CSV",
    .help =
        "A '# rate HZ' comment, a header of channel names with their unit, one row per sample\n"
        "with N significant digits (default 6), or with a fixed number of decimals (decimals 0\n"
        "with units mm/s^2 keeps files small). 'load signal' reads it back.",
    .args = signal_save_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_signal_save,
};

/* ---- weighting ---- */

static int exec_weighting(dva_ctx *c)
{
	dva_wkind k;
	if (dva_weighting_parse(dva_str(c, "name", "wb"), &k, c->e))
		return dva_fail(c, "name", "%s", c->e->msg);
	const dva_argval *at = dva_arg(c, "at");
	double bands[40];
	const double *f = bands;
	size_t nf = 0;
	if (at) {
		f = at->list;
		nf = at->nlist;
	} else {
		/* third-octave band centres 0.5 .. 100 Hz (Wf: 0.02 .. 1 Hz) */
		int b0 = k == DVA_W_WF ? -17 : -3, b1 = k == DVA_W_WF ? 0 : 20;
		for (int b = b0; b <= b1; b++)
			bands[nf++] = pow(10, b / 10.0);
	}
	char title[160];
	snprintf(title, sizeof title, "%s: %s", dva_weighting_name(k), dva_weighting_source(k));
	static const char *const head[] = {"f_hz", "gain", "gain_db", "phase_deg"};
	dva_table *t = dva_table_new(title, 4, head);
	for (size_t i = 0; i < nf; i++) {
		double complex W = dva_weighting_response(k, f[i]);
		size_t r = dva_table_row(t);
		dva_table_set(t, r, 0, "%.6g", f[i]);
		dva_table_set(t, r, 1, "%.5g", cabs(W));
		dva_table_set(t, r, 2, "%.3f", 20 * log10(cabs(W)));
		dva_table_set(t, r, 3, "%.2f", carg(W) * 180 / M_PI);
	}
	dva_emit_table(c->s, t);
	dva_table_free(t);
	return 0;
}

static const dva_argspec weighting_args[] = {
    {.key = "name",
     .type = ARG_CHOICE,
     .choices = "wb|wb-iso|wc|wd|wk|wf|sperling-z|sperling-y",
     .flags = ARG_POSITIONAL | ARG_REQUIRED},
    {.key = "at",
     .type = ARG_LIST,
     .dim = "Hz",
     .lo = 0,
     .hi = 1e6,
     .flags = ARG_EXCL_LO,
     .meta = "FREQS"},
    {0},
};

const dva_cmd_entry cmd_weighting_entry = {
    .name = "weighting",
    .summary = "gain table of a comfort weighting",
    .help =
        "wb: Wb of EN 12299 (rail vertical); wb-iso: Wb of ISO 2631-4 / ISO 8041; wc, wd, wk:\n"
        "ISO 2631-1; wf: ISO 2631-1 Annex D (motion sickness); sperling-z, sperling-y: Sperling's "
        "B_z, B_y. The exact analog response\n"
        "W = K Hh Hl Ht Hs at the frequencies given (default: third-octave centres 0.5 .. 100 Hz,\n"
        "for wf 0.02 .. 1 Hz).",
    .args = weighting_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_weighting,
};

/* ---- comfort ---- */

typedef const char *(*scale_fn)(double);

typedef struct ctab {
	dva_table *t;
	int two;         /* bare and with absorbers, or one measured value */
	dva_index ix;    /* EN 12299 methods: the bare index, for the notes (nz 0: none) */
	char note[2048]; /* lines printed under the table */
} ctab;

static ctab ctab_new(const char *title, int two)
{
	static const char *const h2[] = {"quantity", "bare",      "bare_scale",
	                                 "dva",      "dva_scale", "change_pct"};
	static const char *const h1[] = {"quantity", "value", "scale"};
	ctab c = {two ? dva_table_new(title, 6, h2) : dva_table_new(title, 3, h1), two, {0}, ""};
	return c;
}

static void crow(ctab *c, const char *q, double b, double d, scale_fn sc)
{
	size_t r = dva_table_row(c->t);
	dva_table_set(c->t, r, 0, "%s", q);
	dva_table_num(c->t, r, 1, b);
	dva_table_set(c->t, r, 2, "%s", sc ? sc(b) : "");
	if (!c->two)
		return;
	dva_table_num(c->t, r, 3, d);
	dva_table_set(c->t, r, 4, "%s", sc ? sc(d) : "");
	if (b != 0) {
		double pct = 100 * (d - b) / b;
		dva_table_set(c->t, r, 5, "%+.2f",
		              fabs(pct) < 0.005 ? 0.0 : pct); /* no "-0.00" from rounding */
	}
}

static const double *chan(const dva_signal *g, char place, char ax)
{
	for (size_t k = 0; k < g->naxes; k++)
		if (g->axis[k] == ax && dva_signal_place(g, k) == place)
			return g->data + k * g->n;
	return NULL;
}

static void zone_label(char *buf, size_t len, const char *what, const dva_index *ix, size_t k)
{
	double t0 = (double)k * DVA_COMFORT_ZONE * DVA_COMFORT_BLOCK,
	       t1 = t0 + (double)ix->zblocks[k] * DVA_COMFORT_BLOCK;
	if (ix->zblocks[k] < DVA_COMFORT_ZONE)
		snprintf(buf, len, "%s zone %zu (%.0f-%.0f s, partial: %zu of 60 blocks)", what,
		         k + 1, t0, t1, ix->zblocks[k]);
	else
		snprintf(buf, len, "%s zone %zu (%.0f-%.0f s)", what, k + 1, t0, t1);
}

static int weighted(const double *a, size_t n, double fs, dva_wkind w, double **aw, dva_err *e)
{
	*aw = malloc(n * sizeof **aw);
	if (!*aw)
		return dva_err_set(e, "out of memory");
	if (dva_weighting_apply(w, a, n, fs, DVA_WM_AUTO, *aw, NULL, e)) {
		free(*aw);
		return -1;
	}
	return 0;
}

/* The headline row's label: a mean over complete zones, or plainly a
 * partial zone. */
static void headline_label(char *buf, size_t len, const char *what, const dva_index *ix)
{
	if (ix->ncomplete)
		snprintf(buf, len, "%s (mean of %zu complete zone%s)", what, ix->ncomplete,
		         ix->ncomplete == 1 ? "" : "s");
	else
		snprintf(buf, len, "%s (partial zone of %zu blocks, not a 5 min zone)", what,
		         ix->nb);
}

/* Notes under an EN 12299 table: a record shorter than one zone, a partial
 * last zone left out of the mean, the seconds in no block, the rule. */
static void zone_notes(dva_session *s, const dva_index *ix, double T, dva_prule rule)
{
	if (!ix->ncomplete)
		dva_out(s,
		        "note: the record is %.6g s, shorter than one EN 12299 evaluation zone "
		        "(5 min = 60 blocks of 5 s): the percentiles rest on %zu block%s, and the "
		        "value is that of a partial zone, not a complete-zone result\n",
		        T, ix->nb, ix->nb == 1 ? "" : "s");
	else if (ix->nz > ix->ncomplete)
		dva_out(s,
		        "note: %zu complete zone%s of 60 blocks; the last zone is partial (%zu "
		        "blocks) and is not in the mean\n",
		        ix->ncomplete, ix->ncomplete == 1 ? "" : "s", ix->zblocks[ix->nz - 1]);
	if (ix->tail > 1e-9)
		dva_out(
		    s,
		    "note: the last %.6g s of the record are in no whole 5 s block and not used\n",
		    ix->tail);
	dva_out(
	    s, "note: %zu blocks of 5 s; percentile rule %s (%s)\n", ix->nb, dva_prule_name(rule),
	    rule == DVA_P_NEAREST ? "x_(k), k = ceil(p n/100)" : "linear at rank 1 + (p/100)(n-1)");
}

static int comfort_nmv(dva_ctx *c, const double *yb, const double *yd, dva_wkind wz, dva_prule rule,
                       ctab *t)
{
	const dva_signal *g = c->s->signal;
	dva_index ib = {0}, id = {0};
	dva_comfort_chan cb = {.zp = yb, .n = g->n, .fs = g->rate, .wz = wz, .prule = rule};
	if (!t->two) {
		cb.xp = chan(g, 'P', 'x');
		cb.yp = chan(g, 'P', 'y');
	}
	if (dva_comfort_nmv(&cb, &ib, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	if (t->two) {
		dva_comfort_chan cd = cb;
		cd.zp = yd;
		if (dva_comfort_nmv(&cd, &id, c->e)) {
			dva_index_free(&ib);
			return dva_fail(c, NULL, "%s", c->e->msg);
		}
	}
	char q[128];
	int three = ib.axes > 1;
	for (size_t k = 0; k < ib.nz; k++) {
		if (three) {
			zone_label(q, sizeof q, "N_MV", &ib, k);
			crow(t, q, ib.zone[k], 0, dva_scale_nmv);
		}
		zone_label(q, sizeof q, "N_MV,z = 6 a_ZP95", &ib, k);
		crow(t, q, ib.zone_z[k], t->two ? id.zone_z[k] : 0, dva_scale_nmv);
	}
	if (three) {
		headline_label(q, sizeof q, "N_MV", &ib);
		crow(t, q, ib.value, 0, dva_scale_nmv);
	}
	headline_label(q, sizeof q, "N_MV,z", &ib);
	crow(t, q, ib.value_z, t->two ? id.value_z : 0, dva_scale_nmv);
	static const char *const pn[3] = {"a_XP95 Wd, m/s^2", "a_YP95 Wd, m/s^2",
	                                  "a_ZP95 Wb, m/s^2"};
	for (int a = 0; a < 3; a++)
		if (ib.zp95[a])
			crow(t, pn[a], ib.p95[a], t->two ? id.p95[a] : 0, NULL);
	crow(t, "5 s blocks", (double)ib.nb, t->two ? (double)id.nb : 0, NULL);
	t->ix = ib;
	dva_index_free(&id);
	return 0;
}

/* Sperling per 5 s segment and per zone (filter form) of one direction, bare
 * and with absorbers: a row per zone (the zone's rms through B), the largest
 * segment and the segments' percentile. */
static int sperling_segments(dva_ctx *c, ctab *t, const char *dir, const double *const a[2],
                             int lateral, dva_prule rule)
{
	const dva_signal *g = c->s->signal;
	double *r[2] = {NULL, NULL};
	size_t nb = 0;
	for (int j = 0; j < 1 + t->two; j++)
		if (dva_weighted_blocks(a[j], g->n, g->rate, lateral ? DVA_W_SPY : DVA_W_SPZ, &r[j],
		                        &nb, c->e)) {
			free(r[0]);
			return dva_fail(c, NULL, "%s", c->e->msg);
		}
	size_t nz = (nb + DVA_COMFORT_ZONE - 1) / DVA_COMFORT_ZONE;
	char q[128];
	double mx[2] = {0, 0}, *wz[2] = {NULL, NULL};
	for (int j = 0; j < 1 + t->two; j++) {
		wz[j] = malloc(nb * sizeof *wz[j]);
		if (!wz[j]) {
			free(r[0]), free(r[1]), free(wz[0]);
			return dva_fail(c, NULL, "out of memory");
		}
		for (size_t b = 0; b < nb; b++) {
			wz[j][b] = dva_sperling_of_rms(r[j][b]);
			mx[j] = fmax(mx[j], wz[j][b]);
		}
	}
	for (size_t k = 0; k < nz; k++) {
		size_t b0 = k * DVA_COMFORT_ZONE,
		       m = nb - b0 < DVA_COMFORT_ZONE ? nb - b0 : DVA_COMFORT_ZONE;
		double v[2] = {0, 0};
		for (int j = 0; j < 1 + t->two; j++) {
			double ms = 0;
			for (size_t b = b0; b < b0 + m; b++)
				ms += r[j][b] * r[j][b];
			v[j] = dva_sperling_of_rms(sqrt(ms / (double)m));
		}
		double t0 = (double)b0 * DVA_COMFORT_BLOCK, t1 = t0 + (double)m * DVA_COMFORT_BLOCK;
		if (m < DVA_COMFORT_ZONE)
			snprintf(q, sizeof q,
			         "Wz %s zone %zu (%.0f-%.0f s, partial: %zu of 60 blocks)", dir,
			         k + 1, t0, t1, m);
		else
			snprintf(q, sizeof q, "Wz %s zone %zu (%.0f-%.0f s)", dir, k + 1, t0, t1);
		crow(t, q, v[0], v[1], dva_scale_sperling);
	}
	snprintf(q, sizeof q, "Wz %s, largest of %zu 5 s segments", dir, nb);
	crow(t, q, mx[0], mx[1], dva_scale_sperling);
	snprintf(q, sizeof q, "Wz %s, 95th percentile of the 5 s segments", dir);
	crow(t, q, dva_percentile_rule(wz[0], nb, 95, rule),
	     t->two ? dva_percentile_rule(wz[1], nb, 95, rule) : 0, dva_scale_sperling);
	for (int j = 0; j < 2; j++) {
		free(r[j]);
		free(wz[j]);
	}
	return 0;
}

static int comfort_sperling(dva_ctx *c, const double *yb, const double *yd, dva_prule rule, ctab *t)
{
	const dva_signal *g = c->s->signal;
	const double *ch[2][2] = {{yb, yd}, {t->two ? NULL : chan(g, 'P', 'y'), NULL}};
	for (int lat = 0; lat < 2; lat++) {
		if (!ch[lat][0])
			continue;
		double fb, fd = 0, sb, sd = 0;
		if (dva_sperling_filter(ch[lat][0], g->n, g->rate, lat, &fb, c->e) ||
		    dva_sperling_spectral(ch[lat][0], g->n, g->rate, lat, &sb, c->e) ||
		    (t->two && (dva_sperling_filter(ch[lat][1], g->n, g->rate, lat, &fd, c->e) ||
		                dva_sperling_spectral(ch[lat][1], g->n, g->rate, lat, &sd, c->e))))
			return dva_fail(c, NULL, "%s", c->e->msg);
		crow(t, lat ? "Wz lateral, filter form (B_y)" : "Wz vertical, filter form (B_z)",
		     fb, fd, dva_scale_sperling);
		crow(t, lat ? "Wz lateral, spectral form" : "Wz vertical, spectral form", sb, sd,
		     dva_scale_sperling);
		if (sperling_segments(c, t, lat ? "lateral" : "vertical", ch[lat], lat, rule))
			return -1;
	}
	return 0;
}

static const char *iso_crest_check(double v)
{
	return v > DVA_ISO_CREST ? "trips (> 9)" : "passes (<= 9)";
}
static const char *iso_mtvv_check(double v)
{
	return v > DVA_ISO_MTVV ? "trips (> 1.5)" : "passes (<= 1.5)";
}
static const char *iso_vdv_check(double v)
{
	return v > DVA_ISO_VDV ? "trips (> 1.75)" : "passes (<= 1.75)";
}

/* The ISO 2631-1 rows of one channel (bare and, through the model, with the
 * absorbers): a_w, VDV, MTVV, crest factor and the two 6.3.3 ratios, each
 * check stated; k the multiplying factor of 8.2.3 (1 shows no k). The trips
 * are added to the notes; ms[j] += (k a_w)^2 for the point's total. */
typedef struct isonotes {
	char text[2048];
	int trips;
} isonotes;

static int iso_channel(dva_ctx *c, ctab *t, const char *what, const double *const a[2], dva_wkind w,
                       double k, double ms[2], isonotes *nt)
{
	const dva_signal *g = c->s->signal;
	dva_iso2631 r[2] = {{0}};
	for (int j = 0; j < 1 + t->two; j++) {
		double *aw;
		if (weighted(a[j], g->n, g->rate, w, &aw, c->e))
			return dva_fail(c, NULL, "%s", c->e->msg);
		dva_iso2631_eval(aw, g->n, g->rate, &r[j]);
		free(aw);
		ms[j] += k * k * r[j].rms * r[j].rms;
		const char *col = t->two ? (j ? ", with absorbers" : ", bare") : "";
		char why[512] = "";
		if (r[j].crest > DVA_ISO_CREST)
			snprintf(
			    why + strlen(why), sizeof why - strlen(why),
			    "crest factor %.3g > 9 (6.2: the basic method a_w may underestimate "
			    "the effect of the shocks)",
			    r[j].crest);
		if (r[j].r_mtvv > DVA_ISO_MTVV || r[j].r_vdv > DVA_ISO_VDV)
			snprintf(why + strlen(why), sizeof why - strlen(why),
			         "%sMTVV/a_w %.3g%s, "
			         "VDV/(a_w T^1/4) %.3g%s (6.3.3)",
			         why[0] ? "; " : "", r[j].r_mtvv,
			         r[j].r_mtvv > DVA_ISO_MTVV ? " > 1.5" : "", r[j].r_vdv,
			         r[j].r_vdv > DVA_ISO_VDV ? " > 1.75" : "");
		if (why[0]) {
			nt->trips++;
			snprintf(nt->text + strlen(nt->text), sizeof nt->text - strlen(nt->text),
			         "note: ISO 2631-1 check, %s%s: %s; report the running rms (MTVV) "
			         "and the VDV beside a_w and judge by them as well\n",
			         what, col, why);
		}
	}
	char q[128];
	const char *wn = w == DVA_W_WB       ? "Wb EN"
	                 : w == DVA_W_WB_ISO ? "Wb"
	                 : w == DVA_W_WC     ? "Wc"
	                 : w == DVA_W_WD     ? "Wd"
	                                     : "Wk";
	if (k != 1)
		snprintf(q, sizeof q, "a_w %s (%s, k %.2g), m/s^2", what, wn, k);
	else
		snprintf(q, sizeof q, "a_w %s (%s), m/s^2", what, wn);
	crow(t, q, r[0].rms, r[1].rms, k == 1 ? dva_scale_iso2631 : NULL);
	snprintf(q, sizeof q, "VDV %s, m/s^1.75", what);
	crow(t, q, r[0].vdv, r[1].vdv, NULL);
	snprintf(q, sizeof q, "MTVV %s (1 s running rms), m/s^2", what);
	crow(t, q, r[0].mtvv, r[1].mtvv, NULL);
	snprintf(q, sizeof q, "crest factor %s", what);
	crow(t, q, r[0].crest, r[1].crest, iso_crest_check);
	snprintf(q, sizeof q, "MTVV / a_w %s", what);
	crow(t, q, r[0].r_mtvv, r[1].r_mtvv, iso_mtvv_check);
	snprintf(q, sizeof q, "VDV / (a_w T^1/4) %s", what);
	crow(t, q, r[0].r_vdv, r[1].r_vdv, iso_vdv_check);
	return 0;
}

/* MSDV_z = sqrt(integral a_wf^2 dt) of a vertical channel (ISO 2631-1 Annex D). */
static int iso_msdv(dva_ctx *c, ctab *t, const char *what, const double *const a[2])
{
	const dva_signal *g = c->s->signal;
	double v[2] = {0, 0};
	for (int j = 0; j < 1 + t->two; j++) {
		double *aw;
		if (weighted(a[j], g->n, g->rate, DVA_W_WF, &aw, c->e))
			return dva_fail(c, NULL, "%s", c->e->msg);
		dva_iso2631 r;
		dva_iso2631_eval(aw, g->n, g->rate, &r);
		free(aw);
		v[j] = r.msdv;
	}
	char q[128];
	snprintf(q, sizeof q, "MSDV %s (Wf), m/s^1.5", what);
	crow(t, q, v[0], v[1], NULL);
	snprintf(q, sizeof q, "%% who may vomit, MSDV_%s / 3 (Annex D)", what);
	crow(t, q, v[0] / 3, v[1] / 3, NULL);
	return 0;
}

/* ISO 2631-1 (comfort, 8.2). The floor axes (x, y: Wd; z: wz, Wk unless
 * `weighting` says otherwise) with k = 1 and their total a_v; with seat
 * channels the seated evaluation too: seat surface (k 1), backrest (x Wc
 * k 0.8, y Wd k 0.5, z Wd k 0.4) and feet (the floor, Wk, k 0.25, 0.25, 0.4),
 * the point totals and the overall total. Through the model only the floor z. */
/* The seat pan z of the seat model through the model (bare and with
 * absorbers: its own row), and for a measured signal the seated evaluation of
 * ISO 2631-1 8.2.3 (seat surface, backrest, feet) with the seat model's seat
 * z (sb) in place of a seat-z channel when there is a seat. */
static int iso_seated(dva_ctx *c, ctab *t, dva_wkind wz, const double *sb, const double *sd,
                      int nfloor, isonotes *ntp)
{
	const dva_signal *g = c->s->signal;
	isonotes nt = *ntp;
	if (sb && t->two) {
		double ms[2] = {0, 0};
		const double *p[2] = {sb, sd};
		if (iso_channel(c, t, "seat z (the seat model)", p, wz, 1, ms, &nt))
			return -1;
	}
	int seated = !t->two && (chan(g, 'A', 'x') || chan(g, 'A', 'y') || chan(g, 'A', 'z') || sb);
	if (!nfloor && !seated)
		return dva_fail(c, NULL, "the signal has no floor (x, y, z) or seat channel");
	if (seated) {
		static const struct {
			char place, ax;
			const char *what;
			dva_wkind w;
			double k;
		} pts[] = {
		    {'A', 'x', "seat x", DVA_W_WD, 1},    {'A', 'y', "seat y", DVA_W_WD, 1},
		    {'A', 'z', "seat z", DVA_W_WK, 1},    {'D', 'x', "back x", DVA_W_WC, 0.8},
		    {'D', 'y', "back y", DVA_W_WD, 0.5},  {'D', 'z', "back z", DVA_W_WD, 0.4},
		    {'P', 'x', "feet x", DVA_W_WK, 0.25}, {'P', 'y', "feet y", DVA_W_WK, 0.25},
		    {'P', 'z', "feet z", DVA_W_WK, 0.4},
		};
		double all = 0;
		for (int pt = 0; pt < 3; pt++) {
			double pm[2] = {0, 0};
			int any = 0;
			for (int q = 3 * pt; q < 3 * pt + 3; q++) {
				const double *p[2] = {chan(g, pts[q].place, pts[q].ax), NULL};
				int model = q == 2 && sb; /* seat z from the seat model */
				if (model)
					p[0] = sb;
				if (!p[0])
					continue;
				any = 1;
				dva_wkind w = pts[q].ax == 'z' && pt == 0 ? wz : pts[q].w;
				if (iso_channel(c, t,
				                model ? "seat z (the seat model)" : pts[q].what, p,
				                w, pts[q].k, pm, &nt))
					return -1;
			}
			if (!any)
				continue;
			static const char *const pn[3] = {"a_v seat surface (k 1), m/s^2",
			                                  "a_v backrest (k 0.8, 0.5, 0.4), m/s^2",
			                                  "a_v feet (k 0.25, 0.25, 0.4), m/s^2"};
			crow(t, pn[pt], sqrt(pm[0]), 0, dva_scale_iso2631);
			all += pm[0];
		}
		crow(t, "a_v overall seated = sqrt(sum of the points' a_v^2), m/s^2", sqrt(all), 0,
		     dva_scale_iso2631);
	}
	*ntp = nt;
	return 0;
}

static int comfort_iso(dva_ctx *c, const double *yb, const double *yd, dva_wkind wz, ctab *t)
{
	const dva_signal *g = c->s->signal;
	isonotes nt = {"", 0};
	double ms[2] = {0, 0};
	const char *const axn[3] = {"x", "y", "z"};
	int nfloor = 0;
	for (int a = 0; a < 3; a++) {
		const double *p[2] = {a == 2 ? yb : t->two ? NULL : chan(g, 'P', "xyz"[a]), yd};
		if (!p[0])
			continue;
		nfloor++;
		if (iso_channel(c, t, axn[a], p, a == 2 ? wz : DVA_W_WD, 1, ms, &nt))
			return -1;
		if (a == 2 && iso_msdv(c, t, "z", p))
			return -1;
	}
	if (nfloor > 1)
		crow(t, "a_v floor = sqrt(sum a_w^2), m/s^2", sqrt(ms[0]), sqrt(ms[1]),
		     dva_scale_iso2631);
	/* the seat pan z through the session's seat, bare and with absorbers */
	double *sb = NULL, *sd = NULL;
	dva_session *s = c->s;
	if (s->seat_on && (dva_comfort_seat(s, s->abs, 0, &sb, NULL, c->e) ||
	                   (t->two && dva_comfort_seat(s, s->abs, s->na, &sd, NULL, c->e)))) {
		free(sb);
		return dva_fail(c, NULL, "%s", c->e->msg);
	}
	int rc = iso_seated(c, t, wz, sb, sd, nfloor, &nt);
	free(sb), free(sd);
	if (rc)
		return -1;
	if (nt.trips)
		snprintf(t->note, sizeof t->note, "%s", nt.text);
	else
		snprintf(t->note, sizeof t->note,
		         "note: ISO 2631-1 6.2 and 6.3.3: every crest factor is at most 9 and "
		         "MTVV/a_w <= 1.5, VDV/(a_w T^1/4) <= 1.75: the basic method (a_w) "
		         "suffices\n");
	return 0;
}

/* N_VA / N_VD. Measured at the output: every channel as measured. Through
 * the model: the floor z is the carried one (bare yb, with absorbers yd) and
 * the other channels (seat, backrest; for N_VD the floor x and y) are taken
 * as measured, the same in both columns. */
static int comfort_nva_nvd(dva_ctx *c, int nva, const double *yb, const double *yd, dva_wkind wz,
                           dva_prule rule, ctab *t)
{
	const dva_signal *g = c->s->signal;
	const char *what = nva ? "N_VA" : "N_VD";
	int seat = nva && c->s->seat_on;
	dva_comfort_chan ch = {.xp = chan(g, 'P', 'x'),
	                       .yp = chan(g, 'P', 'y'),
	                       .zp = chan(g, 'P', 'z'),
	                       .ya = chan(g, 'A', 'y'),
	                       .za = chan(g, 'A', 'z'),
	                       .xd = chan(g, 'D', 'x'),
	                       .n = g->n,
	                       .fs = g->rate,
	                       .wz = wz,
	                       .prule = rule};
	if (t->two) {
		if (c->s->model->dof != 'z')
			return dva_fail(
			    c, "method",
			    "%s through the model carries the vertical floor acceleration, but the "
			    "model's axis is %c, not z",
			    what, c->s->model->dof);
		char miss[96] = "";
		const char *nm[3] = {nva ? "seat-y" : "floor x",
		                     nva ? (seat ? NULL : "seat-z") : "floor y",
		                     nva ? "back-x" : NULL};
		const double *have[3] = {nva ? ch.ya : ch.xp, nva ? ch.za : ch.yp,
		                         nva ? ch.xd : NULL};
		size_t nmiss = 0;
		for (int k = 0; k < 3; k++)
			if (nm[k] && !have[k])
				snprintf(miss + strlen(miss), sizeof miss - strlen(miss), "%s%s",
				         nmiss++ ? ", " : "", nm[k]);
		if (nmiss)
			return dva_fail(c, "method",
			                "%s from a signal at the input needs, besides the floor z "
			                "that the model "
			                "carries, the measured channels %s; missing: %s",
			                what,
			                nva ? (seat ? "seat-y and back-x (named so; seat z comes "
			                              "from the seat)"
			                            : "seat-y, seat-z and back-x (named so)")
			                    : "floor x and y (axis x, y)",
			                miss);
		ch.zp = yb;
	}
	double *sb = NULL,
	       *sd = NULL; /* the seat pan z through the seat, bare and with absorbers */
	if (seat) {
		dva_session *s = c->s;
		if (dva_comfort_seat(s, s->abs, 0, &sb, NULL, c->e) ||
		    (t->two && dva_comfort_seat(s, s->abs, s->na, &sd, NULL, c->e))) {
			free(sb);
			return dva_fail(c, "method", "%s", c->e->msg);
		}
		ch.za = sb;
	}
	dva_index ib = {0}, id = {0};
	if ((nva ? dva_comfort_nva : dva_comfort_nvd)(&ch, &ib, c->e)) {
		free(sb), free(sd);
		return dva_fail(c, "method", "%s", c->e->msg);
	}
	if (t->two) {
		ch.zp = yd;
		if (sd)
			ch.za = sd;
		if ((nva ? dva_comfort_nva : dva_comfort_nvd)(&ch, &id, c->e)) {
			dva_index_free(&ib);
			free(sb), free(sd);
			return dva_fail(c, "method", "%s", c->e->msg);
		}
	}
	free(sb), free(sd);
	char q[96];
	for (size_t k = 0; k < ib.nz; k++) {
		zone_label(q, sizeof q, what, &ib, k);
		crow(t, q, ib.zone[k], t->two ? id.zone[k] : 0, dva_scale_nmv);
	}
	headline_label(q, sizeof q, what, &ib);
	crow(t, q, ib.value, t->two ? id.value : 0, dva_scale_nmv);
	if (nva) {
		crow(t, t->two ? "floor term 4 a_ZP95 (carried)" : "floor term 4 a_ZP95",
		     ib.value_z, t->two ? id.value_z : 0, NULL);
		crow(t,
		     seat     ? "seat and back terms (seat z through the seat, seat-y and back-x "
		                "measured)"
		     : t->two ? "seat and back terms (measured)"
		              : "seat and back terms",
		     ib.value - ib.value_z, t->two ? id.value - id.value_z : 0, NULL);
	}
	crow(t, "5 s blocks", (double)ib.nb, t->two ? (double)id.nb : 0, NULL);
	t->ix = ib;
	dva_index_free(&id);
	return 0;
}

/* Cc(t) of the vertical floor channel bare and with absorbers (a signal
 * carried through the model), or of every floor axis (measured at the
 * output): printed as a table unless `table no`, and stored as the session's
 * time curves, under the table's column names, for plot and export cc. */
static int comfort_cc(dva_ctx *c, const double *yb, const double *yd, dva_wkind wz)
{
	dva_session *s = c->s;
	const dva_signal *g = s->signal;
	int two = !g->at_output;
	const double *ch[3];
	dva_wkind w[3];
	const char *name[3];
	size_t nch = 0;
	if (two) {
		ch[0] = yb, ch[1] = yd, w[0] = w[1] = wz, name[0] = "cc_z_bare",
		name[1] = "cc_z_dva";
		nch = 2;
	} else {
		static const char *const nm[3] = {"cc_x", "cc_y", "cc_z"};
		for (int a = 0; a < 3; a++) {
			const double *p = chan(g, 'P', "xyz"[a]);
			if (p) {
				ch[nch] = p;
				w[nch] = a == 2 ? wz : DVA_W_WD;
				name[nch++] = nm[a];
			}
		}
	}
	double *tt[3] = {0}, *cc[3] = {0};
	size_t nt = 0;
	int rc = 0;
	for (size_t k = 0; k < nch && !rc; k++)
		rc = dva_comfort_cc(ch[k], g->n, g->rate, w[k], 1, &tt[k], &cc[k], &nt, c->e);
	if (!rc) {
		dva_session_clear_curves(s);
		for (size_t k = 0; k < nch && !rc; k++)
			rc = dva_session_add_time_curve(s, name[k], "Cc, 5 s rms of a_w [m/s^2]",
			                                tt[k], cc[k], nt, c->e);
	}
	if (!rc && strcmp(dva_str(c, "table", "yes"), "no")) {
		const char *head[4] = {"t_s"};
		for (size_t k = 0; k < nch; k++)
			head[k + 1] = name[k];
		char title[160];
		snprintf(
		    title, sizeof title,
		    "continuous comfort Cc(t): running 5 s rms of the weighted acceleration, m/s^2 "
		    "(x, y: Wd; z: %s)",
		    wz == DVA_W_WB_ISO ? "Wb ISO" : "Wb");
		dva_table *t = dva_table_new(title, nch + 1, head);
		for (size_t i = 0; i < nt; i++) {
			size_t r = dva_table_row(t);
			dva_table_set(t, r, 0, "%.6g", tt[0][i]);
			for (size_t k = 0; k < nch; k++)
				dva_table_num(t, r, k + 1, cc[k][i]);
		}
		dva_emit_table(s, t);
		dva_table_free(t);
	}
	if (!rc) {
		char names[64] = "";
		for (size_t k = 0; k < nch; k++)
			snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s",
			         k ? ", " : "", name[k]);
		dva_out(s,
		        "stored %zu Cc(t) curve%s (%s; %zu points, %.6g .. %.6g s): `plot` draws "
		        "them against time, "
		        "`export cc FILE.csv` writes them\n",
		        nch, nch == 1 ? "" : "s", names, nt, nt ? tt[0][0] : 0,
		        nt ? tt[0][nt - 1] : 0);
	}
	for (size_t k = 0; k < 3; k++) {
		free(tt[k]);
		free(cc[k]);
	}
	return rc ? dva_fail(c, NULL, "%s", c->e->msg) : 0;
}

/* The vertical floor series the comfort methods use: for a signal at the input
 * carried through the model bare (*yb) and with the absorbers (*yd, info of
 * that transfer); for one at the output *yb a copy of the floor z channel (or
 * NULL when there is none and need_z is 0) and *yd NULL. */
static int comfort_series(dva_ctx *c, int need_z, double **yb, double **yd, dva_xfer_info *info)
{
	dva_session *s = c->s;
	const dva_signal *g = s->signal;
	dva_xfer_info ib = {0};
	*yb = *yd = NULL;
	if (!g->at_output) {
		if (dva_need_model(c))
			return -1;
		if (dva_comfort_carry(s, s->abs, 0, yb, &ib, c->e) ||
		    dva_comfort_carry(s, s->abs, s->na, yd, info, c->e)) {
			free(*yb);
			*yb = NULL;
			return dva_fail(c, NULL, "%s", c->e->msg);
		}
		return 0;
	}
	const double *z = chan(g, 'P', 'z');
	if (!z && need_z)
		return dva_fail(c, NULL, "the signal has no vertical floor channel (axis z)");
	if (z) {
		*yb = malloc(g->n * sizeof **yb);
		if (!*yb)
			return dva_fail(c, NULL, "out of memory");
		memcpy(*yb, z, g->n * sizeof **yb);
	}
	return 0;
}

static int exec_comfort(dva_ctx *c)
{
	if (need_signal(c))
		return -1;
	dva_session *s = c->s;
	const dva_signal *g = s->signal;
	const char *method = dva_str(c, "method", "nmv");
	dva_wkind wz = !strcmp(dva_str(c, "vertical", "wb"), "wb-iso") ? DVA_W_WB_ISO : DVA_W_WB;
	dva_prule rule =
	    !strcmp(dva_str(c, "percentile", "linear"), "nearest") ? DVA_P_NEAREST : DVA_P_LINEAR;
	if (dva_has(c, "weighting") && strcmp(method, "iso2631"))
		return dva_fail(
		    c, "weighting",
		    "weighting is for method iso2631 (the EN 12299 methods take vertical "
		    "wb|wb-iso)");
	const char *wn = dva_str(c, "weighting", "wk");
	dva_wkind wiso = !strcmp(wn, "wb")       ? DVA_W_WB
	                 : !strcmp(wn, "wb-iso") ? DVA_W_WB_ISO
	                                         : DVA_W_WK;
	int two = !g->at_output;
	double *yb = NULL, *yd = NULL;
	dva_xfer_info id = {0};
	size_t non = 0;
	for (size_t i = 0; i < s->na; i++)
		non += s->abs[i].on != 0;
	if (comfort_series(
	        c, strcmp(method, "nva") && strcmp(method, "nvd") && strcmp(method, "iso2631"), &yb,
	        &yd, &id))
		return -1;
	int rc = 0;
	int nv = !strcmp(method, "nva") ? 1 : !strcmp(method, "nvd") ? 2 : 0;
	if (!strcmp(method, "cc")) {
		rc = comfort_cc(c, yb, yd, wz);
	} else {
		char title[700];
		dva_excitation x = {0};
		if (two)
			dva_comfort_excitation(s, &x, c->e);
		if (two)
			snprintf(title, sizeof title,
			         "comfort (%s) at output node %ld from %s at the input%s, %zu "
			         "absorber%s on",
			         method, s->model->nodes[x.out].label, g->source,
			         g->at_inputs ? "s (a channel per input node)" : "", non,
			         non == 1 ? "" : "s");
		else
			snprintf(title, sizeof title, "comfort (%s) of %s, measured at the output",
			         method, g->source);
		ctab t = ctab_new(title, two);
		if (!strcmp(method, "nmv"))
			rc = comfort_nmv(c, yb, yd, wz, rule, &t);
		else if (!strcmp(method, "sperling"))
			rc = comfort_sperling(c, yb, yd, rule, &t);
		else if (!strcmp(method, "iso2631"))
			rc = comfort_iso(c, yb, yd, wiso, &t);
		else
			rc = comfort_nva_nvd(c, nv == 1, yb, yd, wz, rule, &t);
		if (!rc)
			dva_emit_table(s, t.t);
		dva_table_free(t.t);
		if (!rc && t.note[0])
			dva_out(s, "%s", t.note);
		if (!rc && t.ix.nb)
			zone_notes(s, &t.ix, (double)g->n / g->rate, rule);
		dva_index_free(&t.ix);
		if (!rc)
			offset_notes(s, g);
		if (!rc && two && nv == 1 && s->seat_on)
			dva_out(s, "note: through the model the floor z (floor term) and the seat "
			           "pan z (through the seat) are carried, bare and with the "
			           "absorbers; seat-y and back-x are taken as measured\n");
		else if (!rc && two && nv == 1)
			dva_out(s, "note: through the model only the floor term 4 a_ZP95^Wb is "
			           "carried (bare and with the "
			           "absorbers); the seat and backrest terms (seat-y, seat-z, "
			           "back-x) are taken as measured and "
			           "do not change with the absorbers\n");
		else if (!rc && two && nv == 2)
			dva_out(s, "note: through the model only the floor z acceleration is "
			           "carried (bare and with the "
			           "absorbers); the floor x and y channels are taken as measured "
			           "(at the input) and do not "
			           "change with the absorbers\n");
		if (!rc && two)
			dva_out(s,
			        "note: %s5 s rms blocks, %s per 5 min zone; impulse response %zu "
			        "samples (%.3g s)\n",
			        nv ? ""
			           : "through the model only the vertical floor axis is known; ",
			        nv == 2 ? "50th and 95th percentiles" : "95th percentile", id.m,
			        (double)id.m / g->rate);
		size_t used = nv == 1 ? 4 : nv == 2 ? 3 : g->at_inputs ? x.nin : 1;
		if (!rc && two && g->naxes > used && nv)
			dva_out(s,
			        "note: %zu of the signal's %zu channels are not among the index's "
			        "channels and were not "
			        "used\n",
			        g->naxes - used, g->naxes);
		else if (!rc && two && g->naxes > used)
			dva_out(s,
			        "note: %zu of the signal's %zu channels are not along the model's "
			        "axis %c and were not used\n",
			        g->naxes - used, g->naxes, s->model->dof);
		if (!rc && two)
			rc = frf_note(c, !strcmp(method, "sperling")  ? DVA_W_SPZ
			                 : !strcmp(method, "iso2631") ? wiso
			                                              : wz);
		if (!rc && !strcmp(method, "sperling"))
			dva_out(s, "note: the spectral form sums the FFT lines of the whole record "
			           "(0.5 .. 40 Hz) and depends "
			           "on the frequency resolution; the filter form does not\n");
	}
	free(yb);
	free(yd);
	return rc;
}

static const dva_argspec comfort_args[] = {
    {.key = "method", .type = ARG_CHOICE, .choices = "nmv|nva|nvd|cc|sperling|iso2631"},
    {.key = "vertical", .type = ARG_CHOICE, .choices = "wb|wb-iso"},
    {.key = "percentile", .type = ARG_CHOICE, .choices = "linear|nearest"},
    {.key = "weighting", .type = ARG_CHOICE, .choices = "wk|wb-iso|wb"},
    {.key = "table", .type = ARG_CHOICE, .choices = "yes|no"},
    {0},
};

const dva_cmd_entry cmd_comfort_entry = {
    .name = "comfort",
    .summary = "ride comfort of the loaded signal: bare vs with absorbers",
    .help =
        "A signal 'at input' (the air springs) is carried to the output node through the model's\n"
        "transmissibility (FFT, linear convolution without wrap-around) without and with the\n"
        "absorbers that are on; a signal 'at output' is evaluated as measured.\n"
        "Procedure (EN 12299 / UIC 513): weighted acceleration (causal biquads, or the exact\n"
        "analog weighting in the frequency domain at low rates), rms over consecutive 5 s blocks,\n"
        "95th and 50th percentiles over each 5 min zone (60 blocks; a shorter remainder is a\n"
        "partial zone), percentile by linear interpolation at rank 1 + p(n-1)/100 of the sorted\n"
        "blocks (percentile nearest: the nearest rank, x_(ceil(p n/100))); the headline is the\n"
        "mean over complete zones, or plainly a partial zone's value when the record is shorter\n"
        "than 5 min (a note says so and gives the block count). nmv also shows a_XP95, a_YP95,\n"
        "a_ZP95. A constant offset does not enter: the filters start in the steady state of the\n"
        "first sample.\n"
        "  nmv: N_MV = 6 sqrt(a_XP95^2 + a_YP95^2 + a_ZP95^2) (x, y: Wd; z: Wb) and the\n"
        "       vertical-only N_MV,z = 6 a_ZP95^Wb (the paper's index). Scale: < 1 very\n"
        "       comfortable, 1-2 comfortable, 2-4 medium, 4-5 uncomfortable, > 5 very "
        "uncomfortable.\n"
        "  nva: seated, N_VA = 4 a_ZP95^Wb + 2 sqrt(a_YA95^Wd^2 + a_ZA95^Wb^2) + 4 a_XD95^Wc\n"
        "       (channels seat-y, seat-z, back-x and floor z).\n"
        "  nvd: standing, N_VD = 3 sqrt(16 a_XP50^Wd^2 + 4 a_YP50^Wd^2 + a_ZP50^Wb^2) + 5 "
        "a_YP95^Wd.\n"
        "       For a signal at input, nva and nvd carry the floor z through the model (bare and\n"
        "       with absorbers) and take the other channels as measured (seat-y, seat-z, back-x;\n"
        "       for nvd the floor x, y): with absorbers only the floor term changes.\n"
        "  cc: continuous comfort Cc(t), the running 5 s rms every second from t = 5 s: a table\n"
        "       (not with `table no`) and the session's stored curves (x, y, z measured at the\n"
        "       output; z bare and with absorbers through the model), which `plot` then draws\n"
        "       against time and `export cc FILE.csv` writes; a design change, a new signal,\n"
        "       a sweep, `curves keep` or `curves clear` drops them.\n"
        "  sperling: Wz = 4.42 a_w,rms^0.3 with B_z (B_y = 1.25 B_z lateral), and the classic\n"
        "       spectral form 0.896 (sum b^3 F(f)/f)^0.1 (b peak cm/s^2), which depends on the\n"
        "       frequency resolution.\n"
        "  iso2631: ISO 2631-1 weighted rms a_w (z: Wk, or `weighting wb-iso` for rail as ISO\n"
        "       2631-4 has it, or wb; x/y: Wd), VDV, MTVV (1 s running rms), crest factor and\n"
        "       the checks of 6.2/6.3.3 (crest > 9, MTVV/a_w > 1.5, VDV/(a_w T^1/4) > 1.75) with\n"
        "       the standard's advice when one trips; MSDV_z (Wf, Annex D); with seat channels\n"
        "       the seated evaluation: seat (k 1), backrest (x Wc k 0.8, y/z Wd k 0.5/0.4), feet\n"
        "       (the floor, Wk, k 0.25/0.25/0.4), point totals a_v and the overall total.\n"
        "vertical wb-iso uses the ISO 2631-4 Wb instead of EN 12299's.\n"
        "On measured FRFs (load frf) the FRFs are interpolated onto the signal's lines inside\n"
        "their band and the response outside it is taken as 0; a note gives the estimated\n"
        "interpolation error and the share of the weighted input energy left out (a warning\n"
        "past 5 %). Sources and details: dva(5).",
    .args = comfort_args,
    .flags = CMD_LONG | CMD_NOJOURNAL,
    .exec = exec_comfort,
};

/* ---- signal bands, signal psd ---- */

/* The series a spectrum command shows: the floor z carried bare and with the
 * absorbers (a signal at the input, with a model), else every channel as
 * loaded. names and series point into the signal or the carried copies
 * (*own, to free). */
typedef struct specin {
	size_t n;
	const double *x[DVA_MAX_AXES];
	char name[DVA_MAX_AXES][72];
	double *own[2];
} specin;

static int spectrum_inputs(dva_ctx *c, specin *in)
{
	const dva_signal *g = c->s->signal;
	memset(in, 0, sizeof *in);
	if (!g->at_output && c->s->model) {
		dva_xfer_info info;
		if (comfort_series(c, 1, &in->own[0], &in->own[1], &info))
			return -1;
		in->x[0] = in->own[0], in->x[1] = in->own[1];
		snprintf(in->name[0], sizeof in->name[0], "z_bare");
		snprintf(in->name[1], sizeof in->name[1], "z_dva");
		in->n = 2;
		return 0;
	}
	in->n = 0;
	for (size_t k = 0; k < g->naxes; k++) {
		if (g->axis[k] == 'r')
			continue; /* spectra of accelerations only */
		in->x[in->n] = g->data + k * g->n;
		snprintf(in->name[in->n], sizeof in->name[in->n], "%s", g->name[k]);
		in->n++;
	}
	if (!in->n)
		return dva_fail(c, NULL, "the signal has no acceleration channel");
	return 0;
}

static void spectrum_free(specin *in)
{
	free(in->own[0]);
	free(in->own[1]);
}

static int spectrum_psds(dva_ctx *c, const specin *in, double seg, dva_psd *p)
{
	const dva_signal *g = c->s->signal;
	for (size_t k = 0; k < in->n; k++)
		if (dva_psd_welch(in->x[k], g->n, g->rate, seg, &p[k], c->e)) {
			for (size_t j = 0; j < k; j++)
				dva_psd_free(&p[j]);
			return dva_fail(c, NULL, "%s", c->e->msg);
		}
	return 0;
}

static int exec_signal_spectrum(dva_ctx *c, int bands)
{
	if (need_signal(c))
		return -1;
	const dva_signal *g = c->s->signal;
	dva_wkind w = DVA_W_NONE;
	if (dva_has(c, "weighting") &&
	    dva_weighting_parse(dva_str(c, "weighting", "none"), &w, c->e))
		return dva_fail(c, "weighting", "%s", c->e->msg);
	double seg = dva_num(c, "segment", 16);
	specin in;
	if (spectrum_inputs(c, &in))
		return -1;
	dva_psd p[DVA_MAX_AXES];
	if (spectrum_psds(c, &in, seg, p)) {
		spectrum_free(&in);
		return -1;
	}
	const char *head[DVA_MAX_AXES + 3];
	size_t nh = 0;
	head[nh++] = bands ? "band_hz" : "f_hz";
	if (bands) {
		head[nh++] = "lo_hz";
		head[nh++] = "hi_hz";
	}
	for (size_t k = 0; k < in.n; k++)
		head[nh++] = in.name[k];
	char title[700];
	snprintf(title, sizeof title,
	         "%s of %s%s (Welch: %.6g s Hann segments, 50 %% overlap, df %.6g Hz), %s%s",
	         bands ? "third-octave band rms" : "PSD", g->source,
	         in.own[0] ? ", floor z carried through the model bare and with the absorbers" : "",
	         (double)(p[0].nf - 1) * 2 / g->rate, p[0].df,
	         w == DVA_W_NONE ? "unweighted" : dva_weighting_source(w),
	         bands ? ", m/s^2" : ", (m/s^2)^2/Hz");
	dva_table *t = dva_table_new(title, nh, head);
	if (bands) {
		double ms[DVA_MAX_AXES] = {0};
		for (int b = -3; b <= 20; b++) {
			double fc = pow(10, b / 10.0), lo = fc * pow(10, -0.05),
			       hi = fc * pow(10, 0.05);
			if (lo >= g->rate / 2)
				break;
			size_t r = dva_table_row(t);
			dva_table_set(t, r, 0, "%.4g", fc);
			dva_table_set(t, r, 1, "%.6g", lo);
			dva_table_set(t, r, 2, "%.6g", hi);
			for (size_t k = 0; k < in.n; k++) {
				double v = dva_psd_band_rms(&p[k], w, lo, fmin(hi, g->rate / 2));
				ms[k] += v * v;
				dva_table_num(t, r, 3 + k, v);
			}
		}
		size_t r = dva_table_row(t);
		dva_table_set(t, r, 0, "%s", "all");
		for (size_t k = 0; k < in.n; k++)
			dva_table_num(t, r, 3 + k, sqrt(ms[k]));
	} else {
		double to = fmin(dva_num(c, "to", 100), g->rate / 2);
		for (size_t i = 0; i < p[0].nf && (double)i * p[0].df <= to + 1e-9; i++) {
			double f = (double)i * p[0].df, gw = dva_weighting_gain(w, f);
			size_t r = dva_table_row(t);
			dva_table_num(t, r, 0, f);
			for (size_t k = 0; k < in.n; k++)
				dva_table_num(t, r, 1 + k, gw * gw * p[k].S[i]);
		}
	}
	dva_emit_table(c->s, t);
	dva_table_free(t);
	for (size_t k = 0; k < in.n; k++)
		dva_psd_free(&p[k]);
	spectrum_free(&in);
	return 0;
}

static int exec_signal_bands(dva_ctx *c)
{
	return exec_signal_spectrum(c, 1);
}

static int exec_signal_psd(dva_ctx *c)
{
	return exec_signal_spectrum(c, 0);
}

static const dva_argspec signal_bands_args[] = {
    {.key = "weighting",
     .type = ARG_CHOICE,
     .choices = "none|wb|wb-iso|wc|wd|wk|wf|sperling-z|sperling-y"},
    {.key = "segment",
     .type = ARG_NUM,
     .dim = "s",
     .lo = 0,
     .hi = 1e6,
     .flags = ARG_EXCL_LO,
     .meta = "S"},
    {0},
};

static const dva_argspec signal_psd_args[] = {
    {.key = "weighting",
     .type = ARG_CHOICE,
     .choices = "none|wb|wb-iso|wc|wd|wk|wf|sperling-z|sperling-y"},
    {.key = "segment",
     .type = ARG_NUM,
     .dim = "s",
     .lo = 0,
     .hi = 1e6,
     .flags = ARG_EXCL_LO,
     .meta = "S"},
    {.key = "to",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = 1e7,
     .flags = ARG_EXCL_LO,
     .meta = "HZ"},
    {0},
};

const dva_cmd_entry cmd_signal_bands_entry = {
    .name = "signal bands",
    .summary = "third-octave band rms of the signal's channels, weighted or not",
    .help = "The rms in each third-octave band (centres 10^(n/10) Hz, 0.5 .. 100 Hz, edges\n"
            "fc 10^(+-1/20)) of each channel, from its Welch PSD (segment S seconds, default 16,\n"
            "Hann, 50 % overlap, mean removed per segment), weighted by |W|^2 with weighting W;\n"
            "the last row is the root sum of squares of the bands. A signal at the input with a\n"
            "model loaded: the floor z carried bare and with the absorbers (z_bare, z_dva).",
    .args = signal_bands_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_signal_bands,
};

const dva_cmd_entry cmd_signal_psd_entry = {
    .name = "signal psd",
    .summary = "Welch PSD of the signal's channels, weighted or not",
    .help =
        "One-sided PSD in (m/s^2)^2/Hz of each channel (Welch: segment S seconds, default 16,\n"
        "rounded to a power of two samples, Hann, 50 % overlap, mean removed per segment),\n"
        "times |W|^2 with weighting W, every line from 0 to `to` Hz (default 100). A signal at\n"
        "the input with a model loaded: the floor z carried bare and with the absorbers.\n"
        "`export table FILE.csv` writes it; `set format csv` prints it as CSV.",
    .args = signal_psd_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_signal_psd,
};

/* ---- plot psd, plot bands ---- */

#define PS_MAX (2 * DVA_MAX_AXES + 1)

/* What signal psd / signal bands print, as curves for the frontend's
 * xy_plot: each channel (unweighted), with `weighting W` each channel
 * weighted too and the weighting's own curve, |W|^2 (PSD) or |W| (bands)
 * scaled so that 1 is the top of the unweighted curves. */
static int exec_plot_spectrum(dva_ctx *c, int bands)
{
	if (need_signal(c))
		return -1;
	dva_session *s = c->s;
	if (!s->fe || !s->fe->xy_plot)
		return dva_fail(c, NULL, "this frontend cannot plot");
	const dva_signal *g = s->signal;
	dva_wkind w = DVA_W_NONE;
	if (dva_has(c, "weighting") &&
	    dva_weighting_parse(dva_str(c, "weighting", "none"), &w, c->e))
		return dva_fail(c, "weighting", "%s", c->e->msg);
	specin in;
	if (spectrum_inputs(c, &in))
		return -1;
	dva_psd p[DVA_MAX_AXES];
	if (spectrum_psds(c, &in, dva_num(c, "segment", 16), p)) {
		spectrum_free(&in);
		return -1;
	}
	/* the x values: the PSD's lines from the first above 0 Hz to fmax, or the
	 * band centres below half the rate */
	double fhi = fmin(dva_num(c, "fmax", 100), g->rate / 2);
	size_t nx = 0, cap = bands ? 24 : p[0].nf;
	double *x = malloc(cap * sizeof *x), *y = malloc(PS_MAX * cap * sizeof *y);
	int rc = -1;
	if (!x || !y) {
		dva_fail(c, NULL, "out of memory");
		goto out;
	}
	for (size_t i = 0; i < cap; i++) {
		double f = bands ? pow(10, ((double)i - 3) / 10.0) : (double)(i + 1) * p[0].df;
		if (bands ? f * pow(10, -0.05) >= g->rate / 2 : f > fhi + 1e-9 || i + 1 >= p[0].nf)
			break;
		x[nx++] = f;
	}
	if (!nx) {
		dva_fail(c, "fmax", "no line of the spectrum lies between 0 and %.6g Hz", fhi);
		goto out;
	}
	dva_xy_curve cv[PS_MAX];
	char lab[PS_MAX][96];
	size_t nc = 0;
	double top = 0;
	for (int weighted = 0; weighted <= (w != DVA_W_NONE); weighted++)
		for (size_t k = 0; k < in.n; k++) {
			double *yk = y + nc * cap;
			dva_wkind wk = weighted ? w : DVA_W_NONE;
			for (size_t i = 0; i < nx; i++) {
				if (bands) {
					double lo = x[i] * pow(10, -0.05),
					       hi = x[i] * pow(10, 0.05);
					yk[i] =
					    dva_psd_band_rms(&p[k], wk, lo, fmin(hi, g->rate / 2));
				} else {
					double gw = dva_weighting_gain(wk, x[i]);
					yk[i] = gw * gw * p[k].S[i + 1];
				}
				if (!weighted)
					top = fmax(top, yk[i]);
			}
			snprintf(lab[nc], sizeof lab[nc], "%s%s%s", in.name[k], weighted ? " " : "",
			         weighted ? dva_weighting_name(w) : "");
			cv[nc] = (dva_xy_curve){lab[nc], x, yk, nx};
			nc++;
		}
	if (w != DVA_W_NONE) {
		double *yk = y + nc * cap;
		for (size_t i = 0; i < nx; i++) {
			double gw = dva_weighting_gain(w, x[i]);
			yk[i] = (bands ? gw : gw * gw) * top;
		}
		snprintf(lab[nc], sizeof lab[nc], "%s %s (1 at the top)", bands ? "|W|" : "|W|^2",
		         dva_weighting_name(w));
		cv[nc] = (dva_xy_curve){lab[nc], x, yk, nx};
		nc++;
	}
	char title[700];
	if (dva_has(c, "title"))
		snprintf(title, sizeof title, "%s", dva_str(c, "title", ""));
	else
		snprintf(title, sizeof title, "%s of %s%s, %s",
		         bands ? "third-octave band rms" : "PSD (Welch)", g->source,
		         in.own[0] ? " carried to the output" : "",
		         w == DVA_W_NONE ? "unweighted" : "unweighted and weighted");
	int wd = 78, h = 24;
	if (!dva_has(c, "to") && s->fe->text_size)
		s->fe->text_size(s->fe, &wd, &h);
	dva_xy_spec sp = {.width = wd,
	                  .height = h,
	                  .title = title,
	                  .xlabel = "frequency [Hz]",
	                  .ylabel = bands ? "band rms [m/s^2]" : "PSD [(m/s^2)^2/Hz]",
	                  .logx = 1,
	                  .logy = 1,
	                  .ylo = top * (bands ? 1e-4 : 1e-6), /* leakage floors say nothing */
	                  .yhi = top * 2,
	                  .c = cv,
	                  .nc = nc};
	dva_err e = {{0}};
	const char *file = dva_str(c, "to", NULL);
	if (s->fe->xy_plot(s->fe, &sp, dva_str(c, "with", NULL), file, &e) < 0) {
		const char *key = strstr(e.msg, "control character") ? "title"
		                  : file                             ? "to"
		                  : dva_has(c, "with")               ? "with"
		                                                     : NULL;
		dva_fail(c, key && dva_has(c, key) ? key : NULL, "%s", e.msg);
		goto out;
	}
	rc = 0;
out:
	free(x);
	free(y);
	for (size_t k = 0; k < in.n; k++)
		dva_psd_free(&p[k]);
	spectrum_free(&in);
	return rc;
}

static int exec_plot_psd(dva_ctx *c)
{
	return exec_plot_spectrum(c, 0);
}

static int exec_plot_bands(dva_ctx *c)
{
	return exec_plot_spectrum(c, 1);
}

#define PLOT_SPEC_ARGS                                                                             \
	{.key = "weighting",                                                                       \
	 .type = ARG_CHOICE,                                                                       \
	 .choices = "none|wb|wb-iso|wc|wd|wk|wf|sperling-z|sperling-y"},                           \
	    {.key = "segment",                                                                     \
	     .type = ARG_NUM,                                                                      \
	     .dim = "s",                                                                           \
	     .lo = 0,                                                                              \
	     .hi = 1e6,                                                                            \
	     .flags = ARG_EXCL_LO,                                                                 \
	     .meta = "S"},                                                                         \
	    {.key = "with", .type = ARG_CHOICE, .choices = "ascii|gnuplot"},                       \
	    {.key = "to", .type = ARG_FILE, .meta = "FILE"},                                       \
	{                                                                                          \
		.key = "title", .type = ARG_WORD, .meta = "TEXT"                                   \
	}

static const dva_argspec plot_psd_args[] = {
    PLOT_SPEC_ARGS,
    {.key = "fmax",
     .type = ARG_NUM,
     .dim = "Hz",
     .lo = 0,
     .hi = 1e7,
     .flags = ARG_EXCL_LO,
     .meta = "HZ"},
    {0},
};

static const dva_argspec plot_bands_args[] = {
    PLOT_SPEC_ARGS,
    {0},
};

const dva_cmd_entry cmd_plot_psd_entry = {
    .name = "plot psd",
    .summary = "plot the Welch PSD of the signal's channels, and weighted",
    .help = "The PSD `signal psd` prints, on log axes from the first line above 0 Hz to\n"
            "fmax (default 100 Hz): each channel; with weighting W each channel weighted as\n"
            "well and the weighting's |W|^2 scaled so that 1 is the top of the unweighted\n"
            "curves. The y axis spans 6 decades below the top (plot bands: 4). A signal at\n"
            "the input with a model: the floor z carried bare and with the absorbers.\n"
            "with ascii|gnuplot, to FILE (.txt, or .png/.svg/.pdf), title TEXT as for `plot`;\n"
            "a gnuplot window keeps the spectrum until the next plot.",
    .args = plot_psd_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_plot_psd,
};

const dva_cmd_entry cmd_plot_bands_entry = {
    .name = "plot bands",
    .summary = "plot the third-octave band rms of the signal's channels, and weighted",
    .help = "The band rms `signal bands` prints (centres 0.5 .. 100 Hz) on log axes: each\n"
            "channel; with weighting W each channel weighted as well and the weighting's |W|\n"
            "at the centres scaled so that 1 is the top of the unweighted curves.\n"
            "with, to, title as for `plot psd`.",
    .args = plot_bands_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_plot_bands,
};

/* ---- export comfort ---- */

#define XC_MAXCOL 8

typedef struct xcomfort {
	size_t nb, ncol;
	const char *name[XC_MAXCOL];
	double *v[XC_MAXCOL]; /* nb values each */
} xcomfort;

/* One column: a channel, its weighting, and whether it is shown as Sperling's Wz. */
typedef struct xsrc {
	const double *a;
	dva_wkind w;
	int wzcol;
} xsrc;

static int write_xcomfort(FILE *out, const void *data, dva_err *e)
{
	const xcomfort *x = data;
	(void)e;
	fputs("block,t_start_s,t_end_s,zone", out);
	for (size_t k = 0; k < x->ncol; k++)
		fprintf(out, ",%s", x->name[k]);
	fputc('\n', out);
	for (size_t b = 0; b < x->nb; b++) {
		fprintf(out, "%zu,%.10g,%.10g,%zu", b + 1, (double)b * DVA_COMFORT_BLOCK,
		        (double)(b + 1) * DVA_COMFORT_BLOCK, b / DVA_COMFORT_ZONE + 1);
		for (size_t k = 0; k < x->ncol; k++)
			fprintf(out, ",%.10g", x->v[k][b]);
		fputc('\n', out);
	}
	return 0;
}

static int exec_export_comfort(dva_ctx *c)
{
	if (need_signal(c))
		return -1;
	const dva_signal *g = c->s->signal;
	dva_wkind wz = !strcmp(dva_str(c, "vertical", "wb"), "wb-iso") ? DVA_W_WB_ISO : DVA_W_WB;
	double *yb, *yd;
	dva_xfer_info info;
	if (comfort_series(c, 0, &yb, &yd, &info))
		return -1;
	const char *zn = wz == DVA_W_WB_ISO ? "wb_iso" : "wb";
	static char names[XC_MAXCOL][32];
	xsrc src[XC_MAXCOL];
	size_t nc = 0;
	if (yd) {
		snprintf(names[nc], 32, "a_z_%s_bare", zn), src[nc++] = (xsrc){yb, wz, 0};
		snprintf(names[nc], 32, "a_z_%s_dva", zn), src[nc++] = (xsrc){yd, wz, 0};
		snprintf(names[nc], 32, "wz_vertical_bare"), src[nc++] = (xsrc){yb, DVA_W_SPZ, 1};
		snprintf(names[nc], 32, "wz_vertical_dva"), src[nc++] = (xsrc){yd, DVA_W_SPZ, 1};
	} else {
		const double *px = chan(g, 'P', 'x'), *py = chan(g, 'P', 'y');
		if (px)
			snprintf(names[nc], 32, "a_x_wd"), src[nc++] = (xsrc){px, DVA_W_WD, 0};
		if (py)
			snprintf(names[nc], 32, "a_y_wd"), src[nc++] = (xsrc){py, DVA_W_WD, 0};
		if (yb)
			snprintf(names[nc], 32, "a_z_%s", zn), src[nc++] = (xsrc){yb, wz, 0};
		if (yb)
			snprintf(names[nc], 32, "wz_vertical"),
			    src[nc++] = (xsrc){yb, DVA_W_SPZ, 1};
		if (py)
			snprintf(names[nc], 32, "wz_lateral"), src[nc++] = (xsrc){py, DVA_W_SPY, 1};
	}
	xcomfort x = {0};
	int rc = 0;
	if (!nc)
		rc = dva_fail(c, NULL, "the signal has no floor channel (axis x, y or z)");
	for (size_t k = 0; k < nc && !rc; k++) {
		size_t nb;
		if (dva_weighted_blocks(src[k].a, g->n, g->rate, src[k].w, &x.v[k], &nb, c->e)) {
			rc = dva_fail(c, NULL, "%s", c->e->msg);
			break;
		}
		x.nb = nb;
		x.name[k] = names[k];
		x.ncol = k + 1;
		if (src[k].wzcol)
			for (size_t b = 0; b < nb; b++)
				x.v[k][b] = dva_sperling_of_rms(x.v[k][b]);
	}
	const char *path = dva_str(c, "file", "");
	if (!rc && dva_write_atomic(path, write_xcomfort, &x, c->e))
		rc = dva_fail(c, "file", "%s", c->e->msg);
	if (!rc)
		dva_out(c->s, "wrote %s (%zu blocks of 5 s, %zu zone%s; columns %s", path, x.nb,
		        (x.nb + DVA_COMFORT_ZONE - 1) / DVA_COMFORT_ZONE,
		        x.nb > DVA_COMFORT_ZONE ? "s" : "", x.ncol ? x.name[0] : "");
	for (size_t k = 0; k < x.ncol; k++) {
		if (!rc && k)
			dva_out(c->s, ", %s", x.name[k]);
		free(x.v[k]);
	}
	if (!rc)
		dva_out(c->s, ")\n");
	if (!rc && yd)
		rc = frf_note(c, wz);
	free(yb);
	free(yd);
	return rc;
}

static const dva_argspec export_comfort_args[] = {
    {.key = "file", .type = ARG_FILE, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "FILE.csv"},
    {.key = "vertical", .type = ARG_CHOICE, .choices = "wb|wb-iso"},
    {0},
};

const dva_cmd_entry cmd_export_comfort_entry = {
    .name = "export comfort",
    .summary = "write every 5 s block's weighted rms and Sperling Wz as CSV",
    .help = "Columns block, t_start_s, t_end_s, zone (5 min zones of 60 blocks; the last may be\n"
            "partial), then per floor axis the 5 s rms of the weighted acceleration in m/s^2\n"
            "(a_x_wd, a_y_wd, a_z_wb; vertical wb-iso: a_z_wb_iso) and Sperling's Wz of each\n"
            "block (filter form, wz_vertical with B_z, wz_lateral with B_y); for a signal at the\n"
            "input the carried floor z bare and with the absorbers (a_z_wb_bare, a_z_wb_dva,\n"
            "wz_vertical_bare, wz_vertical_dva). The values the percentiles of `comfort` rest on,\n"
            "with 10 significant digits; written atomically.",
    .args = export_comfort_args,
    .flags = CMD_NOJOURNAL | CMD_LONG,
    .exec = exec_export_comfort,
};

/* ---- export cc ---- */

static int write_cc(FILE *out, const void *data, dva_err *e)
{
	const dva_session *s = data;
	(void)e;
	fputs("t_s", out);
	for (size_t k = 0; k < s->ncurves; k++)
		fprintf(out, ",%s", s->curves[k].label);
	fputc('\n', out);
	for (size_t i = 0; i < s->curves[0].n; i++) {
		fprintf(out, "%.10g", s->curves[0].f[i]);
		for (size_t k = 0; k < s->ncurves; k++)
			fprintf(out, ",%.10g", creal(s->curves[k].H[i]));
		fputc('\n', out);
	}
	return 0;
}

static int exec_export_cc(dva_ctx *c)
{
	const dva_session *s = c->s;
	if (dva_session_curve_kind(s) != DVA_CURVE_TIME)
		return dva_fail(c, NULL,
		                "no Cc(t) curves are stored: run `comfort method cc` first");
	for (size_t k = 1; k < s->ncurves; k++)
		if (s->curves[k].n != s->curves[0].n ||
		    memcmp(s->curves[k].f, s->curves[0].f, s->curves[0].n * sizeof *s->curves[0].f))
			return dva_fail(c, NULL,
			                "the stored time curves do not share one time axis");
	const char *path = dva_str(c, "file", "");
	if (dva_write_atomic(path, write_cc, s, c->e))
		return dva_fail(c, "file", "%s", c->e->msg);
	dva_out(c->s, "wrote %s (%zu times, %zu curve%s)\n", path, s->curves[0].n, s->ncurves,
	        s->ncurves == 1 ? "" : "s");
	return 0;
}

static const dva_argspec export_cc_args[] = {
    {.key = "file", .type = ARG_FILE, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "FILE.csv"},
    {0},
};

const dva_cmd_entry cmd_export_cc_entry = {
    .name = "export cc",
    .summary = "write the stored Cc(t) curves as CSV",
    .help = "After `comfort method cc`: columns t_s and one per curve, named as in its table\n"
            "(cc_z_bare, cc_z_dva through the model; cc_x, cc_y, cc_z measured at the output),\n"
            "m/s^2, written atomically.",
    .args = export_cc_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_export_cc,
};
