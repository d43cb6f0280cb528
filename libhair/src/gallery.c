/*
 * The gallery (paper §7: "a gallery of rough style templates would
 * greatly speed up the production of various hairstyles"): the styles of
 * the paper's figures, each the example model (example.c) made into
 * another haircut with the editing tools of §5, as an artist would. Every
 * root is laid out on the scalp, hangs along the head (hang.c) as the
 * style combs it, and is subdivided twice; the style then edits the built
 * tree. This file holds the table of styles and what they share; the
 * styles are in style_long.c (default, bangs, curly, layered),
 * style_short.c (spikes), style_tail.c (ponytail, curly ponytail) and
 * style_plait.c (twists, braid), the edits they share in style_tools.c.
 *
 * Every random choice comes from the context's generator, so a style and
 * a seed give the same model byte for byte.
 */
#include "style.h"

typedef struct style_entry {
    const char *name;
    hair__style_plan plan;
} style_entry;

/* The layered cut subdivides 5 and 5: 30 + 150 + 750 = 930 clusters at
 * three levels, Figure 18's 940. Spikes lay out twice the roots: short
 * hair needs small clusters (a root's footprint, some 3 cm across, is most
 * of its length). */
static const style_entry styles[HAIR_STYLE_COUNT] = {
    {"default", {1, {0, 0}, 0.35f, 2.0f}},
    {"curly", {1, {0, 0}, 0.3f, 1.0f}},
    {"ponytail", {1, {0, 0}, 0.35f, 1.3f}},
    {"spikes", {2, {0, 0}, 0.5f, 1.3f}},
    {"bangs", {1, {0, 0}, 0.3f, 1.5f}},
    {"twists", {1, {0, 0}, 0.15f, 1.0f}},
    {"braid", {1, {0, 0}, 0.1f, 1.0f}},
    {"curly_ponytail", {1, {0, 0}, 0.3f, 1.0f}},
    {"layered", {1, {5, 5}, 0.4f, 1.3f}},
};

const char *hair_style_name(int32_t style)
{
    return style >= 0 && style < HAIR_STYLE_COUNT ? styles[style].name : NULL;
}

int32_t hair_style_from_name(const char *name)
{
    int32_t i;
    if (!name) return -1;
    for (i = 0; i < HAIR_STYLE_COUNT; i++) {
        const char *a = styles[i].name, *b = name;
        while (*a && *a == *b) a++, b++;
        if (!*a && !*b) return i;
    }
    return -1;
}

void hair__style_plan_of(int32_t style, hair__style_plan *p)
{
    *p = styles[style].plan;
}

void hair__style_root(hair_ctx *ctx, int32_t style, const hair__root_at *at, hair_gc *g)
{
    switch (style) {
    case HAIR_STYLE_SPIKES: hair__spikes_root(ctx, at, g); break;
    case HAIR_STYLE_PONYTAIL:
    case HAIR_STYLE_CURLY_PONYTAIL: hair__tail_root(ctx, at, g); break;
    case HAIR_STYLE_TWISTS:
    case HAIR_STYLE_BRAID: hair__plait_root(ctx, at, g); break;
    default: hair__long_root(ctx, style, at, g); break;
    }
}

hair_result hair__style_finish(hair_ctx *ctx, int32_t style, const hair__head *h)
{
    switch (style) {
    case HAIR_STYLE_SPIKES: return hair__spikes_finish(ctx, h);
    case HAIR_STYLE_PONYTAIL:
    case HAIR_STYLE_CURLY_PONYTAIL: return hair__tail_finish(ctx, style, h);
    case HAIR_STYLE_TWISTS:
    case HAIR_STYLE_BRAID: return hair__plait_finish(ctx, style, h);
    default: return hair__long_finish(ctx, style, h);
    }
}
