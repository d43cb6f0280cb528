/*
 * Copy/paste of sub-tree styles (paper §5.2, Figures 13-14). Pasting the
 * style of A onto B: A's descendants are bound to A (appendix C) and
 * re-created under B by updating them with B as their parent; they replace
 * B's descendants. Contours are scaled by the ratio of B's contour size to
 * A's, in world space and in scalp space; scale and twist are duplicated
 * (B takes A's S_N, S_B and W too, so a curly style stays curly). Any node
 * can be pasted onto any other regardless of depth, except onto itself,
 * its own descendants or its ancestors (which would delete the source).
 */
#include "edit.h"
#include "curl.h"
#include "curve.h"
#include "gc.h"
#include "journal.h"
#include "scalp.h"
#include "tree.h"
#include "trig.h"

static uint32_t count_below(hair_ctx *ctx, uint32_t slot)
{
    hair__walk w;
    hair__walk_begin(ctx, &w, ctx->stack);
    hair__walk_subtree(ctx, &w, slot);
    return w.count;
}

static float mean_radius(const hair_gc *g, uint32_t K)
{
    float s = 0;
    uint32_t k;
    for (k = 0; k < K; k++) s += g->radius[k];
    return s / (float)K;
}

static float clamp01(float x)
{
    return x < 0 ? 0 : (x > 1 ? 1 : x);
}

/* Re-creates the bound copy of source descendant i under its new parent;
 * a slot is free for it (hair_cluster_paste checked the capacity). */
static void recreate(hair_ctx *ctx, uint32_t a, uint32_t b, uint32_t i, float world_ratio, float scalp_ratio)
{
    const uint32_t K = ctx->K, src = ctx->bound_slots[i];
    const hair__bound *bd = ctx->bound + (size_t)i * (K + 1);
    const hair__scalp_contour *as = &ctx->scalp_contours[a], *bs = &ctx->scalp_contours[b], *ds = &ctx->scalp_contours[src];
    uint32_t parent = ctx->nodes[src].parent == a ? b : ctx->slot_map[ctx->nodes[src].parent];
    uint32_t s = hair__slot_alloc(ctx), k, j;
    hair__scalp_contour *sc;
    hair_gc *g;
    float dist, th, rr, sn, cs;
    if (s == HAIR__NONE) return;
    sc = &ctx->scalp_contours[s];
    g = &ctx->gcs[s];
    ctx->slot_map[src] = s;
    /* scalp contour: the same polar place in B's contour as in A's */
    hair__contour_polar(as, ds->center[0], ds->center[1], &dist, &th);
    rr = dist / hair__scalp_contour_radius(as, th) * hair__scalp_contour_radius(bs, th);
    hair__sincos(th, &sn, &cs);
    sc->center[0] = clamp01(bs->center[0] + rr * cs);
    sc->center[1] = clamp01(bs->center[1] + rr * sn);
    sc->radius = ds->radius * scalp_ratio;
    for (j = 0; j < HAIR__CS; j++) sc->offsets[j] = ds->offsets[j] * scalp_ratio;
    hair__scalp_contour_box(sc);
    /* GC: the source's, moved onto B by update (root on the scalp, eq. 5),
     * contours scaled */
    *g = ctx->gcs[src];
    ctx->nodes[s].curl = ctx->nodes[src].curl; /* style parameters, copied */
    ctx->nodes[s].frizz = ctx->nodes[src].frizz;
    hair__follow(ctx, b, bd, 0, 0, g);
    hair__scalp_eval(ctx, sc->center[0], sc->center[1], g->points[0], 0, 0);
    for (k = 0; k < K; k++) {
        g->radius[k] *= world_ratio;
        for (j = 0; j < HAIR__CS; j++) g->offsets[k][j] *= world_ratio;
    }
    hair__gc_keep_out(ctx, g); /* §5.4: pasted skeletons too */
    hair__link_child(ctx, parent, s);
    hair__gc_frames(ctx, s);
}

hair_result hair_cluster_paste(hair_ctx *ctx, hair_cluster source, const hair_cluster *targets, uint32_t count)
{
    uint32_t a, i, j, below_a, freed = 0;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_paste")) != HAIR_OK) return r;
    if (ctx->desc.flags & HAIR_CTX_RUNTIME)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_cluster_paste: the context was made with HAIR_CTX_RUNTIME, which holds no paste bindings");
    if ((r = hair__check_cluster(ctx, source, &a)) != HAIR_OK) return r;
    if (!targets || !count) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_paste: no targets");
    if (count > ctx->desc.max_clusters) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_paste: count = %u is too large", count);
    for (i = 0; i < count; i++) {
        uint32_t b;
        if ((r = hair__check_cluster(ctx, targets[i], &b)) != HAIR_OK) return r;
        if (b == a) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_paste: targets[%u] is the source", i);
        if (hair__is_ancestor(ctx, a, b)) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_paste: targets[%u] is a descendant of the source", i);
        if (hair__is_ancestor(ctx, b, a)) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_paste: targets[%u] is an ancestor of the source", i);
        for (j = 0; j < i; j++) {
            uint32_t o = hair__slot_of(ctx, targets[j]);
            if (o == b || hair__is_ancestor(ctx, o, b) || hair__is_ancestor(ctx, b, o))
                return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_paste: targets[%u] and targets[%u] are the same or on one branch", j, i);
        }
        freed += count_below(ctx, b);
    }
    below_a = count_below(ctx, a);
    if ((uint64_t)ctx->live - freed + (uint64_t)below_a * count > ctx->desc.max_clusters)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_cluster_paste: %u copies of %u clusters do not fit (%u of %u in use, %u freed)", count,
                          below_a, ctx->live, ctx->desc.max_clusters, freed);

    {
        /* the copies carry the source's curls under each target's: their
         * strands must still sample every turn (curl.c) */
        const float limit = (float)ctx->strands.segments / HAIR__CURL_SEGMENTS_PER_TURN;
        for (i = 0; i < count; i++) {
            /* summed from the root down, the target's ancestors then the
             * source's curl (the target's after pasting) and its sub-tree's */
            const float above = hair__curl_rate_to(ctx, ctx->nodes[hair__slot_of(ctx, targets[i])].parent);
            const float rate = hair__curl_worst_below(ctx, a, above + hair__curl_rate(&ctx->nodes[a].curl));
            if (rate > limit)
                return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT,
                                  "hair_cluster_paste: under targets[%u] the source's curls wind %g turns per unit of length, more than the %u segments "
                                  "of a strand hold (%g)",
                                  i, (double)rate, ctx->strands.segments, (double)limit);
        }
    }
    hair__journal_open(ctx, HAIR__REC_TOPOLOGY);
    hair__bind_descendants(ctx, a);
    /* every target's old sub-tree is freed before any copy is made, so no
     * step needs more clusters than the end (checked above) */
    for (i = 0; i < count; i++) {
        uint32_t b = hair__slot_of(ctx, targets[i]), k;
        const hair_gc *ga = &ctx->gcs[a];
        hair_gc *gb = &ctx->gcs[b];
        hair__touch(ctx, b);
        for (k = 0; k < ctx->K; k++) {
            gb->scale_n[k] = ga->scale_n[k];
            gb->scale_b[k] = ga->scale_b[k];
            gb->twist[k] = ga->twist[k];
        }
        ctx->nodes[b].curl = ctx->nodes[a].curl; /* the curl is the style too (curl.c) */
        ctx->nodes[b].frizz = ctx->nodes[a].frizz;
        hair__gc_frames(ctx, b);
        hair__free_descendants(ctx, b);
    }
    for (i = 0; i < count; i++) {
        uint32_t b = hair__slot_of(ctx, targets[i]);
        float world_ratio = mean_radius(&ctx->gcs[b], ctx->K) / mean_radius(&ctx->gcs[a], ctx->K);
        float scalp_ratio = ctx->scalp_contours[b].radius / ctx->scalp_contours[a].radius;
        for (j = 0; j < ctx->bound_count; j++) recreate(ctx, a, b, j, world_ratio, scalp_ratio);
        hair__mark_subtree_dirty(ctx, b);
    }
    hair__drop_stale_binders(ctx);
    hair__journal_close(ctx);
    ctx->owners_dirty = 1;
    return HAIR_OK;
}
