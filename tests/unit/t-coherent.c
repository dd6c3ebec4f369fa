/* Partially coherent input channels (dva_synth_coherent), checked from the
 * channels alone: their spectra (an FFT of each channel, not the synthesis's
 * own arrays) give the band coherence |sum Y_a conj(Y_b)| / sqrt(sum |Y_a|^2
 * sum |Y_b|^2) over bands of 2000 lines, which must be the coherence asked
 * for; channel 0 is the input itself; coherence 1 gives copies, 0 channels
 * that share nothing; every channel keeps the input's mean square; a
 * frequency-dependent coherence is followed; a seed repeats. */
#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/sigproc.h"
#include "tap.h"

enum { N = 1 << 17, K = 3, BAND = 2000 };
static const double FS = 1024;

typedef struct model {
	double g, decay;
	double t[K];
} model;

static double gam(void *d, size_t a, size_t b, double f)
{
	const model *m = d;
	return m->g * exp(-m->decay * f * fabs(m->t[a] - m->t[b]));
}

static double complex *spectra(const double *y)
{
	double complex *Y = fftw_alloc_complex((size_t)K * (N / 2 + 1));
	double *buf = fftw_alloc_real(N);
	fftw_plan p = fftw_plan_dft_r2c_1d(N, buf, Y, FFTW_ESTIMATE);
	for (int k = 0; k < K; k++) {
		memcpy(buf, y + (size_t)k * N, N * sizeof *buf);
		fftw_execute_dft_r2c(p, buf, Y + (size_t)k * (N / 2 + 1));
	}
	fftw_destroy_plan(p);
	fftw_free(buf);
	return Y;
}

/* the band coherence of channels a, b over lines [q0, q0 + BAND) */
static double band_coh(const double complex *Y, int a, int b, size_t q0)
{
	const double complex *A = Y + (size_t)a * (N / 2 + 1), *B = Y + (size_t)b * (N / 2 + 1);
	double complex c = 0;
	double pa = 0, pb = 0;
	for (size_t q = q0; q < q0 + BAND; q++) {
		c += A[q] * conj(B[q]);
		pa += creal(A[q] * conj(A[q]));
		pb += creal(B[q] * conj(B[q]));
	}
	return cabs(c) / sqrt(pa * pb);
}

static double ms(const double *x)
{
	double s = 0;
	for (size_t i = 0; i < N; i++)
		s += x[i] * x[i];
	return s / N;
}

int main(void)
{
	double *x = malloc(N * sizeof *x), *y = malloc((size_t)K * N * sizeof *y),
	       *z = malloc((size_t)K * N * sizeof *z);
	dva_rng r;
	dva_rng_seed(&r, 5);
	/* coloured noise: a random walk's increments smoothed, so bins differ in level */
	double s = 0;
	for (size_t i = 0; i < N; i++) {
		s = 0.9 * s + dva_rng_gauss(&r);
		x[i] = s;
	}
	dva_err e;
	const double gs[] = {1, 0.6, 0};
	for (int t = 0; t < 3; t++) {
		model m = {gs[t], 0, {0, 0, 0}};
		ok(dva_synth_coherent(x, N, FS, K, gam, &m, 7, y, &e) == 0, "synthesis (%s)",
		   t ? "" : e.msg);
		double d0 = 0;
		for (size_t i = 0; i < N; i++)
			d0 = fmax(d0, fabs(y[i] - x[i]));
		double complex *Y = spectra(y);
		double worst = 0, mean = 0;
		int nb = 0;
		for (size_t q0 = 100; q0 + BAND < N / 2; q0 += 4 * BAND)
			for (int a = 0; a < K; a++)
				for (int b = a + 1; b < K; b++) {
					double c = band_coh(Y, a, b, q0);
					worst = fmax(worst, fabs(c - gs[t]));
					mean += c;
					nb++;
				}
		/* a band coherence of BAND independent lines scatters by about
		 * 1/sqrt(BAND) ~ 0.02 about its value (more where the lines' levels
		 * differ, fewer lines then counting), and sits about that above 0 */
		ok(worst < (gs[t] == 0   ? 0.1
		            : gs[t] == 1 ? 1e-9
		                         : 0.05),
		   "coherence %g: band coherence of every pair within %.3g of it (mean %.4f, %d "
		   "bands)",
		   gs[t], worst, mean / nb, nb);
		double mx = ms(x), dm = 0;
		for (int k = 0; k < K; k++)
			dm = fmax(dm, fabs(ms(y + (size_t)k * N) / mx - 1));
		ok(d0 < 1e-9 * sqrt(mx) && dm < (gs[t] == 1 ? 1e-12 : 0.02),
		   "coherence %g: channel 0 is the input (%.2g), every channel keeps its mean "
		   "square (%.3g)",
		   gs[t], d0, dm);
		fftw_free(Y);
	}
	/* gamma(f) = exp(-A f |T_a - T_b|): pair (0, 2) 0.5 s apart, A = 0.02 */
	model m = {1, 0.02, {0, 0.25, 0.5}};
	dva_synth_coherent(x, N, FS, K, gam, &m, 7, y, &e);
	double complex *Y = spectra(y);
	double worst = 0;
	for (size_t q0 = 200; q0 + BAND < N / 4; q0 += 3 * BAND) {
		double f = ((double)q0 + BAND / 2.0) * FS / N;
		worst = fmax(worst, fabs(band_coh(Y, 0, 2, q0) - exp(-0.02 * f * 0.5)));
		worst = fmax(worst, fabs(band_coh(Y, 0, 1, q0) - exp(-0.02 * f * 0.25)));
	}
	ok(worst < 0.05,
	   "a coherence falling with frequency is followed, pairs 0.25 and 0.5 s "
	   "apart (worst %.3g)",
	   worst);
	fftw_free(Y);
	model h = {0.6, 0, {0, 0, 0}};
	dva_synth_coherent(x, N, FS, K, gam, &h, 7, y, &e);
	dva_synth_coherent(x, N, FS, K, gam, &h, 7, z, &e);
	int same = !memcmp(y, z, (size_t)K * N * sizeof *y);
	dva_synth_coherent(x, N, FS, K, gam, &h, 8, z, &e);
	ok(same && memcmp(y + N, z + N, N * sizeof *y) != 0,
	   "the same seed repeats, another differs");
	free(x), free(y), free(z);
	return done_testing();
}
