/* libFuzzer harness of the dva model reader (see fuzz-file.h). */
#include "fuzz-file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_model("dva", ".dvm", data, size);
	return 0;
}
