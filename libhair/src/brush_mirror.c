/*
 * Mirrored strokes (hair_brush_desc.symmetry; the stroke engine is
 * brush.c, the plane and the mirror of a cluster symmetry.c): each brushed
 * cluster's mirror looked up once per stroke, the clusters found without
 * one listed for the caller, and a sample or a cut region reflected through
 * the sagittal plane.
 *
 * ctx->brush_mirror holds, per slot, what the stroke found: 0 not looked up
 * yet, HAIR__MIRROR_LISTED none and listed in ctx->brush_unmirrored,
 * HAIR__MIRROR_NONE none (not listed: the stroke only came near it), else
 * the mirror's slot + HAIR__MIRROR_BASE. A pair is stored both ways when
 * found, so the two always agree for the rest of the stroke.
 */
#include "brush.h"
#include "symmetry.h"
#include "tree.h"

#define HAIR__MIRROR_LISTED 1u
#define HAIR__MIRROR_NONE 2u
#define HAIR__MIRROR_BASE 3u

void hair__brush_mirror_reset(hair_ctx *ctx)
{
    memset(ctx->brush_mirror, 0, ctx->desc.max_clusters * sizeof ctx->brush_mirror[0]);
    memset(ctx->brush_mirror_done, 0, ctx->desc.max_clusters * sizeof ctx->brush_mirror_done[0]);
    ctx->brush_unmirrored_count = 0;
}

uint32_t hair__brush_mirror(hair_ctx *ctx, uint32_t slot)
{
    uint32_t v = ctx->brush_mirror[slot], m;
    if (v == HAIR__MIRROR_LISTED || v == HAIR__MIRROR_NONE) return HAIR__NONE;
    /* a pair whose other side was since listed is brushed alone */
    if (v) return ctx->brush_mirror[v - HAIR__MIRROR_BASE] == HAIR__MIRROR_LISTED ? HAIR__NONE : v - HAIR__MIRROR_BASE;
    m = hair__mirror_of(ctx, slot);
    if (m == HAIR__NONE) {
        ctx->brush_mirror[slot] = HAIR__MIRROR_NONE;
        return HAIR__NONE;
    }
    ctx->brush_mirror[slot] = m + HAIR__MIRROR_BASE;
    ctx->brush_mirror[m] = slot + HAIR__MIRROR_BASE;
    return m;
}

void hair__brush_unmirrored_add(hair_ctx *ctx, uint32_t slot)
{
    if (ctx->brush_mirror[slot] == HAIR__MIRROR_LISTED) return;
    /* from here on it is brushed alone, whatever its mirror */
    ctx->brush_mirror[slot] = HAIR__MIRROR_LISTED;
    /* each slot is listed once: there is room */
    if (ctx->brush_unmirrored_count < ctx->desc.max_clusters) ctx->brush_unmirrored[ctx->brush_unmirrored_count++] = slot;
}

void hair__brush_mirror_at(const hair_ctx *ctx, const hair__brush_at *at, int self, hair__brush_at *out)
{
    hair__plane pl;
    hair__sagittal_plane(ctx, &pl);
    *out = *at;
    if (self) {
        /* its own mirror: the sample and its reflection at once, once */
        hair__plane_part(&pl, at->drag, out->drag);
        return;
    }
    hair__mirror_point(&pl, at->center, out->center);
    hair__mirror_vector(&pl, at->drag, out->drag);
}

void hair__brush_mirror_region(const hair_ctx *ctx, const hair__cut_region *rg, hair__cut_region *out)
{
    hair__plane pl;
    hair__sagittal_plane(ctx, &pl);
    *out = *rg;
    if (!rg->wedge) {
        hair__mirror_point(&pl, rg->center, out->center);
        return;
    }
    hair__mirror_point(&pl, rg->apex, out->apex);
    hair__mirror_vector(&pl, rg->d0, out->d0);
    hair__mirror_vector(&pl, rg->d1, out->d1);
    /* d0 x d1 of the reflected rays: the reflected normal, turned over */
    hair__mirror_vector(&pl, rg->normal, out->normal);
    out->normal[0] = -out->normal[0];
    out->normal[1] = -out->normal[1];
    out->normal[2] = -out->normal[2];
}

uint32_t hair_brush_unmirrored(const hair_ctx *ctx, hair_cluster *out, uint32_t cap)
{
    uint32_t i, n;
    if (!ctx) return 0;
    /* after a change since the stroke closed the slots may hold others */
    if (!ctx->brush_open && ctx->brush_unmirrored_serial != ctx->change_serial) return 0;
    n = ctx->brush_unmirrored_count;
    for (i = 0; out && i < n && i < cap; i++) out[i] = hair__handle_of(ctx, ctx->brush_unmirrored[i]);
    return n;
}
