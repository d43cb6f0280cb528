/*
 * Prints one line per model: the FNV-1a hash of its strand buffer. Built
 * against libhair compiled by different compilers and with HAIR_V4_SCALAR
 * (tests/check-compilers.sh), whose outputs must be equal: libhair's
 * strands do not depend on the compiler or on the vector width.
 */
#include <hair/hair.h>

#include <stdio.h>
#include <stdlib.h>

static unsigned long long fnv(const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    unsigned long long h = 1469598103934665603ull;
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= b[i];
        h *= 1099511628211ull;
    }
    return h;
}

static unsigned long long strands_hash(const hair_ctx *ctx)
{
    hair_strands_view v;
    hair_strands_get_view(ctx, &v);
    return fnv(v.positions, (size_t)v.strand_count * v.vertices_per_strand * 3 * sizeof(float));
}

int main(void)
{
    static const uint32_t K[] = {8, 5};
    static const uint32_t segments[] = {40, 13};
    size_t k;
    for (k = 0; k < 2; k++) {
        hair_ctx_desc d;
        hair_ctx *ctx;
        void *mem;
        int32_t style;
        hair_ctx_desc_init(&d);
        d.control_points = K[k];
        mem = malloc(hair_ctx_size(&d));
        if (!mem || hair_ctx_init(&d, mem, hair_ctx_size(&d), &ctx) != HAIR_OK) return 1;
        for (style = 0; style < HAIR_STYLE_COUNT; style++) {
            hair_example_desc ex;
            hair_edit_desc ed;
            hair_example_desc_init(&ex);
            ex.style = style;
            ex.strands = 4000;
            ex.segments = segments[k];
            if (hair_example_build(ctx, &ex) != HAIR_OK || hair_update(ctx) != HAIR_OK) {
                fprintf(stderr, "strand_hashes: %s\n", hair_ctx_message(ctx));
                return 1;
            }
            printf("K %u %s %u segments: %016llx\n", K[k], hair_style_name(style), segments[k], strands_hash(ctx));
            /* a drag step: the followers' frames are remade by the update */
            hair_edit_desc_init(&ed);
            ed.control_point = K[k] / 2;
            ed.falloff = 2;
            if (hair_edit_begin(ctx, hair_cluster_first_root(ctx), &ed) != HAIR_OK || hair_edit_move(ctx, 0.4f, -0.3f, 0.2f) != HAIR_OK ||
                hair_update(ctx) != HAIR_OK || hair_edit_end(ctx) != HAIR_OK) {
                fprintf(stderr, "strand_hashes: %s\n", hair_ctx_message(ctx));
                return 1;
            }
            printf("K %u %s %u segments, after a drag step: %016llx\n", K[k], hair_style_name(style), segments[k], strands_hash(ctx));
        }
        free(mem);
    }
    return 0;
}
