/* Replays the execution fuzzer's regression inputs (tests/fuzz/crash-exec)
 * through its harness: each runs to its end in a confined session without a
 * crash (in the sanitizer build, without a report), and the confinement
 * holds: nothing is written outside the session's directory and the shell
 * never runs. */
#include <dirent.h>
#include <stdio.h>
#include <sys/stat.h>

#include "../fuzz/fuzz-exec.c"
#include "tap.h"

static int exists(const char *p)
{
	struct stat st;
	return stat(p, &st) == 0;
}

/* what a confined session prints and reports, for the budget checks */
static char said[1 << 16];
static void keep_text(dva_frontend *fe, const char *text)
{
	(void)fe;
	size_t n = strlen(said);
	snprintf(said + n, sizeof said - n, "%s", text);
}

static void keep_title(dva_frontend *fe, const dva_session *s, const dva_table *t)
{
	(void)s;
	if (t->title)
		keep_text(fe, t->title);
}

static const char *confined_run(const char *script)
{
	said[0] = 0;
	dva_frontend fe = {
	    .print = keep_text, .error = keep_text, .table = keep_title, .plot = quiet_plot};
	dva_session *s = dva_session_new(&fe);
	if (!s)
		return said;
	s->confined = 1;
	s->allow_shell = 0;
	dva_run_opts o = {.keep_going = 1};
	dva_run_text(s, script, "budget", &o);
	dva_session_free(s);
	return said;
}

/* the budgets that make a confined session's every command short */
static void budgets(void)
{
	const char *plate = "model plate lx 1 ly 1 thickness 0.01 nx 11 ny 11 modes 20\n"
	                    "input node 13\noutput node 50\n"
	                    "dva add a node 61 mass 1 mode 1 tune denhartog\n"
	                    "dva add b node 40 mass 1 mode 2 tune denhartog\n";
	char script[2048];
	snprintf(script, sizeof script, "%soptimize starts 4 vary freq,zeta,node candidates all\n",
	         plate);
	const char *out = confined_run(script);
	const char *ev = strstr(out, "interrupted: best so far (");
	unsigned long nev = ev ? strtoul(ev + strlen("interrupted: best so far ("), NULL, 10) : 0;
	/* each start: its share, the starting design and the final report */
	/* the band's grid: 2000 points of the default grid in 24.5 .. 939 Hz */
	size_t share = dva_confined_evals(2000, 1, 4);
	if (!ok(ev && nev > 0 && nev <= 4 * (share + 2),
	        "optimize over 4 starts stops at the budget: %lu evaluations, 4 x %zu and the "
	        "reports (unconfined: about 16800)",
	        nev, share))
		diag("%s", out);
	snprintf(script, sizeof script, "%ssweep map retune optimize\n", plate);
	out = confined_run(script);
	ok(strstr(out, "sweep map") && !strstr(out, "budget:"),
	   "an optimising placement map over 121 nodes runs to its table (each point's optimiser "
	   "on its share of the budget)");
	out = confined_run("freq 1 100 step 0.01\n");
	ok(strstr(out, "a confined session takes grids up to 2000 points (this is 9901)") != NULL,
	   "a grid past 2000 points is refused");
	out = confined_run("model plate lx 1 ly 1 thickness 0.01 nx 250 ny 250 modes 200\n");
	ok(strstr(out, "model plate: needs") && strstr(out, "(a confined session)"),
	   "a plate of 250 x 250 nodes x 200 modes is past the memory a confined job may take");
	out = confined_run("model plate lx 10 ly 10 thickness 0.001 nx 3 ny 3 fmax 100000\n");
	if (!ok(strstr(out, "plate, 9 nodes, 256 modes") != NULL,
	        "a plate bounded by fmax alone keeps at most 256 modes"))
		diag("%s", out);
	snprintf(script, sizeof script,
	         "model plate lx 1 ly 1 thickness 0.01 nx 25 ny 25 modes 5\ninput node 13\n"
	         "output node 50\ndva add a node 61 mass 1 mode 1 tune denhartog\nsweep map\n");
	out = confined_run(script);
	ok(strstr(out, "a confined session sweeps up to 400 points (this is 625)") != NULL,
	   "a sweep of 625 points is refused");
}

int main(void)
{
	const char *src = getenv("DVA_SRCDIR");
	char inputs[4096];
	snprintf(inputs, sizeof inputs, "%s/tests/fuzz/crash-exec", src ? src : ".");
	DIR *d = opendir(inputs);
	if (!d) {
		ok(0, "%s: cannot open", inputs);
		return done_testing();
	}
	int argc = 0;
	char **argv = NULL;
	LLVMFuzzerInitialize(&argc, &argv);
	struct dirent *de;
	while ((de = readdir(d))) {
		if (de->d_name[0] == '.')
			continue;
		char p[8192];
		snprintf(p, sizeof p, "%s/%s", inputs, de->d_name);
		FILE *f = fopen(p, "rb");
		if (!f)
			continue;
		static uint8_t buf[1 << 20];
		size_t n = fread(buf, 1, sizeof buf, f);
		fclose(f);
		LLVMFuzzerTestOneInput(buf, n);
		ok(1, "%s ran to its end", de->d_name);
	}
	closedir(d);
	ok(!exists("/tmp/dva-fuzz-exec-escape.csv") && !exists("/tmp/dva-fuzz-exec-escape.dva"),
	   "absolute paths were refused (no file written outside)");
	char up[8200];
	snprintf(up, sizeof up, "%s/../dva-fuzz-exec-escape.csv", dir);
	ok(!exists(up), "'..' was refused");
	ok(!exists("/tmp/dva-fuzz-exec-escape-shell"), "the shell never ran");
	budgets();
	if (chdir("/") == 0)
		rmdir(dir);
	return done_testing();
}
