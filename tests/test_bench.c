/* The bench's scalar reference update (bench/reference_update.c), against
 * which hair-bench reports the library's update as a ratio: it must make
 * the same strands, or the ratio would compare unlike things. */
#include "test.h"
#include "../bench/reference_update.h"

/* Largest distance between the vertices of two strand buffers. */
static double buffer_distance(const float *a, const float *b, size_t floats)
{
    double worst = 0;
    size_t i;
    for (i = 0; i + 2 < floats; i += 3) {
        const double d = sqrt(pow(a[i] - b[i], 2) + pow(a[i + 1] - b[i + 1], 2) + pow(a[i + 2] - b[i + 2], 2));
        if (d > worst) worst = d;
    }
    return worst;
}

/* A context holding the example in a style, 3,000 strands of `segments`. */
static hair_ctx *styled(int32_t style, uint32_t segments)
{
    hair_example_desc ex;
    hair_ctx *ctx = test_ctx_new(NULL);
    if (!ctx) return NULL;
    hair_example_desc_init(&ex);
    ex.style = style;
    ex.strands = 3000;
    ex.segments = segments;
    if (hair_example_build(ctx, &ex) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

/* The reference's strands are the library's, within REF_TOLERANCE_CM on
 * the Table 1 style and REF_CURLED_TOLERANCE_CM on the curly one, the two
 * the bench times by default
 * (the library reads eq. 4 and the curls' axes from tables of 8 samples a
 * control interval, the reference evaluates them); and in every style its
 * control points are eq. 4 with the curls as the library evaluates them
 * exactly (hair_cluster_eval), so what the ratio compares is the same
 * update. Without its curls the reference's curly control points were 6.7 cm
 * off. */
static void reference_makes_the_library_strands(void)
{
    int32_t style;
    for (style = 0; style < HAIR_STYLE_COUNT; style++) {
        const uint32_t K = 8, m = 5, S = (K - 1) * m;
        hair_ctx *ctx = styled(style, S);
        hair_strands_view v;
        ref_model ref;
        float *out;
        double table = 0, exact = 0;
        uint32_t i, k;
        size_t floats;
        CHECK(ctx);
        hair_strands_get_view(ctx, &v);
        floats = (size_t)v.strand_count * v.vertices_per_strand * 3;
        CHECK(ref_model_load(&ref, ctx) == 0);
        CHECK(ref.strand_count == v.strand_count && ref.segments == S && ref.K == K);
        out = malloc(sizeof(float) * floats);
        CHECK(out);
        /* in two ranges, as the bench's threads run it */
        ref_update(&ref, 0, v.strand_count / 3, out);
        ref_update(&ref, v.strand_count / 3, v.strand_count - v.strand_count / 3, out);
        table = buffer_distance(out, v.positions, floats);
        for (i = 0; i < v.strand_count; i += 5) {
            hair_strand_info info;
            const float *s = out + 3 * (size_t)i * v.vertices_per_strand;
            CHECK_OK(hair_strand_get_info(ctx, i, &info));
            CHECK(s[0] == v.positions[3 * (size_t)i * v.vertices_per_strand]); /* eq. 5: the same root */
            for (k = 1; k < K; k++) {
                float p[3];
                const float *q = s + 3 * (k * m);
                double e;
                CHECK_OK(hair_cluster_eval(ctx, info.owner, info.r, info.theta, info.eta * (float)k / (float)(K - 1), p));
                e = sqrt(pow(q[0] - p[0], 2) + pow(q[1] - p[1], 2) + pow(q[2] - p[2], 2));
                if (e > exact) exact = e;
            }
        }
        printf("  bench reference, %s: %.3g cm from the library's strands, control points %.2g cm from eq. 4\n", hair_style_name(style), table, exact);
        CHECK_MSG(exact < 5e-4, "%s: the reference's control points are %.3g cm from eq. 4", hair_style_name(style), exact);
        if (style == HAIR_STYLE_DEFAULT || style == HAIR_STYLE_CURLY) {
            const double tolerance = style == HAIR_STYLE_CURLY ? REF_CURLED_TOLERANCE_CM : REF_TOLERANCE_CM;
            CHECK_MSG(table < tolerance, "%s: the reference's strands are %.4g cm from the library's (tolerance %g)", hair_style_name(style), table, tolerance);
        }
        free(out);
        ref_model_free(&ref);
        test_ctx_free(ctx);
    }
}

/* Breaking the reference on purpose is seen: a strand range the reference
 * did not make differs from the library's. */
static void reference_check_can_fail(void)
{
    hair_ctx *ctx = styled(HAIR_STYLE_DEFAULT, 40);
    hair_strands_view v;
    ref_model ref;
    float *out;
    size_t floats;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    floats = (size_t)v.strand_count * v.vertices_per_strand * 3;
    CHECK(ref_model_load(&ref, ctx) == 0);
    out = calloc(floats, sizeof(float));
    CHECK(out);
    ref_update(&ref, 0, v.strand_count - 1, out); /* the last strand left out */
    CHECK(buffer_distance(out, v.positions, floats) > 1.0);
    ref.eta[0] *= 0.9f; /* a wrong tip length on strand 0 */
    ref_update(&ref, 0, v.strand_count, out);
    CHECK(buffer_distance(out, v.positions, floats) > REF_TOLERANCE_CM);
    free(out);
    ref_model_free(&ref);
    test_ctx_free(ctx);
}

const test_case bench_tests[] = {
    {"reference_makes_the_library_strands", reference_makes_the_library_strands},
    {"reference_check_can_fail", reference_check_can_fail},
    {NULL, NULL},
};
