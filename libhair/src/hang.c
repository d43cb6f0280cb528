/*
 * Skeletons that hang (paper §4.2, §5.4, §7): the head a skeleton keeps
 * clear of, and a skeleton laid from its root along the head and down
 * under gravity. Appendix A makes a new root cluster's skeleton a straight
 * line along the scalp's normal; hair does not stand like that, so a new
 * root (tree.c) and every style of the gallery (gallery.c) start from this
 * hang instead: the shape a comb and gravity give, which the artist then
 * edits.
 *
 * The head is the mesh itself through its signed distances when a closest
 * point transform is attached (hair_collision_set, §5.4); on the default
 * scalp, the built-in head's own implicit surface; else the sphere fitted
 * to the scalp by least squares (the cranium the scalp was wrapped over,
 * §4.2), grown by the scalp's largest departure from it.
 */
#include "hang.h"
#include "curve.h"
#include "geom.h"
#include "scalp.h"
#include "trig.h"
#include "vec.h"

#define HAIR__FIT_SAMPLES 9  /* per side of the scalp grid the sphere is fitted to */
#define HAIR__HANG_STEP 0.25f /* cm per integration step */
#define HAIR__HANG_MAX_STEPS 2048u
#define HAIR__HEAD_MARGIN 0.03f /* of the radius, added to the sphere fitted to the scalp */

/* Solves the 4 x 4 system a x = b by Gaussian elimination with partial
 * pivoting (a and b are overwritten). Returns 0 when it is singular. */
static int solve4(double a[4][4], double b[4], double x[4])
{
    int i, j, k;
    for (i = 0; i < 4; i++) {
        int p = i;
        double big = a[i][i] < 0 ? -a[i][i] : a[i][i];
        for (j = i + 1; j < 4; j++) {
            double v = a[j][i] < 0 ? -a[j][i] : a[j][i];
            if (v > big) big = v, p = j;
        }
        if (!(big > 1e-12)) return 0;
        if (p != i) {
            double t;
            for (k = 0; k < 4; k++) t = a[i][k], a[i][k] = a[p][k], a[p][k] = t;
            t = b[i], b[i] = b[p], b[p] = t;
        }
        for (j = i + 1; j < 4; j++) {
            double f = a[j][i] / a[i][i];
            for (k = i; k < 4; k++) a[j][k] -= f * a[i][k];
            b[j] -= f * b[i];
        }
    }
    for (i = 3; i >= 0; i--) {
        double s = b[i];
        for (k = i + 1; k < 4; k++) s -= a[i][k] * x[k];
        x[i] = s / a[i][i];
    }
    return 1;
}

void hair__head_of(const hair_ctx *ctx, hair__head *h)
{
    const uint32_t n = HAIR__FIT_SAMPLES;
    double m[4][4] = {{0}}, rhs[4] = {0}, x[4], mean[3] = {0, 0, 0};
    float nsum[3] = {0, 0, 0};
    uint32_t i, j;
    int c, k;
    h->cpt = ctx->collision_flags ? ctx->collider : NULL;
    h->builtin = hair__scalp_is_default(ctx);
    /* the centroid first, so the normal equations are well scaled */
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            float p[3], du[3], dv[3], nn[3];
            hair__scalp_eval(ctx, (float)i / (float)(n - 1), (float)j / (float)(n - 1), p, du, dv);
            hair__cross3(du, dv, nn);
            hair__normalize3(nn);
            for (c = 0; c < 3; c++) {
                mean[c] += p[c];
                nsum[c] += nn[c];
            }
        }
    for (c = 0; c < 3; c++) mean[c] /= (double)(n * n);
    /* |q|^2 = 2 c.q + (r^2 - |c|^2) for q = p - mean: linear in (c, k) */
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            float p[3];
            double row[4], q2;
            hair__scalp_eval(ctx, (float)i / (float)(n - 1), (float)j / (float)(n - 1), p, 0, 0);
            for (c = 0; c < 3; c++) row[c] = 2.0 * ((double)p[c] - mean[c]);
            row[3] = 1.0;
            q2 = 0.25 * (row[0] * row[0] + row[1] * row[1] + row[2] * row[2]);
            for (k = 0; k < 4; k++) {
                for (c = 0; c < 4; c++) m[k][c] += row[k] * row[c];
                rhs[k] += row[k] * q2;
            }
        }
    if (solve4(m, rhs, x)) {
        double r2 = x[3] + x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
        if (r2 > 1.0 && r2 < 1e6) {
            float out = 0;
            for (c = 0; c < 3; c++) h->center[c] = (float)(mean[c] + x[c]);
            h->radius = sqrtf((float)r2);
            /* no bump of the scalp inside the sphere, and a little more: the
             * scalp lies on the head only at its control points */
            for (j = 0; j < n; j++)
                for (i = 0; i < n; i++) {
                    float p[3];
                    hair__scalp_eval(ctx, (float)i / (float)(n - 1), (float)j / (float)(n - 1), p, 0, 0);
                    p[0] -= h->center[0];
                    p[1] -= h->center[1];
                    p[2] -= h->center[2];
                    if (sqrtf(hair__dot3(p, p)) - h->radius > out) out = sqrtf(hair__dot3(p, p)) - h->radius;
                }
            h->radius += out + HAIR__HEAD_MARGIN * h->radius;
            return;
        }
    }
    /* flat or nearly: a 9 cm head under the scalp's middle */
    hair__normalize3(nsum);
    h->radius = 9.0f;
    for (c = 0; c < 3; c++) h->center[c] = (float)mean[c] - h->radius * nsum[c];
}

float hair__head_distance(const hair__head *h, const float p[3], float normal[3])
{
    float q[3], len;
    if (h->cpt) {
        float d, g[3];
        hair_cpt_query(h->cpt, p, &d, g);
        if (d < HAIR_CPT_FAR && hair__normalize3(g) > 1e-6f) {
            if (normal) memcpy(normal, g, sizeof g);
            return d;
        }
        /* outside the grid, or where the gradient vanishes: the sphere says */
    }
    if (h->builtin) {
        /* the gradient by central differences, 1 mm apart */
        float e[3], g[3], d = hair__default_head_sdf(p);
        int c;
        for (c = 0; c < 3; c++) {
            float a, b;
            memcpy(e, p, sizeof e);
            e[c] = p[c] + 0.05f;
            a = hair__default_head_sdf(e);
            e[c] = p[c] - 0.05f;
            b = hair__default_head_sdf(e);
            g[c] = a - b;
        }
        if (hair__normalize3(g) > 0) {
            if (normal) memcpy(normal, g, sizeof g);
            return d;
        }
    }
    q[0] = p[0] - h->center[0];
    q[1] = p[1] - h->center[1];
    q[2] = p[2] - h->center[2];
    len = hair__normalize3(q);
    if (!(len > 0)) q[1] = 1.0f;
    if (normal) memcpy(normal, q, sizeof q);
    return len - h->radius;
}

void hair__head_keep_out(const hair__head *h, float p[3], float clearance)
{
    int it;
    /* the distances of a transform are exact only near the surface: a few
     * steps, each along the normal there */
    for (it = 0; it < 4; it++) {
        float n[3], d = hair__head_distance(h, p, n);
        int c;
        if (d >= clearance - 1e-4f) return;
        for (c = 0; c < 3; c++) p[c] += (clearance - d) * n[c];
        if (!h->cpt && !h->builtin) return;
    }
}

/* Hair that frames the face: in front of the face (ahead of the head's
 * centre by a fifth of its radius, from the brow, a third of a radius above
 * the centre, down), p is held `half` radii to the side of the middle and
 * its direction loses its part toward the middle. */
static void frame_face(const hair__head *h, float half, float p[3], float d[3])
{
    const float x = p[0] - h->center[0], R = h->radius, side = x < 0 ? -1.0f : 1.0f;
    if (p[2] - h->center[2] < 0.2f * R || p[1] - h->center[1] > 0.35f * R || side * x >= half * R) return;
    p[0] = h->center[0] + side * half * R;
    if (side * d[0] < 0) {
        d[0] = 0;
        hair__normalize3(d);
    }
}

/* One integration step of the hang from p in direction d (both updated):
 * the direction turns toward gravity, and where the step would come closer
 * to the head than `clearance` (reached over the first 2 cm from the
 * root's own distance `root`, so the root does not kink) it is held off
 * and its direction loses its part into the head: the hair slides along
 * the head where gravity presses it on, and leaves it where the head
 * curves away under it. */
static void hang_step(const hair__head *h, const hair__hang_desc *hd, float root, float s, float ds, float p[3], float d[3])
{
    float n[3], w = hd->stiff > 0 && s < hd->stiff ? s / hd->stiff : 1.0f, dist, rest, clear, dn;
    int c;
    /* where hair rests on the head (near it, on its upper half) the comb
     * holds its direction and presses it on; gravity takes it where it
     * leaves the head */
    dist = hair__head_distance(h, p, n);
    rest = 1.0f - (dist - hd->clearance) / 2.0f;
    rest = n[1] > 0 && rest > 0 ? n[1] * (rest < 1 ? rest : 1.0f) : 0.0f;
    w *= 1.0f - hd->hold * rest;
    for (c = 0; c < 3; c++) d[c] += ds * (hd->droop * w * hd->gravity[c] - hd->press * rest * n[c]);
    hair__normalize3(d);
    for (c = 0; c < 3; c++) p[c] += ds * d[c];
    clear = s < 2.0f ? root + (hd->clearance - root) * (s + ds) / 2.0f : hd->clearance;
    if (hd->face > 0) frame_face(h, hd->face, p, d);
    dist = hair__head_distance(h, p, n);
    if (dist >= clear) return;
    hair__head_keep_out(h, p, clear);
    dn = hair__dot3(d, n);
    if (dn < 0) {
        for (c = 0; c < 3; c++) d[c] -= dn * n[c];
        hair__normalize3(d);
    }
}

/* The first direction: combed along the head, lifted off it by `lift`. */
static void first_direction(const hair__hang_desc *hd, const float n[3], float d[3])
{
    float t[3], gn = hair__dot3(hd->gravity, n), cn = hair__dot3(hd->comb, n);
    int c;
    for (c = 0; c < 3; c++) t[c] = hd->gravity[c] - gn * n[c] + hd->comb[c] - cn * n[c];
    if (hair__normalize3(t) > 1e-3f) {
        for (c = 0; c < 3; c++) d[c] = hd->lift * n[c] + t[c];
        hair__normalize3(d);
    } else {
        memcpy(d, n, 3 * sizeof(float));
    }
}

/* The frame turned with the skeleton's first direction T. Appendix A
 * points normal0 along the scalp's u (theta = 0 there in scalp space and
 * world space alike) while the skeleton leaves along the normal n; once it
 * leaves along the head instead, the footprint on the scalp maps to the
 * cross-section by the quarter turn that takes T to -n: the scalp across
 * T stays across it, and roots upstream of the comb lie on the outer side
 * of the layer, as combed hair does. normal0 becomes A = n x T (across),
 * so B = T x A is the head's normal and S_B scales the layer's depth; the
 * twist W = -alpha, alpha the angle from u to A on the scalp, keeps every
 * scalp direction mapping where the quarter turn takes it (eq. 4:
 * theta + W from N). */
void hair__lay_frame(const hair_ctx *ctx, hair_gc *g, const float n[3], const float layer[2])
{
    const uint32_t K = ctx->K;
    float T[3], A[3], su[3], sv[3], alpha;
    uint32_t k;
    int c;
    for (c = 0; c < 3; c++) T[c] = g->points[1][c] - g->points[0][c];
    hair__perpendicular(n, g->normal0, su);
    hair__cross3(n, su, sv);
    hair__cross3(n, T, A);
    if (!(hair__normalize3(A) > 1e-3f)) {
        /* still leaving along the normal: appendix A's frame, made perpendicular */
        hair__normalize3(T);
        hair__perpendicular(T, g->normal0, g->normal0);
        return;
    }
    alpha = hair_atan2f(hair__dot3(A, sv), hair__dot3(A, su));
    memcpy(g->normal0, A, sizeof A);
    for (k = 0; k < K; k++) {
        const float f = (float)k / (float)(K - 1);
        g->twist[k] -= alpha;
        if (layer[0] > 0 && layer[1] > 0) g->scale_b[k] *= layer[0] + f * (layer[1] - layer[0]);
    }
}

void hair__hang(const hair_ctx *ctx, const hair__head *h, hair_gc *g, const hair__hang_desc *hd)
{
    const uint32_t K = ctx->K;
    float n[3], d0[3], p[3], d[3], prev[3], total = 0, first = 0, ds, s, next, root = hair__head_distance(h, g->points[0], 0);
    uint32_t steps, i, k;
    int c, pass;
    n[0] = g->points[1][0] - g->points[0][0];
    n[1] = g->points[1][1] - g->points[0][1];
    n[2] = g->points[1][2] - g->points[0][2];
    if (!(hair__normalize3(n) > 0)) hair__head_distance(h, g->points[0], n);
    first_direction(hd, n, d0);
    steps = (uint32_t)(hd->length / HAIR__HANG_STEP) + 1;
    if (steps > HAIR__HANG_MAX_STEPS) steps = HAIR__HANG_MAX_STEPS;
    ds = hd->length / (float)steps;
    /* pass 0 measures the path (to the level, if one is set), pass 1 lays
     * the control points on it at equal arc length: the same steps twice,
     * so no path needs storing */
    for (pass = 0; pass < 2; pass++) {
        float arc = 0;
        memcpy(p, g->points[0], sizeof p);
        memcpy(d, d0, sizeof d);
        k = 1;
        next = pass ? first : 0;
        for (i = 0, s = 0; i < steps; i++, s += ds) {
            float seg;
            memcpy(prev, p, sizeof prev);
            hang_step(h, hd, root, s, ds, p, d);
            seg = sqrtf(hair__dist2(prev, p));
            if (pass == 0) {
                arc += seg;
                if (hd->has_level && p[1] <= hd->level && hd->level < g->points[0][1]) break;
                continue;
            }
            while (k < K && arc + seg >= next) {
                float f = seg > 0 ? (next - arc) / seg : 1.0f;
                for (c = 0; c < 3; c++) g->points[k][c] = prev[c] + f * (p[c] - prev[c]);
                k++;
                next = first + (total - first) * (float)(k - 1) / (float)(K - 2);
            }
            arc += seg;
            if (k >= K) break;
        }
        if (pass == 0) {
            total = arc > 1e-3f ? arc : 1e-3f;
            /* control point 1 past the root's footprint on the scalp where
             * the skeleton is short: the strands rooted at its far side
             * would otherwise run back to the cross-section at t_1 */
            first = total / (float)(K - 1);
            if (first < hd->first) first = hd->first < 0.5f * total ? hd->first : 0.5f * total;
        }
        else
            for (; k < K; k++) memcpy(g->points[k], p, sizeof p);
    }
    hair__lay_frame(ctx, g, n, hd->layer);
}
