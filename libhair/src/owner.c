/*
 * Strand roots and their owners (paper §4.3, §4.4, appendix B).
 *
 * Roots (u_h, v_h) are sampled once, before ownership, so overlapping
 * contours never change the density (Figure 6b). The sequence is the R2
 * low-discrepancy sequence (Roberts 2018) shifted by a seed-dependent
 * offset: every prefix is evenly spread, so raising the count keeps the
 * existing roots and a level of detail can draw the first n strands.
 *
 * Each root's owner is found by FINDOWNEROFHAIRSTRAND: descend from the
 * root clusters choosing, at each depth, the closest (in scalp space)
 * cluster among the siblings that contains the strand; if the descent
 * stops at a non-leaf, take the closest leaf below it. Only leaves own
 * strands, each strand has at most one owner, and roots outside every root
 * contour stay bald.
 *
 * The paper's pseudo-code compares each candidate with the owner found at
 * the previous depth ("closer to H than O"); read literally, a strand whose
 * parent centre is nearer than every child centre would stay with a
 * non-leaf. We follow the text instead ("the closest cluster containing the
 * strand is chosen at each depth"): distances are compared among siblings.
 */
#include "owner.h"
#include "roots.h"
#include "scalp.h"
#include "tree.h"
#include "trig.h"
#include "vec.h"

static float dist2(const hair__scalp_contour *c, float u, float v)
{
    float du = u - c->center[0], dv = v - c->center[1];
    return du * du + dv * dv;
}

/* The closest leaf strictly below slot, by centre distance. */
static uint32_t closest_leaf_below(const hair_ctx *ctx, uint32_t slot, float u, float v)
{
    /* the walk needs its own stack: ctx->stack may be in use by the caller,
     * and this function must stay read-only for const contexts */
    uint32_t stack[HAIR_MAX_DEPTH * 2], top = 0, best = HAIR__NONE, c;
    float bestd = 3.4e38f;
    /* depth-first over sibling chains: push a node's first child and next
     * sibling; the stack never holds more than two entries per level */
    c = ctx->nodes[slot].first_child;
    if (c != HAIR__NONE) stack[top++] = c;
    while (top) {
        uint32_t s = stack[--top];
        const hair__node *nd = &ctx->nodes[s];
        if (nd->next_sibling != HAIR__NONE) stack[top++] = nd->next_sibling;
        if (nd->first_child != HAIR__NONE) stack[top++] = nd->first_child;
        else {
            float d = dist2(&ctx->scalp_contours[s], u, v);
            if (d < bestd) { bestd = d; best = s; }
        }
    }
    return best;
}

/* FINDOWNEROFHAIRSTRAND; returns the slot or HAIR__NONE. */
static uint32_t find_owner(const hair_ctx *ctx, float u, float v, float *r, float *theta)
{
    uint32_t owner = HAIR__NONE, level = ctx->first_root;
    float d, th;
    while (level != HAIR__NONE) {
        uint32_t s, best = HAIR__NONE;
        float bestd = 3.4e38f;
        for (s = level; s != HAIR__NONE; s = ctx->nodes[s].next_sibling) {
            const hair__scalp_contour *c = &ctx->scalp_contours[s];
            if (hair__contour_contains(c, u, v)) {
                float dd = dist2(c, u, v);
                if (dd < bestd) { bestd = dd; best = s; }
            }
        }
        if (best == HAIR__NONE) break;
        owner = best;
        level = ctx->nodes[best].first_child;
    }
    if (owner == HAIR__NONE) return HAIR__NONE;
    if (ctx->nodes[owner].first_child != HAIR__NONE) owner = closest_leaf_below(ctx, owner, u, v);
    /* (r_h, theta_h) in the owner's contour (appendix B); r_h > 1 when the
     * owner was chosen as the closest leaf without containing the strand */
    hair__contour_polar(&ctx->scalp_contours[owner], u, v, &d, &th);
    *r = d / hair__scalp_contour_radius(&ctx->scalp_contours[owner], th);
    *theta = th;
    return owner;
}

hair_result hair_strands_find_owner(const hair_ctx *ctx, float u, float v, hair_cluster *owner, float *r, float *theta)
{
    float rr = 0, th = 0;
    uint32_t s;
    if (owner) owner->id = 0;
    if (!ctx || !hair__finite(u) || !hair__finite(v)) return HAIR_E_ARGUMENT;
    s = find_owner(ctx, u, v, &rr, &th);
    if (s == HAIR__NONE) return HAIR_E_NOT_FOUND;
    if (owner) *owner = hair__handle_of(ctx, s);
    if (r) *r = rr;
    if (theta) *theta = th;
    return HAIR_OK;
}

/* ---- root sampling --------------------------------------------------------- */

static double frac(double x)
{
    return x - (double)(int64_t)x;
}

/* |S_u x S_v|: the scalp's area per unit of (u,v). */
static float area_element(const hair_ctx *ctx, float u, float v)
{
    float a[3], b[3], n[3];
    hair__scalp_eval(ctx, u, v, 0, a, b);
    hair__cross3(a, b, n);
    return sqrtf(hair__dot3(n, n));
}

void hair__sample_roots(hair_ctx *ctx)
{
    /* R2: alpha = (1/g, 1/g^2) with g the plastic number */
    const double a1 = 0.75487766624669276005, a2 = 0.56984029099805326591;
    const double o1 = hair__hash_unit(ctx->seed, 0xA11CEull), o2 = hair__hash_unit(ctx->seed, 0xB0Bull);
    const uint32_t n = ctx->strands.count;
    uint32_t j;
    uint64_t m = 0;
    float amax = 0;
    if (ctx->root_count) { /* a fitted model's own roots (roots.c) */
        hair__roots_sample(ctx);
        return;
    }
    if (ctx->strands.sampling == HAIR_SAMPLING_AREA) {
        uint32_t i, k;
        for (k = 0; k <= 32; k++)
            for (i = 0; i <= 32; i++) {
                float a = area_element(ctx, (float)i / 32, (float)k / 32);
                if (a > amax) amax = a;
            }
        amax *= 1.05f; /* the grid may miss the true maximum slightly */
    }
    for (j = 0; j < n; j++) {
        float u, v;
        for (;;) {
            m++;
            u = (float)frac(o1 + (double)m * a1);
            v = (float)frac(o2 + (double)m * a2);
            /* thinning by the area element gives roots uniform per cm^2;
             * at least one candidate in 2^16 is accepted, so this ends */
            if (ctx->strands.sampling != HAIR_SAMPLING_AREA || amax <= 0) break;
            if (hair__hash_unit(ctx->seed ^ 0xAEEAull, m) * amax <= area_element(ctx, u, v) || (m & 0xFFFF) == 0) break;
        }
        ctx->sample_uv[2 * j] = u;
        ctx->sample_uv[2 * j + 1] = v;
        ctx->sample_xi[j] = hair__hash_unit(ctx->seed ^ 0xE7Aull, j);
        hair__scalp_eval(ctx, u, v, ctx->sample_root + 3 * j, 0, 0);
    }
    ctx->sampled = n;
    ctx->roots_dirty = 0;
    ctx->owners_dirty = 1;
    ctx->owners_full = 1;
}

/* A leaf whose set of strands the reassignment changes is regenerated. */
static void strands_changed(hair_ctx *ctx, uint32_t s)
{
    if (s != HAIR__NONE && (ctx->nodes[s].flags & HAIR__NODE_ALIVE)) ctx->nodes[s].flags |= HAIR__NODE_DIRTY;
}

/* The strands of leaves the reassignment left as they were, moved from
 * their old place in the buffer (slot_map) to their new one: the blocks
 * keep their order (by slot), so those moving down are moved first, in
 * ascending order, then those moving up, descending, and no block is
 * overwritten before it has moved (the regenerated leaves' may be). */
static void move_kept_strands(hair_ctx *ctx)
{
    const size_t per = (size_t)(ctx->strands.segments + 1) * 3;
    const uint32_t C = ctx->desc.max_clusters;
    uint32_t s;
    int pass;
    for (pass = 0; pass < 2; pass++)
        for (s = 0; s < C; s++) {
            const uint32_t i = pass ? C - 1 - s : s;
            const hair__node *nd = &ctx->nodes[i];
            const uint32_t was = ctx->slot_map[i];
            if ((nd->flags & (HAIR__NODE_ALIVE | HAIR__NODE_DIRTY)) != HAIR__NODE_ALIVE || !nd->strand_count || was == nd->first_strand) continue;
            if ((was > nd->first_strand) != !pass) continue;
            memmove(ctx->positions + (size_t)nd->first_strand * per, ctx->positions + (size_t)was * per, sizeof(float) * per * nd->strand_count);
        }
}

/* Finds every strand's owner and lays the output buffer out sorted by
 * owner (a stable counting sort), so a dirty cluster is one contiguous range
 * and hair_update_range splits cleanly across threads. */
void hair__assign_owners(hair_ctx *ctx)
{
    const uint32_t n = ctx->sampled, C = ctx->desc.max_clusters;
    const float k = ctx->strands.tip_variation;
    /* tmp_owner keeps the last assignment's owners (the samples are the
     * same unless owners_full): a leaf whose strands are the same as then,
     * and that is not dirty, keeps them, moved to its new place */
    const int full = ctx->owners_full;
    uint32_t j, s, at = 0;
    for (s = 0; s < C; s++) {
        ctx->slot_map[s] = ctx->nodes[s].first_strand;
        ctx->nodes[s].strand_count = 0;
    }
    for (j = 0; j < n; j++) {
        uint32_t o = find_owner(ctx, ctx->sample_uv[2 * j], ctx->sample_uv[2 * j + 1], &ctx->tmp_r[j], &ctx->tmp_theta[j]);
        if (!full && o != ctx->tmp_owner[j]) {
            strands_changed(ctx, o);
            strands_changed(ctx, ctx->tmp_owner[j]);
        }
        ctx->tmp_owner[j] = o;
        if (o != HAIR__NONE) ctx->nodes[o].strand_count++;
    }
    for (s = 0; s < C; s++) {
        hair__node *nd = &ctx->nodes[s];
        nd->first_strand = at;
        at += nd->strand_count;
        if (full && (nd->flags & HAIR__NODE_ALIVE) && nd->first_child == HAIR__NONE) nd->flags |= HAIR__NODE_DIRTY;
    }
    if (!full) move_kept_strands(ctx);
    for (s = 0; s < C; s++) ctx->nodes[s].strand_count = 0; /* refilled below */
    for (j = 0; j < n; j++) {
        uint32_t o = ctx->tmp_owner[j], i;
        float sn, cs;
        if (o == HAIR__NONE) continue;
        i = ctx->nodes[o].first_strand + ctx->nodes[o].strand_count++;
        ctx->out_sample[i] = j;
        ctx->out_owner[i] = o;
        memcpy(ctx->out_root + 3 * i, ctx->sample_root + 3 * j, 3 * sizeof(float));
        ctx->out_r[i] = ctx->tmp_r[j];
        ctx->out_theta[i] = ctx->tmp_theta[j];
        hair__sincos(ctx->tmp_theta[j], &sn, &cs);
        ctx->out_sin[i] = sn;
        ctx->out_cos[i] = cs;
        ctx->out_eta[i] = 1.0f - k * ctx->sample_xi[j];
        if (ctx->root_count) hair__roots_apply(ctx, i, j, o);
    }
    ctx->owned = at;
    ctx->owners_dirty = 0;
    ctx->owners_full = 0;
}
