/*
 * The gallery: styles of the paper's figures, each the example model
 * (example.c) made into another haircut with the editing tools of §5, as
 * an artist would. Every root skeleton first hangs under gravity
 * (hair__style_hang: the default style itself); a style then reshapes it
 * as it is laid out (hair__style_root), so that subdivision gives the
 * children the shape, and edits the built tree (hair__style_finish):
 *
 *   curly     Figure 1, step 2: every root, then every middle cluster,
 *             curled (curl.c: 1.5-2.5 and 3-5 turns), so children spiral
 *             around their parent's axis at two scales
 *   ponytail  §5.1, Figure 12: every root drawn over the head to a tie
 *             behind it and falling from there, narrowed at the tie; all
 *             are temporarily bound to the root nearest the tie, so
 *             dragging that one swings the whole tail
 *   spikes    short roots standing off the head and widening, so that
 *             their leaves fan out; every leaf pinched to its tip by S_N
 *             and S_B
 *   bangs     the front rows cut short and combed forward over the forehead
 *   twists    §5.2, Figure 14: one root made into a three-strand twist
 *             (three thin children curled around it), pasted onto every
 *             other root
 *
 * Every random choice comes from the context's generator, so a style and
 * a seed give the same model byte for byte.
 */
#include "style.h"
#include "curve.h"
#include "tree.h"
#include "vec.h"

static const char *const style_names[HAIR_STYLE_COUNT] = {"default", "curly", "ponytail", "spikes", "bangs", "twists"};

const char *hair_style_name(int32_t style)
{
    return style >= 0 && style < HAIR_STYLE_COUNT ? style_names[style] : NULL;
}

int32_t hair_style_from_name(const char *name)
{
    int32_t i;
    if (!name) return -1;
    for (i = 0; i < HAIR_STYLE_COUNT; i++) {
        const char *a = style_names[i], *b = name;
        while (*a && *a == *b) a++, b++;
        if (!*a && !*b) return i;
    }
    return -1;
}

/* Skeleton hanging under gravity: the direction turns, step by step, toward
 * gravity projected on the sphere around the head (so hair lies along the
 * head and falls back, not straight down through it), and points are kept
 * at `clearance` from the head centre. */
void hair__style_hang(const hair_ctx *ctx, hair_gc *g, float length, float droop, float clearance, const float gravity[3])
{
    const uint32_t K = ctx->K;
    float d[3], step = length / (float)(K - 1);
    uint32_t k;
    d[0] = g->points[1][0] - g->points[0][0];
    d[1] = g->points[1][1] - g->points[0][1];
    d[2] = g->points[1][2] - g->points[0][2];
    hair__normalize3(d);
    {
        /* hair leaves the scalp at a grazing angle, combed the way gravity
         * pulls along the head, not straight out along the normal */
        float h = hair__dot3(gravity, d), gp[3];
        int c;
        for (c = 0; c < 3; c++) gp[c] = gravity[c] - h * d[c];
        if (hair__normalize3(gp) > 1e-3f)
            for (c = 0; c < 3; c++) d[c] = 0.45f * d[c] + gp[c];
        hair__normalize3(d);
    }
    for (k = 1; k < K; k++) {
        float *p = g->points[k], *q = g->points[k - 1], n[3], gp[3], h, len;
        int c;
        /* gravity in the tangent plane of the sphere through q */
        memcpy(n, q, sizeof n);
        hair__normalize3(n);
        h = hair__dot3(gravity, n);
        for (c = 0; c < 3; c++) gp[c] = gravity[c] - (h > 0 ? 0.0f : h) * n[c];
        for (c = 0; c < 3; c++) d[c] += droop * gp[c];
        hair__normalize3(d);
        for (c = 0; c < 3; c++) p[c] = q[c] + step * d[c];
        len = sqrtf(hair__dot3(p, p));
        if (len < clearance && len > 0) {
            float s = clearance / len;
            p[0] *= s; p[1] *= s; p[2] *= s;
        }
    }
}

/* normal0 made perpendicular to the skeleton's new first direction. */
static void fix_normal0(hair_gc *g)
{
    float t[3];
    t[0] = g->points[1][0] - g->points[0][0];
    t[1] = g->points[1][1] - g->points[0][1];
    t[2] = g->points[1][2] - g->points[0][2];
    hair__normalize3(t);
    hair__perpendicular(t, g->normal0, g->normal0);
}

/* Pushes p out to `clearance` from the head centre. */
static void keep_off_head(float p[3], float clearance)
{
    float len = sqrtf(hair__dot3(p, p));
    if (len < clearance && len > 0) {
        float s = clearance / len;
        p[0] *= s;
        p[1] *= s;
        p[2] *= s;
    }
}

/* Scales the contour of control point k (radius and offsets together, so
 * it stays star-shaped and positive). */
static void scale_contour(hair_gc *g, uint32_t k, float f)
{
    uint32_t j;
    g->radius[k] *= f;
    for (j = 0; j < HAIR__CS; j++) g->offsets[k][j] *= f;
}

/* Over the head to a tie behind it, then down from the tie. */
static const float tie_point[3] = {0.0f, 2.5f, -10.8f};

static void shape_ponytail(hair_ctx *ctx, hair_gc *g, float u, float v)
{
    const uint32_t K = ctx->K, m = K / 2;
    const float down[3] = {0.0f, -0.96f, -0.28f};
    float tie[3], root[3], tail = 13.0f + 4.0f * hair__rng_unit(&ctx->rng);
    uint32_t k;
    int c;
    /* each cluster meets the tie at its own spot of a 1.5 cm disc */
    tie[0] = tie_point[0] + 1.5f * (u - 0.5f);
    tie[1] = tie_point[1] + 1.0f * (v - 0.5f);
    tie[2] = tie_point[2];
    memcpy(root, g->points[0], sizeof root);
    {
        /* along the great circle from the root to the tie (directions
         * interpolated and normalised), clear of the head */
        float a[3], b[3], ra = sqrtf(hair__dot3(root, root)), rb = sqrtf(hair__dot3(tie, tie));
        for (c = 0; c < 3; c++) {
            a[c] = root[c] / ra;
            b[c] = tie[c] / rb;
        }
        for (k = 1; k <= m; k++) {
            const float s = (float)k / (float)m;
            float dir[3], r;
            for (c = 0; c < 3; c++) dir[c] = (1.0f - s) * a[c] + s * b[c];
            hair__normalize3(dir);
            r = (1.0f - s) * ra + s * rb;
            for (c = 0; c < 3; c++) g->points[k][c] = r * dir[c];
            if (k < m) keep_off_head(g->points[k], HAIR__HEAD_RADIUS + 0.8f + 0.6f * g->radius[0] * (1.0f - s));
            scale_contour(g, k, 1.0f - 0.8f * s);
        }
    }
    for (k = m + 1; k < K; k++) {
        const float s = tail * (float)(k - m) / (float)(K - 1 - m), fan = 1.0f + 0.12f * (float)(k - m);
        for (c = 0; c < 3; c++) g->points[k][c] = tie_point[c] + fan * (tie[c] - tie_point[c]) + s * down[c];
        scale_contour(g, k, 0.2f + 0.03f * (float)(k - m));
    }
    fix_normal0(g);
}

static void shape_spikes(hair_ctx *ctx, hair_gc *g)
{
    const uint32_t K = ctx->K;
    const float length = 3.5f + 3.0f * hair__rng_unit(&ctx->rng), tilt = 0.3f * hair__rng_unit(&ctx->rng);
    float d[3];
    uint32_t k;
    int c;
    /* out along the head's normal, leaning a little back */
    memcpy(d, g->points[0], sizeof d);
    hair__normalize3(d);
    d[1] -= 0.2f * tilt;
    d[2] -= tilt;
    hair__normalize3(d);
    for (k = 1; k < K; k++) {
        const float s = (float)k / (float)(K - 1);
        for (c = 0; c < 3; c++) g->points[k][c] = g->points[0][c] + s * length * d[c];
        /* widening, so that its leaves fan out (each is pinched later) */
        g->scale_n[k] = g->scale_b[k] = 1.0f + 0.5f * s;
    }
    fix_normal0(g);
}

static void shape_bangs(hair_ctx *ctx, hair_gc *g, float v)
{
    /* forward and down: over the forehead (+z is the face) */
    static const float forward[3] = {0.0f, -1.0f, 0.9f};
    if (v >= 0.3f) return;
    hair__style_hang(ctx, g, 6.5f + 2.0f * hair__rng_unit(&ctx->rng), 1.6f, HAIR__HEAD_RADIUS + 0.8f * g->radius[0], forward);
    fix_normal0(g);
}

void hair__style_root(hair_ctx *ctx, int32_t style, hair_gc *g, float u, float v)
{
    switch (style) {
    case HAIR_STYLE_PONYTAIL: shape_ponytail(ctx, g, u, v); break;
    case HAIR_STYLE_SPIKES: shape_spikes(ctx, g); break;
    case HAIR_STYLE_BANGS: shape_bangs(ctx, g, v); break;
    default: break;
    }
}

/* ---- edits of the built tree ------------------------------------------------ */

/* The live clusters of one depth, in slot order, into out (returns count). */
static uint32_t clusters_at_depth(const hair_ctx *ctx, uint32_t depth, hair_cluster *out, uint32_t cap)
{
    uint32_t s, n = 0;
    for (s = 0; s < ctx->desc.max_clusters && n < cap; s++)
        if ((ctx->nodes[s].flags & HAIR__NODE_ALIVE) && ctx->nodes[s].depth == depth) out[n++] = hair__handle_of(ctx, s);
    return n;
}

static hair_result curl(hair_ctx *ctx, hair_cluster c, float turns, float ramp)
{
    hair_curl_desc d;
    hair_curl_desc_init(&d);
    d.turns = turns;
    d.phase = HAIR__TWO_PI * hair__rng_unit(&ctx->rng);
    d.ramp = ramp;
    return hair_cluster_curl(ctx, c, &d);
}

/* Curling makes and deletes no cluster, so the slots can be walked as
 * they are. The turns are made for strands of 40 segments or more: a
 * branch winds up to 2.5 / 0.85 + 5 / 0.75 = 9.6 turns per unit of length,
 * which 40 segments draw at 4 a turn (curl.c); fewer segments loosen every
 * curl in proportion. */
static hair_result finish_curly(hair_ctx *ctx)
{
    const float loosen = ctx->strands.segments >= 40 ? 1.0f : (float)ctx->strands.segments / 40.0f;
    uint32_t depth, s;
    hair_result r;
    for (depth = 0; depth < 2; depth++)
        for (s = 0; s < ctx->desc.max_clusters; s++) {
            if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE) || ctx->nodes[s].depth != depth) continue;
            r = depth == 0 ? curl(ctx, hair__handle_of(ctx, s), loosen * (1.5f + hair__rng_unit(&ctx->rng)), 0.15f)
                           : curl(ctx, hair__handle_of(ctx, s), loosen * (3.0f + 2.0f * hair__rng_unit(&ctx->rng)), 0.25f);
            if (r) return r;
        }
    return HAIR_OK;
}

/* All roots bound to the one whose tie end is nearest the tie point. */
static hair_result finish_ponytail(hair_ctx *ctx)
{
    hair_cluster roots[HAIR__EXAMPLE_MAX_ROOTS], binder;
    uint32_t n = clusters_at_depth(ctx, 0, roots, HAIR__EXAMPLE_MAX_ROOTS), i, at = 0, m = ctx->K / 2;
    float best = 3.4e38f;
    if (n < 2) return HAIR_OK;
    for (i = 0; i < n; i++) {
        const float e = hair__dist2(ctx->gcs[hair__slot_of(ctx, roots[i])].points[m], tie_point);
        if (e < best) {
            best = e;
            at = i;
        }
    }
    binder = roots[at];
    roots[at] = roots[n - 1];
    return hair_cluster_bind_temporary(ctx, binder, roots, n - 1);
}

/* Every leaf pinched to its tip: one spike each. */
static hair_result finish_spikes(hair_ctx *ctx)
{
    const uint32_t K = ctx->K;
    uint32_t s, k;
    hair_result r;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        hair_gc g;
        if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE) || ctx->nodes[s].first_child != HAIR__NONE) continue;
        g = ctx->gcs[s];
        for (k = 1; k < K; k++) {
            const float t = (float)k / (float)(K - 1);
            g.scale_n[k] = g.scale_b[k] = 1.0f - 0.85f * t * t;
        }
        if ((r = hair_cluster_set_gc(ctx, hair__handle_of(ctx, s), &g)) != HAIR_OK) return r;
    }
    return HAIR_OK;
}

/* The first root made a three-strand twist, pasted onto the others. */
static hair_result finish_twists(hair_ctx *ctx)
{
    hair_cluster roots[HAIR__EXAMPLE_MAX_ROOTS], source;
    hair_subdivide_desc sd;
    uint32_t n = clusters_at_depth(ctx, 0, roots, HAIR__EXAMPLE_MAX_ROOTS);
    hair_result r;
    if (!n) return HAIR_OK;
    source = roots[0];
    if ((r = hair_cluster_delete_children(ctx, source)) != HAIR_OK) return r;
    hair_subdivide_desc_init(&sd);
    sd.count = 3;
    sd.rho_scalp = 0.9f; /* three distinct strands, not one blur */
    sd.rho_world = 0.55f;
    if ((r = hair_cluster_subdivide(ctx, source, &sd, NULL, 0)) != HAIR_OK) return r;
    if ((r = curl(ctx, source, 2.5f, 0.05f)) != HAIR_OK) return r;
    return n > 1 ? hair_cluster_paste(ctx, source, roots + 1, n - 1) : HAIR_OK;
}

hair_result hair__style_finish(hair_ctx *ctx, int32_t style)
{
    switch (style) {
    case HAIR_STYLE_CURLY: return finish_curly(ctx);
    case HAIR_STYLE_PONYTAIL: return finish_ponytail(ctx);
    case HAIR_STYLE_SPIKES: return finish_spikes(ctx);
    case HAIR_STYLE_TWISTS: return finish_twists(ctx);
    default: return HAIR_OK;
    }
}
