/* libFuzzer harness of the residual-flexibility readers (CSV matrix and
 * static .frd), applied to a fixed two-node model. The first byte picks. */
#include "fuzz-file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static dva_model *m;
	dva_err e;
	if (!m) {
		m = dva_model_new(2, 1, &e);
		m->nodes[0] = (dva_node){1, 0, 0, 0};
		m->nodes[1] = (dva_node){2, 1, 0, 0};
		m->freq[0] = 10;
		m->mass[0] = 1;
		m->phi[0] = 1e-3;
		m->phi[1] = 2e-3;
		m->dof = 'z';
		dva_model_finish(m, &e);
	}
	if (!size)
		return 0;
	int frd = data[0] & 1;
	const char *p = fuzz_path(frd ? ".frd" : ".csv");
	if (fuzz_write(p, data + 1, size - 1))
		return 0;
	dva_load_opts o;
	dva_load_opts_init(&o);
	long ln[2] = {1, 2};
	o.load_nodes = ln;
	o.nload_nodes = 2;
	dva_model *r = dva_io_load_residual(m, p, &o, &e);
	if (r) {
		for (size_t k = 0; k < r->nr * r->nr; k++)
			if (r->resid[k] != r->resid[k])
				abort();
		dva_model_free(r);
	}
	unlink(p);
	return 0;
}
