/* catalogue FILE.csv | none: the parts absorbers are built from (the reader
 * in src/io/catalogue.c; optimize snaps to them, cmd-design.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../io/io.h"
#include "print.h"

static int exec_catalogue(dva_ctx *c)
{
	dva_session *s = c->s;
	const char *path = dva_str(c, "file", NULL);
	if (!path) {
		if (!s->cat.path[0]) {
			dva_out(s, "catalogue: none (catalogue FILE.csv)\n");
			return 0;
		}
		dva_out(
		    s, "catalogue %s: %zu masses (%.4g .. %.4g kg), %zu springs (%.4g .. %.4g N/m)",
		    s->cat.path, s->cat.n[DVA_CAT_M], s->cat.v[DVA_CAT_M][0],
		    s->cat.v[DVA_CAT_M][s->cat.n[DVA_CAT_M] - 1], s->cat.n[DVA_CAT_K],
		    s->cat.v[DVA_CAT_K][0], s->cat.v[DVA_CAT_K][s->cat.n[DVA_CAT_K] - 1]);
		if (s->cat.n[DVA_CAT_C])
			dva_out(s, ", %zu dampers (%.4g .. %.4g N s/m)\n", s->cat.n[DVA_CAT_C],
			        s->cat.v[DVA_CAT_C][0],
			        s->cat.v[DVA_CAT_C][s->cat.n[DVA_CAT_C] - 1]);
		else
			dva_out(s, ", no dampers (c free)\n");
		return 0;
	}
	if (!strcmp(path, "none")) {
		memset(&s->cat, 0, sizeof s->cat);
		return 0;
	}
	dva_catalogue *k = malloc(sizeof *k);
	if (!k)
		return dva_fail(c, NULL, "out of memory");
	if (dva_io_load_catalogue(path, k, c->e)) {
		free(k);
		return dva_fail(c, "file", "%s", c->e->msg);
	}
	s->cat = *k;
	free(k);
	dva_out(s, "catalogue: %zu masses, %zu springs, %zu dampers from %s\n", s->cat.n[DVA_CAT_M],
	        s->cat.n[DVA_CAT_K], s->cat.n[DVA_CAT_C], path);
	return 0;
}

static const dva_argspec catalogue_args[] = {
    {.key = "file", .type = ARG_FILE, .flags = ARG_POSITIONAL | ARG_READ, .meta = "FILE.csv|none"},
    {0},
};

const dva_cmd_entry cmd_catalogue_entry = {
    .name = "catalogue",
    .summary = "the masses, springs and dampers absorbers can be built from (optimize snaps)",
    .help = "A CSV file whose header names the columns m (or mass, mass_kg; kg), k (stiffness,\n"
            "k_n_per_m; N/m) and optionally c (damping, c_ns_per_m; N s/m); other columns\n"
            "are ignored; below it the values you can buy, one per cell (a column may be\n"
            "shorter than the others; # starts a comment). Masses, springs and dampers are\n"
            "combined freely. Then optimize returns absorbers whose m, k (and c when the\n"
            "catalogue has dampers; else c keeps the continuous optimum's damping ratio) are\n"
            "catalogue values: the continuous optimum first, then every combination, within\n"
            "the mass budget, of each absorber's 2 masses nearest its optimum, for each the\n"
            "3 springs nearest its tuning and the 2 dampers nearest its damping ratio (log\n"
            "scale; fewer when the combinations would pass 20000), each evaluated exactly,\n"
            "the out-of-band rule and the limits first. The search is local: with masses\n"
            "far apart give vary freq,zeta,mass. dva list shows\n"
            "each absorber's catalogue lines (m:LINE k:LINE c:LINE). optimize ... continuous\n"
            "keeps the continuous optimum. catalogue none drops it; catalogue alone prints it.\n"
            "A bad file: FILE:LINE:COL and the catalogue unchanged.\n"
            "Example: catalogue parts.csv",
    .args = catalogue_args,
    .flags = CMD_DESIGN,
    .exec = exec_catalogue,
};
