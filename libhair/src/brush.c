/*
 * Brush strokes on the hair tree (hair.h "brushes"; the tools are
 * brush_shape.c and brush_cut.c): the paper edits one picked control point
 * at a time (§5.1); a brush changes every cluster of one depth whose
 * skeleton passes under it, and the clusters below follow by the edit's
 * bind/update (edit.c), so one stroke styles whole root clusters at depth 0
 * and fine locks at the leaves.
 *
 * A stroke is one record of the undo journal, opened at hair_brush_begin.
 * The first time a sample changes a cluster it is touched (its image saved)
 * and its followers are listed and bound to it (appendix C), in a range of
 * ctx->bound of their own: ctx->brush_slots lists the brushed clusters,
 * ctx->brush_bound_at where each one's range begins. After each change the
 * cluster's followers are placed again on its GC (V(r, theta, t) with its
 * binding: no error accumulates over a stroke). Every cluster is listed at
 * most once over the stroke, brushed or following (node marks, cleared when
 * the stroke closes): a cluster that follows a brushed one is not brushed
 * itself, and a brushed one is left out of the followers bound later.
 *
 * Which clusters: those of the desc's depth and the leaves shallower than
 * it (the tree cut at that depth), whose skeleton comes under the brush.
 * How much: the falloff of the distance from the brush centre, sampled at
 * 8 points per control interval of the skeleton; each control point takes
 * the largest under its hat (1 within half an interval of the point,
 * falling linearly to 0 at its neighbours), so a skeleton passing under the
 * brush between two control points moves both, and the curve there moves
 * as far as the brush asks (the Catmull-Rom weights of the two sum to
 * about 1 between them).
 *
 * With symmetry (brush_mirror.c, symmetry.c) each brushed cluster and its
 * mirror are changed together, as a pair, when the first of the two comes
 * under the brush: each takes the sample with its own weights and the
 * reflected sample with the other's, the weights of the cluster on the
 * side u < 1/2 first on both, so that the pair stays mirror images
 * (hair.h "symmetry").
 */
#include "brush.h"
#include "curve.h"
#include "edit.h"
#include "falloff.h"
#include "frizz.h"
#include "gc.h"
#include "journal.h"
#include "tree.h"
#include "vec.h"

/* The tools: names, whether their clusters' followers are bound (not for
 * frizz, which moves nothing), whether they keep eq. 4's cross-section
 * (so the followers' offsets computed at binding hold), whether a negative
 * strength means anything, and whether the followers' lengths are kept as
 * the brushed clusters' are. */
typedef struct tool_info {
    const char *name;
    int binds;
    int keeps_cross_section;
    int inverts;
    int restores_lengths; /* the followers get their lengths back too */
} tool_info;

static const tool_info tools[HAIR_BRUSH_TOOL_COUNT] = {
    {0, 0, 0, 0, 0},
    {"comb", 1, 1, 0, 1},
    {"length", 1, 1, 1, 0},
    {"cut", 1, 0, 0, 0},
    {"puff", 1, 1, 1, 1},
    {"smooth", 1, 1, 0, 1},
    {"clump", 1, 0, 1, 0},
    {"frizz", 0, 1, 1, 0},
};

const char *hair_brush_tool_name(int32_t tool)
{
    return tool > 0 && tool < HAIR_BRUSH_TOOL_COUNT ? tools[tool].name : 0;
}

int32_t hair_brush_tool_from_name(const char *name)
{
    int32_t t;
    if (!name) return 0;
    for (t = 1; t < HAIR_BRUSH_TOOL_COUNT; t++) {
        const char *a = tools[t].name, *b = name;
        while (*a && *a == *b) a++, b++;
        if (*a == *b) return t;
    }
    return 0;
}

/* ---- descs and samples ------------------------------------------------------ */

void hair_brush_desc_init(hair_brush_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->tool = HAIR_BRUSH_COMB;
    d->strength = 0.5f;
    d->falloff = HAIR_FALLOFF_SMOOTH;
    d->root_stiffness = 0.25f;
    hair_frizz_init(&d->frizz);
    d->frizz.amplitude = 0.5f;
}

void hair_brush_sample_init(hair_brush_sample *s)
{
    if (!s) return;
    memset(s, 0, sizeof *s);
    s->struct_size = (uint32_t)sizeof *s;
    s->dir[2] = -1;
    s->radius = 2.0f;
    s->pressure = 1.0f;
}

/* The caller's desc with defaults for what an older struct lacks, checked;
 * the message (into msg, cap bytes) names `what`. */
static hair_result read_desc(char *msg, size_t cap, const hair_brush_desc *in, hair_brush_desc *d, const char *what)
{
    if (!in || in->struct_size < 8) return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: desc is NULL or not initialised (hair_brush_desc_init)", what);
    hair_brush_desc_init(d);
    memcpy(d, in, in->struct_size < sizeof *d ? in->struct_size : sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->frizz.struct_size = (uint32_t)sizeof d->frizz;
    if (d->tool < 1 || d->tool >= HAIR_BRUSH_TOOL_COUNT)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: tool = %d is not a HAIR_BRUSH_* tool (1..%d)", what, (int)d->tool, HAIR_BRUSH_TOOL_COUNT - 1);
    if (!hair__finite(d->strength) || d->strength < -1 || d->strength > 1)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: strength = %g must be in [-1, 1]", what, (double)d->strength);
    if (d->strength < 0 && !tools[d->tool].inverts)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: strength = %g: the %s brush has no inverse (strength >= 0)", what, (double)d->strength,
                          tools[d->tool].name);
    if (d->falloff < 0 || d->falloff >= HAIR_FALLOFF_COUNT)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: falloff = %d is not a HAIR_FALLOFF_* curve (0..%d)", what, (int)d->falloff, HAIR_FALLOFF_COUNT - 1);
    if (!hair__finite(d->root_stiffness) || d->root_stiffness < 0 || d->root_stiffness > 1)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: root_stiffness = %g must be in [0, 1]", what, (double)d->root_stiffness);
    if (d->move_root != 0 && d->move_root != 1)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: move_root = %d must be 0 or 1", what, (int)d->move_root);
    if (d->cut_line != 0 && d->cut_line != 1)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: cut_line = %d must be 0 or 1", what, (int)d->cut_line);
    if (d->symmetry != 0 && d->symmetry != 1)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: symmetry = %d must be 0 or 1", what, (int)d->symmetry);
    return hair__frizz_check(msg, cap, &d->frizz, what);
}

static int camera_ok(const hair_camera *c)
{
    float f[3];
    if (c->struct_size != sizeof *c || !hair__finite_n(c->eye, 3) || !hair__finite_n(c->target, 3) || !hair__finite_n(c->up, 3) ||
        !hair__finite(c->fov_y) || !(c->fov_y > 0.01f && c->fov_y < 3.0f) || !hair__finite(c->znear) || !(c->znear > 0))
        return 0;
    f[0] = c->target[0] - c->eye[0];
    f[1] = c->target[1] - c->eye[1];
    f[2] = c->target[2] - c->eye[2];
    return hair__dot3(f, f) > 0;
}

static hair_result read_sample(char *msg, size_t cap, const hair_brush_sample *in, hair_brush_sample *s, const char *what)
{
    if (!in || in->struct_size < 8) return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: sample is NULL or not initialised (hair_brush_sample_init)", what);
    hair_brush_sample_init(s);
    memcpy(s, in, in->struct_size < sizeof *s ? in->struct_size : sizeof *s);
    s->struct_size = (uint32_t)sizeof *s;
    if (s->flags & ~HAIR_BRUSH_RAY) return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: sample.flags = 0x%x has unknown bits", what, s->flags);
    if (!hair__finite_n(s->point, 3) || s->point[0] > 1e4f || s->point[0] < -1e4f || s->point[1] > 1e4f || s->point[1] < -1e4f ||
        s->point[2] > 1e4f || s->point[2] < -1e4f)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: sample.point (%g, %g, %g) must be finite, |x| <= 1e4 cm", what, (double)s->point[0],
                          (double)s->point[1], (double)s->point[2]);
    if ((s->flags & HAIR_BRUSH_RAY) && (!hair__finite_n(s->dir, 3) || !(hair__dot3(s->dir, s->dir) > 1e-12f) || hair__dot3(s->dir, s->dir) > 1e12f))
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: sample.dir (%g, %g, %g) must be finite and not zero", what, (double)s->dir[0],
                          (double)s->dir[1], (double)s->dir[2]);
    if (!hair__finite(s->radius) || !(s->radius > 0) || s->radius > 1e4f)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: sample.radius = %g must be in (0, 1e4]", what, (double)s->radius);
    if (!hair__finite(s->pressure) || s->pressure < 0 || s->pressure > 1)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: sample.pressure = %g must be in [0, 1]", what, (double)s->pressure);
    if (!hair__finite_n(s->drag, 3) || s->drag[0] > 1e4f || s->drag[0] < -1e4f || s->drag[1] > 1e4f || s->drag[1] < -1e4f || s->drag[2] > 1e4f ||
        s->drag[2] < -1e4f)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: sample.drag (%g, %g, %g) must be finite, |x| <= 1e4 cm", what, (double)s->drag[0],
                          (double)s->drag[1], (double)s->drag[2]);
    if (s->camera && !camera_ok(s->camera))
        return hair__fail(msg, cap, HAIR_E_ARGUMENT,
                          "%s: sample.camera is not a valid hair_camera (struct_size, finite eye/target/up, target != eye, fov_y in (0.01, 3), znear > 0)", what);
    if (s->camera && (s->viewport_height < 1 || s->viewport_height > 16384))
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: sample.viewport_height = %u must be in 1..16384 with a camera", what, s->viewport_height);
    return HAIR_OK;
}

/* ---- where the brush is ----------------------------------------------------------- */

/* cm of one pixel at p's depth in the sample's camera (radius in pixels). */
static float pixel_cm(const hair_brush_sample *s, const float p[3])
{
    const hair_camera *c = s->camera;
    float f[3], d[3], z, sn, cs;
    f[0] = c->target[0] - c->eye[0];
    f[1] = c->target[1] - c->eye[1];
    f[2] = c->target[2] - c->eye[2];
    hair__normalize3(f);
    d[0] = p[0] - c->eye[0];
    d[1] = p[1] - c->eye[1];
    d[2] = p[2] - c->eye[2];
    z = hair__dot3(d, f);
    if (z < c->znear) z = c->znear;
    hair_sincosf(0.5f * c->fov_y, &sn, &cs);
    return 2.0f * z * sn / (cs * (float)s->viewport_height);
}

static float radius_at(const hair_brush_sample *s, const float p[3])
{
    return s->camera ? s->radius * pixel_cm(s, p) : s->radius;
}

/* A cluster of the brush's depth: that depth, or a leaf above it. */
static int in_depth(const hair_ctx *ctx, uint32_t slot, uint32_t depth)
{
    const hair__node *nd = &ctx->nodes[slot];
    if (!(nd->flags & HAIR__NODE_ALIVE)) return 0;
    return nd->depth == depth || (nd->depth < depth && nd->first_child == HAIR__NONE);
}

/* A cluster the stroke may brush: of its depth, and not following one it
 * brushed. */
static int brushable(const hair_ctx *ctx, uint32_t slot, uint32_t depth)
{
    return in_depth(ctx, slot, depth) && !(ctx->nodes[slot].flags & HAIR__NODE_BRUSH_FOLLOWS);
}

/* A sphere holding slot's skeleton: its control points' mean and farthest
 * one, grown by a quarter of its longest segment for the spline's
 * overshoot (brush_cut.c bounds it by an eighth of a second difference). */
static void bounds(const hair_ctx *ctx, uint32_t slot, float c[3], float *r)
{
    const hair_gc *g = &ctx->gcs[slot];
    const uint32_t K = ctx->K;
    float most = 0, seg = 0;
    uint32_t k;
    c[0] = c[1] = c[2] = 0;
    for (k = 0; k < K; k++) {
        c[0] += g->points[k][0];
        c[1] += g->points[k][1];
        c[2] += g->points[k][2];
        if (k) {
            const float d = hair__dist2(g->points[k], g->points[k - 1]);
            if (d > seg) seg = d;
        }
    }
    c[0] /= (float)K;
    c[1] /= (float)K;
    c[2] /= (float)K;
    for (k = 0; k < K; k++) {
        const float d = hair__dist2(g->points[k], c);
        if (d > most) most = d;
    }
    *r = sqrtf(most) + 0.25f * sqrtf(seg);
}

/* The nearest point along the ray (origin o, unit direction u) where a
 * skeleton of the desc's depth comes within the brush's radius of it. */
static int ray_hit(const hair_ctx *ctx, uint32_t depth, const hair_brush_sample *s, const float o[3], const float u[3], float out[3])
{
    const uint32_t K = ctx->K, n = HAIR__CLOSEST_PER_INTERVAL * (K - 1) + 1;
    float samples[3 * HAIR__CLOSEST_MAX_SAMPLES], best = 3.4e38f, c[3], r;
    uint32_t slot, i;
    int found = 0;
    for (slot = 0; slot < ctx->desc.max_clusters; slot++) {
        float v[3], along, q[3];
        if (!in_depth(ctx, slot, depth)) continue;
        bounds(ctx, slot, c, &r);
        v[0] = c[0] - o[0];
        v[1] = c[1] - o[1];
        v[2] = c[2] - o[2];
        along = hair__dot3(v, u);
        if (along + r < 0 || along - r > best) continue;
        q[0] = v[0] - along * u[0];
        q[1] = v[1] - along * u[1];
        q[2] = v[2] - along * u[2];
        {
            float far[3];
            far[0] = o[0] + (along + r) * u[0];
            far[1] = o[1] + (along + r) * u[1];
            far[2] = o[2] + (along + r) * u[2];
            if (sqrtf(hair__dot3(q, q)) > r + radius_at(s, far)) continue;
        }
        hair__curve_samples(&ctx->gcs[slot].points[0][0], K, samples);
        for (i = 0; i < n; i++) {
            const float *p = samples + 3 * i;
            float w[3], a, d2, at[3];
            w[0] = p[0] - o[0];
            w[1] = p[1] - o[1];
            w[2] = p[2] - o[2];
            a = hair__dot3(w, u);
            if (a < 0 || a >= best) continue;
            at[0] = o[0] + a * u[0];
            at[1] = o[1] + a * u[1];
            at[2] = o[2] + a * u[2];
            d2 = hair__dist2(p, at);
            r = radius_at(s, at);
            if (d2 > r * r) continue;
            best = a;
            memcpy(out, at, 3 * sizeof(float));
            found = 1;
        }
    }
    return found;
}

/* The sample resolved: centre, radius, strength, travel. 0 when a ray
 * finds no skeleton of the depth under it. */
static int resolve(const hair_ctx *ctx, const hair_brush_desc *d, const hair_brush_sample *s, hair__brush_at *at)
{
    float dd;
    memset(at, 0, sizeof *at);
    if (s->flags & HAIR_BRUSH_RAY) {
        float u[3];
        memcpy(u, s->dir, sizeof u);
        hair__normalize3(u);
        if (!ray_hit(ctx, d->depth, s, s->point, u, at->center)) return 0;
    } else {
        memcpy(at->center, s->point, sizeof at->center);
    }
    at->radius = radius_at(s, at->center);
    if (!(at->radius > 0)) return 0;
    at->strength = d->strength * s->pressure;
    memcpy(at->drag, s->drag, sizeof at->drag);
    dd = sqrtf(hair__dot3(s->drag, s->drag));
    at->travel = dd >= at->radius ? 1.0f : dd / at->radius;
    return 1;
}

/* The weights of slot's control points under the brush (see the top). */
static void weigh(const hair_ctx *ctx, uint32_t slot, int32_t falloff, const hair__brush_at *at, hair__brush_weights *w)
{
    const uint32_t K = ctx->K, n = HAIR__CLOSEST_PER_INTERVAL * (K - 1) + 1;
    float samples[3 * HAIR__CLOSEST_MAX_SAMPLES], c[3], r;
    const float inv = 1.0f / at->radius;
    uint32_t i;
    memset(w, 0, sizeof *w);
    bounds(ctx, slot, c, &r);
    if (hair__dist2(c, at->center) > (r + at->radius) * (r + at->radius)) return;
    hair__curve_samples(&ctx->gcs[slot].points[0][0], K, samples);
    for (i = 0; i < n; i++) {
        const float f = hair__falloff(falloff, sqrtf(hair__dist2(samples + 3 * i, at->center)) * inv);
        const uint32_t k = i / HAIR__CLOSEST_PER_INTERVAL;
        const float a = (float)(i % HAIR__CLOSEST_PER_INTERVAL) * (1.0f / HAIR__CLOSEST_PER_INTERVAL);
        const float hk = a < 0.5f ? f : 2 * (1 - a) * f, hk1 = a > 0.5f ? f : 2 * a * f;
        if (!(f > 0)) continue;
        if (hk > w->w[k]) w->w[k] = hk;
        if (k + 1 < K && hk1 > w->w[k + 1]) w->w[k + 1] = hk1;
        if (f > w->most) w->most = f;
    }
}

/* ---- the brushed clusters and their followers --------------------------------------- */

/* slot as a brushed cluster of the stroke: the first time, touched for the
 * journal, marked, and its followers (not listed in this stroke yet) bound
 * to its GC as it is now. Returns its index in ctx->brush_slots. */
static uint32_t adopt(hair_ctx *ctx, uint32_t slot)
{
    uint32_t i, at, n, j, kept = 0;
    if (ctx->nodes[slot].flags & HAIR__NODE_BRUSHED) {
        for (i = 0; i < ctx->brush_count; i++)
            if (ctx->brush_slots[i] == slot) return i;
    }
    hair__touch(ctx, slot);
    ctx->nodes[slot].flags |= HAIR__NODE_BRUSHED;
    i = ctx->brush_count++;
    ctx->brush_slots[i] = slot;
    at = ctx->brush_bound_at[i];
    n = tools[ctx->brush_desc.tool].binds ? hair__followers_list(ctx, slot, at) : 0;
    for (j = at; j < at + n; j++) {
        const uint32_t f = ctx->bound_slots[j];
        if (ctx->nodes[f].flags & (HAIR__NODE_BRUSHED | HAIR__NODE_BRUSH_FOLLOWS)) continue;
        /* saved before the mark: an undo must not bring a mark back */
        hair__touch(ctx, f);
        ctx->nodes[f].flags |= HAIR__NODE_BRUSH_FOLLOWS;
        ctx->bound_slots[at + kept++] = f;
    }
    hair__followers_bind(ctx, slot, at, kept);
    ctx->brush_bound_at[i + 1] = at + kept;
    return i;
}

/* Writes brushed cluster i's new GC and carries its followers. A root the
 * comb slid over the scalp (move_root) takes the cluster's scalp contour
 * with it, and the followers' roots follow it over the scalp too. */
static void commit(hair_ctx *ctx, uint32_t i, const hair_gc *g)
{
    const uint32_t slot = ctx->brush_slots[i], at = ctx->brush_bound_at[i], n = ctx->brush_bound_at[i + 1] - at;
    hair__node *nd = &ctx->nodes[slot];
    const int root_moved = memcmp(g->points[0], ctx->gcs[slot].points[0], sizeof g->points[0]) != 0;
    hair__touch(ctx, slot);
    ctx->gcs[slot] = *g;
    if (root_moved) {
        float uv[2];
        hair__root_on_scalp(ctx, slot, ctx->gcs[slot].points[0], uv);
        hair__move_contour(ctx, slot, uv);
    }
    /* §5.4, eq. 6 on control points k >= 1: skeletons kept out of the head */
    if (ctx->collision_flags & HAIR_COLLIDE_SKELETONS) hair_cpt_push_out(ctx->collider, ctx->gcs[slot].points[1], ctx->K - 1, 3);
    if (n) {
        const tool_info *tool = &tools[ctx->brush_desc.tool];
        /* the followers are placed on its frames: made now */
        hair__gc_frames(ctx, slot);
        if (!tool->restores_lengths) {
            hair__followers_update(ctx, slot, at, n, root_moved, tool->keeps_cross_section);
        } else {
            /* bent, the cluster would stretch the hair bound on the outside
             * of the bend and crowd that on the inside: each follower, placed
             * on it by its binding, gets its lengths back too */
            uint32_t j;
            for (j = at; j < at + n; j++) {
                hair_gc *f = &ctx->gcs[ctx->bound_slots[j]];
                const hair_gc before = *f;
                hair__followers_update(ctx, slot, j, 1, root_moved, tool->keeps_cross_section);
                hair__brush_restore_lengths(f, ctx->K, &before);
            }
        }
        nd->flags |= HAIR__NODE_DIRTY;
    } else {
        /* a leaf's frames are made by the update's ranges, in parallel */
        nd->flags |= HAIR__NODE_DIRTY | HAIR__NODE_FRAMES_STALE;
        ctx->frames_stale = 1;
    }
}

/* hair__gc_validate without leaving its message: a cluster a sample would
 * make invalid is skipped, the step goes on. */
static int valid(hair_ctx *ctx, const hair_gc *g)
{
    char keep[HAIR__MESSAGE_BYTES];
    int ok;
    memcpy(keep, ctx->message, sizeof keep);
    ok = hair__gc_validate(ctx, g, ctx->K, "hair_brush_step") == HAIR_OK;
    memcpy(ctx->message, keep, sizeof keep);
    return ok;
}

/* ---- the tools' steps ------------------------------------------------------------------ */

/* The shaping tool's change of g, slot's GC, for one sample; 1 when it
 * changed something. */
static int shape_gc(const hair_ctx *ctx, uint32_t slot, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g)
{
    const hair_brush_desc *d = &ctx->brush_desc;
    switch (d->tool) {
    case HAIR_BRUSH_COMB: return hair__brush_comb(ctx, slot, d, at, w, g);
    case HAIR_BRUSH_LENGTH: return hair__brush_length(ctx, at, w, g);
    case HAIR_BRUSH_PUFF: return hair__brush_puff(ctx, slot, d, at, w, g);
    case HAIR_BRUSH_SMOOTH: return hair__brush_smooth(ctx, d, at, w, g);
    case HAIR_BRUSH_CLUMP: return hair__brush_clump(ctx, at, w, g);
    default: return 0;
    }
}

/* Applies the tool to slot for the sample a with weights wa, then (with
 * symmetry) for b with wb; a NULL sample is left out. Returns 1 when slot
 * changed. */
static uint32_t shape_slot(hair_ctx *ctx, uint32_t slot, const hair__brush_at *a, const hair__brush_weights *wa, const hair__brush_at *b,
                           const hair__brush_weights *wb)
{
    const hair_brush_desc *d = &ctx->brush_desc;
    const hair__brush_at *at[2];
    const hair__brush_weights *w[2];
    hair_gc g;
    int did = 0, i;
    at[0] = a, at[1] = b, w[0] = wa, w[1] = wb;
    if (d->tool == HAIR_BRUSH_FRIZZ) {
        hair__frizz fz;
        for (i = 0; i < 2; i++)
            if (at[i] && hair__brush_frizz(ctx, slot, d, at[i], w[i], &fz)) {
                adopt(ctx, slot);
                hair__frizz_set(ctx, slot, &fz);
                did = 1;
            }
        return (uint32_t)did;
    }
    g = ctx->gcs[slot];
    for (i = 0; i < 2; i++)
        if (at[i]) did |= shape_gc(ctx, slot, at[i], w[i], &g);
    if (!did || !valid(ctx, &g)) return 0;
    commit(ctx, adopt(ctx, slot), &g);
    return 1;
}

/* With symmetry: slot, under the brush with weights w, and its mirror
 * changed as a pair (see the top); slot alone, listed, when it has no
 * mirror the stroke may brush. */
static uint32_t shape_mirrored(hair_ctx *ctx, uint32_t slot, const hair__brush_at *at, const hair__brush_weights *w)
{
    const hair_brush_desc *d = &ctx->brush_desc;
    const uint32_t stamp = ctx->brush_state.samples;
    uint32_t m = hair__brush_mirror(ctx, slot), n;
    hair__brush_weights wm;
    hair__brush_at mat;
    uint32_t follower; /* brushing slot bound m to it (a temporary binding) */
    ctx->brush_mirror_done[slot] = stamp;
    if (m != HAIR__NONE && m != slot && !brushable(ctx, m, d->depth)) m = HAIR__NONE;
    if (m == HAIR__NONE) {
        /* listed once it has been changed on its side alone */
        if (!(n = shape_slot(ctx, slot, at, w, NULL, NULL))) return 0;
        hair__brush_unmirrored_add(ctx, slot);
        return n;
    }
    if (m == slot) {
        hair__brush_mirror_at(ctx, at, 1, &mat);
        return shape_slot(ctx, slot, &mat, w, NULL, NULL);
    }
    ctx->brush_mirror_done[m] = stamp;
    weigh(ctx, m, d->falloff, at, &wm);
    hair__brush_mirror_at(ctx, at, 0, &mat);
    /* slot takes the sample with w and its reflection with wm, m the
     * sample with wm and the reflection with w; on both, the weights of the
     * cluster on the side u < 1/2 first */
    if (!(wm.most > 0)) {
        n = shape_slot(ctx, slot, at, w, NULL, NULL);
        follower = ctx->nodes[m].flags & HAIR__NODE_BRUSH_FOLLOWS;
        return follower ? n : n + shape_slot(ctx, m, &mat, w, NULL, NULL);
    }
    if (ctx->scalp_contours[slot].center[0] <= ctx->scalp_contours[m].center[0]) {
        n = shape_slot(ctx, slot, at, w, &mat, &wm);
        follower = ctx->nodes[m].flags & HAIR__NODE_BRUSH_FOLLOWS;
        return follower ? n : n + shape_slot(ctx, m, &mat, w, at, &wm);
    }
    n = shape_slot(ctx, slot, &mat, &wm, at, w);
    follower = ctx->nodes[m].flags & HAIR__NODE_BRUSH_FOLLOWS;
    return follower ? n : n + shape_slot(ctx, m, at, &wm, &mat, w);
}

static uint32_t shape_step(hair_ctx *ctx, const hair__brush_at *at, int *found)
{
    const hair_brush_desc *d = &ctx->brush_desc;
    uint32_t slot, changed = 0;
    for (slot = 0; slot < ctx->desc.max_clusters; slot++) {
        hair__brush_weights w;
        if (!brushable(ctx, slot, d->depth)) continue;
        /* changed already this sample as the mirror of another */
        if (d->symmetry && ctx->brush_mirror_done[slot] == ctx->brush_state.samples) continue;
        weigh(ctx, slot, d->falloff, at, &w);
        if (!(w.most > 0)) continue;
        *found = 1;
        changed += d->symmetry ? shape_mirrored(ctx, slot, at, &w) : shape_slot(ctx, slot, at, &w, NULL, NULL);
    }
    return changed;
}

/* The largest cross-section of g: contour radius times scale. */
static float widest(const hair_gc *g, uint32_t K)
{
    float most = 0;
    uint32_t k, j;
    for (k = 0; k < K; k++) {
        const float s = g->scale_n[k] > g->scale_b[k] ? g->scale_n[k] : g->scale_b[k];
        for (j = 0; j < HAIR__CS; j++)
            if ((g->radius[k] + g->offsets[k][j]) * s > most) most = (g->radius[k] + g->offsets[k][j]) * s;
    }
    return most;
}

/* Whether the cut region can reach slot's skeleton or strands: its
 * bounding sphere grown by its cross-section (twice, for strands outside
 * every contour), its splines and its frizz. */
static int near_cut(const hair_ctx *ctx, uint32_t slot, const hair__cut_region *rg)
{
    const hair__frizz *f = hair__frizz_of(ctx, slot);
    float centre[3], r, v[3], dist;
    bounds(ctx, slot, centre, &r);
    r += 2 * widest(&ctx->gcs[slot], ctx->K) + (f ? HAIR__FRIZZ_REACH * f->amplitude : 0.0f) + 0.05f;
    if (!rg->wedge) return hair__dist2(centre, rg->center) <= (r + rg->radius) * (r + rg->radius);
    v[0] = centre[0] - rg->apex[0];
    v[1] = centre[1] - rg->apex[1];
    v[2] = centre[2] - rg->apex[2];
    dist = hair__dot3(v, rg->normal);
    return dist <= r && dist >= -r;
}

/* How far a leaf's strands reach out of its skeleton, in units of its
 * cross-section: the largest r of its strands (strands outside every
 * descendant's contour are owned by the nearest leaf with r > 1, §4.4),
 * at least 1; 2 while the owners are out of date. */
static float strand_reach(const hair_ctx *ctx, uint32_t slot)
{
    const hair__node *nd = &ctx->nodes[slot];
    float r = 1;
    uint32_t i;
    if (ctx->owners_dirty) return 2;
    for (i = nd->first_strand; i < nd->first_strand + nd->strand_count && i < ctx->owned; i++)
        if (ctx->out_r[i] > r) r = ctx->out_r[i];
    return r;
}

/* cm a leaf's strands may stray past its cross-section: their splines
 * (twice the skeleton's overshoot, for the strands' own control points)
 * and their frizz. */
static float strand_margin(const hair_ctx *ctx, uint32_t slot, const hair_gc *g)
{
    const hair__frizz *f = hair__frizz_of(ctx, slot);
    return 0.01f + 2 * hair__brush_spline_overshoot(g, ctx->K) + (f ? HAIR__FRIZZ_REACH * f->amplitude : 0.0f);
}

/* Trims slot (touched) where the region first meets it; for a leaf, again
 * a little shorter until the trimmed GC itself stays clear of it. Returns
 * 1 when it changed. */
static int trim_slot(hair_ctx *ctx, uint32_t slot, const hair__cut_region *rg, int leaf, hair_gc *out)
{
    float scratch[HAIR__FRAMES_MAX_FLOATS], t, t2;
    const hair_gc g0 = ctx->gcs[slot];
    const float reach = leaf && rg->wedge ? strand_reach(ctx, slot) : 0.0f;
    int attempt;
    if (!hair__brush_cut_at(ctx, &g0, hair__frames_get(ctx, slot, scratch), rg, reach, leaf && rg->wedge ? strand_margin(ctx, slot, &g0) : 0.0f, &t))
        return 0;
    for (attempt = 0; attempt < 16; attempt++) {
        hair__brush_trim(ctx, &g0, t, out);
        if (!(leaf && rg->wedge)) break;
        /* the fit moves the curve a little: check the trimmed GC itself */
        ctx->gcs[slot] = *out;
        hair__gc_compute_frames(ctx, slot, scratch);
        ctx->gcs[slot] = g0;
        if (!hair__brush_cut_at(ctx, out, scratch, rg, reach, strand_margin(ctx, slot, out), &t2) || t <= HAIR__CUT_MIN_T) break;
        t *= t2 > 0.99f ? 0.99f : t2;
    }
    return valid(ctx, out);
}

/* The leaves following brushed cluster i that the region still meets are
 * trimmed too, and bound again where they now are, so that the cluster's
 * later steps keep them trimmed. */
static uint32_t trim_followers(hair_ctx *ctx, uint32_t i, const hair__cut_region *rg)
{
    const uint32_t slot = ctx->brush_slots[i], at = ctx->brush_bound_at[i], end = ctx->brush_bound_at[i + 1];
    float samples[3 * HAIR__CLOSEST_MAX_SAMPLES];
    uint32_t j, n = 0;
    int sampled = 0;
    for (j = at; j < end; j++) {
        const uint32_t f = ctx->bound_slots[j];
        hair_gc g;
        if (ctx->nodes[f].first_child != HAIR__NONE || !near_cut(ctx, f, rg)) continue;
        if (!trim_slot(ctx, f, rg, 1, &g)) continue;
        hair__touch(ctx, f);
        ctx->gcs[f] = g;
        ctx->nodes[f].flags |= HAIR__NODE_DIRTY | HAIR__NODE_FRAMES_STALE;
        ctx->frames_stale = 1;
        if (!sampled) {
            hair__curve_samples(&ctx->gcs[slot].points[0][0], ctx->K, samples);
            sampled = 1;
        }
        hair__follower_rebind(ctx, slot, samples, j);
        n++;
    }
    return n;
}

/* Whether the cut region can reach anything of slot's sub-tree. */
static int subtree_near(hair_ctx *ctx, uint32_t slot, const hair__cut_region *rg)
{
    hair__walk w;
    uint32_t i;
    if (near_cut(ctx, slot, rg)) return 1;
    hair__walk_begin(ctx, &w, ctx->stack);
    hair__walk_subtree(ctx, &w, slot);
    for (i = 0; i < w.count; i++)
        if (near_cut(ctx, w.at[i], rg)) return 1;
    return 0;
}

/* One cut region's trims. With symmetry, the sample's region (mirrored 0)
 * lists the clusters it cuts that have no mirror, and the reflected one
 * (mirrored 1) cuts only clusters that have one. */
static uint32_t cut_step(hair_ctx *ctx, const hair__cut_region *rg, int mirrored, int *found)
{
    const hair_brush_desc *d = &ctx->brush_desc;
    uint32_t slot, changed = 0;
    for (slot = 0; slot < ctx->desc.max_clusters; slot++) {
        const int leaf = ctx->nodes[slot].first_child == HAIR__NONE;
        hair_gc g;
        int self;
        uint32_t i, n;
        if (!brushable(ctx, slot, d->depth)) continue;
        if (!subtree_near(ctx, slot, rg)) continue;
        if (mirrored && hair__brush_mirror(ctx, slot) == HAIR__NONE) continue;
        self = trim_slot(ctx, slot, rg, leaf, &g);
        if (self) *found = 1;
        /* a cluster whose sub-tree may reach the cut has its leaves
         * trimmed (trim_followers tests each), even where its own skeleton
         * stays clear of it */
        if (!self && leaf) continue;
        i = adopt(ctx, slot);
        if (self) {
            commit(ctx, i, &g);
            changed++;
        }
        n = trim_followers(ctx, i, rg);
        if (n) *found = 1;
        changed += n;
        if (d->symmetry && !mirrored && (self || n) && hair__brush_mirror(ctx, slot) == HAIR__NONE) hair__brush_unmirrored_add(ctx, slot);
    }
    return changed;
}

/* A cut sample: its region, and with symmetry the region reflected. */
static uint32_t cut_sample(hair_ctx *ctx, const hair__cut_region *rg, int *found)
{
    hair__cut_region mirrored;
    uint32_t n = cut_step(ctx, rg, 0, found);
    if (!ctx->brush_desc.symmetry) return n;
    hair__brush_mirror_region(ctx, rg, &mirrored);
    return n + cut_step(ctx, &mirrored, 1, found);
}

/* ---- the stroke ------------------------------------------------------------------------- */

hair_result hair_brush_begin(hair_ctx *ctx, const hair_brush_desc *desc)
{
    hair_brush_desc d;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_brush_begin")) != HAIR_OK) return r;
    if (ctx->desc.flags & HAIR_CTX_RUNTIME)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_brush_begin: the context was made with HAIR_CTX_RUNTIME, which holds no brush bindings");
    if ((r = read_desc(HAIR__MSG(ctx), desc, &d, "hair_brush_begin")) != HAIR_OK) return r;
    hair__journal_open(ctx, 0);
    ctx->brush_open = 1;
    ctx->brush_desc = d;
    ctx->brush_count = 0;
    ctx->brush_bound_at[0] = 0;
    ctx->brush_has_ray = 0;
    memset(&ctx->brush_state, 0, sizeof ctx->brush_state);
    ctx->brush_state.struct_size = (uint32_t)sizeof ctx->brush_state;
    ctx->brush_state.tool = d.tool;
    hair__brush_mirror_reset(ctx);
    return HAIR_OK;
}

/* The cut region of a sample along a drawn line: the wedge from the last
 * sample's ray to this one's (0 until there are two distinct rays). */
static int line_region(hair_ctx *ctx, const hair_brush_sample *s, hair__cut_region *rg)
{
    float u[3], n[3];
    int had = ctx->brush_has_ray;
    memcpy(u, s->dir, sizeof u);
    hair__normalize3(u);
    memset(rg, 0, sizeof *rg);
    rg->wedge = 1;
    memcpy(rg->apex, ctx->brush_ray, sizeof rg->apex);
    memcpy(rg->d0, ctx->brush_ray + 3, sizeof rg->d0);
    memcpy(rg->d1, u, sizeof rg->d1);
    memcpy(ctx->brush_ray, s->point, 3 * sizeof(float));
    memcpy(ctx->brush_ray + 3, u, 3 * sizeof(float));
    ctx->brush_has_ray = 1;
    if (!had) return 0;
    hair__cross3(rg->d0, rg->d1, n);
    if (hair__normalize3(n) < 1e-7f) return 0;
    memcpy(rg->normal, n, sizeof n);
    return 1;
}

hair_result hair_brush_step(hair_ctx *ctx, const hair_brush_sample *sample)
{
    hair_brush_sample s;
    hair__brush_at at;
    hair_result r;
    hair_brush_state *st;
    uint32_t changed = 0;
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!ctx->brush_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_brush_step: no stroke is open (hair_brush_begin first)");
    if (ctx->update_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_brush_step: an update is open");
    if ((r = read_sample(HAIR__MSG(ctx), sample, &s, "hair_brush_step")) != HAIR_OK) return r;
    st = &ctx->brush_state;
    st->samples++;
    st->hit = 0;
    if (ctx->brush_desc.tool == HAIR_BRUSH_CUT && ctx->brush_desc.cut_line) {
        hair__cut_region rg;
        if (!(s.flags & HAIR_BRUSH_RAY))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_brush_step: a cut along a line takes rays (sample.flags HAIR_BRUSH_RAY)");
        memcpy(st->center, s.point, sizeof st->center);
        st->radius = 0;
        if (line_region(ctx, &s, &rg)) changed = cut_sample(ctx, &rg, &st->hit);
    } else if (resolve(ctx, &ctx->brush_desc, &s, &at)) {
        memcpy(st->center, at.center, sizeof st->center);
        st->radius = at.radius;
        if (ctx->brush_desc.tool == HAIR_BRUSH_CUT) {
            hair__cut_region rg;
            memset(&rg, 0, sizeof rg);
            memcpy(rg.center, at.center, sizeof rg.center);
            rg.radius = at.radius;
            changed = cut_sample(ctx, &rg, &st->hit);
        } else {
            changed = shape_step(ctx, &at, &st->hit);
        }
    }
    st->clusters = changed;
    return HAIR_OK;
}

/* Clears the stroke's marks on every cluster it listed. */
static void close_stroke(hair_ctx *ctx)
{
    const uint32_t followers = ctx->brush_bound_at[ctx->brush_count];
    uint32_t i;
    for (i = 0; i < ctx->brush_count; i++) ctx->nodes[ctx->brush_slots[i]].flags &= ~HAIR__NODE_BRUSHED;
    for (i = 0; i < followers; i++) ctx->nodes[ctx->bound_slots[i]].flags &= ~HAIR__NODE_BRUSH_FOLLOWS;
    ctx->brush_open = 0;
    ctx->bound_count = 0; /* ctx->bound holds the stroke's bindings, not an edit's */
    ctx->mirror_bound_count = 0;
}

hair_result hair_brush_end(hair_ctx *ctx)
{
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!ctx->brush_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_brush_end: no stroke is open");
    close_stroke(ctx);
    hair__journal_close(ctx);
    ctx->brush_unmirrored_serial = ctx->change_serial;
    return HAIR_OK;
}

hair_result hair_brush_cancel(hair_ctx *ctx)
{
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!ctx->brush_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_brush_cancel: no stroke is open");
    close_stroke(ctx);
    if (hair__journal_revert(ctx)) {
        ctx->brush_unmirrored_serial = ctx->change_serial;
        return HAIR_OK;
    }
    hair__journal_close(ctx);
    ctx->brush_unmirrored_serial = ctx->change_serial;
    return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY,
                      "hair_brush_cancel: the stroke outgrew the undo journal (undo_bytes = %u) and cannot be put back: it stands, the history is cleared",
                      (unsigned)ctx->journal_bytes);
}

int32_t hair_brush_is_open(const hair_ctx *ctx)
{
    return ctx ? ctx->brush_open : 0;
}

void hair_brush_get_state(const hair_ctx *ctx, hair_brush_state *out)
{
    if (!out) return;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (!ctx || !ctx->brush_open) return;
    *out = ctx->brush_state;
    out->struct_size = (uint32_t)sizeof *out;
    out->open = 1;
    out->stroke_clusters = ctx->brush_count;
    out->followers = ctx->brush_bound_at[ctx->brush_count];
    out->unmirrored = ctx->brush_unmirrored_count;
}

hair_result hair_brush_locate(const hair_ctx *ctx, const hair_brush_desc *desc, const hair_brush_sample *sample, float center[3], float *radius)
{
    hair_brush_desc d;
    hair_brush_sample s;
    hair__brush_at at;
    if (!ctx || !center || !radius) return HAIR_E_ARGUMENT;
    /* a const call: the checks' messages go nowhere */
    if (read_desc(0, 0, desc, &d, "hair_brush_locate") != HAIR_OK || read_sample(0, 0, sample, &s, "hair_brush_locate") != HAIR_OK)
        return HAIR_E_ARGUMENT;
    if (!resolve(ctx, &d, &s, &at)) return HAIR_E_NOT_FOUND;
    memcpy(center, at.center, sizeof at.center);
    *radius = at.radius;
    return HAIR_OK;
}
