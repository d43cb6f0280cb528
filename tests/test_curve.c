/* Uniform Catmull-Rom curves, rotation-minimizing frames, closest point (§4.1, App. C). */
#include "test.h"
#include "curve.h"
#include "vec.h"

static void helix(float *pts, uint32_t n, float radius, float pitch, float turns)
{
    uint32_t k;
    for (k = 0; k < n; k++) {
        double a = 2 * M_PI * turns * (double)k / (double)(n - 1);
        pts[3 * k] = (float)(radius * cos(a));
        pts[3 * k + 1] = (float)(pitch * (double)k);
        pts[3 * k + 2] = (float)(radius * sin(a));
    }
}

/* Rotation-minimizing frames of a free curve at every substep, as frames
 * are stored (point, unit tangent, normal): the points and tangents from
 * the curve, the normals from libhair's double-reflection chain. */
static void curve_rmf(const float *pts, uint32_t n, const float n0[3], float *frames)
{
    const uint32_t count = (n - 1) * HAIR__RMF_SUBSTEPS + 1;
    uint32_t q;
    for (q = 0; q < count; q++) {
        float *f = frames + (size_t)q * HAIR__FRAME_FLOATS;
        hair__curve_eval(pts, n, (float)q / (float)(count - 1), f, f + 3);
        hair__normalize3(f + 3);
    }
    hair__rmf_chain(frames, HAIR__FRAME_FLOATS, count, 3, 6, n0);
}

static void curve_interpolates_control_points(void)
{
    float pts[16 * 3], p[3], d[3];
    uint32_t n, k;
    for (n = 4; n <= 16; n++) {
        helix(pts, n, 3.0f, 1.5f, 1.3f);
        for (k = 0; k < n; k++) {
            hair__curve_eval(pts, n, (float)k / (float)(n - 1), p, d);
            CHECK_NEAR(p[0], pts[3 * k], 1e-5);
            CHECK_NEAR(p[1], pts[3 * k + 1], 1e-5);
            CHECK_NEAR(p[2], pts[3 * k + 2], 1e-5);
        }
    }
}

static void curve_derivative_matches_difference(void)
{
    float pts[8 * 3], a[3], b[3], d[3];
    int i, c;
    helix(pts, 8, 2.0f, 1.0f, 0.8f);
    for (i = 1; i < 100; i++) {
        float t = (float)i / 100.0f, h = 1e-3f;
        hair__curve_eval(pts, 8, t, 0, d);
        hair__curve_eval(pts, 8, t - h, a, 0);
        hair__curve_eval(pts, 8, t + h, b, 0);
        for (c = 0; c < 3; c++) CHECK_NEAR(d[c], (b[c] - a[c]) / (2 * h), 2e-2 * (1 + fabs(d[c])));
    }
}

static void curve_dense_weights_sum_to_one(void)
{
    float w[16], dw[16];
    uint32_t n, i, j;
    for (n = 4; n <= 16; n++)
        for (i = 0; i <= 100; i++) {
            double sw = 0, sd = 0;
            hair__catmull_dense(n, (float)(n - 1) * (float)i / 100.0f, (int)(i & 1), w, dw);
            for (j = 0; j < n; j++) { sw += w[j]; sd += dw[j]; }
            CHECK_NEAR(sw, 1.0, 1e-5);
            CHECK_NEAR(sd, 0.0, 1e-4);
        }
}

static void frame_at(const float *pts, const float *normals, uint32_t n, float t, float f[12])
{
    hair__curve_frame(pts, normals, n, t, f, f + 3, f + 6, f + 9);
}

static void curve_frames_orthonormal(void)
{
    float pts[12 * 3], normals[HAIR__FRAME_FLOATS * ((12 - 1) * HAIR__RMF_SUBSTEPS + 1)], n0[3] = {0, 0, 1}, f[12];
    int i;
    helix(pts, 12, 3.0f, 0.7f, 2.0f);
    curve_rmf(pts, 12, n0, normals);
    for (i = 0; i <= 200; i++) {
        float *T = f + 3, *N = f + 6, *B = f + 9, x[3];
        frame_at(pts, normals, 12, (float)i / 200.0f, f);
        CHECK_NEAR(hair__dot3(T, T), 1, 1e-5);
        CHECK_NEAR(hair__dot3(N, N), 1, 1e-5);
        CHECK_NEAR(hair__dot3(B, B), 1, 1e-5);
        CHECK_NEAR(hair__dot3(T, N), 0, 1e-5);
        CHECK_NEAR(hair__dot3(T, B), 0, 1e-5);
        CHECK_NEAR(hair__dot3(N, B), 0, 1e-5);
        hair__cross3(N, B, x); /* right-handed: N x B = T */
        CHECK_NEAR(hair__dot3(x, T), 1, 1e-5);
    }
}

/* On a planar curve a rotation-minimizing frame that starts with N
 * perpendicular to the plane keeps it so, and one that starts in the plane
 * stays in the plane. */
static void curve_rmf_planar(void)
{
    float pts[8 * 3], normals[HAIR__FRAME_FLOATS * ((8 - 1) * HAIR__RMF_SUBSTEPS + 1)], up[3] = {0, 0, 1}, flat[3] = {1, 0, 0}, f[12];
    int k, i;
    for (k = 0; k < 8; k++) { /* an S curve in the xy-plane */
        pts[3 * k] = (float)(4 * sin(1.3 * k));
        pts[3 * k + 1] = (float)(2.0 * k);
        pts[3 * k + 2] = 0;
    }
    curve_rmf(pts, 8, up, normals);
    for (i = 0; i <= 100; i++) {
        frame_at(pts, normals, 8, (float)i / 100.0f, f);
        CHECK_NEAR(f[8], 1.0, 1e-5); /* N = +z */
        CHECK_NEAR(f[11], 0.0, 1e-5); /* B in the plane */
    }
    curve_rmf(pts, 8, flat, normals);
    for (i = 0; i <= 100; i++) {
        frame_at(pts, normals, 8, (float)i / 100.0f, f);
        CHECK_NEAR(f[8], 0.0, 1e-5);
        CHECK_NEAR(fabs(f[11]), 1.0, 1e-5);
    }
}

/* Against a reference rotation-minimizing frame integrated in double
 * precision (test_rmf_turn): the frame never turns away from it about the
 * tangent, on a 3D helix whose Frenet frame spins 2.5 times. */
typedef struct curve_frames {
    const float *pts, *normals;
    uint32_t n;
} curve_frames;

static void curve_frame_at(void *user, float t, float f[12])
{
    const curve_frames *c = (const curve_frames *)user;
    frame_at(c->pts, c->normals, c->n, t, f);
}

static void curve_rmf_matches_parallel_transport(void)
{
    float pts[16 * 3], normals[HAIR__FRAME_FLOATS * ((16 - 1) * HAIR__RMF_SUBSTEPS + 1)], n0[3] = {1, 0, 0};
    curve_frames c;
    double worst;
    helix(pts, 16, 3.0f, 0.5f, 2.5f);
    curve_rmf(pts, 16, n0, normals);
    c.pts = pts;
    c.normals = normals;
    c.n = 16;
    worst = test_rmf_turn(curve_frame_at, &c, 20000);
    printf("  curve: RMF differs from parallel transport by at most %.3g rad\n", worst);
    CHECK_MSG(worst < 2e-3, "frame turned %.4g rad away from the rotation-minimizing frame", worst);
}

/* The same for the frames a GC stores (gc.c: from its table's rows, the
 * path strands and edits use), read through hair_cluster_eval_frame. */
typedef struct gc_frames {
    hair_ctx *ctx;
    hair_cluster c;
} gc_frames;

static void gc_frame_at(void *user, float t, float f[12])
{
    const gc_frames *g = (const gc_frames *)user;
    hair_cluster_eval_frame(g->ctx, g->c, t, f);
}

static void gc_rmf_matches_parallel_transport(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    hair_root_desc rd;
    hair_gc gc;
    gc_frames g;
    double worst;
    uint32_t k;
    hair_ctx_desc_init(&d);
    d.control_points = 16;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    if (!ctx) return;
    hair_root_desc_init(&rd);
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &g.c));
    CHECK_OK(hair_cluster_get_gc(ctx, g.c, &gc));
    helix(&gc.points[0][0], 16, 3.0f, 0.5f, 2.5f);
    for (k = 0; k < 16; k++) gc.points[k][1] += 9.0f; /* off the scalp's sphere, as hair would be */
    gc.normal0[0] = 1;
    gc.normal0[1] = gc.normal0[2] = 0;
    CHECK_OK(hair_cluster_set_gc(ctx, g.c, &gc));
    g.ctx = ctx;
    worst = test_rmf_turn(gc_frame_at, &g, 20000);
    printf("  curve: a GC's stored frames differ from parallel transport by at most %.3g rad\n", worst);
    CHECK_MSG(worst < 2e-3, "frame turned %.4g rad away from the rotation-minimizing frame", worst);
    test_ctx_free(ctx);
}

static void curve_closest_point_matches_brute_force(void)
{
    float pts[8 * 3];
    uint32_t seed = 7;
    int i, j;
    helix(pts, 8, 3.0f, 1.0f, 0.9f);
    for (i = 0; i < 200; i++) {
        float p[3], t, d, best = 1e30f, q[3];
        int c;
        for (c = 0; c < 3; c++) {
            seed = seed * 1664525u + 1013904223u;
            p[c] = (float)((seed >> 8) % 1000) / 1000.0f * 2.0f - 1.0f;
        }
        /* a point within 1 cm of the curve */
        hair__curve_eval(pts, 8, (float)i / 200.0f, q, 0);
        for (c = 0; c < 3; c++) p[c] += q[c];
        t = hair__curve_closest(pts, 8, p, &d);
        CHECK(t >= 0 && t <= 1);
        for (j = 0; j <= 5000; j++) {
            float r[3], e[3];
            hair__curve_eval(pts, 8, (float)j / 5000.0f, r, 0);
            for (c = 0; c < 3; c++) e[c] = r[c] - p[c];
            if (sqrtf(hair__dot3(e, e)) < best) best = sqrtf(hair__dot3(e, e));
        }
        CHECK_MSG(d <= best + 1e-4f, "point %d: closest %.6g, brute force %.6g", i, d, best);
    }
}

const test_case curve_tests[] = {
    {"curve_interpolates_control_points", curve_interpolates_control_points},
    {"curve_derivative_matches_difference", curve_derivative_matches_difference},
    {"curve_dense_weights_sum_to_one", curve_dense_weights_sum_to_one},
    {"curve_frames_orthonormal", curve_frames_orthonormal},
    {"curve_rmf_planar", curve_rmf_planar},
    {"curve_rmf_matches_parallel_transport", curve_rmf_matches_parallel_transport},
    {"gc_rmf_matches_parallel_transport", gc_rmf_matches_parallel_transport},
    {"curve_closest_point_matches_brute_force", curve_closest_point_matches_brute_force},
    {NULL, NULL},
};
