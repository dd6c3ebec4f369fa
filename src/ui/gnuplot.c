/* gnuplot through pipes: spawning `gnuplot -` (interactive mode, so an error
 * does not end the process), a command/answer exchange synchronised by
 * marker lines on stdout and stderr, quoting, and the plot itself.
 *
 * Interactive gnuplot reads its standard input one byte per read(2), which
 * costs a third of a second for a plot of 4000 points on a busy machine. So
 * the commands and datablocks of an exchange go through a second pipe, which
 * gnuplot has as fd 3 and reads with `load '/dev/fd/3'` (buffered, like any
 * file); the script ends in `exit`, which ends that load and nothing else.
 * Standard input carries only the load and the markers. */
#define _GNU_SOURCE
#include "gnuplot.h"

#include "../io/io.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define GP_TIMEOUT_MS 20000

typedef struct buf {
	char *p;
	size_t n, cap;
} buf;

/* One command/answer exchange in flight: the script and the stdin lines
 * being written, what came back on stdout and stderr, and whether each
 * stream's marker has been seen. */
typedef struct xchg {
	int active;
	buf w; /* the script, ending in exit */
	size_t sent, tsent, tn;
	char mark[64], tail[320];
	buf out, err;
	int got_out, got_err;
	long deadline;
} xchg;

struct dva_gp {
	pid_t pid;
	int in, out, err;   /* our ends: gnuplot's stdin, stdout, stderr */
	int data_w, data_r; /* the script pipe (gnuplot's fd 3): both ends, non-blocking */
	unsigned seq;
	int window; /* -1 unknown, 0 none, 1 a window terminal exists */
	char wterm[16];
	/* a window redraw sent without waiting (dva_gp_plot.async), the newest
	 * one asked for meanwhile (older ones are dropped: only the newest is
	 * worth drawing), and what gnuplot said about one finished unseen */
	xchg x;
	char *queued;
	char late[DVA_ERRLEN];
	unsigned long frames_sent, frames_dropped;
};

static void xchg_free(xchg *x)
{
	free(x->w.p);
	free(x->out.p);
	free(x->err.p);
	memset(x, 0, sizeof *x);
}

static int buf_add(buf *b, const char *s, size_t k)
{
	if (b->n + k + 1 > b->cap) {
		size_t cap = b->cap ? b->cap : 4096;
		while (cap < b->n + k + 1)
			cap *= 2;
		char *p = realloc(b->p, cap);
		if (!p)
			return -1;
		b->p = p;
		b->cap = cap;
	}
	memcpy(b->p + b->n, s, k);
	b->n += k;
	b->p[b->n] = 0;
	return 0;
}

static int buf_printf(buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int buf_printf(buf *b, const char *fmt, ...)
{
	char tmp[512];
	va_list ap;
	va_start(ap, fmt);
	int k = vsnprintf(tmp, sizeof tmp, fmt, ap);
	va_end(ap);
	if (k < 0)
		return -1;
	if ((size_t)k < sizeof tmp)
		return buf_add(b, tmp, (size_t)k);
	char *big = malloc((size_t)k + 1);
	if (!big)
		return -1;
	va_start(ap, fmt);
	vsnprintf(big, (size_t)k + 1, fmt, ap);
	va_end(ap);
	int r = buf_add(b, big, (size_t)k);
	free(big);
	return r;
}

const char *dva_gp_find(char *out, size_t len)
{
	const char *path = getenv("PATH");
	if (!path || !*path)
		path = "/usr/bin:/bin";
	while (*path) {
		const char *colon = strchr(path, ':');
		size_t k = colon ? (size_t)(colon - path) : strlen(path);
		if (k > 0 && k + 9 < len) {
			snprintf(out, len, "%.*s/gnuplot", (int)k, path);
			struct stat st;
			if (stat(out, &st) == 0 && S_ISREG(st.st_mode) && access(out, X_OK) == 0)
				return out;
		}
		path += k;
		if (*path == ':')
			path++;
	}
	return NULL;
}

/* gnuplot 5.4 mis-reads runs of doubled quotes (a string that starts with a
 * quote, or two quotes in a row), so a quote is sent as the one-character
 * string "'" joined by the string operator: it's -> 'it'."'".'s'. Every other
 * character stays inside single quotes, where gnuplot expands neither
 * backquotes nor backslashes. */
int dva_gp_quote(const char *s, const char *what, char *out, size_t len, dva_err *e)
{
	size_t n = 0;
	int open = 0;
	for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
		if (*p < 0x20 || *p == 0x7f)
			return dva_err_set(
			    e, "%s holds a control character (code %u): refused for gnuplot", what,
			    *p);
		if (n + 8 >= len)
			return dva_err_set(e, "%s is too long for gnuplot", what);
		if (*p == '\'') {
			if (open)
				out[n++] = '\'';
			if (n)
				out[n++] = '.';
			memcpy(out + n, "\"'\"", 3);
			n += 3;
			open = 0;
			continue;
		}
		if (!open) {
			if (n)
				out[n++] = '.';
			out[n++] = '\'';
			open = 1;
		}
		out[n++] = (char)*p;
	}
	if (n + 3 >= len)
		return dva_err_set(e, "%s is too long for gnuplot", what);
	if (open)
		out[n++] = '\'';
	if (n == 0) {
		out[n++] = '\'';
		out[n++] = '\'';
	}
	out[n] = 0;
	return 0;
}

const char *dva_gp_file_term(const char *file)
{
	const char *dot = file ? strrchr(file, '.') : NULL;
	if (!dot)
		return NULL;
	if (!strcasecmp(dot, ".png"))
		return "pngcairo";
	if (!strcasecmp(dot, ".svg"))
		return "svg";
	if (!strcasecmp(dot, ".pdf"))
		return "pdfcairo";
	return NULL;
}

dva_gp *dva_gp_start(dva_err *e)
{
	char exe[4096];
	if (!dva_gp_find(exe, sizeof exe))
		return dva_err_set(
		           e, "gnuplot not found on PATH (install the Debian package gnuplot-nox)"),
		       NULL;
	int pin[2], pout[2], perr[2];
	if (pipe2(pin, O_CLOEXEC) < 0)
		return dva_err_set(e, "gnuplot: pipe: %s", strerror(errno)), NULL;
	if (pipe2(pout, O_CLOEXEC) < 0) {
		close(pin[0]);
		close(pin[1]);
		return dva_err_set(e, "gnuplot: pipe: %s", strerror(errno)), NULL;
	}
	if (pipe2(perr, O_CLOEXEC) < 0) {
		close(pin[0]);
		close(pin[1]);
		close(pout[0]);
		close(pout[1]);
		return dva_err_set(e, "gnuplot: pipe: %s", strerror(errno)), NULL;
	}
	int pdat[2];
	if (pipe2(pdat, O_CLOEXEC) < 0) {
		int k[6] = {pin[0], pin[1], pout[0], pout[1], perr[0], perr[1]};
		for (int i = 0; i < 6; i++)
			close(k[i]);
		return dva_err_set(e, "gnuplot: pipe: %s", strerror(errno)), NULL;
	}
	/* a dead gnuplot must give a write error, not kill dva */
	struct sigaction sa;
	if (sigaction(SIGPIPE, NULL, &sa) == 0 && sa.sa_handler == SIG_DFL)
		signal(SIGPIPE, SIG_IGN);
	pid_t pid = fork();
	if (pid < 0) {
		int k[8] = {pin[0], pin[1], pout[0], pout[1], perr[0], perr[1], pdat[0], pdat[1]};
		for (int i = 0; i < 8; i++)
			close(k[i]);
		return dva_err_set(e, "gnuplot: fork: %s", strerror(errno)), NULL;
	}
	if (pid == 0) {
		/* its own process group: Ctrl-C at dva's prompt is not for gnuplot */
		setpgid(0, 0);
		dup2(pin[0], 0);
		dup2(pout[1], 1);
		dup2(perr[1], 2);
		/* the script pipe as fd 3, kept across exec (dup2 onto itself would
		 * keep close-on-exec) */
		if (pdat[0] == 3)
			fcntl(3, F_SETFD, 0);
		else
			dup2(pdat[0], 3);
		signal(SIGPIPE, SIG_DFL);
		char *argv[] = {exe, "-", NULL};
		execv(exe, argv);
		_exit(127);
	}
	close(pin[0]);
	close(pout[1]);
	close(perr[1]);
	dva_gp *g = calloc(1, sizeof *g);
	if (!g) {
		close(pin[1]);
		close(pout[0]);
		close(perr[0]);
		close(pdat[0]);
		close(pdat[1]);
		kill(pid, SIGTERM);
		waitpid(pid, NULL, 0);
		return dva_err_set(e, "out of memory"), NULL;
	}
	g->pid = pid;
	g->in = pin[1];
	g->out = pout[0];
	g->err = perr[0];
	/* dva keeps the read end too, to drain what an error left unread */
	g->data_w = pdat[1];
	g->data_r = pdat[0];
	fcntl(g->data_w, F_SETFL, fcntl(g->data_w, F_GETFL) | O_NONBLOCK);
	fcntl(g->data_r, F_SETFL, fcntl(g->data_r, F_GETFL) | O_NONBLOCK);
	g->window = -1;
	return g;
}

void dva_gp_stop(dva_gp *g)
{
	if (!g)
		return;
	free(g->queued);
	xchg_free(&g->x);
	if (g->in >= 0) {
		if (write(g->in, "quit\n", 5) < 0) {
			/* already gone */
		}
		close(g->in);
	}
	/* give it a moment to leave on its own, then make sure */
	for (int i = 0; i < 50; i++) {
		if (waitpid(g->pid, NULL, WNOHANG) == g->pid) {
			g->pid = 0;
			break;
		}
		struct timespec ts = {0, 10 * 1000 * 1000};
		nanosleep(&ts, NULL);
	}
	if (g->pid) {
		kill(g->pid, SIGKILL);
		waitpid(g->pid, NULL, 0);
	}
	close(g->out);
	close(g->err);
	close(g->data_w);
	close(g->data_r);
	free(g);
}

int dva_gp_ok(const dva_gp *g)
{
	return g && g->in >= 0;
}

static long now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1000L + ts.tv_nsec / 1000000L;
}

/* Finds "\nMARK\n" (or MARK at the start) in b; cuts b there. */
static int cut_mark(buf *b, const char *mark)
{
	if (!b->p)
		return 0;
	size_t k = strlen(mark);
	for (char *p = b->p; (p = strstr(p, mark)) != NULL; p++) {
		int start = p == b->p || p[-1] == '\n';
		int end = p[k] == '\n' || (p[k] == '\r' && p[k + 1] == '\n');
		if (start && end) {
			*p = 0;
			b->n = (size_t)(p - b->p);
			return 1;
		}
	}
	return 0;
}

/* What an error left of a script in the pipe: gnuplot abandons a load at an
 * error, and the next load must not start in the middle of this one. */
static void drain(dva_gp *g)
{
	char tmp[8192];
	while (read(g->data_r, tmp, sizeof tmp) > 0) {
	}
}

/* Sets up an exchange: cmds go through the script pipe, then marker lines
 * on both streams; nothing is written yet. */
static int xchg_start(dva_gp *g, const char *cmds, dva_err *e)
{
	xchg *x = &g->x;
	memset(x, 0, sizeof *x);
	snprintf(x->mark, sizeof x->mark, "DVA-SYNC-%u-%ld", ++g->seq, (long)getpid());
	snprintf(x->tail, sizeof x->tail,
	         "load '/dev/fd/3'\nset print '-'\nprint '%s'\nset print\nprinterr '%s'\n", x->mark,
	         x->mark);
	if (buf_add(&x->w, cmds, strlen(cmds)) < 0 || buf_add(&x->w, "\nexit\n", 6) < 0) {
		xchg_free(x);
		return dva_err_set(e, "out of memory");
	}
	x->tn = strlen(x->tail);
	x->deadline = now_ms() + GP_TIMEOUT_MS;
	x->active = 1;
	return 0;
}

/* The stream is out of step after a failed exchange: a fresh process next
 * time. What an abandoned load left in the pipe is drained either way. */
static void xchg_end(dva_gp *g, int failed)
{
	drain(g);
	g->x.active = 0;
	if (failed && g->in >= 0) {
		close(g->in);
		g->in = -1;
	}
}

/* Moves the exchange on, waiting at most wait_ms (0: not at all; the
 * deadline bounds it too): 1 when both markers came, 0 when not yet, -1 on
 * an error (the exchange is then over). */
static int xchg_step(dva_gp *g, long wait_ms, dva_err *e)
{
	xchg *x = &g->x;
	for (;;) {
		if (x->got_out && x->got_err) {
			xchg_end(g, 0);
			return 1;
		}
		struct pollfd pf[4] = {{g->out, POLLIN, 0},
		                       {g->err, POLLIN, 0},
		                       {g->in, POLLOUT, 0},
		                       {g->data_w, POLLOUT, 0}};
		/* the stdin lines while they last, the script until sent or abandoned */
		pf[2].fd = x->tsent < x->tn ? g->in : -1;
		pf[3].fd = x->sent < x->w.n ? g->data_w : -1;
		long now = now_ms(), left = x->deadline - now;
		if (left <= 0) {
			dva_err_set(e, "gnuplot did not answer within %d s", GP_TIMEOUT_MS / 1000);
			xchg_end(g, 1);
			return -1;
		}
		int r = poll(pf, 4, (int)(wait_ms < left ? wait_ms : left));
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			dva_err_set(e, "gnuplot: poll: %s", strerror(errno));
			xchg_end(g, 1);
			return -1;
		}
		if (r == 0 && wait_ms <= 0)
			return 0;
		if (r == 0) {
			wait_ms -= now_ms() - now;
			if (wait_ms <= 0)
				return 0;
			continue;
		}
		if (pf[2].fd >= 0 && (pf[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
			ssize_t k = write(g->in, x->tail + x->tsent, x->tn - x->tsent);
			if (k < 0 && errno != EINTR && errno != EAGAIN) {
				dva_err_set(e, "gnuplot has exited (write: %s)", strerror(errno));
				xchg_end(g, 1);
				return -1;
			}
			if (k > 0)
				x->tsent += (size_t)k;
		}
		if (pf[3].fd >= 0 && (pf[3].revents & (POLLOUT | POLLERR | POLLHUP))) {
			ssize_t k = write(g->data_w, x->w.p + x->sent, x->w.n - x->sent);
			if (k < 0 && errno != EINTR && errno != EAGAIN) {
				dva_err_set(e, "gnuplot has exited (write: %s)", strerror(errno));
				xchg_end(g, 1);
				return -1;
			}
			if (k > 0)
				x->sent += (size_t)k;
		}
		for (int i = 0; i < 2; i++) {
			if (!(pf[i].revents & (POLLIN | POLLHUP | POLLERR)))
				continue;
			char tmp[8192];
			ssize_t k = read(pf[i].fd, tmp, sizeof tmp);
			if (k < 0 && errno == EINTR)
				continue;
			if (k <= 0) {
				dva_err_set(e, "gnuplot has exited%s%s", x->err.n ? ": " : "",
				            x->err.n ? x->err.p : "");
				xchg_end(g, 1);
				return -1;
			}
			buf *b = i == 0 ? &x->out : &x->err;
			if (buf_add(b, tmp, (size_t)k) < 0) {
				dva_err_set(e, "out of memory");
				xchg_end(g, 1);
				return -1;
			}
			if (i == 0 && !x->got_out)
				x->got_out = cut_mark(b, x->mark);
			if (i == 1 && !x->got_err)
				x->got_err = cut_mark(b, x->mark);
		}
		/* a step that moved something and was asked not to wait ends here */
		if (wait_ms <= 0 && !(x->got_out && x->got_err))
			return 0;
	}
}

static void late_errors(dva_gp *g, const char *err);

/* A window redraw still on its way is finished first (waiting for it: the
 * streams carry one exchange at a time), and what was queued behind it is
 * dropped: the exchange that follows draws what is wanted now. */
static void settle(dva_gp *g)
{
	free(g->queued);
	if (g->queued)
		g->frames_dropped++;
	g->queued = NULL;
	if (!g->x.active)
		return;
	dva_err e;
	int r;
	while ((r = xchg_step(g, GP_TIMEOUT_MS, &e)) == 0) {
	}
	if (r < 0)
		snprintf(g->late, sizeof g->late, "%s", e.msg);
	else
		late_errors(g, g->x.err.p);
	xchg_free(&g->x);
}

/* Sends cmds and collects what came out on stdout and stderr before the
 * markers, waiting for them. */
static int exchange(dva_gp *g, const char *cmds, buf *out, buf *err, dva_err *e)
{
	settle(g);
	if (g->in < 0)
		return dva_err_set(e, "gnuplot has exited; it is started again with the next plot");
	if (xchg_start(g, cmds, e) < 0)
		return -1;
	int r;
	while ((r = xchg_step(g, GP_TIMEOUT_MS, e)) == 0) {
	}
	*out = g->x.out;
	*err = g->x.err;
	g->x.out = (buf){0};
	g->x.err = (buf){0};
	xchg_free(&g->x);
	return r < 0 ? -1 : 0;
}

/* gnuplot's messages without the blank lines and the echo of the command. */
static void tidy_errors(const char *s, char *msg, size_t len)
{
	size_t n = 0;
	msg[0] = 0;
	while (*s && n + 2 < len) {
		const char *nl = strchr(s, '\n');
		size_t k = nl ? (size_t)(nl - s) : strlen(s);
		const char *p = s;
		while (p < s + k && (*p == ' ' || *p == '\t'))
			p++;
		/* gnuplot echoes the offending command and a caret line: keep only
		 * the message lines */
		int caret = p < s + k && *p == '^';
		if (p < s + k && !caret) {
			int w = snprintf(msg + n, len - n, "%s%.*s", n ? "; " : "",
			                 (int)(s + k - p), p);
			if (w > 0)
				n += (size_t)w < len - n ? (size_t)w : len - n - 1;
		}
		s += k;
		if (*s == '\n')
			s++;
	}
}

static int only_warnings(const char *s)
{
	for (const char *line = s; line && *line;) {
		const char *nl = strchr(line, '\n');
		size_t k = nl ? (size_t)(nl - line) : strlen(line);
		const char *p = line;
		while (p < line + k && (*p == ' ' || *p == '\t'))
			p++;
		if (p < line + k && strncasecmp(p, "warning", 7) != 0 && !strstr(p, "arning:"))
			return 0;
		line = nl ? nl + 1 : NULL;
	}
	return 1;
}

static void late_errors(dva_gp *g, const char *err)
{
	if (!err || !*err || only_warnings(err))
		return;
	char msg[DVA_ERRLEN - 48];
	tidy_errors(err, msg, sizeof msg);
	snprintf(g->late, sizeof g->late, "gnuplot: %s", msg);
}

/* Starts the exchange of a window redraw and writes what the pipes take now. */
static void send_frame(dva_gp *g, const char *cmds)
{
	dva_err e;
	if (xchg_start(g, cmds, &e) < 0) {
		snprintf(g->late, sizeof g->late, "%s", e.msg);
		return;
	}
	g->frames_sent++;
	if (xchg_step(g, 0, &e) < 0) {
		snprintf(g->late, sizeof g->late, "%s", e.msg);
		xchg_free(&g->x);
	}
}

int dva_gp_pump(dva_gp *g, char *msg, size_t len)
{
	if (!g)
		return 0;
	if (g->x.active) {
		dva_err e;
		int r = xchg_step(g, 0, &e);
		if (r != 0) {
			if (r < 0)
				snprintf(g->late, sizeof g->late, "%s", e.msg);
			else
				late_errors(g, g->x.err.p);
			xchg_free(&g->x);
		}
	}
	if (!g->x.active && g->queued) {
		char *q = g->queued;
		g->queued = NULL;
		if (g->in >= 0)
			send_frame(g, q);
		free(q);
	}
	if (!g->late[0])
		return 0;
	snprintf(msg, len, "%s", g->late);
	g->late[0] = 0;
	return 1;
}

int dva_gp_pending(const dva_gp *g)
{
	return g && (g->x.active || g->queued);
}

void dva_gp_frames(const dva_gp *g, unsigned long *sent, unsigned long *dropped)
{
	*sent = g ? g->frames_sent : 0;
	*dropped = g ? g->frames_dropped : 0;
}

static int run(dva_gp *g, const char *cmds, buf *out, dva_err *e)
{
	if (g->in < 0)
		return dva_err_set(e, "gnuplot has exited; it is started again with the next plot");
	buf err = {0};
	int rc = exchange(g, cmds, out, &err, e);
	if (rc == 0 && err.n && !only_warnings(err.p)) {
		char msg[DVA_ERRLEN - 16];
		tidy_errors(err.p, msg, sizeof msg);
		rc = dva_err_set(e, "gnuplot: %s", msg);
	}
	free(err.p);
	return rc;
}

static int have_window(dva_gp *g)
{
	if (g->window >= 0)
		return g->window;
	g->window = 0;
	const char *disp = getenv("DISPLAY"), *wl = getenv("WAYLAND_DISPLAY");
	if ((!disp || !*disp) && (!wl || !*wl))
		return 0;
	/* only a known name reaches gnuplot */
	static const char *const cand[] = {"qt", "wxt", "x11"};
	const char *want = getenv("DVA_GNUPLOT_TERM");
	if (want && *want && !strcmp(want, "dumb"))
		return 0;
	int only = -1;
	for (int i = 0; i < 3 && want && *want; i++)
		if (!strcmp(want, cand[i]))
			only = i;
	buf out = {0};
	dva_err e;
	if (run(g, "set print '-'\nprint GPVAL_TERMINALS\nset print\n", &out, &e) == 0 && out.p) {
		char *padded = NULL;
		if (asprintf(&padded, " %s ", out.p) < 0)
			padded = NULL;
		for (char *c = padded; c && *c; c++)
			if (*c == '\n' || *c == '\r')
				*c = ' ';
		for (int i = 0; i < 3 && !g->window && padded; i++) {
			char pad[8];
			snprintf(pad, sizeof pad, " %s ", cand[i]);
			if ((only < 0 || only == i) && strstr(padded, pad)) {
				snprintf(g->wterm, sizeof g->wterm, "%s", cand[i]);
				g->window = 1;
			}
		}
		free(padded);
	}
	free(out.p);
	return g->window;
}

const char *dva_gp_window_term(dva_gp *g)
{
	return g && dva_gp_ok(g) && have_window(g) ? g->wterm : NULL;
}

static int quote_into(buf *b, const char *fmt_before, const char *s, const char *what, dva_err *e)
{
	char q[1024];
	if (dva_gp_quote(s ? s : "", what, q, sizeof q, e) < 0)
		return -1;
	return buf_printf(b, "%s%s\n", fmt_before, q);
}

static int field_script(const dva_gp_field *f, buf *b, dva_err *e)
{
	buf_printf(b, "set size ratio -1\nunset logscale x\nunset logscale y\nset key off\n");
	if (f->diverging) {
		double a = 0;
		for (size_t i = 0; i < f->n; i++)
			if (isfinite(f->v[i]) && fabs(f->v[i]) > a)
				a = fabs(f->v[i]);
		buf_printf(b,
		           "set palette defined (-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')\nset "
		           "cbrange [%.10g:%.10g]\n",
		           a > 0 ? -a : -1, a > 0 ? a : 1);
	} else {
		buf_printf(b, "set palette defined (0 '#f7fbff', 0.5 '#6baed6', 1 '#08306b')\nset "
		              "cbrange [*:*]\n");
	}
	if (quote_into(b, "set cblabel ", f->vlabel ? f->vlabel : "", "colour bar label", e) < 0)
		return -1;
	if (f->note && *f->note) {
		char q[1024];
		if (dva_gp_quote(f->note, "note", q, sizeof q, e) < 0)
			return -1;
		buf_printf(b, "set label 1 %s at screen 0.02, screen 0.03 front\n", q);
	}
	size_t shown = 0;
	buf_printf(b, "$field << EOD\n");
	for (size_t i = 0; i < f->n; i++)
		if (isfinite(f->x[i]) && isfinite(f->y[i]) && isfinite(f->v[i])) {
			buf_printf(b, "%.10g %.10g %.10g\n", f->x[i], f->y[i], f->v[i]);
			shown++;
		}
	buf_printf(b, "EOD\n");
	if (!shown)
		return dva_err_set(e, "nothing to plot");
	buf_printf(b, "$marks << EOD\n");
	size_t nm = 0;
	for (size_t i = 0; i < f->nm; i++) {
		char c = f->mch[i];
		/* one safe character each: the names go in the note, quoted */
		if (!((c >= '1' && c <= '9') || (c >= 'A' && c <= 'Z') || c == '*'))
			return dva_err_set(e, "mark '%c' is not 1-9, A-Z or *", c);
		if (isfinite(f->mx[i]) && isfinite(f->my[i])) {
			buf_printf(b, "%.10g %.10g \"%c\"\n", f->mx[i], f->my[i], c);
			nm++;
		}
	}
	buf_printf(b, "EOD\n");
	/* the mesh: one segment per edge, blank lines between */
	size_t ne = 0;
	if (f->nedge) {
		buf_printf(b, "$mesh << EOD\n");
		for (size_t k = 0; k < f->nedge; k++) {
			const double *x = f->ex + 2 * k, *y = f->ey + 2 * k;
			if (!isfinite(x[0]) || !isfinite(y[0]) || !isfinite(x[1]) ||
			    !isfinite(y[1]))
				continue;
			buf_printf(b, "%.10g %.10g\n%.10g %.10g\n\n", x[0], y[0], x[1], y[1]);
			ne++;
		}
		buf_printf(b, "EOD\n");
	}
	/* squares about as wide as the node spacing on a 900-point plot */
	double ps = 2.6 * sqrt(400.0 / (double)shown);
	ps = ps < 0.3 ? 0.3 : ps > 2.6 ? 2.6 : ps;
	buf_printf(b, "plot ");
	if (ne)
		buf_printf(b, "$mesh using 1:2 with lines linecolor rgb '#8c8c8c' linewidth 0.7 "
		              "notitle, ");
	buf_printf(b, "$field using 1:2:3 with points pointtype 5 pointsize %.3g palette notitle",
	           ps);
	if (nm)
		buf_printf(
		    b,
		    ", $marks using 1:2:3 with labels font ',16' textcolor rgb '#ff4500' notitle");
	buf_printf(b, "\n");
	return 0;
}

static int script(const dva_gp_plot *p, const char *term, const char *output, buf *b, dva_err *e)
{
	buf_printf(b, "reset\nunset object\nunset output\n%s\n", term);
	if (output && quote_into(b, "set output ", output, "file name", e) < 0)
		return -1;
	buf_printf(b, "set termoption noenhanced\nset grid\nset key top right\n");
	if (p->title && *p->title && quote_into(b, "set title ", p->title, "title", e) < 0)
		return -1;
	if (quote_into(b, "set xlabel ", p->xlabel ? p->xlabel : "", "x label", e) < 0 ||
	    quote_into(b, "set ylabel ", p->ylabel ? p->ylabel : "", "y label", e) < 0)
		return -1;
	if (p->field) {
		if (field_script(p->field, b, e) < 0)
			return -1;
		if (output)
			buf_printf(b, "unset output\n");
		return 0;
	}
	buf_printf(b, "%s\n%s\nset format y '%%g'\n",
	           p->logx ? "set logscale x" : "unset logscale x",
	           p->logy ? "set logscale y" : "unset logscale y");
	/* values >= 0 (Cc, an rms) on a linear axis read best from zero, as on the
	 * canvas; the curves then sit high, so the key goes below them */
	if (p->from_zero && !p->logy)
		buf_printf(b, "set yrange [0:*]\nset key bottom right\n");
	if (p->xhi > p->xlo)
		buf_printf(b, "set xrange [%.12g:%.12g]\n", p->xlo, p->xhi);
	if (p->yhi > p->ylo)
		buf_printf(b, "set yrange [%.12g:%.12g]\n", p->ylo, p->yhi);
	if (p->band_hi > p->band_lo)
		buf_printf(b,
		           "set object 1 rectangle from %.12g, graph 0 to %.12g, graph 1 behind "
		           "fillcolor rgb '#e6ecff' fillstyle solid 1.0 noborder\n",
		           p->band_lo, p->band_hi);
	size_t drawn = 0;
	for (size_t k = 0; k < p->ns; k++) {
		buf_printf(b, "$dva%zu << EOD\n", k);
		for (size_t i = 0; i < p->s[k].n; i++) {
			double x = p->s[k].x[i], y = p->s[k].y[i];
			if (!isfinite(x) || !isfinite(y) || (p->logy && y <= 0) ||
			    (p->logx && x <= 0))
				buf_add(b, "\n", 1); /* a gap */
			else
				buf_printf(b, "%.10g %.10g\n", x, y);
		}
		buf_printf(b, "EOD\n");
		drawn++;
	}
	if (!drawn)
		return dva_err_set(e, "nothing to plot");
	buf_printf(b, "plot ");
	for (size_t k = 0; k < p->ns; k++) {
		char q[256];
		if (dva_gp_quote(p->s[k].label ? p->s[k].label : "", "curve label", q, sizeof q,
		                 e) < 0)
			return -1;
		buf_printf(b, "%s$dva%zu using 1:2 with lines linewidth %d title %s noenhanced",
		           k ? ", " : "", k, k == 0 ? 1 : 2, q);
	}
	buf_printf(b, "\n");
	if (output)
		buf_printf(b, "unset output\n");
	return 0;
}

static int check_strings(const dva_gp_plot *p, dva_err *e)
{
	char q[1024];
	if ((p->title && dva_gp_quote(p->title, "title", q, sizeof q, e) < 0) ||
	    (p->xlabel && dva_gp_quote(p->xlabel, "x label", q, sizeof q, e) < 0) ||
	    (p->ylabel && dva_gp_quote(p->ylabel, "y label", q, sizeof q, e) < 0))
		return -1;
	for (size_t k = 0; k < p->ns; k++)
		if (p->s[k].label && dva_gp_quote(p->s[k].label, "curve label", q, 256, e) < 0)
			return -1;
	if (p->field &&
	    ((p->field->vlabel &&
	      dva_gp_quote(p->field->vlabel, "colour bar label", q, sizeof q, e) < 0) ||
	     (p->field->note && dva_gp_quote(p->field->note, "note", q, sizeof q, e) < 0)))
		return -1;
	if (p->target == DVA_GP_FILE) {
		if (!p->file || !*p->file)
			return dva_err_set(e, "no file name");
		if (dva_gp_quote(p->file, "file name", q, sizeof q, e) < 0)
			return -1;
		if (!dva_gp_file_term(p->file))
			return dva_err_set(e, "%s: the file name must end in .png, .svg or .pdf",
			                   p->file);
	}
	return 0;
}

/* Puts the file gnuplot wrote (tmp) in place: synced, then renamed over the
 * target with its directory synced, or copied into a device or FIFO. */
static int place_file(const char *tmp, const char *real, int direct, const char *name, dva_err *e)
{
	int fd = open(tmp, O_RDONLY | O_CLOEXEC);
	if (fd < 0)
		return dva_err_set(e, "%s: %s", name, strerror(errno));
	if (!direct) {
		int rc = fsync(fd);
		close(fd);
		if (rc != 0 && errno != EINVAL)
			return dva_err_set(e, "%s: fsync failed: %s", name, strerror(errno));
		if (rename(tmp, real) < 0)
			return dva_err_set(e, "%s: %s", name, strerror(errno));
		if (dva_fsync_dir_of(real) != 0)
			return dva_err_set(e, "%s: fsync of its directory failed: %s", name,
			                   strerror(errno));
		return 0;
	}
	int out = open(real, O_WRONLY | O_CLOEXEC);
	if (out < 0) {
		close(fd);
		return dva_err_set(e, "%s: %s", name, strerror(errno));
	}
	char chunk[65536];
	ssize_t n;
	int rc = 0;
	while (rc == 0 && (n = read(fd, chunk, sizeof chunk)) != 0) {
		if (n < 0) {
			if (errno == EINTR)
				continue;
			rc = dva_err_set(e, "%s: %s", name, strerror(errno));
			break;
		}
		for (ssize_t off = 0; off < n;) {
			ssize_t w = write(out, chunk + off, (size_t)(n - off));
			if (w < 0 && errno == EINTR)
				continue;
			if (w <= 0) {
				rc = dva_err_set(e, "%s: write failed: %s", name, strerror(errno));
				break;
			}
			off += w;
		}
	}
	close(fd);
	if (close(out) != 0 && rc == 0)
		rc = dva_err_set(e, "%s: write failed: %s", name, strerror(errno));
	return rc;
}

int dva_gp_script(const dva_gp_plot *p, const char *term, const char *output, char **out,
                  dva_err *e)
{
	*out = NULL;
	if (check_strings(p, e) < 0)
		return -1;
	buf b = {0};
	if (script(p, term, output, &b, e) < 0) {
		free(b.p);
		return -1;
	}
	*out = b.p;
	return 0;
}

int dva_gp_draw(dva_gp *g, const dva_gp_plot *p, char **text, int *window, dva_err *e)
{
	if (text)
		*text = NULL;
	if (window)
		*window = 0;
	/* refuse bad strings before anything reaches gnuplot */
	if (check_strings(p, e) < 0)
		return -1;
	buf b = {0}, out = {0};
	char term[1200], *tmp = NULL, *real = NULL;
	int rc = -1, win = 0, direct = 0;
	if (p->target == DVA_GP_FILE) {
		const char *t = dva_gp_file_term(p->file);
		snprintf(term, sizeof term, "set terminal %s noenhanced size %s", t,
		         strcmp(t, "pdfcairo") == 0 ? "6in,4in" : "900,560");
		/* write next to the target, then rename: the file appears whole or not at
		 * all; a device or FIFO gets the finished file copied into it */
		if (dva_out_target(p->file, &real, &direct, e) < 0)
			return -1;
		if (!direct)
			dva_tmp_sweep(real);
		if (dva_tmp_name(direct ? "dva-plot" : real, &tmp, e) < 0) {
			free(real);
			return -1;
		}
		if (direct) {
			/* the temporary of a plot for a device goes where temporaries go */
			free(tmp);
			const char *td = getenv("TMPDIR");
			if (asprintf(&tmp, "%s/.dva-plot-%ld-XXXXXX", td && *td ? td : "/tmp",
			             (long)getpid()) < 0) {
				tmp = NULL;
				free(real);
				return dva_err_set(e, "out of memory");
			}
		}
		int fd = mkstemp(tmp);
		if (fd < 0) {
			dva_err_set(e, "%s: cannot create a file there: %s", p->file,
			            strerror(errno));
			free(tmp);
			free(real);
			return -1;
		}
		dva_file_mode_for(fd, real);
		close(fd);
	} else if ((p->target == DVA_GP_AUTO || p->target == DVA_GP_WINDOW) && have_window(g)) {
		/* the window's title names dva (and the plot): quoted like any user string */
		char wt[300], q[1000];
		snprintf(wt, sizeof wt, "dva%s%.280s", p->title && *p->title ? ": " : "",
		         p->title ? p->title : "");
		if (dva_gp_quote(wt, "title", q, sizeof q, e) < 0)
			return -1;
		snprintf(term, sizeof term, "set terminal %s 0 noenhanced noraise title %s",
		         g->wterm, q);
		win = 1;
	} else if (p->target == DVA_GP_WINDOW) {
		return dva_err_set(
		    e, "gnuplot has no window terminal here (DISPLAY unset, or no qt, wxt or x11)");
	} else {
		snprintf(term, sizeof term, "set terminal dumb noenhanced size %d,%d",
		         p->dumb_w > 0 ? p->dumb_w : 79, p->dumb_h > 0 ? p->dumb_h : 24);
	}
	if (script(p, term, tmp, &b, e) < 0)
		goto out;
	if (win && p->async) {
		/* on its way without waiting; only the newest of those asked for
		 * while one is drawn is sent after it */
		if (g->in < 0) {
			dva_err_set(e,
			            "gnuplot has exited; it is started again with the next plot");
			goto out;
		}
		if (g->x.active) {
			if (g->queued)
				g->frames_dropped++;
			free(g->queued);
			g->queued = b.p;
			b.p = NULL;
		} else {
			send_frame(g, b.p);
		}
		if (window)
			*window = 1;
		rc = 0;
		goto out;
	}
	if (run(g, b.p, &out, e) < 0)
		goto out;
	if (tmp) {
		struct stat st;
		if (stat(tmp, &st) != 0 || st.st_size == 0) {
			dva_err_set(e, "gnuplot wrote nothing to %s", p->file);
			goto out;
		}
		if (place_file(tmp, real, direct, p->file, e) < 0)
			goto out;
		if (!direct) {
			free(tmp);
			tmp = NULL;
		}
	} else if (!win && text) {
		/* the dumb terminal starts each page with a form feed: keep text and newlines only
		 */
		char *o = out.p ? out.p : strdup("");
		size_t k = 0;
		for (size_t i = 0; o && o[i]; i++)
			if ((unsigned char)o[i] >= 0x20 || o[i] == '\n')
				o[k++] = o[i];
		if (o)
			o[k] = 0;
		*text = o;
		out.p = NULL;
	}
	if (window)
		*window = win;
	rc = 0;
out:
	if (tmp) {
		unlink(tmp);
		free(tmp);
	}
	free(real);
	free(b.p);
	free(out.p);
	return rc;
}
