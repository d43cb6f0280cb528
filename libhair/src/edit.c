/*
 * Editing the hair tree at any level (paper §5.1, appendix C): bind/update
 * of every follower of the edited cluster, move/scale/twist of the region
 * around a picked control point with a falloff, curl through the twist
 * W(t), and temporary/local binding to a binder cluster. Copy/paste of
 * sub-tree styles (§5.2, paste.c) binds and follows with the same calls
 * (edit.h). Every change is journaled (journal.c).
 *
 * Followers of a cluster V are all the clusters whose chain of leaders
 * reaches V, a cluster's leader being its temporary binder while it is
 * bound and else its parent (§5.1: "bound to the binder cluster instead of
 * their parent clusters"): V's descendants (not just its children, as the
 * paper says) but for the sub-trees bound elsewhere, and the clusters bound
 * to V or to any of those, with theirs. At hair_edit_begin each follower's
 * control points, and the tip of its reference normal, are bound to V:
 * P = V(r, theta, t). At every step they move to V'(r, theta, t), V' being
 * the begin state of V with the step's change applied, so a drag never
 * accumulates error. Control point
 * 0 of a follower stays on the scalp (hair grows from where it was placed)
 * unless the edit moves roots too (hair_edit_desc.move_root).
 *
 * A step costs little on the calling thread: while V keeps its contours,
 * scales and twist (a move), each bound point's offset in V's frame is
 * the one computed at binding, and the followers' own frames are left to
 * the update's ranges (strand.c), which remake them in parallel.
 *
 * A mirrored edit (hair_edit_desc.symmetry, symmetry.c) edits the mirror
 * cluster in the same record: its followers are bound after the edited
 * cluster's (ctx->bound from bound_count on), and every step gives it the
 * step reflected through the sagittal plane from its own begin state.
 */
#include "edit.h"
#include "curl.h"
#include "curve.h"
#include "gc.h"
#include "journal.h"
#include "scalp.h"
#include "symmetry.h"
#include "tree.h"
#include "trig.h"
#include "vec.h"

/* The tip of a follower's reference normal is bound as one more point,
 * this far along the normal from control point 0. */
#define HAIR__NORMAL_TIP 0.25f

/* ---- followers ----------------------------------------------------------- */

/* The slot of the cluster slot follows (§5.1): its temporary binder while
 * it is bound to a live one, else its parent (HAIR__NONE for a root). */
static uint32_t leader_of(const hair_ctx *ctx, uint32_t slot)
{
    const hair__node *nd = &ctx->nodes[slot];
    if (nd->temp_binder) {
        hair_cluster b;
        uint32_t s;
        b.id = nd->temp_binder;
        if ((s = hair__slot_of(ctx, b)) != HAIR__NONE) return s;
    }
    return nd->parent;
}

/* 1 when the chain of leaders from slot reaches `leader`: an edit of
 * `leader` moves slot. The chain is at most max_clusters long. */
static int follows(const hair_ctx *ctx, uint32_t slot, uint32_t leader)
{
    uint32_t s = slot, n;
    for (n = 0; n < ctx->desc.max_clusters; n++) {
        s = leader_of(ctx, s);
        if (s == HAIR__NONE) return 0;
        if (s == leader) return 1;
    }
    return 0;
}

/* Lists in w, from bound_slots[at] on, every cluster whose chain of
 * leaders reaches slot: its children that are not bound elsewhere and the
 * clusters bound to it, then theirs, breadth first. Every cluster has one
 * leader, so no cluster can be listed twice (and the walk's marks make
 * sure of it). */
static void list_followers(hair_ctx *ctx, uint32_t slot, uint32_t at, hair__walk *w)
{
    const uint32_t C = ctx->desc.max_clusters;
    /* scratch while listing: the clusters bound to each binder, as lists
     * threaded through slot_map (heads) and stack (links) */
    uint32_t *bound_head = ctx->slot_map, *bound_next = ctx->stack;
    uint32_t s, head = 0;
    for (s = 0; s < C; s++) bound_head[s] = HAIR__NONE;
    for (s = C; s-- > 0;) {
        uint32_t b;
        if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE) || !ctx->nodes[s].temp_binder) continue;
        if ((b = leader_of(ctx, s)) == ctx->nodes[s].parent) continue; /* its binder is gone */
        bound_next[s] = bound_head[b];
        bound_head[b] = s;
    }
    hair__walk_begin(ctx, w, ctx->bound_slots);
    w->at = ctx->bound_slots + at;
    w->cap = C - at;
    hair__walk_mark(ctx, slot);
    for (s = slot;;) {
        uint32_t c;
        for (c = ctx->nodes[s].first_child; c < C; c = ctx->nodes[c].next_sibling)
            if (leader_of(ctx, c) == s && !hair__walk_push(ctx, w, c)) break;
        /* a child bound to its own parent was listed above already */
        for (c = bound_head[s]; c < C; c = bound_next[c]) hair__walk_push(ctx, w, c);
        if (head == w->count) break;
        s = w->at[head++];
    }
}

void hair__bind_cluster(const hair_ctx *ctx, uint32_t to, const float *samples, uint32_t slot, hair__bound *b)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t K = ctx->K;
    float tip[3], n0[3];
    uint32_t k;
    for (k = 0; k < K; k++) hair__bind_point(ctx, to, samples, g->points[k], &b[k]);
    memcpy(n0, g->normal0, sizeof n0);
    hair__normalize3(n0);
    tip[0] = g->points[0][0] + HAIR__NORMAL_TIP * n0[0];
    tip[1] = g->points[0][1] + HAIR__NORMAL_TIP * n0[1];
    tip[2] = g->points[0][2] + HAIR__NORMAL_TIP * n0[2];
    hair__bind_point(ctx, to, samples, tip, &b[K]);
}

/* The part of a GC that hair__bound's offsets depend on. */
static int same_cross_section(const hair_gc *a, const hair_gc *b, uint32_t K)
{
    return !memcmp(a->radius, b->radius, K * sizeof a->radius[0]) && !memcmp(a->offsets, b->offsets, K * sizeof a->offsets[0]) &&
           !memcmp(a->scale_n, b->scale_n, K * sizeof a->scale_n[0]) && !memcmp(a->scale_b, b->scale_b, K * sizeof a->scale_b[0]) &&
           !memcmp(a->twist, b->twist, K * sizeof a->twist[0]);
}

void hair__bind_descendants(hair_ctx *ctx, uint32_t slot)
{
    float samples[3 * HAIR__CLOSEST_MAX_SAMPLES];
    hair__walk w;
    uint32_t i;
    hair__walk_begin(ctx, &w, ctx->bound_slots);
    hair__walk_subtree(ctx, &w, slot);
    ctx->bound_count = w.count;
    hair__curve_samples(&ctx->gcs[slot].points[0][0], ctx->K, samples);
    for (i = 0; i < ctx->bound_count; i++) hair__bind_cluster(ctx, slot, samples, ctx->bound_slots[i], ctx->bound + (size_t)i * (ctx->K + 1));
}

uint32_t hair__followers_list(hair_ctx *ctx, uint32_t slot, uint32_t at)
{
    hair__walk w;
    list_followers(ctx, slot, at, &w);
    return w.count;
}

void hair__followers_bind(hair_ctx *ctx, uint32_t slot, uint32_t at, uint32_t count)
{
    float samples[3 * HAIR__CLOSEST_MAX_SAMPLES];
    uint32_t i;
    if (!count) return;
    hair__curve_samples(&ctx->gcs[slot].points[0][0], ctx->K, samples);
    for (i = at; i < at + count; i++) hair__follower_rebind(ctx, slot, samples, i);
}

void hair__follower_rebind(hair_ctx *ctx, uint32_t to, const float *samples, uint32_t i)
{
    const uint32_t per = ctx->K + 1;
    hair__bound *b = ctx->bound + (size_t)i * per;
    uint32_t k;
    hair__bind_cluster(ctx, to, samples, ctx->bound_slots[i], b);
    for (k = 0; k < per; k++) hair__gc_offset(ctx, to, b[k].r, b[k].theta, b[k].t, &b[k].off_n, &b[k].off_b);
}

/* Binds every cluster that follows slot (descendants and temporarily bound
 * clusters with their descendants) into ctx->bound, and then those of
 * `mirror` unless it is HAIR__NONE or slot itself (the two sets are
 * disjoint: hair_edit_begin refuses a mirror that follows slot or that slot
 * follows). */
static void bind_followers(hair_ctx *ctx, uint32_t slot, uint32_t mirror)
{
    ctx->bound_count = hair__followers_list(ctx, slot, 0);
    hair__followers_bind(ctx, slot, 0, ctx->bound_count);
    ctx->bind_cross_section = ctx->gcs[slot];
    ctx->mirror_bound_count = 0;
    if (mirror == HAIR__NONE || mirror == slot) return;
    ctx->mirror_bound_count = hair__followers_list(ctx, mirror, ctx->bound_count);
    hair__followers_bind(ctx, mirror, ctx->bound_count, ctx->mirror_bound_count);
    ctx->mirror_cross_section = ctx->gcs[mirror];
}

void hair__follow(const hair_ctx *ctx, uint32_t to, const hair__bound *b, int move_root, int offsets_hold, hair_gc *g)
{
    const uint32_t K = ctx->K;
    float p0[3], tip[3], n[3], on[HAIR_MAX_CONTROL_POINTS + 1], ob[HAIR_MAX_CONTROL_POINTS + 1];
    uint32_t k;
    /* offsets_hold: the cluster bound to kept its cross-section since the
     * binding, so eq. 4's offsets are the ones stored with it */
    for (k = 0; k <= K; k++) {
        if (offsets_hold) {
            on[k] = b[k].off_n;
            ob[k] = b[k].off_b;
        } else {
            hair__gc_offset(ctx, to, b[k].r, b[k].theta, b[k].t, &on[k], &ob[k]);
        }
    }
    for (k = move_root ? 0 : 1; k < K; k++) hair__gc_place(ctx, to, b[k].t, on[k], ob[k], g->points[k]);
    /* the reference normal turns with the binder (a twist turns the
     * follower's own frame too) */
    hair__gc_place(ctx, to, b[0].t, on[0], ob[0], p0);
    hair__gc_place(ctx, to, b[K].t, on[K], ob[K], tip);
    n[0] = tip[0] - p0[0];
    n[1] = tip[1] - p0[1];
    n[2] = tip[2] - p0[2];
    if (hair__normalize3(n) > 1e-6f) memcpy(g->normal0, n, sizeof n);
}

void hair__root_on_scalp(const hair_ctx *ctx, uint32_t slot, float p[3], float uv[2])
{
    hair__scalp_project(ctx, p, ctx->scalp_contours[slot].center, uv);
    hair__scalp_eval(ctx, uv[0], uv[1], p, 0, 0);
}

void hair__move_contour(hair_ctx *ctx, uint32_t slot, const float uv[2])
{
    hair__scalp_contour *sc = &ctx->scalp_contours[slot];
    if (uv[0] == sc->center[0] && uv[1] == sc->center[1]) return;
    sc->center[0] = uv[0];
    sc->center[1] = uv[1];
    hair__scalp_contour_box(sc);
    ctx->owners_dirty = 1;
}

void hair__followers_update(hair_ctx *ctx, uint32_t slot, uint32_t at, uint32_t count, int move_roots, int offsets_hold)
{
    uint32_t i;
    for (i = at; i < at + count; i++) {
        uint32_t s = ctx->bound_slots[i];
        hair__touch(ctx, s);
        hair__follow(ctx, slot, ctx->bound + (size_t)i * (ctx->K + 1), move_roots, offsets_hold, &ctx->gcs[s]);
        if (move_roots) {
            float uv[2];
            hair__root_on_scalp(ctx, s, ctx->gcs[s].points[0], uv);
            hair__move_contour(ctx, s, uv);
        }
        hair__gc_keep_out(ctx, &ctx->gcs[s]); /* §5.4, eq. 6 */
        /* the frames are made again by the update's ranges, in parallel
         * (a leaf's while its strands are): they were most of a drag step */
        ctx->nodes[s].flags |= HAIR__NODE_FRAMES_STALE | HAIR__NODE_DIRTY;
    }
    if (count) ctx->frames_stale = 1;
}


/* ---- edits ---------------------------------------------------------------- */

void hair_edit_desc_init(hair_edit_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->falloff = 2.0f;
}

void hair_edit_params_init(hair_edit_params *p)
{
    if (!p) return;
    memset(p, 0, sizeof *p);
    p->struct_size = (uint32_t)sizeof *p;
    p->scale_n = p->scale_b = p->radius_scale = 1.0f;
}

int32_t hair_edit_is_open(const hair_ctx *ctx)
{
    return ctx ? ctx->edit_open : 0;
}

/* The mirror of the cluster in slot for a mirrored edit (symmetry.c):
 * HAIR_E_NOT_FOUND when it has none, HAIR_E_ARGUMENT when one follows the
 * other. */
static hair_result edit_mirror_of(hair_ctx *ctx, uint32_t slot, uint32_t *mirror)
{
    const hair__scalp_contour *sc = &ctx->scalp_contours[slot];
    const uint32_t id = hair__handle_of(ctx, slot).id;
    uint32_t m = hair__mirror_of(ctx, slot);
    if (m == HAIR__NONE)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_NOT_FOUND,
                          "hair_edit_begin: symmetry: cluster 0x%x has no mirror (no cluster of depth %u has its scalp centre near (%g, %g), the mirror of (%g, %g))",
                          id, ctx->nodes[slot].depth, (double)(1 - sc->center[0]), (double)sc->center[1], (double)sc->center[0], (double)sc->center[1]);
    if (m != slot && (follows(ctx, m, slot) || follows(ctx, slot, m)))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT,
                          "hair_edit_begin: symmetry: cluster 0x%x and its mirror 0x%x are temporarily bound, one following the other: the edit would move one twice",
                          id, hair__handle_of(ctx, m).id);
    *mirror = m;
    return HAIR_OK;
}

hair_result hair_edit_begin(hair_ctx *ctx, hair_cluster c, const hair_edit_desc *desc)
{
    hair_edit_desc d;
    uint32_t slot, mirror = HAIR__NONE, mirror_id = 0;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_edit_begin")) != HAIR_OK) return r;
    if (ctx->desc.flags & HAIR_CTX_RUNTIME)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_edit_begin: the context was made with HAIR_CTX_RUNTIME, which holds no edit bindings");
    if ((r = hair__check_cluster(ctx, c, &slot)) != HAIR_OK) return r;
    if (!desc || desc->struct_size < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_begin: desc is NULL or not initialised");
    hair_edit_desc_init(&d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    if (d.control_point >= ctx->K)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_begin: control_point = %u must be below %u", d.control_point, ctx->K);
    if (!hair__finite(d.falloff) || d.falloff < 0 || d.falloff > 16)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_begin: falloff = %g must be in [0, 16]", (double)d.falloff);
    if (d.symmetry != 0 && d.symmetry != 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_begin: symmetry = %d must be 0 or 1", (int)d.symmetry);
    if (d.symmetry && (r = edit_mirror_of(ctx, slot, &mirror)) != HAIR_OK) return r;
    if (mirror != HAIR__NONE && mirror != slot) mirror_id = hair__handle_of(ctx, mirror).id;
    /* The followers' binding from the last edit of this cluster still
     * holds if nothing changed since: reusing it makes an edit and its
     * inverse return every follower exactly, where binding again could pick
     * another closest point on a curved skeleton and drift (§8). */
    /* binding reads the edited cluster's frames at every follower point */
    if (ctx->nodes[slot].flags & HAIR__NODE_FRAMES_STALE) hair__gc_frames(ctx, slot);
    if (mirror_id && (ctx->nodes[mirror].flags & HAIR__NODE_FRAMES_STALE)) hair__gc_frames(ctx, mirror);
    if (!(ctx->bind_cache_id == c.id && ctx->bind_cache_mirror == mirror_id && ctx->bind_cache_serial == ctx->change_serial))
        bind_followers(ctx, slot, mirror);
    hair__journal_open(ctx, 0);
    ctx->edit_open = 1;
    ctx->edit_slot = slot;
    ctx->edit_point = d.control_point;
    ctx->edit_desc = d;
    ctx->edit_gc0 = ctx->gcs[slot];
    ctx->edit_mirror = mirror;
    if (mirror_id) ctx->edit_mirror_gc0 = ctx->gcs[mirror];
    return HAIR_OK;
}

/* Weight of control point j for an edit picked at k: 1 at k, falling to 0
 * at falloff + 1 control points away along a smooth cosine. */
static float falloff_weight(const hair_edit_desc *d, uint32_t j)
{
    float dist = (float)(j > d->control_point ? j - d->control_point : d->control_point - j), x, s, c;
    if (d->whole) return 1.0f;
    if (dist >= d->falloff + 1.0f) return 0.0f;
    x = dist / (d->falloff + 1.0f);
    hair__sincos(HAIR__PI * x, &s, &c);
    return 0.5f * (1.0f + c);
}

static hair_result check_params(hair_ctx *ctx, const hair_edit_params *p)
{
    if (!hair__finite_n(p->translate, 3) || p->translate[0] > 1e4f || p->translate[0] < -1e4f || p->translate[1] > 1e4f ||
        p->translate[1] < -1e4f || p->translate[2] > 1e4f || p->translate[2] < -1e4f)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_apply: translate (%g, %g, %g) must be finite, |x| <= 1e4 cm",
                          (double)p->translate[0], (double)p->translate[1], (double)p->translate[2]);
    if (!hair__finite(p->scale_n) || !(p->scale_n > 0) || p->scale_n > 100)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_apply: scale_n = %g must be in (0, 100]", (double)p->scale_n);
    if (!hair__finite(p->scale_b) || !(p->scale_b > 0) || p->scale_b > 100)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_apply: scale_b = %g must be in (0, 100]", (double)p->scale_b);
    if (!hair__finite(p->radius_scale) || !(p->radius_scale > 0) || p->radius_scale > 100)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_apply: radius_scale = %g must be in (0, 100]", (double)p->radius_scale);
    if (!hair__finite(p->twist) || p->twist > 1e3f || p->twist < -1e3f)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_apply: twist = %g must be finite, |twist| <= 1e3", (double)p->twist);
    return HAIR_OK;
}

/* Writes a new GC for the edited (or curled) cluster and moves its
 * followers, entries [at, at + count) of ctx->bound bound when it had the
 * cross-section `bound_to` (their roots too when move_roots). g has been
 * validated. */
static void commit_range(hair_ctx *ctx, uint32_t slot, const hair_gc *g, int move_roots, uint32_t at, uint32_t count, const hair_gc *bound_to)
{
    hair__touch(ctx, slot);
    ctx->gcs[slot] = *g;
    hair__gc_keep_out(ctx, &ctx->gcs[slot]); /* §5.4, eq. 6 */
    hair__gc_frames(ctx, slot);
    hair__followers_update(ctx, slot, at, count, move_roots, same_cross_section(&ctx->gcs[slot], bound_to, ctx->K));
    /* only what moved regenerates: the cluster and its followers (a
     * temporarily bound descendant and its sub-tree stay where they are) */
    ctx->nodes[slot].flags |= HAIR__NODE_DIRTY;
}

/* The edited cluster's new GC and its followers (an edit step, curl). */
static void commit(hair_ctx *ctx, uint32_t slot, const hair_gc *g, int move_roots)
{
    commit_range(ctx, slot, g, move_roots, 0, ctx->bound_count, &ctx->bind_cross_section);
}

/* slot's GC gc0 with the step p applied around the picked control point
 * (for the edited cluster, or its mirror); with move_root, *uv is where its
 * root lands on the scalp. */
static void step_gc(const hair_ctx *ctx, uint32_t slot, const hair_gc *gc0, const hair_edit_params *p, hair_gc *g, float uv[2])
{
    uint32_t j, i, levels[HAIR_MAX_DEPTH];
    const int curled = hair__curl_chain(ctx, slot, 0, levels) > 0;
    *g = *gc0;
    for (j = 0; j < ctx->K; j++) {
        float w = falloff_weight(&ctx->edit_desc, j), rs = 1.0f + w * (p->radius_scale - 1.0f);
        if (j > 0 || ctx->edit_desc.move_root) {
            float move[3];
            move[0] = w * p->translate[0];
            move[1] = w * p->translate[1];
            move[2] = w * p->translate[2];
            /* under curled ancestors the skeleton is seen turned (curl.c):
             * the point the user drags moves by translate where it is seen */
            if (curled) hair__curl_base_vector(ctx, slot, (float)j / (float)(ctx->K - 1), move);
            g->points[j][0] += move[0];
            g->points[j][1] += move[1];
            g->points[j][2] += move[2];
        }
        g->scale_n[j] *= 1.0f + w * (p->scale_n - 1.0f);
        g->scale_b[j] *= 1.0f + w * (p->scale_b - 1.0f);
        g->radius[j] *= rs;
        for (i = 0; i < HAIR__CS; i++) g->offsets[j][i] *= rs;
        g->twist[j] += w * p->twist;
    }
    if (ctx->edit_desc.move_root) {
        /* the root lands on the scalp; the points the edit moves at least
         * as much as the root go with its landing (so a whole skeleton
         * dragged by its root keeps its shape), the others in proportion */
        const float w0 = falloff_weight(&ctx->edit_desc, 0);
        float want[3], d[3];
        memcpy(want, g->points[0], sizeof want);
        hair__root_on_scalp(ctx, slot, g->points[0], uv);
        for (i = 0; i < 3; i++) d[i] = g->points[0][i] - want[i];
        for (j = 1; j < ctx->K && w0 > 0; j++) {
            const float w = falloff_weight(&ctx->edit_desc, j), f = w >= w0 ? 1.0f : w / w0;
            for (i = 0; i < 3; i++) g->points[j][i] += f * d[i];
        }
    }
}

/* The step the mirror takes (hair.h "symmetry"): the translation reflected
 * through the sagittal plane and the twist negated; for a cluster that is
 * its own mirror, the half of the step and its reflection: the move along
 * the plane, no twist. */
static void mirror_step(const hair_ctx *ctx, const hair_edit_params *p, int self, hair_edit_params *out)
{
    hair__plane pl;
    hair__sagittal_plane(ctx, &pl);
    *out = *p;
    if (self) {
        hair__plane_part(&pl, p->translate, out->translate);
        out->twist = 0;
    } else {
        hair__mirror_vector(&pl, p->translate, out->translate);
        out->twist = -p->twist;
    }
}

hair_result hair_edit_apply(hair_ctx *ctx, const hair_edit_params *params)
{
    hair_edit_params p, pm;
    hair_gc g, gm;
    hair_result r;
    uint32_t m;
    float uv[2], uvm[2];
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!ctx->edit_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_edit_apply: no edit is open (hair_edit_begin first)");
    if (!params || params->struct_size < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_edit_apply: params is NULL or not initialised");
    hair_edit_params_init(&p);
    memcpy(&p, params, params->struct_size < sizeof p ? params->struct_size : sizeof p);
    if ((r = check_params(ctx, &p)) != HAIR_OK) return r;
    m = ctx->edit_mirror;
    if (m == ctx->edit_slot) {
        mirror_step(ctx, &p, 1, &pm);
        p = pm;
    }
    step_gc(ctx, ctx->edit_slot, &ctx->edit_gc0, &p, &g, uv);
    if ((r = hair__gc_validate(ctx, &g, ctx->K, "hair_edit_apply")) != HAIR_OK) return r;
    if (m != HAIR__NONE && m != ctx->edit_slot) {
        /* both sides checked before either moves */
        mirror_step(ctx, &p, 0, &pm);
        step_gc(ctx, m, &ctx->edit_mirror_gc0, &pm, &gm, uvm);
        if ((r = hair__gc_validate(ctx, &gm, ctx->K, "hair_edit_apply (the mirror)")) != HAIR_OK) return r;
    }
    if (ctx->edit_desc.move_root) {
        hair__touch(ctx, ctx->edit_slot);
        hair__move_contour(ctx, ctx->edit_slot, uv);
    }
    commit(ctx, ctx->edit_slot, &g, ctx->edit_desc.move_root);
    if (m != HAIR__NONE && m != ctx->edit_slot) {
        if (ctx->edit_desc.move_root) {
            hair__touch(ctx, m);
            hair__move_contour(ctx, m, uvm);
        }
        commit_range(ctx, m, &gm, ctx->edit_desc.move_root, ctx->bound_count, ctx->mirror_bound_count, &ctx->mirror_cross_section);
    }
    return HAIR_OK;
}

hair_result hair_edit_move(hair_ctx *ctx, float dx, float dy, float dz)
{
    hair_edit_params p;
    hair_edit_params_init(&p);
    p.translate[0] = dx;
    p.translate[1] = dy;
    p.translate[2] = dz;
    return hair_edit_apply(ctx, &p);
}

hair_result hair_edit_scale(hair_ctx *ctx, float scale_n, float scale_b, float radius_scale)
{
    hair_edit_params p;
    hair_edit_params_init(&p);
    p.scale_n = scale_n;
    p.scale_b = scale_b;
    p.radius_scale = radius_scale;
    return hair_edit_apply(ctx, &p);
}

hair_result hair_edit_twist(hair_ctx *ctx, float angle)
{
    hair_edit_params p;
    hair_edit_params_init(&p);
    p.twist = angle;
    return hair_edit_apply(ctx, &p);
}

/* After an edit the followers sit exactly at V(bound): the binding stays
 * good for the next edit of the same cluster until anything else changes. */
static void remember_binding(hair_ctx *ctx)
{
    const uint32_t m = ctx->edit_mirror;
    ctx->bind_cache_id = hair__handle_of(ctx, ctx->edit_slot).id;
    ctx->bind_cache_mirror = m != HAIR__NONE && m != ctx->edit_slot ? hair__handle_of(ctx, m).id : 0;
    ctx->bind_cache_serial = ctx->change_serial;
}

hair_result hair_edit_end(hair_ctx *ctx)
{
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!ctx->edit_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_edit_end: no edit is open");
    ctx->edit_open = 0;
    hair__journal_close(ctx);
    remember_binding(ctx);
    return HAIR_OK;
}

hair_result hair_edit_cancel(hair_ctx *ctx)
{
    hair_edit_params identity;
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!ctx->edit_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_edit_cancel: no edit is open");
    if (!hair__journal_revert(ctx)) {
        /* no journal to restore from: step back to the begin state */
        hair_edit_params_init(&identity);
        hair_edit_apply(ctx, &identity);
        hair__journal_discard(ctx);
    }
    ctx->edit_open = 0;
    remember_binding(ctx);
    return HAIR_OK;
}

/* ---- bind (public) --------------------------------------------------------- */

hair_result hair_cluster_bind(const hair_ctx *ctx, hair_cluster c, const float p[3], float *r, float *theta, float *t)
{
    uint32_t s = hair__slot_of(ctx, c);
    hair__bound b;
    if (!p) return HAIR_E_ARGUMENT;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    if (!hair__finite_n(p, 3)) return HAIR_E_ARGUMENT;
    hair__bind_point(ctx, s, NULL, p, &b);
    {
        /* under curls (curl.c) p is a curled point: undo the curls at the
         * t found, bind again, until t settles (the curls turn about axes
         * near the cluster's, so t moves little) */
        uint32_t levels[HAIR_MAX_DEPTH], iter;
        if (hair__curl_chain(ctx, s, 1, levels))
            for (iter = 0; iter < 8; iter++) {
                float q[3], t0 = b.t;
                memcpy(q, p, sizeof q);
                hair__curl_base_point(ctx, s, b.t, 1, q);
                hair__bind_point(ctx, s, NULL, q, &b);
                if (b.t - t0 < 1e-6f && t0 - b.t < 1e-6f) break;
            }
    }
    if (r) *r = b.r;
    if (theta) *theta = b.theta;
    if (t) *t = b.t;
    return HAIR_OK;
}

/* ---- curl -------------------------------------------------------------------- */

void hair_curl_desc_init(hair_curl_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->turns = 2.0f;
}

hair_result hair_cluster_curl(hair_ctx *ctx, hair_cluster c, const hair_curl_desc *desc)
{
    hair_curl_desc d;
    hair__curl cu;
    uint32_t slot;
    hair_result r;
    float rate, limit;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_curl")) != HAIR_OK) return r;
    if ((r = hair__check_cluster(ctx, c, &slot)) != HAIR_OK) return r;
    if (!desc || desc->struct_size < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_curl: desc is NULL or not initialised");
    hair_curl_desc_init(&d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    if (!hair__finite(d.turns) || d.turns > 100 || d.turns < -100)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_curl: turns = %g must be finite, |turns| <= 100", (double)d.turns);
    if (!hair__finite(d.phase) || d.phase > 1e3f || d.phase < -1e3f)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_curl: phase = %g must be finite, |phase| <= 1e3", (double)d.phase);
    if (!hair__finite(d.ramp) || d.ramp < 0 || !(d.ramp < 1))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_curl: ramp = %g must be in [0, 1)", (double)d.ramp);
    if (!hair__finite(d.radius) || d.radius < 0 || d.radius > 1e3f)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_curl: radius = %g must be in [0, 1e3] cm", (double)d.radius);
    memset(&cu, 0, sizeof cu);
    if (d.turns != 0 || d.radius > 0) { /* else no curl: every field 0 */
        cu.turns = d.turns;
        cu.phase = d.phase;
        cu.ramp = d.ramp;
        cu.radius = d.radius;
    }
    /* the strands sample every turn they carry: the turns per unit of t
     * of this curl and of the others on the branch must fit their segments */
    rate = hair__curl_branch_rate(ctx, slot, &cu);
    limit = (float)ctx->strands.segments / HAIR__CURL_SEGMENTS_PER_TURN;
    if (rate > limit)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT,
                          "hair_cluster_curl: turns = %g winds the strands of cluster 0x%x's branch %g turns per unit of length, more than their %u "
                          "segments hold (%g at %d segments a turn): raise hair_strand_desc.segments to %u or more",
                          (double)d.turns, c.id, (double)rate, ctx->strands.segments, (double)limit, HAIR__CURL_SEGMENTS_PER_TURN,
                          (unsigned)(rate * HAIR__CURL_SEGMENTS_PER_TURN + 0.999f));
    if (!memcmp(&cu, &ctx->nodes[slot].curl, sizeof cu)) return HAIR_OK;
    hair__journal_open(ctx, 0);
    hair__touch(ctx, slot);
    ctx->nodes[slot].curl = cu;
    hair__journal_close(ctx);
    hair__mark_subtree_dirty(ctx, slot);
    return HAIR_OK;
}

hair_result hair_cluster_get_curl(const hair_ctx *ctx, hair_cluster c, hair_curl_desc *out)
{
    uint32_t s = hair__slot_of(ctx, c);
    const hair__curl *cu;
    if (!out) return HAIR_E_ARGUMENT;
    hair_curl_desc_init(out);
    out->turns = 0;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    cu = &ctx->nodes[s].curl;
    out->turns = cu->turns;
    out->phase = cu->phase;
    out->ramp = cu->ramp;
    out->radius = cu->radius;
    return HAIR_OK;
}

/* ---- temporary binding -------------------------------------------------------- */

hair_result hair_cluster_bind_temporary(hair_ctx *ctx, hair_cluster binder, const hair_cluster *clusters, uint32_t count)
{
    uint32_t b, i;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_bind_temporary")) != HAIR_OK) return r;
    if ((r = hair__check_cluster(ctx, binder, &b)) != HAIR_OK)
        return hair__fail(HAIR__MSG(ctx), r, "hair_cluster_bind_temporary: binder = 0x%x is a stale or invalid handle", binder.id);
    if (!clusters && count) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_bind_temporary: clusters is NULL");
    if (count > ctx->desc.max_clusters)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_bind_temporary: count = %u is more than there are clusters", count);
    /* binding a cluster the binder follows would make the binder follow
     * itself; nothing else can: a cluster has one leader (hair.h). The
     * binder's chain does not pass through any of them, so binding one
     * cannot change it for the next. */
    for (i = 0; i < count; i++) {
        uint32_t s;
        if ((r = hair__check_cluster(ctx, clusters[i], &s)) != HAIR_OK)
            return hair__fail(HAIR__MSG(ctx), r, "hair_cluster_bind_temporary: clusters[%u] = 0x%x is a stale or invalid handle", i, clusters[i].id);
        if (s == b)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_bind_temporary: clusters[%u] = 0x%x is the binder itself", i, clusters[i].id);
        if (follows(ctx, b, s))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT,
                              "hair_cluster_bind_temporary: the binder 0x%x follows clusters[%u] = 0x%x (its ancestor or its binder's): bound to it, it would follow itself",
                              binder.id, i, clusters[i].id);
    }
    hair__journal_open(ctx, 0);
    for (i = 0; i < count; i++) {
        uint32_t s = hair__slot_of(ctx, clusters[i]);
        if (ctx->nodes[s].temp_binder == binder.id) continue;
        hair__touch(ctx, s);
        ctx->nodes[s].temp_binder = binder.id;
    }
    hair__journal_close(ctx);
    return HAIR_OK;
}

hair_result hair_cluster_release_temporary(hair_ctx *ctx, hair_cluster binder)
{
    uint32_t b, s;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_release_temporary")) != HAIR_OK) return r;
    if ((r = hair__check_cluster(ctx, binder, &b)) != HAIR_OK)
        return hair__fail(HAIR__MSG(ctx), r, "hair_cluster_release_temporary: binder = 0x%x is a stale or invalid handle", binder.id);
    /* nothing moves: each released cluster follows its parent from where
     * it is (the next edit binds it there) */
    hair__journal_open(ctx, 0);
    for (s = 0; s < ctx->desc.max_clusters; s++)
        if ((ctx->nodes[s].flags & HAIR__NODE_ALIVE) && ctx->nodes[s].temp_binder == binder.id) {
            hair__touch(ctx, s);
            ctx->nodes[s].temp_binder = 0;
        }
    hair__journal_close(ctx);
    return HAIR_OK;
}

hair_cluster hair_cluster_temporary_binder(const hair_ctx *ctx, hair_cluster c)
{
    uint32_t s = hair__slot_of(ctx, c);
    hair_cluster none = {0}, b;
    if (s == HAIR__NONE) return none;
    b.id = ctx->nodes[s].temp_binder;
    return hair__slot_of(ctx, b) == HAIR__NONE ? none : b;
}
