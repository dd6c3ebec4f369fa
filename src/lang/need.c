/* Sizing a job before it allocates, named by the command that runs (need.h). */
#include "need.h"

#include <stdarg.h>
#include <stdio.h>

#include "session.h"

int dva_need(const dva_session *s, dva_err *e, double bytes, const char *fmt, ...)
{
	char sizes[256];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(sizes, sizeof sizes, fmt, ap);
	va_end(ap);
	return dva_mem_check(e, s && s->word ? s->word : "dva", bytes, "%s", sizes);
}
