/*
 * What the styles of the gallery share (style.h): the clusters of one
 * depth, a curl, a taper, pinched leaves, and the head's frame. Each is an
 * edit an artist makes through the public editing calls (§5.1).
 */
#include "style.h"
#include "curl.h"
#include "tree.h"
#include "vec.h"

uint32_t hair__clusters_at_depth(const hair_ctx *ctx, uint32_t depth, hair_cluster *out, uint32_t cap)
{
    uint32_t s, n = 0;
    for (s = 0; s < ctx->desc.max_clusters && n < cap; s++)
        if ((ctx->nodes[s].flags & HAIR__NODE_ALIVE) && ctx->nodes[s].depth == depth) out[n++] = hair__handle_of(ctx, s);
    return n;
}

hair_result hair__style_curl(hair_ctx *ctx, hair_cluster c, float turns, float ramp, float radius)
{
    hair_curl_desc d;
    hair_gc g;
    hair_result r;
    if ((r = hair_cluster_get_gc(ctx, c, &g)) != HAIR_OK) return r;
    hair_curl_desc_init(&d);
    d.turns = turns;
    /* the curl starts where the cluster's frame is turned now, so its
     * strands leave their roots on the scalp as they did */
    d.phase = g.twist[0];
    d.ramp = ramp;
    d.radius = radius;
    return hair_cluster_curl(ctx, c, &d);
}

float hair__style_loosen(const hair_ctx *ctx, float turns_per_length)
{
    /* 2% below the limit, so no rounding in the branch's sum of rates
     * (curl.c) can push a curl over it */
    const float most = 0.98f * (float)ctx->strands.segments / HAIR__CURL_SEGMENTS_PER_TURN;
    return turns_per_length <= most ? 1.0f : most / turns_per_length;
}

hair_result hair__style_taper(hair_ctx *ctx, hair_cluster c, float tip)
{
    hair_edit_desc ed;
    hair_result r;
    hair_edit_desc_init(&ed);
    ed.control_point = ctx->K - 1;
    ed.falloff = (float)(ctx->K - 2);
    if ((r = hair_edit_begin(ctx, c, &ed)) != HAIR_OK) return r;
    if ((r = hair_edit_scale(ctx, tip, tip, 1.0f)) != HAIR_OK) {
        hair_edit_cancel(ctx);
        return r;
    }
    return hair_edit_end(ctx);
}

hair_result hair__style_pinch_leaves(hair_ctx *ctx, float tip, uint32_t from)
{
    const uint32_t K = ctx->K;
    uint32_t s, k;
    hair_result r;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        hair_gc g;
        if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE) || ctx->nodes[s].first_child != HAIR__NONE) continue;
        if ((r = hair_cluster_get_gc(ctx, hair__handle_of(ctx, s), &g)) != HAIR_OK) return r;
        for (k = from + 1; k < K; k++) {
            const float t = (float)(k - from) / (float)(K - 1 - from), f = 1.0f - (1.0f - tip) * t * t;
            g.scale_n[k] *= f;
            g.scale_b[k] *= f;
        }
        if ((r = hair_cluster_set_gc(ctx, hair__handle_of(ctx, s), &g)) != HAIR_OK) return r;
    }
    return HAIR_OK;
}

void hair__head_local(const hair__head *h, const float p[3], float out[3])
{
    int c;
    for (c = 0; c < 3; c++) out[c] = (p[c] - h->center[c]) / h->radius;
}
