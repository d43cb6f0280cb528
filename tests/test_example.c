/* The built-in Table 1 model. */
#include "test_geom.h"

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

/* Strands hang down around the head and stay out of the built-in head,
 * which the default scalp is wrapped over (past the first 2 cm: the roots
 * lie on the scalp's sphere, and the head's cranium stands out of it by up
 * to 0.75 cm between the scalp's control points). */
static void example_shape(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_strands_view v;
    hair_cpt_desc cd;
    hair_cpt *cpt = NULL;
    void *mb, *cb;
    hair_mesh *head = test_mesh_default_head(&mb);
    uint32_t i, j, below = 0;
    double inside = 0;
    CHECK(ctx && head);
    hair_cpt_desc_init(&cd);
    cb = malloc(hair_cpt_size(&cd));
    CHECK(cb && hair_cpt_init(&cd, cb, hair_cpt_size(&cd), &cpt) == HAIR_OK && hair_cpt_build(cpt, head, NULL, NULL) == HAIR_OK);
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        const float *s = v.positions + 3 * (size_t)i * v.vertices_per_strand;
        const float *tip = s + 3 * (v.vertices_per_strand - 1);
        double arc = 0;
        if (tip[1] < s[1]) below++;
        for (j = 1; j < v.vertices_per_strand; j++) {
            const float *p = s + 3 * j, *q = p - 3;
            float d;
            arc += sqrt((double)(p[0] - q[0]) * (p[0] - q[0]) + (double)(p[1] - q[1]) * (p[1] - q[1]) + (double)(p[2] - q[2]) * (p[2] - q[2]));
            hair_cpt_query(cpt, p, &d, NULL);
            if (arc > 2.0 && -d > inside) inside = -d;
        }
    }
    free(cb);
    free(mb);
    CHECK(below > v.strand_count * 9 / 10);
    CHECK_MSG(inside < 0.5, "a strand vertex is %.3g cm inside the built-in head", inside);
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
