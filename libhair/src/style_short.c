/*
 * The short cut of the gallery: spikes (Figure 21, "short spikes"), made
 * after photographs of a gelled spiky crop: from the front a crest of
 * chunky spikes over the top, standing up and leaning back, a few
 * centimetres long; the sides and the back cut short and lying close, so
 * the head keeps its shape (no porcupine of needles all round it). Each
 * root leaves the head leaning back along it; every middle cluster is
 * pinched to a point (a spike of six leaves), its tip bent a little.
 */
#include "style.h"
#include "tree.h"
#include "vec.h"

/* How much a root at p stands up: 1 over the top of the head (where its
 * normal points up, whatever the head's shape), 0 down the sides and back. */
static float standing(const hair__head *h, const float p[3])
{
    float n[3], top;
    hair__head_distance(h, p, n);
    top = (n[1] - (n[2] > -0.3f ? 0.55f : 0.65f)) / 0.3f;
    return top < 0 ? 0 : (top > 1 ? 1 : top);
}

void hair__spikes_root(hair_ctx *ctx, const hair__root_at *at, hair_gc *g)
{
    const hair__head *h = at->head;
    hair__hang_desc hd;
    const float up = standing(h, g->points[0]);
    memset(&hd, 0, sizeof hd);
    /* on top they stand off the head, leaning back; on the sides and back
     * they lie down along it, short */
    /* down the back each row lies over the next one's roots */
    hd.length = (5.5f + 0.5f * up) * (0.85f + 0.3f * hair__rng_unit(&ctx->rng));
    hd.lift = 0.1f + 1.8f * up;
    hd.comb[2] = -1.0f;
    hd.gravity[1] = -1.0f;
    hd.gravity[2] = -0.3f;
    hd.droop = 0.05f + 0.3f * (1.0f - up);
    hd.press = 0.8f * (1.0f - up);
    hd.hold = 0.5f;
    hd.layer[0] = 0.25f + 0.5f * up;
    hd.layer[1] = 0.3f + 0.6f * up;
    /* the cross-section's inner side on the head */
    hd.clearance = 0.3f + hd.layer[1] * g->radius[0];
    hd.first = g->radius[0]; /* past the footprint: appendix A's contour radius */
    hair__hang(ctx, h, g, &hd);
}

/* Every middle cluster on top pinched to a point, its leaves with it: a
 * spike; down the sides and back only narrowed, so they cover the head. */
hair_result hair__spikes_finish(hair_ctx *ctx, const hair__head *h)
{
    uint32_t s;
    hair_result r;
    /* edits make and delete no cluster: the slots can be walked as they are */
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        float up;
        if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE) || ctx->nodes[s].depth == 0) continue;
        up = standing(h, ctx->gcs[s].points[0]);
        if (ctx->nodes[s].depth == 1) r = hair__style_taper(ctx, hair__handle_of(ctx, s), 0.8f - 0.68f * up);
        else r = hair__style_taper(ctx, hair__handle_of(ctx, s), 0.5f - 0.1f * up);
        if (r != HAIR_OK) return r;
    }
    return HAIR_OK;
}
