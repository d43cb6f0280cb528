/*
 * The built-in example style: the load of the paper's Table 1 (10,000
 * strands of 40 segments, about 30 root clusters subdivided to roughly
 * 1,000 leaves; §8), built from a seed by one call. The bench, the tests,
 * the demo's default style and `builtin:default` all use it.
 *
 * Roots tile the context's scalp (the default one, or one fitted to a
 * head) in a jittered grid of overlapping contours (as a user lays out 10
 * to 30 root clusters first, §7); the style of the gallery (gallery.c)
 * lays each skeleton along the head it finds under the scalp (hang.c) as
 * the root is made; then every root is subdivided twice and the style
 * edits the built tree.
 */
#include "style.h"
#include "roots.h"
#include "scalp.h"
#include "tree.h"

void hair_example_desc_init(hair_example_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->seed = 1;
    d->roots = 30;
    d->children = 6;
    d->strands = 10000;
    d->segments = 40;
    d->style = HAIR_STYLE_DEFAULT;
}

static hair_result add_root(hair_ctx *ctx, int32_t style, const hair__head *head, float u, float v, float radius)
{
    hair_root_desc rd;
    hair__root_at at;
    hair_cluster c;
    hair_gc g;
    hair_result r;
    uint32_t i;
    hair_root_desc_init(&rd);
    rd.contour.center[0] = u;
    rd.contour.center[1] = v;
    rd.contour.radius = radius;
    /* a gently irregular star, smooth around the contour */
    {
        float a1 = 0.12f * (hair__rng_unit(&ctx->rng) - 0.5f), a2 = 0.12f * (hair__rng_unit(&ctx->rng) - 0.5f);
        float ph = HAIR__TWO_PI * hair__rng_unit(&ctx->rng);
        for (i = 0; i < HAIR__CS; i++) {
            float th = HAIR__TWO_PI * (float)i / HAIR__CS;
            rd.contour.offsets[i] = radius * (a1 * hair_cosf(2 * th + ph) + a2 * hair_sinf(3 * th - ph));
        }
    }
    /* appendix A's straight skeleton: the style lays it down */
    rd.flags = HAIR_ROOT_STRAIGHT;
    r = hair_cluster_create_root(ctx, &rd, &c);
    if (r) return r;
    hair_cluster_get_gc(ctx, c, &g);
    at.head = head;
    at.u = u;
    at.v = v;
    hair__style_root(ctx, style, &at, &g);
    return hair_cluster_set_gc(ctx, c, &g);
}

static hair_result build(hair_ctx *ctx, const hair_example_desc *dp);

hair_result hair_example_build(hair_ctx *ctx, const hair_example_desc *desc)
{
    hair_example_desc d;
    hair__style_plan plan;
    hair_result r;
    uint32_t need, c1, c2;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_example_build")) != HAIR_OK) return r;
    if (!desc || desc->struct_size < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_example_build: desc is NULL or not initialised");
    hair_example_desc_init(&d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    if (d.roots < 1 || d.roots > HAIR__EXAMPLE_MAX_ROOTS)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_example_build: roots = %u must be in 1..%u", d.roots, HAIR__EXAMPLE_MAX_ROOTS);
    if (d.children > 64) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_example_build: children = %u must be in 0..64", d.children);
    if (d.segments < 1) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_example_build: segments must be >= 1");
    if (!hair_style_name(d.style))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_example_build: style = %d is not a HAIR_STYLE_* (0..%d)", d.style, HAIR_STYLE_COUNT - 1);
    hair__style_plan_of(d.style, &plan);
    c1 = plan.children[0] ? plan.children[0] : d.children;
    c2 = plan.children[1] ? plan.children[1] : d.children;
    if (!d.children) c1 = c2 = 0;
    need = d.roots * plan.root_factor * (1 + c1 + c1 * c2);
    if (need > ctx->desc.max_clusters)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_example_build: %u clusters needed, max_clusters = %u", need, ctx->desc.max_clusters);
    if (d.strands > ctx->desc.max_strands)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_example_build: strands = %u exceeds max_strands = %u", d.strands, ctx->desc.max_strands);
    if (d.segments > ctx->desc.max_segments)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_example_build: segments = %u exceeds max_segments = %u", d.segments, ctx->desc.max_segments);

    hair__tree_reset(ctx);
    hair__roots_clear(ctx); /* the built-in styles sample their roots */
    /* building is not a sequence of undo steps */
    ctx->journal_suspended = 1;
    r = build(ctx, &d);
    ctx->journal_suspended = 0;
    return r;
}

static hair_result build(hair_ctx *ctx, const hair_example_desc *dp)
{
    hair_example_desc d = *dp;
    hair__style_plan plan;
    hair__head head;
    hair_strand_desc sd;
    hair_subdivide_desc sub;
    hair_result r;
    uint32_t cols, rows, i, j, level, made = 0;
    hair__style_plan_of(d.style, &plan);
    d.roots *= plan.root_factor;
    ctx->seed = d.seed;
    hair__rng_seed(&ctx->rng, d.seed);
    /* the roots' sample depends on the seed: drawn again for this one */
    ctx->roots_dirty = 1;
    hair_strand_desc_init(&sd);
    sd.count = d.strands;
    sd.segments = d.segments;
    sd.tip_variation = plan.tip_variation;
    /* as many roots per cm^2 at the crown as anywhere: no bald whorl */
    sd.sampling = HAIR_SAMPLING_AREA;
    r = hair_strands_configure(ctx, &sd);
    if (r) return r;
    /* the head the hair lies on: the one the scalp is wrapped over */
    hair__head_of(ctx, &head);

    /* a grid of about 6:5 cells over the scalp, jittered; rows of even
     * length (the first roots % rows rows one longer), so that a count
     * that is no multiple of the columns leaves no corner bare */
    cols = 1;
    while ((cols + 1) * (cols + 1) * 5 <= d.roots * 6 + 5) cols++;
    rows = (d.roots + cols - 1) / cols;
    for (j = 0; j < rows && made < d.roots; j++) {
        const uint32_t in_row = d.roots / rows + (j < d.roots % rows);
        for (i = 0; i < in_row && made < d.roots; i++, made++) {
            float du = 1.0f / (float)in_row, dv = 1.0f / (float)rows;
            float u = ((float)i + 0.5f + 0.3f * (hair__rng_unit(&ctx->rng) - 0.5f)) * du;
            float v = ((float)j + 0.5f + 0.3f * (hair__rng_unit(&ctx->rng) - 0.5f)) * dv;
            float radius = 0.58f * sqrtf(du * du + dv * dv);
            if (radius > 0.5f) radius = 0.5f;
            r = add_root(ctx, d.style, &head, u, v, radius);
            if (r) return r;
        }
    }

    hair_subdivide_desc_init(&sub);
    sub.rho_world = plan.rho_world;
    for (level = 0; level < 2 && d.children; level++) {
        uint32_t s, n = ctx->desc.max_clusters;
        sub.count = plan.children[level] ? plan.children[level] : d.children;
        /* subdivide every leaf present now, in slot order */
        for (s = 0; s < n; s++) {
            const hair__node *nd = &ctx->nodes[s];
            if ((nd->flags & HAIR__NODE_ALIVE) && nd->first_child == HAIR__NONE && nd->depth == level) {
                r = hair_cluster_subdivide(ctx, hair__handle_of(ctx, s), &sub, 0, 0);
                if (r) return r;
            }
        }
    }
    return hair__style_finish(ctx, d.style, &head);
}
