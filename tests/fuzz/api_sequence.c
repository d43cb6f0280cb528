/*
 * The API sequence decoder (api_sequence.h): bytes become public calls on
 * a small context, valid and invalid (stale handles, descendants,
 * self-binding, NaN and out-of-range values), and every call is followed
 * by the checks a user relies on (brush strokes and frizz among the
 * calls). Encoding: one byte picks the call (the
 * table `ops`), the bytes after it its arguments; a cluster argument is
 * one byte (below 200 a live cluster in pre-order, below 240 one of the
 * handles ever seen, stale ones too, else a handle that never existed); a
 * number is one byte spread over the call's range, 250..255 the bad
 * values NaN, +inf, -inf, 1e30, -1e30 and -0.5 of the range. An input
 * that runs out reads zeros, so every input is a sequence.
 *
 * It links the library and its private headers only for the guard words
 * (hair__guards_check, built with HAIR_DEBUG_GUARDS); everything else goes
 * through hair.h as a user's program would.
 */
#include "api_sequence.h"

#include <hair/hair.h>

#include "context.h" /* hair__guards_check */

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SEQ_MAX_CLUSTERS 40
#define SEQ_MAX_STRANDS 500
#define SEQ_MAX_SEGMENTS 12
#define SEQ_UNDO_BYTES (64u << 10)
#define SEQ_SEEN 64      /* handles remembered, stale ones too */
#define SEQ_HISTORY 1024 /* more undo steps than the journal holds */
#define SEQ_ROOT_TOLERANCE 1e-4 /* cm: a root on the scalp (eq. 5) */
/* Edits with hair_edit_desc.move_root: control point 0 slides over the
 * scalp and the cluster's scalp contour goes with it, so the skeleton-root
 * check holds for them as for every other call (0 leaves them out, to
 * tell whether a failure is theirs). */
#ifndef SEQ_MOVE_ROOT_EDITS
#define SEQ_MOVE_ROOT_EDITS 1
#endif
/* The strands sample every turn of the curls: 4 segments a turn of the
 * curls summed along a branch (hair_cluster_curl). */
#define SEQ_SEGMENTS_PER_TURN 4

typedef struct seq {
    const uint8_t *p;
    size_t n, at;
    hair_ctx *ctx, *copy; /* the model, and a second context for loads */
    void *mem, *copy_mem;
    size_t bytes;
    hair_cluster live[SEQ_MAX_CLUSTERS]; /* pre-order */
    uint32_t nlive;
    uint32_t seen[SEQ_SEEN], nseen;
    int edit_open;
    /* hist[i]: the hash of the state i undo steps above the oldest the
     * journal holds; hist[undo] is now, the redo states above it */
    uint64_t hist[SEQ_HISTORY];
    uint32_t undo, redo;
    int start_kept; /* hist[0] is still the state the history started from */
    const char *call;
    int query; /* the call takes a const context */
    char *why;
    size_t why_cap;
    int failed;
    api_sequence_stats st;
} seq;

static void fail(seq *s, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (s->failed) return;
    s->failed = 1;
    if (!s->why || !s->why_cap) return;
    n = snprintf(s->why, s->why_cap, "call %u (%s): ", s->st.calls, s->call ? s->call : "start");
    if (n < 0 || (size_t)n >= s->why_cap) return;
    va_start(ap, fmt);
    vsnprintf(s->why + n, s->why_cap - (size_t)n, fmt, ap);
    va_end(ap);
}

/* ---- decoding ------------------------------------------------------------------ */

static uint8_t byte(seq *s)
{
    return s->at < s->n ? s->p[s->at++] : 0;
}

/* A number in [lo, hi], or now and then one a call must refuse. */
static float number(seq *s, float lo, float hi)
{
    uint8_t b = byte(s);
    switch (b) {
    case 250: return NAN;
    case 251: return INFINITY;
    case 252: return -INFINITY;
    case 253: return 1e30f;
    case 254: return -1e30f;
    case 255: return lo - 0.5f * (hi - lo);
    default: return lo + (hi - lo) * (float)b / 249.0f;
    }
}

static hair_cluster cluster(seq *s)
{
    uint8_t b = byte(s);
    hair_cluster c = {0};
    if (b < 200) {
        if (s->nlive) c = s->live[b % s->nlive];
    } else if (b < 240) {
        if (s->nseen) c.id = s->seen[b % s->nseen];
    } else {
        static const uint32_t never[] = {0u, 0xFFFFFFFFu, 0x0000FFFFu, 41u, 0x00010001u, 0x7FFF0028u,
                                         0x00030005u, 0x12345678u, 0x00000028u, 0x00000029u, 1u, 0x00FF0001u,
                                         0xFFFF0001u, 0x80000000u, 0x00020002u, 2u};
        c.id = never[b - 240];
    }
    return c;
}

/* ---- what the checks read ---------------------------------------------------------- */

static void remember(seq *s, hair_cluster c)
{
    uint32_t i;
    for (i = 0; i < s->nseen; i++)
        if (s->seen[i] == c.id) return;
    if (s->nseen < SEQ_SEEN) s->seen[s->nseen++] = c.id;
    else s->seen[c.id % SEQ_SEEN] = c.id;
}

/* The tree through the public traversal: every link agrees with the
 * other end, depths and child counts are right, no cycle, no more
 * clusters than the capacity; the live list is refreshed in pre-order. */
static void check_tree(seq *s)
{
    hair_cluster stack[SEQ_MAX_CLUSTERS + 1], c;
    hair_model_stats st;
    uint32_t top = 0, n = 0;
    s->nlive = 0;
    c = hair_cluster_first_root(s->ctx);
    if (c.id && hair_cluster_prev_sibling(s->ctx, c).id) fail(s, "the first root 0x%x has a previous sibling", c.id);
    for (; c.id && top <= SEQ_MAX_CLUSTERS; c = hair_cluster_next_sibling(s->ctx, c)) stack[top++] = c;
    /* roots are pushed in order: walk them from the last pushed back to the
     * first so that the live list comes out in pre-order */
    {
        hair_cluster order[SEQ_MAX_CLUSTERS + 1];
        uint32_t i;
        for (i = 0; i < top; i++) order[i] = stack[top - 1 - i];
        memcpy(stack, order, sizeof(hair_cluster) * top);
    }
    while (top && !s->failed) {
        hair_cluster_info info, kinfo;
        hair_cluster k, prev = {0};
        uint32_t kids = 0, i, j, first = top;
        c = stack[--top];
        if (++n > SEQ_MAX_CLUSTERS) {
            fail(s, "more than %u clusters reachable (a cycle in the tree?)", SEQ_MAX_CLUSTERS);
            return;
        }
        s->live[s->nlive++] = c;
        remember(s, c);
        if (!hair_cluster_valid(s->ctx, c) || hair_cluster_get_info(s->ctx, c, &info) != HAIR_OK) {
            fail(s, "cluster 0x%x is reachable but not valid", c.id);
            return;
        }
        for (k = info.first_child; k.id; prev = k, k = hair_cluster_next_sibling(s->ctx, k)) {
            if (++kids > SEQ_MAX_CLUSTERS || hair_cluster_get_info(s->ctx, k, &kinfo) != HAIR_OK) {
                fail(s, "the children of 0x%x do not end or are not valid", c.id);
                return;
            }
            if (kinfo.parent.id != c.id) fail(s, "0x%x is a child of 0x%x but names 0x%x its parent", k.id, c.id, kinfo.parent.id);
            if (kinfo.prev_sibling.id != prev.id) fail(s, "0x%x follows 0x%x but names 0x%x before it", k.id, prev.id, kinfo.prev_sibling.id);
            if (kinfo.depth != info.depth + 1) fail(s, "0x%x at depth %u under 0x%x at depth %u", k.id, kinfo.depth, c.id, info.depth);
            if (top < SEQ_MAX_CLUSTERS + 1) stack[top++] = k;
        }
        if (kids != info.children) fail(s, "0x%x has %u children and says %u", c.id, kids, info.children);
        /* children were pushed in order: reverse them for pre-order */
        for (i = first, j = top; i + 1 < j; i++, j--) {
            hair_cluster t = stack[i];
            stack[i] = stack[j - 1];
            stack[j - 1] = t;
        }
    }
    hair_model_get_stats(s->ctx, &st);
    if (!s->failed && st.clusters != n) fail(s, "%u clusters reachable, the stats say %u", n, st.clusters);
    if (st.clusters > SEQ_MAX_CLUSTERS || st.strands > SEQ_MAX_STRANDS || st.owned_strands > SEQ_MAX_STRANDS)
        fail(s, "counts past the capacity: %u clusters, %u strands, %u owned", st.clusters, st.strands, st.owned_strands);
}

/* Every binder is live, and following leaders (binder, else parent) from
 * any cluster ends at a root: no cluster follows itself (hair.h). */
static void check_bindings(seq *s)
{
    uint32_t i, steps;
    for (i = 0; i < s->nlive && !s->failed; i++) {
        hair_cluster c = s->live[i], b = hair_cluster_temporary_binder(s->ctx, c);
        if (b.id && !hair_cluster_valid(s->ctx, b)) fail(s, "0x%x is bound to 0x%x, which is not live", c.id, b.id);
        for (steps = 0; c.id && steps <= SEQ_MAX_CLUSTERS; steps++) {
            b = hair_cluster_temporary_binder(s->ctx, c);
            c = b.id ? b : hair_cluster_parent(s->ctx, c);
        }
        if (c.id) fail(s, "0x%x follows itself through temporary bindings", s->live[i].id);
    }
}

static double dist3(const float *a, const float *b)
{
    double x = (double)a[0] - b[0], y = (double)a[1] - b[1], z = (double)a[2] - b[2];
    return sqrt(x * x + y * y + z * z);
}

/* Every skeleton's control point 0 is on the scalp at its scalp contour's
 * centre, C(0) = S(u_c, v_c) (eq. 5 for the skeleton: hair grows from the
 * scalp). */
static void check_skeleton_roots(seq *s)
{
    uint32_t i;
    for (i = 0; i < s->nlive && !s->failed; i++) {
        hair_scalp_contour sc;
        hair_gc g;
        float p[3];
        if (hair_cluster_get_gc(s->ctx, s->live[i], &g) != HAIR_OK || hair_cluster_get_scalp_contour(s->ctx, s->live[i], &sc) != HAIR_OK ||
            hair_scalp_eval(s->ctx, sc.center[0], sc.center[1], p, NULL) != HAIR_OK) {
            fail(s, "cluster 0x%x: its GC, contour or scalp point cannot be read", s->live[i].id);
            return;
        }
        if (!(dist3(g.points[0], p) <= SEQ_ROOT_TOLERANCE))
            fail(s, "cluster 0x%x: control point 0 is %.3g cm off the scalp at its contour centre (%g, %g)", s->live[i].id, dist3(g.points[0], p),
                 (double)sc.center[0], (double)sc.center[1]);
    }
}

/* The curls every branch carries fit the strands' segments (hair.h: the
 * turns per unit of t summed from the root down, |turns| / (1 - ramp)
 * each, at most segments / 4), whatever sequence of curls, pastes, strand
 * settings, undos, redos and loads made the model; and every live cluster
 * reads its curl back. rate[i] is live[i]'s sum (pre-order: a parent
 * comes before its children). */
static void check_curls(seq *s)
{
    float rate[SEQ_MAX_CLUSTERS];
    hair_strand_desc sd;
    uint32_t i, j;
    hair_strands_get_desc(s->ctx, &sd);
    for (i = 0; i < s->nlive && !s->failed; i++) {
        hair_curl_desc cd;
        hair_cluster p = hair_cluster_parent(s->ctx, s->live[i]);
        float above = 0;
        if (hair_cluster_get_curl(s->ctx, s->live[i], &cd) != HAIR_OK) {
            fail(s, "cluster 0x%x: its curl cannot be read", s->live[i].id);
            return;
        }
        for (j = 0; j < i && p.id; j++)
            if (s->live[j].id == p.id) {
                above = rate[j];
                break;
            }
        /* summed from the root down, as the library does */
        rate[i] = above + (cd.turns < 0 ? -cd.turns : cd.turns) / (1.0f - cd.ramp);
        if (!hair_cluster_first_child(s->ctx, s->live[i]).id && rate[i] * SEQ_SEGMENTS_PER_TURN > (float)sd.segments)
            fail(s, "the branch to leaf 0x%x winds %g turns per unit of t, more than %u segments hold at %d a turn", s->live[i].id, (double)rate[i],
                 sd.segments, SEQ_SEGMENTS_PER_TURN);
    }
}

/* After an update: every strand is owned by a live leaf and lies in that
 * leaf's range, its first vertex on the scalp at its root's (u, v), and
 * every vertex finite. */
static void check_strands(seq *s)
{
    hair_strands_view v;
    hair_model_stats st;
    uint32_t i, j;
    hair_strands_get_view(s->ctx, &v);
    hair_model_get_stats(s->ctx, &st);
    if (v.strand_count != st.owned_strands || v.strand_count > SEQ_MAX_STRANDS || v.vertices_per_strand != st.segments + 1)
        fail(s, "strand view of %u x %u vertices, stats %u owned of %u segments", v.strand_count, v.vertices_per_strand, st.owned_strands, st.segments);
    for (i = 0; i < v.strand_count && !s->failed; i++) {
        hair_strand_info si;
        hair_cluster_info ci;
        const float *x = v.positions + (size_t)i * v.vertices_per_strand * 3;
        float root[3];
        if (hair_strand_get_info(s->ctx, i, &si) != HAIR_OK || hair_cluster_get_info(s->ctx, si.owner, &ci) != HAIR_OK) {
            fail(s, "strand %u: no live owner (0x%x)", i, si.owner.id);
            return;
        }
        if (ci.first_child.id) fail(s, "strand %u is owned by 0x%x, which is not a leaf", i, si.owner.id);
        if (i < ci.first_strand || i - ci.first_strand >= ci.strand_count)
            fail(s, "strand %u lies outside its owner's range [%u, +%u)", i, ci.first_strand, ci.strand_count);
        if (hair_scalp_eval(s->ctx, si.root_uv[0], si.root_uv[1], root, NULL) != HAIR_OK || !(dist3(x, root) <= SEQ_ROOT_TOLERANCE))
            fail(s, "strand %u: its first vertex is %.3g cm off the scalp at (%g, %g)", i, dist3(x, root), (double)si.root_uv[0], (double)si.root_uv[1]);
        for (j = 0; j < 3 * v.vertices_per_strand; j++)
            if (!isfinite(x[j])) {
                fail(s, "strand %u: vertex %u is not finite", i, j / 3);
                break;
            }
        /* ownership never crosses a parting */
        if (hair_parting_count(s->ctx)) {
            hair_scalp_contour sc;
            int32_t k = HAIR_E_HANDLE;
            if (hair_cluster_get_scalp_contour(s->ctx, si.owner, &sc) != HAIR_OK ||
                (k = hair_parting_between(s->ctx, si.root_uv[0], si.root_uv[1], sc.center[0], sc.center[1])) != HAIR_E_NOT_FOUND)
                fail(s, "strand %u at (%g, %g) is owned by 0x%x across parting %d", i, (double)si.root_uv[0], (double)si.root_uv[1], si.owner.id, (int)k);
        }
    }
    s->st.updates++;
}

/* ---- the history: every state's hash, undo and redo return it ------------------------- */

enum { CALL, UNDO, REDO, RESTART };

/* Drops the d oldest states (the journal let their records go). */
static void history_drop(seq *s, uint32_t d)
{
    if (!d) return;
    memmove(s->hist, s->hist + d, sizeof s->hist[0] * (s->undo + s->redo + 1 - d));
    s->start_kept = 0;
}

/* After a call that returned r (the hash was `before`): checks the model
 * and its history against what the call may have done, and keeps hist. */
static void history_after(seq *s, int kind, hair_result r, uint64_t before)
{
    hair_undo_state us;
    uint64_t h = hair_model_hash(s->ctx);
    hair_undo_get_state(s->ctx, &us);
    if (r != HAIR_OK) {
        if (h != before) fail(s, "failed (%s) and changed the model's hash", hair_result_str(r));
        if (us.undo_steps != s->undo || us.redo_steps != s->redo)
            fail(s, "failed (%s) and changed the history (undo %u -> %u, redo %u -> %u)", hair_result_str(r), s->undo, us.undo_steps, s->redo, us.redo_steps);
        return;
    }
    if (s->edit_open) {
        /* the edit's record is open: the hash moves, the history only
         * loses its oldest states or its redo states to make room */
        if (us.undo_steps > s->undo || us.redo_steps > s->redo) fail(s, "an open edit added to the history");
        history_drop(s, s->undo - us.undo_steps);
        s->undo = us.undo_steps;
        s->redo = us.redo_steps;
        return;
    }
    switch (kind) {
    case RESTART:
        if (us.undo_steps || us.redo_steps) fail(s, "a new model kept %u undo and %u redo steps", us.undo_steps, us.redo_steps);
        s->hist[0] = h;
        s->start_kept = 1;
        break;
    case UNDO:
    case REDO:
        if (kind == UNDO ? us.undo_steps + 1 != s->undo || us.redo_steps != s->redo + 1 : us.undo_steps != s->undo + 1 || us.redo_steps + 1 != s->redo)
            fail(s, "%s went from %u/%u to %u/%u undo/redo steps", kind == UNDO ? "undo" : "redo", s->undo, s->redo, us.undo_steps, us.redo_steps);
        else if (h != s->hist[us.undo_steps])
            fail(s, "%s returned a state whose hash is not the one of %u steps up", kind == UNDO ? "undo" : "redo", us.undo_steps);
        break;
    default:
        if (h == s->hist[s->undo]) {
            /* nothing changed: no step, redo kept unless the room went */
            if (us.undo_steps > s->undo || us.redo_steps > s->redo) fail(s, "a call that changed nothing made an undo step");
            history_drop(s, s->undo - us.undo_steps);
        } else if (us.undo_steps == 0) {
            /* a change too large for the journal clears it */
            if (!us.history_lost) fail(s, "changed the model's hash but made no undo step");
            s->hist[0] = h;
            s->start_kept = 0;
        } else if (us.redo_steps || us.undo_steps > s->undo + 1) {
            fail(s, "a change left %u redo steps and %u undo steps (from %u)", us.redo_steps, us.undo_steps, s->undo);
        } else {
            uint32_t d = s->undo + 1 - us.undo_steps;
            if (d) {
                /* either the oldest step made room for this one, or the
                 * change made no step: undo tells, redo puts it back */
                uint64_t back;
                if (hair_undo(s->ctx) != HAIR_OK || (back = hair_model_hash(s->ctx), hair_redo(s->ctx) != HAIR_OK) || back != s->hist[s->undo] ||
                    hair_model_hash(s->ctx) != h)
                    fail(s, "changed the model's hash but made no undo step (the journal had room for %u of %u)", us.undo_steps, s->undo);
                history_drop(s, d);
            }
            s->hist[us.undo_steps] = h;
        }
        break;
    }
    s->undo = us.undo_steps;
    s->redo = us.redo_steps;
}

/* The checks after every call. */
static void after(seq *s, int kind, hair_result r, uint64_t before)
{
    char msg[256];
    s->st.calls++;
    if (r != HAIR_OK) s->st.failed_calls++;
    if (hair__guards_check(s->ctx, msg, sizeof msg) != HAIR_OK) fail(s, "%s", msg);
    if (s->copy && hair__guards_check(s->copy, msg, sizeof msg) != HAIR_OK) fail(s, "second context: %s", msg);
    /* a call that changes the model says why it refused (the queries on
     * a const context write nothing, the message neither) */
    if (r != HAIR_OK && !s->query && !hair_ctx_message(s->ctx)[0]) fail(s, "failed (%s) with no message", hair_result_str(r));
    s->query = 0;
    s->edit_open = hair_edit_is_open(s->ctx) || hair_brush_is_open(s->ctx) || hair_density_stroke_is_open(s->ctx); /* a record is open */
    history_after(s, kind, r, before);
    check_tree(s);
    check_bindings(s);
    check_skeleton_roots(s);
    check_curls(s);
}

/* ---- the calls ------------------------------------------------------------------------ */

static hair_result op_create(seq *s)
{
    hair_root_desc d;
    hair_cluster c = {0};
    hair_result r;
    uint32_t i;
    uint8_t shape;
    hair_root_desc_init(&d);
    d.contour.center[0] = number(s, 0, 1);
    d.contour.center[1] = number(s, 0, 1);
    d.contour.radius = number(s, 0.02f, 0.3f);
    d.length = number(s, 1, 40);
    shape = byte(s);
    if (shape & 1)
        for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) d.contour.offsets[i] = number(s, -0.02f, 0.02f);
    if (shape & 2) {
        /* on a grid of eighths, so that roots meet their mirrors (1 - u, v)
         * and the plane u = 1/2 often enough for symmetry to work on */
        d.contour.center[0] = (float)(int)(d.contour.center[0] * 8 + 0.5f) / 8;
        d.contour.center[1] = (float)(int)(d.contour.center[1] * 8 + 0.5f) / 8;
    }
    s->call = "hair_cluster_create_root";
    r = hair_cluster_create_root(s->ctx, &d, &c);
    if ((r == HAIR_OK) != (c.id != 0)) fail(s, "returned %s and handle 0x%x", hair_result_str(r), c.id);
    return r;
}

static hair_result op_subdivide(seq *s)
{
    hair_subdivide_desc d;
    hair_cluster c = cluster(s), kids[4];
    uint8_t b = byte(s);
    hair_subdivide_desc_init(&d);
    d.count = b < 240 ? 1 + b % 32 : (b == 240 ? 0 : 257);
    d.rho_scalp = number(s, 0.5f, 2.0f);
    d.rho_world = number(s, 0.5f, 1.5f);
    d.relax_iterations = byte(s) % 50;
    s->call = "hair_cluster_subdivide";
    return hair_cluster_subdivide(s->ctx, c, &d, kids, 4);
}

static hair_result op_delete(seq *s, int children_only)
{
    hair_cluster c = cluster(s);
    s->call = children_only ? "hair_cluster_delete_children" : "hair_cluster_delete";
    return children_only ? hair_cluster_delete_children(s->ctx, c) : hair_cluster_delete(s->ctx, c);
}

static hair_result op_edit_begin(seq *s)
{
    hair_edit_desc d;
    hair_cluster c = cluster(s);
    uint8_t b = byte(s);
    hair_edit_desc_init(&d);
    d.control_point = b % 20; /* past K now and then */
    d.falloff = number(s, 0, 6);
    d.whole = (b >> 5) & 1;
    d.move_root = SEQ_MOVE_ROOT_EDITS && (b & 0xC0) == 0xC0;
    d.symmetry = (b & 0xC0) == 0x80;
    if (d.symmetry) {
        /* mirrors pair one to one */
        hair_cluster m, back;
        if (hair_cluster_mirror(s->ctx, c, &m) == HAIR_OK && (hair_cluster_mirror(s->ctx, m, &back) != HAIR_OK || back.id != c.id))
            fail(s, "the mirror 0x%x of 0x%x has another mirror (0x%x)", m.id, c.id, back.id);
    }
    s->call = d.move_root ? "hair_edit_begin (move_root)" : "hair_edit_begin";
    return hair_edit_begin(s->ctx, c, &d);
}

static hair_result op_edit_step(seq *s, int which)
{
    switch (which) {
    case 0: {
        float x = number(s, -4, 4), y = number(s, -4, 4), z = number(s, -4, 4);
        s->call = "hair_edit_move";
        return hair_edit_move(s->ctx, x, y, z);
    }
    case 1: {
        float n = number(s, 0.5f, 2), b = number(s, 0.5f, 2), r = number(s, 0.5f, 2);
        s->call = "hair_edit_scale";
        return hair_edit_scale(s->ctx, n, b, r);
    }
    default: {
        float a = number(s, -6.3f, 6.3f);
        s->call = "hair_edit_twist";
        return hair_edit_twist(s->ctx, a);
    }
    }
}

/* 1 when two curls are the same to the bit. */
static int same_curl(const hair_curl_desc *a, const hair_curl_desc *b)
{
    return !memcmp(&a->turns, &b->turns, sizeof a->turns) && !memcmp(&a->phase, &b->phase, sizeof a->phase) &&
           !memcmp(&a->ramp, &b->ramp, sizeof a->ramp) && !memcmp(&a->radius, &b->radius, sizeof a->radius);
}

/* hair_cluster_curl, then hair_cluster_get_curl: a curl set reads back as
 * set (one that winds nothing as no curl, every field 0), a refused one
 * leaves the curl that was; a stale handle or a NULL output is refused by
 * the query too. */
static hair_result curl_and_read_back(seq *s, hair_cluster c, const hair_curl_desc *d)
{
    hair_curl_desc was, now, want;
    const int live = hair_cluster_get_curl(s->ctx, c, &was) == HAIR_OK;
    hair_result r = hair_cluster_curl(s->ctx, c, d);
    if (live != hair_cluster_valid(s->ctx, c)) fail(s, "hair_cluster_get_curl and hair_cluster_valid disagree on 0x%x", c.id);
    if (hair_cluster_get_curl(s->ctx, c, NULL) != HAIR_E_ARGUMENT) fail(s, "hair_cluster_get_curl took a NULL output");
    if (hair_cluster_get_curl(NULL, c, &now) != HAIR_E_HANDLE) fail(s, "hair_cluster_get_curl took a NULL context");
    if (!live) {
        if (hair_cluster_get_curl(s->ctx, c, &now) != HAIR_E_HANDLE) fail(s, "hair_cluster_get_curl read a curl of stale 0x%x", c.id);
        return r;
    }
    if (hair_cluster_get_curl(s->ctx, c, &now) != HAIR_OK) {
        fail(s, "the curl of live 0x%x cannot be read", c.id);
        return r;
    }
    want = was;
    if (r == HAIR_OK) {
        want = *d;
        if (d->turns == 0 && d->radius == 0) want.phase = want.ramp = 0; /* no curl */
    }
    if (!same_curl(&now, &want))
        fail(s, "%s, and 0x%x reads back turns %g phase %g ramp %g radius %g (expected %g %g %g %g)", r == HAIR_OK ? "curled" : "refused", c.id,
             (double)now.turns, (double)now.phase, (double)now.ramp, (double)now.radius, (double)want.turns, (double)want.phase, (double)want.ramp,
             (double)want.radius);
    return r;
}

static hair_result op_curl(seq *s)
{
    hair_curl_desc d;
    hair_cluster c = cluster(s);
    hair_curl_desc_init(&d);
    d.turns = number(s, -3, 3); /* 12 segments hold 3 turns a branch */
    d.phase = number(s, -3.2f, 3.2f);
    d.ramp = number(s, 0, 0.9f);
    d.radius = byte(s) & 1 ? number(s, 0, 1) : 0;
    s->call = "hair_cluster_curl";
    return curl_and_read_back(s, c, &d);
}

/* A source or binder and 1..3 others (0 now and then: an empty list). */
static uint32_t cluster_list(seq *s, hair_cluster *out)
{
    uint32_t n = byte(s) % 4, i;
    for (i = 0; i < n; i++) out[i] = cluster(s);
    return n;
}

static hair_result op_paste(seq *s)
{
    hair_cluster src = cluster(s), t[3];
    uint32_t n = cluster_list(s, t);
    s->call = "hair_cluster_paste";
    return hair_cluster_paste(s->ctx, src, n ? t : NULL, n);
}

static hair_result op_bind(seq *s)
{
    hair_cluster b = cluster(s), c[3];
    uint32_t n = cluster_list(s, c);
    s->call = "hair_cluster_bind_temporary";
    return hair_cluster_bind_temporary(s->ctx, b, c, n);
}

static hair_result op_release(seq *s)
{
    hair_cluster b = cluster(s);
    s->call = "hair_cluster_release_temporary";
    return hair_cluster_release_temporary(s->ctx, b);
}

static hair_result op_color(seq *s)
{
    hair_cluster c = cluster(s);
    float rgb[3];
    int none = byte(s) % 4 == 0;
    rgb[0] = number(s, 0, 1);
    rgb[1] = number(s, 0, 1);
    rgb[2] = number(s, 0, 1);
    s->call = "hair_cluster_set_color";
    return hair_cluster_set_color(s->ctx, c, none ? NULL : rgb);
}

static hair_result op_name(seq *s)
{
    hair_cluster c = cluster(s);
    char name[40];
    uint32_t n = byte(s) % 36, i; /* past HAIR_MAX_NAME now and then */
    hair_result r;
    for (i = 0; i < n; i++) {
        uint8_t b = byte(s);
        name[i] = (char)(b ? b : 'a'); /* control characters are refused */
    }
    name[n] = '\0';
    s->call = "hair_cluster_set_name";
    r = hair_cluster_set_name(s->ctx, c, byte(s) % 8 ? name : NULL);
    if (r == HAIR_OK) {
        char back[40];
        int32_t len = hair_cluster_get_name(s->ctx, c, back, sizeof back);
        if (len < 0 || len > HAIR_MAX_NAME) fail(s, "set a name that reads back with length %d", (int)len);
    }
    return r;
}

static hair_result op_set_gc(seq *s)
{
    hair_cluster c = cluster(s);
    hair_gc g;
    uint32_t k;
    if (hair_cluster_get_gc(s->ctx, c, &g) != HAIR_OK) hair_gc_init(&g);
    /* the skeleton above the root, or one bad value */
    k = 1 + byte(s) % (g.control_points > 1 ? g.control_points - 1 : 1);
    g.points[k][byte(s) % 3] += number(s, -2, 2);
    g.radius[k] *= number(s, 0.5f, 1.5f);
    g.twist[k] += number(s, -1, 1);
    s->call = "hair_cluster_set_gc";
    return hair_cluster_set_gc(s->ctx, c, &g);
}

/* Picks must name live clusters that pass the depth filter. */
static void check_picked(seq *s, const hair_cluster *out, uint32_t cap, uint32_t count, uint32_t depth_limit)
{
    uint32_t i;
    for (i = 0; i < count && i < cap; i++)
        if (!hair_cluster_visible(s->ctx, out[i], depth_limit)) fail(s, "picked 0x%x, which is not live at depth < %u", out[i].id, depth_limit);
}

static hair_result op_select(seq *s)
{
    hair_cluster out[8];
    uint32_t count = 0, depth = byte(s) % 4, kind = byte(s) % 4, cap = byte(s) % 9;
    hair_result r;
    s->query = 1;
    switch (kind) {
    case 0: {
        hair_pick pick;
        float o[3], d[3];
        o[0] = number(s, -30, 30), o[1] = number(s, -30, 30), o[2] = number(s, -30, 30);
        d[0] = number(s, -1, 1), d[1] = number(s, -1, 1), d[2] = number(s, -1, 1);
        s->call = "hair_select_ray";
        r = hair_select_ray(s->ctx, o, d, number(s, 0, 10), depth, &pick);
        if (r == HAIR_OK) check_picked(s, &pick.cluster, 1, 1, depth);
        return r == HAIR_E_NOT_FOUND ? HAIR_OK : r;
    }
    case 1: {
        float c[3];
        c[0] = number(s, -15, 15), c[1] = number(s, -15, 15), c[2] = number(s, -15, 15);
        s->call = "hair_select_sphere";
        r = hair_select_sphere(s->ctx, c, number(s, 0, 20), depth, cap ? out : NULL, cap, &count);
        break;
    }
    case 2: {
        float u0 = number(s, 0, 1), v0 = number(s, 0, 1), u1 = number(s, 0, 1), v1 = number(s, 0, 1);
        s->call = "hair_select_rect";
        r = hair_select_rect(s->ctx, u0, v0, u1, v1, depth, cap ? out : NULL, cap, &count);
        break;
    }
    default: {
        float uv[12];
        uint32_t n = 2 + byte(s) % 5, i;
        for (i = 0; i < 2 * n; i++) uv[i] = number(s, 0, 1);
        s->call = "hair_select_lasso";
        r = hair_select_lasso(s->ctx, uv, n, depth, cap ? out : NULL, cap, &count);
        break;
    }
    }
    if (r == HAIR_OK) check_picked(s, out, cap, count, depth);
    return r;
}

/* The second context, made on first use with the model's desc (NULL when
 * it cannot be). */
static hair_ctx *second_ctx(seq *s)
{
    hair_ctx_desc d;
    if (s->copy) return s->copy;
    if (!(s->copy_mem = malloc(s->bytes))) return NULL;
    hair_ctx_get_desc(s->ctx, &d);
    if (hair_ctx_init(&d, s->copy_mem, s->bytes, &s->copy) != HAIR_OK) fail(s, "the second context did not start");
    return s->copy;
}

/* The model's bytes as a file (malloc'd, NULL when it did not save). */
static unsigned char *saved_model(seq *s, size_t *n)
{
    size_t w = 0;
    char msg[256];
    unsigned char *buf;
    hair_result r;
    *n = hair_model_save_size(s->ctx);
    if (!(buf = (unsigned char *)malloc(*n ? *n : 1))) return NULL;
    if ((r = hair_model_save(s->ctx, buf, *n, &w, msg, sizeof msg)) != HAIR_OK || w != *n) {
        if (r == HAIR_OK) fail(s, "wrote %u of %u bytes", (unsigned)w, (unsigned)*n);
        else fail(s, "a model did not save: %s", msg);
        free(buf);
        return NULL;
    }
    return buf;
}

/* The strands just updated are those a whole regeneration makes: the
 * model loaded into the second context (which regenerates every strand)
 * and updated there gives the same buffer to the bit, however few leaves
 * the updates since regenerated (owner.c keeps the others' strands). */
static void check_full_regeneration(seq *s)
{
    hair_strands_view a, b;
    hair_ctx *copy = second_ctx(s);
    unsigned char *buf;
    size_t n;
    hair_result r;
    if (!copy || !(buf = saved_model(s, &n))) return;
    r = hair_model_load(copy, buf, n);
    free(buf);
    if (r != HAIR_OK || (r = hair_update(copy)) != HAIR_OK) {
        fail(s, "the model did not load and update in the second context (%s: %s)", hair_result_str(r), hair_ctx_message(copy));
        return;
    }
    hair_strands_get_view(s->ctx, &a);
    hair_strands_get_view(copy, &b);
    if (a.strand_count != b.strand_count || a.vertices_per_strand != b.vertices_per_strand) {
        fail(s, "%u strands of %u vertices, a whole regeneration makes %u of %u", a.strand_count, a.vertices_per_strand, b.strand_count,
             b.vertices_per_strand);
        return;
    }
    for (n = 0; n < (size_t)a.strand_count * a.vertices_per_strand * 3; n++)
        if (memcmp(&a.positions[n], &b.positions[n], sizeof a.positions[n])) {
            hair_strand_info si;
            hair_strand_get_info(s->ctx, (uint32_t)(n / (3 * a.vertices_per_strand)), &si);
            fail(s, "strand %u (owner 0x%x) vertex %u: %g, a whole regeneration makes %g", (unsigned)(n / (3 * a.vertices_per_strand)),
                 si.owner.id, (unsigned)(n / 3 % a.vertices_per_strand), (double)a.positions[n], (double)b.positions[n]);
            return;
        }
}

static hair_result op_update(seq *s)
{
    hair_result r;
    uint32_t n, cut;
    const uint8_t how = byte(s);
    if (how & 1) {
        s->call = "hair_update";
        r = hair_update(s->ctx);
    } else {
        /* as a job system runs it: prepare, uneven ranges, finish */
        s->call = "hair_update_prepare";
        if ((r = hair_update_prepare(s->ctx, &n)) != HAIR_OK) return r;
        cut = n ? byte(s) % (n + 1) : 0;
        s->call = "hair_update_range";
        if ((r = hair_update_range(s->ctx, cut, n - cut)) != HAIR_OK) return r;
        if ((r = hair_update_range(s->ctx, 0, cut)) != HAIR_OK) return r;
        if (hair_update_range(s->ctx, n, 1) == HAIR_OK) fail(s, "a range past the strands was accepted");
        s->call = "hair_update_finish";
        r = hair_update_finish(s->ctx);
    }
    if (r == HAIR_OK) check_strands(s);
    if (r == HAIR_OK) check_full_regeneration(s);
    return r;
}

static hair_result op_strands(seq *s)
{
    hair_strand_desc d;
    uint8_t b = byte(s);
    hair_strands_get_desc(s->ctx, &d);
    if (b & 1) d.count = (uint32_t)byte(s) * 2 + (b & 2 ? 100 : 0); /* past 500 now and then */
    if (b & 4) d.segments = byte(s) % 14;                           /* 0 and 13 are refused */
    if (b & 8) d.tip_variation = number(s, 0, 1);
    if (b & 16) d.sampling = (int32_t)(byte(s) % 3);
    s->call = "hair_strands_configure";
    return hair_strands_configure(s->ctx, &d);
}

/* Save, and load the bytes into the second context (the same hash), into
 * the model itself (a new history), or flipped into the model (refused,
 * nothing changes). Returns the kind of call for the history. */
static hair_result op_save_load(seq *s, int *kind)
{
    const uint64_t saved = hair_model_hash(s->ctx);
    size_t n;
    unsigned char *buf;
    uint8_t how = byte(s) % 4;
    hair_result r;
    s->call = "hair_model_save";
    if (!(buf = saved_model(s, &n))) return HAIR_OK;
    if (how == 0 || how == 1) {
        if (!second_ctx(s)) {
            free(buf);
            return HAIR_OK;
        }
        s->call = "hair_model_load (into a second context)";
        if (s->copy && ((r = hair_model_load(s->copy, buf, n)) != HAIR_OK || hair_model_hash(s->copy) != hair_model_hash(s->ctx)))
            fail(s, "the saved model loads back as another (%s: %s)", hair_result_str(r), hair_ctx_message(s->copy));
        r = HAIR_OK;
    } else if (how == 2) {
        s->call = "hair_model_load";
        r = hair_model_load(s->ctx, buf, n);
        if (r == HAIR_OK) *kind = RESTART;
        if (r == HAIR_OK && hair_model_hash(s->ctx) != saved) fail(s, "the saved model loads back as another");
    } else {
        size_t at = byte(s) % n;
        uint8_t bit = (uint8_t)(1u << (byte(s) % 8));
        buf[at] ^= bit;
        s->call = "hair_model_load (one bit flipped)";
        r = hair_model_load(s->ctx, buf, n);
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
        /* the fuzzing build skips checksums to reach the fields behind
         * them: a file that loads is one no one saved. Its tree and
         * bindings must hold and its strands come out right; its skeletons
         * may stand anywhere (the format does not tie control point 0 to
         * the scalp). Then the saved file comes back. */
        if (r == HAIR_OK) {
            check_tree(s);
            check_bindings(s);
            if (hair_update(s->ctx) == HAIR_OK) check_strands(s);
            buf[at] ^= bit;
            s->call = "hair_model_load (the saved file after a flipped one)";
            if ((r = hair_model_load(s->ctx, buf, n)) != HAIR_OK || hair_model_hash(s->ctx) != saved)
                fail(s, "the saved file did not load back over the flipped one (%s)", hair_result_str(r));
            *kind = RESTART;
        }
#else
        if (r == HAIR_OK) fail(s, "a file with a flipped bit loaded");
#endif
    }
    free(buf);
    return r;
}

/* An index into a list of `count`: one of them, now and then one past. */
static uint32_t list_index(seq *s, uint32_t count)
{
    uint8_t b = byte(s);
    return b >= 240 || !count ? count : b % count;
}

/* Scalp space: the density map (strokes, the whole map) and partings, with
 * their queries. One byte picks the call; while a stroke is open, mostly
 * its next dab. */
static hair_result op_scalp_space(seq *s)
{
    uint8_t which = byte(s) % 10;
    if (hair_density_stroke_is_open(s->ctx) && which >= 4 && which < 9) which = 1;
    switch (which) {
    case 0: {
        hair_density_stroke_desc d;
        hair_density_stroke_desc_init(&d);
        d.radius = number(s, 0.01f, 0.4f);
        d.value = number(s, 0, 1);
        d.strength = number(s, 0, 1);
        d.falloff = (int32_t)(byte(s) % (HAIR_FALLOFF_COUNT + 1)); /* one past now and then */
        s->call = "hair_density_stroke_begin";
        return hair_density_stroke_begin(s->ctx, &d);
    }
    case 1: {
        float u = number(s, -0.2f, 1.2f), v = number(s, -0.2f, 1.2f), p = number(s, 0, 1);
        s->call = "hair_density_stroke_step";
        return hair_density_stroke_step(s->ctx, u, v, p);
    }
    case 2: s->call = "hair_density_stroke_end"; return hair_density_stroke_end(s->ctx);
    case 3: s->call = "hair_density_stroke_cancel"; return hair_density_stroke_cancel(s->ctx);
    case 4: {
        /* the whole map: rows of one byte's value each, one of them maybe bad */
        float *m = (float *)malloc(sizeof(float) * HAIR_DENSITY_MAP_CELLS);
        uint32_t i, row_bytes = 1 + byte(s) % 8;
        hair_result r;
        if (!m) return HAIR_OK;
        for (i = 0; i < HAIR_DENSITY_MAP_SIZE; i++) {
            float v = i < row_bytes ? number(s, 0, 1) : 1.0f;
            uint32_t k;
            for (k = 0; k < HAIR_DENSITY_MAP_SIZE; k++) m[i * HAIR_DENSITY_MAP_SIZE + k] = v;
        }
        s->call = "hair_density_set";
        r = hair_density_set(s->ctx, m, byte(s) % 16 ? HAIR_DENSITY_MAP_CELLS : HAIR_DENSITY_MAP_CELLS - 1);
        free(m);
        return r;
    }
    case 5: s->call = "hair_density_clear"; return hair_density_clear(s->ctx);
    case 6:
    case 7: {
        float uv[2 * (HAIR_MAX_PARTING_POINTS + 1)];
        uint32_t n = byte(s), i, count = hair_parting_count(s->ctx);
        n = n < 250 ? 2 + n % 6 : (n == 250 ? 1 : HAIR_MAX_PARTING_POINTS + 1);
        for (i = 0; i < 2 * n; i++) uv[i] = i < 12 ? number(s, 0, 1) : 0.5f;
        if (which == 6) {
            uint32_t index = 99;
            hair_result r;
            s->call = "hair_parting_add";
            r = hair_parting_add(s->ctx, uv, n, &index);
            if (r == HAIR_OK && index + 1 != hair_parting_count(s->ctx)) fail(s, "added parting %u of %u", index, hair_parting_count(s->ctx));
            return r;
        }
        s->call = "hair_parting_set";
        return hair_parting_set(s->ctx, list_index(s, count), uv, n);
    }
    case 8: {
        uint32_t count = hair_parting_count(s->ctx);
        s->call = "hair_parting_remove";
        return hair_parting_remove(s->ctx, list_index(s, count));
    }
    default: {
        /* the queries on a const context */
        float u0 = number(s, 0, 1), v0 = number(s, 0, 1), u1 = number(s, 0, 1), v1 = number(s, 0, 1), d = -1;
        int32_t k;
        s->query = 1;
        s->call = "hair_parting_between";
        k = hair_parting_between(s->ctx, u0, v0, u1, v1);
        if (k != HAIR_E_NOT_FOUND && k != HAIR_E_ARGUMENT && (k < 0 || (uint32_t)k >= hair_parting_count(s->ctx)))
            fail(s, "named parting %d of %u", (int)k, hair_parting_count(s->ctx));
        s->call = "hair_density_eval";
        if (hair_density_eval(s->ctx, u0, v0, &d) == HAIR_OK && !(d >= 0 && d <= 1)) fail(s, "a density of %g", (double)d);
        return HAIR_OK;
    }
    }
}

/* A brush stroke's calls (brush.c): begin with any tool (0 and 8 are
 * none), a depth 0..3 or the leaves, a strength that is now and then
 * negative where the tool has no inverse; samples at a point of a live
 * cluster's skeleton, as a ray toward it from 40 cm now and then, with a
 * radius in pixels of a camera now and then; with move_root half the
 * time (the comb's roots slide over the scalp); end or cancel. A stroke is
 * mostly made whole by one op (begin, samples, end); now and then it is
 * left open for the ops that follow (samples, updates, saves, and the
 * calls it refuses) until an end op. */
static hair_result brush_sample(seq *s);

static hair_result op_brush_begin(seq *s)
{
    hair_brush_desc d;
    hair_result r;
    uint8_t b = byte(s), c = byte(s), n;
    hair_brush_desc_init(&d);
    d.tool = b % 9;
    d.depth = c < 200 ? c % 4u : HAIR_BRUSH_LEAVES;
    d.cut_line = (b >> 4) & 1;
    d.move_root = (b >> 5) & 1;
    d.symmetry = (b >> 6) & 1;
    d.strength = number(s, -1, 1);
    d.falloff = byte(s) % 6;
    d.root_stiffness = number(s, 0, 1);
    d.frizz.amplitude = number(s, 0, 3);
    s->call = "hair_brush_begin";
    r = hair_brush_begin(s->ctx, &d);
    if (r != HAIR_OK) return r;
    for (n = c % 5; n; n--) {
        /* a refused sample must leave the model as it was (the check after
         * every call sees only the op as a whole) */
        const uint64_t before = hair_model_hash(s->ctx);
        if (brush_sample(s) != HAIR_OK && hair_model_hash(s->ctx) != before) fail(s, "a refused sample changed the model's hash");
    }
    if (b >= 240) return HAIR_OK; /* left open */
    s->call = "hair_brush_end";
    return hair_brush_end(s->ctx);
}

static hair_result brush_sample(seq *s)
{
    hair_brush_sample p;
    hair_brush_state st;
    hair_camera cam;
    hair_result r;
    hair_cluster c = cluster(s);
    uint8_t b = byte(s);
    float at[3] = {0, 0, 0}, t = number(s, 0, 1);
    int i;
    hair_brush_sample_init(&p);
    if (hair_cluster_eval(s->ctx, c, 0, 0, t, at) != HAIR_OK) at[0] = at[1] = at[2] = 0;
    for (i = 0; i < 3; i++) {
        p.point[i] = at[i];
        p.drag[i] = number(s, -3, 3);
    }
    p.radius = number(s, 0.2f, 6);
    p.pressure = number(s, 0, 1);
    if (b & 1) {
        /* from 40 cm off along a direction the byte picks, toward the point */
        const float dir[3] = {(float)((b >> 1) & 1) - 0.5f, (float)((b >> 2) & 1) - 0.5f, 0.7f};
        p.flags = HAIR_BRUSH_RAY;
        for (i = 0; i < 3; i++) {
            p.point[i] = at[i] + 40 * dir[i];
            p.dir[i] = -dir[i];
        }
    }
    if (b & 8) {
        hair_camera_init(&cam);
        memcpy(cam.target, at, sizeof at);
        p.camera = &cam;
        p.viewport_height = b & 16 ? 480 : 0; /* 0: refused */
        p.radius *= 10;
    }
    s->call = "hair_brush_step";
    r = hair_brush_step(s->ctx, &p);
    hair_brush_get_state(s->ctx, &st);
    if (r == HAIR_OK && st.clusters) s->st.brushed++;
    /* the unmirrored list: bounded by what the stroke brushed, as counted */
    if (st.open && (hair_brush_unmirrored(s->ctx, NULL, 0) != st.unmirrored || st.unmirrored > st.stroke_clusters))
        fail(s, "%u clusters listed unmirrored, the state says %u of %u brushed", hair_brush_unmirrored(s->ctx, NULL, 0), st.unmirrored,
             st.stroke_clusters);
    return r;
}

static hair_result op_brush_end(seq *s)
{
    if (byte(s) & 1) {
        s->call = "hair_brush_cancel";
        return hair_brush_cancel(s->ctx);
    }
    s->call = "hair_brush_end";
    return hair_brush_end(s->ctx);
}

/* A cluster's own frizz (frizz.c), or none (NULL) now and then. */
static hair_result op_frizz(seq *s)
{
    hair_frizz f;
    hair_cluster c = cluster(s);
    uint8_t b = byte(s);
    hair_frizz_init(&f);
    f.amplitude = number(s, 0, 2);
    f.frequency = number(s, 0.5f, 20);
    f.ramp = number(s, 0, 0.9f);
    f.seed = b;
    s->call = "hair_cluster_set_frizz";
    return hair_cluster_set_frizz(s->ctx, c, b < 32 ? NULL : &f);
}

/* A cluster's scalp contour moved, scaled and turned
 * (hair_cluster_edit_contour) or replaced by a drawn outline
 * (hair_cluster_set_scalp_contour), now and then with a NULL or
 * uninitialised argument, values off the scalp, outlines that cross their
 * centre, NaN and infinities. A change that is taken reads back: the centre
 * where it was sent, an outline as drawn. (The root-on-scalp and owner
 * checks after it are the common ones.) */
static hair_result op_scalp_contour_edit(seq *s)
{
    hair_cluster c = cluster(s);
    const uint8_t b = byte(s);
    const int broken = (b & 0x1C) == 0x1C; /* NULL or struct_size 0 */
    hair_scalp_contour was, now;
    const int live = hair_cluster_get_scalp_contour(s->ctx, c, &was) == HAIR_OK;
    hair_result r;
    uint32_t i;
    if (!(b & 1)) {
        hair_contour_edit e;
        hair_contour_edit_init(&e);
        e.translate[0] = number(s, -0.3f, 0.3f);
        e.translate[1] = number(s, -0.3f, 0.3f);
        e.scale = number(s, 0.5f, 2.0f);
        e.rotate = number(s, -3.2f, 3.2f);
        if (broken && (b & 0x20)) e.struct_size = 0;
        s->call = "hair_cluster_edit_contour";
        r = hair_cluster_edit_contour(s->ctx, c, broken && !(b & 0x20) ? NULL : &e);
        if (r == HAIR_OK && live && hair_cluster_get_scalp_contour(s->ctx, c, &now) == HAIR_OK &&
            (fabsf(now.center[0] - (was.center[0] + e.translate[0])) > 1e-6f || fabsf(now.center[1] - (was.center[1] + e.translate[1])) > 1e-6f))
            fail(s, "moved 0x%x's contour by (%g, %g) from (%g, %g) to (%g, %g)", c.id, (double)e.translate[0], (double)e.translate[1],
                 (double)was.center[0], (double)was.center[1], (double)now.center[0], (double)now.center[1]);
    } else {
        hair_scalp_contour d;
        hair_scalp_contour_init(&d);
        d.center[0] = number(s, 0, 1);
        d.center[1] = number(s, 0, 1);
        d.radius = number(s, 0.02f, 0.4f);
        if (b & 2)
            for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) d.offsets[i] = d.radius * number(s, -0.6f, 0.6f);
        if (broken && (b & 0x20)) d.struct_size = 0;
        s->call = "hair_cluster_set_scalp_contour";
        r = hair_cluster_set_scalp_contour(s->ctx, c, broken && !(b & 0x20) ? NULL : &d);
        if (r == HAIR_OK && hair_cluster_get_scalp_contour(s->ctx, c, &now) == HAIR_OK &&
            (memcmp(now.center, d.center, sizeof d.center) || memcmp(&now.radius, &d.radius, sizeof d.radius) ||
             memcmp(now.offsets, d.offsets, sizeof d.offsets)))
            fail(s, "0x%x's outline reads back otherwise than it was drawn (centre (%g, %g), radius %g; drawn (%g, %g), %g)", c.id,
                 (double)now.center[0], (double)now.center[1], (double)now.radius, (double)d.center[0], (double)d.center[1], (double)d.radius);
    }
    if (r == HAIR_OK && !live) fail(s, "edited the contour of 0x%x, which is not live", c.id);
    return r;
}

/* One byte picks one of these; some calls appear more than once to make
 * them likelier. */
enum {
    OP_CREATE, OP_SUBDIVIDE, OP_DELETE, OP_DELETE_CHILDREN, OP_EDIT_BEGIN, OP_MOVE, OP_SCALE, OP_TWIST, OP_EDIT_END, OP_EDIT_CANCEL,
    OP_CURL, OP_PASTE, OP_BIND, OP_RELEASE, OP_COLOR, OP_NAME, OP_SELECT, OP_UPDATE, OP_SAVE_LOAD, OP_UNDO, OP_REDO, OP_STRANDS,
    OP_SET_GC, OP_SCALP_CONTOUR, OP_SCALP_SPACE, OP_BRUSH_BEGIN, OP_BRUSH_STEP, OP_BRUSH_END, OP_FRIZZ
};
/* The scalp-space, brush and frizz calls took the places of repeated calls
 * none of the seed corpus picks (31; 24, 25, 27, 30), so its inputs keep
 * their meaning. */
static const uint8_t ops[32] = {OP_CREATE, OP_SUBDIVIDE, OP_DELETE, OP_DELETE_CHILDREN, OP_EDIT_BEGIN, OP_MOVE, OP_SCALE, OP_TWIST,
                                OP_EDIT_END, OP_EDIT_CANCEL, OP_CURL, OP_PASTE, OP_BIND, OP_RELEASE, OP_COLOR, OP_NAME,
                                OP_SELECT, OP_UPDATE, OP_SAVE_LOAD, OP_UNDO, OP_REDO, OP_STRANDS, OP_SET_GC, OP_SCALP_CONTOUR,
                                OP_FRIZZ, OP_BRUSH_BEGIN, OP_EDIT_BEGIN, OP_BRUSH_STEP, OP_EDIT_END, OP_UNDO, OP_BRUSH_END, OP_SCALP_SPACE};

static void one_call(seq *s)
{
    uint64_t before = hair_model_hash(s->ctx);
    int kind = CALL;
    hair_result r;
    switch (ops[byte(s) % 32]) {
    case OP_CREATE: r = op_create(s); break;
    case OP_SUBDIVIDE: r = op_subdivide(s); break;
    case OP_DELETE: r = op_delete(s, 0); break;
    case OP_DELETE_CHILDREN: r = op_delete(s, 1); break;
    case OP_EDIT_BEGIN: r = op_edit_begin(s); break;
    case OP_MOVE: r = op_edit_step(s, 0); break;
    case OP_SCALE: r = op_edit_step(s, 1); break;
    case OP_TWIST: r = op_edit_step(s, 2); break;
    case OP_EDIT_END: s->call = "hair_edit_end"; r = hair_edit_end(s->ctx); break;
    case OP_EDIT_CANCEL: s->call = "hair_edit_cancel"; r = hair_edit_cancel(s->ctx); break;
    case OP_CURL: r = op_curl(s); break;
    case OP_PASTE: r = op_paste(s); break;
    case OP_BIND: r = op_bind(s); break;
    case OP_RELEASE: r = op_release(s); break;
    case OP_COLOR: r = op_color(s); break;
    case OP_NAME: r = op_name(s); break;
    case OP_SELECT: r = op_select(s); break;
    case OP_UPDATE: r = op_update(s); break;
    case OP_SAVE_LOAD: r = op_save_load(s, &kind); break;
    case OP_UNDO: s->call = "hair_undo"; kind = UNDO; r = hair_undo(s->ctx); break;
    case OP_REDO: s->call = "hair_redo"; kind = REDO; r = hair_redo(s->ctx); break;
    case OP_STRANDS: r = op_strands(s); break;
    case OP_SET_GC: r = op_set_gc(s); break;
    case OP_SCALP_SPACE: r = op_scalp_space(s); break;
    case OP_BRUSH_BEGIN: r = op_brush_begin(s); break;
    case OP_BRUSH_STEP: r = brush_sample(s); break;
    case OP_BRUSH_END: r = op_brush_end(s); break;
    case OP_FRIZZ: r = op_frizz(s); break;
    default: r = op_scalp_contour_edit(s); break;
    }
    after(s, kind, r, before);
}

/* ---- a run ---------------------------------------------------------------------------- */

static int start(seq *s, const uint8_t *data, size_t size)
{
    hair_ctx_desc d;
    uint8_t k;
    memset(s, 0, sizeof *s);
    s->p = data;
    s->n = size;
    /* the first byte: the control points of every skeleton (8 mostly) */
    k = byte(s);
    hair_ctx_desc_init(&d);
    d.max_clusters = SEQ_MAX_CLUSTERS;
    d.max_strands = SEQ_MAX_STRANDS;
    d.max_segments = SEQ_MAX_SEGMENTS;
    d.control_points = k < 160 ? 8 : 4 + k % 13;
    /* mostly a small journal; now and then a tiny one (most changes
     * overflow it) or none at all */
    d.undo_bytes = k % 8 == 7 ? HAIR_UNDO_DISABLED : (k % 8 == 6 ? 4096u : SEQ_UNDO_BYTES);
    d.seed = 1 + k;
    s->bytes = hair_ctx_size(&d);
    s->mem = malloc(s->bytes);
    if (!s->mem || hair_ctx_init(&d, s->mem, s->bytes, &s->ctx) != HAIR_OK) return 0;
    s->hist[0] = hair_model_hash(s->ctx);
    s->start_kept = 1;
    return 1;
}

/* The end: the open edit ended, every step undone back to the oldest the
 * journal holds (checked state by state), redone again, and the strands
 * of the last state updated and checked, against a whole regeneration
 * too. */
static void finish(seq *s)
{
    uint32_t steps;
    if (s->failed) return;
    if (hair_edit_is_open(s->ctx)) {
        uint64_t before = hair_model_hash(s->ctx);
        s->call = "hair_edit_end (at the end)";
        after(s, CALL, hair_edit_end(s->ctx), before);
    }
    if (hair_density_stroke_is_open(s->ctx)) {
        uint64_t before = hair_model_hash(s->ctx);
        s->call = "hair_density_stroke_end (at the end)";
        after(s, CALL, hair_density_stroke_end(s->ctx), before);
    }
    if (hair_brush_is_open(s->ctx)) {
        uint64_t before = hair_model_hash(s->ctx);
        s->call = "hair_brush_end (at the end)";
        after(s, CALL, hair_brush_end(s->ctx), before);
    }
    for (steps = s->undo; steps && !s->failed; steps--) {
        uint64_t before = hair_model_hash(s->ctx);
        s->call = "hair_undo (at the end)";
        after(s, UNDO, hair_undo(s->ctx), before);
        s->st.undone++;
    }
    if (!s->failed && hair_model_hash(s->ctx) != s->hist[0]) fail(s, "undoing everything did not return the first state's hash");
    s->st.exact_end = !s->failed && s->start_kept;
    while (s->redo && !s->failed) {
        uint64_t before = hair_model_hash(s->ctx);
        s->call = "hair_redo (at the end)";
        after(s, REDO, hair_redo(s->ctx), before);
    }
    if (!s->failed) {
        uint64_t before = hair_model_hash(s->ctx);
        s->call = "hair_update (at the end)";
        {
            hair_result r = hair_update(s->ctx);
            if (r == HAIR_OK) check_strands(s);
            /* every undo and redo above marked what it changed: the
             * strands are those of the state, not of the last update */
            if (r == HAIR_OK && !s->failed) check_full_regeneration(s);
            after(s, CALL, r, before);
        }
    }
}

int api_sequence_run(const uint8_t *data, size_t size, api_sequence_stats *stats, char *why, size_t why_cap)
{
    seq s;
    if (why && why_cap) why[0] = '\0';
    if (!start(&s, data, size)) {
        free(s.mem);
        if (why && why_cap) snprintf(why, why_cap, "the context did not start");
        return 1;
    }
    s.why = why;
    s.why_cap = why_cap;
    while (s.at < s.n && !s.failed) one_call(&s);
    finish(&s);
    if (stats) *stats = s.st;
    free(s.mem);
    free(s.copy_mem);
    return s.failed;
}
