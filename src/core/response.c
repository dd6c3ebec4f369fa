/* The coupled frequency response: the fast receptance-coupling solver (modal
 * receptances batched over frequencies with one dgemm, then a small solve per
 * frequency), a single-frequency path, the full (J+N) reference solver of
 * the paper's Eq. (5)-(6), and frequency grids. Repeated evaluations on one
 * grid go through a plan (plan.c), which treats the modes the same way.
 *
 * Conventions. Unit harmonic force at every input node (force input), or the
 * same prescribed displacement X = 1 at every input node (motion input). An
 * absorber at node p acts on the structure with the force -u_p / R,
 * R = 1/(k + i w c) - 1/(w^2 m). Modes whose dynamic stiffness
 * d_j = M_j (w_j^2 - w^2 + 2 i zeta_j w_j w) is tiny at a frequency
 * (|d_j| <= DVA_SINGULAR_TOL M_j w_j^2, e.g. an undamped mode exactly at its
 * frequency) are kept out of the receptance sums at that frequency and carried
 * as explicit unknowns instead, so that no 1/0 and no cancellation of huge
 * terms occurs. */
#include "response.h"

#include "loadcase.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NONE ((size_t)-1)
/* Two dense complex matrices of this order: 2 x 16 n^2 bytes, 0.5 GB at 4000. */
#define DVA_FULL_MAX 4000

/* Complex products and reciprocals written out: C's operators guard against
 * infinities and NaNs through library calls (__muldc3, __divdc3), which
 * dominate the small per-frequency solves; the values here are finite. */
static inline double complex cmul(double complex a, double complex b)
{
	double ar = creal(a), ai = cimag(a), br = creal(b), bi = cimag(b);
	return CMPLX(ar * br - ai * bi, ar * bi + ai * br);
}

/* 1 / a by Smith's scaling, which avoids overflow in |a|^2. */
static inline double complex crecip(double complex a)
{
	double ar = creal(a), ai = cimag(a);
	if (fabs(ar) >= fabs(ai)) {
		double r = ai / ar, d = ar + ai * r;
		return CMPLX(1 / d, -r / d);
	}
	double r = ar / ai, d = ai + ar * r;
	return CMPLX(r / d, -1 / d);
}

static inline double cnorm1(double complex a)
{
	return fabs(creal(a)) + fabs(cimag(a));
}

/* ---------- shared pieces ---------- */

int dva_excitation_check(const dva_model *m, const dva_excitation *x, dva_err *e)
{
	if (x->nin < 1 || x->nin > DVA_MAX_INPUTS)
		return dva_err_set(e, "excitation needs 1 to %d input nodes (got %zu)",
		                   DVA_MAX_INPUTS, x->nin);
	for (size_t i = 0; i < x->nin; i++) {
		if (x->in[i] >= m->nn)
			return dva_err_set(e, "input node index %zu is not in the model", x->in[i]);
		for (size_t k = 0; k < i; k++)
			if (x->in[k] == x->in[i])
				return dva_err_set(e, "input node %ld is listed twice",
				                   m->nodes[x->in[i]].label);
	}
	if (x->out >= m->nn)
		return dva_err_set(e, "output node index %zu is not in the model", x->out);
	if (x->kind < DVA_RECEPTANCE || x->kind > DVA_RELATIVE)
		return dva_err_set(e, "unknown response kind %d", (int)x->kind);
	if (x->kind == DVA_RELATIVE && !x->motion)
		return dva_err_set(e, "the relative displacement is the output's motion against "
		                      "the input's: it needs motion input (input ... motion)");
	for (size_t i = 0; x->cased && i < x->nin; i++)
		if (!isfinite(x->scale[i]) || !isfinite(x->delay[i]))
			return dva_err_set(e, "load case: input %zu needs a finite scale and delay",
			                   i + 1);
	return 0;
}

static int check_freqs(const double *f, size_t nf, dva_err *e)
{
	for (size_t i = 0; i < nf; i++)
		if (!isfinite(f[i]) || f[i] < 0)
			return dva_err_set(e,
			                   "frequency %zu must be a finite number >= 0 Hz (got %g)",
			                   i + 1, f[i]);
	return 0;
}

static int check_absorbers(const dva_model *m, const dva_absorber *a, size_t na, dva_err *e)
{
	for (size_t n = 0; n < na; n++)
		if (a[n].on && dva_absorber_check(&a[n], m, e))
			return -1;
	return 0;
}

/* Index of node i in the residual set, or NONE. */
static size_t resid_index(const dva_model *m, size_t i)
{
	for (size_t k = 0; k < m->nr; k++)
		if (m->resid_node[k] == i)
			return k;
	return NONE;
}

/* Residual flexibility between two nodes (0 when either has none). */
static double resid_nodes(const dva_model *m, size_t a, size_t b)
{
	if (!m->nr)
		return 0;
	size_t ka = resid_index(m, a), kb = resid_index(m, b);
	return ka == NONE || kb == NONE ? 0 : m->resid[ka * m->nr + kb];
}

/* The modal dynamic stiffness d_j(w); *singular is set when the mode must be
 * carried explicitly. */
static double complex mode_d(const dva_model *m, size_t j, double w, int *singular)
{
	double wj = 2 * M_PI * m->freq[j];
	double a = wj * wj - w * w, b = 2 * m->zeta[j] * wj * w;
	if (singular)
		*singular =
		    a * a + b * b <= DVA_SINGULAR_TOL * DVA_SINGULAR_TOL * wj * wj * wj * wj;
	return m->mass[j] * CMPLX(a, b);
}

/* An undamped mode that no absorber touches, excited exactly at its natural
 * frequency, makes the response infinite: so and sm are the sums of
 * phi(out) phi(in) and phi(mean input) phi(in) over such modes. The output
 * is then infinite (the bare structure of an undamped FE model on a grid
 * point), except the transmissibility under force, whose limit is the ratio
 * so / sm when the input moves infinitely too. */
static void sing_limit(const dva_excitation *x, double so, double sm, double complex *uo,
                       double complex *umean)
{
	if (so == 0 && sm == 0)
		return;
	if (x->kind == DVA_TRANSMISSIBILITY && !x->motion) {
		if (sm != 0)
			*uo = so, *umean = sm;
		else
			*uo = INFINITY, *umean = 1;
	} else if (so != 0)
		*uo = INFINITY;
}

/* The factor of the residual at w: 1 / (1 + i w beta) (1 undamped). */
static double complex resid_gain(const dva_model *m, double w)
{
	return m->resid_beta > 0 ? crecip(CMPLX(1, w * m->resid_beta)) : 1;
}

/* Turns the displacement response into the requested kind. */
static int apply_kind(const dva_excitation *x, double w, double f_hz, double complex uo,
                      double complex umean, double complex *H, dva_err *e)
{
	double complex r;
	if (isinf(creal(uo))) {
		*H = CMPLX(INFINITY, 0); /* sing_limit: a bare undamped resonance */
		return 0;
	}
	if (x->kind == DVA_TRANSMISSIBILITY) {
		if (x->motion)
			r = uo;
		else {
			if (umean == 0)
				return dva_err_set(e,
				                   "transmissibility undefined at %g Hz: the input "
				                   "nodes do not move",
				                   f_hz);
			r = uo / umean;
		}
	} else if (x->kind == DVA_MOBILITY)
		r = CMPLX(0, w) * uo;
	else if (x->kind == DVA_ACCELERANCE)
		r = -w * w * uo;
	else if (x->kind == DVA_RELATIVE)
		r = uo - 1; /* motion input: uo is the output over the input displacement */
	else
		r = uo;
	if (!isfinite(creal(r)) || !isfinite(cimag(r)))
		return dva_err_set(e, "response is not finite at %g Hz", f_hz);
	*H = r;
	return 0;
}

/* Gaussian elimination with partial pivoting on a small complex system
 * (row-major n x n, one right-hand side), in place. The coupled systems here
 * have n = N (+ inputs + explicit modes), a few to a few tens: hand-coded
 * beats a LAPACK call's overhead at this size. */
static int small_solve(size_t n, double complex *A, double complex *b)
{
	for (size_t k = 0; k < n; k++) {
		size_t p = k;
		double best = cnorm1(A[k * n + k]);
		for (size_t i = k + 1; i < n; i++) {
			double v = cnorm1(A[i * n + k]);
			if (v > best) {
				best = v;
				p = i;
			}
		}
		if (best == 0 || !isfinite(best))
			return -1;
		if (p != k) {
			for (size_t c = k; c < n; c++) {
				double complex t = A[k * n + c];
				A[k * n + c] = A[p * n + c];
				A[p * n + c] = t;
			}
			double complex t = b[k];
			b[k] = b[p];
			b[p] = t;
		}
		double complex inv = crecip(A[k * n + k]);
		A[k * n + k] = inv; /* kept for the back substitution */
		const double complex *rk = A + k * n;
		for (size_t i = k + 1; i < n; i++) {
			double complex *ri = A + i * n;
			double complex l = cmul(ri[k], inv);
			if (l == 0)
				continue;
			double lr = creal(l), li = cimag(l);
			for (size_t c = k + 1; c < n; c++) {
				double xr = creal(rk[c]), xi = cimag(rk[c]);
				ri[c] = CMPLX(creal(ri[c]) - (lr * xr - li * xi),
				              cimag(ri[c]) - (lr * xi + li * xr));
			}
			b[i] -= cmul(l, b[k]);
		}
	}
	for (size_t k = n; k-- > 0;) {
		double complex s = b[k];
		for (size_t c = k + 1; c < n; c++)
			s -= cmul(A[k * n + c], b[c]);
		b[k] = cmul(s, A[k * n + k]);
	}
	return 0;
}

/* ---------- the coupling layout ---------- */

/* A point of the coupled problem: a node, or a weighted sum of nodes (the
 * combined unit load at the inputs, the mean over the inputs). */
typedef struct rpt {
	const double *phi; /* J shape values */
	double *own;       /* phi when the point owns it */
	double *rho;       /* nr residual weights, or NULL */
	size_t node;       /* node index, or NONE for a combination */
} rpt;

/* Points in order: excitation points (output, then for force input the
 * combined load and, for transmissibility, the input mean; for motion input
 * every input node), then the distinct attachment nodes. */
typedef struct layout {
	const dva_model *m;
	const dva_excitation *x;
	size_t ne; /* excitation points */
	size_t io, ipsi, imean;
	size_t inpt[DVA_MAX_INPUTS]; /* motion: point of each input */
	rpt *pt;                     /* ne + na_max points */
	size_t np;                   /* points in use */
	/* absorbers taking part: their parameters and point index */
	size_t nab;
	const dva_absorber **ab;
	size_t *abpt;
	/* per-frequency workspace */
	double complex *A, *b, *Hf;
	size_t *U, *Sc;
	double complex *Rd;
	size_t cap;   /* system size the workspace holds */
	size_t hfcap; /* entries Hf holds */
} layout;

static void layout_free(layout *L)
{
	if (!L->pt)
		return;
	for (size_t i = 0; i < L->ne; i++) {
		free(L->pt[i].own);
		free(L->pt[i].rho);
	}
	for (size_t i = L->ne; i < L->np; i++)
		free(L->pt[i].rho);
	free(L->pt);
	free(L->ab);
	free(L->abpt);
	free(L->A);
	free(L->b);
	free(L->Hf);
	free(L->U);
	free(L->Sc);
	free(L->Rd);
	memset(L, 0, sizeof *L);
}

static int node_point(const dva_model *m, rpt *p, size_t node, dva_err *e)
{
	p->phi = m->phi + node * m->nm;
	p->own = NULL;
	p->rho = NULL;
	p->node = node;
	if (m->nr) {
		size_t k = resid_index(m, node);
		if (k != NONE) {
			p->rho = dva_xcalloc(m->nr, sizeof *p->rho, e);
			if (!p->rho)
				return -1;
			p->rho[k] = 1;
		}
	}
	return 0;
}

static int combo_point(const dva_model *m, rpt *p, const dva_excitation *x, double wt, dva_err *e)
{
	p->own = dva_xcalloc(m->nm, sizeof *p->own, e);
	if (!p->own)
		return -1;
	p->phi = p->own;
	p->node = NONE;
	for (size_t i = 0; i < x->nin; i++)
		for (size_t j = 0; j < m->nm; j++)
			p->own[j] += wt * m->phi[x->in[i] * m->nm + j];
	if (m->nr) {
		p->rho = dva_xcalloc(m->nr, sizeof *p->rho, e);
		if (!p->rho)
			return -1;
		for (size_t i = 0; i < x->nin; i++) {
			size_t k = resid_index(m, x->in[i]);
			if (k != NONE)
				p->rho[k] += wt;
		}
	}
	return 0;
}

/* Residual flexibility between two points. */
static double resid_pts(const dva_model *m, const rpt *a, const rpt *b)
{
	if (!a->rho || !b->rho)
		return 0;
	double s = 0;
	for (size_t k = 0; k < m->nr; k++)
		if (a->rho[k] != 0)
			for (size_t l = 0; l < m->nr; l++)
				s += a->rho[k] * m->resid[k * m->nr + l] * b->rho[l];
	return s;
}

/* Builds the excitation points; room for na_max attachment points. */
static int layout_init(layout *L, const dva_model *m, const dva_excitation *x, size_t na_max,
                       dva_err *e)
{
	memset(L, 0, sizeof *L);
	L->m = m;
	L->x = x;
	L->io = L->ipsi = L->imean = NONE;
	size_t ne = x->motion ? 1 + x->nin : (x->kind == DVA_TRANSMISSIBILITY ? 3 : 2);
	L->pt = dva_xcalloc(ne + na_max, sizeof *L->pt, e);
	if (!L->pt)
		return -1;
	L->ne = L->np = ne;
	L->io = 0;
	if (node_point(m, &L->pt[0], x->out, e))
		return -1;
	if (x->motion) {
		for (size_t i = 0; i < x->nin; i++) {
			L->inpt[i] = 1 + i;
			if (node_point(m, &L->pt[1 + i], x->in[i], e))
				return -1;
		}
	} else {
		L->ipsi = 1;
		if (combo_point(m, &L->pt[1], x, 1.0, e))
			return -1;
		if (ne == 3) {
			L->imean = 2;
			if (combo_point(m, &L->pt[2], x, 1.0 / (double)x->nin, e))
				return -1;
		}
	}
	return 0;
}

/* Sets the absorbers taking part and their attachment points (distinct
 * nodes share a point), and sizes the workspace. */
static int layout_absorbers(layout *L, const dva_absorber *a, size_t na, dva_err *e)
{
	for (size_t i = L->ne; i < L->np; i++) {
		free(L->pt[i].rho);
		L->pt[i].rho = NULL;
	}
	L->np = L->ne;
	free(L->ab);
	free(L->abpt);
	L->ab = dva_xcalloc(na, sizeof *L->ab, e);
	L->abpt = dva_xcalloc(na, sizeof *L->abpt, e);
	if (!L->ab || !L->abpt)
		return -1;
	L->nab = 0;
	for (size_t n = 0; n < na; n++) {
		if (!a[n].on)
			continue;
		size_t p = NONE;
		for (size_t q = L->ne; q < L->np; q++)
			if (L->pt[q].node == a[n].node)
				p = q;
		if (p == NONE) {
			p = L->np++;
			if (node_point(L->m, &L->pt[p], a[n].node, e))
				return -1;
		}
		L->ab[L->nab] = &a[n];
		L->abpt[L->nab++] = p;
	}
	size_t need = L->nab + L->x->nin + 8;
	if (need > L->cap) {
		free(L->A);
		free(L->b);
		free(L->U);
		free(L->Sc);
		free(L->Rd);
		L->A = dva_xcalloc(need * need, sizeof *L->A, e);
		L->b = dva_xcalloc(need, sizeof *L->b, e);
		L->U = dva_xcalloc(need, sizeof *L->U, e);
		L->Sc = dva_xcalloc(need, sizeof *L->Sc, e);
		L->Rd = dva_xcalloc(need, sizeof *L->Rd, e);
		L->cap = 0;
		if (!L->A || !L->b || !L->U || !L->Sc || !L->Rd)
			return -1;
		L->cap = need;
	}
	if (L->np * L->np > L->hfcap) {
		free(L->Hf);
		L->Hf = dva_xcalloc(L->np * L->np, sizeof *L->Hf, e);
		L->hfcap = 0;
		if (!L->Hf)
			return -1;
		L->hfcap = L->np * L->np;
	}
	return 0;
}

static int grow(layout *L, size_t n, dva_err *e)
{
	if (n <= L->cap)
		return 0;
	size_t c = 2 * n;
	double complex *A = realloc(L->A, c * c * sizeof *A), *b = realloc(L->b, c * sizeof *b);
	if (A)
		L->A = A;
	if (b)
		L->b = b;
	size_t *Sc = realloc(L->Sc, c * sizeof *Sc);
	if (Sc)
		L->Sc = Sc;
	if (!A || !b || !Sc)
		return dva_err_set(e, "out of memory");
	L->cap = c;
	return 0;
}

/* One frequency: given the pair receptances Hf (np x np, without the explicit
 * modes S, with residual flexibility) solve for the unknown forces and the
 * explicit modal coordinates, and return the output and input-mean
 * displacements. */
static int solve_freq_h(layout *L, double w, double f_hz, const double complex *Hf, const size_t *S,
                        size_t nS, double complex *uo, double complex *umean, dva_err *e);

static int solve_freq(layout *L, double w, double f_hz, const double complex *Hf, const size_t *S,
                      size_t nS, double complex *uo, double complex *umean, dva_err *e)
{
	const dva_model *m = L->m;
	size_t np = L->np;
	double complex *Hd = NULL;
	if (m->nr && m->resid_beta > 0) {
		/* the paths below add the residual undamped: make it R / (1 + i w beta) */
		double complex g1 = resid_gain(m, w) - 1;
		Hd = malloc(np * np * sizeof *Hd);
		if (!Hd)
			return dva_err_set(e, "out of memory");
		for (size_t a = 0; a < np; a++)
			for (size_t b = 0; b < np; b++)
				Hd[a * np + b] =
				    Hf[a * np + b] + g1 * resid_pts(m, &L->pt[a], &L->pt[b]);
		Hf = Hd;
	}
	int rc = solve_freq_h(L, w, f_hz, Hf, S, nS, uo, umean, e);
	free(Hd);
	return rc;
}

static int solve_freq_h(layout *L, double w, double f_hz, const double complex *Hf, const size_t *S,
                        size_t nS, double complex *uo, double complex *umean, dva_err *e)
{
	const dva_model *m = L->m;
	const dva_excitation *x = L->x;
	size_t np = L->np, nU = 0;
	int force = !x->motion;
	if (w > 0)
		for (size_t n = 0; n < L->nab; n++) {
			L->U[nU] = L->abpt[n];
			L->Rd[nU++] =
			    dva_absorber_coupling(L->ab[n]->m, L->ab[n]->k, L->ab[n]->c, w);
		}
	if (x->motion)
		for (size_t i = 0; i < x->nin; i++) {
			L->U[nU] = L->inpt[i];
			L->Rd[nU++] = 0;
		}
	double complex deco = 0, decm = 0;
	double so = 0, sm = 0;
	size_t nSc = 0;
	if (grow(L, nU + nS, e))
		return -1;
	for (size_t t = 0; t < nS; t++) {
		size_t s = S[t];
		int coupled = 0;
		for (size_t u = 0; u < nU && !coupled; u++)
			coupled = L->pt[L->U[u]].phi[s] != 0;
		if (coupled) {
			L->Sc[nSc++] = s;
			continue;
		}
		if (!force)
			continue; /* not excited by the input motion nor touched by an absorber */
		double complex d = mode_d(m, s, w, NULL);
		double po = L->pt[L->io].phi[s] * L->pt[L->ipsi].phi[s];
		double pm = L->imean != NONE ? L->pt[L->imean].phi[s] * L->pt[L->ipsi].phi[s] : 0;
		if (d == 0) {
			/* undamped, untouched, at its frequency: infinite (see sing_limit) */
			so += po;
			sm += pm;
			continue;
		}
		deco += po / d;
		decm += pm / d;
	}
	size_t n = nU + nSc;
	double complex *A = L->A, *b = L->b;
	for (size_t u = 0; u < nU; u++) {
		for (size_t v = 0; v < nU; v++)
			A[u * n + v] = Hf[L->U[u] * np + L->U[v]];
		A[u * n + u] += L->Rd[u];
		for (size_t t = 0; t < nSc; t++)
			A[u * n + nU + t] = A[(nU + t) * n + u] = L->pt[L->U[u]].phi[L->Sc[t]];
		if (force)
			b[u] = -Hf[L->U[u] * np + L->ipsi];
		else
			b[u] = u >= nU - x->nin ? 1 : 0;
	}
	for (size_t t = 0; t < nSc; t++) {
		for (size_t r = 0; r < nSc; r++)
			A[(nU + t) * n + nU + r] = 0;
		A[(nU + t) * n + nU + t] = -mode_d(m, L->Sc[t], w, NULL);
		b[nU + t] = force ? -L->pt[L->ipsi].phi[L->Sc[t]] : 0;
	}
	if (n && small_solve(n, A, b))
		return dva_err_set(e, "the coupled system is singular at %g Hz", f_hz);
	double complex o = force ? Hf[L->io * np + L->ipsi] + deco : 0;
	double complex mn = 0;
	if (L->imean != NONE)
		mn = Hf[L->imean * np + L->ipsi] + decm;
	for (size_t u = 0; u < nU; u++) {
		o += Hf[L->io * np + L->U[u]] * b[u];
		if (L->imean != NONE)
			mn += Hf[L->imean * np + L->U[u]] * b[u];
	}
	for (size_t t = 0; t < nSc; t++) {
		o += L->pt[L->io].phi[L->Sc[t]] * b[nU + t];
		if (L->imean != NONE)
			mn += L->pt[L->imean].phi[L->Sc[t]] * b[nU + t];
	}
	*uo = o;
	*umean = mn;
	sing_limit(x, so, sm, uo, umean);
	return 0;
}

/* ---------- single frequency, by direct summation ---------- */

static int fast_at(layout *L, double f_hz, double complex *H, dva_err *e)
{
	const dva_model *m = L->m;
	size_t J = m->nm, np = L->np;
	double w = 2 * M_PI * f_hz;
	double complex *g = dva_xcalloc(J, sizeof *g, e);
	size_t *S = dva_xcalloc(J, sizeof *S, e);
	int rc = -1;
	if (!g || !S)
		goto out;
	size_t nS = 0;
	for (size_t j = 0; j < J; j++) {
		int sing;
		double complex d = mode_d(m, j, w, &sing);
		if (sing) {
			S[nS++] = j;
			g[j] = 0;
		} else
			g[j] = 1 / d;
	}
	double complex *Hf = L->Hf;
	for (size_t a = 0; a < np; a++)
		for (size_t b = a; b < np; b++) {
			const double *pa = L->pt[a].phi, *pb = L->pt[b].phi;
			double re = 0, im = 0;
			for (size_t j = 0; j < J; j++) {
				double p = pa[j] * pb[j];
				re += p * creal(g[j]);
				im += p * cimag(g[j]);
			}
			re += resid_pts(m, &L->pt[a], &L->pt[b]);
			Hf[a * np + b] = Hf[b * np + a] = CMPLX(re, im);
		}
	double complex uo, um;
	if (solve_freq(L, w, f_hz, Hf, S, nS, &uo, &um, e))
		goto out;
	rc = apply_kind(L->x, w, f_hz, uo, um, H, e);
out:
	free(g);
	free(S);
	return rc;
}

/* The response of a measured-FRF model (below, after the full solver). */
static int frf_response(const dva_model *m, const dva_absorber *a, size_t na,
                        const dva_excitation *x, const double *f_hz, size_t nf, double complex *H,
                        dva_resp_watch *watch, dva_err *e);

/* ---------- the full (J+N) system, the paper's Eq. (5)-(6) ---------- */

/* Unknowns: the modal coordinates q of the modes in the system, the absorber
 * displacements z (Eq. 5-6); with residual flexibility the residual
 * displacements r at the absorbers; with motion input the input forces F. */
static int full_at(const dva_model *m, const dva_absorber *const *ab, size_t N,
                   const dva_excitation *x, double f_hz, size_t *modes, double complex *A,
                   double complex *B, lapack_int *ipiv, double complex *AF, double complex *X,
                   double *rs, double *cs, double complex *H, dva_err *e)
{
	double w = 2 * M_PI * f_hz;
	size_t J = m->nm, nin = x->nin;
	int force = !x->motion, res = m->nr > 0;
	double complex gr = resid_gain(m, w);
	/* Modes that touch no absorber (and, for motion, no input) and are exactly
	 * singular would make the matrix singular: they act only directly. */
	size_t Jc = 0;
	double so = 0, sm = 0;
	for (size_t j = 0; j < J; j++) {
		double complex d = mode_d(m, j, w, NULL);
		int touch = 0;
		for (size_t n = 0; n < N && !touch; n++)
			touch = dva_model_phi(m, ab[n]->node, j) != 0;
		for (size_t i = 0; i < nin && !touch && !force; i++)
			touch = dva_model_phi(m, x->in[i], j) != 0;
		if (touch || d != 0) {
			modes[Jc++] = j;
			continue;
		}
		if (!force)
			continue;
		double ps = 0, pm = 0;
		for (size_t i = 0; i < nin; i++)
			ps += dva_model_phi(m, x->in[i], j);
		for (size_t i = 0; i < nin; i++)
			pm += dva_model_phi(m, x->in[i], j) / (double)nin;
		so += ps * dva_model_phi(m, x->out, j);
		sm += ps * pm;
	}
	/* Without residual flexibility: the paper's unknowns (q, z). With it, the
	 * absorber forces f join them, since the displacement at a node then
	 * depends on the forces there: u_p = Phi_p q + sum Rr_pb f_b (+ inputs). */
	size_t iz = Jc, ir = Jc + N, iF = Jc + N + (res ? N : 0), n = iF + (force ? 0 : nin);
	memset(A, 0, n * n * sizeof *A);
	memset(B, 0, n * sizeof *B);
#define AT(r, c) A[(r) + (c)*n]
	double complex *kap = B + n; /* N values of k + i w c after the rhs */
	for (size_t a = 0; a < N; a++)
		kap[a] = CMPLX(ab[a]->k, w * ab[a]->c);
	for (size_t r = 0; r < Jc; r++) {
		size_t j = modes[r];
		AT(r, r) += mode_d(m, j, w, NULL);
		for (size_t a = 0; a < N; a++) {
			double pj = dva_model_phi(m, ab[a]->node, j);
			if (pj == 0)
				continue;
			if (res) {
				AT(r, ir + a) = -pj;
				continue;
			}
			/* Eq. (6): K_d + sum k_n Phi_n Phi_n^T, and -k_n Phi_n coupling (with c
			 * likewise) */
			for (size_t c = 0; c < Jc; c++)
				AT(r, c) += kap[a] * pj * dva_model_phi(m, ab[a]->node, modes[c]);
			AT(r, iz + a) -= kap[a] * pj;
		}
		for (size_t i = 0; i < nin; i++) {
			if (force)
				B[r] += dva_model_phi(m, x->in[i], j);
			else
				AT(r, iF + i) = -dva_model_phi(m, x->in[i], j);
		}
	}
	for (size_t a = 0; a < N; a++) {
		if (res) {
			/* absorber mass: -w^2 m z = -f */
			AT(iz + a, iz + a) = -w * w * ab[a]->m;
			AT(iz + a, ir + a) = 1;
			continue;
		}
		for (size_t c = 0; c < Jc; c++)
			AT(iz + a, c) = -kap[a] * dva_model_phi(m, ab[a]->node, modes[c]);
		AT(iz + a, iz + a) = kap[a] - w * w * ab[a]->m;
	}
	if (res)
		for (size_t a = 0; a < N; a++) {
			/* spring and damper: f / kappa = z - u_p */
			size_t p = ab[a]->node;
			for (size_t c = 0; c < Jc; c++)
				AT(ir + a, c) = dva_model_phi(m, p, modes[c]);
			for (size_t b = 0; b < N; b++)
				AT(ir + a, ir + b) = gr * resid_nodes(m, p, ab[b]->node);
			AT(ir + a, ir + a) += 1 / kap[a];
			AT(ir + a, iz + a) = -1;
			for (size_t i = 0; i < nin; i++) {
				double complex rr = gr * resid_nodes(m, p, x->in[i]);
				if (force)
					B[ir + a] -= rr;
				else
					AT(ir + a, iF + i) = rr;
			}
		}
	if (!force)
		for (size_t i = 0; i < nin; i++) {
			/* prescribed motion: u_i = 1 */
			size_t p = x->in[i];
			for (size_t c = 0; c < Jc; c++)
				AT(iF + i, c) = dva_model_phi(m, p, modes[c]);
			if (res)
				for (size_t b = 0; b < N; b++)
					AT(iF + i, ir + b) = gr * resid_nodes(m, p, ab[b]->node);
			for (size_t k = 0; k < nin; k++)
				AT(iF + i, iF + k) = gr * resid_nodes(m, p, x->in[k]);
			B[iF + i] = 1;
		}
#undef AT
	if (n) {
		/* The rows mix modal stiffnesses (M w^2), absorber stiffnesses and
		 * unit constraints: equilibrate and refine (zgesvx), or partial
		 * pivoting alone loses digits. */
		char equed = 'N';
		double rcond, ferr, berr, rpiv;
		lapack_int info =
		    LAPACKE_zgesvx(LAPACK_COL_MAJOR, 'E', 'N', (lapack_int)n, 1, A, (lapack_int)n,
		                   AF, (lapack_int)n, ipiv, &equed, rs, cs, B, (lapack_int)n, X,
		                   (lapack_int)n, &rcond, &ferr, &berr, &rpiv);
		if (info != 0 && info != (lapack_int)n + 1)
			return dva_err_set(e, "the coupled system is singular at %g Hz", f_hz);
		memcpy(B, X, n * sizeof *B);
	}
	/* Displacements from the solution: u(p) = Phi_p q + residual terms. */
	const double complex *fa = B + ir; /* the absorber forces, with residual flexibility */
	double complex uo = 0, um = 0;
	for (int which = 0; which < 2; which++) {
		size_t np = which ? (x->kind == DVA_TRANSMISSIBILITY && force ? nin : 0) : 1;
		for (size_t t = 0; t < np; t++) {
			size_t p = which ? x->in[t] : x->out;
			double complex u = 0;
			for (size_t c = 0; c < Jc; c++)
				u += dva_model_phi(m, p, modes[c]) * B[c];
			for (size_t a = 0; a < N && res; a++)
				u += gr * resid_nodes(m, p, ab[a]->node) * fa[a];
			for (size_t i = 0; i < nin; i++)
				u += gr * resid_nodes(m, p, x->in[i]) * (force ? 1 : B[iF + i]);
			if (which)
				um += u / (double)nin;
			else
				uo = u;
		}
	}
	sing_limit(x, so, sm, &uo, &um);
	return apply_kind(x, w, f_hz, uo, um, H, e);
}

/* Polls the watch before frequency `done` of nf: DVA_CANCELLED when it says stop. */
static int watch_poll(dva_resp_watch *w, size_t done, size_t nf, dva_err *e)
{
	if (!w)
		return 0;
	w->done = done;
	if (done > 0 && w->progress)
		w->progress(w->data, (double)done / (double)nf);
	if (done < nf && w->cancel && w->cancel(w->data)) {
		dva_err_set(e, "interrupted after %zu of %zu frequencies", done, nf);
		return DVA_CANCELLED;
	}
	return 0;
}

static int full_response(const dva_model *m, const dva_absorber *a, size_t na,
                         const dva_excitation *x, const double *f_hz, size_t nf, double complex *H,
                         dva_resp_watch *w, dva_err *e)
{
	size_t N = 0;
	const dva_absorber **ab = dva_xcalloc(na, sizeof *ab, e);
	if (!ab)
		return -1;
	for (size_t n = 0; n < na; n++)
		if (a[n].on)
			ab[N++] = &a[n];
	size_t n = m->nm + 2 * N + x->nin;
	if (n > DVA_FULL_MAX) {
		free(ab);
		return dva_err_set(e,
		                   "the full solver handles at most %d unknowns (modes + absorbers "
		                   "+ inputs), this "
		                   "model needs %zu: use the fast solver",
		                   DVA_FULL_MAX, n);
	}
	size_t *modes = dva_xcalloc(m->nm, sizeof *modes, e);
	double complex *A = dva_xcalloc(n * n, sizeof *A, e);
	double complex *B = dva_xcalloc(n + N, sizeof *B, e);
	lapack_int *ipiv = dva_xcalloc(n, sizeof *ipiv, e);
	double complex *AF = dva_xcalloc(n * n, sizeof *AF, e), *X = dva_xcalloc(n, sizeof *X, e);
	double *rs = dva_xcalloc(2 * n, sizeof *rs, e);
	int rc = -1;
	if (modes && A && B && ipiv && AF && X && rs) {
		rc = 0;
		for (size_t f = 0; f < nf && !rc; f++) {
			rc = watch_poll(w, f, nf, e);
			if (!rc)
				rc = full_at(m, ab, N, x, f_hz[f], modes, A, B, ipiv, AF, X, rs,
				             rs + n, &H[f], e);
		}
		if (!rc)
			rc = watch_poll(w, nf, nf, e);
	}
	free(AF);
	free(X);
	free(rs);
	free(ab);
	free(modes);
	free(A);
	free(B);
	free(ipiv);
	return rc;
}

/* ---------- a measured-FRF model: the receptances from its table ---------- */

/* The nodes a point stands for and their weight (1, or 1/nin for the mean of
 * the inputs). */
static size_t pt_nodes(const layout *L, size_t p, const size_t **nodes, double *wt)
{
	if (L->pt[p].node != NONE) {
		*nodes = &L->pt[p].node;
		*wt = 1;
		return 1;
	}
	*nodes = L->x->in;
	*wt = p == L->imean ? 1.0 / (double)L->x->nin : 1.0;
	return L->x->nin;
}

/* H_pq at line k: x at point p over the force at point q, from the table. */
static int frf_pair(const layout *L, size_t k, size_t p, size_t q, double complex *h, dva_err *e)
{
	const dva_frf *r = L->m->frf;
	const size_t *na, *nb;
	double wa, wb;
	size_t ca = pt_nodes(L, p, &na, &wa), cb = pt_nodes(L, q, &nb, &wb);
	double complex v = 0;
	for (size_t i = 0; i < ca; i++)
		for (size_t j = 0; j < cb; j++) {
			if (r->have[na[i] * r->np + nb[j]] == DVA_FRF_MISSING)
				return dva_frf_missing(L->m->nodes[na[i]].label,
				                       L->m->nodes[nb[j]].label, e);
			v += dva_frf_h(r, k, na[i], nb[j]);
		}
	*h = wa * wb * v;
	return 0;
}

/* One frequency of an FRF model: the pair receptances the coupling uses
 * (every pair but those among the output and the input mean, and the load
 * with itself), each way as measured (H_pq need not equal H_qp), then the
 * modal engine's own solve without explicit modes. */
static int frf_at(layout *L, double f_hz, double complex *H, dva_err *e)
{
	const dva_frf *r = L->m->frf;
	size_t k = dva_frf_line(r, f_hz), np = L->np;
	if (k == NONE)
		return dva_err_set(e,
		                   "%g Hz is not a frequency line of the measured FRFs (%zu lines, "
		                   "%g .. %g Hz): an FRF model answers on its own lines",
		                   f_hz, r->nf, r->f[0], r->f[r->nf - 1]);
	double complex *Hf = L->Hf;
	for (size_t p = 0; p < np; p++)
		for (size_t q = 0; q < np; q++) {
			int ep = p == L->io || p == L->imean, eq = q == L->io || q == L->imean;
			Hf[p * np + q] = 0;
			if ((ep && eq) || (p == L->ipsi && q == L->ipsi))
				continue;
			if (frf_pair(L, k, p, q, &Hf[p * np + q], e))
				return -1;
		}
	double w = 2 * M_PI * f_hz;
	double complex uo, um;
	if (solve_freq_h(L, w, f_hz, Hf, NULL, 0, &uo, &um, e))
		return -1;
	return apply_kind(L->x, w, f_hz, uo, um, H, e);
}

static int frf_response(const dva_model *m, const dva_absorber *a, size_t na,
                        const dva_excitation *x, const double *f_hz, size_t nf, double complex *H,
                        dva_resp_watch *watch, dva_err *e)
{
	layout L;
	int rc = -1;
	if (!layout_init(&L, m, x, na, e) && !layout_absorbers(&L, a, na, e)) {
		rc = 0;
		for (size_t i = 0; i < nf && !rc; i++)
			if (!(rc = i % 256 ? 0 : watch_poll(watch, i, nf, e)))
				rc = frf_at(&L, f_hz[i], &H[i], e);
		if (!rc)
			rc = watch_poll(watch, nf, nf, e);
	}
	layout_free(&L);
	return rc;
}

/* ---------- one-shot fast response, streamed over blocks of frequencies ---------- */

/* The receptances of every pair of points for a block of frequencies (one
 * dgemm each for the real and imaginary parts), used at once by the per-
 * frequency solves: the working set stays small (no rows over the whole grid,
 * whose first touch costs page faults). The plan keeps rows instead, for
 * re-use across evaluations. */
#define DVA_FREQ_BLOCK 64

static int fast_response(const dva_model *m, const dva_absorber *a, size_t na,
                         const dva_excitation *x, const double *f_hz, size_t nf, double complex *H,
                         dva_resp_watch *watch, dva_err *e)
{
	layout L;
	size_t J = m->nm;
	double *Pm = NULL, *rs = NULL, *G = NULL, *C = NULL, *wj2 = NULL;
	size_t *light = NULL, *smode = NULL, soff[DVA_FREQ_BLOCK + 1];
	int rc = -1;
	if (layout_init(&L, m, x, na, e) || layout_absorbers(&L, a, na, e))
		goto out;
	size_t np = L.np, npair = np * (np + 1) / 2, nb = nf < DVA_FREQ_BLOCK ? nf : DVA_FREQ_BLOCK,
	       Jz = J ? J : 1;
	Pm = malloc(npair * Jz * sizeof *Pm);
	rs = malloc(npair * sizeof *rs);
	G = malloc(2 * nb * Jz * sizeof *G);
	C = malloc(npair * 2 * nb * sizeof *C);
	wj2 = malloc(3 * Jz * sizeof *wj2);
	light = malloc(Jz * sizeof *light);
	if (!Pm || !rs || !G || !C || !wj2 || !light) {
		dva_err_set(e, "out of memory (%zu points x %zu modes)", np, J);
		goto out;
	}
	double *cj = wj2 + J, *im = cj + J;
	size_t nlight = 0;
	for (size_t j = 0; j < J; j++) {
		double wj = 2 * M_PI * m->freq[j];
		wj2[j] = wj * wj;
		cj[j] = 2 * m->zeta[j] * wj;
		im[j] = 1 / m->mass[j];
		if (m->zeta[j] <= DVA_SINGULAR_TOL) /* only these can need explicit treatment */
			light[nlight++] = j;
	}
	smode = malloc((nb * nlight > 0 ? nb * nlight : 1) * sizeof *smode);
	if (!smode) {
		dva_err_set(e, "out of memory");
		goto out;
	}
	for (size_t p = 0, r = 0; p < np; p++)
		for (size_t q = p; q < np; q++, r++) {
			for (size_t j = 0; j < J; j++)
				Pm[r * J + j] = L.pt[p].phi[j] * L.pt[q].phi[j];
			rs[r] = resid_pts(m, &L.pt[p], &L.pt[q]);
		}
	double tol2 = DVA_SINGULAR_TOL * DVA_SINGULAR_TOL;
	rc = 0;
	for (size_t f0 = 0; f0 < nf && !rc; f0 += nb) {
		if ((rc = watch_poll(watch, f0, nf, e)) != 0)
			break;
		size_t nc = nf - f0 < nb ? nf - f0 : nb, ns = 0;
		for (size_t k = 0; k < nc; k++) {
			double om = 2 * M_PI * f_hz[f0 + k], *re = G + k * J,
			       *ie = G + (nb + k) * J;
			dva_modal_row(J, om, wj2, cj, im, re, ie);
			soff[k] = ns;
			for (size_t t = 0; t < nlight; t++) {
				size_t j = light[t];
				double u = wj2[j] - om * om, v = cj[j] * om;
				if (u * u + v * v <= tol2 * wj2[j] * wj2[j]) {
					smode[ns++] = j;
					re[j] = ie[j] = 0;
				}
			}
		}
		soff[nc] = ns;
		cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, (int)npair, (int)nc, (int)J,
		            1.0, Pm, (int)J, G, (int)J, 0.0, C, (int)(2 * nb));
		cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, (int)npair, (int)nc, (int)J,
		            1.0, Pm, (int)J, G + nb * J, (int)J, 0.0, C + nb, (int)(2 * nb));
		for (size_t k = 0; k < nc && !rc; k++) {
			double complex *Hf = L.Hf, uo, um;
			for (size_t p = 0, r = 0; p < np; p++)
				for (size_t q = p; q < np; q++, r++)
					Hf[p * np + q] = Hf[q * np + p] = CMPLX(
					    C[r * 2 * nb + k] + rs[r], C[r * 2 * nb + nb + k]);
			size_t f = f0 + k;
			double om = 2 * M_PI * f_hz[f];
			rc = solve_freq(&L, om, f_hz[f], Hf, smode + soff[k], soff[k + 1] - soff[k],
			                &uo, &um, e);
			if (!rc)
				rc = apply_kind(x, om, f_hz[f], uo, um, &H[f], e);
		}
	}
	if (!rc)
		rc = watch_poll(watch, nf, nf, e);
out:
	layout_free(&L);
	free(Pm);
	free(rs);
	free(G);
	free(C);
	free(wj2);
	free(light);
	free(smode);
	return rc;
}

/* ---------- public entry points ---------- */

int dva_response_watched(const dva_model *m, const dva_absorber *a, size_t na,
                         const dva_excitation *x, dva_solver solver, const double *f_hz, size_t nf,
                         double complex *H, dva_resp_watch *w, dva_err *e)
{
	if (w)
		w->done = 0;
	if (dva_excitation_check(m, x, e) || check_freqs(f_hz, nf, e) ||
	    check_absorbers(m, a, na, e))
		return -1;
	if (nf == 0)
		return 0;
	if (x->cased)
		return dva_case_response(m, a, na, x, solver, f_hz, nf, H, w, e);
	if (m->frf) /* no modal system to solve: both solvers couple the measured receptances */
		return frf_response(m, a, na, x, f_hz, nf, H, w, e);
	if (solver == DVA_SOLVER_FULL)
		return full_response(m, a, na, x, f_hz, nf, H, w, e);
	if (nf == 1) {
		int rc = watch_poll(w, 0, 1, e);
		if (!rc)
			rc = dva_response_at(m, a, na, x, solver, f_hz[0], H, e);
		if (!rc)
			rc = watch_poll(w, 1, 1, e);
		return rc;
	}
	return fast_response(m, a, na, x, f_hz, nf, H, w, e);
}

int dva_response(const dva_model *m, const dva_absorber *a, size_t na, const dva_excitation *x,
                 dva_solver solver, const double *f_hz, size_t nf, double complex *H, dva_err *e)
{
	return dva_response_watched(m, a, na, x, solver, f_hz, nf, H, NULL, e);
}

int dva_response_at(const dva_model *m, const dva_absorber *a, size_t na, const dva_excitation *x,
                    dva_solver solver, double f_hz, double complex *H, dva_err *e)
{
	if (dva_excitation_check(m, x, e) || check_freqs(&f_hz, 1, e) ||
	    check_absorbers(m, a, na, e))
		return -1;
	if (x->cased)
		return dva_case_response(m, a, na, x, solver, &f_hz, 1, H, NULL, e);
	if (m->frf)
		return frf_response(m, a, na, x, &f_hz, 1, H, NULL, e);
	if (solver == DVA_SOLVER_FULL)
		return full_response(m, a, na, x, &f_hz, 1, H, NULL, e);
	layout L;
	int rc = -1;
	if (!layout_init(&L, m, x, na, e) && !layout_absorbers(&L, a, na, e))
		rc = fast_at(&L, f_hz, H, e);
	layout_free(&L);
	return rc;
}

/* ---------- frequency grids ---------- */

#define DVA_GRID_MAX 10000000

int dva_grid_make(const dva_grid *g, double **f, size_t *nf, dva_err *e)
{
	*f = NULL;
	*nf = 0;
	if (!isfinite(g->fmin) || !isfinite(g->fmax) || g->fmin < 0)
		return dva_err_set(e, "grid limits must be finite numbers >= 0 Hz (got %g to %g)",
		                   g->fmin, g->fmax);
	if (g->fmax < g->fmin)
		return dva_err_set(e, "grid upper limit %g Hz is below the lower %g Hz", g->fmax,
		                   g->fmin);
	size_t n;
	double ppd = 0;
	if (g->log) {
		if (g->fmin <= 0)
			return dva_err_set(
			    e, "a logarithmic grid needs a lower limit > 0 Hz (got %g)", g->fmin);
		if (g->points) {
			n = g->points;
		} else {
			if (!isfinite(g->step) || g->step <= 0)
				return dva_err_set(e,
				                   "a logarithmic grid needs points, or points per "
				                   "decade > 0 (got %g)",
				                   g->step);
			ppd = g->step;
			double nd = log10(g->fmax / g->fmin) * ppd;
			if (nd > DVA_GRID_MAX)
				return dva_err_set(e, "grid too large (more than %d points)",
				                   DVA_GRID_MAX);
			n = (size_t)floor(nd + 1e-9) + 1;
		}
	} else if (g->points) {
		n = g->points;
	} else {
		if (!isfinite(g->step) || g->step <= 0)
			return dva_err_set(e, "grid step must be a finite number > 0 Hz (got %g)",
			                   g->step);
		double nd = (g->fmax - g->fmin) / g->step;
		if (nd > DVA_GRID_MAX)
			return dva_err_set(e, "grid too large (more than %d points)", DVA_GRID_MAX);
		n = (size_t)floor(nd + 1e-9) + 1;
	}
	if (n > DVA_GRID_MAX)
		return dva_err_set(e, "grid too large (%zu points, at most %d)", n, DVA_GRID_MAX);
	if (n < 2 && g->fmax > g->fmin)
		return dva_err_set(e, "grid needs at least 2 points between %g and %g Hz", g->fmin,
		                   g->fmax);
	if (g->fmax == g->fmin)
		n = 1;
	double *v = dva_xcalloc(n, sizeof *v, e);
	if (!v)
		return -1;
	for (size_t i = 0; i < n; i++) {
		if (n == 1)
			v[i] = g->fmin;
		else if (g->log && ppd > 0)
			v[i] = g->fmin * pow(10, (double)i / ppd);
		else if (g->log)
			v[i] = g->fmin * pow(g->fmax / g->fmin, (double)i / (double)(n - 1));
		else if (g->points)
			v[i] = g->fmin + (g->fmax - g->fmin) * (double)i / (double)(n - 1);
		else
			v[i] = g->fmin + g->step * (double)i;
	}
	if (n > 1 && (g->points || g->log) && !(g->log && ppd > 0))
		v[n - 1] = g->fmax; /* exact end point, free of rounding */
	if (v[n - 1] > g->fmax)
		v[n - 1] = g->fmax;
	*f = v;
	*nf = n;
	return 0;
}
