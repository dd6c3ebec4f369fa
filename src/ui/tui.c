/* The workbench's entry (its panes are in tui/): ncurses owns the terminal, readline runs in
 * callback mode inside it (readline.c), commands run through the same runner
 * as scripts with a frontend that writes into the panes (frontend.c), and
 * keys on an empty line nudge the design (keys.c). This file starts and
 * stops it and holds the main loop. */
#include "tui.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <term.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "journal.h"
#include "tui/workbench.h"

tui *tui_T;
volatile sig_atomic_t tui_interrupt;

static void on_sigint(int sig)
{
	(void)sig;
	tui_interrupt = 1;
}

/* A resize while a command runs: the main loop, which would see KEY_RESIZE,
 * is not reading keys then, so the frontend lays the panes out again when
 * it next draws (tui_resize_pending). ncurses' own handler runs too. */
static volatile sig_atomic_t winched;
static struct sigaction old_winch;

static void on_sigwinch(int sig)
{
	winched = 1;
	if (old_winch.sa_handler != SIG_DFL && old_winch.sa_handler != SIG_IGN &&
	    old_winch.sa_handler)
		old_winch.sa_handler(sig);
}

int tui_resize_pending(tui *t)
{
	if (!winched)
		return 0;
	winched = 0;
	struct winsize ws;
	if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_row > 0 && ws.ws_col > 0 &&
	    (ws.ws_row != t->H || ws.ws_col != t->W)) {
		resizeterm(ws.ws_row, ws.ws_col);
		tui_layout(t);
		clearok(curscr, TRUE);
		return 1;
	}
	return 0;
}

long tui_now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1000L + ts.tv_nsec / 1000000L;
}

int dva_tui_usable(void)
{
	const char *term = getenv("TERM");
	if (!isatty(0) || !isatty(1) || !term || !*term || !strcmp(term, "dumb"))
		return 0;
	int err = 0;
	if (setupterm(term, 1, &err) != OK)
		return 0;
	int ok = tigetstr("cup") != NULL && tigetstr("cup") != (char *)-1;
	del_curterm(cur_term);
	return ok;
}

static void colors(tui *t)
{
	/* NO_COLOR (no-color.org): set and not empty, no colour at all; the
	 * curves are then told apart by their marks */
	const char *nc = getenv("NO_COLOR");
	t->color = has_colors() && !(nc && *nc);
	if (!t->color)
		return;
	start_color();
	use_default_colors();
	init_pair(C_BARE, COLOR_CYAN, -1);
	init_pair(C_WITH, COLOR_YELLOW, -1);
	init_pair(C_S3, COLOR_GREEN, -1);
	init_pair(C_S4, COLOR_MAGENTA, -1);
	init_pair(C_S5, COLOR_RED, -1);
	init_pair(C_BAND, -1, COLORS >= 16 ? 8 : COLOR_BLUE);
	init_pair(C_ERR, COLOR_RED, -1);
	init_pair(C_TITLE, COLOR_CYAN, -1);
	init_pair(C_SEL, COLOR_BLACK, COLOR_YELLOW);
	init_pair(C_OK, COLOR_GREEN, -1);
}

static void main_loop(tui *t)
{
	while (!t->quit) {
		wint_t ch;
		/* a window redraw on its way is followed closely: the next one
		 * queued behind it goes out as soon as gnuplot is done */
		wtimeout(t->cmd, dva_ui_plot_pending() ? 4 : 100);
		int r = wget_wch(t->cmd, &ch);
		char gmsg[DVA_ERRLEN];
		if (dva_ui_plot_pump(gmsg, sizeof gmsg)) {
			t->fe.error(&t->fe, gmsg);
			tui_paint(t);
			doupdate();
		}
		if (tui_interrupt) {
			/* Ctrl-C at the prompt: drop the line, as a shell does */
			tui_interrupt = 0;
			rl_replace_line("", 0);
			rl_point = rl_end = 0;
			snprintf(t->msg, sizeof t->msg, "^C");
			t->msg_attr = A_DIM;
			tui_paint(t);
			doupdate();
		}
		if (r == ERR)
			continue;
		tui_feed_key(t, r, ch);
		while (!tui_q_empty(t) && !t->quit)
			rl_callback_read_char();
		if (t->timing_pending)
			tui_rl_redisplay();
	}
}

int dva_tui_run(dva_session *s, const dva_run_opts *o)
{
	tui *t = calloc(1, sizeof *t);
	if (!t)
		return 1;
	t->line = calloc(TUI_MAX_LINES, sizeof *t->line);
	t->lattr = calloc(TUI_MAX_LINES, sizeof *t->lattr);
	if (!t->line || !t->lattr) {
		free(t->line);
		free(t->lattr);
		free(t);
		return 1;
	}
	tui_T = t;
	t->s = s;
	t->red_pct = NAN;
	t->outside_pct = t->outside_hz = NAN;
	t->comfort_bare = t->comfort_with = NAN;
	if (o) {
		t->opts = *o;
		t->have_opts = 1;
	}
	snprintf(t->res_title, sizeof t->res_title, "results");
	const char *tf = getenv("DVA_TUI_TIMING");
	if (tf && *tf)
		t->timing = fopen(tf, "a");

	tui_frontend_init(t);
	t->old_fe = s->fe;
	t->old_int = s->interrupt;
	s->fe = &t->fe;
	s->interrupt = &tui_interrupt;
	struct sigaction sa = {0}, old_sa;
	sa.sa_handler = on_sigint;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, &old_sa);

	t->utf8 = dva_ui_utf8();
	initscr();
	cbreak(); /* not raw: Ctrl-C stays a signal, which long jobs poll */
	noecho();
	nonl();
	set_escdelay(25);
	colors(t);
	refresh();
	struct sigaction wa = {0};
	wa.sa_handler = on_sigwinch;
	sigemptyset(&wa.sa_mask);
	sigaction(SIGWINCH, &wa, &old_winch);

	dva_err e;
	if (dva_state_path("history", t->hist, sizeof t->hist, &e) == 0) {
		/* append_history needs the file to exist */
		if (read_history(t->hist) != 0)
			write_history(t->hist);
	} else
		t->hist[0] = 0;
	tui_rl_install(t);
	tui_layout(t);
	tui_rl_start(t);
	tui_res_add(t, "dva workbench: type help for the commands, quit or Ctrl-D to leave", A_DIM);
	if (o && o->notice && *o->notice) {
		/* what --resume said (its errors with their caret, and its summary)
		 * is shown here too, not only behind the screen; a failed replay
		 * shows as an error, its first line on the hint line */
		if (o->notice_failed) {
			t->fe.error(&t->fe, o->notice);
		} else {
			tui_res_add(t, o->notice, A_DIM);
			const char *end = o->notice + strlen(o->notice);
			while (end > o->notice && end[-1] == '\n')
				end--;
			const char *last = end;
			while (last > o->notice && last[-1] != '\n')
				last--;
			snprintf(t->msg, sizeof t->msg, "%.*s", (int)(end - last), last);
			t->msg_attr = A_DIM;
		}
	}
	tui_refresh_design(t, 1);
	tui_paint(t);
	doupdate();

	dva_ui_plot_async(1);
	main_loop(t);
	dva_ui_plot_async(0);

	tui_rl_remove(t);
	if (t->hist[0])
		history_truncate_file(t->hist, 1000);
	sigaction(SIGWINCH, &old_winch, NULL);
	endwin();
	sigaction(SIGINT, &old_sa, NULL);
	s->fe = t->old_fe;
	s->interrupt = t->old_int;
	dva_plot_data_free(&t->pd);
	free(t->curve_text);
	dva_canvas_free(t->canvas);
	tui_res_free(t);
	if (t->timing)
		fclose(t->timing);
	int rc = t->rc;
	free(t);
	tui_T = NULL;
	return rc;
}
