/* The steps the design commands share (cmd-design.c, cmd-sweep.c): the
 * frequency grid and its band, a plan over either, the absorbers a command
 * acts on, those that act unchanged, and the comfort objective. */
#ifndef DVA_DESIGN_H
#define DVA_DESIGN_H

#include "../core/guard.h"
#include "../core/optimize.h"
#include "../core/plan.h"
#include "../core/robust.h"
#include "args.h"
#include "comfort-session.h"

/* The session's grid (f, nf) and the part of it inside the band (fb, nb),
 * the session's band or the command's band LO HI. */
typedef struct dva_dgrid {
	dva_excitation x;
	double *f, *fb; /* whole grid, band part */
	size_t nf, nb;
	double lo, hi;
} dva_dgrid;

int dva_dgrid_get(dva_ctx *c, dva_dgrid *g);
void dva_dgrid_free(dva_dgrid *g);

/* A plan over the band (band != 0) or the whole grid's positive frequencies,
 * for the candidate nodes cand (nc) and the frequency scales sc (ns, NULL: one
 * scenario). NULL after failing the command. */
dva_plan *dva_design_plan(dva_ctx *c, const dva_dgrid *g, int band, const size_t *cand, size_t nc,
                          const double *sc, size_t ns);

/* The same with modal mass factors ms (ns * nm, plan.h: mass_scale; NULL: none). */
dva_plan *dva_design_plan_loaded(dva_ctx *c, const dva_dgrid *g, int band, const size_t *cand,
                                 size_t nc, const double *sc, const double *ms, size_t ns);

/* The scenarios of the session's tolerances (robust; robust.h) for na acting
 * absorbers, and a plan over their structures. */
typedef struct dva_design_rob {
	dva_plan *plan;
	dva_scenario *sc; /* ns: the nominal first, then the corners or the samples */
	size_t ns;
	int mean;    /* samples (1) or corners (0) */
	int bounded; /* corners: the bounded set, not all */
	size_t full; /* corners: how many all would be */
	size_t samples;
	unsigned long seed;
} dva_design_rob;
/* Corners (mean 0) or samples (mean 1) over the band (band != 0) or the whole
 * grid; the structures of extra (nextra, may be NULL) join the plan, their
 * variant fields set. Fails the command naming robust when no tolerance is
 * set. */
int dva_design_robust(dva_ctx *c, const dva_dgrid *g, int band, const size_t *cand, size_t nc,
                      size_t na, int mean, dva_scenario *extra, size_t nextra, dva_design_rob *r);
void dva_design_rob_free(dva_design_rob *r);
/* "worst of the nominal and all 16 corners", "mean of 64 samples, seed 1", ... */
void dva_design_rob_describe(const dva_session *s, const dva_design_rob *r, char *buf, size_t len);

/* The out-of-band rule of argument key (outside PCT | outside free): the
 * allowed rise outside the band over the bare structure's third-octave
 * envelope (harm.h), DVA_OUTSIDE_DEFAULT when not given, NaN for free. */
#define DVA_OUTSIDE_DEFAULT 0.05
int dva_design_outside(dva_ctx *c, const char *key, double *margin);
/* A guard (guard.h) for that rule over the grid outside g's band, for the
 * candidates and scenarios of the command's plan; NULL after failing the
 * command. */
dva_guard *dva_design_guard(dva_ctx *c, const dva_dgrid *g, double margin, const size_t *cand,
                            size_t nc, const double *sc, size_t ns);
/* The loaded signal's input acceleration PSD as weights at the positive
 * frequencies f (n) of a grid: the Welch PSD of the vertical input channel
 * (16 s Hann, as the comfort estimate), interpolated, times each
 * frequency's share of the grid (half the distance between its
 * neighbours); *gw malloc'd, *duration the signal's length (s). Fails
 * naming key without a signal at the input. */
int dva_design_signal_weights(dva_ctx *c, const char *key, const double *f, size_t n, double **gw,
                              double *duration);
/* The same for any session, failing with e. */
int dva_signal_weights(const dva_session *s, const double *f, size_t n, double **gw,
                       double *duration, dva_err *e);

/* "outside 30 .. 40 Hz: worst +3.7 % at 11.4 Hz against the bare (limit +5 %)"
 * and, when the design breaks the rule, what that means. */
void dva_design_report_outside(dva_ctx *c, const dva_dgrid *g, double margin,
                               const dva_opt_result *r);
/* The stroke and force the design uses of the session's limits (limit). */
void dva_design_report_limits(dva_ctx *c, const dva_opt_result *r);

/* The comfort estimate (comfort-session.h) a command holds while it runs. */
typedef struct dva_design_comfort {
	int have;
	dva_comfort_est est;
} dva_design_comfort;

/* Fails naming objective unless a signal is loaded at the input. */
int dva_design_comfort_init(dva_ctx *c, dva_design_comfort *k);
void dva_design_comfort_free(dva_design_comfort *k);
/* The index 6 a_ZP95^Wb for a design: tunings a and fixed absorbers fx
 * (NaN on failure). */
double dva_design_comfort_of(dva_session *s, const dva_tuning *a, size_t n, const dva_absorber *fx,
                             size_t nfx);

/* The cancel callback of the long computations: the session was interrupted. */
int dva_design_cancel(void *session);

/* Absorbers named by argument key ("all", absent or names); fills idx (n). */
int dva_design_pick(dva_ctx *c, const char *key, size_t *idx, size_t *n);
/* The active absorbers not in idx act as fixed ones: their nodes are appended
 * to the candidates when not there yet; at most room of them. */
int dva_design_fixed(dva_ctx *c, const size_t *idx, size_t n, size_t **cand, size_t *nc,
                     dva_absorber *fixed, size_t *nfixed, size_t room);
/* The objective argument (default peak). */
int dva_design_objective(dva_ctx *c, dva_objective *o);

#endif
