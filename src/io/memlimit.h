/* Sizing a job before it allocates: the bytes its largest arrays take from
 * its sizes (points, nodes, modes, candidates, scenarios, samples), against
 * the memory this process may still take. A job that needs more is refused at
 * once, naming the command and the sizes, before anything changes; the
 * allocations' own "out of memory" stays as the backstop for what an
 * estimate leaves out. */
#ifndef DVA_MEMLIMIT_H
#define DVA_MEMLIMIT_H

#include <stddef.h>

#include "../core/err.h"

/* The memory a job may take, in bytes, and where the bound comes from
 * ("ulimit -v", "ulimit -d", "MemAvailable", "DVA_MEMORY"): the smallest of
 * what RLIMIT_AS and RLIMIT_DATA leave beyond what the process maps now and
 * the system's MemAvailable, or DVA_MEMORY (a size: 2G, 512M, 100000K, bytes)
 * instead. Returns 0 when no bound is known or DVA_MEMORY is "off". */
int dva_mem_limit(double *bytes, const char **why);

/* Refuses a job of `bytes` when it exceeds the limit: sets e to
 * "WORD: needs 14.9 GiB (SIZES); the limit is 480 MiB (ulimit -v)" (SIZES
 * from fmt) and returns -1; 0 when it fits. */
int dva_mem_check(dva_err *e, const char *word, double bytes, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* The same against a limit of lim bytes from why (sizes already formatted). */
int dva_mem_refuse(dva_err *e, const char *word, double bytes, double lim, const char *why,
                   const char *sizes);

/* bytes as "14.9 GiB", "480 MiB", "12 KiB" */
void dva_bytes_text(double bytes, char *buf, size_t n);

#endif
