/* libFuzzer harness of the pch model reader (see fuzz-file.h). */
#include "fuzz-file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_model("pch", ".pch", data, size);
	return 0;
}
