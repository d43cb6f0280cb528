/*
 * The plaited styles of the gallery, each designed on one root and copied
 * onto every other by copy/paste (§5.2), the way Figures 13-14 make them:
 *
 *   twists  after photographs of three-strand rope twists: the head
 *           covered in ropes combed back from the hairline and hanging to
 *           the shoulders, each rope three distinct locks wound round one
 *           another. One root is narrowed into a rope, subdivided into
 *           three locks and curled (its twist W winds them round its
 *           axis); its style is pasted onto every other root.
 *   braid   after photographs of three-strand plaits: the same ropes, but
 *           plaited: every lock crosses over the middle one, then under
 *           the next, so the surface shows the braid's chain of V's (over
 *           and under, not a spiral). Made at two scales: on one lock of
 *           one root a small braid of three sub-locks, pasted onto its two
 *           sibling locks, and that root's style onto every other root;
 *           then each rope's three locks plaited round its axis by moving
 *           their control points (their sub-braids follow, bound to them).
 *
 * A plait's lock i at control point k sits at its rope's frame at t_k,
 * A sin(a) across and B sin(2a) along the head's normal, a = w (k - 1) +
 * 2 pi i / 3: three phase-shifted figure-eights, which is a braid (a
 * twist's locks go round a circle). w = 74 degrees per control interval
 * keeps every crossing between two control points with the over lock
 * clearly in front, for any K.
 */
#include "style.h"
#include "scalp.h"
#include "tree.h"
#include "trig.h"
#include "vec.h"

#define PLAIT_STEP (74.0f * HAIR__PI / 180.0f) /* radians of the figure-eight per control interval */

/* The roots hang combed back along the scalp's v, so that every root's
 * frame starts alike (the twist pasted from one root fits them all). */
void hair__plait_root(hair_ctx *ctx, const hair__root_at *at, hair_gc *g)
{
    const hair__head *h = at->head;
    hair__hang_desc hd;
    float dv[3];
    int c;
    hair__scalp_eval(ctx, at->u, at->v, 0, 0, dv);
    hair__normalize3(dv);
    memset(&hd, 0, sizeof hd);
    for (c = 0; c < 3; c++) hd.comb[c] = 2.0f * dv[c];
    hd.gravity[1] = -1.0f;
    hd.gravity[2] = -0.1f;
    hd.length = 4.0f * h->radius;
    hd.has_level = 1;
    hd.level = h->center[1] - (2.2f + 0.3f * (hair__rng_unit(&ctx->rng) - 0.5f)) * h->radius;
    hd.droop = 0.3f;
    hd.stiff = 1.0f;
    hd.press = 0.4f;
    hd.hold = 0.8f;
    hd.lift = 0.2f;
    hd.face = 0.7f;
    /* the rope (narrowed to 0.3 of the contour, its locks plaited up to
     * 0.6 cm off its axis, each 0.6 cm thick) off the head */
    hd.clearance = 0.3f * g->radius[0] + 1.0f;
    hd.first = g->radius[0]; /* past the footprint: appendix A's contour radius */
    hair__hang(ctx, h, g, &hd);
}

/* Makes c a rope: its cross-section narrowed to `f` along its length by
 * an edit of the whole skeleton (§5.1), its followers with it. */
static hair_result narrow(hair_ctx *ctx, hair_cluster c, float f)
{
    hair_edit_desc ed;
    hair_result r;
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    if ((r = hair_edit_begin(ctx, c, &ed)) != HAIR_OK) return r;
    if ((r = hair_edit_scale(ctx, f, f, 1.0f)) != HAIR_OK) {
        hair_edit_cancel(ctx);
        return r;
    }
    return hair_edit_end(ctx);
}

/* Replaces c's children with n new ones, their world contours rho_world. */
static hair_result split(hair_ctx *ctx, hair_cluster c, uint32_t n, float rho_world, hair_cluster *out)
{
    hair_subdivide_desc sd;
    hair_result r;
    if ((r = hair_cluster_delete_children(ctx, c)) != HAIR_OK) return r;
    hair_subdivide_desc_init(&sd);
    sd.count = n;
    sd.rho_scalp = 0.9f; /* distinct locks, not one blur */
    sd.rho_world = rho_world;
    return hair_cluster_subdivide(ctx, c, &sd, out, n);
}

/* Plaits c's three children round its axis: each of their control points
 * k >= 1 dragged to its place on the figure-eights (an edit of that one
 * point, its followers with it). */
static hair_result plait(hair_ctx *ctx, hair_cluster c, const hair_cluster lock[3], float across, float depth)
{
    const uint32_t K = ctx->K;
    hair_edit_desc ed;
    uint32_t i, k;
    hair_result r;
    hair_edit_desc_init(&ed);
    ed.falloff = 0;
    for (i = 0; i < 3; i++)
        for (k = 1; k < K; k++) {
            const float a = PLAIT_STEP * (float)(k - 1) + HAIR__TWO_PI * (float)i / 3.0f;
            float f[12], sa, ca, s2, c2, want[3], d[3];
            hair_gc g;
            int j;
            hair__sincos(a, &sa, &ca);
            hair__sincos(2.0f * a, &s2, &c2);
            hair_cluster_eval_frame(ctx, c, (float)k / (float)(K - 1), f);
            hair_cluster_get_gc(ctx, lock[i], &g);
            for (j = 0; j < 3; j++) {
                want[j] = f[j] + across * sa * f[6 + j] + depth * s2 * f[9 + j];
                d[j] = want[j] - g.points[k][j];
            }
            ed.control_point = k;
            if ((r = hair_edit_begin(ctx, lock[i], &ed)) != HAIR_OK) return r;
            if ((r = hair_edit_move(ctx, d[0], d[1], d[2])) != HAIR_OK) {
                hair_edit_cancel(ctx);
                return r;
            }
            if ((r = hair_edit_end(ctx)) != HAIR_OK) return r;
        }
    return HAIR_OK;
}

/* Pastes source's style onto every root but itself. */
static hair_result paste_on_roots(hair_ctx *ctx, hair_cluster source)
{
    hair_cluster roots[HAIR__EXAMPLE_MAX_ROOTS];
    uint32_t n = hair__clusters_at_depth(ctx, 0, roots, HAIR__EXAMPLE_MAX_ROOTS), i, m = 0;
    for (i = 0; i < n; i++)
        if (roots[i].id != source.id) roots[m++] = roots[i];
    return m ? hair_cluster_paste(ctx, source, roots, m) : HAIR_OK;
}

/* The design template: a straight root (appendix A's line) in the
 * middle of the scalp, with the contour of `like`. Styles designed on a
 * straight skeleton paste without drift: binding to a line (appendix C)
 * is exact, where the closest point on a bent skeleton moves (§8). */
static hair_result make_template(hair_ctx *ctx, hair_cluster like, hair_cluster *out)
{
    hair_root_desc rd;
    hair_root_desc_init(&rd);
    hair_cluster_get_scalp_contour(ctx, like, &rd.contour);
    rd.contour.center[0] = rd.contour.center[1] = 0.5f;
    rd.length = 30.0f;
    rd.flags = HAIR_ROOT_STRAIGHT;
    return hair_cluster_create_root(ctx, &rd, out);
}

/* Three locks round the template's axis, each of `sub` sub-locks. */
static hair_result ropes(hair_ctx *ctx, hair_cluster rope, float lock_rho, uint32_t sub, float sub_rho, hair_cluster lock[3])
{
    uint32_t i;
    hair_result r;
    if ((r = narrow(ctx, rope, 0.3f)) != HAIR_OK) return r;
    if ((r = split(ctx, rope, 3, lock_rho, lock)) != HAIR_OK) return r;
    for (i = 0; i < 3 && sub; i++) {
        hair_cluster leaf[4];
        if ((r = split(ctx, lock[i], sub, sub_rho, leaf)) != HAIR_OK) return r;
    }
    return HAIR_OK;
}

static hair_result design_twists(hair_ctx *ctx, hair_cluster rope)
{
    hair_cluster lock[3];
    hair_result r;
    if ((r = ropes(ctx, rope, 1.0f, 4, 1.2f, lock)) != HAIR_OK) return r;
    return hair__style_curl(ctx, rope, 2.5f * hair__style_loosen(ctx, 2.5f / 0.95f), 0.05f, 0);
}

static hair_result design_braid(hair_ctx *ctx, hair_cluster rope)
{
    hair_cluster lock[3], sub[3];
    uint32_t i;
    hair_result r;
    if ((r = ropes(ctx, rope, 0.85f, 0, 0, lock)) != HAIR_OK) return r;
    /* the small scale: a braid of three sub-locks on one lock, pasted onto
     * its sibling locks */
    if ((r = split(ctx, lock[0], 3, 0.9f, sub)) != HAIR_OK) return r;
    if ((r = plait(ctx, lock[0], sub, 0.25f, 0.22f)) != HAIR_OK) return r;
    if ((r = hair_cluster_paste(ctx, lock[0], lock + 1, 2)) != HAIR_OK) return r;
    for (i = 0; i < 3; i++)
        if (!hair_cluster_valid(ctx, lock[i])) return HAIR_E_STATE;
    /* the large scale: the three locks plaited round the rope's axis
     * (their sub-braids follow, bound to them) */
    if ((r = plait(ctx, rope, lock, 0.6f, 0.4f)) != HAIR_OK) return r;
    return hair__style_pinch_leaves(ctx, 0.6f, ctx->K - 2);
}

/* The style designed once on a template and pasted onto every root. */
hair_result hair__plait_finish(hair_ctx *ctx, int32_t style, const hair__head *h)
{
    hair_cluster first = hair_cluster_first_root(ctx), template_root;
    hair_result r;
    (void)h;
    if (!first.id) return HAIR_OK;
    if ((r = make_template(ctx, first, &template_root)) != HAIR_OK) return r;
    r = style == HAIR_STYLE_BRAID ? design_braid(ctx, template_root) : design_twists(ctx, template_root);
    if (r == HAIR_OK) r = paste_on_roots(ctx, template_root);
    if (r != HAIR_OK) return r;
    return hair_cluster_delete(ctx, template_root);
}
