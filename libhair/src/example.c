/*
 * The built-in example style: the load of the paper's Table 1 (10,000
 * strands of 40 segments, about 30 root clusters subdivided to roughly
 * 1,000 leaves; §8), built from a seed by one call. The bench, the tests,
 * the demo's default style and `builtin:default` all use it.
 *
 * Roots tile the default scalp in a jittered grid of overlapping contours
 * (as a user lays out 10 to 30 root clusters first, §7); their skeletons
 * leave the scalp along its normal and bend down under a simple gravity
 * rule while staying outside a 9 cm head sphere; then every root is
 * subdivided twice. The styles of the gallery (gallery.c) give each root
 * its shape as it is laid out (the gravity rule, then the style's own) and
 * edit the tree once it is built.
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

static hair_result add_root(hair_ctx *ctx, int32_t style, float u, float v, float radius, float length)
{
    static const float gravity[3] = {0.0f, -1.0f, -0.35f};
    hair_root_desc rd;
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
    rd.length = length;
    r = hair_cluster_create_root(ctx, &rd, &c);
    if (r) return r;
    hair_cluster_get_gc(ctx, c, &g);
    {
        /* the skeleton keeps most of its contour's radius off the head, so
         * the strands on its inner side lie on the head rather than in it;
         * the draws are made one statement each, in a fixed order (the
         * order of a call's arguments is up to the compiler) */
        const float clearance = HAIR__HEAD_RADIUS + (0.7f + 0.3f * hair__rng_unit(&ctx->rng)) * g.radius[0];
        const float bend = 1.3f + 0.4f * hair__rng_unit(&ctx->rng);
        hair__style_hang(ctx, &g, length, bend, clearance, gravity);
    }
    if (style != HAIR_STYLE_DEFAULT) hair__style_root(ctx, style, &g, u, v);
    return hair_cluster_set_gc(ctx, c, &g);
}

static hair_result build(hair_ctx *ctx, const hair_example_desc *dp);

hair_result hair_example_build(hair_ctx *ctx, const hair_example_desc *desc)
{
    hair_example_desc d;
    hair_result r;
    uint32_t need;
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
    need = d.roots * (1 + d.children + d.children * d.children);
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
    const hair_example_desc d = *dp;
    hair_strand_desc sd;
    hair_subdivide_desc sub;
    hair_result r;
    uint32_t cols, rows, i, j, made = 0;
    hair__scalp_default(ctx);
    ctx->seed = d.seed;
    hair__rng_seed(&ctx->rng, d.seed);
    hair_strand_desc_init(&sd);
    sd.count = d.strands;
    sd.segments = d.segments;
    r = hair_strands_configure(ctx, &sd);
    if (r) return r;

    /* a grid of about 6:5 cells over the scalp, jittered */
    cols = 1;
    while ((cols + 1) * (cols + 1) * 5 <= d.roots * 6 + 5) cols++;
    rows = (d.roots + cols - 1) / cols;
    for (j = 0; j < rows && made < d.roots; j++) {
        for (i = 0; i < cols && made < d.roots; i++, made++) {
            float du = 1.0f / (float)cols, dv = 1.0f / (float)rows;
            float u = ((float)i + 0.5f + 0.3f * (hair__rng_unit(&ctx->rng) - 0.5f)) * du;
            float v = ((float)j + 0.5f + 0.3f * (hair__rng_unit(&ctx->rng) - 0.5f)) * dv;
            float radius = 0.58f * sqrtf(du * du + dv * dv);
            /* bangs short at the front hairline, longest at the nape */
            float length = 12.0f + 16.0f * v + 3.0f * hair__rng_unit(&ctx->rng);
            if (radius > 0.5f) radius = 0.5f;
            r = add_root(ctx, d.style, u, v, radius, length);
            if (r) return r;
        }
    }

    hair_subdivide_desc_init(&sub);
    sub.count = d.children;
    if (d.children) {
        uint32_t level;
        for (level = 0; level < 2; level++) {
            uint32_t s;
            /* subdivide every leaf present now, in slot order */
            uint32_t n = ctx->desc.max_clusters;
            for (s = 0; s < n; s++) {
                const hair__node *nd = &ctx->nodes[s];
                if ((nd->flags & HAIR__NODE_ALIVE) && nd->first_child == HAIR__NONE && nd->depth == level) {
                    r = hair_cluster_subdivide(ctx, hair__handle_of(ctx, s), &sub, 0, 0);
                    if (r) return r;
                }
            }
        }
    }
    return d.style == HAIR_STYLE_DEFAULT ? HAIR_OK : hair__style_finish(ctx, d.style);
}
