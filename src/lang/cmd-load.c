/* Model files at the prompt: `load model` (every reader of src/io through
 * its dispatcher), `load residual` (static flexibility onto the loaded model)
 * and `export model` (any writer, by extension or format). A failed load
 * changes nothing; the previous model stays. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../io/io.h"
#include "print.h"

static void on_warn(void *data, const char *msg)
{
	dva_warn((dva_session *)data, "%s", msg);
}

static void on_progress(void *data, double frac)
{
	dva_session *s = data;
	if (s->fe && s->fe->progress)
		s->fe->progress(s->fe, "load", frac);
}

/* Fills the options shared by both load commands from the arguments. */
static int fill_opts(dva_ctx *c, dva_load_opts *o, long **nodes)
{
	dva_load_opts_init(o);
	o->format = dva_str(c, "format", NULL);
	const char *dof = dva_str(c, "dof", NULL);
	if (dof) {
		dva_dof_parse(dof, &o->dof); /* the choices are the names */
		o->dof_given = 1;
	}
	const char *u = dva_str(c, "units", "SI");
	if (!strcmp(u, "mm"))
		o->length_unit = 1e-3;
	else if (!strcmp(u, "mm-t-s")) {
		o->length_unit = 1e-3;
		o->mass_unit = 1e3;
	}
	o->rigid_hz = dva_num(c, "rigid", DVA_RIGID_HZ);
	o->warn = on_warn;
	o->progress = on_progress;
	o->progress_data = c->s;
	o->cancel = (volatile int *)c->s->interrupt;
	*nodes = NULL;
	const dva_argval *nv = dva_arg(c, "nodes");
	if (nv && nv->present) {
		*nodes = malloc(nv->nlist * sizeof **nodes);
		if (!*nodes)
			return dva_fail(c, NULL, "out of memory");
		for (size_t k = 0; k < nv->nlist; k++) {
			if (!(fabs(nv->list[k]) < 1e15)) {
				free(*nodes);
				*nodes = NULL;
				return dva_fail(c, "nodes", "node label %g is out of range",
				                nv->list[k]);
			}
			(*nodes)[k] = (long)nv->list[k];
		}
		o->nodes = *nodes;
		o->nnodes = nv->nlist;
	}
	return 0;
}

static int exec_load_model(dva_ctx *c)
{
	dva_load_opts o;
	long *nodes = NULL;
	unsigned char *keep = NULL;
	if (fill_opts(c, &o, &nodes))
		return -1;
	const char *path = dva_str(c, "file", "");
	const char *path2 = dva_str(c, "file2", NULL);
	/* modes RANGE: the reader keeps min..max; gaps in a list are dropped after */
	const dva_argval *mv = dva_arg(c, "modes");
	size_t nkeep = 0;
	if (mv && mv->present && mv->nlist) {
		double lo = mv->list[0], hi = mv->list[0];
		for (size_t k = 0; k < mv->nlist; k++) {
			if (mv->list[k] < 1 || mv->list[k] > 1e9 ||
			    mv->list[k] != floor(mv->list[k])) {
				free(nodes);
				return dva_fail(c, "modes",
				                "mode numbers are whole numbers from 1 (got %g)",
				                mv->list[k]);
			}
			lo = fmin(lo, mv->list[k]);
			hi = fmax(hi, mv->list[k]);
		}
		o.mode_lo = (long)lo;
		o.mode_hi = (long)hi;
		nkeep = (size_t)(hi - lo + 1);
		keep = calloc(nkeep, 1);
		if (!keep) {
			free(nodes);
			return dva_fail(c, NULL, "out of memory");
		}
		for (size_t k = 0; k < mv->nlist; k++)
			keep[(size_t)mv->list[k] - (size_t)lo] = 1;
	}
	if (o.format && !dva_io_model_format(path, &o, c->e)) {
		free(nodes);
		free(keep);
		return dva_fail(c, "format", "%s", c->e->msg);
	}
	dva_model *m = dva_io_load_model(path, path2, &o, c->e);
	free(nodes);
	if (!m) {
		free(keep);
		return dva_fail(c, "file", "%s", c->e->msg);
	}
	if (keep && m->nm == nkeep) {
		size_t n = 0;
		for (size_t j = 0; j < nkeep; j++)
			n += keep[j];
		if (n < nkeep && dva_model_keep_modes(m, keep, c->e)) {
			free(keep);
			dva_model_free(m);
			return dva_fail(c, "modes", "%s", c->e->msg);
		}
	} else if (keep && m->nm < nkeep) {
		long have = o.mode_lo + (long)m->nm - 1;
		free(keep);
		dva_model_free(m);
		return dva_fail(c, "modes", "%s has modes up to %ld, not %ld", path, have,
		                o.mode_hi);
	}
	free(keep);
	dva_session_set_model(c->s, m, c->cl->text);
	char r[64];
	dva_fmt_modes(m, r, sizeof r);
	dva_out(c->s, "model: %zu nodes, %zu modes (%s), dof %s, from %s%s%s\n", m->nn, m->nm, r,
	        dva_dof_name(m->dof), path, path2 ? " and " : "", path2 ? path2 : "");
	if (m->nr)
		dva_out(c->s, "residual flexibility at %zu nodes\n", m->nr);
	return 0;
}

static const dva_argspec load_model_args[] = {
    {.key = "file",
     .type = ARG_FILE,
     .flags = ARG_POSITIONAL | ARG_REQUIRED | ARG_READ,
     .meta = "FILE"},
    /* after a keyword in the schema, so that a keyword is never taken for FILE2 */
    {.key = "format", .type = ARG_WORD, .meta = "dva|csv|frd|pch|op2|uff|dvam"},
    {.key = "file2", .type = ARG_FILE, .flags = ARG_POSITIONAL | ARG_READ, .meta = "FILE2"},
    {.key = "dof", .type = ARG_CHOICE, .choices = "z|x|y|rx|ry|rz"},
    {.key = "units", .type = ARG_CHOICE, .choices = "SI|mm|mm-t-s"},
    {.key = "modes", .type = ARG_LABELS, .meta = "RANGE"},
    {.key = "nodes", .type = ARG_LABELS, .meta = "LIST"},
    {.key = "rigid", .type = ARG_NUM, .dim = "Hz", .lo = 0, .hi = 1e3, .meta = "HZ"},
    {0},
};

const dva_cmd_entry cmd_load_model_entry = {
    .name = "load model",
    .summary =
        "read a modal model from a file (dva, CSV, CalculiX, Nastran punch or OP2, universal file)",
    .help = "The format comes from 'format', else the extension (.dvm .model: dva's own text;\n"
            ".csv; .frd (+ .dat); .pch; .op2; .unv .uff; .dvam), else the file's first bytes.\n"
            "FILE2 is a second file where the format takes one: the mode table of a CSV model,\n"
            "the .dat eigenvalue table of a .frd, node coordinates 'LABEL X Y Z' for a .pch,\n"
            "shapes apart from the mesh for universal files.\n"
            "  dof z|x|y     the translation the shapes are taken in (default z); rx|ry|rz a\n"
            "                rotation (universal files with 6-DOF shapes, Nastran punch and\n"
            "                OP2 files (R1-R3), dva and CSV models:\n"
            "                phi in rad, absorbers then act as rotational ones: m a moment of\n"
            "                inertia in kg m^2, k in N m/rad)\n"
            "  units SI|mm   coordinates in metres (default) or millimetres; mm-t-s: a solver\n"
            "                model in mm, tonne, s (coordinates /1000, modal masses x1000)\n"
            "  modes RANGE   keep these modes of the file (1..10, 2,4,6)\n"
            "  nodes LIST    keep these nodes (labels)\n"
            "  rigid HZ      modes with |f| below HZ (default 0.01 Hz), and the small negative\n"
            "                eigenvalues solvers print for them, are rigid-body modes: kept at\n"
            "                0 Hz with one note giving their number\n"
            "Missing or zero modal masses load with a warning: shapes are taken as\n"
            "mass-normalised (M = 1); 'model' shows it. If the load fails nothing changes.\n"
            "The formats are described in dva(5), FILE FORMATS.\n"
            "Example: load model bridge.frd bridge.dat units mm-t-s modes 1..12",
    .args = load_model_args,
    .flags = CMD_DESIGN | CMD_LONG,
    .exec = exec_load_model,
};

static int exec_load_residual(dva_ctx *c)
{
	if (dva_need_modes(c, NULL,
	                   "retained modes to add a residual to (measured FRFs hold it already)"))
		return -1;
	if (dva_need_model(c))
		return -1;
	dva_load_opts o;
	long *nodes = NULL;
	if (fill_opts(c, &o, &nodes))
		return -1;
	/* for a static .frd, 'nodes' lists the loaded node of each step */
	o.load_nodes = o.nodes;
	o.nload_nodes = o.nnodes;
	o.nodes = NULL;
	o.nnodes = 0;
	o.dof = c->s->model->dof;
	const char *path = dva_str(c, "file", "");
	dva_model *m = dva_io_load_residual(c->s->model, path, &o, c->e);
	free(nodes);
	if (!m)
		return dva_fail(c, "file", "%s", c->e->msg);
	dva_session_replace_model(c->s, m);
	dva_session_model_cmd(c->s, c->cl->text);
	double lo = INFINITY, hi = 0;
	for (size_t a = 0; a < m->nr; a++) {
		lo = fmin(lo, m->resid[a * m->nr + a]);
		hi = fmax(hi, m->resid[a * m->nr + a]);
	}
	dva_out(c->s,
	        "residual flexibility at %zu nodes (diagonal %.4g .. %.4g m/N after the %zu "
	        "retained modes)\n",
	        m->nr, lo, hi, m->nm);
	return 0;
}

static const dva_argspec load_residual_args[] = {
    {.key = "file",
     .type = ARG_FILE,
     .flags = ARG_POSITIONAL | ARG_REQUIRED | ARG_READ,
     .meta = "FILE"},
    {.key = "format", .type = ARG_CHOICE, .choices = "csv|frd"},
    {.key = "units", .type = ARG_CHOICE, .choices = "SI|mm|mm-t-s"},
    {.key = "nodes", .type = ARG_LABELS, .meta = "LIST"},
    {0},
};

const dva_cmd_entry cmd_load_residual_entry = {
    .name = "load residual",
    .summary = "add the static flexibility of the truncated modes at a few nodes",
    .help = "FILE holds the static flexibility matrix G (m/N) of the whole structure at a few\n"
            "nodes: a CSV matrix (header 'label,L1,L2,...', then one row per label in that\n"
            "order), or the long form, rows 'node_i,node_j,g' (a header of words allowed;\n"
            "one triangle is enough), or a CalculiX .frd of static steps, step k with a unit\n"
            "load at the k-th node of 'nodes LIST' in the model's dof. dva subtracts the\n"
            "retained modes' static\n"
            "part, sum_j phi_j(a) phi_j(b) / (M_j w_j^2), and both solvers add the remainder to\n"
            "the receptance between those nodes. 'units mm' or 'mm-t-s': G in mm/N. On a model\n"
            "with rigid-body modes G is the elastic (inertia-relief) flexibility.\n"
            "Example: load residual flex.csv",
    .args = load_residual_args,
    .flags = CMD_DESIGN,
    .exec = exec_load_residual,
};

static int exec_export_model(dva_ctx *c)
{
	if (dva_need_modes(c, NULL,
	                   "a model with modes to write (export frf writes the responses)"))
		return -1;
	if (dva_need_model(c))
		return -1;
	const char *path = dva_str(c, "file", "");
	const char *fmt = dva_str(c, "format", NULL);
	if (dva_io_export_model(c->s->model, path, fmt, c->e))
		return dva_fail(c, fmt && strstr(c->e->msg, "format") ? "format" : "file", "%s",
		                c->e->msg);
	const dva_model *m = c->s->model;
	dva_out(c->s, "wrote %s (%zu nodes, %zu modes%s)\n", path, m->nn, m->nm,
	        m->nr ? ", residual" : "");
	return 0;
}

static const dva_argspec export_model_args[] = {
    {.key = "file", .type = ARG_FILE, .flags = ARG_POSITIONAL | ARG_REQUIRED, .meta = "FILE"},
    {.key = "format", .type = ARG_WORD, .meta = "dva|csv|frd|pch|uff|dvam"},
    {0},
};

const dva_cmd_entry cmd_export_model_entry = {
    .name = "export model",
    .summary = "write the model (dva text by default; CSV, .frd, .pch, .unv, .dvam by extension)",
    .help = "The format comes from 'format' or the extension: .dvm (dva's own text, every\n"
            "number with 17 digits so it loads back bit for bit, with the residual), .csv\n"
            "(the same content as tables), .frd (CalculiX layout, 6 digits, shapes\n"
            "mass-normalised), .pch (Nastran punch, 7 digits, mass-normalised), and the\n"
            "universal-file formats. The file is written atomically.\n"
            "Example: export model plate.dvm",
    .args = export_model_args,
    .flags = CMD_NOJOURNAL,
    .exec = exec_export_model,
};
