/* libFuzzer target: the USC-HairSalon .data importer (import_usc.c), and
 * its detection (the layout has no signature). */
#include "import_check.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    (void)hair_import_detect(data, size);
    return fuzz_import(data, size, HAIR_FORMAT_USC);
}
