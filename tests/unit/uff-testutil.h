/* Helpers of the universal-file tests: a scratch directory, writing test
 * files, collecting the reader's notes. */
#ifndef UFF_TESTUTIL_H
#define UFF_TESTUTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char tu_dir[256];

static inline const char *tu_mkdir(void)
{
	const char *t = getenv("TMPDIR");
	snprintf(tu_dir, sizeof tu_dir, "%s/dva-uff-XXXXXX", t && *t ? t : "/tmp");
	if (!mkdtemp(tu_dir)) {
		perror("mkdtemp");
		exit(2);
	}
	return tu_dir;
}

static inline void tu_rmdir(void)
{
	char cmd[300];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tu_dir);
	if (system(cmd)) {
	}
}

/* path of a file in the scratch directory (static buffer rotation) */
static inline const char *tu_path(const char *name)
{
	static char buf[8][300];
	static int k;
	char *p = buf[k++ & 7];
	snprintf(p, 300, "%s/%s", tu_dir, name);
	return p;
}

static inline const char *tu_write(const char *name, const char *text, size_t len)
{
	const char *p = tu_path(name);
	FILE *f = fopen(p, "wb");
	if (!f || fwrite(text, 1, len, f) != len || fclose(f)) {
		perror(p);
		exit(2);
	}
	/* the fuzz seeds are the files the tests write */
	const char *seeds = getenv("DVA_UFF_SEEDS");
	if (seeds && *seeds) {
		char q[600];
		snprintf(q, sizeof q, "%.400s/%.190s", seeds, name);
		FILE *g = fopen(q, "wb");
		if (g) {
			fwrite(text, 1, len, g);
			fclose(g);
		}
	}
	return p;
}

static inline const char *tu_writes(const char *name, const char *text)
{
	return tu_write(name, text, strlen(text));
}

typedef struct tu_notes {
	char text[8192];
	int n;
} tu_notes;

static inline void tu_note(void *data, const char *msg)
{
	tu_notes *t = data;
	size_t k = strlen(t->text);
	snprintf(t->text + k, sizeof t->text - k, "%s\n", msg);
	t->n++;
}

#endif
