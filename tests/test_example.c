/* The built-in Table 1 model. */
#include "test.h"

static void example_counts(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_model_stats st;
    CHECK(ctx);
    hair_model_get_stats(ctx, &st);
    CHECK(st.roots == 30);
    CHECK(st.leaves == 1080);
    CHECK(st.clusters == 30 + 180 + 1080);
    CHECK(st.max_depth == 2);
    CHECK(st.strands == 10000);
    CHECK(st.owned_strands > 9900); /* a few roots at the scalp's corners stay bald */
    CHECK(st.segments == 40);
    CHECK(st.dirty_clusters == 0);
}

/* Strands hang down around the head and stay out of a 9 cm sphere. */
static void example_shape(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_strands_view v;
    uint32_t i, j, below = 0;
    double inside = 0;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        const float *s = v.positions + 3 * (size_t)i * v.vertices_per_strand;
        const float *tip = s + 3 * (v.vertices_per_strand - 1);
        if (tip[1] < s[1]) below++;
        for (j = 1; j < v.vertices_per_strand; j++) {
            const float *p = s + 3 * j;
            double r = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            if (9.0 - r > inside) inside = 9.0 - r;
        }
    }
    CHECK(below > v.strand_count * 9 / 10);
    CHECK_MSG(inside < 0.5, "a strand vertex is %.3g cm inside the head sphere", inside);
}

static void example_seeds_differ(void)
{
    hair_ctx *a = test_ctx_example(1), *b = test_ctx_example(2);
    CHECK(a && b);
    CHECK(hair_model_hash(a) != hair_model_hash(b));
}

const test_case example_tests[] = {
    {"example_counts", example_counts},
    {"example_shape", example_shape},
    {"example_seeds_differ", example_seeds_differ},
    {NULL, NULL},
};
