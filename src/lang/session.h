/* The session: the only state of dva. Model, absorbers, excitation, grid,
 * settings and the last results. Commands run transactionally against it: a
 * snapshot before exec, a rollback when exec fails.
 *
 * Ownership rules for anyone adding a field:
 *  - plain values are copied by the snapshot automatically (struct copy);
 *  - the model and the signal are immutable once made: a command that changes
 *    them builds a new one and assigns it; the snapshot keeps the old pointer
 *    and commit/rollback free whichever one lost;
 *  - every other owned array must be deep-copied in dva_session_snapshot and
 *    freed in dva_snapshot_drop (see session.c). */
#ifndef DVA_SESSION_H
#define DVA_SESSION_H

#include <complex.h>
#include <signal.h>
#include <stdio.h>

#include "../core/absorber.h"
#include "../core/catalogue.h"
#include "../core/model.h"
#include "../core/response.h"
#include "../core/robust.h"
#include "../core/signal.h"
#include "command.h"
#include "fieldspec.h"
#include "table.h"

typedef struct dva_session dva_session;

#define DVA_PAUSE_DEFAULT "press a key to go on"

/* The face dva shows: plain stdout, the TUI, a test harness. */
typedef struct dva_frontend {
	/* text output of commands (already formatted, may hold several lines) */
	void (*print)(struct dva_frontend *fe, const char *text);
	/* error and warning messages */
	void (*error)(struct dva_frontend *fe, const char *text);
	/* a table in the session's format */
	void (*table)(struct dva_frontend *fe, const dva_session *s, const dva_table *t);
	/* optional: a table still filling (a sweep's rows as they compute); each
	 * call replaces the previous one, and the finished table follows through
	 * table. Frontends without it show only the finished table. */
	void (*table_live)(struct dva_frontend *fe, const dva_session *s, const dva_table *t);
	/* plot the session's curves: how = "ascii" | "gnuplot", file may be NULL */
	int (*plot)(struct dva_frontend *fe, dva_session *s, const char *how, const char *file,
	            const char *title, dva_err *e);
	/* plot values at mesh nodes (plot map, plot mode; fieldspec.h): how =
	 * "ascii" | "gnuplot" | NULL, file may be NULL */
	int (*field_plot)(struct dva_frontend *fe, const dva_field_spec *sp, const char *how,
	                  const char *file, dva_err *e);
	/* plot curves handed over whole (plot psd, plot bands; fieldspec.h): how =
	 * "ascii" | "gnuplot" | NULL, file may be NULL */
	int (*xy_plot)(struct dva_frontend *fe, const dva_xy_spec *sp, const char *how,
	               const char *file, dva_err *e);
	/* progress of a long job, frac in [0, 1]; what names the job */
	void (*progress)(struct dva_frontend *fe, const char *what, double frac);
	/* a pause in a teaching script: the TUI waits for a key, batch prints the
	 * text (DVA_PAUSE_DEFAULT when the script gave none: batch prints nothing) */
	void (*pause)(struct dva_frontend *fe, const char *text);
	/* after a successful command flagged CMD_DESIGN: the design or model changed */
	void (*changed)(struct dva_frontend *fe, dva_session *s);
	/* optional: the size text pictures (plot map, plot mode) should take */
	void (*text_size)(struct dva_frontend *fe, int *width, int *height);
	void *data;
} dva_frontend;

/* What a stored curve is drawn against. The stored curves are all of one
 * kind: storing a curve of the other kind drops the set first, so `plot`
 * never mixes a time curve into a frequency plot. */
typedef enum dva_curve_kind {
	DVA_CURVE_FREQ, /* a response over frequency (sweeps, curves keep) */
	DVA_CURVE_TIME, /* a real quantity over time (comfort method cc) */
} dva_curve_kind;

/* A stored curve for plotting (sweep points and the like). */
typedef struct dva_curve {
	char label[64];
	size_t n;
	double *f;         /* Hz; for a time curve: the time in s */
	double complex *H; /* for a time curve: the value (imaginary part 0) */
	dva_curve_kind kind;
	char ylabel[64]; /* a time curve: its axis label with the unit */
} dva_curve;

/* A placement map: the value (reduction_pct) an absorber reached at each
 * node a `sweep map` tried. Immutable once made and shared by snapshots; it
 * holds its model, so it stays drawable after the model changes. */
typedef struct dva_map {
	int refs;
	dva_model *model;
	size_t n;
	size_t *node;  /* node indices into model */
	double *value; /* reduction of the band peak, % */
	double *f;     /* the absorber's tuned frequency there, Hz */
	size_t best;   /* index into node[] of the best place */
	char title[200];
} dva_map;

struct dva_session {
	/* model and where it came from */
	dva_model *model; /* NULL until one is made or loaded */
	char *model_cmds; /* the commands that built the model, one per line (save session) */

	/* absorbers */
	dva_absorber *abs;
	size_t na, cap;

	/* excitation, by node labels (resolved against the model when used) */
	long in_label[DVA_MAX_INPUTS];
	size_t nin; /* 0: not set yet */
	int motion;
	long out_label;
	int has_out;
	dva_resp_kind kind;
	/* the load case of the inputs (input ... scale/delay or speed/positions):
	 * lc 0 none (all in phase), 1 scale and delay per input, 2 speed (m/s)
	 * and positions along the track (m): delay_b = pos_b / speed */
	int lc;
	double lc_scale[DVA_MAX_INPUTS], lc_delay[DVA_MAX_INPUTS], lc_pos[DVA_MAX_INPUTS];
	double lc_speed;
	/* partial coherence between the inputs, for comfort (lc_partial set):
	 * gamma_ab(f) = lc_coh exp(-lc_decay f |T_a - T_b|), a seeded model */
	int lc_partial;
	double lc_coh, lc_decay;
	unsigned long lc_seed;

	/* frequency grid and band */
	dva_grid grid;
	double band_lo, band_hi; /* both 0: the whole grid */
	/* what a built absorber can take (limit): stroke (m) and spring force (N) per
	 * unit input over the whole grid; 0: no limit */
	double limit_stroke, limit_force;
	/* what the limits hold under (limit ... under): 0 per unit input, 1 the
	 * loaded signal's expected peak, 2 its rms (from the signal's PSD) */
	int limit_under;
	/* what changes in service (robust): the tolerances, and the mass added to
	 * the structure at full load: rob_mass kg spread over the nodes
	 * rob_mass_label (rob_mass_n of them), or rob_mass_modal times every
	 * modal mass; the sampled mean's count and seed */
	dva_robust rob;
	double rob_mass, rob_mass_modal;
	size_t rob_mass_n;
	long rob_mass_label[DVA_ROBUST_MAXNODES];
	size_t rob_samples;
	unsigned long rob_seed;
	/* the parts absorbers are built from (catalogue FILE.csv; path "" none) */
	dva_catalogue cat;

	/* the plot view (set xrange, set yrange): x in Hz, y in the response's
	 * unit; lo == hi: the data's range. Separate from the grid: zooming the
	 * view computes nothing again. */
	double view_x[2], view_y[2];

	/* settings */
	dva_format format;
	dva_solver solver;
	int timer;
	int digits;      /* significant digits of table numbers, 0: the default (set digits) */
	int allow_shell; /* set from the command line only */
	/* a sandboxed session (the execution fuzzer): file arguments are relative
	 * paths below the working directory, and the work a command asks for is
	 * bounded (integers at most DVA_CONFINED_INT, durations DVA_CONFINED_S,
	 * and the budgets DVA_CONFINED_WORK, _EVALS, _POINTS, _GRID, _MEM below) */
	int confined;

	/* signals (comfort) */
	dva_signal *signal;
	/* the band of the live comfort estimate (dva_comfort_grid), Hz: where the
	 * EN 12299 Wb weighting holds its weight, 0.5 .. 80 by default */
	double comfort_lo, comfort_hi;
	/* the seat (command seat): a 1-DOF seat-pan mass-spring of natural
	 * frequency seat_f (Hz) and damping ratio seat_zeta standing on the floor
	 * node seat_label (seat_has_node 0: on the output node); comfort method nva
	 * takes the seat pan's vertical acceleration from it. seat_on 0: none. */
	int seat_on, seat_has_node;
	long seat_label;
	double seat_f, seat_zeta;

	/* stored curves (sweeps); owned */
	dva_curve *curves;
	size_t ncurves;
	/* the last placement map (sweep map), NULL when none */
	dva_map *map;

	/* the frontend and the interrupt flag (SIGINT sets it; long jobs poll it) */
	dva_frontend *fe;
	volatile sig_atomic_t *interrupt;

	/* the last table printed (export table); output history, outside transactions */
	dva_table *last_table;
	/* the live curve's plans (live.h), made when first asked for; a cache,
	 * outside transactions */
	struct dva_live *live;

	/* commands run inside `source`, waiting for the outermost command to
	 * commit before they reach the journal (outside transactions but for jlen) */
	char *jbuf;
	size_t jlen, jcap;

	/* undo and redo: the state before each journaled change (history.c);
	 * outside transactions, like the journal buffer */
	struct dva_history *hist;
	/* the journal line of the command that runs, when it is not the command's
	 * own text (undo and redo journal how many journal lines they took back) */
	char jtext[64];

	/* runner state */
	const char *word; /* the words of the command that runs (messages), NULL between */
	int depth;        /* nesting of `source` */
	int quit;         /* set by `quit` */
};

#define DVA_CONFINED_INT 256
#define DVA_CONFINED_S   60
/* a confined session's work budgets: the design evaluations of one optimize
 * (its starts together) or one sweep (its points together), counted as
 * frequencies x scenarios evaluated (DVA_CONFINED_WORK, at least
 * DVA_CONFINED_EVALS designs of their share), a sweep's points, the grid's
 * points and the memory a job may take (need.h), so that every command ends
 * within a second or so and one that does not hangs */
#define DVA_CONFINED_WORK   2e5
#define DVA_CONFINED_EVALS  20
#define DVA_CONFINED_POINTS 400
#define DVA_CONFINED_GRID   2000
#define DVA_CONFINED_MEM    (64.0 * 1024 * 1024)
/* The evaluations of one share of a confined budget over a plan of nf
 * frequencies and ns scenarios split in `shares` (optimiser starts, sweep
 * points). */
size_t dva_confined_evals(size_t nf, size_t ns, size_t shares);
dva_session *dva_session_new(dva_frontend *fe);
void dva_session_free(dva_session *s);

/* Output helpers (through the frontend). */
/* On an FRF model whose lines are interpolated (load frf ... interpolate):
 * what the lines are and the estimated error, for a note or a file's header
 * (the length written; 0 and "" otherwise). dva_note_frf_lines prints it as
 * a note (after every command flagged CMD_LINES). */
/* On measured FRFs: the mode the driving-point FRF at node shows in lo .. hi
 * (the session's band when hi <= lo) stands in for a modal one (frf.h
 * dva_frf_pick: the peak line, half-power damping, effective mass), said as
 * an estimate in a note; an error names key. */
int dva_frf_mode(dva_ctx *c, size_t node, double lo, double hi, const char *key, double *fr,
                 double *zs, double *me);
size_t dva_frf_lines_note(const dva_session *s, char *buf, size_t n);
void dva_note_frf_lines(dva_session *s);
void dva_out(dva_session *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void dva_warn(dva_session *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void dva_emit_table(dva_session *s, const dva_table *t);
/* 1 when the frontend shows tables as they fill; then dva_emit_table_live shows one */
int dva_wants_live_tables(const dva_session *s);
void dva_emit_table_live(dva_session *s, const dva_table *t);
int dva_interrupted(const dva_session *s);

/* Replaces the model (the session takes ownership); resets what depended on
 * the old one: absorbers, excitation and stored curves. cmd is the command
 * text that built it (kept for save session). */
void dva_session_set_model(dva_session *s, dva_model *m, const char *cmd);
/* Appends a command that modified the model (modes keep, modes damping). */
void dva_session_model_cmd(dva_session *s, const char *cmd);
/* Replaces the model by a modified version of it (same nodes): keeps
 * absorbers and excitation. */
void dva_session_replace_model(dva_session *s, dva_model *m);
/* Replaces the loaded signal (the session takes ownership; NULL clears). */
void dva_session_set_signal(dva_session *s, dva_signal *g);

/* Fails with a message unless a model is loaded. */
int dva_need_model(dva_ctx *c);
/* dva_need_model, and a model with modes: a measured-FRF model (load frf)
 * fails, naming the command and what (key: the argument the caret points at,
 * NULL the command). */
int dva_need_modes(dva_ctx *c, const char *key, const char *what);
/* Resolves the excitation against the model; defaults: input at the first
 * node, output at the first node, force, receptance. */
int dva_session_excitation(const dva_session *s, dva_excitation *x, dva_err *e);
/* The frequency grid (allocated); the default grid spans the model's modes. */
int dva_session_freqs(const dva_session *s, double **f, size_t *nf, dva_err *e);
/* The grid used when none is set: 0.5 f_min to max(1.2 f_max, 2 f_min), 2000 points. */
void dva_session_default_grid(const dva_session *s, dva_grid *g);
/* The band [lo, hi] in Hz: the set band or the whole grid. */
void dva_session_band(const dva_session *s, const double *f, size_t nf, double *lo, double *hi);
/* Response without (bare) and with the active absorbers over the grid. Any
 * pointer may be NULL. Allocates *f, *bare, *dva. Ctrl-C stops it
 * (-1, an "interrupted ..." message, nothing allocated); the full solver
 * shows its progress. */
int dva_session_curves(const dva_session *s, double **f, size_t *nf, double complex **bare,
                       double complex **dva, dva_err *e);
/* dva_response with the session's model and solver, stopped by Ctrl-C (the
 * session's interrupt flag: DVA_CANCELLED and a message "interrupted ...");
 * the full solver reports progress to the frontend as base + scale * frac. */
int dva_session_response(const dva_session *s, const dva_absorber *a, size_t na,
                         const dva_excitation *x, const double *f, size_t nf, double complex *H,
                         double base, double scale, dva_err *e);
/* Finds an absorber by name; -1 when none. */
long dva_session_find_abs(const dva_session *s, const char *name);

/* The placement map: a new one (n entries, arrays allocated, refs 0) for
 * the model; set replaces the session's map (the session takes it). */
dva_map *dva_map_new(dva_model *m, size_t n);
void dva_session_set_map(dva_session *s, dva_map *map);

/* Stored curves. add_curve stores a frequency curve, add_time_curve a time
 * curve y(t) with its axis label; either drops a stored set of the other kind
 * first. curve_kind: the kind of the stored set, -1 when there is none.
 * drop_time_curves forgets a stored time set (the design it was computed
 * for changed: the runner calls it after every successful CMD_DESIGN
 * command, and a new signal does too). */
void dva_session_clear_curves(dva_session *s);
int dva_session_add_curve(dva_session *s, const char *label, const double *f,
                          const double complex *H, size_t n, dva_err *e);
int dva_session_add_time_curve(dva_session *s, const char *label, const char *ylabel,
                               const double *t, const double *y, size_t n, dva_err *e);
int dva_session_curve_kind(const dva_session *s);
void dva_session_drop_time_curves(dva_session *s);

/* Transactions. */
typedef struct dva_snapshot {
	dva_session saved;
} dva_snapshot;
int dva_session_snapshot(const dva_session *s, dva_snapshot *snap, dva_err *e);
void dva_session_commit(dva_session *s, dva_snapshot *snap);
void dva_session_rollback(dva_session *s, dva_snapshot *snap);

/* Undo and redo. Every command that reaches the journal at the top level
 * (not inside `source`: a sourced script is one step) leaves the state before
 * it in the history; push takes the snapshot over (lines: the journal lines
 * the step wrote). undo and redo restore up to n steps (fewer when the
 * history is shorter) and give the journal lines they took back in *lines;
 * -1 with a message when there is nothing to undo (redo). A new step forgets
 * what was undone. */
#define DVA_UNDO_MAX 100
void dva_history_push(dva_session *s, dva_snapshot *snap, size_t lines);
int dva_history_undo(dva_session *s, size_t n, size_t *lines, dva_err *e);
int dva_history_redo(dva_session *s, size_t n, size_t *lines, dva_err *e);
/* Steps that can be undone and redone. */
void dva_history_depth(const dva_session *s, size_t *nundo, size_t *nredo);
void dva_history_free(dva_session *s);

/* Running commands. */
typedef struct dva_run_opts {
	int keep_going;                               /* report errors and go on */
	void (*journal)(void *data, const char *cmd); /* called after each successful command */
	void *journal_data;
	/* what the frontend should show when it starts (the replay of --resume:
	 * its errors and a summary), NULL when nothing; notice_failed: the
	 * replay failed, so show it as an error */
	const char *notice;
	int notice_failed;
} dva_run_opts;

/* What running commands came to, as tmux's enum cmd_retval; the values are
 * dva's exit status for a script that ends there. */
typedef enum dva_run_result {
	DVA_RUN_OK = 0,     /* every command ran */
	DVA_RUN_FAILED = 1, /* a command failed (and, without keep_going, the rest did not run) */
	DVA_RUN_QUIT = 2,   /* `quit` was given: stop reading commands */
} dva_run_result;

/* Runs text (a script, a -c string, a prompt line) command by command.
 * Errors are reported through the frontend as FILE:LINE:COL: message, the
 * line and a caret; `quit` stops there. */
dva_run_result dva_run_text(dva_session *s, const char *text, const char *file,
                            const dva_run_opts *o);
/* The same with the text's first line numbered first_line (a stream read
 * line by line). */
dva_run_result dva_run_text_at(dva_session *s, const char *text, const char *file, int first_line,
                               const dva_run_opts *o);
/* Runs a file ("-": standard input, run command by command as lines arrive). */
dva_run_result dva_run_file(dva_session *s, const char *path, const dva_run_opts *o);

/* Runs a script from inside a command (source): nested, no journal. The
 * whole script is one transaction of the calling command; interrupted
 * (Ctrl-C) it stops after the running command and keeps what ran before,
 * even when that command itself failed from the interrupt. */
int dva_session_source(dva_session *s, const char *path, dva_err *e);
/* "receptance", "mobility", ... */
const char *dva_kind_name(dva_resp_kind k);

/* Formats the session as a replayable script (save session). Returns malloc'd text. */
char *dva_session_script(const dva_session *s);

#endif
