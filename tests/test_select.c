/* Selection (§5.3): ray pick, sphere, scalp rectangle and lasso, depth filter. */
#include "test.h"

static hair_cluster root_at(hair_ctx *ctx, float u, float v)
{
    return test_root_at(ctx, u, v, 0.08f, 12.0f);
}

static int contains(const hair_cluster *list, uint32_t n, hair_cluster c)
{
    uint32_t i;
    for (i = 0; i < n; i++)
        if (list[i].id == c.id) return 1;
    return 0;
}

static void select_ray_picks_control_point(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster a, b;
    hair_gc g;
    hair_pick pick;
    float origin[3], dir[3];
    uint32_t k;
    CHECK(ctx);
    a = root_at(ctx, 0.3f, 0.3f);
    b = root_at(ctx, 0.7f, 0.6f);
    CHECK_OK(hair_cluster_get_gc(ctx, b, &g));
    for (k = 0; k < g.control_points; k++) {
        /* a ray from 30 cm away, passing 0.1 cm beside control point k */
        dir[0] = -1; dir[1] = 0.05f; dir[2] = 0.02f;
        origin[0] = g.points[k][0] + 30.0f;
        origin[1] = g.points[k][1] - 30.0f * 0.05f + 0.1f;
        origin[2] = g.points[k][2] - 30.0f * 0.02f;
        CHECK_OK(hair_select_ray(ctx, origin, dir, 0.5f, 0, &pick));
        CHECK(pick.cluster.id == b.id);
        CHECK(pick.control_point == k);
        CHECK(pick.distance < 0.11f);
        CHECK_NEAR(pick.ray_t, 30.0, 0.5);
    }
    /* nothing within the radius */
    origin[0] = 100; origin[1] = 100; origin[2] = 100;
    dir[0] = 1; dir[1] = 0; dir[2] = 0;
    CHECK(hair_select_ray(ctx, origin, dir, 0.5f, 0, &pick) == HAIR_E_NOT_FOUND);
    dir[0] = 0;
    CHECK(hair_select_ray(ctx, origin, dir, 0.5f, 0, &pick) == HAIR_E_ARGUMENT); /* zero direction */
    dir[0] = NAN;
    CHECK(hair_select_ray(ctx, origin, dir, 0.5f, 0, &pick) == HAIR_E_ARGUMENT);
    (void)a;
}

static void select_sphere(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster a, b, out[4];
    hair_gc g;
    uint32_t n;
    CHECK(ctx);
    a = root_at(ctx, 0.3f, 0.3f);
    b = root_at(ctx, 0.7f, 0.6f);
    CHECK_OK(hair_cluster_get_gc(ctx, a, &g));
    CHECK_OK(hair_select_sphere(ctx, g.points[5], 0.5f, 0, out, 4, &n));
    CHECK(n == 1 && out[0].id == a.id);
    CHECK_OK(hair_select_sphere(ctx, g.points[5], 100.0f, 0, out, 4, &n));
    CHECK(n == 2 && contains(out, 2, a) && contains(out, 2, b));
    CHECK_OK(hair_select_sphere(ctx, g.points[5], 100.0f, 0, out, 1, &n)); /* cap < found */
    CHECK(n == 2);
}

static void select_rect_lasso_and_depth(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster a, b, c, out[64];
    hair_subdivide_desc sd;
    uint32_t n, i;
    const float tri[6] = {0.2f, 0.2f, 0.8f, 0.2f, 0.5f, 0.75f}; /* holds a and b, not c */
    CHECK(ctx);
    a = root_at(ctx, 0.3f, 0.3f);
    b = root_at(ctx, 0.6f, 0.4f);
    c = root_at(ctx, 0.5f, 0.9f);
    CHECK_OK(hair_select_rect(ctx, 0.25f, 0.25f, 0.35f, 0.35f, 0, out, 64, &n));
    CHECK(n == 1 && out[0].id == a.id);
    CHECK_OK(hair_select_rect(ctx, 1, 1, 0, 0, 0, out, 64, &n)); /* corners in any order */
    CHECK(n == 3);
    CHECK_OK(hair_select_lasso(ctx, tri, 3, 0, out, 64, &n));
    CHECK(n == 2 && contains(out, n, a) && contains(out, n, b) && !contains(out, n, c));
    CHECK(hair_select_lasso(ctx, tri, 2, 0, out, 64, &n) == HAIR_E_ARGUMENT);
    /* depth filter: children of a show only from depth limit 2 */
    hair_subdivide_desc_init(&sd);
    sd.count = 5;
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, NULL, 0));
    CHECK_OK(hair_select_rect(ctx, 0, 0, 1, 1, 1, out, 64, &n));
    CHECK(n == 3);
    for (i = 0; i < n; i++) CHECK(hair_cluster_parent(ctx, out[i]).id == 0);
    CHECK_OK(hair_select_rect(ctx, 0, 0, 1, 1, 2, out, 64, &n));
    CHECK(n == 8);
    CHECK_OK(hair_select_rect(ctx, 0, 0, 1, 1, 0, out, 64, &n));
    CHECK(n == 8);
    CHECK(hair_cluster_visible(ctx, hair_cluster_first_child(ctx, a), 1) == 0);
    CHECK(hair_cluster_visible(ctx, hair_cluster_first_child(ctx, a), 2) == 1);
    CHECK(hair_cluster_visible(ctx, a, 1) == 1);
    /* traversal: first child, next/previous sibling, parent */
    {
        hair_cluster k = hair_cluster_first_child(ctx, a), k2 = hair_cluster_next_sibling(ctx, k);
        CHECK(k.id && k2.id);
        CHECK(hair_cluster_prev_sibling(ctx, k2).id == k.id);
        CHECK(hair_cluster_parent(ctx, k2).id == a.id);
    }
}

const test_case select_tests[] = {
    {"select_ray_picks_control_point", select_ray_picks_control_point},
    {"select_sphere", select_sphere},
    {"select_rect_lasso_and_depth", select_rect_lasso_and_depth},
    {NULL, NULL},
};
