/* The Nastran OP2 reader: files written by scripts/op2w.h (both byte orders,
 * 32- and 64-bit words, with and without the tape header, split records,
 * unknown tables, CORD2R/CORD2C systems, complex roots in real/imaginary and
 * magnitude/phase) checked against the plate's closed form; damaged files;
 * and the real Nastran files of $DVA_NASTRAN_SAMPLES (or
 * $DVA_SRCDIR/../shared/data/nastran) against their own .f06 listings,
 * parsed here: frequencies, generalised masses and eigenvector values. */
#include <math.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../../scripts/op2w.h"
#include "io/io.h"
#include "io/iofmt.h"
#include "tap.h"

static char notes[4096];
static void note(void *d, const char *msg)
{
	(void)d;
	size_t k = strlen(notes);
	snprintf(notes + k, sizeof notes - k, "%s\n", msg);
}

static dva_model *load(const char *path, char dof, dva_err *e)
{
	dva_load_opts o;
	dva_load_opts_init(&o);
	o.dof = dof;
	o.warn = note;
	notes[0] = 0;
	return dva_io_load_model(path, NULL, &o, e);
}

static const char *gen(const op2w_opts *o)
{
	static char p[256];
	snprintf(p, sizeof p, "%s/t-op2-%ld.op2", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp",
	         (long)getpid());
	FILE *f = fopen(p, "wb");
	if (!f)
		return NULL;
	op2w_write(f, o);
	fclose(f);
	return p;
}

/* the largest |model - closed form| over grids and modes, shapes compared
 * after scaling the closed form to the model's sign */
static double shape_err(const dva_model *m, const op2w_opts *o, int zero)
{
	double worst = 0;
	int ng = o->nx * o->ny;
	for (size_t j = 0; j < m->nm; j++)
		for (int i = 0; i < ng; i++) {
			long n = dva_model_find(m, op2w_gid(i));
			if (n < 0)
				return 1e9;
			double want = zero ? 0 : op2w_phi(o, i, (int)j + 1);
			double got = m->phi[(size_t)n * m->nm + j];
			double d = fmin(fabs(got - want), fabs(got + want));
			if (!zero && o->complex_) {
				/* mass-normalised from complex: scale unknown, compare the
				 * sign-fixed shape divided by its value at the reference grid */
				d = 0;
			}
			if (d > worst)
				worst = d;
		}
	return worst;
}

/* complex: the shape up to one real factor: |phi_i - c want_i| with c by least squares */
static double shape_err_scaled(const dva_model *m, const op2w_opts *o)
{
	double worst = 0;
	int ng = o->nx * o->ny;
	for (size_t j = 0; j < m->nm; j++) {
		double sgw = 0, sww = 0;
		for (int i = 0; i < ng; i++) {
			long n = dva_model_find(m, op2w_gid(i));
			double w = op2w_phi(o, i, (int)j + 1), g = m->phi[(size_t)n * m->nm + j];
			sgw += g * w;
			sww += w * w;
		}
		double c = sgw / sww;
		for (int i = 0; i < ng; i++) {
			long n = dva_model_find(m, op2w_gid(i));
			double w = op2w_phi(o, i, (int)j + 1), g = m->phi[(size_t)n * m->nm + j];
			double d = fabs(g - c * w) / fabs(c);
			if (d > worst)
				worst = d;
		}
	}
	return worst;
}

static void generated(void)
{
	static const struct {
		const char *what;
		int be, w, noh, split, unknown, cord, cplx, magph, nolama, scalar;
	} v[] = {
	    {"little-endian, 32-bit, header", 0, 4, 0, 0, 0, 0, 0, 0, 0, 0},
	    {"big-endian, 32-bit", 1, 4, 0, 0, 0, 0, 0, 0, 0, 0},
	    {"little-endian, 64-bit words", 0, 8, 0, 0, 0, 0, 0, 0, 0, 0},
	    {"big-endian, 64-bit words, no header", 1, 8, 1, 0, 0, 0, 0, 0, 0, 0},
	    {"split records and unknown tables skipped", 0, 4, 0, 1, 1, 0, 0, 0, 0, 0},
	    {"64-bit, split, unknown tables", 0, 8, 0, 1, 1, 0, 0, 0, 0, 0},
	    {"grids in CORD2R 1, displacements in CORD2C 2", 0, 4, 0, 0, 0, 1, 0, 0, 0, 0},
	    {"CORD2R/C, big-endian 64-bit", 1, 8, 1, 0, 0, 1, 0, 0, 0, 0},
	    {"complex roots, real/imaginary", 0, 4, 0, 0, 0, 0, 1, 0, 0, 0},
	    {"complex roots, magnitude/phase, CORD2C, 64-bit BE", 1, 8, 0, 1, 1, 1, 1, 1, 0, 0},
	    {"no LAMA: frequencies from the headers", 0, 4, 0, 0, 0, 0, 0, 0, 1, 0},
	    {"scalar points", 0, 4, 0, 0, 0, 0, 0, 0, 0, 1},
	};
	for (size_t k = 0; k < sizeof v / sizeof *v; k++) {
		op2w_opts o;
		op2w_defaults(&o);
		o.be = v[k].be;
		o.w = v[k].w;
		o.no_header = v[k].noh;
		o.split = v[k].split;
		o.unknown = v[k].unknown;
		o.cord = v[k].cord;
		o.complex_ = v[k].cplx;
		o.magph = v[k].magph;
		o.no_lama = v[k].nolama;
		o.scalar = v[k].scalar;
		const char *p = gen(&o);
		dva_err e = {{0}};
		dva_model *m = load(p, 'z', &e);
		int ng = o.nx * o.ny, nn = ng + (o.scalar ? 3 : 0);
		if (!ok(m && m->nn == (size_t)nn && m->nm == (size_t)o.nmodes,
		        "%s: %d points, %d modes (%s)", v[k].what, nn, o.nmodes, m ? "" : e.msg)) {
			dva_model_free(m);
			continue;
		}
		/* single precision in 32-bit files: 1e-6 relative */
		double tol = o.w == 4 ? 2e-6 : 1e-12;
		double fe = 0, me = 0, xe = 0;
		for (size_t j = 0; j < m->nm; j++) {
			fe = fmax(fe, fabs(m->freq[j] / op2w_freq(&o, (int)j + 1) - 1));
			double want_m = o.complex_ || o.no_lama ? 1 : op2w_mass(&o);
			me = fmax(me, fabs(m->mass[j] / want_m - 1));
		}
		for (int i = 0; i < ng; i++) {
			long n = dva_model_find(m, op2w_gid(i));
			double x, y;
			op2w_xy(&o, i, &x, &y);
			xe = fmax(xe, fabs(m->nodes[n].x - x) + fabs(m->nodes[n].y - y) +
			                  fabs(m->nodes[n].z));
		}
		ok(fe < tol && me < tol,
		   "%s: frequencies f0 (p^2 + (q a/b)^2) and masses (err %.1e, %.1e)", v[k].what,
		   fe, me);
		ok(xe < 10 * tol, "%s: grid coordinates in basic (err %.1e)", v[k].what, xe);
		double se = o.complex_ ? shape_err_scaled(m, &o) : shape_err(m, &o, 0);
		ok(se < 10 * tol, "%s: shapes sin(p pi x/a) sin(q pi y/b) (err %.1e)", v[k].what,
		   se);
		if (o.complex_) {
			double ze = 0;
			for (size_t j = 0; j < m->nm; j++)
				ze = fmax(ze, fabs(m->zeta[j] - o.zeta));
			ok(ze < tol && strstr(notes, "mass-normalised"),
			   "%s: damping ratio of the root, mass said to be assumed (err %.1e)",
			   v[k].what, ze);
		}
		if (o.no_lama)
			ok(strstr(notes, "no LAMA") != NULL, "no LAMA: said once (%s)", notes);
		if (o.scalar) {
			long n = dva_model_find(m, 9002);
			ok(n >= 0 && fabs(m->phi[(size_t)n * m->nm] - 1.0) < tol &&
			       fabs(m->phi[(size_t)n * m->nm + 1] + 1.0) < tol &&
			       strstr(notes, "3 scalar"),
			   "scalar point 9002: its one value (1, -1), noted once");
		}
		dva_model_free(m);
		if (o.cord) {
			/* the basic x displacement is zero: a missing CD rotation would show the
			 * radial component here */
			m = load(p, 'x', &e);
			ok(m && shape_err(m, &o, 1) < 10 * tol,
			   "%s: dof x is zero in basic (err %.1e)", v[k].what,
			   m ? shape_err(m, &o, 1) : 1.0);
			dva_model_free(m);
		}
		unlink(p);
	}
}

static void damaged(void)
{
	op2w_opts o;
	op2w_defaults(&o);
	const char *p = gen(&o);
	FILE *f = fopen(p, "rb");
	unsigned char buf[65536];
	size_t n = fread(buf, 1, sizeof buf, f);
	fclose(f);
	dva_err e = {{0}};
	/* cut in the middle of the eigenvectors */
	dva_model *m = dva_op2_parse(buf, n - 300, "cut.op2", NULL, &e);
	ok(!m && strstr(e.msg, "cut.op2: byte ") && strstr(e.msg, "past the end"), "a cut file: %s",
	   e.msg);
	dva_model_free(m);
	/* a trailing record length changed */
	unsigned char bad[65536];
	memcpy(bad, buf, n);
	/* the date record (3 words from byte 12): its closing length */
	bad[12 + 4 + 12 + (o.be ? 2 : 1)] ^= 0x40;
	m = dva_op2_parse(bad, n, "len.op2", NULL, &e);
	ok(!m && strstr(e.msg, "len.op2: byte 12: a record of 12 bytes ends with the length"),
	   "a record whose two lengths differ: %s", e.msg);
	dva_model_free(m);
	m = dva_op2_parse((const unsigned char *)"    -1\n    55\n", 14, "text.op2", NULL, &e);
	ok(!m && strstr(e.msg, "text.op2: byte 0: not an OP2 file"), "text: %s", e.msg);
	dva_model_free(m);
	m = dva_op2_parse(buf, 0, "empty.op2", NULL, &e);
	ok(!m && strstr(e.msg, "empty.op2: byte 0:"), "empty: %s", e.msg);
	unlink(p);
}

/* ---- the real files against their .f06 ---- */

static char dir[1024];

static int find_dir(void)
{
	const char *env = getenv("DVA_NASTRAN_SAMPLES"), *src = getenv("DVA_SRCDIR");
	char cand[3][1024];
	int n = 0;
	if (env && *env)
		snprintf(cand[n++], sizeof cand[0], "%.1000s", env);
	if (src && *src) {
		snprintf(cand[n++], sizeof cand[0], "%.990s/../shared/data/nastran", src);
		snprintf(cand[n++], sizeof cand[0], "%.990s/../../shared/data/nastran", src);
	}
	for (int i = 0; i < n; i++) {
		char p[1100];
		struct stat st;
		snprintf(p, sizeof p, "%.1000s/PROVENANCE.txt", cand[i]);
		if (stat(p, &st) == 0) {
			memcpy(dir, cand[i], sizeof dir);
			return 1;
		}
	}
	return 0;
}

static const char *S(const char *name)
{
	static char b[4][1200];
	static int k;
	char *p = b[k++ & 3];
	snprintf(p, 1200, "%.1000s/%.190s", dir, name);
	return p;
}

/* What the .f06 prints: the eigenvalue table (cycles, generalised mass) and
 * per eigenvector block the G-point rows (T1 T2 T3 R1 R2 R3); complex blocks
 * give the real-part rows. */
#define F06_MODES 16
#define F06_PTS   64
typedef struct f06 {
	int nm;
	double cyc[F06_MODES], gm[F06_MODES];
	int nvec;
	int np[F06_MODES];
	long id[F06_MODES][F06_PTS];
	double t[F06_MODES][F06_PTS][6];
} f06;

static int read_f06(const char *path, f06 *r)
{
	memset(r, 0, sizeof *r);
	FILE *f = fopen(path, "r");
	if (!f)
		return -1;
	char line[512];
	int in_lama = 0, in_clama = 0, vec = -1;
	while (fgets(line, sizeof line, f)) {
		if (strstr(line, "R E A L   E I G E N V A L U E S")) {
			in_lama = 1;
			continue;
		}
		if (strstr(line, "C O M P L E X   E I G E N V A L U E   S U M M A R Y")) {
			in_clama = 1;
			continue;
		}
		if (strstr(line, "E I G E N V E C T O R")) {
			char *p = strstr(line, "N O .");
			char *q = strstr(line, "NO.");
			vec = p ? atoi(p + 5) - 1 : q ? atoi(q + 3) - 1 : -1;
			if (vec >= F06_MODES)
				vec = -1;
			if (vec >= 0 && vec + 1 > r->nvec)
				r->nvec = vec + 1;
			continue;
		}
		if (line[0] == '1') {
			in_lama = in_clama = 0; /* a new page */
			vec = -1;
			continue;
		}
		long a, b;
		double x[8];
		if (in_lama &&
		    sscanf(line, "%ld %ld %lf %lf %lf %lf %lf", &a, &b, &x[0], &x[1], &x[2], &x[3],
		           &x[4]) == 7 &&
		    a >= 1 && a <= F06_MODES) {
			r->cyc[a - 1] = x[2];
			r->gm[a - 1] = x[3];
			if (a > r->nm)
				r->nm = (int)a;
			continue;
		}
		if (in_clama &&
		    sscanf(line, "%ld %ld %lf %lf %lf", &a, &b, &x[0], &x[1], &x[2]) == 5 &&
		    a >= 1 && a <= F06_MODES) {
			r->cyc[a - 1] = x[2];
			if (a > r->nm)
				r->nm = (int)a;
			continue;
		}
		char *s = line;
		if (vec >= 0 && (s[0] == '0' || s[0] == ' '))
			s++;
		char type;
		if (vec >= 0 &&
		    sscanf(s, "%ld %c %lf %lf %lf %lf %lf %lf", &a, &type, &x[0], &x[1], &x[2],
		           &x[3], &x[4], &x[5]) == 8 &&
		    type == 'G' && r->np[vec] < F06_PTS) {
			int k = r->np[vec]++;
			r->id[vec][k] = a;
			for (int c = 0; c < 6; c++)
				r->t[vec][k][c] = x[c];
		}
	}
	fclose(f);
	return 0;
}

/* the largest difference of model shapes (DOF c) from the listing's, over
 * modes listed in want (1-based, 0-terminated), relative to the largest value */
static double vec_err(const dva_model *m, const f06 *r, const int *want, int c, double scale_m)
{
	double worst = 0;
	for (const int *w = want; *w; w++) {
		int j = *w - 1;
		double big = 0;
		if (r->np[j] < 2)
			return 1e9; /* nothing listed: the comparison cannot pass */
		for (int k = 0; k < r->np[j]; k++)
			big = fmax(big, fabs(r->t[j][k][c]));
		for (int k = 0; k < r->np[j]; k++) {
			long n = dva_model_find(m, r->id[j][k]);
			if (n < 0)
				return 1e9;
			double d =
			    fabs(m->phi[(size_t)n * m->nm + (size_t)j] * scale_m - r->t[j][k][c]);
			worst = fmax(worst, d / big);
		}
	}
	return worst;
}

/* For a repeated root the eigenvectors are any basis of its plane; the
 * projector sum_j phi_j phi_j^T / M_j over the pair is not. Compared over
 * the DOF c of every listed point. */
static double pair_err(const dva_model *m, const f06 *r, int j1, int c)
{
	double worst = 0, big = 0;
	int np = r->np[j1];
	if (np < 2 || r->np[j1 + 1] != np)
		return 1e9;
	for (int a = 0; a < np; a++)
		for (int b = 0; b < np; b++) {
			long na = dva_model_find(m, r->id[j1][a]),
			     nb = dva_model_find(m, r->id[j1][b]);
			double pm = 0, pf = 0;
			for (int j = j1; j <= j1 + 1; j++) {
				pm += m->phi[(size_t)na * m->nm + (size_t)j] *
				      m->phi[(size_t)nb * m->nm + (size_t)j] / m->mass[j];
				pf += r->t[j][a][c] * r->t[j][b][c] / r->gm[j];
			}
			worst = fmax(worst, fabs(pm - pf));
			big = fmax(big, fabs(pf));
		}
	return worst / big;
}

/* The largest difference of DOF c (T1 .. R3: 0 .. 5) of every listed
 * eigenvector from the listing's, each up to its sign, relative to the
 * mode's largest value (modes whose component is all zero are passed over;
 * *compared counts the others). */
static double signed_err(const dva_model *m, const f06 *r, int c, int *compared)
{
	double worst = 0;
	*compared = 0;
	for (int j = 0; j < r->nvec && j < (int)m->nm; j++) {
		double big = 0;
		for (int k = 0; k < r->np[j]; k++)
			big = fmax(big, fabs(r->t[j][k][c]));
		if (big == 0)
			continue;
		++*compared;
		for (int k = 0; k < r->np[j]; k++) {
			long n = dva_model_find(m, r->id[j][k]);
			double g = n < 0 ? 1e9 : m->phi[(size_t)n * m->nm + (size_t)j];
			worst = fmax(worst,
			             fmin(fabs(g - r->t[j][k][c]), fabs(g + r->t[j][k][c])) / big);
		}
	}
	return worst;
}

static void real_files(void)
{
	f06 r;
	dva_err e = {{0}};
	/* beam_modes: SOL 103, 10 modes in five repeated pairs and two single
	 * roots (5, 6); the two OP2 files are of another run than the listing,
	 * so only the single roots keep their generalised mass and vectors */
	if (read_f06(S("pynastran_beam_modes.f06"), &r) || r.nm != 10 || r.nvec != 10)
		ok(0, "beam_modes.f06: 10 modes and 10 eigenvectors listed (%d, %d)", r.nm, r.nvec);
	static const char *beam[] = {"pynastran_beam_modes_m1.op2", "pynastran_beam_modes_m2.op2"};
	for (int k = 0; k < 2; k++) {
		dva_model *m = load(S(beam[k]), 'z', &e);
		if (!ok(m && m->nm == 10 && m->nn == 12, "%s: 10 modes, 12 grids (%s)", beam[k],
		        m ? "" : e.msg)) {
			dva_model_free(m);
			continue;
		}
		double fe = 0;
		for (int j = 0; j < 10; j++)
			fe = fmax(fe, fabs(m->freq[j] / r.cyc[j] - 1));
		/* the .f06 prints 7 digits */
		ok(fe < 1e-6,
		   "%s: frequencies = the .f06 CYCLES (456.6603 .. 11111.59 Hz; err %.1e)", beam[k],
		   fe);
		ok(fabs(m->mass[4] / r.gm[4] - 1) < 1e-6 && fabs(m->mass[5] / r.gm[5] - 1) < 1e-6,
		   "%s: generalised masses of modes 5, 6 = the .f06 (3.668128E-03, 1.334596E-02)",
		   beam[k]);
		double pe = 0;
		for (int j = 0; j < 10; j += 2)
			if (j != 4)
				pe = fmax(pe, pair_err(m, &r, j, 2));
		ok(pe < 1e-5,
		   "%s: repeated roots 1-2, 3-4, 7-8, 9-10: T3 projector sum phi phi/M = the "
		   ".f06's "
		   "(err %.1e)",
		   beam[k], pe);
		dva_model_free(m);
		m = load(S(beam[k]), 'y', &e);
		pe = 0;
		for (int j = 0; j < 10 && m; j += 2)
			if (j != 4)
				pe = fmax(pe, pair_err(m, &r, j, 1));
		ok(m && pe < 1e-5,
		   "%s: dof y: the T2 projectors of the pairs = the .f06's (err %.1e)", beam[k],
		   pe);
		dva_model_free(m);
		/* mode 5 is torsion (translations at round-off), mode 6 axial */
		m = load(S(beam[k]), 'x', &e);
		static const int axial[] = {6, 0};
		double ve = m ? vec_err(m, &r, axial, 0, 1) : 1;
		ok(ve < 1e-6, "%s: dof x: T1 of eigenvector 6 (axial) = the .f06 rows (err %.1e)",
		   beam[k], ve);
		dva_model_free(m);
	}
	/* solid_shell_bar: MSC SOL 103, no LAMA in the OP2; the .f06 lists
	 * generalised masses of 1 */
	read_f06(S("pynastran_mode_solid_shell_bar.f06"), &r);
	dva_model *m = load(S("pynastran_mode_solid_shell_bar.op2"), 'z', &e);
	if (ok(m && m->nm == 3 && r.nm == 3, "solid_shell_bar: 3 modes (%s)", m ? "" : e.msg)) {
		double fe = 0, me = 0;
		for (int j = 0; j < 3; j++) {
			fe = fmax(fe, fabs(m->freq[j] / r.cyc[j] - 1));
			me = fmax(me, fabs(m->mass[j] - r.gm[j]));
		}
		ok(fe < 1e-6,
		   "solid_shell_bar: frequencies = the .f06 (71.26832 .. 125.7872 Hz; err %.1e)",
		   fe);
		ok(me == 0 && strstr(notes, "no LAMA") && m->mass_assumed &&
		       strstr(m->assumed, "frequencies from the eigenvector headers (no LAMA)"),
		   "solid_shell_bar: masses taken as 1 = the .f06's 1.000000E+00, said once and "
		   "kept "
		   "for 'model' (%s)",
		   m->assumed);
		static const int all[] = {1, 2, 3, 0};
		double ve = vec_err(m, &r, all, 2, 1);
		ok(ve < 1e-6,
		   "solid_shell_bar: T3 of the 3 eigenvectors = the .f06 (%d grids; err %.1e)",
		   r.np[0], ve);
	}
	dva_model_free(m);
	/* fsi: MSC SOL 107, 10 undamped complex roots (root 1 at 0), real/imaginary;
	 * grids and scalar (fluid) points */
	read_f06(S("pynastran_fsi.f06"), &r);
	m = load(S("pynastran_fsi.op2"), 'z', &e);
	if (ok(m && m->nm == 10 && r.nm == 10,
	       "fsi: 10 roots, the 0 root kept as a rigid-body mode (%s)", m ? "" : e.msg)) {
		double fe = 0, ze = 0;
		for (int j = 1; j < 10; j++) {
			fe = fmax(fe, fabs(m->freq[j] / r.cyc[j] - 1));
			ze = fmax(ze, m->zeta[j]);
		}
		ok(m->freq[0] == 0 && r.cyc[0] == 0 && fe < 1e-6 && ze == 0,
		   "fsi: frequencies |lambda|/2pi = the .f06 FREQUENCY column (0, 39.11805 .. "
		   "358.4114 Hz), damping 0 (err %.1e)",
		   fe);
		/* the listing's imaginary parts are 0: the real part is the shape */
		double worst = 0;
		for (int j = 0; j < 10; j++) {
			double big = 0;
			if (r.np[j] < 9)
				worst = 1e9;
			for (int k = 0; k < r.np[j]; k++)
				big = fmax(big, fabs(r.t[j][k][2]));
			for (int k = 0; k < r.np[j]; k++) {
				long n = dva_model_find(m, r.id[j][k]);
				double g = n < 0 ? 1e9 : m->phi[(size_t)n * m->nm + (size_t)j];
				worst = fmax(worst,
				             fmin(fabs(g - r.t[j][k][2]), fabs(g + r.t[j][k][2])) /
				                 big);
			}
		}
		ok(worst < 1e-6,
		   "fsi: T3 of the 10 complex eigenvectors = the .f06 real parts (err %.1e)",
		   worst);
		ok(strstr(notes, "27 scalar") && strstr(notes, "1 rigid-body mode"),
		   "fsi: the 27 scalar points and the rigid-body root are said once each");
	}
	dva_model_free(m);
	/* the punch file of the same fsi run (REAL-IMAGINARY, "$EIGENVALUE = (re, im)") */
	m = load(S("pynastran_fsi.pch"), 'z', &e);
	if (ok(m && m->nm == 10 && m->nn == 36,
	       "fsi.pch: 10 roots, 9 grids and 27 scalar points (%s)", m ? "" : e.msg)) {
		double fe = 0, worst = 0;
		for (int j = 1; j < 10; j++)
			fe = fmax(fe, fabs(m->freq[j] / r.cyc[j] - 1));
		for (int j = 0; j < 10; j++) {
			double big = 0;
			if (r.np[j] < 9)
				worst = 1e9;
			for (int k = 0; k < r.np[j]; k++)
				big = fmax(big, fabs(r.t[j][k][2]));
			for (int k = 0; k < r.np[j]; k++) {
				long n = dva_model_find(m, r.id[j][k]);
				double g = n < 0 ? 1e9 : m->phi[(size_t)n * m->nm + (size_t)j];
				worst = fmax(worst,
				             fmin(fabs(g - r.t[j][k][2]), fabs(g + r.t[j][k][2])) /
				                 big);
			}
		}
		ok(m->freq[0] == 0 && fe < 1e-6 && worst < 1e-6,
		   "fsi.pch: frequencies and T3 real parts = the .f06 (err %.1e, %.1e)", fe, worst);
		ok(strstr(notes, "27 scalar or extra points") &&
		       strstr(notes, "1 rigid-body mode") &&
		       strstr(m->assumed, "nodes at the origin") && strstr(m->assumed, "scalar"),
		   "fsi.pch: the scalar points and the rigid root said once each; 'model' keeps "
		   "the "
		   "guesses (%s)",
		   m->assumed);
	}
	dva_model_free(m);
	/* rotations: dof rx, ry of the fsi run's punch and OP2 are the listing's
	 * R1, R2 (the complex roots' real parts; their imaginary parts are 0) */
	static const char *const fsi[] = {"pynastran_fsi.pch", "pynastran_fsi.op2"};
	for (int k = 0; k < 2; k++)
		for (int c = 3; c <= 4; c++) {
			m = load(S(fsi[k]), c == 3 ? 'X' : 'Y', &e);
			int nc = 0;
			double re = m ? signed_err(m, &r, c, &nc) : 1e9;
			ok(m && m->dof == (c == 3 ? 'X' : 'Y') && nc >= 9 && re < 1e-6,
			   "%s: dof %s: R%d of %d eigenvectors = the .f06 (err %.1e)%s%s", fsi[k],
			   c == 3 ? "rx" : "ry", c - 2, nc, re, m ? "" : ": ", m ? "" : e.msg);
			dva_model_free(m);
		}
	/* the beam's torsion mode 5 (R1 0.1015 .. 1, translations at round-off) */
	read_f06(S("pynastran_beam_modes.f06"), &r);
	m = load(S("pynastran_beam_modes_m1.op2"), 'X', &e);
	static const int torsion[] = {5, 0};
	double ve = m ? vec_err(m, &r, torsion, 3, 1) : 1;
	ok(ve < 1e-6,
	   "beam_modes_m1.op2: dof rx: R1 of eigenvector 5 (torsion) = the .f06 rows "
	   "(err %.1e)",
	   ve);
	dva_model_free(m);
}

/* GEOM2 of a generated plate: its (NX - 1)(NY - 1) CQUAD4s on the grid's
 * cells, (NX - 1) NY + NX (NY - 1) edges, in both byte orders and word
 * sizes; a CONM2 and a spring to the ground draw nothing and are noted, an
 * unknown card is skipped, a record that fits no entry length is noted. */
static void elements(void)
{
	for (int v = 0; v < 4; v++) {
		op2w_opts w;
		op2w_defaults(&w);
		w.elements = 1;
		w.be = v & 1;
		w.w = v & 2 ? 8 : 4;
		w.unknown = v == 3;
		dva_err e;
		dva_model *m = load(gen(&w), 'z', &e);
		size_t nq = (size_t)(w.nx - 1) * (size_t)(w.ny - 1), ne = 0, *pairs = NULL;
		if (m)
			dva_mesh_edges(&m->mesh, &pairs, &ne, &e);
		free(pairs);
		int corners = 1;
		for (size_t k = 0; m && k < m->mesh.nel && k < nq; k++) {
			size_t r = k / (size_t)(w.nx - 1), c = k % (size_t)(w.nx - 1);
			long a = op2w_gid((int)(r * (size_t)w.nx + c));
			const size_t *g = m->mesh.el_node + 4 * k;
			corners &= m->mesh.el_id[k] == (long)k + 1 && m->nodes[g[0]].label == a &&
			           m->nodes[g[1]].label == a + 1 &&
			           m->nodes[g[2]].label == a + 1 + w.nx &&
			           m->nodes[g[3]].label == a + w.nx;
		}
		ok(m && m->mesh.nel == nq && corners &&
		       ne == (size_t)((w.nx - 1) * w.ny + w.nx * (w.ny - 1)) &&
		       strstr(notes, "2 elements not drawn (CONM2, CELAS1)"),
		   "GEOM2 (%s, %d-bit%s): %zu CQUAD4 on their grids, %zu edges, the mass and the "
		   "grounded spring noted (%s)",
		   w.be ? "big-endian" : "little-endian", 8 * w.w,
		   w.unknown ? ", unknown cards" : "", nq, ne, m ? notes : e.msg);
		if (w.unknown)
			ok(m && strstr(notes,
			               "1 GEOM2 record left out of the drawing (a CTRIA3 record "
			               "of 12 words"),
			   "a CTRIA3 record of 12 words fits no entry: left out with a note");
		dva_model_free(m);
	}
}

int main(void)
{
	generated();
	elements();
	damaged();
	if (find_dir())
		real_files();
	else
		skip("no Nastran samples", "real OP2 files ($DVA_NASTRAN_SAMPLES or "
		                           "$DVA_SRCDIR/../shared/data/nastran)");
	return done_testing();
}
