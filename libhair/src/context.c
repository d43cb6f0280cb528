/*
 * The context's life cycle: its configuration (hair_ctx_desc resolved to
 * defaults and checked), the layout of every pool inside the caller's
 * block (docs/architecture.md, "Memory"), and hair_ctx_init, which carves
 * the pools and brings every module to its initial state: an empty tree,
 * the default scalp, no density map or partings, the default strand settings and the weight tables of
 * strand resampling and GC tabulation (§8); and hair_ctx_desc_for_model,
 * the smallest configuration for a model file (an engine's runtime
 * context). It sits at the top of the layers because it calls into all of
 * them.
 */
#include "context.h"
#include "density.h"
#include "gc.h"
#include "parting.h"
#include "scalp.h"
#include "strand.h"
#include "tree.h"

/* ---- configuration and layout ----------------------------------------------- */

void hair_ctx_desc_init(hair_ctx_desc *desc)
{
    if (!desc) return;
    memset(desc, 0, sizeof *desc);
    desc->struct_size = (uint32_t)sizeof *desc;
}

/* Copies what the caller's (possibly older) struct holds, fills defaults and
 * checks ranges. Returns 0 on success or a static description of the fault. */
static const char *resolve_desc(const hair_ctx_desc *in, hair_ctx_desc *d)
{
    if (!in) return "desc is NULL";
    if (in->struct_size < 8 || in->struct_size > 4096) return "desc.struct_size is not set (call hair_ctx_desc_init)";
    memset(d, 0, sizeof *d);
    memcpy(d, in, in->struct_size < sizeof *d ? in->struct_size : sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    if (!d->max_clusters) d->max_clusters = 4096;
    if (!d->max_strands) d->max_strands = 20000;
    if (!d->max_segments) d->max_segments = 64;
    if (!d->control_points) d->control_points = 8;
    if (!d->seed) d->seed = 1;
    if (d->max_clusters > 65535) return "desc.max_clusters is above 65535";
    if (d->max_strands > (1u << 22)) return "desc.max_strands is above 4194304";
    if (d->max_segments > HAIR_MAX_SEGMENTS) return "desc.max_segments is above 256";
    if (d->control_points < HAIR_MIN_CONTROL_POINTS || d->control_points > HAIR_MAX_CONTROL_POINTS)
        return "desc.control_points is outside 4..16";
    if (!d->undo_bytes) d->undo_bytes = 4u << 20;
    if (d->undo_bytes > (1u << 30) && d->undo_bytes != HAIR_UNDO_DISABLED) return "desc.undo_bytes is above 1 GiB";
    if (d->flags & ~HAIR_CTX_RUNTIME) return "desc.flags has bits that are not HAIR_CTX_*";
    if (d->reserved) return "desc.reserved must be 0";
    return 0;
}

/* Lays every pool out after the context struct. With ctx == NULL only
 * counts; returns the bytes needed from an aligned start. With
 * HAIR_DEBUG_GUARDS a guard of HAIR__GUARD_BYTES follows the struct and
 * every pool, its place noted in ctx. */
static size_t layout(const hair_ctx_desc *d, hair_ctx *ctx)
{
    size_t at = 0;
    unsigned char *base = (unsigned char *)ctx;
    size_t C = d->max_clusters, S = d->max_strands, K = d->control_points;
    size_t V = d->max_segments + 1;
    /* an engine's runtime context edits nothing with bind/update or
     * brushes: no followers' bindings, no paste, no stroke's clusters
     * (edit.c, paste.c, brush.c refuse) */
    const size_t edits = (d->flags & HAIR_CTX_RUNTIME) ? 0 : C;
#ifdef HAIR_DEBUG_GUARDS
#define HAIR__GUARD(after)                                                \
    do {                                                                  \
        if (ctx && ctx->guard_count < HAIR__GUARD_MAX) {                  \
            ctx->guard_at[ctx->guard_count] = at;                         \
            ctx->guard_after[ctx->guard_count++] = after;                 \
        }                                                                 \
        at += HAIR__GUARD_BYTES;                                          \
    } while (0)
#else
#define HAIR__GUARD(after) ((void)0)
#endif
#define HAIR__CARVE(field, type, count)                                   \
    do {                                                                  \
        at = (at + HAIR__ALIGN - 1) & ~(size_t)(HAIR__ALIGN - 1);         \
        if (ctx) ctx->field = (type *)(void *)(base + at);                \
        at += sizeof(type) * (size_t)(count);                             \
        HAIR__GUARD(#field);                                              \
    } while (0)
    at = sizeof(hair_ctx);
    HAIR__GUARD("struct hair_ctx");
    HAIR__CARVE(nodes, hair__node, C);
    HAIR__CARVE(gcs, hair_gc, C);
    HAIR__CARVE(scalp_contours, hair__scalp_contour, C);
    HAIR__CARVE(frames, float, C * ((K - 1) * HAIR__RMF_SUBSTEPS + 1) * HAIR__FRAME_FLOATS);
    HAIR__CARVE(stack, uint32_t, C);
    HAIR__CARVE(visit, uint32_t, C);
    HAIR__CARVE(frames_todo, uint32_t, C);
    HAIR__CARVE(frames_made, unsigned char, C);
    HAIR__CARVE(bound_slots, uint32_t, edits);
    HAIR__CARVE(slot_map, uint32_t, C);
    HAIR__CARVE(bound, hair__bound, edits * (K + 1));
    HAIR__CARVE(brush_slots, uint32_t, edits);
    HAIR__CARVE(brush_bound_at, uint32_t, edits ? edits + 1 : 0);
    HAIR__CARVE(brush_mirror, uint32_t, edits);
    HAIR__CARVE(brush_mirror_done, uint32_t, edits);
    HAIR__CARVE(brush_unmirrored, uint32_t, edits);
    HAIR__CARVE(journal, unsigned char, d->undo_bytes == HAIR_UNDO_DISABLED ? 0 : d->undo_bytes);
    HAIR__CARVE(sample_uv, float, S * 2);
    HAIR__CARVE(sample_root, float, S * 3);
    HAIR__CARVE(sample_xi, float, S);
    HAIR__CARVE(tmp_owner, uint32_t, S);
    HAIR__CARVE(tmp_r, float, S);
    HAIR__CARVE(tmp_theta, float, S);
    HAIR__CARVE(out_sample, uint32_t, S);
    HAIR__CARVE(out_owner, uint32_t, S);
    HAIR__CARVE(out_root, float, S * 3);
    HAIR__CARVE(out_r, float, S);
    HAIR__CARVE(out_cos, float, S);
    HAIR__CARVE(out_sin, float, S);
    HAIR__CARVE(out_theta, float, S);
    HAIR__CARVE(out_eta, float, S);
    HAIR__CARVE(root_uv, float, S * 2);
    HAIR__CARVE(root_eta, float, S);
    HAIR__CARVE(root_r, float, S);
    HAIR__CARVE(root_theta, float, S);
    HAIR__CARVE(root_owner, uint32_t, S);
    HAIR__CARVE(positions, float, S * V * 3);
    HAIR__CARVE(resample, float, V * 16);
    HAIR__CARVE(table_weights, float, (size_t)hair__table_samples((uint32_t)K) * HAIR__TW_ROW);
    HAIR__CARVE(density, float, HAIR__DENSITY_N * HAIR__DENSITY_N);
    /* a density stroke's start and weights: none in a runtime context,
     * which paints nothing (the map itself is model state) */
    HAIR__CARVE(density_start, float, edits ? HAIR__DENSITY_N * HAIR__DENSITY_N : 0);
    HAIR__CARVE(density_weight, float, edits ? HAIR__DENSITY_N * HAIR__DENSITY_N : 0);
    HAIR__CARVE(partings, hair__parting, HAIR_MAX_PARTINGS);
#undef HAIR__CARVE
#undef HAIR__GUARD
    return at;
}

/* ---- guard words (HAIR_DEBUG_GUARDS) ------------------------------------------ */

int hair__guards_built(void)
{
#ifdef HAIR_DEBUG_GUARDS
    return 1;
#else
    return 0;
#endif
}

#ifdef HAIR_DEBUG_GUARDS
/* The byte a guard holds at offset `at` of the block: different for every
 * place, so a pool copied over its neighbour's guard is seen too. */
static unsigned char guard_byte(size_t at)
{
    uint32_t x = (uint32_t)at * 0x9E3779B1u;
    return (unsigned char)((x >> 24) ^ 0xA5u);
}

static void guards_fill(hair_ctx *ctx)
{
    unsigned char *base = (unsigned char *)ctx;
    uint32_t g, i;
    for (g = 0; g < ctx->guard_count; g++)
        for (i = 0; i < HAIR__GUARD_BYTES; i++) base[ctx->guard_at[g] + i] = guard_byte(ctx->guard_at[g] + i);
}
#endif

hair_result hair__guards_check(const hair_ctx *ctx, char *msg, size_t cap)
{
#ifdef HAIR_DEBUG_GUARDS
    const unsigned char *base = (const unsigned char *)ctx;
    uint32_t g, i;
    if (!ctx || ctx->magic != HAIR__MAGIC) return HAIR_OK;
    for (g = 0; g < ctx->guard_count; g++)
        for (i = 0; i < HAIR__GUARD_BYTES; i++)
            if (base[ctx->guard_at[g] + i] != guard_byte(ctx->guard_at[g] + i))
                return hair__fail(msg, cap, HAIR_E_MEMORY, "the guard after %s is overwritten (byte %u of %u): a write ran past the end of %s",
                                  ctx->guard_after[g], i, (unsigned)HAIR__GUARD_BYTES, ctx->guard_after[g]);
    return HAIR_OK;
#else
    (void)ctx;
    if (msg && cap) msg[0] = '\0';
    return HAIR_OK;
#endif
}

const char *hair_ctx_desc_error(const hair_ctx_desc *desc)
{
    hair_ctx_desc d;
    return resolve_desc(desc, &d);
}

size_t hair_ctx_size(const hair_ctx_desc *desc)
{
    hair_ctx_desc d;
    if (resolve_desc(desc, &d)) return 0;
    return layout(&d, 0) + HAIR__ALIGN; /* room to align an arbitrary block */
}

/* Every module's initial state, in a context whose pools are carved: the
 * order is the one the modules depend on (the tree before the scalp marks
 * roots dirty, the strand settings before their resampling weights). */
static void init_modules(hair_ctx *ctx)
{
    const hair_ctx_desc *d = &ctx->desc;
    hair_strand_desc sd;
    hair__rng_seed(&ctx->rng, d->seed);
    memset(ctx->nodes, 0, sizeof(hair__node) * d->max_clusters);
    memset(ctx->frames_made, 0, d->max_clusters);
    memset(ctx->visit, 0, sizeof(uint32_t) * d->max_clusters);
    ctx->visit_stamp = 0;
    hair__tree_reset(ctx);
    hair__density_reset(ctx);
    hair__partings_reset(ctx);
    hair__scalp_default(ctx);
    hair_strand_desc_init(&sd);
    if (sd.count > d->max_strands) sd.count = d->max_strands;
    if (sd.segments > d->max_segments) sd.segments = d->max_segments;
    ctx->strands = sd;
    ctx->sampled = 0;
    ctx->owned = 0;
    ctx->roots_dirty = 1;
    ctx->owners_dirty = 1;
    ctx->owners_full = 1;
    hair__strands_resample_weights(ctx);
    hair__gc_table_weights(ctx);
}

hair_result hair_ctx_init(const hair_ctx_desc *desc, void *mem, size_t bytes, hair_ctx **out)
{
    hair_ctx_desc d;
    size_t pad;
    hair_ctx *ctx;
    if (out) *out = 0;
    if (!out || !mem || resolve_desc(desc, &d)) return HAIR_E_ARGUMENT;
    pad = (HAIR__ALIGN - ((uintptr_t)mem & (HAIR__ALIGN - 1))) & (HAIR__ALIGN - 1);
    if (bytes < layout(&d, 0) + pad) return HAIR_E_MEMORY;
    ctx = (hair_ctx *)(void *)((unsigned char *)mem + pad);
    memset(ctx, 0, sizeof *ctx);
    layout(&d, ctx);
#ifdef HAIR_DEBUG_GUARDS
    guards_fill(ctx);
#endif
    ctx->magic = HAIR__MAGIC;
    ctx->desc = d;
    ctx->K = d.control_points;
    ctx->journal_bytes = d.undo_bytes == HAIR_UNDO_DISABLED ? 0 : d.undo_bytes;
    ctx->table_samples = hair__table_samples(ctx->K);
    ctx->seed = d.seed;
    init_modules(ctx);
    *out = ctx;
    return HAIR_OK;
}

void hair_ctx_get_desc(const hair_ctx *ctx, hair_ctx_desc *out)
{
    if (ctx && out) *out = ctx->desc;
}

/* The smallest context for a model file (an engine's runtime context):
 * what hair_model_probe says the file needs. */
hair_result hair_ctx_desc_for_model(const void *buf, size_t len, hair_ctx_desc *out, char *message, size_t message_cap)
{
    hair_model_file_info info;
    hair_result r;
    if (!out) return HAIR_E_ARGUMENT;
    hair_ctx_desc_init(out);
    hair_model_file_info_init(&info);
    if ((r = hair_model_probe(buf, len, &info, message, message_cap)) != HAIR_OK) return r;
    out->max_clusters = info.min_max_clusters ? info.min_max_clusters : 1;
    out->max_strands = info.strands ? info.strands : 1;
    out->max_segments = info.segments ? info.segments : 1;
    out->control_points = info.control_points;
    out->undo_bytes = HAIR_UNDO_DISABLED;
    out->seed = info.seed ? info.seed : 1;
    out->flags = HAIR_CTX_RUNTIME;
    return HAIR_OK;
}

