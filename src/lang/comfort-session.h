/* Comfort of the current design from the loaded signal: the signal's
 * channels by axis and place, the prediction through the model (bare and with
 * absorbers), and the two entry points other commands use:
 *   dva_comfort_predict    the time-domain index for a sweep's comfort column;
 *   dva_comfort_estimator  the fast PSD estimate for `optimize ... objective comfort`.
 * The header is a contract with the design commands: keep it stable. */
#ifndef DVA_COMFORT_SESSION_H
#define DVA_COMFORT_SESSION_H

#include "../core/comfort.h"
#include "../core/sigproc.h"
#include "session.h"

/* The session's excitation with the response kind forced to transmissibility
 * (output acceleration over input acceleration), which carries a signal
 * measured at the input nodes to the output node. */
int dva_comfort_excitation(const dva_session *s, dva_excitation *x, dva_err *e);

/* Index of the signal channel on the floor (not seat-/back-) with axis ax, or -1. */
long dva_signal_channel(const dva_signal *g, char ax);
/* Where a channel was measured, from its name: 'A' seat pan ("seat..."),
 * 'D' backrest ("back..."), 'P' floor (anything else). */
char dva_signal_place(const dva_signal *g, size_t k);

/* The vertical floor acceleration at the output node for absorbers a (na; 0:
 * the bare structure), from the loaded signal: an `at input` signal is carried
 * through the model's transmissibility (FFT, linear convolution), an `at
 * output` signal is returned as measured. *y (s->signal->n samples) is
 * allocated. info may be NULL. */
int dva_comfort_carry(const dva_session *s, const dva_absorber *a, size_t na, double **y,
                      dva_xfer_info *info, dva_err *e);

/* The seat pan's vertical acceleration of the session's seat (s->seat_on) for
 * absorbers a (na): the floor acceleration at the seat's node (the output
 * node unless `seat ... node N`) times the seat's transmissibility
 * dva_seat_transmissibility. A signal at the input goes through the model to
 * that node and through the seat in one transfer; one measured at the output
 * (the floor z there) through the seat alone, which needs the seat on the
 * output node. The seat does not load the floor. *y (s->signal->n) is
 * allocated; info may be NULL. */
int dva_comfort_seat(const dva_session *s, const dva_absorber *a, size_t na, double **y,
                     dva_xfer_info *info, dva_err *e);

/* The vertical-only comfort index 6 a_ZP95^Wb (EN 12299 Wb, 5 s blocks, 95th
 * percentile, mean over complete 5 min zones) at the output node for the
 * absorbers a (na of them; pass s->abs, s->na for the current design, or a
 * sweep's candidate set; only those with on set take part). Fails when no
 * signal or no model is loaded. For a signal measured at the output the
 * absorbers cannot change it and the index is that of the signal. */
int dva_comfort_predict(const dva_session *s, const dva_absorber *a, size_t na, double *index,
                        dva_err *e);

/* The fast estimator for an optimiser: the Welch PSD of the loaded signal's
 * vertical input channel (16 s Hann segments), EN Wb, factor 6, P95 from the
 * block statistics. Then, for a transmissibility H on a grid f (from
 * dva_comfort_excitation), dva_comfort_objective(est, f, H, nf, &index, e)
 * predicts 6 a_ZP95^Wb. Free with dva_psd_free(&est->psd). Fails for a signal
 * measured at the output (nothing to carry). */
int dva_comfort_estimator(const dva_session *s, dva_comfort_est *est, dva_err *e);

/* The grid of the live comfort estimate: s->comfort_lo .. s->comfort_hi Hz
 * (the top kept below 0.45 times the signal's sampling rate), log steps of
 * 0.5 %, so that a 1 % damped mode's half-power band holds four points.
 * *f is allocated. Fails without a signal or for an empty band. */
int dva_comfort_grid(const dva_session *s, double **f, size_t *nf, dva_err *e);

/* A signal at the input carried through measured FRFs (load frf): the
 * transmissibility is the FRF table interpolated onto the signal's lines
 * (frf.h, the cubic) inside the measured band lo .. hi and 0 outside, where
 * nothing was measured. What that leaves out: out, the fraction of the
 * w-weighted input energy (Welch PSD of the vertical input channel, 16 s
 * segments) outside the band; and how well the interpolation holds: ierr
 * (with the session's absorbers) and ierr_bare, the weighted output rms of
 * the difference between the cubic and the quadratics one degree less over
 * the weighted output rms, over the PSD's nlines lines in the band. frf is
 * 0 (and the rest 0) on a modal model or for a signal at the output. */
typedef struct dva_comfort_frfinfo {
	int frf;
	double lo, hi, out, ierr, ierr_bare;
	size_t nlines;
} dva_comfort_frfinfo;
int dva_comfort_frf_info(const dva_session *s, dva_wkind w, dva_comfort_frfinfo *fi, dva_err *e);

#endif
