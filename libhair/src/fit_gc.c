/*
 * The generalized cylinder of one cluster fitted to its strands (paper
 * §4.1, eq. 4), and each strand's own (r, theta) and tip variation eta
 * (§4.3) in it, so that the strand the model regenerates follows the input
 * strand.
 *
 * Skeleton. The strands' mean curve by arc length (each strand carried on
 * straight past its tip, so the mean does not jump where the short ones
 * end), sampled along the longest strand's length, and a Catmull-Rom curve
 * fitted to it by least squares with its first control point on the scalp
 * (eq. 5): the skeleton is parameterised by arc length. Each later control
 * point is then moved to the mean of the points where the strands cross the
 * skeleton's normal plane there (where every strand reaches), so the
 * strands lie around it.
 *
 * Correspondence. Eq. 4 puts a strand's point at parameter t in the plane
 * of the skeleton's frame at t, so a strand is described by where it
 * crosses those planes: each of its points is bound to the skeleton at its
 * closest point (appendix C, as bind would see it), the parameters made
 * monotone along the strand, and the crossings of the planes at the control
 * points are interpolated between its points. Its tip's parameter is eta:
 * the regenerated strand's control points V(r, theta, eta t_k) then lie on
 * those crossings (the report compares strands resampled by arc length, so
 * their differing parameterisation does not count).
 *
 * Cross sections. At control point i each strand s has an offset o(s, i)
 * in the frame (N, B). Eq. 4 says o(s, i) = r_s R_i(theta_s) D_i Rot(W_i)
 * u(theta_s) with D_i = diag(S_N, S_B), u(x) = (cos x, sin x): the twist
 * W turns every strand alike, S_N / S_B squeezes the section, and the
 * contour R_i (32 offsets from a radius) scales it per direction. The fit
 * alternates (a few rounds, then the section terms once more):
 *  - per control point, W_i by the weighted Procrustes rotation of the
 *    strands' directions u(theta_s) onto their offsets' directions, for
 *    each of a few ratios S_N/S_B = kappa (with S_N S_B = 1, the size being
 *    the contour's), keeping the kappa whose directions fit best (a small
 *    penalty on log kappa keeps round sections round), W unwrapped along t;
 *  - the contours by least squares on the strands' radial distances, smooth
 *    around theta and along t (a cyclic tridiagonal solve per control point);
 *  - per strand, theta_s minimising the angles between its predicted and
 *    observed directions, then r_s by least squares on the distances, and
 *    r scaled so that the outermost strand has r = 1 (the contour is the
 *    cluster's boundary).
 * A strand the fit places worse than the skeleton itself gets r = 0.
 *
 * Quick and full fits. Every cluster the tree passes through on its way
 * down is fitted quickly (one round, kappa = 1), enough to score the splits
 * made from it and as the handle an artist edits; the leaves, whose GCs
 * make the strands, are fitted again in full (the rounds above with the
 * kappa search), and then each strand's (r, theta, eta) is refined on its
 * own error: the placement above matches offsets at the control points,
 * the refinement the strand the model makes from them (coordinate steps,
 * each kept when it lowers the error).
 */
#include "fit.h"

#define NS HAIR_CONTOUR_SAMPLES
#define ROUNDS 3
/* the refinement's passes and first steps: theta, r (a factor), eta */
#define REFINE_PASSES 4
#define REFINE_THETA (HAIR__TWO_PI / 64)
#define REFINE_R 0.1f
#define REFINE_ETA 0.05f
#define REFINE_SHRINK 0.6f
#define THETA_CANDIDATES 32
#define KAPPAS 7
/* regularisation, relative to the data's own weight: contours smooth
 * around theta and along t, ratios of the scales near 1. Lighter than the
 * first choice (1e-2, 5e-2): a leaf of eight guide strands needs its
 * contour to follow each of them from one control point to the next, and
 * on the shared hair files the mean error fell on 12 of 13 (by 6% of
 * itself on average), the contours still smooth */
#define LAMBDA_THETA 3e-3f
#define LAMBDA_T 1e-2f
#define LAMBDA_KAPPA 0.05f
/* the root's weight among a strand's control points in the clustering's
 * distances (the scalp position weighted in) */
#define ROOT_WEIGHT 2.0f
/* the plane after a tip gets an observation when the tip lies this far
 * (in control intervals) past the last plane it crossed */
#define TIP_MIN 0.25f
/* a strand advances along the skeleton by at least this part of its arc
 * length (crossings.c's floor for strands that leave the skeleton) */
#define PROGRESS 0.7f

/* kappa = 3^(k/3 - 1), k = 0..6, and log(kappa)^2 */
static const float kappa_values[KAPPAS] = {0.33333333f, 0.48074986f, 0.69336127f, 1.0f, 1.44224957f, 2.08008382f, 3.0f};
static const float kappa_log2[KAPPAS] = {1.20694896f, 0.53642176f, 0.13410544f, 0.0f, 0.13410544f, 0.53642176f, 1.20694896f};

/* ---- small solves ------------------------------------------------------------ */

/* Cholesky factor of the n x n SPD A (double, row-major) in place; then
 * solves for rhs columns. Returns 0 if A is not positive definite. */
static int cholesky(double *A, uint32_t n)
{
    uint32_t i, j, k;
    for (j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (k = 0; k < j; k++) d -= A[j * n + k] * A[j * n + k];
        if (!(d > 0)) return 0;
        d = sqrt(d);
        A[j * n + j] = d;
        for (i = j + 1; i < n; i++) {
            double s = A[i * n + j];
            for (k = 0; k < j; k++) s -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = s / d;
        }
    }
    return 1;
}

static void cholesky_solve(const double *L, uint32_t n, double *x)
{
    uint32_t i, k;
    for (i = 0; i < n; i++) {
        double s = x[i];
        for (k = 0; k < i; k++) s -= L[i * n + k] * x[k];
        x[i] = s / L[i * n + i];
    }
    for (i = n; i-- > 0;) {
        double s = x[i];
        for (k = i + 1; k < n; k++) s -= L[k * n + i] * x[k];
        x[i] = s / L[i * n + i];
    }
}

/* The least-squares operator of a Catmull-Rom curve through K control
 * points with P0 given, sampled at count evenly spaced t: out holds (K-1) x
 * count weights so that P_k = sum_j out[(k-1) count + j] (y_j - w0_j P0). */
static void lsq_operator(uint32_t K, uint32_t count, float *out, float *w0)
{
    double AtA[(HAIR_MAX_CONTROL_POINTS - 1) * (HAIR_MAX_CONTROL_POINTS - 1)];
    float w[HAIR_MAX_CONTROL_POINTS];
    const uint32_t n = K - 1;
    uint32_t j, a, b;
    memset(AtA, 0, sizeof AtA);
    for (j = 0; j < count; j++) {
        hair__catmull_dense(K, (float)(K - 1) * (float)j / (float)(count - 1), 0, w, 0);
        w0[j] = w[0];
        for (a = 0; a < n; a++)
            for (b = 0; b < n; b++) AtA[a * n + b] += (double)w[a + 1] * w[b + 1];
    }
    for (a = 0; a < n; a++) AtA[a * n + a] += 1e-9;
    cholesky(AtA, n);
    for (j = 0; j < count; j++) {
        double x[HAIR_MAX_CONTROL_POINTS];
        hair__catmull_dense(K, (float)(K - 1) * (float)j / (float)(count - 1), 0, w, 0);
        for (a = 0; a < n; a++) x[a] = w[a + 1];
        cholesky_solve(AtA, n, x);
        for (a = 0; a < n; a++) out[a * count + j] = (float)x[a];
    }
}

void hair__fit_gc_setup(hair_fit_job *f)
{
    const uint32_t K = f->K;
    f->samples = FIT__SAMPLES * (K - 1) + 1;
    lsq_operator(K, f->samples, f->lsq, f->lsq_w0);
    /* the Catmull-Rom weights of the error estimate's samples: first
     * control point of the window, then its 4 weights */
    {
        uint32_t j, m;
        float w[HAIR_MAX_CONTROL_POINTS];
        for (j = 0; j < f->samples; j++) {
            float u = (float)(K - 1) * (float)j / (float)(f->samples - 1), *row = f->error_weights + 5 * j;
            uint32_t seg = (uint32_t)u, first;
            if (seg > K - 2) seg = K - 2;
            first = seg == 0 ? 0 : (seg - 1 > K - 4 ? K - 4 : seg - 1);
            hair__catmull_dense(K, u, 0, w, 0);
            row[0] = (float)first;
            for (m = 0; m < 4; m++) row[1 + m] = w[first + m];
        }
    }
}

/* P[1..K-1] from samples y (count of them, 3 floats each) and P[0]. */
static void apply_lsq(const float *op, const float *w0, uint32_t K, uint32_t count, const float *y, float P[][3])
{
    uint32_t k, j;
    int c;
    for (k = 1; k < K; k++) {
        double acc[3] = {0, 0, 0};
        const float *row = op + (size_t)(k - 1) * count;
        for (j = 0; j < count; j++)
            for (c = 0; c < 3; c++) acc[c] += (double)row[j] * (y[3 * j + c] - w0[j] * P[0][c]);
        for (c = 0; c < 3; c++) P[k][c] = (float)acc[c];
    }
}

void hair__fit_strand_features(const hair_fit_job *f, const float *y, float *out)
{
    memcpy(out, y, 3 * sizeof(float));
    apply_lsq(f->lsq, f->lsq_w0, f->K, f->samples, y, (float(*)[3])out);
    {
        int c;
        for (c = 0; c < 3; c++) out[c] *= ROOT_WEIGHT;
    }
}

/* ---- the skeleton's dense table: rows of point, unit tangent, normal ---- */

typedef struct table {
    uint32_t rows;
    float (*r)[9]; /* FIT__MAX_ROWS rows in the job's memory (f->rows) */
} table;

static void make_table(float P[][3], uint32_t K, const float normal0[3], table *t)
{
    uint32_t q;
    t->rows = FIT__ROWS * (K - 1) + 1;
    for (q = 0; q < t->rows; q++) {
        float d[3];
        hair__curve_eval(&P[0][0], K, (float)q / (float)(t->rows - 1), t->r[q], d);
        if (hair__normalize3(d) < 1e-12f) {
            const uint32_t i = q / FIT__ROWS < K - 1 ? q / FIT__ROWS : K - 2;
            int c;
            for (c = 0; c < 3; c++) d[c] = P[i + 1][c] - P[i][c];
            hair__normalize3(d);
        }
        memcpy(t->r[q] + 3, d, sizeof d);
    }
    hair__rmf_chain(&t->r[0][0], 9, t->rows, 3, 6, normal0);
}

/* Point and frame at parameter tau in [0,1], interpolated between rows. */
static void table_frame(const table *t, float tau, float X[3], float N[3], float B[3])
{
    float u = tau * (float)(t->rows - 1), a, T[3];
    uint32_t q;
    int c;
    if (!(u > 0)) u = 0;
    if (u > (float)(t->rows - 1)) u = (float)(t->rows - 1);
    q = (uint32_t)u;
    if (q > t->rows - 2) q = t->rows - 2;
    a = u - (float)q;
    for (c = 0; c < 3; c++) {
        X[c] = t->r[q][c] + a * (t->r[q + 1][c] - t->r[q][c]);
        T[c] = t->r[q][3 + c] + a * (t->r[q + 1][3 + c] - t->r[q][3 + c]);
        N[c] = t->r[q][6 + c] + a * (t->r[q + 1][6 + c] - t->r[q][6 + c]);
    }
    hair__normalize3(T);
    hair__perpendicular(T, N, N);
    hair__cross3(T, N, B);
}

/* ---- the strands' mean curve and the skeleton ----------------------------------- */

/* The direction a strand's samples end in (where it goes on). */
static void end_direction(const float *x, uint32_t J, float d[3])
{
    uint32_t j;
    for (j = J - 1; j > 0; j--) {
        int c;
        for (c = 0; c < 3; c++) d[c] = x[3 * j + c] - x[3 * (j - 1) + c];
        if (hair__normalize3(d) > 0) return;
    }
    d[0] = 0;
    d[1] = -1;
    d[2] = 0;
}

static void skeleton(hair_fit_job *f, const hair__fit_node *nd, float Lc, float P[][3])
{
    const uint32_t J = f->samples, K = f->K;
    float mean[FIT__MAX_SAMPLES * 3];
    double acc[FIT__MAX_SAMPLES * 3];
    uint32_t i, j;
    int c;
    memset(acc, 0, sizeof(double) * 3 * J);
    for (i = 0; i < nd->count; i++) {
        const uint32_t s = f->members[nd->first + i];
        const float *x = hair__fit_sampled(f, s), per = (float)(J - 1) / f->strands[s].length;
        float dir[3];
        end_direction(x, J, dir);
        for (j = 0; j < J; j++) {
            /* the point at arc length Lc j / (J - 1), between two samples,
             * or on straight past the tip */
            const float at = Lc * (float)j / (float)(J - 1) * per;
            uint32_t q = (uint32_t)at;
            if (q >= J - 1) {
                const float past = (at - (float)(J - 1)) / per;
                for (c = 0; c < 3; c++) acc[3 * j + c] += x[3 * (J - 1) + c] + past * dir[c];
            } else {
                const float a = at - (float)q;
                for (c = 0; c < 3; c++) acc[3 * j + c] += x[3 * q + c] + a * (x[3 * q + 3 + c] - x[3 * q + c]);
            }
        }
    }
    for (j = 0; j < 3 * J; j++) mean[j] = (float)(acc[j] / nd->count);
    apply_lsq(f->lsq, f->lsq_w0, K, J, mean, P);
}

/* Keeps consecutive control points apart (a GC needs them distinct). */
static void separate(float P[][3], uint32_t K, float minimum)
{
    uint32_t k;
    for (k = 1; k < K; k++) {
        float d[3];
        int c;
        for (c = 0; c < 3; c++) d[c] = P[k][c] - P[k - 1][c];
        if (hair__dot3(d, d) >= minimum * minimum) continue;
        if (k >= 2)
            for (c = 0; c < 3; c++) d[c] = P[k - 1][c] - P[k - 2][c];
        if (hair__normalize3(d) < 1e-12f) {
            d[0] = 0;
            d[1] = -1;
            d[2] = 0;
        }
        for (c = 0; c < 3; c++) P[k][c] = P[k - 1][c] + minimum * d[c];
    }
}

/* ---- crossings -------------------------------------------------------------------- */

/* tau of point x near row q (moved forward to the nearest row), on the
 * polyline of the rows. */
static float bind_tau(const table *t, const float x[3], uint32_t *q)
{
    float d = hair__dist2(t->r[*q], x), best = 3.4e38f, tau = 0;
    int32_t q0;
    while (*q + 1 < t->rows) {
        float e = hair__dist2(t->r[*q + 1], x);
        if (e > d) break;
        d = e;
        (*q)++;
    }
    for (q0 = (int32_t)*q - 1; q0 <= (int32_t)*q; q0++) {
        float e[3], l, p[3], dd, len2;
        int c;
        if (q0 < 0 || (uint32_t)q0 + 1 >= t->rows) continue;
        for (c = 0; c < 3; c++) e[c] = t->r[q0 + 1][c] - t->r[q0][c];
        len2 = hair__dot3(e, e);
        l = 0;
        if (len2 > 1e-30f) {
            float w[3];
            for (c = 0; c < 3; c++) w[c] = x[c] - t->r[q0][c];
            l = hair__dot3(w, e) / len2;
            l = l < 0 ? 0 : (l > 1 ? 1 : l);
        }
        for (c = 0; c < 3; c++) p[c] = t->r[q0][c] + l * e[c];
        dd = hair__dist2(p, x);
        if (dd < best) {
            best = dd;
            tau = ((float)q0 + l) / (float)(t->rows - 1);
        }
    }
    return tau;
}

/* The strand's offsets where it crosses the planes at the control points
 * (obs, valid) and its eta. */
static float crossings(const hair_fit_job *f, const table *t, const hair__fit_strand *st, const float *sampled, float lc, float *obs, unsigned char *valid)
{
    const uint32_t K = f->K, J = f->samples;
    uint32_t q = 0, j, i = 1;
    float prev[3], prev_tau = 0, x[3], tau = 0, eta;
    int c;
    memset(valid, 0, K - 1);
    memcpy(prev, sampled, sizeof prev);
    for (j = 0; j < J; j++) {
        memcpy(x, sampled + 3 * j, sizeof x);
        tau = j ? bind_tau(t, x, &q) : 0.0f;
        /* a strand leaving the skeleton's way crosses its planes slowly or
         * not at all: it advances at least PROGRESS of its arc length, its
         * point then off the plane by the part along the tangent */
        {
            const float floor_tau = PROGRESS * st->length * (float)j / ((float)(J - 1) * lc);
            if (tau < floor_tau) tau = floor_tau > 1 ? 1 : floor_tau;
        }
        if (tau < prev_tau) tau = prev_tau;
        /* planes passed between the previous point and this one */
        while (i < K && (float)i / (float)(K - 1) <= tau) {
            const float ti = (float)i / (float)(K - 1);
            const float *row = t->r[i * FIT__ROWS];
            float lf = tau > prev_tau ? (ti - prev_tau) / (tau - prev_tau) : 1.0f, p[3], d[3], B[3];
            for (c = 0; c < 3; c++) p[c] = prev[c] + lf * (x[c] - prev[c]);
            for (c = 0; c < 3; c++) d[c] = p[c] - row[c];
            hair__cross3(row + 3, row + 6, B);
            obs[2 * (i - 1)] = hair__dot3(d, row + 6);
            obs[2 * (i - 1) + 1] = hair__dot3(d, B);
            valid[i - 1] = 1;
            i++;
        }
        memcpy(prev, x, sizeof prev);
        prev_tau = tau;
    }
    eta = tau > 1e-3f ? tau : 1e-3f;
    if (eta > 1) eta = 1;
    /* the plane after the tip: the offset there that makes the interpolated
     * one at eta the tip's (when the tip is not too close to the last
     * plane it crossed, which would amplify it) */
    if (i < K) {
        const float e = eta * (float)(K - 1), af = e - (float)(i - 1);
        if (af >= TIP_MIN) {
            float X[3], N[3], B[3], d[3], ot[2], o0[2] = {0, 0};
            table_frame(t, eta, X, N, B);
            for (c = 0; c < 3; c++) d[c] = x[c] - X[c];
            ot[0] = hair__dot3(d, N);
            ot[1] = hair__dot3(d, B);
            if (i >= 2) {
                o0[0] = obs[2 * (i - 2)];
                o0[1] = obs[2 * (i - 2) + 1];
            }
            obs[2 * (i - 1)] = o0[0] + (ot[0] - o0[0]) / af;
            obs[2 * (i - 1) + 1] = o0[1] + (ot[1] - o0[1]) / af;
            valid[i - 1] = 1;
        }
    }
    return eta;
}

/* ---- the cross-section model ---------------------------------------------------------- */

typedef struct section {
    float W[HAIR_MAX_CONTROL_POINTS];
    float kap[HAIR_MAX_CONTROL_POINTS];
    float R[HAIR_MAX_CONTROL_POINTS][NS];
} section;

static float wrap_angle(float x)
{
    while (x > HAIR__PI) x -= HAIR__TWO_PI;
    while (x < -HAIR__PI) x += HAIR__TWO_PI;
    return x;
}

/* The direction angle of D Rot(W) u(theta) with D = diag(sqrt k, 1/sqrt k). */
static float predicted_angle(float theta, float W, float sk)
{
    float s, c;
    hair__sincos(theta + W, &s, &c);
    return hair_atan2f(s / sk, c * sk);
}

/* Solves the cyclic tridiagonal system a_j x_{j-1} + b_j x_j + c_j x_{j+1} = d_j
 * (indices mod n) by Sherman-Morrison on the Thomas algorithm. */
static void cyclic_tridiagonal(const float *a, const float *b, const float *c, const float *d, uint32_t n, float *x)
{
    double cp[NS], bb[NS], u[NS], y[NS], z[NS], gamma = -b[0], fact, m;
    uint32_t i;
    for (i = 0; i < n; i++) bb[i] = b[i];
    bb[0] -= gamma;
    bb[n - 1] -= (double)c[n - 1] * a[0] / gamma;
    /* Thomas for y (rhs d) and z (rhs u) */
    for (i = 0; i < n; i++) u[i] = 0;
    u[0] = gamma;
    u[n - 1] = c[n - 1];
    cp[0] = c[0] / bb[0];
    y[0] = d[0] / bb[0];
    z[0] = u[0] / bb[0];
    for (i = 1; i < n; i++) {
        m = bb[i] - a[i] * cp[i - 1];
        cp[i] = c[i] / m;
        y[i] = (d[i] - a[i] * y[i - 1]) / m;
        z[i] = (u[i] - a[i] * z[i - 1]) / m;
    }
    for (i = n - 1; i-- > 0;) {
        y[i] -= cp[i] * y[i + 1];
        z[i] -= cp[i] * z[i + 1];
    }
    fact = (y[0] + a[0] * y[n - 1] / gamma) / (1.0 + z[0] + a[0] * z[n - 1] / gamma);
    for (i = 0; i < n; i++) x[i] = (float)(y[i] - fact * z[i]);
}

/* The contour's sample interval of theta and its fraction. */
static uint32_t contour_cell(float theta, float *frac)
{
    float u = theta * (NS / HAIR__TWO_PI);
    uint32_t j = (uint32_t)u;
    if (!(u >= 0)) j = 0, u = 0;
    if (j >= NS) j = NS - 1;
    *frac = u - (float)j;
    if (*frac < 0) *frac = 0;
    if (*frac > 1) *frac = 1;
    return j;
}

static float contour_at(const float *R, float theta)
{
    float fr;
    uint32_t j = contour_cell(theta, &fr);
    return R[j] + fr * (R[(j + 1) % NS] - R[j]);
}

/* Offsets (in N, B) of strand (r, theta) at control point i of the section. */
static void section_offset(const section *sc, uint32_t i, float r, float theta, float out[2])
{
    const float sk = sqrtf(sc->kap[i]);
    float s, c, rr = r * contour_at(sc->R[i], theta);
    hair__sincos(theta + sc->W[i], &s, &c);
    out[0] = rr * sk * c;
    out[1] = rr / sk * s;
}

/* W_i by the weighted Procrustes rotation of the strands' directions onto
 * their offsets', seen through D = diag(sqrt kappa, 1/sqrt kappa). */
static float procrustes(const hair_fit_job *f, const hair__fit_node *nd, const float *theta, uint32_t i, float kappa)
{
    const uint32_t K = f->K, m = nd->count;
    const float sk = sqrtf(kappa);
    double dot = 0, cr = 0;
    uint32_t s;
    for (s = 0; s < m; s++) {
        const size_t at = (size_t)s * (K - 1) + i - 1;
        const float *o = f->obs + 2 * at;
        float dx, dy, mm, w, ux, uy;
        if (!f->obs_valid[at]) continue;
        w = o[0] * o[0] + o[1] * o[1];
        dx = o[0] / sk;
        dy = o[1] * sk;
        mm = sqrtf(dx * dx + dy * dy);
        if (!(mm > 0)) continue;
        hair__sincos(theta[s], &uy, &ux);
        dot += w * (ux * dx + uy * dy) / mm;
        cr += w * (ux * dy - uy * dx) / mm;
    }
    return hair_atan2f((float)cr, (float)dot);
}

/* W_i, and with search kappa_i too (the ratio whose directions fit best,
 * log kappa penalised), from the strands' angles. */
static void fit_twist(hair_fit_job *f, const hair__fit_node *nd, const float *theta, uint32_t i, section *sc, int have_prev, float prev_W, int search)
{
    const uint32_t K = f->K, m = nd->count;
    float best_e = 3.4e38f, best_W = 0, best_k = sc->kap[i];
    uint32_t kk, s;
    if (!search) {
        best_W = procrustes(f, nd, theta, i, sc->kap[i]);
    } else {
        for (kk = 0; kk < KAPPAS; kk++) {
            const float sk = sqrtf(kappa_values[kk]), W = procrustes(f, nd, theta, i, kappa_values[kk]);
            double e = 0, wsum = 0;
            for (s = 0; s < m; s++) {
                const size_t at = (size_t)s * (K - 1) + i - 1;
                const float *o = f->obs + 2 * at;
                float w, d;
                if (!f->obs_valid[at]) continue;
                w = o[0] * o[0] + o[1] * o[1];
                d = wrap_angle(predicted_angle(theta[s], W, sk) - f->obs_phi[at]);
                e += w * d * d;
                wsum += w;
            }
            e += LAMBDA_KAPPA * wsum * kappa_log2[kk];
            if (e < best_e) {
                best_e = (float)e;
                best_W = W;
                best_k = kappa_values[kk];
            }
        }
    }
    if (have_prev) best_W = prev_W + wrap_angle(best_W - prev_W);
    sc->W[i] = best_W;
    sc->kap[i] = best_k;
}

/* The data's weight at a typical control point (the mean over those
 * reached of the sum of the strands' weights there). */
static float weight_typical(const hair_fit_job *f, const hair__fit_node *nd, const float *theta, const float *r, const section *sc)
{
    const uint32_t K = f->K, m = nd->count;
    double acc = 0;
    uint32_t i, s, used = 0;
    for (i = 1; i < K; i++) {
        const float sk = sqrtf(sc->kap[i]);
        double w = 0;
        for (s = 0; s < m; s++) {
            float sn, cs;
            if (!f->obs_valid[(size_t)s * (K - 1) + i - 1]) continue;
            hair__sincos(theta[s] + sc->W[i], &sn, &cs);
            w += r[s] * r[s] * (sk * sk * cs * cs + sn * sn / (sk * sk));
        }
        if (w > 0) acc += w, used++;
    }
    return used ? (float)(acc / used) : 1.0f;
}

/* The contours: least squares on the strands' radial distances, smooth
 * around theta (first differences) and along t (toward the neighbours). */
static void fit_contours(hair_fit_job *f, const hair__fit_node *nd, const float *theta, const float *r, section *sc, float typical)
{
    const uint32_t K = f->K, m = nd->count;
    uint32_t i, s, j, sweep;
    for (sweep = 0; sweep < 2; sweep++)
        for (i = 1; i < K; i++) {
            float a[NS], b[NS], c[NS], d[NS], x[NS], lt, lk, wsum = 0;
            const float sk = sqrtf(sc->kap[i]);
            uint32_t n_obs = 0, nb = 0;
            for (j = 0; j < NS; j++) a[j] = b[j] = c[j] = d[j] = 0;
            for (s = 0; s < m; s++) {
                const float *o = f->obs + 2 * ((size_t)s * (K - 1) + i - 1);
                float sn, cs, mv[2], mv2, rho, w, t, fr;
                uint32_t j0, j1;
                if (!f->obs_valid[(size_t)s * (K - 1) + i - 1]) continue;
                hair__sincos(theta[s] + sc->W[i], &sn, &cs);
                mv[0] = sk * cs;
                mv[1] = sn / sk;
                mv2 = mv[0] * mv[0] + mv[1] * mv[1];
                rho = (o[0] * mv[0] + o[1] * mv[1]) / mv2;
                if (rho < 0) rho = 0;
                w = r[s] * r[s] * mv2;
                t = rho / r[s];
                j0 = contour_cell(theta[s], &fr);
                j1 = (j0 + 1) % NS;
                b[j0] += w * (1 - fr) * (1 - fr);
                b[j1] += w * fr * fr;
                /* the coupling of j0 and j1: j1 is j0's right neighbour */
                c[j0] += w * fr * (1 - fr);
                a[j1] += w * fr * (1 - fr);
                d[j0] += w * (1 - fr) * t;
                d[j1] += w * fr * t;
                wsum += w;
                n_obs++;
            }
            /* the regularisers weigh as a fraction of the data's own weight
             * (or, where no strand reaches, of a typical control point's) */
            if (!(wsum > 0)) wsum = typical;
            lt = LAMBDA_THETA * wsum;
            lk = LAMBDA_T * wsum;
            for (j = 0; j < NS; j++) {
                b[j] += 2 * lt;
                c[j] -= lt;
                a[j] -= lt;
            }
            if (i > 1) nb++;
            if (i + 1 < K) nb++;
            for (j = 0; j < NS; j++) {
                b[j] += lk * (float)nb;
                if (i > 1) d[j] += lk * sc->R[i - 1][j];
                if (i + 1 < K) d[j] += lk * sc->R[i + 1][j];
                if (!nb) {
                    b[j] += 1e-6f * wsum;
                    d[j] += 1e-6f * wsum * sc->R[i][j];
                }
            }
            cyclic_tridiagonal(a, b, c, d, NS, x);
            for (j = 0; j < NS; j++) sc->R[i][j] = x[j];
            (void)n_obs;
        }
}

/* theta_s by the angles of its offsets, then r_s by their lengths. */
static void fit_strand_place(hair_fit_job *f, uint32_t s, const section *sc, const float pred[][THETA_CANDIDATES], float *theta, float *r)
{
    const uint32_t K = f->K;
    const float *o = f->obs + 2 * ((size_t)s * (K - 1));
    const unsigned char *v = f->obs_valid + (size_t)s * (K - 1);
    float phi[HAIR_MAX_CONTROL_POINTS], w[HAIR_MAX_CONTROL_POINTS], best = 3.4e38f, e[3], th;
    uint32_t i, k, bk = 0, any = 0;
    double num = 0, den = 0;
    for (i = 1; i < K; i++)
        if (v[i - 1]) {
            phi[i] = f->obs_phi[(size_t)s * (K - 1) + i - 1];
            w[i] = o[2 * (i - 1)] * o[2 * (i - 1)] + o[2 * (i - 1) + 1] * o[2 * (i - 1) + 1];
            any++;
        }
    if (!any) return;
    for (k = 0; k < THETA_CANDIDATES; k++) {
        float acc = 0;
        for (i = 1; i < K; i++)
            if (v[i - 1]) {
                float d = wrap_angle(pred[i][k] - phi[i]);
                acc += w[i] * d * d;
            }
        if (acc < best) {
            best = acc;
            bk = k;
        }
    }
    /* refine between the neighbouring candidates (a parabola through three) */
    {
        const float step = HAIR__TWO_PI / THETA_CANDIDATES;
        int32_t q;
        for (q = -1; q <= 1; q++) {
            float t0 = (float)bk * step + (float)q * step, acc = 0;
            for (i = 1; i < K; i++)
                if (v[i - 1]) {
                    float d = wrap_angle(predicted_angle(t0, sc->W[i], sqrtf(sc->kap[i])) - phi[i]);
                    acc += w[i] * d * d;
                }
            e[q + 1] = acc;
        }
        th = (float)bk * step;
        {
            float den2 = e[0] - 2 * e[1] + e[2];
            if (den2 > 0) {
                float off = 0.5f * (e[0] - e[2]) / den2;
                if (off > 1) off = 1;
                if (off < -1) off = -1;
                th += off * step;
            }
        }
    }
    theta[s] = hair__angle_2pi(th);
    for (i = 1; i < K; i++)
        if (v[i - 1]) {
            float u[2];
            section_offset(sc, i, 1.0f, theta[s], u);
            num += (double)o[2 * (i - 1)] * u[0] + (double)o[2 * (i - 1) + 1] * u[1];
            den += (double)u[0] * u[0] + (double)u[1] * u[1];
        }
    r[s] = den > 0 ? (float)(num / den) : 0.0f;
    if (r[s] < 0) r[s] = 0;
}

/* ---- regeneration and its error (the decisions' estimate) ----------------------------- */

/* What a strand's control points take from the GC at eta t_k whatever its
 * (r, theta): the skeleton's point and frame, the control interval and the
 * scales and twist there (the refinement steps theta and r twice as often
 * as eta, and these are most of the work). */
typedef struct strand_frames {
    float X[HAIR_MAX_CONTROL_POINTS][3], N[HAIR_MAX_CONTROL_POINTS][3], B[HAIR_MAX_CONTROL_POINTS][3];
    float a[HAIR_MAX_CONTROL_POINTS], sn[HAIR_MAX_CONTROL_POINTS], sb[HAIR_MAX_CONTROL_POINTS], W[HAIR_MAX_CONTROL_POINTS];
    uint32_t i[HAIR_MAX_CONTROL_POINTS];
} strand_frames;

static void strand_frames_at(const hair_fit_job *f, const table *t, const section *sc, float eta, strand_frames *fr)
{
    const uint32_t K = f->K;
    uint32_t k;
    for (k = 1; k < K; k++) {
        float tau = eta * (float)k / (float)(K - 1), u = tau * (float)(K - 1), a;
        uint32_t i = (uint32_t)u;
        if (i > K - 2) i = K - 2;
        a = u - (float)i;
        table_frame(t, tau, fr->X[k], fr->N[k], fr->B[k]);
        /* scale and twist linear in t (§4.1), as the strands' tables */
        fr->i[k] = i;
        fr->a[k] = a;
        fr->sn[k] = sqrtf(sc->kap[i]) + a * (sqrtf(sc->kap[i + 1]) - sqrtf(sc->kap[i]));
        fr->sb[k] = 1 / sqrtf(sc->kap[i]) + a * (1 / sqrtf(sc->kap[i + 1]) - 1 / sqrtf(sc->kap[i]));
        fr->W[k] = sc->W[i] + a * (sc->W[i + 1] - sc->W[i]);
    }
}

/* Control points of strand (r, theta) in the GC at the frames of its eta:
 * eq. 4 at eta t_k, the root given (eq. 5). */
static void strand_controls(const hair_fit_job *f, const strand_frames *fr, const section *sc, const float root[3], float r, float theta, float P[][3])
{
    const uint32_t K = f->K;
    uint32_t k;
    memcpy(P[0], root, 3 * sizeof(float));
    for (k = 1; k < K; k++) {
        const uint32_t i = fr->i[k];
        /* the contour linear in t too */
        float R0 = r * contour_at(sc->R[i], theta), R1 = r * contour_at(sc->R[i + 1], theta), rr = R0 + fr->a[k] * (R1 - R0), s_, c_, o0[2];
        int c;
        hair__sincos(theta + fr->W[k], &s_, &c_);
        o0[0] = rr * fr->sn[k] * c_;
        o0[1] = rr * fr->sb[k] * s_;
        for (c = 0; c < 3; c++) P[k][c] = fr->X[k][c] + o0[0] * fr->N[k][c] + o0[1] * fr->B[k][c];
    }
}

/* Mean distance between the strand (its samples x, evenly spaced by arc
 * length) and its regeneration from control points P sampled at the same
 * count of evenly spaced parameters and resampled by arc length. */
static float strand_error(const hair_fit_job *f, const float *x, const float P[][3])
{
    const uint32_t E = f->samples;
    float curve[FIT__MAX_SAMPLES * 3], len = 0, sum = 0, at = 0;
    hair__fit_line g;
    uint32_t j, seg = 0;
    int c;
    for (j = 0; j < E; j++) {
        const float *w = f->error_weights + 5 * j;
        const float(*p)[3] = P + (uint32_t)w[0];
        for (c = 0; c < 3; c++) curve[3 * j + c] = (w[1] * p[0][c] + w[2] * p[1][c]) + (w[3] * p[2][c] + w[4] * p[3][c]);
    }
    for (j = 0; j + 1 < E; j++) len += sqrtf(hair__dist2(curve + 3 * j, curve + 3 * j + 3));
    g.p = curve;
    g.n = E;
    for (j = 0; j < E; j++) {
        float y[3];
        hair__fit_walk(&g, len * (float)j / (float)(E - 1), &seg, &at, y);
        sum += sqrtf(hair__dist2(x + 3 * j, y));
    }
    return sum / (float)E;
}


/* Refines strand (r, theta, eta), whose error is e and whose frames at
 * eta are fr, on its own error: returns the error reached (fr is left at
 * the eta reached). */
static float refine_strand(const hair_fit_job *f, const table *t, const section *sc, const float *x, const float root[3], float e, float *r, float *theta,
                           float *eta, strand_frames *fr)
{
    float step[3] = {REFINE_THETA, REFINE_R, REFINE_ETA};
    uint32_t pass, par;
    strand_frames moved;
    for (pass = 0; pass < REFINE_PASSES; pass++) {
        for (par = 0; par < 3; par++) {
            int dir;
            for (dir = -1; dir <= 1; dir += 2) {
                float P[HAIR_MAX_CONTROL_POINTS][3], th = *theta, rr = *r, et = *eta, e2;
                if (par == 0) th = hair__angle_2pi(th + (float)dir * step[0]);
                else if (par == 1) rr = rr > 0 ? rr * (1 + (float)dir * step[1]) : (dir > 0 ? step[1] : 0);
                else et = et + (float)dir * step[2] > 1 ? 1 : (et + (float)dir * step[2] < 1e-3f ? 1e-3f : et + (float)dir * step[2]);
                if (par == 2) strand_frames_at(f, t, sc, et, &moved);
                strand_controls(f, par == 2 ? &moved : fr, sc, root, rr, th, (float(*)[3])P);
                e2 = strand_error(f, x, (const float(*)[3])P);
                if (e2 < e) {
                    e = e2;
                    *theta = th;
                    *r = rr;
                    *eta = et;
                    if (par == 2) *fr = moved;
                    break;
                }
            }
        }
        for (par = 0; par < 3; par++) step[par] *= REFINE_SHRINK;
    }
    return e;
}

/* ---- the fit ------------------------------------------------------------------------------ */

static void frame_normal(const hair_fit_job *f, const hair__fit_node *nd, float P[][3], float normal0[3])
{
    float T[3], q[3], du[3], dv[3];
    hair__curve_eval(&P[0][0], f->K, 0, q, T);
    hair__normalize3(T);
    if (nd->parent != FIT__NONE) {
        /* the parent's N(0), so the children's theta agree with it */
        const hair_gc *pg = &f->nodes[nd->parent].gc;
        float PT[3], pq[3];
        hair__curve_eval(&pg->points[0][0], f->K, 0, pq, PT);
        hair__normalize3(PT);
        hair__perpendicular(PT, pg->normal0, q);
    } else {
        /* theta = 0 along the scalp's u, as appendix A */
        hair__patch_eval(f->scalp, f->grid, f->grid, nd->contour.center[0], nd->contour.center[1], q, du, dv);
        memcpy(q, du, sizeof q);
    }
    hair__perpendicular(T, q, normal0);
}

void hair__fit_gc_fit(hair_fit_job *f, uint32_t node, int full)
{
    hair__fit_node *nd = &f->nodes[node];
    const uint32_t K = f->K, m = nd->count;
    float P[HAIR_MAX_CONTROL_POINTS][3], normal0[3], Lc = 0, rho[HAIR_MAX_CONTROL_POINTS], typical, rmax = 0;
    float *theta = f->rho, *r = f->rho + m;
    table t;
    section sc;
    uint32_t s, i, j, pass, round;
    const uint32_t rounds = full ? ROUNDS : 1;
    int c;
    t.r = (float(*)[9])f->rows;
    for (s = 0; s < m; s++) {
        const hair__fit_strand *st = &f->strands[f->members[nd->first + s]];
        if (st->length > Lc) Lc = st->length;
    }
    hair__patch_eval(f->scalp, f->grid, f->grid, nd->contour.center[0], nd->contour.center[1], P[0], 0, 0);
    skeleton(f, nd, Lc, P);
    separate(P, K, 1e-3f * Lc);
    frame_normal(f, nd, P, normal0);
    for (pass = 0; pass < 2; pass++) {
        make_table(P, K, normal0, &t);
        for (s = 0; s < m; s++) {
            hair__fit_strand *st = &f->strands[f->members[nd->first + s]];
            st->eta = crossings(f, &t, st, hair__fit_sampled(f, f->members[nd->first + s]), Lc, f->obs + 2 * (size_t)s * (K - 1), f->obs_valid + (size_t)s * (K - 1));
        }
        if (pass) break;
        /* the skeleton through the strands' mean crossing at each control
         * point that at least half of them reach */
        for (i = 1; i < K; i++) {
            double a = 0, b = 0;
            uint32_t n = 0;
            const float *row = t.r[i * FIT__ROWS];
            float B[3];
            for (s = 0; s < m; s++)
                if (f->obs_valid[(size_t)s * (K - 1) + i - 1]) {
                    a += f->obs[2 * ((size_t)s * (K - 1) + i - 1)];
                    b += f->obs[2 * ((size_t)s * (K - 1) + i - 1) + 1];
                    n++;
                }
            if (n < m || !n) continue; /* where some have ended, the set of strands changes: no jump */
            hair__cross3(row + 3, row + 6, B);
            for (c = 0; c < 3; c++) P[i][c] = row[c] + (float)(a / n) * row[6 + c] + (float)(b / n) * B[c];
        }
        separate(P, K, 1e-3f * Lc);
        frame_normal(f, nd, P, normal0);
    }

    /* the observed directions, once */
    for (s = 0; s < m; s++)
        for (i = 1; i < K; i++) {
            const size_t at = (size_t)s * (K - 1) + i - 1;
            if (f->obs_valid[at]) f->obs_phi[at] = hair_atan2f(f->obs[2 * at + 1], f->obs[2 * at]);
        }
    /* initial placement: each strand's mean direction, r = 1 */
    for (i = 1; i < K; i++) {
        double acc = 0;
        uint32_t n = 0;
        for (s = 0; s < m; s++)
            if (f->obs_valid[(size_t)s * (K - 1) + i - 1]) {
                const float *o = f->obs + 2 * ((size_t)s * (K - 1) + i - 1);
                acc += (double)o[0] * o[0] + (double)o[1] * o[1];
                n++;
            }
        rho[i] = n ? (float)sqrt(acc / n) : 0;
    }
    {
        double acc = 0;
        uint32_t n = 0;
        for (i = 1; i < K; i++)
            if (rho[i] > 0) acc += rho[i], n++;
        typical = n ? (float)(acc / n) : 0;
    }
    if (!(typical > 0)) typical = 1e-3f * Lc;
    for (s = 0; s < m; s++) {
        float px = 0, py = 0;
        for (i = 1; i < K; i++)
            if (f->obs_valid[(size_t)s * (K - 1) + i - 1] && rho[i] > 0) {
                px += f->obs[2 * ((size_t)s * (K - 1) + i - 1)] / rho[i];
                py += f->obs[2 * ((size_t)s * (K - 1) + i - 1) + 1] / rho[i];
            }
        theta[s] = hair__angle_2pi(hair_atan2f(py, px));
        r[s] = 1;
    }
    for (i = 0; i < K; i++) {
        sc.W[i] = 0;
        sc.kap[i] = 1;
        for (j = 0; j < NS; j++) sc.R[i][j] = typical;
    }

    for (round = 0;; round++) {
        float pred[HAIR_MAX_CONTROL_POINTS][THETA_CANDIDATES];
        int have = 0;
        float prevW = 0;
        uint32_t have_at[HAIR_MAX_CONTROL_POINTS];
        for (i = 1; i < K; i++) {
            uint32_t n = 0;
            for (s = 0; s < m && !n; s++) n += f->obs_valid[(size_t)s * (K - 1) + i - 1];
            have_at[i] = n;
            if (!n) continue;
            /* the ratio of the scales is searched in the first and the last
             * round, the twist follows the strands in every round */
            fit_twist(f, nd, theta, i, &sc, have, prevW, full && (round == 0 || round == rounds));
            prevW = sc.W[i];
            have = 1;
        }
        /* control points no strand reaches take their nearest neighbour's */
        for (i = 1; i < K; i++)
            if (!have_at[i]) {
                uint32_t best = i, d;
                for (d = 1; d < K && best == i; d++) {
                    if (i >= d + 1 && have_at[i - d]) best = i - d;
                    else if (i + d < K && have_at[i + d]) best = i + d;
                }
                sc.W[i] = sc.W[best];
                sc.kap[i] = sc.kap[best];
            }
        fit_contours(f, nd, theta, r, &sc, weight_typical(f, nd, theta, r, &sc));
        for (i = 1; i < K; i++)
            for (j = 0; j < NS; j++)
                if (!(sc.R[i][j] > 1e-4f * typical)) sc.R[i][j] = 1e-4f * typical;
        if (round == rounds) break;
        for (i = 1; i < K; i++)
            for (j = 0; j < THETA_CANDIDATES; j++)
                pred[i][j] = predicted_angle((float)j * (HAIR__TWO_PI / THETA_CANDIDATES), sc.W[i], sqrtf(sc.kap[i]));
        for (s = 0; s < m; s++) fit_strand_place(f, s, &sc, (const float(*)[THETA_CANDIDATES])pred, theta, r);
        rmax = 0;
        for (s = 0; s < m; s++)
            if (r[s] > rmax) rmax = r[s];
        if (rmax > 0) {
            for (s = 0; s < m; s++) {
                r[s] /= rmax;
                if (r[s] < 0.02f) r[s] = 0.02f;
            }
            for (i = 1; i < K; i++)
                for (j = 0; j < NS; j++) sc.R[i][j] *= rmax;
        }
    }
    /* control point 0 is the root on the scalp (eq. 5): its section only
     * shapes the first interval, as the first control point's */
    sc.W[0] = sc.W[1];
    sc.kap[0] = sc.kap[1];
    memcpy(sc.R[0], sc.R[1], sizeof sc.R[0]);

    /* each strand: its error, or the skeleton's if that is better */
    nd->err_sum = 0;
    nd->err_max = 0;
    rmax = 0;
    for (s = 0; s < m; s++) {
        hair__fit_strand *st = &f->strands[f->members[nd->first + s]];
        const float *x = hair__fit_sampled(f, f->members[nd->first + s]);
        float Pc[HAIR_MAX_CONTROL_POINTS][3], e, e0;
        strand_frames fr;
        strand_frames_at(f, &t, &sc, st->eta, &fr);
        strand_controls(f, &fr, &sc, st->scalp, r[s], theta[s], Pc);
        e = strand_error(f, x, (const float(*)[3])Pc);
        strand_controls(f, &fr, &sc, st->scalp, 0, theta[s], Pc);
        e0 = strand_error(f, x, (const float(*)[3])Pc);
        if (e0 < e) {
            e = e0;
            r[s] = 0;
        }
        if (full) e = refine_strand(f, &t, &sc, x, st->scalp, e, &r[s], &theta[s], &st->eta, &fr);
        st->r = r[s];
        st->theta = theta[s];
        st->err = e;
        st->node = node;
        if (r[s] > rmax) rmax = r[s];
        nd->err_sum += e;
        if (e > nd->err_max) nd->err_max = e;
    }
    if (rmax > 0 && rmax < 1) {
        /* the outermost strand on the contour */
        for (s = 0; s < m; s++) f->strands[f->members[nd->first + s]].r /= rmax;
        for (i = 0; i < K; i++)
            for (j = 0; j < NS; j++) sc.R[i][j] *= rmax;
    }

    /* the GC */
    {
        hair_gc *g = &nd->gc;
        hair_gc_init(g);
        g->control_points = K;
        for (i = 0; i < K; i++) {
            double mean = 0;
            float top = 0;
            memcpy(g->points[i], P[i], sizeof P[i]);
            for (j = 0; j < NS; j++)
                if (sc.R[i][j] > top) top = sc.R[i][j];
            /* no sample below a thousandth of the largest: R > 0 after the
             * split into radius and offsets */
            for (j = 0; j < NS; j++) {
                if (sc.R[i][j] < 1e-3f * top) sc.R[i][j] = 1e-3f * top;
                mean += sc.R[i][j];
            }
            g->radius[i] = (float)(mean / NS);
            for (j = 0; j < NS; j++) {
                g->offsets[i][j] = sc.R[i][j] - g->radius[i];
                if (!(g->radius[i] + g->offsets[i][j] > 0)) g->offsets[i][j] = -0.999f * g->radius[i];
            }
            g->scale_n[i] = sqrtf(sc.kap[i]);
            g->scale_b[i] = 1 / g->scale_n[i];
            g->twist[i] = sc.W[i];
        }
        memcpy(g->normal0, normal0, sizeof normal0);
    }
}

