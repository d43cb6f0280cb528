/* The scalp patch (§4.2). */
#include "test.h"
#include "vec.h"

static void scalp_interpolates_grid(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    float grid[HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID * 3], p[3];
    uint32_t cols, rows, i, j;
    CHECK(ctx);
    CHECK_OK(hair_scalp_get_grid(ctx, &cols, &rows, grid, sizeof grid / sizeof grid[0]));
    CHECK(cols == 9 && rows == 9);
    for (j = 0; j < rows; j++)
        for (i = 0; i < cols; i++) {
            const float *q = grid + 3 * (j * cols + i);
            CHECK_OK(hair_scalp_eval(ctx, (float)i / (float)(cols - 1), (float)j / (float)(rows - 1), p, NULL));
            CHECK_NEAR(p[0], q[0], 1e-5);
            CHECK_NEAR(p[1], q[1], 1e-5);
            CHECK_NEAR(p[2], q[2], 1e-5);
        }
}

/* The default scalp lies on the 9 cm sphere (between grid points too, to
 * the accuracy of a Catmull-Rom arc) and its normals point outward. */
static void scalp_default_on_sphere_outward(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    int i, j;
    CHECK(ctx);
    for (j = 0; j <= 40; j++)
        for (i = 0; i <= 40; i++) {
            float p[3], n[3];
            CHECK_OK(hair_scalp_eval(ctx, (float)i / 40.0f, (float)j / 40.0f, p, n));
            CHECK_NEAR(sqrt(hair__dot3(p, p)), 9.0, 0.02);
            CHECK_NEAR(hair__dot3(n, n), 1.0, 1e-5);
            CHECK(hair__dot3(n, p) / 9.0 > 0.98);
        }
    /* v = 0 is the front hairline (+z, above the eyes), v = 1 the nape (-z, low) */
    {
        float f[3], b[3];
        CHECK_OK(hair_scalp_eval(ctx, 0.5f, 0.0f, f, NULL));
        CHECK_OK(hair_scalp_eval(ctx, 0.5f, 1.0f, b, NULL));
        CHECK(f[2] > 6 && f[1] > 3);
        CHECK(b[2] < -6 && b[1] < -3);
    }
}

static void scalp_normal_matches_cross_product(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    float grid[5 * 4 * 3];
    int i, j;
    CHECK(ctx);
    /* a wavy height field z = f(x, y) over a 5 x 4 grid */
    for (j = 0; j < 4; j++)
        for (i = 0; i < 5; i++) {
            float *q = grid + 3 * (j * 5 + i);
            q[0] = (float)i * 2.0f;
            q[1] = (float)j * 3.0f;
            q[2] = (float)((i * j) % 3);
        }
    CHECK_OK(hair_scalp_set_grid(ctx, 5, 4, grid));
    for (j = 1; j < 20; j++)
        for (i = 1; i < 20; i++) {
            float u = (float)i / 20.0f, v = (float)j / 20.0f, h = 1e-3f, p[3], n[3], a[3], b[3], du[3], dv[3], c[3];
            int k;
            CHECK_OK(hair_scalp_eval(ctx, u, v, p, n));
            CHECK_OK(hair_scalp_eval(ctx, u + h, v, a, NULL));
            CHECK_OK(hair_scalp_eval(ctx, u - h, v, b, NULL));
            for (k = 0; k < 3; k++) du[k] = a[k] - b[k];
            CHECK_OK(hair_scalp_eval(ctx, u, v + h, a, NULL));
            CHECK_OK(hair_scalp_eval(ctx, u, v - h, b, NULL));
            for (k = 0; k < 3; k++) dv[k] = a[k] - b[k];
            hair__cross3(du, dv, c);
            hair__normalize3(c);
            CHECK_NEAR(hair__dot3(c, n), 1.0, 1e-3);
            CHECK(n[2] > 0); /* x cross y = +z for this grid order */
        }
}

static void scalp_change_moves_roots(void)
{
    hair_ctx *ctx = test_ctx_example(3);
    float grid[9 * 9 * 3];
    hair_strands_view v;
    uint32_t cols, rows, i;
    hair_strand_info info;
    float p[3];
    CHECK(ctx);
    CHECK_OK(hair_scalp_get_grid(ctx, &cols, &rows, grid, 9 * 9 * 3));
    for (i = 0; i < 9 * 9 * 3; i++) grid[i] *= 1.1f; /* a larger head */
    CHECK_OK(hair_scalp_set_grid(ctx, 9, 9, grid));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(v.strand_count > 9000);
    for (i = 0; i < v.strand_count; i += 97) {
        CHECK_OK(hair_strand_get_info(ctx, i, &info));
        CHECK_OK(hair_scalp_eval(ctx, info.root_uv[0], info.root_uv[1], p, NULL));
        CHECK_NEAR(v.positions[3 * i * v.vertices_per_strand], p[0], 1e-5);
        CHECK_NEAR(v.positions[3 * i * v.vertices_per_strand + 1], p[1], 1e-5);
        CHECK_NEAR(v.positions[3 * i * v.vertices_per_strand + 2], p[2], 1e-5);
        CHECK_NEAR(sqrt(hair__dot3(p, p)), 9.9, 0.03);
    }
}

const test_case scalp_tests[] = {
    {"scalp_interpolates_grid", scalp_interpolates_grid},
    {"scalp_default_on_sphere_outward", scalp_default_on_sphere_outward},
    {"scalp_normal_matches_cross_product", scalp_normal_matches_cross_product},
    {"scalp_change_moves_roots", scalp_change_moves_roots},
    {NULL, NULL},
};
