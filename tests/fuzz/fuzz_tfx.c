/* libFuzzer target: the TressFX importer (import_tfx.c: 2.0 ASCII, 3.0 and
 * 4.0 binary). */
#include "import_check.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_import(data, size, HAIR_FORMAT_TFX);
}
