/* libFuzzer harness of the dataset 58 / 58b reader. */
#include <stddef.h>
#include <stdint.h>

#include "io/uff.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	dva_uff_fnset fs;
	dva_err e;
	if (dva_uff_parse_functions((const char *)data, size, "fuzz", &fs, NULL, NULL, &e) == 0)
		dva_uff_fnset_free(&fs);
	return 0;
}
