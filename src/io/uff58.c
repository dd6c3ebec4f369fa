/* Universal-file dataset 58 (function at nodal DOF): time series, spectra and
 * FRFs in ASCII or binary (58b), every record-12 precision and spacing, with
 * ordinates converted to SI; and the time series as a dva_signal. */
#include "uff-int.h"

#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct fn_acc {
	dva_uff_fnset *out;
	size_t cap;
	uff_units u;
	void (*note)(void *, const char *);
	void *note_data;
	long skip_num[32], skip_cnt[32];
	int nskip;
} fn_acc;

static int read_axis(uff_cur *c, int rec, int *type, int ex[3], char *label, char *units,
                     dva_err *e)
{
	char what[64];
	snprintf(what, sizeof what, "the axis record %d of dataset 58", rec);
	if (uff_need(c, what, e))
		return -1;
	if (uff_is_delim(c))
		return uff_fail(c, e, "expected %s, found the end of the dataset", what);
	long v[4];
	if (uff_col_int(c, 0, 10, &v[0], e) || uff_col_int(c, 10, 5, &v[1], e) ||
	    uff_col_int(c, 15, 5, &v[2], e) || uff_col_int(c, 20, 5, &v[3], e))
		return -1;
	*type = (int)v[0];
	for (int i = 0; i < 3; i++) {
		if (v[i + 1] < -10 || v[i + 1] > 10)
			return uff_fail(c, e, "expected a unit exponent of -10..10, found %ld",
			                v[i + 1]);
		ex[i] = (int)v[i + 1];
	}
	if (label)
		uff_col_text(c, 26, 20, label, 21);
	if (units)
		uff_col_text(c, 47, 20, units, 21);
	return 0;
}

static double unit_factor(const uff_units *u, const int ex[3])
{
	return pow(u->length, ex[0]) * pow(u->force, ex[1]) * pow(u->temp, ex[2]);
}

static double get_f32(const unsigned char *p, int big)
{
	uint32_t w = big ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]
	                 : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
	float f;
	memcpy(&f, &w, 4);
	return f;
}

static double get_f64(const unsigned char *p, int big)
{
	uint64_t w = 0;
	for (int i = 0; i < 8; i++)
		w |= (uint64_t)p[big ? 7 - i : i] << (8 * i);
	double d;
	memcpy(&d, &w, 8);
	return d;
}

/* The number of averages an ID line (records 1-5) gives, as test software
 * writes it into the free text: a number next to "averag..." or "avg"
 * ("averaging-10", "Averages: 20", "20 avg", "navg=8"); 0 when none does. */
static long id_averages(const char *t)
{
	char low[81];
	size_t n = 0;
	for (; t[n] && n < sizeof low - 1; n++)
		low[n] = (char)tolower((unsigned char)t[n]);
	low[n] = 0;
	const char *keys[] = {"averag", "avg"};
	for (size_t q = 0; q < 2; q++) {
		const char *h = strstr(low, keys[q]);
		if (!h)
			continue;
		const char *p = h + strlen(keys[q]);
		while (*p && isalpha((unsigned char)*p))
			p++;
		while (*p && strchr(" _-=:#", *p))
			p++;
		if (isdigit((unsigned char)*p))
			return strtol(p, NULL, 10);
		p = h; /* "20 averages" */
		while (p > low && strchr(" _-", p[-1]))
			p--;
		const char *d = p;
		while (d > low && isdigit((unsigned char)d[-1]))
			d--;
		if (d < p)
			return strtol(d, NULL, 10);
	}
	return 0;
}

/* Reads one 58 or 58b after its number line. */
static int read_58(fn_acc *a, uff_cur *c, int binary, const long bh[4], dva_err *e)
{
	dva_uff_fn fn;
	memset(&fn, 0, sizeof fn);
	fn.line = c->line - 1;
	double *data = NULL;
	if (binary) {
		if (bh[0] != 1 && bh[0] != 2)
			return uff_fail(c, e,
			                "expected byte order 1 (little endian) or 2 (big endian) "
			                "in the 58b header, found %ld",
			                bh[0]);
		if (bh[1] != 2)
			return uff_fail(
			    c, e,
			    "expected number format 2 (IEEE 754) in the 58b header, found %ld",
			    bh[1]);
		if (bh[2] != 11)
			return uff_fail(
			    c, e, "expected 11 ASCII lines in the 58b header, found %ld", bh[2]);
	}
	for (int i = 0; i < 5; i++) {
		if (uff_need(c, "an ID line (dataset 58 records 1-5)", e))
			return -1;
		if (uff_is_delim(c))
			return uff_fail(c, e,
			                "expected an ID line (dataset 58 records 1-5), found the "
			                "end of the dataset");
		char idl[81];
		uff_col_text(c, 0, 80, idl, sizeof idl);
		if (i == 0)
			snprintf(fn.id1, sizeof fn.id1, "%s", idl);
		if (!fn.averages)
			fn.averages = id_averages(idl);
	}
	if (uff_need(c, "the function identification (dataset 58 record 6)", e))
		return -1;
	long v6[6];
	if (uff_col_int(c, 0, 5, &v6[0], e) || uff_col_int(c, 41, 10, &v6[1], e) ||
	    uff_col_int(c, 51, 4, &v6[2], e) || uff_col_int(c, 66, 10, &v6[3], e) ||
	    uff_col_int(c, 76, 4, &v6[4], e))
		return -1;
	fn.type = (int)v6[0];
	fn.rnode = v6[1];
	fn.rdir = v6[2];
	fn.refnode = v6[3];
	fn.refdir = v6[4];
	/* the function ID only selects (load frf id N): a file without one reads */
	dva_err ie;
	fn.id = uff_col_int(c, 5, 10, &v6[5], &ie) ? 0 : v6[5];
	if (uff_need(c, "the data form (dataset 58 record 7)", e))
		return -1;
	double r7[6];
	int n7 = uff_line_reals(c, r7, 6, e);
	if (n7 < 0)
		return -1;
	if (n7 < 5)
		return uff_fail(c, e,
		                "expected ordinate type, points, spacing, minimum and increment "
		                "(record 7), found %d fields",
		                n7);
	if (r7[0] != 2 && r7[0] != 4 && r7[0] != 5 && r7[0] != 6)
		return uff_fail(
		    c, e, "expected ordinate data type 2, 4 (real) or 5, 6 (complex), found %g",
		    r7[0]);
	fn.ord_type = (int)r7[0];
	if (!(r7[1] >= 1) || r7[1] > 1e12 || r7[1] != floor(r7[1]))
		return uff_fail(c, e, "expected a number of data points >= 1, found %g", r7[1]);
	if (r7[2] != 0 && r7[2] != 1)
		return uff_fail(c, e, "expected abscissa spacing 0 (uneven) or 1 (even), found %g",
		                r7[2]);
	fn.n = (size_t)r7[1];
	fn.even = r7[2] == 1;
	fn.xmin = r7[3];
	fn.dx = r7[4];
	fn.is_complex = fn.ord_type >= 5;
	if (fn.even && !(fn.dx > 0))
		return uff_fail(c, e,
		                "expected a positive abscissa increment for even spacing, found %g",
		                fn.dx);
	int ex[3], exy[3], exd[3], exz[3], tz;
	if (read_axis(c, 8, &fn.xtype, ex, NULL, NULL, e) ||
	    read_axis(c, 9, &fn.ytype, exy, fn.ylabel, fn.yunits, e) ||
	    read_axis(c, 10, &fn.dtype, exd, NULL, NULL, e) ||
	    read_axis(c, 11, &tz, exz, NULL, NULL, e))
		return -1;
	size_t per = (size_t)(fn.is_complex ? 2 : 1) + (fn.even ? 0 : 1);
	size_t total = fn.n * per;
	int dbl = fn.ord_type == 4 || fn.ord_type == 6;
	if (binary) {
		/* an uneven abscissa is single precision (as the E13.5 of the ASCII
		 * form) unless the byte count says it has the ordinate's precision */
		size_t sz = dbl ? 8 : 4, ny = per - (fn.even ? 0 : 1);
		size_t xsz = fn.even ? 0 : (dbl && (size_t)bh[3] == fn.n * 8 * per) ? 8 : 4;
		size_t need = fn.n * (xsz + ny * sz);
		if ((size_t)bh[3] < need)
			return uff_fail(
			    c, e,
			    "expected %zu bytes of data for %zu points (58b), the header gives %ld",
			    need, fn.n, bh[3]);
		if ((size_t)(c->end - c->p) < (size_t)bh[3])
			return uff_fail(c, e,
			                "expected %ld bytes of binary data, found %zu before the "
			                "end of the file",
			                bh[3], (size_t)(c->end - c->p));
		data = malloc(total * sizeof *data);
		if (!data)
			return dva_err_set(e, "out of memory");
		const unsigned char *p = (const unsigned char *)c->p;
		int big = bh[0] == 2;
		for (size_t i = 0, k = 0; i < fn.n; i++) {
			if (xsz) {
				data[k++] = xsz == 8 ? get_f64(p, big) : get_f32(p, big);
				p += xsz;
			}
			for (size_t j = 0; j < ny; j++, k++, p += sz)
				data[k] = dbl ? get_f64(p, big) : get_f32(p, big);
		}
		for (size_t k = 0; k < total; k++)
			if (!isfinite(data[k])) {
				double bad = data[k];
				free(data);
				return uff_fail(c, e,
				                "expected finite numbers in the binary data, found "
				                "%g at value %zu",
				                bad, k + 1);
			}
		for (const char *q = c->p; q < c->p + bh[3]; q++)
			if (*q == '\n')
				c->line++;
		c->p += bh[3];
		if (uff_end(c, "58b", e)) {
			free(data);
			return -1;
		}
	} else {
		/* values take at least two characters each: a larger count cannot be in the file */
		size_t room = (size_t)(c->end - c->p) / 2 + 8;
		if (total > room) {
			uff_cur t = *c;
			t.line++;
			return uff_fail(&t, e,
			                "expected %zu data points (record 7), the rest of the file "
			                "is too short for them",
			                fn.n);
		}
		data = malloc(total * sizeof *data);
		if (!data)
			return dva_err_set(e, "out of memory");
		size_t k = 0;
		while (k < total) {
			if (!uff_next(c)) {
				c->line++;
				uff_fail(c, e,
				         "expected %zu values (%zu points), found %zu before the "
				         "end of the file",
				         total, fn.n, k);
				goto fail;
			}
			if (uff_is_delim(c)) {
				uff_fail(c, e,
				         "expected %zu values (%zu points, record 7), found %zu "
				         "before the end of the dataset",
				         total, fn.n, k);
				goto fail;
			}
			size_t want = total - k;
			int got = uff_line_reals(c, data + k, want > 64 ? 64 : (int)want, e);
			if (got < 0)
				goto fail;
			k += (size_t)got;
		}
		if (uff_end(c, "58", e)) {
			char m[DVA_ERRLEN];
			snprintf(m, sizeof m, "%.400s (%zu points declared in record 7)",
			         e ? e->msg : "", fn.n);
			dva_err_set(e, "%s", m);
			goto fail;
		}
	}
	/* SI: divide by the units of 164 raised to the axis exponents */
	double fy = unit_factor(&a->u, exy) / unit_factor(&a->u, exd);
	double fx = unit_factor(&a->u, ex);
	if (!strcasecmp(fn.yunits, "g") && exy[0] == 0 && exy[1] == 0) {
		fy /= 9.80665;
		if (a->note) {
			char m[160];
			snprintf(m, sizeof m, "%s:%ld: ordinate in g converted to m/s^2", c->name,
			         fn.line);
			a->note(a->note_data, m);
		}
		snprintf(fn.yunits, sizeof fn.yunits, "m/s^2");
	}
	fn.y = malloc(fn.n * (fn.is_complex ? 2 : 1) * sizeof *fn.y);
	if (!fn.even)
		fn.x = malloc(fn.n * sizeof *fn.x);
	if (!fn.y || (!fn.even && !fn.x)) {
		dva_err_set(e, "out of memory");
		goto fail;
	}
	for (size_t i = 0; i < fn.n; i++) {
		const double *d = data + i * per;
		if (!fn.even) {
			fn.x[i] = d[0] / fx;
			d++;
		}
		if (fn.is_complex) {
			fn.y[2 * i] = d[0] / fy;
			fn.y[2 * i + 1] = d[1] / fy;
		} else
			fn.y[i] = d[0] / fy;
	}
	fn.xmin /= fx;
	fn.dx /= fx;
	free(data);
	if (dva_grow((void **)&a->out->fn, &a->cap, a->out->n + 1, sizeof *a->out->fn, e)) {
		free(fn.x);
		free(fn.y);
		return -1;
	}
	a->out->fn[a->out->n++] = fn;
	return 0;
fail:
	free(data);
	free(fn.x);
	free(fn.y);
	return -1;
}

void dva_uff_fnset_free(dva_uff_fnset *s)
{
	if (!s)
		return;
	for (size_t i = 0; i < s->n; i++) {
		free(s->fn[i].x);
		free(s->fn[i].y);
	}
	free(s->fn);
	s->fn = NULL;
	s->n = 0;
}

/* One dataset of a function file: 58 and 164 are read, the others counted and skipped. */
static int fn_dataset(void *data, uff_cur *c, long num, int binary, const long bh[4], dva_err *e)
{
	fn_acc *a = data;
	if (num == 58)
		return read_58(a, c, binary, bh, e);
	if (num == 164 && !binary)
		return uff_read_164(c, &a->u, e);
	int i;
	for (i = 0; i < a->nskip && a->skip_num[i] != num; i++)
		;
	if (i < 32) {
		if (i == a->nskip)
			a->skip_num[a->nskip++] = num, a->skip_cnt[i] = 0;
		a->skip_cnt[i]++;
	}
	return uff_skip(c, num, binary, bh, e);
}

int dva_uff_parse_functions(const char *buf, size_t len, const char *name, dva_uff_fnset *out,
                            void (*note)(void *, const char *), void *note_data, dva_err *e)
{
	fn_acc a;
	memset(&a, 0, sizeof a);
	out->n = 0;
	out->fn = NULL;
	a.out = out;
	a.note = note;
	a.note_data = note_data;
	uff_units_init(&a.u);
	if (uff_each_dataset(buf, len, name, fn_dataset, &a, e)) {
		dva_uff_fnset_free(out);
		return -1;
	}
	if (note)
		for (int i = 0; i < a.nskip; i++) {
			char m[DVA_ERRLEN];
			snprintf(m, sizeof m,
			         "%s: dataset %ld skipped (%ld time%s: not a function)", name,
			         a.skip_num[i], a.skip_cnt[i], a.skip_cnt[i] == 1 ? "" : "s");
			note(note_data, m);
		}
	return 0;
}

int dva_uff_load_functions(const char *path, dva_uff_fnset *out, void (*note)(void *, const char *),
                           void *note_data, dva_err *e)
{
	uff_file f;
	out->n = 0;
	out->fn = NULL;
	if (uff_map(path, &f, e))
		return -1;
	int rc = dva_uff_parse_functions(f.buf, f.len, path, out, note, note_data, e);
	uff_unmap(&f);
	return rc;
}

static int is_time(const dva_uff_fn *f)
{
	return !f->is_complex && (f->type == 1 || (f->type == 0 && f->xtype == 17));
}

/* The sample interval of a time series; uneven abscissae must still be uniform. */
static int time_step(const char *path, const dva_uff_fn *f, double *dt, dva_err *e)
{
	if (f->even) {
		*dt = f->dx;
		return 0;
	}
	if (f->n < 2)
		return dva_err_set(e, "%s:%ld: a time series needs at least 2 points", path,
		                   f->line);
	double d = (f->x[f->n - 1] - f->x[0]) / (double)(f->n - 1);
	for (size_t i = 1; i < f->n; i++)
		if (!(fabs(f->x[i] - f->x[i - 1] - d) <= 1e-6 * fabs(d) + 1e-12))
			return dva_err_set(e,
			                   "%s:%ld: time samples are not evenly spaced (at point "
			                   "%zu): resample first",
			                   path, f->line, i + 1);
	if (!(d > 0))
		return dva_err_set(e, "%s:%ld: time must increase", path, f->line);
	*dt = d;
	return 0;
}

dva_signal *dva_uff_load_signal(const char *path, const dva_signal_opts *o, dva_err *e)
{
	dva_signal_opts def;
	if (!o) {
		memset(&def, 0, sizeof def);
		o = &def;
	}
	dva_uff_fnset fs;
	if (dva_uff_load_functions(path, &fs, NULL, NULL, e))
		return NULL;
	dva_signal *s = NULL;
	size_t idx[DVA_MAX_AXES], nsel = 0, nt = 0;
	size_t *tix = malloc((fs.n ? fs.n : 1) * sizeof *tix);
	if (!tix) {
		dva_err_set(e, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < fs.n; i++)
		if (is_time(&fs.fn[i]))
			tix[nt++] = i;
	if (nt == 0) {
		dva_err_set(e, "%s: no time series (dataset 58 of function type 1)", path);
		goto done;
	}
	if (o->columns[0]) {
		for (int k = 0; k < DVA_MAX_AXES && o->columns[k]; k++) {
			const char *col = o->columns[k];
			char *end;
			long num = strtol(col, &end, 10);
			size_t pick = (size_t)-1;
			if (*col && !*end) {
				if (num < 1 || (size_t)num > nt) {
					dva_err_set(e,
					            "%s: channel %ld: the file has %zu time series",
					            path, num, nt);
					goto done;
				}
				pick = tix[num - 1];
			} else
				for (size_t i = 0; i < nt; i++) {
					const dva_uff_fn *f = &fs.fn[tix[i]];
					if (!strcasecmp(f->id1, col) ||
					    !strcasecmp(f->ylabel, col)) {
						pick = tix[i];
						break;
					}
				}
			if (pick == (size_t)-1) {
				dva_err_set(
				    e,
				    "%s: no time series named '%s' (ID line 1 or ordinate label)",
				    path, col);
				goto done;
			}
			idx[nsel++] = pick;
		}
	} else {
		if (nt > DVA_MAX_AXES) {
			dva_err_set(e, "%s: %zu time series: choose at most %d with columns", path,
			            nt, DVA_MAX_AXES);
			goto done;
		}
		for (size_t i = 0; i < nt; i++)
			idx[nsel++] = tix[i];
	}
	const dva_uff_fn *f0 = &fs.fn[idx[0]];
	double dt0;
	if (time_step(path, f0, &dt0, e))
		goto done;
	for (size_t k = 1; k < nsel; k++) {
		const dva_uff_fn *f = &fs.fn[idx[k]];
		double dt;
		if (time_step(path, f, &dt, e))
			goto done;
		if (f->n != f0->n || fabs(dt - dt0) > 1e-9 * dt0) {
			dva_err_set(e,
			            "%s:%ld: channel %zu has %zu samples at %g s, channel 1 %zu at "
			            "%g s: they must match",
			            path, f->line, k + 1, f->n, dt, f0->n, dt0);
			goto done;
		}
	}
	s = dva_signal_new(f0->n, nsel, 1 / dt0, e);
	if (!s)
		goto done;
	for (size_t k = 0; k < nsel; k++) {
		const dva_uff_fn *f = &fs.fn[idx[k]];
		memcpy(s->data + k * s->n, f->y, f->n * sizeof *f->y);
		char ax = o->axis[k];
		if (!ax) {
			long d = f->rdir < 0 ? -f->rdir : f->rdir;
			ax = d >= 1 && d <= 3 ? (char)('x' + d - 1)
			     : nsel == 1      ? 'z'
			     : nsel == 3      ? (char)('x' + k)
			                      : 0;
		}
		if (ax != 'x' && ax != 'y' && ax != 'z') {
			dva_err_set(
			    e,
			    "%s:%ld: cannot tell the axis of channel %zu: give it (axis x, y or z)",
			    path, f->line, k + 1);
			dva_signal_free(s);
			s = NULL;
			goto done;
		}
		s->axis[k] = ax;
		snprintf(s->name[k], sizeof s->name[k], "%.63s",
		         f->id1[0] && strcasecmp(f->id1, "NONE") ? f->id1 : f->ylabel);
	}
	s->at_output = o->at_output;
	snprintf(s->source, sizeof s->source, "%s", path);
done:
	free(tix);
	dva_uff_fnset_free(&fs);
	return s;
}
