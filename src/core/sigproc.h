/* Signal processing for comfort: carrying a signal through a transfer
 * function (FFTW; linear convolution, no wrap-around), Welch PSDs, seeded
 * Gaussian signals from a PSD, and the fast frequency-domain comfort estimate
 * that the optimiser's `objective comfort` uses. */
#ifndef DVA_SIGPROC_H
#define DVA_SIGPROC_H

#include <complex.h>
#include <stddef.h>
#include <stdint.h>

#include "err.h"
#include "weighting.h"

/* A transfer function evaluated on demand at nf frequencies (Hz, >= 0). */
typedef int (*dva_tf_fn)(void *data, const double *f_hz, size_t nf, double complex *H, dva_err *e);

/* A signal prepared for filtering through several transfer functions (the
 * bare structure and the structure with absorbers share the input FFT). */
typedef struct dva_xfer {
	const double *x;
	size_t n;
	double fs;
	size_t L;          /* length of the cached input FFT (0: none yet) */
	double complex *X; /* L/2 + 1 */
} dva_xfer;

void dva_xfer_init(dva_xfer *t, const double *x, size_t n, double fs);
void dva_xfer_free(dva_xfer *t);

/* How a transfer was done. */
typedef struct dva_xfer_info {
	size_t m;    /* impulse response length used (samples) */
	double tail; /* energy of its last quarter over its total */
	size_t nf;   /* frequencies at which tf was evaluated */
} dva_xfer_info;

/* y (n samples, may not alias x) = the causal response of tf to x. The
 * impulse response comes from tf at m/2 + 1 bins, m doubled until h over
 * [m/2, 7m/8) holds less than DVA_XFER_TAIL of its energy (or m reaches the
 * signal length); the last eighth of h is its negative-time part (the ringing
 * that sampling a response like T ~ 1/f leaves before t = 0). The convolution
 * is linear (zero padding to >= n + m), so nothing wraps around. Above
 * DVA_XFER_TAPER of Nyquist tf is tapered to 0 (see sigproc.c). */
#define DVA_XFER_TAIL 1e-10
/* tf is tapered (cos^2) from this fraction of Nyquist to Nyquist */
#define DVA_XFER_TAPER 0.8
int dva_xfer_apply(dva_xfer *t, dva_tf_fn tf, void *data, double *y, dva_xfer_info *info,
                   dva_err *e);

/* One-sided PSD, (m/s^2)^2/Hz at f_k = k df, k = 0 .. nf-1. */
typedef struct dva_psd {
	size_t nf;
	double df;
	double *S;
} dva_psd;

/* Welch: Hann windows of seg seconds (rounded to a power of two samples, at
 * most the signal), 50 % overlap, mean removed per segment. */
int dva_psd_welch(const double *x, size_t n, double fs, double seg, dva_psd *p, dva_err *e);
void dva_psd_free(dva_psd *p);
/* The rms of |W|^2 S over [lo, hi] (Hz): trapezoids over the PSD's lines
 * inside and the two edges (S interpolated there). For third-octave band
 * levels: lo, hi = fc 10^(-1/20), fc 10^(1/20) with fc = 10^(n/10). */
double dva_psd_band_rms(const dva_psd *p, dva_wkind w, double lo, double hi);
/* Linear interpolation; 0 outside [0, (nf-1) df]. */
double dva_psd_at(const dva_psd *p, double f);

/* sqrt( integral |W(f) H(f)|^2 S(f) df ) by the trapezoid rule over the grid
 * f (nf points, increasing); H NULL means 1. */
double dva_psd_weighted_rms(const dva_psd *p, dva_wkind w, const double *f, const double complex *H,
                            size_t nf);

/* The fast comfort estimate for an optimiser, from the input PSD S alone:
 *   G(f) = |W(f) H(f)|^2 S(f),  a_rms^2 = integral G df;
 * the 5 s mean squares of a Gaussian signal scatter with nu = 2 T (int G)^2 / int G^2
 * degrees of freedom (T = 5 s), so their 95th percentile is about
 *   a_rms^2 chi2_nu(0.95) / nu  (Wilson-Hilferty for the chi-square quantile),
 * and index = factor * a_rms * k95 with k95 = sqrt(chi2_nu(0.95) / nu), or
 * k95 = 1 when p95 is 0. factor is 6 for the vertical-only N_MV (6 a_ZP95^Wb). */
typedef struct dva_comfort_est {
	dva_psd psd;
	dva_wkind w;
	double factor;
	int p95;
} dva_comfort_est;
typedef struct dva_comfort_estval {
	double rms, nu, k95, index;
} dva_comfort_estval;
int dva_comfort_estimate(const dva_comfort_est *c, const double *f, const double complex *H,
                         size_t nf, dva_comfort_estval *v, dva_err *e);
/* The index alone (what `objective comfort` minimises). */
int dva_comfort_objective(const dva_comfort_est *c, const double *f, const double complex *H,
                          size_t nf, double *index, dva_err *e);

/* The coherence of inputs a and b (a != b) at f Hz, in [0, 1]. */
typedef double (*dva_coherence_fn)(void *data, size_t a, size_t b, double f);

/* k channels of n samples at fs Hz (out, channel-major) whose coherence is
 * gamma: channel 0 is x itself, each other one has x's periodogram with
 * seeded independent phases, mixed bin by bin through the Cholesky factor L
 * of the coherence matrix G(f) (y = L z), so |coherence| is gamma in
 * expectation and every channel keeps x's spectrum. gamma 1 everywhere gives
 * k copies of x; 0, independent channels. Circular in time (the n-point
 * FFT of x). */
int dva_synth_coherent(const double *x, size_t n, double fs, size_t k, dva_coherence_fn gamma,
                       void *gd, uint64_t seed, double *out, dva_err *e);

/* Seeded random numbers (xoshiro256**, seeded through splitmix64). */
typedef struct dva_rng {
	uint64_t s[4];
	int have;
	double spare;
} dva_rng;
void dva_rng_seed(dva_rng *r, uint64_t seed);
double dva_rng_uniform(dva_rng *r); /* (0, 1) */
double dva_rng_gauss(dva_rng *r);   /* N(0, 1) */

/* A PSD as a function of frequency: a table (log-log interpolation between
 * points, 0 outside), or a parametric shape. */
typedef struct dva_psd_shape {
	int kind; /* 0 table, 1 band, 2 hsr350 */
	const double *tf, *tS;
	size_t tn;
	double lo, hi; /* band: flat between lo and hi (Hz) */
	double scale;  /* multiplies the shape */
	double c[4];   /* hsr350: component weights */
} dva_psd_shape;

/* kind: "band" (flat lo..hi), "hsr350" (documented in dva(5): car-body
 * vertical acceleration above the air springs at 350 km/h). The shape is
 * scaled to the rms (m/s^2) over (0, fs/2). */
int dva_psd_shape_init(dva_psd_shape *s, const char *kind, double lo, double hi, double rms,
                       double fs, dva_err *e);
int dva_psd_shape_table(dva_psd_shape *s, const double *f, const double *S, size_t n, dva_err *e);
double dva_psd_shape_eval(const dva_psd_shape *s, double f);
/* The mean square of the shape over (0, fmax), numerically. */
double dva_psd_shape_ms(const dva_psd_shape *s, double fmax);

/* x (n samples at fs) = a stationary Gaussian signal of one-sided PSD s:
 * random complex spectrum (independent Gaussian parts), inverse FFT. */
int dva_signal_synth(const dva_psd_shape *s, double fs, size_t n, uint64_t seed, double *x,
                     dva_err *e);

#endif
