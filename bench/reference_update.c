/*
 * The scalar reference update (see reference_update.h): eq. 4 at each
 * strand's spline control points, Catmull-Rom resampling and the curls at
 * each vertex, evaluated directly, one point at a time, with nothing
 * shared between strands but each GC's stored frames. Compiled with the library's flags, so that the
 * ratio of the two measures the library's design, not the compiler's.
 */
#include "reference_update.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define REF_SUBSTEPS 4
#define REF_PI 3.14159265358979f

static float dot(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void normalize(float v[3])
{
    float len = sqrtf(dot(v, v));
    if (len > 0) {
        const float inv = 1 / len;
        v[0] *= inv;
        v[1] *= inv;
        v[2] *= inv;
    }
}

/* N made perpendicular to unit T and unit. */
static void orthonormalize(const float T[3], float N[3])
{
    float d = dot(N, T);
    N[0] -= d * T[0];
    N[1] -= d * T[1];
    N[2] -= d * T[2];
    normalize(N);
}

/* The uniform Catmull-Rom basis at s in [0,1] and, when d is not NULL,
 * its derivative. */
static void catmull_rom(float s, float w[4], float d[4])
{
    w[0] = 0.5f * (-s * s * s + 2 * s * s - s);
    w[1] = 0.5f * (3 * s * s * s - 5 * s * s + 2);
    w[2] = 0.5f * (-3 * s * s * s + 4 * s * s + s);
    w[3] = 0.5f * (s * s * s - s * s);
    if (d) {
        d[0] = 0.5f * (-3 * s * s + 4 * s - 1);
        d[1] = 0.5f * (9 * s * s - 10 * s);
        d[2] = 0.5f * (-9 * s * s + 8 * s + 1);
        d[3] = 0.5f * (3 * s * s - 2 * s);
    }
}

/* Position and derivative (per unit of u; der may be NULL) of the curve
 * through n points at u in [0, n-1], with the phantom end points 2P0 - P1
 * and 2P[n-1] - P[n-2]. */
static void curve_eval(const float (*p)[3], int n, float u, float pos[3], float der[3])
{
    int i = (int)u, m, c;
    float s, w[4], d[4], q[4][3];
    if (i > n - 2) i = n - 2;
    if (i < 0) i = 0;
    s = u - (float)i;
    catmull_rom(s, w, der ? d : NULL);
    for (c = 0; c < 3; c++) {
        q[0][c] = i > 0 ? p[i - 1][c] : 2 * p[0][c] - p[1][c];
        q[1][c] = p[i][c];
        q[2][c] = p[i + 1][c];
        q[3][c] = i + 2 < n ? p[i + 2][c] : 2 * p[n - 1][c] - p[n - 2][c];
    }
    for (c = 0; c < 3; c++) {
        pos[c] = 0;
        for (m = 0; m < 4; m++) pos[c] += w[m] * q[m][c];
        if (der) {
            der[c] = 0;
            for (m = 0; m < 4; m++) der[c] += d[m] * q[m][c];
        }
    }
}

/* Carries normal r from (x0, t0) to (x1, t1) by two reflections (Wang,
 * Jüttler, Zheng & Liu 2008). */
static void double_reflect(const float x0[3], const float t0[3], const float x1[3], const float t1[3], float r[3])
{
    float v1[3], v2[3], tl[3], c1, c2, k;
    int c;
    for (c = 0; c < 3; c++) v1[c] = x1[c] - x0[c];
    c1 = dot(v1, v1);
    for (c = 0; c < 3; c++) tl[c] = t0[c];
    if (c1 > 1e-20f) {
        k = 2 * dot(v1, r) / c1;
        for (c = 0; c < 3; c++) r[c] -= k * v1[c];
        k = 2 * dot(v1, t0) / c1;
        for (c = 0; c < 3; c++) tl[c] = t0[c] - k * v1[c];
    }
    for (c = 0; c < 3; c++) v2[c] = t1[c] - tl[c];
    c2 = dot(v2, v2);
    if (c2 > 1e-20f) {
        k = 2 * dot(v2, r) / c2;
        for (c = 0; c < 3; c++) r[c] -= k * v2[c];
    }
}

/* R(theta) of one contour: radius plus the offsets, linear in theta. */
static float contour_radius(float radius, const float *offsets, float theta)
{
    float u = theta / (2 * REF_PI) * HAIR_CONTOUR_SAMPLES, f;
    int j;
    while (u < 0) u += HAIR_CONTOUR_SAMPLES;
    while (u >= HAIR_CONTOUR_SAMPLES) u -= HAIR_CONTOUR_SAMPLES;
    j = (int)u;
    f = u - (float)j;
    return radius + offsets[j] + f * (offsets[(j + 1) % HAIR_CONTOUR_SAMPLES] - offsets[j]);
}

/* The GC's skeleton point C(t) and frame T, N, B at t in [0, 1]: the
 * stored substep before t carried to t by one double reflection. */
static void frame_at(const ref_shape *leaf, int K, float t, float C[3], float T[3], float N[3], float B[3])
{
    const int steps = (K - 1) * REF_SUBSTEPS;
    int q;
    curve_eval((const float(*)[3])leaf->gc.points, K, t * (float)(K - 1), C, T);
    normalize(T);
    q = (int)(t * (float)steps);
    if (q > steps) q = steps;
    memcpy(N, leaf->frames[q] + 6, 3 * sizeof(float));
    double_reflect(leaf->frames[q], leaf->frames[q] + 3, C, T, N);
    orthonormalize(T, N);
    B[0] = T[1] * N[2] - T[2] * N[1];
    B[1] = T[2] * N[0] - T[0] * N[2];
    B[2] = T[0] * N[1] - T[1] * N[0];
}

/* A term linear in t between control points (S_N, S_B, W). */
static float along(const float *v, int K, float t)
{
    const float u = t * (float)(K - 1);
    int i = (int)u;
    if (i > K - 2) i = K - 2;
    return (1 - (u - (float)i)) * v[i] + (u - (float)i) * v[i + 1];
}

/* Equation 4: V(r, theta, t) = C(t) + r R(theta, t) {cos(th) S_N(t) N(t) +
 * sin(th) S_B(t) B(t)}, th = theta + W(t). */
static void gc_point(const ref_shape *leaf, int K, float r, float theta, float t, float out[3])
{
    const hair_gc *g = &leaf->gc;
    float C[3], T[3], N[3], B[3], u = t * (float)(K - 1), s, R, sn, sb, sw, cw;
    int i, c;
    frame_at(leaf, K, t, C, T, N, B);
    i = (int)u;
    if (i > K - 2) i = K - 2;
    s = u - (float)i;
    R = (1 - s) * contour_radius(g->radius[i], g->offsets[i], theta) + s * contour_radius(g->radius[i + 1], g->offsets[i + 1], theta);
    sn = along(g->scale_n, K, t);
    sb = along(g->scale_b, K, t);
    hair_sincosf(theta + along(g->twist, K, t), &sw, &cw);
    for (c = 0; c < 3; c++) out[c] = C[c] + r * R * (cw * sn * N[c] + sw * sb * B[c]);
}

/* A curl (hair_cluster_curl) at t, applied to point p of a strand it winds:
 * p's components along the curled cluster's S_N N and S_B B about C(t)
 * turned by Omega(t) = 2 pi turns max(0, (t - ramp) / (1 - ramp)), plus the
 * helix its axis winds, radius b(t) at angle phase + Omega (b rising
 * smoothly over the first control interval). */
static void curl_point(const ref_curl *cu, int K, float t, float p[3])
{
    const hair_curl_desc *d = &cu->curl;
    const float tc = t < 0 ? 0 : (t > 1 ? 1 : t), ramped = (t - d->ramp) / (1 - d->ramp);
    const float omega = ramped > 0 ? 2 * REF_PI * d->turns * ramped : 0;
    float C[3], T[3], N[3], B[3], U[3], V[3], dp[3], sn, sb, x, y, co, si;
    int c;
    frame_at(&cu->shape, K, tc, C, T, N, B);
    sn = along(cu->shape.gc.scale_n, K, tc);
    sb = along(cu->shape.gc.scale_b, K, tc);
    for (c = 0; c < 3; c++) {
        U[c] = sn * N[c];
        V[c] = sb * B[c];
        dp[c] = p[c] - C[c];
    }
    x = dot(dp, U) / (sn * sn);
    y = dot(dp, V) / (sb * sb);
    hair_sincosf(omega, &si, &co);
    for (c = 0; c < 3; c++) p[c] += ((co - 1) * x - si * y) * U[c] + (si * x + (co - 1) * y) * V[c];
    if (d->radius > 0 && t > 0) {
        float b = t * (float)(K - 1), hs, hc;
        if (b > 1) b = 1;
        b = b * b * (3 - 2 * b) * d->radius;
        hair_sincosf(d->phase + omega, &hs, &hc);
        for (c = 0; c < 3; c++) p[c] += b * (hc * N[c] + hs * B[c]);
    }
}

void ref_update(const ref_model *m, uint32_t first, uint32_t count, float *out)
{
    const int K = (int)m->K, S = (int)m->segments;
    uint32_t s;
    for (s = first; s < first + count; s++) {
        const ref_leaf *leaf = &m->leaves[m->leaf_of[s]];
        float P[HAIR_MAX_CONTROL_POINTS][3], *o = out + (size_t)s * (S + 1) * 3;
        int k, j, c;
        memcpy(P[0], m->root + 3 * (size_t)s, sizeof P[0]);
        for (k = 1; k < K; k++) gc_point(&leaf->shape, K, m->r[s], m->theta[s], m->eta[s] * (float)k / (float)(K - 1), P[k]);
        for (j = 0; j <= S; j++) curve_eval((const float(*)[3])P, K, (float)j * (float)(K - 1) / (float)S, o + 3 * j, NULL);
        /* the curls of the leaf and its ancestors, innermost first, at each
         * vertex's own t; the root stays */
        for (c = 0; c < leaf->curl_count; c++)
            for (j = 1; j <= S; j++) curl_point(&m->curls[leaf->curl_of[c]], K, m->eta[s] * (float)j / (float)S, o + 3 * j);
    }
}

/* A GC's frames at its substeps, from normal0 at t = 0 (done once, as the
 * library stores them between updates). */
static void shape_frames(ref_shape *leaf, int K)
{
    const int steps = (K - 1) * REF_SUBSTEPS;
    int q;
    for (q = 0; q <= steps; q++) {
        float *f = leaf->frames[q];
        curve_eval((const float(*)[3])leaf->gc.points, K, (float)q / (float)REF_SUBSTEPS, f, f + 3);
        normalize(f + 3);
        if (q == 0) {
            memcpy(f + 6, leaf->gc.normal0, 3 * sizeof(float));
        } else {
            memcpy(f + 6, leaf->frames[q - 1] + 6, 3 * sizeof(float));
            double_reflect(leaf->frames[q - 1], leaf->frames[q - 1] + 3, f, f + 3, f + 6);
        }
        orthonormalize(f + 3, f + 6);
    }
}

void ref_model_free(ref_model *m)
{
    free(m->leaves);
    free(m->curls);
    free(m->leaf_of);
    free(m->r);
    free(m->theta);
    free(m->eta);
    free(m->root);
    memset(m, 0, sizeof *m);
}

/* Lists in leaf the curls of cluster c and its ancestors, innermost
 * first, each curled cluster read once into m->curls (room for `cap`). */
static void leaf_curls(ref_model *m, const hair_ctx *ctx, hair_cluster c, ref_leaf *leaf, uint32_t cap)
{
    int depth;
    leaf->curl_count = 0;
    for (depth = 0; c.id && depth < HAIR_MAX_DEPTH; depth++) {
        hair_curl_desc cu;
        hair_cluster_info info;
        uint32_t i;
        hair_cluster_get_curl(ctx, c, &cu);
        if (cu.turns != 0 || cu.radius > 0) {
            for (i = 0; i < m->curl_count && m->curls[i].cluster != c.id; i++) continue;
            if (i == m->curl_count && i < cap) {
                ref_curl *rc = &m->curls[m->curl_count++];
                rc->curl = cu;
                rc->cluster = c.id;
                hair_cluster_get_gc(ctx, c, &rc->shape.gc);
                shape_frames(&rc->shape, (int)m->K);
            }
            if (i < m->curl_count) leaf->curl_of[leaf->curl_count++] = i;
        }
        hair_cluster_get_info(ctx, c, &info);
        c = info.parent;
    }
}

int ref_model_load(ref_model *m, const hair_ctx *ctx)
{
    hair_strands_view v;
    hair_ctx_desc d;
    hair_model_stats st;
    uint32_t s, last_owner = 0;
    memset(m, 0, sizeof *m);
    hair_strands_get_view(ctx, &v);
    hair_ctx_get_desc(ctx, &d);
    hair_model_get_stats(ctx, &st);
    m->K = d.control_points;
    m->segments = v.vertices_per_strand - 1;
    m->strand_count = v.strand_count;
    m->leaves = malloc(sizeof *m->leaves * (v.strand_count ? v.strand_count : 1));
    m->curls = malloc(sizeof *m->curls * (st.clusters + 1));
    m->leaf_of = malloc(sizeof *m->leaf_of * (v.strand_count + 1));
    m->r = malloc(sizeof(float) * (v.strand_count + 1));
    m->theta = malloc(sizeof(float) * (v.strand_count + 1));
    m->eta = malloc(sizeof(float) * (v.strand_count + 1));
    m->root = malloc(sizeof(float) * 3 * (v.strand_count + 1));
    if (!m->leaves || !m->curls || !m->leaf_of || !m->r || !m->theta || !m->eta || !m->root) {
        ref_model_free(m);
        return -1;
    }
    for (s = 0; s < v.strand_count; s++) {
        hair_strand_info info;
        hair_strand_get_info(ctx, s, &info);
        /* strands come sorted by owner: a new owner starts a new leaf */
        if (s == 0 || info.owner.id != last_owner) {
            ref_leaf *leaf = &m->leaves[m->leaf_count++];
            hair_cluster_get_gc(ctx, info.owner, &leaf->shape.gc);
            shape_frames(&leaf->shape, (int)m->K);
            leaf_curls(m, ctx, info.owner, leaf, st.clusters + 1);
            last_owner = info.owner.id;
        }
        m->leaf_of[s] = m->leaf_count - 1;
        m->r[s] = info.r;
        m->theta[s] = info.theta;
        m->eta[s] = info.eta;
        hair_scalp_eval(ctx, info.root_uv[0], info.root_uv[1], m->root + 3 * (size_t)s, NULL);
    }
    return 0;
}
