/*
 * Uniform Catmull-Rom curves through n control points (paper §4.1: skeleton
 * curves; §4.3: strand splines), rotation-minimizing reference frames by
 * double reflection (Wang, Jüttler, Zheng & Liu 2008, an exact-in-the-limit
 * refinement of Bloomenthal 1990) stored at HAIR__RMF_SUBSTEPS steps per
 * control interval and carried from the step before any t by one more
 * reflection (so frames vary smoothly and stay rotation-minimizing), and
 * the closest point on a curve (appendix C: tabulated search refined by
 * safeguarded Newton steps).
 *
 * A curve is parameterised by t in [0,1]; control point k sits at
 * t = k/(n-1). The end tangents come from phantom points 2P0-P1 and
 * 2P[n-1]-P[n-2], so the curve interpolates every control point.
 */
#include "curve.h"
#include "vec.h"

#include <string.h>

uint32_t hair__curve_locate(uint32_t n, float t, float *s)
{
    float u;
    uint32_t i;
    if (!(t > 0)) t = 0; /* also catches NaN */
    if (t > 1) t = 1;
    u = t * (float)(n - 1);
    i = (uint32_t)u;
    if (i > n - 2) i = n - 2;
    *s = u - (float)i;
    return i;
}

/* The uniform Catmull-Rom basis at local parameter s: the weights of the
 * four points around an interval (w) and their derivatives per unit of s
 * (d). */
static void basis(float s, float w[4], float d[4])
{
    const float s2 = s * s, s3 = s2 * s;
    w[0] = 0.5f * (-s3 + 2 * s2 - s);
    w[1] = 0.5f * (3 * s3 - 5 * s2 + 2);
    w[2] = 0.5f * (-3 * s3 + 4 * s2 + s);
    w[3] = 0.5f * (s3 - s2);
    d[0] = 0.5f * (-3 * s2 + 4 * s - 1);
    d[1] = 0.5f * (9 * s2 - 10 * s);
    d[2] = 0.5f * (-9 * s2 + 8 * s + 1);
    d[3] = 0.5f * (3 * s2 - 2 * s);
}

void hair__catmull_dense(uint32_t n, float u, int quadratic_ends, float *w, float *dw)
{
    uint32_t i, j;
    float s, a[4], d[4];
    int32_t k;
    if (u != u) u = 0;
    i = u <= 0 ? 0 : (u >= (float)(n - 1) ? n - 2 : (uint32_t)u);
    if (i > n - 2) i = n - 2;
    s = u - (float)i; /* outside [0,1] only when extrapolating past an end */
    basis(s, a, d);
    for (j = 0; j < n; j++) {
        w[j] = 0;
        if (dw) dw[j] = 0;
    }
    for (k = 0; k < 4; k++) {
        int32_t idx = (int32_t)i - 1 + k;
        /* phantom points 2P0 - P1 and 2P[n-1] - P[n-2], or with
         * quadratic_ends 3P0 - 3P1 + P2 (exact on quadratics, so a patch
         * over a sphere keeps its accuracy up to the border) */
        if (idx < 0 || idx >= (int32_t)n) {
            uint32_t e0 = idx < 0 ? 0 : n - 1, e1 = idx < 0 ? 1 : n - 2, e2 = idx < 0 ? 2 : n - 3;
            if (quadratic_ends && n >= 3) {
                w[e0] += 3 * a[k]; w[e1] -= 3 * a[k]; w[e2] += a[k];
                if (dw) { dw[e0] += 3 * d[k]; dw[e1] -= 3 * d[k]; dw[e2] += d[k]; }
            } else {
                w[e0] += 2 * a[k]; w[e1] -= a[k];
                if (dw) { dw[e0] += 2 * d[k]; dw[e1] -= d[k]; }
            }
        } else {
            w[idx] += a[k];
            if (dw) dw[idx] += d[k];
        }
    }
}

/* The 4 points around segment i, phantoms built at the ends. */
static void neighbours(const float *pts, uint32_t n, uint32_t i, float q[4][3])
{
    int c;
    for (c = 0; c < 3; c++) {
        float p1 = pts[3 * i + c], p2 = pts[3 * (i + 1) + c];
        q[1][c] = p1;
        q[2][c] = p2;
        q[0][c] = i > 0 ? pts[3 * (i - 1) + c] : 2 * p1 - p2;
        q[3][c] = i + 2 < n ? pts[3 * (i + 2) + c] : 2 * p2 - p1;
    }
}

void hair__curve_eval(const float *pts, uint32_t n, float t, float pos[3], float deriv[3])
{
    float s, q[4][3], w[4], d[4];
    uint32_t i = hair__curve_locate(n, t, &s), c;
    const float scale = (float)(n - 1);
    basis(s, w, d);
    neighbours(pts, n, i, q);
    for (c = 0; c < 3; c++) {
        if (pos) pos[c] = w[0] * q[0][c] + w[1] * q[1][c] + w[2] * q[2][c] + w[3] * q[3][c];
        if (deriv) deriv[c] = scale * (d[0] * q[0][c] + d[1] * q[1][c] + d[2] * q[2][c] + d[3] * q[3][c]);
    }
}

/* A unit vector perpendicular to T, as close to v as possible. */
void hair__perpendicular(const float T[3], const float v[3], float out[3])
{
    float d = hair__dot3(v, T);
    out[0] = v[0] - d * T[0];
    out[1] = v[1] - d * T[1];
    out[2] = v[2] - d * T[2];
    if (hair__normalize3(out) < 1e-6f) {
        /* v is parallel to T: take the axis least aligned with T */
        float ax[3] = {0, 0, 0};
        float x = T[0] < 0 ? -T[0] : T[0], y = T[1] < 0 ? -T[1] : T[1], z = T[2] < 0 ? -T[2] : T[2];
        ax[(x <= y && x <= z) ? 0 : (y <= z ? 1 : 2)] = 1;
        d = hair__dot3(ax, T);
        out[0] = ax[0] - d * T[0];
        out[1] = ax[1] - d * T[1];
        out[2] = ax[2] - d * T[2];
        hair__normalize3(out);
    }
}

static void unit_tangent(const float *pts, uint32_t n, float t, float pos[3], float T[3])
{
    float d[3];
    hair__curve_eval(pts, n, t, pos, d);
    if (hair__normalize3(d) < 1e-12f) {
        /* a stationary point: look a little further along the curve */
        float a[3], b[3];
        hair__curve_eval(pts, n, t < 0.5f ? t + 1e-3f : t - 1e-3f, a, 0);
        hair__curve_eval(pts, n, t, b, 0);
        d[0] = t < 0.5f ? a[0] - b[0] : b[0] - a[0];
        d[1] = t < 0.5f ? a[1] - b[1] : b[1] - a[1];
        d[2] = t < 0.5f ? a[2] - b[2] : b[2] - a[2];
        if (hair__normalize3(d) < 1e-12f) { d[0] = 0; d[1] = 1; d[2] = 0; }
    }
    T[0] = d[0]; T[1] = d[1]; T[2] = d[2];
}


/* One double-reflection step carrying normal r from (x0,t0) to (x1,t1). */
void hair__double_reflect(const float x0[3], const float t0[3], const float x1[3], const float t1[3], float r[3])
{
    float v1[3], tl[3], v2[3], c1, c2, k;
    int c;
    for (c = 0; c < 3; c++) v1[c] = x1[c] - x0[c];
    c1 = hair__dot3(v1, v1);
    if (c1 > 1e-20f) {
        k = 2.0f * hair__dot3(v1, r) / c1;
        for (c = 0; c < 3; c++) r[c] -= k * v1[c];
        k = 2.0f * hair__dot3(v1, t0) / c1;
        for (c = 0; c < 3; c++) tl[c] = t0[c] - k * v1[c];
    } else {
        for (c = 0; c < 3; c++) tl[c] = t0[c];
    }
    for (c = 0; c < 3; c++) v2[c] = t1[c] - tl[c];
    c2 = hair__dot3(v2, v2);
    if (c2 > 1e-20f) {
        k = 2.0f * hair__dot3(v2, r) / c2;
        for (c = 0; c < 3; c++) r[c] -= k * v2[c];
    }
}

/* The double reflection from one row to the next (Wang et al. 2008) is the
 * product of two Householder reflections, H2 H1 = I - c1 v1 v1^T -
 * c2 v2 v2^T + c1 c2 (v2.v1) v2 v1^T, which does not depend on the normal
 * it carries. Written as r' = r - (c1 v1)(v1.r) - v2 (u.r) with
 * u = c2 v2 - c1 c2 (v2.v1) v1, everything but the two dot products with r
 * is off the serial chain. Reflections keep r unit and perpendicular to the
 * tangent; rounding moves it by about 1e-7 a step, 1e-6 over a skeleton,
 * and each stored copy is made unit again. */
void hair__rmf_chain(float *rows, size_t stride, uint32_t count, uint32_t t_off, uint32_t r_off, const float n0[3])
{
    float r[3];
    uint32_t q;
    hair__perpendicular(rows + t_off, n0, r);
    memcpy(rows + r_off, r, sizeof r);
    for (q = 1; q < count; q++) {
        const float *x0 = rows + (size_t)(q - 1) * stride, *t0 = x0 + t_off;
        float *x1 = rows + (size_t)q * stride, *t1 = x1 + t_off;
        float v1[3], v2[3], u[3], c1, c2, k, e, d1, d2;
        int i;
        for (i = 0; i < 3; i++) v1[i] = x1[i] - x0[i];
        c1 = hair__dot3(v1, v1);
        c1 = c1 > 1e-20f ? 2.0f / c1 : 0.0f;
        k = c1 * hair__dot3(v1, t0);
        for (i = 0; i < 3; i++) v2[i] = t1[i] - (t0[i] - k * v1[i]);
        c2 = hair__dot3(v2, v2);
        c2 = c2 > 1e-20f ? 2.0f / c2 : 0.0f;
        e = c1 * c2 * hair__dot3(v2, v1);
        for (i = 0; i < 3; i++) u[i] = c2 * v2[i] - e * v1[i];
        d1 = c1 * hair__dot3(v1, r);
        d2 = hair__dot3(u, r);
        for (i = 0; i < 3; i++) r[i] = r[i] - v1[i] * d1 - v2[i] * d2;
        /* unit to second order (one Newton step of 1/sqrt), off the chain */
        k = 1.5f - 0.5f * hair__dot3(r, r);
        for (i = 0; i < 3; i++) x1[r_off + i] = k * r[i];
    }
}

void hair__curve_frame(const float *pts, const float *frames, uint32_t n, float t, float pos[3], float T[3], float N[3], float B[3])
{
    /* Between stored substeps the frame is the one before carried by a
     * single double reflection: continuous, equal to the stored frames at
     * the substeps, rotation-minimizing to the accuracy of the sweep. */
    const uint32_t count = (n - 1) * HAIR__RMF_SUBSTEPS + 1;
    const float *f;
    float u, r[3];
    uint32_t q;
    if (!(t > 0)) t = 0;
    if (t > 1) t = 1;
    u = t * (float)(count - 1);
    q = (uint32_t)u;
    if (q > count - 1) q = count - 1;
    f = frames + (size_t)q * HAIR__FRAME_FLOATS;
    if ((float)q == u) {
        memcpy(pos, f, 3 * sizeof(float));
        memcpy(T, f + 3, 3 * sizeof(float));
        memcpy(N, f + 6, 3 * sizeof(float));
    } else {
        unit_tangent(pts, n, t, pos, T);
        memcpy(r, f + 6, sizeof r);
        hair__double_reflect(f, f + 3, pos, T, r);
        hair__perpendicular(T, r, N);
    }
    hair__cross3(T, N, B);
}

/* Point, first and second derivative (per unit of t) at t in [0,1]. */
static void eval2(const float *pts, uint32_t n, float t, float pos[3], float d1[3], float d2[3])
{
    float s, q[4][3], w[4], a[4];
    uint32_t i = hair__curve_locate(n, t, &s), c;
    const float sc = (float)(n - 1);
    float b0 = 0.5f * (-6 * s + 4), b1 = 0.5f * (18 * s - 10), b2 = 0.5f * (-18 * s + 8), b3 = 0.5f * (6 * s - 2);
    basis(s, w, a);
    neighbours(pts, n, i, q);
    for (c = 0; c < 3; c++) {
        pos[c] = w[0] * q[0][c] + w[1] * q[1][c] + w[2] * q[2][c] + w[3] * q[3][c];
        d1[c] = sc * (a[0] * q[0][c] + a[1] * q[1][c] + a[2] * q[2][c] + a[3] * q[3][c]);
        d2[c] = sc * sc * (b0 * q[0][c] + b1 * q[1][c] + b2 * q[2][c] + b3 * q[3][c]);
    }
}

/* f(t) = (C(t) - p).C'(t), zero where the distance is stationary. */
static float stationarity(const float *pts, uint32_t n, const float p[3], float t, float *df)
{
    float C[3], D1[3], D2[3], e[3];
    eval2(pts, n, t, C, D1, D2);
    e[0] = C[0] - p[0];
    e[1] = C[1] - p[1];
    e[2] = C[2] - p[2];
    if (df) *df = hair__dot3(D1, D1) + hair__dot3(e, D2);
    return hair__dot3(e, D1);
}

void hair__curve_samples(const float *pts, uint32_t n, float *samples)
{
    /* each interval's four points gathered once; the weights at the
     * fractions are the same for every interval */
    const uint32_t per = HAIR__CLOSEST_PER_INTERVAL;
    float w[HAIR__CLOSEST_PER_INTERVAL + 1][4], unused[4];
    uint32_t i, j;
    for (j = 0; j <= per; j++) basis((float)j / (float)per, w[j], unused);
    for (i = 0; i + 1 < n; i++) {
        float q[4][3];
        const uint32_t last = i + 2 == n ? per : per - 1;
        neighbours(pts, n, i, q);
        for (j = 0; j <= last; j++) {
            float *o = samples + 3 * (size_t)(i * per + j);
            int c;
            for (c = 0; c < 3; c++) o[c] = w[j][0] * q[0][c] + w[j][1] * q[1][c] + w[j][2] * q[2][c] + w[j][3] * q[3][c];
        }
    }
}

float hair__curve_closest(const float *pts, uint32_t n, const float p[3], float *dist)
{
    float samples[3 * HAIR__CLOSEST_MAX_SAMPLES];
    hair__curve_samples(pts, n, samples);
    return hair__curve_closest_from(pts, n, samples, p, dist);
}

float hair__curve_closest_from(const float *pts, uint32_t n, const float *samples, const float p[3], float *dist)
{
    /* Tabulated search: the nearest of the samples. */
    const uint32_t m = HAIR__CLOSEST_PER_INTERVAL * (n - 1);
    uint32_t j, best = 0, it;
    float bestd = 3.4e38f, t, h = 1.0f / (float)m, lo, hi, flo, fhi;
    for (j = 0; j <= m; j++) {
        const float d2 = hair__dist2(samples + 3 * (size_t)j, p);
        if (d2 < bestd) {
            bestd = d2;
            best = j;
        }
    }
    t = (float)best * h;
    /* Refinement: the distance is stationary where f(t) = (C-p).C' = 0,
     * f < 0 before a minimum and f > 0 after. Newton steps on f (with C'',
     * which matters far from a curved skeleton), kept inside a bracket
     * that shrinks like bisection whenever Newton would leave it. */
    lo = best ? t - h : 0.0f;
    hi = best < m ? t + h : 1.0f;
    flo = stationarity(pts, n, p, lo, 0);
    fhi = stationarity(pts, n, p, hi, 0);
    {
        float ft = stationarity(pts, n, p, t, 0);
        if (flo < 0 && ft >= 0) {
            hi = t;
        } else if (ft <= 0 && fhi > 0) {
            lo = t;
        } else {
            /* no minimum inside: the sample itself, or an end of the curve
             * where the distance still falls toward the end */
            if (lo == 0.0f && flo >= 0 && ft >= 0) t = 0.0f;
            else if (hi == 1.0f && fhi <= 0 && ft <= 0) t = 1.0f;
            goto done;
        }
    }
    t = 0.5f * (lo + hi);
    for (it = 0; it < 40; it++) {
        float df, f = stationarity(pts, n, p, t, &df), next;
        if (f == 0) break;
        if (f < 0) lo = t;
        else hi = t;
        next = df > 0 ? t - f / df : 0.5f * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5f * (lo + hi);
        if (next == t || hi - lo < 1e-7f) break;
        t = next;
    }
done:
    if (dist) {
        float q[3], e[3];
        hair__curve_eval(pts, n, t, q, 0);
        e[0] = p[0] - q[0]; e[1] = p[1] - q[1]; e[2] = p[2] - q[2];
        *dist = sqrtf(hair__dot3(e, e));
    }
    return t;
}
