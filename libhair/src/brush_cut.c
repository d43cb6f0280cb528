/*
 * The cut brush's geometry (brush.h; the stroke engine is brush.c): where a
 * skeleton first meets the cut, the brush's sphere or a plane drawn in the
 * view, and the GC trimmed there with its shape kept.
 *
 * Meeting the plane counts the cluster's cross-section: eq. 4 puts every
 * point of it within r R(theta, t) sqrt((S_N N.n)^2 + (S_B B.n)^2) of the
 * skeleton along the plane's normal n (Cauchy-Schwarz over cos, sin), so
 * trimming where that reach (times the largest r of the cluster's strands)
 * touches the plane leaves every strand's control point on the root side.
 *
 * Trimming refits the skeleton: the K control points Q of the shorter
 * curve minimise sum_i |Q(s_i) - C(t s_i)|^2 over dense s_i in [0, 1], with
 * Q_0 = C(0) (the root stays) and Q_K-1 = C(t) (the new tip, on the cut),
 * the normal equations of the K - 2 free points solved in double precision.
 * The curve keeps its shape (the Catmull-Rom fit of its own part), where
 * taking C(t k / (K-1)) as the new points would shift it between them.
 */
#include "brush.h"
#include "curve.h"
#include "vec.h"

/* Samples per control interval where the cut looks for the first meeting
 * (then refined by bisection) and where the fit compares curves. */
#define HAIR__CUT_SAMPLES 16

/* The largest contour radius R(theta) at t (linear in t between control
 * points, §4.1; a contour is linear in theta, so its largest is a sample). */
static float largest_radius(const hair_gc *g, uint32_t K, float t)
{
    float a, r[2];
    const uint32_t i = hair__curve_locate(K, t, &a);
    uint32_t j, n;
    for (j = 0; j < 2; j++) {
        r[j] = 0;
        for (n = 0; n < HAIR__CS; n++)
            if (g->radius[i + j] + g->offsets[i + j][n] > r[j]) r[j] = g->radius[i + j] + g->offsets[i + j][n];
    }
    return r[0] + a * (r[1] - r[0]);
}

static float lerp_at(const float *v, uint32_t K, float t)
{
    float a;
    const uint32_t i = hair__curve_locate(K, t, &a);
    return v[i] + a * (v[i + 1] - v[i]);
}

/* The gap of the skeleton alone at a point of it (gap_at without the
 * cross-section, from a sample already made). */
static float point_gap(const hair__cut_region *rg, float side, float margin, const float C[3])
{
    float w[3], c0[3], c1[3];
    if (!rg->wedge) return sqrtf(hair__dist2(C, rg->center)) - rg->radius - margin;
    w[0] = C[0] - rg->apex[0];
    w[1] = C[1] - rg->apex[1];
    w[2] = C[2] - rg->apex[2];
    hair__cross3(rg->d0, w, c0);
    hair__cross3(w, rg->d1, c1);
    if (hair__dot3(c0, rg->normal) < 0 || hair__dot3(c1, rg->normal) < 0) return 1e30f;
    return side * hair__dot3(w, rg->normal) - margin;
}

/* How far from the region's edge C(t) lies (> 0 outside: the sphere's
 * outside, the root's side of the plane or outside the wedge), less the
 * cross-section's reach toward it. */
static float gap_at(const hair_ctx *ctx, const hair_gc *g, const float *frames, const hair__cut_region *rg, float side, float reach, float margin,
                    float t)
{
    const uint32_t K = ctx->K;
    float C[3], T[3], N[3], B[3], w[3], e = 0, sn = 1, sb = 1, c0[3], c1[3];
    /* the frame only where the cross-section counts */
    if (reach > 0) {
        hair__curve_frame(&g->points[0][0], frames, K, t, C, T, N, B);
        sn = lerp_at(g->scale_n, K, t);
        sb = lerp_at(g->scale_b, K, t);
    } else {
        hair__curve_eval(&g->points[0][0], K, t, C, 0);
        return point_gap(rg, side, margin, C);
    }
    if (!rg->wedge) {
        if (reach > 0) e = reach * largest_radius(g, K, t) * (sn > sb ? sn : sb);
        return sqrtf(hair__dist2(C, rg->center)) - rg->radius - e - margin;
    }
    w[0] = C[0] - rg->apex[0];
    w[1] = C[1] - rg->apex[1];
    w[2] = C[2] - rg->apex[2];
    hair__cross3(rg->d0, w, c0);
    hair__cross3(w, rg->d1, c1);
    if (hair__dot3(c0, rg->normal) < 0 || hair__dot3(c1, rg->normal) < 0) return 1e30f; /* beside the drawn line */
    if (reach > 0) {
        const float a = sn * hair__dot3(N, rg->normal), b = sb * hair__dot3(B, rg->normal);
        e = reach * largest_radius(g, K, t) * sqrtf(a * a + b * b);
    }
    return side * hair__dot3(w, rg->normal) - e - margin;
}

int hair__brush_cut_at(const hair_ctx *ctx, const hair_gc *g, const float *frames, const hair__cut_region *region, float reach, float margin,
                       float *t)
{
    const uint32_t K = ctx->K;
    /* the skeleton alone is scanned at the closest-point samples (8 an
     * interval, made in one pass); with its cross-section, at 16 frames an
     * interval */
    const uint32_t n = reach > 0 ? HAIR__CUT_SAMPLES * (K - 1) + 1 : HAIR__CLOSEST_PER_INTERVAL * (K - 1) + 1;
    float samples[3 * HAIR__CLOSEST_MAX_SAMPLES], side = 1, lo = 0, hi;
    uint32_t i, it;
    if (region->wedge) {
        float w[3];
        w[0] = g->points[0][0] - region->apex[0];
        w[1] = g->points[0][1] - region->apex[1];
        w[2] = g->points[0][2] - region->apex[2];
        side = hair__dot3(w, region->normal) < 0 ? -1.0f : 1.0f;
    }
    if (!(reach > 0)) hair__curve_samples(&g->points[0][0], K, samples);
    for (i = 0; i < n; i++) {
        const float gap = reach > 0 ? gap_at(ctx, g, frames, region, side, reach, margin, (float)i / (float)(n - 1))
                                    : point_gap(region, side, margin, samples + 3 * i);
        hi = (float)i / (float)(n - 1);
        if (gap > 0) {
            lo = hi;
            continue;
        }
        if (i == 0) {
            *t = 0;
            return 1;
        }
        /* the last t outside, between the samples on either side */
        for (it = 0; it < 12; it++) {
            const float mid = 0.5f * (lo + hi);
            if (gap_at(ctx, g, frames, region, side, reach, margin, mid) > 0) lo = mid;
            else hi = mid;
        }
        *t = lo;
        return 1;
    }
    return 0;
}

float hair__brush_spline_overshoot(const hair_gc *g, uint32_t K)
{
    /* C(s) - ((1-s) P_k + s P_k+1) = -s (1-s)/2 ((1-s) D_k + s D_k+1),
     * D_k = P_k-1 - 2 P_k + P_k+1 (0 at the ends, whose phantom points
     * continue the end segments): at most max |D| / 8 */
    float most = 0;
    uint32_t k;
    for (k = 1; k + 1 < K; k++) {
        float d[3], m;
        int c;
        for (c = 0; c < 3; c++) d[c] = g->points[k - 1][c] - 2 * g->points[k][c] + g->points[k + 1][c];
        m = hair__dot3(d, d);
        if (m > most) most = m;
    }
    return 0.125f * sqrtf(most);
}

/* Solves the n x n system a x = b (3 right-hand sides) by elimination with
 * partial pivoting; a and b are overwritten. Returns 0 when it is singular. */
static int solve(double a[][HAIR_MAX_CONTROL_POINTS], double b[][3], uint32_t n)
{
    uint32_t i, j, k, c;
    for (i = 0; i < n; i++) {
        uint32_t p = i;
        double best = a[i][i] < 0 ? -a[i][i] : a[i][i];
        for (j = i + 1; j < n; j++) {
            const double v = a[j][i] < 0 ? -a[j][i] : a[j][i];
            if (v > best) {
                best = v;
                p = j;
            }
        }
        if (!(best > 1e-30)) return 0;
        if (p != i) {
            for (k = 0; k < n; k++) {
                const double s = a[i][k];
                a[i][k] = a[p][k];
                a[p][k] = s;
            }
            for (c = 0; c < 3; c++) {
                const double s = b[i][c];
                b[i][c] = b[p][c];
                b[p][c] = s;
            }
        }
        for (j = i + 1; j < n; j++) {
            const double f = a[j][i] / a[i][i];
            for (k = i; k < n; k++) a[j][k] -= f * a[i][k];
            for (c = 0; c < 3; c++) b[j][c] -= f * b[i][c];
        }
    }
    for (i = n; i-- > 0;) {
        for (c = 0; c < 3; c++) {
            double s = b[i][c];
            for (k = i + 1; k < n; k++) s -= a[i][k] * b[k][c];
            b[i][c] = s / a[i][i];
        }
    }
    return 1;
}

void hair__brush_trim(const hair_ctx *ctx, const hair_gc *g, float t, hair_gc *out)
{
    const uint32_t K = ctx->K, free_n = K - 2, n = HAIR__CUT_SAMPLES * (K - 1) + 1;
    double a[HAIR_MAX_CONTROL_POINTS][HAIR_MAX_CONTROL_POINTS], b[HAIR_MAX_CONTROL_POINTS][3];
    float w[HAIR_MAX_CONTROL_POINTS], tip[3];
    uint32_t i, j, k, c;
    if (t < HAIR__CUT_MIN_T) t = HAIR__CUT_MIN_T;
    if (t > 1) t = 1;
    *out = *g;
    hair__curve_eval(&g->points[0][0], K, t, tip, 0);
    memset(a, 0, sizeof a);
    memset(b, 0, sizeof b);
    for (i = 0; i < n; i++) {
        const float s = (float)i / (float)(n - 1);
        float y[3];
        hair__curve_eval(&g->points[0][0], K, t * s, y, 0);
        hair__catmull_dense(K, s * (float)(K - 1), 0, w, 0);
        for (c = 0; c < 3; c++) y[c] -= w[0] * g->points[0][c] + w[K - 1] * tip[c];
        for (j = 0; j < free_n; j++) {
            for (k = 0; k < free_n; k++) a[j][k] += (double)w[j + 1] * (double)w[k + 1];
            for (c = 0; c < 3; c++) b[j][c] += (double)w[j + 1] * (double)y[c];
        }
    }
    if (solve(a, b, free_n)) {
        for (j = 0; j < free_n; j++)
            for (c = 0; c < 3; c++) out->points[j + 1][c] = (float)b[j][c];
    } else {
        /* cannot happen for K >= 4 and distinct samples; the curve's own
         * points then */
        for (j = 1; j + 1 < K; j++) hair__curve_eval(&g->points[0][0], K, t * (float)j / (float)(K - 1), out->points[j], 0);
    }
    memcpy(out->points[K - 1], tip, sizeof tip);
    /* the cross-section along the shorter curve: what it was at t s */
    for (k = 0; k < K; k++) {
        float f;
        const uint32_t iv = hair__curve_locate(K, t * (float)k / (float)(K - 1), &f);
        out->radius[k] = g->radius[iv] + f * (g->radius[iv + 1] - g->radius[iv]);
        for (j = 0; j < HAIR__CS; j++) out->offsets[k][j] = g->offsets[iv][j] + f * (g->offsets[iv + 1][j] - g->offsets[iv][j]);
        out->scale_n[k] = g->scale_n[iv] + f * (g->scale_n[iv + 1] - g->scale_n[iv]);
        out->scale_b[k] = g->scale_b[iv] + f * (g->scale_b[iv + 1] - g->scale_b[iv]);
        out->twist[k] = g->twist[iv] + f * (g->twist[iv + 1] - g->twist[iv]);
    }
    {
        /* normal0 perpendicular to the new first segment (as the frames
         * make it, curve.c) */
        float T[3], nn[3];
        for (c = 0; c < 3; c++) T[c] = out->points[1][c] - out->points[0][c];
        hair__normalize3(T);
        hair__perpendicular(T, g->normal0, nn);
        memcpy(out->normal0, nn, sizeof nn);
    }
}
