/* Analysis commands: solve (band peak, mean and rms, bare against with
 * absorbers) and peaks (every resonance peak in the band, refined off the
 * grid, with the reduction against the bare structure's nearest peak). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../core/peaks.h"
#include "print.h"

typedef struct evalctx {
	const dva_session *s;
	const dva_excitation *x;
	int bare;
} evalctx;

static int eval_at(void *data, double f, double complex *H, dva_err *e)
{
	const evalctx *c = data;
	if (dva_interrupted(c->s))
		return dva_err_set(e, "interrupted (Ctrl-C) while refining a peak");
	return dva_response_at(c->s->model, c->s->abs, c->bare ? 0 : c->s->na, c->x, c->s->solver,
	                       f, H, e);
}

/* Peaks are refined between grid points by evaluating off the grid; an FRF
 * model has values on its lines only: its peaks are the largest lines. */
static dva_eval_fn refiner(const dva_session *s)
{
	return s->model && s->model->frf ? NULL : eval_at;
}

/* On an FRF model a peak stands this much (relative) above its higher base. */
#define DVA_FRF_PROMINENCE 0.05

/* Past this gain a warning says the coupling amplifies the FRFs' errors. */
#define DVA_FRF_GAIN_WARN 5.0

static void note_lines(dva_ctx *c, int prominent)
{
	if (c->s->model && c->s->model->frf)
		dva_out(c->s, "note: peaks on the %s lines (no refinement between them)%s\n",
		        c->s->model->frf->nf_meas ? "interpolated" : "measured",
		        prominent ? ", each standing 5 % above the higher of its two bases (noise "
		                    "makes no peak)"
		                  : "");
}

/* An error e in the driving-point FRF H at an absorber becomes e |R / (H + R)|
 * in the coupled response (first order, one absorber): large where H + R is
 * small, near the coupled system's anti-resonances. Said when it passes
 * DVA_FRF_GAIN_WARN in the band. Where a coherence gave the driving-point
 * FRFs' random error eps (frf.h), the coupled response's is
 * sqrt(sum over the absorbers of (eps g)^2), said as a note with its largest
 * value and a warning past DVA_FRF_RANDOM_WARN. */
#define DVA_FRF_RANDOM_WARN 0.05
static void warn_gain(dva_ctx *c, double lo, double hi)
{
	const dva_session *s = c->s;
	const dva_frf *r = s->model ? s->model->frf : NULL;
	if (!r)
		return;
	double worst = 0, fw = 0, rworst = 0, rf = 0, rin = 0, rg = 0, inmax = 0;
	const char *who = NULL;
	size_t np = r->np, nk = 0;
	for (size_t k = 0; k < r->nf; k++) {
		if (r->f[k] < lo || r->f[k] > hi)
			continue;
		double s2 = 0, ein = 0, gin = 0;
		int any = 0;
		for (size_t n = 0; n < s->na; n++) {
			const dva_absorber *a = &s->abs[n];
			if (!a->on || r->have[a->node * np + a->node] == DVA_FRF_MISSING)
				continue;
			double complex R = dva_absorber_coupling(a->m, a->k, a->c,
			                                         2 * M_PI * r->f[k]),
			               h = dva_frf_h(r, k, a->node, a->node);
			double g = cabs(R) / cabs(h + R);
			if (g > worst)
				worst = g, fw = r->f[k], who = a->name;
			double ep = r->eps ? r->eps[(k * np + a->node) * np + a->node] : NAN;
			if (!isnan(ep)) {
				any = 1;
				s2 += ep * ep * g * g;
				if (ep * g >= ein * gin)
					ein = ep, gin = g;
				inmax = fmax(inmax, ep);
			}
		}
		if (any)
			nk++;
		if (any && sqrt(s2) > rworst)
			rworst = sqrt(s2), rf = r->f[k], rin = ein, rg = gin;
	}
	if (worst > DVA_FRF_GAIN_WARN)
		dva_warn(
		    c->s,
		    "near %.6g Hz the coupling amplifies errors of the measured FRFs %.3g times "
		    "(|R / (H_PP + R)| at absorber %s): the result there is only as good as the "
		    "FRFs times that",
		    fw, worst, who);
	if (!nk)
		return;
	dva_out(c->s,
	        "note: random error from the coherence (%ld averages): the driving-point FRFs' "
	        "up to %.3g %%; the coupled |H| (first order, through |R / (H_PP + R)|) up to "
	        "%.3g %% near %.6g Hz (%.3g %% there times the gain %.3g), one standard "
	        "deviation\n",
	        r->averages, 100 * inmax, 100 * rworst, rf, 100 * rin, rg);
	if (rworst > DVA_FRF_RANDOM_WARN)
		dva_warn(c->s,
		         "near %.6g Hz the coupled response's random error from the coherence is "
		         "%.3g %%: more averages, or a better coherence there, before trusting it",
		         rf, 100 * rworst);
}

typedef struct curves {
	double *f;
	size_t nf;
	double complex *bare, *dva;
	double lo, hi;
	dva_excitation x;
} curves;

static void curves_free(curves *c)
{
	free(c->f);
	free(c->bare);
	free(c->dva);
}

static int get_curves(dva_ctx *c, curves *k)
{
	memset(k, 0, sizeof *k);
	if (dva_need_model(c))
		return -1;
	if (dva_session_excitation(c->s, &k->x, c->e) ||
	    dva_session_curves(c->s, &k->f, &k->nf, &k->bare, &k->dva, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	dva_session_band(c->s, k->f, k->nf, &k->lo, &k->hi);
	const dva_argval *b = dva_arg(c, "band");
	if (b) {
		if (!(b->num[1] > b->num[0])) {
			curves_free(k);
			return dva_fail(c, "band", "HI must be above LO");
		}
		k->lo = b->num[0];
		k->hi = b->num[1];
	}
	return 0;
}

/* The harm outside the band, when absorbers act (harm.h). */
static void report_outside(dva_ctx *c, const curves *k)
{
	int any = 0;
	for (size_t i = 0; i < c->s->na; i++)
		any |= c->s->abs[i].on;
	if (any)
		dva_report_harm(c->s, k->f, k->bare, k->dva, k->nf, k->lo, k->hi);
}

static int exec_solve(dva_ctx *c)
{
	curves k;
	if (get_curves(c, &k))
		return -1;
	evalctx eb = {c->s, &k.x, 1}, ed = {c->s, &k.x, 0};
	dva_peak pb, pd;
	double mb, md, rb, rd;
	if (dva_peak_max(k.f, k.bare, k.nf, k.lo, k.hi, refiner(c->s), &eb, &pb, c->e) ||
	    dva_peak_max(k.f, k.dva, k.nf, k.lo, k.hi, refiner(c->s), &ed, &pd, c->e) ||
	    dva_band_stats(k.f, k.bare, k.nf, k.lo, k.hi, NULL, &mb, &rb, c->e) ||
	    dva_band_stats(k.f, k.dva, k.nf, k.lo, k.hi, NULL, &md, &rd, c->e)) {
		curves_free(&k);
		return dva_fail(c, NULL, "%s", c->e->msg);
	}
	char title[160];
	snprintf(title, sizeof title, "%s, band %.6g .. %.6g Hz", dva_kind_name(c->s->kind), k.lo,
	         k.hi);
	static const char *const head[] = {"quantity", "bare", "dva", "change_pct"};
	dva_table *t = dva_table_new(title, 4, head);
	if (!t) {
		curves_free(&k);
		return dva_fail(c, NULL, "out of memory");
	}
	struct {
		const char *name;
		double b, d;
		int pct;
	} rows[] = {{"peak", pb.abs, pd.abs, 1},
	            {"peak_freq_hz", pb.f, pd.f, 0},
	            {"mean", mb, md, 1},
	            {"rms", rb, rd, 1}};
	for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
		size_t r = dva_table_row(t);
		dva_table_set(t, r, 0, "%s", rows[i].name);
		dva_table_num(t, r, 1, rows[i].b);
		dva_table_num(t, r, 2, rows[i].d);
		if (rows[i].pct && isinf(rows[i].b) && isfinite(rows[i].d))
			dva_table_set(t, r, 3, "%.2f", -100.0);
		else if (rows[i].pct && rows[i].b > 0 && isfinite(rows[i].b))
			dva_table_set(t, r, 3, "%.2f", 100 * (rows[i].d - rows[i].b) / rows[i].b);
	}
	dva_emit_table(c->s, t);
	dva_table_free(t);
	if (pb.edge || pd.edge)
		dva_out(
		    c->s,
		    "note: the highest value sits on an edge of the band, not on a resonance\n");
	note_lines(c, 0);
	warn_gain(c, k.lo, k.hi);
	report_outside(c, &k);
	curves_free(&k);
	return 0;
}

static const dva_argspec solve_args[] = {
    DVA_ARG_BAND,
    {0},
};

const dva_cmd_entry cmd_solve_entry = {
    .name = "solve",
    .summary = "peak, mean and rms in the band, bare against with absorbers",
    .help = "Rows: peak (the highest |H| in the band, refined off the grid), peak_freq_hz,\n"
            "mean (the average |H| over the band's grid frequencies: the paper's Eq. 17) and\n"
            "rms; columns bare, dva (with the active absorbers) and change_pct. Then the worst\n"
            "change outside the band: |H| with absorbers against the bare structure's largest\n"
            "|H| within a third octave of each grid frequency outside the band, and where.",
    .args = solve_args,
    .flags = CMD_NOJOURNAL | CMD_LINES,
    .exec = exec_solve,
};

static int exec_peaks(dva_ctx *c)
{
	curves k;
	if (get_curves(c, &k))
		return -1;
	evalctx eb = {c->s, &k.x, 1}, ed = {c->s, &k.x, 0};
	dva_peak *pb = NULL, *pd = NULL;
	size_t nb = 0, nd = 0;
	if (dva_peaks_find(k.f, k.bare, k.nf, k.lo, k.hi, refiner(c->s), &eb, &pb, &nb, c->e) ||
	    dva_peaks_find(k.f, k.dva, k.nf, k.lo, k.hi, refiner(c->s), &ed, &pd, &nd, c->e)) {
		free(pb);
		curves_free(&k);
		return dva_fail(c, NULL, "%s", c->e->msg);
	}
	if (c->s->model->frf) {
		/* measured lines carry noise: a peak must stand out of it */
		dva_peaks_prominent(pb, &nb, k.f, k.bare, k.nf, k.lo, k.hi, DVA_FRF_PROMINENCE);
		dva_peaks_prominent(pd, &nd, k.f, k.dva, k.nf, k.lo, k.hi, DVA_FRF_PROMINENCE);
	}
	static const char *const head[] = {"freq_hz", "abs", "bare_abs", "reduction_pct",
	                                   "bare_freq_hz"};
	char title[160];
	snprintf(title, sizeof title, "peaks of the %s, band %.6g .. %.6g Hz",
	         dva_kind_name(c->s->kind), k.lo, k.hi);
	dva_table *t = dva_table_new(title, 5, head);
	if (!t) {
		free(pb);
		free(pd);
		curves_free(&k);
		return dva_fail(c, NULL, "out of memory");
	}
	for (size_t i = 0; i < nd; i++) {
		/* the bare peak it came from: the nearest in log frequency */
		long best = -1;
		for (size_t q = 0; q < nb; q++)
			if (best < 0 ||
			    fabs(log(pb[q].f / pd[i].f)) < fabs(log(pb[best].f / pd[i].f)))
				best = (long)q;
		size_t r = dva_table_row(t);
		dva_table_num(t, r, 0, pd[i].f);
		dva_table_num(t, r, 1, pd[i].abs);
		if (best >= 0) {
			dva_table_num(t, r, 2, pb[best].abs);
			dva_table_set(t, r, 3, "%.2f", 100 * (1 - pd[i].abs / pb[best].abs));
			dva_table_num(t, r, 4, pb[best].f);
		}
	}
	dva_emit_table(c->s, t);
	if (!nd)
		dva_out(c->s, "no resonance peak in the band\n");
	note_lines(c, 1);
	warn_gain(c, k.lo, k.hi);
	report_outside(c, &k);
	dva_table_free(t);
	free(pb);
	free(pd);
	curves_free(&k);
	return 0;
}

const dva_cmd_entry cmd_peaks_entry = {
    .name = "peaks",
    .summary = "the resonance peaks in the band, with the reduction against the bare structure",
    .help = "Each local maximum of |H| with absorbers, highest first, refined between grid\n"
            "points (golden-section search) so that frequency and height do not depend on the\n"
            "grid. bare_abs and bare_freq_hz: the bare structure's peak nearest in frequency\n"
            "(the resonance it came from); reduction_pct = 100 (1 - abs / bare_abs). Then the\n"
            "worst change outside the band, as solve shows it.",
    .args = solve_args,
    .flags = CMD_NOJOURNAL | CMD_LINES,
    .exec = exec_peaks,
};

/* sweep speed V1,V2,... : the band peak of the load case at each speed */
static int exec_sweep_speed(dva_ctx *c)
{
	dva_session *s = c->s;
	if (dva_need_model(c))
		return -1;
	if (s->lc != 2)
		return dva_fail(c, NULL,
		                "sweep speed needs a load case by speed: 'input node ... speed V "
		                "positions P,...'");
	const dva_argval *v = dva_arg(c, "values");
	for (size_t i = 0; i < v->nlist; i++)
		if (!(v->list[i] > 0) || !isfinite(v->list[i]))
			return dva_fail(c, "values", "speeds are finite numbers > 0 m/s (got %g)",
			                v->list[i]);
	static const char *const head[] = {"speed_ms", "speed_kmh",   "bare_peak", "bare_peak_hz",
	                                   "dva_peak", "dva_peak_hz", "dva_mean",  "reduction_pct"};
	char title[200];
	snprintf(title, sizeof title,
	         "sweep speed: %s peak in the band, inputs delayed by position / speed",
	         dva_kind_name(s->kind));
	dva_table *t = dva_table_new(title, 8, head);
	if (!t)
		return dva_fail(c, NULL, "out of memory");
	double keep = s->lc_speed;
	int rc = 0;
	for (size_t i = 0; i < v->nlist && !rc; i++) {
		s->lc_speed = v->list[i];
		curves k;
		rc = get_curves(c, &k);
		if (rc)
			break;
		evalctx eb = {s, &k.x, 1}, ed = {s, &k.x, 0};
		dva_peak pb, pd;
		double md;
		if (dva_peak_max(k.f, k.bare, k.nf, k.lo, k.hi, refiner(c->s), &eb, &pb, c->e) ||
		    dva_peak_max(k.f, k.dva, k.nf, k.lo, k.hi, refiner(c->s), &ed, &pd, c->e) ||
		    dva_band_stats(k.f, k.dva, k.nf, k.lo, k.hi, NULL, &md, NULL, c->e)) {
			curves_free(&k);
			rc = dva_fail(c, NULL, "%s", c->e->msg);
			break;
		}
		size_t r = dva_table_row(t);
		dva_table_num(t, r, 0, v->list[i]);
		dva_table_num(t, r, 1, 3.6 * v->list[i]);
		dva_table_num(t, r, 2, pb.abs);
		dva_table_num(t, r, 3, pb.f);
		dva_table_num(t, r, 4, pd.abs);
		dva_table_num(t, r, 5, pd.f);
		dva_table_num(t, r, 6, md);
		dva_table_set(t, r, 7, "%.2f", 100 * (1 - pd.abs / pb.abs));
		curves_free(&k);
	}
	s->lc_speed = keep;
	dva_session_clear_curves(s);
	if (rc) {
		dva_table_free(t);
		return -1;
	}
	dva_emit_table(s, t);
	dva_table_free(t);
	return 0;
}

static const dva_argspec sweep_speed_args[] = {
    {.key = "values", .type = ARG_LIST, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "V[,V...]"},
    {0},
};

const dva_cmd_entry cmd_sweep_speed_entry = {
    .name = "sweep speed",
    .summary = "the band peak at several speeds of a load case by speed and positions",
    .help = "VALUES: speeds in m/s (a list 40,60,80 or a range 40:100:10). At each the inputs\n"
            "of 'input node ... speed V positions P,...' are delayed by P_b / V and the bare\n"
            "and coupled responses are solved; columns speed_ms, speed_kmh, bare_peak and\n"
            "bare_peak_hz, dva_peak and dva_peak_hz, dva_mean (the band mean of |H|) and\n"
            "reduction_pct = 100 (1 - dva_peak / bare_peak). The session's speed is kept.\n"
            "Example: input node 57,449,91,483 motion speed 97.2 positions 0,2.5,17.5,20;\n"
            "         sweep speed 40:100:10",
    .args = sweep_speed_args,
    .flags = CMD_NOJOURNAL | CMD_LONG | CMD_LINES,
    .exec = exec_sweep_speed,
};
