/* Shared reading machinery of src/io: a line reader that keeps line numbers
 * (CRLF, no final newline, NUL bytes), strict number fields with the Fortran
 * quirks real solvers write, and the model builder that applies the load
 * options identically for every format. */
#include "iofmt.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int dva_isdigit(int c)
{
	return c >= '0' && c <= '9';
}

/* ---- lines ---- */

enum { LINES_CHUNK = 1 << 16 };

int dva_lines_open(dva_lines *L, const char *path, const dva_load_opts *o, dva_err *e)
{
	memset(L, 0, sizeof *L);
	L->path = path;
	L->o = o;
	L->size = -1;
	if (dva_refuse_dir(path, e) < 0)
		return -1;
	L->f = fopen(path, "rb");
	if (!L->f)
		return dva_err_set(e, "%s: cannot open: %s", path, strerror(errno));
	struct stat st;
	if (fstat(fileno(L->f), &st) == 0 && S_ISREG(st.st_mode))
		L->size = (long)st.st_size;
	L->rb = malloc(LINES_CHUNK);
	if (!L->rb) {
		fclose(L->f);
		L->f = NULL;
		return dva_err_set(e, "%s: out of memory", path);
	}
	return 0;
}

static int lines_cancelled(const dva_lines *L)
{
	return L->o && L->o->cancel && *L->o->cancel;
}

int dva_lines_next(dva_lines *L, dva_err *e)
{
	size_t n = 0;
	int got_any = 0, ended = 0;
	/* lines come out of a block buffer (memchr finds their ends), so that a line
	 * has a bound and an endless stream is noticed at its first block */
	while (!ended) {
		if (L->rpos == L->rlen) {
			errno = 0;
			L->rlen = fread(L->rb, 1, LINES_CHUNK, L->f);
			L->rpos = 0;
			if (L->rlen == 0) {
				if (ferror(L->f))
					return dva_err_set(e, "%s:%ld: read error: %s", L->path,
					                   L->line + 1, strerror(errno));
				break;
			}
			if (n && lines_cancelled(L))
				return dva_err_set(e, "%s:%ld: interrupted", L->path, L->line + 1);
		}
		const char *p = L->rb + L->rpos;
		size_t avail = L->rlen - L->rpos;
		const char *nl = memchr(p, '\n', avail);
		size_t take = nl ? (size_t)(nl - p) + 1 : avail;
		/* a NUL inside a line: not text (string functions would stop there) */
		const char *nul = memchr(p, 0, take);
		if (nul)
			return dva_err_set(e, "%s:%ld:%zu: binary data (a NUL byte) in a text file",
			                   L->path, L->line + 1, n + (size_t)(nul - p) + 1);
		if (n + take > DVA_MAX_LINE)
			return dva_err_set(e,
			                   "%s:%ld: a line longer than %zu MiB: not a text file?",
			                   L->path, L->line + 1, DVA_MAX_LINE >> 20);
		if (n + take + 1 > L->cap) {
			size_t nc = L->cap ? L->cap : 256;
			while (nc < n + take + 1)
				nc *= 2;
			char *nb = realloc(L->buf, nc);
			if (!nb)
				return dva_err_set(e, "%s:%ld: out of memory", L->path,
				                   L->line + 1);
			L->buf = nb;
			L->cap = nc;
		}
		memcpy(L->buf + n, p, take);
		n += take;
		L->rpos += take;
		got_any = 1;
		ended = nl != NULL;
	}
	if (!got_any)
		return 0;
	L->done += (long long)n;
	if (n && L->buf[n - 1] == '\n')
		n--;
	if (n && L->buf[n - 1] == '\r')
		n--;
	L->buf[n] = 0;
	L->len = n;
	L->line++;
	if (L->o && (++L->tick & 0xfff) == 0) {
		if (lines_cancelled(L))
			return dva_err_set(e, "%s:%ld: interrupted", L->path, L->line);
		if (L->o->progress && L->size > 0)
			L->o->progress(L->o->progress_data, (double)L->done / (double)L->size);
	}
	return 1;
}

void dva_lines_close(dva_lines *L)
{
	if (L->f)
		fclose(L->f);
	free(L->buf);
	free(L->rb);
	L->f = NULL;
	L->buf = NULL;
	L->rb = NULL;
}

int dva_lerr(dva_err *e, const dva_lines *L, size_t col, const char *fmt, ...)
{
	char msg[DVA_ERRLEN];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (col)
		return dva_err_set(e, "%s:%ld:%zu: %s", L->path, L->line, col, msg);
	return dva_err_set(e, "%s:%ld: %s", L->path, L->line, msg);
}

void dva_io_warn(const dva_load_opts *o, const char *fmt, ...)
{
	if (!o || !o->warn)
		return;
	char msg[DVA_ERRLEN];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	o->warn(o->progress_data, msg);
}

/* ---- numbers ---- */

int dva_parse_field(const char *s, size_t n, double *v)
{
	char buf[80];
	while (n && (*s == ' ' || *s == '\t')) {
		s++;
		n--;
	}
	while (n && (s[n - 1] == ' ' || s[n - 1] == '\t'))
		n--;
	if (n == 0 || n >= sizeof buf - 2)
		return -1;
	/* copy, checking the shape: sign, digits, point, digits, exponent */
	size_t i = 0, k = 0, digits = 0;
	if (s[i] == '+' || s[i] == '-')
		buf[k++] = s[i++];
	while (i < n && dva_isdigit((unsigned char)s[i])) {
		buf[k++] = s[i++];
		digits++;
	}
	if (i < n && s[i] == '.') {
		buf[k++] = s[i++];
		while (i < n && dva_isdigit((unsigned char)s[i])) {
			buf[k++] = s[i++];
			digits++;
		}
	}
	if (!digits)
		return -1;
	if (i < n) {
		/* exponent: E e D d, or a bare sign (Fortran drops the letter for 3-digit
		 * exponents) */
		if (s[i] == 'E' || s[i] == 'e' || s[i] == 'D' || s[i] == 'd') {
			i++;
		} else if (s[i] != '+' && s[i] != '-') {
			return -1;
		}
		buf[k++] = 'e';
		if (i < n && (s[i] == '+' || s[i] == '-'))
			buf[k++] = s[i++];
		size_t ed = 0;
		while (i < n && dva_isdigit((unsigned char)s[i])) {
			buf[k++] = s[i++];
			ed++;
		}
		if (!ed || i != n)
			return -1;
	}
	buf[k] = 0;
	errno = 0;
	char *end;
	double x = strtod(buf, &end);
	if (*end || !isfinite(x))
		return -1;
	if (errno == ERANGE && fabs(x) > 1)
		return -1;
	*v = x; /* underflow to 0 or a denormal is harmless */
	return 0;
}

int dva_parse_long(const char *s, size_t n, long *v)
{
	while (n && (*s == ' ' || *s == '\t')) {
		s++;
		n--;
	}
	while (n && (s[n - 1] == ' ' || s[n - 1] == '\t'))
		n--;
	if (n == 0 || n > 20)
		return -1;
	size_t i = 0;
	int neg = 0;
	if (s[0] == '+' || s[0] == '-') {
		neg = s[0] == '-';
		i++;
	}
	if (i == n)
		return -1;
	long x = 0;
	for (; i < n; i++) {
		if (!dva_isdigit((unsigned char)s[i]))
			return -1;
		int d = s[i] - '0';
		if (x > (LONG_MAX - d) / 10)
			return -1;
		x = x * 10 + d;
	}
	*v = neg ? -x : x;
	return 0;
}

size_t dva_split(char *line, int comma, char **w, size_t *col, size_t max)
{
	size_t nw = 0;
	char *p = line;
	if (!comma) {
		while (*p) {
			while (*p == ' ' || *p == '\t')
				p++;
			if (!*p)
				break;
			if (nw < max) {
				w[nw] = p;
				col[nw] = (size_t)(p - line);
			}
			nw++;
			while (*p && *p != ' ' && *p != '\t')
				p++;
			if (*p)
				*p++ = 0;
		}
		return nw < max ? nw : max;
	}
	for (;;) {
		char *start = p;
		while (*p && *p != ',')
			p++;
		char *end = p;
		int last = !*p;
		char *a = start;
		while (a < end && (*a == ' ' || *a == '\t'))
			a++;
		char *b = end;
		while (b > a && (b[-1] == ' ' || b[-1] == '\t'))
			b--;
		*b = 0;
		if (nw < max) {
			w[nw] = a;
			col[nw] = (size_t)(a - line);
		}
		nw++;
		if (last)
			break;
		p = end + 1;
	}
	return nw < max ? nw : max;
}

/* ---- model builder ---- */

void dva_mb_init(dva_mb *b, const char *path, const dva_load_opts *o)
{
	memset(b, 0, sizeof *b);
	b->path = path;
	b->o = o;
	b->cur = -1;
}

void dva_mb_free(dva_mb *b)
{
	free(b->nodes);
	free(b->hkey);
	free(b->hval);
	free(b->freq);
	free(b->mass);
	free(b->zeta);
	for (size_t j = 0; j < b->nm; j++)
		free(b->shape[j]);
	free(b->shape);
	free(b->lenshape);
	free(b->mline);
	free(b->rlab);
	free(b->resid);
	memset(b, 0, sizeof *b);
}

static size_t hash_label(long label, size_t cap)
{
	uint64_t h = (uint64_t)label * 0x9E3779B97F4A7C15ull;
	return (size_t)(h >> 17) & (cap - 1);
}

static int rehash(dva_mb *b, dva_err *e)
{
	size_t cap = b->hcap ? 2 * b->hcap : 1024;
	long *k = malloc(cap * sizeof *k);
	size_t *v = calloc(cap, sizeof *v);
	if (!k || !v) {
		free(k);
		free(v);
		return dva_err_set(e, "%s: out of memory", b->path);
	}
	for (size_t i = 0; i < b->nn; i++) {
		size_t h = hash_label(b->nodes[i].label, cap);
		while (v[h])
			h = (h + 1) & (cap - 1);
		k[h] = b->nodes[i].label;
		v[h] = i + 1;
	}
	free(b->hkey);
	free(b->hval);
	b->hkey = k;
	b->hval = v;
	b->hcap = cap;
	return 0;
}

long dva_mb_find(const dva_mb *b, long label)
{
	if (!b->hcap)
		return -1;
	for (size_t h = hash_label(label, b->hcap); b->hval[h]; h = (h + 1) & (b->hcap - 1))
		if (b->hkey[h] == label)
			return (long)b->hval[h] - 1;
	return -1;
}

int dva_mb_node(dva_mb *b, long label, double x, double y, double z, dva_err *e)
{
	if (dva_mb_find(b, label) >= 0)
		return dva_err_set(e, "node %ld given twice", label);
	if (b->nn == b->capn) {
		size_t cap = b->capn ? 2 * b->capn : 64;
		dva_node *n = realloc(b->nodes, cap * sizeof *n);
		if (!n)
			return dva_err_set(e, "out of memory");
		b->nodes = n;
		b->capn = cap;
	}
	if (2 * (b->nn + 1) > b->hcap && rehash(b, e))
		return -1;
	double u = b->o ? b->o->length_unit : 1.0;
	b->nodes[b->nn] = (dva_node){label, x * u, y * u, z * u};
	size_t h = hash_label(label, b->hcap);
	while (b->hval[h])
		h = (h + 1) & (b->hcap - 1);
	b->hkey[h] = label;
	b->hval[h] = ++b->nn;
	return 0;
}

int dva_mb_mode(dva_mb *b, double f_hz, double mass, double zeta, dva_err *e)
{
	long k = ++b->seen;
	const dva_load_opts *o = b->o;
	double rigid = o ? o->rigid_hz : DVA_RIGID_HZ;
	if (!isfinite(f_hz))
		return b->line > 0
		           ? dva_err_set(e, "%s:%ld: mode %ld: frequency %g is not a number",
		                         b->path, b->line, k, f_hz)
		           : dva_err_set(e, "%s: mode %ld: frequency %g is not a number", b->path,
		                         k, f_hz);
	if (fabs(f_hz) < rigid)
		f_hz = 0;
	else if (f_hz < 0)
		return b->line > 0
		           ? dva_err_set(
		                 e,
		                 "%s:%ld: mode %ld has a negative eigenvalue (%g Hz), beyond "
		                 "the rigid-body threshold %g Hz (load model ... rigid HZ)",
		                 b->path, b->line, k, f_hz, rigid)
		           : dva_err_set(e,
		                         "%s: mode %ld has a negative eigenvalue (%g Hz), beyond "
		                         "the rigid-body threshold %g Hz (load model ... rigid HZ)",
		                         b->path, k, f_hz, rigid);
	if (o && ((o->mode_lo && k < o->mode_lo) || (o->mode_hi && k > o->mode_hi))) {
		b->cur = -1;
		return 0;
	}
	if (b->nm == b->capm) {
		size_t cap = b->capm ? 2 * b->capm : 16;
		double *f = realloc(b->freq, cap * sizeof *f);
		if (f)
			b->freq = f;
		double *m = realloc(b->mass, cap * sizeof *m);
		if (m)
			b->mass = m;
		double *z = realloc(b->zeta, cap * sizeof *z);
		if (z)
			b->zeta = z;
		double **s = realloc(b->shape, cap * sizeof *s);
		if (s)
			b->shape = s;
		size_t *l = realloc(b->lenshape, cap * sizeof *l);
		if (l)
			b->lenshape = l;
		long *ml = realloc(b->mline, cap * sizeof *ml);
		if (ml)
			b->mline = ml;
		if (!f || !m || !z || !s || !l || !ml)
			return dva_err_set(e, "out of memory");
		b->capm = cap;
	}
	size_t j = b->nm++;
	b->nrigid += f_hz == 0;
	b->freq[j] = f_hz;
	b->mass[j] = mass;
	b->zeta[j] = zeta;
	b->shape[j] = NULL;
	b->lenshape[j] = 0;
	b->mline[j] = b->line;
	b->cur = (int)j;
	return 1;
}

void dva_mb_dofs(dva_mb *b, const double *u)
{
	if (b->cur < 0)
		return;
	for (int k = 0; k < 3; k++)
		b->dofsq[k] += u[k] * u[k];
	b->dofs_seen = 1;
}

/* The warning for shapes that are all zero in the chosen DOF (a plate's
 * in-plane x): they load but every response is zero. */
void dva_io_warn_zero_dof(const dva_load_opts *o, const char *path, const dva_model *m,
                          const double *dofsq)
{
	for (size_t i = 0; i < m->nn * m->nm; i++)
		if (m->phi[i] != 0)
			return;
	int best = -1;
	for (int k = 0; dofsq && k < 3; k++)
		if (dofsq[k] > 0 && (best < 0 || dofsq[k] > dofsq[best]))
			best = k;
	const char *r = dva_dof_rotation(m->dof) ? "r" : "";
	if (best >= 0)
		dva_io_warn(o,
		            "%s: every shape is zero in dof %s (every response will be zero): the "
		            "motion is in dof %s%c (load model ... dof %s%c)",
		            path, dva_dof_name(m->dof), r, "xyz"[best], r, "xyz"[best]);
	else
		dva_io_warn(o, "%s: every shape is zero in dof %s: every response will be zero",
		            path, dva_dof_name(m->dof));
}

int dva_mb_set(dva_mb *b, size_t j, size_t i, double v, dva_err *e)
{
	if (i >= b->lenshape[j]) {
		size_t len = b->lenshape[j] ? b->lenshape[j] : 64;
		while (len <= i)
			len *= 2;
		if (len < b->nn)
			len = b->nn;
		double *s = realloc(b->shape[j], len * sizeof *s);
		if (!s)
			return dva_err_set(e, "out of memory");
		for (size_t k = b->lenshape[j]; k < len; k++)
			s[k] = NAN;
		b->shape[j] = s;
		b->lenshape[j] = len;
	}
	if (!isnan(b->shape[j][i]))
		return -3;
	b->shape[j][i] = v;
	return 0;
}

int dva_mb_value(dva_mb *b, long label, double v, int add, dva_err *e)
{
	if (b->cur < 0)
		return 0;
	long i = dva_mb_find(b, label);
	if (i < 0) {
		if (!add)
			return -2;
		if (dva_mb_node(b, label, 0, 0, 0, e))
			return -1;
		i = (long)b->nn - 1;
	}
	return dva_mb_set(b, (size_t)b->cur, (size_t)i, v, e);
}

static int cmp_long(const void *a, const void *b)
{
	long x = *(const long *)a, y = *(const long *)b;
	return (x > y) - (x < y);
}

dva_model *dva_mb_finish(dva_mb *b, char dof, dva_err *e)
{
	const dva_load_opts *o = b->o;
	if (b->nn == 0) {
		dva_err_set(e, "%s: no nodes", b->path);
		return NULL;
	}
	if (b->nm == 0) {
		if (b->seen)
			dva_err_set(e, "%s: the mode range %ld..%ld keeps none of the %ld modes",
			            b->path, o ? o->mode_lo : 0, o ? o->mode_hi : 0, b->seen);
		else
			dva_err_set(e, "%s: no modes", b->path);
		return NULL;
	}
	if (o && o->mode_lo > b->seen) {
		dva_err_set(e, "%s: mode range starts at %ld but the file has %ld modes", b->path,
		            o->mode_lo, b->seen);
		return NULL;
	}
	/* which nodes to keep */
	size_t nn = b->nn;
	size_t *idx = malloc(nn * sizeof *idx);
	if (!idx) {
		dva_err_set(e, "out of memory");
		return NULL;
	}
	if (o && o->nodes && o->nnodes) {
		long *want = malloc(o->nnodes * sizeof *want);
		if (!want) {
			free(idx);
			dva_err_set(e, "out of memory");
			return NULL;
		}
		memcpy(want, o->nodes, o->nnodes * sizeof *want);
		qsort(want, o->nnodes, sizeof *want, cmp_long);
		for (size_t k = 0; k < o->nnodes; k++)
			if (dva_mb_find(b, want[k]) < 0) {
				dva_err_set(e,
				            "%s: node %ld (asked for in nodes) is not in the file",
				            b->path, want[k]);
				free(want);
				free(idx);
				return NULL;
			}
		nn = 0;
		for (size_t i = 0; i < b->nn; i++)
			if (bsearch(&b->nodes[i].label, want, o->nnodes, sizeof *want, cmp_long))
				idx[nn++] = i;
		free(want);
	} else {
		for (size_t i = 0; i < nn; i++)
			idx[i] = i;
	}
	/* every kept node needs a value in every kept mode */
	for (size_t j = 0; j < b->nm; j++)
		for (size_t k = 0; k < nn; k++) {
			size_t i = idx[k];
			if (i >= b->lenshape[j] || isnan(b->shape[j][i])) {
				if (b->mline[j] > 0)
					dva_err_set(e,
					            "%s:%ld: mode %zu (starting here) has no value "
					            "at node %ld",
					            b->path, b->mline[j], j + 1, b->nodes[i].label);
				else
					dva_err_set(e, "%s: mode %zu has no value at node %ld",
					            b->path, j + 1, b->nodes[i].label);
				free(idx);
				return NULL;
			}
		}
	dva_model *m = dva_model_new(nn, b->nm, e);
	if (!m) {
		free(idx);
		return NULL;
	}
	int assumed = 0;
	for (size_t k = 0; k < nn; k++)
		m->nodes[k] = b->nodes[idx[k]];
	for (size_t j = 0; j < b->nm; j++) {
		m->freq[j] = b->freq[j];
		m->zeta[j] = b->zeta[j];
		if (isnan(b->mass[j]) || b->mass[j] == 0) {
			m->mass[j] = o && o->mass_unit > 0 ? o->mass_unit : 1.0;
			assumed = 1;
		} else {
			m->mass[j] = b->mass[j];
		}
		for (size_t k = 0; k < nn; k++)
			m->phi[k * b->nm + j] = b->shape[j][idx[k]];
	}
	m->dof = dof;
	m->mass_assumed = assumed;
	/* the residual, over the kept nodes (a node subset keeps its sub-matrix) */
	if (b->nr) {
		size_t *at = malloc(b->nr * sizeof *at), nr = 0;
		m->resid_node = calloc(b->nr, sizeof *m->resid_node);
		m->resid = calloc(b->nr * b->nr, sizeof *m->resid);
		if (!at || !m->resid_node || !m->resid) {
			free(at);
			dva_err_set(e, "out of memory");
			goto fail;
		}
		for (size_t a = 0; a < b->nr; a++) {
			size_t k;
			for (k = 0; k < nn; k++)
				if (m->nodes[k].label == b->rlab[a])
					break;
			if (k == nn) {
				if (dva_mb_find(b, b->rlab[a]) < 0) {
					free(at);
					dva_err_set(e,
					            "%s: residual node %ld is not among the nodes",
					            b->path, b->rlab[a]);
					goto fail;
				}
				continue; /* left out by the node subset */
			}
			at[nr] = a;
			m->resid_node[nr++] = k;
		}
		for (size_t p = 0; p < nr; p++)
			for (size_t q = 0; q < nr; q++)
				m->resid[p * nr + q] = b->resid[at[p] * b->nr + at[q]];
		m->nr = nr;
		free(at);
		if (nr < b->nr)
			dva_io_warn(
			    o,
			    "%s: residual flexibility kept at %zu of its %zu nodes (node subset)",
			    b->path, nr, b->nr);
	}
	free(idx);
	idx = NULL;
	if (dva_model_finish(m, e)) {
		dva_err_prefix(e, "%s", b->path);
		goto fail;
	}
	dva_io_warn_zero_dof(o, b->path, m, b->dofs_seen ? b->dofsq : NULL);
	if (b->nrigid)
		dva_io_warn(o,
		            "%s: %zu rigid-body mode%s (|f| < %g Hz) kept at 0 Hz (receptance "
		            "phi phi / (-w^2 M))",
		            b->path, b->nrigid, b->nrigid == 1 ? "" : "s",
		            o ? o->rigid_hz : DVA_RIGID_HZ);
	if (assumed)
		dva_io_warn(
		    o,
		    "%s: modal masses missing or zero: shapes taken as mass-normalised (M = 1%s)",
		    b->path, o && o->mass_unit != 1 ? " tonne" : "");
	if (b->nr && b->nm < (size_t)b->seen)
		dva_io_warn(o,
		            "%s: the residual flexibility was computed with all %ld modes of the "
		            "file; the %ld left out are not added back to it",
		            b->path, b->seen, b->seen - (long)b->nm);
	return m;
fail:
	free(idx);
	dva_model_free(m);
	return NULL;
}
