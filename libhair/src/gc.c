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
 */
#include "internal.h"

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
    float u, a;
    uint32_t i;
    if (!(t > 0)) t = 0;
    if (t > 1) t = 1;
    u = t * (float)(K - 1);
    i = (uint32_t)u;
    if (i > K - 2) i = K - 2;
    a = u - (float)i;
    return v[i] + a * (v[i + 1] - v[i]);
}

void hair__gc_frames(hair_ctx *ctx, uint32_t slot)
{
    const hair_gc *g = &ctx->gcs[slot];
    hair__curve_rmf(&g->points[0][0], ctx->K, g->normal0, ctx->frames + (size_t)slot * hair__frame_count(ctx->K) * HAIR__FRAME_FLOATS);
}

/* The skeleton's frame at t; beyond [0,1] the GC goes on straight along
 * its end tangent (at the curve's end speed) with the end's frame, so that
 * bind has an exact inverse for points past either end. */
static void frame_at(const hair_ctx *ctx, uint32_t slot, float t, float C[3], float T[3], float N[3], float B[3])
{
    const hair_gc *g = &ctx->gcs[slot];
    const float *normals = hair__frames_of(ctx, slot);
    float te = t < 0 ? 0.0f : (t > 1 ? 1.0f : t);
    hair__curve_frame(&g->points[0][0], normals, ctx->K, te, C, T, N, B);
    if (te != t) {
        float P[3], D[3], speed;
        hair__curve_eval(&g->points[0][0], ctx->K, te, P, D);
        speed = sqrtf(hair__dot3(D, D)) * (t - te);
        C[0] += speed * T[0];
        C[1] += speed * T[1];
        C[2] += speed * T[2];
    }
}

void hair__gc_eval(const hair_ctx *ctx, uint32_t slot, float r, float theta, float t, float out[3])
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t K = ctx->K;
    float C[3], T[3], N[3], B[3], u, a, R, sn, sb, th, s, c, tc;
    uint32_t i;
    int k;
    frame_at(ctx, slot, t, C, T, N, B);
    tc = t < 0 ? 0.0f : (t > 1 ? 1.0f : t);
    u = tc * (float)(K - 1);
    i = (uint32_t)u;
    if (i > K - 2) i = K - 2;
    a = u - (float)i;
    R = (1 - a) * hair__contour_radius(g->radius[i], g->offsets[i], theta) +
        a * hair__contour_radius(g->radius[i + 1], g->offsets[i + 1], theta);
    sn = along(g->scale_n, K, tc);
    sb = along(g->scale_b, K, tc);
    th = theta + along(g->twist, K, tc);
    hair__sincos(th, &s, &c);
    for (k = 0; k < 3; k++) out[k] = C[k] + r * R * (c * sn * N[k] + s * sb * B[k]);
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

static float dot4(const float a[4], const float b[4])
{
    return (a[0] * b[0] + a[1] * b[1]) + (a[2] * b[2] + a[3] * b[3]);
}

/* Tabulates C, U, V at every sample in passes over 4-float vectors (the
 * fourth lane is 0) that compilers map to SIMD registers:
 *  1. positions and unit tangents from the shared Catmull-Rom weights;
 *  2. the frame: the rotation-minimizing frame stored at the substep at or
 *     before the sample (hair__gc_frames) carried to it by one double
 *     reflection. Every sample is independent of the others, so there is
 *     no serial chain;
 *  3. U = cos W S_N N + sin W S_B B and V = -sin W S_N N + cos W S_B B. */
void hair__gc_tabulate(const hair_ctx *ctx, uint32_t slot, float *tab)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t n = ctx->table_samples, K = ctx->K;
    const float *frames = hair__frames_of(ctx, slot);
    float P[HAIR_MAX_CONTROL_POINTS][4], len;
    uint32_t j;
    int k;
    for (j = 0; j < K; j++) {
        P[j][0] = g->points[j][0];
        P[j][1] = g->points[j][1];
        P[j][2] = g->points[j][2];
        P[j][3] = 0;
    }
    for (j = 0; j < n; j++) {
        const float *row = ctx->table_weights + (size_t)j * HAIR__TW_ROW;
        float(*p)[4] = P + (uint32_t)row[0];
        float *e = tab + (size_t)j * HAIR__TABLE_STRIDE, T[4];
        for (k = 0; k < 4; k++) {
            e[k] = (row[1] * p[0][k] + row[2] * p[1][k]) + (row[3] * p[2][k] + row[4] * p[3][k]);
            T[k] = (row[5] * p[0][k] + row[6] * p[1][k]) + (row[7] * p[2][k] + row[8] * p[3][k]);
        }
        len = sqrtf(dot4(T, T));
        if (len > 1e-12f) {
            float inv = 1.0f / len;
            for (k = 0; k < 4; k++) e[4 + k] = T[k] * inv;
        } else if (j) {
            for (k = 0; k < 4; k++) e[4 + k] = e[4 + k - HAIR__TABLE_STRIDE];
        } else {
            e[4] = g->normal0[0]; e[5] = g->normal0[1]; e[6] = g->normal0[2]; e[7] = 0;
        }
    }
    for (j = 0; j < n; j++) {
        /* the stored substep at or before the sample */
        const uint32_t q = j * HAIR__RMF_SUBSTEPS / HAIR__TABLE_PER_INTERVAL;
        const float *f = frames + (size_t)q * HAIR__FRAME_FLOATS;
        float *e = tab + (size_t)j * HAIR__TABLE_STRIDE, r[4];
        r[0] = f[6];
        r[1] = f[7];
        r[2] = f[8];
        r[3] = 0;
        if (q * HAIR__TABLE_PER_INTERVAL != j * HAIR__RMF_SUBSTEPS) {
            float v1[4], v2[4], t0[4], c, d;
            for (k = 0; k < 3; k++) {
                v1[k] = e[k] - f[k];
                t0[k] = f[3 + k];
            }
            v1[3] = t0[3] = 0;
            c = dot4(v1, v1);
            c = c > 1e-20f ? 2.0f / c : 0.0f;
            d = c * dot4(v1, r);
            for (k = 0; k < 4; k++) r[k] -= d * v1[k];
            d = c * dot4(v1, t0);
            for (k = 0; k < 4; k++) v2[k] = e[4 + k] - (t0[k] - d * v1[k]);
            c = dot4(v2, v2);
            c = c > 1e-20f ? 2.0f / c : 0.0f;
            d = c * dot4(v2, r);
            for (k = 0; k < 4; k++) r[k] -= d * v2[k];
        }
        for (k = 0; k < 4; k++) e[8 + k] = r[k];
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
        w = g->twist[ci] + a * (g->twist[ci + 1] - g->twist[ci]);
        if (w == 0) { sw = 0; cw = 1; }
        else hair__sincos(w, &sw, &cw);
        for (k = 0; k < 4; k++) {
            e[4 + k] = (cw * sn) * N[k] + (sw * sb) * B[k];
            e[8 + k] = (-sw * sn) * N[k] + (cw * sb) * B[k];
        }
    }
}

hair_result hair__gc_validate(hair_ctx *ctx, const hair_gc *gc, uint32_t K, const char *what)
{
    uint32_t k, j;
    float T[3], P[3], n0[3];
    if (!hair__finite_n(gc->normal0, 3)) return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: normal0 is not finite", what);
    for (k = 0; k < K; k++) {
        if (!hair__finite_n(gc->points[k], 3))
            return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: points[%u] is not finite", what, k);
        if (!hair__finite(gc->radius[k]) || !(gc->radius[k] > 0))
            return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: radius[%u] = %g must be finite and > 0", what, k, (double)gc->radius[k]);
        if (!hair__finite(gc->scale_n[k]) || !(gc->scale_n[k] > 0))
            return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: scale_n[%u] = %g must be finite and > 0", what, k, (double)gc->scale_n[k]);
        if (!hair__finite(gc->scale_b[k]) || !(gc->scale_b[k] > 0))
            return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: scale_b[%u] = %g must be finite and > 0", what, k, (double)gc->scale_b[k]);
        if (!hair__finite(gc->twist[k]) || gc->twist[k] > 1e4f || gc->twist[k] < -1e4f)
            return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: twist[%u] = %g must be finite, |twist| <= 1e4", what, k, (double)gc->twist[k]);
        for (j = 0; j < HAIR__CS; j++) {
            float o = gc->offsets[k][j];
            if (!hair__finite(o))
                return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: offsets[%u][%u] is not finite", what, k, j);
            if (!(gc->radius[k] + o > 0))
                return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: contour %u radius %g + offsets[%u] %g must be > 0", what, k,
                                  (double)gc->radius[k], j, (double)o);
        }
    }
    for (k = 0; k + 1 < K; k++) {
        float d[3];
        d[0] = gc->points[k + 1][0] - gc->points[k][0];
        d[1] = gc->points[k + 1][1] - gc->points[k][1];
        d[2] = gc->points[k + 1][2] - gc->points[k][2];
        if (!(hair__dot3(d, d) > 1e-12f))
            return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: points[%u] and points[%u] coincide", what, k, k + 1);
    }
    /* normal0 must fix a frame: not parallel to the first tangent */
    hair__curve_eval(&gc->points[0][0], K, 0, P, T);
    hair__normalize3(T);
    memcpy(n0, gc->normal0, sizeof n0);
    if (hair__normalize3(n0) < 1e-12f)
        return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: normal0 is zero", what);
    {
        float c[3];
        hair__cross3(T, n0, c);
        if (hair__dot3(c, c) < 1e-6f)
            return hair__fail(ctx, HAIR_E_ARGUMENT, "%s: normal0 is parallel to the skeleton's first tangent", what);
    }
    return HAIR_OK;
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
void hair__bind_point(const hair_ctx *ctx, uint32_t slot, const float p[3], hair__bound *out)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t K = ctx->K;
    float C[3], T[3], N[3], B[3], d[3], du, dv, th, R, u, a, dist, along_t, tc;
    uint32_t i;
    float t = hair__curve_closest(&g->points[0][0], K, p, &dist);
    hair__curve_frame(&g->points[0][0], hair__frames_of(ctx, slot), K, t, C, T, N, B);
    d[0] = p[0] - C[0];
    d[1] = p[1] - C[1];
    d[2] = p[2] - C[2];
    /* past an end, t runs on along the extended axis (see frame_at) */
    along_t = hair__dot3(d, T);
    tc = t;
    if ((t <= 0 && along_t < 0) || (t >= 1 && along_t > 0)) {
        float P[3], D[3], speed;
        hair__curve_eval(&g->points[0][0], K, t, P, D);
        speed = sqrtf(hair__dot3(D, D));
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
    u = tc * (float)(K - 1);
    i = (uint32_t)u;
    if (i > K - 2) i = K - 2;
    a = u - (float)i;
    R = (1 - a) * hair__contour_radius(g->radius[i], g->offsets[i], th) + a * hair__contour_radius(g->radius[i + 1], g->offsets[i + 1], th);
    out->r = sqrtf(du * du + dv * dv) / R;
    out->theta = th;
    out->t = t;
}
