/* Readers and writers of model and signal files. Each reader fills core
 * structs and reports errors as "FILE:LINE: what was expected"; on error
 * nothing is returned (the caller's previous model stays). */
#ifndef DVA_IO_H
#define DVA_IO_H

#include <stdio.h>

#include "../core/catalogue.h"
#include "../core/err.h"
#include "../core/model.h"
#include "../core/signal.h"

/* Default rigid-body threshold of the readers, Hz (load model ... rigid HZ). */
#define DVA_RIGID_HZ 0.01

typedef struct dva_load_opts {
	const char *format; /* NULL: from the file name or its contents */
	char dof;           /* 'z' (default), 'x', 'y' */
	int dof_given;      /* the user chose dof (a file holding one DOF must then match) */
	double length_unit; /* factor to metres for coordinates when the file has none (1, or 1e-3
	                       for mm) */
	double mass_unit;   /* factor to kg for the modal masses of solver files (1, or 1e3 for
	                       mm-tonne-s models) */
	long mode_lo,
	    mode_hi;       /* 1-based inclusive mode range, 0: all (the k-th mode in the file) */
	double rigid_hz;   /* modes with |f| below this (Hz) are rigid-body modes, kept at 0 Hz;
	                      a negative frequency (eigenvalue) beyond it is an error */
	const long *nodes; /* node subset by label (nnodes of them), NULL: all nodes */
	size_t nnodes;
	/* static load cases of a residual-flexibility file: the label of the
	 * node that carries the unit load in each case, in order (frd, pch) */
	const long *load_nodes;
	size_t nload_nodes;
	/* notes and warnings that do not stop the load (may be NULL); called
	 * with progress_data */
	void (*warn)(void *data, const char *msg);
	/* progress on long loads, frac in [0,1]; may be NULL */
	void (*progress)(void *data, double frac);
	void *progress_data;
	volatile int *cancel; /* non-zero: stop (may be NULL) */
	/* measured FRFs: the averages behind each FRF estimate (load frf ...
	 * averages N), for the random error a coherence implies; 0: from the
	 * file's ID lines when they say it */
	long averages;
} dva_load_opts;

void dva_load_opts_init(dva_load_opts *o);

/* Loads a model; path2 (may be NULL) is a second file holding the shapes
 * when nodes and shapes come separately. */
dva_model *dva_io_load_model(const char *path, const char *path2, const dva_load_opts *o,
                             dva_err *e);
/* Writes a model; format NULL: from the file extension. Atomic (temp + rename). */
int dva_io_export_model(const dva_model *m, const char *path, const char *format, dva_err *e);

/* The format a file would be read as ("dva", "csv", "frd", "pch", "uff",
 * "dvam"), from o->format, the extension or the first bytes; NULL (and e
 * filled) when none fits. */
const char *dva_io_model_format(const char *path, const dva_load_opts *o, dva_err *e);

/* Residual flexibility. Reads a static flexibility matrix G (m/N) over a few
 * node labels — a CSV matrix (header "label,L1,L2,...", one row per label),
 * a dva model file's residual section, or a CalculiX .frd of static load
 * cases with unit loads at o->load_nodes — subtracts the retained modes'
 * static part sum_j phi_j(a) phi_j(b) / (M_j w_j^2) and returns a copy of m
 * carrying the remainder in nr / resid_node / resid. NULL on error (m is
 * untouched). */
dva_model *dva_io_load_residual(const dva_model *m, const char *path, const dva_load_opts *o,
                                dva_err *e);
/* The same from a matrix already in memory: labels[n], G row-major n x n. */
dva_model *dva_model_with_flexibility(const dva_model *m, const long *labels, size_t n,
                                      const double *G, const char *what, dva_err *e);

/* Measured FRFs as a model without modes (model.h frf, frf.h): universal-file
 * datasets 58 of function type 4, or a CSV table (freq_hz, then
 * H<out>_<in>_re/_im or _mag/_deg/_rad columns), by o->format ("uff", "csv")
 * or the extension. as: the kind of the ordinates (DVA_RECEPTANCE,
 * DVA_MOBILITY, DVA_ACCELERANCE; response.h), or -1: from the file's
 * ordinate type (UFF) or receptance (CSV). Ordinates become receptances in
 * m/N; lines at 0 Hz are left out; o->dof (with dof_given) picks the
 * direction of a UFF file; id (not 0) keeps the datasets 58 of that function
 * ID only. Notes go through o->warn. */
dva_model *dva_io_load_frf(const char *path, const dva_load_opts *o, int as, long id, dva_err *e);

typedef struct dva_signal_opts {
	const char *format;                /* NULL: from the file name or its contents */
	const char *columns[DVA_MAX_AXES]; /* column numbers (from 1) or header names;
	                                      NULL-terminated; none: all */
	double rate;                       /* Hz, 0: from a time column or the file */
	char
	    axis[DVA_MAX_AXES]; /* axis per selected column, 0: z for one column, x y z for three */
	int at_output;
} dva_signal_opts;

void dva_signal_opts_init(dva_signal_opts *o);
/* catalogue FILE.csv (src/io/catalogue.c): the masses, springs and dampers
 * an absorber can be built from; out is changed only on success. */
int dva_io_load_catalogue(const char *path, dva_catalogue *out, dva_err *e);

dva_signal *dva_io_load_signal(const char *path, const dva_signal_opts *o, dva_err *e);

/* The offset of the first byte of s[0..n) that is not well-formed UTF-8, n
 * when all is. */
size_t dva_utf8_bad(const unsigned char *s, size_t n);

/* A directory where a file is expected (a model, a signal, a script) is an
 * error naming it; -1 with e filled, 0 otherwise (a missing file is left to
 * the open that follows, for its own message). */
int dva_refuse_dir(const char *path, dva_err *e);

/* Writes data to path through a temporary file in the same directory, fsync,
 * a rename and an fsync of the directory, so a failed write never leaves a
 * half-written user file. What is not a regular file is never replaced: a
 * device, FIFO or socket (/dev/stdout, a named pipe) and a file with other
 * hard links are written in place; a symbolic link is followed (the file it
 * points at is replaced, the link stays); a link to nothing, a directory and
 * an empty name are refused. */
typedef int (*dva_write_fn)(FILE *f, const void *data, dva_err *e);
int dva_write_atomic(const char *path, dva_write_fn fn, const void *data, dva_err *e);
/* The same for a text held in memory (a plot, a saved session). */
int dva_write_text(const char *path, const char *text, dva_err *e);
/* Gives fd (a temporary file made by mkstemp, to be renamed to path) the
 * mode of the file at path, or the one a plain fopen would give a new file. */
void dva_file_mode_for(int fd, const char *path);
/* Where a write to path goes: *real (malloc'd) is the file to replace, or to
 * write in place when *direct is set (see dva_write_atomic). */
int dva_out_target(const char *path, char **real, int *direct, dva_err *e);
/* The temporary beside path that will be renamed to it (malloc'd into *tmp,
 * a mkstemp template); dva_tmp_sweep removes the ones of path left by a dva
 * that is no longer running. */
int dva_tmp_name(const char *path, char **tmp, dva_err *e);
void dva_tmp_sweep(const char *path);
/* fsync of the directory holding path, after a rename into it. */
int dva_fsync_dir_of(const char *path);

#endif
