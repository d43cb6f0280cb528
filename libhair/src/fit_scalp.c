/*
 * The scalp of a fitted model (paper §4.2): a tensor-product Catmull-Rom
 * patch over the region of the strands' roots. Roots from other tools
 * rarely lie on any surface we have, so the patch is fitted to the roots
 * themselves: a sphere through them (a plane when they are too flat for
 * one), mapped by the azimuthal equidistant projection about the pole of
 * their region, which keeps distances from the pole and stretches those
 * across it by alpha / sin(alpha) only; the (u, v) square spans the roots'
 * map with one scale on both axes, so (u, v) distances follow distances on
 * the scalp (appendix B measures in (u, v)). The grid's heights follow the
 * roots smoothed over two grid cells. With a head mesh every control point
 * is then moved to its closest point on the head, as hair_scalp_fit does
 * with picked points. Each root's (u, v) is the closest point of the patch
 * to it, and its distance from there is reported.
 */
#include "fit.h"
/* the least squares of the grid: smoothing a hundredth of a cell's roots'
 * weight, conjugate gradient steps at most */
#define GRID_LAMBDA 0.01f
#define CG_ITERS 150

/* ---- small dense algebra (double) ----------------------------------------- */

/* Solves A x = b (n x n, row-major, n <= 4) by elimination with partial
 * pivoting; returns 0 when A is singular at the given relative threshold. */
static int solve_small(double *A, double *b, uint32_t n, double eps)
{
    uint32_t i, j, k;
    double scale = 0;
    for (i = 0; i < n * n; i++) scale = A[i] > scale ? A[i] : (-A[i] > scale ? -A[i] : scale);
    if (!(scale > 0)) return 0;
    for (k = 0; k < n; k++) {
        uint32_t p = k;
        for (i = k + 1; i < n; i++)
            if ((A[i * n + k] < 0 ? -A[i * n + k] : A[i * n + k]) > (A[p * n + k] < 0 ? -A[p * n + k] : A[p * n + k])) p = i;
        if ((A[p * n + k] < 0 ? -A[p * n + k] : A[p * n + k]) < eps * scale) return 0;
        if (p != k) {
            for (j = 0; j < n; j++) {
                double t = A[k * n + j];
                A[k * n + j] = A[p * n + j];
                A[p * n + j] = t;
            }
            {
                double t = b[k];
                b[k] = b[p];
                b[p] = t;
            }
        }
        for (i = k + 1; i < n; i++) {
            double m = A[i * n + k] / A[k * n + k];
            for (j = k; j < n; j++) A[i * n + j] -= m * A[k * n + j];
            b[i] -= m * b[k];
        }
    }
    for (k = n; k-- > 0;) {
        double s = b[k];
        for (j = k + 1; j < n; j++) s -= A[k * n + j] * b[j];
        b[k] = s / A[k * n + k];
    }
    return 1;
}

/* The unit eigenvector of the smallest eigenvalue of a symmetric 3x3 (cyclic
 * Jacobi rotations). */
static void smallest_axis(double C[3][3], float out[3])
{
    double V[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    int sweep, p, q, k, best = 0;
    for (sweep = 0; sweep < 32; sweep++) {
        double off = C[0][1] * C[0][1] + C[0][2] * C[0][2] + C[1][2] * C[1][2];
        if (off < 1e-30 * (C[0][0] * C[0][0] + C[1][1] * C[1][1] + C[2][2] * C[2][2] + 1e-300)) break;
        for (p = 0; p < 2; p++)
            for (q = p + 1; q < 3; q++) {
                double theta, t, c, s;
                if (C[p][q] == 0) continue;
                theta = (C[q][q] - C[p][p]) / (2 * C[p][q]);
                t = (theta >= 0 ? 1.0 : -1.0) / ((theta >= 0 ? theta : -theta) + sqrt(theta * theta + 1));
                c = 1 / sqrt(t * t + 1);
                s = t * c;
                for (k = 0; k < 3; k++) {
                    double a = C[k][p], b = C[k][q];
                    C[k][p] = c * a - s * b;
                    C[k][q] = s * a + c * b;
                }
                for (k = 0; k < 3; k++) {
                    double a = C[p][k], b = C[q][k];
                    C[p][k] = c * a - s * b;
                    C[q][k] = s * a + c * b;
                }
                for (k = 0; k < 3; k++) {
                    double a = V[k][p], b = V[k][q];
                    V[k][p] = c * a - s * b;
                    V[k][q] = s * a + c * b;
                }
            }
    }
    for (k = 1; k < 3; k++)
        if (C[k][k] < C[best][best]) best = k;
    for (k = 0; k < 3; k++) out[k] = (float)V[k][best];
    hair__normalize3(out);
}

/* ---- the map: root region <-> plane, one scale on both axes ---------------- */

static const float *root_of(const hair_fit_job *f, uint32_t s)
{
    return f->positions + 3 * (size_t)f->first_point[f->strands[s].input];
}

static void map_point(const hair_fit_job *f, const float p[3], float xy[2])
{
    float d[3];
    int c;
    for (c = 0; c < 3; c++) d[c] = p[c] - f->sphere_c[c];
    if (f->planar) {
        xy[0] = hair__dot3(d, f->e1);
        xy[1] = hair__dot3(d, f->e2);
    } else {
        float a, x, y, len;
        len = hair__normalize3(d);
        if (!(len > 0)) {
            xy[0] = xy[1] = 0;
            return;
        }
        a = hair_acosf(hair__dot3(d, f->pole));
        x = hair__dot3(d, f->e1);
        y = hair__dot3(d, f->e2);
        len = sqrtf(x * x + y * y);
        if (len > 0) {
            xy[0] = f->sphere_r * a * x / len;
            xy[1] = f->sphere_r * a * y / len;
        } else {
            xy[0] = xy[1] = 0;
        }
    }
}

/* The direction (sphere) or the point on the plane (planar) of map point xy. */
static void unmap(const hair_fit_job *f, const float xy[2], float out[3])
{
    int c;
    if (f->planar) {
        for (c = 0; c < 3; c++) out[c] = f->sphere_c[c] + xy[0] * f->e1[c] + xy[1] * f->e2[c];
    } else {
        float rr = sqrtf(xy[0] * xy[0] + xy[1] * xy[1]), a = rr / f->sphere_r, s, co, cx = 1, cy = 0;
        if (a > HAIR__PI) a = HAIR__PI;
        if (rr > 0) {
            cx = xy[0] / rr;
            cy = xy[1] / rr;
        }
        hair__sincos(a, &s, &co);
        for (c = 0; c < 3; c++) out[c] = co * f->pole[c] + s * (cx * f->e1[c] + cy * f->e2[c]);
    }
}

/* Map point -> (u, v): the square about map_center of half side map_half,
 * or for a wide cap the disc of radius map_half onto the square by the
 * concentric map (Shirley & Chiu 1997), which keeps rays from the pole
 * straight and areas nearly even. */
static void map_to_uv(const hair_fit_job *f, const float xy[2], float uv[2])
{
    float a, b;
    if (!f->concentric) {
        a = (xy[0] - f->map_center[0]) / f->map_half;
        b = (xy[1] - f->map_center[1]) / f->map_half;
    } else {
        const float q = HAIR__PI / 4;
        float r = sqrtf(xy[0] * xy[0] + xy[1] * xy[1]) / f->map_half, phi = hair_atan2f(xy[1], xy[0]);
        if (phi < -q) phi += HAIR__TWO_PI; /* into [-pi/4, 7 pi/4) */
        if (r > 1) r = 1;
        if (phi < q) a = r, b = r * phi / q;
        else if (phi < 3 * q) b = r, a = -r * (phi - 2 * q) / q;
        else if (phi < 5 * q) a = -r, b = -r * (phi - 4 * q) / q;
        else b = -r, a = r * (phi - 6 * q) / q;
    }
    uv[0] = 0.5f + 0.5f * a;
    uv[1] = 0.5f + 0.5f * b;
}

/* (u, v) -> map point, the inverse of map_to_uv. */
static void uv_to_map(const hair_fit_job *f, float u, float v, float xy[2])
{
    float a = 2 * u - 1, b = 2 * v - 1;
    if (!f->concentric) {
        xy[0] = f->map_center[0] + f->map_half * a;
        xy[1] = f->map_center[1] + f->map_half * b;
    } else {
        const float q = HAIR__PI / 4;
        float r, phi, s, c;
        if (a > -b) {
            if (a > b) r = a, phi = q * (b / a);
            else r = b, phi = q * (2 - a / b);
        } else {
            if (a < b) r = -a, phi = q * (4 + b / a);
            else r = -b, phi = b != 0 ? q * (6 - a / b) : 0;
        }
        hair__sincos(phi, &s, &c);
        xy[0] = f->map_half * r * c;
        xy[1] = f->map_half * r * s;
    }
}

/* A sphere through the roots by linear least squares (|p - c|^2 = r^2),
 * in coordinates centred on their mean and scaled by their extent; 0 when
 * they are too flat for one (a plane fits them better). */
static int fit_sphere(hair_fit_job *f, const double mean[3], double ext)
{
    double A[16] = {0}, b[4] = {0};
    uint32_t s, i, j;
    for (s = 0; s < f->count; s++) {
        const float *p = root_of(f, s);
        double x[4], q;
        x[0] = (p[0] - mean[0]) / ext;
        x[1] = (p[1] - mean[1]) / ext;
        x[2] = (p[2] - mean[2]) / ext;
        x[3] = 1;
        q = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
        for (i = 0; i < 4; i++) {
            for (j = 0; j < 4; j++) A[4 * i + j] += (i < 3 ? 2 * x[i] : 1) * (j < 3 ? 2 * x[j] : 1);
            b[i] += (i < 3 ? 2 * x[i] : 1) * q;
        }
    }
    if (!solve_small(A, b, 4, 1e-10)) return 0;
    {
        double c2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2], r2 = b[3] + c2;
        /* a radius of many extents: the roots are nearly flat */
        if (!(r2 > 0) || r2 > 100.0) return 0;
        for (i = 0; i < 3; i++) f->sphere_c[i] = (float)(mean[i] + b[i] * ext);
        f->sphere_r = (float)(sqrt(r2) * ext);
    }
    return 1;
}

/* The mean direction in which the strands leave their roots (first tenth
 * of their length). */
static void growth(const hair_fit_job *f, float g[3])
{
    uint32_t s;
    double acc[3] = {0, 0, 0};
    for (s = 0; s < f->count; s++) {
        hair__fit_line l = hair__fit_line_of(f, f->strands[s].input);
        uint32_t seg = 0;
        float at = 0, q[3], d[3];
        int c;
        hair__fit_walk(&l, 0.1f * f->strands[s].length, &seg, &at, q);
        for (c = 0; c < 3; c++) d[c] = q[c] - l.p[c];
        hair__normalize3(d);
        for (c = 0; c < 3; c++) acc[c] += d[c];
    }
    for (s = 0; s < 3; s++) g[s] = (float)acc[s];
    if (hair__normalize3(g) < 1e-12f) {
        g[0] = 0;
        g[1] = 1;
        g[2] = 0;
    }
}

/* The pole of the roots' region on the sphere: their mean direction, or,
 * when they surround the sphere (no clear mean), the opposite of the
 * centre of the largest cone without roots (the bald side). */
static void sphere_pole(hair_fit_job *f)
{
    uint32_t s, k;
    float m[3] = {0, 0, 0}, len;
    for (s = 0; s < f->count; s++) {
        float d[3];
        const float *p = root_of(f, s);
        int c;
        for (c = 0; c < 3; c++) d[c] = p[c] - f->sphere_c[c];
        hair__normalize3(d);
        for (c = 0; c < 3; c++) m[c] += d[c];
    }
    len = hair__normalize3(m);
    if (len > 0.3f * (float)f->count) {
        memcpy(f->pole, m, sizeof m);
        return;
    }
    {
        /* candidate directions on a Fibonacci sphere */
        const uint32_t cand = 256;
        float best = 2, hole[3] = {0, -1, 0};
        for (k = 0; k < cand; k++) {
            float z = 1 - 2 * ((float)k + 0.5f) / (float)cand, rr = sqrtf(1 - z * z), sn, cs, d[3], worst = -2;
            hair__sincos(2.39996323f * (float)k, &sn, &cs);
            d[0] = rr * cs;
            d[1] = z;
            d[2] = rr * sn;
            for (s = 0; s < f->count; s++) {
                float q[3];
                const float *p = root_of(f, s);
                int c;
                for (c = 0; c < 3; c++) q[c] = p[c] - f->sphere_c[c];
                hair__normalize3(q);
                if (hair__dot3(q, d) > worst) worst = hair__dot3(q, d);
            }
            if (worst < best) {
                best = worst;
                memcpy(hole, d, sizeof d);
            }
        }
        for (k = 0; k < 3; k++) f->pole[k] = -hole[k];
    }
}

/* e1, e2 in the plane of the pole, e1 along the roots' longest spread and
 * e1 x e2 on the side the strands grow to (the patch's normal, dS/du x
 * dS/dv, points out of the head). */
static void map_axes(hair_fit_job *f, const float grow[3])
{
    float b1[3], b2[3], xy[2], c2, s2;
    double sxx = 0, syy = 0, sxy = 0, mx = 0, my = 0;
    uint32_t s;
    int c;
    hair__perpendicular(f->pole, grow[0] * grow[0] < 0.9f ? (const float[3]){1, 0, 0} : (const float[3]){0, 0, 1}, b1);
    hair__cross3(f->pole, b1, b2);
    memcpy(f->e1, b1, sizeof b1);
    memcpy(f->e2, b2, sizeof b2);
    for (s = 0; s < f->count; s++) {
        map_point(f, root_of(f, s), xy);
        mx += xy[0];
        my += xy[1];
    }
    mx /= f->count;
    my /= f->count;
    for (s = 0; s < f->count; s++) {
        map_point(f, root_of(f, s), xy);
        sxx += (xy[0] - mx) * (xy[0] - mx);
        syy += (xy[1] - my) * (xy[1] - my);
        sxy += (xy[0] - mx) * (xy[1] - my);
    }
    /* the principal angle: tan 2a = 2 sxy / (sxx - syy) */
    {
        float a = 0.5f * hair_atan2f((float)(2 * sxy), (float)(sxx - syy));
        hair__sincos(a, &s2, &c2);
    }
    for (c = 0; c < 3; c++) f->e1[c] = c2 * b1[c] + s2 * b2[c];
    hair__cross3(f->pole, f->e1, f->e2);
    if (f->planar && hair__dot3(f->pole, grow) < 0) {
        /* a plane's pole is its normal: turn it (and the patch) to the hair */
        for (c = 0; c < 3; c++) f->pole[c] = -f->pole[c];
        hair__cross3(f->pole, f->e1, f->e2);
    } else if (!f->planar) {
        /* roots on the inside of their sphere (the strands grow toward its
         * centre): the patch still faces the hair */
        float rad[3], sum = 0;
        for (s = 0; s < f->count; s++) {
            const float *p = root_of(f, s);
            for (c = 0; c < 3; c++) rad[c] = p[c] - f->sphere_c[c];
            hair__normalize3(rad);
            sum += hair__dot3(rad, grow);
        }
        if (sum < 0)
            for (c = 0; c < 3; c++) f->e2[c] = -f->e2[c];
    }
}

/* The base point of grid point (i, j): on the sphere or the plane. */
static void grid_base(const hair_fit_job *f, uint32_t i, uint32_t j, float base[3])
{
    const uint32_t G = f->grid;
    float xy[2], q[3];
    int c;
    uv_to_map(f, (float)i / (float)(G - 1), (float)j / (float)(G - 1), xy);
    unmap(f, xy, q);
    if (f->planar) memcpy(base, q, sizeof q);
    else
        for (c = 0; c < 3; c++) base[c] = f->sphere_c[c] + f->sphere_r * q[c];
}

/* The patch's weights at (u, v): wu, wv dense, [i0, i1) x [j0, j1) their
 * nonzero window. */
static void patch_weights(uint32_t G, float u, float v, float *wu, float *wv, uint32_t win[4])
{
    uint32_t i;
    hair__catmull_dense(G, u * (float)(G - 1), 1, wu, 0);
    hair__catmull_dense(G, v * (float)(G - 1), 1, wv, 0);
    win[0] = win[2] = G;
    win[1] = win[3] = 0;
    for (i = 0; i < G; i++) {
        if (wu[i] != 0) {
            if (i < win[0]) win[0] = i;
            win[1] = i + 1;
        }
        if (wv[i] != 0) {
            if (i < win[2]) win[2] = i;
            win[3] = i + 1;
        }
    }
}

/* W^T W of the roots' patch weights, once for the three coordinates and
 * every iteration: grid point (i, j)'s row holds its coupling with
 * (i + di, j + dj), |di|, |dj| <= 3, at (dj + 3) * FIT__GRID_BAND + di + 3. */
static void assemble_normal(hair_fit_job *f)
{
    const uint32_t G = f->grid, B = FIT__GRID_BAND, n = f->count;
    float wu[HAIR_MAX_SCALP_GRID], wv[HAIR_MAX_SCALP_GRID];
    uint32_t s, i, j, i2, j2, win[4];
    for (i = 0; i < G * G * B * B; i++) f->grid_normal[i] = 0;
    for (s = 0; s < n; s++) {
        patch_weights(G, f->strands[s].uv[0], f->strands[s].uv[1], wu, wv, win);
        for (j = win[2]; j < win[3]; j++)
            for (i = win[0]; i < win[1]; i++) {
                float *row = f->grid_normal + (size_t)(j * G + i) * B * B, w = wu[i] * wv[j];
                for (j2 = win[2]; j2 < win[3]; j2++)
                    for (i2 = win[0]; i2 < win[1]; i2++) row[(j2 + 3 - j) * B + (i2 + 3 - i)] += w * wu[i2] * wv[j2];
            }
    }
}

/* out = (W^T W + lambda L^T L) x for one coordinate of the grid's offsets:
 * W the roots' patch weights (assemble_normal), L the grid's 5-point
 * Laplacian. */
static void offset_operator(const hair_fit_job *f, const float *x, float lambda, float *out)
{
    const uint32_t G = f->grid, B = FIT__GRID_BAND;
    float lap[HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID];
    uint32_t i, j, di, dj;
    for (j = 0; j < G; j++)
        for (i = 0; i < G; i++) {
            const float *row = f->grid_normal + (size_t)(j * G + i) * B * B;
            float acc = 0;
            for (dj = 0; dj < B; dj++) {
                uint32_t jj = j + dj - 3;
                if (jj >= G) continue; /* unsigned: below 0 wraps past G */
                for (di = 0; di < B; di++) {
                    uint32_t ii = i + di - 3;
                    if (ii < G) acc += row[dj * B + di] * x[jj * G + ii];
                }
            }
            out[j * G + i] = acc;
        }
    for (j = 0; j < G; j++)
        for (i = 0; i < G; i++) {
            float acc = 0;
            uint32_t nb = 0;
            if (i > 0) acc += x[j * G + i - 1], nb++;
            if (i + 1 < G) acc += x[j * G + i + 1], nb++;
            if (j > 0) acc += x[(j - 1) * G + i], nb++;
            if (j + 1 < G) acc += x[(j + 1) * G + i], nb++;
            lap[j * G + i] = (float)nb * x[j * G + i] - acc;
        }
    for (j = 0; j < G; j++)
        for (i = 0; i < G; i++) {
            float acc = 0;
            uint32_t nb = 0;
            if (i > 0) acc += lap[j * G + i - 1], nb++;
            if (i + 1 < G) acc += lap[j * G + i + 1], nb++;
            if (j > 0) acc += lap[(j - 1) * G + i], nb++;
            if (j + 1 < G) acc += lap[(j + 1) * G + i], nb++;
            out[j * G + i] += lambda * ((float)nb * lap[j * G + i] - acc);
        }
}

/* The grid by least squares: each control point its base (on the sphere or
 * plane) plus an offset, the offsets such that the patch passes through the
 * roots at their map (u, v), smooth (their Laplacian small) where there
 * are none: conjugate gradients, one coordinate at a time (the three share
 * the operator). The roots' map (u, v) go into their uv fields. */
static void fit_grid(hair_fit_job *f)
{
    const uint32_t G = f->grid, n = f->count, N = G * G;
    float *base = f->grid_scratch, *x = base + 3 * N, *rr = x + N, *pp = rr + N, *ap = pp + N, *rhs = ap + N;
    float wu[HAIR_MAX_SCALP_GRID], wv[HAIR_MAX_SCALP_GRID], lambda;
    uint32_t s, i, j, it, win[4];
    int c;
    for (s = 0; s < n; s++) {
        float xy[2];
        map_point(f, root_of(f, s), xy);
        map_to_uv(f, xy, f->strands[s].uv);
    }
    for (j = 0; j < G; j++)
        for (i = 0; i < G; i++) grid_base(f, i, j, base + 3 * (j * G + i));
    lambda = GRID_LAMBDA * (float)n / (float)N + 1e-6f;
    assemble_normal(f);
    for (c = 0; c < 3; c++) {
        double rs = 0;
        /* the right-hand side W^T (root - base patch) */
        for (i = 0; i < N; i++) x[i] = rhs[i] = 0;
        for (s = 0; s < n; s++) {
            float p = 0;
            patch_weights(G, f->strands[s].uv[0], f->strands[s].uv[1], wu, wv, win);
            for (j = win[2]; j < win[3]; j++)
                for (i = win[0]; i < win[1]; i++) p += wu[i] * wv[j] * base[3 * (j * G + i) + c];
            p = root_of(f, s)[c] - p;
            for (j = win[2]; j < win[3]; j++)
                for (i = win[0]; i < win[1]; i++) rhs[j * G + i] += wu[i] * wv[j] * p;
        }
        memcpy(rr, rhs, sizeof(float) * N);
        memcpy(pp, rr, sizeof(float) * N);
        for (i = 0; i < N; i++) rs += (double)rr[i] * rr[i];
        for (it = 0; it < CG_ITERS && rs > 0; it++) {
            double pap = 0, rs2 = 0, alpha, beta;
            offset_operator(f, pp, lambda, ap);
            for (i = 0; i < N; i++) pap += (double)pp[i] * ap[i];
            if (!(pap > 0)) break;
            alpha = rs / pap;
            for (i = 0; i < N; i++) {
                x[i] += (float)(alpha * pp[i]);
                rr[i] -= (float)(alpha * ap[i]);
                rs2 += (double)rr[i] * rr[i];
            }
            if (rs2 < 1e-12 * rs) break;
            beta = rs2 / rs;
            rs = rs2;
            for (i = 0; i < N; i++) pp[i] = rr[i] + (float)(beta * pp[i]);
        }
        for (i = 0; i < N; i++) f->scalp[3 * i + c] = base[3 * i + c] + x[i];
    }
}

void hair__fit_scalp_grid(hair_fit_job *f)
{
    const uint32_t n = f->count;
    uint32_t G;
    double mean[3] = {0, 0, 0}, ext = 0, C[3][3] = {{0}};
    float grow[3], lo[2] = {3e38f, 3e38f}, hi[2] = {-3e38f, -3e38f}, xy[2], minhalf, widest = 0;
    uint32_t s, i;
    int c, k;
    for (s = 0; s < n; s++)
        for (c = 0; c < 3; c++) mean[c] += root_of(f, s)[c];
    for (c = 0; c < 3; c++) mean[c] /= n;
    for (s = 0; s < n; s++) {
        const float *p = root_of(f, s);
        double d2 = 0;
        for (c = 0; c < 3; c++) {
            d2 += (p[c] - mean[c]) * (p[c] - mean[c]);
            for (k = 0; k < 3; k++) C[c][k] += (p[c] - mean[c]) * (p[k] - mean[k]);
        }
        if (d2 > ext * ext) ext = sqrt(d2);
    }
    growth(f, grow);
    /* no scalp smaller than a tenth of the strands: a single root, or many
     * at one point, still get a usable patch */
    minhalf = 0.1f * f->median_length;
    f->planar = !(ext > 0) || !fit_sphere(f, mean, ext);
    if (f->planar) {
        for (c = 0; c < 3; c++) f->sphere_c[c] = (float)mean[c];
        f->sphere_r = 0;
        if (ext > 0) smallest_axis(C, f->pole);
        else memcpy(f->pole, grow, sizeof grow);
    } else {
        sphere_pole(f);
    }
    map_axes(f, grow);
    for (s = 0; s < n; s++) {
        map_point(f, root_of(f, s), xy);
        for (c = 0; c < 2; c++) {
            if (xy[c] < lo[c]) lo[c] = xy[c];
            if (xy[c] > hi[c]) hi[c] = xy[c];
        }
        if (xy[0] * xy[0] + xy[1] * xy[1] > widest) widest = xy[0] * xy[0] + xy[1] * xy[1];
    }
    /* a cap wider than 100 degrees about the pole: the disc onto the square
     * (its corners would reach past the far side of the sphere) */
    f->concentric = !f->planar && sqrtf(widest) > 0.55f * HAIR__PI * f->sphere_r;
    /* the finest grid: the roots of guide strands lie within a few mm of
     * a head's surface, which a grid of 16 a side misses by a cm where the
     * head curves most (the Ratboy mohawk: roots 1.1% of the strand length
     * from the scalp on average at 16, 0.2% at 32) */
    if (!f->grid) f->grid = HAIR_MAX_SCALP_GRID;
    G = f->grid;
    if (f->concentric) {
        float cover = 1.12f * sqrtf(widest);
        f->map_center[0] = f->map_center[1] = 0;
        f->map_half = cover < HAIR__PI * f->sphere_r ? cover : HAIR__PI * f->sphere_r;
    } else {
        f->map_center[0] = 0.5f * (lo[0] + hi[0]);
        f->map_center[1] = 0.5f * (lo[1] + hi[1]);
        f->map_half = 0.5f * ((hi[0] - lo[0]) > (hi[1] - lo[1]) ? (hi[0] - lo[0]) : (hi[1] - lo[1]));
        /* a margin of two grid cells: roots stay clear of the border rows,
         * where the patch extrapolates */
        f->map_half = f->map_half * (float)(G - 1) / (float)(G - 5 > 1 ? G - 5 : 1);
        if (f->map_half < minhalf) f->map_half = minhalf;
    }
    fit_grid(f);
    if (f->head) {
        /* onto the head, as hair_scalp_fit with picked points */
        for (i = 0; i < G * G; i++) {
            float out[3], dist;
            if (hair_mesh_closest_point(f->head, f->scalp + 3 * i, out, NULL, &dist) == HAIR_OK) memcpy(f->scalp + 3 * i, out, sizeof out);
        }
    }
}

void hair__fit_scalp_uv(const hair_fit_job *f, const float root[3], float uv[2], float *distance)
{
    float xy[2], start[2], p[3];
    int c;
    map_point(f, root, xy);
    map_to_uv(f, xy, start);
    for (c = 0; c < 2; c++) start[c] = start[c] < 0 ? 0 : (start[c] > 1 ? 1 : start[c]);
    /* the closest point of the patch, from where the map puts the root */
    hair__patch_project(f->scalp, f->grid, f->grid, root, start, uv);
    hair__patch_eval(f->scalp, f->grid, f->grid, uv[0], uv[1], p, 0, 0);
    *distance = sqrtf(hair__dist2(p, root));
}
