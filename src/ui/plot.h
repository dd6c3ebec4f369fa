/* Plotting the session's curves: the frontend plot callback behind the `plot`
 * command (ASCII/braille text or gnuplot), shared by the plain frontend and
 * the TUI. */
#ifndef DVA_UI_PLOT_H
#define DVA_UI_PLOT_H

#include "../lang/session.h"
#include "canvas.h"

/* The plain frontend's plot callback: the stored time curves when the
 * stored set is a time set (dva_plot_data_time), else the frequency response
 * (dva_plot_data_get). how: "ascii" or "gnuplot" (NULL: by
 * the file's extension, else ascii). ascii prints through fe->print, or
 * writes file atomically; gnuplot opens or updates a window where there is a
 * display, prints the dumb terminal's picture otherwise, or writes
 * FILE.png|svg|pdf. Without gnuplot: a message and the ASCII plot. */
int dva_ui_plot(dva_frontend *fe, dva_session *s, const char *how, const char *file,
                const char *title, dva_err *e);

/* The same with a size for text output (0: 78 x 24); *text, when not NULL,
 * receives the text picture instead of fe->print (malloc'd). */
int dva_ui_plot_sized(dva_frontend *fe, dva_session *s, const char *how, const char *file,
                      const char *title, int width, int height, char **text, dva_err *e);

/* Values at nodes (plot map, plot mode): the frontends' field_plot. how
 * "ascii" (or NULL without a gnuplot file): the text picture of field.h, printed or to
 * FILE.txt. "gnuplot": coloured squares in the window (which then keeps the
 * picture until the next plot) or in FILE.png|svg|pdf; without a window,
 * the text picture. sp->width/height size the text. */
struct dva_field_spec;
int dva_ui_field_plot(dva_frontend *fe, const struct dva_field_spec *sp, const char *how,
                      const char *file, dva_err *e);

/* Curves handed over whole (plot psd, plot bands): the frontends' xy_plot.
 * how and file as for dva_ui_plot; a gnuplot window keeps the picture until
 * the next plot (a design change does not redraw over it). */
struct dva_xy_spec;
int dva_ui_xy_plot(dva_frontend *fe, const struct dva_xy_spec *sp, const char *how,
                   const char *file, dva_err *e);

/* The session's curves as series: bare, with absorbers (when any is on) and
 * the stored frequency curves, magnitudes (a stored time set is left out).
 * Fills at most DVA_CANVAS_MAXSERIES series; the arrays belong to *d (free
 * with dva_plot_data_free). */
typedef struct dva_plot_data {
	double *f;
	double *mag[DVA_CANVAS_MAXSERIES];
	char label[DVA_CANVAS_MAXSERIES][64];
	dva_series s[DVA_CANVAS_MAXSERIES];
	size_t ns, nf;
	char xlabel[64], ylabel[64];
	double band_lo, band_hi;
	int logx, logy;
	int time;                    /* the series are a stored time set (x in s, linear y) */
	double view_x[2], view_y[2]; /* the session's view (set xrange|yrange); a time set: none */
	size_t nleft;                /* stored curves left out: only DVA_CANVAS_MAXSERIES fit */
	char left[400];              /* their labels, comma-separated (cut with "...") */
} dva_plot_data;
int dva_plot_data_get(const dva_session *s, dva_plot_data *d, dva_err *e);
/* The stored time curves (comfort method cc) as series against time in s,
 * their values on a linear axis. Fails when the stored set is not a time set. */
int dva_plot_data_time(const dva_session *s, dva_plot_data *d, dva_err *e);
/* The same from responses computed elsewhere (the workbench's plan): with
 * may be NULL when no absorber is on. The arrays are copied. */
int dva_plot_data_from(const dva_session *s, const double *f, size_t nf, const double complex *bare,
                       const double complex *with, dva_plot_data *d, dva_err *e);
void dva_plot_data_free(dva_plot_data *d);

/* Text mode: braille when the locale's codeset is UTF-8. */
int dva_ui_utf8(void);

/* The y label for a response kind. */
const char *dva_ui_kind_label(dva_resp_kind k);

/* A live gnuplot window is open: redraw it (after a design change), in the
 * same window by the same gnuplot process; errors go to fe->error. The plain
 * frontend's changed callback. */
void dva_ui_plot_refresh(dva_frontend *fe, dva_session *s);
/* The same with the curves already computed (the workbench's); d may be NULL. */
void dva_ui_plot_refresh_with(dva_frontend *fe, dva_session *s, const dva_plot_data *d);
/* on: redraws of an open window (dva_ui_plot_refresh...) are sent without
 * waiting for gnuplot (the workbench, where a nudge must not wait); only the
 * newest of those asked for while one is drawn follows it. Then call
 * dva_ui_plot_pump often while dva_ui_plot_pending: 1 and gnuplot's message
 * when it reported an error about one. */
void dva_ui_plot_async(int on);
int dva_ui_plot_pending(void);
int dva_ui_plot_pump(char *msg, size_t len);
/* Stops the gnuplot process if one runs (at exit). */
void dva_ui_plot_shutdown(void);

#endif
