/*
 * The long cuts of the gallery: default, bangs, curly (Figure 1) and
 * layered (Figure 18). Each root is combed from a side part and falls
 * along the head (hang.c) to where the cut ends it; its cross-section lies
 * flat on the head as a layer of hair does, thicker toward the ends. The
 * finish edits the built tree as an artist would.
 *
 * The silhouettes they are made after (reference photographs of each cut,
 * front and back):
 *   default  a natural shoulder-length cut: a side part, the hair lying
 *            close over the crown and falling straight past the ears to
 *            the shoulders, framing the face; from the back a rounded
 *            crown over a straight fall; ends wispy, not a ruled line
 *   bangs    the same cut with a full fringe: the front combed forward
 *            over the forehead and cut straight just above the brows
 *   curly    long curly hair, ringlets at two scales (Figure 1, step 3)
 *   layered  a long layered cut (Figure 18's complexity: 930 clusters at
 *            three levels): short layers on top ending at the chin, longer
 *            ones under them past the shoulders, the face-framing front
 *            layers shortest, every end flicked out a little
 */
#include "style.h"
#include "tree.h"
#include "vec.h"

/* How a long cut combs and cuts a root. Lengths in head radii. */
typedef struct long_cut {
    float part;     /* the part's x from the head's centre (+x: the head's left) */
    float sweep;    /* how far the hair ahead of the crown is combed sideways, off the face */
    float back;     /* how far it is combed back */
    float level;    /* the ends' height below the head's centre */
    float jitter;   /* random spread of the ends */
    float droop;    /* per cm */
    float face;     /* the face framed this far to either side (hang.h) */
    float layer[2]; /* S_B at the root and the tip: the layer's depth over its width */
    float clear;    /* the skeleton's clearance, in the cross-section's depth at the tip: the
                       children spread past it (rho_world > 1), so more than 1 */
} long_cut;

/* The shoulder-length cut every long style starts from. */
static const long_cut natural = {0.3f, 1.2f, 0.3f, 2.05f, 0.5f, 0.3f, 0.7f, {0.25f, 0.3f}, 1.2f};
/* Curls turn the cross-section round: no flat layer, held off the head by its radius. */
static const long_cut curls = {0.3f, 1.2f, 0.3f, 2.0f, 0.5f, 0.3f, 0.7f, {1.0f, 1.0f}, 1.3f};
/* A fringe: combed forward and down over the forehead, ending above the brows. */
static const long_cut fringe = {0.0f, 0.0f, 0.0f, -0.05f, 0.08f, 0.25f, 0.0f, {0.25f, 0.3f}, 1.7f};

static float clamp01(float x)
{
    return x < 0 ? 0 : (x > 1 ? 1 : x);
}

static void lay_root(hair_ctx *ctx, const hair__root_at *at, hair_gc *g, const long_cut *cut, float level, int forward)
{
    const hair__head *h = at->head;
    hair__hang_desc hd;
    float q[3], front, side;
    hair__head_local(h, g->points[0], q);
    /* the part runs back from the hairline and bends away toward the
     * crown, so that the hair there all sweeps one way: no whorl */
    side = q[0] > cut->part + 2.0f * (q[2] < 0.25f ? 0.25f - q[2] : 0.0f) ? 1.0f : -1.0f;
    /* 1 ahead of the crown, 0 behind it */
    front = clamp01((q[2] + 0.35f) / 0.45f);
    memset(&hd, 0, sizeof hd);
    if (forward) {
        hd.comb[2] = 1.0f;
    } else {
        /* from the part, ahead of the crown combed sideways off the face,
         * behind it combed back: one flow over the crown */
        hd.comb[0] = side * cut->sweep * front;
        hd.comb[2] = -(cut->back + (1.0f - cut->back) * (1.0f - front));
    }
    hd.gravity[1] = -1.0f;
    hd.gravity[2] = -0.1f;
    hd.length = 4.0f * h->radius;
    hd.has_level = 1;
    hd.level = h->center[1] - (level + cut->jitter * (hair__rng_unit(&ctx->rng) - 0.5f)) * h->radius;
    hd.droop = cut->droop * (0.8f + 0.4f * hair__rng_unit(&ctx->rng));
    hd.stiff = 1.0f;
    hd.press = 0.4f;
    hd.hold = 0.8f;
    hd.lift = 0.2f;
    hd.face = cut->face;
    hd.layer[0] = cut->layer[0];
    hd.layer[1] = cut->layer[1];
    /* the inner side of the layer near the scalp */
    hd.clearance = cut->clear * cut->layer[1] * g->radius[0];
    hd.first = g->radius[0]; /* past the footprint: appendix A's contour radius */
    hair__hang(ctx, h, g, &hd);
    if (forward) {
        /* a fringe is one curtain: each root's a little wider than its
         * footprint, so the next root's overlaps it */
        uint32_t k;
        for (k = 1; k < ctx->K; k++) g->scale_n[k] *= 1.35f;
    }
}

/* Whether a root at q (head radii) is in the fringe: the front of the top. */
static int in_fringe(const float q[3])
{
    return q[2] > 0.45f && q[1] > 0.35f && q[0] > -0.55f && q[0] < 0.55f;
}

/* The layered cut's length at q: the crown's layer shortest, every layer
 * under it longer, the front shorter still to frame the face. */
static float layered_level(const float q[3])
{
    return 1.25f + 1.3f * clamp01(0.7f - q[1]) - 0.35f * clamp01(q[2]);
}

void hair__long_root(hair_ctx *ctx, int32_t style, const hair__root_at *at, hair_gc *g)
{
    float q[3];
    hair__head_local(at->head, g->points[0], q);
    if (style == HAIR_STYLE_BANGS && in_fringe(q)) lay_root(ctx, at, g, &fringe, fringe.level, 1);
    else if (style == HAIR_STYLE_LAYERED) lay_root(ctx, at, g, &natural, layered_level(q), 0);
    else if (style == HAIR_STYLE_CURLY) lay_root(ctx, at, g, &curls, curls.level, 0);
    else lay_root(ctx, at, g, &natural, natural.level, 0);
}

/* The layered cut's ends flicked out: the last control points of every
 * middle cluster moved away from the head with the edit tools (§5.1), its
 * leaves following. */
static hair_result flick_ends(hair_ctx *ctx, const hair__head *h)
{
    hair_edit_desc ed;
    uint32_t s;
    hair_result r;
    hair_edit_desc_init(&ed);
    ed.control_point = ctx->K - 1;
    ed.falloff = 2.0f;
    /* edits make and delete no cluster: the slots can be walked as they are */
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        const hair_cluster c = hair__handle_of(ctx, s);
        hair_gc g;
        float out[3], len;
        if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE) || ctx->nodes[s].depth != 1) continue;
        hair_cluster_get_gc(ctx, c, &g);
        hair__head_distance(h, g.points[ctx->K - 1], out);
        out[1] = 0; /* outward, level */
        len = hair__normalize3(out);
        if (!(len > 0)) continue;
        len = 1.5f + hair__rng_unit(&ctx->rng);
        if ((r = hair_edit_begin(ctx, c, &ed)) != HAIR_OK) return r;
        if ((r = hair_edit_move(ctx, len * out[0], 0.8f, len * out[2])) != HAIR_OK) return r;
        if ((r = hair_edit_end(ctx)) != HAIR_OK) return r;
    }
    return HAIR_OK;
}

/* Curly: every root, then every middle cluster, curled, so children
 * spiral around their parent's axis at two scales. A branch winds up to
 * 2.5 / 0.85 + 5 / 0.75 = 9.6 turns per unit of length, which 40 segments
 * draw; fewer segments loosen every curl in proportion. */
static hair_result finish_curly(hair_ctx *ctx)
{
    const float loosen = hair__style_loosen(ctx, 2.5f / 0.85f + 5.0f / 0.75f);
    uint32_t depth, s;
    hair_result r;
    for (depth = 0; depth < 2; depth++)
        for (s = 0; s < ctx->desc.max_clusters; s++) {
            if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE) || ctx->nodes[s].depth != depth) continue;
            r = depth == 0 ? hair__style_curl(ctx, hair__handle_of(ctx, s), loosen * (1.5f + hair__rng_unit(&ctx->rng)), 0.15f, 0)
                           : hair__style_curl(ctx, hair__handle_of(ctx, s), loosen * (3.0f + 2.0f * hair__rng_unit(&ctx->rng)), 0.25f, 0);
            if (r) return r;
        }
    return HAIR_OK;
}

hair_result hair__long_finish(hair_ctx *ctx, int32_t style, const hair__head *h)
{
    hair_result r;
    if (style == HAIR_STYLE_CURLY && (r = finish_curly(ctx)) != HAIR_OK) return r;
    if (style == HAIR_STYLE_LAYERED && (r = flick_ends(ctx, h)) != HAIR_OK) return r;
    /* the leaves end in points, not a blunt line */
    return hair__style_pinch_leaves(ctx, 0.45f, ctx->K / 2);
}
