/* Measured FRFs as a model (load frf): universal-file datasets 58 of
 * function type 4 (through the dataset 58 reader, uff58.c) and CSV tables,
 * converted to receptance by their ordinate type, on their own frequency
 * lines, with missing reciprocal entries filled and measured pairs checked. */
#include "io.h"
#include "iofmt.h"
#include "memlimit.h"
#include "uff.h"

#include "../core/response.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* One measured FRF: x at out per force at in, in the file's kind. */
typedef struct entry {
	long out, in;
	long line; /* where it starts in the file, for messages */
	double complex *h;
} entry;

typedef struct frf_acc {
	const char *path;
	const dva_load_opts *o;
	size_t nf;
	double *f; /* the lines, from the first FRF */
	entry *en;
	size_t n, cap;
	size_t dropped_zero; /* lines at 0 Hz (or below) left out */
} frf_acc;

static void acc_free(frf_acc *a)
{
	for (size_t i = 0; i < a->n; i++)
		free(a->en[i].h);
	free(a->en);
	free(a->f);
}

static int cmp_long(const void *x, const void *y)
{
	long a = *(const long *)x, b = *(const long *)y;
	return a < b ? -1 : a > b;
}

static size_t label_index(const long *lab, size_t n, long v)
{
	const long *p = bsearch(&v, lab, n, sizeof *lab, cmp_long);
	return (size_t)(p - lab);
}

/* re + i im: CMPLX is not in every compiler's complex.h (clang's fuzzer
 * builds), and the values here are finite. */
static double complex cx(double re, double im)
{
	return re + im * I;
}

/* Receptance from the measured kind at w (rad/s). */
static double complex to_receptance(double complex h, int kind, double w)
{
	if (kind == DVA_MOBILITY)
		return h / (I * w);
	if (kind == DVA_ACCELERANCE)
		return h / (-w * w);
	return h;
}

/* The model over the distinct labels of the entries. */
static dva_model *build(frf_acc *a, const char *what, dva_err *e)
{
	size_t nl = 0;
	long *lab = malloc(2 * a->n * sizeof *lab);
	if (!lab)
		return dva_err_set(e, "out of memory"), NULL;
	for (size_t i = 0; i < a->n; i++) {
		lab[nl++] = a->en[i].out;
		lab[nl++] = a->en[i].in;
	}
	qsort(lab, nl, sizeof *lab, cmp_long);
	size_t np = 0;
	for (size_t i = 0; i < nl; i++)
		if (np == 0 || lab[i] != lab[np - 1])
			lab[np++] = lab[i];
	/* the table keeps every pair of points at every line, measured or not */
	if (dva_mem_check(e, "load frf", 16.0 * (double)np * (double)np * (double)a->nf,
	                  "%zu points x %zu points x %zu lines", np, np, a->nf)) {
		free(lab);
		return NULL;
	}
	dva_model *m = dva_model_new(np, 0, e);
	dva_frf *r = m ? dva_frf_new(np, a->nf, e) : NULL;
	if (!r) {
		dva_model_free(m);
		free(lab);
		return NULL;
	}
	m->frf = r;
	m->dof = a->o->dof ? a->o->dof : 'z';
	for (size_t i = 0; i < np; i++)
		m->nodes[i].label = lab[i];
	memcpy(r->f, a->f, a->nf * sizeof *r->f);
	for (size_t i = 0; i < a->n; i++) {
		size_t p = label_index(lab, np, a->en[i].out),
		       q = label_index(lab, np, a->en[i].in);
		if (r->have[p * np + q]) {
			dva_err_set(e,
			            "%s:%ld: a second FRF H_%ld,%ld (x at %ld per force at %ld): "
			            "pick one by its function ID (load frf FILE id N)",
			            a->path, a->en[i].line, a->en[i].out, a->en[i].in, a->en[i].out,
			            a->en[i].in);
			goto fail;
		}
		r->have[p * np + q] = DVA_FRF_MEASURED;
		for (size_t k = 0; k < a->nf; k++)
			r->H[(k * np + p) * np + q] = a->en[i].h[k];
	}
	double worst = 0;
	long wa = 0, wb = 0;
	size_t pairs = 0;
	for (size_t p = 0; p < np; p++)
		for (size_t q = p + 1; q < np; q++) {
			double d = dva_frf_reciprocity_error(r, p, q);
			if (r->have[p * np + q] == DVA_FRF_MEASURED &&
			    r->have[q * np + p] == DVA_FRF_MEASURED) {
				pairs++;
				dva_io_warn(
				    a->o,
				    "%s: reciprocity: H_%ld,%ld and H_%ld,%ld differ by at most "
				    "%.3g%% (both kept, each used as measured)",
				    a->path, lab[p], lab[q], lab[q], lab[p], 100 * d);
			}
			if (d > worst)
				worst = d, wa = lab[p], wb = lab[q];
		}
	(void)wa, (void)wb;
	size_t filled = dva_frf_reciprocity(r);
	if (filled)
		dva_io_warn(a->o,
		            "%s: %zu FRF%s filled by reciprocity (H_ab = H_ba, a linear passive "
		            "structure)",
		            a->path, filled, filled == 1 ? "" : "s");
	if (a->dropped_zero)
		dva_io_warn(a->o, "%s: %zu line%s at 0 Hz left out", a->path, a->dropped_zero,
		            a->dropped_zero == 1 ? "" : "s");
	snprintf(m->source, sizeof m->source,
	         "%s (%s: %zu FRF%s at %zu point%s, %zu lines %g .. %g Hz)", a->path, what, a->n,
	         a->n == 1 ? "" : "s", np, np == 1 ? "" : "s", a->nf, a->f[0], a->f[a->nf - 1]);
	snprintf(m->assumed, sizeof m->assumed,
	         "measured FRFs: no modes, no coordinates (nodes at the origin)");
	free(lab);
	if (dva_model_finish(m, e)) {
		dva_model_free(m);
		return NULL;
	}
	return m;
fail:
	free(lab);
	dva_model_free(m);
	return NULL;
}

/* Sets the accumulator's lines from the first FRF, or checks them against it
 * (dva does not interpolate between lines). keep[i] says which of the n
 * abscissae are kept (above 0 Hz). */
static int set_lines(frf_acc *a, const double *x, size_t n, long line, unsigned char *keep,
                     dva_err *e)
{
	size_t nk = 0;
	for (size_t i = 0; i < n; i++) {
		keep[i] = x[i] > 0;
		nk += keep[i];
	}
	if (!a->f) {
		if (nk == 0)
			return dva_err_set(e, "%s:%ld: no frequency line above 0 Hz", a->path,
			                   line);
		a->f = malloc(nk * sizeof *a->f);
		if (!a->f)
			return dva_err_set(e, "out of memory");
		a->nf = 0;
		for (size_t i = 0; i < n; i++)
			if (keep[i]) {
				if (a->nf && !(x[i] > a->f[a->nf - 1]))
					return dva_err_set(
					    e,
					    "%s:%ld: the frequency lines must increase "
					    "(%g Hz after %g Hz)",
					    a->path, line, x[i], a->f[a->nf - 1]);
				a->f[a->nf++] = x[i];
			}
		a->dropped_zero = n - nk;
		return 0;
	}
	if (nk != a->nf)
		return dva_err_set(
		    e,
		    "%s:%ld: %zu frequency lines above 0 Hz where the first FRF has "
		    "%zu: the FRFs must share their lines (dva does not interpolate)",
		    a->path, line, nk, a->nf);
	for (size_t i = 0, k = 0; i < n; i++)
		if (keep[i]) {
			if (fabs(x[i] - a->f[k]) > 1e-9 * a->f[k])
				return dva_err_set(
				    e,
				    "%s:%ld: line %zu is at %.9g Hz where the first FRF "
				    "has %.9g Hz: the FRFs must share their lines",
				    a->path, line, k + 1, x[i], a->f[k]);
			k++;
		}
	return 0;
}

static int add_entry(frf_acc *a, long out, long in, long line, dva_err *e)
{
	if (dva_grow((void **)&a->en, &a->cap, a->n + 1, sizeof *a->en, e))
		return -1;
	entry *t = &a->en[a->n];
	t->out = out, t->in = in, t->line = line;
	t->h = calloc(a->nf ? a->nf : 1, sizeof *t->h);
	if (!t->h)
		return dva_err_set(e, "out of memory");
	a->n++;
	return 0;
}

/* ---- universal file ---- */

static void fn_note(void *data, const char *msg)
{
	const dva_load_opts *o = data;
	dva_io_warn(o, "%s", msg);
}

/* The kind of a dataset 58 from its ordinate and denominator types (record
 * 9 and 10): 8 displacement, 11 velocity, 12 acceleration over 13 force. */
static int fn_kind(const frf_acc *a, const dva_uff_fn *fn, int as, dva_err *e)
{
	if (fn->dtype != 13 && fn->dtype != 0)
		return dva_err_set(e,
		                   "%s:%ld: the FRF's denominator is of data type %d, not force "
		                   "(13)",
		                   a->path, fn->line, fn->dtype);
	if (as >= 0)
		return as;
	switch (fn->ytype) {
	case 8:
		return DVA_RECEPTANCE;
	case 11:
		return DVA_MOBILITY;
	case 12:
		return DVA_ACCELERANCE;
	}
	return dva_err_set(e,
	                   "%s:%ld: the FRF's ordinate is of data type %d, not displacement (8), "
	                   "velocity (11) or acceleration (12): say which with 'as "
	                   "receptance|mobility|accelerance'",
	                   a->path, fn->line, fn->ytype);
}

/* A coherence function (type 6) is shown, not used: its lowest value over
 * the lines above 0 Hz and how many lines fall below 0.9. */
static void note_coherence(const char *path, const dva_load_opts *o, const dva_uff_fn *fn)
{
	double lo = INFINITY, at = 0;
	size_t below = 0, n = 0;
	for (size_t k = 0; k < fn->n; k++) {
		double x = fn->even ? fn->xmin + (double)k * fn->dx : fn->x[k];
		double v = fn->is_complex ? hypot(fn->y[2 * k], fn->y[2 * k + 1]) : fn->y[k];
		if (!(x > 0))
			continue;
		n++;
		below += v < 0.9;
		if (v < lo)
			lo = v, at = x;
	}
	if (n)
		dva_io_warn(
		    o,
		    "%s:%ld: coherence of %ld/%ld: lowest %.3g at %.6g Hz, %zu of %zu lines "
		    "below 0.9",
		    path, fn->line, fn->rnode, fn->refnode, lo, at, below, n);
}

/* The FRF of function type 4 at the nodes and directions of a coherence. */
static const dva_uff_fn *frf_of(const dva_uff_fnset *set, const dva_uff_fn *c)
{
	for (size_t i = 0; i < set->n; i++) {
		const dva_uff_fn *f = &set->fn[i];
		if (f->type == 4 && f->rnode == c->rnode && f->refnode == c->refnode &&
		    labs(f->rdir) == labs(c->rdir) && labs(f->refdir) == labs(c->refdir))
			return f;
	}
	return NULL;
}

/* Each coherence (type 6) onto the FRF it belongs to: the normalised random
 * error of |H| per line, eps = sqrt(1 - g2) / (|g| sqrt(2 n_d)) (frf.h), n_d
 * from 'averages N', else from the coherence's or the FRF's ID lines; an
 * entry filled by reciprocity takes its source's. Without n_d, or where the
 * lines differ, the coherence is shown only (said). */
static int attach_coherence(dva_model *m, const dva_uff_fnset *set, const char *path,
                            const dva_load_opts *o, dva_err *e)
{
	dva_frf *r = m->frf;
	size_t np = r->np, nf = r->nf, used = 0;
	long nd_used = 0;
	for (size_t i = 0; i < set->n; i++) {
		const dva_uff_fn *c = &set->fn[i];
		if (c->type != 6)
			continue;
		long ar = labs(c->rdir), af = labs(c->refdir);
		char d = ar ? "xyz"[ar > 3 ? 0 : ar - 1] : af ? "xyz"[af > 3 ? 0 : af - 1] : m->dof;
		long p = dva_model_find(m, c->rnode), q = dva_model_find(m, c->refnode);
		if (ar > 3 || af > 3 || d != m->dof || p < 0 || q < 0 ||
		    r->have[(size_t)p * np + (size_t)q] != DVA_FRF_MEASURED) {
			dva_io_warn(o,
			            "%s:%ld: coherence of %ld/%ld: no FRF of the model beside it, "
			            "shown only",
			            path, c->line, c->rnode, c->refnode);
			continue;
		}
		const dva_uff_fn *h = frf_of(set, c);
		long nd = o->averages   ? o->averages
		          : c->averages ? c->averages
		          : h           ? h->averages
		                        : 0;
		if (!nd) {
			dva_io_warn(
			    o,
			    "%s:%ld: coherence of %ld/%ld: the file does not say over how many "
			    "averages; give 'load frf FILE averages N' to carry it into the "
			    "random error of the FRF",
			    path, c->line, c->rnode, c->refnode);
			continue;
		}
		size_t k = 0, bad = 0;
		double *g2 = malloc(nf * sizeof *g2);
		if (!g2)
			return dva_err_set(e, "out of memory");
		for (size_t j = 0; j < c->n && !bad; j++) {
			double x = c->even ? c->xmin + (double)j * c->dx : c->x[j];
			if (!(x > 0))
				continue;
			if (k >= nf || fabs(x - r->f[k]) > 1e-9 * r->f[k])
				bad = 1;
			else
				g2[k++] =
				    c->is_complex ? hypot(c->y[2 * j], c->y[2 * j + 1]) : c->y[j];
		}
		if (bad || k != nf) {
			free(g2);
			dva_io_warn(o,
			            "%s:%ld: coherence of %ld/%ld is not on the FRF's lines: shown "
			            "only",
			            path, c->line, c->rnode, c->refnode);
			continue;
		}
		if (!r->eps) {
			r->eps = malloc(nf * np * np * sizeof *r->eps);
			if (!r->eps) {
				free(g2);
				return dva_err_set(e, "out of memory");
			}
			for (size_t t = 0; t < nf * np * np; t++)
				r->eps[t] = NAN;
		}
		for (k = 0; k < nf; k++)
			r->eps[(k * np + (size_t)p) * np + (size_t)q] =
			    dva_frf_coherence_error(fmin(fmax(g2[k], 0), 1), nd);
		free(g2);
		used++;
		nd_used = nd;
		dva_io_warn(o,
		            "%s:%ld: coherence of %ld/%ld carried as the random error of H_%ld,%ld "
		            "over %ld averages (%s; Bendat & Piersol: sqrt(1 - g2) / (|g| sqrt(2 "
		            "n_d)))",
		            path, c->line, c->rnode, c->refnode, c->rnode, c->refnode, nd,
		            o->averages ? "as given" : "as the file's ID lines say");
	}
	if (!r->eps)
		return 0;
	r->averages = nd_used;
	for (size_t p = 0; p < np; p++) /* reciprocity: H_pq = H_qp, and so is its error */
		for (size_t q = 0; q < np; q++)
			if (r->have[p * np + q] == DVA_FRF_RECIPROCAL)
				for (size_t k = 0; k < nf; k++)
					r->eps[(k * np + p) * np + q] =
					    r->eps[(k * np + q) * np + p];
	(void)used;
	return 0;
}

static dva_model *load_uff(const char *path, const dva_load_opts *o, int as, long id, dva_err *e)
{
	dva_uff_fnset set = {0};
	frf_acc a = {.path = path, .o = o};
	dva_model *m = NULL;
	unsigned char *keep = NULL;
	double *x = NULL;
	if (dva_uff_load_functions(path, &set, fn_note, (void *)o, e))
		return NULL;
	char dof = o->dof_given ? o->dof : 0;
	size_t rot = 0, other_dof = 0, notfrf = 0;
	for (size_t i = 0; i < set.n; i++) {
		const dva_uff_fn *fn = &set.fn[i];
		if (fn->type == 6) {
			note_coherence(path, o, fn);
			continue;
		}
		if (fn->type != 4) {
			notfrf++;
			continue;
		}
		if (id && fn->id != id)
			continue;
		long ar = labs(fn->rdir), af = labs(fn->refdir);
		if (ar > 3 || af > 3) {
			rot++;
			continue;
		}
		if (fn->rnode == fn->refnode && ar == 0 && af == 0 && fn->rnode == 0) {
			dva_err_set(
			    e,
			    "%s:%ld: the FRF names no points (response and reference node 0, "
			    "direction 0): dva cannot tell where it was measured",
			    path, fn->line);
			goto out;
		}
		char d = ar ? "xyz"[ar - 1] : af ? "xyz"[af - 1] : 0;
		if (ar && af && ar != af) {
			other_dof++;
			continue;
		}
		if (d) {
			if (!dof)
				dof = d;
			if (d != dof) {
				other_dof++;
				continue;
			}
		}
		int kind = fn_kind(&a, fn, as, e);
		if (kind < 0)
			goto out;
		free(x), free(keep);
		x = malloc(fn->n * sizeof *x);
		keep = malloc(fn->n);
		if (!x || !keep) {
			dva_err_set(e, "out of memory");
			goto out;
		}
		for (size_t k = 0; k < fn->n; k++)
			x[k] = fn->even ? fn->xmin + (double)k * fn->dx : fn->x[k];
		if (set_lines(&a, x, fn->n, fn->line, keep, e) ||
		    add_entry(&a, fn->rnode, fn->refnode, fn->line, e))
			goto out;
		double sign = (fn->rdir < 0 ? -1.0 : 1.0) * (fn->refdir < 0 ? -1.0 : 1.0);
		double complex *h = a.en[a.n - 1].h;
		for (size_t k = 0, j = 0; k < fn->n; k++) {
			if (!keep[k])
				continue;
			double complex v =
			    fn->is_complex ? cx(fn->y[2 * k], fn->y[2 * k + 1]) : cx(fn->y[k], 0);
			h[j] = sign * to_receptance(v, kind, 2 * M_PI * a.f[j]);
			j++;
		}
		if (!fn->is_complex)
			dva_io_warn(o, "%s:%ld: real ordinates: the FRF is taken as real", path,
			            fn->line);
	}
	if (rot)
		dva_io_warn(o, "%s: %zu FRF%s at rotational DOFs neglected", path, rot,
		            rot == 1 ? "" : "s");
	if (other_dof)
		dva_io_warn(o, "%s: %zu FRF%s in other directions than %s left out", path,
		            other_dof, other_dof == 1 ? "" : "s",
		            dof ? dva_dof_name(dof) : "the first");
	if (notfrf)
		dva_io_warn(o, "%s: %zu dataset%s 58 that are not FRFs (function type 4) skipped",
		            path, notfrf, notfrf == 1 ? "" : "s");
	if (a.n == 0) {
		if (id)
			dva_err_set(e, "%s: no FRF of function ID %ld in a translational DOF", path,
			            id);
		else
			dva_err_set(
			    e, "%s: no FRF (dataset 58 of function type 4) in a translational DOF",
			    path);
		goto out;
	}
	dva_load_opts oo = *o;
	oo.dof = dof ? dof : 'z';
	a.o = &oo;
	m = build(&a, "UFF 58", e);
	if (m && attach_coherence(m, &set, path, &oo, e)) {
		dva_model_free(m);
		m = NULL;
	}
out:
	free(x);
	free(keep);
	acc_free(&a);
	dva_uff_fnset_free(&set);
	return m;
}

/* ---- CSV: freq_hz, then H<out>_<in>_<part> columns ---- */

enum { P_RE, P_IM, P_MAG, P_DEG, P_RAD };

typedef struct col {
	long out, in;
	int part;
} col;

static int parse_head(const char *w, col *c)
{
	static const char *const parts[] = {"re", "im", "mag", "deg", "rad"};
	if (w[0] != 'H' && w[0] != 'h')
		return -1;
	char *end;
	c->out = strtol(w + 1, &end, 10);
	if (end == w + 1 || *end != '_')
		return -1;
	const char *q = end + 1;
	c->in = strtol(q, &end, 10);
	if (end == q || *end != '_')
		return -1;
	for (int k = 0; k < 5; k++)
		if (!strcasecmp(end + 1, parts[k])) {
			c->part = k;
			return 0;
		}
	return -1;
}

static dva_model *load_csv(const char *path, const dva_load_opts *o, int as, dva_err *e)
{
	dva_lines L;
	frf_acc a = {.path = path, .o = o};
	dva_model *m = NULL;
	col *cols = NULL;
	char **w = NULL;
	size_t *wc = NULL, ncol = 0, rows = 0, rcap = 0;
	double *vals = NULL; /* rows x ncol */
	long *pair = NULL;   /* per column: the entry it feeds */
	if (dva_lines_open(&L, path, o, e))
		return NULL;
	int got, head = 0;
	while ((got = dva_lines_next(&L, e)) == 1) {
		char *s = L.buf;
		while (*s == ' ' || *s == '\t')
			s++;
		if (!*s || *s == '#')
			continue;
		size_t n = 1;
		for (const char *p = L.buf; *p; p++)
			n += *p == ',';
		if (!head) {
			ncol = n;
			w = malloc(ncol * sizeof *w);
			wc = malloc(ncol * sizeof *wc);
			cols = calloc(ncol, sizeof *cols);
			pair = malloc(ncol * sizeof *pair);
			if (!w || !wc || !cols || !pair) {
				dva_err_set(e, "out of memory");
				goto out;
			}
			dva_split(L.buf, 1, w, wc, ncol);
			if (ncol < 3) {
				dva_lerr(
				    e, &L, 1,
				    "expected a header freq_hz,H<out>_<in>_re,H<out>_<in>_im,... "
				    "(at least three columns), found %zu",
				    ncol);
				goto out;
			}
			for (size_t k = 1; k < ncol; k++)
				if (parse_head(w[k], &cols[k])) {
					dva_lerr(e, &L, wc[k] + 1,
					         "expected a column named "
					         "H<out>_<in>_<re|im|mag|deg|rad> "
					         "(H3_1_re: x at node 3 per force at node 1), "
					         "found '%s'",
					         w[k]);
					goto out;
				}
			head = 1;
			continue;
		}
		if (n != ncol) {
			dva_lerr(e, &L, 0, "expected %zu values as in the header, found %zu", ncol,
			         n);
			goto out;
		}
		dva_split(L.buf, 1, w, wc, ncol);
		if (dva_grow((void **)&vals, &rcap, (rows + 1) * ncol, sizeof *vals, e))
			goto out;
		for (size_t k = 0; k < ncol; k++)
			if (dva_parse_field(w[k], strlen(w[k]), &vals[rows * ncol + k])) {
				dva_lerr(e, &L, wc[k] + 1, "expected a number, found '%s'", w[k]);
				goto out;
			}
		rows++;
	}
	if (got < 0)
		goto out;
	if (!head || rows == 0) {
		dva_err_set(e, "%s: no FRF table (a header and at least one row)", path);
		goto out;
	}
	/* the lines from the first column */
	{
		double *x = malloc(rows * sizeof *x);
		unsigned char *keep = malloc(rows);
		if (!x || !keep) {
			free(x), free(keep);
			dva_err_set(e, "out of memory");
			goto out;
		}
		for (size_t r = 0; r < rows; r++)
			x[r] = vals[r * ncol];
		int bad = set_lines(&a, x, rows, 1, keep, e);
		free(x);
		if (bad) {
			free(keep);
			goto out;
		}
		/* pair the columns: re with im, mag with deg or rad */
		for (size_t k = 1; k < ncol; k++) {
			pair[k] = -1;
			for (size_t q = 0; q < a.n; q++)
				if (a.en[q].out == cols[k].out && a.en[q].in == cols[k].in)
					pair[k] = (long)q;
			if (pair[k] < 0) {
				if (add_entry(&a, cols[k].out, cols[k].in, 1, e)) {
					free(keep);
					goto out;
				}
				pair[k] = (long)(a.n - 1);
			}
		}
		int kind = as >= 0 ? as : DVA_RECEPTANCE;
		for (size_t q = 0; q < a.n; q++) {
			int have[5] = {0};
			size_t at[5] = {0};
			for (size_t k = 1; k < ncol; k++)
				if (pair[k] == (long)q) {
					if (have[cols[k].part]) {
						free(keep);
						dva_err_set(
						    e, "%s:1: column %zu repeats H%ld_%ld's part",
						    path, k + 1, a.en[q].out, a.en[q].in);
						goto out;
					}
					have[cols[k].part] = 1, at[cols[k].part] = k;
				}
			int cart = have[P_RE] && have[P_IM] && !have[P_MAG] && !have[P_DEG] &&
			           !have[P_RAD];
			int polar = !have[P_RE] && !have[P_IM] && have[P_MAG] &&
			            (have[P_DEG] + have[P_RAD] == 1);
			if (!cart && !polar) {
				free(keep);
				dva_err_set(
				    e,
				    "%s:1: H%ld_%ld needs either _re and _im or _mag and one of "
				    "_deg, _rad",
				    path, a.en[q].out, a.en[q].in);
				goto out;
			}
			for (size_t r = 0, j = 0; r < rows; r++) {
				if (!keep[r])
					continue;
				const double *v = vals + r * ncol;
				double complex h;
				if (cart)
					h = cx(v[at[P_RE]], v[at[P_IM]]);
				else {
					double ph =
					    have[P_DEG] ? v[at[P_DEG]] * M_PI / 180 : v[at[P_RAD]];
					h = cx(v[at[P_MAG]] * cos(ph), v[at[P_MAG]] * sin(ph));
				}
				a.en[q].h[j] = to_receptance(h, kind, 2 * M_PI * a.f[j]);
				j++;
			}
		}
		free(keep);
	}
	m = build(&a, "CSV", e);
out:
	dva_lines_close(&L);
	acc_free(&a);
	free(cols), free(w), free(wc), free(vals), free(pair);
	return m;
}

dva_model *dva_io_load_frf(const char *path, const dva_load_opts *o, int as, long id, dva_err *e)
{
	const char *fmt = o && o->format ? o->format : NULL;
	size_t n = strlen(path);
	if (!fmt) {
		if (n > 4 && !strcasecmp(path + n - 4, ".csv"))
			fmt = "csv";
		else
			fmt = "uff";
	}
	if (!strcasecmp(fmt, "csv"))
		return load_csv(path, o, as, e);
	if (!strcasecmp(fmt, "uff") || !strcasecmp(fmt, "unv"))
		return load_uff(path, o, as, id, e);
	return dva_err_set(e, "FRFs come as UFF (dataset 58) or CSV, not '%s'", fmt), NULL;
}
