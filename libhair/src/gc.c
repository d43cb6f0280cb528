/*
 * Generalized cylinders (paper §4.1): a skeleton C(t), star-shaped contours
 * R(theta,t) = s + R^(theta) with N = 32 offsets, scale terms S_N, S_B and a
 * twist W, giving equation 4:
 *
 *   V(r,theta,t) = C(t) + r R(theta,t) {cos(th) S_N(t) N(t) + sin(th) S_B(t) B(t)},
 *   th = theta + W(t).
 *
 * Contours are linear in theta between samples and linear in t between
 * control points (§4.1); S_N, S_B and W are linear in t as well. The frame
 * (T,N,B) is rotation-minimizing (curve.c).
 *
 * hair__bind_point is the inverse, appendix C.
 *
 * For strand generation the GC of a leaf is tabulated once per change (§8:
 * "caching schemes"): at HAIR__TABLE_PER_INTERVAL samples per control
 * interval we store C(t), U(t) = cos W S_N N + sin W S_B B and
 * V(t) = -sin W S_N N + cos W S_B B (each padded to 4 floats), so that eq. 4 becomes
 * C + r R (cos(theta) U + sin(theta) V) with one lerp of the table.
 *
 * The stored frames' substeps are rows of that table, made by the same
 * code (row_point, hair__rmf_chain), so a leaf's frames remade while
 * tabulating it are those hair__gc_frames makes, bit for bit.
 */
#include "gc.h"
#include "geom.h"
#include "trig.h"
#include "vec.h"

float hair__contour_radius(float radius, const float *offsets, float theta)
{
    float u = theta * (HAIR__CS / HAIR__TWO_PI), f;
    int32_t j;
    /* wrap into [0, 32) without libm */
    if (!(u >= 0 && u < HAIR__CS)) {
        float turns = u / HAIR__CS;
        int32_t k = (int32_t)turns;
        if ((float)k > turns) k--;
        u -= (float)k * HAIR__CS;
        if (!(u >= 0 && u < HAIR__CS)) u = 0; /* NaN or rounding at the edge */
    }
    j = (int32_t)u;
    if (j >= HAIR__CS) j = HAIR__CS - 1;
    f = u - (float)j;
    return radius + offsets[j] + f * (offsets[(j + 1) & (HAIR__CS - 1)] - offsets[j]);
}

/* Linear interpolation of a per-control-point scalar at t. */
static float along(const float *v, uint32_t K, float t)
{
    float a;
    const uint32_t i = hair__curve_locate(K, t, &a);
    return v[i] + a * (v[i + 1] - v[i]);
}

static float dot4(const float a[4], const float b[4])
{
    return (a[0] * b[0] + a[1] * b[1]) + (a[2] * b[2] + a[3] * b[3]);
}

/* A substep of the stored frames is every HAIR__ROWS_PER_SUBSTEP-th row of
 * the GC's table (see the top of the file). */
#define HAIR__ROWS_PER_SUBSTEP (HAIR__TABLE_PER_INTERVAL / HAIR__RMF_SUBSTEPS)
typedef char hair__substeps_are_table_rows[HAIR__TABLE_PER_INTERVAL % HAIR__RMF_SUBSTEPS == 0 ? 1 : -1];

/* The control points as 4-float vectors (the fourth lane 0). */
static void gather_points(const hair_gc *g, uint32_t K, float P[][4])
{
    uint32_t j;
    for (j = 0; j < K; j++) {
        P[j][0] = g->points[j][0];
        P[j][1] = g->points[j][1];
        P[j][2] = g->points[j][2];
        P[j][3] = 0;
    }
}

/* Point (x) and unit tangent (tan) of table row j from the shared
 * Catmull-Rom weights. Where the derivative vanishes the tangent is the
 * direction of the row's control interval, which a valid GC never has of
 * length 0. */
static void row_point(const hair_ctx *ctx, float P[][4], uint32_t j, float x[4], float tan[4])
{
    const float *row = ctx->table_weights + (size_t)j * HAIR__TW_ROW;
    float(*p)[4] = P + (uint32_t)row[0];
    float T[4], len;
    int k;
    for (k = 0; k < 4; k++) {
        x[k] = (row[1] * p[0][k] + row[2] * p[1][k]) + (row[3] * p[2][k] + row[4] * p[3][k]);
        T[k] = (row[5] * p[0][k] + row[6] * p[1][k]) + (row[7] * p[2][k] + row[8] * p[3][k]);
    }
    len = sqrtf(dot4(T, T));
    if (!(len > 1e-12f)) {
        const uint32_t ci = (uint32_t)row[9];
        for (k = 0; k < 4; k++) T[k] = P[ci + 1][k] - P[ci][k];
        len = sqrtf(dot4(T, T));
    }
    {
        const float inv = 1.0f / len;
        for (k = 0; k < 4; k++) tan[k] = T[k] * inv;
    }
}

void hair__gc_compute_frames(const hair_ctx *ctx, uint32_t slot, float *frames)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t K = ctx->K, count = hair__frame_count(K);
    float P[HAIR_MAX_CONTROL_POINTS][4];
    uint32_t q;
    gather_points(g, K, P);
    for (q = 0; q < count; q++) {
        float x[4], t[4], *f = frames + (size_t)q * HAIR__FRAME_FLOATS;
        row_point(ctx, P, q * HAIR__ROWS_PER_SUBSTEP, x, t);
        memcpy(f, x, 3 * sizeof(float));
        memcpy(f + 3, t, 3 * sizeof(float));
    }
    hair__rmf_chain(frames, HAIR__FRAME_FLOATS, count, 3, 6, g->normal0);
}

void hair__gc_frames(hair_ctx *ctx, uint32_t slot)
{
    hair__gc_compute_frames(ctx, slot, ctx->frames + (size_t)slot * hair__frame_count(ctx->K) * HAIR__FRAME_FLOATS);
    ctx->nodes[slot].flags &= ~HAIR__NODE_FRAMES_STALE;
}

const float *hair__frames_get(const hair_ctx *ctx, uint32_t slot, float *scratch)
{
    if (!(ctx->nodes[slot].flags & HAIR__NODE_FRAMES_STALE)) return hair__frames_of(ctx, slot);
    hair__gc_compute_frames(ctx, slot, scratch);
    return scratch;
}

/* |C'| at the root (tip = 0) or the tip: with the phantom end points of
 * curve.c, C'(0) = (K-1)(P1 - P0) and C'(1) = (K-1)(P[K-1] - P[K-2]). Most
 * points bound to a cluster through a temporary binding lie past its ends. */
static float end_speed(const hair_gc *g, uint32_t K, int tip)
{
    const float *a = g->points[tip ? K - 2 : 0], *b = g->points[tip ? K - 1 : 1];
    float d[3];
    d[0] = b[0] - a[0];
    d[1] = b[1] - a[1];
    d[2] = b[2] - a[2];
    return (float)(K - 1) * sqrtf(hair__dot3(d, d));
}

/* The skeleton's frame at t; beyond [0,1] the GC goes on straight along
 * its end tangent (at the curve's end speed) with the end's frame, so that
 * bind has an exact inverse for points past either end. */
static void frame_at(const hair_ctx *ctx, uint32_t slot, float t, float C[3], float T[3], float N[3], float B[3])
{
    const hair_gc *g = &ctx->gcs[slot];
    float scratch[HAIR__FRAMES_MAX_FLOATS];
    const float *normals = hair__frames_get(ctx, slot, scratch);
    float te = t < 0 ? 0.0f : (t > 1 ? 1.0f : t);
    hair__curve_frame(&g->points[0][0], normals, ctx->K, te, C, T, N, B);
    if (te != t) {
        const float speed = end_speed(g, ctx->K, te > 0) * (t - te);
        C[0] += speed * T[0];
        C[1] += speed * T[1];
        C[2] += speed * T[2];
    }
}

void hair__gc_offset(const hair_ctx *ctx, uint32_t slot, float r, float theta, float t, float *off_n, float *off_b)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t K = ctx->K;
    float a, R, sn, sb, th, s, c;
    const uint32_t i = hair__curve_locate(K, t, &a);
    R = (1 - a) * hair__contour_radius(g->radius[i], g->offsets[i], theta) +
        a * hair__contour_radius(g->radius[i + 1], g->offsets[i + 1], theta);
    /* along() at t, its interval and fraction being i and a */
    sn = g->scale_n[i] + a * (g->scale_n[i + 1] - g->scale_n[i]);
    sb = g->scale_b[i] + a * (g->scale_b[i + 1] - g->scale_b[i]);
    th = theta + (g->twist[i] + a * (g->twist[i + 1] - g->twist[i]));
    hair__sincos(th, &s, &c);
    *off_n = r * R * (c * sn);
    *off_b = r * R * (s * sb);
}

void hair__gc_place(const hair_ctx *ctx, uint32_t slot, float t, float off_n, float off_b, float out[3])
{
    float C[3], T[3], N[3], B[3];
    int k;
    frame_at(ctx, slot, t, C, T, N, B);
    for (k = 0; k < 3; k++) out[k] = C[k] + (off_n * N[k] + off_b * B[k]);
}

void hair__gc_eval(const hair_ctx *ctx, uint32_t slot, float r, float theta, float t, float out[3])
{
    float on, ob;
    hair__gc_offset(ctx, slot, r, theta, t, &on, &ob);
    hair__gc_place(ctx, slot, t, on, ob, out);
}

/* The Catmull-Rom weights of every table sample are the same for all
 * clusters (uniform t), so they are computed once per context. */
void hair__gc_table_weights(hair_ctx *ctx)
{
    const uint32_t K = ctx->K, n = ctx->table_samples;
    float w[HAIR_MAX_CONTROL_POINTS], dw[HAIR_MAX_CONTROL_POINTS];
    uint32_t j, m;
    for (j = 0; j < n; j++) {
        float u = (float)(K - 1) * (float)j / (float)(n - 1), *row = ctx->table_weights + (size_t)j * HAIR__TW_ROW;
        uint32_t seg = (uint32_t)u, first;
        if (seg > K - 2) seg = K - 2;
        first = seg == 0 ? 0 : (seg - 1 > K - 4 ? K - 4 : seg - 1);
        hair__catmull_dense(K, u, 0, w, dw);
        row[0] = (float)first;
        for (m = 0; m < 4; m++) {
            row[1 + m] = w[first + m];
            row[5 + m] = dw[first + m] * (float)(K - 1); /* per unit of t */
        }
        row[9] = (float)seg;
        row[10] = u - (float)seg;
        row[11] = 0;
    }
}

/* Tabulates C, U, V at every sample in passes over 4-float vectors (the
 * fourth lane is 0) that compilers map to SIMD registers:
 *  1. positions and unit tangents from the shared Catmull-Rom weights;
 *  2. the normal at the rows that are substeps of the stored frames: read
 *     from them or, for a leaf an edit moved (frames stale), made by the
 *     rotation-minimizing chain run on the table's own rows, and written to
 *     frames_out when the caller owns them;
 *  3. the normal at the rows between: the substep row before carried to it
 *     by one double reflection. Every such row is independent of the others;
 *  4. U = cos W S_N N + sin W S_B B and V = -sin W S_N N + cos W S_B B. */
static void tabulate(const hair_ctx *ctx, uint32_t slot, float *tab, float *frames_out, int with_twist)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t n = ctx->table_samples, K = ctx->K, count = hair__frame_count(K);
    const size_t sub_stride = (size_t)HAIR__ROWS_PER_SUBSTEP * HAIR__TABLE_STRIDE;
    float P[HAIR_MAX_CONTROL_POINTS][4];
    uint32_t j, q;
    int k;
    gather_points(g, K, P);
    for (j = 0; j < n; j++) {
        float *e = tab + (size_t)j * HAIR__TABLE_STRIDE;
        row_point(ctx, P, j, e, e + 4);
    }
    if (ctx->nodes[slot].flags & HAIR__NODE_FRAMES_STALE) {
        hair__rmf_chain(tab, sub_stride, count, 4, 8, g->normal0);
        for (q = 0; q < count; q++) {
            float *e = tab + q * sub_stride;
            e[11] = 0;
            if (frames_out) {
                float *f = frames_out + (size_t)q * HAIR__FRAME_FLOATS;
                memcpy(f, e, 3 * sizeof(float));
                memcpy(f + 3, e + 4, 3 * sizeof(float));
                memcpy(f + 6, e + 8, 3 * sizeof(float));
            }
        }
    } else {
        const float *frames = hair__frames_of(ctx, slot);
        for (q = 0; q < count; q++) {
            float *e = tab + q * sub_stride;
            memcpy(e + 8, frames + (size_t)q * HAIR__FRAME_FLOATS + 6, 3 * sizeof(float));
            e[11] = 0;
        }
    }
    for (j = 0; j < n; j++) {
        const float *f = tab + (size_t)(j - j % HAIR__ROWS_PER_SUBSTEP) * HAIR__TABLE_STRIDE;
        float *e = tab + (size_t)j * HAIR__TABLE_STRIDE, r[4], v1[4], v2[4], c, d;
        if (j % HAIR__ROWS_PER_SUBSTEP == 0) continue;
        for (k = 0; k < 4; k++) {
            r[k] = f[8 + k];
            v1[k] = e[k] - f[k];
        }
        c = dot4(v1, v1);
        c = c > 1e-20f ? 2.0f / c : 0.0f;
        d = c * dot4(v1, r);
        for (k = 0; k < 4; k++) r[k] -= d * v1[k];
        d = c * dot4(v1, f + 4);
        for (k = 0; k < 4; k++) v2[k] = e[4 + k] - (f[4 + k] - d * v1[k]);
        c = dot4(v2, v2);
        c = c > 1e-20f ? 2.0f / c : 0.0f;
        d = c * dot4(v2, r);
        for (k = 0; k < 4; k++) e[8 + k] = r[k] - d * v2[k];
    }
    for (j = 0; j < n; j++) {
        const float *row = ctx->table_weights + (size_t)j * HAIR__TW_ROW;
        float *e = tab + (size_t)j * HAIR__TABLE_STRIDE, N[4], B[4], sn, sb, sw, cw, w, a = row[10];
        uint32_t ci = (uint32_t)row[9];
        for (k = 0; k < 4; k++) N[k] = e[8 + k];
        B[0] = e[5] * N[2] - e[6] * N[1];
        B[1] = e[6] * N[0] - e[4] * N[2];
        B[2] = e[4] * N[1] - e[5] * N[0];
        B[3] = 0;
        sn = g->scale_n[ci] + a * (g->scale_n[ci + 1] - g->scale_n[ci]);
        sb = g->scale_b[ci] + a * (g->scale_b[ci + 1] - g->scale_b[ci]);
        w = with_twist ? g->twist[ci] + a * (g->twist[ci + 1] - g->twist[ci]) : 0.0f;
        if (w == 0) { sw = 0; cw = 1; }
        else hair__sincos(w, &sw, &cw);
        for (k = 0; k < 4; k++) {
            e[4 + k] = (cw * sn) * N[k] + (sw * sb) * B[k];
            e[8 + k] = (-sw * sn) * N[k] + (cw * sb) * B[k];
        }
    }
}

void hair__gc_tabulate(const hair_ctx *ctx, uint32_t slot, float *tab, float *frames_out)
{
    tabulate(ctx, slot, tab, frames_out, 1);
}

/* The rows without the twist (U = S_N N, V = S_B B), 1/|U|^2 and 1/|V|^2
 * in their fourth lanes: the axes a curl turns about (curl.c). */
void hair__gc_tabulate_axes(const hair_ctx *ctx, uint32_t slot, float *tab)
{
    uint32_t j;
    tabulate(ctx, slot, tab, NULL, 0);
    for (j = 0; j < ctx->table_samples; j++) {
        float *e = tab + (size_t)j * HAIR__TABLE_STRIDE;
        e[7] = 1.0f / dot4(e + 4, e + 4);
        e[11] = 1.0f / dot4(e + 8, e + 8);
    }
}

hair_result hair__gc_validate(hair_ctx *ctx, const hair_gc *gc, uint32_t K, const char *what)
{
    uint32_t k, j;
    float T[3], P[3], n0[3];
    /* every value within HAIR__MAX_VALUE, which a model file can hold */
    if (!hair__within_n(gc->normal0, 3, HAIR__MAX_VALUE))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: normal0 (%g, %g, %g) must be finite, |x| <= 1e6", what, (double)gc->normal0[0],
                          (double)gc->normal0[1], (double)gc->normal0[2]);
    for (k = 0; k < K; k++) {
        if (!hair__within_n(gc->points[k], 3, HAIR__MAX_VALUE))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: points[%u] (%g, %g, %g) must be finite, |x| <= 1e6 cm", what, k,
                              (double)gc->points[k][0], (double)gc->points[k][1], (double)gc->points[k][2]);
        if (!hair__within(gc->radius[k], HAIR__MAX_VALUE) || !(gc->radius[k] > 0))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: radius[%u] = %g must be in (0, 1e6] cm", what, k, (double)gc->radius[k]);
        if (!hair__within(gc->scale_n[k], HAIR__MAX_VALUE) || !(gc->scale_n[k] > 0))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: scale_n[%u] = %g must be in (0, 1e6]", what, k, (double)gc->scale_n[k]);
        if (!hair__within(gc->scale_b[k], HAIR__MAX_VALUE) || !(gc->scale_b[k] > 0))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: scale_b[%u] = %g must be in (0, 1e6]", what, k, (double)gc->scale_b[k]);
        if (!hair__finite(gc->twist[k]) || gc->twist[k] > 1e4f || gc->twist[k] < -1e4f)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: twist[%u] = %g must be finite, |twist| <= 1e4", what, k, (double)gc->twist[k]);
        for (j = 0; j < HAIR__CS; j++) {
            float o = gc->offsets[k][j];
            if (!hair__within(o, HAIR__MAX_VALUE))
                return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: offsets[%u][%u] = %g must be finite, |x| <= 1e6 cm", what, k, j, (double)o);
            if (!(gc->radius[k] + o > 0))
                return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour %u radius %g + offsets[%u] %g must be > 0", what, k,
                                  (double)gc->radius[k], j, (double)o);
        }
    }
    for (k = 0; k + 1 < K; k++) {
        float d[3];
        d[0] = gc->points[k + 1][0] - gc->points[k][0];
        d[1] = gc->points[k + 1][1] - gc->points[k][1];
        d[2] = gc->points[k + 1][2] - gc->points[k][2];
        if (!(hair__dot3(d, d) > 1e-12f))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: points[%u] and points[%u] coincide", what, k, k + 1);
    }
    /* normal0 must fix a frame: not parallel to the first tangent */
    hair__curve_eval(&gc->points[0][0], K, 0, P, T);
    hair__normalize3(T);
    memcpy(n0, gc->normal0, sizeof n0);
    if (hair__normalize3(n0) < 1e-12f)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: normal0 is zero", what);
    {
        float c[3];
        hair__cross3(T, n0, c);
        if (hair__dot3(c, c) < 1e-6f)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: normal0 is parallel to the skeleton's first tangent", what);
    }
    return HAIR_OK;
}

void hair__gc_keep_out(const hair_ctx *ctx, hair_gc *g)
{
    if (ctx->collision_flags & HAIR_COLLIDE_SKELETONS) hair_cpt_push_out(ctx->collider, g->points[1], ctx->K - 1, 3);
}

void hair_gc_init(hair_gc *gc)
{
    uint32_t k;
    if (!gc) return;
    memset(gc, 0, sizeof *gc);
    gc->struct_size = (uint32_t)sizeof *gc;
    for (k = 0; k < HAIR_MAX_CONTROL_POINTS; k++) {
        gc->points[k][1] = (float)k; /* a straight skeleton along +y, 1 cm apart */
        gc->radius[k] = 1.0f;
        gc->scale_n[k] = 1.0f;
        gc->scale_b[k] = 1.0f;
    }
    gc->normal0[0] = 1.0f;
}

/* Appendix C: t minimises |p - C(t)| (tabulated search plus Newton steps),
 * theta is the angle of p - C(t) from N(t) after dividing its N and B
 * components by S_N(t) and S_B(t) (eq. B.1), less W(t); r divides the
 * scale-corrected distance by R(theta, t). The paper divides the plain
 * distance, which is the inverse of eq. 4 only when S_N = S_B = 1; with the
 * corrected distance V(r, theta, t) gives p back for any scale. */
void hair__bind_point(const hair_ctx *ctx, uint32_t slot, const float *samples, const float p[3], hair__bound *out)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t K = ctx->K;
    float C[3], T[3], N[3], B[3], d[3], du, dv, th, R, a, dist, along_t, tc;
    uint32_t i;
    float t = samples ? hair__curve_closest_from(&g->points[0][0], K, samples, p, &dist) : hair__curve_closest(&g->points[0][0], K, p, &dist),
          scratch[HAIR__FRAMES_MAX_FLOATS];
    hair__curve_frame(&g->points[0][0], hair__frames_get(ctx, slot, scratch), K, t, C, T, N, B);
    d[0] = p[0] - C[0];
    d[1] = p[1] - C[1];
    d[2] = p[2] - C[2];
    /* past an end, t runs on along the extended axis (see frame_at) */
    along_t = hair__dot3(d, T);
    tc = t;
    if ((t <= 0 && along_t < 0) || (t >= 1 && along_t > 0)) {
        const float speed = end_speed(g, K, t > 0);
        if (speed > 0) t += along_t / speed;
        d[0] -= along_t * T[0];
        d[1] -= along_t * T[1];
        d[2] -= along_t * T[2];
    }
    du = hair__dot3(d, N) / along(g->scale_n, K, tc);
    dv = hair__dot3(d, B) / along(g->scale_b, K, tc);
    th = hair_atan2f(dv, du) - along(g->twist, K, tc);
    /* into [0, 2pi): the twist may be many turns */
    {
        float turns = th / HAIR__TWO_PI;
        int32_t k = (int32_t)turns;
        if ((float)k > turns) k--;
        th -= (float)k * HAIR__TWO_PI;
        if (!(th >= 0 && th < HAIR__TWO_PI)) th = 0;
    }
    i = hair__curve_locate(K, tc, &a);
    R = (1 - a) * hair__contour_radius(g->radius[i], g->offsets[i], th) + a * hair__contour_radius(g->radius[i + 1], g->offsets[i + 1], th);
    out->r = sqrtf(du * du + dv * dv) / R;
    out->theta = th;
    out->t = t;
}
