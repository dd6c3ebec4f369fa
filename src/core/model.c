/* The modal model: allocation, validation with a label index, lookups, and the
 * built-in models (a single degree of freedom and a simply supported
 * Kirchhoff plate). */
#include "model.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

dva_model *dva_model_new(size_t nn, size_t nm, dva_err *e)
{
	if (nn == 0)
		return dva_err_set(e, "a model needs at least one node"), NULL;
	if (nm > ((size_t)-1) / sizeof(double) / nn)
		return dva_err_set(e, "model too large (%zu nodes x %zu modes)", nn, nm), NULL;
	dva_model *m = dva_xcalloc(1, sizeof *m, e);
	if (!m)
		return NULL;
	m->nn = nn;
	m->nm = nm;
	m->dof = 'z';
	m->nodes = dva_xcalloc(nn, sizeof *m->nodes, e);
	m->freq = dva_xcalloc(nm, sizeof *m->freq, e);
	m->mass = dva_xcalloc(nm, sizeof *m->mass, e);
	m->zeta = dva_xcalloc(nm, sizeof *m->zeta, e);
	m->phi = dva_xcalloc(nn * nm, sizeof *m->phi, e);
	m->by_label = dva_xcalloc(nn, sizeof *m->by_label, e);
	if (!m->nodes || !m->freq || !m->mass || !m->zeta || !m->phi || !m->by_label) {
		dva_model_free(m);
		return NULL;
	}
	return m;
}

void dva_model_free(dva_model *m)
{
	if (!m)
		return;
	free(m->nodes);
	free(m->freq);
	free(m->mass);
	free(m->zeta);
	free(m->phi);
	free(m->by_label);
	free(m->resid_node);
	free(m->resid);
	dva_mesh_free(&m->mesh);
	dva_frf_free(m->frf);
	free(m);
}

dva_model *dva_model_copy(const dva_model *s, dva_err *e)
{
	dva_model *m = dva_model_new(s->nn, s->nm, e);
	if (!m)
		return NULL;
	memcpy(m->nodes, s->nodes, s->nn * sizeof *m->nodes);
	memcpy(m->freq, s->freq, s->nm * sizeof *m->freq);
	memcpy(m->mass, s->mass, s->nm * sizeof *m->mass);
	memcpy(m->zeta, s->zeta, s->nm * sizeof *m->zeta);
	memcpy(m->phi, s->phi, s->nn * s->nm * sizeof *m->phi);
	memcpy(m->by_label, s->by_label, s->nn * sizeof *m->by_label);
	m->dof = s->dof;
	m->mass_assumed = s->mass_assumed;
	m->resid_beta = s->resid_beta;
	memcpy(m->assumed, s->assumed, sizeof m->assumed);
	memcpy(m->source, s->source, sizeof m->source);
	if (s->nr) {
		m->resid_node = dva_xcalloc(s->nr, sizeof *m->resid_node, e);
		m->resid = dva_xcalloc(s->nr * s->nr, sizeof *m->resid, e);
		if (!m->resid_node || !m->resid) {
			dva_model_free(m);
			return NULL;
		}
		m->nr = s->nr;
		memcpy(m->resid_node, s->resid_node, s->nr * sizeof *m->resid_node);
		memcpy(m->resid, s->resid, s->nr * s->nr * sizeof *m->resid);
	}
	if (dva_mesh_copy(&m->mesh, &s->mesh, e)) {
		dva_model_free(m);
		return NULL;
	}
	if (s->frf && !(m->frf = dva_frf_copy(s->frf, e))) {
		dva_model_free(m);
		return NULL;
	}
	return m;
}

/* The label index is sorted with qsort, which needs the model through a
 * comparison without context: sort (label, index) pairs instead. */
typedef struct label_ix {
	long label;
	size_t ix;
} label_ix;

static int cmp_label_ix(const void *a, const void *b)
{
	const label_ix *x = a, *y = b;
	if (x->label != y->label)
		return x->label < y->label ? -1 : 1;
	return x->ix < y->ix ? -1 : x->ix > y->ix;
}

const char *dva_dof_name(char dof)
{
	switch (dof) {
	case 'x':
		return "x";
	case 'y':
		return "y";
	case 'z':
		return "z";
	case 'X':
		return "rx";
	case 'Y':
		return "ry";
	case 'Z':
		return "rz";
	}
	return "?";
}

int dva_dof_parse(const char *name, char *dof)
{
	static const char codes[] = "xyzXYZ";
	for (int k = 0; k < 6; k++)
		if (!strcmp(name, dva_dof_name(codes[k]))) {
			*dof = codes[k];
			return 0;
		}
	return -1;
}

int dva_model_finish(dva_model *m, dva_err *e)
{
	if (!m || m->nn == 0)
		return dva_err_set(e, "model has no nodes");
	if (m->nm == 0 && !m->frf)
		return dva_err_set(e, "model has no modes");
	if (m->frf && m->frf->np != m->nn)
		return dva_err_set(e, "FRF model: %zu points for %zu nodes", m->frf->np, m->nn);
	if (!m->dof || !strchr("xyzXYZ", m->dof))
		return dva_err_set(e, "model DOF must be x, y, z, rx, ry or rz (got '%c')",
		                   m->dof ? m->dof : '?');
	for (size_t j = 0; j < m->nm; j++) {
		if (!isfinite(m->freq[j]) || m->freq[j] < 0)
			return dva_err_set(
			    e,
			    "mode %zu: frequency must be a finite number >= 0 Hz (0: a "
			    "rigid-body mode; got %g)",
			    j + 1, m->freq[j]);
		if (!isfinite(m->mass[j]) || m->mass[j] <= 0)
			return dva_err_set(
			    e, "mode %zu: modal mass must be a finite number > 0 kg (got %g)",
			    j + 1, m->mass[j]);
		if (!isfinite(m->zeta[j]) || m->zeta[j] < 0)
			return dva_err_set(
			    e, "mode %zu: damping ratio must be a finite number >= 0 (got %g)",
			    j + 1, m->zeta[j]);
	}
	for (size_t i = 0; i < m->nn; i++) {
		const dva_node *n = &m->nodes[i];
		if (!isfinite(n->x) || !isfinite(n->y) || !isfinite(n->z))
			return dva_err_set(e, "node %ld: coordinates must be finite numbers",
			                   n->label);
		for (size_t j = 0; j < m->nm; j++)
			if (!isfinite(m->phi[i * m->nm + j]))
				return dva_err_set(e,
				                   "node %ld, mode %zu: shape value must be a "
				                   "finite number (got %g)",
				                   n->label, j + 1, m->phi[i * m->nm + j]);
	}
	label_ix *t = dva_xcalloc(m->nn, sizeof *t, e);
	if (!t)
		return -1;
	for (size_t i = 0; i < m->nn; i++) {
		t[i].label = m->nodes[i].label;
		t[i].ix = i;
	}
	qsort(t, m->nn, sizeof *t, cmp_label_ix);
	for (size_t i = 1; i < m->nn; i++)
		if (t[i].label == t[i - 1].label) {
			long lab = t[i].label;
			size_t a = t[i - 1].ix, b = t[i].ix;
			free(t);
			return dva_err_set(e, "duplicate node label %ld (nodes %zu and %zu)", lab,
			                   a + 1, b + 1);
		}
	for (size_t i = 0; i < m->nn; i++)
		m->by_label[i] = t[i].ix;
	free(t);
	if (m->nr) {
		if (!m->resid_node || !m->resid)
			return dva_err_set(
			    e, "residual flexibility: %zu nodes declared but no data", m->nr);
		for (size_t a = 0; a < m->nr; a++) {
			if (m->resid_node[a] >= m->nn)
				return dva_err_set(
				    e, "residual flexibility: node index %zu is outside the model",
				    m->resid_node[a]);
			for (size_t b = 0; b < a; b++)
				if (m->resid_node[a] == m->resid_node[b])
					return dva_err_set(
					    e, "residual flexibility: node %ld appears twice",
					    m->nodes[m->resid_node[a]].label);
		}
		for (size_t a = 0; a < m->nr; a++)
			for (size_t b = 0; b < m->nr; b++) {
				double v = m->resid[a * m->nr + b], w = m->resid[b * m->nr + a];
				if (!isfinite(v))
					return dva_err_set(
					    e, "residual flexibility: value %zu,%zu is not finite",
					    a + 1, b + 1);
				if (fabs(v - w) > 1e-9 * (fabs(v) + fabs(w)))
					return dva_err_set(e,
					                   "residual flexibility: matrix is not "
					                   "symmetric at %zu,%zu (%g vs %g)",
					                   a + 1, b + 1, v, w);
			}
	}
	return dva_mesh_check(&m->mesh, m->nn, e);
}

/* bsearch hands the comparison the key and one element of by_label; the key
 * carries the model so that the element (a node index) can be resolved. */
typedef struct label_key {
	long label;
	const dva_model *m;
} label_key;

static int cmp_key_node(const void *key, const void *elem)
{
	const label_key *k = key;
	long l = k->m->nodes[*(const size_t *)elem].label;
	return k->label < l ? -1 : k->label > l;
}

long dva_model_find(const dva_model *m, long label)
{
	label_key k = {label, m};
	const size_t *p = bsearch(&k, m->by_label, m->nn, sizeof *m->by_label, cmp_key_node);
	return p ? (long)*p : -1;
}

size_t dva_model_nearest(const dva_model *m, double x, double y, double z, int use_z)
{
	size_t best = 0;
	double bd = INFINITY;
	for (size_t i = 0; i < m->nn; i++) {
		double dx = m->nodes[i].x - x, dy = m->nodes[i].y - y,
		       dz = use_z ? m->nodes[i].z - z : 0;
		double d = dx * dx + dy * dy + dz * dz;
		if (d < bd) {
			bd = d;
			best = i;
		}
	}
	return best;
}

size_t dva_model_antinode(const dva_model *m, size_t j)
{
	size_t best = 0;
	double bv = -1;
	for (size_t i = 0; i < m->nn; i++) {
		double v = fabs(m->phi[i * m->nm + j]);
		if (v > bv) {
			bv = v;
			best = i;
		}
	}
	return best;
}

double dva_model_phimax(const dva_model *m, size_t j)
{
	return fabs(m->phi[dva_model_antinode(m, j) * m->nm + j]);
}

int dva_model_keep_modes(dva_model *m, const unsigned char *keep, dva_err *e)
{
	size_t nk = 0;
	for (size_t j = 0; j < m->nm; j++)
		nk += keep[j] != 0;
	if (nk == 0)
		return dva_err_set(e, "no modes left to keep");
	double *phi = dva_xcalloc(m->nn * nk, sizeof *phi, e);
	if (!phi)
		return -1;
	for (size_t i = 0; i < m->nn; i++)
		for (size_t j = 0, k = 0; j < m->nm; j++)
			if (keep[j])
				phi[i * nk + k++] = m->phi[i * m->nm + j];
	for (size_t j = 0, k = 0; j < m->nm; j++)
		if (keep[j]) {
			m->freq[k] = m->freq[j];
			m->mass[k] = m->mass[j];
			m->zeta[k] = m->zeta[j];
			k++;
		}
	free(m->phi);
	m->phi = phi;
	m->nm = nk;
	return 0;
}

int dva_model_fold_static(dva_model *m, const unsigned char *fold, const size_t *nodes, size_t n,
                          dva_err *e)
{
	for (size_t j = 0; j < m->nm; j++)
		if (fold[j] && m->freq[j] == 0)
			return dva_err_set(e,
			                   "mode %zu is a rigid-body mode (0 Hz): it has no static "
			                   "flexibility to fold; keep it in the model",
			                   j + 1);
	if (m->nr == 0) {
		if (n == 0)
			return dva_err_set(e, "no nodes for the residual");
		for (size_t a = 0; a < n; a++) {
			if (nodes[a] >= m->nn)
				return dva_err_set(
				    e, "residual: node index %zu is outside the model", nodes[a]);
			for (size_t b = 0; b < a; b++)
				if (nodes[a] == nodes[b])
					return dva_err_set(e, "residual: node %ld given twice",
					                   m->nodes[nodes[a]].label);
		}
		size_t *rn = dva_xcalloc(n, sizeof *rn, e);
		double *r = dva_xcalloc(n * n, sizeof *r, e);
		if (!rn || !r) {
			free(rn), free(r);
			return -1;
		}
		memcpy(rn, nodes, n * sizeof *rn);
		m->nr = n, m->resid_node = rn, m->resid = r;
	}
	for (size_t j = 0; j < m->nm; j++) {
		if (!fold[j])
			continue;
		double w = 2 * M_PI * m->freq[j], k = m->mass[j] * w * w;
		for (size_t a = 0; a < m->nr; a++)
			for (size_t b = 0; b < m->nr; b++)
				m->resid[a * m->nr + b] += dva_model_phi(m, m->resid_node[a], j) *
				                           dva_model_phi(m, m->resid_node[b], j) /
				                           k;
	}
	return 0;
}

dva_model *dva_model_sdof(double f_hz, double mass, double zeta, dva_err *e)
{
	if (!isfinite(f_hz) || f_hz <= 0)
		return dva_err_set(e, "freq must be a finite number > 0 Hz (got %g)", f_hz), NULL;
	if (!isfinite(mass) || mass <= 0)
		return dva_err_set(e, "mass must be a finite number > 0 kg (got %g)", mass), NULL;
	if (!isfinite(zeta) || zeta < 0)
		return dva_err_set(e, "zeta must be a finite number >= 0 (got %g)", zeta), NULL;
	dva_model *m = dva_model_new(1, 1, e);
	if (!m)
		return NULL;
	m->nodes[0].label = 1;
	m->freq[0] = f_hz;
	m->mass[0] = mass;
	m->zeta[0] = zeta;
	m->phi[0] = 1;
	snprintf(m->source, sizeof m->source, "sdof freq %g Hz mass %g kg zeta %g", f_hz, mass,
	         zeta);
	if (dva_model_finish(m, e)) {
		dva_model_free(m);
		return NULL;
	}
	return m;
}

dva_model *dva_model_sdof_support(double f_hz, double mass, double zeta, double msup, dva_err *e)
{
	if (!isfinite(msup) || msup <= 0)
		return dva_err_set(e, "support mass must be a finite number > 0 kg (got %g)", msup),
		       NULL;
	dva_model *s = dva_model_sdof(f_hz, mass, zeta, e);
	if (!s)
		return NULL;
	dva_model_free(s);
	dva_model *m = dva_model_new(2, 2, e);
	if (!m)
		return NULL;
	/* the two bodies free: a rigid mode and the elastic one, momentum-free */
	double r = mass / msup, g = sqrt(1 + r);
	m->nodes[0].label = 0;
	m->nodes[1].label = 1;
	m->freq[0] = 0;
	m->mass[0] = mass + msup;
	m->phi[0 * 2 + 0] = m->phi[1 * 2 + 0] = 1;
	m->freq[1] = f_hz * g;
	m->zeta[1] = zeta * g;
	m->mass[1] = mass * (1 + r);
	m->phi[0 * 2 + 1] = -r;
	m->phi[1 * 2 + 1] = 1;
	snprintf(m->source, sizeof m->source,
	         "sdof freq %g Hz mass %g kg zeta %g on a support of %g kg (node 0)", f_hz, mass,
	         zeta, msup);
	if (dva_model_finish(m, e)) {
		dva_model_free(m);
		return NULL;
	}
	return m;
}

size_t dva_model_nrigid(const dva_model *m)
{
	size_t n = 0;
	for (size_t j = 0; j < m->nm; j++)
		n += m->freq[j] == 0;
	return n;
}

/* sin(pi * k / n) with exact zeros on nodal lines: reduce k modulo 2n in
 * integers so that nodes on a nodal line get 0, not 1e-16. */
static double sin_pi_ratio(size_t k, size_t n)
{
	size_t r = k % (2 * n);
	if (r == 0 || r == n)
		return 0;
	if (r > n)
		return -sin_pi_ratio(r - n, n);
	if (2 * r > n)
		r = n - r; /* sin(pi - t) = sin t: keep the argument small for accuracy */
	return sin(M_PI * (double)r / (double)n);
}

typedef struct plate_mode {
	double w;
	size_t m, n;
} plate_mode;

static int cmp_plate_mode(const void *a, const void *b)
{
	const plate_mode *x = a, *y = b;
	if (x->w != y->w)
		return x->w < y->w ? -1 : 1;
	if (x->m != y->m)
		return x->m < y->m ? -1 : 1;
	return x->n < y->n ? -1 : x->n > y->n;
}

dva_model *dva_model_plate(const dva_plate_spec *s, dva_err *e)
{
	const struct {
		const char *name;
		double v;
	} pos[] = {{"lx", s->lx}, {"ly", s->ly}, {"thickness", s->h}, {"E", s->E}, {"rho", s->rho}};
	for (size_t i = 0; i < sizeof pos / sizeof pos[0]; i++)
		if (!isfinite(pos[i].v) || pos[i].v <= 0)
			return dva_err_set(e, "plate %s must be a finite number > 0 (got %g)",
			                   pos[i].name, pos[i].v),
			       NULL;
	if (!isfinite(s->nu) || s->nu <= -1 || s->nu >= 0.5)
		return dva_err_set(e, "plate nu must be in (-1, 0.5) (got %g)", s->nu), NULL;
	if (!isfinite(s->zeta) || s->zeta < 0)
		return dva_err_set(e, "plate zeta must be a finite number >= 0 (got %g)", s->zeta),
		       NULL;
	if (s->nx < 2 || s->ny < 2)
		return dva_err_set(e, "plate grid needs at least 2 x 2 nodes (got %zu x %zu)",
		                   s->nx, s->ny),
		       NULL;
	if (s->nx > 100000 || s->ny > 100000 || s->nx * s->ny > 10000000)
		return dva_err_set(e, "plate grid too large (%zu x %zu nodes)", s->nx, s->ny), NULL;
	if (!isfinite(s->fmax) || s->fmax < 0)
		return dva_err_set(e, "plate fmax must be a finite number >= 0 Hz (got %g)",
		                   s->fmax),
		       NULL;
	if (s->max_modes == 0 && s->fmax == 0)
		return dva_err_set(e, "plate needs a mode count or a maximum frequency"), NULL;
	if (s->max_modes > 100000)
		return dva_err_set(e, "plate mode count too large (%zu)", s->max_modes), NULL;

	double D = s->E * s->h * s->h * s->h / (12 * (1 - s->nu * s->nu));
	double c = M_PI * M_PI * sqrt(D / (s->rho * s->h)); /* w_mn = c (m^2/lx^2 + n^2/ly^2) */
	/* Index bounds: with fmax, m^2/lx^2 <= wmax/c; with a count, the first K
	 * modes have m, n <= K. */
	size_t mmax, nmax;
	double wcap = 0;
	if (s->fmax > 0) {
		double q = 2 * M_PI * s->fmax / c;
		double am = floor(s->lx * sqrt(q)), an = floor(s->ly * sqrt(q));
		if (am < 1 || an < 1)
			return dva_err_set(
			           e, "plate has no mode below %g Hz (the first is %g Hz)", s->fmax,
			           c * (1 / (s->lx * s->lx) + 1 / (s->ly * s->ly)) / (2 * M_PI)),
			       NULL;
		/* with a count K as well, the first K modes have m, n <= K */
		if (s->max_modes) {
			am = fmin(am, (double)s->max_modes);
			an = fmin(an, (double)s->max_modes);
		}
		if (am * an > 4e6)
			return dva_err_set(e, "plate has too many modes below %g Hz", s->fmax),
			       NULL;
		mmax = (size_t)am;
		nmax = (size_t)an;
	} else {
		/* the first K modes lie inside a rectangle of A x B >= K index pairs
		 * (A about sqrt(K lx / ly)), so below its corner's frequency: only the
		 * pairs up to it are listed, about 2 K of them rather than K^2 */
		size_t K = s->max_modes;
		double ra = ceil(sqrt((double)K * s->lx / s->ly));
		size_t A = ra < 1 ? 1 : ra > (double)K ? K : (size_t)ra;
		size_t B = (K + A - 1) / A;
		wcap = c * ((double)(A * A) / (s->lx * s->lx) + (double)(B * B) / (s->ly * s->ly));
		double q = wcap / c;
		double am = floor(s->lx * sqrt(q)) + 1, an = floor(s->ly * sqrt(q)) + 1;
		mmax = am < (double)K ? (size_t)am : K;
		nmax = an < (double)K ? (size_t)an : K;
	}
	plate_mode *pm = dva_xcalloc(mmax * nmax, sizeof *pm, e);
	if (!pm)
		return NULL;
	size_t np = 0;
	double wmax = 2 * M_PI * s->fmax;
	for (size_t a = 1; a <= mmax; a++)
		for (size_t b = 1; b <= nmax; b++) {
			double w = c * ((double)(a * a) / (s->lx * s->lx) +
			                (double)(b * b) / (s->ly * s->ly));
			if ((s->fmax > 0 && w > wmax) || (wcap > 0 && w > wcap))
				continue;
			pm[np++] = (plate_mode){w, a, b};
		}
	qsort(pm, np, sizeof *pm, cmp_plate_mode);
	size_t nm = np;
	if (s->max_modes && nm > s->max_modes)
		nm = s->max_modes;
	if ((double)(s->nx * s->ny) * (double)nm > DVA_PLATE_MAXVALS) {
		dva_err_set(e,
		            "plate: %zu x %zu nodes x %zu modes is more than %.0f shape values; "
		            "fewer nodes or modes",
		            s->nx, s->ny, nm, DVA_PLATE_MAXVALS);
		free(pm);
		return NULL;
	}
	dva_model *m = dva_model_new(s->nx * s->ny, nm, e);
	if (!m) {
		free(pm);
		return NULL;
	}
	double M = s->rho * s->h * s->lx * s->ly / 4;
	for (size_t j = 0; j < nm; j++) {
		m->freq[j] = pm[j].w / (2 * M_PI);
		m->mass[j] = M;
		m->zeta[j] = s->zeta;
	}
	for (size_t iy = 0; iy < s->ny; iy++)
		for (size_t ix = 0; ix < s->nx; ix++) {
			size_t i = iy * s->nx + ix;
			m->nodes[i].label = (long)i + 1;
			m->nodes[i].x = s->lx * (double)ix / (double)(s->nx - 1);
			m->nodes[i].y = s->ly * (double)iy / (double)(s->ny - 1);
			for (size_t j = 0; j < nm; j++)
				m->phi[i * nm + j] = sin_pi_ratio(pm[j].m * ix, s->nx - 1) *
				                     sin_pi_ratio(pm[j].n * iy, s->ny - 1);
		}
	snprintf(m->source, sizeof m->source,
	         "plate %g x %g m, h %g m, E %g Pa, nu %g, rho %g kg/m^3, zeta %g, %zu x %zu "
	         "nodes, %zu modes",
	         s->lx, s->ly, s->h, s->E, s->nu, s->rho, s->zeta, s->nx, s->ny, nm);
	if (dva_mesh_grid(&m->mesh, s->nx, s->ny, e) || dva_model_finish(m, e)) {
		free(pm);
		dva_model_free(m);
		return NULL;
	}
	if (s->support_mass > 0) {
		double *L = malloc(nm * sizeof *L);
		dva_model *sm = NULL;
		if (!L)
			dva_err_set(e, "out of memory");
		else {
			for (size_t j = 0; j < nm; j++)
				L[j] = dva_plate_participation(s, pm[j].m, pm[j].n);
			sm = dva_model_on_support(m, L, s->rho * s->h * s->lx * s->ly,
			                          s->support_mass, e);
		}
		free(L);
		dva_model_free(m);
		m = sm;
	}
	free(pm);
	return m;
}

double dva_plate_participation(const dva_plate_spec *s, size_t m, size_t n)
{
	/* rho h int sin(m pi x / lx) sin(n pi y / ly) dx dy: nonzero for odd m, n */
	if (m % 2 == 0 || n % 2 == 0)
		return 0;
	return s->rho * s->h * s->lx * s->ly * 4 / ((double)(m * n) * M_PI * M_PI);
}

dva_model *dva_model_on_support(const dva_model *fx, const double *L, double mtot, double msup,
                                dva_err *e)
{
	if (!(msup > 0) || !isfinite(msup))
		return dva_err_set(e, "support mass must be a finite number > 0 kg (got %g)", msup),
		       NULL;
	if (fx->nr)
		return dva_err_set(e,
		                   "a model with residual flexibility cannot be put on a support"),
		       NULL;
	size_t J = fx->nm, n = J + 1, nn = fx->nn;
	double *A = calloc(n * n, sizeof *A), *B = calloc(n * n, sizeof *B),
	       *lam = calloc(n, sizeof *lam);
	dva_model *m = NULL;
	if (!A || !B || !lam) {
		dva_err_set(e, "out of memory");
		goto out;
	}
	/* coordinates (q_1 .. q_J, y): K = diag(M_j w_j^2) + 0, M = [diag M_j, L; L', mtot + msup]
	 */
	for (size_t j = 0; j < J; j++) {
		double w = 2 * M_PI * fx->freq[j];
		A[j * n + j] = fx->mass[j] * w * w;
		B[j * n + j] = fx->mass[j];
		B[j * n + J] = B[J * n + j] = L[j];
	}
	B[J * n + J] = mtot + msup;
	if (LAPACKE_dsygv(LAPACK_ROW_MAJOR, 1, 'V', 'U', (lapack_int)n, A, (lapack_int)n, B,
	                  (lapack_int)n, lam)) {
		dva_err_set(e,
		            "support: the mass matrix is not positive definite (support mass too "
		            "small against the participation?)");
		goto out;
	}
	m = dva_model_new(nn + 1, n, e);
	if (!m)
		goto out;
	long lmax = fx->nodes[0].label;
	for (size_t i = 0; i < nn; i++) {
		m->nodes[i] = fx->nodes[i];
		if (fx->nodes[i].label > lmax)
			lmax = fx->nodes[i].label;
	}
	m->nodes[nn].label = dva_model_find(fx, 0) < 0 ? 0 : lmax + 1;
	double top = lam[n - 1];
	for (size_t k = 0; k < n; k++) {
		/* eigenvectors in the columns of A, M-normalised: modal mass 1 */
		double w = lam[k] > 1e-12 * top ? sqrt(lam[k]) : 0, c = 0;
		for (size_t j = 0; j < J; j++) {
			double v = A[j * n + k];
			c += v * v * 2 * fx->zeta[j] * (2 * M_PI * fx->freq[j]) * fx->mass[j];
		}
		m->freq[k] = w / (2 * M_PI);
		m->mass[k] = 1;
		/* the diagonal of the damping in the new modes (its coupling is of the
		 * order of the structure's mass over the support's) */
		m->zeta[k] = w > 0 ? c / (2 * w) : 0;
		double y = A[J * n + k];
		for (size_t i = 0; i < nn; i++) {
			double u = y;
			for (size_t j = 0; j < J; j++)
				u += dva_model_phi(fx, i, j) * A[j * n + k];
			m->phi[i * n + k] = u;
		}
		m->phi[nn * n + k] = y;
	}
	m->dof = fx->dof;
	/* the support is a new last node: the structure's indices stay */
	if (dva_mesh_copy(&m->mesh, &fx->mesh, e)) {
		dva_model_free(m);
		m = NULL;
		goto out;
	}
	snprintf(m->source, sizeof m->source, "%.400s, on a support of %g kg (node %ld)",
	         fx->source, msup, m->nodes[nn].label);
	if (dva_model_finish(m, e)) {
		dva_model_free(m);
		m = NULL;
	}
out:
	free(A);
	free(B);
	free(lam);
	return m;
}
