/* Benchmark of the coupled response (not a test): milliseconds of the fast
 * and the full solver for J modes and N absorbers over 2000 frequencies, the
 * plan's re-evaluation (the TUI's live nudge) and one frequency alone.
 * Single core: BLAS threads are set to 1; times are CPU time of the process.
 * Models: simply supported plates. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "core/plan.h"
#include "core/response.h"
#include "core/tuning.h"
#include "plates.h"

void openblas_set_num_threads(int n);

int main(void)
{
	openblas_set_num_threads(1);
	const size_t Js[] = {50, 240, 1000}, Ns[] = {1, 4, 8, 16}, nf = 2000;
	double *f = malloc(nf * sizeof *f);
	double complex *H = malloc(nf * sizeof *H);
	dva_err e;
	printf("coupled response, 2000 frequencies, one core (OPENBLAS_NUM_THREADS=1), CPU "
	       "milliseconds\n");
	printf("%6s %4s %10s %12s %9s  %s\n", "J", "N", "fast_ms", "full_ms", "full/fast",
	       "full measured on");
	for (size_t ij = 0; ij < 3; ij++) {
		dva_model *m = bench_plate(Js[ij]);
		if (!m)
			return 1;
		size_t J = m->nm;
		bench_grid(m, f, nf);
		for (size_t in = 0; in < 4; in++) {
			size_t N = Ns[in];
			dva_absorber a[16];
			bench_absorbers(m, a, N);
			dva_excitation x = bench_excitation(m);
			/* fast: best of repeated runs */
			double best = bench_fast(m, a, N, &x, f, nf, H, 3);
			if (best < 0)
				return 1;
			/* full: on the first K frequencies spread over the grid, scaled to 2000 */
			size_t K = 0;
			double tf = 0, dmax = 0, hmax = 0;
			while (K < nf && tf < 0.4) {
				size_t step = K < 8 ? 1 : K;
				double t0 = bench_now();
				for (size_t k = K; k < K + step && k < nf; k++) {
					double complex h;
					if (dva_response_at(m, a, N, &x, DVA_SOLVER_FULL,
					                    f[(k * 997) % nf], &h, &e)) {
						fprintf(stderr, "bench: %s\n", e.msg);
						return 1;
					}
					dmax = fmax(dmax, cabs(h - H[(k * 997) % nf]));
					hmax = fmax(hmax, cabs(h));
				}
				tf += bench_now() - t0;
				K = K + step < nf ? K + step : nf;
			}
			double full = tf * (double)nf / (double)K;
			printf("%6zu %4zu %10.3f %12.1f %9.0f  %zu frequencies%s, fast vs full "
			       "%.1e of max |H| %.3g\n",
			       J, N, 1e3 * best, 1e3 * full, full / best, K,
			       K < nf ? " (scaled to 2000)" : "", hmax > 0 ? dmax / hmax : 0, hmax);
			if (!(hmax > 0) || !(dmax <= 1e-6 * hmax)) {
				fprintf(stderr, "bench: the fast response does not match the full "
				                "solver (or is zero)\n");
				return 1;
			}
			fflush(stdout);
		}
		dva_model_free(m);
	}

	/* The nudge: 240 modes, 8 absorbers, 2000 frequencies, one absorber's
	 * frequency changing between evaluations (nodes fixed: cached rows). */
	dva_model *m = bench_plate(240);
	size_t J = m->nm;
	bench_grid(m, f, nf);
	dva_absorber a[8];
	bench_absorbers(m, a, 8);
	dva_excitation x = bench_excitation(m);
	double t0 = bench_now();
	dva_plan *p = dva_plan_new(&(dva_plan_spec){.model = m, .x = &x, .f_hz = f, .nf = nf}, &e);
	double tnew = bench_now() - t0;
	t0 = bench_now();
	if (!p || dva_plan_eval(p, a, 8, H, &e)) {
		fprintf(stderr, "bench: %s\n", e.msg);
		return 1;
	}
	double tfirst = bench_now() - t0;
	int reps = 0;
	t0 = bench_now();
	double fa = dva_absorber_freq(&a[0]);
	while (bench_now() - t0 < 0.5 || reps < 10) {
		dva_absorber_set_tuning(&a[0], fa * (1 + 0.001 * (reps % 20)), 0.05);
		dva_plan_eval(p, a, 8, H, &e);
		reps++;
	}
	double tnudge = (bench_now() - t0) / reps;
	/* moving an absorber to a node not seen before */
	int moves = 0;
	t0 = bench_now();
	while (bench_now() - t0 < 0.3 || moves < 5) {
		a[1].node = (a[1].node + 13) % m->nn;
		dva_plan_eval(p, a, 8, H, &e);
		moves++;
	}
	double tmove = (bench_now() - t0) / moves;
	/* one frequency alone, the peak refiner's call */
	size_t ones = 0;
	t0 = bench_now();
	while (bench_now() - t0 < 0.3 || ones < 100) {
		double complex h;
		dva_response_at(m, a, 8, &x, DVA_SOLVER_FAST, f[ones % nf], &h, &e);
		ones++;
	}
	double tone = (bench_now() - t0) / (double)ones;
	printf("\nplan (J %zu, N 8, 2000 frequencies): new %.3f ms, first eval %.3f ms, nudge eval "
	       "%.3f ms (%d runs), "
	       "eval after moving one absorber to a new node %.3f ms\n",
	       J, 1e3 * tnew, 1e3 * tfirst, 1e3 * tnudge, reps, 1e3 * tmove);
	printf("one frequency (dva_response_at, fast, J %zu, N 8): %.1f us\n", J, 1e6 * tone);
	dva_plan_free(p);
	dva_model_free(m);
	free(f);
	free(H);
	return 0;
}
