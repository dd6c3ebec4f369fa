/* The plan: receptances among candidate nodes, output and inputs, computed
 * once (BLAS dgemm over all frequencies) for fixed candidates or added node by
 * node as absorbers arrive, and reused by every evaluation. See plan.h. */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plan.h"

#include "loadcase.h"

#define NONE             ((size_t)-1)
#define PLAN_CACHE_BYTES ((size_t)256 << 20)

/* n, or 1 for an allocation of nothing */
static inline size_t nz(size_t n)
{
	return n ? n : 1;
}

/* The points of the excitation: 0 the output, then either the summed force
 * pattern of the inputs (force in phase) or each input node (motion, or a
 * load case: its weights depend on the frequency and are applied per
 * evaluation). */
typedef struct point {
	size_t n;
	const size_t *node;
	double wt;
} point;

/* A cached row of a node pair added on demand: ns * nf values (scenario
 * major); a == NONE marks an empty slot. */
typedef struct pslot {
	size_t a, b;
	double complex *row;
} pslot;

struct dva_plan {
	const dva_model *m; /* for growing: alive and unchanged while the plan lives */
	dva_excitation x;
	point pts[1 + DVA_MAX_INPUTS];
	size_t nf, ns, J, nS, nin, nn;
	int motion;
	dva_resp_kind kind;
	double complex *cw; /* nf * nin: the load case's weights c_b at each frequency, or NULL */
	double *f, *w, *scale;
	double *wjs, *mjs, *mzeta; /* ns * J, ns * J, J: each scenario's w_j and M_j */
	double complex *rg;        /* nf: residual gain 1 / (1 + i w beta), NULL: 1 */
	long *rpos;                /* nn: a node's place in the residual set, or NULL */
	double *rs;                /* nS * nS residual among the points */
	double *phis;              /* J * nS: the shape of each point */
	double *phisT;             /* nS * J: the same, point-major */
	double complex *d;         /* ns * nf * J: 1 / (M_j (w_j^2 - w^2 + 2 i zeta_j w_j w)),
	                              0 for an explicit mode; NULL for a grown plan */
	double *wj2, *cj, *im;     /* ns * J each: for dva_modal_row */
	double complex *hss;       /* ns * nf * nS * nS: among the points */
	size_t *soff;              /* ns * nf + 1 offsets into smode */
	size_t *smode;             /* the explicit modes of each scenario and frequency */
	/* candidates: a block of values per candidate, in which the scenario-major
	 * rows to the points (hcs: [sc][f][point]), the diagonal (hdiag: [sc][f])
	 * and, for an FRF model, the rows from the points (hsc: [f][point]) */
	size_t nc, ccap, nfix; /* in use, room, of the build (never dropped) */
	size_t *cand;
	size_t *cidx;          /* per model node: its candidate index, or NONE */
	double *phic;          /* ccap * J */
	double complex **crow; /* ccap blocks */
	size_t blk, ohd, osc;  /* block size, offset of hdiag, of hsc (0: none) */
	double complex **slab; /* allocations the blocks live in; slab[0]: the build's */
	size_t nslab, slabcap;
	double complex *hcc; /* ns * nfix * nf * nfix, or NULL: pairs cached or summed */
	pslot *ht;           /* pairs added on demand */
	size_t hcap, hcount;
	size_t bytes, cache_max; /* of what was added on demand */
	int hss_due;             /* a grown plan's hss: with the first batch of rows */
};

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

/* Residual flexibility between two nodes (0 without). */
static double resid2(const dva_plan *p, size_t a, size_t b)
{
	if (!p->rpos || p->rpos[a] < 0 || p->rpos[b] < 0)
		return 0;
	return p->m->resid[(size_t)p->rpos[a] * p->m->nr + (size_t)p->rpos[b]];
}

static void drop_pairs(dva_plan *p)
{
	for (size_t i = 0; i < p->hcap; i++) {
		free(p->ht[i].row);
		p->ht[i] = (pslot){NONE, NONE, NULL};
	}
	p->hcount = 0;
}

/* Drops what dva_plan_eval added: candidates past the build's, node pairs. */
static void plan_flush(dva_plan *p)
{
	for (size_t c = p->nfix; c < p->nc; c++)
		p->cidx[p->cand[c]] = NONE;
	/* the build's candidates keep their index (a node listed twice: the first) */
	for (size_t c = p->nfix; c-- > 0;)
		p->cidx[p->cand[c]] = c;
	p->nc = p->nfix;
	for (size_t i = p->nfix ? 1 : 0; i < p->nslab; i++)
		free(p->slab[i]);
	p->nslab = p->nfix ? 1 : 0;
	drop_pairs(p);
	p->bytes = 0;
}

void dva_plan_free(dva_plan *p)
{
	if (!p)
		return;
	for (size_t i = 0; i < p->nslab; i++)
		free(p->slab[i]);
	drop_pairs(p);
	free(p->ht), free(p->slab), free(p->crow), free(p->hcc);
	free(p->f), free(p->w), free(p->scale), free(p->wjs), free(p->rg), free(p->rpos);
	free(p->rs), free(p->phis), free(p->phisT), free(p->d), free(p->wj2), free(p->hss),
	    free(p->soff), free(p->smode);
	free(p->cand), free(p->cidx), free(p->phic), free(p->cw);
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

static double complex *hcs_of(const dva_plan *p, size_t sc, size_t c, size_t i)
{
	return p->crow[c] + (sc * p->nf + i) * p->nS;
}
static double complex *hdiag_of(const dva_plan *p, size_t sc, size_t c)
{
	return p->crow[c] + p->ohd + sc * p->nf;
}

/* C (rows x ldc-strided) = A (rows x J) * B (J x cols real), B given as complex J x (cols/2). */
static void mul_phi(const dva_plan *p, size_t rows, const double *A, const double complex *B,
                    size_t cols_c, double complex *C, size_t ldc_c)
{
	cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)rows, (int)(2 * cols_c),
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

/* The rows of FRF candidates [c0, c1) straight from the table, each direction
 * as measured, and (all set) every pair among them into hcc. */
static int frf_cands(dva_plan *p, size_t c0, size_t c1, int all, dva_err *e)
{
	const dva_model *m = p->m;
	size_t nf = p->nf, nS = p->nS, nc = p->nfix;
	int tr = p->motion || p->kind == DVA_TRANSMISSIBILITY;
	for (size_t i = 0; i < nf; i++) {
		size_t k = dva_frf_line(m->frf, p->f[i]);
		for (size_t c = c0; c < c1; c++) {
			point pc = {1, &p->cand[c], 1.0};
			double complex *hcs = hcs_of(p, 0, c, i),
			               *hsc = p->crow[c] + p->osc + i * nS;
			for (size_t a = 0; a < nS; a++)
				if (frf_points(m, k, &pc, &p->pts[a], a > 0, &hcs[a], e) ||
				    frf_points(m, k, &p->pts[a], &pc, a == 0 || tr, &hsc[a], e))
					return -1;
			if (frf_points(m, k, &pc, &pc, 1, &hdiag_of(p, 0, c)[i], e))
				return -1;
			for (size_t c2 = 0; all && c2 < nc; c2++) {
				point pc2 = {1, &p->cand[c2], 1.0};
				if (frf_points(m, k, &pc, &pc2, 1, &p->hcc[(c * nf + i) * nc + c2],
				               e))
					return -1;
			}
		}
	}
	return 0;
}

/* The points among themselves of an FRF model. */
static int frf_points_all(dva_plan *p, dva_err *e)
{
	const dva_model *m = p->m;
	size_t nf = p->nf, nS = p->nS;
	int tr = p->motion || p->kind == DVA_TRANSMISSIBILITY;
	for (size_t i = 0; i < nf; i++) {
		size_t k = dva_frf_line(m->frf, p->f[i]);
		if (k == (size_t)-1)
			return dva_err_set(
			    e,
			    "%g Hz is not a frequency line of the measured FRFs (%zu "
			    "lines, %g .. %g Hz): an FRF model answers on its own lines",
			    p->f[i], m->frf->nf, m->frf->f[0], m->frf->f[m->frf->nf - 1]);
		for (size_t a = 0; a < nS; a++)
			for (size_t b = 0; b < nS; b++)
				if (frf_points(m, k, &p->pts[a], &p->pts[b],
				               !(a == 0 && b == 0) && (tr || !(a == 1 && b == 1)),
				               &p->hss[(i * nS + a) * nS + b], e))
					return -1;
	}
	return 0;
}

/* Room for n more candidates: their shapes, blocks and index. */
static int cand_room(dva_plan *p, size_t n, dva_err *e)
{
	if (p->nc + n <= p->ccap)
		return 0;
	size_t cap = p->ccap ? p->ccap : 16;
	while (cap < p->nc + n)
		cap *= 2;
	size_t *cand = realloc(p->cand, cap * sizeof *cand);
	if (cand)
		p->cand = cand;
	double *phic = realloc(p->phic, nz(cap * p->J) * sizeof *phic);
	if (phic)
		p->phic = phic;
	double complex **crow = realloc(p->crow, cap * sizeof *crow);
	if (crow)
		p->crow = crow;
	if (!cand || !phic || !crow)
		return dva_err_set(e, "out of memory (%zu candidate nodes)", cap);
	p->ccap = cap;
	return 0;
}

/* A new allocation of n blocks, kept in the slab list. */
static double complex *new_slab(dva_plan *p, size_t n, dva_err *e)
{
	if (p->nslab == p->slabcap) {
		size_t c = p->slabcap ? 2 * p->slabcap : 8;
		double complex **s = realloc(p->slab, c * sizeof *s);
		if (!s)
			return dva_err_set(e, "out of memory"), NULL;
		p->slab = s, p->slabcap = c;
	}
	double complex *b = dva_xcalloc(n * p->blk, sizeof *b, e);
	if (b)
		p->slab[p->nslab++] = b;
	return b;
}

/* Appends nodes as candidates [nc, nc + n) with their blocks in a new slab
 * (rows not yet computed). */
static double complex *cand_append(dva_plan *p, const size_t *nodes, size_t n, dva_err *e)
{
	if (cand_room(p, n, e))
		return NULL;
	double complex *b = new_slab(p, n, e);
	if (!b)
		return NULL;
	for (size_t t = 0; t < n; t++) {
		size_t c = p->nc + t;
		p->cand[c] = nodes[t];
		p->crow[c] = b + t * p->blk;
		for (size_t j = 0; j < p->J; j++)
			p->phic[c * p->J + j] = dva_model_phi(p->m, nodes[t], j);
	}
	p->nc += n;
	return b;
}

/* The residual of the candidates [c0, c1) added to their rows. */
static void cand_resid(dva_plan *p, size_t c0, size_t c1)
{
	if (!p->rpos)
		return;
	size_t nS = p->nS, nf = p->nf;
	for (size_t c = c0; c < c1; c++) {
		point pc = {1, &p->cand[c], 1.0};
		double rcs[1 + DVA_MAX_INPUTS], rcc = resid2(p, p->cand[c], p->cand[c]);
		for (size_t k = 0; k < nS; k++)
			rcs[k] = resid_of(p->m, p->rpos, &pc, &p->pts[k]);
		for (size_t sc = 0; sc < p->ns; sc++)
			for (size_t i = 0; i < nf; i++) {
				double complex *hcs = hcs_of(p, sc, c, i);
				if (p->rg) {
					for (size_t k = 0; k < nS; k++)
						hcs[k] += rcs[k] * p->rg[i];
					hdiag_of(p, sc, c)[i] += rcc * p->rg[i];
				} else {
					for (size_t k = 0; k < nS; k++)
						hcs[k] += rcs[k];
					hdiag_of(p, sc, c)[i] += rcc;
				}
			}
	}
}

/* A receptance row to compute: the products of two shape vectors, the
 * residual between their points, and where its values go (the scenario sc,
 * frequency i value at dst[sc * sstride + i * stride], and at dst2 likewise
 * when set). */
typedef struct item {
	const double *pa, *pb;
	double resid;
	double complex *dst, *dst2;
	size_t stride, sstride;
} item;

/* Computes rows sum_j pa_j pb_j g_j(w) (+ residual) for every scenario and
 * frequency: the products of shapes (items x J) times the modal receptances
 * (J x frequencies), real and imaginary parts apart, by dgemm over blocks of
 * frequencies whose receptances are generated on the fly (a block fits in
 * cache; the whole grid's would mostly be page faults); explicit modes are
 * left out. */
static int rows_compute(const dva_plan *p, const item *it, size_t ni, dva_err *e)
{
	if (!ni)
		return 0;
	size_t J = p->J, nf = p->nf;
	size_t nb = 32768 / nz(J);
	nb = nb < 16 ? 16 : nb;
	nb = nb > nf ? nf : nb;
	double *Pm = malloc(nz(ni * J) * sizeof *Pm), *C = malloc(nz(ni * 2 * nb) * sizeof *C);
	double *G = malloc(nz(2 * nb * J) * sizeof *G);
	if (!Pm || !C || !G) {
		free(Pm), free(C), free(G);
		return dva_err_set(e, "out of memory (%zu rows of %zu frequencies)", ni, nf);
	}
	for (size_t t = 0; t < ni; t++)
		for (size_t j = 0; j < J; j++)
			Pm[t * J + j] = it[t].pa[j] * it[t].pb[j];
	for (size_t sc = 0; sc < p->ns; sc++)
		for (size_t f0 = 0; f0 < nf; f0 += nb) {
			size_t nc = nf - f0 < nb ? nf - f0 : nb;
			if (J) {
				for (size_t k = 0; k < nc; k++) {
					double *re = G + k * J, *ie = G + (nb + k) * J;
					dva_modal_row(J, p->w[f0 + k], p->wj2 + sc * J,
					              p->cj + sc * J, p->im + sc * J, re, ie);
					size_t o = sc * nf + f0 + k;
					for (size_t t = p->soff[o]; t < p->soff[o + 1]; t++)
						re[p->smode[t]] = ie[p->smode[t]] = 0;
				}
				cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, (int)ni,
				            (int)nc, (int)J, 1.0, Pm, (int)J, G, (int)J, 0.0, C,
				            (int)(2 * nb));
				cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, (int)ni,
				            (int)nc, (int)J, 1.0, Pm, (int)J, G + nb * J, (int)J,
				            0.0, C + nb, (int)(2 * nb));
			} else
				memset(C, 0, ni * 2 * nb * sizeof *C);
			for (size_t t = 0; t < ni; t++) {
				const double *cr = C + t * 2 * nb;
				double complex *d1 = it[t].dst + sc * it[t].sstride,
				               *d2 = it[t].dst2 ? it[t].dst2 + sc * it[t].sstride
				                                : NULL;
				for (size_t k = 0; k < nc; k++) {
					size_t i = f0 + k;
					double complex v =
					    p->rg
					        ? CMPLX(cr[k], cr[nb + k]) + it[t].resid * p->rg[i]
					        : CMPLX(cr[k] + it[t].resid, cr[nb + k]);
					d1[i * it[t].stride] = v;
					if (d2)
						d2[i * it[t].stride] = v;
				}
			}
		}
	free(Pm), free(C), free(G);
	return 0;
}

/* The rows of candidates [c0, c1) added on demand, modal model: each with
 * every point and with itself. */
static int cand_items(dva_plan *p, size_t c0, size_t c1, item *it)
{
	size_t nS = p->nS, nf = p->nf, k = 0;
	for (size_t c = c0; c < c1; c++) {
		const double *pc = p->phic + c * p->J;
		point pt = {1, &p->cand[c], 1.0};
		for (size_t q = 0; q <= nS; q++) {
			item *t = &it[k++];
			t->pa = pc;
			t->pb = q < nS ? p->phisT + q * p->J : pc;
			t->resid = !p->rpos ? 0
			           : q < nS ? resid_of(p->m, p->rpos, &pt, &p->pts[q])
			                    : resid2(p, p->cand[c], p->cand[c]);
			t->dst = q < nS ? hcs_of(p, 0, c, 0) + q : hdiag_of(p, 0, c);
			t->dst2 = NULL;
			t->stride = q < nS ? nS : 1;
			t->sstride = q < nS ? nf * nS : nf;
		}
	}
	return (int)k;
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
	double b = (2 * nf + ns) * r + (double)m->nn * 2 * r + 2 * J * nS * r;
	b += (5 * ns + 1) * J * r + 2 * nc * J * r; /* modes; phic and its squares */
	b += ns * nf * nS * nS * z;                 /* hss */
	b += nc * (ns * nf * (nS + 1) + (m->frf ? nf * nS : 0)) * z; /* the candidates' blocks */
	if (s->nc)
		b += ns * nf * J * z + J * nf * nS * z; /* d, the dgemm's right-hand side */
	if (s->x->cased)
		b += nf * (double)s->x->nin * z;
	if (plan_full(s, ns))
		b += ns * nc * nf * nc * z + fmin(J * nf * nc * z, 32e6);
	return b;
}

dva_plan *dva_plan_new(const dva_plan_spec *s, dva_err *e)
{
	const dva_model *m = s->model;
	const dva_excitation *x = s->x;
	if (dva_excitation_check(m, x, e))
		return NULL;
	if (s->nf == 0)
		return dva_err_set(e, "plan: no frequencies"), NULL;
	for (size_t i = 0; i < s->nf; i++)
		if (!(s->f_hz[i] >= 0) || !isfinite(s->f_hz[i]))
			return dva_err_set(e, "plan: frequency %g Hz is not a finite number >= 0",
			                   s->f_hz[i]),
			       NULL;
	for (size_t c = 0; c < s->nc; c++)
		if (s->cand[c] >= m->nn)
			return dva_err_set(e, "plan: candidate node index %zu outside the model",
			                   s->cand[c]),
			       NULL;
	size_t ns = s->scale ? s->ns : 1;
	if (ns == 0)
		return dva_err_set(e, "plan: no scenario"), NULL;
	for (size_t sc = 0; s->scale && sc < ns; sc++)
		if (!(s->scale[sc] > 0))
			return dva_err_set(e, "plan: frequency scale %g is not positive",
			                   s->scale[sc]),
			       NULL;
	for (size_t k = 0; s->scale && s->mass_scale && k < ns * m->nm; k++)
		if (!(s->mass_scale[k] > 0) || !isfinite(s->mass_scale[k]))
			return dva_err_set(e, "plan: modal mass factor %g is not positive",
			                   s->mass_scale[k]),
			       NULL;
	if (m->frf && (ns != 1 || (s->scale && s->scale[0] != 1) || s->mass_scale))
		return dva_err_set(e, "mistuned copies of the structure (robust) need modes: an "
		                      "FRF model is the structure as measured"),
		       NULL;
	dva_plan *p = dva_xcalloc(1, sizeof *p, e);
	if (!p)
		return NULL;
	p->m = m, p->x = *x, p->cache_max = PLAN_CACHE_BYTES;
	p->nf = s->nf, p->ns = ns, p->J = m->nm, p->nn = m->nn;
	p->motion = x->motion, p->kind = x->kind, p->nin = x->nin;
	int each = x->motion || x->cased;
	p->nS = each ? 1 + x->nin : 2;
	size_t nf = p->nf, J = p->J, nS = p->nS, nc = s->nc;
	p->pts[0] = (point){1, &p->x.out, 1.0};
	if (each)
		for (size_t i = 0; i < x->nin; i++)
			p->pts[1 + i] = (point){1, &p->x.in[i], 1.0};
	else
		p->pts[1] = (point){x->nin, p->x.in, 1.0};
	p->ohd = ns * nf * nS;
	p->osc = m->frf ? p->ohd + ns * nf : 0;
	p->blk = p->ohd + ns * nf + (m->frf ? nf * nS : 0);
	p->f = dva_xcalloc(nf, sizeof *p->f, e);
	p->w = dva_xcalloc(nf, sizeof *p->w, e);
	p->scale = dva_xcalloc(ns, sizeof *p->scale, e);
	p->wjs = dva_xcalloc(nz((2 * ns + 1) * J), sizeof *p->wjs, e);
	p->cidx = dva_xcalloc(m->nn ? m->nn : 1, sizeof *p->cidx, e);
	p->phis = dva_xcalloc(nz(J * nS), sizeof *p->phis, e);
	p->phisT = dva_xcalloc(nz(J * nS), sizeof *p->phisT, e);
	p->wj2 = dva_xcalloc(nz(3 * ns * J), sizeof *p->wj2, e);
	/* the stored modal receptances: for the build's candidates only */
	if (nc)
		p->d = dva_xcalloc(nz(ns * nf * J), sizeof *p->d, e);
	p->hss = dva_xcalloc(ns * nf * nS * nS, sizeof *p->hss, e);
	p->rs = dva_xcalloc(nS * nS, sizeof *p->rs, e);
	p->soff = dva_xcalloc(ns * nf + 1, sizeof *p->soff, e);
	p->ht = dva_xcalloc(64, sizeof *p->ht, e);
	if (!p->f || !p->w || !p->scale || !p->wjs || !p->cidx || !p->phis || !p->phisT ||
	    !p->wj2 || (nc && !p->d) || !p->hss || !p->rs || !p->soff || !p->ht)
		goto fail;
	p->hcap = 64;
	for (size_t i = 0; i < p->hcap; i++)
		p->ht[i] = (pslot){NONE, NONE, NULL};
	p->mjs = p->wjs + ns * J, p->mzeta = p->mjs + ns * J;
	for (size_t sc = 0; sc < ns; sc++)
		p->scale[sc] = s->scale ? s->scale[sc] : 1.0;
	/* scenario sc's modes: frequencies scaled, masses by a factor (stiffness kept) */
	for (size_t sc = 0; sc < ns; sc++)
		for (size_t j = 0; j < J; j++) {
			double ms = s->scale && s->mass_scale ? s->mass_scale[sc * J + j] : 1.0;
			p->wjs[sc * J + j] = 2 * M_PI * m->freq[j] * p->scale[sc] / sqrt(ms);
			p->mjs[sc * J + j] = m->mass[j] * ms;
			p->mzeta[j] = m->zeta[j];
		}
	for (size_t i = 0; i < m->nn; i++)
		p->cidx[i] = NONE;
	for (size_t k = 0; k < nS; k++)
		for (size_t j = 0; j < J; j++) {
			double v = 0;
			for (size_t i = 0; i < p->pts[k].n; i++)
				v += dva_model_phi(m, p->pts[k].node[i], j);
			p->phis[j * nS + k] = p->phisT[k * J + j] = v;
		}
	p->cj = p->wj2 + ns * J, p->im = p->cj + ns * J;
	for (size_t k = 0; k < ns * J; k++) {
		double wj = p->wjs[k];
		p->wj2[k] = wj * wj;
		p->cj[k] = 2 * m->zeta[k % J] * wj;
		p->im[k] = 1 / p->mjs[k];
	}
	for (size_t i = 0; i < nf; i++)
		p->f[i] = s->f_hz[i], p->w[i] = 2 * M_PI * s->f_hz[i];
	/* a load case's weights depend on the frequency only: once, not per evaluation */
	if (x->cased) {
		p->cw = dva_xcalloc(nf * x->nin, sizeof *p->cw, e);
		if (!p->cw)
			goto fail;
		for (size_t i = 0; i < nf; i++)
			for (size_t b = 0; b < x->nin; b++)
				p->cw[i * x->nin + b] = dva_case_weight(x, b, p->w[i]);
	}
	/* the modal receptances; a mode whose dynamic stiffness is tiny at a
	 * frequency (see plan.h) is left out there and carried explicitly */
	size_t scap = 0, nsm = 0, nlight = 0;
	size_t *light = dva_xcalloc(nz(J), sizeof *light, e);
	if (!light)
		goto fail;
	for (size_t j = 0; j < J; j++)
		if (m->zeta[j] <= DVA_SINGULAR_TOL) /* only these can be explicit */
			light[nlight++] = j;
	double tol2 = DVA_SINGULAR_TOL * DVA_SINGULAR_TOL;
	for (size_t sc = 0; sc < ns; sc++) {
		for (size_t i = 0; i < nf; i++) {
			p->soff[sc * nf + i] = nsm;
			for (size_t t = 0; t < nlight; t++) {
				size_t j = light[t];
				double wj = p->wjs[sc * J + j], w = p->w[i];
				double a = wj * wj - w * w, b = 2 * m->zeta[j] * wj * w;
				if (a * a + b * b > tol2 * wj * wj * wj * wj)
					continue;
				if (nsm == scap) {
					size_t c = scap ? 2 * scap : 16;
					size_t *sm = realloc(p->smode, c * sizeof *sm);
					if (!sm) {
						free(light);
						dva_err_set(e, "out of memory");
						goto fail;
					}
					p->smode = sm, scap = c;
				}
				p->smode[nsm++] = j;
			}
			/* the stored modal receptances, explicit modes 0 */
			for (size_t j = 0, t = p->soff[sc * nf + i]; p->d && j < J; j++) {
				double wj = p->wjs[sc * J + j], w = p->w[i];
				double complex dj = 0;
				if (t < nsm && p->smode[t] == j)
					t++;
				else
					dj = 1.0 /
					     (p->mjs[sc * J + j] *
					      (wj * wj - w * w + 2.0 * I * m->zeta[j] * wj * w));
				p->d[(sc * nf + i) * J + j] = dj;
			}
		}
	}
	free(light);
	p->soff[ns * nf] = nsm;
	if (m->nr) {
		p->rpos = dva_xcalloc(m->nn, sizeof *p->rpos, e);
		if (!p->rpos)
			goto fail;
		for (size_t i = 0; i < m->nn; i++)
			p->rpos[i] = -1;
		for (size_t r = 0; r < m->nr; r++)
			p->rpos[m->resid_node[r]] = (long)r;
		for (size_t k = 0; k < nS; k++)
			for (size_t l = 0; l < nS; l++)
				p->rs[k * nS + l] = resid_of(m, p->rpos, &p->pts[k], &p->pts[l]);
		if (m->resid_beta > 0) {
			p->rg = dva_xcalloc(nf, sizeof *p->rg, e);
			if (!p->rg)
				goto fail;
			for (size_t i = 0; i < nf; i++)
				p->rg[i] = 1.0 / CMPLX(1, p->w[i] * m->resid_beta);
		}
	}
	if (m->frf) {
		if (frf_points_all(p, e))
			goto fail;
	} else if (!p->d)
		p->hss_due = 1; /* with the first evaluation's rows: one pass, not two */
	else
		/* output and input points among themselves */
		for (size_t sc = 0; sc < ns; sc++) {
			const double complex *d = p->d + sc * nf * J;
			for (size_t i = 0; i < nf; i++)
				for (size_t k = 0; k < nS; k++)
					for (size_t l = k; l < nS; l++) {
						double complex v = p->rs[k * nS + l];
						if (p->rg)
							v *= p->rg[i];
						for (size_t j = 0; j < J; j++)
							v += p->phis[j * nS + k] *
							     p->phis[j * nS + l] * d[i * J + j];
						p->hss[((sc * nf + i) * nS + k) * nS + l] = v;
						p->hss[((sc * nf + i) * nS + l) * nS + k] = v;
					}
		}
	if (nc == 0)
		return p;

	/* the fixed candidates */
	int full = plan_full(s, (double)ns);
	if (!cand_append(p, s->cand, nc, e))
		goto fail;
	p->nfix = nc;
	for (size_t c = nc; c-- > 0;)
		p->cidx[s->cand[c]] = c;
	if (full) {
		p->hcc = dva_xcalloc(ns * nc * nf * nc, sizeof *p->hcc, e);
		if (!p->hcc)
			goto fail;
	}
	if (m->frf) {
		if (frf_cands(p, 0, nc, 1, e))
			goto fail;
		return p;
	}
	double complex *slab = p->slab[0];
	double *phi2 = dva_xcalloc(nz(nc * J), sizeof *phi2, e);
	double complex *B = dva_xcalloc(nz(J * nf * nS), sizeof *B, e);
	if (!phi2 || !B) {
		free(phi2), free(B);
		goto fail;
	}
	for (size_t c = 0; c < nc * J; c++)
		phi2[c] = p->phic[c] * p->phic[c];
	for (size_t sc = 0; sc < ns && J; sc++) {
		const double complex *d = p->d + sc * nf * J;
		/* candidates to points: phic * [d_j(f) phis_jk] */
		for (size_t j = 0; j < J; j++)
			for (size_t i = 0; i < nf; i++)
				for (size_t k = 0; k < nS; k++)
					B[(j * nf + i) * nS + k] =
					    d[i * J + j] * p->phis[j * nS + k];
		mul_phi(p, nc, p->phic, B, nf * nS, slab + sc * nf * nS, p->blk);
		/* candidate diagonal: phic^2 * [d_j(f)] */
		for (size_t j = 0; j < J; j++)
			for (size_t i = 0; i < nf; i++)
				B[j * nf + i] = d[i * J + j];
		mul_phi(p, nc, phi2, B, nf, slab + p->ohd + sc * nf, p->blk);
		if (full) {
			/* all pairs, in blocks of frequencies to bound the scratch matrix */
			size_t fb = nf;
			while (fb > 1 && (double)J * (double)fb * (double)nc * 16 > 32e6)
				fb = (fb + 1) / 2;
			double complex *B2 = dva_xcalloc(J * fb * nc, sizeof *B2, e);
			if (!B2) {
				free(phi2), free(B);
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
				mul_phi(p, nc, p->phic, B2, nb * nc,
				        p->hcc + sc * nc * nf * nc + f0 * nc, nf * nc);
			}
			free(B2);
		}
	}
	free(phi2), free(B);
	cand_resid(p, 0, nc);
	if (full && p->rpos)
		for (size_t sc = 0; sc < ns; sc++)
			for (size_t c = 0; c < nc; c++)
				for (size_t i = 0; i < nf; i++)
					for (size_t c2 = 0; c2 < nc; c2++) {
						double r = resid2(p, p->cand[c], p->cand[c2]);
						double complex *h =
						    &p->hcc[((sc * nc + c) * nf + i) * nc + c2];
						if (p->rg)
							*h += r * p->rg[i];
						else
							*h += r;
					}
	return p;
fail:
	dva_plan_free(p);
	return NULL;
}

/* ---------- pairs added on demand ---------- */

static size_t hash_pair(size_t a, size_t b, size_t cap)
{
	unsigned long long h = (unsigned long long)a * 0x9E3779B97F4A7C15ull ^
	                       ((unsigned long long)b + 0x632BE59BD9B4E019ull);
	h ^= h >> 29;
	h *= 0xBF58476D1CE4E5B9ull;
	h ^= h >> 32;
	return (size_t)(h & (cap - 1));
}

/* The slot of candidate pair (a, b): ordered for an FRF model (H_ab need not
 * be H_ba), a < b otherwise. */
static pslot *pair_slot(const dva_plan *p, size_t a, size_t b)
{
	if (!p->m->frf && a > b) {
		size_t t = a;
		a = b, b = t;
	}
	size_t i = hash_pair(a, b, p->hcap);
	while (p->ht[i].a != NONE) {
		if (p->ht[i].a == a && p->ht[i].b == b)
			return &p->ht[i];
		i = (i + 1) & (p->hcap - 1);
	}
	return &p->ht[i];
}

static int pair_room(dva_plan *p, size_t need, dva_err *e)
{
	if (2 * (p->hcount + need) < p->hcap)
		return 0;
	size_t cap = p->hcap;
	while (2 * (p->hcount + need) >= cap)
		cap *= 2;
	pslot *old = p->ht;
	size_t oc = p->hcap;
	p->ht = dva_xcalloc(cap, sizeof *p->ht, e);
	if (!p->ht) {
		p->ht = old;
		return -1;
	}
	p->hcap = cap;
	for (size_t i = 0; i < cap; i++)
		p->ht[i] = (pslot){NONE, NONE, NULL};
	for (size_t i = 0; i < oc; i++)
		if (old[i].a != NONE) {
			pslot *s = pair_slot(p, old[i].a, old[i].b);
			*s = old[i];
		}
	free(old);
	return 0;
}

/* Slots and rows for the candidate pairs pa[t], pb[t] (t < n, all new); an
 * FRF model's values from the table, a modal model's as items into it. */
static int pair_add(dva_plan *p, const size_t *pa, const size_t *pb, size_t n, item *it, dva_err *e)
{
	size_t nf = p->nf, ns = p->ns;
	if (pair_room(p, n, e))
		return -1;
	for (size_t t = 0; t < n; t++) {
		/* each row its own allocation: a flush frees them one by one */
		double complex *row = malloc(ns * nf * sizeof *row);
		if (!row)
			return dva_err_set(e, "out of memory (%zu node pairs)", n);
		size_t a = pa[t], b = pb[t];
		if (!p->m->frf && a > b)
			a = pb[t], b = pa[t];
		*pair_slot(p, a, b) = (pslot){a, b, row};
		p->hcount++;
		p->bytes += ns * nf * sizeof *row;
		if (p->m->frf) {
			for (size_t i = 0; i < nf; i++) {
				size_t k = dva_frf_line(p->m->frf, p->f[i]);
				point x = {1, &p->cand[a], 1.0}, y = {1, &p->cand[b], 1.0};
				if (frf_points(p->m, k, &x, &y, 1, &row[i], e))
					return -1;
			}
			continue;
		}
		it[t] = (item){p->phic + a * p->J,
		               p->phic + b * p->J,
		               resid2(p, p->cand[a], p->cand[b]),
		               row,
		               NULL,
		               1,
		               nf};
	}
	return 0;
}

/* Where the values of pair (a, b) in scenario sc are: a row and its stride
 * over the frequencies, or NULL: summed over the modes when needed. */
static const double complex *pair_row(const dva_plan *p, size_t sc, size_t a, size_t b,
                                      size_t *stride)
{
	*stride = 1;
	if (a == b)
		return hdiag_of(p, sc, a);
	if (p->hcc && a < p->nfix && b < p->nfix) {
		*stride = p->nfix;
		return p->hcc + (sc * p->nfix + a) * p->nf * p->nfix + b;
	}
	if (p->hcount) {
		pslot *s = pair_slot(p, a, b);
		if (s->a != NONE)
			return s->row + sc * p->nf;
	}
	return NULL;
}

static double complex pair_sum(const dva_plan *p, size_t sc, size_t i, size_t a, size_t b)
{
	const double *pa = p->phic + a * p->J, *pb = p->phic + b * p->J;
	double r = resid2(p, p->cand[a], p->cand[b]);
	double complex v = p->rg ? r * p->rg[i] : r;
	if (p->d) {
		const double complex *d = p->d + (sc * p->nf + i) * p->J;
		for (size_t j = 0; j < p->J; j++)
			v += pa[j] * pb[j] * d[j];
		return v;
	}
	/* a grown plan keeps no modal receptances: this pair's, here */
	double re = 0, ie = 0, w = p->w[i], w2 = w * w;
	const double *wj2 = p->wj2 + sc * p->J, *cj = p->cj + sc * p->J;
	const size_t *E = p->smode + p->soff[sc * p->nf + i],
	             nE = p->soff[sc * p->nf + i + 1] - p->soff[sc * p->nf + i];
	for (size_t j = 0, t = 0; j < p->J; j++) {
		if (t < nE && E[t] == j) {
			t++;
			continue;
		}
		double x = wj2[j] - w2, y = cj[j] * w, s = p->im[sc * p->J + j] / (x * x + y * y);
		re += pa[j] * pb[j] * x * s;
		ie -= pa[j] * pb[j] * y * s;
	}
	return v + CMPLX(re, ie);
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

/* A complex product written out: what C's operator computes for finite
 * operands (the same bits), without its check for NaN results and the call
 * behind it. */
static inline double complex cmul(double complex x, double complex y)
{
	double a = creal(x), b = cimag(x), c = creal(y), d = cimag(y);
	return CMPLX(a * c - b * d, a * d + b * c);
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
				double complex l = cmul(G[k * n + r], inv);
				if (l == 0)
					continue;
				for (size_t q = k + 1; q < n; q++)
					G[q * n + r] -= cmul(l, G[q * n + k]);
				for (size_t q = 0; q < nrhs; q++)
					X[q * n + r] -= cmul(l, X[q * n + k]);
			}
		}
		for (size_t q = 0; q < nrhs; q++)
			for (size_t k = n; k-- > 0;) {
				double complex v = X[q * n + k];
				for (size_t c = k + 1; c < n; c++)
					v -= cmul(G[c * n + k], X[q * n + c]);
				X[q * n + k] = cdiv(v, G[k * n + k]);
			}
		return 0;
	}
	lapack_int piv[DVA_PLAN_MAXABS + DVA_MAX_INPUTS + 1];
	lapack_int *ipiv = n <= sizeof piv / sizeof *piv ? piv : malloc(n * sizeof *ipiv);
	if (!ipiv)
		return -1;
	lapack_int info = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)nrhs,
	                                     (lapack_complex_double *)G, (lapack_int)n, ipiv,
	                                     (lapack_complex_double *)X, (lapack_int)n);
	if (ipiv != piv)
		free(ipiv);
	return info == 0 ? 0 : -1;
}

/* ---------- evaluation ---------- */

/* An acting absorber: its candidate and springs. */
typedef struct act {
	size_t cand;
	double m, k, c;
} act;

/* Per evaluation: where each absorber's rows are (n of them). */
typedef struct work {
	double complex *G, *X;
	const double complex **pr; /* n * n pair rows, NULL: summed */
	size_t *ps;                /* their strides */
	const double complex **hr; /* n: rows to the points (stride nS) */
	const double complex **hs; /* n: rows from the points */
} work;

/* The dynamic stiffness M_j (w_j^2 - w^2 + 2 i zeta_j w_j w) of mode j in scenario sc. */
static double complex mode_d(const dva_plan *p, size_t sc, size_t j, double w)
{
	double wj = p->wjs[sc * p->J + j];
	return p->mjs[sc * p->J + j] * CMPLX(wj * wj - w * w, 2 * p->mzeta[j] * wj * w);
}

static double complex pair_at(const dva_plan *p, const work *wk, size_t n, size_t sc, size_t i,
                              const act *a, size_t r, size_t q)
{
	const double complex *row = wk->pr[r * n + q];
	return row ? row[i * wk->ps[r * n + q]] : pair_sum(p, sc, i, a[r].cand, a[q].cand);
}

/* The response at frequency i from the coupled receptances Hc among the
 * points (nS x nS, rows response, columns source). ex: the explicit modes no
 * absorber touches (nx), whose terms Hc leaves out. *flag: 1 a bare undamped
 * resonance (H infinite), 2 inputs that do not move (transmissibility). */
static int finish(const dva_plan *p, size_t sc, size_t i, double complex *Hc, const size_t *ex,
                  size_t nx, double complex *H, int *flag)
{
	size_t nS = p->nS, nin = p->nin;
	double w = p->w[i];
	double complex out, ones[DVA_MAX_INPUTS];
	const double complex *cw = p->cw ? p->cw + i * nin : ones;
	if (!p->cw)
		for (size_t b = 0; b < nin; b++)
			ones[b] = 1.0;
	*flag = 0;
	if (!p->motion) {
		/* untouched explicit modes: their terms directly, or (d = 0) the limit */
		double complex so = 0, su = 0;
		for (size_t t = 0; t < nx; t++) {
			const double *ph = p->phis + ex[t] * nS;
			double complex dj = mode_d(p, sc, ex[t], w);
			if (dj != 0) {
				double complex g = cdiv(1.0, dj);
				for (size_t k = 0; k < nS; k++)
					for (size_t l = 1; l < nS; l++)
						Hc[k * nS + l] += ph[k] * ph[l] * g;
				continue;
			}
			for (size_t b = 0; b + 1 < nS; b++) {
				so += cw[b] * ph[0] * ph[1 + b];
				for (size_t q = 0; q + 1 < nS; q++)
					su += cw[b] * ph[1 + q] * ph[1 + b];
			}
		}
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
			if (huu == 0 && su == 0)
				*flag = 2;
			out = cdiv(hou, huu / (double)nin);
			break;
		}
		if (so != 0 || su != 0) {
			/* infinite, or for transmissibility the ratio of the infinite parts */
			if (p->kind == DVA_TRANSMISSIBILITY && su != 0)
				out = cdiv(so, su / (double)nin);
			else if (p->kind == DVA_TRANSMISSIBILITY || so != 0)
				out = CMPLX(INFINITY, 0), *flag = 1;
		}
	} else {
		/* prescribed motion c_b u at the inputs (c_b = 1: equal motion): forces
		 * F = Hc_II^-1 c u, output Hc_oI F; an untouched explicit mode that the
		 * inputs move joins as an unknown y = q_j: Phi_I^T F - d_j y = 0 */
		size_t use[64], nu = 0, *ux = nx > 64 ? malloc(nx * sizeof *ux) : use;
		if (!ux)
			return -1;
		for (size_t t = 0; t < nx; t++) {
			int moved = 0;
			for (size_t b = 0; b < nin && !moved; b++)
				moved = p->phis[ex[t] * nS + 1 + b] != 0;
			if (moved)
				ux[nu++] = ex[t];
		}
		size_t N = nin + nu;
		double complex As[DVA_MAX_INPUTS * DVA_MAX_INPUTS], Fs[DVA_MAX_INPUTS];
		double complex *A = nu ? calloc(N * N, sizeof *A) : As,
		               *F = nu ? calloc(N, sizeof *F) : Fs;
		int rc = -1;
		if (A && F) {
			for (size_t r = 0; r < nin; r++) {
				for (size_t q = 0; q < nin; q++)
					A[q * N + r] = Hc[(1 + r) * nS + 1 + q];
				F[r] = cw[r];
			}
			for (size_t t = 0; t < nu; t++) {
				for (size_t r = 0; r < nin; r++)
					A[(nin + t) * N + r] = A[r * N + nin + t] =
					    p->phis[ux[t] * nS + 1 + r];
				A[(nin + t) * N + nin + t] = -mode_d(p, sc, ux[t], w);
			}
			rc = solve(N, 1, A, F);
		}
		if (!rc) {
			out = 0;
			for (size_t q = 0; q < nin; q++)
				out += Hc[0 * nS + 1 + q] * F[q];
			for (size_t t = 0; t < nu; t++)
				out += p->phis[ux[t] * nS] * F[nin + t];
		}
		if (nu)
			free(A), free(F);
		if (ux != use)
			free(ux);
		if (rc)
			return -1;
		/* output displacement per unit input displacement, in the kind asked for */
		if (p->kind == DVA_MOBILITY)
			out *= I * w;
		else if (p->kind == DVA_ACCELERANCE)
			out *= -w * w;
		else if (p->kind == DVA_RELATIVE)
			out -= 1;
	}
	*H = out;
	return 0;
}

/* Frequency i, where modes are carried explicitly: those an absorber touches
 * join the absorbers' system (rows Phi_PE, -d_E), the others go to finish. */
static int respond_x(const dva_plan *p, const work *wk, size_t sc, size_t i, const act *a, size_t n,
                     double complex *H, int *flag)
{
	size_t nS = p->nS, nr = nS - 1, J = p->J, nf = p->nf;
	const size_t *E = p->smode + p->soff[sc * nf + i];
	size_t nE = p->soff[sc * nf + i + 1] - p->soff[sc * nf + i], nT = 0, nU = 0;
	double w = p->w[i];
	size_t *T = malloc(2 * nE * sizeof *T), *U = T + nE;
	double complex *Hc = malloc(nS * nS * sizeof *Hc);
	if (!T || !Hc) {
		free(T), free(Hc);
		return -1;
	}
	for (size_t t = 0; t < nE; t++) {
		int touched = 0;
		for (size_t r = 0; r < n && !touched; r++)
			touched = p->phic[a[r].cand * J + E[t]] != 0;
		if (touched)
			T[nT++] = E[t];
		else
			U[nU++] = E[t];
	}
	memcpy(Hc, p->hss + (sc * nf + i) * nS * nS, nS * nS * sizeof *Hc);
	size_t N = n + nT;
	int rc = 0;
	if (N) {
		double complex *G = calloc(N * N, sizeof *G), *X = calloc(N * nr, sizeof *X);
		rc = G && X ? 0 : -1;
		for (size_t r = 0; r < n && !rc; r++) {
			for (size_t q = 0; q < n; q++)
				G[q * N + r] = pair_at(p, wk, n, sc, i, a, r, q);
			G[r * N + r] += dva_absorber_coupling(a[r].m, a[r].k, a[r].c, w);
			for (size_t t = 0; t < nT; t++)
				G[(n + t) * N + r] = G[r * N + n + t] =
				    p->phic[a[r].cand * J + T[t]];
			for (size_t q = 0; q < nr; q++)
				X[q * N + r] = wk->hr[r][i * nS + 1 + q];
		}
		for (size_t t = 0; t < nT && !rc; t++) {
			G[(n + t) * N + n + t] = -mode_d(p, sc, T[t], w);
			for (size_t q = 0; q < nr; q++)
				X[q * N + n + t] = p->phis[T[t] * nS + 1 + q];
		}
		if (!rc)
			rc = solve(N, nr, G, X);
		for (size_t k = 0; k < nS && !rc; k++)
			for (size_t q = 0; q < nr; q++) {
				double complex v = Hc[k * nS + 1 + q];
				for (size_t r = 0; r < n; r++)
					v -= wk->hs[r][i * nS + k] * X[q * N + r];
				for (size_t t = 0; t < nT; t++)
					v -= p->phis[T[t] * nS + k] * X[q * N + n + t];
				Hc[k * nS + 1 + q] = v;
			}
		free(G), free(X);
	}
	if (!rc)
		rc = finish(p, sc, i, Hc, U, nU, H, flag);
	free(T), free(Hc);
	return rc;
}

/* The response in scenario sc of the n acting absorbers a into H; flags (or
 * NULL) as finish; *at the frequency that failed. */
static int respond(const dva_plan *p, size_t sc, const act *a, size_t n, work *wk,
                   double complex *H, int *flags, size_t *at)
{
	size_t nS = p->nS, nf = p->nf;
	double complex Hc[(1 + DVA_MAX_INPUTS) * (1 + DVA_MAX_INPUTS)];
	for (size_t r = 0; r < n; r++) {
		for (size_t q = 0; q < n; q++)
			wk->pr[r * n + q] =
			    pair_row(p, sc, a[r].cand, a[q].cand, &wk->ps[r * n + q]);
		wk->hr[r] = hcs_of(p, sc, a[r].cand, 0);
		wk->hs[r] = p->osc ? p->crow[a[r].cand] + p->osc : wk->hr[r];
	}
	for (size_t i = 0; i < nf; i++) {
		double w = p->w[i];
		int flag = 0;
		/* at 0 Hz an absorber exerts no force: the bare structure */
		size_t na = w > 0 ? n : 0;
		*at = i;
		if (p->soff[sc * nf + i + 1] > p->soff[sc * nf + i]) {
			if (respond_x(p, wk, sc, i, a, na, &H[i], &flag))
				return -1;
			if (flags)
				flags[i] = flag;
			continue;
		}
		const double complex *hss = p->hss + (sc * nf + i) * nS * nS;
		/* the columns we need: the force pattern (force) or every input (motion) */
		size_t c0 = 1, nr = nS - 1;
		for (size_t k = 0; k < nS * nS; k++)
			Hc[k] = hss[k];
		if (na > 0) {
			double complex *G = wk->G, *X = wk->X;
			for (size_t r = 0; r < na; r++) {
				for (size_t q = 0; q < na; q++)
					G[q * na + r] = pair_at(p, wk, na, sc, i, a, r, q);
				G[r * na + r] += dva_absorber_coupling(a[r].m, a[r].k, a[r].c, w);
				const double complex *hcs = wk->hr[r] + i * nS;
				for (size_t q = 0; q < nr; q++)
					X[q * na + r] = hcs[c0 + q];
			}
			if (solve(na, nr, G, X))
				return -1;
			/* Hc(k, c) = H(k, c) - sum_r H(k, P_r) X(r, c), for every row k */
			for (size_t r = 0; r < na; r++) {
				const double complex *hcs = wk->hs[r] + i * nS;
				for (size_t k = 0; k < nS; k++)
					for (size_t q = 0; q < nr; q++)
						Hc[k * nS + c0 + q] -= cmul(hcs[k], X[q * na + r]);
			}
		}
		if (finish(p, sc, i, Hc, NULL, 0, &H[i], &flag))
			return -1;
		if (flags)
			flags[i] = flag;
	}
	return 0;
}

int dva_plan_response(const dva_plan *p, size_t sc, const dva_absorber *ab, size_t na,
                      double complex *H)
{
	/* the acting absorbers, as candidate index and m, k, c */
	act a[DVA_PLAN_MAXABS];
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
	if (sc >= p->ns || p->hss_due)
		return -1;
	double complex G[DVA_PLAN_MAXABS * DVA_PLAN_MAXABS];
	double complex X[DVA_PLAN_MAXABS * (1 + DVA_MAX_INPUTS)];
	const double complex *pr[DVA_PLAN_MAXABS * DVA_PLAN_MAXABS], *hr[DVA_PLAN_MAXABS],
	    *hs[DVA_PLAN_MAXABS];
	size_t ps[DVA_PLAN_MAXABS * DVA_PLAN_MAXABS], at;
	work wk = {G, X, pr, ps, hr, hs};
	return respond(p, sc, a, n, &wk, H, NULL, &at);
}

void dva_plan_set_cache(dva_plan *p, size_t bytes)
{
	p->cache_max = bytes;
}

/* Makes the n distinct nodes candidates (those that are not yet) and caches
 * the rows of every pair among them: one batch of rows. */
static int plan_grow(dva_plan *p, const size_t *node, size_t n, dva_err *e)
{
	size_t *add = malloc(nz(n) * sizeof *add), *pa = malloc(nz(n * n) * sizeof *pa),
	       *pb = malloc(nz(n * n) * sizeof *pb);
	item *it = NULL;
	int rc = -1;
	if (!add || !pa || !pb) {
		dva_err_set(e, "out of memory");
		goto out;
	}
	for (int pass = 0; pass < 2; pass++) {
		size_t nadd = 0, npair = 0;
		for (size_t t = 0; t < n; t++)
			if (dva_plan_cand(p, node[t]) == NONE)
				add[nadd++] = node[t];
		for (size_t t = 0; t < n; t++)
			for (size_t u = 0; u < n; u++) {
				size_t ca = dva_plan_cand(p, node[t]),
				       cb = dva_plan_cand(p, node[u]), st;
				if (t != u && (p->m->frf || t < u) &&
				    (ca == NONE || cb == NONE || !pair_row(p, 0, ca, cb, &st)))
					npair++;
			}
		size_t bytes = (nadd * p->blk + npair * p->ns * p->nf) * sizeof(double complex);
		if (pass == 0 && p->bytes > 0 && p->bytes + bytes > p->cache_max) {
			plan_flush(p);
			continue;
		}
		size_t nS = p->nS, nss = p->hss_due ? nS * (nS + 1) / 2 : 0;
		if (!nadd && !npair && !nss) {
			rc = 0;
			break;
		}
		it = malloc(nz(nss + nadd * (nS + 1) + npair) * sizeof *it);
		if (!it) {
			dva_err_set(e, "out of memory");
			break;
		}
		size_t c0 = p->nc, ni = 0, J = p->J;
		/* the points among themselves, the first time */
		for (size_t a = 0; a < nS && nss; a++)
			for (size_t b = a; b < nS; b++)
				it[ni++] = (item){p->phisT + a * J,    p->phisT + b * J,
				                  p->rs[a * nS + b],   p->hss + a * nS + b,
				                  p->hss + b * nS + a, nS * nS,
				                  p->nf * nS * nS};
		if (nadd) {
			if (!cand_append(p, add, nadd, e))
				break;
			for (size_t c = c0; c < p->nc; c++)
				p->cidx[p->cand[c]] = c;
			p->bytes += nadd * p->blk * sizeof(double complex);
			if (p->m->frf) {
				if (frf_cands(p, c0, p->nc, 0, e))
					break;
			} else
				ni += (size_t)cand_items(p, c0, p->nc, it + ni);
		}
		size_t k = 0;
		for (size_t t = 0; t < n; t++)
			for (size_t u = 0; u < n; u++) {
				size_t ca = dva_plan_cand(p, node[t]),
				       cb = dva_plan_cand(p, node[u]), st;
				if (t != u && (p->m->frf || t < u) && !pair_row(p, 0, ca, cb, &st))
					pa[k] = ca, pb[k++] = cb;
			}
		if (pair_add(p, pa, pb, k, it + ni, e))
			break;
		if (!p->m->frf)
			ni += k;
		rc = rows_compute(p, it, ni, e);
		if (!rc)
			p->hss_due = 0;
		break;
	}
out:
	free(add), free(pa), free(pb), free(it);
	return rc;
}

int dva_plan_eval(dva_plan *p, const dva_absorber *ab, size_t na, double complex *H, dva_err *e)
{
	size_t n = 0, nd = 0;
	for (size_t q = 0; q < na; q++)
		if (ab[q].on) {
			if (dva_absorber_check(&ab[q], p->m, e))
				return -1;
			n++;
		}
	size_t *node = malloc((n ? n : 1) * sizeof *node);
	act *a = malloc((n ? n : 1) * sizeof *a);
	int *flags = malloc(p->nf * sizeof *flags);
	size_t nr = p->nS - 1;
	double complex *G = malloc(nz(n * n) * sizeof *G), *X = malloc(nz(n * nr) * sizeof *X);
	const double complex **pr = malloc(nz(n * n) * sizeof *pr),
	                     **hr = malloc((n ? n : 1) * sizeof *hr),
	                     **hs = malloc((n ? n : 1) * sizeof *hs);
	size_t *ps = malloc(nz(n * n) * sizeof *ps), at = 0;
	int rc = -1;
	if (!node || !a || !flags || !G || !X || !pr || !hr || !hs || !ps) {
		dva_err_set(e, "out of memory");
		goto out;
	}
	for (size_t q = 0; q < na; q++) {
		if (!ab[q].on)
			continue;
		size_t t = 0;
		while (t < nd && node[t] != ab[q].node)
			t++;
		if (t == nd)
			node[nd++] = ab[q].node;
	}
	if (plan_grow(p, node, nd, e))
		goto out;
	n = 0;
	for (size_t q = 0; q < na; q++)
		if (ab[q].on)
			a[n++] = (act){dva_plan_cand(p, ab[q].node), ab[q].m, ab[q].k, ab[q].c};
	work wk = {G, X, pr, ps, hr, hs};
	if (respond(p, 0, a, n, &wk, H, flags, &at)) {
		dva_err_set(e, "the coupled system is singular at %g Hz", p->f[at]);
		goto out;
	}
	rc = 0;
	for (size_t i = 0; i < p->nf && !rc; i++) {
		if (flags[i] == 1)
			H[i] = CMPLX(INFINITY, 0);
		else if (flags[i] == 2)
			rc = dva_err_set(e,
			                 "transmissibility undefined at %g Hz: the input nodes do "
			                 "not move",
			                 p->f[i]);
		else if (!isfinite(creal(H[i])) || !isfinite(cimag(H[i])))
			rc = dva_err_set(e, "response is not finite at %g Hz", p->f[i]);
	}
out:
	free(node), free(a), free(flags), free(G), free(X), free(pr), free(hr), free(hs), free(ps);
	return rc;
}

int dva_plan_eval_at(const dva_plan *p, const dva_absorber *a, size_t na, double f_hz,
                     double complex *H, dva_err *e)
{
	return dva_response_at(p->m, a, na, &p->x, DVA_SOLVER_FAST, f_hz, H, e);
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
