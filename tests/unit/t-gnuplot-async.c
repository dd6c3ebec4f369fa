/* Window redraws that do not wait for gnuplot (dva_gp_plot.async), against a
 * stand-in gnuplot that takes its time over each script: while one redraw is
 * drawn only the newest asked for meanwhile follows it (the others are
 * dropped, never sent), the last one asked for is always drawn, an error
 * gnuplot reports about one comes back through dva_gp_pump, and a
 * synchronous draw waits for the redraw on its way and drops the queued one.
 * The stand-in logs the title of every script it receives, in order; like
 * gnuplot's load of /dev/fd/3 it opens the script pipe anew (a blocking
 * reader), since dva's own end of it is non-blocking. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "tap.h"
#include "ui/gnuplot.h"

static char dir[] = "/tmp/t-gnuplot-async-XXXXXX";
static char logp[300];

/* answers the marker protocol; prints the terminals it has; sleeps 0.3 s over
 * each plot script; a script naming ERRME gets an error on stderr */
static const char fake[] =
    "#!/bin/sh\n"
    "while IFS= read -r line; do\n"
    "  case \"$line\" in\n"
    "  \"load '/dev/fd/3'\")\n"
    "    plot=0; err=0\n"
    "    while IFS= read -r l; do\n"
    "      [ \"$l\" = exit ] && break\n"
    "      case \"$l\" in\n"
    "      'print GPVAL_TERMINALS') echo 'dumb x11 png' ;;\n"
    "      'set title '*) plot=1; echo \"$l\" >>\"$FAKE_GP_LOG\" ;;\n"
    "      esac\n"
    "      case \"$l\" in *ERRME*) err=1 ;; esac\n"
    "    done </dev/fd/3\n"
    "    [ $plot = 1 ] && sleep 0.3\n"
    "    [ $err = 1 ] && echo '         line 0: ERRME is not a command' >&2\n"
    "    ;;\n"
    "  \"print '\"*) echo \"$line\" | sed \"s/^print '//; s/'$//\" ;;\n"
    "  \"printerr '\"*) echo \"$line\" | sed \"s/^printerr '//; s/'$//\" >&2 ;;\n"
    "  quit) exit 0 ;;\n"
    "  esac\n"
    "done\n";

static char *slurp(const char *path)
{
	static char big[65536];
	big[0] = 0;
	FILE *f = fopen(path, "r");
	if (!f)
		return big;
	size_t n = fread(big, 1, sizeof big - 1, f);
	big[n] = 0;
	fclose(f);
	return big;
}

static int draw(dva_gp *g, const char *title, int async, dva_err *e)
{
	static const double x[] = {1, 2, 3}, y[] = {1, 4, 9};
	dva_series s = {"s", x, y, 3};
	dva_gp_plot p = {.title = title, .s = &s, .ns = 1, .target = DVA_GP_WINDOW, .async = async};
	int win = 0;
	return dva_gp_draw(g, &p, NULL, &win, e);
}

/* pumps until nothing is pending (at most 20 s); the message of an error, if one came */
static void settle(dva_gp *g, char *msg, size_t len)
{
	msg[0] = 0;
	for (int i = 0; i < 4000 && dva_gp_pending(g); i++) {
		char m[DVA_ERRLEN];
		if (dva_gp_pump(g, m, sizeof m))
			snprintf(msg, len, "%s", m);
		struct timespec ts = {0, 5 * 1000 * 1000};
		nanosleep(&ts, NULL);
	}
	char m[DVA_ERRLEN];
	if (dva_gp_pump(g, m, sizeof m))
		snprintf(msg, len, "%s", m);
}

int main(void)
{
	if (!mkdtemp(dir))
		return 1;
	char exe[300], path[8192];
	snprintf(exe, sizeof exe, "%s/gnuplot", dir);
	FILE *f = fopen(exe, "w");
	fputs(fake, f);
	fclose(f);
	chmod(exe, 0755);
	snprintf(logp, sizeof logp, "%s/titles", dir);
	setenv("FAKE_GP_LOG", logp, 1);
	snprintf(path, sizeof path, "%s:%s", dir, getenv("PATH") ? getenv("PATH") : "/bin");
	setenv("PATH", path, 1);
	setenv("DISPLAY", ":dva-test", 1);
	unsetenv("DVA_GNUPLOT_TERM");
	dva_err e;
	dva_gp *g = dva_gp_start(&e);
	if (!ok(g != NULL, "the stand-in gnuplot starts (%s)", g ? "" : e.msg))
		return done_testing();
	ok(dva_gp_window_term(g) && !strcmp(dva_gp_window_term(g), "x11"),
	   "it offers a window terminal (x11)");
	ok(draw(g, "frame 0", 0, &e) == 0, "a synchronous window draw (%s)", e.msg);
	int all = 1;
	for (int k = 1; k <= 6; k++) {
		char t[32];
		snprintf(t, sizeof t, "frame %d", k);
		all &= draw(g, t, 1, &e) == 0;
	}
	ok(all && dva_gp_pending(g),
	   "six redraws asked for while the first is drawn: on their way");
	char msg[DVA_ERRLEN];
	settle(g, msg, sizeof msg);
	unsigned long sent, dropped;
	dva_gp_frames(g, &sent, &dropped);
	ok(sent == 2 && dropped == 4 && !msg[0],
	   "two sent (the first and the newest), four dropped (%lu, %lu)%s%s", sent, dropped,
	   msg[0] ? ": " : "", msg);
	const char *want = "set title 'frame 0'\nset title 'frame 1'\nset title 'frame 6'\n";
	ok(!strcmp(slurp(logp), want), "gnuplot received frames 0, 1 and 6, in order:\n%s",
	   slurp(logp));
	ok(draw(g, "ERRME", 1, &e) == 0, "a redraw gnuplot will refuse returns at once");
	settle(g, msg, sizeof msg);
	ok(strstr(msg, "ERRME is not a command") != NULL, "its error comes through the pump: %s",
	   msg);
	/* a synchronous draw behind a redraw on its way and a queued one */
	draw(g, "frame 7", 1, &e);
	draw(g, "frame 8", 1, &e);
	ok(draw(g, "frame 9", 0, &e) == 0 && !dva_gp_pending(g),
	   "a synchronous draw waits for the redraw on its way");
	const char *tail = strstr(slurp(logp), "'frame 7'");
	ok(tail && !strcmp(tail, "'frame 7'\nset title 'frame 9'\n"),
	   "and drops the queued one (frames 7, 9 received, not 8)");
	dva_gp_stop(g);
	char cmd[400];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		diag("could not remove %s", dir);
	return done_testing();
}
