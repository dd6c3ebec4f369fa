/* Load cases (inputs with their own scale and delay) against a direct solve
 * in physical coordinates: a free chain of four masses (a car body on two
 * air springs, with its rigid mode) with an absorber, two inputs, force and
 * prescribed motion; in-phase cases against the engine's own motion path;
 * plans and the modal contributions' total against the direct path. */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/contrib.h"
#include "core/loadcase.h"
#include "core/plan.h"
#include "tap.h"

enum { N = 4 };
static const double MS[N] = {120, 80, 100, 60}, KS[N - 1] = {4e5, 2.5e5, 3e5};
static const double BETA = 4e-4; /* stiffness-proportional damping */

static void stiffness(double *K)
{
	memset(K, 0, N * N * sizeof *K);
	for (int s = 0; s < N - 1; s++) {
		K[s * N + s] += KS[s], K[(s + 1) * N + s + 1] += KS[s];
		K[s * N + s + 1] -= KS[s], K[(s + 1) * N + s] -= KS[s];
	}
}

/* Modes of the free chain: M^-1/2 K M^-1/2 v = lam v, phi = M^-1/2 v (M_j = 1). */
static dva_model *chain_model(void)
{
	double K[N * N], A[N * N], lam[N];
	stiffness(K);
	for (int i = 0; i < N; i++)
		for (int j = 0; j < N; j++)
			A[i * N + j] = K[i * N + j] / sqrt(MS[i] * MS[j]);
	if (LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'V', 'U', N, A, N, lam))
		return NULL;
	dva_err e;
	dva_model *m = dva_model_new(N, N, &e);
	for (int i = 0; i < N; i++) {
		m->nodes[i].label = i + 1;
		m->nodes[i].x = i;
	}
	for (int j = 0; j < N; j++) {
		double w = lam[j] > 1e-6 * lam[N - 1] ? sqrt(lam[j]) : 0;
		m->freq[j] = w / (2 * M_PI);
		m->mass[j] = 1;
		m->zeta[j] = BETA * w / 2;
		for (int i = 0; i < N; i++)
			m->phi[i * N + j] = A[i * N + j] / sqrt(MS[i]);
	}
	m->dof = 'z';
	if (dva_model_finish(m, &e)) {
		diag("%s", e.msg);
		dva_model_free(m);
		return NULL;
	}
	return m;
}

/* The direct solve with the absorber (mass ma, k, c at node pa) as DOF N:
 * force c_b at the inputs, or the inputs held at u_b = c_b. */
static double complex direct(const dva_excitation *x, const dva_absorber *a, double f_hz)
{
	double K[N * N], w = 2 * M_PI * f_hz;
	stiffness(K);
	enum { n = N + 1 };
	double complex D[n * n] = {0}, b[n] = {0};
	for (int i = 0; i < N; i++)
		for (int j = 0; j < N; j++)
			D[i + j * n] = CMPLX(K[i * N + j], w * BETA * K[i * N + j]) -
			               (i == j ? w * w * MS[i] : 0);
	double complex ka = CMPLX(a->k, w * a->c);
	size_t p = a->node;
	D[p + p * n] += ka;
	D[p + N * n] = D[N + p * n] = -ka;
	D[N + N * n] = ka - w * w * a->m;
	for (size_t k = 0; k < x->nin; k++) {
		size_t r = x->in[k];
		double complex c = dva_case_weight(x, k, w);
		if (x->motion) {
			for (int col = 0; col < n; col++)
				D[r + (size_t)col * (size_t)n] = (size_t)col == r ? 1 : 0;
			b[r] = c;
		} else
			b[r] += c;
	}
	lapack_int piv[n];
	if (LAPACKE_zgesv(LAPACK_COL_MAJOR, n, 1, (lapack_complex_double *)D, n, piv,
	                  (lapack_complex_double *)b, n))
		return NAN;
	double complex u = b[x->out];
	if (x->kind == DVA_TRANSMISSIBILITY && !x->motion) {
		double complex um = 0;
		for (size_t k = 0; k < x->nin; k++)
			um += b[x->in[k]] / (double)x->nin;
		return u / um;
	}
	if (x->kind == DVA_ACCELERANCE)
		return -w * w * u;
	return u;
}

int main(void)
{
	dva_model *m = chain_model();
	if (!ok(m != NULL, "free chain of four masses"))
		return done_testing();
	ok(dva_model_nrigid(m) == 1, "one rigid mode; elastic at %.4g, %.4g, %.4g Hz", m->freq[1],
	   m->freq[2], m->freq[3]);
	dva_absorber a;
	memset(&a, 0, sizeof a);
	a.node = 1, a.m = 4, a.on = 1, a.mode = -1;
	dva_absorber_set_tuning(&a, 0.95 * m->freq[1], 0.1);
	double f[] = {0.7,        3,          m->freq[1], 0.5 * (m->freq[1] + m->freq[2]),
	              m->freq[2], m->freq[3], 90};
	size_t nf = sizeof f / sizeof f[0];
	/* two inputs (the air springs at masses 1 and 4), out at mass 2 */
	dva_excitation x;
	memset(&x, 0, sizeof x);
	x.nin = 2, x.in[0] = 0, x.in[1] = 3, x.out = 2, x.cased = 1;
	x.scale[0] = 1, x.scale[1] = 0.7;
	x.delay[0] = 0, x.delay[1] = 0.0123; /* seconds */
	dva_err e;
	for (int motion = 0; motion < 2; motion++)
		for (int kind = 0; kind < 2; kind++) {
			x.motion = motion;
			x.kind = kind ? (motion ? DVA_ACCELERANCE : DVA_TRANSMISSIBILITY)
			              : DVA_RECEPTANCE;
			for (int solver = 0; solver < 2; solver++) {
				double complex H[7];
				int rc =
				    dva_response(m, &a, 1, &x, (dva_solver)solver, f, nf, H, &e);
				double worst = rc ? INFINITY : 0;
				for (size_t i = 0; i < nf && !rc; i++) {
					double complex want = direct(&x, &a, f[i]);
					worst = fmax(worst, cabs(H[i] - want) / cabs(want));
				}
				ok(worst < 1e-10,
				   "%s input at 2 points, scale 1, 0.7, delay 0, 12.3 ms, %s, %s: "
				   "worst "
				   "relative error against the direct solve %.3g%s%s",
				   motion ? "motion" : "force",
				   kind ? (motion ? "accelerance" : "transmissibility")
				        : "receptance",
				   solver ? "full" : "fast", worst, rc ? ": " : "",
				   rc ? e.msg : "");
			}
			/* the modal contributions' total (contrib) against the direct
			 * solve, bare weights c_b in the modal forces */
			double cworst = 0, sworst = 0;
			for (size_t i = 0; i < nf; i++) {
				dva_contrib c[N];
				double complex T;
				if (dva_contrib_at(m, &a, 1, &x, f[i], c, &T, &e)) {
					cworst = INFINITY;
					diag("%s", e.msg);
					break;
				}
				double complex want = direct(&x, &a, f[i]);
				cworst = fmax(cworst, cabs(T - want) / cabs(want));
				double sum = 0;
				for (int j = 0; j < N; j++)
					sum += c[j].signed_share;
				sworst = fmax(sworst, fabs(sum - 1));
			}
			ok(cworst < 1e-10 && sworst < 1e-12,
			   "contrib with the load case: the modes' total against the direct solve "
			   "%.3g, shares sum to 1 within %.3g",
			   cworst, sworst);
			/* the plan (the optimiser's and the workbench's path) */
			double complex Hp[7], Hd[7];
			dva_plan *p = dva_plan_new(
			    &(dva_plan_spec){.model = m, .x = &x, .f_hz = f, .nf = nf}, &e);
			int rc = !p || dva_plan_eval(p, &a, 1, Hp, &e) ||
			         dva_response(m, &a, 1, &x, DVA_SOLVER_FAST, f, nf, Hd, &e);
			double worst = rc ? INFINITY : 0;
			for (size_t i = 0; i < nf && !rc; i++)
				worst = fmax(worst, cabs(Hp[i] - Hd[i]) / cabs(Hd[i]));
			ok(worst < 1e-13,
			   "plan with the load case agrees with the direct path (%.3g)", worst);
			dva_plan_free(p);
		}
	/* in phase, unit scale: the engine's own motion path (inputs as constraints) */
	dva_excitation y = x;
	y.motion = 1, y.kind = DVA_TRANSMISSIBILITY, y.scale[1] = 1, y.delay[1] = 0;
	dva_excitation z = y;
	z.cased = 0;
	for (int solver = 0; solver < 2; solver++) {
		double complex Hc[7], Hn[7];
		int rc = dva_response(m, &a, 1, &y, (dva_solver)solver, f, nf, Hc, &e) ||
		         dva_response(m, &a, 1, &z, (dva_solver)solver, f, nf, Hn, &e);
		double worst = rc ? INFINITY : 0;
		for (size_t i = 0; i < nf && !rc; i++)
			worst = fmax(worst, cabs(Hc[i] - Hn[i]) / cabs(Hn[i]));
		ok(worst < 1e-10,
		   "%s: an in-phase case by superposition equals the constrained-motion path "
		   "(%.3g)",
		   solver ? "full" : "fast", worst);
	}
	/* a bad case */
	y.delay[0] = NAN;
	double complex h;
	ok(dva_response(m, &a, 1, &y, DVA_SOLVER_FAST, f, 1, &h, &e) != 0 &&
	       strstr(e.msg, "load case"),
	   "a NaN delay is refused: %s", e.msg);
	dva_model_free(m);
	return done_testing();
}
