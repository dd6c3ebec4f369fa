/* Sampled signals: one or more axes of acceleration (m/s^2) at a common rate. */
#ifndef DVA_SIGNAL_H
#define DVA_SIGNAL_H

#include <stddef.h>

#include "err.h"

#define DVA_MAX_AXES 8

typedef struct dva_signal {
	size_t n; /* samples per axis */
	size_t naxes;
	double rate;                 /* Hz */
	double *data;                /* naxes * n, axis-major: data[a * n + i] */
	char axis[DVA_MAX_AXES];     /* 'x', 'y' or 'z' per axis */
	char name[DVA_MAX_AXES][64]; /* column or channel name */
	int at_output;               /* 0: measured at the input nodes, 1: at the output */
	int at_inputs; /* with at_output 0: one floor channel per input node, in order */
	char source[512];
	int refs;       /* owners in the session layer; the core ignores it */
	char cmd[1024]; /* the command that made it, for save session ("" when unknown) */
} dva_signal;

dva_signal *dva_signal_new(size_t n, size_t naxes, double rate, dva_err *e);
void dva_signal_free(dva_signal *s);

#endif
