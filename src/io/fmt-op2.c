/* Nastran OP2 (OUTPUT2 binary): the eigenvectors of SOL 103 (OUGV1, BOUGV1,
 * OUG1; approach code 2) and of SOL 107/110 (approach code 9, through the
 * complex-mode conversion of cmode.c), eigenvalues and generalised masses
 * from LAMA / BLAMA (CLAMA for complex roots), else from the eigenvector
 * headers, and the grid coordinates of GEOM1 (GRID in its CP system,
 * CORD2R/C/S), the element connectivity of GEOM2 (kept for drawing the mesh:
 * bars, beams, rods, springs, shells, solids by their corner grids). Either
 * byte order, 32- or 64-bit words (found from the first
 * record), MSC and NX table layouts. The file is a sequence of Fortran
 * records; a table is markers and records whose lengths say where each ends,
 * so a table dva does not read is skipped by those lengths, never guessed. */
#include "iofmt.h"

#include <complex.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

typedef struct op2_mode {
	long mode;            /* mode number of the header (word 5) */
	double eig[2];        /* eigenvalue of the header: real (w^2), or the complex root */
	int cplx;             /* complex eigenvector: 6 values per point (3 re, 3 im) */
	int basic;            /* the table gives components in the basic system (BOUGV1) */
	size_t np;            /* points */
	long *id;             /* point IDs */
	signed char *t;       /* point types: 1 grid, 2 scalar, 3 extra */
	double *v;            /* T1 T2 T3 R1 R2 R3 per point (then their imaginary parts) */
	double srr, sii, sri; /* over every DOF, for the complex conversion */
	size_t at;            /* byte offset of the data record */
} op2_mode;

typedef struct op2_root {
	long mode;
	double eig, eigi, gm; /* real: w^2 and the generalised mass; complex: the root */
} op2_root;

typedef struct op2_cs {
	long cid, rid;
	int type;      /* 1 rectangular, 2 cylindrical, 3 spherical */
	double abc[9]; /* the three points A, B, C in rid */
	double o[3];   /* origin in basic */
	double T[9];   /* local axes in basic, columns ex ey ez (row-major 3x3) */
	int state;     /* 0 unresolved, 1 resolving, 2 resolved */
	size_t at;
} op2_cs;

typedef struct op2_grid {
	long id, cp, cd;
	double x[3];
	size_t at;
} op2_grid;

typedef struct op2 {
	const unsigned char *p;
	size_t n, pos;
	int swap; /* the file's byte order is not the host's */
	int w;    /* word size: 4 or 8 bytes */
	const char *path;
	const dva_load_opts *o;
	unsigned char *rec; /* a logical record written as several Fortran records */
	size_t reccap;
	/* what was read */
	op2_mode *modes;
	size_t nm, capm;
	op2_root *roots;
	size_t nr, capr;
	int have_lama, have_clama;
	op2_cs *cs;
	size_t ncs, capcs;
	op2_grid *grids;
	size_t ng, capg;
	int have_geom1;
	dva_drawing dr; /* GEOM2's elements */
	long geom2_bad; /* GEOM2 records of a known card whose length does not fit it */
	char geom2_what[64];
	char vec_table[9]; /* the eigenvector table used */
	long subcase;      /* the subcase kept (the first one with eigenvectors) */
	long other_subcases, other_tables, other_blocks, nonvec_blocks;
	char other_table[9];
	/* the current eigenvector header (approach code, format, width) */
	int cur_vec, cur_cplx, cur_magph, cur_nw;
	long cur_mode;
	double cur_eig[2];
	unsigned tick;
} op2;

static int fail(op2 *f, dva_err *e, size_t at, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static int fail(op2 *f, dva_err *e, size_t at, const char *fmt, ...)
{
	char msg[400];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	return dva_err_set(e, "%s: byte %zu: %s", f->path, at, msg);
}

static uint32_t get32(const op2 *f, const unsigned char *q)
{
	uint32_t v =
	    (uint32_t)q[0] | (uint32_t)q[1] << 8 | (uint32_t)q[2] << 16 | (uint32_t)q[3] << 24;
	if (f->swap)
		v = (v >> 24) | ((v >> 8) & 0xff00) | ((v << 8) & 0xff0000) | (v << 24);
	return v;
}

static uint64_t get64(const op2 *f, const unsigned char *q)
{
	uint64_t lo = get32(f, q), hi = get32(f, q + 4);
	return f->swap ? lo << 32 | hi : hi << 32 | lo;
}

/* Word k of a record as an integer and as a real. */
static long long wi(const op2 *f, const unsigned char *d, size_t k)
{
	if (f->w == 8)
		return (long long)(int64_t)get64(f, d + 8 * k);
	return (long long)(int32_t)get32(f, d + 4 * k);
}

static double wf(const op2 *f, const unsigned char *d, size_t k)
{
	if (f->w == 8) {
		uint64_t u = get64(f, d + 8 * k);
		double x;
		memcpy(&x, &u, sizeof x);
		return x;
	}
	uint32_t u = get32(f, d + 4 * k);
	float x;
	memcpy(&x, &u, sizeof x);
	return x;
}

/* One Fortran record at f->pos: *d its bytes, *len their count. */
static int frec(op2 *f, const unsigned char **d, size_t *len, dva_err *e)
{
	size_t at = f->pos;
	if (f->n - at < 4)
		return fail(f, e, at, "the file ends inside a record length (truncated file)");
	int32_t L = (int32_t)get32(f, f->p + at);
	if (L < 0)
		return fail(f, e, at, "negative record length %ld (not an OP2 file, or damaged)",
		            (long)L);
	if ((size_t)L > f->n - at - 4 || f->n - at - 4 - (size_t)L < 4)
		return fail(f, e, at,
		            "a record of %ld bytes runs past the end of the file (%zu bytes)",
		            (long)L, f->n);
	int32_t L2 = (int32_t)get32(f, f->p + at + 4 + (size_t)L);
	if (L2 != L)
		return fail(f, e, at,
		            "a record of %ld bytes ends with the length %ld (not a Fortran record)",
		            (long)L, (long)L2);
	*d = f->p + at + 4;
	*len = (size_t)L;
	f->pos = at + 8 + (size_t)L;
	return 0;
}

/* A marker: a record holding one word. */
static int marker(op2 *f, long long *v, dva_err *e)
{
	size_t at = f->pos;
	const unsigned char *d;
	size_t len;
	if (frec(f, &d, &len, e))
		return -1;
	if (len != (size_t)f->w)
		return fail(f, e, at,
		            "expected a marker (one %d-byte word), found a record of %zu bytes",
		            f->w, len);
	*v = wi(f, d, 0);
	return 0;
}

static int expect(op2 *f, long long want, const char *where, dva_err *e)
{
	size_t at = f->pos;
	long long v;
	if (marker(f, &v, e))
		return -1;
	if (v != want)
		return fail(f, e, at, "expected the marker %lld %s, found %lld", want, where, v);
	return 0;
}

/* The logical record announced by a marker of nw words: one Fortran record,
 * or several, each after a positive marker of its own. */
static int lrec(op2 *f, long long nw, const unsigned char **d, size_t *len, dva_err *e)
{
	size_t at = f->pos;
	if (frec(f, d, len, e))
		return -1;
	if (*len != (size_t)nw * (size_t)f->w)
		return fail(f, e, at, "the marker announced %lld words, the record holds %zu bytes",
		            nw, *len);
	size_t tot = *len;
	int joined = 0;
	for (;;) {
		size_t save = f->pos;
		long long m;
		if (f->n - f->pos < 4 || marker(f, &m, NULL) || m <= 0) {
			f->pos = save;
			break;
		}
		const unsigned char *d2;
		size_t l2;
		at = f->pos;
		if (frec(f, &d2, &l2, e))
			return -1;
		if (l2 != (size_t)m * (size_t)f->w)
			return fail(f, e, at,
			            "the marker announced %lld words, the record holds %zu bytes",
			            m, l2);
		if (!joined) {
			if (tot > f->reccap) {
				unsigned char *r = realloc(f->rec, tot);
				if (!r)
					return dva_err_set(e, "out of memory");
				f->rec = r;
				f->reccap = tot;
			}
			memcpy(f->rec, *d, tot);
			joined = 1;
		}
		if (l2 > SIZE_MAX - tot)
			return dva_err_set(e, "out of memory");
		if (tot + l2 > f->reccap) {
			size_t cap = f->reccap * 2 > tot + l2 ? f->reccap * 2 : tot + l2;
			unsigned char *r = realloc(f->rec, cap);
			if (!r)
				return dva_err_set(e, "out of memory");
			f->rec = r;
			f->reccap = cap;
		}
		memcpy(f->rec + tot, d2, l2);
		tot += l2;
	}
	if (joined)
		*d = f->rec;
	*len = tot;
	return 0;
}

/* Table and record names: 8 characters; a 64-bit file keeps 4 in each word. */
static void name8(const op2 *f, const unsigned char *d, size_t len, char out[9])
{
	size_t k = 0;
	for (size_t i = 0; i < len && k < 8; i++) {
		if (f->w == 8 && (i % 8) >= 4)
			continue;
		out[k++] = (d[i] >= 32 && d[i] < 127) ? (char)d[i] : '?';
	}
	while (k > 0 && out[k - 1] == ' ')
		k--;
	out[k] = 0;
}

/* ---- GEOM1: grids and coordinate systems ---- */

static int geom1_record(op2 *f, const unsigned char *d, size_t nw, size_t at, dva_err *e)
{
	if (nw < 3)
		return 0;
	long long k1 = wi(f, d, 0), k2 = wi(f, d, 1), k3 = wi(f, d, 2);
	size_t body = nw - 3;
	if (k1 == 4501 && k2 == 45 && k3 == 1) { /* GRID: ID CP X1 X2 X3 CD PS SEID */
		if (body % 8)
			return fail(f, e, at,
			            "GEOM1 GRID record of %zu words is not made of 8-word entries",
			            body);
		for (size_t i = 0; i < body / 8; i++) {
			size_t b = 3 + 8 * i;
			if (dva_grow((void **)&f->grids, &f->capg, f->ng + 1, sizeof *f->grids, e))
				return -1;
			op2_grid *g = &f->grids[f->ng++];
			g->id = (long)wi(f, d, b);
			g->cp = (long)wi(f, d, b + 1);
			for (int c = 0; c < 3; c++)
				g->x[c] = wf(f, d, b + 2 + (size_t)c);
			g->cd = (long)wi(f, d, b + 5);
			g->at = at + b * (size_t)f->w;
			if (!isfinite(g->x[0]) || !isfinite(g->x[1]) || !isfinite(g->x[2]))
				return fail(f, e, g->at,
				            "GRID %ld: a coordinate is not a finite number", g->id);
		}
		return 0;
	}
	int type = 0;
	if (k1 == 2101 && k2 == 21 && k3 == 8)
		type = 1; /* CORD2R */
	else if (k1 == 2001 && k2 == 20 && k3 == 9)
		type = 2; /* CORD2C */
	else if (k1 == 2201 && k2 == 22 && k3 == 10)
		type = 3; /* CORD2S */
	if (!type)
		return 0; /* a card dva does not need */
	/* CID TYPE 2 RID A1..C3: 13 words; NX's GEOM1N may write the nine reals
	 * as doubles in a 32-bit file (22 words) */
	size_t ent = 13;
	int dbl = 0;
	if (f->w == 4 && body % 13 && body % 22 == 0) {
		ent = 22;
		dbl = 1;
	}
	if (body % ent)
		return fail(f, e, at,
		            "GEOM1 CORD2%c record of %zu words is not made of %zu-word entries",
		            "RCS"[type - 1], body, ent);
	for (size_t i = 0; i < body / ent; i++) {
		size_t b = 3 + ent * i;
		size_t eat = at + b * (size_t)f->w;
		if (wi(f, d, b + 1) != type || wi(f, d, b + 2) != 2)
			return fail(f, e, eat,
			            "CORD2%c entry with the type words %lld %lld (expected %d 2)",
			            "RCS"[type - 1], wi(f, d, b + 1), wi(f, d, b + 2), type);
		if (dva_grow((void **)&f->cs, &f->capcs, f->ncs + 1, sizeof *f->cs, e))
			return -1;
		op2_cs *c = &f->cs[f->ncs++];
		memset(c, 0, sizeof *c);
		c->cid = (long)wi(f, d, b);
		c->rid = (long)wi(f, d, b + 3);
		c->type = type;
		c->at = eat;
		for (int k = 0; k < 9; k++) {
			if (dbl) {
				/* two 32-bit words per double, in the file's order */
				unsigned char q[8];
				memcpy(q, d + 4 * (b + 4 + 2 * (size_t)k), 8);
				uint64_t lo = get32(f, q), hi = get32(f, q + 4);
				uint64_t u = f->swap ? lo << 32 | hi : hi << 32 | lo;
				memcpy(&c->abc[k], &u, sizeof u);
			} else
				c->abc[k] = wf(f, d, b + 4 + (size_t)k);
			if (!isfinite(c->abc[k]))
				return fail(f, e, eat, "CORD2%c %ld: a point is not finite",
				            "RCS"[type - 1], c -> cid);
		}
	}
	return 0;
}

static op2_cs *find_cs(op2 *f, long cid)
{
	for (size_t i = 0; i < f->ncs; i++)
		if (f->cs[i].cid == cid)
			return &f->cs[i];
	return NULL;
}

/* A point given in system c's coordinates (x y z, r theta z or r theta phi,
 * angles in degrees) in its local cartesian frame. */
static void local_xyz(int type, const double *p, double *x)
{
	const double rad = M_PI / 180;
	if (type == 2) {
		x[0] = p[0] * cos(p[1] * rad);
		x[1] = p[0] * sin(p[1] * rad);
		x[2] = p[2];
	} else if (type == 3) {
		x[0] = p[0] * sin(p[1] * rad) * cos(p[2] * rad);
		x[1] = p[0] * sin(p[1] * rad) * sin(p[2] * rad);
		x[2] = p[0] * cos(p[1] * rad);
	} else
		memcpy(x, p, 3 * sizeof *x);
}

static void to_basic(const op2_cs *c, const double *p, double *out)
{
	double x[3];
	local_xyz(c->type, p, x);
	for (int r = 0; r < 3; r++)
		out[r] =
		    c->o[r] + c->T[3 * r] * x[0] + c->T[3 * r + 1] * x[1] + c->T[3 * r + 2] * x[2];
}

/* ---- GEOM2: element connectivity, for drawing ---- */

/* A card: its 3-word key, the words of one entry (MSC and NX write some
 * cards in two lengths: alt, 0 when none), the element kind and the words
 * holding its corner grids. */
typedef struct geom2_card {
	const char *name;
	int k1, k2, k3;
	unsigned char words, alt;
	int kind;
	unsigned char at[8];
} geom2_card;

static const geom2_card geom2_cards[] = {
    {"CBAR", 2408, 24, 180, 16, 0, DVA_EL_LINE, {2, 3}},
    {"CBEAM", 5408, 54, 261, 18, 0, DVA_EL_LINE, {2, 3}},
    {"CROD", 3001, 30, 48, 4, 0, DVA_EL_LINE, {2, 3}},
    {"CTUBE", 3701, 37, 49, 4, 0, DVA_EL_LINE, {2, 3}},
    {"CONROD", 1601, 16, 47, 8, 0, DVA_EL_LINE, {1, 2}},
    {"CVISC", 3901, 39, 50, 4, 0, DVA_EL_LINE, {2, 3}},
    {"CELAS1", 601, 6, 73, 6, 0, DVA_EL_LINE, {2, 3}},
    {"CELAS2", 701, 7, 74, 8, 0, DVA_EL_LINE, {2, 3}},
    {"CDAMP1", 201, 2, 69, 6, 0, DVA_EL_LINE, {2, 3}},
    {"CDAMP2", 301, 3, 70, 6, 0, DVA_EL_LINE, {2, 3}},
    {"CBUSH", 2608, 26, 60, 14, 0, DVA_EL_LINE, {2, 3}},
    {"PLOTEL", 5201, 52, 11, 3, 0, DVA_EL_LINE, {1, 2}},
    {"CTRIA3", 5959, 59, 282, 13, 0, DVA_EL_TRI, {2, 3, 4}},
    {"CTRIA6", 4801, 48, 327, 14, 13, DVA_EL_TRI, {2, 3, 4}},
    {"CQUAD4", 2958, 51, 177, 14, 0, DVA_EL_QUAD, {2, 3, 4, 5}},
    {"CQUAD8", 4701, 47, 326, 17, 0, DVA_EL_QUAD, {2, 3, 4, 5}},
    {"CSHEAR", 3101, 31, 61, 6, 0, DVA_EL_QUAD, {2, 3, 4, 5}},
    {"CTETRA", 5508, 55, 217, 12, 0, DVA_EL_TET, {2, 3, 4, 5}},
    {"CPYRAM", 17200, 172, 1000, 15, 0, DVA_EL_PYRAMID, {2, 3, 4, 5, 6}},
    {"CPENTA", 4108, 41, 280, 17, 0, DVA_EL_WEDGE, {2, 3, 4, 5, 6, 7}},
    {"CHEXA", 7308, 73, 253, 22, 0, DVA_EL_HEX, {2, 3, 4, 5, 6, 7, 8, 9}},
    /* a CHEXA of fluid grids (PSOLID ... PFLUID): CHEXA's layout */
    {"CHEXPR", 7409, 74, 9991, 22, 0, DVA_EL_HEX, {2, 3, 4, 5, 6, 7, 8, 9}},
};

/* Cards met that have no edges to draw (masses at a grid, scalar points). */
static const struct {
	const char *name;
	int k1, k2, k3;
} geom2_pointlike[] = {
    {"CONM1", 1401, 14, 63},   {"CONM2", 1501, 15, 64},  {"CMASS1", 1001, 10, 65},
    {"CMASS2", 1101, 11, 66},  {"CMASS3", 1201, 12, 67}, {"CMASS4", 1301, 13, 68},
    {"SPOINT", 5551, 49, 105},
};

static int geom2_record(op2 *f, const unsigned char *d, size_t nw, dva_err *e)
{
	if (nw < 3)
		return 0;
	long long k1 = wi(f, d, 0), k2 = wi(f, d, 1), k3 = wi(f, d, 2);
	size_t body = nw - 3;
	const geom2_card *c = NULL;
	for (size_t i = 0; i < sizeof geom2_cards / sizeof geom2_cards[0]; i++)
		if (geom2_cards[i].k1 == k1 && geom2_cards[i].k2 == k2 && geom2_cards[i].k3 == k3)
			c = &geom2_cards[i];
	if (!c) {
		for (size_t i = 0; i < sizeof geom2_pointlike / sizeof geom2_pointlike[0]; i++)
			if (geom2_pointlike[i].k1 == k1 && geom2_pointlike[i].k2 == k2 &&
			    geom2_pointlike[i].k3 == k3)
				dva_drawing_skip(&f->dr, geom2_pointlike[i].name);
		return 0; /* a card with nothing to draw, or one dva does not know */
	}
	/* the entry length: the card's own, or its other length when only that one
	 * divides the record; neither (or both): the record is left out, never guessed */
	int fits = body % c->words == 0, fits_alt = c->alt && body % c->alt == 0;
	size_t ent = fits && !fits_alt ? c->words : fits_alt && !fits ? c->alt : 0;
	if (!body)
		return 0;
	if (!ent) {
		if (!f->geom2_bad++)
			snprintf(f->geom2_what, sizeof f->geom2_what, "%s record of %zu words",
			         c->name, body);
		return 0;
	}
	int nc = dva_el_corners(c->kind);
	for (size_t i = 0; i < body / ent; i++) {
		size_t b = 3 + ent * i;
		long g[8];
		int ground = 0;
		for (int k = 0; k < nc; k++) {
			g[k] = (long)wi(f, d, b + c->at[k]);
			ground |= g[k] <= 0;
		}
		if (ground) { /* a spring or bush to the ground, a collapsed face */
			dva_drawing_skip(&f->dr, c->name);
			continue;
		}
		if (dva_drawing_el(&f->dr, (long)wi(f, d, b), c->kind, g, e))
			return -1;
	}
	return 0;
}

static int resolve_cs(op2 *f, op2_cs *c, int depth, dva_err *e)
{
	if (c->state == 2)
		return 0;
	if (c->state == 1 || depth > 64)
		return fail(f, e, c->at, "coordinate system %ld is defined through itself", c->cid);
	c->state = 1;
	double A[3], B[3], C[3];
	if (c->rid) {
		op2_cs *r = find_cs(f, c->rid);
		if (!r)
			return fail(
			    f, e, c->at,
			    "coordinate system %ld refers to system %ld, which no CORD2R/C/S "
			    "defines",
			    c->cid, c->rid);
		if (resolve_cs(f, r, depth + 1, e))
			return -1;
		to_basic(r, c->abc, A);
		to_basic(r, c->abc + 3, B);
		to_basic(r, c->abc + 6, C);
	} else {
		memcpy(A, c->abc, sizeof A);
		memcpy(B, c->abc + 3, sizeof B);
		memcpy(C, c->abc + 6, sizeof C);
	}
	double ez[3], ex[3], ey[3], s = 0, t = 0;
	for (int k = 0; k < 3; k++) {
		ez[k] = B[k] - A[k];
		s += ez[k] * ez[k];
	}
	s = sqrt(s);
	for (int k = 0; k < 3; k++)
		ez[k] /= s;
	double dot = 0;
	for (int k = 0; k < 3; k++)
		dot += (C[k] - A[k]) * ez[k];
	for (int k = 0; k < 3; k++) {
		ex[k] = C[k] - A[k] - dot * ez[k];
		t += ex[k] * ex[k];
	}
	t = sqrt(t);
	if (!(s > 0) || !(t > 1e-12 * s))
		return fail(
		    f, e, c->at,
		    "coordinate system %ld: its points A, B, C do not define axes (B on A, or "
		    "C on the z axis)",
		    c->cid);
	for (int k = 0; k < 3; k++)
		ex[k] /= t;
	ey[0] = ez[1] * ex[2] - ez[2] * ex[1];
	ey[1] = ez[2] * ex[0] - ez[0] * ex[2];
	ey[2] = ez[0] * ex[1] - ez[1] * ex[0];
	for (int r = 0; r < 3; r++) {
		c->o[r] = A[r];
		c->T[3 * r] = ex[r];
		c->T[3 * r + 1] = ey[r];
		c->T[3 * r + 2] = ez[r];
	}
	c->state = 2;
	return 0;
}

/* The basic components of a vector u given in system c at basic point X. */
static void vec_to_basic(const op2_cs *c, const double *X, const double *u, double *out)
{
	double loc[3];
	if (c->type == 1)
		memcpy(loc, u, sizeof loc);
	else {
		/* the point in c's cartesian frame, then the local unit vectors there */
		double p[3];
		for (int k = 0; k < 3; k++)
			p[k] = c->T[k] * (X[0] - c->o[0]) + c->T[3 + k] * (X[1] - c->o[1]) +
			       c->T[6 + k] * (X[2] - c->o[2]);
		double ph = atan2(p[1], p[0]), cp = cos(ph), sp = sin(ph);
		if (c->type == 2) {
			loc[0] = u[0] * cp - u[1] * sp;
			loc[1] = u[0] * sp + u[1] * cp;
			loc[2] = u[2];
		} else {
			double r = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
			double th = r > 0 ? acos(p[2] / r) : 0, ct = cos(th), st = sin(th);
			/* e_r, e_theta, e_phi */
			loc[0] = u[0] * st * cp + u[1] * ct * cp - u[2] * sp;
			loc[1] = u[0] * st * sp + u[1] * ct * sp + u[2] * cp;
			loc[2] = u[0] * ct - u[1] * st;
		}
	}
	for (int r = 0; r < 3; r++)
		out[r] = c->T[3 * r] * loc[0] + c->T[3 * r + 1] * loc[1] + c->T[3 * r + 2] * loc[2];
}

/* ---- eigenvalue tables ---- */

static int lama_record(op2 *f, const unsigned char *d, size_t nw, size_t at, int cplx, dva_err *e)
{
	size_t per = cplx ? 6 : 7;
	if (nw % per)
		return fail(f, e, at,
		            "%s eigenvalue record of %zu words is not made of %zu-word entries",
		            cplx ? "CLAMA" : "LAMA", nw, per);
	for (size_t i = 0; i < nw / per; i++) {
		size_t b = per * i;
		if (dva_grow((void **)&f->roots, &f->capr, f->nr + 1, sizeof *f->roots, e))
			return -1;
		op2_root *r = &f->roots[f->nr++];
		r->mode = (long)wi(f, d, b);
		if (cplx) {
			r->eig = wf(f, d, b + 2);
			r->eigi = wf(f, d, b + 3);
			r->gm = 0;
		} else {
			/* MODE ORDER EIGENVALUE RADIANS CYCLES GENMASS GENSTIFF */
			r->eig = wf(f, d, b + 2);
			r->eigi = 0;
			r->gm = wf(f, d, b + 5);
		}
		if (!isfinite(r->eig) || !isfinite(r->eigi) || !isfinite(r->gm))
			return fail(f, e, at + b * (size_t)f->w,
			            "mode %ld: eigenvalue or mass not finite", r->mode);
	}
	return 0;
}

/* ---- eigenvector tables ---- */

/* The 146-word header before each block of results: approach code * 10 +
 * device (word 1), table code (2: 7 eigenvector, + 1000 complex), subcase
 * (4), mode (5), eigenvalue (6, and 7 for a complex root), format (9: 1 real,
 * 2 real/imaginary, 3 magnitude/phase), words per point (10). */
static int vec_header(op2 *f, const char *tab, const unsigned char *d, size_t nw, size_t at,
                      dva_err *e)
{
	f->cur_vec = 0;
	if (nw < 10)
		return fail(f, e, at, "%s header of %zu words (expected 146)", tab, nw);
	long long acode = wi(f, d, 0), tcode = wi(f, d, 1);
	long long approach = acode / 10, table = tcode % 1000, sort = tcode / 1000;
	long subcase = (long)wi(f, d, 3);
	if ((approach != 2 && approach != 9) || table != 7) {
		f->nonvec_blocks++;
		return 0;
	}
	if (sort & 2)
		return fail(f, e, at, "%s: SORT2 eigenvectors are not read (write them SORT1)",
		            tab);
	if (!f->vec_table[0]) {
		memcpy(f->vec_table, tab, 9);
		f->subcase = subcase;
	} else if (strcmp(f->vec_table, tab)) {
		if (strcmp(f->other_table, tab)) {
			memcpy(f->other_table, tab, 9);
			f->other_tables++;
		}
		f->other_blocks++;
		return 0;
	}
	if (subcase != f->subcase) {
		f->other_subcases++;
		return 0;
	}
	long long fmt = wi(f, d, 8), nwide = wi(f, d, 9);
	int cplx = approach == 9 || (sort & 1) || nwide == 14;
	if (nwide != (cplx ? 14 : 8))
		return fail(f, e, at, "%s: %lld words per point (expected %d for %s eigenvectors)",
		            tab, nwide, cplx ? 14 : 8, cplx ? "complex" : "real");
	f->cur_vec = 1;
	f->cur_cplx = cplx;
	f->cur_magph = cplx && fmt == 3;
	f->cur_nw = (int)nwide;
	f->cur_mode = (long)wi(f, d, 4);
	f->cur_eig[0] = wf(f, d, 5);
	f->cur_eig[1] = approach == 9 ? wf(f, d, 6) : 0;
	return 0;
}

static int vec_data(op2 *f, const char *tab, const unsigned char *d, size_t nw, size_t at,
                    dva_err *e)
{
	size_t per = (size_t)f->cur_nw;
	if (nw % per)
		return fail(f, e, at,
		            "%s eigenvector record of %zu words is not made of %zu-word entries",
		            tab, nw, per);
	if (dva_grow((void **)&f->modes, &f->capm, f->nm + 1, sizeof *f->modes, e))
		return -1;
	op2_mode *m = &f->modes[f->nm];
	memset(m, 0, sizeof *m);
	m->mode = f->cur_mode;
	m->eig[0] = f->cur_eig[0];
	m->eig[1] = f->cur_eig[1];
	m->cplx = f->cur_cplx;
	m->basic = tab[0] == 'B';
	m->at = at;
	size_t np = nw / per, nc = m->cplx ? 12 : 6;
	m->id = malloc((np ? np : 1) * sizeof *m->id);
	m->t = malloc(np ? np : 1);
	m->v = malloc((np ? np : 1) * nc * sizeof *m->v);
	f->nm++;
	if (!m->id || !m->t || !m->v)
		return dva_err_set(e, "out of memory");
	m->np = np;
	const double rad = M_PI / 180;
	for (size_t i = 0; i < np; i++) {
		size_t b = per * i;
		long long dev = wi(f, d, b), type = wi(f, d, b + 1);
		size_t pat = at + b * (size_t)f->w;
		if (dev < 10 || dev / 10 > 999999999999LL)
			return fail(f, e, pat, "%s: point ID %lld (expected ID * 10 + device code)",
			            tab, dev);
		if (type != 1 && type != 2 && type != 3)
			return fail(
			    f, e, pat,
			    "%s: point %lld of type %lld (expected 1 grid, 2 scalar, 3 extra)", tab,
			    dev / 10, type);
		m->id[i] = (long)(dev / 10);
		m->t[i] = (signed char)type;
		double x[12];
		for (size_t k = 0; k < per - 2; k++) {
			x[k] = wf(f, d, b + 2 + k);
			if (!isfinite(x[k]))
				return fail(f, e, pat,
				            "%s: point %ld, value %zu is not a finite number", tab,
				            m->id[i], k + 1);
		}
		if (m->cplx) {
			for (int k = 0; k < 6; k++) {
				double re = x[k], im = x[6 + k];
				if (f->cur_magph) {
					re = x[k] * cos(x[6 + k] * rad);
					im = x[k] * sin(x[6 + k] * rad);
				}
				x[k] = re;
				x[6 + k] = im;
				m->srr += re * re;
				m->sii += im * im;
				m->sri += re * im;
			}
			for (int k = 0; k < 6; k++) {
				m->v[12 * i + (size_t)k] = x[k];
				m->v[12 * i + 6 + (size_t)k] = x[6 + k];
			}
		} else
			for (int k = 0; k < 6; k++)
				m->v[6 * i + (size_t)k] = x[k];
	}
	return 0;
}

static int is_vec_table(const char *n)
{
	return !strncmp(n, "OUG", 3) || !strncmp(n, "BOUG", 4) || !strncmp(n, "OPHIG", 5) ||
	       !strncmp(n, "BOPHIG", 6);
}

/* ---- the file ---- */

static int progress(op2 *f, dva_err *e)
{
	if ((++f->tick & 255) == 0) {
		if (f->o->cancel && *f->o->cancel)
			return dva_err_set(e, "%s: cancelled", f->path);
		if (f->o->progress)
			f->o->progress(f->o->progress_data, 0.9 * (double)f->pos / (double)f->n);
	}
	return 0;
}

static int read_table(op2 *f, dva_err *e)
{
	size_t at = f->pos;
	const unsigned char *d;
	size_t len;
	char name[9];
	if (frec(f, &d, &len, e))
		return -1;
	if (len != 2 * (size_t)f->w)
		return fail(f, e, at,
		            "expected a table name (2 words), found a record of %zu bytes", len);
	name8(f, d, len, name);
	if (expect(f, -1, "after the table name", e) || expect(f, 7, "before the trailer", e))
		return -1;
	at = f->pos;
	if (frec(f, &d, &len, e))
		return -1;
	if (len != 7 * (size_t)f->w)
		return fail(f, e, at, "table %s: expected a trailer of 7 words, found %zu bytes",
		            name, len);
	if (expect(f, -2, "after the trailer", e))
		return -1;
	int kind = 0; /* 1 GEOM1, 2 LAMA, 3 CLAMA, 4 eigenvectors, 5 GEOM2 */
	if (!strncmp(name, "GEOM1", 5))
		kind = 1, f->have_geom1 = 1;
	else if (!strncmp(name, "GEOM2", 5))
		kind = 5;
	else if (!strcmp(name, "LAMA") || !strcmp(name, "BLAMA"))
		kind = 2;
	else if (!strcmp(name, "CLAMA"))
		kind = 3;
	else if (is_vec_table(name))
		kind = 4;
	if (kind == 2 && f->have_lama)
		kind = 0; /* a second eigenvalue table (another subcase) */
	if (kind == 3 && f->have_clama)
		kind = 0;
	for (long long k = -2;; k--) {
		if (expect(f, 1, "opening a record", e) || expect(f, 0, "opening a record", e))
			return -1;
		long long nw;
		at = f->pos;
		if (marker(f, &nw, e))
			return -1;
		if (nw == 0)
			break; /* end of the table */
		if (nw < 0)
			return fail(f, e, at, "table %s: a record of %lld words", name, nw);
		at = f->pos;
		if (lrec(f, nw, &d, &len, e))
			return -1;
		size_t w = len / (size_t)f->w;
		long rec = (long)(-2 - k); /* 0: the record holding the table's own name */
		if (rec > 0) {
			int r = 0;
			if (kind == 1)
				r = geom1_record(f, d, w, at + 4, e);
			else if (kind == 5)
				r = geom2_record(f, d, w, e);
			else if ((kind == 2 || kind == 3) && rec == 2)
				r = lama_record(f, d, w, at + 4, kind == 3, e);
			else if (kind == 4 && rec % 2 == 1)
				r = vec_header(f, name, d, w, at + 4, e);
			else if (kind == 4 && f->cur_vec)
				r = vec_data(f, name, d, w, at + 4, e);
			if (r)
				return -1;
		}
		if (progress(f, e))
			return -1;
		if (expect(f, k - 1, "numbering the next record", e))
			return -1;
	}
	if (kind == 2)
		f->have_lama = 1;
	if (kind == 3)
		f->have_clama = 1;
	return 0;
}

static int read_file(op2 *f, dva_err *e)
{
	if (f->n < 4)
		return fail(f, e, 0, "too short for an OP2 file");
	/* the first record is a marker: its length (4 or 8) gives the byte order
	 * and the word size */
	uint32_t le = (uint32_t)f->p[0] | (uint32_t)f->p[1] << 8 | (uint32_t)f->p[2] << 16 |
	              (uint32_t)f->p[3] << 24;
	uint32_t be = (uint32_t)f->p[3] | (uint32_t)f->p[2] << 8 | (uint32_t)f->p[1] << 16 |
	              (uint32_t)f->p[0] << 24;
	uint16_t one = 1;
	unsigned char host_le;
	memcpy(&host_le, &one, 1);
	int file_le;
	if (le == 4 || le == 8)
		file_le = 1, f->w = (int)le;
	else if (be == 4 || be == 8)
		file_le = 0, f->w = (int)be;
	else
		return fail(
		    f, e, 0,
		    "not an OP2 file (the first record should be a marker of 4 or 8 bytes)");
	f->swap = file_le != (host_le == 1);
	long long m;
	size_t at = f->pos;
	if (marker(f, &m, e))
		return -1;
	if (m == 3) {
		/* the header: date (3 words), 7 words "NASTRAN FORT TAPE ID CODE - ",
		 * a label of 2 words, then -1 and 0 */
		const unsigned char *d;
		size_t len;
		if (frec(f, &d, &len, e) || expect(f, 7, "before the tape code", e))
			return -1;
		at = f->pos;
		if (frec(f, &d, &len, e))
			return -1;
		if (len != 7 * (size_t)f->w)
			return fail(f, e, at, "expected the tape code record of 7 words");
		if (expect(f, 2, "before the label", e) || frec(f, &d, &len, e) ||
		    expect(f, -1, "after the label", e) || expect(f, 0, "ending the header", e))
			return -1;
		at = f->pos;
		if (f->pos == f->n)
			return 0;
		if (marker(f, &m, e))
			return -1;
	}
	for (;;) {
		if (m == 0)
			break; /* end of the file */
		if (m != 2)
			return fail(f, e, at,
			            "expected a table (marker 2) or the end (0), found %lld", m);
		if (read_table(f, e))
			return -1;
		at = f->pos;
		if (f->pos == f->n)
			break; /* no closing 0: the last table is complete all the same */
		if (marker(f, &m, e))
			return -1;
	}
	return 0;
}

static void op2_free(op2 *f)
{
	for (size_t i = 0; i < f->nm; i++) {
		free(f->modes[i].id);
		free(f->modes[i].t);
		free(f->modes[i].v);
	}
	free(f->modes);
	free(f->roots);
	free(f->cs);
	free(f->grids);
	free(f->rec);
	dva_drawing_free(&f->dr);
}

static int cmp_grid(const void *a, const void *b)
{
	long x = ((const op2_grid *)a)->id, y = ((const op2_grid *)b)->id;
	return (x > y) - (x < y);
}

static const op2_grid *find_grid(const op2 *f, long id)
{
	if (!f->ng)
		return NULL;
	op2_grid key;
	key.id = id;
	return bsearch(&key, f->grids, f->ng, sizeof *f->grids, cmp_grid);
}

static const op2_root *find_root(const op2 *f, long mode)
{
	for (size_t i = 0; i < f->nr; i++)
		if (f->roots[i].mode == mode)
			return &f->roots[i];
	return NULL;
}

/* Grid positions in basic (coordinates times the length unit later). */
static int grids_to_basic(op2 *f, dva_err *e)
{
	for (size_t i = 0; i < f->ncs; i++)
		if (resolve_cs(f, &f->cs[i], 0, e))
			return -1;
	for (size_t i = 0; i < f->ng; i++) {
		op2_grid *g = &f->grids[i];
		if (g->cp > 0) {
			op2_cs *c = find_cs(f, g->cp);
			if (!c)
				return fail(
				    f, e, g->at,
				    "GRID %ld is in coordinate system %ld, which no CORD2R/C/S "
				    "defines",
				    g->id, g->cp);
			double b[3];
			to_basic(c, g->x, b);
			memcpy(g->x, b, sizeof b);
		}
		if (g->cd > 0 && !find_cs(f, g->cd))
			return fail(
			    f, e, g->at,
			    "GRID %ld gives displacements in coordinate system %ld, which no "
			    "CORD2R/C/S defines",
			    g->id, g->cd);
	}
	if (f->ng)
		qsort(f->grids, f->ng, sizeof *f->grids, cmp_grid);
	for (size_t i = 1; i < f->ng; i++)
		if (f->grids[i].id == f->grids[i - 1].id)
			return fail(f, e, f->grids[i].at, "GRID %ld given twice", f->grids[i].id);
	return 0;
}

static dva_model *build(op2 *f, dva_err *e)
{
	const dva_load_opts *o = f->o;
	if (!f->nm) {
		dva_err_set(
		    e,
		    "%s: no eigenvectors (an OUGV1, BOUGV1 or OUG1 table of approach code 2 or "
		    "9: write them with DISP(PLOT) and PARAM,POST)",
		    f->path);
		return NULL;
	}
	if (grids_to_basic(f, e))
		return NULL;
	dva_mb b;
	dva_mb_init(&b, f->path, o);
	dva_model *model = NULL;
	/* the component: T1-T3, or R1-R3 for a rotational dof (a rotation
	 * vector turns to basic as a translation does) */
	int rot = dva_dof_rotation(o->dof);
	char dc = rot ? (char)(o->dof - 'X' + 'x') : o->dof;
	int di = dc == 'x' ? 0 : dc == 'y' ? 1 : 2;
	size_t off = rot ? 3 : 0;
	op2_mode *m0 = &f->modes[0];
	size_t nscalar = 0, nogrid = 0;
	double *val = NULL;
	for (size_t i = 0; i < m0->np; i++) {
		double x[3] = {0, 0, 0};
		if (m0->t[i] == 1) {
			const op2_grid *g = find_grid(f, m0->id[i]);
			if (g)
				memcpy(x, g->x, sizeof x);
			else if (f->have_geom1) {
				fail(f, e, m0->at,
				     "grid %ld of the eigenvectors has no GRID entry in GEOM1",
				     m0->id[i]);
				goto out;
			} else
				nogrid++;
		} else
			nscalar++;
		if (dva_mb_node(&b, m0->id[i], x[0], x[1], x[2], e)) {
			fail(f, e, m0->at, "point %ld appears twice in mode %ld", m0->id[i],
			     m0->mode);
			goto out;
		}
	}
	size_t maxnp = 0;
	for (size_t j = 0; j < f->nm; j++)
		if (f->modes[j].np > maxnp)
			maxnp = f->modes[j].np;
	val = malloc((maxnp ? maxnp : 1) * 2 * sizeof *val);
	if (!val) {
		dva_err_set(e, "out of memory");
		goto out;
	}
	for (size_t j = 0; j < f->nm; j++) {
		op2_mode *m = &f->modes[j];
		if (m->np != m0->np) {
			fail(f, e, m->at,
			     "mode %ld has %zu points, mode %ld %zu: the shapes must cover the "
			     "same points",
			     m->mode, m->np, m0->mode, m0->np);
			goto out;
		}
		/* the chosen component of every point, in basic */
		for (size_t i = 0; i < m->np; i++) {
			size_t nc = m->cplx ? 12 : 6;
			const double *u = m->v + nc * i;
			for (int part = 0; part < (m->cplx ? 2 : 1); part++) {
				const double *uc = u + 6 * (size_t)part + off;
				double c = uc[di];
				if (m->t[i] != 1)
					c = u[6 * (size_t)part]; /* a scalar or extra point: its
					                            one value */
				else if (!m->basic) {
					const op2_grid *g = find_grid(f, m->id[i]);
					if (g && g->cd > 0) {
						double ub[3];
						vec_to_basic(find_cs(f, g->cd), g->x, uc, ub);
						c = ub[di];
					}
				}
				val[m->cplx ? 2 * i + (size_t)part : i] = c;
			}
		}
		double fhz, zeta = 0, mass = NAN;
		char where[1100];
		snprintf(where, sizeof where, "%.1000s: byte %zu", f->path, m->at);
		if (m->cplx) {
			double complex lam = m->eig[0] + I * m->eig[1];
			const op2_root *r = f->have_clama ? find_root(f, m->mode) : NULL;
			if (r)
				lam = r->eig + I * r->eigi;
			if (!dva_cmode_real(o, where, lam, 0, val, m->np, m->srr, m->sii, m->sri,
			                    &fhz, &zeta, &mass))
				continue;
			mass = NAN; /* the complex eigenvector tables give no modal A */
		} else {
			double lam = m->eig[0];
			if (f->have_lama) {
				const op2_root *r = find_root(f, m->mode);
				if (!r) {
					fail(f, e, m->at,
					     "mode %ld is not in the LAMA eigenvalue table",
					     m->mode);
					goto out;
				}
				lam = r->eig;
				mass = r->gm > 0 ? r->gm * o->mass_unit : NAN;
			}
			/* a rigid-body mode: eigenvalue 0, or slightly negative from round-off;
			 * dva_mb_mode keeps it at 0 Hz (or refuses one beyond the threshold) */
			fhz = copysign(sqrt(fabs(lam)), lam) / (2 * M_PI);
		}
		b.line = 0;
		int k = dva_mb_mode(&b, fhz, mass, zeta, e);
		if (k < 0)
			goto out;
		if (!k)
			continue;
		for (size_t i = 0; i < m->np; i++) {
			int rv = dva_mb_value(&b, m->id[i], val[i], 0, e);
			if (rv == -2) {
				fail(f, e, m->at, "point %ld of mode %ld is not in mode %ld",
				     m->id[i], m->mode, m0->mode);
				goto out;
			}
			if (rv == -3) {
				fail(f, e, m->at, "point %ld appears twice in mode %ld", m->id[i],
				     m->mode);
				goto out;
			}
			if (rv < 0)
				goto out;
		}
	}
	if (!b.seen) {
		dva_err_set(e,
		            "%s: no oscillating modes (only rigid-body or non-oscillating roots)",
		            f->path);
		goto out;
	}
	model = dva_mb_finish(&b, o->dof, e);
	if (!model)
		goto out;
	if (f->geom2_bad)
		dva_io_warn(o,
		            "%s: %ld GEOM2 record%s left out of the drawing (a %s fits no entry "
		            "length)",
		            f->path, f->geom2_bad, f->geom2_bad == 1 ? "" : "s", f->geom2_what);
	if ((f->dr.nel || f->dr.nskip) && dva_drawing_attach(&f->dr, model, f->path, o, e)) {
		dva_model_free(model);
		model = NULL;
		goto out;
	}
	if (!f->have_lama && !m0->cplx)
		dva_io_warn(o,
		            "%s: no LAMA table: frequencies from the eigenvector headers, no "
		            "generalised masses",
		            f->path);
	if (nogrid) {
		dva_io_warn(o, "%s: no GEOM1 table: %zu grids placed at the origin", f->path,
		            nogrid);
		dva_io_assume(model, "grids at the origin (no GEOM1)");
	}
	if (!f->have_lama && !m0->cplx)
		dva_io_assume(model, "frequencies from the eigenvector headers (no LAMA)");
	if (nscalar)
		dva_io_assume(model, "scalar/extra points: their one value for the DOF");
	if (nscalar)
		dva_io_warn(o,
		            "%s: %zu scalar or extra point%s: one value each, taken for the chosen "
		            "DOF, at the origin",
		            f->path, nscalar, nscalar > 1 ? "s" : "");
	if (f->other_subcases)
		dva_io_warn(
		    o, "%s: eigenvectors of subcase %ld read; %ld blocks of other subcases skipped",
		    f->path, f->subcase, f->other_subcases);
	if (f->other_tables)
		dva_io_warn(o, "%s: eigenvectors of %s read; %ld blocks of %s skipped", f->path,
		            f->vec_table, f->other_blocks, f->other_table);
out:
	free(val);
	dva_mb_free(&b);
	return model;
}

dva_model *dva_op2_parse(const unsigned char *buf, size_t len, const char *name,
                         const dva_load_opts *o, dva_err *e)
{
	dva_load_opts def;
	if (!o) {
		dva_load_opts_init(&def);
		o = &def;
	}
	op2 f;
	memset(&f, 0, sizeof f);
	f.p = buf;
	f.n = len;
	f.path = name;
	f.o = o;
	dva_model *m = NULL;
	if (read_file(&f, e) == 0)
		m = build(&f, e);
	op2_free(&f);
	return m;
}

dva_model *dva_op2_load(const char *path, const char *path2, const dva_load_opts *o, dva_err *e)
{
	if (path2) {
		dva_err_set(e, "%s: an OP2 file holds nodes and shapes: no second file", path2);
		return NULL;
	}
	FILE *fp = fopen(path, "rb");
	if (!fp) {
		dva_err_set(e, "%s: cannot open: %s", path, strerror(errno));
		return NULL;
	}
	unsigned char *buf = NULL;
	size_t n = 0, cap = 0;
	struct stat st;
	int stream = fstat(fileno(fp), &st) != 0 || !S_ISREG(st.st_mode);
	if (!stream && st.st_size > 0) {
		/* the whole file in one allocation (one more byte to see its end) */
		cap = (size_t)st.st_size + 1;
		buf = malloc(cap);
		if (!buf)
			cap = 0;
	}
	for (;;) {
		if (n == cap) {
			size_t c = cap ? 2 * cap : 1 << 20;
			unsigned char *q = realloc(buf, c);
			if (!q) {
				free(buf);
				fclose(fp);
				dva_err_set(e, "%s: out of memory", path);
				return NULL;
			}
			buf = q;
			cap = c;
		}
		size_t k = fread(buf + n, 1, cap - n, fp);
		n += k;
		if (k == 0)
			break;
		/* a stream (a device, a pipe) is read whole only once it starts as
		 * an OP2 file does: /dev/zero is refused at once, not read until
		 * memory runs out */
		if (stream && n >= 16 && n - k < 16 && !dva_op2_sniff((const char *)buf, n)) {
			free(buf);
			fclose(fp);
			dva_err_set(e, "%s: not an OP2 file (no header record at its start)", path);
			return NULL;
		}
	}
	int bad = ferror(fp);
	fclose(fp);
	if (bad) {
		free(buf);
		dva_err_set(e, "%s: read error", path);
		return NULL;
	}
	dva_model *m = dva_op2_parse(buf, n, path, o, e);
	free(buf);
	return m;
}

int dva_op2_sniff(const char *head, size_t n)
{
	/* a first marker record (4 or 8 bytes, either order) holding 3 (the
	 * header) or 2 (a table name) */
	if (n < 12)
		return 0;
	const unsigned char *h = (const unsigned char *)head;
	static const unsigned char le4[] = {4, 0, 0, 0}, be4[] = {0, 0, 0, 4};
	static const unsigned char le8[] = {8, 0, 0, 0}, be8[] = {0, 0, 0, 8};
	if (!memcmp(h, le4, 4) && (h[4] == 3 || h[4] == 2) && !h[5] && !h[6] && !h[7])
		return !memcmp(h + 8, le4, 4);
	if (!memcmp(h, be4, 4) && (h[7] == 3 || h[7] == 2) && !h[4] && !h[5] && !h[6])
		return !memcmp(h + 8, be4, 4);
	if (n >= 16 && !memcmp(h, le8, 4) && (h[4] == 3 || h[4] == 2))
		return !memcmp(h + 12, le8, 4);
	if (n >= 16 && !memcmp(h, be8, 4) && (h[11] == 3 || h[11] == 2))
		return !memcmp(h + 12, be8, 4);
	return 0;
}
