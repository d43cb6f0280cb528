/* libFuzzer target: the model loader (model_io.c). Any input is probed and
 * loaded; a failed load must leave the model untouched (same hash), a
 * successful one must save, load and hash again identically, and the
 * strands of a loaded model must regenerate without a fault. */
#include <hair/hair.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static hair_ctx *ctx;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    hair_model_file_info info;
    char msg[256];
    uint64_t before;
    hair_result probed, loaded;
    if (!ctx) {
        hair_ctx_desc d;
        size_t bytes;
        hair_ctx_desc_init(&d);
        d.max_clusters = 1024;
        d.max_strands = 2000;
        d.max_segments = 32;
        d.undo_bytes = HAIR_UNDO_DISABLED;
        bytes = hair_ctx_size(&d);
        if (hair_ctx_init(&d, malloc(bytes), bytes, &ctx) != HAIR_OK) abort();
    }
    hair_model_file_info_init(&info);
    probed = hair_model_probe(data, size, &info, msg, sizeof msg);
    before = hair_model_hash(ctx);
    loaded = hair_model_load(ctx, data, size);
    if (loaded == HAIR_OK && probed != HAIR_OK) abort(); /* the probe checks everything the format defines */
    if (loaded != HAIR_OK) {
        if (hair_model_hash(ctx) != before) abort(); /* a failed load changed the model */
        return 0;
    }
    {
        size_t n = hair_model_save_size(ctx), w = 0;
        unsigned char *b = (unsigned char *)malloc(n);
        uint64_t h = hair_model_hash(ctx);
        if (!b || hair_model_save(ctx, b, n, &w, NULL, 0) != HAIR_OK || w != n) abort();
        if (hair_model_load(ctx, b, n) != HAIR_OK || hair_model_hash(ctx) != h) abort();
        free(b);
    }
    if (info.strands <= 2000 && info.segments <= 32) (void)hair_update(ctx);
    return 0;
}
