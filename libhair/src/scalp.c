/*
 * The scalp surface (paper §4.2): a tensor-product uniform Catmull-Rom patch
 * S(u,v) over a control grid, its normals, scalp-space contours R^s(theta)
 * (their polar coordinates and inclusion test of appendix B are inline in
 * scalp.h: the owner search, subdivision and paste all place points in
 * contours), and the generation of a root cluster's GC from a scalp
 * contour exactly as appendix A.
 */
#include "scalp.h"
#include "curve.h"
#include "gc.h"
#include "trig.h"
#include "vec.h"

#define HAIR__EXTRAPOLATE 0.25f /* how far past [0,1] appendix A may reach */

void hair__scalp_eval(const hair_ctx *ctx, float u, float v, float pos[3], float du[3], float dv[3])
{
    hair__patch_eval(ctx->scalp_points, ctx->scalp_cols, ctx->scalp_rows, u, v, pos, du, dv);
}

void hair__patch_eval(const float *points, uint32_t cols, uint32_t rows, float u, float v, float pos[3], float du[3], float dv[3])
{
    float wu[HAIR_MAX_SCALP_GRID], dwu[HAIR_MAX_SCALP_GRID];
    float wv[HAIR_MAX_SCALP_GRID], dwv[HAIR_MAX_SCALP_GRID];
    float p[3] = {0, 0, 0}, a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
    uint32_t i, j;
    int c;
    if (!(u > -HAIR__EXTRAPOLATE)) u = -HAIR__EXTRAPOLATE;
    if (u > 1 + HAIR__EXTRAPOLATE) u = 1 + HAIR__EXTRAPOLATE;
    if (!(v > -HAIR__EXTRAPOLATE)) v = -HAIR__EXTRAPOLATE;
    if (v > 1 + HAIR__EXTRAPOLATE) v = 1 + HAIR__EXTRAPOLATE;
    hair__catmull_dense(cols, u * (float)(cols - 1), 1, wu, dwu);
    hair__catmull_dense(rows, v * (float)(rows - 1), 1, wv, dwv);
    /* fixed summation order: bit-identical results for identical inputs */
    for (j = 0; j < rows; j++) {
        if (wv[j] == 0 && dwv[j] == 0) continue;
        for (i = 0; i < cols; i++) {
            const float *q = points + 3 * (j * cols + i);
            float w = wu[i] * wv[j], wa = dwu[i] * wv[j], wb = wu[i] * dwv[j];
            if (wu[i] == 0 && dwu[i] == 0) continue;
            for (c = 0; c < 3; c++) {
                p[c] += w * q[c];
                a[c] += wa * q[c];
                b[c] += wb * q[c];
            }
        }
    }
    for (c = 0; c < 3; c++) {
        if (pos) pos[c] = p[c];
        if (du) du[c] = a[c] * (float)(cols - 1);
        if (dv) dv[c] = b[c] * (float)(rows - 1);
    }
}

hair_result hair_scalp_eval(const hair_ctx *ctx, float u, float v, float pos[3], float normal[3])
{
    float p[3], a[3], b[3], n[3];
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!hair__finite(u) || !hair__finite(v)) return HAIR_E_ARGUMENT;
    if (u < 0) u = 0;
    if (u > 1) u = 1;
    if (v < 0) v = 0;
    if (v > 1) v = 1;
    hair__scalp_eval(ctx, u, v, p, a, b);
    hair__cross3(a, b, n);
    hair__normalize3(n);
    if (pos) memcpy(pos, p, sizeof p);
    if (normal) memcpy(normal, n, sizeof n);
    return HAIR_OK;
}

/* Marks everything that depends on the scalp: root positions and strands. */
static void scalp_changed(hair_ctx *ctx)
{
    ctx->roots_dirty = 1;
    ctx->owners_dirty = 1;
}

hair_result hair_scalp_set_grid(hair_ctx *ctx, uint32_t cols, uint32_t rows, const float *points)
{
    hair_result r;
    uint32_t i;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_scalp_set_grid")) != HAIR_OK) return r;
    if (!points) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_set_grid: points is NULL");
    if (cols < 3 || cols > HAIR_MAX_SCALP_GRID || rows < 3 || rows > HAIR_MAX_SCALP_GRID)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_set_grid: grid %u x %u outside 3..32", cols, rows);
    for (i = 0; i < cols * rows * 3; i++)
        if (!hair__within(points[i], HAIR__MAX_VALUE))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_set_grid: point %u coordinate %u = %g must be finite, |x| <= 1e6 cm", i / 3,
                              i % 3, (double)points[i]);
    ctx->scalp_cols = cols;
    ctx->scalp_rows = rows;
    memcpy(ctx->scalp_points, points, sizeof(float) * 3 * cols * rows);
    scalp_changed(ctx);
    return HAIR_OK;
}

/* The default grid: a cap of a 9 cm sphere. Latitude-longitude with the
 * poles at the ears, so the grid is even over the crown: direction
 * (sin a, cos a sin e, cos a cos e), a from -80 to 80 degrees across the
 * head, e from 30 degrees above the front (hairline) over the crown to 35
 * degrees below the back (nape). */
static void default_grid(float *points)
{
    const uint32_t n = HAIR__DEFAULT_SCALP_GRID;
    const float radius = 9.0f, deg = HAIR__PI / 180.0f;
    uint32_t i, j;
    for (j = 0; j < n; j++) {
        for (i = 0; i < n; i++) {
            float a = (-80.0f + 160.0f * (float)i / (float)(n - 1)) * deg;
            float e = (30.0f + 185.0f * (float)j / (float)(n - 1)) * deg;
            float sa, ca, se, ce, *q = points + 3 * (j * n + i);
            hair__sincos(a, &sa, &ca);
            hair__sincos(e, &se, &ce);
            q[0] = radius * sa;
            q[1] = radius * ca * se;
            q[2] = radius * ca * ce;
        }
    }
}

void hair__scalp_default(hair_ctx *ctx)
{
    ctx->scalp_cols = ctx->scalp_rows = HAIR__DEFAULT_SCALP_GRID;
    default_grid(ctx->scalp_points);
    scalp_changed(ctx);
}

int hair__scalp_is_default(const hair_ctx *ctx)
{
    float grid[3 * HAIR__DEFAULT_SCALP_GRID * HAIR__DEFAULT_SCALP_GRID];
    if (ctx->scalp_cols != HAIR__DEFAULT_SCALP_GRID || ctx->scalp_rows != HAIR__DEFAULT_SCALP_GRID) return 0;
    default_grid(grid);
    return !memcmp(grid, ctx->scalp_points, sizeof grid);
}

hair_result hair_scalp_set_default(hair_ctx *ctx)
{
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_scalp_set_default")) != HAIR_OK) return r;
    hair__scalp_default(ctx);
    return HAIR_OK;
}

hair_result hair_scalp_get_grid(const hair_ctx *ctx, uint32_t *cols, uint32_t *rows, float *points, uint32_t cap)
{
    uint32_t need;
    if (!ctx) return HAIR_E_ARGUMENT;
    need = 3 * ctx->scalp_cols * ctx->scalp_rows;
    if (cols) *cols = ctx->scalp_cols;
    if (rows) *rows = ctx->scalp_rows;
    if (!points) return HAIR_OK;
    if (cap < need) return HAIR_E_CAPACITY;
    memcpy(points, ctx->scalp_points, sizeof(float) * need);
    return HAIR_OK;
}

void hair__scalp_project(const hair_ctx *ctx, const float p[3], const float start[2], float uv[2])
{
    hair__patch_project(ctx->scalp_points, ctx->scalp_cols, ctx->scalp_rows, p, start, uv);
}

/* Gauss-Newton steps on |S(u,v) - p|^2 from `start` (the nearest minimum to
 * it), each clamped into [0,1]^2. */
void hair__patch_project(const float *points, uint32_t cols, uint32_t rows, const float p[3], const float start[2], float uv[2])
{
    float u = start[0], v = start[1];
    int it;
    for (it = 0; it < 16; it++) {
        float S[3], a[3], b[3], r[3], aa, ab, bb, ra, rb, det, du, dv;
        hair__patch_eval(points, cols, rows, u, v, S, a, b);
        r[0] = p[0] - S[0];
        r[1] = p[1] - S[1];
        r[2] = p[2] - S[2];
        aa = hair__dot3(a, a);
        ab = hair__dot3(a, b);
        bb = hair__dot3(b, b);
        ra = hair__dot3(r, a);
        rb = hair__dot3(r, b);
        det = aa * bb - ab * ab;
        if (!(det > 1e-20f)) break;
        du = (bb * ra - ab * rb) / det;
        dv = (aa * rb - ab * ra) / det;
        u += du;
        v += dv;
        if (u < 0) u = 0;
        if (u > 1) u = 1;
        if (v < 0) v = 0;
        if (v > 1) v = 1;
        if (du * du + dv * dv < 1e-14f) break;
    }
    uv[0] = u;
    uv[1] = v;
}

/* ---- scalp-space contours ---------------------------------------------- */

float hair__scalp_contour_radius(const hair__scalp_contour *c, float theta)
{
    return hair__contour_radius(c->radius, c->offsets, theta);
}

void hair__scalp_contour_box(hair__scalp_contour *c)
{
    float rmax = 0;
    uint32_t i;
    /* R is linear between samples, so its maximum is at a sample */
    for (i = 0; i < HAIR__CS; i++)
        if (c->radius + c->offsets[i] > rmax) rmax = c->radius + c->offsets[i];
    c->box[0] = c->center[0] - rmax;
    c->box[1] = c->center[1] - rmax;
    c->box[2] = c->center[0] + rmax;
    c->box[3] = c->center[1] + rmax;
}

/* Appendix A's world contour of a scalp contour at its root: each scalp
 * sample R_i = S(u_c + R'cos, v_c + R'sin), projected on the plane through
 * P0 = S(u_c, v_c) with normal N0; R''_i = |R^_i - P0|. */
void hair__scalp_world_radii(const hair_ctx *ctx, const hair__scalp_contour *sc, float dist[HAIR__CS])
{
    float P0[3], Su[3], Sv[3], N0[3];
    uint32_t i;
    hair__scalp_eval(ctx, sc->center[0], sc->center[1], P0, Su, Sv);
    hair__cross3(Su, Sv, N0);
    hair__normalize3(N0);
    for (i = 0; i < HAIR__CS; i++) {
        float th = HAIR__TWO_PI * (float)i / HAIR__CS, s, c, Ri[3], d[3], h;
        float rs = sc->radius + sc->offsets[i];
        hair__sincos(th, &s, &c);
        hair__scalp_eval(ctx, sc->center[0] + rs * c, sc->center[1] + rs * s, Ri, 0, 0);
        d[0] = Ri[0] - P0[0]; d[1] = Ri[1] - P0[1]; d[2] = Ri[2] - P0[2];
        h = hair__dot3(d, N0);
        d[0] -= h * N0[0]; d[1] -= h * N0[1]; d[2] -= h * N0[2];
        dist[i] = sqrtf(hair__dot3(d, d));
    }
}

/* Appendix A: the root cluster's GC from its scalp contour. */
void hair__gc_from_scalp(const hair_ctx *ctx, const hair__scalp_contour *sc, float length, hair_gc *gc)
{
    const uint32_t K = ctx->K;
    float P0[3], Su[3], Sv[3], N0[3], dist[HAIR__CS], mean = 0;
    uint32_t i, k;
    hair__scalp_eval(ctx, sc->center[0], sc->center[1], P0, Su, Sv);
    hair__cross3(Su, Sv, N0);
    hair__normalize3(N0);
    hair_gc_init(gc);
    gc->control_points = K;
    for (k = 0; k < K; k++) {
        float step = (float)k * length / (float)(K - 1);
        gc->points[k][0] = P0[0] + step * N0[0];
        gc->points[k][1] = P0[1] + step * N0[1];
        gc->points[k][2] = P0[2] + step * N0[2];
    }
    hair__scalp_world_radii(ctx, sc, dist);
    for (i = 0; i < HAIR__CS; i++) mean += dist[i];
    /* decomposed into the global radius s (the mean) and offsets */
    mean /= HAIR__CS;
    for (k = 0; k < K; k++) {
        gc->radius[k] = mean;
        for (i = 0; i < HAIR__CS; i++) gc->offsets[k][i] = dist[i] - mean;
    }
    /* theta = 0 along the scalp's u direction, as in scalp space */
    {
        float h = hair__dot3(Su, N0);
        gc->normal0[0] = Su[0] - h * N0[0];
        gc->normal0[1] = Su[1] - h * N0[1];
        gc->normal0[2] = Su[2] - h * N0[2];
        hair__normalize3(gc->normal0);
    }
}
