/* Load cases by superposition of single-input coupled receptances (see
 * loadcase.h): the rows needed, one solve per (row, input), and the
 * combination per frequency. */
#include "loadcase.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double complex dva_case_weight(const dva_excitation *x, size_t b, double w)
{
	if (!x->cased)
		return 1;
	double p = -w * x->delay[b];
	return x->scale[b] * CMPLX(cos(p), sin(p));
}

/* Rows of G: the output, then (for motion, or transmissibility under
 * force) the input nodes. */
static size_t case_rows(const dva_excitation *x)
{
	return x->motion || x->kind == DVA_TRANSMISSIBILITY ? 1 + x->nin : 1;
}

/* The single-input, unit-force receptance excitation for row r, input b. */
static dva_excitation case_sub(const dva_excitation *x, size_t r, size_t b)
{
	dva_excitation s;
	memset(&s, 0, sizeof s);
	s.nin = 1;
	s.in[0] = x->in[b];
	s.out = r == 0 ? x->out : x->in[r - 1];
	s.kind = DVA_RECEPTANCE;
	return s;
}

/* Gaussian elimination with partial pivoting, row-major n x n, in place. */
static int csolve(size_t n, double complex *A, double complex *b)
{
	for (size_t k = 0; k < n; k++) {
		size_t p = k;
		for (size_t i = k + 1; i < n; i++)
			if (cabs(A[i * n + k]) > cabs(A[p * n + k]))
				p = i;
		if (!(cabs(A[p * n + k]) > 0))
			return -1;
		if (p != k) {
			for (size_t j = 0; j < n; j++) {
				double complex t = A[k * n + j];
				A[k * n + j] = A[p * n + j];
				A[p * n + j] = t;
			}
			double complex t = b[k];
			b[k] = b[p];
			b[p] = t;
		}
		for (size_t i = k + 1; i < n; i++) {
			double complex l = A[i * n + k] / A[k * n + k];
			for (size_t j = k; j < n; j++)
				A[i * n + j] -= l * A[k * n + j];
			b[i] -= l * b[k];
		}
	}
	for (size_t k = n; k-- > 0;) {
		double complex s = b[k];
		for (size_t j = k + 1; j < n; j++)
			s -= A[k * n + j] * b[j];
		b[k] = s / A[k * n + k];
	}
	return 0;
}

/* G[(r * nin + b) * nf + i]: row r, input b, frequency i. */
static int combine(const dva_excitation *x, const double *f_hz, size_t nf, const double complex *G,
                   double complex *H, dva_err *e)
{
	size_t B = x->nin;
	double complex A[DVA_MAX_INPUTS * DVA_MAX_INPUTS], c[DVA_MAX_INPUTS];
#define GV(r, b, i) G[((r)*B + (b)) * nf + (i)]
	for (size_t i = 0; i < nf; i++) {
		double w = 2 * M_PI * f_hz[i];
		for (size_t b = 0; b < B; b++)
			c[b] = dva_case_weight(x, b, w);
		double complex uo = 0, um = 0;
		if (!x->motion) {
			for (size_t b = 0; b < B; b++)
				uo += c[b] * GV(0, b, i);
			if (x->kind == DVA_TRANSMISSIBILITY) {
				for (size_t q = 0; q < B; q++)
					for (size_t b = 0; b < B; b++)
						um += c[b] * GV(1 + q, b, i);
				um /= (double)B;
			}
		} else {
			int finite = 1;
			for (size_t q = 0; q < B; q++)
				for (size_t b = 0; b < B; b++) {
					A[q * B + b] = GV(1 + q, b, i);
					finite &= isfinite(creal(A[q * B + b])) &&
					          isfinite(cimag(A[q * B + b]));
				}
			if (!finite || csolve(B, A, c))
				return dva_err_set(e,
				                   "load case at %g Hz: the receptances among the "
				                   "inputs are %s (an undamped mode there?)",
				                   f_hz[i], finite ? "singular" : "infinite");
			for (size_t b = 0; b < B; b++)
				uo += GV(0, b, i) * c[b];
		}
		double complex r = uo;
		if (x->kind == DVA_TRANSMISSIBILITY && !x->motion) {
			if (um == 0)
				return dva_err_set(e,
				                   "transmissibility undefined at %g Hz: the input "
				                   "nodes do not move",
				                   f_hz[i]);
			r = uo / um;
		} else if (x->kind == DVA_MOBILITY)
			r = CMPLX(0, w) * uo;
		else if (x->kind == DVA_ACCELERANCE)
			r = -w * w * uo;
		else if (x->kind == DVA_RELATIVE)
			r = uo - 1; /* against the reference motion X */
		H[i] = isinf(creal(uo)) || isinf(cimag(uo)) ? CMPLX(INFINITY, 0) : r;
	}
#undef GV
	return 0;
}

int dva_case_response(const dva_model *m, const dva_absorber *a, size_t na, const dva_excitation *x,
                      dva_solver solver, const double *f_hz, size_t nf, double complex *H,
                      dva_resp_watch *w, dva_err *e)
{
	size_t R = case_rows(x), B = x->nin;
	double complex *G = malloc((R * B * nf > 0 ? R * B * nf : 1) * sizeof *G);
	if (!G)
		return dva_err_set(e, "out of memory");
	int rc = 0;
	for (size_t r = 0; r < R && !rc; r++)
		for (size_t b = 0; b < B && !rc; b++) {
			dva_excitation s = case_sub(x, r, b);
			rc = dva_response_watched(m, a, na, &s, solver, f_hz, nf,
			                          G + (r * B + b) * nf, w, e);
		}
	if (!rc)
		rc = combine(x, f_hz, nf, G, H, e);
	if (w && !rc)
		w->done = nf;
	free(G);
	return rc;
}
