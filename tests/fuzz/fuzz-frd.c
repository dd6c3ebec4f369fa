/* libFuzzer harness of the frd model reader (see fuzz-file.h). */
#include "fuzz-file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_model("frd", ".frd", data, size);
	return 0;
}
