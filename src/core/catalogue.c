/* The catalogue's lookups. See catalogue.h. */
#include <math.h>

#include "catalogue.h"

long dva_catalogue_find(const dva_catalogue *c, int q, double x)
{
	for (size_t i = 0; i < c->n[q]; i++)
		if (c->v[q][i] == x)
			return (long)i;
	return -1;
}

size_t dva_catalogue_near(const dva_catalogue *c, int q, double x, size_t want, size_t *idx)
{
	size_t n = 0;
	unsigned char used[DVA_CAT_MAX] = {0};
	double lx = log(x);
	while (n < want && n < c->n[q]) {
		size_t best = (size_t)-1;
		double bd = INFINITY;
		for (size_t i = 0; i < c->n[q]; i++) {
			double d = fabs(log(c->v[q][i]) - lx);
			if (!used[i] && (best == (size_t)-1 || d < bd))
				best = i, bd = d;
		}
		used[best] = 1;
		idx[n++] = best;
	}
	return n;
}

void dva_catalogue_sort(dva_catalogue *c)
{
	for (int q = 0; q < 3; q++) {
		size_t n = c->n[q];
		for (size_t i = 1; i < n; i++)
			for (size_t k = i; k > 0 && c->v[q][k] < c->v[q][k - 1]; k--) {
				double t = c->v[q][k];
				long l = c->line[q][k];
				c->v[q][k] = c->v[q][k - 1], c->line[q][k] = c->line[q][k - 1];
				c->v[q][k - 1] = t, c->line[q][k - 1] = l;
			}
		size_t m = 0;
		for (size_t i = 0; i < n; i++)
			if (!m || c->v[q][i] != c->v[q][m - 1])
				c->v[q][m] = c->v[q][i], c->line[q][m] = c->line[q][i], m++;
		c->n[q] = m;
	}
}
