/* The measured-FRF model's table: allocation, the line lookup and
 * reciprocity (frf.h). */
#include "frf.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

dva_frf *dva_frf_new(size_t np, size_t nf, dva_err *e)
{
	if (np == 0 || nf == 0)
		return dva_err_set(e, "an FRF model needs a point and a frequency line"), NULL;
	if (np > 4096 || nf > ((size_t)-1) / sizeof(double complex) / np / np)
		return dva_err_set(e, "FRF model too large (%zu points x %zu lines)", np, nf), NULL;
	dva_frf *r = dva_xcalloc(1, sizeof *r, e);
	if (!r)
		return NULL;
	r->np = np;
	r->nf = nf;
	r->f = dva_xcalloc(nf, sizeof *r->f, e);
	r->H = dva_xcalloc(nf * np * np, sizeof *r->H, e);
	r->have = dva_xcalloc(np * np, 1, e);
	if (!r->f || !r->H || !r->have) {
		dva_frf_free(r);
		return NULL;
	}
	return r;
}

void dva_frf_free(dva_frf *r)
{
	if (!r)
		return;
	free(r->eps);
	free(r->f);
	free(r->H);
	free(r->have);
	free(r);
}

dva_frf *dva_frf_copy(const dva_frf *s, dva_err *e)
{
	dva_frf *r = dva_frf_new(s->np, s->nf, e);
	if (!r)
		return NULL;
	memcpy(r->f, s->f, s->nf * sizeof *r->f);
	memcpy(r->H, s->H, s->nf * s->np * s->np * sizeof *r->H);
	memcpy(r->have, s->have, s->np * s->np);
	r->nf_meas = s->nf_meas, r->meas_lo = s->meas_lo, r->meas_hi = s->meas_hi;
	r->ierr = s->ierr, r->ierr_f = s->ierr_f, r->ierr_a = s->ierr_a, r->ierr_b = s->ierr_b;
	r->averages = s->averages;
	if (s->eps) {
		size_t n = s->nf * s->np * s->np;
		if (!(r->eps = dva_xcalloc(n, sizeof *r->eps, e))) {
			dva_frf_free(r);
			return NULL;
		}
		memcpy(r->eps, s->eps, n * sizeof *r->eps);
	}
	return r;
}

size_t dva_frf_line(const dva_frf *r, double f_hz)
{
	size_t lo = 0, hi = r->nf;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (r->f[mid] < f_hz)
			lo = mid + 1;
		else
			hi = mid;
	}
	double tol = 1e-9 * fabs(f_hz);
	if (lo < r->nf && fabs(r->f[lo] - f_hz) <= tol)
		return lo;
	if (lo > 0 && fabs(r->f[lo - 1] - f_hz) <= tol)
		return lo - 1;
	return (size_t)-1;
}

size_t dva_frf_reciprocity(dva_frf *r)
{
	size_t n = 0, np = r->np;
	for (size_t a = 0; a < np; a++)
		for (size_t b = 0; b < np; b++) {
			if (r->have[a * np + b] != DVA_FRF_MISSING ||
			    r->have[b * np + a] != DVA_FRF_MEASURED)
				continue;
			for (size_t k = 0; k < r->nf; k++)
				r->H[(k * np + a) * np + b] = r->H[(k * np + b) * np + a];
			r->have[a * np + b] = DVA_FRF_RECIPROCAL;
			n++;
		}
	return n;
}

double dva_frf_reciprocity_error(const dva_frf *r, size_t a, size_t b)
{
	size_t np = r->np;
	if (a == b || r->have[a * np + b] != DVA_FRF_MEASURED ||
	    r->have[b * np + a] != DVA_FRF_MEASURED)
		return 0;
	double worst = 0;
	for (size_t k = 0; k < r->nf; k++) {
		double complex x = dva_frf_h(r, k, a, b), y = dva_frf_h(r, k, b, a);
		double s = fmax(cabs(x), cabs(y));
		if (s > 0)
			worst = fmax(worst, cabs(x - y) / s);
	}
	return worst;
}

int dva_frf_pick(const dva_frf *r, size_t p, double lo, double hi, double *f_r, double *zeta,
                 double *m_eff, dva_err *e)
{
	if (r->have[p * r->np + p] == DVA_FRF_MISSING)
		return dva_err_set(e, "no driving-point FRF at that point");
	size_t a = r->nf, b = 0, best = (size_t)-1;
	double top = -1;
	for (size_t k = 0; k < r->nf; k++) {
		if (r->f[k] < lo || r->f[k] > hi)
			continue;
		if (a == r->nf)
			a = k;
		b = k;
		double v = cabs(dva_frf_h(r, k, p, p));
		if (v > top)
			top = v, best = k;
	}
	if (best == (size_t)-1 || best == a || best == b)
		return dva_err_set(e, "the driving-point FRF has no peak inside %g .. %g Hz", lo,
		                   hi);
	double half = top / sqrt(2.0), f1 = NAN, f2 = NAN;
	for (size_t k = best; k > a && isnan(f1); k--) {
		double y0 = cabs(dva_frf_h(r, k - 1, p, p)), y1 = cabs(dva_frf_h(r, k, p, p));
		if (y0 <= half)
			f1 = r->f[k - 1] + (half - y0) / (y1 - y0) * (r->f[k] - r->f[k - 1]);
	}
	for (size_t k = best; k < b && isnan(f2); k++) {
		double y0 = cabs(dva_frf_h(r, k, p, p)), y1 = cabs(dva_frf_h(r, k + 1, p, p));
		if (y1 <= half)
			f2 = r->f[k] + (y0 - half) / (y0 - y1) * (r->f[k + 1] - r->f[k]);
	}
	if (isnan(f1) || isnan(f2))
		return dva_err_set(e,
		                   "the half-power points of the peak at %g Hz are not both inside "
		                   "%g .. %g Hz",
		                   r->f[best], lo, hi);
	double wr = 2 * M_PI * r->f[best], im = fabs(cimag(dva_frf_h(r, best, p, p)));
	*f_r = r->f[best];
	*zeta = (f2 - f1) / (2 * r->f[best]);
	if (!(im > 0) || !(*zeta > 0))
		return dva_err_set(e, "the peak at %g Hz has no damping to read", r->f[best]);
	*m_eff = 1 / (2 * *zeta * wr * wr * im);
	return 0;
}

int dva_frf_missing(long a, long b, dva_err *e)
{
	if (a == b)
		return dva_err_set(e, "no driving-point FRF at node %ld: H_%ld,%ld is not measured",
		                   a, a, a);
	return dva_err_set(
	    e, "no FRF between nodes %ld and %ld: neither H_%ld,%ld nor H_%ld,%ld is measured", a,
	    b, a, b, b, a);
}

/* ---- interpolation between lines ---- */

/* The Lagrange polynomial through (x[i], y[i]), i < n, at t. */
static double complex lagrange(const double *x, const double complex *y, size_t n, double t)
{
	double complex v = 0;
	for (size_t i = 0; i < n; i++) {
		double l = 1;
		for (size_t j = 0; j < n; j++)
			if (j != i)
				l *= (t - x[j]) / (x[i] - x[j]);
		v += l * y[i];
	}
	return v;
}

/* The third divided difference of y over four x, times the span cubed, over
 * the largest |y|: how far y is from a quadratic, on the values' scale. */
static double third(const double *x, const double complex *y)
{
	double complex d[4];
	double big = 0;
	for (size_t i = 0; i < 4; i++)
		d[i] = y[i], big = fmax(big, cabs(y[i]));
	for (size_t o = 1; o < 4; o++)
		for (size_t i = 3; i >= o; i--)
			d[i] = (d[i] - d[i - 1]) / (x[i] - x[i - o]);
	double span = x[3] - x[0];
	return big > 0 ? cabs(d[3]) * span * span * span / big : 0;
}

double complex dva_frf_interp(const dva_frf *r, size_t a, size_t b, double f_hz, int mode,
                              double *est)
{
	size_t nf = r->nf, np = r->np;
	if (est)
		*est = 0;
	size_t k = dva_frf_line(r, f_hz);
	if (k != (size_t)-1)
		return dva_frf_h(r, k, a, b);
	/* the interval [f_k, f_k+1] holding f_hz */
	size_t lo = 0, hi = nf - 1;
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (r->f[mid] <= f_hz)
			lo = mid;
		else
			hi = mid;
	}
	size_t s0 = lo > 0 ? lo - 1 : 0, n = nf < 4 ? nf : 4;
	if (s0 + n > nf)
		s0 = nf - n;
	double x[4];
	double complex y[4], g[4];
	int inv = n == 4;
	for (size_t i = 0; i < n; i++) {
		x[i] = r->f[s0 + i];
		y[i] = r->H[((s0 + i) * np + a) * np + b];
		if (y[i] == 0)
			inv = 0;
		else
			g[i] = 1 / y[i];
	}
	if (inv && third(x, g) >= third(x, y))
		inv = 0;
	const double complex *v = inv ? g : y;
	double complex c = lagrange(x, v, n, f_hz);
	double complex q0 = n > 2 ? lagrange(x, v, n - 1, f_hz) : c,
	               q1 = n > 2 ? lagrange(x + 1, v + 1, n - 1, f_hz) : c;
	if (inv)
		c = 1 / c, q0 = 1 / q0, q1 = 1 / q1;
	if (est)
		*est = fmax(cabs(c - q0), cabs(c - q1));
	return mode == DVA_FRF_QUAD_LO ? q0 : mode == DVA_FRF_QUAD_HI ? q1 : c;
}

dva_frf *dva_frf_resample(const dva_frf *r, const double *f, size_t n, int mode, dva_err *e)
{
	if (r->nf < 4)
		return dva_err_set(e,
		                   "interpolation needs at least 4 measured lines (the FRFs have "
		                   "%zu)",
		                   r->nf),
		       NULL;
	double flo = r->f[0], fhi = r->f[r->nf - 1];
	for (size_t i = 0; i < n; i++)
		if (!(f[i] >= flo * (1 - 1e-9) && f[i] <= fhi * (1 + 1e-9)) ||
		    (i && !(f[i] > f[i - 1])))
			return dva_err_set(
			           e,
			           i && f[i] <= f[i - 1]
			               ? "interpolation lines must increase (%.9g Hz)"
			               : "%.9g Hz is outside the measured band %.9g .. %.9g "
			                 "Hz: dva interpolates between measured lines, it "
			                 "does not extrapolate",
			           f[i], flo, fhi),
			       NULL;
	size_t np = r->np;
	dva_frf *o = dva_frf_new(np, n, e);
	if (!o)
		return NULL;
	memcpy(o->f, f, n * sizeof *f);
	memcpy(o->have, r->have, np * np);
	o->nf_meas = r->nf_meas ? r->nf_meas : r->nf;
	o->meas_lo = r->nf_meas ? r->meas_lo : flo;
	o->meas_hi = r->nf_meas ? r->meas_hi : fhi;
	o->averages = r->averages;
	o->ierr = r->nf_meas ? r->ierr : 0;
	o->ierr_f = r->ierr_f, o->ierr_a = r->ierr_a, o->ierr_b = r->ierr_b;
	if (r->eps && !(o->eps = dva_xcalloc(n * np * np, sizeof *o->eps, e))) {
		dva_frf_free(o);
		return NULL;
	}
	for (size_t a = 0; a < np; a++)
		for (size_t b = 0; b < np; b++) {
			if (r->have[a * np + b] == DVA_FRF_MISSING)
				continue;
			double big = 0;
			for (size_t k = 0; k < r->nf; k++)
				big = fmax(big, cabs(dva_frf_h(r, k, a, b)));
			size_t k = 0;
			for (size_t i = 0; i < n; i++) {
				double est;
				double complex h = dva_frf_interp(r, a, b, f[i], mode, &est);
				o->H[(i * np + a) * np + b] = h;
				double rel = est / cabs(h);
				if (cabs(h) >= DVA_FRF_IERR_FLOOR * big && rel > o->ierr)
					o->ierr = rel, o->ierr_f = f[i], o->ierr_a = a,
					o->ierr_b = b;
				if (!r->eps)
					continue;
				while (k + 2 < r->nf && r->f[k + 1] <= f[i])
					k++; /* eps linear between the lines around f[i] */
				double t = (f[i] - r->f[k]) / (r->f[k + 1] - r->f[k]);
				t = fmin(fmax(t, 0), 1);
				o->eps[(i * np + a) * np + b] =
				    (1 - t) * r->eps[(k * np + a) * np + b] +
				    t * r->eps[((k + 1) * np + a) * np + b];
			}
		}
	return o;
}

double dva_frf_coherence_error(double g2, long n_d)
{
	if (!(g2 > 0) || n_d < 1)
		return 1;
	if (g2 >= 1)
		return 0;
	return sqrt(1 - g2) / (sqrt(g2) * sqrt(2.0 * (double)n_d));
}
