/* The measured-FRF table's interpolation (frf.h dva_frf_resample): FRFs
 * synthesised from a modal model at a coarse and a fine spacing; the coarse
 * table interpolated onto the fine lines against the fine table. A single
 * mode's 1/H is a quadratic in f, which the cubic in 1/H holds to rounding;
 * over several modes and anti-resonances the error stays under the estimate
 * (the distance to the quadratics one degree less), and far under a straight
 * line through H. Outside the measured band: refused. The coherence error. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../../src/core/frf.h"
#include "tap.h"

/* Modes f_j (Hz), zeta_j, shapes at two points; H_ab = sum phi_a phi_b / (M (w_j^2 - w^2 + 2 i zeta
 * w_j w)). */
typedef struct modal {
	size_t nm;
	double f[8], z[8], phi[8][2];
} modal;

static double complex synth(const modal *m, size_t a, size_t b, double f)
{
	double complex h = 0;
	double w = 2 * M_PI * f;
	for (size_t j = 0; j < m->nm; j++) {
		double wj = 2 * M_PI * m->f[j];
		h += m->phi[j][a] * m->phi[j][b] / (wj * wj - w * w + 2 * I * m->z[j] * wj * w);
	}
	return h;
}

static dva_frf *table(const modal *m, double lo, double df, size_t nf)
{
	dva_err e = {0};
	dva_frf *r = dva_frf_new(2, nf, &e);
	for (size_t k = 0; k < nf; k++) {
		r->f[k] = lo + df * (double)k;
		for (size_t a = 0; a < 2; a++)
			for (size_t b = 0; b < 2; b++)
				r->H[(k * 2 + a) * 2 + b] = synth(m, a, b, r->f[k]);
	}
	for (size_t i = 0; i < 4; i++)
		r->have[i] = DVA_FRF_MEASURED;
	return r;
}

/* Interpolates the coarse table onto the fine one's lines; the worst error
 * relative to the entry's largest |H|, the worst error over its estimate
 * (lines where |H| is above 1 % of the largest), the worst error of linear
 * interpolation in re/im. */
static void compare(const dva_frf *c, const dva_frf *fine, double *worst, double *over, double *lin)
{
	dva_err e = {0};
	dva_frf *o = dva_frf_resample(c, fine->f, fine->nf, DVA_FRF_CUBIC, &e);
	*worst = *over = *lin = 0;
	if (!o) {
		*worst = *over = *lin = INFINITY;
		diag("%s", e.msg);
		return;
	}
	for (size_t a = 0; a < 2; a++)
		for (size_t b = 0; b < 2; b++) {
			double big = 0;
			for (size_t k = 0; k < fine->nf; k++)
				big = fmax(big, cabs(dva_frf_h(fine, k, a, b)));
			for (size_t k = 0; k < fine->nf; k++) {
				double est, fk = fine->f[k];
				double complex h = dva_frf_interp(c, a, b, fk, DVA_FRF_CUBIC, &est),
				               x = dva_frf_h(fine, k, a, b);
				double err = cabs(h - x);
				if (cabs(dva_frf_h(o, k, a, b) - h) > 0)
					*worst = INFINITY; /* resample and interp disagree */
				*worst = fmax(*worst, err / big);
				if (cabs(x) > 0.01 * big && err > 0)
					*over = fmax(*over, err / fmax(est, 1e-12 * big));
				size_t j = 0;
				while (j + 2 < c->nf && c->f[j + 1] <= fk)
					j++;
				double t = (fk - c->f[j]) / (c->f[j + 1] - c->f[j]);
				double complex l =
				    (1 - t) * dva_frf_h(c, j, a, b) + t * dva_frf_h(c, j + 1, a, b);
				*lin = fmax(*lin, cabs(l - x) / big);
			}
		}
	dva_frf_free(o);
}

int main(void)
{
	dva_err e = {0};
	/* one mode, 10 Hz, 2 %: 1/H = (w_1^2 - w^2 + 2 i zeta w_1 w) / phi^2 is a quadratic in f */
	modal one = {1, {10}, {0.02}, {{1, 0.5}}};
	dva_frf *c1 = table(&one, 5, 0.5, 21), *f1 = table(&one, 5, 0.01, 1001);
	double worst, over, lin;
	compare(c1, f1, &worst, &over, &lin);
	ok(worst < 1e-12,
	   "one mode, lines 0.5 Hz apart (wider than the half-power band, 0.4 Hz) onto 0.01 Hz: "
	   "the cubic in 1/H is exact (%.3g of the peak; a straight line through H: %.3g)",
	   worst, lin);
	ok(lin > 0.3, "a straight line through H cuts that peak by %.0f %%", 100 * lin);

	/* four modes (2 % and 1 %), close pairs, anti-resonances in between */
	modal four = {4,
	              {12, 14.5, 31, 47},
	              {0.02, 0.01, 0.02, 0.015},
	              {{1, 0.8}, {0.7, -0.9}, {1, -0.6}, {0.5, 1}}};
	double dfs[] = {0.1, 0.2};
	for (size_t i = 0; i < 2; i++) {
		size_t n = (size_t)(50 / dfs[i] + 0.5) + 1;
		dva_frf *c = table(&four, 5, dfs[i], n), *f = table(&four, 5, 0.005, 10001);
		compare(c, f, &worst, &over, &lin);
		ok(over <= 1 && worst < lin,
		   "four modes, lines %.2g Hz apart onto 0.005 Hz: error %.3g of the peak, at most "
		   "%.3g "
		   "times the estimate (straight line through H: %.3g)",
		   dfs[i], worst, over, lin);
		dva_frf_free(c);
		dva_frf_free(f);
	}
	/* the error falls with the spacing: halving it */
	{
		dva_frf *ca = table(&four, 5, 0.2, 251), *cb = table(&four, 5, 0.1, 501),
		        *f = table(&four, 5, 0.005, 10001);
		double wa, wb;
		compare(ca, f, &wa, &over, &lin);
		compare(cb, f, &wb, &over, &lin);
		ok(wa / wb > 4, "halving the spacing divides the error by %.3g (%.3g -> %.3g)",
		   wa / wb, wa, wb);
		dva_frf_free(ca);
		dva_frf_free(cb);
		dva_frf_free(f);
	}

	/* outside the measured band: refused */
	double out[] = {4.9, 6};
	dva_frf *o = dva_frf_resample(c1, out, 2, DVA_FRF_CUBIC, &e);
	ok(!o && strstr(e.msg, "outside the measured band"), "a line below the band refused: %s",
	   e.msg);
	dva_frf_free(o);
	double in[] = {5, 7.25, 15};
	o = dva_frf_resample(c1, in, 3, DVA_FRF_CUBIC, &e);
	ok(o && o->nf_meas == 21 && o->meas_lo == 5 && o->meas_hi == 15 &&
	       o->H[(0 * 2 + 0) * 2 + 0] == c1->H[0],
	   "inside: the measured lines' count and band kept, a measured line copied as it is");
	dva_frf_free(o);

	/* Bendat & Piersol: g2 0.9, 10 averages: sqrt(0.1) / (sqrt(0.9) sqrt(20)) */
	is_close(dva_frf_coherence_error(0.9, 10), sqrt(0.1) / (sqrt(0.9) * sqrt(20)), 1e-15, 0,
	         "random error of |H| at coherence 0.9, 10 averages");
	ok(dva_frf_coherence_error(1, 10) == 0 && dva_frf_coherence_error(0, 10) == 1,
	   "coherence 1: no random error; 0: unknown (1)");
	dva_frf_free(c1);
	dva_frf_free(f1);
	return done_testing();
}
