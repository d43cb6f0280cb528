/*
 * The smallest complete use of libhair: size a context, give it memory,
 * build the built-in style (the paper's Table 1 load), update the strands
 * and read the buffer an engine would upload.
 */
#include <hair/hair.h>

#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    hair_ctx_desc desc;
    hair_example_desc ex;
    hair_model_stats st;
    hair_strands_view view;
    hair_ctx *ctx;
    hair_result r;
    size_t bytes;
    void *mem;

    hair_ctx_desc_init(&desc); /* zero = defaults: 4096 clusters, 20000 strands */
    bytes = hair_ctx_size(&desc);
    mem = malloc(bytes); /* the caller owns all memory */
    if (!mem) return 1;
    r = hair_ctx_init(&desc, mem, bytes, &ctx);
    if (r < 0) {
        fprintf(stderr, "libhair: %s\n", hair_result_str(r));
        return 1;
    }

    hair_example_desc_init(&ex);
    r = hair_example_build(ctx, &ex);
    if (r == HAIR_OK) r = hair_update(ctx);
    if (r < 0) {
        fprintf(stderr, "libhair: %s: %s\n", hair_result_str(r), hair_ctx_message(ctx));
        return 1;
    }

    hair_model_get_stats(ctx, &st);
    hair_strands_get_view(ctx, &view);
    printf("libhair %u.%u.%u: context of %zu bytes\n", hair_version() >> 16, (hair_version() >> 8) & 255,
           hair_version() & 255, bytes);
    printf("clusters %u (roots %u, leaves %u, depth %u)\n", st.clusters, st.roots, st.leaves, st.max_depth);
    printf("strands %u sampled, %u owned, %u segments each\n", st.strands, st.owned_strands, st.segments);
    if (view.strand_count) {
        const float *p = view.positions;
        const float *tip = p + 3 * (view.vertices_per_strand - 1);
        printf("strand 0: root (%.2f, %.2f, %.2f) cm, tip (%.2f, %.2f, %.2f) cm\n", p[0], p[1], p[2], tip[0], tip[1],
               tip[2]);
    }
    free(mem);
    return 0;
}
