/*
 * Placing and reshaping scalp contours (paper §4.2 Figure 5: "the user can
 * easily place and move the GC contour on the scalp"; §4.4 Figure 10b: the
 * user-designed tiling, "note the clear borders between contours", the
 * basis of partings). A contour is moved, scaled and turned about its
 * centre in scalp space (or replaced by a drawn outline), and what grows
 * from it goes along:
 *
 *  - its skeleton is re-rooted, C(0) = S(u_c, v_c) (appendix A, eq. 5),
 *    and turned by the rotation that takes the scalp's normal at the old
 *    centre to the one at the new centre, so it leaves the scalp as before;
 *  - its world contours (eq. 4) change as appendix A's world contour of the
 *    scalp contour does, sample by sample: R_w'(theta_i) = R_w(theta_i)
 *    A'(theta_i) / A(theta_i), A the radius appendix A gives the old scalp
 *    contour and A' the new one. Scaling scales them, turning turns their
 *    shape (theta is measured from the scalp's u direction in both spaces,
 *    scalp.c), moving follows the scalp's metric, an outline gives its shape;
 *  - its descendants are moved by the same map of scalp space: their
 *    contours' centres, sizes and turns; their skeletons follow the cluster
 *    as in an edit (bound to it, appendix C, and placed again on the
 *    changed GC, turned about its axis by the contour's turn), roots on the
 *    scalp at their new centres, and their own world contours change as
 *    the cluster's do.
 *
 * The strands' owners are found again at the next update (FINDOWNEROFHAIRSTRAND
 * over the new tiling). Clusters temporarily bound to the cluster do not
 * move: they grow from other contours.
 */
#include "edit.h"
#include "curve.h"
#include "gc.h"
#include "journal.h"
#include "scalp.h"
#include "tree.h"
#include "trig.h"
#include "vec.h"

void hair_contour_edit_init(hair_contour_edit *e)
{
    if (!e) return;
    memset(e, 0, sizeof *e);
    e->struct_size = (uint32_t)sizeof *e;
    e->scale = 1.0f;
}

/* The map of scalp space an edit makes: p' = to + scale Rot(rotate) (p - from). */
typedef struct scalp_map {
    float from[2], to[2];
    float scale, c, s, rotate;
} scalp_map;

static void map_point(const scalp_map *m, const float p[2], float out[2])
{
    const float dx = p[0] - m->from[0], dy = p[1] - m->from[1];
    out[0] = m->to[0] + m->scale * (m->c * dx - m->s * dy);
    out[1] = m->to[1] + m->scale * (m->s * dx + m->c * dy);
}

/* A contour mapped: centre moved, shape scaled and turned (R'(theta) =
 * scale R(theta - rotate), sampled at the 32 angles). */
static void map_contour(const scalp_map *m, const hair__scalp_contour *in, hair__scalp_contour *out)
{
    uint32_t i;
    map_point(m, in->center, out->center);
    out->radius = m->scale * in->radius;
    for (i = 0; i < HAIR__CS; i++) {
        const float th = HAIR__TWO_PI * (float)i / HAIR__CS - m->rotate;
        out->offsets[i] = m->scale * hair__contour_radius(in->radius, in->offsets, th) - out->radius;
    }
    hair__scalp_contour_box(out);
}

/* How far p lies outside [0,1] along one axis. */
static float outside(float x)
{
    return x < 0 ? -x : (x > 1 ? x - 1 : 0.0f);
}

/* Sample point i of a contour, R(theta_i) (cos, sin) from its centre. */
static void contour_point(const hair__scalp_contour *sc, uint32_t i, float p[2])
{
    float s, c;
    hair__sincos(HAIR__TWO_PI * (float)i / HAIR__CS, &s, &c);
    p[0] = sc->center[0] + (sc->radius + sc->offsets[i]) * c;
    p[1] = sc->center[1] + (sc->radius + sc->offsets[i]) * s;
}

/* The edited cluster's new contour `now`: its centre on the scalp,
 * R(theta_i) in (0, 1] (star-shaped about its centre, so it never crosses
 * itself, §4.1), and it may not leave the scalp: no sample point may lie
 * further outside [0,1]^2, along u or along v, than it does in the contour
 * `was` it replaces. A contour on the scalp stays on it; one that reaches
 * past the border (as the example's tiling does, so that its edges are
 * covered) may move along it or in, not further out. */
static hair_result check_contour(hair_ctx *ctx, const hair__scalp_contour *was, const hair__scalp_contour *now, const char *what)
{
    uint32_t i;
    if (!hair__finite(now->center[0]) || !hair__finite(now->center[1]) || now->center[0] < 0 || now->center[0] > 1 || now->center[1] < 0 ||
        now->center[1] > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour.center (%g, %g) must be finite and inside [0,1]^2", what,
                          (double)now->center[0], (double)now->center[1]);
    if (!hair__finite(now->radius) || !(now->radius > 0) || now->radius > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour.radius = %g must be in (0, 1]", what, (double)now->radius);
    for (i = 0; i < HAIR__CS; i++) {
        const float R = now->radius + now->offsets[i];
        float p[2], q[2];
        if (!hair__finite(now->offsets[i])) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour.offsets[%u] is not finite", what, i);
        if (!(R > 0) || R > 1)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT,
                              "%s: contour radius + offsets[%u] = %g must be in (0, 1] (at 0 or below the contour would cross its centre)", what, i,
                              (double)R);
        contour_point(now, i, p);
        contour_point(was, i, q);
        /* a hair of float rounding is not leaving it */
        if (outside(p[0]) > outside(q[0]) + 1e-6f || outside(p[1]) > outside(q[1]) + 1e-6f)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour point %u (%g, %g) leaves the scalp, [0,1]^2 (it was at (%g, %g))", what, i,
                              (double)p[0], (double)p[1], (double)q[0], (double)q[1]);
    }
    return HAIR_OK;
}

/* Every descendant's mapped centre must stay on the scalp and its size in
 * (0, 1] (their contours may reach past the border, as subdivision's do). */
static hair_result check_descendants(hair_ctx *ctx, uint32_t slot, const scalp_map *m, const char *what)
{
    hair__walk w;
    uint32_t n;
    hair__walk_begin(ctx, &w, ctx->stack);
    hair__walk_subtree(ctx, &w, slot);
    for (n = 0; n < w.count; n++) {
        const uint32_t s = w.at[n];
        const hair__scalp_contour *sc = &ctx->scalp_contours[s];
        float p[2];
        uint32_t i;
        map_point(m, sc->center, p);
        if (!(p[0] >= 0 && p[0] <= 1 && p[1] >= 0 && p[1] <= 1))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: descendant 0x%x's contour centre would move to (%g, %g), off the scalp [0,1]^2", what,
                              hair__handle_of(ctx, s).id, (double)p[0], (double)p[1]);
        for (i = 0; i < HAIR__CS; i++)
            if (m->scale * (sc->radius + sc->offsets[i]) > 1)
                return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: descendant 0x%x's contour radius would grow to %g, more than 1", what,
                                  hair__handle_of(ctx, s).id, (double)(m->scale * (sc->radius + sc->offsets[i])));
    }
    return HAIR_OK;
}

/* The scalp's unit normal at (u, v). */
static void scalp_normal(const hair_ctx *ctx, const float uv[2], float n[3])
{
    float a[3], b[3];
    hair__scalp_eval(ctx, uv[0], uv[1], 0, a, b);
    hair__cross3(a, b, n);
    hair__normalize3(n);
}

/* v turned by the rotation that takes unit a to unit b (the smallest). */
static void turn_a_to_b(const float a[3], const float b[3], float v[3])
{
    float k[3], c = hair__dot3(a, b), kv[3], s, out[3], f;
    int i;
    hair__cross3(a, b, k);
    s = sqrtf(hair__dot3(k, k));
    if (s < 1e-9f) return; /* the same normal (or opposite, which the scalp never turns to) */
    for (i = 0; i < 3; i++) k[i] /= s;
    hair__cross3(k, v, kv);
    f = hair__dot3(k, v) * (1.0f - c);
    for (i = 0; i < 3; i++) out[i] = v[i] * c + kv[i] * s + k[i] * f;
    memcpy(v, out, sizeof out);
}

/* g's world contours changed as appendix A's are from contour `was` to
 * `now`, sample by sample. */
static void reshape_world(const hair_ctx *ctx, const hair__scalp_contour *was, const hair__scalp_contour *now, hair_gc *g)
{
    float a[HAIR__CS], b[HAIR__CS], ratio[HAIR__CS];
    uint32_t i, k;
    hair__scalp_world_radii(ctx, was, a);
    hair__scalp_world_radii(ctx, now, b);
    for (i = 0; i < HAIR__CS; i++) ratio[i] = a[i] > 1e-9f ? b[i] / a[i] : 1.0f;
    for (k = 0; k < ctx->K; k++) {
        float R[HAIR__CS], mean = 0;
        for (i = 0; i < HAIR__CS; i++) {
            R[i] = (g->radius[k] + g->offsets[k][i]) * ratio[i];
            mean += R[i];
        }
        mean /= HAIR__CS;
        g->radius[k] = mean;
        for (i = 0; i < HAIR__CS; i++) g->offsets[k][i] = R[i] - mean;
    }
}

/* g re-rooted at S(now's centre): every point turned with the scalp's
 * normal from was's centre to now's, about the root; the reference normal
 * turned alike and kept perpendicular to the first tangent. */
static void reroot(const hair_ctx *ctx, const hair__scalp_contour *was, const hair__scalp_contour *now, hair_gc *g)
{
    float n0[3], n1[3], P0[3], d[3], t[3];
    uint32_t k;
    int i;
    scalp_normal(ctx, was->center, n0);
    scalp_normal(ctx, now->center, n1);
    hair__scalp_eval(ctx, now->center[0], now->center[1], P0, 0, 0);
    for (k = ctx->K; k-- > 1;) {
        for (i = 0; i < 3; i++) d[i] = g->points[k][i] - g->points[0][i];
        turn_a_to_b(n0, n1, d);
        for (i = 0; i < 3; i++) g->points[k][i] = P0[i] + d[i];
    }
    memcpy(g->points[0], P0, sizeof P0);
    turn_a_to_b(n0, n1, g->normal0);
    for (i = 0; i < 3; i++) t[i] = g->points[1][i] - g->points[0][i];
    hair__normalize3(t);
    hair__perpendicular(t, g->normal0, g->normal0);
}

/* Puts the bound descendants back on slot's changed GC, turned about its
 * axis by m->rotate (as a twist of it would turn them), each re-rooted at
 * its mapped centre with its contours mapped. */
static void place_descendants(hair_ctx *ctx, uint32_t slot, const scalp_map *m)
{
    const hair_gc real = ctx->gcs[slot];
    uint32_t i, k;
    /* the turn: the bound points placed on the GC twisted by rotate */
    for (k = 0; k < ctx->K; k++) ctx->gcs[slot].twist[k] += m->rotate;
    for (i = 0; i < ctx->bound_count; i++) {
        const uint32_t s = ctx->bound_slots[i];
        hair__scalp_contour was = ctx->scalp_contours[s], now;
        hair_gc g = ctx->gcs[s];
        float n0[3], t[3];
        int j;
        map_contour(m, &was, &now);
        hair__touch(ctx, s);
        hair__follow(ctx, slot, ctx->bound + (size_t)i * (ctx->K + 1), 0, 0, &g);
        /* its frame keeps its bearing on the scalp (theta from u): the
         * follow turned the reference normal with the twist, undo that */
        memcpy(n0, ctx->gcs[s].normal0, sizeof n0);
        {
            float a[3], b[3];
            scalp_normal(ctx, was.center, a);
            scalp_normal(ctx, now.center, b);
            turn_a_to_b(a, b, n0);
        }
        hair__scalp_eval(ctx, now.center[0], now.center[1], g.points[0], 0, 0);
        for (j = 0; j < 3; j++) t[j] = g.points[1][j] - g.points[0][j];
        hair__normalize3(t);
        hair__perpendicular(t, n0, g.normal0);
        reshape_world(ctx, &was, &now, &g);
        hair__gc_keep_out(ctx, &g); /* §5.4 */
        ctx->gcs[s] = g;
        ctx->scalp_contours[s] = now;
    }
    ctx->gcs[slot] = real;
    for (i = 0; i < ctx->bound_count; i++) hair__gc_frames(ctx, ctx->bound_slots[i]);
}

/* Moves slot's contour to `now` and everything below by the map m. */
static hair_result apply(hair_ctx *ctx, uint32_t slot, const hair__scalp_contour *now, const scalp_map *m, const char *what)
{
    const hair__scalp_contour was = ctx->scalp_contours[slot];
    hair__scalp_contour sc = *now;
    hair_gc g = ctx->gcs[slot];
    hair_result r;
    hair__scalp_contour_box(&sc);
    if ((r = check_contour(ctx, &was, &sc, what)) != HAIR_OK) return r;
    if ((r = check_descendants(ctx, slot, m, what)) != HAIR_OK) return r;
    reroot(ctx, &was, &sc, &g);
    reshape_world(ctx, &was, &sc, &g);
    hair__gc_keep_out(ctx, &g); /* §5.4 */
    if ((r = hair__gc_validate(ctx, &g, ctx->K, what)) != HAIR_OK) return r;
    if (!memcmp(&sc, &was, sizeof sc)) return HAIR_OK; /* nothing moves */
    hair__journal_open(ctx, HAIR__REC_TOPOLOGY);
    /* the edited cluster's frames are read by binding (appendix C) */
    if (ctx->nodes[slot].flags & HAIR__NODE_FRAMES_STALE) hair__gc_frames(ctx, slot);
    hair__bind_descendants(ctx, slot); /* before the change */
    hair__touch(ctx, slot);
    ctx->gcs[slot] = g;
    ctx->scalp_contours[slot] = sc;
    hair__gc_frames(ctx, slot);
    place_descendants(ctx, slot, m);
    hair__journal_close(ctx);
    hair__mark_subtree_dirty(ctx, slot);
    ctx->owners_dirty = 1;
    return HAIR_OK;
}

static hair_result begin(hair_ctx *ctx, hair_cluster c, const void *arg, const char *what, uint32_t *slot)
{
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, what)) != HAIR_OK) return r;
    if ((r = hair__check_cluster(ctx, c, slot)) != HAIR_OK) return r;
    if (!arg || *(const uint32_t *)arg < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: its argument is NULL or not initialised", what);
    return HAIR_OK;
}

hair_result hair_cluster_edit_contour(hair_ctx *ctx, hair_cluster c, const hair_contour_edit *e)
{
    const char *what = "hair_cluster_edit_contour";
    hair_contour_edit d;
    hair__scalp_contour now;
    scalp_map m;
    uint32_t slot;
    hair_result r;
    if ((r = begin(ctx, c, e, what, &slot)) != HAIR_OK) return r;
    hair_contour_edit_init(&d);
    memcpy(&d, e, e->struct_size < sizeof d ? e->struct_size : sizeof d);
    if (!hair__finite_n(d.translate, 2) || d.translate[0] > 1 || d.translate[0] < -1 || d.translate[1] > 1 || d.translate[1] < -1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: translate (%g, %g) must be finite, |du|, |dv| <= 1", what, (double)d.translate[0],
                          (double)d.translate[1]);
    if (!hair__finite(d.scale) || !(d.scale > 0) || d.scale > 100)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: scale = %g must be in (0, 100]", what, (double)d.scale);
    if (!hair__finite(d.rotate) || d.rotate > 1e3f || d.rotate < -1e3f)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: rotate = %g must be finite, |rotate| <= 1e3", what, (double)d.rotate);
    memcpy(m.from, ctx->scalp_contours[slot].center, sizeof m.from);
    m.to[0] = m.from[0] + d.translate[0];
    m.to[1] = m.from[1] + d.translate[1];
    m.scale = d.scale;
    m.rotate = d.rotate;
    hair__sincos(d.rotate, &m.s, &m.c);
    map_contour(&m, &ctx->scalp_contours[slot], &now);
    return apply(ctx, slot, &now, &m, what);
}

hair_result hair_cluster_set_scalp_contour(hair_ctx *ctx, hair_cluster c, const hair_scalp_contour *contour)
{
    const char *what = "hair_cluster_set_scalp_contour";
    hair__scalp_contour now;
    scalp_map m;
    uint32_t slot;
    hair_result r;
    if ((r = begin(ctx, c, contour, what, &slot)) != HAIR_OK) return r;
    {
        hair_scalp_contour d;
        hair_scalp_contour_init(&d);
        memcpy(&d, contour, contour->struct_size < sizeof d ? contour->struct_size : sizeof d);
        memcpy(now.center, d.center, sizeof now.center);
        now.radius = d.radius;
        memcpy(now.offsets, d.offsets, sizeof now.offsets);
    }
    /* the descendants move with the centre and scale with the radius */
    memcpy(m.from, ctx->scalp_contours[slot].center, sizeof m.from);
    memcpy(m.to, now.center, sizeof m.to);
    m.scale = hair__finite(now.radius) && now.radius > 0 ? now.radius / ctx->scalp_contours[slot].radius : 1.0f;
    m.rotate = 0;
    m.c = 1;
    m.s = 0;
    return apply(ctx, slot, &now, &m, what);
}
