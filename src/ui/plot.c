/* The plot callback: collects the session's curves (bare, with absorbers,
 * stored sweep curves) and hands them to the canvas or to gnuplot. One
 * gnuplot process serves the whole run, so a window stays open and follows
 * the design. */
#define _GNU_SOURCE
#include "plot.h"

#include <complex.h>
#include <langinfo.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../io/io.h"
#include "field.h"
#include "gnuplot.h"

static dva_gp *gp;         /* the one gnuplot process, started on first use */
static int gp_window;      /* a live window shows the session */
static int gp_nowin;       /* a window could not be opened: dumb from now on */
static char gp_title[256]; /* the title it was drawn with */
static int gp_still;       /* drawing curves handed over whole: the window will not follow */
static int gp_async;       /* redraws of an open window do not wait for gnuplot */

int dva_ui_utf8(void)
{
	const char *cs = nl_langinfo(CODESET);
	return cs && (!strcasecmp(cs, "UTF-8") || !strcasecmp(cs, "utf8"));
}

const char *dva_ui_kind_label(dva_resp_kind k)
{
	switch (k) {
	case DVA_RECEPTANCE:
		return "|receptance| [m/N]";
	case DVA_MOBILITY:
		return "|mobility| [m/(N s)]";
	case DVA_ACCELERANCE:
		return "|accelerance| [m/(N s^2)]";
	case DVA_TRANSMISSIBILITY:
		return "|transmissibility| [-]";
	case DVA_RELATIVE:
		return "|relative displacement / input| [-]";
	}
	return "|H|";
}

void dva_plot_data_free(dva_plot_data *d)
{
	free(d->f);
	for (size_t k = 0; k < DVA_CANVAS_MAXSERIES; k++)
		free(d->mag[k]);
	memset(d, 0, sizeof *d);
}

static double *magnitudes(const double complex *H, size_t n)
{
	double *m = malloc((n ? n : 1) * sizeof *m);
	if (m)
		for (size_t i = 0; i < n; i++)
			m[i] = cabs(H[i]);
	return m;
}

/* A stored curve that did not fit among the series. */
static void left_out(dva_plot_data *d, const char *label)
{
	size_t n = strlen(d->left);
	if (n + strlen(label) + 6 < sizeof d->left)
		snprintf(d->left + n, sizeof d->left - n, "%s%s", n ? ", " : "", label);
	else if (n + 6 < sizeof d->left && !strstr(d->left, "..."))
		snprintf(d->left + n, sizeof d->left - n, ", ...");
	d->nleft++;
}

int dva_plot_data_from(const dva_session *s, const double *f, size_t nf, const double complex *bare,
                       const double complex *with, dva_plot_data *d, dva_err *e)
{
	memset(d, 0, sizeof *d);
	size_t non = 0;
	for (size_t i = 0; i < s->na; i++)
		non += s->abs[i].on != 0;
	d->nf = nf;
	d->f = malloc((nf ? nf : 1) * sizeof *d->f);
	if (d->f)
		memcpy(d->f, f, nf * sizeof *f);
	d->mag[0] = magnitudes(bare, nf);
	snprintf(d->label[0], sizeof d->label[0], "bare");
	d->ns = 1;
	if (with) {
		d->mag[1] = magnitudes(with, nf);
		snprintf(d->label[1], sizeof d->label[1], "with %zu absorber%s", non,
		         non == 1 ? "" : "s");
		d->ns = 2;
	}
	for (size_t k = 0; k < d->ns; k++)
		d->s[k] = (dva_series){d->label[k], d->f, d->mag[k], d->nf};
	for (size_t c = 0; c < s->ncurves; c++) {
		if (s->curves[c].kind != DVA_CURVE_FREQ)
			continue;
		if (d->ns >= DVA_CANVAS_MAXSERIES) {
			left_out(d, s->curves[c].label);
			continue;
		}
		size_t k = d->ns++;
		d->mag[k] = magnitudes(s->curves[c].H, s->curves[c].n);
		snprintf(d->label[k], sizeof d->label[k], "%s", s->curves[c].label);
		d->s[k] = (dva_series){d->label[k], s->curves[c].f, d->mag[k], s->curves[c].n};
	}
	int bad = !d->f;
	for (size_t k = 0; k < d->ns; k++)
		bad |= !d->mag[k];
	if (bad) {
		dva_plot_data_free(d);
		return dva_err_set(e, "out of memory");
	}
	snprintf(d->xlabel, sizeof d->xlabel, "frequency [Hz]");
	snprintf(d->ylabel, sizeof d->ylabel, "%s", dva_ui_kind_label(s->kind));
	if (s->band_hi > s->band_lo) {
		d->band_lo = s->band_lo;
		d->band_hi = s->band_hi;
	}
	d->logx = s->grid.log;
	d->logy = 1;
	memcpy(d->view_x, s->view_x, sizeof d->view_x);
	memcpy(d->view_y, s->view_y, sizeof d->view_y);
	return 0;
}

int dva_plot_data_time(const dva_session *s, dva_plot_data *d, dva_err *e)
{
	memset(d, 0, sizeof *d);
	if (dva_session_curve_kind(s) != DVA_CURVE_TIME)
		return dva_err_set(e, "no stored time curves");
	for (size_t c = 0; c < s->ncurves; c++) {
		const dva_curve *cv = &s->curves[c];
		if (d->ns >= DVA_CANVAS_MAXSERIES) {
			left_out(d, cv->label);
			continue;
		}
		size_t k = d->ns++;
		d->mag[k] = malloc((cv->n ? cv->n : 1) * sizeof *d->mag[k]);
		if (!d->mag[k]) {
			dva_plot_data_free(d);
			return dva_err_set(e, "out of memory");
		}
		for (size_t i = 0; i < cv->n; i++)
			d->mag[k][i] = creal(cv->H[i]);
		snprintf(d->label[k], sizeof d->label[k], "%s", cv->label);
		d->s[k] = (dva_series){d->label[k], cv->f, d->mag[k], cv->n};
	}
	snprintf(d->xlabel, sizeof d->xlabel, "time [s]");
	snprintf(d->ylabel, sizeof d->ylabel, "%s", s->curves[0].ylabel);
	d->time = 1;
	return 0;
}

int dva_plot_data_get(const dva_session *s, dva_plot_data *d, dva_err *e)
{
	memset(d, 0, sizeof *d);
	if (!s->model)
		return dva_err_set(e,
		                   "no model: nothing to plot (model sdof ... or load model FILE)");
	double complex *bare = NULL, *with = NULL;
	double *f = NULL;
	size_t nf = 0, non = 0;
	for (size_t i = 0; i < s->na; i++)
		non += s->abs[i].on != 0;
	if (dva_session_curves(s, &f, &nf, &bare, non ? &with : NULL, e) < 0)
		return -1;
	int rc = dva_plot_data_from(s, f, nf, bare, with, d, e);
	free(f);
	free(bare);
	free(with);
	return rc;
}

static int ends_with(const char *s, const char *ext)
{
	size_t n = strlen(s), k = strlen(ext);
	return n >= k && !strcasecmp(s + n - k, ext);
}

static int ascii_plot(dva_frontend *fe, const dva_plot_data *d, const char *file, const char *title,
                      int w, int h, int utf8, char **text, dva_err *e)
{
	dva_plot_spec sp = {.width = w,
	                    .height = h,
	                    .logx = d->logx,
	                    .logy = d->logy,
	                    .band_lo = d->band_lo,
	                    .band_hi = d->band_hi,
	                    .title = title,
	                    .xlabel = d->xlabel,
	                    .ylabel = d->ylabel,
	                    .utf8 = utf8,
	                    .legend = 1,
	                    .marks = 1, /* text has no colour */
	                    .xlo = d->view_x[0],
	                    .xhi = d->view_x[1],
	                    .ylo = d->view_y[0],
	                    .yhi = d->view_y[1]};
	dva_canvas *c = dva_canvas_draw(&sp, d->s, d->ns);
	if (!c)
		return dva_err_set(e, "plot: %d x %d is too small for a plot", w, h);
	char *t = dva_canvas_text(c);
	dva_canvas_free(c);
	if (!t)
		return dva_err_set(e, "out of memory");
	int rc = 0;
	if (file) {
		rc = dva_write_text(file, t, e);
		free(t);
	} else if (text) {
		*text = t;
	} else {
		if (fe && fe->print)
			fe->print(fe, t);
		free(t);
	}
	return rc;
}

static void say(dva_frontend *fe, const char *msg)
{
	if (fe && fe->error)
		fe->error(fe, msg);
}

/* What plot draws: a stored time set, else the frequency response. */
static int plot_data(const dva_session *s, dva_plot_data *d, dva_err *e)
{
	return dva_session_curve_kind(s) == DVA_CURVE_TIME ? dva_plot_data_time(s, d, e)
	                                                   : dva_plot_data_get(s, d, e);
}

static int gp_restart(dva_err *e)
{
	if (gp && !dva_gp_ok(gp)) {
		dva_gp_stop(gp);
		gp = NULL;
		gp_window = 0;
	}
	if (!gp)
		gp = dva_gp_start(e);
	return gp ? 0 : -1;
}

/* gnuplot running: 0. Otherwise a file cannot be written (-1, e says why),
 * and for the screen the user is told that `instead` is shown (1). */
static int gp_ready(dva_frontend *fe, const char *file, const char *instead, dva_err *e)
{
	dva_err ge;
	if (gp_restart(&ge) == 0)
		return 0;
	if (file)
		return dva_err_set(e, "%s; cannot write %s", ge.msg, file);
	char msg[DVA_ERRLEN + 64];
	snprintf(msg, sizeof msg, "%s; showing %s instead", ge.msg, instead);
	say(fe, msg);
	return 1;
}

/* What draws a plot: 1 gnuplot (asked for, or a .png/.svg/.pdf file), 0
 * text; -1 when the file's name does not suit it. */
static int plot_target(const char *how, const char *file, dva_err *e)
{
	const char *term = file ? dva_gp_file_term(file) : NULL;
	int want_gp = how ? !strcmp(how, "gnuplot") : term != NULL;
	if (file && want_gp && !term)
		return dva_err_set(e, "%s: gnuplot writes .png, .svg or .pdf files", file);
	if (file && !want_gp && term)
		return dva_err_set(
		    e, "%s: an ASCII plot is text: name the file .txt (or plot with gnuplot)",
		    file);
	if (file && !want_gp && !ends_with(file, ".txt"))
		return dva_err_set(
		    e,
		    "%s: an ASCII plot is written to a .txt file (gnuplot writes .png, .svg, .pdf)",
		    file);
	return want_gp;
}

/* The plot through gnuplot: a window where there is one, else the dumb
 * picture into *text (or fe->print), or a file. */
static int gp_plot(dva_frontend *fe, const dva_plot_data *d, const char *file, const char *title,
                   int w, int h, char **text, int refresh, dva_err *e)
{
	int ready = gp_ready(fe, file, "the ASCII plot", e);
	if (ready < 0)
		return -1;
	if (ready > 0)
		return ascii_plot(fe, d, NULL, title, w, h, dva_ui_utf8(), text, e);
	dva_err ge;
	const char *wterm = file || gp_nowin ? NULL : dva_gp_window_term(gp);
	dva_gp_plot p = {.title = title,
	                 .xlabel = d->xlabel,
	                 .ylabel = d->ylabel,
	                 .logx = d->logx,
	                 .logy = d->logy,
	                 .band_lo = d->band_lo,
	                 .band_hi = d->band_hi,
	                 .s = d->s,
	                 .ns = d->ns,
	                 .target = file    ? DVA_GP_FILE
	                           : wterm ? DVA_GP_WINDOW
	                                   : DVA_GP_DUMB,
	                 .file = file,
	                 .dumb_w = w,
	                 .dumb_h = h,
	                 .from_zero = d->time,
	                 .xlo = d->view_x[0],
	                 .xhi = d->view_x[1],
	                 .ylo = d->view_y[0],
	                 .yhi = d->view_y[1],
	                 /* a window already open follows the design without waiting:
	                  * its errors come through dva_ui_plot_pump */
	                 .async = refresh && gp_async && gp_window && wterm};
	char *out = NULL;
	int win = 0;
	int rc = dva_gp_draw(gp, &p, &out, &win, e);
	if (rc < 0 && wterm && !dva_gp_ok(gp)) {
		/* gnuplot ended opening the window (no X server behind DISPLAY, say):
		 * a fresh one draws the dumb picture, and so does every later plot */
		char msg[2 * DVA_ERRLEN];
		snprintf(msg, sizeof msg,
		         "gnuplot could not open a %s window (%s); using the dumb terminal", wterm,
		         e->msg);
		say(fe, msg);
		gp_nowin = 1;
		if (gp_restart(&ge) < 0)
			return dva_err_set(e, "%s", ge.msg);
		p.target = DVA_GP_DUMB;
		rc = dva_gp_draw(gp, &p, &out, &win, e);
	}
	if (rc < 0)
		return -1;
	if (!file) {
		if (win && (!gp_window || gp_still) && fe && fe->print) {
			char msg[128];
			snprintf(msg, sizeof msg, "gnuplot: the plot is in a %s window%s\n", wterm,
			         gp_still ? "" : "; it follows the design");
			fe->print(fe, msg);
		}
		gp_window = win;
		snprintf(gp_title, sizeof gp_title, "%s", title ? title : "");
	}
	if (out) {
		if (text)
			*text = out;
		else {
			if (fe && fe->print)
				fe->print(fe, out);
			free(out);
		}
	}
	return 0;
}

int dva_ui_plot_sized(dva_frontend *fe, dva_session *s, const char *how, const char *file,
                      const char *title, int width, int height, char **text, dva_err *e)
{
	if (text)
		*text = NULL;
	int w = width > 0 ? width : 78, h = height > 0 ? height : 24;
	int want_gp = plot_target(how, file, e);
	if (want_gp < 0)
		return -1;

	dva_plot_data d;
	if (plot_data(s, &d, e) < 0)
		return -1;
	if (d.nleft) {
		char msg[600];
		snprintf(msg, sizeof msg, "note: %zu stored curve%s left out (a plot draws %d): %s",
		         d.nleft, d.nleft == 1 ? "" : "s", DVA_CANVAS_MAXSERIES, d.left);
		say(fe, msg);
	}
	int rc = want_gp ? gp_plot(fe, &d, file, title, w, h, text, 0, e)
	                 : ascii_plot(fe, &d, file, title, w, h, dva_ui_utf8(), text, e);
	dva_plot_data_free(&d);
	return rc;
}

int dva_ui_plot(dva_frontend *fe, dva_session *s, const char *how, const char *file,
                const char *title, dva_err *e)
{
	return dva_ui_plot_sized(fe, s, how, file, title, 0, 0, NULL, e);
}

void dva_ui_plot_refresh_with(dva_frontend *fe, dva_session *s, const dva_plot_data *d)
{
	if (!gp || !gp_window || (!s->model && dva_session_curve_kind(s) != DVA_CURVE_TIME))
		return;
	dva_err e;
	char title[256];
	snprintf(title, sizeof title, "%s", gp_title);
	dva_plot_data own;
	if (dva_session_curve_kind(s) == DVA_CURVE_TIME)
		d = NULL; /* the workbench's curves are the frequency response */
	if (!d) {
		if (plot_data(s, &own, &e) < 0) {
			say(fe, e.msg);
			return;
		}
	}
	if (gp_plot(fe, d ? d : &own, NULL, title[0] ? title : NULL, 0, 0, NULL, 1, &e) < 0)
		say(fe, e.msg);
	if (!d)
		dva_plot_data_free(&own);
}

void dva_ui_plot_refresh(dva_frontend *fe, dva_session *s)
{
	dva_ui_plot_refresh_with(fe, s, NULL);
}

void dva_ui_plot_async(int on)
{
	gp_async = on;
}

int dva_ui_plot_pending(void)
{
	return dva_gp_pending(gp);
}

int dva_ui_plot_pump(char *msg, size_t len)
{
	return dva_gp_pump(gp, msg, len);
}

void dva_ui_plot_shutdown(void)
{
	dva_gp_stop(gp);
	gp = NULL;
	gp_window = 0;
	gp_nowin = 0;
}

static int field_text_out(dva_frontend *fe, const dva_field_spec *sp, const char *file, dva_err *e)
{
	char *t = dva_field_text(sp, e);
	if (!t)
		return -1;
	int rc = 0;
	if (file)
		rc = dva_write_text(file, t, e);
	else if (fe && fe->print)
		fe->print(fe, t);
	free(t);
	return rc;
}

int dva_ui_field_plot(dva_frontend *fe, const dva_field_spec *sp, const char *how, const char *file,
                      dva_err *e)
{
	int want_gp = plot_target(how, file, e);
	if (want_gp < 0)
		return -1;
	if (!want_gp)
		return field_text_out(fe, sp, file, e);
	int ready = gp_ready(fe, file, "the text picture", e);
	if (ready < 0)
		return -1;
	if (ready > 0)
		return field_text_out(fe, sp, NULL, e);
	const char *wterm = file || gp_nowin ? NULL : dva_gp_window_term(gp);
	if (!file && !wterm)
		return field_text_out(fe, sp, NULL,
		                      e); /* dumb squares say less than the text picture */
	int ia, ib;
	dva_field_axes(sp, &ia, &ib);
	const double *c[3] = {sp->x, sp->y, sp->z};
	static const char *const axl[3] = {"x [m]", "y [m]", "z [m]"};
	double *mx = malloc((sp->nmark + 1) * sizeof *mx),
	       *my = malloc((sp->nmark + 1) * sizeof *my);
	char *mch = malloc(sp->nmark + 1);
	if (!mx || !my || !mch) {
		free(mx), free(my), free(mch);
		return dva_err_set(e, "out of memory");
	}
	size_t nm = 0;
	for (size_t k = 0; k < sp->nmark; k++)
		if (sp->mark[k].point < sp->n) {
			mx[nm] = c[ia][sp->mark[k].point], my[nm] = c[ib][sp->mark[k].point],
			mch[nm] = sp->mark[k].ch;
			nm++;
		}
	double *ex = sp->nedge ? malloc(2 * sp->nedge * sizeof *ex) : NULL,
	       *ey = sp->nedge ? malloc(2 * sp->nedge * sizeof *ey) : NULL;
	if (sp->nedge && (!ex || !ey)) {
		free(mx), free(my), free(mch), free(ex), free(ey);
		return dva_err_set(e, "out of memory");
	}
	for (size_t k = 0; k < 2 * sp->nedge; k++)
		ex[k] = sp->edge[3 * k + (size_t)ia], ey[k] = sp->edge[3 * k + (size_t)ib];
	dva_gp_field f = {.x = c[ia],
	                  .y = c[ib],
	                  .v = sp->v,
	                  .n = sp->n,
	                  .diverging = sp->diverging,
	                  .vlabel = sp->what,
	                  .mx = mx,
	                  .my = my,
	                  .mch = mch,
	                  .nm = nm,
	                  .note = sp->marks_legend,
	                  .ex = ex,
	                  .ey = ey,
	                  .nedge = sp->nedge};
	dva_gp_plot p = {.field = &f,
	                 .title = sp->title,
	                 .xlabel = axl[ia],
	                 .ylabel = axl[ib],
	                 .target = file ? DVA_GP_FILE : DVA_GP_WINDOW,
	                 .file = file};
	int win = 0;
	int rc = dva_gp_draw(gp, &p, NULL, &win, e);
	free(mx), free(my), free(mch), free(ex), free(ey);
	if (rc < 0)
		return -1;
	if (!file) {
		/* the window shows the picture until the next plot, not the design */
		gp_window = 0;
		if (fe && fe->print) {
			char msg[128];
			snprintf(msg, sizeof msg, "gnuplot: the picture is in the %s window\n",
			         wterm);
			fe->print(fe, msg);
		}
	}
	return 0;
}

int dva_ui_xy_plot(dva_frontend *fe, const dva_xy_spec *sp, const char *how, const char *file,
                   dva_err *e)
{
	int want_gp = plot_target(how, file, e);
	if (want_gp < 0)
		return -1;
	dva_plot_data d;
	memset(&d, 0, sizeof d);
	for (size_t k = 0; k < sp->nc; k++) {
		if (d.ns >= DVA_CANVAS_MAXSERIES) {
			left_out(&d, sp->c[k].label);
			continue;
		}
		size_t j = d.ns++;
		snprintf(d.label[j], sizeof d.label[j], "%s", sp->c[k].label);
		d.s[j] = (dva_series){d.label[j], sp->c[k].x, sp->c[k].y, sp->c[k].n};
	}
	if (d.nleft) {
		char msg[600];
		snprintf(msg, sizeof msg, "note: %zu curve%s left out (a plot draws %d): %s",
		         d.nleft, d.nleft == 1 ? "" : "s", DVA_CANVAS_MAXSERIES, d.left);
		say(fe, msg);
	}
	snprintf(d.xlabel, sizeof d.xlabel, "%s", sp->xlabel ? sp->xlabel : "");
	snprintf(d.ylabel, sizeof d.ylabel, "%s", sp->ylabel ? sp->ylabel : "");
	d.logx = sp->logx, d.logy = sp->logy;
	d.view_y[0] = sp->ylo, d.view_y[1] = sp->yhi;
	int w = sp->width > 0 ? sp->width : 78, h = sp->height > 0 ? sp->height : 24;
	if (!want_gp)
		return ascii_plot(fe, &d, file, sp->title, w, h, dva_ui_utf8(), NULL, e);
	int keep = gp_window;
	gp_still = 1;
	int rc = gp_plot(fe, &d, file, sp->title, w, h, NULL, 0, e);
	gp_still = 0;
	if (!file && rc == 0 && gp_window)
		gp_window = 0; /* the window shows the spectrum until the next plot */
	else if (file)
		gp_window = keep;
	return rc;
}
