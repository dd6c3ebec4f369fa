/* libFuzzer harness of the CSV signal reader. */
#include "fuzz-file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *p = fuzz_path(".csv");
	if (fuzz_write(p, data, size))
		return 0;
	dva_signal_opts o;
	dva_signal_opts_init(&o);
	dva_err e;
	dva_signal *s = dva_io_load_signal(p, &o, &e);
	if (s) {
		if (!(s->rate > 0) || !s->n || !s->naxes)
			abort();
		dva_signal_free(s);
	}
	unlink(p);
	return 0;
}
