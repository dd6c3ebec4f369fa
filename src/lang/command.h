/* The command table: one entry per verb (in its own cmd-*.c), each with an
 * argument schema. Argument checking, `help` and completion all read the same
 * schema, so the usage that help prints is the usage that is enforced. */
#ifndef DVA_COMMAND_H
#define DVA_COMMAND_H

#include <stddef.h>

#include "lexer.h"

struct dva_session;

typedef enum dva_argtype {
	ARG_FLAG,   /* a bare keyword with no value: log, force */
	ARG_NUM,    /* a number; dim gives the unit dimension */
	ARG_INT,    /* an integer without unit */
	ARG_WORD,   /* a bare word or quoted string */
	ARG_CHOICE, /* one of choices ("fast|full"), unique prefix accepted */
	ARG_LIST,   /* a number, a list 1,2,4 or a range a:b:s / a..b, expanded */
	ARG_LABELS, /* node labels: 12 or 12,13,14 or 1..8 */
	ARG_FILE,   /* a file name (word or string) */
} dva_argtype;

enum {
	ARG_REQUIRED = 1u << 0,   /* must be given (for a group: one of it) */
	ARG_POSITIONAL = 1u << 1, /* no keyword: taken in order */
	ARG_EXCL_LO = 1u << 2,    /* value must be > lo (not >=) */
	ARG_REST = 1u << 3,       /* positional that takes all remaining tokens */
	ARG_READ = 1u << 4,       /* ARG_FILE that is read: found by dva_path_find, the
	                           * journal and save session get its absolute name */
};

typedef struct dva_argspec {
	const char *key; /* keyword; for a positional, its name in usage */
	dva_argtype type;
	int nmin, nmax;  /* values after the keyword (0 and 0 for a flag; default 1) */
	const char *dim; /* ARG_NUM/ARG_LIST unit dimension: "Hz" "kg" "N/m" "Ns/m" "m" "s" "" */
	double lo, hi;   /* range, checked when lo < hi */
	unsigned flags;
	const char *choices; /* ARG_CHOICE: "a|b|c" */
	const char *group;   /* specs sharing a group are mutually exclusive */
	const char *meta;    /* name of the value in usage: "HZ", "KG" */
} dva_argspec;

/* `band LO HI` (Hz), as the commands that report or design over a band take it */
#define DVA_ARG_BAND                                                                               \
	{                                                                                          \
		.key = "band", .type = ARG_NUM, .dim = "Hz", .lo = 0, .hi = INFINITY, .nmin = 2,   \
		.nmax = 2, .meta = "LO HI"                                                         \
	}

#define DVA_MAX_ARGS 24
#define DVA_MAX_VALS 8

typedef struct dva_argval {
	const dva_argspec *spec;
	int present;
	int n;                              /* values given */
	const dva_token *kw;                /* the keyword token (NULL for positionals) */
	const dva_token *tok[DVA_MAX_VALS]; /* value tokens */
	double num[DVA_MAX_VALS];           /* ARG_NUM / ARG_INT, in SI */
	const char *str[DVA_MAX_VALS];      /* ARG_WORD / ARG_CHOICE (the full choice) / ARG_FILE */
	double *list;                       /* ARG_LIST / ARG_LABELS expanded (owned) */
	size_t nlist;
} dva_argval;

typedef struct dva_args {
	dva_argval v[DVA_MAX_ARGS];
	size_t nv;
} dva_args;

typedef struct dva_cmd_entry dva_cmd_entry;

/* What a command's exec receives. */
typedef struct dva_ctx {
	struct dva_session *s;
	const dva_cmdline *cl;
	const dva_cmd_entry *cmd;
	dva_args *args;
	dva_err *e;
	const dva_token *where; /* set by dva_fail: the token the caret points at */
} dva_ctx;

enum {
	CMD_NOJOURNAL = 1u << 0, /* not written to the session journal (help, echo, quit, ...) */
	CMD_DESIGN = 1u << 1,    /* changes the design or the model: the TUI redraws */
	CMD_LONG = 1u << 2,      /* may run long: progress and Ctrl-C */
	CMD_UNSAFE = 1u << 3,    /* touches the shell: only with --allow-shell */
	CMD_HISTORY = 1u << 4,   /* undo, redo: moves through the history, is no step of it */
	CMD_LINES = 1u << 5, /* computes on the model's lines: said when they are interpolated */
};

struct dva_cmd_entry {
	const char *name;        /* the command words: "dva add", "peaks" */
	const char *summary;     /* one line for the help index */
	const char *help;        /* the rest of `help NAME` */
	const dva_argspec *args; /* terminated by an entry with key NULL */
	unsigned flags;
	int (*exec)(dva_ctx *c);
};

/* The table, from commands.c: every entry, NULL-terminated. */
extern const dva_cmd_entry *const dva_cmd_table[];

/* Finds the entry for the leading words of cl; *nwords is how many tokens
 * the command name took. On failure fills e (unknown or ambiguous) and sets
 * *bad to the offending token index. */
const dva_cmd_entry *dva_cmd_lookup(const dva_cmdline *cl, size_t *nwords, size_t *bad, dva_err *e);
/* Finds an entry by its exact name or unique prefix words ("dva l"). */
const dva_cmd_entry *dva_cmd_find(const char *name);

/* Checks the argument tokens against the schema. On failure fills e and
 * sets *bad to the token to point at (or -1 for the command word). */
int dva_args_parse(const dva_cmd_entry *c, const dva_cmdline *cl, size_t first, dva_args *out,
                   dva_err *e, long *bad);
void dva_args_free(dva_args *a);

/* The usage line generated from the schema: "dva add NAME node ID (mass KG | mu MU) ...". */
void dva_cmd_usage(const dva_cmd_entry *c, char *buf, size_t len);

/* Argument accessors by keyword (or positional name). */
const dva_argval *dva_arg(const dva_ctx *c, const char *key);
int dva_has(const dva_ctx *c, const char *key);
double dva_num(const dva_ctx *c, const char *key, double dflt);
const char *dva_str(const dva_ctx *c, const char *key, const char *dflt);

/* Fails the command with a message; key names the argument whose token the
 * caret should point at (NULL: the command word). Returns -1. */
int dva_fail(dva_ctx *c, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
