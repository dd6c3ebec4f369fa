/* The io dispatcher: picks a model format by name, extension or content,
 * calls its reader or writer, and writes files atomically (a temporary file
 * in the same directory, fsync, rename) so a failed export never leaves a
 * half-written file behind. */
#define _GNU_SOURCE
#include "iofmt.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

static const dva_format formats[] = {
#define DVA_FORMAT(n, x, l, w, s) {n, x, l, w, s},
#include "formats.def"
#undef DVA_FORMAT
    {NULL, NULL, NULL, NULL, NULL},
};

void dva_load_opts_init(dva_load_opts *o)
{
	memset(o, 0, sizeof *o);
	o->dof = 'z';
	o->length_unit = 1.0;
	o->mass_unit = 1.0;
	o->rigid_hz = DVA_RIGID_HZ;
}

const dva_format *dva_io_format_by_name(const char *name)
{
	for (const dva_format *f = formats; f->name; f++)
		if (!strcasecmp(f->name, name))
			return f;
	/* a few other names people use */
	if (!strcasecmp(name, "dvm") || !strcasecmp(name, "model") || !strcasecmp(name, "text"))
		return dva_io_format_by_name("dva");
	if (!strcasecmp(name, "calculix"))
		return dva_io_format_by_name("frd");
	if (!strcasecmp(name, "nastran") || !strcasecmp(name, "punch"))
		return dva_io_format_by_name("pch");
	if (!strcasecmp(name, "unv"))
		return dva_io_format_by_name("uff");
	return NULL;
}

/* The extension with its dot, or "" */
static const char *extension(const char *path)
{
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	const char *dot = strrchr(base, '.');
	return dot && dot != base ? dot : "";
}

static int ext_in(const char *ext, const char *list)
{
	size_t n = strlen(ext);
	if (!n)
		return 0;
	for (const char *p = list; *p;) {
		size_t k = strcspn(p, " ");
		if (k == n && !strncasecmp(p, ext, n))
			return 1;
		p += k;
		while (*p == ' ')
			p++;
	}
	return 0;
}

const dva_format *dva_io_format_by_ext(const char *path)
{
	const char *ext = extension(path);
	for (const dva_format *f = formats; f->name; f++)
		if (ext_in(ext, f->exts))
			return f;
	return NULL;
}

static const char *known_names(char *buf, size_t len)
{
	buf[0] = 0;
	for (const dva_format *f = formats; f->name; f++) {
		size_t k = strlen(buf);
		snprintf(buf + k, len - k, "%s%s", k ? " " : "", f->name);
	}
	return buf;
}

/* The offset of the first byte of s[0..n) that is not part of well-formed
 * UTF-8 (RFC 3629: no overlong forms, surrogates or code points past
 * U+10FFFF), or n when it is all well formed. */
size_t dva_utf8_bad(const unsigned char *s, size_t n)
{
	size_t i = 0;
	while (i < n) {
		unsigned c = s[i];
		size_t len;
		unsigned lo = 0x80, hi = 0xbf;
		if (c < 0x80) {
			i++;
			continue;
		} else if (c >= 0xc2 && c <= 0xdf) {
			len = 2;
		} else if (c >= 0xe0 && c <= 0xef) {
			len = 3;
			if (c == 0xe0)
				lo = 0xa0;
			else if (c == 0xed)
				hi = 0x9f;
		} else if (c >= 0xf0 && c <= 0xf4) {
			len = 4;
			if (c == 0xf0)
				lo = 0x90;
			else if (c == 0xf4)
				hi = 0x8f;
		} else {
			return i;
		}
		if (i + len > n || s[i + 1] < lo || s[i + 1] > hi)
			return i;
		for (size_t k = 2; k < len; k++)
			if (s[i + k] < 0x80 || s[i + k] > 0xbf)
				return i;
		i += len;
	}
	return n;
}

int dva_refuse_dir(const char *path, dva_err *e)
{
	struct stat st;
	if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
		return dva_err_set(e, "%s: is a directory (expected a file)", path);
	return 0;
}

static const dva_format *sniff(const char *path, dva_err *e)
{
	char head[4096];
	if (dva_refuse_dir(path, e) < 0)
		return NULL;
	FILE *f = fopen(path, "rb");
	if (!f) {
		dva_err_set(e, "%s: cannot open: %s", path, strerror(errno));
		return NULL;
	}
	size_t n = fread(head, 1, sizeof head - 1, f);
	fclose(f);
	head[n] = 0;
	if (n == 0) {
		dva_err_set(e, "%s:1: empty file (expected a model)", path);
		return NULL;
	}
	for (const dva_format *fm = formats; fm->name; fm++)
		if (fm->sniff && fm->load && fm->sniff(head, n))
			return fm;
	char names[256];
	dva_err_set(e, "%s: unknown model format (give one of: format %s)", path,
	            known_names(names, sizeof names));
	return NULL;
}

static const dva_format *pick(const char *path, const char *name, int for_write, dva_err *e)
{
	char names[256];
	const dva_format *f;
	if (name) {
		f = dva_io_format_by_name(name);
		if (!f)
			dva_err_set(e, "unknown format '%s' (known: %s)", name,
			            known_names(names, sizeof names));
		return f;
	}
	f = dva_io_format_by_ext(path);
	if (f || for_write) {
		if (!f)
			dva_err_set(
			    e, "%s: cannot tell the format from the extension '%s' (known: %s)",
			    path, extension(path), known_names(names, sizeof names));
		return f;
	}
	return sniff(path, e);
}

const char *dva_io_model_format(const char *path, const dva_load_opts *o, dva_err *e)
{
	const dva_format *f = pick(path, o ? o->format : NULL, 0, e);
	return f ? f->name : NULL;
}

dva_model *dva_io_load_model(const char *path, const char *path2, const dva_load_opts *o,
                             dva_err *e)
{
	dva_load_opts def;
	if (!o) {
		dva_load_opts_init(&def);
		o = &def;
	}
	if (!o->dof || !strchr("xyzXYZ", o->dof)) {
		dva_err_set(e, "dof must be x, y, z, rx, ry or rz");
		return NULL;
	}
	if (!(o->length_unit > 0)) {
		dva_err_set(e, "length unit must be positive");
		return NULL;
	}
	if (o->mode_lo < 0 || o->mode_hi < 0 || (o->mode_hi && o->mode_lo > o->mode_hi)) {
		dva_err_set(e, "bad mode range %ld..%ld", o->mode_lo, o->mode_hi);
		return NULL;
	}
	/* a CalculiX .dat (eigenvalue table) given first: the other file decides */
	const char *which = path;
	if (!o->format && path2 && !strcasecmp(extension(path), ".dat"))
		which = path2;
	const dva_format *f = pick(which, o->format, 0, e);
	if (!f)
		return NULL;
	if (!f->load) {
		dva_err_set(e, "%s: the %s format cannot be read", path, f->name);
		return NULL;
	}
	if (dva_dof_rotation(o->dof) && strcmp(f->name, "uff") && strcmp(f->name, "dva") &&
	    strcmp(f->name, "csv") && strcmp(f->name, "dvam") && strcmp(f->name, "pch") &&
	    strcmp(f->name, "op2")) {
		dva_err_set(e,
		            "%s: dof %s: rotations are read from universal files (6-DOF shapes), "
		            "Nastran punch and OP2 files (R1-R3) and dva or CSV models, not %s%s",
		            path, dva_dof_name(o->dof), f->name,
		            !strcmp(f->name, "frd") ? " (a CalculiX .frd holds the translations "
		                                      "D1-D3 of its expanded elements)"
		                                    : "");
		return NULL;
	}
	dva_model *m = f->load(path, path2, o, e);
	if (m && !m->source[0])
		snprintf(m->source, sizeof m->source, "%s%s%s", path, path2 ? " " : "",
		         path2 ? path2 : "");
	return m;
}

struct model_write {
	const dva_model *m;
	dva_fmt_write_fn fn;
};

static int write_model(FILE *f, const void *data, dva_err *e)
{
	const struct model_write *w = data;
	return w->fn(f, w->m, e);
}

int dva_io_export_model(const dva_model *m, const char *path, const char *format, dva_err *e)
{
	const dva_format *f = pick(path, format, 1, e);
	if (!f)
		return -1;
	if (!f->write)
		return dva_err_set(e, "%s: the %s format cannot be written", path, f->name);
	if (dva_dof_rotation(m->dof) && strcmp(f->name, "dva") && strcmp(f->name, "csv") &&
	    strcmp(f->name, "dvam"))
		return dva_err_set(e, "%s: a dof %s model is written as dva, CSV or dvam, not %s",
		                   path, dva_dof_name(m->dof), f->name);
	struct model_write w = {m, f->write};
	return dva_write_atomic(path, write_model, &w, e);
}

void dva_file_mode_for(int fd, const char *path)
{
	/* mkstemp makes 0600; give the file the mode a plain fopen would (or the
	 * mode of the file it replaces) */
	struct stat st;
	mode_t mode;
	if (stat(path, &st) == 0)
		mode = st.st_mode & 07777;
	else {
		mode_t um = umask(0);
		umask(um);
		mode = 0666 & ~um;
	}
	if (fchmod(fd, mode) != 0) {
		/* not fatal: the data matter more than the mode */
	}
}

/* A temporary file names the file it will become and the process that writes
 * it (".NAME.dva-tmp-PID-XXXXXX"), so that one left by a killed dva is found
 * and removed by the next write to NAME, and a user can tell what it is. */
int dva_tmp_name(const char *path, char **tmp, dva_err *e)
{
	const char *slash = strrchr(path, '/');
	int dirlen = slash ? (int)(slash - path) + 1 : 0;
	if (asprintf(tmp, "%.*s.%s.dva-tmp-%ld-XXXXXX", dirlen, path, path + dirlen,
	             (long)getpid()) < 0) {
		*tmp = NULL;
		return dva_err_set(e, "out of memory");
	}
	return 0;
}

void dva_tmp_sweep(const char *path)
{
	const char *slash = strrchr(path, '/');
	char *dir = slash ? strndup(path, (size_t)(slash - path) + 1) : strdup(".");
	if (!dir)
		return;
	const char *base = slash ? slash + 1 : path;
	char *prefix = NULL;
	if (asprintf(&prefix, ".%s.dva-tmp-", base) < 0) {
		free(dir);
		return;
	}
	size_t plen = strlen(prefix);
	DIR *d = opendir(dir);
	struct dirent *de;
	while (d && (de = readdir(d))) {
		if (strncmp(de->d_name, prefix, plen) != 0)
			continue;
		char *end = NULL;
		long pid = strtol(de->d_name + plen, &end, 10);
		if (pid <= 0 || !end || *end != '-')
			continue;
		/* only a writer that is gone: another dva may be writing NAME now */
		if (pid == (long)getpid() || kill((pid_t)pid, 0) == 0 || errno != ESRCH)
			continue;
		struct stat st;
		if (fstatat(dirfd(d), de->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
		    S_ISREG(st.st_mode) && st.st_uid == geteuid())
			unlinkat(dirfd(d), de->d_name, 0);
	}
	if (d)
		closedir(d);
	free(prefix);
	free(dir);
}

int dva_fsync_dir_of(const char *path)
{
	const char *slash = strrchr(path, '/');
	char *dir = slash ? strndup(path, slash == path ? 1 : (size_t)(slash - path)) : strdup(".");
	if (!dir)
		return -1;
	int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	free(dir);
	if (fd < 0)
		return -1;
	int rc = fsync(fd);
	close(fd);
	/* some file systems cannot sync a directory: the rename is done all the same */
	return rc == 0 || errno == EINVAL || errno == EROFS ? 0 : -1;
}

int dva_out_target(const char *path, char **real, int *direct, dva_err *e)
{
	*real = NULL;
	*direct = 0;
	struct stat lst, st;
	if (!*path)
		return dva_err_set(e, "an empty file name");
	if (lstat(path, &lst) != 0) {
		if (errno != ENOENT)
			return dva_err_set(e, "%s: %s", path, strerror(errno));
		*real = strdup(path);
		return *real ? 0 : dva_err_set(e, "out of memory");
	}
	if (S_ISLNK(lst.st_mode) && stat(path, &st) != 0)
		return dva_err_set(e, "%s: a symbolic link to nothing (%s): not followed", path,
		                   strerror(errno));
	if (!S_ISLNK(lst.st_mode))
		st = lst;
	if (S_ISDIR(st.st_mode))
		return dva_err_set(e, "%s: is a directory", path);
	if (!S_ISREG(st.st_mode)) {
		/* a device, a FIFO or a socket (/dev/stdout, a named pipe): written as it
		 * is, never replaced */
		*direct = 1;
		*real = strdup(path);
		return *real ? 0 : dva_err_set(e, "out of memory");
	}
	if (S_ISLNK(lst.st_mode)) {
		/* a link to a regular file: the file it points at is replaced, the link kept */
		*real = realpath(path, NULL);
		if (!*real)
			return dva_err_set(e, "%s: %s", path, strerror(errno));
		return 0;
	}
	*real = strdup(path);
	return *real ? 0 : dva_err_set(e, "out of memory");
}

int dva_write_atomic(const char *path, dva_write_fn fn, const void *data, dva_err *e)
{
	char *real = NULL, *tmp = NULL;
	int direct = 0;
	if (dva_out_target(path, &real, &direct, e) < 0)
		return -1;
	if (direct) {
		FILE *f = fopen(real, "w");
		free(real);
		if (!f)
			return dva_err_set(e, "%s: %s", path, strerror(errno));
		int rc = fn(f, data, e);
		if (rc == 0 && (fflush(f) != 0 || ferror(f)))
			rc = dva_err_set(e, "%s: write failed: %s", path, strerror(errno));
		if (fclose(f) != 0 && rc == 0)
			rc = dva_err_set(e, "%s: write failed: %s", path, strerror(errno));
		return rc;
	}
	dva_tmp_sweep(real);
	if (dva_tmp_name(real, &tmp, e) < 0) {
		free(real);
		return -1;
	}
	/* the temporary sits beside the target so that rename stays on one file system */
	int fd = mkstemp(tmp);
	if (fd < 0) {
		dva_err_set(e, "%s: cannot create a file there: %s", path, strerror(errno));
		free(tmp);
		free(real);
		return -1;
	}
	dva_file_mode_for(fd, real);
	FILE *f = fdopen(fd, "w");
	if (!f) {
		dva_err_set(e, "%s: %s", path, strerror(errno));
		close(fd);
		unlink(tmp);
		free(tmp);
		free(real);
		return -1;
	}
	int rc = fn(f, data, e);
	if (rc == 0 && (fflush(f) != 0 || ferror(f)))
		rc = dva_err_set(e, "%s: write failed: %s", path, strerror(errno));
	if (rc == 0 && fsync(fileno(f)) != 0 && errno != EINVAL)
		rc = dva_err_set(e, "%s: fsync failed: %s", path, strerror(errno));
	if (fclose(f) != 0 && rc == 0)
		rc = dva_err_set(e, "%s: write failed: %s", path, strerror(errno));
	if (rc == 0 && rename(tmp, real) != 0)
		rc = dva_err_set(e, "%s: cannot rename the written file into place: %s", path,
		                 strerror(errno));
	if (rc == 0 && dva_fsync_dir_of(real) != 0)
		rc = dva_err_set(e, "%s: fsync of its directory failed: %s", path, strerror(errno));
	if (rc != 0)
		unlink(tmp);
	free(tmp);
	free(real);
	return rc;
}

void dva_io_assume(dva_model *m, const char *what)
{
	size_t k = strlen(m->assumed);
	if (strstr(m->assumed, what))
		return;
	snprintf(m->assumed + k, sizeof m->assumed - k, "%s%s", k ? "; " : "", what);
}

static int put_text(FILE *f, const void *data, dva_err *e)
{
	if (fputs(data, f) == EOF)
		return dva_err_set(e, "write failed");
	return 0;
}

int dva_write_text(const char *path, const char *text, dva_err *e)
{
	return dva_write_atomic(path, put_text, text, e);
}
