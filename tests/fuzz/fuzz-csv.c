/* libFuzzer harness of the csv model reader (see fuzz-file.h). */
#include "fuzz-file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_model("csv", ".csv", data, size);
	return 0;
}
