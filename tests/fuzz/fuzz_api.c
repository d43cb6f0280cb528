/* libFuzzer target: sequences of public calls on a small context, decoded
 * and checked by api_sequence.c (the same decoder the C tests drive with
 * random inputs). Any check that fails aborts with the call that broke it.
 * Seeds in corpus/api: the reproductions of the follower-list overflow
 * and of paste at full capacity onto several targets. */
#include "api_sequence.h"

#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char why[512];
    if (api_sequence_run(data, size, NULL, why, sizeof why)) {
        fprintf(stderr, "api sequence: %s\n", why);
        abort();
    }
    return 0;
}
