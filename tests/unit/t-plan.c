/* The design plan against the core's coupled response (dva_response, both
 * the fast and the full Eq. 5-6 solver): every response kind, force and motion
 * input with two input nodes, three absorbers, with and without residual
 * flexibility, and on mistuned copies of the structure (frequencies scaled). */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "beam.h"
#include "core/plan.h"
#include "core/response.h"
#include "tap.h"

/* The grounded primary (m1, k1 = m1 w1^2, undamped) with an absorber (m2, k2,
 * c2) under a unit force on the primary, by hand: x1 = (z2 - w^2 m2) / det,
 * det = (k1 + z2 - w^2 m1)(z2 - w^2 m2) - z2^2, z2 = k2 + i w c2. */
static double complex two_mass(double w, double m1, double k1, const dva_absorber *a)
{
	double complex z2 = CMPLX(a->k, w * a->c), t = z2 - w * w * a->m;
	return t / ((k1 + z2 - w * w * m1) * t - z2 * z2);
}

/* An undamped primary with a grid point exactly on its mode (and, in a
 * mistuned scenario, on the scaled mode): the coupled response there is
 * finite and equals the two-mass solution; the bare one is infinite on the
 * mode. The design plan (fixed candidates) and the grown plan alike; and the
 * support model under its prescribed motion, on the free-free elastic mode. */
static void undamped_on_grid(void)
{
	dva_err e;
	dva_model *m = dva_model_sdof(10, 100, 0, &e);
	enum { NF = 8001 };
	static double f[NF];
	static double complex H[NF], B[NF], G[NF];
	for (int i = 0; i < NF; i++)
		f[i] = 6 + 8.0 * i / (NF - 1); /* f[4000] = 10 Hz, f[4500] = 10.5 Hz */
	dva_absorber a = {.node = 0, .m = 5, .on = 1, .mode = -1};
	dva_absorber_set_tuning(&a, 10 / 1.05, 0.13);
	dva_excitation x = {.nin = 1, .in = {0}, .out = 0, .kind = DVA_RECEPTANCE};
	size_t cand = 0;
	double sc[2] = {1, 1.05};
	dva_plan_spec ps = {
	    .model = m, .x = &x, .f_hz = f, .nf = NF, .cand = &cand, .nc = 1, .scale = sc, .ns = 2};
	dva_plan *p = dva_plan_new(&ps, &e);
	dva_plan_spec gs = {.model = m, .x = &x, .f_hz = f, .nf = NF};
	dva_plan *g = dva_plan_new(&gs, &e);
	int rc = !p || !g || dva_plan_response(p, 0, &a, 1, H) ||
	         dva_plan_response(p, 0, NULL, 0, B) || dva_plan_eval(g, &a, 1, G, &e);
	double err = 0, errg = 0, errb = 0;
	for (int i = 0; i < NF && !rc; i++) {
		double w = 2 * M_PI * f[i], w1 = 2 * M_PI * 10;
		double complex ex = two_mass(w, 100, 100 * w1 * w1, &a);
		err = fmax(err, cabs(H[i] - ex) / cabs(ex));
		errg = fmax(errg, cabs(G[i] - ex) / cabs(ex));
		if (i != 4000)
			errb = fmax(errb, cabs(B[i] - 1 / (100 * (w1 * w1 - w * w))) *
			                      fabs(100 * (w1 * w1 - w * w)));
	}
	ok(!rc && err < 1e-12 && errg < 1e-12,
	   "undamped primary, 10 Hz on the grid: design plan %.1e, grown plan %.1e off the "
	   "two-mass "
	   "solution (at 10 Hz: |H| %.6g, exact %.6g)",
	   err, errg, rc ? 0 : cabs(H[4000]),
	   cabs(two_mass(2 * M_PI * 10, 100, 100 * pow(2 * M_PI * 10, 2), &a)));
	ok(!rc && isinf(creal(B[4000])) && errb < 1e-12,
	   "bare: infinite on the mode, 1 / (k - w^2 m) elsewhere (%.1e)", errb);
	/* the mistuned copy: primary at 10.5 Hz, on the grid too */
	rc = !p || dva_plan_response(p, 1, &a, 1, H);
	err = 0;
	for (int i = 0; i < NF && !rc; i++) {
		double w = 2 * M_PI * f[i], w1 = 2 * M_PI * 10.5;
		double complex ex = two_mass(w, 100, 100 * w1 * w1, &a);
		err = fmax(err, cabs(H[i] - ex) / cabs(ex));
	}
	ok(!rc && err < 1e-11, "scenario 1.05: primary at 10.5 Hz on the grid, %.1e off", err);
	dva_plan_free(p), dva_plan_free(g);
	dva_model_free(m);

	/* base excitation: the support's motion prescribed, a grid point on the free
	 * modes' elastic frequency and on the grounded one (10 Hz) */
	m = dva_model_sdof_support(10, 100, 0, 400, &e);
	double fe = m->freq[1];
	double f2[5] = {9, 10, 11, fe, 13};
	dva_excitation y = {
	    .nin = 1, .in = {0}, .out = 1, .motion = 1, .kind = DVA_TRANSMISSIBILITY};
	dva_absorber b = a;
	b.node = 1;
	size_t c1 = 1;
	dva_plan_spec ys = {.model = m, .x = &y, .f_hz = f2, .nf = 5, .cand = &c1, .nc = 1};
	p = dva_plan_new(&ys, &e);
	ys.nc = 0;
	g = dva_plan_new(&ys, &e);
	double complex Hs[5], Gs[5], Rs[5];
	rc = !p || !g || dva_plan_response(p, 0, &b, 1, Hs) || dva_plan_eval(g, &b, 1, Gs, &e) ||
	     dva_response(m, &b, 1, &y, DVA_SOLVER_FULL, f2, 5, Rs, &e);
	err = 0;
	for (int i = 0; i < 5 && !rc; i++) {
		/* x1 / xb = k1 / (k1 - w^2 m1 + Za), Za the absorber's dynamic stiffness */
		double w = 2 * M_PI * f2[i], k1 = 100 * pow(2 * M_PI * 10, 2);
		double complex z2 = CMPLX(b.k, w * b.c),
		               za = -w * w * b.m * z2 / (z2 - w * w * b.m);
		double complex ex = k1 / (k1 - w * w * 100 + za);
		err = fmax(err, fmax(cabs(Hs[i] - ex), fmax(cabs(Gs[i] - ex), cabs(Rs[i] - ex))) /
		                    cabs(ex));
	}
	ok(!rc && err < 1e-11,
	   "support motion, undamped, grid points on %.4g Hz (free-free) and 10 Hz: plans and the "
	   "full solver %.1e off the base-excited closed form%s%s",
	   fe, err, rc ? ": " : "", rc ? e.msg : "");
	dva_plan_free(p), dva_plan_free(g);
	dva_model_free(m);
}

int main(void)
{
	dva_err e;
	dva_model *m = beam_model(21, 6);
	size_t cand[] = {3, 5, 9, 14};
	double f[300];
	for (int i = 0; i < 300; i++)
		f[i] = 5 + 0.25 * i;
	dva_absorber ab[3] = {{.name = "a", .node = 5, .m = 0.05, .on = 1, .mode = -1},
	                      {.name = "b", .node = 14, .m = 0.03, .on = 1, .mode = -1},
	                      {.name = "c", .node = 5, .m = 0.02, .on = 1, .mode = -1}};
	const double fa[3] = {38, 41, 90}, za[3] = {0.1, 0.05, 0.08};
	for (int k = 0; k < 3; k++) {
		double w = 2 * M_PI * fa[k];
		ab[k].k = ab[k].m * w * w, ab[k].c = 2 * ab[k].m * w * za[k];
	}
	for (int resid = 0; resid <= 1; resid++) {
		if (resid) {
			/* a residual flexibility among nodes 3, 5, 7, 14 */
			static size_t rn[4] = {2, 5, 7, 14};
			static double rm[16];
			for (int a = 0; a < 4; a++)
				for (int b = 0; b < 4; b++)
					rm[a * 4 + b] =
					    (a == b ? 2e-4 : 5e-5) * (1 + 0.1 * (a + b));
			m->nr = 4, m->resid_node = rn, m->resid = rm;
		}
		for (int motion = 0; motion <= 1; motion++)
			for (int kind = DVA_RECEPTANCE; kind <= DVA_TRANSMISSIBILITY; kind++) {
				dva_excitation x = {.nin = 2,
				                    .in = {2, 16},
				                    .out = 7,
				                    .kind = kind,
				                    .motion = motion};
				dva_plan_spec ps = {.model = m,
				                    .x = &x,
				                    .f_hz = f,
				                    .nf = 300,
				                    .cand = cand,
				                    .nc = 4};
				dva_plan *p = dva_plan_new(&ps, &e);
				ps.full_pairs = -1;
				dva_plan *q = dva_plan_new(&ps, &e);
				double complex H[300], R[300], Rf[300], Hq[300];
				for (int n = 0; n <= 3; n += 3) {
					int ok1 = dva_plan_response(p, 0, ab, (size_t)n, H) == 0 &&
					          dva_plan_response(q, 0, ab, (size_t)n, Hq) == 0;
					int ok2 = dva_response(m, ab, (size_t)n, &x,
					                       DVA_SOLVER_FAST, f, 300, R, &e) == 0;
					int ok3 =
					    dva_response(m, ab, (size_t)n, &x, DVA_SOLVER_FULL, f,
					                 300, Rf, &e) == 0;
					double err = 0, errf = 0, errq = 0;
					for (int i = 0; i < 300; i++) {
						err = fmax(err, cabs(H[i] - R[i]) / cabs(R[i]));
						errf = fmax(errf, cabs(H[i] - Rf[i]) / cabs(Rf[i]));
						errq = fmax(errq, cabs(H[i] - Hq[i]) / cabs(H[i]));
					}
					ok(ok1 && ok2 && ok3 && err < 1e-9 && errf < 1e-8 &&
					       errq < 1e-12,
					   "resid %d motion %d kind %d absorbers %d: plan vs fast "
					   "%.1e, vs full %.1e, pairs on the fly %.1e",
					   resid, motion, kind, n, err, errf, errq);
				}
				dva_plan_free(p), dva_plan_free(q);
			}
		m->nr = 0, m->resid_node = NULL, m->resid = NULL;
	}
	/* a mistuned copy equals the model with every frequency scaled */
	dva_excitation x = {.nin = 1, .in = {2}, .out = 7, .kind = DVA_ACCELERANCE};
	double sc[2] = {0.95, 1.05};
	dva_plan_spec ps = {
	    .model = m, .x = &x, .f_hz = f, .nf = 300, .cand = cand, .nc = 4, .scale = sc, .ns = 2};
	dva_plan *p = dva_plan_new(&ps, &e);
	for (int s = 0; s < 2; s++) {
		dva_model *m2 = beam_model(21, 6);
		for (int j = 0; j < 6; j++)
			m2->freq[j] *= sc[s];
		double complex H[300], R[300];
		dva_plan_response(p, (size_t)s, ab, 3, H);
		dva_response(m2, ab, 3, &x, DVA_SOLVER_FAST, f, 300, R, &e);
		double err = 0;
		for (int i = 0; i < 300; i++)
			err = fmax(err, cabs(H[i] - R[i]) / cabs(R[i]));
		ok(err < 1e-9, "scenario scale %.2f equals the scaled model (%.1e)", sc[s], err);
		beam_free(m2);
	}
	dva_plan_free(p);
	beam_free(m);
	undamped_on_grid();
	return done_testing();
}
