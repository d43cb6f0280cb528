/* libFuzzer target: the cyHair importer (import_hair.c). */
#include "import_check.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_import(data, size, HAIR_FORMAT_HAIR);
}
