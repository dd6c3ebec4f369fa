/* libFuzzer harness that runs each input as a script in a confined session:
 * the shell is off, every file argument must lie below a private temporary
 * directory (made the working directory, the search path and the state
 * directory), the work a command asks for is bounded (integers, durations,
 * and budgets of design evaluations, sweep points, grid points and memory:
 * DVA_CONFINED_* in session.h, so that a timeout is a hang rather than a slow
 * study), and gnuplot is out of reach (no PATH). Each input starts
 * from a fresh session and an empty directory. What it finds is kept as a
 * regression input under tests/fuzz/seed-exec and replayed by t-fuzz-exec. */
#define _GNU_SOURCE
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lang/session.h"

static char dir[] = "/tmp/dva-fuzz-exec-XXXXXX";

static void quiet_text(dva_frontend *fe, const char *text)
{
	(void)fe;
	(void)text;
}

static void quiet_table(dva_frontend *fe, const dva_session *s, const dva_table *t)
{
	(void)fe;
	(void)s;
	(void)t;
}

static int quiet_plot(dva_frontend *fe, dva_session *s, const char *how, const char *file,
                      const char *title, dva_err *e)
{
	(void)fe;
	(void)s;
	(void)how;
	(void)file;
	(void)title;
	(void)e;
	return 0;
}

/* Empties the directory after an input (files only: a confined session
 * cannot make directories). */
static void empty_dir(void)
{
	DIR *d = opendir(".");
	struct dirent *de;
	while (d && (de = readdir(d)))
		if (strcmp(de->d_name, ".") && strcmp(de->d_name, ".."))
			unlink(de->d_name);
	if (d)
		closedir(d);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	if (!mkdtemp(dir) || chdir(dir) != 0)
		abort();
	setenv("DVA_PATH", dir, 1);
	setenv("XDG_STATE_HOME", dir, 1);
	setenv("HOME", dir, 1);
	setenv("PATH", "/nonexistent", 1);
	unsetenv("DISPLAY");
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = malloc(size + 1);
	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = 0;
	dva_frontend fe = {
	    .print = quiet_text, .error = quiet_text, .table = quiet_table, .plot = quiet_plot};
	dva_session *s = dva_session_new(&fe);
	if (s) {
		s->confined = 1;
		s->allow_shell = 0;
		dva_run_opts o = {.keep_going = 1};
		dva_run_text(s, text, "fuzz", &o);
		dva_session_free(s);
	}
	free(text);
	empty_dir();
	return 0;
}
