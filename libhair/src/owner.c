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
 *
 * Partings (parting.c) are walls the search never reaches across: a leaf
 * owns a strand only when the scalp segment from the root to the leaf's
 * centre crosses no parting. At each depth the closest containing sibling
 * on the root's side is chosen, else the closest containing one that has
 * children (a cluster across a parting may still have children on the
 * root's side); the closest leaf below a non-leaf is taken among those on
 * the root's side. Without partings every test passes and the search is
 * the paper's.
 *
 * A painted density map (density.c) thins the roots after sampling: root j
 * keeps its strand when its threshold w_j = frac(o + (j + 1) / phi), a
 * third Weyl coordinate beside the R2 pair (phi the golden ratio, whose
 * field is independent of the plastic number's, so (u, v, w) are
 * equidistributed together), lies below the density at its (u, v). Every
 * prefix of the thinned sequence is then evenly spread by the density, and
 * a change of the map changes only the roots near the cells it changed
 * (hair__reassign_thinned). The sampled roots themselves are never moved,
 * and a model's explicit roots (roots.c) are never thinned.
 */
#include "owner.h"
#include "density.h"
#include "parting.h"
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

/* The centre of c lies on (u, v)'s side of every parting. */
static int on_side(const hair_ctx *ctx, float u, float v, const hair__scalp_contour *c)
{
    return !ctx->parting_count || hair__parting_crossed(ctx, u, v, c->center[0], c->center[1]) == HAIR__NONE;
}

/* The closest leaf strictly below slot on (u, v)'s side, by centre
 * distance; HAIR__NONE when none is. */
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
            const hair__scalp_contour *sc = &ctx->scalp_contours[s];
            float d = dist2(sc, u, v);
            if (d < bestd && on_side(ctx, u, v, sc)) { bestd = d; best = s; }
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
        uint32_t s, best = HAIR__NONE, across = HAIR__NONE;
        float bestd = 3.4e38f, acrossd = 3.4e38f;
        for (s = level; s != HAIR__NONE; s = ctx->nodes[s].next_sibling) {
            const hair__scalp_contour *c = &ctx->scalp_contours[s];
            float dd;
            if (!hair__contour_contains(c, u, v)) continue;
            dd = dist2(c, u, v);
            if (dd >= bestd) continue;
            if (on_side(ctx, u, v, c)) {
                bestd = dd;
                best = s;
            } else if (ctx->nodes[s].first_child != HAIR__NONE && dd < acrossd) {
                acrossd = dd;
                across = s;
            }
        }
        if (best == HAIR__NONE) best = across;
        if (best == HAIR__NONE) break;
        owner = best;
        level = ctx->nodes[best].first_child;
    }
    if (owner == HAIR__NONE) return HAIR__NONE;
    if (ctx->nodes[owner].first_child != HAIR__NONE) owner = closest_leaf_below(ctx, owner, u, v);
    if (owner == HAIR__NONE) return HAIR__NONE; /* no leaf on this side of the partings */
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

/* ---- thinning by the density map ------------------------------------------------ */

/* The density map thins sampled roots only: a model's explicit roots
 * (roots.c) are its strands. */
static int thins(const hair_ctx *ctx)
{
    return !ctx->root_count && hair__density_active(ctx);
}

/* The offset of the roots' thresholds w_j. */
static double threshold_offset(const hair_ctx *ctx)
{
    return (double)hair__hash_unit(ctx->seed, 0xDE25ull);
}

/* Root j keeps its strand: w_j < density (compared in double, so that
 * density 1 keeps every root). */
static int root_kept(const hair_ctx *ctx, uint32_t j, double offset)
{
    const double w = frac(offset + (double)(j + 1) * 0.61803398874989484820);
    return w < (double)hair__density_at(ctx, ctx->sample_uv[2 * j], ctx->sample_uv[2 * j + 1]);
}

/* The owner of root j now, tmp_r and tmp_theta set with it. */
static uint32_t owner_of(hair_ctx *ctx, uint32_t j, int thin, double offset)
{
    if (thin && !root_kept(ctx, j, offset)) return HAIR__THINNED;
    return find_owner(ctx, ctx->sample_uv[2 * j], ctx->sample_uv[2 * j + 1], &ctx->tmp_r[j], &ctx->tmp_theta[j]);
}

/* A leaf (of this context's pool: not HAIR__NONE or HAIR__THINNED) whose
 * set of strands a reassignment changes is regenerated. */
static void strands_changed(hair_ctx *ctx, uint32_t s)
{
    if (s < ctx->desc.max_clusters && (ctx->nodes[s].flags & HAIR__NODE_ALIVE)) ctx->nodes[s].flags |= HAIR__NODE_DIRTY;
}

/* The strands of the leaves a reassignment left as they were, moved from
 * their old place in the buffer (slot_map) to their new one: blocks keep
 * their order (by slot), so those moving down are moved first, in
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

/* Lays the output buffer out sorted by owner from tmp_owner (a stable
 * counting sort), so a dirty cluster is one contiguous range and
 * hair_update_range splits cleanly across threads. full: every leaf is
 * regenerated; else the leaves not marked dirty keep their strands, moved
 * to their new place. */
static void lay_out(hair_ctx *ctx, int full)
{
    const uint32_t n = ctx->sampled, C = ctx->desc.max_clusters;
    const float k = ctx->strands.tip_variation;
    uint32_t j, s, at = 0;
    for (s = 0; s < C; s++) {
        ctx->slot_map[s] = ctx->nodes[s].first_strand;
        ctx->nodes[s].strand_count = 0;
    }
    for (j = 0; j < n; j++)
        if (ctx->tmp_owner[j] < C) ctx->nodes[ctx->tmp_owner[j]].strand_count++;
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
        if (o >= C) continue;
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
}

/* Finds every strand's owner (thinned by the density map, never across a
 * parting) and lays the buffer out again. tmp_owner keeps the last
 * assignment's owners (the samples are the same unless owners_full): a
 * strand whose owner changes, across a new parting, by a thinning or by an
 * edit of the tree, regenerates both leaves, its old and its new owner; a
 * leaf whose strands are the same as then, and that is not dirty, keeps
 * them, moved to its new place. */
void hair__assign_owners(hair_ctx *ctx)
{
    const uint32_t n = ctx->sampled;
    const int thin = thins(ctx), full = ctx->owners_full;
    const double offset = threshold_offset(ctx);
    uint32_t j;
    for (j = 0; j < n; j++) {
        const uint32_t o = owner_of(ctx, j, thin, offset);
        if (!full && o != ctx->tmp_owner[j]) {
            strands_changed(ctx, o);
            strands_changed(ctx, ctx->tmp_owner[j]);
        }
        ctx->tmp_owner[j] = o;
    }
    lay_out(ctx, full);
    ctx->owners_dirty = 0;
    ctx->owners_full = 0;
    ctx->density_dirty = 0;
}

/* After a change of the density map alone: the roots near the changed
 * cells are thinned again, the owners of the roots that come back are
 * found, and only the leaves that gain or lose strands are regenerated
 * (the others' strands are moved to their new place). Returns 1 when the
 * strand buffer changes. */
int hair__reassign_thinned(hair_ctx *ctx)
{
    const uint32_t n = ctx->sampled, *r = ctx->density_rect;
    const float N = (float)HAIR__DENSITY_N;
    /* a cell's value reaches the roots within one cell of its centre (the
     * bilinear lookup); a cell on the border, every root beyond it */
    const float u0 = r[0] ? ((float)r[0] - 1.0f) / N : -1.0f, v0 = r[1] ? ((float)r[1] - 1.0f) / N : -1.0f;
    const float u1 = r[2] + 1 < HAIR__DENSITY_N ? ((float)r[2] + 2.0f) / N : 2.0f, v1 = r[3] + 1 < HAIR__DENSITY_N ? ((float)r[3] + 2.0f) / N : 2.0f;
    const double offset = threshold_offset(ctx);
    uint32_t j, changed = 0;
    ctx->density_dirty = 0;
    if (ctx->root_count) return 0; /* explicit roots are not thinned */
    for (j = 0; j < n; j++) {
        const float u = ctx->sample_uv[2 * j], v = ctx->sample_uv[2 * j + 1];
        const uint32_t was = ctx->tmp_owner[j];
        uint32_t now;
        if (u < u0 || u > u1 || v < v0 || v > v1) continue;
        if (root_kept(ctx, j, offset) == (was != HAIR__THINNED)) continue;
        now = owner_of(ctx, j, 1, offset);
        ctx->tmp_owner[j] = now;
        strands_changed(ctx, was);
        strands_changed(ctx, now);
        changed++;
    }
    if (!changed) return 0;
    lay_out(ctx, 0);
    return 1;
}
