/*
 * The model as a whole (paper §3: the hair tree over the scalp and the
 * strands it generates): clearing it, its hash (FNV-1a over everything
 * that defines it: random state, seed, scalp grid, strand settings and
 * every live slot's links, colour, name, frizz, GC and scalp contour; model files
 * and the tests compare models by it) and its counts.
 */
#include "context.h"
#include "journal.h"
#include "tree.h"

void hair_model_clear(hair_ctx *ctx)
{
    if (!ctx || ctx->update_open || ctx->edit_open || ctx->brush_open) return;
    hair__tree_reset(ctx);
    hair__journal_reset(ctx);
    if (ctx->root_count) { /* a bald model samples its roots again (roots.c) */
        ctx->root_count = 0;
        ctx->roots_dirty = 1;
    }
    ctx->owners_dirty = 1;
    ctx->message[0] = '\0';
}

/* FNV-1a over n bytes, continuing from h. */
static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= b[i];
        h *= 0x100000001B3ull;
    }
    return h;
}

uint64_t hair_model_hash(const hair_ctx *ctx)
{
    uint64_t h = 0xCBF29CE484222325ull;
    uint32_t i, K;
    if (!ctx) return 0;
    K = ctx->K;
    h = fnv(h, &ctx->rng, sizeof ctx->rng);
    h = fnv(h, &ctx->seed, sizeof ctx->seed);
    h = fnv(h, &ctx->scalp_cols, sizeof ctx->scalp_cols);
    h = fnv(h, &ctx->scalp_rows, sizeof ctx->scalp_rows);
    h = fnv(h, ctx->scalp_points, sizeof(float) * 3 * ctx->scalp_cols * ctx->scalp_rows);
    h = fnv(h, &ctx->strands, sizeof ctx->strands);
    h = fnv(h, &ctx->first_root, sizeof ctx->first_root);
    if (ctx->root_count) { /* explicit roots (roots.c); models with sampled roots hash as they always did */
        const size_t n = ctx->root_count;
        h = fnv(h, &ctx->root_count, sizeof ctx->root_count);
        h = fnv(h, ctx->root_uv, sizeof(float) * 2 * n);
        h = fnv(h, ctx->root_eta, sizeof(float) * n);
        h = fnv(h, ctx->root_r, sizeof(float) * n);
        h = fnv(h, ctx->root_theta, sizeof(float) * n);
        h = fnv(h, ctx->root_owner, sizeof(uint32_t) * n);
    }
    for (i = 0; i < ctx->desc.max_clusters; i++) {
        const hair__node *n = &ctx->nodes[i];
        const hair_gc *g = &ctx->gcs[i];
        const hair__scalp_contour *sc = &ctx->scalp_contours[i];
        uint32_t topo[9];
        if (!(n->flags & HAIR__NODE_ALIVE)) continue;
        topo[0] = i; topo[1] = n->parent; topo[2] = n->first_child; topo[3] = n->next_sibling;
        topo[4] = n->prev_sibling; topo[5] = n->depth; topo[6] = n->children; topo[7] = n->temp_binder; topo[8] = n->has_color;
        h = fnv(h, topo, sizeof topo);
        if (n->has_color) h = fnv(h, n->color, sizeof n->color);
        if (n->name[0]) h = fnv(h, n->name, sizeof n->name);
        if (n->curl.turns != 0 || n->curl.radius > 0) h = fnv(h, &n->curl, sizeof n->curl);
        if (n->frizz.frequency > 0) h = fnv(h, &n->frizz, sizeof n->frizz);
        h = fnv(h, g->points, sizeof(float) * 3 * K);
        h = fnv(h, g->radius, sizeof(float) * K);
        h = fnv(h, g->offsets, sizeof(float) * HAIR__CS * K);
        h = fnv(h, g->scale_n, sizeof(float) * K);
        h = fnv(h, g->scale_b, sizeof(float) * K);
        h = fnv(h, g->twist, sizeof(float) * K);
        h = fnv(h, g->normal0, sizeof g->normal0);
        h = fnv(h, sc->center, sizeof sc->center);
        h = fnv(h, &sc->radius, sizeof sc->radius);
        h = fnv(h, sc->offsets, sizeof sc->offsets);
    }
    return h;
}

void hair_model_get_stats(const hair_ctx *ctx, hair_model_stats *out)
{
    uint32_t i;
    if (!out) return;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (!ctx) return;
    for (i = 0; i < ctx->desc.max_clusters; i++) {
        const hair__node *n = &ctx->nodes[i];
        if (!(n->flags & HAIR__NODE_ALIVE)) continue;
        out->clusters++;
        if (n->parent == HAIR__NONE) out->roots++;
        if (n->first_child == HAIR__NONE) {
            out->leaves++;
            if (n->flags & HAIR__NODE_DIRTY) out->dirty_clusters++;
        }
        if (n->depth > out->max_depth) out->max_depth = n->depth;
    }
    out->strands = ctx->strands.count;
    out->owned_strands = ctx->owned;
    out->segments = ctx->strands.segments;
}
