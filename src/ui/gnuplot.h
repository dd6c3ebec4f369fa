/* gnuplot through pipes: one long-lived `gnuplot -` child (found on PATH at
 * run time, started without a shell), scripts and data sent as inline
 * datablocks through a second pipe that it loads (fast), errors read back
 * from its stderr. Every user string reaches gnuplot single-quoted
 * (a quote itself as "'" joined by '.') with enhanced text off; strings holding control
 * characters are refused before anything is sent. */
#ifndef DVA_UI_GNUPLOT_H
#define DVA_UI_GNUPLOT_H

#include <stddef.h>

#include "../core/err.h"
#include "canvas.h"

typedef struct dva_gp dva_gp;

/* Starts gnuplot. NULL and a message when it is not on PATH or fails. */
dva_gp *dva_gp_start(dva_err *e);
void dva_gp_stop(dva_gp *g);
/* 0 once the pipe is broken or out of step: stop it and start a new one. */
int dva_gp_ok(const dva_gp *g);
/* The gnuplot executable found on PATH, or NULL. Writes into buf. */
const char *dva_gp_find(char *buf, size_t len);

/* Quotes s as a gnuplot string expression into out: text in single quotes,
 * each quote as "'" joined with '.' (it's -> 'it'."'".'s'). Refuses (-1, message naming what) any
 * control character: newline, CR, tab, ESC, DEL. */
int dva_gp_quote(const char *s, const char *what, char *out, size_t len, dva_err *e);

typedef enum dva_gp_target {
	DVA_GP_AUTO,   /* a window where there is a display, else dumb text */
	DVA_GP_DUMB,   /* the dumb terminal: text returned */
	DVA_GP_FILE,   /* a file: .png (pngcairo), .svg (svg), .pdf (pdfcairo) */
	DVA_GP_WINDOW, /* the window terminal (dva_gp_window_term); an error without one */
} dva_gp_target;

/* The window terminal this gnuplot would use: with DISPLAY (or
 * WAYLAND_DISPLAY) set, the first of qt, wxt, x11 that it has, or the one
 * DVA_GNUPLOT_TERM names (qt, wxt or x11; dumb: never a window). NULL when
 * there is none. Asked once per process. */
const char *dva_gp_window_term(dva_gp *g);

/* Values at points of a plane (a placement map, a mode shape): coloured
 * squares with a colour bar, and marks (one character each: 1-9, A-Z, *)
 * drawn over their points. */
typedef struct dva_gp_field {
	const double *x, *y, *v;
	size_t n;
	int diverging;      /* signed values: a blue-white-red scale symmetric about 0 */
	const char *vlabel; /* the colour bar's label */
	const double *mx, *my;
	const char *mch;
	size_t nm;
	const char *note; /* a line under the plot (what the marks are), or NULL */
	/* the mesh under the values: nedge segments from (ex[2k], ey[2k]) to
	 * (ex[2k+1], ey[2k+1]), drawn as grey lines */
	const double *ex, *ey;
	size_t nedge;
} dva_gp_field;

typedef struct dva_gp_plot {
	const dva_gp_field *field; /* set: draw the field instead of the series */
	const char *title, *xlabel, *ylabel;
	int logx, logy;
	double band_lo, band_hi; /* both 0: no band */
	const dva_series *s;
	size_t ns;
	dva_gp_target target;
	const char *file;          /* DVA_GP_FILE */
	int dumb_w, dumb_h;        /* dumb size in characters (0: 79 x 24) */
	int from_zero;             /* linear y from 0, key at the bottom (values >= 0 over time) */
	double xlo, xhi, ylo, yhi; /* the view; lo == hi: gnuplot's autoscale */
	/* a window redraw that does not wait for gnuplot: dva_gp_draw returns once
	 * the script is on its way (or queued behind the one being drawn, which
	 * replaces any queued before it), and gnuplot's errors about it come from
	 * dva_gp_pump; other targets ignore it */
	int async;
} dva_gp_plot;

/* Plots. A window is window 0 of the terminal, titled "dva: TITLE" (or
 * "dva"), not raised over the terminal at each redraw; plotting again redraws
 * the same window. For the dumb terminal (or AUTO without a display) *text receives
 * the picture (malloc'd); a file is written to a temporary name and renamed
 * into place only when gnuplot reported no error. *window is set to 1 when a
 * live window was used. Returns 0, or -1 with gnuplot's own error text. */
int dva_gp_draw(dva_gp *g, const dva_gp_plot *p, char **text, int *window, dva_err *e);

/* Moves asynchronous window redraws on without waiting: reads what gnuplot
 * answered, sends the queued redraw once the one before it is drawn. 1 and
 * a message in msg when gnuplot reported an error about one (or its process
 * failed), else 0. Call it often while dva_gp_pending says so. A synchronous
 * draw waits for a redraw on its way first and drops the queued one. */
int dva_gp_pump(dva_gp *g, char *msg, size_t len);
int dva_gp_pending(const dva_gp *g);
/* Redraws sent asynchronously, and those dropped for a newer one. */
void dva_gp_frames(const dva_gp *g, unsigned long *sent, unsigned long *dropped);

/* The script dva_gp_draw would send for p to a terminal term (a "set
 * terminal ..." line) writing to output (NULL: none), malloc'd into *out;
 * for tests and for reading what dva asks of gnuplot. */
int dva_gp_script(const dva_gp_plot *p, const char *term, const char *output, char **out,
                  dva_err *e);

/* The terminal the file extension asks for, or NULL. */
const char *dva_gp_file_term(const char *file);

#endif
