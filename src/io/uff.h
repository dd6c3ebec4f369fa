/* Universal files (UFF/UNV): one reader with a dataset dispatcher (15, 2411
 * nodes; 164 units; 55, 2414 mode shapes; 2412, 82 mesh; 58/58b functions),
 * the UNV writers (model: 2411 + 55; FRFs: 58) and the binary model save .dvam. */
#ifndef DVA_UFF_H
#define DVA_UFF_H

#include <complex.h>
#include <stddef.h>

#include "io.h"

/* Elements (2412) and trace lines (82), kept for drawing the mesh. Node
 * lists are concatenated in one array; element or trace line k uses
 * nodes[start[k] .. start[k+1]). In a trace line a label 0 lifts the pen. */
typedef struct dva_uff_drawing {
	size_t nel;
	int *el_type; /* FE descriptor id of 2412 (e.g. 91 thin shell triangle, 94 quad, 11 rod) */
	size_t *el_start; /* nel + 1 */
	long *el_nodes;
	size_t ntr;
	size_t *tr_start; /* ntr + 1 */
	long *tr_nodes;
	char (*tr_name)[81];
} dva_uff_drawing;

void dva_uff_drawing_free(dva_uff_drawing *m);

/* Reads a model from a universal file, path2 (may be NULL) a second file
 * (e.g. nodes in one, shapes in the other). o may be NULL (defaults). mesh
 * (may be NULL) receives the elements and trace lines, or NULL when the files
 * have none. Notes (skipped datasets, assumed masses) go to o->note. */
dva_model *dva_uff_load_model(const char *path, const char *path2, const dva_load_opts *o,
                              dva_uff_drawing **mesh, dva_err *e);
/* The same from memory (name is used in messages); buf2 may be NULL. */
dva_model *dva_uff_parse_model(const char *buf, size_t len, const char *name, const char *buf2,
                               size_t len2, const char *name2, const dva_load_opts *o,
                               dva_uff_drawing **mesh, dva_err *e);

/* One dataset 58: a function of time or frequency (record 6-12). */
typedef struct dva_uff_fn {
	int type; /* function type: 1 time response, 2 auto spectrum, 3 cross spectrum, 4 FRF, ...
	           */
	int ord_type;    /* 2 real single, 4 real double, 5 complex single, 6 complex double */
	size_t n;        /* data points */
	int even;        /* 1: x = xmin + k dx; 0: x[] given */
	double xmin, dx; /* abscissa, SI (s or Hz) */
	double *x;       /* n abscissa values when uneven, else NULL */
	double *y;       /* n real values, or 2n (re, im interleaved) when complex */
	int is_complex;
	long rnode, rdir, refnode, refdir; /* response and reference node and direction */
	long id;                           /* function identification number (record 6) */
	int xtype, ytype, dtype; /* specific data types of abscissa, ordinate, denominator */
	char id1[81];            /* ID line 1 (record 1), trimmed */
	long averages; /* a number of averages an ID line gives ("averaging-10", "20 avg"), 0 */
	char ylabel[21], yunits[21]; /* ordinate axis label and units label */
	long line;                   /* line of the dataset start, for messages */
} dva_uff_fn;

typedef struct dva_uff_fnset {
	size_t n;
	dva_uff_fn *fn;
} dva_uff_fnset;

/* Reads every dataset 58 (ASCII or 58b) of a buffer; the other datasets are
 * skipped (with a note through note, which may be NULL). Ordinates are
 * converted to SI by the units of dataset 164 and the exponents of records 8-10. */
int dva_uff_parse_functions(const char *buf, size_t len, const char *name, dva_uff_fnset *out,
                            void (*note)(void *, const char *), void *note_data, dva_err *e);
int dva_uff_load_functions(const char *path, dva_uff_fnset *out, void (*note)(void *, const char *),
                           void *note_data, dva_err *e);
void dva_uff_fnset_free(dva_uff_fnset *s);

/* The time series (function type 1, or 0 over a time abscissa) of a universal
 * file as a signal: o->columns picks channels by number (1-based among the
 * time series) or by name (ID line 1 or the ordinate label). */
dva_signal *dva_uff_load_signal(const char *path, const dva_signal_opts *o, dva_err *e);

/* Where a function of dataset 58 was measured (record 6): response and
 * reference node and direction (1 2 3 x y z, 4 5 6 their rotations, 0 none). */
typedef struct dva_uff_dof {
	long rnode;
	int rdir;
	long refnode;
	int refdir;
} dva_uff_dof;

/* Writes the bare and the coupled response (either may be NULL) as two
 * datasets 58 (complex double; even abscissa in Hz when the lines are a round
 * grid, else each line beside its value), function IDs 1 and 2. kind names
 * the response ("receptance", "mobility", "accelerance", "transmissibility")
 * and sets the ordinate data type and units; at (may be NULL: all 0) the
 * nodes and directions of record 6. Atomic. */
int dva_uff_write_frf(const char *path, const double *f, const double complex *bare,
                      const double complex *dva, size_t nf, const char *kind, const dva_uff_dof *at,
                      dva_err *e);

/* Binary model save: versioned, checksummed, native little-endian doubles.
 * Reading checks the magic, version, sizes and checksum before using a byte. */
int dva_dvam_write(const char *path, const dva_model *m, dva_err *e);
dva_model *dva_dvam_read(const char *path, dva_err *e);
dva_model *dva_dvam_parse(const void *buf, size_t len, const char *name, dva_err *e);

/* The entries of the format table (formats.def): "uff" (.unv .uff) and
 * "dvam". write prints to f; dva_write_atomic does the file. The UNV written
 * holds 164 (SI), 2411 nodes and one 55 normal mode per mode with the shape
 * in the model's DOF. */
dva_model *dva_uff_load(const char *path, const char *path2, const dva_load_opts *o, dva_err *e);
int dva_uff_sniff(const char *head, size_t n);
int dva_uff_write(FILE *f, const dva_model *m, dva_err *e);
dva_model *dva_dvam_load(const char *path, const char *path2, const dva_load_opts *o, dva_err *e);
int dva_dvam_fwrite(FILE *f, const dva_model *m, dva_err *e);
int dva_dvam_sniff(const char *head, size_t n);

#endif
