/* The session: state, transactions (snapshot / commit / rollback), the
 * helpers commands share (excitation, grid, curves), and the runner that
 * takes text to commands, reporting errors with file, line, column and a
 * caret. */
#include "session.h"

#include "../io/io.h"
#include "live.h"
#include "need.h"
#include "paths.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define MAX_SOURCE_DEPTH 16

static void model_release(dva_model *m)
{
	if (m && --m->refs <= 0)
		dva_model_free(m);
}

static void signal_release(dva_signal *g)
{
	if (g && --g->refs <= 0)
		dva_signal_free(g);
}

static void map_release(dva_map *p)
{
	if (p && --p->refs <= 0) {
		model_release(p->model);
		free(p->node), free(p->value), free(p->f);
		free(p);
	}
}

dva_map *dva_map_new(dva_model *m, size_t n)
{
	dva_map *p = calloc(1, sizeof *p);
	if (!p)
		return NULL;
	p->node = malloc((n ? n : 1) * sizeof *p->node);
	p->value = malloc((n ? n : 1) * sizeof *p->value);
	p->f = malloc((n ? n : 1) * sizeof *p->f);
	if (!p->node || !p->value || !p->f) {
		free(p->node), free(p->value), free(p->f), free(p);
		return NULL;
	}
	p->n = n;
	p->model = m;
	m->refs++;
	return p;
}

void dva_session_set_map(dva_session *s, dva_map *map)
{
	map_release(s->map);
	s->map = map;
	if (map)
		map->refs++;
}

dva_session *dva_session_new(dva_frontend *fe)
{
	dva_session *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->fe = fe;
	s->kind = DVA_RECEPTANCE;
	s->format = DVA_FMT_TEXT;
	s->solver = DVA_SOLVER_FAST;
	s->comfort_lo = 0.5;
	s->comfort_hi = 80;
	s->rob.temp_ref = 20;
	s->rob_samples = 64;
	s->rob_seed = 1;
	/* the curve cache (live.h); without it every curve is computed afresh */
	s->live = dva_live_new();
	return s;
}

static void free_curves(dva_curve *c, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		free(c[i].f);
		free(c[i].H);
	}
	free(c);
}

void dva_session_free(dva_session *s)
{
	if (!s)
		return;
	dva_history_free(s);
	model_release(s->model);
	signal_release(s->signal);
	free(s->model_cmds);
	free(s->abs);
	free_curves(s->curves, s->ncurves);
	map_release(s->map);
	dva_table_free(s->last_table);
	dva_live_free(s->live);
	free(s->jbuf);
	free(s);
}

void dva_out(dva_session *s, const char *fmt, ...)
{
	char buf[8192];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	if (s->fe && s->fe->print)
		s->fe->print(s->fe, buf);
}

void dva_warn(dva_session *s, const char *fmt, ...)
{
	char buf[2048];
	int n = snprintf(buf, sizeof buf, "warning: ");
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf + n, sizeof buf - (size_t)n, fmt, ap);
	va_end(ap);
	if (s->fe && s->fe->error)
		s->fe->error(s->fe, buf);
}

void dva_emit_table(dva_session *s, const dva_table *t)
{
	dva_table *copy = dva_table_copy(t);
	if (copy) {
		dva_table_free(s->last_table);
		s->last_table = copy;
	}
	if (s->fe && s->fe->table)
		s->fe->table(s->fe, s, t);
}

int dva_wants_live_tables(const dva_session *s)
{
	return s->fe && s->fe->table_live;
}

void dva_emit_table_live(dva_session *s, const dva_table *t)
{
	if (s->fe && s->fe->table_live)
		s->fe->table_live(s->fe, s, t);
}

size_t dva_confined_evals(size_t nf, size_t ns, size_t shares)
{
	double e = DVA_CONFINED_WORK /
	           ((double)(nf ? nf : 1) * (double)(ns ? ns : 1) * (double)(shares ? shares : 1));
	return e > DVA_CONFINED_EVALS ? (size_t)e : DVA_CONFINED_EVALS;
}

int dva_interrupted(const dva_session *s)
{
	return s->interrupt && *s->interrupt;
}

void dva_session_clear_curves(dva_session *s)
{
	free_curves(s->curves, s->ncurves);
	s->curves = NULL;
	s->ncurves = 0;
}

int dva_session_curve_kind(const dva_session *s)
{
	return s->ncurves ? (int)s->curves[0].kind : -1;
}

void dva_session_drop_time_curves(dva_session *s)
{
	if (dva_session_curve_kind(s) == DVA_CURVE_TIME)
		dva_session_clear_curves(s);
}

/* Appends a copy of x and H (n points) as a curve of the given kind. */
static int push_curve(dva_session *s, dva_curve_kind kind, const char *label, const char *ylabel,
                      const double *x, const double complex *H, const double *y, size_t n,
                      dva_err *e)
{
	dva_curve *c = realloc(s->curves, (s->ncurves + 1) * sizeof *c);
	if (!c)
		return dva_err_set(e, "out of memory");
	s->curves = c;
	dva_curve *k = &c[s->ncurves];
	memset(k, 0, sizeof *k);
	snprintf(k->label, sizeof k->label, "%s", label);
	snprintf(k->ylabel, sizeof k->ylabel, "%s", ylabel ? ylabel : "");
	k->kind = kind;
	k->f = malloc((n ? n : 1) * sizeof *k->f);
	k->H = malloc((n ? n : 1) * sizeof *k->H);
	if (!k->f || !k->H) {
		free(k->f);
		free(k->H);
		return dva_err_set(e, "out of memory");
	}
	memcpy(k->f, x, n * sizeof *x);
	for (size_t i = 0; i < n; i++)
		k->H[i] = H ? H[i] : (double complex)y[i];
	k->n = n;
	s->ncurves++;
	return 0;
}

int dva_session_add_curve(dva_session *s, const char *label, const double *f,
                          const double complex *H, size_t n, dva_err *e)
{
	if (dva_session_curve_kind(s) == DVA_CURVE_TIME)
		dva_session_clear_curves(s);
	return push_curve(s, DVA_CURVE_FREQ, label, NULL, f, H, NULL, n, e);
}

int dva_session_add_time_curve(dva_session *s, const char *label, const char *ylabel,
                               const double *t, const double *y, size_t n, dva_err *e)
{
	if (dva_session_curve_kind(s) == DVA_CURVE_FREQ)
		dva_session_clear_curves(s);
	return push_curve(s, DVA_CURVE_TIME, label, ylabel, t, NULL, y, n, e);
}

void dva_session_set_model(dva_session *s, dva_model *m, const char *cmd)
{
	dva_live_drop(s);
	model_release(s->model);
	s->model = m;
	if (m)
		m->refs++;
	free(s->model_cmds);
	s->model_cmds = cmd ? strdup(cmd) : NULL;
	/* absorbers and the excitation refer to nodes of the old model */
	s->na = 0;
	s->nin = 0;
	s->lc = 0;
	s->has_out = 0;
	dva_session_clear_curves(s);
}

void dva_session_replace_model(dva_session *s, dva_model *m)
{
	dva_live_drop(s);
	model_release(s->model);
	s->model = m;
	if (m)
		m->refs++;
}

void dva_session_model_cmd(dva_session *s, const char *cmd)
{
	size_t a = s->model_cmds ? strlen(s->model_cmds) : 0, b = strlen(cmd);
	char *n = realloc(s->model_cmds, a + b + 2);
	if (!n)
		return;
	if (a)
		n[a++] = '\n';
	memcpy(n + a, cmd, b + 1);
	s->model_cmds = n;
}

void dva_session_set_signal(dva_session *s, dva_signal *g)
{
	signal_release(s->signal);
	s->signal = g;
	if (g)
		g->refs++;
	/* Cc curves belong to the signal they came from */
	dva_session_drop_time_curves(s);
}

int dva_need_model(dva_ctx *c)
{
	if (!c->s->model)
		return dva_fail(c, NULL,
		                "no model: make one ('model sdof ...', 'model plate ...') or "
		                "'load model FILE'");
	return 0;
}

int dva_need_modes(dva_ctx *c, const char *key, const char *what)
{
	if (dva_need_model(c))
		return -1;
	if (c->s->model->frf)
		return dva_fail(c, key,
		                "%s needs modes for %s: the model is measured FRFs (load frf), "
		                "known at its measured points and lines only",
		                c->cmd->name, what);
	return 0;
}

size_t dva_frf_lines_note(const dva_session *s, char *buf, size_t n)
{
	const dva_frf *r = s->model ? s->model->frf : NULL;
	if (n)
		buf[0] = 0;
	if (!r || !r->nf_meas)
		return 0;
	const dva_model *m = s->model;
	return (size_t)snprintf(
	    buf, n,
	    "on %zu lines interpolated between the %zu measured ones (%.6g .. %.6g Hz; a cubic "
	    "in H or 1/H): estimated error up to %.3g %% of |H| (H_%ld,%ld at %.6g Hz)",
	    r->nf, r->nf_meas, r->meas_lo, r->meas_hi, 100 * r->ierr, m->nodes[r->ierr_a].label,
	    m->nodes[r->ierr_b].label, r->ierr_f);
}

void dva_note_frf_lines(dva_session *s)
{
	char buf[400];
	if (dva_frf_lines_note(s, buf, sizeof buf))
		dva_out(s, "note: %s\n", buf);
}

int dva_frf_mode(dva_ctx *c, size_t node, double lo, double hi, const char *key, double *fr,
                 double *zs, double *me)
{
	const dva_model *m = c->s->model;
	if (!(hi > lo)) {
		double *f;
		size_t nf;
		if (dva_session_freqs(c->s, &f, &nf, c->e))
			return dva_fail(c, NULL, "%s", c->e->msg);
		dva_session_band(c->s, f, nf, &lo, &hi);
		free(f);
	}
	long lab = m->nodes[node].label;
	if (dva_frf_pick(m->frf, node, lo, hi, fr, zs, me, c->e))
		return dva_fail(c, key, "H_%ld,%ld: %s", lab, lab, c->e->msg);
	dva_out(c->s,
	        "note: the peak of H_%ld,%ld at %.6g Hz stands for the mode: effective mass %.4g "
	        "kg, damping %.3g (half-power), an estimate%s\n",
	        lab, lab, *fr, *me, *zs, m->frf->nf_meas ? " (on the interpolated lines)" : "");
	return 0;
}

long dva_session_find_abs(const dva_session *s, const char *name)
{
	for (size_t i = 0; i < s->na; i++)
		if (strcmp(s->abs[i].name, name) == 0)
			return (long)i;
	return -1;
}

int dva_session_excitation(const dva_session *s, dva_excitation *x, dva_err *e)
{
	const dva_model *m = s->model;
	if (!m)
		return dva_err_set(e, "no model");
	memset(x, 0, sizeof *x);
	x->kind = s->kind;
	x->motion = s->motion;
	/* the antinode of the first elastic mode (a rigid one moves everywhere) */
	size_t first = 0;
	while (first + 1 < m->nm && dva_model_rigid(m, first))
		first++;
	size_t dflt = m->nm ? dva_model_antinode(m, first) : 0;
	if (s->nin == 0) {
		x->nin = 1;
		x->in[0] = dflt;
	} else {
		for (size_t i = 0; i < s->nin; i++) {
			long k = dva_model_find(m, s->in_label[i]);
			if (k < 0)
				return dva_err_set(e, "input node %ld is not in the model",
				                   s->in_label[i]);
			x->in[i] = (size_t)k;
		}
		x->nin = s->nin;
	}
	if (s->lc) {
		x->cased = 1;
		for (size_t i = 0; i < x->nin; i++) {
			x->scale[i] = s->lc_scale[i];
			x->delay[i] = s->lc == 2 ? s->lc_pos[i] / s->lc_speed : s->lc_delay[i];
		}
	}
	if (!s->has_out) {
		x->out = dflt;
	} else {
		long k = dva_model_find(m, s->out_label);
		if (k < 0)
			return dva_err_set(e, "output node %ld is not in the model", s->out_label);
		x->out = (size_t)k;
	}
	return 0;
}

void dva_session_default_grid(const dva_session *s, dva_grid *g)
{
	memset(g, 0, sizeof *g);
	const dva_model *m = s->model;
	double lo = 1, hi = 100;
	if (m && m->nm > dva_model_nrigid(m)) {
		/* over the elastic modes: a rigid-body mode (0 Hz) has no resonance */
		lo = INFINITY, hi = 0;
		for (size_t j = 0; j < m->nm; j++) {
			if (dva_model_rigid(m, j))
				continue;
			if (m->freq[j] < lo)
				lo = m->freq[j];
			if (m->freq[j] > hi)
				hi = m->freq[j];
		}
		hi = fmax(1.2 * hi, 2 * lo);
		lo = 0.5 * lo;
	}
	g->fmin = lo;
	g->fmax = hi;
	g->points = 2000;
}

/* An FRF model answers on its lines: those within the grid's range when one
 * is set (its spacing is the measurement's), else all of them. */
static int frf_freqs(const dva_session *s, double **f, size_t *nf, dva_err *e)
{
	const dva_frf *r = s->model->frf;
	double lo = s->grid.fmax > 0 ? s->grid.fmin : 0,
	       hi = s->grid.fmax > 0 ? s->grid.fmax : INFINITY;
	*f = dva_xcalloc(r->nf, sizeof **f, e);
	if (!*f)
		return -1;
	*nf = 0;
	for (size_t k = 0; k < r->nf; k++)
		if (r->f[k] >= lo * (1 - 1e-12) && r->f[k] <= hi * (1 + 1e-12))
			(*f)[(*nf)++] = r->f[k];
	if (*nf == 0) {
		free(*f);
		*f = NULL;
		return dva_err_set(
		    e, "no measured line within %g .. %g Hz (the FRFs have %g .. %g Hz)", lo, hi,
		    r->f[0], r->f[r->nf - 1]);
	}
	return 0;
}

int dva_session_freqs(const dva_session *s, double **f, size_t *nf, dva_err *e)
{
	if (s->model && s->model->frf)
		return frf_freqs(s, f, nf, e);
	dva_grid g = s->grid;
	if (!(g.fmax > 0))
		dva_session_default_grid(s, &g);
	return dva_grid_make(&g, f, nf, e);
}

void dva_session_band(const dva_session *s, const double *f, size_t nf, double *lo, double *hi)
{
	if (s->band_hi > s->band_lo) {
		*lo = s->band_lo;
		*hi = s->band_hi;
	} else {
		*lo = nf ? f[0] : 0;
		*hi = nf ? f[nf - 1] : 0;
	}
}

/* The full solver can take seconds: Ctrl-C stops it (between frequencies)
 * and the frontend shows its progress, the bare and the coupled response as
 * the two halves of one bar when both are computed. */
typedef struct curve_watch {
	const dva_session *s;
	double base, scale;
} curve_watch;

static int curve_cancel(void *data)
{
	const curve_watch *c = data;
	return dva_interrupted(c->s);
}

static void curve_progress(void *data, double frac)
{
	const curve_watch *c = data;
	if (c->s->fe && c->s->fe->progress)
		c->s->fe->progress(c->s->fe, "full solver", c->base + c->scale * frac);
}

int dva_session_response(const dva_session *s, const dva_absorber *a, size_t na,
                         const dva_excitation *x, const double *f, size_t nf, double complex *H,
                         double base, double scale, dva_err *e)
{
	curve_watch cw = {s, base, scale};
	dva_resp_watch w = {.cancel = curve_cancel, .data = &cw};
	if (s->solver == DVA_SOLVER_FULL)
		w.progress = curve_progress;
	int rc = dva_response_watched(s->model, a, na, x, s->solver, f, nf, H, &w, e);
	if (rc == DVA_CANCELLED)
		dva_err_set(e, "interrupted (Ctrl-C) after %zu of %zu frequencies", w.done, nf);
	return rc;
}

int dva_session_curves(const dva_session *s, double **fp, size_t *nfp, double complex **bare,
                       double complex **dva, dva_err *e)
{
	double *f = NULL;
	size_t nf = 0;
	double complex *hb = NULL, *hd = NULL;
	dva_excitation x;
	if (fp)
		*fp = NULL;
	if (bare)
		*bare = NULL;
	if (dva)
		*dva = NULL;
	memset(&x, 0, sizeof x); /* compared whole by the bare curve's cache */
	if (dva_session_excitation(s, &x, e) || dva_session_freqs(s, &f, &nf, e))
		return -1;
	/* per frequency: the grid, the response plan's frequencies, weights and
	 * offsets, each curve, and the bare curve's cached copy */
	double per = 8 + 24 + (bare ? 32 : 0) + (dva ? 16 : 0);
	if (dva_need(s, e, per * (double)nf, "%zu points", nf)) {
		free(f);
		return -1;
	}
	double half = bare && dva ? 0.5 : 1;
	if (bare) {
		hb = malloc(nf * sizeof *hb);
		if (!hb)
			goto fail;
		if (!dva_live_bare_get(s, &x, f, nf, hb)) {
			if (dva_session_response(s, NULL, 0, &x, f, nf, hb, 0, half, e))
				goto fail;
			dva_live_bare_put(s, &x, f, nf, hb);
		}
	}
	if (dva) {
		hd = malloc(nf * sizeof *hd);
		if (!hd || dva_session_response(s, s->abs, s->na, &x, f, nf, hd, 1 - half, half, e))
			goto fail;
	}
	if (fp)
		*fp = f;
	else
		free(f);
	if (nfp)
		*nfp = nf;
	if (bare)
		*bare = hb;
	if (dva)
		*dva = hd;
	return 0;
fail:
	if (e && !e->msg[0])
		dva_err_set(e, "out of memory");
	free(f);
	free(hb);
	free(hd);
	return -1;
}

/* Transactions. The snapshot holds references to the model and signal and
 * deep copies of everything else that a command may change. */
int dva_session_snapshot(const dva_session *s, dva_snapshot *snap, dva_err *e)
{
	dva_session *c = &snap->saved;
	*c = *s;
	c->abs = NULL;
	c->model_cmds = NULL;
	c->curves = NULL;
	c->ncurves = 0;
	c->last_table = NULL;
	if (s->na) {
		c->abs = malloc(s->na * sizeof *c->abs);
		if (!c->abs)
			return dva_err_set(e, "out of memory");
		memcpy(c->abs, s->abs, s->na * sizeof *c->abs);
		c->cap = s->na;
	} else {
		c->cap = 0;
	}
	if (s->model_cmds && !(c->model_cmds = strdup(s->model_cmds)))
		goto oom;
	for (size_t i = 0; i < s->ncurves; i++)
		if (push_curve(c, s->curves[i].kind, s->curves[i].label, s->curves[i].ylabel,
		               s->curves[i].f, s->curves[i].H, NULL, s->curves[i].n, e))
			goto oom;
	if (c->model)
		c->model->refs++;
	if (c->signal)
		c->signal->refs++;
	if (c->map)
		c->map->refs++;
	return 0;
oom:
	free(c->abs);
	free(c->model_cmds);
	free_curves(c->curves, c->ncurves);
	return dva_err_set(e, "out of memory");
}

static void snapshot_drop(dva_session *c)
{
	map_release(c->map);
	model_release(c->model);
	signal_release(c->signal);
	free(c->abs);
	free(c->model_cmds);
	free_curves(c->curves, c->ncurves);
}

void dva_session_commit(dva_session *s, dva_snapshot *snap)
{
	(void)s;
	snapshot_drop(&snap->saved);
}

void dva_session_rollback(dva_session *s, dva_snapshot *snap)
{
	dva_session *c = &snap->saved;
	/* what survives the rollback: the frontend, the interrupt flag, the depth */
	dva_frontend *fe = s->fe;
	volatile sig_atomic_t *intr = s->interrupt;
	int depth = s->depth, allow = s->allow_shell;
	dva_table *last = s->last_table;
	struct dva_live *live = s->live;
	char *jbuf = s->jbuf;
	size_t jcap = s->jcap;
	struct dva_history *hist = s->hist;
	char jtext[sizeof s->jtext];
	memcpy(jtext, s->jtext, sizeof jtext);
	snapshot_drop(s);
	*s = *c;
	s->last_table = last;
	s->live = live;
	/* commands journaled inside the failed one are dropped */
	s->jbuf = jbuf;
	s->jcap = jcap;
	s->hist = hist;
	memcpy(s->jtext, jtext, sizeof jtext);
	s->fe = fe;
	s->interrupt = intr;
	s->depth = depth;
	s->allow_shell = allow;
}

/* Error reports: FILE:LINE:COL: message, the line, and a caret under the place. */
/* Every message about a place in a script starts FILE:LINE:COL: (FILE:LINE:
 * when col is 0), written here only. */
static int put_place(char *buf, size_t size, const char *file, int line, int col, const char *msg)
{
	if (col > 0)
		return snprintf(buf, size, "%s:%d:%d: %s", file, line, col, msg);
	return snprintf(buf, size, "%s:%d: %s", file, line, msg);
}

static void report(dva_session *s, const dva_cmdline *cl, int line, int col, const char *msg)
{
	char buf[4096];
	size_t len = 0;
	const char *text = cl && cl->script ? dva_script_line(cl->script, line, &len) : NULL;
	const char *file = cl ? cl->file : "dva";
	int n = put_place(buf, sizeof buf, file, line, col, msg);
	if (text && n > 0 && (size_t)n < sizeof buf) {
		if (len > 1000)
			len = 1000;
		n += snprintf(buf + n, sizeof buf - (size_t)n, "\n  %.*s\n  ", (int)len, text);
		for (int i = 1; i < col && (size_t)n + 2 < sizeof buf && (size_t)(i - 1) < len; i++)
			buf[n++] = text[i - 1] == '\t' ? '\t' : ' ';
		if ((size_t)n + 2 < sizeof buf) {
			buf[n++] = '^';
			buf[n] = 0;
		}
	}
	if (s->fe && s->fe->error)
		s->fe->error(s->fe, buf);
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The journal records what changed the session. A command inside `source`
 * waits in jbuf until the outermost command commits, so that a rolled-back
 * script leaves nothing in the journal and an interrupted one leaves exactly
 * the commands that ran (not the source line, which would replay it all). */
static size_t journal(dva_session *s, const dva_run_opts *o, const dva_cmdline *cl,
                      const dva_cmd_entry *cmd)
{
	if (!(cmd->flags & CMD_NOJOURNAL)) {
		const char *text = s->jtext[0] ? s->jtext : cl->text;
		size_t n = strlen(text);
		if (s->jlen + n + 2 > s->jcap) {
			size_t nc = (s->jcap + n + 2) * 2;
			char *b = realloc(s->jbuf, nc);
			if (!b)
				return 0;
			s->jbuf = b;
			s->jcap = nc;
		}
		memcpy(s->jbuf + s->jlen, text, n);
		s->jlen += n;
		s->jbuf[s->jlen++] = '\n';
		s->jbuf[s->jlen] = 0;
	}
	s->jtext[0] = 0;
	if (s->depth > 0 || !s->jlen)
		return 0;
	size_t lines = 0;
	char *p = s->jbuf;
	while (p < s->jbuf + s->jlen) {
		char *nl = strchr(p, '\n');
		*nl = 0;
		if (o && o->journal)
			o->journal(o->journal_data, p);
		lines++;
		p = nl + 1;
	}
	s->jlen = 0;
	return lines;
}

/* Files the command reads are looked for beside the script, here and on
 * the search path (dva_path_find): the command opens what was found, and
 * its text (the journal, save session) carries the absolute name, so that
 * it replays from any directory. rcl gets the rewritten command when a name
 * changed (its tokens stay the original ones, for the carets); owned
 * collects the strings to free. Returns the command line to run. */
static const dva_cmdline *find_reads(const dva_cmdline *cl, dva_args *args, dva_cmdline *rcl,
                                     char **owned, size_t *nowned, size_t maxowned)
{
	dva_token *tok = NULL;
	for (size_t i = 0; i < args->nv; i++) {
		dva_argval *v = &args->v[i];
		if (!v->present || !(v->spec->flags & ARG_READ) || v->spec->type != ARG_FILE)
			continue;
		for (int k = 0; k < v->n && v->str[k] && v->tok[k] && *nowned + 2 <= maxowned;
		     k++) {
			char open[4096], abs[4096];
			if (dva_path_find(v->str[k], cl->file, open, sizeof open, abs, sizeof abs))
				continue;
			if (strcmp(open, v->str[k]) != 0 && (owned[*nowned] = strdup(open)))
				v->str[k] = owned[(*nowned)++];
			size_t ti = (size_t)(v->tok[k] - cl->tok);
			if (ti >= cl->ntok || strcmp(abs, cl->tok[ti].text) == 0)
				continue;
			if (!tok) {
				if (!(tok = malloc(cl->ntok * sizeof *tok)))
					continue;
				memcpy(tok, cl->tok, cl->ntok * sizeof *tok);
			}
			if (!(owned[*nowned] = strdup(abs)))
				continue;
			tok[ti].kind = TOK_STRING;
			tok[ti].text = owned[(*nowned)++];
		}
	}
	if (!tok)
		return cl;
	*rcl = *cl;
	rcl->text = dva_canonical_text(tok, cl->ntok);
	free(tok);
	return rcl->text ? rcl : cl;
}

/* Runs a command whose arguments are checked: the transaction, the journal,
 * the undo step. */
static dva_run_result run_checked(dva_session *s, const dva_cmdline *cl, const dva_cmd_entry *cmd,
                                  dva_args *args, const dva_run_opts *o, double t0)
{
	dva_err e = {{0}};
	dva_snapshot snap;
	if (dva_session_snapshot(s, &snap, &e)) {
		report(s, cl, cl->tok[0].line, cl->tok[0].col, e.msg);
		return DVA_RUN_FAILED;
	}
	dva_ctx ctx = {.s = s, .cl = cl, .cmd = cmd, .args = args, .e = &e};
	s->quit = 0;
	s->jtext[0] = 0;
	const char *word = s->word;
	s->word = cmd->name;
	int rc = cmd->exec(&ctx);
	s->word = word;
	if (rc != 0) {
		dva_session_rollback(s, &snap);
		const dva_token *t = ctx.where ? ctx.where : &cl->tok[0];
		report(s, cl, t->line, t->col, e.msg[0] ? e.msg : "failed");
		return DVA_RUN_FAILED;
	}
	if (cmd->flags & CMD_LINES)
		dva_note_frf_lines(s);
	/* a time curve set (Cc) was computed for the design as it was */
	if (cmd->flags & CMD_DESIGN)
		dva_session_drop_time_curves(s);
	/* what reached the journal at the top level is one step to undo */
	size_t lines = journal(s, o, cl, cmd);
	if (lines && !(cmd->flags & CMD_HISTORY))
		dva_history_push(s, &snap, lines);
	else
		dva_session_commit(s, &snap);
	if (s->fe && s->fe->changed && (cmd->flags & CMD_DESIGN))
		s->fe->changed(s->fe, s);
	if (s->timer)
		dva_out(s, "time: %.4f s\n", now() - t0);
	return s->quit ? DVA_RUN_QUIT : DVA_RUN_OK;
}

/* What a confined session refuses: the token at fault (e says why), or NULL. */
static const dva_token *confined_refuses(const dva_args *a, dva_err *e)
{
	for (size_t i = 0; i < a->nv; i++) {
		const dva_argval *v = &a->v[i];
		if (!v->present || !v->spec)
			continue;
		for (int k = 0; k < v->n && k < DVA_MAX_VALS; k++) {
			const dva_token *t = v->tok[k] ? v->tok[k] : v->kw;
			if (v->spec->type == ARG_FILE && v->str[k]) {
				const char *p = v->str[k];
				if (p[0] == '/' || p[0] == '~' || strstr(p, "..")) {
					dva_err_set(e,
					            "a confined session reads and writes below its "
					            "directory only");
					return t;
				}
			}
			if (v->spec->type == ARG_INT && fabs(v->num[k]) > DVA_CONFINED_INT) {
				dva_err_set(e, "a confined session takes integers up to %d",
				            DVA_CONFINED_INT);
				return t;
			}
			if (v->spec->type == ARG_NUM && v->spec->dim &&
			    !strcmp(v->spec->dim, "s") && fabs(v->num[k]) > DVA_CONFINED_S) {
				dva_err_set(e, "a confined session takes durations up to %d s",
				            DVA_CONFINED_S);
				return t;
			}
		}
		if ((v->spec->type == ARG_LIST || v->spec->type == ARG_LABELS) &&
		    v->nlist > DVA_CONFINED_INT) {
			dva_err_set(e, "a confined session takes lists up to %d values",
			            DVA_CONFINED_INT);
			return v->tok[0] ? v->tok[0] : v->kw;
		}
	}
	return NULL;
}

/* Runs one command line. */
static dva_run_result run_one(dva_session *s, const dva_cmdline *cl, const dva_run_opts *o)
{
	dva_err e = {{0}};
	size_t nw = 0, bad = 0;
	double t0 = now();
	const dva_cmd_entry *cmd = dva_cmd_lookup(cl, &nw, &bad, &e);
	if (!cmd) {
		const dva_token *t = &cl->tok[bad < cl->ntok ? bad : 0];
		report(s, cl, t->line, t->col, e.msg);
		return DVA_RUN_FAILED;
	}
	if ((cmd->flags & CMD_UNSAFE) && !s->allow_shell) {
		report(s, cl, cl->tok[0].line, cl->tok[0].col,
		       "this command runs a shell: start dva with --allow-shell to permit it");
		return DVA_RUN_FAILED;
	}
	dva_args args;
	long badtok = -1;
	if (dva_args_parse(cmd, cl, nw, &args, &e, &badtok)) {
		const dva_token *t =
		    &cl->tok[badtok >= 0 && (size_t)badtok < cl->ntok ? (size_t)badtok : 0];
		report(s, cl, t->line, t->col, e.msg);
		dva_args_free(&args);
		return DVA_RUN_FAILED;
	}
	if (s->confined) {
		const dva_token *t = confined_refuses(&args, &e);
		if (t) {
			report(s, cl, t->line, t->col, e.msg);
			dva_args_free(&args);
			return DVA_RUN_FAILED;
		}
	}
	char *owned[2 * DVA_MAX_ARGS];
	size_t nowned = 0;
	dva_cmdline rcl = {0};
	const dva_cmdline *run = find_reads(cl, &args, &rcl, owned, &nowned, 2 * DVA_MAX_ARGS);
	dva_run_result rc = run_checked(s, run, cmd, &args, o, t0);
	dva_args_free(&args);
	free(rcl.text);
	for (size_t i = 0; i < nowned; i++)
		free(owned[i]);
	return rc;
}

dva_run_result dva_run_text(dva_session *s, const char *text, const char *file,
                            const dva_run_opts *o)
{
	return dva_run_text_at(s, text, file, 1, o);
}

/* Lexes text into sc; on a lexical error reports it (with the caret) and
 * fails. */
static dva_run_result lex_reported(dva_session *s, const char *text, const char *file,
                                   int first_line, dva_script *sc)
{
	dva_err e;
	int line = 0, col = 0;
	if (!dva_lex(text, file, first_line, sc, &e, &line, &col))
		return DVA_RUN_OK;
	/* show the caret under the lexical error too */
	dva_script tmp = {.src = (char *)text, .first_line = first_line};
	dva_cmdline cl = {.file = file, .script = &tmp};
	report(s, &cl, line, col, e.msg);
	return DVA_RUN_FAILED;
}

dva_run_result dva_run_text_at(dva_session *s, const char *text, const char *file, int first_line,
                               const dva_run_opts *o)
{
	dva_script sc;
	if (lex_reported(s, text, file, first_line, &sc))
		return DVA_RUN_FAILED;
	dva_run_result result = DVA_RUN_OK;
	for (size_t i = 0; i < sc.ncmd; i++) {
		dva_run_result rc = run_one(s, &sc.cmd[i], o);
		if (rc == DVA_RUN_QUIT) {
			dva_script_free(&sc);
			return DVA_RUN_QUIT;
		}
		if (rc != DVA_RUN_OK) {
			result = DVA_RUN_FAILED;
			if (!o || !o->keep_going)
				break;
		}
		if (dva_interrupted(s))
			break;
	}
	dva_script_free(&sc);
	return result;
}

/* The longest line a script may have: an endless stream without a line end
 * (/dev/zero after a filter, a binary file) is an error, not a reason to fill
 * the memory. */
#define MAX_SCRIPT_LINE ((size_t)1 << 20)

/* getline with a bound: the length, -1 at the end, -2 for a line over
 * MAX_SCRIPT_LINE, -3 out of memory, -4 a NUL byte (not text). */
static ssize_t script_line(char **buf, size_t *cap, FILE *f)
{
	size_t n = 0;
	int c;
	flockfile(f);
	while ((c = getc_unlocked(f)) != EOF) {
		if (n + 2 > *cap) {
			size_t nc = *cap ? *cap * 2 : 256;
			char *nb = realloc(*buf, nc);
			if (!nb) {
				funlockfile(f);
				return -3;
			}
			*buf = nb;
			*cap = nc;
		}
		(*buf)[n++] = (char)c;
		if (c == '\n')
			break;
		if (c == 0) {
			funlockfile(f);
			return -4;
		}
		if (n > MAX_SCRIPT_LINE) {
			funlockfile(f);
			return -2;
		}
	}
	funlockfile(f);
	if (!n)
		return -1;
	(*buf)[n] = 0;
	return (ssize_t)n;
}

static void stream_error(dva_session *s, const char *file, int lineno, int col, const char *what)
{
	char msg[1200];
	put_place(msg, sizeof msg, file, lineno, col, what);
	if (s->fe && s->fe->error)
		s->fe->error(s->fe, msg);
}

/* A script runs as it is read: a line (with its continuations) at a time, so
 * that a pipe can drive dva interactively and a long file needs no more
 * memory than its longest command. With lex_only the commands are only
 * lexed (the first lexical error is reported), so that a file stops before
 * it starts when it holds one, as a whole script is checked first. */
static dva_run_result run_stream(dva_session *s, FILE *f, const char *file, const dva_run_opts *o,
                                 int lex_only)
{
	char *line = NULL, *cmd = NULL;
	size_t cap = 0, len = 0;
	int lineno = 0, first = 1, failed = 0, quit = 0;
	ssize_t n;
	while ((n = script_line(&line, &cap, f)) != -1) {
		lineno++;
		if (n < 0) {
			stream_error(s, file, lineno, 0,
			             n == -2   ? "a line longer than 1 MiB: not a script?"
			             : n == -4 ? "not text (holds a NUL byte)"
			                       : "out of memory");
			failed = 1;
			break;
		}
		size_t bad = dva_utf8_bad((const unsigned char *)line, (size_t)n);
		if (bad < (size_t)n) {
			char what[96];
			snprintf(what, sizeof what, "not UTF-8 text (byte 0x%02x)",
			         (unsigned char)line[bad]);
			stream_error(s, file, lineno, (int)bad + 1, what); /* bad < 1 MiB */
			failed = 1;
			break;
		}
		if (dva_interrupted(s)) {
			failed = 1;
			break;
		}
		char *nc = realloc(cmd, len + (size_t)n + 1);
		if (!nc) {
			stream_error(s, file, lineno, 0, "out of memory");
			failed = 1;
			break;
		}
		cmd = nc;
		if (!len)
			first = lineno;
		memcpy(cmd + len, line, (size_t)n + 1);
		len += (size_t)n;
		if (len > MAX_SCRIPT_LINE) {
			stream_error(s, file, lineno, 0, "a command longer than 1 MiB");
			failed = 1;
			break;
		}
		/* a trailing backslash continues the command on the next line */
		size_t k = len;
		while (k && (cmd[k - 1] == '\n' || cmd[k - 1] == '\r' || cmd[k - 1] == ' ' ||
		             cmd[k - 1] == '\t'))
			k--;
		if (k && cmd[k - 1] == '\\')
			continue;
		dva_run_result rc;
		if (lex_only) {
			dva_script sc;
			rc = lex_reported(s, cmd, file, first, &sc);
			if (rc == DVA_RUN_OK)
				dva_script_free(&sc);
		} else {
			rc = dva_run_text_at(s, cmd, file, first, o);
		}
		len = 0;
		if (rc == DVA_RUN_QUIT) {
			quit = 1;
			break;
		}
		if (rc != DVA_RUN_OK) {
			failed = 1;
			if (lex_only || !o || !o->keep_going)
				break;
		}
	}
	if (len && !failed && !quit) {
		dva_run_result rc;
		if (lex_only) {
			dva_script sc;
			rc = lex_reported(s, cmd, file, first, &sc);
			if (rc == DVA_RUN_OK)
				dva_script_free(&sc);
		} else {
			rc = dva_run_text_at(s, cmd, file, first, o);
		}
		failed = rc == DVA_RUN_FAILED;
		quit = rc == DVA_RUN_QUIT;
	}
	free(line);
	free(cmd);
	return failed ? DVA_RUN_FAILED : quit ? DVA_RUN_QUIT : DVA_RUN_OK;
}

dva_run_result dva_run_file(dva_session *s, const char *path, const dva_run_opts *o)
{
	if (strcmp(path, "-") == 0)
		return run_stream(s, stdin, "<stdin>", o, 0);
	FILE *f = fopen(path, "rb");
	if (!f) {
		char msg[1024];
		snprintf(msg, sizeof msg, "%s: cannot open: %s", path, strerror(errno));
		if (s->fe && s->fe->error)
			s->fe->error(s->fe, msg);
		return DVA_RUN_FAILED;
	}
	struct stat st;
	int regular = fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode);
	if (!regular && S_ISDIR(st.st_mode)) {
		char msg[1024];
		snprintf(msg, sizeof msg, "%s: is a directory (expected a script)", path);
		if (s->fe && s->fe->error)
			s->fe->error(s->fe, msg);
		fclose(f);
		return DVA_RUN_FAILED;
	}
	/* a file is lexed whole before its first command runs (a pipe or a device
	 * cannot be read twice: it runs as it comes, like standard input) */
	dva_run_result rc = DVA_RUN_OK;
	if (regular) {
		rc = run_stream(s, f, path, o, 1);
		if (!rc && fseek(f, 0, SEEK_SET) != 0)
			rc = DVA_RUN_FAILED;
	}
	if (!rc)
		rc = run_stream(s, f, path, o, 0);
	fclose(f);
	return rc;
}

int dva_session_source(dva_session *s, const char *path, dva_err *e)
{
	if (s->depth >= MAX_SOURCE_DEPTH)
		return dva_err_set(e, "%s: scripts nested more than %d deep", path,
		                   MAX_SOURCE_DEPTH);
	s->depth++;
	dva_run_opts o = {0};
	dva_run_result rc = dva_run_file(s, path, &o);
	s->depth--;
	/* Ctrl-C stops a script after the command that runs, and what ran is
	 * kept: also when that command could not finish (a full solve stopped
	 * between frequencies fails, and it alone is rolled back) */
	if (rc == DVA_RUN_FAILED && dva_interrupted(s))
		rc = DVA_RUN_OK;
	if (rc == DVA_RUN_FAILED)
		return dva_err_set(e, "%s failed (nothing it did is kept)", path);
	if (rc == DVA_RUN_QUIT)
		s->quit = 1;
	return 0;
}

static const char *kind_name(dva_resp_kind k)
{
	switch (k) {
	case DVA_RECEPTANCE:
		return "receptance";
	case DVA_MOBILITY:
		return "mobility";
	case DVA_ACCELERANCE:
		return "accelerance";
	case DVA_TRANSMISSIBILITY:
		return "transmissibility";
	case DVA_RELATIVE:
		return "relative";
	}
	return "receptance";
}

const char *dva_kind_name(dva_resp_kind k)
{
	return kind_name(k);
}

/* Appends formatted text to a growing buffer. */
typedef struct sbuf {
	char *p;
	size_t n, cap;
} sbuf;

static void sb_printf(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sb_printf(sbuf *b, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int k = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (k < 0)
		return;
	if (b->n + (size_t)k + 1 > b->cap) {
		size_t nc = (b->cap + (size_t)k + 1) * 2;
		char *np = realloc(b->p, nc);
		if (!np)
			return;
		b->p = np;
		b->cap = nc;
	}
	va_start(ap, fmt);
	vsnprintf(b->p + b->n, b->cap - b->n, fmt, ap);
	va_end(ap);
	b->n += (size_t)k;
}

char *dva_session_script(const dva_session *s)
{
	sbuf b = {0};
	sb_printf(&b, "# dva session: replay with 'dva FILE' or 'source FILE'\n");
	if (s->model_cmds)
		sb_printf(&b, "%s\n", s->model_cmds);
	if (s->model) {
		if (s->nin) {
			sb_printf(&b, "input node ");
			for (size_t i = 0; i < s->nin; i++)
				sb_printf(&b, "%s%ld", i ? "," : "", s->in_label[i]);
			sb_printf(&b, " %s", s->motion ? "motion" : "force");
			if (s->lc) {
				const double *v1 = s->lc_scale,
				             *v2 = s->lc == 2 ? s->lc_pos : s->lc_delay;
				if (s->lc == 2)
					sb_printf(&b, " speed %.17g", s->lc_speed);
				sb_printf(&b, " scale ");
				for (size_t i = 0; i < s->nin; i++)
					sb_printf(&b, "%s%.17g", i ? "," : "", v1[i]);
				sb_printf(&b, s->lc == 2 ? " positions " : " delay ");
				for (size_t i = 0; i < s->nin; i++)
					sb_printf(&b, "%s%.17g", i ? "," : "", v2[i]);
				if (s->lc_partial)
					sb_printf(&b,
					          " coherence %.17g coherence-decay %.17g seed %lu",
					          s->lc_coh, s->lc_decay, s->lc_seed);
			}
			sb_printf(&b, "\n");
		}
		if (s->has_out)
			sb_printf(&b, "output node %ld\n", s->out_label);
	}
	sb_printf(&b, "response %s\n", kind_name(s->kind));
	if (s->grid.fmax > 0) {
		sb_printf(&b, "freq %.17g %.17g", s->grid.fmin, s->grid.fmax);
		if (s->grid.points)
			sb_printf(&b, " points %zu", s->grid.points);
		else
			sb_printf(&b, " step %.17g", s->grid.step);
		sb_printf(&b, "%s\n", s->grid.log ? " log" : "");
	}
	if (s->band_hi > s->band_lo)
		sb_printf(&b, "band %.17g %.17g\n", s->band_lo, s->band_hi);
	if (s->limit_stroke > 0)
		sb_printf(&b, "limit stroke %.17g\n", s->limit_stroke);
	if (s->limit_force > 0)
		sb_printf(&b, "limit force %.17g\n", s->limit_force);
	if (s->limit_under)
		sb_printf(&b, "limit under %s\n", s->limit_under == 2 ? "signal-rms" : "signal");
	if (dva_robust_any(&s->rob) || s->rob_samples != 64 || s->rob_seed != 1) {
		const dva_robust *r = &s->rob;
		sb_printf(&b, "robust dva-f %.17g dva-zeta %.17g structure %.17g temp-ref %.17g",
		          r->f_tol, r->zeta_tol, r->struct_tol, r->temp_ref);
		if (r->temp_on)
			sb_printf(&b, " temp %.17g %.17g temp-coef %.17g", r->temp_lo, r->temp_hi,
			          r->temp_coef);
		if (s->rob_mass_modal > 0)
			sb_printf(&b, " modal-mass %.17g", s->rob_mass_modal);
		else if (r->mass_on && s->model) {
			sb_printf(&b, " mass %.17g on ", s->rob_mass);
			for (size_t i = 0; i < s->rob_mass_n; i++)
				sb_printf(&b, "%s%ld", i ? "," : "", s->rob_mass_label[i]);
		}
		if (r->max_corners)
			sb_printf(&b, " corners %zu", r->max_corners);
		sb_printf(&b, " samples %zu seed %lu\n", s->rob_samples, s->rob_seed);
	}
	if (s->cat.path[0])
		sb_printf(&b, "catalogue '%s'\n", s->cat.path);
	static const char *fmts[] = {"text", "csv", "markdown", "tsv"};
	if (s->seat_on) {
		sb_printf(&b, "seat freq %.17g zeta %.17g", s->seat_f, s->seat_zeta);
		if (s->seat_has_node)
			sb_printf(&b, " node %ld", s->seat_label);
		sb_printf(&b, "\n");
	}
	sb_printf(&b, "set format %s\n", fmts[s->format]);
	if (s->digits)
		sb_printf(&b, "set digits %d\n", s->digits);
	sb_printf(&b, "set solver %s\n", s->solver == DVA_SOLVER_FULL ? "full" : "fast");
	if (s->view_x[1] > s->view_x[0])
		sb_printf(&b, "set xrange %.10g %.10g\n", s->view_x[0], s->view_x[1]);
	if (s->view_y[1] > s->view_y[0])
		sb_printf(&b, "set yrange %.10g %.10g\n", s->view_y[0], s->view_y[1]);
	if (s->signal && s->signal->cmd[0])
		sb_printf(&b, "%s\n", s->signal->cmd);
	if (s->model)
		for (size_t i = 0; i < s->na; i++) {
			const dva_absorber *a = &s->abs[i];
			sb_printf(&b, "dva add %s node %ld mass %.17g k %.17g c %.17g", a->name,
			          s->model->nodes[a->node].label, a->m, a->k, a->c);
			if (a->mode >= 0)
				sb_printf(&b, " mode %ld", a->mode + 1);
			sb_printf(&b, "\n");
			if (!a->on)
				sb_printf(&b, "dva off %s\n", a->name);
		}
	return b.p;
}
