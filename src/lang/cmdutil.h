/* Small helpers shared by the command implementations. */
#ifndef DVA_CMDUTIL_H
#define DVA_CMDUTIL_H

#include "command.h"
#include "session.h"

/* The node index of the label given as argument key (a whole number). */
int dva_arg_node(dva_ctx *c, const char *key, size_t *node);
/* A node index from a label; fails naming key. */
int dva_label_node(dva_ctx *c, const char *key, double label, size_t *node);
/* A 1-based mode number given as argument key, as a 0-based index. */
int dva_arg_mode(dva_ctx *c, const char *key, size_t *mode);
/* Absorber names: a letter or '_' first, then letters, digits, '_', '-', '.'; at most 31. */
int dva_valid_name(const char *s);
/* Formats a frequency range of the model's modes: "12.5 .. 41.7 Hz". */
void dva_fmt_modes(const dva_model *m, char *buf, size_t len);

/* The texts of an argument's value tokens joined by spaces (echo, shell, help). */
void dva_join_values(const dva_argval *v, char *buf, size_t len);

/* Tables shared by printing and export commands. */
dva_table *dva_absorbers_table(const dva_session *s);
dva_table *dva_modes_table(const dva_model *m, const double *list, size_t n);

#endif
