/* catalogue FILE.csv: the parts an absorber can be built from (catalogue.h).
 * A header names the columns: m (or mass, mass_kg), k (stiffness,
 * k_n_per_m), c (damping, c_ns_per_m), other columns (a part name, a price)
 * ignored; below it one value per cell, a column may end before the others
 * (an empty cell). Comma, semicolon or tab separated; lines starting with #
 * are comments. Every error names FILE:LINE:COL. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "io.h"
#include "iofmt.h"

#define MAXCOL 32

static int column_of(const char *name)
{
	static const char *const names[3][3] = {{"m", "mass", "mass_kg"},
	                                        {"k", "stiffness", "k_n_per_m"},
	                                        {"c", "damping", "c_ns_per_m"}};
	for (int q = 0; q < 3; q++)
		for (int i = 0; i < 3; i++)
			if (!strcasecmp(name, names[q][i]))
				return q;
	return -1;
}

int dva_io_load_catalogue(const char *path, dva_catalogue *out, dva_err *e)
{
	dva_lines L;
	if (dva_lines_open(&L, path, NULL, e))
		return -1;
	dva_catalogue *c = calloc(1, sizeof *c);
	if (!c) {
		dva_lines_close(&L);
		return dva_err_set(e, "out of memory");
	}
	int role[MAXCOL];
	size_t ncol = 0;
	char sep = 0;
	int rc;
	static const char *const qname[3] = {"mass", "stiffness", "damping"};
	while ((rc = dva_lines_next(&L, e)) == 1) {
		char *ln = L.buf;
		while (*ln == ' ' || *ln == '\t')
			ln++;
		if (*ln == '#' || !*ln)
			continue;
		if (!ncol)
			sep = strchr(ln, ',')    ? ','
			      : strchr(ln, ';')  ? ';'
			      : strchr(ln, '\t') ? '\t'
			                         : ',';
		/* the fields, with their columns (1-based) */
		char *w[MAXCOL + 1];
		size_t at[MAXCOL + 1], nf = 0;
		char *p = ln;
		for (;;) {
			if (nf == MAXCOL) {
				dva_lerr(e, &L, (size_t)(p - L.buf) + 1, "more than %d columns",
				         MAXCOL);
				goto fail;
			}
			while (*p == ' ' || *p == '\t')
				p++;
			w[nf] = p, at[nf] = (size_t)(p - L.buf) + 1, nf++;
			char *q = strchr(p, sep), *end = q ? q : p + strlen(p);
			while (end > p && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r'))
				end--;
			*end = 0;
			if (!q)
				break;
			p = q + 1;
		}
		if (!ncol) {
			int seen[3] = {0, 0, 0};
			for (size_t i = 0; i < nf; i++) {
				role[i] = column_of(w[i]);
				if (role[i] >= 0 && seen[role[i]]++) {
					dva_lerr(e, &L, at[i], "a second %s column ('%s')",
					         qname[role[i]], w[i]);
					goto fail;
				}
				char *end;
				strtod(w[i], &end);
				if (end != w[i] && !*end) {
					dva_lerr(e, &L, at[i],
					         "a header naming the columns first (m, k and c), "
					         "not the "
					         "number '%s'",
					         w[i]);
					goto fail;
				}
			}
			if (!seen[DVA_CAT_M] || !seen[DVA_CAT_K]) {
				dva_lerr(e, &L, 1,
				         "the header names no %s column (m, k, c: mass in kg, "
				         "stiffness in N/m, damping in N s/m)",
				         !seen[DVA_CAT_M] ? "mass (m)" : "stiffness (k)");
				goto fail;
			}
			ncol = nf;
			continue;
		}
		if (nf > ncol) {
			dva_lerr(e, &L, at[ncol], "more fields (%zu) than the header's %zu columns",
			         nf, ncol);
			goto fail;
		}
		for (size_t i = 0; i < nf; i++) {
			if (role[i] < 0 || !*w[i])
				continue;
			int q = role[i];
			char *end;
			double v = strtod(w[i], &end);
			if (end == w[i] || *end) {
				dva_lerr(e, &L, at[i], "%s '%s' is not a number", qname[q], w[i]);
				goto fail;
			}
			if (!(v > 0) || !isfinite(v)) {
				if (!(q == DVA_CAT_C && v == 0)) {
					dva_lerr(e, &L, at[i], "%s %s is not %s", qname[q], w[i],
					         q == DVA_CAT_C ? "zero or positive" : "positive");
					goto fail;
				}
			}
			if (c->n[q] == DVA_CAT_MAX) {
				dva_lerr(e, &L, at[i], "more than %d %s values", DVA_CAT_MAX,
				         qname[q]);
				goto fail;
			}
			c->v[q][c->n[q]] = v, c->line[q][c->n[q]] = L.line, c->n[q]++;
		}
	}
	if (rc < 0)
		goto fail;
	if (!ncol) {
		dva_err_set(e, "%s: no header (m, k and c columns) and no values", path);
		goto fail;
	}
	if (!c->n[DVA_CAT_M] || !c->n[DVA_CAT_K]) {
		dva_err_set(e, "%s: no %s values", path, !c->n[DVA_CAT_M] ? "mass" : "stiffness");
		goto fail;
	}
	dva_lines_close(&L);
	dva_catalogue_sort(c);
	snprintf(c->path, sizeof c->path, "%s", path);
	*out = *c;
	free(c);
	return 0;
fail:
	dva_lines_close(&L);
	free(c);
	return -1;
}
