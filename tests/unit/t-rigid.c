/* Free-free structures: rigid-body modes (0 Hz) in both solvers and the plan,
 * against direct solves in physical coordinates (LAPACKE): two masses on a
 * spring with and without an absorber, and a finite-difference free plate
 * whose eigenvalues (three rigid ones, printed as tiny numbers of either
 * sign, as FE solvers do) go through a model file and the readers' rule. */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/plan.h"
#include "core/response.h"
#include "core/tuning.h"
#include "io/io.h"
#include "tap.h"

static dva_absorber absorber(size_t node, double m, double f_hz, double zeta)
{
	dva_absorber a;
	memset(&a, 0, sizeof a);
	a.node = node;
	a.m = m;
	a.on = 1;
	a.mode = -1;
	dva_absorber_set_tuning(&a, f_hz, zeta);
	return a;
}

/* Solves the n x n complex system A x = b in place (column-major A). */
static int zsolve(int n, double complex *A, double complex *b)
{
	lapack_int *piv = malloc((size_t)n * sizeof *piv);
	int rc = LAPACKE_zgesv(LAPACK_COL_MAJOR, n, 1, (lapack_complex_double *)A, n, piv,
	                       (lapack_complex_double *)b, n);
	free(piv);
	return rc;
}

/* ---------- two masses on a spring, free-free ---------- */

static const double M1 = 200, M2 = 100, FE = 12, ZE = 0.02;

/* Physical DOFs: mass 1, mass 2 and, with an absorber (ma > 0) on mass 2,
 * the absorber mass. Stiffness-proportional damping C = beta K: classical,
 * zeta_e = beta w_e / 2. in: the forced DOF (force input) or the DOF whose
 * displacement is 1 (motion input); returns the displacement of out. */
static double complex two_mass_exact(double f_hz, double ma, double fa, double za, int in, int out,
                                     int motion)
{
	double we = 2 * M_PI * FE, k = we * we * M1 * M2 / (M1 + M2), beta = 2 * ZE / we;
	double w = 2 * M_PI * f_hz;
	double complex ks = CMPLX(k, w * beta * k);
	double wa = 2 * M_PI * fa, ka = ma * wa * wa, ca = 2 * za * ma * wa;
	double complex kk = CMPLX(ka, w * ca);
	int n = ma > 0 ? 3 : 2;
	double complex D[9] = {0}, b[3] = {0};
#define D_(r, c) D[(r) + (c)*n]
	D_(0, 0) = ks - w * w * M1;
	D_(0, 1) = D_(1, 0) = -ks;
	D_(1, 1) = ks - w * w * M2;
	if (n == 3) {
		D_(1, 1) += kk;
		D_(1, 2) = D_(2, 1) = -kk;
		D_(2, 2) = kk - w * w * ma;
	}
	if (!motion) {
		b[in] = 1;
		if (zsolve(n, D, b))
			return NAN;
		return b[out];
	}
	/* x_in = 1 held: the other DOFs solve D_ff x_f = -D_f,in */
	double complex A[4], r[2];
	int fr[2], nfree = 0;
	for (int i = 0; i < n; i++)
		if (i != in)
			fr[nfree++] = i;
	for (int i = 0; i < nfree; i++) {
		r[i] = -D_(fr[i], in);
		for (int j = 0; j < nfree; j++)
			A[i + j * nfree] = D_(fr[i], fr[j]);
	}
#undef D_
	if (zsolve(nfree, A, r))
		return NAN;
	if (out == in)
		return 1;
	for (int i = 0; i < nfree; i++)
		if (fr[i] == out)
			return r[i];
	return NAN;
}

/* Nodes 1 and 2; the rigid mode (0 Hz, shape 1 1, M = m1 + m2) unless
 * elastic_only, and the elastic mode (shape 1, -m1/m2). */
static dva_model *two_mass_model(int elastic_only)
{
	dva_err e;
	size_t nm = elastic_only ? 1 : 2, r = elastic_only ? 0 : 1;
	dva_model *m = dva_model_new(2, nm, &e);
	m->nodes[0].label = 1;
	m->nodes[1].label = 2;
	m->nodes[1].x = 1;
	if (!elastic_only) {
		m->freq[0] = 0;
		m->mass[0] = M1 + M2;
		m->phi[0 * nm + 0] = m->phi[1 * nm + 0] = 1;
	}
	m->freq[r] = FE;
	m->zeta[r] = ZE;
	m->mass[r] = M1 + M2 * (M1 / M2) * (M1 / M2);
	m->phi[0 * nm + r] = 1;
	m->phi[1 * nm + r] = -M1 / M2;
	m->dof = 'z';
	if (dva_model_finish(m, &e)) {
		diag("two-mass model: %s", e.msg);
		dva_model_free(m);
		return NULL;
	}
	return m;
}

static void test_two_mass(void)
{
	dva_err e;
	dva_model *m = two_mass_model(0), *old = two_mass_model(1);
	if (!ok(m && old, "free-free two-mass model with a 0 Hz mode is accepted"))
		return;
	ok(dva_model_nrigid(m) == 1, "one rigid-body mode counted");
	double f[] = {1, 5, 11.9, 12, 12.1, 40, 100};
	size_t nf = sizeof f / sizeof f[0];
	double complex H[7], Ho[7];
	/* what dropping the rigid mode did (the 0.1.0 UFF reader) */
	dva_excitation x = {.nin = 1, .in = {0}, .out = 0, .kind = DVA_RECEPTANCE};
	double f2[] = {5, 40};
	if (dva_response(old, NULL, 0, &x, DVA_SOLVER_FAST, f2, 2, Ho, &e) == 0)
		for (int i = 0; i < 2; i++) {
			double complex ex = two_mass_exact(f2[i], 0, 0, 0, 0, 0, 0);
			diag("rigid mode dropped: H11 at %g Hz off by a factor %.4g (%.3g %%)",
			     f2[i], cabs(Ho[i]) / cabs(ex), 100 * cabs(Ho[i] - ex) / cabs(ex));
		}
	/* bare and with an absorber on mass 2, force and motion input, both solvers */
	for (int with = 0; with < 2; with++) {
		dva_absorber a = absorber(1, 5, 11.5, 0.1);
		for (int motion = 0; motion < 2; motion++)
			for (int solver = 0; solver < 2; solver++) {
				for (int in = 0; in < 2; in++) {
					x = (dva_excitation){.nin = 1,
					                     .in = {(size_t)in},
					                     .out = (size_t)(1 - in),
					                     .motion = motion,
					                     .kind = motion ? DVA_TRANSMISSIBILITY
					                                    : DVA_RECEPTANCE};
					int rc = dva_response(m, &a, with ? 1 : 0, &x,
					                      (dva_solver)solver, f, nf, H, &e);
					double worst = rc ? INFINITY : 0, at = 0;
					for (size_t i = 0; i < nf && !rc; i++) {
						double complex ex =
						    two_mass_exact(f[i], with ? a.m : 0, 11.5, 0.1,
						                   in, 1 - in, motion);
						double r = cabs(H[i] - ex) / cabs(ex);
						if (!(r <= worst))
							worst = r, at = f[i];
					}
					ok(worst < 1e-10,
					   "two masses free-free, %s, %s input at mass %d, %s: "
					   "worst relative error %.3g (at %g Hz)%s%s",
					   with ? "absorber on mass 2" : "bare",
					   motion ? "motion" : "force", in + 1,
					   solver ? "full" : "fast", worst, at, rc ? ": " : "",
					   rc ? e.msg : "");
					if (!motion && in == 0 && solver == 0 && !with)
						for (size_t i = 0; i < nf; i++)
							if (f[i] == 5 || f[i] == 40)
								diag(
								    "rigid mode kept: H12 at %g Hz "
								    "relative error %.3g",
								    f[i],
								    cabs(H[i] - two_mass_exact(
								                    f[i], 0, 0, 0,
								                    0, 1, 0)) /
								        cabs(two_mass_exact(f[i], 0,
								                            0, 0, 0,
								                            1, 0)));
				}
			}
		/* the plan (the optimiser's path) on the same model */
		x = (dva_excitation){.nin = 1, .in = {0}, .out = 1, .kind = DVA_ACCELERANCE};
		dva_plan *p =
		    dva_plan_new(&(dva_plan_spec){.model = m, .x = &x, .f_hz = f, .nf = nf}, &e);
		int rc = !p || dva_plan_eval(p, &a, with ? 1 : 0, H, &e);
		double worst = rc ? INFINITY : 0;
		for (size_t i = 0; i < nf && !rc; i++) {
			double w = 2 * M_PI * f[i];
			double complex ex =
			    -w * w * two_mass_exact(f[i], with ? a.m : 0, 11.5, 0.1, 0, 1, 0);
			worst = fmax(worst, cabs(H[i] - ex) / cabs(ex));
		}
		ok(worst < 1e-10, "plan, accelerance, %s: worst relative error %.3g",
		   with ? "absorber" : "bare", worst);
		dva_plan_free(p);
	}
	/* what has no meaning: tuning to the rigid mode, folding it as static */
	dva_absorber t = absorber(1, 5, 10, 0.1);
	ok(dva_tune(m, &t, DVA_RULE_DENHARTOG, 0, -1, &e) != 0 && strstr(e.msg, "rigid-body"),
	   "tuning to the rigid mode is refused: %s", e.msg);
	ok(dva_tune(m, &t, DVA_RULE_DENHARTOG, -1, -1, &e) == 0 && t.mode == 1,
	   "tuning without a mode picks the elastic one");
	unsigned char fold[2] = {1, 0};
	size_t nodes[2] = {0, 1};
	ok(dva_model_fold_static(m, fold, nodes, 2, &e) != 0 && strstr(e.msg, "rigid-body"),
	   "folding the rigid mode into a static residual is refused: %s", e.msg);
	dva_model_free(m);
	dva_model_free(old);
}

/* ---------- a free plate by finite differences ---------- */

enum { NX = 8, NY = 6, ND = NX * NY };
static const double PM = 0.5; /* lumped mass per node, kg */

/* Bending stiffness of a free plate on a grid: sum of squared second
 * differences along x and y and twice the squared twist difference. Its null
 * space is {1, x, y}: three rigid-body modes. */
static void plate_K(double *K, double s)
{
	memset(K, 0, ND * ND * sizeof *K);
	double row[ND];
	for (int kind = 0; kind < 3; kind++)
		for (int j = 0; j < NY; j++)
			for (int i = 0; i < NX; i++) {
				memset(row, 0, sizeof row);
				double wgt = kind == 2 ? 2 : 1;
				if (kind == 0 && i > 0 && i < NX - 1) {
					row[j * NX + i - 1] = 1, row[j * NX + i] = -2,
					                 row[j * NX + i + 1] = 1;
				} else if (kind == 1 && j > 0 && j < NY - 1) {
					row[(j - 1) * NX + i] = 1, row[j * NX + i] = -2,
					                   row[(j + 1) * NX + i] = 1;
				} else if (kind == 2 && i < NX - 1 && j < NY - 1) {
					row[j * NX + i] = 1, row[j * NX + i + 1] = -1;
					row[(j + 1) * NX + i] = -1, row[(j + 1) * NX + i + 1] = 1;
				} else
					continue;
				for (int a = 0; a < ND; a++)
					for (int b = 0; b < ND; b++)
						K[a * ND + b] += s * wgt * row[a] * row[b];
			}
}

static const char *warned;
static char note[512];
static void on_warn(void *data, const char *msg)
{
	(void)data;
	if (!warned)
		note[0] = 0;
	size_t n = strlen(note);
	snprintf(note + n, sizeof note - n, "%s%s", n ? " | " : "", msg);
	warned = note;
}

static void test_plate(void)
{
	static double K[ND * ND], V[ND * ND], lam[ND];
	double s = 2e4, beta = 2e-4;
	plate_K(K, s);
	memcpy(V, K, sizeof K);
	for (int i = 0; i < ND * ND; i++)
		V[i] /= PM;
	if (!ok(LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'V', 'U', ND, V, ND, lam) == 0,
	        "plate eigenproblem"))
		return;
	int tiny = 0, neg = 0;
	for (int j = 0; j < ND; j++)
		if (fabs(lam[j]) < 1e-6 * lam[ND - 1])
			tiny++, neg += lam[j] < 0;
	diag("free plate: %d eigenvalues below 1e-6 of the largest (%d negative); the 4th is %g Hz",
	     tiny, neg, sqrt(lam[3]) / (2 * M_PI));
	ok(tiny == 3, "three rigid-body eigenvalues");
	/* the model file, as a solver would print it: signed frequencies */
	char path[] = "/tmp/t-rigid-XXXXXX";
	int fd = mkstemp(path);
	FILE *f = fdopen(fd, "w");
	fprintf(f, "dva-model 1\ndof z\nunits m\n\nnodes %d\n", ND);
	for (int n = 0; n < ND; n++)
		fprintf(f, "%d %g %g 0\n", n + 1, 0.1 * (n % NX), 0.1 * (n / NX));
	fprintf(f, "\nmodes %d\n", ND);
	for (int j = 0; j < ND; j++) {
		double fj = copysign(sqrt(fabs(lam[j])), lam[j]) / (2 * M_PI);
		double zj = lam[j] > 0 ? beta * sqrt(lam[j]) / 2 : 0;
		fprintf(f, "%d %.17g %.17g %.17g\n", j + 1, fj, PM, zj);
	}
	fprintf(f, "\nshapes %d\n", ND);
	for (int n = 0; n < ND; n++) {
		fprintf(f, "%d", n + 1);
		for (int j = 0; j < ND; j++) /* eigenvectors are the columns of V */
			fprintf(f, " %.17g", V[n * ND + j]);
		fprintf(f, "\n");
	}
	fclose(f);
	dva_load_opts o;
	dva_load_opts_init(&o);
	o.warn = on_warn;
	warned = NULL;
	dva_err e;
	dva_model *m = dva_io_load_model(path, NULL, &o, &e);
	ok(m != NULL, "the free plate's model file loads%s%s", m ? "" : ": ", m ? "" : e.msg);
	if (!m) {
		unlink(path);
		return;
	}
	ok(dva_model_nrigid(m) == 3 && warned && strstr(warned, "3 rigid-body modes"),
	   "three modes taken as rigid, one note: %s", warned ? warned : "(none)");
	/* the file with a rigid threshold of 0: the negative ones are refused */
	o.rigid_hz = 0;
	dva_model *bad = dva_io_load_model(path, NULL, &o, &e);
	ok(neg == 0 || (!bad && strstr(e.msg, "negative")),
	   "with rigid 0, a negative eigenvalue is an error: %s", bad ? "(loaded)" : e.msg);
	dva_model_free(bad);
	unlink(path);

	/* two absorbers, force at a corner, out at another node; and prescribed
	 * equal motion at two edge nodes */
	dva_absorber a[2] = {absorber(NX + 2, 0.3, 0.95 * m->freq[3], 0.08),
	                     absorber(3 * NX + 5, 0.3, 0.95 * m->freq[5], 0.08)};
	double fr[] = {0.5, 3, m->freq[3], m->freq[4] * 1.01, m->freq[6], 2 * m->freq[8], 150};
	size_t nf = sizeof fr / sizeof fr[0];
	for (int motion = 0; motion < 2; motion++) {
		dva_excitation x = {.nin = motion ? 2 : 1,
		                    .in = {0, NX - 1},
		                    .out = 4 * NX + 3,
		                    .motion = motion,
		                    .kind = motion ? DVA_TRANSMISSIBILITY : DVA_RECEPTANCE};
		double complex H[2][7];
		int rc = 0;
		for (int solver = 0; solver < 2; solver++)
			rc |= dva_response(m, a, 2, &x, (dva_solver)solver, fr, nf, H[solver], &e);
		double worst[2] = {rc ? INFINITY : 0, rc ? INFINITY : 0};
		int n = ND + 2;
		for (size_t i = 0; i < nf && !rc; i++) {
			double w = 2 * M_PI * fr[i];
			static double complex D[(ND + 2) * (ND + 2)];
			double complex b[ND + 2] = {0};
			for (int r = 0; r < ND; r++)
				for (int c = 0; c < ND; c++)
					D[r + c * n] =
					    CMPLX(K[r * ND + c], w * beta * K[r * ND + c]) -
					    (r == c ? w * w * PM : 0);
			for (int c = ND; c < n; c++) {
				for (int r = 0; r < n; r++)
					D[r + c * n] = D[c + r * n] = 0;
			}
			for (int k = 0; k < 2; k++) {
				size_t p = a[k].node, q = (size_t)(ND + k), un = (size_t)n;
				double complex kk = CMPLX(a[k].k, w * a[k].c);
				D[p + p * un] += kk;
				D[p + q * un] = D[q + p * un] = -kk;
				D[q + q * un] = kk - w * w * a[k].m;
			}
			double complex want;
			if (!motion) {
				b[0] = 1;
				zsolve(n, D, b);
				want = b[x.out];
			} else {
				/* x_b = 1 at the inputs: the rest solve D_ff x_f = -D_fb 1;
				 * eliminate by replacing the input rows with identity rows */
				for (size_t k = 0; k < x.nin; k++) {
					size_t r = x.in[k];
					for (int c = 0; c < n; c++)
						D[r + (size_t)(c * n)] = r == (size_t)c ? 1 : 0;
					b[r] = 1;
				}
				zsolve(n, D, b);
				want = b[x.out];
			}
			for (int sv = 0; sv < 2; sv++)
				worst[sv] = fmax(worst[sv], cabs(H[sv][i] - want) / cabs(want));
		}
		for (int sv = 0; sv < 2; sv++)
			ok(worst[sv] < 1e-8,
			   "free plate (3 rigid + %zu elastic modes, 2 absorbers), %s, %s: worst "
			   "relative error against the direct solve %.3g%s%s",
			   m->nm - 3, motion ? "motion at 2 nodes" : "force", sv ? "full" : "fast",
			   worst[sv], rc ? ": " : "", rc ? e.msg : "");
	}
	dva_model_free(m);
}

/* Residual damping: the free plate with stiffness-proportional damping
 * C = beta K, truncated above a frequency with the dropped modes folded into
 * a static residual at the input, output and absorber nodes; the truncated
 * modes' part is then R / (1 + i w beta) up to (w / w_j)^2, against R alone. */
static void test_resid_damping(void)
{
	static double K[ND * ND], V[ND * ND], lam[ND];
	double beta = 1e-2;
	plate_K(K, 2e4);
	for (int i = 0; i < ND * ND; i++)
		V[i] = K[i] / PM;
	LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'V', 'U', ND, V, ND, lam);
	dva_err e;
	dva_model *m = dva_model_new(ND, ND, &e);
	for (int n = 0; n < ND; n++)
		m->nodes[n].label = n + 1;
	for (int j = 0; j < ND; j++) {
		double w = lam[j] > 1e-6 * lam[ND - 1] ? sqrt(lam[j]) : 0;
		m->freq[j] = w / (2 * M_PI), m->mass[j] = PM, m->zeta[j] = beta * w / 2;
		for (int n = 0; n < ND; n++)
			m->phi[n * ND + j] = V[n * ND + j];
	}
	m->dof = 'z';
	dva_model_finish(m, &e);
	/* keep the rigid modes and the elastic ones below 3x the first */
	double fcut = 3 * m->freq[3];
	unsigned char keep[ND], fold[ND];
	size_t out = 4 * NX + 3, pa = 2 * NX + 2, nodes[3] = {0, out, pa};
	for (int j = 0; j < ND; j++)
		keep[j] = m->freq[j] < fcut, fold[j] = !keep[j];
	dva_model *t = dva_model_copy(m, &e);
	int rc = dva_model_fold_static(t, fold, nodes, 3, &e) || dva_model_keep_modes(t, keep, &e);
	if (!ok(!rc, "truncated plate with a folded residual%s%s", rc ? ": " : "",
	        rc ? e.msg : "")) {
		dva_model_free(m), dva_model_free(t);
		return;
	}
	dva_absorber a = absorber(pa, 0.3, 0.95 * m->freq[4], 0.08);
	dva_excitation x = {.nin = 1, .in = {0}, .out = out, .kind = DVA_RECEPTANCE};
	double f[] = {0.05 * fcut, 0.1 * fcut, 0.2 * fcut, 0.3 * fcut};
	double complex Hm[4], H0[2][4], Hb[2][4];
	dva_response(m, &a, 1, &x, DVA_SOLVER_FULL, f, 4, Hm, &e); /* all modes: the reference */
	for (int sv = 0; sv < 2; sv++) {
		t->resid_beta = 0;
		dva_response(t, &a, 1, &x, (dva_solver)sv, f, 4, H0[sv], &e);
		t->resid_beta = beta;
		rc = dva_response(t, &a, 1, &x, (dva_solver)sv, f, 4, Hb[sv], &e);
		double e0 = 0, eb = 0;
		for (int i = 0; i < 4 && !rc; i++) {
			e0 = fmax(e0, cabs(H0[sv][i] - Hm[i]) / cabs(Hm[i]));
			eb = fmax(eb, cabs(Hb[sv][i] - Hm[i]) / cabs(Hm[i]));
		}
		ok(!rc && eb < 0.5 * e0,
		   "%s: %zu of %d modes kept, residual at 3 nodes: worst error up to 0.3 f_cut "
		   "%.3g undamped, %.3g as R / (1 + i w beta)",
		   sv ? "full" : "fast", t->nm, ND, e0, eb);
	}
	/* the plan (optimiser, workbench) carries it too */
	dva_plan *p = dva_plan_new(&(dva_plan_spec){.model = t, .x = &x, .f_hz = f, .nf = 4}, &e);
	double complex Hp[4];
	rc = !p || dva_plan_eval(p, &a, 1, Hp, &e);
	double d = 0;
	for (int i = 0; i < 4 && !rc; i++)
		d = fmax(d, cabs(Hp[i] - Hb[0][i]) / cabs(Hb[0][i]));
	ok(!rc && d < 1e-12, "plan with residual damping = the fast solver (%.3g)", d);
	dva_plan_free(p);
	dva_model_free(m);
	dva_model_free(t);
}

/* Each reader keeps 0 Hz and tiny (either sign) modes as rigid, with one note. */
static dva_model *load_text(const char *ext, const char *text, const char *text2)
{
	char p1[64], p2[64];
	snprintf(p1, sizeof p1, "/tmp/t-rigid-a%d%s", (int)getpid(), ext);
	snprintf(p2, sizeof p2, "/tmp/t-rigid-b%d.txt", (int)getpid());
	FILE *f = fopen(p1, "w");
	fputs(text, f);
	fclose(f);
	if (text2) {
		f = fopen(p2, "w");
		fputs(text2, f);
		fclose(f);
	}
	dva_load_opts o;
	dva_load_opts_init(&o);
	o.warn = on_warn;
	warned = NULL;
	dva_err e;
	dva_model *m = dva_io_load_model(p1, text2 ? p2 : NULL, &o, &e);
	if (!m)
		diag("%s: %s", ext, e.msg);
	unlink(p1);
	if (text2)
		unlink(p2);
	return m;
}

static void test_readers(void)
{
	static const char *csv = "label,x,y,z,m1,m2,m3\n"
	                         "1,0,0,0,1,0.5,1\n"
	                         "2,1,0,0,1,-0.5,-2\n"
	                         "\nmode,freq_hz,modal_mass,zeta\n"
	                         "1,0,300,0\n2,-0.002,50,0\n3,12,600,0.02\n";
	static const char *pch =
	    "$EIGENVECTOR\n"
	    "$EIGENVALUE = -1.0000000E-06  MODE =     1\n"
	    "         1       G      0.000000E+00      0.000000E+00      1.000000E+00\n"
	    "         2       G      0.000000E+00      0.000000E+00      1.000000E+00\n"
	    "$EIGENVECTOR\n"
	    "$EIGENVALUE =  5.6848671E+03  MODE =     2\n"
	    "         1       G      0.000000E+00      0.000000E+00      1.000000E+00\n"
	    "         2       G      0.000000E+00      0.000000E+00     -2.000000E+00\n";
	static const char *pchxyz = "1 0 0 0\n2 1 0 0\n";
	static const char *uff =
	    "    -1\n    15\n         1         0         0         0  0.00000E+00  0.00000E+00  "
	    "0.00000E+00\n         2         0         0         0  1.00000E+00  0.00000E+00  "
	    "0.00000E+00\n    -1\n"
	    "    -1\n    55\nNONE\nNONE\nNONE\nNONE\nNONE\n"
	    "         1         2         2         8         2         3\n"
	    "         2         4         1         1\n"
	    "  1.00000e-04  3.00000e+02  0.00000e+00  0.00000e+00\n"
	    "         1\n  0.00000e+00  0.00000e+00  1.00000e+00\n"
	    "         2\n  0.00000e+00  0.00000e+00  1.00000e+00\n    -1\n"
	    "    -1\n    55\nNONE\nNONE\nNONE\nNONE\nNONE\n"
	    "         1         2         2         8         2         3\n"
	    "         2         4         1         2\n"
	    "  1.20000e+01  6.00000e+02  2.00000e-02  0.00000e+00\n"
	    "         1\n  0.00000e+00  0.00000e+00  1.00000e+00\n"
	    "         2\n  0.00000e+00  0.00000e+00 -2.00000e+00\n    -1\n";
	struct {
		const char *ext, *text, *text2;
		size_t nm, nrigid;
	} c[] = {{".csv", csv, NULL, 3, 2}, {".pch", pch, pchxyz, 2, 1}, {".unv", uff, NULL, 2, 1}};
	for (size_t k = 0; k < sizeof c / sizeof c[0]; k++) {
		dva_model *m = load_text(c[k].ext, c[k].text, c[k].text2);
		ok(m && m->nm == c[k].nm && dva_model_nrigid(m) == c[k].nrigid && m->freq[0] == 0 &&
		       warned && strstr(warned, "rigid-body mode"),
		   "%s: %zu of %zu modes kept as rigid (0 Hz), note: %s", c[k].ext, c[k].nrigid,
		   c[k].nm, warned ? warned : "(none)");
		dva_model_free(m);
	}
}

/* ---------- a primary on a support: base excitation ---------- */

/* z / a_b, the primary's displacement relative to the support per support
 * acceleration, from the transmissibility T = x_1 / x_0 under prescribed
 * support motion: z = x_1 - x_0 = (T - 1) x_0, a_b = -w^2 x_0. */
static int rel_per_acc(const dva_model *m, const dva_absorber *a, size_t na, const double *f,
                       size_t nf, double complex *H)
{
	dva_err e;
	dva_excitation x = {
	    .nin = 1, .in = {0}, .out = 1, .motion = 1, .kind = DVA_TRANSMISSIBILITY};
	if (dva_response(m, a, na, &x, DVA_SOLVER_FAST, f, nf, H, &e))
		return diag("%s", e.msg), -1;
	for (size_t i = 0; i < nf; i++) {
		double w = 2 * M_PI * f[i];
		H[i] = (H[i] - 1) / (-w * w);
	}
	return 0;
}

/* The two fixed points of |z / a_b| of an undamped primary with an absorber
 * tuned to fr (Hz): where the curves for zeta_a = 0 and zeta_a = infinity
 * (both real) meet with opposite signs. Returns the ratio of their heights. */
static double fixed_point_ratio(const dva_model *m, double ma, double fr, double *p1, double *p2)
{
	enum { N = 4001 };
	static double f[N];
	static double complex H0[N], Hi[N];
	for (int i = 0; i < N; i++)
		f[i] = 10 * (0.6 + 0.8 * i / (N - 1.0));
	dva_absorber a0 = absorber(1, ma, fr, 0), ai = absorber(1, ma, fr, 0);
	ai.c = 1e9 * ma; /* locked */
	if (rel_per_acc(m, &a0, 1, f, N, H0) || rel_per_acc(m, &ai, 1, f, N, Hi))
		return NAN;
	double h[2] = {0, 0};
	int nfp = 0;
	for (int i = 0; i + 1 < N && nfp < 2; i++) {
		double s0 = creal(H0[i]) + creal(Hi[i]), s1 = creal(H0[i + 1]) + creal(Hi[i + 1]);
		/* a root, not a pole of either curve: no jump across the step */
		if (s0 * s1 < 0 &&
		    fabs(creal(H0[i]) - creal(H0[i + 1])) < 0.1 * fabs(creal(H0[i])) &&
		    fabs(creal(Hi[i]) - creal(Hi[i + 1])) < 0.1 * fabs(creal(Hi[i]))) {
			double lo = f[i], hi = f[i + 1], slo = s0, hv = 0;
			for (int it = 0; it < 60; it++) {
				double mid = 0.5 * (lo + hi), w[1] = {mid};
				double complex a[1], b[1];
				rel_per_acc(m, &a0, 1, w, 1, a);
				rel_per_acc(m, &ai, 1, w, 1, b);
				double sm = creal(a[0]) + creal(b[0]);
				hv = fabs(creal(b[0]));
				if (sm * slo > 0)
					lo = mid, slo = sm;
				else
					hi = mid;
			}
			(nfp ? p2 : p1)[0] = 0.5 * (lo + hi);
			h[nfp++] = hv;
		}
	}
	return nfp == 2 ? h[0] / h[1] : NAN;
}

static void test_support(void)
{
	dva_err e;
	double fs = 10, ms = 100, zs = 0.05;
	double ws = 2 * M_PI * fs, k = ms * ws * ws, c = 2 * zs * sqrt(k * ms);
	double f[] = {1, 5, 9.5, 10, 10.5, 20, 60};
	size_t nf = sizeof f / sizeof f[0];
	/* base transmissibility (k + i w c) / (k + i w c - w^2 m), whatever the support mass */
	for (int big = 0; big < 2; big++) {
		dva_model *m = dva_model_sdof_support(fs, ms, zs, big ? 1e6 * ms : 0.3 * ms, &e);
		if (!ok(m != NULL, "sdof on a support"))
			return;
		for (int solver = 0; solver < 2; solver++) {
			dva_excitation x = {.nin = 1,
			                    .in = {0},
			                    .out = 1,
			                    .motion = 1,
			                    .kind = DVA_TRANSMISSIBILITY};
			double complex H[7];
			int rc = dva_response(m, NULL, 0, &x, (dva_solver)solver, f, nf, H, &e);
			double worst = rc ? INFINITY : 0;
			for (size_t i = 0; i < nf && !rc; i++) {
				double w = 2 * M_PI * f[i];
				double complex kc = CMPLX(k, w * c), want = kc / (kc - w * w * ms);
				worst = fmax(worst, cabs(H[i] - want) / cabs(want));
			}
			ok(worst < 1e-12,
			   "support of %g kg, support motion, %s: base transmissibility, worst "
			   "relative "
			   "error %.3g",
			   m->mass[0] - ms, solver ? "full" : "fast", worst);
		}
		dva_model_free(m);
	}
	/* an absorber on a base-excited undamped primary against the exact
	 * 3-DOF solution in relative coordinates: (K - w^2 M) z = -M 1 a_b */
	dva_model *m = dva_model_sdof_support(fs, ms, 0, 1e6 * ms, &e);
	double mu = 0.05, ma = mu * ms;
	dva_absorber a = absorber(1, ma, 9.3, 0.12);
	double complex H[7];
	double worst = rel_per_acc(m, &a, 1, f, nf, H) ? INFINITY : 0;
	for (size_t i = 0; i < nf; i++) {
		double w = 2 * M_PI * f[i];
		double complex ka = CMPLX(a.k, w * a.c);
		/* z (primary rel. support), za (absorber rel. support) */
		double complex D11 = k + ka - w * w * ms, D12 = -ka, D22 = ka - w * w * ma;
		double complex det = D11 * D22 - D12 * D12;
		double complex z = (-ms * D22 + ma * D12) / det;
		worst = fmax(worst, cabs(H[i] - z) / cabs(z));
	}
	ok(worst < 1e-9, "absorber on a base-excited primary: z / a_b, worst relative error %.3g",
	   worst);
	/* tune base (Warburton): equal fixed points of z / a_b; Den Hartog's tuning does not give
	 * them */
	a = absorber(1, ma, 10, 0.1);
	ok(dva_tune(m, &a, DVA_RULE_BASE, -1, -1, &e) == 0, "tune base");
	double fw = sqrt(1 - mu / 2) / (1 + mu) * fs;
	is_close(dva_absorber_freq(&a), fw, 1e-5, 0, "tune base: f = sqrt(1 - mu/2)/(1 + mu) f_s");
	is_close(dva_absorber_zeta(&a), sqrt(3 * mu / (8 * (1 + mu) * (1 - mu / 2))), 1e-5, 0,
	         "tune base: zeta_a = sqrt(3 mu / (8 (1 + mu)(1 - mu/2)))");
	double p1 = 0, p2 = 0, q1 = 0, q2 = 0;
	double rw = fixed_point_ratio(m, ma, dva_absorber_freq(&a), &p1, &p2);
	double rd = fixed_point_ratio(m, ma, fs / (1 + mu), &q1, &q2);
	ok(fabs(rw - 1) < 5e-5,
	   "Warburton's tuning: fixed points of |z / a_b| at %.5g and %.5g Hz, height ratio %.7f",
	   p1, p2, rw);
	ok(fabs(rd - 1) > 0.02, "Den Hartog's tuning on the same: height ratio %.5f (not equal)",
	   rd);
	dva_model_free(m);
}

/* Shapes all zero in the chosen DOF load with a warning naming the DOF that
 * moves (a plate's shapes read in x). */
static void test_zero_dof(void)
{
	static const char *uff =
	    "    -1\n    15\n         1         0         0         0  0.00000E+00  0.00000E+00  "
	    "0.00000E+00\n         2         0         0         0  1.00000E+00  0.00000E+00  "
	    "0.00000E+00\n    -1\n"
	    "    -1\n    55\nNONE\nNONE\nNONE\nNONE\nNONE\n"
	    "         1         2         2         8         2         3\n"
	    "         2         4         1         1\n"
	    "  1.20000e+01  6.00000e+02  2.00000e-02  0.00000e+00\n"
	    "         1\n  0.00000e+00  3.00000e-01  0.00000e+00\n"
	    "         2\n  0.00000e+00 -1.00000e+00  0.00000e+00\n    -1\n";
	static const char *pch =
	    "$EIGENVECTOR\n"
	    "$EIGENVALUE =  5.6848671E+03  MODE =     1\n"
	    "         1       G      1.000000E+00      0.000000E+00      0.000000E+00\n"
	    "         2       G     -2.000000E+00      0.000000E+00      0.000000E+00\n";
	static const char *pchxyz = "1 0 0 0\n2 1 0 0\n";
	dva_model *m = load_text(".unv", uff, NULL);
	ok(m && warned && strstr(warned, "every shape is zero in dof z") &&
	       strstr(warned, "motion is in dof y"),
	   "uff, shapes in y read in z: %s", warned ? warned : "(no warning)");
	dva_model_free(m);
	m = load_text(".pch", pch, pchxyz);
	ok(m && warned && strstr(warned, "every shape is zero in dof z") &&
	       strstr(warned, "motion is in dof x"),
	   "pch, shapes in x read in z: %s", warned ? warned : "(no warning)");
	dva_model_free(m);
}

/* Rotational DOFs: 6-DOF universal-file shapes read in ry, a dva file with
 * dof rz written and read back, and the formats without rotations refused. */
static void test_rotations(void)
{
	static const char *uff6 = "    -1\n    55\nNONE\nNONE\nNONE\nNONE\nNONE\n"
	                          "         1         2         3         8         2         6\n"
	                          "         2         4         1         1\n"
	                          "  1.20000e+01  6.00000e+02  2.00000e-02  0.00000e+00\n"
	                          "         1\n  0.00000e+00  0.00000e+00  1.00000e+00  "
	                          "1.00000e-01  2.50000e-01  0.00000e+00\n"
	                          "         2\n  0.00000e+00  0.00000e+00 -2.00000e+00  "
	                          "0.00000e+00 -7.50000e-01  0.00000e+00\n"
	                          "    -1\n";
	static const char *uff3 = "    -1\n    55\nNONE\nNONE\nNONE\nNONE\nNONE\n"
	                          "         1         2         2         8         2         3\n"
	                          "         2         4         1         1\n"
	                          "  1.20000e+01  6.00000e+02  2.00000e-02  0.00000e+00\n"
	                          "         1\n  0.00000e+00  0.00000e+00  1.00000e+00\n    -1\n";
	char p1[64];
	snprintf(p1, sizeof p1, "/tmp/t-rigid-r%d.unv", (int)getpid());
	dva_load_opts o;
	dva_load_opts_init(&o);
	o.warn = on_warn;
	o.dof = 'Y';
	o.dof_given = 1;
	dva_err e;
	FILE *f = fopen(p1, "w");
	fputs(uff6, f);
	fclose(f);
	dva_model *m = dva_io_load_model(p1, NULL, &o, &e);
	long i2 = m ? dva_model_find(m, 2) : -1;
	ok(m && m->dof == 'Y' && !strcmp(dva_dof_name(m->dof), "ry") && i2 >= 0 &&
	       dva_model_phi(m, (size_t)dva_model_find(m, 1), 0) == 0.25 &&
	       dva_model_phi(m, (size_t)i2, 0) == -0.75,
	   "6-DOF universal file read in dof ry: the ry column");
	char p2[64];
	snprintf(p2, sizeof p2, "/tmp/t-rigid-r%d.dvm", (int)getpid());
	if (m) {
		ok(dva_io_export_model(m, p2, NULL, &e) == 0, "a dof ry model exports as .dvm");
		dva_load_opts q;
		dva_load_opts_init(&q);
		dva_model *b = dva_io_load_model(p2, NULL, &q, &e);
		ok(b && b->dof == 'Y' && b->phi[1] == m->phi[1], "and reads back as dof ry%s%s",
		   b ? "" : ": ", b ? "" : e.msg);
		dva_model_free(b);
		char p3[64];
		snprintf(p3, sizeof p3, "/tmp/t-rigid-r%d.frd", (int)getpid());
		ok(dva_io_export_model(m, p3, NULL, &e) != 0 && strstr(e.msg, "dof ry"),
		   "a .frd export of rotations is refused: %s", e.msg);
		unlink(p2);
	}
	dva_model_free(m);
	f = fopen(p1, "w");
	fputs(uff3, f);
	fclose(f);
	o.dof = 'X';
	m = dva_io_load_model(p1, NULL, &o, &e);
	ok(!m && strstr(e.msg, "translations only"), "dof rx from translations only: %s",
	   m ? "(loaded)" : e.msg);
	dva_model_free(m);
	unlink(p1);
	char d = 0;
	ok(dva_dof_parse("rz", &d) == 0 && d == 'Z' && dva_dof_parse("r", &d) != 0,
	   "dof names rx ry rz");
}

/* The simply supported plate on a free support: support motion against the
 * closed form of base excitation, T = 1 + w^2 sum_j phi_j(o) L_j / (M_j d_j),
 * d_j = w_j^2 - w^2 + 2 i zeta_j w_j w, L_j = rho h int phi_j. */
static void test_plate_support(void)
{
	dva_plate_spec ps = {.lx = 1,
	                     .ly = 0.8,
	                     .h = 0.005,
	                     .E = 70e9,
	                     .nu = 0.33,
	                     .rho = 2700,
	                     .zeta = 0.02,
	                     .nx = 11,
	                     .ny = 9,
	                     .max_modes = 12};
	dva_err e;
	dva_model *fx = dva_model_plate(&ps, &e);
	ps.support_mass = 1e6 * ps.rho * ps.h * ps.lx * ps.ly;
	dva_model *m = dva_model_plate(&ps, &e);
	if (!ok(fx && m && m->nm == 13 && dva_model_nrigid(m) == 1 &&
	            m->nodes[m->nn - 1].label == 0,
	        "plate on a support: 12 plate modes and a rigid one, support node 0"))
		return;
	/* the participations of the fixed plate's modes, in its order */
	double L[12];
	for (size_t j = 0; j < 12; j++) {
		/* mode (m, n) from the shape at the grid: phi = sin(m pi x) sin(n pi y) */
		size_t best[2] = {1, 1};
		double err = INFINITY;
		for (size_t a = 1; a <= 12; a++)
			for (size_t b = 1; b <= 12; b++) {
				double d = 0;
				for (size_t i = 0; i < fx->nn; i++) {
					double v = sin((double)a * M_PI * fx->nodes[i].x / ps.lx) *
					           sin((double)b * M_PI * fx->nodes[i].y / ps.ly);
					d += fabs(v - dva_model_phi(fx, i, j));
				}
				if (d < err)
					err = d, best[0] = a, best[1] = b;
			}
		L[j] = dva_plate_participation(&ps, best[0], best[1]);
	}
	size_t out = (size_t)dva_model_find(m, 50);
	double f[] = {5, 20, fx->freq[0], 60, fx->freq[3], 150, 300};
	for (int sv = 0; sv < 2; sv++) {
		dva_excitation x = {.nin = 1,
		                    .in = {m->nn - 1},
		                    .out = out,
		                    .motion = 1,
		                    .kind = DVA_TRANSMISSIBILITY};
		double complex H[7];
		int rc = dva_response(m, NULL, 0, &x, (dva_solver)sv, f, 7, H, &e);
		double worst = rc ? INFINITY : 0;
		for (int i = 0; i < 7 && !rc; i++) {
			double w = 2 * M_PI * f[i];
			double complex t = 1;
			for (size_t j = 0; j < 12; j++) {
				double wj = 2 * M_PI * fx->freq[j];
				t += w * w * dva_model_phi(fx, (size_t)dva_model_find(fx, 50), j) *
				     L[j] /
				     (fx->mass[j] * CMPLX(wj * wj - w * w, 2 * ps.zeta * wj * w));
			}
			worst = fmax(worst, cabs(H[i] - t) / cabs(t));
		}
		ok(worst < 1e-6,
		   "%s: support motion of the plate against the base-excitation closed form, worst "
		   "relative error %.3g",
		   sv ? "full" : "fast", worst);
	}
	dva_model_free(fx);
	dva_model_free(m);
}

int main(void)
{
	test_plate_support();
	test_rotations();
	test_zero_dof();
	test_support();
	test_readers();
	test_two_mass();
	test_plate();
	test_resid_damping();
	return done_testing();
}
