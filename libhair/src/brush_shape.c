/*
 * The brushes that reshape a cluster (brush.h; the stroke engine is
 * brush.c): comb, length, puff, smooth, clump and the frizz brush, each one
 * sample's change of one brushed cluster's GC (eq. 4's skeleton C(t) and
 * scales S_N, S_B, or its frizz). The followers of the cluster are carried
 * by bind/update afterwards (§5.1, edit.c), so a tool only changes the
 * cluster itself.
 *
 * Comb, puff and smooth move control points and then give the skeleton its
 * segment lengths back from the root out ("follow the leader": each point
 * keeps its new direction from the point before it, placed already), so
 * hair bends under the brush without stretching.
 */
#include "brush.h"
#include "curve.h"
#include "edit.h"
#include "frizz.h"
#include "scalp.h"
#include "vec.h"

float hair__brush_falloff(int32_t curve, float x)
{
    if (!(x < 1)) return 0;
    if (x < 0) x = 0;
    switch (curve) {
    case HAIR_FALLOFF_LINEAR: return 1 - x;
    case HAIR_FALLOFF_SPHERE: return sqrtf(1 - x * x);
    case HAIR_FALLOFF_SHARP: return (1 - x) * (1 - x);
    case HAIR_FALLOFF_CONSTANT: return 1;
    default: return 1 - x * x * (3 - 2 * x);
    }
}

/* t of control point k. */
static float t_of(uint32_t k, uint32_t K)
{
    return (float)k / (float)(K - 1);
}

/* |P_k - P_k-1| for k = 1..K-1 (len[0] unused). */
static void segment_lengths(const hair_gc *g, uint32_t K, float *len)
{
    uint32_t k;
    len[0] = 0;
    for (k = 1; k < K; k++) len[k] = sqrtf(hair__dist2(g->points[k], g->points[k - 1]));
}

/* Follow the leader: point k keeps its direction from point k-1 (placed
 * already), or the segment's former direction `was` where it has none, at
 * distance len[k]. */
static void follow_the_leader(hair_gc *g, uint32_t K, const float *len, const hair_gc *was)
{
    uint32_t k;
    for (k = 1; k < K; k++) {
        float d[3];
        int c;
        for (c = 0; c < 3; c++) d[c] = g->points[k][c] - g->points[k - 1][c];
        if (hair__normalize3(d) < 1e-6f) {
            for (c = 0; c < 3; c++) d[c] = was->points[k][c] - was->points[k - 1][c];
            hair__normalize3(d);
        }
        for (c = 0; c < 3; c++) g->points[k][c] = g->points[k - 1][c] + len[k] * d[c];
    }
}

/* The length of the skeleton's spline over each control interval, by
 * HAIR__ARC_CHORDS chords (arc[k]: from point k-1 to point k). */
#define HAIR__ARC_CHORDS 8
static void interval_arcs(const hair_gc *g, uint32_t K, float *arc)
{
    float a[3], b[3];
    uint32_t k, j;
    arc[0] = 0;
    memcpy(a, g->points[0], sizeof a);
    for (k = 1; k < K; k++) {
        arc[k] = 0;
        for (j = 1; j <= HAIR__ARC_CHORDS; j++) {
            hair__curve_eval(&g->points[0][0], K, ((float)(k - 1) + (float)j / HAIR__ARC_CHORDS) / (float)(K - 1), b, 0);
            arc[k] += sqrtf(hair__dist2(a, b));
            memcpy(a, b, sizeof a);
        }
    }
}

void hair__brush_restore_lengths(hair_gc *g, uint32_t K, const hair_gc *was)
{
    float len[HAIR_MAX_CONTROL_POINTS], want[HAIR_MAX_CONTROL_POINTS], arc[HAIR_MAX_CONTROL_POINTS], T[3], n[3];
    uint32_t k, it;
    /* the segments' lengths first, then each scaled by how much its
     * interval of the spline is off (the spline's length over an interval
     * depends on the bend around it too): three rounds keep the skeleton's
     * length to a few parts in ten thousand */
    interval_arcs(was, K, want);
    segment_lengths(was, K, len);
    follow_the_leader(g, K, len, was);
    for (it = 0; it < 3; it++) {
        interval_arcs(g, K, arc);
        for (k = 1; k < K; k++)
            if (arc[k] > 0) len[k] *= want[k] / arc[k];
        follow_the_leader(g, K, len, was);
    }
    /* normal0 perpendicular to the first segment again (the frames make it
     * so anyway, curve.c; a stored normal0 along the skeleton is not valid) */
    for (k = 0; k < 3; k++) T[k] = g->points[1][k] - g->points[0][k];
    hair__normalize3(T);
    hair__perpendicular(T, g->normal0, n);
    memcpy(g->normal0, n, sizeof n);
}

/* The comb's weight from the root: 0 at the root, rising smoothly to 1 at
 * t = stiffness. */
static float root_weight(float t, float stiffness)
{
    float x;
    if (!(stiffness > 0)) return 1;
    x = t / stiffness;
    return x >= 1 ? 1 : x * x * (3 - 2 * x);
}

int hair__brush_comb(const hair_ctx *ctx, uint32_t slot, const hair_brush_desc *desc, const hair__brush_at *at, const hair__brush_weights *w,
                     hair_gc *g)
{
    const uint32_t K = ctx->K;
    const hair_gc was = *g;
    float a[HAIR_MAX_CONTROL_POINTS];
    uint32_t k;
    int moved = 0, c;
    for (k = 0; k < K; k++) {
        /* the root stays on the scalp, the hair near it held by the
         * stiffness; with move_root nothing holds it: every point takes the
         * falloff's weight and the root slides over the scalp (below) */
        a[k] = desc->move_root ? at->strength * w->w[k] : k ? at->strength * w->w[k] * root_weight(t_of(k, K), desc->root_stiffness) : 0.0f;
        if (!(a[k] > 0)) continue;
        for (c = 0; c < 3; c++) g->points[k][c] += a[k] * at->drag[c];
        moved = 1;
    }
    if (!moved) return 0;
    if (a[0] > 0) {
        /* the root lands on the scalp (eq. 5, §4.2); the points combed at
         * least as much as the root go with its landing, the others in
         * proportion (as an edit with move_root does, edit.c) */
        float want[3], d[3], uv[2];
        memcpy(want, g->points[0], sizeof want);
        hair__root_on_scalp(ctx, slot, g->points[0], uv);
        for (c = 0; c < 3; c++) d[c] = g->points[0][c] - want[c];
        for (k = 1; k < K; k++) {
            const float f = a[k] >= a[0] ? 1.0f : (a[k] > 0 ? a[k] / a[0] : 0.0f);
            for (c = 0; c < 3; c++) g->points[k][c] += f * d[c];
        }
    }
    hair__brush_restore_lengths(g, K, &was);
    return 1;
}

int hair__brush_length(const hair_ctx *ctx, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g)
{
    const uint32_t K = ctx->K;
    const float a = at->strength * at->travel * w->most;
    float len[HAIR_MAX_CONTROL_POINTS], total = 0, f;
    uint32_t k;
    int c;
    if (a == 0) return 0;
    segment_lengths(g, K, len);
    for (k = 1; k < K; k++) total += len[k];
    /* 25% per radius travelled at full strength, the shape kept: every
     * point scaled about the root; between 1 mm and 10 m */
    f = a > 0 ? 1 + 0.25f * a : 1 / (1 - 0.25f * a);
    if (total * f < 0.1f) f = 0.1f / total;
    if (total * f > 1e3f) f = 1e3f / total;
    if (!(f != 1)) return 0;
    for (k = 1; k < K; k++)
        for (c = 0; c < 3; c++) g->points[k][c] = g->points[0][c] + f * (g->points[k][c] - g->points[0][c]);
    return 1;
}

int hair__brush_puff(const hair_ctx *ctx, uint32_t slot, const hair_brush_desc *desc, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g)
{
    const uint32_t K = ctx->K;
    const hair__scalp_contour *sc = &ctx->scalp_contours[slot];
    const hair_gc was = *g;
    float p[3], du[3], dv[3], n[3], lift;
    uint32_t k;
    int c;
    (void)desc;
    /* half the brush's radius per radius travelled at the root, falling as
     * (1 - t)^2 toward the tip, along the scalp's normal where the cluster
     * grows (appendix A's N0) */
    lift = 0.5f * at->radius * at->strength * at->travel * w->most;
    if (lift == 0) return 0;
    hair__scalp_eval(ctx, sc->center[0], sc->center[1], p, du, dv);
    hair__cross3(du, dv, n);
    if (hair__normalize3(n) < 1e-12f) return 0;
    for (k = 1; k < K; k++) {
        const float t = t_of(k, K), h = lift * (1 - t) * (1 - t);
        for (c = 0; c < 3; c++) g->points[k][c] += h * n[c];
    }
    hair__brush_restore_lengths(g, K, &was);
    return 1;
}

int hair__brush_smooth(const hair_ctx *ctx, const hair_brush_desc *desc, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g)
{
    const uint32_t K = ctx->K;
    const hair_gc was = *g;
    uint32_t k;
    int moved = 0, c;
    (void)desc;
    /* one Jacobi step of the umbrella operator, twice per radius travelled
     * at full strength and at most halfway a sample: each interior point
     * toward the mean of its neighbours, the tip toward the straight
     * continuation of the segment before it */
    for (k = 1; k < K; k++) {
        const float step = 2 * at->strength * at->travel * w->w[k], lambda = step < 0.5f ? step : 0.5f;
        if (!(lambda > 0)) continue;
        for (c = 0; c < 3; c++) {
            /* K >= 4: the tip has two points before it */
            const float target = k + 1 < K ? 0.5f * (was.points[k - 1][c] + was.points[k + 1][c]) : 2 * was.points[k - 1][c] - was.points[k - 2][c];
            g->points[k][c] = was.points[k][c] + lambda * (target - was.points[k][c]);
        }
        moved = 1;
    }
    if (!moved) return 0;
    hair__brush_restore_lengths(g, K, &was);
    return 1;
}

int hair__brush_clump(const hair_ctx *ctx, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g)
{
    const uint32_t K = ctx->K;
    const float a = at->strength * at->travel * w->most;
    uint32_t k;
    if (a == 0) return 0;
    /* S_N and S_B halved at the tip per radius travelled at full strength,
     * less toward the root (t), 1 at the root: eq. 4's cross-section
     * narrows toward the tip and what is bound inside gathers */
    for (k = 1; k < K; k++) {
        const float c = 0.5f * (a < 0 ? -a : a) * t_of(k, K), f = a > 0 ? 1 - c : 1 / (1 - c);
        float sn = g->scale_n[k] * f, sb = g->scale_b[k] * f;
        g->scale_n[k] = sn < 1e-3f ? 1e-3f : (sn > 1e3f ? 1e3f : sn);
        g->scale_b[k] = sb < 1e-3f ? 1e-3f : (sb > 1e3f ? 1e3f : sb);
    }
    return 1;
}

int hair__brush_frizz(const hair_ctx *ctx, uint32_t slot, const hair_brush_desc *desc, const hair__brush_at *at, const hair__brush_weights *w,
                      hair__frizz *out)
{
    const hair__frizz *now = hair__frizz_of(ctx, slot);
    const float a = at->strength * at->travel * w->most, step = a < 0 ? (a < -1 ? 1 : -a) : (a > 1 ? 1 : a);
    const float amplitude = now ? now->amplitude : 0.0f;
    if (a == 0) return 0;
    if (a > 0) {
        /* toward the brush's frizz, from what the strands have now */
        out->amplitude = amplitude + step * (desc->frizz.amplitude - amplitude);
        out->frequency = desc->frizz.frequency;
        out->ramp = desc->frizz.ramp;
        out->seed = desc->frizz.seed;
    } else {
        /* calmed: the amplitude down by the brush's own per radius
         * travelled, the character kept, to none at all (an own frizz of
         * amplitude 0: the ancestors' stays off) */
        out->amplitude = amplitude - step * desc->frizz.amplitude;
        if (!(out->amplitude > 1e-4f)) out->amplitude = 0;
        out->frequency = now ? now->frequency : desc->frizz.frequency;
        out->ramp = now ? now->ramp : desc->frizz.ramp;
        out->seed = now ? now->seed : desc->frizz.seed;
    }
    return memcmp(out, &ctx->nodes[slot].frizz, sizeof *out) != 0;
}
