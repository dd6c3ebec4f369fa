/* The optimiser against the known multi-absorber optima on an undamped 1-DOF
 * primary (REFERENCES.md section 1: total mass ratio 0.05, minimax peak of
 * |X k/F|: N=2 5.695, N=3 5.407, derived by multi-start optimisation), the
 * single-absorber H-infinity optimum, repeatability with the same seed, and
 * several starts: the best of the single-seed runs, whatever the thread count.
 * The final peaks are measured independently with dva_sdof_peak. */
#include <math.h>
#include <string.h>

#include "core/optimize.h"
#include "core/tuning-rules.h"
#include "tap.h"

/* a 1-DOF primary: w_s = 1 rad/s, mass 1, so that |X k/F| is the receptance */
static double freq1 = 1 / (2 * M_PI), mass1 = 1, zeta1 = 0, phi1 = 1;
static dva_node node1 = {1, 0, 0, 0};
static dva_model sdof = {.nn = 1,
                         .nm = 1,
                         .nodes = &node1,
                         .freq = &freq1,
                         .mass = &mass1,
                         .zeta = &zeta1,
                         .phi = &phi1,
                         .dof = 'z'};

static dva_plan *plan_sdof(double *f, size_t nf, dva_err *e)
{
	dva_excitation x = {.nin = 1, .in = {0}, .out = 0, .kind = DVA_RECEPTANCE};
	size_t cand = 0;
	dva_plan_spec ps = {.model = &sdof, .x = &x, .f_hz = f, .nf = nf, .cand = &cand, .nc = 1};
	return dva_plan_new(&ps, e);
}

static double true_peak(const dva_tuning *a, size_t n)
{
	double mu[8], f[8], z[8];
	for (size_t k = 0; k < n; k++)
		mu[k] = a[k].m, f[k] = a[k].f * 2 * M_PI, z[k] = a[k].zeta;
	return dva_sdof_peak(0, n, mu, f, z, 0.5, 1.5, 20000, NULL);
}

static int run(size_t n, unsigned long seed, dva_tuning *out, dva_opt_result *r, const dva_plan *p)
{
	dva_err e;
	dva_tuning init[8];
	for (size_t k = 0; k < n; k++)
		init[k] = (dva_tuning){0, freq1 * (0.9 + 0.1 * (double)k / (double)n), 0.05,
		                       0.05 / (double)n};
	dva_opt_spec s = {.plan = p,
	                  .n = n,
	                  .init = init,
	                  .vary_freq = 1,
	                  .vary_zeta = 1,
	                  .vary_mass = 1,
	                  .fmin = 0.7 * freq1,
	                  .fmax = 1.2 * freq1,
	                  .zmin = 0.003,
	                  .zmax = 0.5,
	                  .mshare_min = 0.25,
	                  .obj = DVA_OBJ_PEAK,
	                  .seed = seed};
	int rc = dva_optimize(&s, out, r, &e);
	if (rc)
		diag("%s", e.msg);
	return rc;
}

static int stop_after(void *data)
{
	int *n = data;
	return ++*n > 300;
}

int main(void)
{
	dva_err e;
	/* frequency grid over the two peaks */
	size_t nf = 1201;
	double f[1201];
	for (size_t i = 0; i < nf; i++)
		f[i] = freq1 * (0.7 + 0.6 * (double)i / (double)(nf - 1));
	dva_plan *p = plan_sdof(f, nf, &e);
	ok(p != NULL, "plan");

	/* the plan against the closed-form 2-DOF response */
	double complex H[1201];
	dva_absorber one = {.node = 0, .m = 0.05, .on = 1, .mode = -1};
	one.k = 0.05 * 0.95 * 0.95, one.c = 2 * 0.05 * 0.95 * 0.1;
	dva_plan_response(p, 0, &one, 1, H);
	double mu = 0.05, fa = 0.95, za = 0.1, maxerr = 0;
	for (size_t i = 0; i < nf; i++) {
		double a = dva_sdof_amp(f[i] * 2 * M_PI, 0, 1, &mu, &fa, &za);
		maxerr = fmax(maxerr, fabs(cabs(H[i]) - a) / a);
	}
	/* a grid point falls on the undamped mode: carried explicitly, exact there too */
	ok(maxerr < 1e-12, "plan response equals the 2-DOF closed form (max rel err %.2e)", maxerr);

	dva_tuning out[8], out2[8];
	dva_opt_result r, r2;
	/* one absorber: the optimum is Nishihara-Asami's */
	ok(run(1, 1, out, &r, p) == 0, "optimize 1 absorber");
	double pk = true_peak(out, 1);
	ok(pk <= 6.40792 * 1.002, "1 absorber: peak %.5f within 0.2%% of 6.40792 or lower", pk);

	const double want[] = {0, 0, 5.695, 5.407};
	for (size_t n = 2; n <= 3; n++) {
		ok(run(n, 7, out, &r, p) == 0, "optimize %zu absorbers", n);
		pk = true_peak(out, n);
		double tm = 0;
		for (size_t k = 0; k < n; k++)
			tm += out[k].m;
		ok(pk <= want[n] * 1.005,
		   "%zu absorbers: peak %.5f <= %.3f + 0.5%% (%zu evaluations)", n, pk, want[n],
		   r.nevals);
		ok(pk >= want[n] * 0.99,
		   "%zu absorbers: peak %.5f not below the known optimum by more than 1%%", n, pk);
		is_close(tm, 0.05, 1e-12, 0, "total mass kept");
		for (size_t k = 0; k < n; k++)
			diag("absorber %zu: f/fs %.5f zeta %.5f mu %.5f", k, out[k].f / freq1,
			     out[k].zeta, out[k].m);
		ok(run(n, 7, out2, &r2, p) == 0 && memcmp(out, out2, n * sizeof *out) == 0 &&
		       r.value == r2.value,
		   "%zu absorbers: the same seed repeats exactly", n);
	}

	/* several starts: seeds 7, 8, 9 alone, then together on 1 and on 2 threads */
	{
		dva_tuning init[3], single[3][3], m1[3], m2[3];
		dva_opt_result rs[3], q1, q2;
		for (size_t k = 0; k < 3; k++)
			init[k] = (dva_tuning){0, freq1 * (0.9 + 0.1 * (double)k / 3.0), 0.05,
			                       0.05 / 3.0};
		dva_opt_spec s = {.plan = p,
		                  .n = 3,
		                  .init = init,
		                  .vary_freq = 1,
		                  .vary_zeta = 1,
		                  .vary_mass = 1,
		                  .fmin = 0.7 * freq1,
		                  .fmax = 1.2 * freq1,
		                  .zmin = 0.003,
		                  .zmax = 0.5,
		                  .mshare_min = 0.25,
		                  .obj = DVA_OBJ_PEAK,
		                  .seed = 7};
		size_t best = 0, evals = 0;
		for (size_t k = 0; k < 3; k++) {
			dva_opt_spec o = s;
			o.seed = 7 + k;
			dva_optimize(&o, single[k], &rs[k], &e);
			evals += rs[k].nevals;
			if (rs[k].value < rs[best].value)
				best = k;
		}
		unsigned long w1 = 0, w2 = 0;
		ok(dva_optimize_starts(&s, 3, 1, m1, &q1, &w1, &e) == 0, "3 starts on 1 thread");
		ok(dva_optimize_starts(&s, 3, 2, m2, &q2, &w2, &e) == 0, "3 starts on 2 threads");
		ok(w1 == 7 + best && q1.value == rs[best].value &&
		       !memcmp(m1, single[best], sizeof m1),
		   "3 starts: the best single run wins (seed %lu, %.6g; singles %.6g %.6g %.6g)",
		   w1, q1.value, rs[0].value, rs[1].value, rs[2].value);
		ok(w2 == w1 && q2.value == q1.value && !memcmp(m1, m2, sizeof m1) &&
		       q1.nevals == evals && q2.nevals == evals,
		   "3 starts: 2 threads give the same design as 1, and the evaluations add up "
		   "(%zu)",
		   q1.nevals);
	}

	/* robust: minimise the worst case over the primary's frequency scaled by 0.95, 1, 1.05 */
	double sc[3] = {0.95, 1.0, 1.05};
	dva_excitation x = {.nin = 1, .in = {0}, .out = 0, .kind = DVA_RECEPTANCE};
	size_t cand = 0;
	dva_plan_spec rs = {.model = &sdof,
	                    .x = &x,
	                    .f_hz = f,
	                    .nf = nf,
	                    .cand = &cand,
	                    .nc = 1,
	                    .scale = sc,
	                    .ns = 3};
	dva_plan *pr = dva_plan_new(&rs, &e);
	dva_tuning init1 = {0, 0.95 * freq1, 0.1, 0.05}, rob, nom;
	dva_opt_spec o = {.plan = pr,
	                  .n = 1,
	                  .init = &init1,
	                  .vary_freq = 1,
	                  .vary_zeta = 1,
	                  .fmin = 0.7 * freq1,
	                  .fmax = 1.2 * freq1,
	                  .zmin = 0.003,
	                  .zmax = 0.5,
	                  .obj = DVA_OBJ_PEAK,
	                  .seed = 1};
	ok(dva_optimize(&o, &rob, &r, &e) == 0, "robust optimisation");
	o.plan = p;
	ok(dva_optimize(&o, &nom, &r2, &e) == 0, "nominal optimisation");
	double wr, mr, wn, mn;
	dva_opt_evaluate(pr, &rob, 1, DVA_OBJ_PEAK, NULL, NULL, &wr, &mr, &e);
	dva_opt_evaluate(pr, &nom, 1, DVA_OBJ_PEAK, NULL, NULL, &wn, &mn, &e);
	is_close(wr, r.value, 1e-12, 0, "robust result's value is its worst case");
	ok(wr < 0.98 * wn, "robust design's worst case %.4f below the nominal design's %.4f", wr,
	   wn);
	/* the worst case checked on separately scaled primaries with the closed form */
	double worst = 0;
	for (int k = 0; k < 3; k++) {
		/* primary w_s -> s w_s: ratios mu, f/s, zeta, and |X k_s/F| = |X k/F| s^2 */
		double mu1 = rob.m, fr = rob.f / freq1 / sc[k], z1 = rob.zeta;
		double pk1 = 0;
		for (size_t i = 0; i < nf; i++) {
			double a = dva_sdof_amp(f[i] / freq1 / sc[k], 0, 1, &mu1, &fr, &z1) /
			           (sc[k] * sc[k]);
			if (a > pk1)
				pk1 = a;
		}
		worst = fmax(worst, pk1);
	}
	is_close(wr, worst, 1e-6, 0, "worst case equals the closed form on the scaled primaries");

	/* cancellation: stops, keeps the best design so far, which evaluates to the reported value
	 */
	int calls = 0;
	o.plan = p, o.cancel = stop_after, o.cancel_data = &calls;
	int rc = dva_optimize(&o, &nom, &r, &e);
	ok(rc == 0 && r.stopped, "cancel stops the run");
	/* 300 polled evaluations, plus the starting design and the final report */
	ok(r.nevals <= 302, "stopped at the first poll after the request (%zu evaluations)",
	   r.nevals);
	double wv;
	dva_opt_evaluate(p, &nom, 1, DVA_OBJ_PEAK, NULL, NULL, &wv, NULL, &e);
	ok(wv == r.value && r.value <= r.start,
	   "the kept design is the best so far (%.4f <= start %.4f)", r.value, r.start);

	/* a bound on the evaluations stops the run the same way, at the same
	 * place every time */
	dva_opt_result r3;
	dva_tuning b1, b2;
	o.cancel = NULL, o.cancel_data = NULL, o.max_evals = 250;
	rc = dva_optimize(&o, &b1, &r, &e);
	ok(rc == 0 && r.stopped && r.nevals <= 252,
	   "max_evals 250: stopped after %zu evaluations (the starting design and the final report "
	   "beside them)",
	   r.nevals);
	dva_optimize(&o, &b2, &r3, &e);
	dva_opt_evaluate(p, &b1, 1, DVA_OBJ_PEAK, NULL, NULL, &wv, NULL, &e);
	ok(wv == r.value && r.value <= r.start && r3.value == r.value && b1.f == b2.f,
	   "... keeping the best so far (%.4f <= start %.4f), the same on a second run", r.value,
	   r.start);
	o.max_evals = 100000;
	rc = dva_optimize(&o, &b1, &r, &e);
	ok(rc == 0 && !r.stopped, "a bound above what the run takes (%zu) stops nothing", r.nevals);
	dva_plan_free(pr);
	dva_plan_free(p);
	return done_testing();
}
