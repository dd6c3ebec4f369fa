/* The loaded signal carried through the model to the output node and turned
 * into comfort indices; see comfort-session.h. */
#include "comfort-session.h"
#include "../core/fftsize.h"
#include "need.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

int dva_comfort_excitation(const dva_session *s, dva_excitation *x, dva_err *e)
{
	if (dva_session_excitation(s, x, e))
		return -1;
	x->kind = DVA_TRANSMISSIBILITY;
	return 0;
}

char dva_signal_place(const dva_signal *g, size_t k)
{
	const char *n = g->name[k];
	if (!strncasecmp(n, "seat", 4))
		return 'A';
	if (!strncasecmp(n, "back", 4))
		return 'D';
	return 'P';
}

long dva_signal_channel(const dva_signal *g, char ax)
{
	for (size_t k = 0; k < g->naxes; k++)
		if (g->axis[k] == ax && dva_signal_place(g, k) == 'P')
			return (long)k;
	return -1;
}

typedef struct tfdata {
	const dva_model *m;
	const dva_absorber *a;
	size_t na;
	const dva_excitation *x;
	int mode; /* on measured FRFs: the interpolant (frf.h DVA_FRF_CUBIC, ...) */
} tfdata;

/* Measured FRFs know the response inside their band only: there the table
 * is interpolated onto the signal's lines and coupled as usual; outside the
 * response is taken as 0 (the input there is left out, and
 * dva_comfort_frf_info says how much of it). */
static int frf_tf(const tfdata *d, const double *f, size_t nf, double complex *H, dva_err *e)
{
	const dva_frf *r = d->m->frf;
	double lo = r->f[0], hi = r->f[r->nf - 1];
	size_t i0 = 0, i1;
	while (i0 < nf && f[i0] < lo)
		i0++;
	for (i1 = i0; i1 < nf && f[i1] <= hi;)
		i1++;
	for (size_t i = 0; i < nf; i++)
		H[i] = 0;
	if (i1 == i0)
		return 0;
	dva_frf *o = dva_frf_resample(r, f + i0, i1 - i0, d->mode, e);
	if (!o)
		return -1;
	dva_model m = *d->m; /* the same model read on the signal's lines */
	m.frf = o;
	int rc = dva_response(&m, d->a, d->na, d->x, DVA_SOLVER_FAST, f + i0, i1 - i0, H + i0, e);
	dva_frf_free(o);
	return rc;
}

static int model_tf(void *data, const double *f, size_t nf, double complex *H, dva_err *e)
{
	const tfdata *d = data;
	if (d->m->frf)
		return frf_tf(d, f, nf, H, e);
	return dva_response(d->m, d->a, d->na, d->x, DVA_SOLVER_FAST, f, nf, H, e);
}

static int vertical(const dva_session *s, long *ch, dva_err *e)
{
	const dva_signal *g = s->signal;
	if (!g)
		return dva_err_set(
		    e, "no signal: load one (load signal FILE) or make one (signal synth ...)");
	char ax = s->model ? s->model->dof : 'z';
	*ch = dva_signal_channel(g, ax);
	if (*ch < 0)
		return dva_err_set(e, "the signal has no floor channel along the model's axis %c",
		                   ax);
	return 0;
}

/* A signal at inputs: the floor channels along the model's axis, in their
 * order, one per input node (channel k drives input k). Checked against the
 * excitation here, where the channels meet the inputs, since either may be
 * set first. */
static int input_channels(const dva_session *s, const dva_excitation *x, long *ch, dva_err *e)
{
	const dva_signal *g = s->signal;
	char ax = s->model->dof;
	size_t n = 0;
	for (size_t k = 0; k < g->naxes && n <= DVA_MAX_INPUTS; k++)
		if (g->axis[k] == ax && dva_signal_place(g, k) == 'P') {
			if (n < DVA_MAX_INPUTS)
				ch[n] = (long)k;
			n++;
		}
	if (!s->motion)
		return dva_err_set(e, "a signal at inputs gives each input node's measured "
		                      "motion: set the inputs with 'input node ID,... motion'");
	if (s->lc)
		return dva_err_set(e, "a signal at inputs carries each input's own motion, "
		                      "delays included: the load case's scale and delay would "
		                      "count twice ('input node ID,... motion' without them)");
	if (n != x->nin)
		return dva_err_set(e,
		                   "the signal at inputs has %zu floor channel%s along %c for %zu "
		                   "input node%s: one channel per input node, in the order of "
		                   "'input node'",
		                   n, n == 1 ? "" : "s", ax, x->nin, x->nin == 1 ? "" : "s");
	return 0;
}

/* y = sum over the inputs b of the response to channel x[b] alone, input b
 * moving (or pushed) with weight scale[b] e^(-i w delay[b]) and the others
 * held (x_o = sum_b T_ob c_b x_b by superposition; T_ob c_b is the load case
 * with that weight at b and 0 elsewhere): tf reads the excitation through xc. */
static int carry_each(const dva_session *s, dva_excitation *xc, const double *const *x,
                      const double *scale, const double *delay, dva_tf_fn tf, void *data, double *y,
                      dva_xfer_info *info, dva_err *e)
{
	const dva_signal *g = s->signal;
	size_t nin = xc->nin;
	double *one = malloc(g->n * sizeof *one);
	if (!one)
		return dva_err_set(e, "out of memory for %zu samples", g->n);
	memset(y, 0, g->n * sizeof *y);
	if (info)
		memset(info, 0, sizeof *info);
	xc->cased = 1;
	int rc = 0;
	for (size_t b = 0; b < nin && !rc; b++) {
		for (size_t q = 0; q < nin; q++) {
			xc->scale[q] = q == b ? scale[b] : 0;
			xc->delay[q] = q == b ? delay[b] : 0;
		}
		dva_xfer t;
		dva_xfer_info ib;
		dva_xfer_init(&t, x[b], g->n, g->rate);
		rc = dva_xfer_apply(&t, tf, data, one, &ib, e);
		dva_xfer_free(&t);
		if (rc)
			break;
		for (size_t i = 0; i < g->n; i++)
			y[i] += one[i];
		if (info && (ib.m > info->m || !b)) {
			info->m = ib.m;
			info->tail = ib.tail;
		}
		if (info)
			info->nf += ib.nf;
	}
	free(one);
	return rc;
}

typedef struct cohdata {
	double coh, decay;
	const double *delay;
} cohdata;

static double coherence(void *data, size_t a, size_t b, double f)
{
	const cohdata *d = data;
	return d->coh * exp(-d->decay * f * fabs(d->delay[a] - d->delay[b]));
}

/* The input channels of a signal that drives each input on its own: a
 * signal at inputs (its floor channels, weights 1, no delay), or one channel
 * at input under partially coherent inputs (the channel at the first input,
 * seeded copies of its spectrum mixed to the coherence at the others, each
 * with its load case's weight). *own holds what was made (free it). */
typedef struct inputs {
	const double *x[DVA_MAX_INPUTS];
	double scale[DVA_MAX_INPUTS], delay[DVA_MAX_INPUTS];
	double *own;
} inputs;

static int per_input(const dva_session *s, const dva_excitation *xc, long ch, inputs *in,
                     dva_err *e)
{
	const dva_signal *g = s->signal;
	memset(in, 0, sizeof *in);
	if (g->at_inputs) {
		long chs[DVA_MAX_INPUTS];
		if (input_channels(s, xc, chs, e))
			return -1;
		for (size_t b = 0; b < xc->nin; b++) {
			in->x[b] = g->data + (size_t)chs[b] * g->n;
			in->scale[b] = 1;
		}
		return 0;
	}
	if (!s->motion)
		return dva_err_set(e,
		                   "partially coherent inputs are prescribed motions ('input node "
		                   "ID,... motion'): with forces the transmissibility's reference "
		                   "is the inputs' mean response, which does not split by input");
	for (size_t b = 0; b < xc->nin; b++) {
		in->scale[b] = xc->scale[b];
		in->delay[b] = xc->delay[b];
	}
	in->own = malloc(xc->nin * g->n * sizeof *in->own);
	if (!in->own)
		return dva_err_set(e, "out of memory for %zu input channels", xc->nin);
	cohdata cd = {s->lc_coh, s->lc_decay, in->delay};
	if (dva_synth_coherent(g->data + (size_t)ch * g->n, g->n, g->rate, xc->nin, coherence, &cd,
	                       s->lc_seed, in->own, e)) {
		free(in->own);
		in->own = NULL;
		return -1;
	}
	for (size_t b = 0; b < xc->nin; b++)
		in->x[b] = in->own + b * g->n;
	return 0;
}

/* Whether the signal drives each input on its own (per_input). */
static int each_input(const dva_session *s)
{
	const dva_signal *g = s->signal;
	return g->at_inputs || (!g->at_output && s->lc_partial);
}

int dva_comfort_carry(const dva_session *s, const dva_absorber *a, size_t na, double **y,
                      dva_xfer_info *info, dva_err *e)
{
	long ch;
	if (vertical(s, &ch, e))
		return -1;
	const dva_signal *g = s->signal;
	const double *x = g->data + (size_t)ch * g->n;
	/* the output and its padded copy, the signal's and the response's spectra
	 * and the transform's buffer */
	if (!g->at_output && dva_need(s, e, 16.0 * (double)g->n + 24.0 * (double)dva_fft_size(g->n),
	                              "%zu samples", g->n))
		return -1;
	double *out = malloc(g->n * sizeof *out);
	if (!out)
		return dva_err_set(e, "out of memory for %zu samples", g->n);
	if (g->at_output) {
		memcpy(out, x, g->n * sizeof *out);
		if (info)
			memset(info, 0, sizeof *info);
		*y = out;
		return 0;
	}
	if (!s->model) {
		free(out);
		return dva_err_set(
		    e, "a signal at the input needs a model to reach the output: load or make one");
	}
	dva_excitation xc;
	if (dva_comfort_excitation(s, &xc, e)) {
		free(out);
		return -1;
	}
	tfdata d = {s->model, a, na, &xc, DVA_FRF_CUBIC};
	int rc;
	if (each_input(s)) {
		inputs in;
		rc = per_input(s, &xc, ch, &in, e) ||
		     carry_each(s, &xc, in.x, in.scale, in.delay, model_tf, &d, out, info, e);
		free(in.own);
	} else {
		dva_xfer t;
		dva_xfer_init(&t, x, g->n, g->rate);
		rc = dva_xfer_apply(&t, model_tf, &d, out, info, e);
		dva_xfer_free(&t);
	}
	if (rc) {
		free(out);
		return -1;
	}
	*y = out;
	return 0;
}

typedef struct seatdata {
	tfdata m;
	int through; /* 1: the model to the seat's node first */
	double fn, zeta;
} seatdata;

static int seat_tf(void *data, const double *f, size_t nf, double complex *H, dva_err *e)
{
	const seatdata *d = data;
	if (d->through && model_tf((void *)&d->m, f, nf, H, e))
		return -1;
	for (size_t i = 0; i < nf; i++)
		H[i] = (d->through ? H[i] : 1) * dva_seat_transmissibility(f[i], d->fn, d->zeta);
	return 0;
}

int dva_comfort_seat(const dva_session *s, const dva_absorber *a, size_t na, double **y,
                     dva_xfer_info *info, dva_err *e)
{
	long ch;
	if (!s->seat_on)
		return dva_err_set(e, "no seat: 'seat freq F zeta Z [node N]' models one");
	if (vertical(s, &ch, e))
		return -1;
	const dva_signal *g = s->signal;
	seatdata d = {
	    {s->model, a, na, NULL, DVA_FRF_CUBIC}, !g->at_output, s->seat_f, s->seat_zeta};
	dva_excitation xc;
	if (g->at_output) {
		if (s->seat_has_node && !(s->has_out && s->out_label == s->seat_label))
			return dva_err_set(
			    e,
			    "the seat stands on node %ld, but a signal measured at the "
			    "output gives the floor only at the output node: put the "
			    "seat there (seat ... without node) or load the signal at "
			    "input",
			    s->seat_label);
	} else {
		if (!s->model)
			return dva_err_set(e, "a signal at the input needs a model to reach the "
			                      "seat: load or make one");
		if (dva_comfort_excitation(s, &xc, e))
			return -1;
		if (s->seat_has_node) {
			long k = dva_model_find(s->model, s->seat_label);
			if (k < 0)
				return dva_err_set(e, "the seat's node %ld is not in the model",
				                   s->seat_label);
			xc.out = (size_t)k;
		}
		d.m.x = &xc;
	}
	inputs in = {0};
	if (each_input(s) && per_input(s, &xc, ch, &in, e))
		return -1;
	double *out = malloc(g->n * sizeof *out);
	if (!out) {
		free(in.own);
		return dva_err_set(e, "out of memory for %zu samples", g->n);
	}
	int rc;
	if (each_input(s)) {
		rc = carry_each(s, &xc, in.x, in.scale, in.delay, seat_tf, &d, out, info, e);
		free(in.own);
	} else {
		dva_xfer t;
		dva_xfer_init(&t, g->data + (size_t)ch * g->n, g->n, g->rate);
		rc = dva_xfer_apply(&t, seat_tf, &d, out, info, e);
		dva_xfer_free(&t);
	}
	if (rc) {
		free(out);
		return -1;
	}
	*y = out;
	return 0;
}

int dva_comfort_predict(const dva_session *s, const dva_absorber *a, size_t na, double *index,
                        dva_err *e)
{
	double *y;
	if (dva_comfort_carry(s, a, na, &y, NULL, e))
		return -1;
	dva_comfort_chan c = {.zp = y, .n = s->signal->n, .fs = s->signal->rate, .wz = DVA_W_WB};
	dva_index ix;
	int rc = dva_comfort_nmv(&c, &ix, e);
	free(y);
	if (rc)
		return -1;
	*index = ix.value_z;
	dva_index_free(&ix);
	return 0;
}

int dva_comfort_estimator(const dva_session *s, dva_comfort_est *est, dva_err *e)
{
	memset(est, 0, sizeof *est);
	long ch;
	if (vertical(s, &ch, e))
		return -1;
	const dva_signal *g = s->signal;
	if (g->at_output)
		return dva_err_set(
		    e,
		    "the signal was measured at the output: the absorbers cannot be judged from it "
		    "(load it `at input` to carry it through the model)");
	if (g->at_inputs)
		return dva_err_set(
		    e, "the signal gives one channel per input (at inputs): the spectral estimate "
		       "carries one input channel; judge such a signal with 'comfort' (time "
		       "domain, every input)");
	if (s->lc_partial)
		return dva_err_set(e, "the inputs are partially coherent: the spectral estimate "
		                      "takes them fully coherent; judge the design with 'comfort' "
		                      "(time domain, every input)");
	const double *x = g->data + (size_t)ch * g->n;
	if (dva_comfort_check(x, g->n, g->rate, "signal", e))
		return -1;
	if (dva_psd_welch(x, g->n, g->rate, 16, &est->psd, e))
		return -1;
	est->w = DVA_W_WB;
	est->factor = 6;
	est->p95 = 1;
	return 0;
}

int dva_comfort_grid(const dva_session *s, double **f, size_t *nf, dva_err *e)
{
	*f = NULL;
	*nf = 0;
	if (!s->signal)
		return dva_err_set(e, "no signal loaded");
	double lo = s->comfort_lo, hi = fmin(s->comfort_hi, 0.45 * s->signal->rate);
	if (!(lo > 0) || !(hi > lo))
		return dva_err_set(e, "the comfort band %g .. %g Hz is empty", lo, hi);
	size_t n = (size_t)ceil(log(hi / lo) / log(1.005)) + 1;
	double *g = malloc(n * sizeof *g);
	if (!g)
		return dva_err_set(e, "out of memory");
	for (size_t i = 0; i < n; i++)
		g[i] = lo * pow(hi / lo, (double)i / (double)(n - 1));
	*f = g;
	*nf = n;
	return 0;
}

int dva_comfort_frf_info(const dva_session *s, dva_wkind w, dva_comfort_frfinfo *fi, dva_err *e)
{
	memset(fi, 0, sizeof *fi);
	const dva_frf *r = s->model ? s->model->frf : NULL;
	long ch;
	if (!r || vertical(s, &ch, e))
		return r ? -1 : 0;
	const dva_signal *g = s->signal;
	if (g->at_output)
		return 0;
	fi->frf = 1;
	fi->lo = r->f[0];
	fi->hi = r->f[r->nf - 1];
	dva_psd p;
	if (dva_psd_welch(g->data + (size_t)ch * g->n, g->n, g->rate, 16, &p, e))
		return -1;
	double top = (double)(p.nf - 1) * p.df, all = dva_psd_band_rms(&p, w, 0, top);
	double in = dva_psd_band_rms(&p, w, fmin(fi->lo, top), fmin(fi->hi, top));
	fi->out = all > 0 ? fmax(0, 1 - in * in / (all * all)) : 0;
	/* the PSD's lines inside the band: the transmissibility by the cubic and
	 * by the quadratics, bare and with the absorbers */
	size_t k0 = (size_t)ceil(fi->lo / p.df), k1 = (size_t)floor(fmin(fi->hi, top) / p.df);
	int rc = 0;
	if (k1 >= k0 + 1) {
		size_t n = k1 - k0 + 1;
		double *f = malloc(n * sizeof *f);
		double complex *h = malloc(4 * n * sizeof *h);
		dva_excitation xc;
		rc = !f || !h ? dva_err_set(e, "out of memory") : dva_comfort_excitation(s, &xc, e);
		for (size_t i = 0; i < n && !rc; i++)
			f[i] = fmax(fi->lo, fmin(fi->hi, (double)(k0 + i) * p.df));
		for (int bare = 0; bare < 2 && !rc; bare++) {
			double worst = 0;
			for (int mode = 0; mode < 3 && !rc; mode++) {
				tfdata d = {s->model, s->abs, bare ? 0 : s->na, &xc, mode};
				rc = frf_tf(&d, f, n, h + (size_t)mode * n, e);
			}
			if (rc)
				break;
			double ref = dva_psd_weighted_rms(&p, w, f, h, n);
			for (int mode = 1; mode < 3; mode++) {
				for (size_t i = 0; i < n; i++)
					h[3 * n + i] = h[(size_t)mode * n + i] - h[i];
				double d = dva_psd_weighted_rms(&p, w, f, h + 3 * n, n);
				worst = fmax(worst, ref > 0 ? d / ref : 0);
			}
			if (bare)
				fi->ierr_bare = worst;
			else
				fi->ierr = worst;
		}
		fi->nlines = n;
		free(f);
		free(h);
	}
	dva_psd_free(&p);
	return rc;
}
