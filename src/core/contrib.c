/* Modal contributions at one frequency, with or without absorbers (see contrib.h). */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "contrib.h"
#include "loadcase.h"

static int by_share(const void *pa, const void *pb)
{
	const dva_contrib *a = pa, *b = pb;
	if (a->signed_share != b->signed_share)
		return a->signed_share < b->signed_share ? 1 : -1;
	return a->mode < b->mode ? -1 : a->mode > b->mode;
}

/* sum_j phi_j(a) phi_j(b) d_j */
static double complex hxy(const dva_model *m, const double complex *d, size_t a, size_t b)
{
	double complex v = 0;
	for (size_t j = 0; j < m->nm; j++)
		v += dva_model_phi(m, a, j) * dva_model_phi(m, b, j) * d[j];
	return v;
}

int dva_contrib_at(const dva_model *m, const dva_absorber *a, size_t na, const dva_excitation *x,
                   double f_hz, dva_contrib *out, double complex *total, dva_err *e)
{
	if (!(f_hz > 0) || !isfinite(f_hz))
		return dva_err_set(e, "contributions need a positive frequency (got %g Hz)", f_hz);
	if (x->nin == 0)
		return dva_err_set(e, "contributions need an input node");
	if (x->kind == DVA_RELATIVE)
		return dva_err_set(e, "contributions of the modes to the relative displacement do "
		                      "not sum to it (the input's own motion is subtracted): use "
		                      "response receptance under motion input (the output over the "
		                      "input displacement) for them");
	size_t J = m->nm, nin = x->nin, np = 0;
	double w = 2 * M_PI * f_hz;
	double complex *d = dva_xcalloc(J, sizeof *d, e);
	size_t *pn = dva_xcalloc(na + 1, sizeof *pn, e);
	size_t *pa = dva_xcalloc(na + 1, sizeof *pa, e);
	double complex *G = dva_xcalloc((na + 1) * (na + 1), sizeof *G, e);
	double complex *X = dva_xcalloc((na + 1) * (nin + 1), sizeof *X, e);
	double complex *F = dva_xcalloc(nin * nin + nin, sizeof *F, e);
	lapack_int *ipiv = dva_xcalloc(na + nin + 1, sizeof *ipiv, e);
	int rc = -1;
	if (!d || !pn || !pa || !G || !X || !F || !ipiv)
		goto done;
	for (size_t j = 0; j < J; j++) {
		double wj = 2 * M_PI * m->freq[j];
		double complex den = m->mass[j] * (wj * wj - w * w + 2.0 * I * m->zeta[j] * wj * w);
		if (den == 0) {
			dva_err_set(e, "%g Hz is exactly on the undamped mode %zu", f_hz, j + 1);
			goto done;
		}
		d[j] = 1.0 / den;
	}
	for (size_t n = 0; n < na; n++)
		if (a[n].on)
			pa[np] = n, pn[np++] = a[n].node;
	/* X = G^-1 H_PI: the absorber forces per unit force at each input */
	if (np) {
		for (size_t r = 0; r < np; r++) {
			for (size_t q = 0; q < np; q++)
				G[q * np + r] = hxy(m, d, pn[r], pn[q]);
			const dva_absorber *ab = &a[pa[r]];
			G[r * np + r] += 1.0 / (ab->k + I * w * ab->c) - 1.0 / (w * w * ab->m);
			for (size_t i = 0; i < nin; i++)
				X[i * np + r] = hxy(m, d, pn[r], x->in[i]);
		}
		if (LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)np, (lapack_int)nin,
		                  (lapack_complex_double *)G, (lapack_int)np, ipiv,
		                  (lapack_complex_double *)X, (lapack_int)np) != 0) {
			dva_err_set(e, "the coupled system is singular at %g Hz", f_hz);
			goto done;
		}
	}
	/* the input forces: the load case's weights c_b (unit forces in phase
	 * without one), or those that move the inputs by c_b */
	double complex *Fi = F + nin * nin;
	for (size_t i = 0; i < nin; i++)
		Fi[i] = x->cased ? dva_case_weight(x, i, w) : 1.0;
	double complex scale = 1.0;
	if (x->motion) {
		for (size_t r = 0; r < nin; r++)
			for (size_t q = 0; q < nin; q++) {
				double complex v = hxy(m, d, x->in[r], x->in[q]);
				for (size_t n = 0; n < np; n++)
					v -= hxy(m, d, x->in[r], pn[n]) * X[q * np + n];
				F[q * nin + r] = v;
			}
		if (LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)nin, 1, (lapack_complex_double *)F,
		                  (lapack_int)nin, ipiv, (lapack_complex_double *)Fi,
		                  (lapack_int)nin) != 0) {
			dva_err_set(e, "the input motion cannot be prescribed at %g Hz", f_hz);
			goto done;
		}
		if (x->kind == DVA_MOBILITY)
			scale = I * w;
		else if (x->kind == DVA_ACCELERANCE)
			scale = -w * w;
	} else if (x->kind == DVA_MOBILITY) {
		scale = I * w;
	} else if (x->kind == DVA_ACCELERANCE) {
		scale = -w * w;
	} else if (x->kind == DVA_TRANSMISSIBILITY) {
		/* divide by the mean coupled response of the input nodes under the
		 * same forces */
		double complex hii = 0;
		for (size_t r = 0; r < nin; r++)
			for (size_t q = 0; q < nin; q++) {
				double complex v = hxy(m, d, x->in[r], x->in[q]);
				for (size_t n = 0; n < np; n++)
					v -= hxy(m, d, x->in[r], pn[n]) * X[q * np + n];
				hii += v * Fi[q];
			}
		scale = (double)nin / hii;
	}
	/* absorber forces g_n = sum_i X(n, i) F_i, then the coupled modal coordinates */
	double complex g[DVA_MAX_INPUTS + 64];
	double complex *gp = np <= 64 ? g : dva_xcalloc(np, sizeof *gp, e);
	if (!gp)
		goto done;
	for (size_t n = 0; n < np; n++) {
		gp[n] = 0;
		for (size_t i = 0; i < nin; i++)
			gp[n] += X[i * np + n] * Fi[i];
	}
	double complex T = 0;
	double msum = 0;
	for (size_t j = 0; j < J; j++) {
		double complex q = 0;
		for (size_t i = 0; i < nin; i++)
			q += dva_model_phi(m, x->in[i], j) * Fi[i];
		for (size_t n = 0; n < np; n++)
			q -= dva_model_phi(m, pn[n], j) * gp[n];
		out[j].mode = j;
		out[j].c = scale * dva_model_phi(m, x->out, j) * q * d[j];
		T += out[j].c;
		msum += cabs(out[j].c);
	}
	if (gp != g)
		free(gp);
	double t2 = creal(T * conj(T));
	for (size_t j = 0; j < J; j++) {
		out[j].signed_share = t2 > 0 ? creal(out[j].c * conj(T)) / t2 : 0;
		out[j].mag_share = msum > 0 ? cabs(out[j].c) / msum : 0;
	}
	qsort(out, J, sizeof *out, by_share);
	if (total)
		*total = T;
	rc = 0;
done:
	free(d), free(pn), free(pa), free(G), free(X), free(F), free(ipiv);
	return rc;
}
