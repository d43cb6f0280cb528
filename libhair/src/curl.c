/*
 * Curls (paper §4.1 eq. 4, §5.1, Figure 1 step 2). Eq. 4's twist W(t)
 * turns a cluster's contour about its axis; "the twist term W(t) controls
 * the curliness of a hair cluster", and its children follow it by
 * bind/update (§5.1). Sampled at the K control points, as the GC's other
 * terms are, a twist of more than (K-1)/2 turns cannot be told from a
 * smaller or a backward one: the strands (a spline through K points, §4.3)
 * and the children's skeletons (K control points) alias. So a curl is not
 * a sampled term but a field kept with the curled cluster (the node's
 * hair__curl) and evaluated wherever a point is made, at that point's t:
 *
 *   Omega(t) = 2 pi turns max(0, (t - ramp) / (1 - ramp)),
 *   p  ->  p + (M(Omega) - I)(p - C(t)) + H(t),
 *
 * C(t) the curled cluster's axis, M(Omega) the turn of eq. 4's twist (the
 * components of p - C along S_N N and S_B B turned by Omega, so points stay
 * inside a scaled contour), and H(t) = radius b(t) (cos(phase + Omega) N +
 * sin(phase + Omega) B) a helix the axis itself winds (b rises from 0 at
 * the root over the first control interval, so roots stay on the scalp,
 * eq. 5). A point of cluster X at t is moved by X's own curl (its strands
 * and its helix), then by each curled ancestor's, innermost first: exactly
 * how binding to the curled cluster and updating (§5.1) would move it, for
 * any number of turns. The update turns every strand vertex (strand.c);
 * the queries (hair_cluster_eval, eval_frame, bind, the selection) turn
 * theirs here. Skeletons and GCs themselves stay as they were: a curl is
 * undone by setting it to zero turns.
 *
 * A curl belongs to the cluster's sub-tree: clusters temporarily bound to
 * it follow its edits, not its curl (the tree is the chain, §5.1's
 * binding is not).
 */
#include "curl.h"
#include "curve.h"
#include "gc.h"
#include "trig.h"
#include "vec.h"

float hair__curl_angle(const hair__curl *c, float t)
{
    const float s = (t - c->ramp) / (1.0f - c->ramp);
    return s > 0 ? HAIR__TWO_PI * c->turns * s : 0.0f;
}

float hair__curl_rate(const hair__curl *c)
{
    const float n = c->turns < 0 ? -c->turns : c->turns;
    return n / (1.0f - c->ramp);
}

/* Adds to *acc the rates of the clusters on the path from `leaf` up to
 * (not including) `top`, from the top down: the order in which a model
 * file's loader sums a branch (model_io.c), so that the calls and the
 * loader agree to the bit on what the segments hold. 0 when the path does
 * not reach top (HAIR__NONE: above the root). A path is at most
 * HAIR_MAX_DEPTH clusters long, so even a broken tree cannot make it loop. */
static int fold_down(const hair_ctx *ctx, uint32_t leaf, uint32_t top, float *acc)
{
    uint32_t path[HAIR_MAX_DEPTH], n = 0, s;
    for (s = leaf; s != top && s < ctx->desc.max_clusters && n < HAIR_MAX_DEPTH; s = ctx->nodes[s].parent) path[n++] = s;
    if (s != top) return 0;
    while (n--) *acc += hair__curl_rate(&ctx->nodes[path[n]].curl);
    return 1;
}

float hair__curl_rate_to(const hair_ctx *ctx, uint32_t slot)
{
    float acc = 0;
    if (slot != HAIR__NONE) fold_down(ctx, slot, HAIR__NONE, &acc);
    return acc;
}

/* No list of clusters: every live leaf's path up, at most HAIR_MAX_DEPTH
 * steps each. */
float hair__curl_worst_below(const hair_ctx *ctx, uint32_t slot, float base)
{
    float worst = ctx->nodes[slot].first_child == HAIR__NONE ? base : 0.0f;
    uint32_t s;
    for (s = 0; s < ctx->desc.max_clusters && ctx->nodes[slot].first_child != HAIR__NONE; s++) {
        const hair__node *nd = &ctx->nodes[s];
        float acc = base;
        if ((nd->flags & HAIR__NODE_ALIVE) && nd->first_child == HAIR__NONE && s != slot && fold_down(ctx, s, slot, &acc) && acc > worst) worst = acc;
    }
    return worst;
}

float hair__curl_branch_rate(const hair_ctx *ctx, uint32_t slot, const hair__curl *own)
{
    const float base = hair__curl_rate_to(ctx, ctx->nodes[slot].parent) + hair__curl_rate(own ? own : &ctx->nodes[slot].curl);
    return hair__curl_worst_below(ctx, slot, base);
}

float hair__curl_max_rate(const hair_ctx *ctx)
{
    float worst = 0;
    uint32_t s;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        const hair__node *nd = &ctx->nodes[s];
        float acc = 0;
        if ((nd->flags & HAIR__NODE_ALIVE) && nd->first_child == HAIR__NONE && fold_down(ctx, s, HAIR__NONE, &acc) && acc > worst) worst = acc;
    }
    return worst;
}

uint32_t hair__curl_chain(const hair_ctx *ctx, uint32_t slot, int include_self, uint32_t *levels)
{
    uint32_t n = 0, steps, s = include_self ? slot : ctx->nodes[slot].parent;
    /* a branch is at most HAIR_MAX_DEPTH clusters long */
    for (steps = 0; s < ctx->desc.max_clusters && steps < HAIR_MAX_DEPTH; s = ctx->nodes[s].parent, steps++)
        if (hair__curl_active(&ctx->nodes[s].curl)) levels[n++] = s;
    return n;
}

void hair__curl_set_turn(const hair__curl *cu, uint32_t K, float t, float c, float s, const float phase_cs[2], hair__curl_at *f)
{
    f->c = c;
    f->s = s;
    f->H[0] = f->H[1] = f->H[2] = 0;
    if (cu->radius > 0 && t > 0) {
        /* the helix rises from the root over the first control interval,
         * at angle phase + Omega */
        float b = t * (float)(K - 1), gn, gb;
        int k;
        if (b > 1) b = 1;
        b = b * b * (3.0f - 2.0f * b) * cu->radius;
        gn = b * (phase_cs[0] * c - phase_cs[1] * s) * sqrtf(f->iu);
        gb = b * (phase_cs[1] * c + phase_cs[0] * s) * sqrtf(f->iv);
        for (k = 0; k < 3; k++) f->H[k] = gn * f->U[k] + gb * f->V[k];
    }
}

void hair__curl_set_angle(const hair__curl *cu, uint32_t K, float t, hair__curl_at *f)
{
    const float w = hair__curl_angle(cu, t);
    float c = 1, s = 0, phase_cs[2] = {1, 0};
    if (w != 0) hair__sincos(w, &s, &c);
    if (cu->radius > 0) hair__sincos(cu->phase, &phase_cs[1], &phase_cs[0]);
    hair__curl_set_turn(cu, K, t, c, s, phase_cs, f);
}

void hair__curl_field(const hair_ctx *ctx, uint32_t level, float t, hair__curl_at *f)
{
    const hair_gc *g = &ctx->gcs[level];
    const uint32_t K = ctx->K;
    float scratch[HAIR__FRAMES_MAX_FLOATS], T[3], N[3], B[3], a, sn, sb;
    const float tc = t < 0 ? 0.0f : (t > 1 ? 1.0f : t);
    const uint32_t i = hair__curve_locate(K, tc, &a);
    int k;
    hair__curve_frame(&g->points[0][0], hair__frames_get(ctx, level, scratch), K, tc, f->C, T, N, B);
    sn = g->scale_n[i] + a * (g->scale_n[i + 1] - g->scale_n[i]);
    sb = g->scale_b[i] + a * (g->scale_b[i + 1] - g->scale_b[i]);
    for (k = 0; k < 3; k++) {
        f->U[k] = sn * N[k];
        f->V[k] = sb * B[k];
    }
    f->C[3] = f->U[3] = f->V[3] = 0;
    f->iu = 1.0f / (sn * sn);
    f->iv = 1.0f / (sb * sb);
    hair__curl_set_angle(&ctx->nodes[level].curl, K, t, f);
}

void hair__curl_world_point(const hair_ctx *ctx, uint32_t slot, float t, int include_self, float p[3])
{
    uint32_t levels[HAIR_MAX_DEPTH], n = hair__curl_chain(ctx, slot, include_self, levels), i;
    for (i = 0; i < n; i++) {
        hair__curl_at f;
        hair__curl_field(ctx, levels[i], t, &f);
        hair__curl_move(&f, p);
    }
}

/* The inverse of hair__curl_move: p - H turned back by Omega about C. */
static void unmove(const hair__curl_at *f, float p[3])
{
    float d[3], a, b, ka, kb;
    int k;
    for (k = 0; k < 3; k++) {
        p[k] -= f->H[k];
        d[k] = p[k] - f->C[k];
    }
    a = ((d[0] * f->U[0] + d[1] * f->U[1]) + d[2] * f->U[2]) * f->iu;
    b = ((d[0] * f->V[0] + d[1] * f->V[1]) + d[2] * f->V[2]) * f->iv;
    ka = (f->c - 1.0f) * a + f->s * b;
    kb = -f->s * a + (f->c - 1.0f) * b;
    for (k = 0; k < 3; k++) p[k] += ka * f->U[k] + kb * f->V[k];
}

void hair__curl_base_point(const hair_ctx *ctx, uint32_t slot, float t, int include_self, float p[3])
{
    uint32_t levels[HAIR_MAX_DEPTH], n = hair__curl_chain(ctx, slot, include_self, levels);
    while (n--) {
        hair__curl_at f;
        hair__curl_field(ctx, levels[n], t, &f);
        unmove(&f, p);
    }
}

/* The field's turn applied to a direction (no centre, no helix). */
static void turn_vector(const hair__curl_at *f, float v[3], float sign)
{
    const float a = ((v[0] * f->U[0] + v[1] * f->U[1]) + v[2] * f->U[2]) * f->iu;
    const float b = ((v[0] * f->V[0] + v[1] * f->V[1]) + v[2] * f->V[2]) * f->iv;
    const float s = sign * f->s, ka = (f->c - 1.0f) * a - s * b, kb = s * a + (f->c - 1.0f) * b;
    int k;
    for (k = 0; k < 3; k++) v[k] += ka * f->U[k] + kb * f->V[k];
}

void hair__curl_world_frame(const hair_ctx *ctx, uint32_t slot, float t, float frame[12])
{
    const hair_gc *g = &ctx->gcs[slot];
    uint32_t levels[HAIR_MAX_DEPTH], n = hair__curl_chain(ctx, slot, 0, levels), i;
    float scratch[HAIR__FRAMES_MAX_FLOATS], h;
    int k;
    hair__curve_frame(&g->points[0][0], hair__frames_get(ctx, slot, scratch), ctx->K, t, frame, frame + 3, frame + 6, frame + 9);
    if (hair__curl_active(&ctx->nodes[slot].curl)) {
        /* the own helix moves the axis, not the frame */
        hair__curl_at f;
        hair__curl_field(ctx, slot, t, &f);
        for (k = 0; k < 3; k++) frame[k] += f.H[k];
    }
    if (!n) return;
    for (i = 0; i < n; i++) {
        hair__curl_at f;
        hair__curl_field(ctx, levels[i], t, &f);
        hair__curl_move(&f, frame);
        turn_vector(&f, frame + 3, 1.0f);
        turn_vector(&f, frame + 6, 1.0f);
    }
    /* a scaled turn is not a rotation: orthonormal again, T first */
    hair__normalize3(frame + 3);
    h = hair__dot3(frame + 6, frame + 3);
    for (k = 0; k < 3; k++) frame[6 + k] -= h * frame[3 + k];
    hair__normalize3(frame + 6);
    hair__cross3(frame + 3, frame + 6, frame + 9);
}

void hair__curl_base_vector(const hair_ctx *ctx, uint32_t slot, float t, float v[3])
{
    uint32_t levels[HAIR_MAX_DEPTH], n = hair__curl_chain(ctx, slot, 0, levels);
    while (n--) {
        hair__curl_at f;
        hair__curl_field(ctx, levels[n], t, &f);
        turn_vector(&f, v, -1.0f);
    }
}
