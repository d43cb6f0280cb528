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
 * C + r R (cos(theta) U + sin(theta) V) with one lerp of the table. A
 * curled cluster's axes are tabulated the same way without the twist
 * (hair__gc_tabulate_axes, read by the strand pass's curls, curl.c).
 *
 * The stored frames' substeps are every other row of that table: a table
 * reads them from the frames (which hold exactly what its own code would
 * make of them: rows4_points, hair__rmf_chain), and a leaf's frames remade
 * while tabulating it are those hair__gc_frames makes, bit for bit. The
 * table is made four rows at a time on 4-float vectors (v4.h, see rows4).
 */
#include "gc.h"
#include "geom.h"
#include "trig.h"
#include "v4.h"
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

/* A substep of the stored frames is every other row of the GC's table
 * (see the top of the file). */
typedef char hair__substeps_are_every_other_row[HAIR__TABLE_PER_INTERVAL == 2 * HAIR__RMF_SUBSTEPS ? 1 : -1];
typedef char hair__four_substeps_an_interval[HAIR__RMF_SUBSTEPS == 4 ? 1 : -1];

/* The table is made four rows at a time, one 4-float vector per
 * coordinate (lane r is the r-th row), so that every operation is one SIMD
 * instruction on 4 rows: each control interval has 4 substep rows (j = 8i,
 * 8i+2, 8i+4, 8i+6) and 4 rows between them (8i+1, ..., 8i+7); the tip row
 * 8(K-1) is a group of its own. Every lane computes what the row's own
 * scalar formula would, in the same order. The shared weights are kept in
 * storage order: substep row j = 2q at q, row j = 2h+1 between at count + h
 * (count = hair__frame_count(K)), so that each group's weights are 4
 * consecutive floats. */
typedef struct rows4 {
    hair__v4 x[3]; /* C */
    hair__v4 t[3]; /* unit tangent, then U */
    hair__v4 n[3]; /* normal, then V */
} rows4;

/* Fields of ctx->table_weights, each an array over the rows in storage
 * order (hair__gc_table_weights). */
enum { TW_W = 0, TW_D = 4, TW_A = 8, TW_SEG = 9 };

/* The row of storage index s. */
static uint32_t row_of(uint32_t s, uint32_t count)
{
    return s < count ? 2 * s : 2 * (s - count) + 1;
}

/* The first of the 4 control points whose weights are nonzero in
 * interval i (the window is clamped into the curve at its ends). */
static uint32_t window_first(uint32_t K, uint32_t i)
{
    return i == 0 ? 0 : (i - 1 > K - 4 ? K - 4 : i - 1);
}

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

/* Points and unit tangents of the 4 rows of interval i from storage index
 * s on (the first `valid` lanes are rows of the table), from the shared
 * Catmull-Rom weights. Where the derivative vanishes the tangent is the
 * direction of the row's control interval, which a valid GC never has of
 * length 0. */
static void rows4_points(const hair_ctx *ctx, float (*P)[4], uint32_t i, uint32_t s, int valid, rows4 *r)
{
    const uint32_t n = ctx->table_samples, first = window_first(ctx->K, i);
    const float *tw = ctx->table_weights + s;
    const hair__v4 w0 = hair__v4_load(tw + (TW_W + 0) * n), w1 = hair__v4_load(tw + (TW_W + 1) * n);
    const hair__v4 w2 = hair__v4_load(tw + (TW_W + 2) * n), w3 = hair__v4_load(tw + (TW_W + 3) * n);
    const hair__v4 d0 = hair__v4_load(tw + (TW_D + 0) * n), d1 = hair__v4_load(tw + (TW_D + 1) * n);
    const hair__v4 d2 = hair__v4_load(tw + (TW_D + 2) * n), d3 = hair__v4_load(tw + (TW_D + 3) * n);
    hair__v4 len, inv;
    int c, l;
    for (c = 0; c < 3; c++) {
        const hair__v4 p0 = hair__v4_set1(P[first][c]), p1 = hair__v4_set1(P[first + 1][c]);
        const hair__v4 p2 = hair__v4_set1(P[first + 2][c]), p3 = hair__v4_set1(P[first + 3][c]);
        r->x[c] = hair__v4_add(hair__v4_add(hair__v4_mul(w0, p0), hair__v4_mul(w1, p1)), hair__v4_add(hair__v4_mul(w2, p2), hair__v4_mul(w3, p3)));
        r->t[c] = hair__v4_add(hair__v4_add(hair__v4_mul(d0, p0), hair__v4_mul(d1, p1)), hair__v4_add(hair__v4_mul(d2, p2), hair__v4_mul(d3, p3)));
    }
    len = hair__v4_sqrt(hair__v4_add(hair__v4_add(hair__v4_mul(r->t[0], r->t[0]), hair__v4_mul(r->t[1], r->t[1])), hair__v4_mul(r->t[2], r->t[2])));
    for (l = 0; l < valid; l++) {
        if (!(hair__v4_get(len, l) > 1e-12f)) {
            const uint32_t ci = (uint32_t)ctx->table_weights[TW_SEG * n + s + (uint32_t)l];
            float t[3][4], L[4];
            for (c = 0; c < 3; c++) {
                hair__v4_store(t[c], r->t[c]);
                t[c][l] = P[ci + 1][c] - P[ci][c];
            }
            hair__v4_store(L, len);
            L[l] = sqrtf((t[0][l] * t[0][l] + t[1][l] * t[1][l]) + t[2][l] * t[2][l]);
            for (c = 0; c < 3; c++) r->t[c] = hair__v4_load(t[c]);
            len = hair__v4_load(L);
        }
    }
    inv = hair__v4_div(hair__v4_set1(1.0f), len);
    for (c = 0; c < 3; c++) r->t[c] = hair__v4_mul(r->t[c], inv);
}

/* Point and tangent of the rows of r into the stored frames' layout, one
 * frame of HAIR__FRAME_FLOATS a row from f on (`valid` rows). Each row is
 * written as 4-float vectors from its point on, in order, so the spare
 * lanes land on the next field, which is written after them; the normal
 * (f + 6) is the caller's to write. */
static void rows4_store_frames(const rows4 *r, float *f, int valid)
{
    hair__v4 x[4], t[4];
    int l;
    x[0] = r->x[0], x[1] = r->x[1], x[2] = r->x[2], x[3] = hair__v4_set1(0);
    t[0] = r->t[0], t[1] = r->t[1], t[2] = r->t[2], t[3] = x[3];
    hair__v4_transpose(x);
    hair__v4_transpose(t);
    for (l = 0; l < valid; l++) {
        hair__v4_store(f + l * HAIR__FRAME_FLOATS, x[l]);
        hair__v4_store(f + l * HAIR__FRAME_FLOATS + 3, t[l]);
    }
}

/* The stored frames of slot's GC as its skeleton P is now: the substep
 * rows' points and tangents, then the rotation-minimizing chain of normals
 * from normal0. */
static void frames_of_points(const hair_ctx *ctx, const hair_gc *g, float (*P)[4], float *frames)
{
    const uint32_t K = ctx->K, count = hair__frame_count(K);
    rows4 r;
    uint32_t i;
    for (i = 0; i + 1 < K; i++) {
        rows4_points(ctx, P, i, HAIR__RMF_SUBSTEPS * i, 4, &r);
        rows4_store_frames(&r, frames + (size_t)HAIR__RMF_SUBSTEPS * i * HAIR__FRAME_FLOATS, 4);
    }
    rows4_points(ctx, P, K - 2, count - 1, 1, &r);
    rows4_store_frames(&r, frames + (size_t)(count - 1) * HAIR__FRAME_FLOATS, 1);
    hair__rmf_chain(frames, HAIR__FRAME_FLOATS, count, 3, 6, g->normal0);
}

void hair__gc_compute_frames(const hair_ctx *ctx, uint32_t slot, float *frames)
{
    const hair_gc *g = &ctx->gcs[slot];
    float P[HAIR_MAX_CONTROL_POINTS][4];
    gather_points(g, ctx->K, P);
    frames_of_points(ctx, g, P, frames);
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

/* The Catmull-Rom weights of every table row are the same for all
 * clusters (uniform t), so they are computed once per context, as arrays
 * over the rows in storage order (see rows4): the weights of the row's
 * window of 4 control points (TW_W) and their derivatives per unit of t
 * (TW_D), the row's fraction of its control interval (TW_A) and the
 * interval (TW_SEG). */
void hair__gc_table_weights(hair_ctx *ctx)
{
    const uint32_t K = ctx->K, n = ctx->table_samples, count = hair__frame_count(K);
    float w[HAIR_MAX_CONTROL_POINTS], dw[HAIR_MAX_CONTROL_POINTS], *tw = ctx->table_weights;
    uint32_t s, m;
    for (s = 0; s < n; s++) {
        const uint32_t j = row_of(s, count);
        float u = (float)(K - 1) * (float)j / (float)(n - 1);
        uint32_t seg = (uint32_t)u, first;
        if (seg > K - 2) seg = K - 2;
        first = window_first(K, seg);
        hair__catmull_dense(K, u, 0, w, dw);
        for (m = 0; m < 4; m++) {
            tw[(TW_W + m) * n + s] = w[first + m];
            tw[(TW_D + m) * n + s] = dw[first + m] * (float)(K - 1); /* per unit of t */
        }
        tw[TW_A * n + s] = u - (float)seg;
        tw[TW_SEG * n + s] = (float)seg;
    }
}

/* Point, tangent and normal of 4 consecutive substeps of the stored frames
 * at f (the frame after them must exist: each field is read as 4 floats). */
static void rows4_from_frames(const float *f, rows4 *r)
{
    hair__v4 v[4];
    int g, l, c;
    for (g = 0; g < 3; g++) {
        hair__v4 *dst = g == 0 ? r->x : (g == 1 ? r->t : r->n);
        for (l = 0; l < 4; l++) v[l] = hair__v4_load(f + l * HAIR__FRAME_FLOATS + 3 * g);
        hair__v4_transpose(v);
        for (c = 0; c < 3; c++) dst[c] = v[c];
    }
}

/* The normals of the rows between substeps (o): the substep row before each
 * (e) carried to it by one double reflection. */
static void rows4_reflect(const rows4 *e, rows4 *o)
{
    const hair__v4 eps = hair__v4_set1(1e-20f), one = hair__v4_set1(1.0f), two = hair__v4_set1(2.0f), zero = hair__v4_set1(0);
    hair__v4 v[3], u[3], r[3], c, d;
    int k;
    for (k = 0; k < 3; k++) {
        v[k] = hair__v4_sub(o->x[k], e->x[k]);
        r[k] = e->n[k];
    }
    c = hair__v4_add(hair__v4_add(hair__v4_mul(v[0], v[0]), hair__v4_mul(v[1], v[1])), hair__v4_mul(v[2], v[2]));
    d = hair__v4_div(two, hair__v4_gt_select(c, eps, c, one));
    c = hair__v4_gt_select(c, eps, d, zero);
    d = hair__v4_mul(c, hair__v4_add(hair__v4_add(hair__v4_mul(v[0], r[0]), hair__v4_mul(v[1], r[1])), hair__v4_mul(v[2], r[2])));
    for (k = 0; k < 3; k++) r[k] = hair__v4_sub(r[k], hair__v4_mul(d, v[k]));
    d = hair__v4_mul(c, hair__v4_add(hair__v4_add(hair__v4_mul(v[0], e->t[0]), hair__v4_mul(v[1], e->t[1])), hair__v4_mul(v[2], e->t[2])));
    for (k = 0; k < 3; k++) u[k] = hair__v4_sub(o->t[k], hair__v4_sub(e->t[k], hair__v4_mul(d, v[k])));
    c = hair__v4_add(hair__v4_add(hair__v4_mul(u[0], u[0]), hair__v4_mul(u[1], u[1])), hair__v4_mul(u[2], u[2]));
    d = hair__v4_div(two, hair__v4_gt_select(c, eps, c, one));
    c = hair__v4_gt_select(c, eps, d, zero);
    d = hair__v4_mul(c, hair__v4_add(hair__v4_add(hair__v4_mul(u[0], r[0]), hair__v4_mul(u[1], r[1])), hair__v4_mul(u[2], r[2])));
    for (k = 0; k < 3; k++) o->n[k] = hair__v4_sub(r[k], hair__v4_mul(d, u[k]));
}

/* Scale and twist of the rows of a group (fractions a of interval i):
 * linear in t between control points; the twist's sine and cosine. */
static void rows4_terms(const hair_gc *g, uint32_t i, hair__v4 a, int valid, int twisted, hair__v4 *sn, hair__v4 *sb, hair__v4 *sw, hair__v4 *cw)
{
    *sn = hair__v4_add(hair__v4_set1(g->scale_n[i]), hair__v4_mul(a, hair__v4_set1(g->scale_n[i + 1] - g->scale_n[i])));
    *sb = hair__v4_add(hair__v4_set1(g->scale_b[i]), hair__v4_mul(a, hair__v4_set1(g->scale_b[i + 1] - g->scale_b[i])));
    if (twisted && g->twist[i] == g->twist[i + 1]) {
        /* a twist constant over the interval (a style's turn of the
         * contour): every lane's W is twist[i] exactly, one sine does */
        float s = 0, c = 1;
        if (g->twist[i] != 0) hair__sincos(g->twist[i], &s, &c);
        *sw = hair__v4_set1(s);
        *cw = hair__v4_set1(c);
    } else if (twisted) {
        const hair__v4 w = hair__v4_add(hair__v4_set1(g->twist[i]), hair__v4_mul(a, hair__v4_set1(g->twist[i + 1] - g->twist[i])));
        float s[4] = {0, 0, 0, 0}, c[4] = {1, 1, 1, 1};
        int l;
        for (l = 0; l < valid; l++) {
            const float wl = hair__v4_get(w, l);
            if (wl != 0) hair__sincos(wl, &s[l], &c[l]);
        }
        *sw = hair__v4_load(s);
        *cw = hair__v4_load(c);
    } else {
        *sw = hair__v4_set1(0);
        *cw = hair__v4_set1(1);
    }
}

/* U = cos W S_N N + sin W S_B B and V = -sin W S_N N + cos W S_B B, with
 * B = T x N, in place of T and N. */
static void rows4_uv(rows4 *r, hair__v4 sn, hair__v4 sb, hair__v4 sw, hair__v4 cw)
{
    const hair__v4 *t = r->t, *n = r->n;
    const hair__v4 b0 = hair__v4_sub(hair__v4_mul(t[1], n[2]), hair__v4_mul(t[2], n[1]));
    const hair__v4 b1 = hair__v4_sub(hair__v4_mul(t[2], n[0]), hair__v4_mul(t[0], n[2]));
    const hair__v4 b2 = hair__v4_sub(hair__v4_mul(t[0], n[1]), hair__v4_mul(t[1], n[0]));
    const hair__v4 un = hair__v4_mul(cw, sn), ub = hair__v4_mul(sw, sb), vn = hair__v4_mul(hair__v4_neg(sw), sn), vb = hair__v4_mul(cw, sb);
    const hair__v4 n0 = n[0], n1 = n[1], n2 = n[2];
    r->t[0] = hair__v4_add(hair__v4_mul(un, n0), hair__v4_mul(ub, b0));
    r->t[1] = hair__v4_add(hair__v4_mul(un, n1), hair__v4_mul(ub, b1));
    r->t[2] = hair__v4_add(hair__v4_mul(un, n2), hair__v4_mul(ub, b2));
    r->n[0] = hair__v4_add(hair__v4_mul(vn, n0), hair__v4_mul(vb, b0));
    r->n[1] = hair__v4_add(hair__v4_mul(vn, n1), hair__v4_mul(vb, b1));
    r->n[2] = hair__v4_add(hair__v4_mul(vn, n2), hair__v4_mul(vb, b2));
}

/* 1 / |a|^2 of the 3-vectors a, one per lane, summed ((x x + y y) + z z). */
static hair__v4 inv_square4(const hair__v4 *a)
{
    const hair__v4 sq = hair__v4_add(hair__v4_add(hair__v4_mul(a[0], a[0]), hair__v4_mul(a[1], a[1])), hair__v4_mul(a[2], a[2]));
    return hair__v4_div(hair__v4_set1(1), sq);
}

/* The rows of r as the strand loop reads them: row j0 + step l gets C, U,
 * V of lane l, each as a 4-float vector with the fourth lane 0, or with
 * axes: U's and V's fourth lanes 1/|U|^2 and 1/|V|^2 (curl.c). */
static void rows4_store(const rows4 *r, float *tab, uint32_t j0, uint32_t step, int valid, int axes)
{
    const hair__v4 zero = hair__v4_set1(0);
    hair__v4 x[4], u[4], v[4];
    int l;
    x[0] = r->x[0], x[1] = r->x[1], x[2] = r->x[2], x[3] = zero;
    u[0] = r->t[0], u[1] = r->t[1], u[2] = r->t[2], u[3] = axes ? inv_square4(r->t) : zero;
    v[0] = r->n[0], v[1] = r->n[1], v[2] = r->n[2], v[3] = axes ? inv_square4(r->n) : zero;
    hair__v4_transpose(x);
    hair__v4_transpose(u);
    hair__v4_transpose(v);
    for (l = 0; l < valid; l++) {
        float *e = tab + (size_t)(j0 + step * (uint32_t)l) * HAIR__TABLE_STRIDE;
        hair__v4_store(e, x[l]);
        hair__v4_store(e + 4, u[l]);
        hair__v4_store(e + 8, v[l]);
    }
}

/* Tabulates C, U, V at every row (see the top of the file), four rows at a
 * time (see rows4):
 *  1. the substep rows come from the stored frames or, for a leaf an edit
 *     moved (frames stale), from frames made now by hair__gc_compute_frames'
 *     own code and written to frames_out when the caller owns them;
 *  2. points and unit tangents of the rows between, from the shared
 *     Catmull-Rom weights, and their normals: the substep row before each
 *     carried to it by one double reflection;
 *  3. U = cos W S_N N + sin W S_B B and V = -sin W S_N N + cos W S_B B;
 *  4. the rows written out as 4-float vectors (fourth lane 0) for the
 *     strand loop (strand.c).
 * axes: without the twist (U = S_N N, V = S_B B), 1/|U|^2 and 1/|V|^2 in
 * the fourth lanes, the axes a curl turns about (curl.c). */
static void tabulate(const hair_ctx *ctx, uint32_t slot, float *tab, float *frames_out, int axes)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t n = ctx->table_samples, K = ctx->K, count = hair__frame_count(K);
    const float *A = ctx->table_weights + (size_t)TW_A * n;
    float P[HAIR_MAX_CONTROL_POINTS][4], scratch[HAIR__FRAMES_MAX_FLOATS];
    const float *frames;
    hair__v4 sn, sb, sw, cw;
    uint32_t i;
    int twisted = 0;
    rows4 e, o;
    gather_points(g, K, P);
    if (ctx->nodes[slot].flags & HAIR__NODE_FRAMES_STALE) {
        float *made = frames_out ? frames_out : scratch;
        frames_of_points(ctx, g, P, made);
        frames = made;
    } else {
        frames = hair__frames_of(ctx, slot);
    }
    for (i = 0; i < K && !axes; i++) twisted |= g->twist[i] != 0;
    for (i = 0; i + 1 < K; i++) {
        const uint32_t q = HAIR__RMF_SUBSTEPS * i;
        rows4_from_frames(frames + (size_t)q * HAIR__FRAME_FLOATS, &e);
        rows4_points(ctx, P, i, count + q, 4, &o);
        rows4_reflect(&e, &o);
        rows4_terms(g, i, hair__v4_load(A + q), 4, twisted, &sn, &sb, &sw, &cw);
        rows4_uv(&e, sn, sb, sw, cw);
        rows4_terms(g, i, hair__v4_load(A + count + q), 4, twisted, &sn, &sb, &sw, &cw);
        rows4_uv(&o, sn, sb, sw, cw);
        rows4_store(&e, tab, 2 * q, 2, 4, axes);
        rows4_store(&o, tab, 2 * q + 1, 2, 4, axes);
    }
    {
        /* the tip row: a group of one (the tip frame copied so that its
         * fields can be read 4 floats at a time) */
        float tip[4 * HAIR__FRAME_FLOATS + 4];
        memset(tip, 0, sizeof tip);
        memcpy(tip, frames + (size_t)(count - 1) * HAIR__FRAME_FLOATS, HAIR__FRAME_FLOATS * sizeof(float));
        rows4_from_frames(tip, &e);
        rows4_terms(g, K - 2, hair__v4_set1(A[count - 1]), 1, twisted, &sn, &sb, &sw, &cw);
        rows4_uv(&e, sn, sb, sw, cw);
        rows4_store(&e, tab, n - 1, 1, 1, axes);
    }
}

void hair__gc_tabulate(const hair_ctx *ctx, uint32_t slot, float *tab, float *frames_out)
{
    tabulate(ctx, slot, tab, frames_out, 0);
}

void hair__gc_tabulate_axes(const hair_ctx *ctx, uint32_t slot, float *tab)
{
    tabulate(ctx, slot, tab, NULL, 1);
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
