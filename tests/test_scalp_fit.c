/* Scalp fitting (§4.2): the fitted grid lies on the mesh within 1 mm at its
 * control points, on the built-in head and the shared one; picked points;
 * bad input. */
#include "test_geom.h"

static void fit_check(hair_mesh *m, const char *name, const float center[3])
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_scalp_fit_desc d;
    float grid[3 * 81], worst = 0, pos[3], nrm[3];
    uint32_t cols, rows, i;
    CHECK(ctx);
    hair_scalp_fit_desc_init(&d);
    if (center) memcpy(d.center, center, sizeof d.center);
    CHECK_OK(hair_scalp_fit(ctx, m, &d));
    CHECK_OK(hair_scalp_get_grid(ctx, &cols, &rows, grid, 3 * 81));
    CHECK(cols == 9 && rows == 9);
    for (i = 0; i < 81; i++) {
        double q[3] = {grid[3 * i], grid[3 * i + 1], grid[3 * i + 2]};
        double dd = fabs(test_mesh_distance(m, q));
        if (dd > worst) worst = (float)dd;
    }
    printf("scalp fit: %s, control points at most %.2e cm from the mesh\n", name, worst);
    CHECK(worst <= 0.1f);
    /* the normal points out of the head at the crown */
    CHECK_OK(hair_scalp_eval(ctx, 0.5f, 0.3f, pos, nrm));
    CHECK(nrm[1] > 0.3f);
    /* hair grows on it and the update runs */
    {
        hair_root_desc rd;
        hair_cluster c;
        hair_root_desc_init(&rd);
        rd.contour.center[0] = 0.5f;
        rd.contour.center[1] = 0.4f;
        rd.contour.radius = 0.1f;
        CHECK_OK(hair_cluster_create_root(ctx, &rd, &c));
        CHECK_OK(hair_update(ctx));
    }
}

static void scalp_fit_builtin(void)
{
    void *mb;
    hair_mesh *m = test_mesh_default_head(&mb);
    CHECK(m);
    fit_check(m, "built-in head", NULL);
    free(mb);
}

static void scalp_fit_shared(void)
{
    void *mb;
    hair_mesh *m;
    const char *dir;
    REQUIRE_DATA(dir);
    m = test_mesh_lee_perry_smith(&mb);
    CHECK(m);
    fit_check(m, "Lee Perry-Smith", NULL);
    free(mb);
    m = test_mesh_ict(&mb);
    CHECK(m);
    fit_check(m, "ICT (open)", NULL);
    free(mb);
}

static void scalp_fit_points_and_errors(void)
{
    void *mb;
    hair_mesh *m = test_mesh_default_head(&mb);
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_scalp_fit_desc d;
    float pts[3 * 9], grid[3 * 9];
    uint32_t i, cols, rows;
    CHECK(m && ctx);
    for (i = 0; i < 9; i++) {
        /* a 3 x 3 grid of points floating above the crown */
        pts[3 * i] = -4.0f + 4.0f * (float)(i % 3);
        pts[3 * i + 1] = 12.0f;
        pts[3 * i + 2] = 4.0f - 4.0f * (float)(i / 3);
    }
    hair_scalp_fit_desc_init(&d);
    d.cols = d.rows = 3;
    d.points = pts;
    CHECK_OK(hair_scalp_fit(ctx, m, &d));
    CHECK_OK(hair_scalp_get_grid(ctx, &cols, &rows, grid, 27));
    for (i = 0; i < 9; i++) {
        double q[3] = {grid[3 * i], grid[3 * i + 1], grid[3 * i + 2]};
        CHECK(fabs(test_mesh_distance(m, q)) < 0.1);
        CHECK(grid[3 * i + 1] > 5);
    }
    hair_scalp_fit_desc_init(&d);
    d.side = 2;
    CHECK(hair_scalp_fit(ctx, m, &d) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "side"));
    hair_scalp_fit_desc_init(&d);
    d.cols = 40;
    CHECK(hair_scalp_fit(ctx, m, &d) == HAIR_E_ARGUMENT);
    CHECK(hair_scalp_fit(ctx, NULL, &d) == HAIR_E_ARGUMENT);
    free(mb);
}

const test_case scalp_fit_tests[] = {
    {"scalp_fit_builtin", scalp_fit_builtin},
    {"scalp_fit_shared", scalp_fit_shared},
    {"scalp_fit_points_and_errors", scalp_fit_points_and_errors},
    {NULL, NULL},
};
