/*
 * The scalar reference update (see reference_update.h): eq. 4 at each
 * strand's spline control points and Catmull-Rom resampling, evaluated
 * directly, one point at a time, with nothing shared between strands but
 * the leaf's stored frames. Compiled with the library's flags, so that the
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

/* Equation 4: V(r, theta, t) = C(t) + r R(theta, t) {cos(th) S_N(t) N(t) +
 * sin(th) S_B(t) B(t)}, th = theta + W(t); the frame is the stored substep
 * before t carried to t by one double reflection. */
static void gc_point(const ref_leaf *leaf, int K, float r, float theta, float t, float out[3])
{
    const hair_gc *g = &leaf->gc;
    const int steps = (K - 1) * REF_SUBSTEPS;
    float C[3], T[3], N[3], B[3], u = t * (float)(K - 1), s, R, sn, sb, w, sw, cw;
    int i, q, c;
    curve_eval((const float(*)[3])g->points, K, u, C, T);
    normalize(T);
    q = (int)(t * (float)steps);
    if (q > steps) q = steps;
    memcpy(N, leaf->frames[q] + 6, sizeof N);
    double_reflect(leaf->frames[q], leaf->frames[q] + 3, C, T, N);
    orthonormalize(T, N);
    B[0] = T[1] * N[2] - T[2] * N[1];
    B[1] = T[2] * N[0] - T[0] * N[2];
    B[2] = T[0] * N[1] - T[1] * N[0];
    i = (int)u;
    if (i > K - 2) i = K - 2;
    s = u - (float)i;
    R = (1 - s) * contour_radius(g->radius[i], g->offsets[i], theta) + s * contour_radius(g->radius[i + 1], g->offsets[i + 1], theta);
    sn = (1 - s) * g->scale_n[i] + s * g->scale_n[i + 1];
    sb = (1 - s) * g->scale_b[i] + s * g->scale_b[i + 1];
    w = (1 - s) * g->twist[i] + s * g->twist[i + 1];
    hair_sincosf(theta + w, &sw, &cw);
    for (c = 0; c < 3; c++) out[c] = C[c] + r * R * (cw * sn * N[c] + sw * sb * B[c]);
}

void ref_update(const ref_model *m, uint32_t first, uint32_t count, float *out)
{
    const int K = (int)m->K, S = (int)m->segments;
    uint32_t s;
    for (s = first; s < first + count; s++) {
        const ref_leaf *leaf = &m->leaves[m->leaf_of[s]];
        float P[HAIR_MAX_CONTROL_POINTS][3], *o = out + (size_t)s * (S + 1) * 3;
        int k, j;
        memcpy(P[0], m->root + 3 * (size_t)s, sizeof P[0]);
        for (k = 1; k < K; k++) gc_point(leaf, K, m->r[s], m->theta[s], m->eta[s] * (float)k / (float)(K - 1), P[k]);
        for (j = 0; j <= S; j++) curve_eval((const float(*)[3])P, K, (float)j * (float)(K - 1) / (float)S, o + 3 * j, NULL);
    }
}

/* The leaf's frames at its substeps, from normal0 at t = 0 (done once, as
 * the library stores them between updates). */
static void leaf_frames(ref_leaf *leaf, int K)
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
    free(m->leaf_of);
    free(m->r);
    free(m->theta);
    free(m->eta);
    free(m->root);
    memset(m, 0, sizeof *m);
}

int ref_model_load(ref_model *m, const hair_ctx *ctx)
{
    hair_strands_view v;
    hair_ctx_desc d;
    uint32_t s, last_owner = 0;
    memset(m, 0, sizeof *m);
    hair_strands_get_view(ctx, &v);
    hair_ctx_get_desc(ctx, &d);
    m->K = d.control_points;
    m->segments = v.vertices_per_strand - 1;
    m->strand_count = v.strand_count;
    m->leaves = malloc(sizeof *m->leaves * (v.strand_count ? v.strand_count : 1));
    m->leaf_of = malloc(sizeof *m->leaf_of * (v.strand_count + 1));
    m->r = malloc(sizeof(float) * (v.strand_count + 1));
    m->theta = malloc(sizeof(float) * (v.strand_count + 1));
    m->eta = malloc(sizeof(float) * (v.strand_count + 1));
    m->root = malloc(sizeof(float) * 3 * (v.strand_count + 1));
    if (!m->leaves || !m->leaf_of || !m->r || !m->theta || !m->eta || !m->root) {
        ref_model_free(m);
        return -1;
    }
    for (s = 0; s < v.strand_count; s++) {
        hair_strand_info info;
        hair_strand_get_info(ctx, s, &info);
        /* strands come sorted by owner: a new owner starts a new leaf */
        if (s == 0 || info.owner.id != last_owner) {
            ref_leaf *leaf = &m->leaves[m->leaf_count++];
            hair_cluster_get_gc(ctx, info.owner, &leaf->gc);
            leaf_frames(leaf, (int)m->K);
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
