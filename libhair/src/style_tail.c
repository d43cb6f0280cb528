/*
 * The tied styles of the gallery: ponytail (§5.1, Figure 12: "especially
 * useful to control root clusters, e.g. to make a pony tail style") and
 * curly ponytail (Figure 20), made after photographs of a mid ponytail:
 * from the front the hair drawn back tight off the face and over the
 * crown, no part; from the back and the side a tie at the back of the head
 * level with the tops of the ears, and below it a full tail, as wide as a
 * hand at its fullest, falling from the tie clear of the neck to below the
 * shoulders and tapering to its end.
 *
 * Every root is drawn along the head to its own spot of the tie (its
 * place around the tie's centre as seen from behind, so no two cross),
 * its cross-section shrinking so that all of them fit through the tie;
 * from there it falls as the tail, widening again. All roots are then
 * temporarily bound to the one nearest the tie, so dragging that one
 * swings the whole tail. The curly ponytail curls the tail below the tie:
 * every middle cluster, the curl starting at the tie.
 */
#include "style.h"
#include "tree.h"
#include "vec.h"

#define TIE_RADIUS 1.3f   /* cm: the gathered hair's radius at the tie */
#define TAIL_STEPS 48     /* steps of the path along the head to the tie */

/* The tie: behind the head's centre, level with the tops of the ears, the
 * gathered hair's radius and a little more off the head. */
static void tie_point(const hair__head *h, float out[3])
{
    out[0] = h->center[0];
    out[1] = h->center[1] + 0.15f * h->radius;
    out[2] = h->center[2] - 0.9f * h->radius;
    hair__head_keep_out(h, out, TIE_RADIUS + 0.5f);
}

uint32_t hair__tail_tie_index(const hair_ctx *ctx)
{
    return ctx->K / 2;
}

void hair__tail_tie(const hair__head *h, float out[3])
{
    tie_point(h, out);
}

/* Scales the contour of control point k (radius and offsets together, so
 * it stays star-shaped and positive). */
static void scale_contour(hair_gc *g, uint32_t k, float f)
{
    uint32_t j;
    g->radius[k] *= f;
    for (j = 0; j < HAIR__CS; j++) g->offsets[k][j] *= f;
}

/* Control points 0..m along the head from the root to `spot`, at equal arc
 * length: the great circle about the head's centre, held tight against the
 * head and lifted off it to the tie at the end. */
static void draw_to_tie(const hair_ctx *ctx, const hair__head *h, hair_gc *g, const float spot[3], uint32_t m, const float layer[2], float wide)
{
    float path[TAIL_STEPS + 1][3], arc[TAIL_STEPS + 1], a[3], b[3], ra, rb;
    uint32_t i, k, j = 0;
    int c;
    memcpy(path[0], g->points[0], sizeof path[0]);
    arc[0] = 0;
    for (c = 0; c < 3; c++) {
        a[c] = g->points[0][c] - h->center[c];
        b[c] = spot[c] - h->center[c];
    }
    ra = hair__normalize3(a);
    rb = hair__normalize3(b);
    for (i = 1; i <= TAIL_STEPS; i++) {
        const float f = (float)i / (float)TAIL_STEPS;
        float dir[3];
        for (c = 0; c < 3; c++) dir[c] = (1.0f - f) * a[c] + f * b[c];
        hair__normalize3(dir);
        for (c = 0; c < 3; c++) path[i][c] = h->center[c] + ((1.0f - f) * ra + f * rb) * dir[c];
        /* tight over the head, the layer's inner side on it (its depth
         * S_B R as the contour shrinks toward the tie) */
        if (i < TAIL_STEPS) {
            const float sb = layer[0] + (layer[1] - layer[0]) * f * (float)m / (float)(ctx->K - 1);
            hair__head_keep_out(h, path[i], 0.7f + sb * g->radius[0] * (1.0f + (wide - 1.0f) * f));
        }
        arc[i] = arc[i - 1] + sqrtf(hair__dist2(path[i], path[i - 1]));
    }
    for (k = 1; k <= m; k++) {
        const float want = arc[TAIL_STEPS] * (float)k / (float)m;
        while (j < TAIL_STEPS - 1 && arc[j + 1] < want) j++;
        {
            const float span = arc[j + 1] - arc[j], f = span > 0 ? (want - arc[j]) / span : 1.0f;
            for (c = 0; c < 3; c++) g->points[k][c] = path[j][c] + f * (path[j + 1][c] - path[j][c]);
        }
    }
}

void hair__tail_root(hair_ctx *ctx, const hair__root_at *at, hair_gc *g)
{
    const hair__head *h = at->head;
    const uint32_t K = ctx->K, m = hair__tail_tie_index(ctx);
    const float target = 0.32f; /* cm: each root's radius through the tie */
    static const float layer[2] = {0.2f, 0.6f};
    float tie[3], spot[3], rel[3], len, wide, tail, n[3], n0[3], down[3] = {0.0f, -1.0f, 0.0f};
    uint32_t k;
    int c;
    tie_point(h, tie);
    /* appendix A's skeleton leaves along the scalp's normal */
    for (c = 0; c < 3; c++) n0[c] = g->points[1][c] - g->points[0][c];
    hair__normalize3(n0);
    /* the root's spot in the tie: where it lies around the tie's centre
     * as seen from behind, pulled in to the tie's radius */
    for (c = 0; c < 3; c++) rel[c] = g->points[0][c] - tie[c];
    rel[2] = 0;
    len = hair__normalize3(rel);
    if (!(len > 0)) rel[1] = 1.0f;
    for (c = 0; c < 3; c++) spot[c] = tie[c] + TIE_RADIUS * (0.3f + 0.7f * hair__rng_unit(&ctx->rng)) * rel[c];
    /* the cross-section shrinks to fit through the tie */
    wide = target / g->radius[0];
    draw_to_tie(ctx, h, g, spot, m, layer, wide);
    for (k = 1; k <= m; k++) scale_contour(g, k, 1.0f + (wide - 1.0f) * (float)k / (float)m);
    /* the tail: out of the tie away from the head, then down, widening */
    hair__head_distance(h, spot, n);
    tail = (2.4f + 0.5f * hair__rng_unit(&ctx->rng)) * h->radius;
    for (k = m + 1; k < K; k++) {
        const float s = (float)(k - m) / (float)(K - 1 - m), fan = 1.0f + 3.5f * s * (1.6f - s);
        for (c = 0; c < 3; c++)
            g->points[k][c] = tie[c] + fan * (spot[c] - tie[c]) + tail * (0.22f * s * (1.0f - 0.5f * s) * n[c] + s * down[c]);
        scale_contour(g, k, wide * (1.0f + 9.0f * s * (1.3f - s)));
        /* the tail's cross-section clear of the neck */
        hair__head_keep_out(h, g->points[k], 0.5f + g->radius[k]);
    }
    /* pulled flat against the head up to the tie */
    hair__lay_frame(ctx, g, n0, layer);
    for (k = m; k < K; k++) g->scale_b[k] = 1.0f;
}

/* All roots bound to the one whose tie end is nearest the tie; the curly
 * ponytail's tail curled below the tie. */
hair_result hair__tail_finish(hair_ctx *ctx, int32_t style, const hair__head *h)
{
    hair_cluster roots[HAIR__EXAMPLE_MAX_ROOTS], binder;
    const uint32_t m = hair__tail_tie_index(ctx);
    uint32_t n = hair__clusters_at_depth(ctx, 0, roots, HAIR__EXAMPLE_MAX_ROOTS), i, at = 0, s;
    float best = 3.4e38f, tie[3];
    hair_result r;
    tie_point(h, tie);
    if (style == HAIR_STYLE_CURLY_PONYTAIL) {
        const float ramp = (float)m / (float)(ctx->K - 1), loosen = hair__style_loosen(ctx, 4.5f / (1.0f - ramp));
        /* curling makes and deletes no cluster: the slots can be walked */
        for (s = 0; s < ctx->desc.max_clusters; s++)
            if ((ctx->nodes[s].flags & HAIR__NODE_ALIVE) && ctx->nodes[s].depth == 1 &&
                (r = hair__style_curl(ctx, hair__handle_of(ctx, s), loosen * (3.0f + 1.5f * hair__rng_unit(&ctx->rng)), ramp, 0)) != HAIR_OK)
                return r;
    }
    if ((r = hair__style_pinch_leaves(ctx, 0.5f, m)) != HAIR_OK) return r;
    if (n < 2) return HAIR_OK;
    for (i = 0; i < n; i++) {
        const float e = hair__dist2(ctx->gcs[hair__slot_of(ctx, roots[i])].points[m], tie);
        if (e < best) {
            best = e;
            at = i;
        }
    }
    binder = roots[at];
    roots[at] = roots[n - 1];
    return hair_cluster_bind_temporary(ctx, binder, roots, n - 1);
}
