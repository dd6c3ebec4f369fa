/* The design plan: receptances among candidate nodes, output and inputs,
 * precomputed once (BLAS dgemm over all frequencies) and reused by every
 * evaluation of a design. See plan.h. */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plan.h"

#include "loadcase.h"

#define NONE ((size_t)-1)

struct dva_plan {
	size_t nf, nc, ns, J, nS, nin, nn;
	int motion;
	dva_resp_kind kind;
	double complex *cw; /* nf * nin: the load case's weights c_b at each frequency, or NULL */
	double *f, *w;
	size_t *cand;
	size_t *cidx;          /* per model node: its candidate index, or NONE */
	double *phic;          /* nc * J */
	double complex *d;     /* ns * nf * J: 1 / (M_j (w_j^2 - w^2 + 2 i zeta_j w_j w)) */
	double complex *hss;   /* ns * nf * nS * nS */
	double complex *hcs;   /* ns * nc * nf * nS */
	double complex *hsc;   /* nc * nf * nS: H(point, candidate) of an FRF model, where it
	                          need not equal H(candidate, point); NULL: hcs */
	double complex *hdiag; /* ns * nc * nf */
	double complex *hcc;   /* ns * nc * nf * nc, or NULL: pairs summed when needed */
	double *rcc;           /* nc * nc residual flexibility among candidates, or NULL */
};

/* The points of the excitation: 0 the output, then either the summed force
 * pattern of the inputs (force in phase) or each input node (motion, or a
 * load case: its weights depend on the frequency and are applied per
 * evaluation). */
typedef struct point {
	size_t n;
	const size_t *node;
	double wt;
} point;

static double resid_of(const dva_model *m, const long *rpos, const point *a, const point *b)
{
	double r = 0;
	for (size_t i = 0; i < a->n; i++) {
		long pa = rpos[a->node[i]];
		if (pa < 0)
			continue;
		for (size_t k = 0; k < b->n; k++) {
			long pb = rpos[b->node[k]];
			if (pb >= 0)
				r += a->wt * b->wt * m->resid[(size_t)pa * m->nr + (size_t)pb];
		}
	}
	return r;
}

void dva_plan_free(dva_plan *p)
{
	if (!p)
		return;
	free(p->f), free(p->w), free(p->cand), free(p->cidx), free(p->phic), free(p->d),
	    free(p->hss);
	free(p->hcs), free(p->hsc), free(p->hdiag), free(p->hcc), free(p->rcc), free(p->cw);
	free(p);
}

size_t dva_plan_nf(const dva_plan *p)
{
	return p->nf;
}
size_t dva_plan_ns(const dva_plan *p)
{
	return p->ns;
}
const double *dva_plan_freqs(const dva_plan *p)
{
	return p->f;
}
size_t dva_plan_ncand(const dva_plan *p)
{
	return p->nc;
}
size_t dva_plan_node(const dva_plan *p, size_t c)
{
	return p->cand[c];
}
size_t dva_plan_cand(const dva_plan *p, size_t node)
{
	return node < p->nn ? p->cidx[node] : NONE;
}

/* C (nc x ldc-strided) = phic (nc x J) * B (J x cols real), B given as complex J x (cols/2). */
static void mul_phi(const dva_plan *p, const double *A, const double complex *B, size_t cols_c,
                    double complex *C, size_t ldc_c)
{
	cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)p->nc, (int)(2 * cols_c),
	            (int)p->J, 1.0, A, (int)p->J, (const double *)B, (int)(2 * cols_c), 0.0,
	            (double *)C, (int)(2 * ldc_c));
}

/* H between two points of an FRF model at line k (the weighted sum over
 * their nodes); a missing entry is an error when need is set, else 0. */
static int frf_points(const dva_model *m, size_t k, const point *a, const point *b, int need,
                      double complex *h, dva_err *e)
{
	const dva_frf *r = m->frf;
	double complex v = 0;
	for (size_t i = 0; i < a->n; i++)
		for (size_t j = 0; j < b->n; j++) {
			size_t na = a->node[i], nb = b->node[j];
			if (r->have[na * r->np + nb] == DVA_FRF_MISSING) {
				*h = 0;
				if (!need)
					return 0;
				return dva_frf_missing(m->nodes[na].label, m->nodes[nb].label, e);
			}
			v += dva_frf_h(r, k, na, nb);
		}
	*h = a->wt * b->wt * v;
	return 0;
}

/* The plan of an FRF model: its arrays straight from the table, each
 * direction as measured. pts are the nS excitation points. */
static int plan_frf(dva_plan *p, const dva_model *m, const point *pts, dva_err *e)
{
	size_t nf = p->nf, nc = p->nc, nS = p->nS;
	int tr = p->motion || p->kind == DVA_TRANSMISSIBILITY;
	p->hsc = dva_xcalloc(nc * nf * nS, sizeof *p->hsc, e);
	if (!p->hsc)
		return -1;
	for (size_t i = 0; i < nf; i++) {
		size_t k = dva_frf_line(m->frf, p->f[i]);
		if (k == (size_t)-1)
			return dva_err_set(e,
			                   "design plan: %g Hz is not a frequency line of the "
			                   "measured FRFs",
			                   p->f[i]);
		for (size_t a = 0; a < nS; a++)
			for (size_t b = 0; b < nS; b++)
				if (frf_points(m, k, &pts[a], &pts[b],
				               !(a == 0 && b == 0) && (tr || !(a == 1 && b == 1)),
				               &p->hss[(i * nS + a) * nS + b], e))
					return -1;
		for (size_t c = 0; c < nc; c++) {
			point pc = {1, &p->cand[c], 1.0};
			for (size_t a = 0; a < nS; a++)
				if (frf_points(m, k, &pc, &pts[a], a > 0,
				               &p->hcs[(c * nf + i) * nS + a], e) ||
				    frf_points(m, k, &pts[a], &pc, a == 0 || tr,
				               &p->hsc[(c * nf + i) * nS + a], e))
					return -1;
			for (size_t c2 = 0; c2 < nc; c2++) {
				point pc2 = {1, &p->cand[c2], 1.0};
				if (frf_points(m, k, &pc, &pc2, 1, &p->hcc[(c * nf + i) * nc + c2],
				               e))
					return -1;
			}
			p->hdiag[c * nf + i] = p->hcc[(c * nf + i) * nc + c];
		}
	}
	return 0;
}

/* Scenario sc's factor on mode j's modal mass (plan.h: mass_scale). */
static double mass_scale(const dva_plan_spec *s, size_t sc, size_t j)
{
	return s->scale && s->mass_scale ? s->mass_scale[sc * s->model->nm + j] : 1.0;
}

/* whether dva_plan_new keeps every candidate pair (hcc) */
static int plan_full(const dva_plan_spec *s, double ns)
{
	return s->model->frf || s->full_pairs > 0 ||
	       (s->full_pairs == 0 && ns * (double)s->nc * (double)s->nc * (double)s->nf <= 4e6);
}

double dva_plan_bytes(const dva_plan_spec *s)
{
	const dva_model *m = s->model;
	double nf = (double)s->nf, nc = (double)s->nc, J = (double)m->nm;
	double ns = s->scale ? (double)s->ns : 1;
	double nS = s->x->motion || s->x->cased ? 1.0 + (double)s->x->nin : 2;
	double z = (double)sizeof(double complex), r = (double)sizeof(double);
	double b = 2 * nf * r + 2 * nc * J * r + (double)m->nn * 2 * r + J * nS * r;
	b += ns * nf * (J + nS * nS + nc * nS + nc) * z; /* d, hss, hcs, hdiag */
	b += J * nf * nS * z;                            /* the dgemm's right-hand side */
	if (s->x->cased)
		b += nf * (double)s->x->nin * z;
	if (m->frf)
		b += nc * nf * nS * z;
	if (plan_full(s, ns))
		b += ns * nc * nf * nc * z + fmin(J * nf * nc * z, 32e6);
	return b;
}

dva_plan *dva_plan_new(const dva_plan_spec *s, dva_err *e)
{
	const dva_model *m = s->model;
	const dva_excitation *x = s->x;
	if (s->nf == 0 || s->nc == 0)
		return dva_err_set(e, "design plan: no frequencies or no candidate nodes"), NULL;
	if (x->nin == 0 || x->nin > DVA_MAX_INPUTS)
		return dva_err_set(e, "design plan: no input node"), NULL;
	if (x->kind == DVA_RELATIVE && !x->motion)
		return dva_err_set(e, "the relative displacement needs motion input (input ... "
		                      "motion)"),
		       NULL;
	for (size_t i = 0; i < s->nf; i++)
		if (!(s->f_hz[i] > 0) || !isfinite(s->f_hz[i]))
			return dva_err_set(e, "design plan: frequency %g Hz is not positive",
			                   s->f_hz[i]),
			       NULL;
	dva_plan *p = dva_xcalloc(1, sizeof *p, e);
	if (!p)
		return NULL;
	p->nf = s->nf, p->nc = s->nc, p->ns = s->scale ? s->ns : 1, p->J = m->nm;
	p->motion = x->motion, p->kind = x->kind, p->nin = x->nin;
	int each = x->motion || x->cased;
	p->nS = each ? 1 + x->nin : 2;
	size_t nf = p->nf, nc = p->nc, ns = p->ns, J = p->J, nS = p->nS;
	p->f = dva_xcalloc(nf, sizeof *p->f, e);
	p->w = dva_xcalloc(nf, sizeof *p->w, e);
	p->cand = dva_xcalloc(nc, sizeof *p->cand, e);
	p->nn = m->nn;
	p->cidx = dva_xcalloc(m->nn ? m->nn : 1, sizeof *p->cidx, e);
	p->phic = dva_xcalloc(nc * J, sizeof *p->phic, e);
	p->d = dva_xcalloc(ns * nf * J, sizeof *p->d, e);
	p->hss = dva_xcalloc(ns * nf * nS * nS, sizeof *p->hss, e);
	p->hcs = dva_xcalloc(ns * nc * nf * nS, sizeof *p->hcs, e);
	p->hdiag = dva_xcalloc(ns * nc * nf, sizeof *p->hdiag, e);
	double *phis = dva_xcalloc(J * nS, sizeof *phis, e),
	       *phi2 = dva_xcalloc(nc * J, sizeof *phi2, e);
	long *rpos = dva_xcalloc(m->nn, sizeof *rpos, e);
	double complex *B = dva_xcalloc(J * nf * nS, sizeof *B, e);
	int full = plan_full(s, (double)ns);
	if (full)
		p->hcc = dva_xcalloc(ns * nc * nf * nc, sizeof *p->hcc, e);
	if (!p->f || !p->w || !p->cand || !p->cidx || !p->phic || !p->d || !p->hss || !p->hcs ||
	    !p->hdiag || !phis || !phi2 || !rpos || !B || (full && !p->hcc))
		goto fail;

	for (size_t i = 0; i < m->nn; i++)
		p->cidx[i] = NONE;
	for (size_t c = nc; c-- > 0;) {
		if (s->cand[c] >= m->nn) {
			dva_err_set(e, "design plan: candidate node index %zu outside the model",
			            s->cand[c]);
			goto fail;
		}
		p->cand[c] = s->cand[c];
		p->cidx[s->cand[c]] = c;
		for (size_t j = 0; j < J; j++) {
			p->phic[c * J + j] = dva_model_phi(m, s->cand[c], j);
			phi2[c * J + j] = p->phic[c * J + j] * p->phic[c * J + j];
		}
	}
	point pts[1 + DVA_MAX_INPUTS];
	pts[0] = (point){1, &x->out, 1.0};
	if (each)
		for (size_t i = 0; i < x->nin; i++)
			pts[1 + i] = (point){1, &x->in[i], 1.0};
	else
		pts[1] = (point){x->nin, x->in, 1.0};
	for (size_t k = 0; k < nS; k++)
		for (size_t j = 0; j < J; j++) {
			double v = 0;
			for (size_t i = 0; i < pts[k].n; i++)
				v += dva_model_phi(m, pts[k].node[i], j);
			phis[j * nS + k] = v;
		}

	for (size_t i = 0; i < nf; i++) {
		p->f[i] = s->f_hz[i], p->w[i] = 2 * M_PI * s->f_hz[i];
		/* exactly on an undamped mode the modal sum is infinite and the coupling
		 * formula gives inf - inf: evaluate a hair (1e-7) above it instead */
		for (size_t sc = 0; sc < (s->scale ? s->ns : 1); sc++)
			for (size_t j = 0; j < J; j++)
				if (m->zeta[j] == 0 &&
				    fabs(p->f[i] - m->freq[j] * (s->scale ? s->scale[sc] : 1.0) /
				                       sqrt(mass_scale(s, sc, j))) <=
				        1e-9 * p->f[i])
					p->w[i] = 2 * M_PI * s->f_hz[i] * (1 + 1e-7);
	}
	/* a load case's weights depend on the frequency only: once, not per evaluation */
	if (x->cased) {
		p->cw = dva_xcalloc(nf * x->nin, sizeof *p->cw, e);
		if (!p->cw)
			goto fail;
		for (size_t i = 0; i < nf; i++)
			for (size_t b = 0; b < x->nin; b++)
				p->cw[i * x->nin + b] = dva_case_weight(x, b, p->w[i]);
	}
	for (size_t sc = 0; sc < ns; sc++) {
		double fs = s->scale ? s->scale[sc] : 1.0;
		if (!(fs > 0)) {
			dva_err_set(e, "design plan: frequency scale %g is not positive", fs);
			goto fail;
		}
		for (size_t j = 0; j < J; j++)
			if (!(mass_scale(s, sc, j) > 0) || !isfinite(mass_scale(s, sc, j))) {
				dva_err_set(e, "design plan: modal mass factor %g is not positive",
				            mass_scale(s, sc, j));
				goto fail;
			}
		for (size_t i = 0; i < nf; i++)
			for (size_t j = 0; j < J; j++) {
				double ms = mass_scale(s, sc, j),
				       wj = 2 * M_PI * m->freq[j] * fs / sqrt(ms), w = p->w[i];
				p->d[(sc * nf + i) * J + j] =
				    1.0 / (m->mass[j] * ms *
				           (wj * wj - w * w + 2.0 * I * m->zeta[j] * wj * w));
			}
	}

	if (m->frf) {
		if (ns != 1 || (s->scale && s->scale[0] != 1) || s->mass_scale) {
			dva_err_set(e, "mistuned copies of the structure (robust) need modes: an "
			               "FRF model is the structure as measured");
			goto fail;
		}
		if (plan_frf(p, m, pts, e))
			goto fail;
		free(phis), free(phi2), free(rpos), free(B);
		return p;
	}
	/* residual flexibility of truncated modes, where the model has it */
	for (size_t i = 0; i < m->nn; i++)
		rpos[i] = -1;
	for (size_t r = 0; r < m->nr; r++)
		rpos[m->resid_node[r]] = (long)r;
	double rs[(1 + DVA_MAX_INPUTS) * (1 + DVA_MAX_INPUTS)];
	double *rcs = dva_xcalloc(nc * nS, sizeof *rcs, e);
	if (!rcs)
		goto fail;
	for (size_t k = 0; k < nS; k++)
		for (size_t l = 0; l < nS; l++)
			rs[k * nS + l] = m->nr ? resid_of(m, rpos, &pts[k], &pts[l]) : 0;
	if (m->nr) {
		p->rcc = dva_xcalloc(nc * nc, sizeof *p->rcc, e);
		if (!p->rcc) {
			free(rcs);
			goto fail;
		}
		for (size_t c = 0; c < nc; c++) {
			point pc = {1, &p->cand[c], 1.0};
			for (size_t k = 0; k < nS; k++)
				rcs[c * nS + k] = resid_of(m, rpos, &pc, &pts[k]);
			for (size_t c2 = 0; c2 < nc; c2++) {
				point pc2 = {1, &p->cand[c2], 1.0};
				p->rcc[c * nc + c2] = resid_of(m, rpos, &pc, &pc2);
			}
		}
	}

	for (size_t sc = 0; sc < ns; sc++) {
		const double complex *d = p->d + sc * nf * J;
		/* output and input points among themselves */
		for (size_t i = 0; i < nf; i++)
			for (size_t k = 0; k < nS; k++)
				for (size_t l = k; l < nS; l++) {
					double complex v = rs[k * nS + l];
					for (size_t j = 0; j < J; j++)
						v += phis[j * nS + k] * phis[j * nS + l] *
						     d[i * J + j];
					p->hss[((sc * nf + i) * nS + k) * nS + l] = v;
					p->hss[((sc * nf + i) * nS + l) * nS + k] = v;
				}
		/* candidates to points: phic * [d_j(f) phis_jk] */
		for (size_t j = 0; j < J; j++)
			for (size_t i = 0; i < nf; i++)
				for (size_t k = 0; k < nS; k++)
					B[(j * nf + i) * nS + k] = d[i * J + j] * phis[j * nS + k];
		mul_phi(p, p->phic, B, nf * nS, p->hcs + sc * nc * nf * nS, nf * nS);
		/* candidate diagonal: phic^2 * [d_j(f)] */
		for (size_t j = 0; j < J; j++)
			for (size_t i = 0; i < nf; i++)
				B[j * nf + i] = d[i * J + j];
		mul_phi(p, phi2, B, nf, p->hdiag + sc * nc * nf, nf);
		for (size_t c = 0; c < nc; c++)
			for (size_t i = 0; i < nf; i++) {
				for (size_t k = 0; k < nS; k++)
					p->hcs[((sc * nc + c) * nf + i) * nS + k] +=
					    rcs[c * nS + k];
				if (p->rcc)
					p->hdiag[(sc * nc + c) * nf + i] += p->rcc[c * nc + c];
			}
		if (full) {
			/* all pairs, in blocks of frequencies to bound the scratch matrix */
			size_t fb = nf;
			while (fb > 1 && (double)J * (double)fb * (double)nc * 16 > 32e6)
				fb = (fb + 1) / 2;
			double complex *B2 = dva_xcalloc(J * fb * nc, sizeof *B2, e);
			if (!B2) {
				free(rcs);
				goto fail;
			}
			for (size_t f0 = 0; f0 < nf; f0 += fb) {
				size_t nb = f0 + fb <= nf ? fb : nf - f0;
				for (size_t j = 0; j < J; j++)
					for (size_t i = 0; i < nb; i++)
						for (size_t c = 0; c < nc; c++)
							B2[(j * nb + i) * nc + c] =
							    d[(f0 + i) * J + j] *
							    p->phic[c * J + j];
				mul_phi(p, p->phic, B2, nb * nc,
				        p->hcc + sc * nc * nf * nc + f0 * nc, nf * nc);
			}
			free(B2);
			if (p->rcc)
				for (size_t c = 0; c < nc; c++)
					for (size_t i = 0; i < nf; i++)
						for (size_t c2 = 0; c2 < nc; c2++)
							p->hcc[((sc * nc + c) * nf + i) * nc +
							       c2] += p->rcc[c * nc + c2];
		}
	}
	free(rcs), free(phis), free(phi2), free(rpos), free(B);
	return p;
fail:
	free(phis), free(phi2), free(rpos), free(B);
	dva_plan_free(p);
	return NULL;
}

static double complex pair(const dva_plan *p, size_t sc, size_t i, size_t a, size_t b)
{
	if (a == b)
		return p->hdiag[(sc * p->nc + a) * p->nf + i];
	if (p->hcc)
		return p->hcc[((sc * p->nc + a) * p->nf + i) * p->nc + b];
	const double *pa = p->phic + a * p->J, *pb = p->phic + b * p->J;
	const double complex *d = p->d + (sc * p->nf + i) * p->J;
	double complex v = p->rcc ? p->rcc[a * p->nc + b] : 0;
	for (size_t j = 0; j < p->J; j++)
		v += pa[j] * pb[j] * d[j];
	return v;
}

/* Complex division written out: the same operations, in the same order, as
 * the library's __divdc3 takes for finite operands of ordinary size (Smith's
 * method; its extra steps for huge or tiny operands scale by powers of two),
 * so results are the same bits, without a call in the inner loops. */
static inline double complex cdiv(double complex x, double complex y)
{
	double a = creal(x), b = cimag(x), c = creal(y), d = cimag(y);
	if (fabs(c) < fabs(d)) {
		double ratio = c / d, denom = c * ratio + d;
		return CMPLX((a * ratio + b) / denom, (b * ratio - a) / denom);
	}
	double ratio = d / c, denom = d * ratio + c;
	return CMPLX((b * ratio + a) / denom, (b - a * ratio) / denom);
}

static inline double norm2(double complex z)
{
	return creal(z) * creal(z) + cimag(z) * cimag(z);
}

/* Small dense complex solve, column-major. Up to 8 unknowns Gaussian
 * elimination with partial pivoting inline: the optimiser does this at every
 * frequency of every evaluation, and the LAPACK call's overhead dominated at
 * these sizes. Larger systems go to LAPACK. */
static int solve(size_t n, size_t nrhs, double complex *G, double complex *X)
{
	if (n == 1) {
		if (G[0] == 0)
			return -1;
		for (size_t r = 0; r < nrhs; r++)
			X[r] = cdiv(X[r], G[0]);
		return 0;
	}
	if (n <= 8) {
		for (size_t k = 0; k < n; k++) {
			size_t piv = k;
			/* squared magnitudes: the same order as |.| but no hypot */
			double best = norm2(G[k * n + k]);
			for (size_t r = k + 1; r < n; r++)
				if (norm2(G[k * n + r]) > best)
					best = norm2(G[k * n + r]), piv = r;
			if (!(best > 0))
				return -1;
			if (piv != k) {
				for (size_t q = 0; q < n; q++) {
					double complex t = G[q * n + k];
					G[q * n + k] = G[q * n + piv], G[q * n + piv] = t;
				}
				for (size_t q = 0; q < nrhs; q++) {
					double complex t = X[q * n + k];
					X[q * n + k] = X[q * n + piv], X[q * n + piv] = t;
				}
			}
			double complex inv = cdiv(1.0, G[k * n + k]);
			for (size_t r = k + 1; r < n; r++) {
				double complex l = G[k * n + r] * inv;
				if (l == 0)
					continue;
				for (size_t q = k + 1; q < n; q++)
					G[q * n + r] -= l * G[q * n + k];
				for (size_t q = 0; q < nrhs; q++)
					X[q * n + r] -= l * X[q * n + k];
			}
		}
		for (size_t q = 0; q < nrhs; q++)
			for (size_t k = n; k-- > 0;) {
				double complex v = X[q * n + k];
				for (size_t c = k + 1; c < n; c++)
					v -= G[c * n + k] * X[q * n + c];
				X[q * n + k] = cdiv(v, G[k * n + k]);
			}
		return 0;
	}
	lapack_int ipiv[DVA_PLAN_MAXABS + DVA_MAX_INPUTS + 1];
	lapack_int info = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)nrhs,
	                                     (lapack_complex_double *)G, (lapack_int)n, ipiv,
	                                     (lapack_complex_double *)X, (lapack_int)n);
	return info == 0 ? 0 : -1;
}

int dva_plan_response(const dva_plan *p, size_t sc, const dva_absorber *ab, size_t na,
                      double complex *H)
{
	/* the acting absorbers, as candidate index and m, k, c */
	struct {
		size_t cand;
		double m, k, c;
	} a[DVA_PLAN_MAXABS];
	size_t n = 0;
	for (size_t q = 0; q < na; q++) {
		if (!ab[q].on)
			continue;
		size_t c = dva_plan_cand(p, ab[q].node);
		if (n == DVA_PLAN_MAXABS || c == NONE)
			return -1;
		a[n].cand = c, a[n].m = ab[q].m, a[n].k = ab[q].k, a[n].c = ab[q].c;
		n++;
	}
	size_t nS = p->nS, nin = p->nin;
	double complex G[DVA_PLAN_MAXABS * DVA_PLAN_MAXABS];
	double complex X[DVA_PLAN_MAXABS * (1 + DVA_MAX_INPUTS)];
	double complex Hc[(1 + DVA_MAX_INPUTS) * (1 + DVA_MAX_INPUTS)];
	if (n > DVA_PLAN_MAXABS || sc >= p->ns)
		return -1;
	for (size_t i = 0; i < p->nf; i++) {
		double w = p->w[i];
		const double complex *hss = p->hss + (sc * p->nf + i) * nS * nS;
		/* the columns we need: the force pattern (force) or every input (motion) */
		size_t c0 = 1, nr = nS - 1;
		for (size_t k = 0; k < nS * nS; k++)
			Hc[k] = hss[k];
		if (n > 0) {
			for (size_t r = 0; r < n; r++) {
				for (size_t q = 0; q < n; q++)
					G[q * n + r] = pair(p, sc, i, a[r].cand, a[q].cand);
				G[r * n + r] += dva_absorber_coupling(a[r].m, a[r].k, a[r].c, w);
				const double complex *hcs =
				    p->hcs + ((sc * p->nc + a[r].cand) * p->nf + i) * nS;
				for (size_t q = 0; q < nr; q++)
					X[q * n + r] = hcs[c0 + q];
			}
			if (solve(n, nr, G, X))
				return -1;
			/* Hc(k, c) = H(k, c) - sum_r H(k, P_r) X(r, c), for every row k */
			for (size_t r = 0; r < n; r++) {
				const double complex *hcs =
				    (p->hsc ? p->hsc : p->hcs) +
				    ((sc * p->nc + a[r].cand) * p->nf + i) * nS;
				for (size_t k = 0; k < nS; k++)
					for (size_t q = 0; q < nr; q++)
						Hc[k * nS + c0 + q] -= hcs[k] * X[q * n + r];
			}
		}
		double complex out, ones[DVA_MAX_INPUTS];
		const double complex *cw = p->cw ? p->cw + i * nin : ones;
		if (!p->cw)
			for (size_t b = 0; b < nin; b++)
				ones[b] = 1.0;
		if (!p->motion) {
			double complex hou = Hc[0 * nS + 1], huu = Hc[1 * nS + 1];
			if (p->cw) {
				/* the forces c_b at the inputs: the output and the summed input
				 * response under them */
				hou = huu = 0;
				for (size_t b = 0; b < nin; b++) {
					hou += cw[b] * Hc[0 * nS + 1 + b];
					for (size_t q = 0; q < nin; q++)
						huu += cw[b] * Hc[(1 + q) * nS + 1 + b];
				}
			}
			switch (p->kind) {
			case DVA_RECEPTANCE:
				out = hou;
				break;
			case DVA_MOBILITY:
				out = I * w * hou;
				break;
			case DVA_ACCELERANCE:
				out = -w * w * hou;
				break;
			default:
				out = cdiv(hou, huu / (double)nin);
				break;
			}
		} else {
			/* prescribed motion c_b u at the inputs (c_b = 1: equal motion): forces
			 * F = Hc_II^-1 c u, output Hc_oI F */
			double complex A[DVA_MAX_INPUTS * DVA_MAX_INPUTS], F[DVA_MAX_INPUTS];
			for (size_t r = 0; r < nin; r++) {
				for (size_t q = 0; q < nin; q++)
					A[q * nin + r] = Hc[(1 + r) * nS + 1 + q];
				F[r] = cw[r];
			}
			if (solve(nin, 1, A, F))
				return -1;
			out = 0;
			for (size_t q = 0; q < nin; q++)
				out += Hc[0 * nS + 1 + q] * F[q];
			/* output displacement per unit input displacement, in the kind asked for */
			if (p->kind == DVA_MOBILITY)
				out *= I * w;
			else if (p->kind == DVA_ACCELERANCE)
				out *= -w * w;
			else if (p->kind == DVA_RELATIVE)
				out -= 1;
		}
		H[i] = out;
	}
	return 0;
}

const char *dva_objective_name(dva_objective o)
{
	static const char *const names[] = {"mean", "peak", "rms", "comfort"};
	return (unsigned)o <= DVA_OBJ_COMFORT ? names[o] : "?";
}

/* max |H|: the largest squared magnitude picks the candidates, hypot only
 * for those within rounding of it, so the value is exactly max cabs. */
static double max_abs(const double complex *H, size_t nf)
{
	double m2 = 0;
	for (size_t i = 0; i < nf; i++) {
		double a2 = norm2(H[i]);
		if (a2 > m2)
			m2 = a2;
	}
	double lim = m2 * (1 - 8 * 2.2204460492503131e-16), mx = 0;
	for (size_t i = 0; i < nf; i++)
		if (norm2(H[i]) >= lim) {
			double a = cabs(H[i]);
			if (a > mx)
				mx = a;
		}
	return mx;
}

double dva_objective_value(dva_objective o, const double complex *H, size_t nf, double pw)
{
	double acc = 0, mx;
	switch (o) {
	case DVA_OBJ_MEAN:
		for (size_t i = 0; i < nf; i++)
			acc += cabs(H[i]);
		return acc / (double)nf;
	case DVA_OBJ_RMS:
		for (size_t i = 0; i < nf; i++)
			acc += norm2(H[i]);
		return sqrt(acc / (double)nf);
	case DVA_OBJ_PEAK:
		mx = max_abs(H, nf);
		if (!(pw > 0) || mx == 0)
			return mx;
		/* scaled by the max so that large p does not overflow */
		for (size_t i = 0; i < nf; i++)
			acc += pow(cabs(H[i]) / mx, pw);
		return mx * pow(acc / (double)nf, 1.0 / pw);
	default:
		return max_abs(H, nf);
	}
}
