/* Internals shared by the universal-file readers (uff.c, uff58.c): the file
 * image, units of dataset 164, dataset headers and skipping, notes. */
#ifndef DVA_UFF_INT_H
#define DVA_UFF_INT_H

#include "uff-scan.h"
#include "uff.h"

typedef struct uff_file {
	const char *buf;
	size_t len;
	int mapped;
} uff_file;

/* Maps a file read-only (or reads it whole when it cannot be mapped). */
int uff_map(const char *path, uff_file *f, dva_err *e);
void uff_unmap(uff_file *f);

/* madvise(MADV_HUGEPAGE) over the 2 MB pages inside [p, p + n) */
void uff_huge_pages(void *p, size_t n);

int uff_grow(void **p, size_t *cap, size_t need, size_t size, dva_err *e);

/* Dataset 164: file unit = SI unit x factor, so SI = file value / factor. */
typedef struct uff_units {
	double length, force, temp, temp_offset;
	int given;
} uff_units;

void uff_units_init(uff_units *u);
/* Reads a 164 after its number line, through its closing -1. */
int uff_read_164(uff_cur *c, uff_units *u, dva_err *e);
/* Expects the closing -1 of a dataset (blank lines before it allowed). */
int uff_end(uff_cur *c, const char *ds, dva_err *e);
/* Parses the dataset number line; for a binary dataset (58b) bh gets byte
 * order, number format, ASCII line count and byte count. */
int uff_header(uff_cur *c, long *num, int *binary, long bh[4], dva_err *e);
int uff_skip_binary(uff_cur *c, long num, const long bh[4], dva_err *e);

#endif
