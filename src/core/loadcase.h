/* Load cases: inputs that are not in phase. Input b of an excitation with
 * `cased` set carries c_b(w) = scale_b e^(-i w delay_b) (a train's air
 * springs meet the same track delay_b = p_b / V apart). The response follows
 * by superposition from the coupled single-input receptances
 * G_xb = (displacement at x) / (unit force at b), absorbers included:
 *  - force:  u_o = sum_b c_b G_ob (and the mean input displacement for
 *            transmissibility, the mean over b' of sum_b c_b G_b'b);
 *  - motion: the input points are made to move by u_b = c_b X, so the input
 *            forces solve G_bb f = c and u_o = G_ob f, that is
 *            x_o = H_ob H_bb^-1 x_b (dva(5) "Load cases").
 * response.c sends every cased excitation here; each G row is one ordinary
 * single-input solve, in the solver asked for. */
#ifndef DVA_LOADCASE_H
#define DVA_LOADCASE_H

#include "response.h"

/* The weight of input b at w (rad/s). */
double complex dva_case_weight(const dva_excitation *x, size_t b, double w);

int dva_case_response(const dva_model *m, const dva_absorber *a, size_t na, const dva_excitation *x,
                      dva_solver solver, const double *f_hz, size_t nf, double complex *H,
                      dva_resp_watch *w, dva_err *e);

#endif
