/* The coupled response against closed forms (1-DOF, the classic 2-DOF
 * absorber, Den Hartog's fixed points, residual flexibility), the fast solver
 * against the full (J+N) system on random models, invariances (shape scaling,
 * reciprocity) and the reusable plan. */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/plan.h"
#include "core/response.h"
#include "tap.h"

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static double urand(void) /* [0, 1) */
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}
static size_t irand(size_t n)
{
	return (size_t)(urand() * (double)n) % n;
}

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

static dva_excitation force_at(size_t in, size_t out, dva_resp_kind kind)
{
	dva_excitation x;
	memset(&x, 0, sizeof x);
	x.nin = 1;
	x.in[0] = in;
	x.out = out;
	x.kind = kind;
	return x;
}

static double relerr(double complex a, double complex b)
{
	return cabs(a - b) / cabs(b);
}

/* 1-DOF: H = 1 / (k - w^2 m + i w c) and its derivatives, both solvers. */
static void test_sdof(void)
{
	dva_err e;
	double fn = 10, M = 2, z = 0.03;
	dva_model *m = dva_model_sdof(fn, M, z, &e);
	if (!ok(m != NULL, "sdof model"))
		return;
	double wn = 2 * M_PI * fn, k = M * wn * wn, c = 2 * z * M * wn;
	double f[] = {0, 1, 5, 9.9, 10, 10.1, 20, 100};
	size_t nf = sizeof f / sizeof f[0];
	double complex H[8];
	for (int solver = 0; solver < 2; solver++)
		for (int kind = DVA_RECEPTANCE; kind <= DVA_TRANSMISSIBILITY; kind++) {
			dva_excitation x = force_at(0, 0, (dva_resp_kind)kind);
			int rc = dva_response(m, NULL, 0, &x, (dva_solver)solver, f, nf, H, &e);
			double worst = 0;
			for (size_t i = 0; i < nf && !rc; i++) {
				double w = 2 * M_PI * f[i];
				double complex r = 1 / CMPLX(k - w * w * M, w * c), want = r;
				if (kind == DVA_MOBILITY)
					want = CMPLX(0, w) * r;
				else if (kind == DVA_ACCELERANCE)
					want = -w * w * r;
				else if (kind == DVA_TRANSMISSIBILITY)
					want = 1;
				double d = want == 0 ? cabs(H[i]) : relerr(H[i], want);
				worst = d > worst ? d : worst;
			}
			ok(!rc && worst < 1e-13, "1-DOF %s kind %d: worst relative error %.2e %s",
			   solver ? "full" : "fast", kind, worst, rc ? e.msg : "");
		}
	dva_model_free(m);
}

/* Primary m1, k1, c1 with an absorber m2, k2, c2:
 * X1/F = (k2 - w^2 m2 + i w c2) / ((k1 - w^2 m1 + i w c1)(k2 - w^2 m2 + i w c2) - w^2 m2 (k2 + i w
 * c2))... written as the determinant of the 2x2 dynamic stiffness. */
static double complex two_dof(double m1, double k1, double c1, double m2, double k2, double c2,
                              double w)
{
	double complex a = CMPLX(k1 + k2 - w * w * m1, w * (c1 + c2)), b = CMPLX(-k2, -w * c2),
	               d = CMPLX(k2 - w * w * m2, w * c2);
	return d / (a * d - b * b);
}

static void test_two_dof(void)
{
	dva_err e;
	double f1 = 12.5, m1 = 80, z1 = 0.02;
	dva_model *m = dva_model_sdof(f1, m1, z1, &e);
	double w1 = 2 * M_PI * f1, k1 = m1 * w1 * w1, c1 = 2 * z1 * m1 * w1;
	dva_absorber a = absorber(0, 4, 11.7, 0.08);
	double worst[2] = {0, 0};
	int rc = 0;
	for (int solver = 0; solver < 2; solver++)
		for (int i = 0; i <= 400 && !rc; i++) {
			double f = 5 + 0.05 * i;
			double complex H;
			dva_excitation x = force_at(0, 0, DVA_RECEPTANCE);
			rc = dva_response_at(m, &a, 1, &x, (dva_solver)solver, f, &H, &e);
			double d = relerr(H, two_dof(m1, k1, c1, a.m, a.k, a.c, 2 * M_PI * f));
			worst[solver] = d > worst[solver] ? d : worst[solver];
		}
	ok(!rc && worst[0] < 1e-12, "2-DOF absorber, fast: worst relative error %.2e", worst[0]);
	ok(!rc && worst[1] < 1e-12, "2-DOF absorber, full: worst relative error %.2e", worst[1]);
	/* the absorber's motion input: transmissibility of a base-driven 2-DOF is
	 * trivially 1 at the driven node */
	dva_excitation x = force_at(0, 0, DVA_TRANSMISSIBILITY);
	x.motion = 1;
	double complex H;
	rc = dva_response_at(m, &a, 1, &x, DVA_SOLVER_FAST, 13, &H, &e);
	ok(!rc && cabs(H - 1) < 1e-12, "motion input at the output node moves it by X");
	dva_model_free(m);
}

/* |H k| of an undamped primary (k = 1, m = 1) with an absorber of mass ratio mu,
 * frequency ratio fr and damping zeta_a, at frequency ratio g. */
static double dh_amp(dva_model *m, double mu, double fr, double za, double g)
{
	dva_err e;
	dva_absorber a = absorber(0, mu, fr / (2 * M_PI), za);
	dva_excitation x = force_at(0, 0, DVA_RECEPTANCE);
	double complex H = NAN;
	if (dva_response_at(m, &a, 1, &x, DVA_SOLVER_FAST, g / (2 * M_PI), &H, &e))
		return NAN;
	return cabs(H);
}

/* The crossing of two damping curves between g0 and g1 (bisection). */
static double crossing(dva_model *m, double mu, double fr, double z1, double z2, double g0,
                       double g1)
{
	double d0 = dh_amp(m, mu, fr, z1, g0) - dh_amp(m, mu, fr, z2, g0);
	for (int it = 0; it < 200; it++) {
		double gm = 0.5 * (g0 + g1),
		       dm = dh_amp(m, mu, fr, z1, gm) - dh_amp(m, mu, fr, z2, gm);
		if ((dm < 0) == (d0 < 0)) {
			g0 = gm;
			d0 = dm;
		} else
			g1 = gm;
	}
	return 0.5 * (g0 + g1);
}

static void test_den_hartog(void)
{
	dva_err e;
	/* primary: 1 kg, 1 N/m (f = 1/(2 pi) Hz), undamped */
	dva_model *m = dva_model_sdof(1 / (2 * M_PI), 1, 0, &e);
	double mu = 0.05, fr = 1 / (1 + mu), h = sqrt(1 + 2 / mu);
	/* Fixed points of the tuned design: g^2 = (1 -+ sqrt(mu / (2 + mu))) / (1 + mu). */
	double gp[2] = {sqrt((1 - sqrt(mu / (2 + mu))) / (1 + mu)),
	                sqrt((1 + sqrt(mu / (2 + mu))) / (1 + mu))};
	double zs[] = {0, 0.03, 0.1, sqrt(3 * mu / (8 * (1 + mu))), 0.3, 1, 10};
	for (int p = 0; p < 2; p++) {
		double worst = 0;
		for (size_t i = 0; i < sizeof zs / sizeof zs[0]; i++) {
			double d = fabs(dh_amp(m, mu, fr, zs[i], gp[p]) / h - 1);
			worst = isnan(d) || d > worst ? d : worst;
		}
		ok(worst < 1e-10,
		   "Den Hartog fixed point %c at g = %.6f: 7 damping values give |Xk/F| = "
		   "sqrt(1+2/mu) = "
		   "%.6f, worst relative deviation %.1e",
		   p ? 'Q' : 'P', gp[p], h, worst);
	}
	/* A detuned design still has two fixed points: find where the curves for
	 * zeta 0.05 and 0.4 cross and check that other dampings pass there too. */
	double frd = 0.9;
	double g1 = crossing(m, mu, frd, 0.05, 0.4, 0.7, 0.92),
	       g2 = crossing(m, mu, frd, 0.05, 0.4, 0.93, 1.3);
	double zo[] = {0.01, 0.1, 0.2, 2};
	for (int p = 0; p < 2; p++) {
		double g = p ? g2 : g1, ref = dh_amp(m, mu, frd, 0.05, g), worst = 0;
		for (size_t i = 0; i < sizeof zo / sizeof zo[0]; i++) {
			double d = fabs(dh_amp(m, mu, frd, zo[i], g) / ref - 1);
			worst = isnan(d) || d > worst ? d : worst;
		}
		ok(worst < 1e-9,
		   "detuned (f = 0.9) fixed point at g = %.6f, height %.5f: other dampings within "
		   "%.1e",
		   g, ref, worst);
	}
	dva_model_free(m);
}

/* Residual flexibility: a 1-DOF mode plus a static r at its node.
 * Bare: H = g + r. With one absorber (receptance R in series): H R / (H + R). */
static void test_residual(void)
{
	dva_err e;
	dva_model *m = dva_model_sdof(20, 3, 0.01, &e);
	m->nr = 1;
	m->resid_node = calloc(1, sizeof *m->resid_node);
	m->resid = calloc(1, sizeof *m->resid);
	m->resid[0] = 2e-6;
	ok(dva_model_finish(m, &e) == 0, "model with residual flexibility accepted");
	dva_absorber a = absorber(0, 0.2, 19, 0.05);
	double worst[2][2] = {{0}};
	for (int solver = 0; solver < 2; solver++)
		for (int with = 0; with < 2; with++)
			for (int i = 1; i <= 100; i++) {
				double f = 0.5 * i, w = 2 * M_PI * f, wn = 2 * M_PI * 20;
				double complex g = 1 / (3 *
				                        CMPLX(wn * wn - w * w, 2 * 0.01 * wn * w)) +
				                   2e-6,
				               want = g, H;
				if (with) {
					double complex R =
					    1 / CMPLX(a.k, w * a.c) - 1 / (w * w * a.m);
					want = g * R / (g + R);
				}
				dva_excitation x = force_at(0, 0, DVA_RECEPTANCE);
				if (dva_response_at(m, &a, (size_t)with, &x, (dva_solver)solver, f,
				                    &H, &e))
					H = NAN;
				double d = relerr(H, want);
				worst[solver][with] =
				    isnan(d) || d > worst[solver][with] ? d : worst[solver][with];
			}
	for (int s = 0; s < 2; s++)
		for (int w = 0; w < 2; w++)
			ok(worst[s][w] < 1e-12,
			   "residual flexibility, %s, %s: worst relative error %.1e",
			   s ? "full" : "fast", w ? "with absorber" : "bare", worst[s][w]);
	dva_model_free(m);
}

/* A random model: nn nodes, J modes, some undamped, some exact zeros in the
 * shapes; optionally residual flexibility among a few nodes. */
static dva_model *random_model(size_t nn, size_t J, int resid)
{
	dva_err e;
	dva_model *m = dva_model_new(nn, J, &e);
	for (size_t i = 0; i < nn; i++) {
		m->nodes[i].label = (long)(10 * i + 1);
		m->nodes[i].x = urand();
	}
	for (size_t j = 0; j < J; j++) {
		m->freq[j] = 2 + 200 * urand();
		m->mass[j] = 0.2 + 5 * urand();
		m->zeta[j] = urand() < 0.2 ? 0 : 0.05 * urand();
		for (size_t i = 0; i < nn; i++)
			m->phi[i * J + j] = urand() < 0.05 ? 0 : 2 * urand() - 1;
	}
	if (resid) {
		size_t nr = nn < 4 ? nn : 4;
		m->nr = nr;
		m->resid_node = calloc(nr, sizeof *m->resid_node);
		m->resid = calloc(nr * nr, sizeof *m->resid);
		for (size_t k = 0; k < nr; k++)
			m->resid_node[k] = k;
		/* symmetric positive definite: B B' / scale */
		double B[16];
		for (size_t k = 0; k < nr * nr; k++)
			B[k] = urand() - 0.5;
		for (size_t k = 0; k < nr; k++)
			for (size_t l = 0; l < nr; l++) {
				double s = k == l ? 0.1 : 0;
				for (size_t t = 0; t < nr; t++)
					s += B[k * nr + t] * B[l * nr + t];
				m->resid[k * nr + l] =
				    2e-6 *
				    s; /* like the static flexibility of modes above the band */
			}
	}
	if (dva_model_finish(m, &e)) {
		diag("random model: %s", e.msg);
		dva_model_free(m);
		return NULL;
	}
	return m;
}

static void random_excitation(const dva_model *m, dva_excitation *x, int motion, int kind)
{
	memset(x, 0, sizeof *x);
	x->nin = 1 + irand(3);
	for (size_t i = 0; i < x->nin; i++) {
		size_t p;
		int dup;
		do {
			p = irand(m->nn);
			dup = 0;
			for (size_t k = 0; k < i; k++)
				dup |= x->in[k] == p;
		} while (dup);
		x->in[i] = p;
	}
	x->out = irand(m->nn);
	x->motion = motion;
	x->kind = (dva_resp_kind)kind;
}

/* Fast vs full on random models, every kind, force and motion input. */
static void test_fast_vs_full(int resid)
{
	dva_err e;
	int cases = 0, fails = 0, errs = 0;
	double worst = 0;
	for (int motion = 0; motion < 2; motion++)
		for (int kind = DVA_RECEPTANCE; kind <= DVA_TRANSMISSIBILITY; kind++)
			for (int rep = 0; rep < 2; rep++) {
				size_t J = rep ? 300 : 1 + irand(60), nn = 6 + irand(10),
				       N = rep ? 16 : 1 + irand(16);
				dva_model *m = random_model(nn, J, resid);
				if (!m) {
					fails++;
					continue;
				}
				dva_excitation x;
				random_excitation(m, &x, motion, kind);
				dva_absorber a[16];
				for (size_t n = 0; n < N; n++) {
					/* few nodes so that absorbers share them */
					a[n] = absorber(irand(4), 0.01 + urand(), 2 + 200 * urand(),
					                urand() < 0.3 ? 0 : 0.2 * urand());
					a[n].on = urand() < 0.9;
				}
				/* random frequencies, some exactly at modes (undamped ones too) */
				double f[16];
				size_t nf = 0;
				for (; nf < 8; nf++)
					f[nf] = 1 + 220 * urand();
				for (size_t j = 0; j < J && nf < 14; j++)
					if (m->zeta[j] == 0 || j < 3)
						f[nf++] = m->freq[j];
				double complex Hs[16], Hu[16];
				int r1 = dva_response(m, a, N, &x, DVA_SOLVER_FAST, f, nf, Hs, &e);
				char m1[DVA_ERRLEN];
				memcpy(m1, e.msg, sizeof m1);
				int r2 = dva_response(m, a, N, &x, DVA_SOLVER_FULL, f, nf, Hu, &e);
				if (r1 || r2) {
					errs++;
					diag("J %zu N %zu motion %d kind %d: fast %s, full %s", J,
					     N, motion, kind, r1 ? m1 : "ok", r2 ? e.msg : "ok");
				}
				for (size_t i = 0; i < nf && !r1 && !r2; i++) {
					double d = relerr(Hs[i], Hu[i]);
					cases++;
					if (!(d <= 1e-10)) {
						fails++;
						diag("J %zu N %zu motion %d kind %d f %.9g: fast "
						     "%.12g%+.12gi full %.12g%+.12gi (%.1e)",
						     J, N, motion, kind, f[i], creal(Hs[i]),
						     cimag(Hs[i]), creal(Hu[i]), cimag(Hu[i]), d);
					}
					worst = d > worst ? d : worst;
				}
				dva_model_free(m);
			}
	ok(fails == 0 && errs == 0 && cases > 100,
	   "fast vs full%s: %d points (J up to 300, N up to 16, shared nodes, zero damping, at "
	   "modes), worst relative "
	   "difference %.1e",
	   resid ? " with residual flexibility" : "", cases, worst);
}

/* One mode, two nodes (phi 1 and 0.5): every displacement is phi times the
 * modal coordinate, with or without absorbers. Force at both nodes: the
 * transmissibility to node 1 is phi_1 / mean(phi_in) = 4/3. Motion X at
 * node 2: node 1 moves by phi_1 / phi_2 X = 2 X, so H = 2 (iw)^k. */
static void test_one_mode_kinds(void)
{
	dva_err e;
	dva_model *m = dva_model_new(2, 1, &e);
	m->nodes[0].label = 1;
	m->nodes[1].label = 2;
	m->freq[0] = 8;
	m->mass[0] = 3;
	m->zeta[0] = 0.02;
	m->phi[0] = 1;
	m->phi[1] = 0.5;
	dva_model_finish(m, &e);
	dva_absorber a[2] = {absorber(1, 0.2, 7.5, 0.1), absorber(0, 0.1, 9, 0)};
	double f[5] = {0, 2, 7.9, 8, 30};
	double worst = 0;
	int rc = 0;
	for (int s = 0; s < 2; s++)
		for (size_t na = 0; na <= 2; na++) {
			dva_excitation x = {
			    .nin = 2, .in = {0, 1}, .out = 0, .kind = DVA_TRANSMISSIBILITY};
			double complex H[5];
			rc |= dva_response(m, a, na, &x, (dva_solver)s, f, 5, H, &e);
			for (int i = 0; i < 5 && !rc; i++)
				worst = fmax(worst, relerr(H[i], 4.0 / 3));
			for (int kind = DVA_RECEPTANCE; kind <= DVA_TRANSMISSIBILITY; kind++) {
				dva_excitation y = {.nin = 1,
				                    .in = {1},
				                    .out = 0,
				                    .motion = 1,
				                    .kind = (dva_resp_kind)kind};
				rc |= dva_response(m, a, na, &y, (dva_solver)s, f, 5, H, &e);
				for (int i = 0; i < 5 && !rc; i++) {
					double w = 2 * M_PI * f[i];
					double complex want = kind == DVA_MOBILITY ? CMPLX(0, 2 * w)
					                      : kind == DVA_ACCELERANCE ? -2 * w * w
					                                                : 2;
					worst = fmax(worst,
					             want == 0 ? cabs(H[i]) : relerr(H[i], want));
				}
			}
		}
	ok(!rc && worst < 1e-12,
	   "one mode: force at 2 inputs gives T = phi_o / mean phi_in; motion gives phi_o / phi_in "
	   "(iw)^k, with 0-2 "
	   "absorbers, both solvers (%.1e) %s",
	   worst, rc ? e.msg : "");
	dva_model_free(m);
}

/* Undamped mode excited at its frequency without an absorber: an error, not NaN. */
static void test_infinite(void)
{
	dva_err e;
	dva_model *m = dva_model_sdof(10, 1, 0, &e);
	dva_excitation x = force_at(0, 0, DVA_RECEPTANCE);
	double f = 10;
	double complex H;
	for (int s = 0; s < 2; s++) {
		e.msg[0] = 0;
		int rc = dva_response(m, NULL, 0, &x, (dva_solver)s, &f, 1, &H, &e);
		ok(rc == 0 && isinf(creal(H)),
		   "%s: undamped resonance without absorber: the response is infinite (%g)",
		   s ? "full" : "fast", creal(H));
		x.kind = DVA_TRANSMISSIBILITY;
		rc = dva_response(m, NULL, 0, &x, (dva_solver)s, &f, 1, &H, &e);
		ok(rc == 0 && cabs(H - 1) < 1e-15,
		   "%s: its transmissibility under force is the limit phi_o / phi_i = 1 (%g)",
		   s ? "full" : "fast", creal(H));
		x.kind = DVA_RECEPTANCE;
	}
	/* two undamped modes, at the first one's frequency: infinite where mode 1
	 * moves, finite at its node; transmissibility the ratio of the shapes */
	dva_model *m2 = dva_model_new(3, 2, &e);
	for (size_t i = 0; i < 3; i++)
		m2->nodes[i].label = (long)i + 1;
	m2->freq[0] = 10, m2->freq[1] = 17, m2->mass[0] = 2, m2->mass[1] = 3;
	double ph[3][2] = {{1, 0.5}, {0.4, -1}, {0, 0.7}};
	for (size_t i = 0; i < 3; i++)
		for (size_t j = 0; j < 2; j++)
			m2->phi[i * 2 + j] = ph[i][j];
	m2->dof = 'z';
	dva_model_finish(m2, &e);
	for (int s = 0; s < 2; s++) {
		dva_excitation y = force_at(0, 1, DVA_RECEPTANCE);
		double complex h1, h2, h3;
		int r1 = dva_response(m2, NULL, 0, &y, (dva_solver)s, &f, 1, &h1, &e);
		y.out = 2;
		int r2 = dva_response(m2, NULL, 0, &y, (dva_solver)s, &f, 1, &h2, &e);
		double w = 2 * M_PI * f, w2 = 2 * M_PI * 17;
		double complex want = ph[0][1] * ph[2][1] / (3 * (w2 * w2 - w * w));
		y.out = 1, y.kind = DVA_TRANSMISSIBILITY;
		int r3 = dva_response(m2, NULL, 0, &y, (dva_solver)s, &f, 1, &h3, &e);
		ok(!r1 && !r2 && !r3 && isinf(creal(h1)) && relerr(h2, want) < 1e-13 &&
		       cabs(h3 - ph[1][0] / ph[0][0]) < 1e-15,
		   "%s, two undamped modes at f_1: H_21 inf, H_31 (node of mode 1) %.3e off, T_21 "
		   "= "
		   "phi_1(2)/phi_1(1) (%g)",
		   s ? "full" : "fast", relerr(h2, want), creal(h3));
	}
	dva_model_free(m2);
	/* with an absorber on it the response is finite (the absorber holds the mode) */
	dva_absorber a = absorber(0, 0.05, 9, 0.1);
	double complex H2[2];
	int r1 = dva_response(m, &a, 1, &x, DVA_SOLVER_FAST, &f, 1, &H2[0], &e);
	int r2 = dva_response(m, &a, 1, &x, DVA_SOLVER_FULL, &f, 1, &H2[1], &e);
	double w = 2 * M_PI * f;
	double complex want = 1 / (1 / (1 / CMPLX(a.k, w * a.c) - 1 / (w * w * a.m)));
	ok(!r1 && !r2 && relerr(H2[0], want) < 1e-12 && relerr(H2[1], want) < 1e-12,
	   "undamped resonance held by an absorber: H = R, fast %.3e full %.3e",
	   relerr(H2[0], want), relerr(H2[1], want));
	dva_model_free(m);
}

/* Scaling phi_j by s and M_j by s^2 changes nothing. */
static void test_scaling(void)
{
	dva_model *m = random_model(8, 40, 0);
	dva_err e;
	dva_model *s = dva_model_copy(m, &e);
	for (size_t j = 0; j < m->nm; j++) {
		double k = 0.1 + 10 * urand() * (urand() < 0.5 ? -1 : 1);
		s->mass[j] *= k * k;
		for (size_t i = 0; i < m->nn; i++)
			s->phi[i * m->nm + j] *= k;
	}
	dva_absorber a[3] = {absorber(1, 0.3, 40, 0.05), absorber(2, 0.2, 80, 0.1),
	                     absorber(1, 0.1, 120, 0)};
	double f[50];
	for (int i = 0; i < 50; i++)
		f[i] = 3 + 4.1 * i;
	double worst = 0;
	int rc = 0;
	for (int kind = DVA_RECEPTANCE; kind <= DVA_TRANSMISSIBILITY; kind++) {
		dva_excitation x = force_at(3, 5, (dva_resp_kind)kind);
		double complex H1[50], H2[50];
		rc |= dva_response(m, a, 3, &x, DVA_SOLVER_FAST, f, 50, H1, &e);
		rc |= dva_response(s, a, 3, &x, DVA_SOLVER_FAST, f, 50, H2, &e);
		for (int i = 0; i < 50 && !rc; i++) {
			double d = relerr(H2[i], H1[i]);
			worst = d > worst ? d : worst;
		}
	}
	ok(!rc && worst < 1e-11,
	   "scaling phi_j by s and M_j by s^2 leaves the response unchanged (%.1e)", worst);
	dva_model_free(m);
	dva_model_free(s);
}

/* Reciprocity: force at i, response at o equals force at o, response at i. */
static void test_reciprocity(void)
{
	dva_model *m = random_model(10, 80, 1);
	dva_err e;
	dva_absorber a[4] = {absorber(0, 0.3, 40, 0.05), absorber(3, 0.2, 80, 0.1),
	                     absorber(0, 0.1, 120, 0), absorber(7, 0.4, 15, 0.02)};
	double f[60];
	for (int i = 0; i < 60; i++)
		f[i] = 1 + 3.3 * i;
	double worst = 0;
	int rc = 0;
	for (int s = 0; s < 2; s++) {
		dva_excitation x1 = force_at(2, 6, DVA_RECEPTANCE),
		               x2 = force_at(6, 2, DVA_RECEPTANCE);
		double complex H1[60], H2[60];
		rc |= dva_response(m, a, 4, &x1, (dva_solver)s, f, 60, H1, &e);
		rc |= dva_response(m, a, 4, &x2, (dva_solver)s, f, 60, H2, &e);
		for (int i = 0; i < 60 && !rc; i++) {
			double d = relerr(H2[i], H1[i]);
			worst = d > worst ? d : worst;
		}
	}
	ok(!rc && worst < 1e-11,
	   "reciprocity H_oi = H_io with absorbers and residual flexibility (%.1e)", worst);
	dva_model_free(m);
}

/* The plan gives what dva_response gives, while absorbers change and move. */
static void test_plan(void)
{
	dva_model *m = random_model(12, 120, 1);
	dva_err e;
	double f[300];
	for (int i = 0; i < 300; i++)
		f[i] = 1 + 0.7 * i;
	for (int motion = 0; motion < 2; motion++) {
		dva_excitation x;
		random_excitation(m, &x, motion, DVA_TRANSMISSIBILITY);
		dva_excitation xp = x; /* the plan keeps its own copy: spoil this one */
		dva_plan *p =
		    dva_plan_new(&(dva_plan_spec){.model = m, .x = &xp, .f_hz = f, .nf = 300}, &e);
		memset(&xp, 0xff, sizeof xp);
		if (!ok(p != NULL, "plan created (%s input)", motion ? "motion" : "force"))
			continue;
		if (motion)
			dva_plan_set_cache(p,
			                   40000); /* a few rows: flushes every few evaluations */
		double worst = 0;
		int rc = 0;
		for (int it = 0; it < 30 && !rc; it++) {
			size_t N = irand(9);
			dva_absorber a[8];
			for (size_t n = 0; n < N; n++)
				a[n] = absorber(irand(m->nn), 0.01 + urand(), 2 + 200 * urand(),
				                0.2 * urand());
			double complex H1[300], H2[300];
			rc |= dva_plan_eval(p, a, N, H1, &e);
			rc |= dva_response(m, a, N, &x, DVA_SOLVER_FAST, f, 300, H2, &e);
			for (int i = 0; i < 300 && !rc; i++) {
				double d = relerr(H1[i], H2[i]);
				worst = d > worst ? d : worst;
			}
			double complex h;
			rc |= dva_plan_eval_at(p, a, N, f[it * 7], &h, &e);
			if (!rc) {
				double d = relerr(h, H2[it * 7]);
				worst = d > worst ? d : worst;
			}
		}
		ok(!rc && worst < 1e-10,
		   "plan vs dva_response over 30 changing absorber sets (%s input%s): %.1e %s",
		   motion ? "motion" : "force", motion ? ", tiny cache" : "", worst,
		   rc ? e.msg : "");
		dva_plan_free(p);
	}
	dva_model_free(m);
}

static void test_validation(void)
{
	dva_err e;
	dva_model *m = dva_model_sdof(10, 1, 0.02, &e);
	double f = 5, bad = -1;
	double complex H;
	dva_excitation x = force_at(0, 0, DVA_RECEPTANCE);
	const double masses[] = {0, -1, NAN};
	for (int i = 0; i < 3; i++) {
		dva_absorber a = absorber(0, 1, 9, 0.1);
		strcpy(a.name, "T1");
		a.m = masses[i];
		e.msg[0] = 0;
		int rc = dva_response(m, &a, 1, &x, DVA_SOLVER_FAST, &f, 1, &H, &e);
		ok(rc == -1 && strstr(e.msg, "T1") && strstr(e.msg, "mass"),
		   "absorber mass %g rejected: %s", masses[i], e.msg);
	}
	dva_absorber a = absorber(5, 1, 9, 0.1);
	ok(dva_response(m, &a, 1, &x, DVA_SOLVER_FAST, &f, 1, &H, &e) == -1 &&
	       strstr(e.msg, "node"),
	   "absorber off the model rejected: %s", e.msg);
	a = absorber(0, 1, 9, 0.1);
	a.c = -1;
	ok(dva_response(m, &a, 1, &x, DVA_SOLVER_FAST, &f, 1, &H, &e) == -1,
	   "negative damping rejected: %s", e.msg);
	ok(dva_response(m, NULL, 0, &x, DVA_SOLVER_FAST, &bad, 1, &H, &e) == -1,
	   "negative frequency rejected: %s", e.msg);
	x.out = 3;
	ok(dva_response(m, NULL, 0, &x, DVA_SOLVER_FAST, &f, 1, &H, &e) == -1,
	   "output off the model rejected: %s", e.msg);
	x = force_at(0, 0, DVA_RECEPTANCE);
	x.nin = 0;
	ok(dva_response(m, NULL, 0, &x, DVA_SOLVER_FAST, &f, 1, &H, &e) == -1,
	   "no input rejected: %s", e.msg);
	dva_model *big = dva_model_new(1, 4200, &e);
	big->nodes[0].label = 1;
	for (size_t j = 0; j < 4200; j++) {
		big->freq[j] = 1 + (double)j;
		big->mass[j] = 1;
		big->zeta[j] = 0.01;
		big->phi[j] = 1;
	}
	dva_model_finish(big, &e);
	x = force_at(0, 0, DVA_RECEPTANCE);
	ok(dva_response(big, NULL, 0, &x, DVA_SOLVER_FULL, &f, 1, &H, &e) == -1 &&
	       strstr(e.msg, "fast solver"),
	   "full solver refuses a system too large for memory: %s", e.msg);
	ok(dva_response(big, NULL, 0, &x, DVA_SOLVER_FAST, &f, 1, &H, &e) == 0,
	   "the fast solver takes it");
	dva_model_free(big);
	dva_model_free(m);
}

static void test_grid(void)
{
	dva_err e;
	double *f;
	size_t n;
	dva_grid g = {.fmin = 1, .fmax = 2, .step = 0.1};
	ok(!dva_grid_make(&g, &f, &n, &e) && n == 11 && fabs(f[10] - 2) < 1e-12 &&
	       fabs(f[3] - 1.3) < 1e-12,
	   "linear grid by step: 11 points 1..2");
	free(f);
	g = (dva_grid){.fmin = 0, .fmax = 50, .points = 501};
	ok(!dva_grid_make(&g, &f, &n, &e) && n == 501 && f[500] == 50 && fabs(f[1] - 0.1) < 1e-14,
	   "linear grid by points");
	free(f);
	g = (dva_grid){.fmin = 1, .fmax = 1000, .points = 4, .log = 1};
	ok(!dva_grid_make(&g, &f, &n, &e) && n == 4 && fabs(f[1] - 10) < 1e-12 &&
	       fabs(f[2] - 100) < 1e-10 && f[3] == 1000,
	   "logarithmic grid by points: 1 10 100 1000");
	free(f);
	g = (dva_grid){.fmin = 1, .fmax = 100, .step = 10, .log = 1};
	ok(!dva_grid_make(&g, &f, &n, &e) && n == 21 && fabs(f[10] - 10) < 1e-12 &&
	       fabs(f[20] - 100) < 1e-10,
	   "logarithmic grid by points per decade");
	free(f);
	g = (dva_grid){.fmin = 0, .fmax = 10, .points = 5, .log = 1};
	ok(dva_grid_make(&g, &f, &n, &e) == -1, "log grid from 0 rejected: %s", e.msg);
	g = (dva_grid){.fmin = 5, .fmax = 1, .step = 1};
	ok(dva_grid_make(&g, &f, &n, &e) == -1, "reversed grid rejected: %s", e.msg);
	g = (dva_grid){.fmin = 1, .fmax = 5, .step = 0};
	ok(dva_grid_make(&g, &f, &n, &e) == -1, "zero step rejected: %s", e.msg);
}

/* The watch: a cancel callback stops either solver between frequencies (the
 * full one after exactly k, the fast one at the block boundary before the
 * k-th), the call returns DVA_CANCELLED with `done` and the values computed
 * so far equal to the uncancelled ones; progress rises to 1 without a cancel.
 * The sanitizer build checks that nothing leaks on the way out. */
typedef struct watch_probe {
	size_t polls, stop_at, nprog;
	double last_frac;
	int monotone;
} watch_probe;

static int probe_cancel(void *data)
{
	watch_probe *p = data;
	return ++p->polls > p->stop_at;
}

static void probe_progress(void *data, double frac)
{
	watch_probe *p = data;
	if (frac < p->last_frac || frac > 1)
		p->monotone = 0;
	p->last_frac = frac;
	p->nprog++;
}

static void test_cancel(void)
{
	dva_err e;
	dva_model *m = random_model(12, 80, 0);
	if (!ok(m != NULL, "model for the cancel test"))
		return;
	dva_absorber a[3] = {absorber(1, 0.05, 40, 0.05), absorber(4, 0.03, 90, 0.08),
	                     absorber(7, 0.02, 150, 0.1)};
	dva_excitation x = force_at(2, 5, DVA_RECEPTANCE);
	size_t nf = 300;
	double *f = malloc(nf * sizeof *f);
	double complex *ref = malloc(nf * sizeof *ref), *H = malloc(nf * sizeof *H);
	for (size_t i = 0; i < nf; i++)
		f[i] = 1 + 0.7 * (double)i;
	for (int solver = DVA_SOLVER_FAST; solver <= DVA_SOLVER_FULL; solver++) {
		const char *name = solver == DVA_SOLVER_FULL ? "full" : "fast";
		int rc = dva_response(m, a, 3, &x, (dva_solver)solver, f, nf, ref, &e);
		ok(rc == 0, "%s: reference response (%s)", name, rc ? e.msg : "ok");
		/* full: polled before every frequency, so a cancel on the 38th poll
		 * stops after 37; fast: polled before each block of 64, so a cancel
		 * on the third poll stops after 128 */
		size_t k = solver == DVA_SOLVER_FULL ? 37 : 2,
		       want = solver == DVA_SOLVER_FULL ? 37 : 128;
		watch_probe p = {.stop_at = k, .monotone = 1};
		dva_resp_watch w = {.cancel = probe_cancel, .progress = probe_progress, .data = &p};
		for (size_t i = 0; i < nf; i++)
			H[i] = NAN;
		rc = dva_response_watched(m, a, 3, &x, (dva_solver)solver, f, nf, H, &w, &e);
		ok(rc == DVA_CANCELLED && w.done == want && strstr(e.msg, "interrupted"),
		   "%s: cancelled after %zu of %zu frequencies (rc %d, done %zu: %s)", name, want,
		   nf, rc, w.done, e.msg);
		double worst = 0;
		for (size_t i = 0; i < w.done; i++)
			if (relerr(H[i], ref[i]) > worst)
				worst = relerr(H[i], ref[i]);
		ok(worst == 0 && (w.done == nf || isnan(creal(H[w.done]))),
		   "%s: the values done match the uncancelled run exactly, the rest untouched",
		   name);
		ok(p.nprog == k && p.monotone &&
		       fabs(p.last_frac - (double)want / (double)nf) < 1e-15,
		   "%s: progress after each step up to the cancel (%zu calls, last %.4f)", name,
		   p.nprog, p.last_frac);
		/* no cancel: progress reaches 1 and the result is the reference */
		p = (watch_probe){.stop_at = (size_t)-1, .monotone = 1};
		rc = dva_response_watched(m, a, 3, &x, (dva_solver)solver, f, nf, H, &w, &e);
		worst = 0;
		for (size_t i = 0; i < nf; i++)
			if (relerr(H[i], ref[i]) > worst)
				worst = relerr(H[i], ref[i]);
		ok(rc == 0 && w.done == nf && p.last_frac == 1 && p.monotone && worst == 0,
		   "%s: watched without a cancel: the same result, progress ends at 1", name);
		/* a cancel already pending: nothing is computed */
		p = (watch_probe){.stop_at = 0, .monotone = 1};
		rc = dva_response_watched(m, a, 3, &x, (dva_solver)solver, f, nf, H, &w, &e);
		ok(rc == DVA_CANCELLED && w.done == 0 && p.nprog == 0,
		   "%s: a pending cancel stops before the first frequency", name);
	}
	free(f);
	free(ref);
	free(H);
	dva_model_free(m);
}

int main(void)
{
	test_sdof();
	test_two_dof();
	test_den_hartog();
	test_residual();
	test_infinite();
	test_one_mode_kinds();
	test_fast_vs_full(0);
	test_fast_vs_full(1);
	test_scaling();
	test_reciprocity();
	test_plan();
	test_validation();
	test_grid();
	test_cancel();
	return done_testing();
}
