/* The full-screen workbench: ncurses (wide-character) panes for the curve,
 * the absorbers, the modes and the results, a status line, and GNU readline
 * in callback mode as the command line. Keys nudge the selected absorber and
 * the curve follows at once. */
#ifndef DVA_UI_TUI_H
#define DVA_UI_TUI_H

#include "../lang/session.h"

/* 1 when this terminal can run the TUI: stdin and stdout are ttys, TERM is
 * set, not "dumb", and its terminfo entry can address the cursor. */
int dva_tui_usable(void);

/* Runs the workbench on s until `quit` or Ctrl-D. The TUI installs its own
 * frontend and interrupt flag while it runs and restores the session's ones
 * after. o carries the journal; o may be NULL. Returns the exit status. */
int dva_tui_run(dva_session *s, const dva_run_opts *o);

#endif
