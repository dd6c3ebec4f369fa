/* Transfer of signals through frequency responses, PSDs, synthesis and the
 * fast comfort estimate; see sigproc.h. */
#include "sigproc.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fftsize.h"

static size_t pow2_at_least(size_t n)
{
	size_t m = 1;
	while (m < n)
		m <<= 1;
	return m;
}

void dva_xfer_init(dva_xfer *t, const double *x, size_t n, double fs)
{
	memset(t, 0, sizeof *t);
	t->x = x;
	t->n = n;
	t->fs = fs;
}

void dva_xfer_free(dva_xfer *t)
{
	fftw_free(t->X);
	t->X = NULL;
	t->L = 0;
}

/* Forward real FFT of v (len values, zero-padded to L) into V (L/2+1). */
static int rfft_padded(const double *v, size_t len, size_t L, double complex *V, dva_err *e)
{
	double *buf = fftw_alloc_real(L);
	if (!buf)
		return dva_err_set(e, "out of memory for an FFT of %zu points", L);
	fftw_plan p = fftw_plan_dft_r2c_1d((int)L, buf, V, FFTW_ESTIMATE);
	memcpy(buf, v, len * sizeof *buf);
	memset(buf + len, 0, (L - len) * sizeof *buf);
	fftw_execute(p);
	fftw_destroy_plan(p);
	fftw_free(buf);
	return 0;
}

/* Inverse real FFT of V (L/2+1, destroyed) into out (first len values), scaled by 1/L. */
static int irfft_first(double complex *V, size_t L, double *out, size_t len, dva_err *e)
{
	double *buf = fftw_alloc_real(L);
	if (!buf)
		return dva_err_set(e, "out of memory for an FFT of %zu points", L);
	fftw_plan p = fftw_plan_dft_c2r_1d((int)L, V, buf, FFTW_ESTIMATE);
	fftw_execute(p);
	fftw_destroy_plan(p);
	for (size_t i = 0; i < len; i++)
		out[i] = buf[i] / (double)L;
	fftw_free(buf);
	return 0;
}

/* The impulse response of tf on m samples (frequency sampling at m/2+1 bins). */
static int impulse(dva_tf_fn tf, void *data, size_t m, double fs, double *h, dva_err *e)
{
	size_t nb = m / 2 + 1;
	double *f = malloc(nb * sizeof *f);
	double complex *H = fftw_alloc_complex(nb);
	if (!f || !H) {
		free(f);
		fftw_free(H);
		return dva_err_set(e, "out of memory for %zu frequencies", nb);
	}
	for (size_t k = 0; k < nb; k++)
		f[k] = (double)k * fs / (double)m;
	/* the DC bin from just above 0 Hz: absorber receptances are singular at 0 */
	f[0] = 0.01 * fs / (double)m;
	int rc = tf(data, f, nb, H, e);
	if (!rc) {
		for (size_t k = 0; k < nb; k++)
			if (!isfinite(creal(H[k])) || !isfinite(cimag(H[k]))) {
				rc = dva_err_set(e, "transfer function not finite at %g Hz", f[k]);
				break;
			}
	}
	if (!rc) {
		/* A response that does not fall off (a transmissibility tends to a
		 * constant) is cut at Nyquist, and a jump there rings like 1/t through
		 * the whole impulse response. A cos^2 taper from 0.8 to 1 of Nyquist
		 * removes the jump: the carried signal is band-limited to 0.8 f_N
		 * (410 Hz at 1024 Hz, where every comfort weighting is below 0.01).
		 * The taper is zero-phase: its few milliseconds of pre-ringing make the
		 * last milliseconds of the carried record (where the input beyond the
		 * record is missing) slightly off; nothing else. */
		for (size_t k = 0; k < nb; k++) {
			double r = (double)k / (double)(nb - 1);
			if (r > DVA_XFER_TAPER) {
				double c =
				    cos(0.5 * M_PI * (r - DVA_XFER_TAPER) / (1 - DVA_XFER_TAPER));
				H[k] *= c * c;
			}
		}
		H[0] = creal(H[0]);
		H[nb - 1] = 0;
		rc = irfft_first(H, m, h, m, e);
	}
	free(f);
	fftw_free(H);
	return rc;
}

int dva_xfer_apply(dva_xfer *t, dva_tf_fn tf, void *data, double *y, dva_xfer_info *info,
                   dva_err *e)
{
	size_t mcap = pow2_at_least(t->n), m = pow2_at_least((size_t)ceil(8 * t->fs));
	if (m < 256)
		m = 256;
	if (m > mcap)
		m = mcap;
	double *h = NULL, tail = 1;
	size_t evals = 0;
	for (;;) {
		free(h);
		h = malloc(m * sizeof *h);
		if (!h)
			return dva_err_set(
			    e, "out of memory for an impulse response of %zu samples", m);
		if (impulse(tf, data, m, t->fs, h, e)) {
			free(h);
			return -1;
		}
		evals += m / 2 + 1;
		/* h on m samples is circular: its last eighth is negative time (the
		 * ringing of a response that is not band-limited, e.g. T ~ 1/f); the
		 * decay of the causal part is judged on [m/2, 7m/8) */
		double all = 0, end = 0;
		for (size_t i = 0; i < m; i++) {
			all += h[i] * h[i];
			if (i >= m / 2 && i < m - m / 8)
				end += h[i] * h[i];
		}
		tail = all > 0 ? end / all : 0;
		if (tail < DVA_XFER_TAIL || m >= mcap)
			break;
		m *= 2;
	}
	/* rotate so the negative-time eighth comes first; the output is then
	 * delayed by d samples, which the copy below takes back */
	size_t d = m / 8;
	{
		double *r = malloc(m * sizeof *r);
		if (!r) {
			free(h);
			return dva_err_set(
			    e, "out of memory for an impulse response of %zu samples", m);
		}
		memcpy(r, h + (m - d), d * sizeof *r);
		memcpy(r + d, h, (m - d) * sizeof *r);
		free(h);
		h = r;
	}
	size_t L = dva_fft_size(t->n + m);
	if (t->L != L) {
		dva_xfer_free(t);
		t->X = fftw_alloc_complex(L / 2 + 1);
		if (!t->X || rfft_padded(t->x, t->n, L, t->X, e)) {
			free(h);
			dva_xfer_free(t);
			return t->X ? -1
			            : dva_err_set(e, "out of memory for an FFT of %zu points", L);
		}
		t->L = L;
	}
	double complex *Y = fftw_alloc_complex(L / 2 + 1);
	if (!Y) {
		free(h);
		return dva_err_set(e, "out of memory for an FFT of %zu points", L);
	}
	int rc = rfft_padded(h, m, L, Y, e);
	free(h);
	if (!rc) {
		for (size_t k = 0; k <= L / 2; k++)
			Y[k] *= t->X[k];
		double *full = malloc((t->n + d) * sizeof *full);
		if (!full)
			rc = dva_err_set(e, "out of memory for %zu samples", t->n + d);
		else {
			rc = irfft_first(Y, L, full, t->n + d, e);
			memcpy(y, full + d, t->n * sizeof *y);
			free(full);
		}
	}
	fftw_free(Y);
	if (info) {
		info->m = m;
		info->tail = tail;
		info->nf = evals;
	}
	return rc;
}

void dva_psd_free(dva_psd *p)
{
	free(p->S);
	memset(p, 0, sizeof *p);
}

int dva_psd_welch(const double *x, size_t n, double fs, double seg, dva_psd *p, dva_err *e)
{
	memset(p, 0, sizeof *p);
	if (n < 16)
		return dva_err_set(e, "signal of %zu samples is too short for a PSD", n);
	size_t m = pow2_at_least((size_t)ceil(seg * fs));
	while (m > n)
		m >>= 1;
	size_t nb = m / 2 + 1, hop = m / 2;
	double *w = malloc(m * sizeof *w), *buf = fftw_alloc_real(m);
	double complex *X = fftw_alloc_complex(nb);
	p->S = calloc(nb, sizeof *p->S);
	if (!w || !buf || !X || !p->S) {
		free(w);
		fftw_free(buf);
		fftw_free(X);
		dva_psd_free(p);
		return dva_err_set(e, "out of memory for a PSD");
	}
	double U = 0;
	for (size_t i = 0; i < m; i++) {
		w[i] = 0.5 - 0.5 * cos(2 * M_PI * (double)i / (double)m);
		U += w[i] * w[i];
	}
	fftw_plan pl = fftw_plan_dft_r2c_1d((int)m, buf, X, FFTW_ESTIMATE);
	size_t nseg = 0;
	for (size_t s0 = 0; s0 + m <= n; s0 += hop) {
		double mean = 0;
		for (size_t i = 0; i < m; i++)
			mean += x[s0 + i];
		mean /= (double)m;
		for (size_t i = 0; i < m; i++)
			buf[i] = (x[s0 + i] - mean) * w[i];
		fftw_execute(pl);
		for (size_t k = 0; k < nb; k++) {
			double a = creal(X[k]) * creal(X[k]) + cimag(X[k]) * cimag(X[k]);
			p->S[k] += (k == 0 || k == nb - 1 ? 1 : 2) * a / (fs * U);
		}
		nseg++;
	}
	for (size_t k = 0; k < nb; k++)
		p->S[k] /= (double)nseg;
	fftw_destroy_plan(pl);
	free(w);
	fftw_free(buf);
	fftw_free(X);
	p->nf = nb;
	p->df = fs / (double)m;
	return 0;
}

double dva_psd_at(const dva_psd *p, double f)
{
	if (!p->S || f < 0)
		return 0;
	double r = f / p->df;
	size_t k = (size_t)floor(r);
	if (k + 1 >= p->nf)
		return k + 1 == p->nf && r == (double)k ? p->S[k] : 0;
	double fr = r - (double)k;
	return p->S[k] + fr * (p->S[k + 1] - p->S[k]);
}

double dva_psd_band_rms(const dva_psd *p, dva_wkind w, double lo, double hi)
{
	if (!p->S || !(hi > lo) || p->df <= 0)
		return 0;
	double fp = lo, g = dva_weighting_gain(w, lo), vp = g * g * dva_psd_at(p, lo), s = 0;
	size_t k = (size_t)floor(lo / p->df) + 1;
	for (;; k++) {
		double f = (double)k * p->df;
		if (f >= hi)
			f = hi;
		g = dva_weighting_gain(w, f);
		double v = g * g * dva_psd_at(p, f);
		s += 0.5 * (v + vp) * (f - fp);
		fp = f, vp = v;
		if (f >= hi)
			break;
	}
	return sqrt(s);
}

double dva_psd_weighted_rms(const dva_psd *p, dva_wkind w, const double *f, const double complex *H,
                            size_t nf)
{
	double s = 0, prev = 0;
	for (size_t i = 0; i < nf; i++) {
		double g = dva_weighting_gain(w, f[i]), h = H ? cabs(H[i]) : 1;
		double v = g * g * h * h * dva_psd_at(p, f[i]);
		if (i)
			s += 0.5 * (v + prev) * (f[i] - f[i - 1]);
		prev = v;
	}
	return sqrt(s);
}

int dva_comfort_estimate(const dva_comfort_est *c, const double *f, const double complex *H,
                         size_t nf, dva_comfort_estval *v, dva_err *e)
{
	if (!c || !c->psd.S)
		return dva_err_set(e, "comfort objective: no signal loaded (load signal FILE)");
	if (nf < 2)
		return dva_err_set(
		    e, "comfort objective: the frequency grid needs at least two points");
	double s1 = 0, s2 = 0, p1 = 0, p2 = 0;
	for (size_t i = 0; i < nf; i++) {
		double g = dva_weighting_gain(c->w, f[i]), h = H ? cabs(H[i]) : 1;
		double G = g * g * h * h * dva_psd_at(&c->psd, f[i]);
		if (!isfinite(G))
			return dva_err_set(e, "comfort objective: response not finite at %g Hz",
			                   f[i]);
		if (i) {
			double df = f[i] - f[i - 1];
			s1 += 0.5 * (G + p1) * df;
			s2 += 0.5 * (G * G + p2) * df;
		}
		p1 = G;
		p2 = G * G;
	}
	v->rms = sqrt(s1);
	v->nu = s2 > 0 ? 2 * 5.0 * s1 * s1 / s2 : INFINITY;
	v->k95 = 1;
	if (c->p95 && isfinite(v->nu)) {
		double a = 2 / (9 * v->nu), q = 1 - a + 1.6448536269514722 * sqrt(a);
		v->k95 = sqrt(q * q * q);
	}
	v->index = c->factor * v->rms * v->k95;
	return 0;
}

int dva_comfort_objective(const dva_comfort_est *c, const double *f, const double complex *H,
                          size_t nf, double *index, dva_err *e)
{
	dva_comfort_estval v;
	if (dva_comfort_estimate(c, f, H, nf, &v, e))
		return -1;
	*index = v.index;
	return 0;
}

/* xoshiro256** (Blackman and Vigna), seeded by splitmix64 */
static uint64_t splitmix(uint64_t *x)
{
	uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

void dva_rng_seed(dva_rng *r, uint64_t seed)
{
	for (int i = 0; i < 4; i++)
		r->s[i] = splitmix(&seed);
	r->have = 0;
}

static uint64_t rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

double dva_rng_uniform(dva_rng *r)
{
	uint64_t *s = r->s, res = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl(s[3], 45);
	return ((double)(res >> 11) + 0.5) * 0x1.0p-53;
}

double dva_rng_gauss(dva_rng *r)
{
	if (r->have) {
		r->have = 0;
		return r->spare;
	}
	double u = dva_rng_uniform(r), v = dva_rng_uniform(r), rad = sqrt(-2 * log(u));
	r->spare = rad * sin(2 * M_PI * v);
	r->have = 1;
	return rad * cos(2 * M_PI * v);
}

/* Resonance shape 1 / ((1 - r^2)^2 + (2 zeta r)^2). */
static double reso(double f, double f0, double z)
{
	double r = f / f0, a = 1 - r * r, b = 2 * z * r;
	return 1 / (a * a + b * b);
}

/* hsr350 components, each unit-free; their weights make the mean squares. */
static double hsr_comp(int i, double f)
{
	double r = f / 0.3, hp = r * r * r * r / (1 + r * r * r * r); /* no content below ~0.3 Hz */
	switch (i) {
	case 0:
		return hp * reso(f, 1.2, 0.20); /* car-body bounce and pitch on the air springs */
	case 1:
		return hp *
		       reso(f, 8.0, 0.35); /* bogie frame bounce/pitch, through the air springs */
	case 2: {                          /* broadband track irregularity, 4 .. 60 Hz */
		double a = f / 4, b = f / 60;
		return hp * a * a / (1 + a * a) / (1 + b * b * b * b);
	}
	default:
		return hp * reso(f, 36.0, 0.03); /* wheel rotation at 350 km/h, 0.86 m wheels */
	}
}

double dva_psd_shape_eval(const dva_psd_shape *s, double f)
{
	if (f <= 0)
		return 0;
	switch (s->kind) {
	case 1:
		return f >= s->lo && f <= s->hi ? s->scale : 0;
	case 2: {
		double v = 0;
		for (int i = 0; i < 4; i++)
			v += s->c[i] * hsr_comp(i, f);
		return s->scale * v;
	}
	default: {
		if (s->tn < 2 || f < s->tf[0] || f > s->tf[s->tn - 1])
			return 0;
		size_t k = 0;
		while (k + 2 < s->tn && s->tf[k + 1] < f)
			k++;
		double f0 = s->tf[k], f1 = s->tf[k + 1], S0 = s->tS[k], S1 = s->tS[k + 1];
		if (S0 > 0 && S1 > 0 && f0 > 0)
			return s->scale * S0 * pow(S1 / S0, log(f / f0) / log(f1 / f0));
		return s->scale * (S0 + (S1 - S0) * (f - f0) / (f1 - f0));
	}
	}
}

/* integral of fn over (0, fmax) on a log grid (the shapes are smooth there) */
static double integrate(double (*fn)(const void *, double), const void *d, double fmax)
{
	const size_t np = 40000;
	double lo = 1e-3, s = 0, fp = lo, vp = fn(d, lo);
	for (size_t i = 1; i <= np; i++) {
		double f = lo * pow(fmax / lo, (double)i / (double)np), v = fn(d, f);
		s += 0.5 * (v + vp) * (f - fp);
		fp = f;
		vp = v;
	}
	return s;
}

static double shape_fn(const void *d, double f)
{
	return dva_psd_shape_eval(d, f);
}

typedef struct compd {
	int i;
} compd;

static double comp_fn(const void *d, double f)
{
	return hsr_comp(((const compd *)d)->i, f);
}

int dva_psd_shape_init(dva_psd_shape *s, const char *kind, double lo, double hi, double rms,
                       double fs, dva_err *e)
{
	memset(s, 0, sizeof *s);
	if (!(fs > 0))
		return dva_err_set(e, "synth: the rate must be positive");
	if (!(rms > 0) || !isfinite(rms))
		return dva_err_set(e, "synth: rms must be a positive number");
	s->scale = 1;
	if (!strcmp(kind, "band")) {
		if (!(lo >= 0 && hi > lo))
			return dva_err_set(e, "synth band: need 0 <= LO < HI (got %g, %g Hz)", lo,
			                   hi);
		if (lo >= fs / 2)
			return dva_err_set(e, "synth band: %g Hz is above half the rate (%g Hz)",
			                   lo, fs / 2);
		s->kind = 1;
		s->lo = lo;
		s->hi = fmin(hi, fs / 2);
		s->scale = rms * rms / (s->hi - s->lo);
		return 0;
	}
	if (!strcmp(kind, "hsr350")) {
		static const double frac[4] = {0.15, 0.25, 0.50,
		                               0.10}; /* shares of the mean square */
		s->kind = 2;
		for (int i = 0; i < 4; i++) {
			compd d = {i};
			s->c[i] = frac[i] / integrate(comp_fn, &d, fs / 2);
		}
		s->scale = rms * rms;
		return 0;
	}
	return dva_err_set(e, "synth: unknown shape '%s' (band, hsr350, or a PSD table)", kind);
}

int dva_psd_shape_table(dva_psd_shape *s, const double *f, const double *S, size_t n, dva_err *e)
{
	memset(s, 0, sizeof *s);
	if (n < 2)
		return dva_err_set(e, "PSD table needs at least two rows");
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(f[i]) || !isfinite(S[i]) || S[i] < 0 || f[i] < 0)
			return dva_err_set(
			    e, "PSD table row %zu: frequency and PSD must be finite and >= 0",
			    i + 1);
		if (i && !(f[i] > f[i - 1]))
			return dva_err_set(e, "PSD table row %zu: frequencies must increase",
			                   i + 1);
	}
	s->kind = 0;
	s->tf = f;
	s->tS = S;
	s->tn = n;
	s->scale = 1;
	return 0;
}

int dva_signal_synth(const dva_psd_shape *s, double fs, size_t n, uint64_t seed, double *x,
                     dva_err *e)
{
	if (n < 2)
		return dva_err_set(e, "synth: need at least two samples");
	size_t L = dva_fft_size(n), nb = L / 2 + 1;
	double complex *X = fftw_alloc_complex(nb);
	if (!X)
		return dva_err_set(e, "out of memory for an FFT of %zu points", L);
	dva_rng r;
	dva_rng_seed(&r, seed);
	X[0] = 0;
	for (size_t k = 1; k < nb; k++) {
		double f = (double)k * fs / (double)L, S = dva_psd_shape_eval(s, f);
		if (k == nb - 1) /* Nyquist: a real coefficient of variance S fs L / 2 */
			X[k] = sqrt(S * fs * (double)L / 2) * dva_rng_gauss(&r);
		else {
			double sd = sqrt(S * fs * (double)L / 4), a = dva_rng_gauss(&r),
			       b = dva_rng_gauss(&r);
			X[k] = sd * (a + I * b);
		}
	}
	int rc = irfft_first(X, L, x, n, e);
	fftw_free(X);
	return rc;
}

/* L L^T = G for a positive semi-definite G (k x k, row-major): the
 * Cholesky factor with a pivot that rounding leaves at or below 0 taken as 0
 * (its column then 0), so a fully coherent G gives one non-zero column. */
static void psd_cholesky(const double *G, size_t k, double *L)
{
	memset(L, 0, k * k * sizeof *L);
	for (size_t j = 0; j < k; j++) {
		double d = G[j * k + j];
		for (size_t q = 0; q < j; q++)
			d -= L[j * k + q] * L[j * k + q];
		if (!(d > 1e-12))
			continue;
		L[j * k + j] = sqrt(d);
		for (size_t i = j + 1; i < k; i++) {
			double v = G[i * k + j];
			for (size_t q = 0; q < j; q++)
				v -= L[i * k + q] * L[j * k + q];
			L[i * k + j] = v / L[j * k + j];
		}
	}
}

int dva_synth_coherent(const double *x, size_t n, double fs, size_t k, dva_coherence_fn gamma,
                       void *gd, uint64_t seed, double *out, dva_err *e)
{
	if (k < 1 || n < 2)
		return dva_err_set(e, "coherent inputs: need at least one channel of two samples");
	size_t nb = n / 2 + 1;
	double *buf = fftw_alloc_real(n), *G = malloc(k * k * sizeof *G),
	       *L = malloc(k * k * sizeof *L);
	double complex *X = fftw_alloc_complex(nb), *Z = fftw_alloc_complex(k * nb);
	int rc = 0;
	if (!buf || !G || !L || !X || !Z) {
		rc = dva_err_set(e, "out of memory for %zu coherent channels of %zu samples", k, n);
		goto out;
	}
	memcpy(buf, x, n * sizeof *buf);
	fftw_plan fw = fftw_plan_dft_r2c_1d((int)n, buf, X, FFTW_ESTIMATE);
	fftw_execute(fw);
	fftw_destroy_plan(fw);
	/* Z_0 = X, the others X's magnitudes with independent phases (a real
	 * coefficient at 0 Hz and Nyquist: a random sign) */
	dva_rng r;
	dva_rng_seed(&r, seed);
	memcpy(Z, X, nb * sizeof *Z);
	for (size_t c = 1; c < k; c++)
		for (size_t q = 0; q < nb; q++) {
			double a = cabs(X[q]);
			if (q == 0 || (n % 2 == 0 && q == nb - 1))
				Z[c * nb + q] = dva_rng_uniform(&r) < 0.5 ? -a : a;
			else {
				double ph = 2 * M_PI * dva_rng_uniform(&r);
				Z[c * nb + q] = a * (cos(ph) + I * sin(ph));
			}
		}
	/* y = L z bin by bin, into Z in place (row b of L reaches z_0..z_b only,
	 * so the channels are made from the last down) */
	for (size_t q = 0; q < nb; q++) {
		double f = (double)q * fs / (double)n;
		for (size_t i = 0; i < k; i++)
			for (size_t j = 0; j < k; j++)
				G[i * k + j] = i == j ? 1 : gamma(gd, i, j, f);
		psd_cholesky(G, k, L);
		for (size_t b = k; b-- > 0;) {
			double complex v = 0;
			for (size_t c = 0; c <= b; c++)
				v += L[b * k + c] * Z[c * nb + q];
			Z[b * nb + q] = v;
		}
	}
	fftw_plan bw = fftw_plan_dft_c2r_1d((int)n, X, buf, FFTW_ESTIMATE);
	for (size_t b = 0; b < k; b++) {
		memcpy(X, Z + b * nb, nb * sizeof *X);
		fftw_execute(bw);
		for (size_t i = 0; i < n; i++)
			out[b * n + i] = buf[i] / (double)n;
	}
	fftw_destroy_plan(bw);
out:
	fftw_free(buf);
	fftw_free(X);
	fftw_free(Z);
	free(G);
	free(L);
	return rc;
}

double dva_psd_shape_ms(const dva_psd_shape *s, double fmax)
{
	return integrate(shape_fn, s, fmax);
}
