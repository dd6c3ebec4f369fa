/* Sizing a job before it allocates, named by the command that runs (need.h). */
#include "need.h"

#include <math.h>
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
	double lim = INFINITY;
	const char *why = "";
	if (!dva_mem_limit(&lim, &why))
		lim = INFINITY;
	if (s && s->confined && lim > DVA_CONFINED_MEM)
		lim = DVA_CONFINED_MEM, why = "a confined session";
	return dva_mem_refuse(e, s && s->word ? s->word : "dva", bytes, lim, why, sizes);
}
