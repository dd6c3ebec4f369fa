/* Nastran punch (.pch) eigenvectors: $EIGENVECTOR blocks headed by
 * "$EIGENVALUE = w^2  MODE = n", grid lines "GID G T1 T2 T3" and "-CONT-
 * R1 R2 R3" lines in 80-column records (18-column value fields, a sequence
 * number in columns 73-80). The punch file has no coordinates and no modal
 * masses: nodes sit at the origin unless a second file gives them, and
 * shapes are taken as mass-normalised (Nastran's default NORM=MASS).
 * Scalar and extra points (S, E) carry one value; complex eigenvectors
 * ($REAL-IMAGINARY or $MAGNITUDE-PHASE, "$EIGENVALUE = (re, im)") have four
 * lines a point and become normal modes through cmode.c; of several subcases
 * the first is read. */
#include "iofmt.h"

#include <complex.h>
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static int starts(const char *s, const char *key)
{
	return !strncasecmp(s, key, strlen(key));
}

/* Value of "KEY = number" inside a $ line. */
static int keyval(const char *line, const char *key, double *v)
{
	size_t k = strlen(key);
	for (const char *p = line; *p; p++)
		if (!strncasecmp(p, key, k)) {
			const char *q = p + k;
			while (*q == ' ')
				q++;
			if (*q != '=')
				continue;
			q++;
			while (*q == ' ')
				q++;
			size_t n = strcspn(q, " ");
			return dva_parse_field(q, n, v);
		}
	return -1;
}

/* Coordinates from a second file: "label x y z" rows (spaces or commas, '#' comments). */
static int read_coords(dva_mb *c, const char *path, const dva_load_opts *o, dva_err *e)
{
	dva_lines L;
	if (dva_lines_open(&L, path, o, e))
		return -1;
	int r, rc = -1;
	while ((r = dva_lines_next(&L, e)) == 1) {
		char *h = strchr(L.buf, '#');
		if (h)
			*h = 0;
		for (char *p = L.buf; *p; p++)
			if (*p == ',')
				*p = ' ';
		char *w[8];
		size_t col[8];
		size_t nw = dva_split(L.buf, 0, w, col, 8);
		if (!nw)
			continue;
		long lab;
		double x[3];
		if (nw != 4 || dva_parse_long(w[0], strlen(w[0]), &lab)) {
			dva_lerr(e, &L, col[0] + 1, "expected 'LABEL X Y Z'");
			goto out;
		}
		for (int k = 0; k < 3; k++)
			if (dva_parse_field(w[k + 1], strlen(w[k + 1]), &x[k])) {
				dva_lerr(e, &L, col[k + 1] + 1, "expected a coordinate, found '%s'",
				         w[k + 1]);
				goto out;
			}
		if (dva_mb_node(c, lab, x[0], x[1], x[2], e)) {
			dva_lerr(e, &L, col[0] + 1, "node %ld given twice", lab);
			goto out;
		}
	}
	if (r == 0)
		rc = 0;
out:
	dva_lines_close(&L);
	return rc;
}

/* The three 18-column fields from column 19 (1-based), within the first 72. */
static int fields(const dva_lines *L, double *v, dva_err *e)
{
	size_t len = L->len < 72 ? L->len : 72;
	for (int k = 0; k < 3; k++) {
		size_t p = 18 + 18 * (size_t)k;
		if (p + 18 > len)
			return dva_lerr(e, L, len + 1,
			                "truncated record: expected 3 values in columns 19-72");
		if (dva_parse_field(L->buf + p, 18, &v[k]))
			return dva_lerr(e, L, p + 1,
			                "expected a number in columns %zu-%zu, found '%.18s'",
			                p + 1, p + 18, L->buf + p);
	}
	return 0;
}

/* The point being read: its line and up to four value lines (real: the
 * translations, then the rotations; complex: real or magnitude parts of both,
 * then the imaginary or phase parts of both). */
typedef struct pch_pt {
	long id, line;
	char type;
	int nl;
	double v[4][3];
} pch_pt;

/* The mode being read (kept until its end, so that a complex mode can be
 * turned real as a whole). */
typedef struct pch_mode {
	int on, cplx;
	double lam, lami;
	long line, mode;
	size_t n, cap;
	long *id, *at;
	char *ty;
	double *val; /* one value per point, or (re, im) pairs */
	double srr, sii, sri;
	size_t ns; /* scalar and extra points */
} pch_mode;

typedef struct pch {
	dva_mb b, c;
	const char *path, *path2;
	const dva_load_opts *o;
	int di, cplx; /* 0 real, 1 real/imaginary, 2 magnitude/phase */
	int rot;      /* the dof is a rotation: R1-R3 instead of T1-T3 */
	pch_pt pt;
	pch_mode md;
	int nodes_made;
	size_t nscalar;
	long nskip_subcase;
	long subcase, keep_subcase;
	int have_keep;
} pch;

static int push_point(pch *P, dva_err *e)
{
	pch_pt *t = &P->pt;
	pch_mode *m = &P->md;
	if (!t->nl)
		return 0;
	int nl = t->nl;
	t->nl = 0;
	int g = t->type == 'G';
	/* a grid's second (and fourth) line holds its rotations R1-R3 */
	int rl = P->rot && g;
	if (rl && nl < (m->cplx ? 4 : 2))
		return dva_err_set(e,
		                   "%s:%ld: grid %ld has no rotation line (-CONT- R1 R2 R3) for "
		                   "dof %s",
		                   P->path, t->line, t->id, dva_dof_name(P->o->dof));
	double re, im = 0;
	if (!m->cplx) {
		re = g ? t->v[rl][P->di] : t->v[0][0];
	} else {
		if (nl < 3)
			return dva_err_set(
			    e,
			    "%s:%ld: complex eigenvector: point %ld has %d lines, expected "
			    "4 (real or magnitude parts, then imaginary or phase parts)",
			    P->path, t->line, t->id, nl);
		const double rad = M_PI / 180;
		for (int l = 0; l < 2; l++)
			for (int k = 0; k < 3; k++) {
				double a = t->v[l][k], bb = l + 2 < nl ? t->v[l + 2][k] : 0;
				if (m->cplx == 2) {
					double mg = a;
					a = mg * cos(bb * rad);
					bb = mg * sin(bb * rad);
				}
				t->v[l][k] = a;
				if (l + 2 < 4)
					t->v[l + 2][k] = bb;
				if (g || (l == 0 && k == 0)) {
					m->srr += a * a;
					m->sii += bb * bb;
					m->sri += a * bb;
				}
			}
		int c0 = g ? P->di : 0;
		re = t->v[rl][c0];
		im = t->v[2 + rl][c0];
	}
	if (g) {
		/* every translation (or rotation, for a rotational dof), for the
		 * all-zero-DOF warning (dva_mb_dofs) */
		for (int k = 0; k < 3; k++)
			P->b.dofsq[k] += t->v[rl][k] * t->v[rl][k];
		P->b.dofs_seen = 1;
	} else
		m->ns++;
	if (m->n == m->cap) {
		size_t cap = m->cap ? 2 * m->cap : 256;
		long *id = realloc(m->id, cap * sizeof *id);
		if (id)
			m->id = id;
		long *at = realloc(m->at, cap * sizeof *at);
		if (at)
			m->at = at;
		char *ty = realloc(m->ty, cap);
		if (ty)
			m->ty = ty;
		double *v = realloc(m->val, 2 * cap * sizeof *v);
		if (v)
			m->val = v;
		if (!id || !at || !ty || !v)
			return dva_err_set(e, "out of memory");
		m->cap = cap;
	}
	m->id[m->n] = t->id;
	m->at[m->n] = t->line;
	m->ty[m->n] = t->type;
	if (m->cplx) {
		m->val[2 * m->n] = re;
		m->val[2 * m->n + 1] = im;
	} else
		m->val[m->n] = re;
	m->n++;
	return 0;
}

/* The end of a mode: its frequency, the nodes (from the first mode kept),
 * its values. */
static int end_mode(pch *P, dva_err *e)
{
	if (push_point(P, e))
		return -1;
	pch_mode *m = &P->md;
	if (!m->on)
		return 0;
	m->on = 0;
	double f, zeta = 0, mass = NAN;
	dva_mb *b = &P->b;
	if (m->cplx) {
		char where[1100];
		snprintf(where, sizeof where, "%.1000s:%ld", P->path, m->line);
		if (!dva_cmode_real(P->o, where, m->lam + I * m->lami, 0, m->val, m->n, m->srr,
		                    m->sii, m->sri, &f, &zeta, &mass))
			return 0;
		mass = NAN; /* the punch has no modal A */
	} else
		f = copysign(sqrt(fabs(m->lam)), m->lam) / (2 * M_PI);
	b->line = m->line;
	/* a small negative w^2 is a rigid-body mode: dva_mb_mode maps it */
	int kept = dva_mb_mode(b, f, mass, zeta, e);
	if (kept <= 0)
		return kept;
	if (!P->nodes_made) {
		P->nodes_made = 1;
		P->nscalar = m->ns;
		for (size_t i = 0; i < m->n; i++) {
			long gid = m->id[i];
			long ci = dva_mb_find(&P->c, gid);
			if (P->path2 && ci < 0 && m->ty[i] == 'G')
				return dva_err_set(e, "%s:%ld:1: grid %ld has no coordinates in %s",
				                   P->path, m->at[i], gid, P->path2);
			const dva_node *n = ci >= 0 ? &P->c.nodes[ci] : NULL;
			/* coordinates were scaled by c's length unit already: add unscaled */
			double u = P->o->length_unit;
			if (dva_mb_node(b, gid, n ? n->x / u : 0, n ? n->y / u : 0,
			                n ? n->z / u : 0, e))
				return dva_err_set(e,
				                   "%s:%ld:1: grid %ld appears twice in mode %ld",
				                   P->path, m->at[i], gid, m->mode);
		}
	}
	for (size_t i = 0; i < m->n; i++) {
		int rv = dva_mb_value(b, m->id[i], m->val[i], 0, e);
		if (rv == -2)
			return dva_err_set(e, "%s:%ld:1: grid %ld is not in the first mode",
			                   P->path, m->at[i], m->id[i]);
		if (rv == -3)
			return dva_err_set(e, "%s:%ld:1: grid %ld appears twice in mode %ld",
			                   P->path, m->at[i], m->id[i], m->mode);
		if (rv < 0)
			return -1;
	}
	return 0;
}

/* "$EIGENVALUE = (re, im)": the complex root of a complex eigenvector. */
static int complex_pair(const char *line, double *re, double *im)
{
	const char *p = strchr(line, '(');
	const char *q = p ? strchr(p, ',') : NULL;
	const char *r = q ? strchr(q, ')') : NULL;
	if (!r)
		return -1;
	return dva_parse_field(p + 1, (size_t)(q - p - 1), re) ||
	       dva_parse_field(q + 1, (size_t)(r - q - 1), im);
}

dva_model *dva_pch_load(const char *path, const char *path2, const dva_load_opts *o, dva_err *e)
{
	pch P;
	memset(&P, 0, sizeof P);
	P.path = path;
	P.path2 = path2;
	P.o = o;
	dva_mb_init(&P.b, path, o);
	dva_load_opts co = *o;
	dva_mb_init(&P.c, path2 ? path2 : path, &co);
	dva_model *m = NULL;
	dva_lines L;
	memset(&L, 0, sizeof L);
	P.rot = dva_dof_rotation(o->dof);
	char d = P.rot ? (char)(o->dof - 'X' + 'x') : o->dof;
	P.di = d == 'x' ? 0 : d == 'y' ? 1 : 2;
	if (path2 && read_coords(&P.c, path2, o, e))
		goto out;
	if (dva_lines_open(&L, path, o, e))
		goto out;
	int r, any = 0, in_vec = 0, have_mode = 0;
	while ((r = dva_lines_next(&L, e)) == 1) {
		if (strspn(L.buf, " ") == L.len)
			continue;
		any = 1;
		if (L.buf[0] == '$') {
			if (push_point(&P, e))
				goto out;
			if (starts(L.buf, "$EIGENVECTOR")) {
				if (end_mode(&P, e))
					goto out;
				in_vec = 1;
				have_mode = 0;
				P.cplx = 0;
			} else if (starts(L.buf, "$REAL OUTPUT")) {
				P.cplx = 0;
			} else if (starts(L.buf, "$REAL-IMAGINARY")) {
				P.cplx = 1;
			} else if (starts(L.buf, "$MAGNITUDE-PHASE")) {
				P.cplx = 2;
			} else if (starts(L.buf, "$SUBCASE")) {
				double sc;
				if (keyval(L.buf, "ID", &sc) == 0 && sc == floor(sc) &&
				    fabs(sc) < 1e15)
					P.subcase = (long)sc;
			} else if (starts(L.buf, "$EIGENVALUE")) {
				if (end_mode(&P, e))
					goto out;
				double lam, lami = 0, mode;
				const char *eq = strchr(L.buf, '=');
				while (eq && *++eq == ' ')
					;
				int pair = eq && *eq == '(';
				if (pair ? complex_pair(L.buf, &lam, &lami)
				         : keyval(L.buf, "EIGENVALUE", &lam)) {
					dva_lerr(e, &L, 14,
					         pair ? "expected '$EIGENVALUE = (real, imaginary)'"
					              : "expected '$EIGENVALUE = number'");
					goto out;
				}
				/* a mode number is a positive integer that fits a long (fuzzing
				 * found 4e40) */
				if (keyval(L.buf, "MODE", &mode) || mode != floor(mode) ||
				    mode < 0 || mode > 1e15) {
					dva_lerr(e, &L, 0,
					         "expected 'MODE = n' (a whole number) on the "
					         "$EIGENVALUE line");
					goto out;
				}
				if (!pair) {
					double fs = copysign(sqrt(fabs(lam)), lam) / (2 * M_PI);
					if (fs < 0 && !(-fs < o->rigid_hz)) {
						dva_lerr(e, &L, 14,
						         "negative eigenvalue w^2 = %g (%g Hz) "
						         "beyond the "
						         "rigid-body threshold %g Hz (load model "
						         "... rigid HZ)",
						         lam, fs, o->rigid_hz);
						goto out;
					}
				}
				if (!in_vec) {
					/* an eigenvalue line outside an eigenvector block (other
					 * output) */
					have_mode = 0;
					continue;
				}
				if (!P.have_keep) {
					P.have_keep = 1;
					P.keep_subcase = P.subcase;
				}
				if (P.subcase != P.keep_subcase) {
					P.nskip_subcase++;
					have_mode = 0;
					continue;
				}
				if (pair != (P.cplx != 0)) {
					dva_lerr(
					    e, &L, 14,
					    pair ? "a complex eigenvalue in a $REAL OUTPUT block"
					         : "a real eigenvalue in a complex "
					           "($REAL-IMAGINARY or "
					           "$MAGNITUDE-PHASE) block");
					goto out;
				}
				pch_mode *md = &P.md;
				md->on = 1;
				md->cplx = P.cplx;
				md->lam = lam;
				md->lami = lami;
				md->line = L.line;
				md->mode = (long)mode;
				md->n = 0;
				md->srr = md->sii = md->sri = 0;
				md->ns = 0;
				have_mode = 1;
			} else if (starts(L.buf, "$DISPLACEMENT") || starts(L.buf, "$VELOCITY") ||
			           starts(L.buf, "$ACCELERATION") || starts(L.buf, "$SPCF") ||
			           starts(L.buf, "$OLOAD") || starts(L.buf, "$ELEMENT") ||
			           starts(L.buf, "$FORCE") || starts(L.buf, "$STRESS") ||
			           starts(L.buf, "$STRAIN")) {
				if (end_mode(&P, e))
					goto out;
				in_vec = 0;
				have_mode = 0;
			}
			continue;
		}
		if (!in_vec || !have_mode)
			continue; /* data of other result blocks */
		if (starts(L.buf, "-CONT-")) {
			int max = P.md.cplx ? 4 : P.pt.type == 'G' ? 2 : 1;
			if (!P.pt.nl) {
				dva_lerr(e, &L, 1, "a -CONT- line without a grid line before it");
				goto out;
			}
			if (P.pt.nl >= max && P.pt.type == 'G') {
				dva_lerr(e, &L, 1,
				         "a -CONT- line too many for point %ld (%d lines for %s)",
				         P.pt.id, max,
				         P.md.cplx ? "a complex point" : "a real grid");
				goto out;
			}
			if (P.pt.nl >= max)
				continue; /* scalar points: the rest of the line group is zero */
			if (fields(&L, P.pt.v[P.pt.nl], e))
				goto out;
			P.pt.nl++;
			continue;
		}
		if (push_point(&P, e))
			goto out;
		long gid;
		if (L.len < 18 || dva_parse_long(L.buf, 10, &gid)) {
			dva_lerr(e, &L, 1,
			         "expected a grid line (point ID in columns 1-10) or -CONT-");
			goto out;
		}
		char type = 0;
		for (size_t k = 10; k < 18; k++)
			if (L.buf[k] != ' ') {
				type = L.buf[k];
				break;
			}
		if (type != 'G' && type != 'S' && type != 'E') {
			dva_lerr(e, &L, 11,
			         "expected point type G (grid), S (scalar) or E (extra) in columns "
			         "11-18");
			goto out;
		}
		P.pt.id = gid;
		P.pt.type = type;
		P.pt.line = L.line;
		memset(P.pt.v, 0, sizeof P.pt.v);
		if (type == 'G') {
			if (fields(&L, P.pt.v[0], e))
				goto out;
		} else {
			/* scalar and extra points: one value, in the first field */
			size_t len = L.len < 72 ? L.len : 72;
			if (len < 36 || dva_parse_field(L.buf + 18, 18, &P.pt.v[0][0])) {
				dva_lerr(e, &L, 19,
				         "expected the value of point %ld in columns 19-36", gid);
				goto out;
			}
		}
		P.pt.nl = 1;
	}
	if (r < 0)
		goto out;
	if (end_mode(&P, e))
		goto out;
	if (!any) {
		dva_err_set(e, "%s:1: empty file (expected a Nastran punch file)", path);
		goto out;
	}
	if (!P.b.seen) {
		dva_err_set(
		    e, "%s:%ld: end of file without an $EIGENVECTOR block with $EIGENVALUE lines",
		    path, L.line);
		goto out;
	}
	m = dva_mb_finish(&P.b, o->dof, e);
	if (m && !path2)
		dva_io_assume(m, "nodes at the origin (a punch file has no coordinates)");
	if (m && P.nscalar)
		dva_io_assume(m, "scalar/extra points: their one value for the DOF");
	if (m && !path2)
		dva_io_warn(o,
		            "%s: a punch file has no coordinates: nodes placed at the origin (give "
		            "a second file 'LABEL X Y Z' for them)",
		            path);
	if (m && P.nscalar)
		dva_io_warn(
		    o, "%s: %zu scalar or extra point%s: one value each, taken for the chosen DOF",
		    path, P.nscalar, P.nscalar == 1 ? "" : "s");
	if (m && P.nskip_subcase)
		dva_io_warn(
		    o, "%s: eigenvectors of subcase %ld read; %ld mode%s of other subcases skipped",
		    path, P.keep_subcase, P.nskip_subcase, P.nskip_subcase == 1 ? "" : "s");
out:
	dva_lines_close(&L);
	dva_mb_free(&P.b);
	dva_mb_free(&P.c);
	free(P.md.id);
	free(P.md.at);
	free(P.md.ty);
	free(P.md.val);
	return m;
}

int dva_pch_write(FILE *f, const dva_model *m, dva_err *e)
{
	/* mass-normalised shapes (the punch has no modal mass), 80-column records */
	int di = m->dof == 'x' ? 0 : m->dof == 'y' ? 1 : 2;
	long seq = 1;
	for (size_t j = 0; j < m->nm; j++) {
		double w = 2 * M_PI * m->freq[j], s = 1 / sqrt(m->mass[j]);
		fprintf(f, "%-72s%8ld\n", "$TITLE   = dva export", seq++);
		fprintf(f, "%-72s%8ld\n", "$SUBTITLE=", seq++);
		fprintf(f, "%-72s%8ld\n", "$LABEL   =", seq++);
		fprintf(f, "%-72s%8ld\n", "$EIGENVECTOR", seq++);
		fprintf(f, "%-72s%8ld\n", "$REAL OUTPUT", seq++);
		fprintf(f, "%-72s%8ld\n", "$SUBCASE ID =           1", seq++);
		char buf[80];
		snprintf(buf, sizeof buf, "$EIGENVALUE = %14.7E  MODE = %5zu", w * w, j + 1);
		fprintf(f, "%-72s%8ld\n", buf, seq++);
		for (size_t i = 0; i < m->nn; i++) {
			double u[3] = {0, 0, 0};
			u[di] = m->phi[i * m->nm + j] * s;
			fprintf(f, "%10ld%8s%18.6E%18.6E%18.6E%8ld\n", m->nodes[i].label, "G", u[0],
			        u[1], u[2], seq++);
			fprintf(f, "-CONT-  %10s%18.6E%18.6E%18.6E%8ld\n", "", 0.0, 0.0, 0.0,
			        seq++);
		}
	}
	(void)e;
	return 0;
}

int dva_pch_sniff(const char *head, size_t n)
{
	return n > 0 && head[0] == '$';
}
