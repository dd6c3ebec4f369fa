/* Signals from CSV: columns with a header line, picked by number (from 1) or
 * by name; the sampling rate from a time column (t, time, time_s) or given.
 * Dispatch of dva_io_load_signal to the other signal formats lives here too. */
#include "iofmt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

void dva_signal_opts_init(dva_signal_opts *o)
{
	memset(o, 0, sizeof *o);
}

static int is_time_name(const char *s)
{
	return !strcasecmp(s, "t") || !strcasecmp(s, "time") || !strcasecmp(s, "time_s") || !strcasecmp(s, "t_s");
}

#define MAXC 256

static dva_signal *load_csv(const char *path, const dva_signal_opts *o, dva_err *e)
{
	dva_lines L;
	if (dva_lines_open(&L, path, NULL, e))
		return NULL;
	char *w[MAXC];
	size_t col[MAXC];
	char names[MAXC][64];
	size_t ncol = 0, nrow = 0, cap = 0;
	int have_header = 0, tcol = -1, sel[DVA_MAX_AXES], nsel = 0;
	double *data = NULL; /* rows x ncol */
	dva_signal *s = NULL;
	int r;
	while ((r = dva_lines_next(&L, e)) == 1) {
		char *p = L.buf + strspn(L.buf, " \t");
		if (!*p || *p == '#')
			continue;
		int comma = strchr(L.buf, ',') != NULL;
		size_t nw = dva_split(L.buf, comma, w, col, MAXC);
		if (!ncol) {
			ncol = nw;
			double v;
			have_header = dva_parse_field(w[0], strlen(w[0]), &v) != 0;
			for (size_t k = 0; k < ncol; k++) {
				const char *nm = w[k];
				size_t n = strlen(nm);
				if (have_header && n >= 2 && nm[0] == '"' && nm[n - 1] == '"') {
					nm++;
					n -= 2;
				}
				if (have_header)
					snprintf(names[k], sizeof names[k], "%.*s", (int)n, nm);
				else
					snprintf(names[k], sizeof names[k], "%zu", k + 1);
				if (have_header && tcol < 0 && is_time_name(names[k]))
					tcol = (int)k;
			}
			/* the selection */
			for (int c = 0; c < DVA_MAX_AXES && o->columns[c]; c++) {
				const char *want = o->columns[c];
				long num;
				int found = -1;
				if (!dva_parse_long(want, strlen(want), &num)) {
					if (num < 1 || (size_t)num > ncol) {
						dva_err_set(e, "%s:%ld: column %ld: the file has %zu columns", path, L.line, num, ncol);
						goto out;
					}
					found = (int)num - 1;
				} else {
					for (size_t k = 0; k < ncol; k++)
						if (!strcasecmp(names[k], want))
							found = (int)k;
					if (found < 0) {
						dva_err_set(e, "%s:%ld: no column named '%s'", path, L.line, want);
						goto out;
					}
				}
				sel[nsel++] = found;
			}
			if (!nsel)
				for (size_t k = 0; k < ncol && nsel < DVA_MAX_AXES; k++)
					if ((int)k != tcol)
						sel[nsel++] = (int)k;
			if (!nsel) {
				dva_err_set(e, "%s:%ld: no data columns (only a time column)", path, L.line);
				goto out;
			}
			if (have_header)
				continue;
		}
		if (nw != ncol) {
			dva_lerr(e, &L, nw > ncol ? col[ncol] + 1 : L.len + 1, "expected %zu columns, found %zu", ncol, nw);
			goto out;
		}
		if (nrow == cap) {
			cap = cap ? 2 * cap : 1024;
			double *t = realloc(data, cap * ncol * sizeof *t);
			if (!t) {
				dva_err_set(e, "out of memory");
				goto out;
			}
			data = t;
		}
		for (size_t k = 0; k < ncol; k++)
			if (dva_parse_field(w[k], strlen(w[k]), &data[nrow * ncol + k])) {
				dva_lerr(e, &L, col[k] + 1, "expected a number, found '%s'", w[k]);
				goto out;
			}
		nrow++;
	}
	if (r < 0)
		goto out;
	if (!nrow) {
		dva_err_set(e, "%s:%ld: no samples", path, L.line ? L.line : 1);
		goto out;
	}
	double rate = o->rate;
	if (!(rate > 0)) {
		if (tcol < 0) {
			dva_err_set(e, "%s: no time column (t, time, time_s) and no rate given", path);
			goto out;
		}
		if (nrow < 2) {
			dva_err_set(e, "%s: one sample cannot give a rate", path);
			goto out;
		}
		double t0 = data[tcol], t1 = data[(nrow - 1) * ncol + tcol];
		double dt = (t1 - t0) / (double)(nrow - 1);
		if (!(dt > 0)) {
			dva_err_set(e, "%s: the time column does not increase", path);
			goto out;
		}
		/* uniform sampling is required; allow the rounding of printed times */
		for (size_t i = 1; i < nrow; i++) {
			double d = data[i * ncol + tcol] - data[(i - 1) * ncol + tcol];
			if (fabs(d - dt) > 1e-3 * dt) {
				dva_err_set(e, "%s: time step %zu is %g s, not the mean %g s: the signal must be uniformly sampled",
				            path, i, d, dt);
				goto out;
			}
		}
		rate = 1 / dt;
	}
	s = dva_signal_new(nrow, (size_t)nsel, rate, e);
	if (!s)
		goto out;
	for (int a = 0; a < nsel; a++) {
		for (size_t i = 0; i < nrow; i++)
			s->data[(size_t)a * nrow + i] = data[i * ncol + (size_t)sel[a]];
		snprintf(s->name[a], sizeof s->name[a], "%s", names[sel[a]]);
		char ax = o->axis[a];
		if (!ax)
			ax = nsel == 3 ? "xyz"[a] : 'z';
		s->axis[a] = ax;
	}
	s->at_output = o->at_output;
	snprintf(s->source, sizeof s->source, "%s", path);
out:
	dva_lines_close(&L);
	free(data);
	return s;
}

dva_signal *dva_io_load_signal(const char *path, const dva_signal_opts *o, dva_err *e)
{
	dva_signal_opts def;
	if (!o) {
		dva_signal_opts_init(&def);
		o = &def;
	}
	const char *f = o->format;
	const char *dot = strrchr(path, '.');
	if (!f && dot && (!strcasecmp(dot, ".csv") || !strcasecmp(dot, ".txt") || !strcasecmp(dot, ".dat")))
		f = "csv";
	if (!f || !strcasecmp(f, "csv"))
		return load_csv(path, o, e);
	/* other signal formats (universal file 58, WAV) hook in here */
	dva_err_set(e, "%s: signal format '%s' is not known here (csv)", path, f);
	return NULL;
}
