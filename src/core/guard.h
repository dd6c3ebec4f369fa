/* The constraints a design has to keep, for the optimiser and the retuning
 * sweeps, which handle them feasibility first (a design that breaks one never
 * beats one that keeps them all; see optimize.h):
 *  - outside the band, the response stays at or below (1 + margin) times the
 *    bare structure's third-octave envelope (harm.h), in every scenario of
 *    the plan (each against its own bare response);
 *  - each absorber's stroke (the amplitude of its mass's motion relative to
 *    its node) and spring force (k times the stroke) stay within limits at
 *    every grid frequency, per unit input (1 N at each input node, or 1 m/s^2
 *    of input acceleration for motion input), as dva list shows them.
 * A guard holds a design plan over the grid frequencies outside the band
 * and the limit at each, and for the limits one plan per candidate with that
 * node as output (its receptance, over the whole grid); immutable once
 * built, so threads may share it. */
#ifndef DVA_GUARD_H
#define DVA_GUARD_H

#include <complex.h>
#include <stddef.h>

#include "harm.h"
#include "plan.h"

typedef struct dva_guard dva_guard;

typedef struct dva_guard_spec {
	const dva_model *model;
	const dva_excitation *x;
	const double *f_hz; /* the whole grid, ascending */
	size_t nf;
	double lo, hi;     /* the band, Hz */
	double margin;     /* allowed rise outside the band, a fraction (0.05: 5 %); NaN: no rule */
	double stroke_max; /* m per unit input; 0: no limit */
	double force_max;  /* N per unit input; 0: no limit */
	const size_t *cand; /* the candidates of the optimiser's plan, in its order */
	size_t nc;
	const double *scale; /* scenarios as in plan.h (NULL: {1}) */
	size_t ns;
	/* the limits under a signal instead of per unit input: gw[i] is the input
	 * acceleration's one-sided PSD ((m/s^2)^2/Hz) times the width (Hz) of the
	 * i-th positive grid frequency (NULL: per unit input); duration (s) for
	 * the peak estimate; rms 1 limits the rms, 0 the peak estimate
	 * (dva_spectral_response) */
	const double *gw;
	double duration;
	int rms;
} dva_guard_spec;

/* The stroke of an absorber (m, k, c) under a random input acceleration:
 * T (n) is its node's displacement over the input's (transmissibility) at
 * f (Hz), gw the PSD weights as in dva_guard_spec. The relative motion per
 * input acceleration is |T| m / |k - w^2 m + i w c|; its rms sqrt(m0) with
 * m0 = sum of its square times gw, and the expected largest peak over
 * duration s (Davenport, a stationary Gaussian process): rms (sqrt(2 ln
 * (nu T)) + 0.5772 / sqrt(2 ln (nu T))), nu = sqrt(m2 / m0) / (2 pi) the
 * mean up-crossing rate (m2 with w^2), the factor at least 1. */
void dva_spectral_stroke(const double *f, const double *gw, size_t n, const double complex *T,
                         double m, double k, double c, double duration, double *rms, double *peak);

/* NULL with e set on failure. A band that leaves no grid frequency outside
 * gives a guard that every design keeps. */
dva_guard *dva_guard_new(const dva_guard_spec *s, dva_err *e);
void dva_guard_free(dva_guard *g);

/* Complex values of scratch a violation needs (per thread). */
size_t dva_guard_work(const dva_guard *g);
double dva_guard_margin(const dva_guard *g);

/* What a design uses of the constraints. */
typedef struct dva_guard_use {
	dva_harm outside;     /* the worst change outside the band against the bare
	                         envelope (the margin not counted) and where */
	double stroke, force; /* the largest over the absorbers and the grid, per unit input
	                         (under a signal: the largest rms or peak estimate; the
	                         frequencies NaN) */
	double stroke_hz, force_hz;
	size_t stroke_abs, force_abs; /* which absorber (index into the design) */
} dva_guard_use;

/* The violation of a design of plan candidates (dva_absorber, plan.h): the
 * largest relative excess over the limits (|H| / limit - 1, stroke / limit
 * - 1, force / limit - 1), 0 when it keeps them all, HUGE_VAL when the
 * coupled system is singular. u (may be NULL) gets what it uses, over the
 * scenarios. */
double dva_guard_violation(const dva_guard *g, const dva_absorber *d, size_t n,
                           double complex *work, dva_guard_use *u);

#endif
