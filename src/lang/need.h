/* Sizing a job before it allocates (io/memlimit.h), named by the command
 * that runs. */
#ifndef DVA_NEED_H
#define DVA_NEED_H

#include "../io/memlimit.h"

struct dva_session;

/* dva_mem_check with the running command's words: "solve: needs 14.9 GiB
 * (10000000 points); the limit is 480 MiB (ulimit -v)"; -1 with e set when
 * the job does not fit. */
int dva_need(const struct dva_session *s, dva_err *e, double bytes, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
