/* plot: the session's curves (bare, with absorbers, stored sweep curves, or
 * a stored time set such as Cc(t)) as an ASCII/braille picture or through
 * gnuplot; the frontend draws. plot map and plot mode draw values at the
 * mesh nodes (fieldspec.h); the frontend draws those too. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "fieldspec.h"
#include "session.h"

static const dva_argspec plot_args[] = {
    {.key = "with",
     .type = ARG_CHOICE,
     .nmin = 1,
     .nmax = 1,
     .choices = "ascii|gnuplot",
     .meta = "ascii|gnuplot"},
    {.key = "to", .type = ARG_FILE, .nmin = 1, .nmax = 1, .meta = "FILE"},
    {.key = "title", .type = ARG_WORD, .nmin = 1, .nmax = 1, .meta = "TEXT"},
    {.key = "map", .type = ARG_FLAG, .group = "what"},
    {.key = "mode",
     .type = ARG_INT,
     .nmin = 1,
     .nmax = 1,
     .lo = 1,
     .hi = 1e9,
     .group = "what",
     .meta = "J"},
    {.key = NULL},
};

/* The absorbers as marks 1..9, A..Z over their nodes, and a line naming them. */
static size_t absorber_marks(const dva_session *s, const size_t *node_of, size_t n,
                             dva_field_mark *mk, size_t max, char *legend, size_t len)
{
	size_t k = 0, used = 0;
	legend[0] = 0;
	for (size_t i = 0; i < s->na && k < max && k < 35; i++) {
		char ch = k < 9 ? (char)('1' + k) : (char)('A' + (k - 9));
		size_t p = n;
		for (size_t q = 0; q < n; q++)
			if (node_of ? node_of[q] == s->abs[i].node : q == s->abs[i].node) {
				p = q;
				break;
			}
		if (p == n)
			continue;
		mk[k++] = (dva_field_mark){p, ch};
		int w = snprintf(legend + used, len - used, "%s%c %s%s",
		                 used ? ", " : "absorbers: ", ch, s->abs[i].name,
		                 s->abs[i].on ? "" : " (off)");
		if (w < 0 || (size_t)w >= len - used)
			break;
		used += (size_t)w;
	}
	return k;
}

/* The model's mesh edges as coordinate pairs (fieldspec.h); *edge NULL and
 * *n 0 when the model has no mesh. */
static int mesh_edges(const dva_model *m, double **edge, size_t *n, dva_err *e)
{
	size_t *pairs = NULL;
	*edge = NULL;
	if (dva_mesh_edges(&m->mesh, &pairs, n, e))
		return -1;
	if (!*n)
		return 0;
	double *xy = malloc(6 * *n * sizeof *xy);
	if (!xy) {
		free(pairs);
		return dva_err_set(e, "out of memory");
	}
	for (size_t k = 0; k < *n; k++)
		for (int end = 0; end < 2; end++) {
			const dva_node *d = &m->nodes[pairs[2 * k + (size_t)end]];
			double *q = xy + 6 * k + 3 * end;
			q[0] = d->x, q[1] = d->y, q[2] = d->z;
		}
	free(pairs);
	*edge = xy;
	return 0;
}

static int plot_field(dva_ctx *c)
{
	dva_session *s = c->s;
	if (!s->fe || !s->fe->field_plot)
		return dva_fail(c, NULL, "this frontend cannot plot");
	const char *file = dva_str(c, "to", NULL), *how = dva_str(c, "with", NULL);
	const dva_model *m;
	size_t n;
	const size_t *node_of = NULL;
	const double *val;
	double *own = NULL;
	char what[64], title[300];
	int diverging;
	if (dva_has(c, "map")) {
		if (!s->map)
			return dva_fail(c, "map", "no placement map yet: run sweep map first");
		m = s->map->model, n = s->map->n, node_of = s->map->node, val = s->map->value,
		diverging = 0;
		snprintf(what, sizeof what, "reduction %%");
		snprintf(title, sizeof title, "%s: best node %ld, %.1f %%", s->map->title,
		         m->nodes[node_of[s->map->best]].label, val[s->map->best]);
	} else {
		size_t j;
		if (dva_need_model(c) < 0 || dva_arg_mode(c, "mode", &j))
			return -1;
		m = s->model, n = m->nn, diverging = 1;
		own = malloc(n * sizeof *own);
		if (!own)
			return dva_fail(c, NULL, "out of memory");
		double pm = dva_model_phimax(m, j);
		for (size_t i = 0; i < n; i++)
			own[i] = pm > 0 ? dva_model_phi(m, i, j) / pm : 0;
		val = own;
		snprintf(what, sizeof what, "phi / max|phi|");
		snprintf(title, sizeof title,
		         "mode %zu at %.6g Hz (modal mass %.6g kg), antinode node %ld", j + 1,
		         m->freq[j], m->mass[j], m->nodes[dva_model_antinode(m, j)].label);
	}
	if (dva_has(c, "title"))
		snprintf(title, sizeof title, "%s", dva_str(c, "title", ""));
	double *xyz = malloc(3 * n * sizeof *xyz);
	dva_field_mark *mk = malloc(37 * sizeof *mk);
	if (!xyz || !mk) {
		free(own), free(xyz), free(mk);
		return dva_fail(c, NULL, "out of memory");
	}
	for (size_t q = 0; q < n; q++) {
		const dva_node *d = &m->nodes[node_of ? node_of[q] : q];
		xyz[q] = d->x, xyz[n + q] = d->y, xyz[2 * n + q] = d->z;
	}
	char legend[400];
	size_t nmk = 0;
	if (m == s->model)
		nmk = absorber_marks(s, node_of, n, mk, 36, legend, sizeof legend);
	else
		snprintf(legend, sizeof legend,
		         "(the map belongs to an earlier model: no absorbers shown)");
	if (node_of) {
		mk[nmk++] = (dva_field_mark){s->map->best, '*'};
		size_t u = strlen(legend);
		snprintf(legend + u, sizeof legend - u, "%s* the best place", u ? "; " : "");
	}
	double *edge = NULL;
	size_t nedge = 0;
	if (mesh_edges(m, &edge, &nedge, c->e)) {
		free(own), free(xyz), free(mk);
		return dva_fail(c, NULL, "%s", c->e->msg);
	}
	int w = 78, h = 24;
	if (!file && s->fe && s->fe->text_size)
		s->fe->text_size(s->fe, &w, &h);
	dva_field_spec sp = {.width = w,
	                     .height = h,
	                     .title = title,
	                     .x = xyz,
	                     .y = xyz + n,
	                     .z = xyz + 2 * n,
	                     .v = val,
	                     .n = n,
	                     .diverging = diverging,
	                     .what = what,
	                     .mark = mk,
	                     .nmark = nmk,
	                     .marks_legend = legend[0] ? legend : NULL,
	                     .edge = edge,
	                     .nedge = nedge};
	dva_err e = {{0}};
	int rc = s->fe->field_plot(s->fe, &sp, how, file, &e);
	free(own), free(xyz), free(mk), free(edge);
	if (rc < 0) {
		const char *key = strstr(e.msg, "control character") ? "title"
		                  : file                             ? "to"
		                  : how                              ? "with"
		                                                     : NULL;
		return dva_fail(c, key && dva_has(c, key) ? key : NULL, "%s", e.msg);
	}
	return 0;
}

static int plot_exec(dva_ctx *c)
{
	/* a stored time set (Cc) needs no model: a signal at the output has none */
	if (dva_session_curve_kind(c->s) != DVA_CURVE_TIME && dva_need_model(c) < 0)
		return -1;
	dva_session *s = c->s;
	if (dva_has(c, "map") || dva_has(c, "mode"))
		return plot_field(c);
	if (!s->fe || !s->fe->plot)
		return dva_fail(c, NULL, "this frontend cannot plot");
	const char *file = dva_str(c, "to", NULL), *title = dva_str(c, "title", NULL);
	const char *how = dva_str(c, "with", NULL);
	dva_err e = {{0}};
	if (s->fe->plot(s->fe, s, how, file, title, &e) < 0) {
		const char *key = strstr(e.msg, "control character") ? "title"
		                  : file                             ? "to"
		                  : dva_has(c, "with")               ? "with"
		                                                     : NULL;
		if (key && !dva_has(c, key))
			key = NULL;
		return dva_fail(c, key, "%s", e.msg);
	}
	return 0;
}

const dva_cmd_entry cmd_plot_entry = {
    .name = "plot",
    .summary = "plot the response (bare, with absorbers, stored curves) or the stored Cc(t)",
    .help = "Draws the response magnitude over the frequency grid: the structure without\n"
            "absorbers, with the active ones, and the curves a sweep stored. The band is\n"
            "shaded; the y axis is logarithmic, the x axis follows `freq ... log`.\n"
            "After `comfort method cc` the stored curves are Cc(t): then plot draws them\n"
            "alone, against time in s on a linear m/s^2 axis, until a design change, a new\n"
            "signal, a sweep, `curves keep` or `curves clear` drops them.\n"
            "  with ascii    braille dots on a UTF-8 terminal, ASCII otherwise (the default)\n"
            "  with gnuplot  a live window where there is a display (qt, wxt or x11, or\n"
            "                DVA_GNUPLOT_TERM): every change of the design redraws it\n"
            "                through the same gnuplot; else gnuplot's dumb terminal\n"
            "  to FILE       FILE.txt (ascii), FILE.png, FILE.svg or FILE.pdf (gnuplot);\n"
            "                written atomically\n"
            "  title TEXT    shown as plain text; control characters are refused\n"
            "Without gnuplot on PATH: a message and the ASCII plot.\n"
            "  map           the last sweep map over the mesh: the peak reduction at\n"
            "                each node tried (levels .:-=+x#%@ low to high), the best\n"
            "                place *, absorbers 1..9 A..Z; as text, or coloured by gnuplot\n"
            "                (with gnuplot: the window; to FILE.png|svg|pdf)\n"
            "  mode J        mode J's shape over the mesh, phi / max|phi|: o O @ where\n"
            "                it is positive, - = # negative, . near its node lines\n"
            "Under map and mode the model's mesh is drawn (its elements' edges and trace\n"
            "lines, each edge once; `model` counts them): gnuplot draws every edge as a\n"
            "grey line under the values; the text picture draws the edges as _ | / \\ in\n"
            "the cells no value fills (the outline, openings, trace lines between\n"
            "measured points) and says when the values cover them all.",
    .args = plot_args,
    .flags = CMD_NOJOURNAL | CMD_LINES,
    .exec = plot_exec,
};
