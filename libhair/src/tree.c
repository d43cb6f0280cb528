/*
 * The hair tree (paper §3, §4.4): a fixed-capacity pool of GC nodes linked by
 * parent / first-child / next-sibling indices, root clusters as siblings,
 * handles with generation counters; root clusters from scalp contours
 * (appendix A), subdivision with rho/sqrt(N) contours and Turk's position
 * relaxation, deletion of sub-trees. Walks use an explicit stack, never
 * recursion.
 */
#include "tree.h"
#include "curl.h"
#include "curve.h"
#include "gc.h"
#include "hang.h"
#include "journal.h"
#include "scalp.h"
#include "trig.h"

/* ---- handles and slots ---------------------------------------------------- */

uint32_t hair__slot_of(const hair_ctx *ctx, hair_cluster c)
{
    uint32_t slot = (c.id & 0xFFFFu) - 1u, gen = c.id >> 16;
    if (!ctx || c.id == 0 || slot >= ctx->desc.max_clusters) return HAIR__NONE;
    if (!(ctx->nodes[slot].flags & HAIR__NODE_ALIVE) || (ctx->nodes[slot].generation & 0xFFFFu) != gen) return HAIR__NONE;
    return slot;
}

hair_cluster hair__handle_of(const hair_ctx *ctx, uint32_t slot)
{
    hair_cluster c;
    c.id = slot == HAIR__NONE ? 0 : (((ctx->nodes[slot].generation & 0xFFFFu) << 16) | (slot + 1u));
    return c;
}

hair_result hair__check_cluster(hair_ctx *ctx, hair_cluster c, uint32_t *slot)
{
    *slot = hair__slot_of(ctx, c);
    if (*slot == HAIR__NONE)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_HANDLE, "cluster 0x%x: stale or invalid handle", c.id);
    return HAIR_OK;
}

int32_t hair_cluster_valid(const hair_ctx *ctx, hair_cluster c)
{
    return hair__slot_of(ctx, c) != HAIR__NONE;
}

void hair__tree_reset(hair_ctx *ctx)
{
    uint32_t i, n = ctx->desc.max_clusters;
    for (i = 0; i < n; i++) {
        hair__node *nd = &ctx->nodes[i];
        uint32_t gen = (nd->flags & HAIR__NODE_ALIVE) ? (nd->generation + 1) & 0xFFFFu : nd->generation;
        memset(nd, 0, sizeof *nd);
        nd->generation = gen;
        nd->parent = nd->first_child = nd->prev_sibling = HAIR__NONE;
        nd->next_sibling = i + 1 < n ? i + 1 : HAIR__NONE;
    }
    ctx->free_head = 0;
    ctx->first_root = HAIR__NONE;
    ctx->live = 0;
    hair__journal_reset(ctx); /* the slots the history refers to are gone */
}

/* Takes the first free slot; HAIR__NONE when there is none (the caller
 * has checked capacity, so that never happens). */
uint32_t hair__slot_alloc(hair_ctx *ctx)
{
    uint32_t s = ctx->free_head;
    hair__node *nd;
    HAIR_ASSERT(s < ctx->desc.max_clusters);
    if (s >= ctx->desc.max_clusters) return HAIR__NONE;
    nd = &ctx->nodes[s];
    hair__touch(ctx, s);
    ctx->free_head = nd->next_sibling;
    nd->flags = HAIR__NODE_ALIVE | HAIR__NODE_DIRTY;
    nd->parent = nd->first_child = nd->next_sibling = nd->prev_sibling = HAIR__NONE;
    nd->depth = nd->children = nd->first_strand = nd->strand_count = 0;
    nd->temp_binder = 0;
    nd->has_color = 0;
    memset(nd->color, 0, sizeof nd->color);
    memset(nd->name, 0, sizeof nd->name);
    memset(&nd->curl, 0, sizeof nd->curl);
    memset(&nd->frizz, 0, sizeof nd->frizz);
    ctx->live++;
    return s;
}

/* Returns a slot to the free list head; bump = 0 when rolling back an
 * allocation that was never handed out, so the pool is exactly as before. */
static void slot_release(hair_ctx *ctx, uint32_t s, int bump)
{
    hair__node *nd = &ctx->nodes[s];
    hair__touch(ctx, s);
    nd->flags = 0;
    if (bump) nd->generation = (nd->generation + 1) & 0xFFFFu;
    nd->parent = nd->first_child = nd->prev_sibling = HAIR__NONE;
    nd->next_sibling = ctx->free_head;
    nd->temp_binder = 0;
    ctx->free_head = s;
    ctx->live--;
}

/* Appends s as the last child of parent (HAIR__NONE: the last root). */
void hair__link_child(hair_ctx *ctx, uint32_t parent, uint32_t s)
{
    uint32_t *head = parent == HAIR__NONE ? &ctx->first_root : &ctx->nodes[parent].first_child;
    uint32_t last = *head;
    hair__touch(ctx, s);
    if (parent != HAIR__NONE) {
        hair__touch(ctx, parent);
        ctx->nodes[parent].children++;
        ctx->nodes[s].depth = ctx->nodes[parent].depth + 1;
    } else {
        ctx->nodes[s].depth = 0;
    }
    ctx->nodes[s].parent = parent;
    if (last == HAIR__NONE) {
        *head = s;
        return;
    }
    while (ctx->nodes[last].next_sibling != HAIR__NONE) last = ctx->nodes[last].next_sibling;
    hair__touch(ctx, last);
    ctx->nodes[last].next_sibling = s;
    ctx->nodes[s].prev_sibling = last;
}

static void unlink_node(hair_ctx *ctx, uint32_t s)
{
    hair__node *nd = &ctx->nodes[s];
    hair__touch(ctx, s);
    if (nd->prev_sibling != HAIR__NONE) {
        hair__touch(ctx, nd->prev_sibling);
        ctx->nodes[nd->prev_sibling].next_sibling = nd->next_sibling;
    } else if (nd->parent != HAIR__NONE) {
        hair__touch(ctx, nd->parent);
        ctx->nodes[nd->parent].first_child = nd->next_sibling;
    } else {
        ctx->first_root = nd->next_sibling;
    }
    if (nd->next_sibling != HAIR__NONE) {
        hair__touch(ctx, nd->next_sibling);
        ctx->nodes[nd->next_sibling].prev_sibling = nd->prev_sibling;
    }
    if (nd->parent != HAIR__NONE) {
        hair__touch(ctx, nd->parent);
        ctx->nodes[nd->parent].children--;
    }
    nd->prev_sibling = nd->next_sibling = HAIR__NONE;
}

int hair__is_ancestor(const hair_ctx *ctx, uint32_t a, uint32_t d)
{
    uint32_t p = ctx->nodes[d].parent;
    while (p != HAIR__NONE) {
        if (p == a) return 1;
        p = ctx->nodes[p].parent;
    }
    return 0;
}

/* ---- walks ---------------------------------------------------------------------- */

void hair__walk_begin(hair_ctx *ctx, hair__walk *w, uint32_t *pool)
{
    w->at = pool;
    w->count = 0;
    w->cap = ctx->desc.max_clusters;
    /* a new stamp makes every slot unseen; after 2^32 walks the marks are
     * cleared once so that an old stamp can never be taken for the new */
    if (++ctx->visit_stamp == 0) {
        memset(ctx->visit, 0, sizeof(uint32_t) * ctx->desc.max_clusters);
        ctx->visit_stamp = 1;
    }
}

int hair__walk_push(hair_ctx *ctx, hair__walk *w, uint32_t slot)
{
    if (slot >= ctx->desc.max_clusters || ctx->visit[slot] == ctx->visit_stamp) return 0;
    /* with every slot listed at most once the pool cannot fill up */
    HAIR_ASSERT(w->count < w->cap);
    if (w->count >= w->cap) return 0;
    ctx->visit[slot] = ctx->visit_stamp;
    w->at[w->count++] = slot;
    return 1;
}

void hair__walk_mark(hair_ctx *ctx, uint32_t slot)
{
    if (slot < ctx->desc.max_clusters) ctx->visit[slot] = ctx->visit_stamp;
}

void hair__walk_push_children(hair_ctx *ctx, hair__walk *w, uint32_t slot)
{
    uint32_t c;
    for (c = ctx->nodes[slot].first_child; hair__walk_push(ctx, w, c); c = ctx->nodes[c].next_sibling) {}
}

void hair__walk_subtree(hair_ctx *ctx, hair__walk *w, uint32_t slot)
{
    uint32_t head = w->count;
    hair__walk_mark(ctx, slot);
    hair__walk_push_children(ctx, w, slot);
    while (head < w->count) hair__walk_push_children(ctx, w, w->at[head++]);
}

void hair__mark_subtree_dirty(hair_ctx *ctx, uint32_t slot)
{
    hair__walk w;
    uint32_t i;
    hair__walk_begin(ctx, &w, ctx->stack);
    hair__walk_subtree(ctx, &w, slot);
    ctx->nodes[slot].flags |= HAIR__NODE_DIRTY;
    for (i = 0; i < w.count; i++) ctx->nodes[w.at[i]].flags |= HAIR__NODE_DIRTY;
}

/* Clears the temporary binding of every cluster whose binder is gone, so a
 * handle id reused after 65,536 generations can never bind it again. */
void hair__drop_stale_binders(hair_ctx *ctx)
{
    uint32_t s;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        hair__node *nd = &ctx->nodes[s];
        hair_cluster b;
        if (!(nd->flags & HAIR__NODE_ALIVE) || !nd->temp_binder) continue;
        b.id = nd->temp_binder;
        if (hair__slot_of(ctx, b) != HAIR__NONE) continue;
        hair__touch(ctx, s);
        nd->temp_binder = 0;
    }
}

/* Frees every node strictly below slot (depth first: the order the free
 * list takes them back in is part of the model's history). */
void hair__free_descendants(hair_ctx *ctx, uint32_t slot)
{
    hair__walk w;
    hair__touch(ctx, slot);
    hair__walk_begin(ctx, &w, ctx->stack);
    hair__walk_mark(ctx, slot);
    hair__walk_push_children(ctx, &w, slot);
    while (w.count) {
        uint32_t s = w.at[--w.count];
        hair__walk_push_children(ctx, &w, s);
        slot_release(ctx, s, 1);
    }
    ctx->nodes[slot].first_child = HAIR__NONE;
    ctx->nodes[slot].children = 0;
}

/* ---- scalp contours ----------------------------------------------------------- */

void hair_scalp_contour_init(hair_scalp_contour *c)
{
    if (!c) return;
    memset(c, 0, sizeof *c);
    c->struct_size = (uint32_t)sizeof *c;
    c->center[0] = c->center[1] = 0.5f;
    c->radius = 0.1f;
}

static hair_result check_scalp_contour(hair_ctx *ctx, const hair_scalp_contour *c, const char *what)
{
    uint32_t i;
    if (!hair__finite(c->center[0]) || !hair__finite(c->center[1]) || c->center[0] < 0 || c->center[0] > 1 ||
        c->center[1] < 0 || c->center[1] > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour.center (%g, %g) must be finite and inside [0,1]^2", what,
                          (double)c->center[0], (double)c->center[1]);
    if (!hair__finite(c->radius) || !(c->radius > 0) || c->radius > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour.radius = %g must be in (0, 1]", what, (double)c->radius);
    for (i = 0; i < HAIR__CS; i++) {
        if (!hair__finite(c->offsets[i]))
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour.offsets[%u] is not finite", what, i);
        if (!(c->radius + c->offsets[i] > 0) || c->radius + c->offsets[i] > 1)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: contour radius + offsets[%u] = %g must be in (0, 1]", what, i,
                              (double)(c->radius + c->offsets[i]));
    }
    return HAIR_OK;
}

/* ---- root clusters (appendix A) --------------------------------------------- */

void hair_root_desc_init(hair_root_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    hair_scalp_contour_init(&d->contour);
    d->length = 20.0f;
}

/* A new root's skeleton falls along the head instead of standing off it:
 * combed back and down, kept half its radius off the head. */
static void hang_new_root(const hair_ctx *ctx, hair_gc *g, float length)
{
    hair__head head;
    hair__hang_desc hd;
    memset(&hd, 0, sizeof hd);
    hair__head_of(ctx, &head);
    hd.length = length;
    hd.droop = 0.3f;
    hd.clearance = 0.5f * g->radius[0];
    hd.gravity[1] = -1.0f;
    hd.gravity[2] = -0.3f;
    hd.lift = 0.3f;
    hd.stiff = 2.0f;
    hd.first = g->radius[0]; /* past the footprint: appendix A's contour radius */
    hair__hang(ctx, &head, g, &hd);
}

hair_result hair_cluster_create_root(hair_ctx *ctx, const hair_root_desc *desc, hair_cluster *out)
{
    hair_root_desc d;
    hair__scalp_contour sc;
    hair_result r;
    uint32_t s;
    if (out) out->id = 0;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_create_root")) != HAIR_OK) return r;
    if (!desc || desc->struct_size < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_create_root: desc is NULL or not initialised");
    hair_root_desc_init(&d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    if (!hair__finite(d.length) || !(d.length > 0) || d.length > 1e4f)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_create_root: length = %g must be in (0, 1e4] cm", (double)d.length);
    if (d.flags & ~HAIR_ROOT_STRAIGHT)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_create_root: flags = 0x%x has bits other than HAIR_ROOT_STRAIGHT", d.flags);
    r = check_scalp_contour(ctx, &d.contour, "hair_cluster_create_root");
    if (r) return r;
    if (ctx->live >= ctx->desc.max_clusters)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_cluster_create_root: all %u clusters in use", ctx->desc.max_clusters);
    memcpy(sc.center, d.contour.center, sizeof sc.center);
    sc.radius = d.contour.radius;
    memcpy(sc.offsets, d.contour.offsets, sizeof sc.offsets);
    hair__scalp_contour_box(&sc);
    hair__journal_open(ctx, HAIR__REC_TOPOLOGY);
    s = hair__slot_alloc(ctx);
    if (s == HAIR__NONE) {
        hair__journal_discard(ctx);
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_cluster_create_root: the free list is empty");
    }
    ctx->scalp_contours[s] = sc;
    hair__gc_from_scalp(ctx, &sc, d.length, &ctx->gcs[s]);
    if (!(d.flags & HAIR_ROOT_STRAIGHT)) hang_new_root(ctx, &ctx->gcs[s], d.length);
    hair__gc_frames(ctx, s);
    hair__link_child(ctx, HAIR__NONE, s);
    hair__journal_close(ctx);
    ctx->owners_dirty = 1;
    if (out) *out = hair__handle_of(ctx, s);
    return HAIR_OK;
}

/* ---- subdivision (§4.4) ------------------------------------------------------ */

void hair_subdivide_desc_init(hair_subdivide_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->count = 4;
    d->rho_scalp = 1.4f;
    d->rho_world = 1.0f;
    d->relax_iterations = 40;
}

static float contour_area(const hair__scalp_contour *c)
{
    float a = 0;
    uint32_t i;
    for (i = 0; i < HAIR__CS; i++) {
        float r = c->radius + c->offsets[i];
        a += 0.5f * r * r * (HAIR__TWO_PI / HAIR__CS);
    }
    return a;
}

/* Moves p back inside contour c (to at most `inside` of R(theta)). */
static void keep_inside(const hair__scalp_contour *c, float inside, float p[2])
{
    float d, th, R, s, co;
    hair__contour_polar(c, p[0], p[1], &d, &th);
    R = inside * hair__scalp_contour_radius(c, th);
    if (d > R) {
        hair__sincos(th, &s, &co);
        p[0] = c->center[0] + R * co;
        p[1] = c->center[1] + R * s;
    }
}

/* Pulls p toward the parent's centre until it lies on the scalp ([0,1]^2);
 * the contour is star-shaped about its centre, so p stays inside it. */
static void keep_on_scalp(const hair__scalp_contour *c, float p[2])
{
    float s = 1.0f;
    int k;
    for (k = 0; k < 2; k++) {
        float d = p[k] - c->center[k];
        if (p[k] > 1.0f && d > 0) s = s < (1.0f - c->center[k]) / d ? s : (1.0f - c->center[k]) / d;
        if (p[k] < 0.0f && d < 0) s = s < -c->center[k] / d ? s : -c->center[k] / d;
    }
    if (s < 1.0f) {
        p[0] = c->center[0] + s * (p[0] - c->center[0]);
        p[1] = c->center[1] + s * (p[1] - c->center[1]);
        if (p[0] < 0) p[0] = 0;
        if (p[0] > 1) p[0] = 1;
        if (p[1] < 0) p[1] = 0;
        if (p[1] > 1) p[1] = 1;
    }
}

/* Random positions inside the parent contour (rejection in its box). */
static void sample_inside(hair_ctx *ctx, const hair__scalp_contour *c, uint32_t n, float (*p)[2])
{
    uint32_t i, tries;
    for (i = 0; i < n; i++) {
        for (tries = 0; tries < 1000; tries++) {
            p[i][0] = c->box[0] + (c->box[2] - c->box[0]) * hair__rng_unit(&ctx->rng);
            p[i][1] = c->box[1] + (c->box[3] - c->box[1]) * hair__rng_unit(&ctx->rng);
            if (hair__contour_contains(c, p[i][0], p[i][1])) break;
        }
        if (tries == 1000) { /* a very thin star: fall back to the centre */
            p[i][0] = c->center[0];
            p[i][1] = c->center[1];
        }
    }
}

/* Position relaxation after Turk 1991: every point is pushed away from the
 * neighbours within a repulsion radius (force falling linearly to zero
 * there) and from the parent's boundary, then kept inside. Jacobi steps in a
 * fixed order, so the result does not depend on anything but the input. */
static void relax(const hair__scalp_contour *c, uint32_t n, uint32_t iterations, float (*p)[2])
{
    float rr = 2.0f * sqrtf(contour_area(c) / (HAIR__PI * (float)n));
    float step = 0.12f * rr;
    float move[HAIR_MAX_CHILDREN][2];
    uint32_t it, i, j;
    if (n < 2) iterations = 0;
    for (it = 0; it < iterations; it++) {
        for (i = 0; i < n; i++) {
            float fx = 0, fy = 0, d, th, gap;
            for (j = 0; j < n; j++) {
                float dx = p[i][0] - p[j][0], dy = p[i][1] - p[j][1], dd;
                if (j == i) continue;
                dd = sqrtf(dx * dx + dy * dy);
                if (dd >= rr) continue;
                if (dd < 1e-9f) { /* coincident: separate along a fixed direction */
                    dx = i < j ? 1.0f : -1.0f;
                    dy = 0;
                    dd = 1.0f;
                    fx += dx; fy += dy;
                    continue;
                }
                fx += (1.0f - dd / rr) * dx / dd;
                fy += (1.0f - dd / rr) * dy / dd;
            }
            /* the boundary repels like a mirrored neighbour at half the radius */
            hair__contour_polar(c, p[i][0], p[i][1], &d, &th);
            gap = hair__scalp_contour_radius(c, th) - d;
            if (gap < 0.5f * rr && d > 1e-9f) {
                float w = 0.5f * (1.0f - gap / (0.5f * rr));
                fx -= w * (p[i][0] - c->center[0]) / d;
                fy -= w * (p[i][1] - c->center[1]) / d;
            }
            move[i][0] = step * fx;
            move[i][1] = step * fy;
        }
        for (i = 0; i < n; i++) {
            p[i][0] += move[i][0];
            p[i][1] += move[i][1];
            keep_inside(c, 0.98f, p[i]);
        }
    }
}

/* The child's GC: skeleton following the parent's GC from (r, theta), root
 * on the scalp (eq. 5), contours scaled, scale and twist inherited. */
static void child_gc(hair_ctx *ctx, uint32_t parent, const float center[2], float r, float theta, float world_scale, hair_gc *g)
{
    const hair_gc *pg = &ctx->gcs[parent];
    const uint32_t K = ctx->K;
    uint32_t k, i;
    *g = *pg;
    for (k = 0; k < K; k++) {
        if (k == 0) hair__scalp_eval(ctx, center[0], center[1], g->points[0], 0, 0);
        else hair__gc_eval(ctx, parent, r, theta, (float)k / (float)(K - 1), g->points[k]);
        g->radius[k] = pg->radius[k] * world_scale;
        for (i = 0; i < HAIR__CS; i++) g->offsets[k][i] = pg->offsets[k][i] * world_scale;
    }
    /* the parent's frame at the root, so the children's theta agree with it */
    {
        float scratch[HAIR__FRAMES_MAX_FLOATS];
        memcpy(g->normal0, hair__frames_get(ctx, parent, scratch) + 6, sizeof g->normal0);
    }
}

/* Rolls a subdivision back exactly: the n slots taken, the free list and
 * the random state; drops the open undo record. */
static void undo_children(hair_ctx *ctx, const uint32_t *slots, uint32_t n, uint32_t saved_free, const hair__rng *saved_rng)
{
    while (n-- > 0) slot_release(ctx, slots[n], 0);
    ctx->free_head = saved_free;
    ctx->rng = *saved_rng;
    hair__journal_discard(ctx);
}

hair_result hair_cluster_subdivide(hair_ctx *ctx, hair_cluster c, const hair_subdivide_desc *desc, hair_cluster *children, uint32_t cap)
{
    hair_subdivide_desc d;
    hair__rng saved_rng;
    float centers[HAIR_MAX_CHILDREN][2];
    uint32_t slot, slots[HAIR_MAX_CHILDREN], i, saved_free;
    const hair__scalp_contour *pc;
    float scalp_scale, world_scale;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_subdivide")) != HAIR_OK) return r;
    r = hair__check_cluster(ctx, c, &slot);
    if (r) return r;
    if (!desc || desc->struct_size < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_subdivide: desc is NULL or not initialised");
    hair_subdivide_desc_init(&d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    if (d.count < 1 || d.count > HAIR_MAX_CHILDREN)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_subdivide: count = %u must be in 1..256", d.count);
    if (!hair__finite(d.rho_scalp) || !(d.rho_scalp > 0) || d.rho_scalp > 4)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_subdivide: rho_scalp = %g must be in (0, 4]", (double)d.rho_scalp);
    if (!hair__finite(d.rho_world) || !(d.rho_world > 0) || d.rho_world > 4)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_subdivide: rho_world = %g must be in (0, 4]", (double)d.rho_world);
    if (d.relax_iterations > 1000)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_subdivide: relax_iterations = %u must be <= 1000", d.relax_iterations);
    if (ctx->nodes[slot].first_child != HAIR__NONE)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "cluster 0x%x already has %u children: delete them first", c.id, ctx->nodes[slot].children);
    if (ctx->nodes[slot].depth + 1 >= HAIR_MAX_DEPTH)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "cluster 0x%x is at depth %u, the deepest allowed", c.id, ctx->nodes[slot].depth);
    if (ctx->live + d.count > ctx->desc.max_clusters)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_cluster_subdivide: %u children need %u clusters, %u of %u are free", d.count,
                          d.count, ctx->desc.max_clusters - ctx->live, ctx->desc.max_clusters);

    saved_rng = ctx->rng;
    saved_free = ctx->free_head;
    hair__journal_open(ctx, HAIR__REC_TOPOLOGY);
    pc = &ctx->scalp_contours[slot];
    sample_inside(ctx, pc, d.count, centers);
    relax(pc, d.count, d.relax_iterations, centers);
    for (i = 0; i < d.count; i++) keep_on_scalp(pc, centers[i]);
    scalp_scale = d.rho_scalp / sqrtf((float)d.count);
    world_scale = d.rho_world / sqrtf((float)d.count);

    for (i = 0; i < d.count; i++) {
        hair__scalp_contour *sc;
        float dist, theta, R;
        uint32_t s = slots[i] = hair__slot_alloc(ctx), j;
        if (s == HAIR__NONE) {
            undo_children(ctx, slots, i, saved_free, &saved_rng);
            return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_cluster_subdivide: the free list is empty");
        }
        hair__contour_polar(pc, centers[i][0], centers[i][1], &dist, &theta);
        R = hair__scalp_contour_radius(pc, theta);
        sc = &ctx->scalp_contours[s];
        sc->center[0] = centers[i][0];
        sc->center[1] = centers[i][1];
        sc->radius = pc->radius * scalp_scale;
        for (j = 0; j < HAIR__CS; j++) sc->offsets[j] = pc->offsets[j] * scalp_scale;
        hair__scalp_contour_box(sc);
        child_gc(ctx, slot, centers[i], dist / R, theta, world_scale, &ctx->gcs[s]);
        hair__gc_keep_out(ctx, &ctx->gcs[s]); /* §5.4: made skeletons too */
        r = hair__gc_validate(ctx, &ctx->gcs[s], ctx->K, "hair_cluster_subdivide: child");
        if (r) {
            undo_children(ctx, slots, i + 1, saved_free, &saved_rng);
            return r;
        }
    }
    for (i = 0; i < d.count; i++) {
        uint32_t s = slots[i];
        hair__link_child(ctx, slot, s);
        hair__gc_frames(ctx, s);
        if (children && i < cap) children[i] = hair__handle_of(ctx, s);
    }
    hair__journal_close(ctx);
    ctx->owners_dirty = 1;
    return HAIR_OK;
}

/* ---- deletion ------------------------------------------------------------------ */

hair_result hair_cluster_delete_children(hair_ctx *ctx, hair_cluster c)
{
    uint32_t slot;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_delete_children")) != HAIR_OK) return r;
    r = hair__check_cluster(ctx, c, &slot);
    if (r) return r;
    if (ctx->nodes[slot].first_child == HAIR__NONE) return HAIR_OK;
    hair__journal_open(ctx, HAIR__REC_TOPOLOGY);
    hair__free_descendants(ctx, slot);
    hair__drop_stale_binders(ctx);
    hair__journal_close(ctx);
    ctx->nodes[slot].flags |= HAIR__NODE_DIRTY;
    ctx->owners_dirty = 1;
    return HAIR_OK;
}

hair_result hair_cluster_delete(hair_ctx *ctx, hair_cluster c)
{
    uint32_t slot;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_delete")) != HAIR_OK) return r;
    r = hair__check_cluster(ctx, c, &slot);
    if (r) return r;
    hair__journal_open(ctx, HAIR__REC_TOPOLOGY);
    hair__free_descendants(ctx, slot);
    unlink_node(ctx, slot);
    slot_release(ctx, slot, 1);
    hair__drop_stale_binders(ctx);
    hair__journal_close(ctx);
    ctx->owners_dirty = 1;
    return HAIR_OK;
}

/* ---- queries ------------------------------------------------------------------- */

hair_result hair_cluster_get_info(const hair_ctx *ctx, hair_cluster c, hair_cluster_info *out)
{
    uint32_t s = hair__slot_of(ctx, c);
    const hair__node *nd;
    if (!out) return HAIR_E_ARGUMENT;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    nd = &ctx->nodes[s];
    out->parent = hair__handle_of(ctx, nd->parent);
    out->first_child = hair__handle_of(ctx, nd->first_child);
    out->next_sibling = hair__handle_of(ctx, nd->next_sibling);
    out->prev_sibling = hair__handle_of(ctx, nd->prev_sibling);
    out->depth = nd->depth;
    out->children = nd->children;
    out->first_strand = nd->first_strand;
    out->strand_count = nd->strand_count;
    return HAIR_OK;
}

hair_cluster hair_cluster_first_root(const hair_ctx *ctx)
{
    hair_cluster none = {0};
    return ctx ? hair__handle_of(ctx, ctx->first_root) : none;
}

#define HAIR__TRAVERSE(name, field)                                  \
    hair_cluster name(const hair_ctx *ctx, hair_cluster c)           \
    {                                                                \
        uint32_t s = hair__slot_of(ctx, c);                          \
        hair_cluster none = {0};                                     \
        return s == HAIR__NONE ? none : hair__handle_of(ctx, ctx->nodes[s].field); \
    }
HAIR__TRAVERSE(hair_cluster_parent, parent)
HAIR__TRAVERSE(hair_cluster_first_child, first_child)
HAIR__TRAVERSE(hair_cluster_next_sibling, next_sibling)
HAIR__TRAVERSE(hair_cluster_prev_sibling, prev_sibling)
#undef HAIR__TRAVERSE

hair_result hair_cluster_get_gc(const hair_ctx *ctx, hair_cluster c, hair_gc *out)
{
    uint32_t s = hair__slot_of(ctx, c);
    if (!out) return HAIR_E_ARGUMENT;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    *out = ctx->gcs[s];
    out->struct_size = (uint32_t)sizeof *out;
    out->control_points = ctx->K;
    return HAIR_OK;
}

hair_result hair_cluster_set_gc(hair_ctx *ctx, hair_cluster c, const hair_gc *gc)
{
    uint32_t slot;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_set_gc")) != HAIR_OK) return r;
    r = hair__check_cluster(ctx, c, &slot);
    if (r) return r;
    if (!gc || gc->struct_size != sizeof *gc)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_set_gc: gc is NULL or its struct_size is not %u", (unsigned)sizeof *gc);
    r = hair__gc_validate(ctx, gc, ctx->K, "hair_cluster_set_gc");
    if (r) return r;
    hair__journal_open(ctx, 0);
    hair__touch(ctx, slot);
    ctx->gcs[slot] = *gc;
    ctx->gcs[slot].control_points = ctx->K;
    hair__journal_close(ctx);
    hair__gc_frames(ctx, slot);
    hair__mark_subtree_dirty(ctx, slot);
    return HAIR_OK;
}

hair_result hair_cluster_get_scalp_contour(const hair_ctx *ctx, hair_cluster c, hair_scalp_contour *out)
{
    uint32_t s = hair__slot_of(ctx, c);
    const hair__scalp_contour *sc;
    if (!out) return HAIR_E_ARGUMENT;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    sc = &ctx->scalp_contours[s];
    hair_scalp_contour_init(out);
    memcpy(out->center, sc->center, sizeof out->center);
    out->radius = sc->radius;
    memcpy(out->offsets, sc->offsets, sizeof out->offsets);
    return HAIR_OK;
}

hair_result hair_cluster_eval(const hair_ctx *ctx, hair_cluster c, float r, float theta, float t, float out[3])
{
    uint32_t s = hair__slot_of(ctx, c);
    if (!out) return HAIR_E_ARGUMENT;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    if (!hair__finite(r) || !hair__finite(theta) || !hair__finite(t)) return HAIR_E_ARGUMENT;
    hair__gc_eval(ctx, s, r, theta, t, out);
    hair__curl_world_point(ctx, s, t, 1, out);
    return HAIR_OK;
}

hair_result hair_cluster_eval_frame(const hair_ctx *ctx, hair_cluster c, float t, float frame[12])
{
    uint32_t s = hair__slot_of(ctx, c);
    if (!frame) return HAIR_E_ARGUMENT;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    if (!hair__finite(t)) return HAIR_E_ARGUMENT;
    hair__curl_world_frame(ctx, s, t, frame);
    return HAIR_OK;
}

hair_result hair_cluster_closest_point(const hair_ctx *ctx, hair_cluster c, const float p[3], float *t, float *distance)
{
    uint32_t s = hair__slot_of(ctx, c);
    float tt, dd;
    if (!p) return HAIR_E_ARGUMENT;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    if (!hair__finite_n(p, 3)) return HAIR_E_ARGUMENT;
    tt = hair__curve_closest(&ctx->gcs[s].points[0][0], ctx->K, p, &dd);
    if (t) *t = tt;
    if (distance) *distance = dd;
    return HAIR_OK;
}

/* ---- colour (used by shade.c) ---------------------------------------------------- */

hair_result hair_cluster_set_color(hair_ctx *ctx, hair_cluster c, const float rgb[3])
{
    uint32_t slot;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_set_color")) != HAIR_OK) return r;
    if ((r = hair__check_cluster(ctx, c, &slot)) != HAIR_OK) return r;
    if (rgb && (!hair__within_n(rgb, 3, HAIR__MAX_VALUE) || rgb[0] < 0 || rgb[1] < 0 || rgb[2] < 0))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_set_color: rgb (%g, %g, %g) must be in [0, 1e6]", (double)rgb[0],
                          (double)rgb[1], (double)rgb[2]);
    hair__journal_open(ctx, 0);
    hair__touch(ctx, slot);
    ctx->nodes[slot].has_color = rgb != 0;
    if (rgb) memcpy(ctx->nodes[slot].color, rgb, sizeof ctx->nodes[slot].color);
    else memset(ctx->nodes[slot].color, 0, sizeof ctx->nodes[slot].color);
    hair__journal_close(ctx);
    return HAIR_OK;
}

hair_result hair_cluster_get_color(const hair_ctx *ctx, hair_cluster c, float rgb[3])
{
    uint32_t s = hair__slot_of(ctx, c);
    if (!rgb) return HAIR_E_ARGUMENT;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    for (; s != HAIR__NONE; s = ctx->nodes[s].parent)
        if (ctx->nodes[s].has_color) {
            memcpy(rgb, ctx->nodes[s].color, 3 * sizeof(float));
            return HAIR_OK;
        }
    return HAIR_E_NOT_FOUND;
}

/* ---- names ------------------------------------------------------------------------- */

int hair__name_byte_ok(unsigned char b)
{
    return b >= 0x20 && b != 0x7F; /* printable ASCII or any UTF-8 byte */
}

hair_result hair_cluster_set_name(hair_ctx *ctx, hair_cluster c, const char *name)
{
    uint32_t slot, n = 0;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_set_name")) != HAIR_OK) return r;
    if ((r = hair__check_cluster(ctx, c, &slot)) != HAIR_OK) return r;
    if (name)
        for (; name[n]; n++) {
            if (n >= HAIR_MAX_NAME)
                return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_set_name: the name is longer than %u bytes", (unsigned)HAIR_MAX_NAME);
            if (!hair__name_byte_ok((unsigned char)name[n]))
                return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_set_name: byte %u (0x%x) is a control character", n,
                                  (unsigned)(unsigned char)name[n]);
        }
    hair__journal_open(ctx, 0);
    hair__touch(ctx, slot);
    memset(ctx->nodes[slot].name, 0, sizeof ctx->nodes[slot].name);
    if (n) memcpy(ctx->nodes[slot].name, name, n);
    hair__journal_close(ctx);
    return HAIR_OK;
}

int32_t hair_cluster_get_name(const hair_ctx *ctx, hair_cluster c, char *out, uint32_t cap)
{
    uint32_t s = hair__slot_of(ctx, c), n = 0;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    while (n < HAIR_MAX_NAME && ctx->nodes[s].name[n]) n++;
    if (out && cap) {
        uint32_t m = n < cap - 1 ? n : cap - 1;
        memcpy(out, ctx->nodes[s].name, m);
        out[m] = '\0';
    }
    return (int32_t)n;
}
