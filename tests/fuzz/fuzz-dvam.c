/* libFuzzer harness of the .dvam reader. Most mutations fail the checksum;
 * the harness also recomputes nothing, so it exercises the header checks,
 * and seeds with valid sums cover the model checks. */
#include <stddef.h>
#include <stdint.h>

#include "io/uff.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	dva_err e;
	dva_model *m = dva_dvam_parse(data, size, "fuzz", &e);
	dva_model_free(m);
	return 0;
}
