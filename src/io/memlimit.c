/* The memory a job may take (memlimit.h): from getrlimit and /proc (Linux;
 * elsewhere only the rlimits), or DVA_MEMORY. */
#define _GNU_SOURCE
#include "memlimit.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

/* A size as DVA_MEMORY takes it: a number with an optional K, M, G or T
 * (powers of 1024, an optional iB or B after it); -1 when it is none. */
static double parse_size(const char *t)
{
	char *end;
	double v = strtod(t, &end);
	if (end == t || !(v >= 0) || !isfinite(v))
		return -1;
	const char *u = "KMGT";
	if (*end) {
		const char *k = strchr(u, *end & ~0x20);
		if (!k || !*k)
			return -1;
		v *= pow(1024, (double)(k - u + 1));
		end++;
		if (!strcmp(end, "iB") || !strcmp(end, "B"))
			end += strlen(end);
	}
	return *end ? -1 : v;
}

/* fields of /proc/self/statm in bytes: 0 the whole mapping, 5 data + stack */
static double statm(int field)
{
	FILE *f = fopen("/proc/self/statm", "r");
	if (!f)
		return 0;
	unsigned long v[7] = {0};
	int n = fscanf(f, "%lu %lu %lu %lu %lu %lu %lu", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
	               &v[6]);
	fclose(f);
	if (n < field + 1)
		return 0;
	return (double)v[field] * (double)sysconf(_SC_PAGESIZE);
}

static double mem_available(void)
{
	FILE *f = fopen("/proc/meminfo", "r");
	if (!f)
		return -1;
	char line[256];
	double kb = -1;
	while (fgets(line, sizeof line, f))
		if (sscanf(line, "MemAvailable: %lf kB", &kb) == 1)
			break;
	fclose(f);
	return kb >= 0 ? kb * 1024 : -1;
}

int dva_mem_limit(double *bytes, const char **why)
{
	const char *o = getenv("DVA_MEMORY");
	if (o && *o) {
		if (!strcmp(o, "off"))
			return 0;
		double v = parse_size(o);
		if (v >= 0) {
			*bytes = v, *why = "DVA_MEMORY";
			return 1;
		}
	}
	int have = 0;
	struct rlimit rl;
	if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
		*bytes = fmax(0, (double)rl.rlim_cur - statm(0)), *why = "ulimit -v";
		have = 1;
	}
	if (getrlimit(RLIMIT_DATA, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
		double left = fmax(0, (double)rl.rlim_cur - statm(5));
		if (!have || left < *bytes)
			*bytes = left, *why = "ulimit -d";
		have = 1;
	}
	double av = mem_available();
	if (av >= 0 && (!have || av < *bytes)) {
		*bytes = av, *why = "MemAvailable";
		have = 1;
	}
	return have;
}

void dva_bytes_text(double b, char *buf, size_t n)
{
	const char *unit[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB"};
	size_t k = 0;
	while (b >= 1024 && k + 1 < sizeof unit / sizeof *unit)
		b /= 1024, k++;
	if (k == 0)
		snprintf(buf, n, "%.0f bytes", b);
	else
		snprintf(buf, n, b < 100 ? "%.1f %s" : "%.0f %s", b, unit[k]);
}

int dva_mem_check(dva_err *e, const char *word, double bytes, const char *fmt, ...)
{
	double lim;
	const char *why;
	if (!dva_mem_limit(&lim, &why) || bytes <= lim)
		return 0;
	char sizes[256];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(sizes, sizeof sizes, fmt, ap);
	va_end(ap);
	return dva_mem_refuse(e, word, bytes, lim, why, sizes);
}

int dva_mem_refuse(dva_err *e, const char *word, double bytes, double lim, const char *why,
                   const char *sizes)
{
	if (bytes <= lim)
		return 0;
	char nb[32], lb[32];
	dva_bytes_text(bytes, nb, sizeof nb);
	dva_bytes_text(lim, lb, sizeof lb);
	return dva_err_set(e, "%s: needs %s (%s); the limit is %s (%s)", word, nb, sizes, lb, why);
}
