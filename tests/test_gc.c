/* Generalized cylinders: equation 4 and its parts (§4.1). */
#include "test.h"
#include "gc.h"
#include "vec.h"

/* A root cluster whose GC is replaced by a curved, scaled, twisted one. */
static hair_cluster make_gc(hair_ctx *ctx, hair_gc *g, float twist0, float twist1, float sn, float sb)
{
    hair_root_desc rd;
    hair_cluster c = {0};
    uint32_t k, i, K;
    hair_root_desc_init(&rd);
    rd.contour.center[0] = 0.5f;
    rd.contour.center[1] = 0.4f;
    if (hair_cluster_create_root(ctx, &rd, &c) != HAIR_OK) return c;
    hair_cluster_get_gc(ctx, c, g);
    K = g->control_points;
    for (k = 0; k < K; k++) {
        float t = (float)k / (float)(K - 1);
        g->points[k][0] = 5.0f * sinf(2.0f * t);
        g->points[k][1] = 9.0f - 20.0f * t;
        g->points[k][2] = 3.0f * t * t;
        g->radius[k] = 1.0f + 0.5f * t;
        for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) g->offsets[k][i] = 0.3f * sinf(3.0f * (float)i) * (1.0f - 0.5f * t);
        g->scale_n[k] = sn * (1.0f + 0.2f * t);
        g->scale_b[k] = sb;
        g->twist[k] = twist0 + (twist1 - twist0) * t;
    }
    g->normal0[0] = 0; g->normal0[1] = 0; g->normal0[2] = 1;
    if (hair_cluster_set_gc(ctx, c, g) != HAIR_OK) c.id = 0;
    return c;
}

/* Independent evaluation of R(theta,t), S_N, S_B, W from the hair_gc. */
static double lin(const float *v, uint32_t K, double t)
{
    double u = t * (K - 1);
    uint32_t i = (uint32_t)u;
    if (i > K - 2) i = K - 2;
    return v[i] + (u - i) * (v[i + 1] - v[i]);
}

static double contour_R(const hair_gc *g, double theta, double t)
{
    uint32_t K = g->control_points, i, j, k;
    double u = t * (K - 1), a, th, f, R[2];
    i = (uint32_t)u;
    if (i > K - 2) i = K - 2;
    a = u - i;
    th = fmod(theta, 2 * M_PI);
    if (th < 0) th += 2 * M_PI;
    f = th / (2 * M_PI / HAIR_CONTOUR_SAMPLES);
    j = (uint32_t)f;
    f -= j;
    for (k = 0; k < 2; k++) {
        const float *o = g->offsets[i + k];
        R[k] = g->radius[i + k] + o[j % 32] + f * (o[(j + 1) % 32] - o[j % 32]);
    }
    return (1 - a) * R[0] + a * R[1];
}

static void gc_r0_lies_on_skeleton(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_gc g;
    hair_cluster c;
    int i;
    CHECK(ctx);
    c = make_gc(ctx, &g, 0.3f, 2.0f, 1.3f, 0.7f);
    CHECK(c.id);
    for (i = 0; i <= 50; i++) {
        float t = (float)i / 50.0f, v[3], f[12];
        CHECK_OK(hair_cluster_eval(ctx, c, 0.0f, 1.234f, t, v));
        CHECK_OK(hair_cluster_eval_frame(ctx, c, t, f));
        CHECK_NEAR(v[0], f[0], 1e-6);
        CHECK_NEAR(v[1], f[1], 1e-6);
        CHECK_NEAR(v[2], f[2], 1e-6);
    }
    /* and the skeleton interpolates the control points */
    for (i = 0; i < (int)g.control_points; i++) {
        float f[12];
        CHECK_OK(hair_cluster_eval_frame(ctx, c, (float)i / (float)(g.control_points - 1), f));
        CHECK_NEAR(f[0], g.points[i][0], 1e-5);
        CHECK_NEAR(f[1], g.points[i][1], 1e-5);
        CHECK_NEAR(f[2], g.points[i][2], 1e-5);
    }
}

/* V - C = r R (cos(th) S_N N + sin(th) S_B B), th = theta + W(t). */
static void gc_equation_4_components(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_gc g;
    hair_cluster c;
    int i, j;
    CHECK(ctx);
    c = make_gc(ctx, &g, 0.5f, -1.5f, 1.4f, 0.6f);
    CHECK(c.id);
    for (i = 0; i <= 20; i++)
        for (j = 0; j < 24; j++) {
            float t = (float)i / 20.0f, theta = (float)j * 0.29f, r = 0.8f, v[3], f[12], d[3];
            double R = contour_R(&g, theta, t), th = theta + lin(g.twist, g.control_points, t);
            double sn = lin(g.scale_n, g.control_points, t), sb = lin(g.scale_b, g.control_points, t);
            CHECK_OK(hair_cluster_eval(ctx, c, r, theta, t, v));
            CHECK_OK(hair_cluster_eval_frame(ctx, c, t, f));
            d[0] = v[0] - f[0]; d[1] = v[1] - f[1]; d[2] = v[2] - f[2];
            CHECK_NEAR(hair__dot3(d, f + 3), 0.0, 1e-4);
            CHECK_NEAR(hair__dot3(d, f + 6), r * R * cos(th) * sn, 1e-4);
            CHECK_NEAR(hair__dot3(d, f + 9), r * R * sin(th) * sb, 1e-4);
        }
}

/* With unit scales |V - C| = r R(theta, t) at every angle. */
static void gc_distance_is_r_times_R(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_gc g;
    hair_cluster c;
    uint32_t k;
    int i, j;
    CHECK(ctx);
    c = make_gc(ctx, &g, 0.0f, 0.0f, 1.0f, 1.0f);
    CHECK(c.id);
    for (k = 0; k < g.control_points; k++) g.scale_n[k] = 1.0f;
    CHECK_OK(hair_cluster_set_gc(ctx, c, &g));
    for (i = 0; i <= 16; i++)
        for (j = 0; j < 64; j++) {
            float t = (float)i / 16.0f, theta = (float)(2 * M_PI * j / 64), r = 0.37f + 0.01f * (float)j, v[3], f[12], d[3];
            CHECK_OK(hair_cluster_eval(ctx, c, r, theta, t, v));
            CHECK_OK(hair_cluster_eval_frame(ctx, c, t, f));
            d[0] = v[0] - f[0]; d[1] = v[1] - f[1]; d[2] = v[2] - f[2];
            CHECK_NEAR(sqrt(hair__dot3(d, d)), r * contour_R(&g, theta, t), 2e-5);
        }
}

/* A constant twist W rotates every offset by W: V_W(r, theta) = V_0(r, theta + W). */
static void gc_twist_rotates_offsets(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_gc g0, gw;
    hair_cluster c0, cw;
    const float w = 1.1f;
    int i, j;
    CHECK(ctx);
    c0 = make_gc(ctx, &g0, 0.0f, 0.0f, 1.0f, 1.0f);
    cw = make_gc(ctx, &gw, w, w, 1.0f, 1.0f);
    CHECK(c0.id && cw.id);
    /* make the contours circles so only the direction of the offset matters */
    for (i = 0; i < (int)g0.control_points; i++) {
        memset(g0.offsets[i], 0, sizeof g0.offsets[i]);
        memset(gw.offsets[i], 0, sizeof gw.offsets[i]);
    }
    CHECK_OK(hair_cluster_set_gc(ctx, c0, &g0));
    CHECK_OK(hair_cluster_set_gc(ctx, cw, &gw));
    for (i = 0; i <= 10; i++)
        for (j = 0; j < 16; j++) {
            float t = (float)i / 10.0f, theta = (float)j * 0.4f, a[3], b[3];
            CHECK_OK(hair_cluster_eval(ctx, cw, 1.0f, theta, t, a));
            CHECK_OK(hair_cluster_eval(ctx, c0, 1.0f, theta + w, t, b));
            CHECK_NEAR(a[0], b[0], 2e-5);
            CHECK_NEAR(a[1], b[1], 2e-5);
            CHECK_NEAR(a[2], b[2], 2e-5);
        }
}

/* The contour is linear in theta: at the sample angles it equals s + offset_i. */
static void gc_contour_samples_exact(void)
{
    float off[HAIR_CONTOUR_SAMPLES];
    int i;
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) off[i] = 0.1f * (float)(i % 5);
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) {
        float th = (float)(2 * M_PI * i / HAIR_CONTOUR_SAMPLES);
        CHECK_NEAR(hair__contour_radius(2.0f, off, th), 2.0f + off[i], 1e-5);
        /* half way between samples: the mean of the two */
        CHECK_NEAR(hair__contour_radius(2.0f, off, th + (float)(M_PI / HAIR_CONTOUR_SAMPLES)),
                   2.0f + 0.5f * (off[i] + off[(i + 1) % 32]), 1e-5);
    }
    /* angles outside [0, 2pi) wrap */
    CHECK_NEAR(hair__contour_radius(2.0f, off, (float)(-2 * M_PI + 0.01)), hair__contour_radius(2.0f, off, 0.01f), 1e-4);
    CHECK_NEAR(hair__contour_radius(2.0f, off, (float)(6 * M_PI + 0.5)), hair__contour_radius(2.0f, off, 0.5f), 1e-4);
}

const test_case gc_tests[] = {
    {"gc_r0_lies_on_skeleton", gc_r0_lies_on_skeleton},
    {"gc_equation_4_components", gc_equation_4_components},
    {"gc_distance_is_r_times_R", gc_distance_is_r_times_R},
    {"gc_twist_rotates_offsets", gc_twist_rotates_offsets},
    {"gc_contour_samples_exact", gc_contour_samples_exact},
    {NULL, NULL},
};
