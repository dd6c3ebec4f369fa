/* A catalogue of parts an absorber can be built from: the masses, springs
 * and (optionally) dampers the user can buy, each a list of discrete values
 * combined freely (catalogue FILE.csv reads it: src/io/catalogue.c). With a
 * catalogue, optimize returns absorbers whose m, k (and c when the
 * catalogue lists dampers) are among them. */
#ifndef DVA_CATALOGUE_H
#define DVA_CATALOGUE_H

#include <stddef.h>

#define DVA_CAT_MAX 256 /* values per quantity */

enum { DVA_CAT_M, DVA_CAT_K, DVA_CAT_C };

typedef struct dva_catalogue {
	size_t n[3];               /* values of m (kg), k (N/m), c (N s/m); n[DVA_CAT_C] 0: none */
	double v[3][DVA_CAT_MAX];  /* ascending */
	long line[3][DVA_CAT_MAX]; /* the file line of each value */
	char path[512];            /* the file, "" when none */
} dva_catalogue;

/* The index of value x among quantity q's values (exactly equal), or -1. */
long dva_catalogue_find(const dva_catalogue *c, int q, double x);

/* The up to want values of quantity q nearest x on a log scale, nearest
 * first, into idx; returns how many. */
size_t dva_catalogue_near(const dva_catalogue *c, int q, double x, size_t want, size_t *idx);

/* Sorts each quantity's values ascending (with their lines) and drops
 * repeated values (the first line kept). */
void dva_catalogue_sort(dva_catalogue *c);

#endif
