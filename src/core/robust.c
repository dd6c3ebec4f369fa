/* Scenarios of a design in service: corners, samples, the one-at-a-time
 * ends, and their evaluation on a design plan. See robust.h. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "robust.h"

dva_scenario dva_scenario_nominal(const dva_robust *r)
{
	dva_scenario s;
	memset(&s, 0, sizeof s);
	s.temp = r->temp_ref, s.sfac = 1, s.load = 0;
	return s;
}

int dva_robust_any(const dva_robust *r)
{
	return r->f_tol > 0 || r->zeta_tol > 0 || r->temp_on || r->struct_tol > 0 || r->mass_on;
}

/* The shared tolerances given: temperature, structure, load. */
static size_t shared_count(const dva_robust *r)
{
	return (size_t)(r->temp_on != 0) + (size_t)(r->struct_tol > 0) + (size_t)(r->mass_on != 0);
}

/* The shared ends of combination bits (bit 0 the first shared tolerance). */
static void shared_ends(const dva_robust *r, unsigned long bits, dva_scenario *s)
{
	int b = 0;
	if (r->temp_on)
		s->temp = (bits >> b++) & 1 ? r->temp_hi : r->temp_lo;
	if (r->struct_tol > 0)
		s->sfac = (bits >> b++) & 1 ? 1 + r->struct_tol : 1 - r->struct_tol;
	if (r->mass_on)
		s->load = (bits >> b++) & 1 ? 1 : 0;
}

size_t dva_robust_full_count(const dva_robust *r, size_t na)
{
	size_t d = shared_count(r) + na * ((size_t)(r->f_tol > 0) + (size_t)(r->zeta_tol > 0));
	if (d >= sizeof(size_t) * 8 - 2)
		return SIZE_MAX / 2;
	return (size_t)1 << d;
}

int dva_robust_corners(const dva_robust *r, size_t na, dva_scenario **out, size_t *ns, int *bounded,
                       dva_err *e)
{
	size_t cap = r->max_corners ? r->max_corners : DVA_ROBUST_CORNERS;
	size_t full = dva_robust_full_count(r, na), g = shared_count(r);
	int hf = r->f_tol > 0, hz = r->zeta_tol > 0;
	*out = NULL, *ns = 0, *bounded = 0;
	if (na > DVA_PLAN_MAXABS)
		return dva_err_set(e, "at most %d absorbers", DVA_PLAN_MAXABS);
	if (!dva_robust_any(r))
		return dva_err_set(e, "no tolerance is set (robust dva-f PCT, dva-zeta PCT, ...)");
	size_t n;
	if (full <= cap)
		n = full;
	else {
		*bounded = 1;
		n = (((size_t)1 << (hf + hz)) + (hf ? 2 * na : 0)) << g;
	}
	dva_scenario *s = dva_xcalloc(n + 1, sizeof *s, e);
	if (!s)
		return -1;
	s[0] = dva_scenario_nominal(r);
	size_t k = 1;
	if (!*bounded) {
		for (size_t c = 0; c < full; c++) {
			dva_scenario *q = &s[k++];
			*q = dva_scenario_nominal(r);
			size_t bits = c;
			for (size_t a = 0; a < na; a++) {
				if (hf)
					q->fdev[a] = bits & 1 ? r->f_tol : -r->f_tol, bits >>= 1;
				if (hz)
					q->zdev[a] = bits & 1 ? r->zeta_tol : -r->zeta_tol,
					bits >>= 1;
			}
			shared_ends(r, bits, q);
		}
	} else {
		for (unsigned long gb = 0; gb < (1ul << g); gb++) {
			/* common corners */
			for (int fs = 0; fs < (hf ? 2 : 1); fs++)
				for (int zs = 0; zs < (hz ? 2 : 1); zs++) {
					dva_scenario *q = &s[k++];
					*q = dva_scenario_nominal(r);
					for (size_t a = 0; a < na; a++) {
						q->fdev[a] = hf ? (fs ? r->f_tol : -r->f_tol) : 0;
						q->zdev[a] =
						    hz ? (zs ? r->zeta_tol : -r->zeta_tol) : 0;
					}
					shared_ends(r, gb, q);
				}
			/* one against the rest */
			if (hf)
				for (size_t one = 0; one < na; one++)
					for (int fs = 0; fs < 2; fs++) {
						dva_scenario *q = &s[k++];
						*q = dva_scenario_nominal(r);
						for (size_t a = 0; a < na; a++) {
							int up = a == one ? fs : !fs;
							q->fdev[a] = up ? r->f_tol : -r->f_tol;
							q->zdev[a] = -r->zeta_tol;
						}
						shared_ends(r, gb, q);
					}
		}
	}
	*out = s, *ns = k;
	return 0;
}

/* splitmix64: the same stream on every machine */
static uint64_t mix(uint64_t *x)
{
	uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

/* uniform on [-1, 1] */
static double unit(uint64_t *x)
{
	return 2.0 * ((double)(mix(x) >> 11) * 0x1.0p-53) - 1.0;
}

int dva_robust_samples(const dva_robust *r, size_t na, size_t n, unsigned long seed,
                       dva_scenario **out, dva_err *e)
{
	*out = NULL;
	if (na > DVA_PLAN_MAXABS)
		return dva_err_set(e, "at most %d absorbers", DVA_PLAN_MAXABS);
	dva_scenario *s = dva_xcalloc(n + 1, sizeof *s, e);
	if (!s)
		return -1;
	uint64_t x = (uint64_t)seed * 0x2545f4914f6cdd1dull + 1;
	s[0] = dva_scenario_nominal(r);
	for (size_t i = 1; i <= n; i++) {
		dva_scenario *q = &s[i];
		*q = dva_scenario_nominal(r);
		/* every value is drawn whether toleranced or not: a sample's values do
		 * not depend on which other tolerances are given */
		for (size_t a = 0; a < DVA_PLAN_MAXABS; a++) {
			double uf = unit(&x), uz = unit(&x);
			if (a < na)
				q->fdev[a] = r->f_tol * uf, q->zdev[a] = r->zeta_tol * uz;
		}
		double ut = unit(&x), us = unit(&x), ul = unit(&x);
		if (r->temp_on)
			q->temp = r->temp_lo + (r->temp_hi - r->temp_lo) * (ut + 1) / 2;
		if (r->struct_tol > 0)
			q->sfac = 1 + r->struct_tol * us;
		if (r->mass_on)
			q->load = (ul + 1) / 2;
	}
	*out = s;
	return 0;
}

/* The parameters one at a time: each absorber's f, each absorber's zeta,
 * temperature, structure, load. */
typedef struct param {
	int kind; /* 0 f, 1 zeta, 2 temperature, 3 structure, 4 load */
	size_t a;
} param;

static size_t params(const dva_robust *r, size_t na, param *p)
{
	size_t n = 0;
	if (r->f_tol > 0)
		for (size_t a = 0; a < na; a++)
			p[n++] = (param){0, a};
	if (r->zeta_tol > 0)
		for (size_t a = 0; a < na; a++)
			p[n++] = (param){1, a};
	if (r->temp_on)
		p[n++] = (param){2, 0};
	if (r->struct_tol > 0)
		p[n++] = (param){3, 0};
	if (r->mass_on)
		p[n++] = (param){4, 0};
	return n;
}

int dva_robust_ends(const dva_robust *r, size_t na, dva_scenario **out, size_t *np, dva_err *e)
{
	param p[2 * DVA_PLAN_MAXABS + 3];
	*out = NULL;
	if (na > DVA_PLAN_MAXABS)
		return dva_err_set(e, "at most %d absorbers", DVA_PLAN_MAXABS);
	*np = params(r, na, p);
	dva_scenario *s = dva_xcalloc(2 * *np + 1, sizeof *s, e);
	if (!s)
		return -1;
	for (size_t i = 0; i < *np; i++)
		for (int up = 0; up < 2; up++) {
			dva_scenario *q = &s[2 * i + (size_t)up];
			*q = dva_scenario_nominal(r);
			switch (p[i].kind) {
			case 0:
				q->fdev[p[i].a] = up ? r->f_tol : -r->f_tol;
				break;
			case 1:
				q->zdev[p[i].a] = up ? r->zeta_tol : -r->zeta_tol;
				break;
			case 2:
				q->temp = up ? r->temp_hi : r->temp_lo;
				break;
			case 3:
				q->sfac = up ? 1 + r->struct_tol : 1 - r->struct_tol;
				break;
			default:
				q->load = up ? 1 : 0;
			}
		}
	*out = s;
	return 0;
}

void dva_robust_param_name(const dva_robust *r, size_t na, const char *const *names, size_t i,
                           char *buf, size_t len)
{
	param p[2 * DVA_PLAN_MAXABS + 3];
	size_t n = params(r, na, p);
	if (i >= n) {
		snprintf(buf, len, "?");
		return;
	}
	static const char *const what[] = {"f", "zeta", "temperature", "structure", "load"};
	if (p[i].kind < 2)
		snprintf(buf, len, "%s %s", names[p[i].a], what[p[i].kind]);
	else
		snprintf(buf, len, "%s", what[p[i].kind]);
}

int dva_robust_variants(dva_scenario *sc, size_t ns, const dva_robust *r, const double *dmrel,
                        size_t nm, double **scale, double **mass_scale, size_t *nv, dva_err *e)
{
	(void)r;
	*scale = NULL, *mass_scale = NULL, *nv = 0;
	double *sf = dva_xcalloc(ns ? ns : 1, sizeof *sf, e),
	       *ld = dva_xcalloc(ns ? ns : 1, sizeof *ld, e);
	if (!sf || !ld) {
		free(sf), free(ld);
		return -1;
	}
	int loaded = 0;
	size_t n = 0;
	for (size_t i = 0; i < ns; i++) {
		double load = dmrel ? sc[i].load : 0;
		size_t v = 0;
		while (v < n && !(sf[v] == sc[i].sfac && ld[v] == load))
			v++;
		if (v == n)
			sf[n] = sc[i].sfac, ld[n] = load, n++;
		sc[i].variant = v;
		loaded |= load > 0;
	}
	if (loaded) {
		double *ms = dva_xcalloc(n * (nm ? nm : 1), sizeof *ms, e);
		if (!ms) {
			free(sf), free(ld);
			return -1;
		}
		for (size_t v = 0; v < n; v++)
			for (size_t j = 0; j < nm; j++)
				ms[v * nm + j] = 1 + ld[v] * dmrel[j];
		*mass_scale = ms;
	}
	free(ld);
	*scale = sf, *nv = n;
	return 0;
}

void dva_scenario_apply(const dva_scenario *s, const dva_robust *r, const dva_absorber *a, size_t n,
                        dva_absorber *out)
{
	double tf = 1 + r->temp_coef * (s->temp - r->temp_ref);
	for (size_t k = 0; k < n; k++) {
		double ff = k < DVA_PLAN_MAXABS ? (1 + s->fdev[k]) * tf : tf,
		       zf = k < DVA_PLAN_MAXABS ? 1 + s->zdev[k] : 1;
		out[k] = a[k];
		out[k].k = a[k].k * ff * ff;
		out[k].c = a[k].c * ff * zf;
	}
}

void dva_scenario_name(const dva_scenario *s, const dva_robust *r, size_t n,
                       const char *const *names, char *buf, size_t len)
{
	size_t l = 0;
	buf[0] = 0;
#define ADD(...)                                                                                   \
	do {                                                                                       \
		if (l < len)                                                                       \
			l += (size_t)snprintf(buf + l, len - l, __VA_ARGS__);                      \
	} while (0)
	for (size_t k = 0; k < n && k < DVA_PLAN_MAXABS; k++) {
		if (s->fdev[k] == 0 && s->zdev[k] == 0)
			continue;
		ADD("%s%s", l ? ", " : "", names[k]);
		if (s->fdev[k] != 0)
			ADD(" f %+.3g%%", 100 * s->fdev[k]);
		if (s->zdev[k] != 0)
			ADD(" zeta %+.3g%%", 100 * s->zdev[k]);
	}
	if (r->temp_on && s->temp != r->temp_ref)
		ADD("%stemperature %.4g C", l ? ", " : "", s->temp);
	if (s->sfac != 1)
		ADD("%sstructure x %.4g", l ? ", " : "", s->sfac);
	if (r->mass_on && s->load > 0)
		ADD("%sload %.3g%%", l ? ", " : "", 100 * s->load);
	if (!l)
		ADD("nominal");
#undef ADD
}

int dva_robust_values(const dva_plan *p, const dva_robust *r, const dva_scenario *sc, size_t ns,
                      const dva_absorber *a, size_t n, dva_objective obj, dva_ext_objective ext,
                      void *ext_data, double *val, dva_err *e)
{
	if (n > DVA_PLAN_MAXABS)
		return dva_err_set(e, "at most %d absorbers", DVA_PLAN_MAXABS);
	size_t nf = dva_plan_nf(p);
	double complex *H = dva_xcalloc(nf, sizeof *H, e);
	if (!H)
		return -1;
	dva_absorber d[DVA_PLAN_MAXABS];
	for (size_t i = 0; i < ns; i++) {
		dva_scenario_apply(&sc[i], r, a, n, d);
		if (sc[i].variant >= dva_plan_ns(p) ||
		    dva_plan_response(p, sc[i].variant, d, n, H)) {
			free(H);
			return dva_err_set(e, "the coupled system is singular in a scenario");
		}
		val[i] = obj == DVA_OBJ_COMFORT ? ext(ext_data, dva_plan_freqs(p), H, nf)
		                                : dva_objective_value(obj, H, nf, 0);
		if (!isfinite(val[i])) {
			free(H);
			return dva_err_set(e, "the objective failed in a scenario");
		}
	}
	free(H);
	return 0;
}

void dva_added_modal_mass(const dva_model *m, const size_t *nodes, size_t nn, double mass,
                          double *dmrel)
{
	for (size_t j = 0; j < m->nm; j++) {
		double v = 0;
		for (size_t i = 0; i < nn; i++) {
			double p = dva_model_phi(m, nodes[i], j);
			v += p * p;
		}
		dmrel[j] = nn ? mass / (double)nn * v / m->mass[j] : 0;
	}
}
