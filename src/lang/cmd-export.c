/* Export commands: the frequency responses, the absorbers, the modes and the
 * last printed table as CSV files, written atomically. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../io/fe-write.h"
#include "../io/io.h"
#include "../io/uff.h"
#include "print.h"

typedef struct frf_data {
	const double *f;
	const double complex *bare, *dva;
	size_t nf;
} frf_data;

static int write_frf(FILE *out, const void *data, dva_err *e)
{
	const frf_data *d = data;
	(void)e;
	fputs("freq_hz,bare_re,bare_im,bare_abs,dva_re,dva_im,dva_abs\n", out);
	for (size_t i = 0; i < d->nf; i++)
		fprintf(out, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", d->f[i],
		        creal(d->bare[i]), cimag(d->bare[i]), cabs(d->bare[i]), creal(d->dva[i]),
		        cimag(d->dva[i]), cabs(d->dva[i]));
	return 0;
}

static int exec_frf(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	double *f;
	size_t nf;
	double complex *bare, *dv;
	if (dva_session_curves(c->s, &f, &nf, &bare, &dv, c->e))
		return dva_fail(c, NULL, "%s", c->e->msg);
	frf_data d = {f, bare, dv, nf};
	const char *path = dva_str(c, "file", "");
	size_t n = strlen(path);
	int unv =
	    (n > 4 && (!strcasecmp(path + n - 4, ".unv") || !strcasecmp(path + n - 4, ".uff")));
	/* record 6: x at the output per force at the input (a sum of inputs: no
	 * reference node), in the model's DOF */
	dva_uff_dof at = {0};
	dva_excitation x;
	const dva_model *m = c->s->model;
	if (unv && dva_session_excitation(c->s, &x, c->e) == 0) {
		int dir = (int)(strchr("xyzXYZ", m->dof) - "xyzXYZ") + 1;
		at.rnode = m->nodes[x.out].label, at.rdir = dir;
		if (x.nin == 1)
			at.refnode = m->nodes[x.in[0]].label, at.refdir = dir;
	}
	int rc =
	    unv ? dva_uff_write_frf(path, f, bare, dv, nf, dva_kind_name(c->s->kind), &at, c->e)
	        : dva_write_atomic(path, write_frf, &d, c->e);
	free(f);
	free(bare);
	free(dv);
	if (rc)
		return dva_fail(c, "file", "%s", c->e->msg);
	dva_out(c->s, "wrote %s (%zu frequencies, %s)\n", path, nf, dva_kind_name(c->s->kind));
	return 0;
}

static const dva_argspec file_args[] = {
    {.key = "file", .type = ARG_FILE, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "FILE.csv"},
    {0},
};

const dva_cmd_entry cmd_export_frf_entry = {
    .name = "export frf",
    .summary = "write the bare and coupled responses (CSV, or UFF dataset 58)",
    .help = "FILE.csv: columns freq_hz,bare_re,bare_im,bare_abs,dva_re,dva_im,dva_abs - the\n"
            "response of the structure without absorbers and with the active ones, in the current\n"
            "response kind, SI units, over the current grid.\n"
            "FILE.unv or FILE.uff: two universal-file datasets 58 (complex, double precision),\n"
            "bare (function ID 1) and with absorbers (ID 2), for test software to overlay on\n"
            "measured FRFs: response node the output, reference node the input (none for a sum\n"
            "of inputs), both in the model's DOF; an even abscissa when the grid is round (its\n"
            "lines exact), else each line beside its value. 'load frf FILE.unv id 2' reads the\n"
            "prediction back as a measured FRF.",
    .args = file_args,
    .exec = exec_frf,
    .flags = CMD_NOJOURNAL | CMD_LINES,
};

static int write_table(FILE *out, const void *data, dva_err *e)
{
	(void)e;
	dva_table_render(data, DVA_FMT_CSV, out);
	return 0;
}

static int export_table(dva_ctx *c, dva_table *t)
{
	if (!t)
		return dva_fail(c, NULL, "out of memory");
	const char *path = dva_str(c, "file", "");
	int rc = dva_write_atomic(path, write_table, t, c->e);
	size_t n = t->nrow;
	dva_table_free(t);
	if (rc)
		return dva_fail(c, "file", "%s", c->e->msg);
	dva_out(c->s, "wrote %s (%zu rows)\n", path, n);
	return 0;
}

static int ends_with(const char *path, const char *ext)
{
	size_t n = strlen(path), k = strlen(ext);
	return n > k && !strcasecmp(path + n - k, ext);
}

/* The units of the last load model command: "mm-t-s" writes the FE cards in mm, t, s. */
static int model_mm_t_s(const dva_session *s)
{
	const char *l = s->model_cmds, *last = NULL;
	for (const char *p = l; p && (p = strstr(p, "load model")) != NULL; p++)
		last = p;
	if (!last)
		return 0;
	const char *end = strchr(last, '\n');
	const char *u = strstr(last, "mm-t-s");
	return u && (!end || u < end);
}

static int export_fe(dva_ctx *c, const char *path, dva_fe_format fmt)
{
	/* the cards go at the FE model's nodes, coordinates included: measured
	 * FRFs have neither */
	if (dva_need_modes(c, "file",
	                   "FE cards at the FE model's nodes (load the FE model and add the "
	                   "absorbers there)"))
		return -1;
	const dva_session *s = c->s;
	size_t n = 0;
	for (size_t i = 0; i < s->na; i++)
		n += s->abs[i].on != 0;
	if (!n)
		return dva_fail(c, NULL, "no active absorbers: nothing written");
	dva_fe_opts o = {.format = fmt, .offset_m = 0.01, .model = s->model->source};
	const char *u = dva_str(c, "units", NULL);
	o.mm_t_s = u ? !strcmp(u, "mm-t-s") : model_mm_t_s(s);
	double id = dva_num(c, "id", 0);
	long first = id > 0 ? (long)id : dva_fe_first_id(s->model);
	if (id > 0 && id < (double)dva_fe_first_id(s->model))
		return dva_fail(c, "id",
		                "the first new ID must be above the model's largest label %ld",
		                dva_fe_first_id(s->model) - 1);
	if ((double)first + 3.0 * (double)n > 99999999.0)
		return dva_fail(c, "id", "IDs past 99999999 do not fit an FE card");
	o.first_id = first;
	if (dva_fe_write(path, s->model, s->abs, s->na, &o, c->e))
		return dva_fail(c, "file", "%s", c->e->msg);
	dva_out(c->s, "wrote %s (%zu absorber%s, %s, new nodes %ld..%ld, %s)\n", path, n,
	        n == 1 ? "" : "s", fmt == DVA_FE_NASTRAN ? "Nastran bulk data" : "CalculiX", first,
	        first + (long)n - 1, o.mm_t_s ? "mm-t-s" : "SI");
	return 0;
}

static int exec_dvas(dva_ctx *c)
{
	const char *path = dva_str(c, "file", "");
	if (ends_with(path, ".bdf") || ends_with(path, ".nas") || ends_with(path, ".blk"))
		return export_fe(c, path, DVA_FE_NASTRAN);
	if (ends_with(path, ".inp"))
		return export_fe(c, path, DVA_FE_CALCULIX);
	if (ends_with(path, ".unv") || ends_with(path, ".uff"))
		return exec_frf(c); /* what test software overlays: the predicted FRFs */
	dva_table *t = dva_absorbers_table(c->s);
	if (t && dva_interrupted(c->s)) {
		dva_table_free(t);
		return dva_fail(
		    c, NULL, "interrupted (Ctrl-C) while computing the strokes: nothing written");
	}
	return export_table(c, t);
}

static const dva_argspec dvas_args[] = {
    {.key = "file", .type = ARG_FILE, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "FILE.csv"},
    {.key = "units", .type = ARG_CHOICE, .choices = "SI|mm-t-s"},
    {.key = "id", .type = ARG_INT, .lo = 1, .hi = 99999999, .meta = "N"},
    {0},
};

const dva_cmd_entry cmd_export_dvas_entry = {
    .name = "export dvas",
    .summary = "write the absorbers as CSV, Nastran bulk data (.bdf) or CalculiX (.inp)",
    .help = "FILE.csv: the columns of dva list, "
            "name,node,mass_kg,freq_hz,zeta,k,c,mode,mu,on,static_defl_mm,stroke_m,\n"
            "spring_force_n,worst_hz,grid_stroke_m,grid_force_n,grid_worst_hz.\n"
            "FILE.bdf (.nas, .blk): Nastran bulk data (free field) for the active absorbers, to\n"
            "include in the FE model: per absorber a GRID coincident with its node, free only in\n"
            "the model's DOF (z: 3), a CONM2 mass on it, a CELAS2 spring and a CDAMP2 damper\n"
            "between the node and the new grid in that DOF.\n"
            "FILE.inp: the same for CalculiX: *NODE (10 mm from the node along the DOF), MASS,\n"
            "SPRINGA and DASHPOTA elements with *MASS, *SPRING and *DASHPOT, and *BOUNDARY\n"
            "holding the new nodes in the two other translations. *INCLUDE it before *STEP.\n"
            "Both start with a comment: each absorber's f, zeta, mass, k = m (2 pi f)^2 and\n"
            "c = 2 zeta sqrt(k m), and the model they were designed on. Node and element IDs\n"
            "start above the model's largest node label, or at 'id N'.\n"
            "  units SI|mm-t-s   the cards' units; default: those the model was loaded in\n"
            "                    (load model ... units mm-t-s: mm, t, s, k in N/mm)\n"
            "FILE.unv (.uff): the predicted FRFs for test software, as export frf FILE.unv.\n"
            "On measured FRFs (load frf) the cards are refused: they need the FE model's nodes.\n"
            "Example: export dvas absorbers.bdf",
    .args = dvas_args,
    .exec = exec_dvas,
    .flags = CMD_NOJOURNAL | CMD_LINES,
};

static int exec_modes(dva_ctx *c)
{
	if (dva_need_model(c))
		return -1;
	return export_table(c, dva_modes_table(c->s->model, NULL, 0));
}

const dva_cmd_entry cmd_export_modes_entry = {
    .name = "export modes",
    .summary = "write the modes table as CSV",
    .help = "Columns: mode,freq_hz,modal_mass,zeta,antinode,phi_max,scaled_mass.",
    .args = file_args,
    .exec = exec_modes,
    .flags = CMD_NOJOURNAL,
};

static int exec_table(dva_ctx *c)
{
	if (!c->s->last_table)
		return dva_fail(c, NULL, "no table has been printed yet");
	dva_table *t = dva_table_copy(c->s->last_table);
	return export_table(c, t);
}

const dva_cmd_entry cmd_export_table_entry = {
    .name = "export table",
    .summary = "write the last printed table as CSV",
    .help = "Writes the table the last command printed (peaks, a sweep, ...) as CSV.",
    .args = file_args,
    .exec = exec_table,
    .flags = CMD_NOJOURNAL | CMD_LINES,
};

static int exec_map(dva_ctx *c)
{
	const dva_map *mp = c->s->map;
	if (!mp)
		return dva_fail(c, NULL, "no placement map yet: run sweep map first");
	const char *head[] = {"node", "x_m", "y_m", "z_m", "reduction_pct", "f_hz"};
	dva_table *t = dva_table_new(mp->title, 6, head);
	if (!t)
		return dva_fail(c, NULL, "out of memory");
	for (size_t i = 0; i < mp->n; i++) {
		const dva_node *d = &mp->model->nodes[mp->node[i]];
		size_t r = dva_table_row(t);
		dva_table_set(t, r, 0, "%ld", d->label);
		dva_table_set(t, r, 1, "%.12g", d->x);
		dva_table_set(t, r, 2, "%.12g", d->y);
		dva_table_set(t, r, 3, "%.12g", d->z);
		dva_table_set(t, r, 4, "%.10g", mp->value[i]);
		dva_table_set(t, r, 5, "%.10g", mp->f[i]);
	}
	return export_table(c, t);
}

const dva_cmd_entry cmd_export_map_entry = {
    .name = "export map",
    .summary = "write the last placement map (sweep map) as CSV",
    .help = "Columns: node,x_m,y_m,z_m,reduction_pct,f_hz - every node the last `sweep map`\n"
            "tried (not only the top rows it printed), the peak reduction the absorber\n"
            "reached there and its tuned frequency. `plot map` draws it.",
    .args = file_args,
    .exec = exec_map,
    .flags = CMD_NOJOURNAL,
};
