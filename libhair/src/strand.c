/*
 * Strand polylines (paper §4.3, §8). A strand owned by leaf V with scalp
 * coordinates (r_h, theta_h) has K spline control points
 *
 *   P_0 = S(u_h, v_h)                       (eq. 5, the root on the scalp)
 *   P_k = V(r_h, theta_h, eta t_k), k >= 1  (eq. 4, tip length factor eta)
 *
 * and its polyline is the uniform Catmull-Rom spline through them sampled
 * at S+1 evenly spaced parameters. Every strand resamples at the same
 * parameters, so the spline weights are one table shared by all strands,
 * made once per segment count; eq. 4 is evaluated from the leaf's
 * tabulated GC (gc.c) with one lerp. Only the strands of dirty leaves are
 * regenerated.
 *
 * The update's ranges also remake the rotation-minimizing frames that an
 * edit step left stale (HAIR__NODE_FRAMES_STALE, edit.c): a leaf's while it
 * is tabulated, written by the range holding its first strand; those of
 * clusters without strands, listed by hair_update_prepare, by the range
 * holding each one's even share of [0, owned). Each is written by one range
 * and read by none during the update; finish makes any left.
 *
 * A leaf with a frizz (its own or an ancestor's, frizz.c) has it added to
 * each strand's vertices right after the strand is made and curled.
 *
 * hair_collision_set attaches a head's closest point transform (cpt.c):
 * with HAIR_COLLIDE_STRANDS every generated vertex but the root is pushed
 * out of the head by eq. 6 (§5.4) in the same range that made it.
 *
 * The inner loops work on 4-float vectors (x, y, z, 0) of v4.h, one SIMD
 * instruction an operation, no sum reassociated, so results stay
 * bit-identical whatever the compiler or the vector width.
 */
#include "strand.h"
#include "curl.h"
#include "frizz.h"
#include "trig.h"
#include "geom.h"
#include "gc.h"
#include "journal.h"
#include "owner.h"
#include "tree.h"
#include "v4.h"

/* Per output vertex j, the 4 weights of its Catmull-Rom window, each
 * repeated 4 times (a row of 16 floats, loaded straight into vector
 * registers). Consecutive vertices with the same window form a run:
 * (first control point, first vertex, end vertex). */
void hair__strands_resample_weights(hair_ctx *ctx)
{
    const uint32_t K = ctx->K, S = ctx->strands.segments;
    float dense[HAIR_MAX_CONTROL_POINTS];
    uint32_t j, m, c, runs = 0;
    for (j = 0; j <= S; j++) {
        float u = (float)j * (float)(K - 1) / (float)S, *row = ctx->resample + (size_t)j * 16;
        uint32_t seg = (uint32_t)u, first;
        if (seg > K - 2) seg = K - 2;
        /* nonzero weights lie in seg-1..seg+2, clamped into the curve */
        first = seg == 0 ? 0 : (seg - 1 > K - 4 ? K - 4 : seg - 1);
        hair__catmull_dense(K, u, 0, dense, 0);
        for (m = 0; m < 4; m++)
            for (c = 0; c < 4; c++) row[4 * m + c] = dense[first + m];
        if (!runs || ctx->resample_runs[3 * (runs - 1)] != first) {
            ctx->resample_runs[3 * runs] = first;
            ctx->resample_runs[3 * runs + 1] = j;
            runs++;
        }
        ctx->resample_runs[3 * (runs - 1) + 2] = j + 1;
    }
    ctx->resample_run_count = runs;
    ctx->resample_segments = S;
}

/* The spline control points of output strand `index` from its owner's
 * table, as 4-float vectors (fourth lane 0). */
static void strand_control_points(const hair_ctx *ctx, uint32_t index, const float *tab, hair__v4 *P)
{
    const uint32_t K = ctx->K, T = ctx->table_samples;
    const hair_gc *g = &ctx->gcs[ctx->out_owner[index]];
    const float r = ctx->out_r[index];
    const hair__v4 cs = hair__v4_set1(ctx->out_cos[index]), sn = hair__v4_set1(ctx->out_sin[index]);
    const float eta_scale = ctx->out_eta[index] * (float)(T - 1) / (float)(K - 1);
    const float *root = ctx->out_root + 3 * (size_t)index;
    float Rk[HAIR_MAX_CONTROL_POINTS];
    uint32_t k;

    /* r R_k(theta_h) of every contour: the same theta sample for all k */
    {
        const float u = ctx->out_theta[index] * (HAIR__CS / HAIR__TWO_PI);
        uint32_t seg = (uint32_t)u, next;
        float f;
        if (seg >= HAIR__CS) seg = HAIR__CS - 1;
        next = (seg + 1) & (HAIR__CS - 1);
        f = u - (float)seg;
        for (k = 0; k < K; k++) {
            const float *o = g->offsets[k];
            Rk[k] = r * (g->radius[k] + o[seg] + f * (o[next] - o[seg]));
        }
    }

    P[0] = hair__v4_set(root[0], root[1], root[2], 0);
    for (k = 1; k < K; k++) {
        /* table position of t = eta t_k */
        const float u = eta_scale * (float)k;
        uint32_t i = (uint32_t)u, ci;
        const float *e0, *e1;
        float a, b, rR;
        hair__v4 av, C, U, V;
        if (i > T - 2) i = T - 2;
        a = u - (float)i;
        e0 = tab + (size_t)i * HAIR__TABLE_STRIDE;
        e1 = e0 + HAIR__TABLE_STRIDE;
        /* r R(theta, t): linear in t between control points */
        ci = i / HAIR__TABLE_PER_INTERVAL;
        b = ((float)(i - ci * HAIR__TABLE_PER_INTERVAL) + a) * (1.0f / HAIR__TABLE_PER_INTERVAL);
        rR = Rk[ci] + b * (Rk[ci + 1] - Rk[ci]);
        av = hair__v4_set1(a);
        C = hair__v4_lerp(hair__v4_load(e0), hair__v4_load(e1), av);
        U = hair__v4_lerp(hair__v4_load(e0 + 4), hair__v4_load(e1 + 4), av);
        V = hair__v4_lerp(hair__v4_load(e0 + 8), hair__v4_load(e1 + 8), av);
        P[k] = hair__v4_add(C, hair__v4_mul(hair__v4_set1(rR), hair__v4_add(hair__v4_mul(cs, U), hair__v4_mul(sn, V))));
    }
}

/* Catmull-Rom resampling of one strand's control points P into out, one
 * window of 4 control points at a time (kept in registers while its run of
 * vertices is made). Each vertex is stored as 4 floats, the last lane
 * overwritten by the next vertex; the strand's last vertex, which
 * interpolates the last control point exactly, as 3, so a strand never
 * writes past its own end. */
static void strand_resample(const hair_ctx *ctx, const hair__v4 *P, float *out)
{
    const uint32_t K = ctx->K, S = ctx->strands.segments, runs = ctx->resample_run_count;
    const uint32_t *run = ctx->resample_runs;
    const float *weights = ctx->resample;
    float tip[4];
    uint32_t r, j;
    for (r = 0; r < runs; r++, run += 3) {
        const hair__v4 p0 = P[run[0]], p1 = P[run[0] + 1], p2 = P[run[0] + 2], p3 = P[run[0] + 3];
        const uint32_t end = run[2] > S ? S : run[2];
        for (j = run[1]; j < end; j++) {
            const float *w = weights + (size_t)j * 16;
            const hair__v4 x = hair__v4_add(hair__v4_add(hair__v4_mul(hair__v4_load(w), p0), hair__v4_mul(hair__v4_load(w + 4), p1)),
                                            hair__v4_add(hair__v4_mul(hair__v4_load(w + 8), p2), hair__v4_mul(hair__v4_load(w + 12), p3)));
            hair__v4_store(out + 3 * j, x);
        }
    }
    hair__v4_store(tip, P[K - 1]);
    memcpy(out + 3 * S, tip, 3 * sizeof(float));
}

/* Winds strands [first, end) by the curl of `level` (curl.c): every vertex
 * but the root, at its own t = eta v / S, turned about level's axis as its
 * table of axes (hair__gc_tabulate_axes) gives it. Omega is 0 up to the
 * curl's ramp (those vertices are skipped when there is no helix) and
 * linear in v after it, so its cosine and sine are stepped from vertex to
 * vertex by one turn of Omega's increment: two table lookups a strand, not
 * one a vertex. */
static void curl_strands(const hair_ctx *ctx, uint32_t level, const float *tab, uint32_t first, uint32_t end)
{
    const hair__curl *cu = &ctx->nodes[level].curl;
    const uint32_t S = ctx->strands.segments, T = ctx->table_samples, vps = S + 1;
    float phase_cs[2] = {1, 0};
    uint32_t i, v;
    if (cu->radius > 0) hair__sincos(cu->phase, &phase_cs[1], &phase_cs[0]);
    for (i = first; i < end; i++) {
        const float step = ctx->out_eta[i] / (float)S;
        float *out = ctx->positions + (size_t)i * vps * 3, c = 1, s = 0, cd, sd;
        /* the first vertex past the ramp, and Omega's step per vertex */
        uint32_t v0 = (uint32_t)(cu->ramp / step) + 1;
        if (v0 < 1) v0 = 1;
        hair__sincos(HAIR__TWO_PI * cu->turns * step / (1.0f - cu->ramp), &sd, &cd);
        if (cu->radius > 0) {
            for (v = 1; v <= S; v++) {
                const float t = step * (float)v;
                hair__curl_at f;
                if (v == v0) {
                    const float w = hair__curl_angle(cu, t);
                    if (w != 0) hair__sincos(w, &s, &c);
                } else if (v > v0) {
                    const float cn = c * cd - s * sd;
                    s = s * cd + c * sd;
                    c = cn;
                }
                hair__curl_at_row(tab, T, t, &f);
                hair__curl_set_turn(cu, ctx->K, t, c, s, phase_cs, &f);
                hair__curl_move(&f, out + 3 * v);
            }
            continue;
        }
        if (v0 <= S) hair__sincos(hair__curl_angle(cu, step * (float)v0), &s, &c);
        for (v = v0; v <= S; v++) {
            /* hair__curl_at_row and hair__curl_move, spelled out for the
             * compiler: 4-lane lerps of the row, then the turn */
            float u = step * (float)v * (float)(T - 1), a, C[4], U[4], V[4], d[4], x, y, ka, kb, cn;
            uint32_t r = (uint32_t)u, k;
            const float *e0, *e1;
            float *p = out + 3 * v;
            if (r > T - 2) r = T - 2;
            a = u - (float)r;
            e0 = tab + (size_t)r * HAIR__TABLE_STRIDE;
            e1 = e0 + HAIR__TABLE_STRIDE;
            for (k = 0; k < 4; k++) {
                C[k] = e0[k] + a * (e1[k] - e0[k]);
                U[k] = e0[4 + k] + a * (e1[4 + k] - e0[4 + k]);
                V[k] = e0[8 + k] + a * (e1[8 + k] - e0[8 + k]);
            }
            d[0] = p[0] - C[0];
            d[1] = p[1] - C[1];
            d[2] = p[2] - C[2];
            x = ((d[0] * U[0] + d[1] * U[1]) + d[2] * U[2]) * U[3];
            y = ((d[0] * V[0] + d[1] * V[1]) + d[2] * V[2]) * V[3];
            ka = (c - 1.0f) * x - s * y;
            kb = s * x + (c - 1.0f) * y;
            p[0] += ka * U[0] + kb * V[0];
            p[1] += ka * U[1] + kb * V[1];
            p[2] += ka * U[2] + kb * V[2];
            cn = c * cd - s * sd;
            s = s * cd + c * sd;
            c = cn;
        }
    }
}

/* ---- configuration ---------------------------------------------------------- */

void hair_strand_desc_init(hair_strand_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->count = 10000;
    d->segments = 40;
    d->tip_variation = 0.2f;
    d->sampling = HAIR_SAMPLING_UV;
}

hair_result hair_strands_configure(hair_ctx *ctx, const hair_strand_desc *desc)
{
    hair_strand_desc d;
    if (!ctx) return HAIR_E_ARGUMENT;
    if (hair__check_idle(ctx, "hair_strands_configure") != HAIR_OK) return HAIR_E_STATE;
    if (!desc || desc->struct_size < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_strands_configure: desc is NULL or not initialised");
    hair_strand_desc_init(&d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    if (d.count > ctx->desc.max_strands)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_strands_configure: count = %u exceeds max_strands = %u", d.count, ctx->desc.max_strands);
    if (ctx->root_count && d.count > ctx->root_count)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_strands_configure: count = %u, but the model's strands have %u explicit roots (hair_strands_set_roots)",
                          d.count, ctx->root_count);
    if (d.segments < 1 || d.segments > ctx->desc.max_segments)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_strands_configure: segments = %u must be in 1..%u", d.segments, ctx->desc.max_segments);
    if (!hair__finite(d.tip_variation) || d.tip_variation < 0 || d.tip_variation > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_strands_configure: tip_variation = %g must be in [0, 1]", (double)d.tip_variation);
    if (d.sampling != HAIR_SAMPLING_UV && d.sampling != HAIR_SAMPLING_AREA)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_strands_configure: sampling = %d is not a HAIR_SAMPLING_* value", (int)d.sampling);
    if (d.segments < ctx->strands.segments) {
        /* fewer segments must still sample every turn of the curls (curl.c) */
        const float rate = hair__curl_max_rate(ctx);
        if (rate * HAIR__CURL_SEGMENTS_PER_TURN > (float)d.segments)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT,
                              "hair_strands_configure: segments = %u cannot hold the curls of the model (%g turns per unit of length on one branch need "
                              "%u segments at %d a turn)",
                              d.segments, (double)rate, (unsigned)(rate * HAIR__CURL_SEGMENTS_PER_TURN + 0.999f), HAIR__CURL_SEGMENTS_PER_TURN);
    }
    if (!memcmp(&d, &ctx->strands, sizeof d)) return HAIR_OK; /* nothing changes: no undo step */
    /* an undo step of its own: the settings are among the scalars every
     * record keeps (journal.c), so undo brings the old count back */
    hair__journal_open(ctx, 0);
    if (d.count != ctx->strands.count || d.sampling != ctx->strands.sampling) ctx->roots_dirty = 1;
    ctx->strands = d;
    ctx->owners_dirty = 1; /* eta and the buffer layout depend on these */
    ctx->owners_full = 1;
    hair__journal_close(ctx);
    hair__strands_resample_weights(ctx);
    return HAIR_OK;
}

void hair_strands_get_desc(const hair_ctx *ctx, hair_strand_desc *out)
{
    if (ctx && out) *out = ctx->strands;
}

void hair_strands_invalidate(hair_ctx *ctx)
{
    uint32_t s;
    if (!ctx || ctx->update_open) return;
    for (s = 0; s < ctx->desc.max_clusters; s++)
        if (ctx->nodes[s].flags & HAIR__NODE_ALIVE) ctx->nodes[s].flags |= HAIR__NODE_DIRTY;
}

/* ---- update ---------------------------------------------------------------- */

int hair__leaf_stale(const hair_ctx *ctx, uint32_t leaf)
{
    const uint32_t C = ctx->desc.max_clusters;
    uint32_t a, n;
    if (ctx->nodes[leaf].flags & HAIR__NODE_DIRTY) return 1;
    /* a branch is at most HAIR_MAX_DEPTH clusters long */
    for (a = ctx->nodes[leaf].parent, n = 0; a < C && n < HAIR_MAX_DEPTH; a = ctx->nodes[a].parent, n++) {
        const hair__node *an = &ctx->nodes[a];
        if ((an->flags & HAIR__NODE_DIRTY) && hair__curl_active(&an->curl)) return 1;
    }
    return 0;
}

/* Marks dirty every leaf hair__leaf_stale finds, before the owners are
 * assigned (they keep the strands of the leaves that are not). Most
 * updates (a drag without curls) find no changed curl in one pass and
 * walk no branch. */
static void mark_stale_leaves(hair_ctx *ctx)
{
    uint32_t s;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        const hair__node *nd = &ctx->nodes[s];
        if ((nd->flags & HAIR__NODE_ALIVE) && nd->first_child != HAIR__NONE &&
            (nd->flags & HAIR__NODE_DIRTY) && hair__curl_active(&nd->curl))
            break;
    }
    if (s == ctx->desc.max_clusters) return;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        hair__node *nd = &ctx->nodes[s];
        if ((nd->flags & (HAIR__NODE_ALIVE | HAIR__NODE_DIRTY)) == HAIR__NODE_ALIVE && nd->first_child == HAIR__NONE && hair__leaf_stale(ctx, s))
            nd->flags |= HAIR__NODE_DIRTY;
    }
}

hair_result hair_update_prepare(hair_ctx *ctx, uint32_t *strand_count)
{
    uint32_t s;
    if (strand_count) *strand_count = 0;
    if (!ctx) return HAIR_E_ARGUMENT;
    if (ctx->update_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_update_prepare: an update is already open");
    /* undo and redo bring strand settings back without this layer */
    if (ctx->resample_segments != ctx->strands.segments) hair__strands_resample_weights(ctx);
    if (ctx->roots_dirty) hair__sample_roots(ctx);
    mark_stale_leaves(ctx);
    ctx->update_changes = ctx->owners_dirty;
    if (ctx->owners_dirty) hair__assign_owners(ctx);
    for (s = 0; s < ctx->desc.max_clusters && !ctx->update_changes; s++)
        if ((ctx->nodes[s].flags & (HAIR__NODE_ALIVE | HAIR__NODE_DIRTY)) == (HAIR__NODE_ALIVE | HAIR__NODE_DIRTY) && ctx->nodes[s].strand_count)
            ctx->update_changes = 1;
    /* clusters an edit moved that own no strand: their frames are made by
     * the ranges as well, each at an even share of [0, owned) */
    ctx->frames_todo_count = 0;
    for (s = 0; s < ctx->desc.max_clusters && ctx->frames_stale; s++) {
        const hair__node *nd = &ctx->nodes[s];
        /* one entry per slot at most: the pool holds them all */
        if ((nd->flags & (HAIR__NODE_ALIVE | HAIR__NODE_FRAMES_STALE)) == (HAIR__NODE_ALIVE | HAIR__NODE_FRAMES_STALE) && !nd->strand_count &&
            ctx->frames_todo_count < ctx->desc.max_clusters)
            ctx->frames_todo[ctx->frames_todo_count++] = s;
    }
    ctx->update_open = 1;
    if (strand_count) *strand_count = ctx->owned;
    return HAIR_OK;
}

/* The frames of the listed strandless clusters whose share falls in
 * [first, end): one range writes each, and no range reads them. */
static void make_listed_frames(hair_ctx *ctx, uint32_t first, uint32_t end)
{
    const size_t per = (size_t)hair__frame_count(ctx->K) * HAIR__FRAME_FLOATS;
    uint32_t i;
    for (i = 0; i < ctx->frames_todo_count; i++) {
        const uint32_t at = (uint32_t)((uint64_t)i * ctx->owned / ctx->frames_todo_count), s = ctx->frames_todo[i];
        if (at >= first && at < end) {
            hair__gc_compute_frames(ctx, s, ctx->frames + (size_t)s * per);
            ctx->frames_made[s] = 1;
        }
    }
}

hair_result hair_update_range(hair_ctx *ctx, uint32_t first, uint32_t count)
{
    const uint32_t vps = ctx ? ctx->strands.segments + 1 : 0;
    float tab[HAIR__TABLE_MAX_SAMPLES * HAIR__TABLE_STRIDE];
    hair__v4 P[HAIR_MAX_CONTROL_POINTS];
    /* the axes of the curled ancestors last used (curl_strands) */
    float axes_cache[2][HAIR__TABLE_MAX_SAMPLES * HAIR__TABLE_STRIDE];
    uint32_t axes_slot[2] = {HAIR__NONE, HAIR__NONE}, axes_next = 0;
    hair__frizz_table frizz_table;
    uint32_t i, end;
    /* no message: concurrent calls must not write shared state */
    if (!ctx || !ctx->update_open) return ctx ? HAIR_E_STATE : HAIR_E_ARGUMENT;
    if (first > ctx->owned || count > ctx->owned - first) return HAIR_E_ARGUMENT;
    end = first + count;
    for (i = first; i < end;) {
        /* strands are sorted by owner: walk one owner's run at a time and
         * tabulate its GC on this thread's stack (a leaf cut by a range
         * boundary is tabulated by both ranges: nothing is shared) */
        const uint32_t owner = ctx->out_owner[i];
        const hair__node *nd = &ctx->nodes[owner];
        uint32_t run_end = nd->first_strand + nd->strand_count;
        if (run_end > end) run_end = end;
        if (run_end <= i) run_end = i + 1; /* never stall on an inconsistent range */
        if (nd->flags & HAIR__NODE_DIRTY) {
            /* the range holding the leaf's first strand brings its stale
             * frames up to date (one writer, no one else reads them) */
            float *frames_out = i == nd->first_strand ? ctx->frames + (size_t)owner * hair__frame_count(ctx->K) * HAIR__FRAME_FLOATS : NULL;
            uint32_t levels[HAIR_MAX_DEPTH], n_levels = hair__curl_chain(ctx, owner, 1, levels), l, j;
            const hair__frizz *frizz = hair__frizz_of(ctx, owner);
            if (frizz && !(frizz->amplitude > 0)) frizz = NULL;
            if (frizz) hair__frizz_prepare(frizz, vps, &frizz_table);
            hair__gc_tabulate(ctx, owner, tab, frames_out);
            if (frames_out && (nd->flags & HAIR__NODE_FRAMES_STALE)) ctx->frames_made[owner] = 1;
            /* a leaf's run of strands stays in the first-level cache
             * through the passes below */
            for (j = i; j < run_end; j++) {
                strand_control_points(ctx, j, tab, P);
                strand_resample(ctx, P, ctx->positions + (size_t)j * vps * 3);
            }
            /* the curls of the leaf and its ancestors, innermost first,
             * each from its own axes' table (curl.c); siblings share their
             * ancestors', so the last two ancestors' tables are kept */
            for (l = 0; l < n_levels; l++) {
                const float *axes = tab;
                if (levels[l] == owner) {
                    hair__gc_tabulate_axes(ctx, owner, tab);
                } else {
                    uint32_t e = axes_slot[0] == levels[l] ? 0u : (axes_slot[1] == levels[l] ? 1u : 2u);
                    if (e == 2) {
                        e = axes_next;
                        axes_next ^= 1u;
                        axes_slot[e] = levels[l];
                        hair__gc_tabulate_axes(ctx, levels[l], axes_cache[e]);
                    }
                    axes = axes_cache[e];
                }
                curl_strands(ctx, levels[l], axes, i, run_end);
            }
            for (j = i; j < run_end; j++) {
                float *out = ctx->positions + (size_t)j * vps * 3;
                /* the frizz on the curled strand, its noise across it */
                if (frizz) hair__frizz_apply(frizz, &frizz_table, ctx->out_sample[j], out);
                /* §5.4, eq. 6 on vertices 1..S: pushed out of the head; the
                 * CPT is only read, so ranges may run at once */
                if (ctx->collision_flags & HAIR_COLLIDE_STRANDS) hair_cpt_push_out(ctx->collider, out + 3, vps - 1, 3);
            }
        }
        i = run_end;
    }
    make_listed_frames(ctx, first, end);
    return HAIR_OK;
}

hair_result hair_update_finish(hair_ctx *ctx)
{
    uint32_t s;
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!ctx->update_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_update_finish: no update is open");
    /* stale frames were written by the ranges (a leaf's by the range
     * holding its first strand, a strandless cluster's by the range holding
     * its share); any no range wrote (no strands at all, a range not run)
     * are made here */
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        hair__node *nd = &ctx->nodes[s];
        if ((nd->flags & (HAIR__NODE_ALIVE | HAIR__NODE_FRAMES_STALE)) == (HAIR__NODE_ALIVE | HAIR__NODE_FRAMES_STALE) && !ctx->frames_made[s])
            hair__gc_frames(ctx, s);
        ctx->frames_made[s] = 0;
        nd->flags &= ~(HAIR__NODE_DIRTY | HAIR__NODE_FRAMES_STALE);
    }
    ctx->frames_todo_count = 0;
    ctx->frames_stale = 0;
    if (ctx->update_changes) ctx->update_serial++;
    ctx->update_open = 0;
    return HAIR_OK;
}

uint32_t hair_update_pending(const hair_ctx *ctx)
{
    uint32_t s, n = 0;
    if (!ctx || !ctx->update_open) return 0;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        const hair__node *nd = &ctx->nodes[s];
        if (!(nd->flags & HAIR__NODE_ALIVE)) continue;
        if (nd->flags & HAIR__NODE_DIRTY) n += nd->strand_count;
        if (nd->flags & HAIR__NODE_FRAMES_STALE) n++;
    }
    return n;
}

hair_result hair_update(hair_ctx *ctx)
{
    uint32_t n;
    hair_result r = hair_update_prepare(ctx, &n);
    if (r) return r;
    r = hair_update_range(ctx, 0, n);
    if (r) {
        hair_update_finish(ctx);
        return r;
    }
    return hair_update_finish(ctx);
}

void hair_strands_get_view(const hair_ctx *ctx, hair_strands_view *out)
{
    if (!out) return;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (!ctx) return;
    out->strand_count = ctx->owned;
    out->vertices_per_strand = ctx->strands.segments + 1;
    out->positions = ctx->positions;
}

hair_result hair_strand_get_info(const hair_ctx *ctx, uint32_t index, hair_strand_info *out)
{
    uint32_t j;
    if (!ctx || !out) return HAIR_E_ARGUMENT;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (index >= ctx->owned) return HAIR_E_ARGUMENT;
    j = ctx->out_sample[index];
    out->sample = j;
    out->owner = hair__handle_of(ctx, ctx->out_owner[index]);
    out->root_uv[0] = ctx->sample_uv[2 * j];
    out->root_uv[1] = ctx->sample_uv[2 * j + 1];
    out->r = ctx->out_r[index];
    out->theta = ctx->out_theta[index];
    out->eta = ctx->out_eta[index];
    return HAIR_OK;
}

uint32_t hair_strands_serial(const hair_ctx *ctx)
{
    return ctx ? ctx->update_serial : 0;
}

/* ---- the collision switch (§5.4): a head's CPT attached to the update ----------- */

hair_result hair_collision_set(hair_ctx *ctx, const hair_cpt *cpt, uint32_t flags)
{
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_collision_set")) != HAIR_OK) return r;
    if (flags & ~(HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_collision_set: flags = 0x%x has unknown bits", flags);
    if (cpt && !hair__cpt_valid(cpt)) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_collision_set: cpt is not a hair_cpt");
    if (cpt && !cpt->built) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_collision_set: cpt has not been built (hair_cpt_build)");
    ctx->collider = flags ? cpt : NULL;
    ctx->collision_flags = cpt ? flags : 0;
    hair_strands_invalidate(ctx);
    return HAIR_OK;
}
