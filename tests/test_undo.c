/* Undo and redo: byte-exact over long random sequences of every kind of
 * change (brush strokes and frizz among them); the journal's bounds. */
#include "test.h"

static uint32_t lcg(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

/* A random live cluster, or id 0. */
static hair_cluster random_cluster(hair_ctx *ctx, uint32_t *seed)
{
    hair_cluster stack[512], all[512], k;
    uint32_t top = 0, n = 0;
    for (k = hair_cluster_first_root(ctx); k.id; k = hair_cluster_next_sibling(ctx, k)) stack[top++] = k;
    while (top && n < 512) {
        hair_cluster s = stack[--top];
        all[n++] = s;
        for (k = hair_cluster_first_child(ctx, s); k.id; k = hair_cluster_next_sibling(ctx, k))
            if (top < 512) stack[top++] = k;
    }
    if (!n) {
        hair_cluster none = {0};
        return none;
    }
    return all[lcg(seed) % n];
}

static float frand(uint32_t *seed, float lo, float hi)
{
    return lo + (hi - lo) * (float)(lcg(seed) % 100000) / 100000.0f;
}

/* One random change; returns 1 if it was applied. */
static int random_change(hair_ctx *ctx, uint32_t *seed)
{
    hair_cluster c = random_cluster(ctx, seed), o = random_cluster(ctx, seed);
    uint32_t op = lcg(seed) % 18;
    hair_result r = HAIR_E_ARGUMENT;
    if (!c.id) op = 8;
    switch (op) {
    case 0: {
        hair_subdivide_desc sd;
        hair_subdivide_desc_init(&sd);
        sd.count = 2 + lcg(seed) % 4;
        r = hair_cluster_subdivide(ctx, c, &sd, NULL, 0);
        break;
    }
    case 1: r = hair_cluster_first_child(ctx, c).id ? hair_cluster_delete_children(ctx, c) : HAIR_E_ARGUMENT; break;
    case 2: r = hair_cluster_next_sibling(ctx, hair_cluster_first_root(ctx)).id ? hair_cluster_delete(ctx, c) : HAIR_E_ARGUMENT; break;
    case 3: {
        hair_gc g;
        hair_cluster_get_gc(ctx, c, &g);
        g.points[g.control_points - 1][lcg(seed) % 3] += frand(seed, -1, 1);
        g.scale_b[lcg(seed) % g.control_points] *= frand(seed, 0.8f, 1.2f);
        r = hair_cluster_set_gc(ctx, c, &g);
        break;
    }
    case 4:
    case 5: {
        hair_edit_desc ed;
        hair_edit_params p;
        int steps = 1 + (int)(lcg(seed) % 3), i;
        hair_edit_desc_init(&ed);
        ed.control_point = lcg(seed) % 8;
        ed.falloff = frand(seed, 0, 4);
        ed.whole = lcg(seed) % 4 == 0;
        ed.move_root = lcg(seed) % 8 == 0;
        ed.symmetry = lcg(seed) % 3 == 0;
        if (hair_edit_begin(ctx, c, &ed) != HAIR_OK) return 0;
        for (i = 0; i < steps; i++) {
            hair_edit_params_init(&p);
            p.translate[0] = frand(seed, -2, 2);
            p.translate[1] = frand(seed, -2, 2);
            p.translate[2] = frand(seed, -2, 2);
            p.twist = frand(seed, -2, 2);
            p.scale_n = frand(seed, 0.7f, 1.4f);
            p.radius_scale = frand(seed, 0.8f, 1.2f);
            hair_edit_apply(ctx, &p);
        }
        r = hair_edit_end(ctx);
        break;
    }
    case 6: {
        hair_curl_desc cd;
        hair_curl_desc_init(&cd);
        cd.turns = frand(seed, -2, 2);
        cd.ramp = frand(seed, 0, 0.5f);
        cd.radius = lcg(seed) % 3 == 0 ? frand(seed, 0, 0.5f) : 0;
        r = hair_cluster_curl(ctx, c, &cd);
        break;
    }
    case 7: r = hair_cluster_paste(ctx, c, &o, 1); break;
    case 10: {
        hair_strand_desc sd;
        hair_strands_get_desc(ctx, &sd);
        if (lcg(seed) % 2) sd.count = 500 + lcg(seed) % 2500;
        else sd.segments = 4 + lcg(seed) % 9;
        r = hair_strands_configure(ctx, &sd);
        break;
    }
    case 11: {
        /* a density stroke of a few dabs, now and then cancelled */
        hair_density_stroke_desc sd;
        int steps = 1 + (int)(lcg(seed) % 4), i, cancel = lcg(seed) % 5 == 0;
        hair_density_stroke_desc_init(&sd);
        sd.radius = frand(seed, 0.02f, 0.2f);
        sd.value = lcg(seed) % 3 == 0 ? 0.0f : frand(seed, 0, 1);
        sd.strength = frand(seed, 0.2f, 1);
        sd.falloff = (int32_t)(lcg(seed) % HAIR_FALLOFF_COUNT);
        if (hair_density_stroke_begin(ctx, &sd) != HAIR_OK) return 0;
        for (i = 0; i < steps; i++) hair_density_stroke_step(ctx, frand(seed, -0.1f, 1.1f), frand(seed, -0.1f, 1.1f), frand(seed, 0.3f, 1));
        if (cancel) {
            hair_density_stroke_cancel(ctx);
            return 0;
        }
        r = hair_density_stroke_end(ctx);
        break;
    }
    case 12: {
        /* the whole map: cleared, or set to a few random discs */
        float *m;
        uint32_t i;
        if (lcg(seed) % 3 == 0) {
            r = hair_density_clear(ctx);
            break;
        }
        m = (float *)malloc(sizeof(float) * HAIR_DENSITY_MAP_CELLS);
        if (!m) return 0;
        for (i = 0; i < HAIR_DENSITY_MAP_CELLS; i++) m[i] = (i / HAIR_DENSITY_MAP_SIZE) % 32 < 8 ? frand(seed, 0, 1) : 1.0f;
        r = hair_density_set(ctx, m, HAIR_DENSITY_MAP_CELLS);
        free(m);
        break;
    }
    case 13: {
        /* a parting added, moved or removed */
        float uv[2 * 6];
        uint32_t n = 2 + lcg(seed) % 5, i, count = hair_parting_count(ctx);
        for (i = 0; i < 2 * n; i++) uv[i] = frand(seed, 0, 1);
        if (count && lcg(seed) % 3 == 0) r = hair_parting_remove(ctx, lcg(seed) % count);
        else if (count && lcg(seed) % 2) r = hair_parting_set(ctx, lcg(seed) % count, uv, n);
        else r = hair_parting_add(ctx, uv, n, NULL);
        break;
    }
    case 14: {
        /* a brush stroke: any tool, at depth 0, 1 or the leaves, over a
         * point of the cluster's skeleton, a few samples dragging about */
        hair_brush_desc bd;
        hair_brush_sample bs;
        float at[3];
        int samples = 1 + (int)(lcg(seed) % 4), i, k;
        hair_brush_desc_init(&bd);
        bd.tool = 1 + (int32_t)(lcg(seed) % (HAIR_BRUSH_TOOL_COUNT - 1));
        bd.depth = lcg(seed) % 3 == 2 ? HAIR_BRUSH_LEAVES : lcg(seed) % 2;
        bd.strength = frand(seed, 0.2f, 1);
        if (lcg(seed) % 3 == 0 && bd.tool != HAIR_BRUSH_COMB && bd.tool != HAIR_BRUSH_CUT && bd.tool != HAIR_BRUSH_SMOOTH) bd.strength = -bd.strength;
        bd.cut_line = 0;
        bd.move_root = lcg(seed) % 2; /* the comb's roots slide over the scalp */
        bd.symmetry = lcg(seed) % 2;
        hair_cluster_eval(ctx, c, 0, 0, frand(seed, 0.1f, 1), at);
        if (hair_brush_begin(ctx, &bd) != HAIR_OK) return 0;
        for (i = 0; i < samples; i++) {
            hair_brush_sample_init(&bs);
            for (k = 0; k < 3; k++) {
                bs.point[k] = at[k];
                bs.drag[k] = frand(seed, -2, 2);
            }
            bs.radius = frand(seed, 1, 5);
            bs.pressure = frand(seed, 0.3f, 1);
            hair_brush_step(ctx, &bs);
        }
        r = hair_brush_end(ctx);
        break;
    }
    case 15: {
        hair_frizz f;
        hair_frizz_init(&f);
        f.amplitude = frand(seed, 0, 1);
        f.seed = lcg(seed);
        r = hair_cluster_set_frizz(ctx, c, lcg(seed) % 4 ? &f : NULL);
        break;
    }
    case 8: {
        hair_root_desc rd;
        hair_root_desc_init(&rd);
        rd.contour.center[0] = frand(seed, 0.1f, 0.9f);
        rd.contour.center[1] = frand(seed, 0.1f, 0.9f);
        rd.contour.radius = frand(seed, 0.05f, 0.15f);
        rd.length = frand(seed, 8, 25);
        r = hair_cluster_create_root(ctx, &rd, NULL);
        break;
    }
    case 16: {
        /* a scalp contour moved, scaled and turned (refused when it would
         * leave the scalp) */
        hair_contour_edit e;
        hair_contour_edit_init(&e);
        e.translate[0] = frand(seed, -0.08f, 0.08f);
        e.translate[1] = frand(seed, -0.08f, 0.08f);
        e.scale = frand(seed, 0.8f, 1.25f);
        e.rotate = frand(seed, -0.8f, 0.8f);
        r = hair_cluster_edit_contour(ctx, c, &e);
        break;
    }
    case 17: {
        /* a drawn outline */
        hair_scalp_contour sc;
        uint32_t i;
        hair_scalp_contour_init(&sc);
        sc.center[0] = frand(seed, 0.2f, 0.8f);
        sc.center[1] = frand(seed, 0.2f, 0.8f);
        sc.radius = frand(seed, 0.04f, 0.12f);
        for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) sc.offsets[i] = sc.radius * frand(seed, -0.3f, 0.3f);
        r = hair_cluster_set_scalp_contour(ctx, c, &sc);
        break;
    }
    default:
        if (lcg(seed) % 2) r = hair_cluster_bind_temporary(ctx, c, &o, 1);
        else r = hair_cluster_release_temporary(ctx, c);
        break;
    }
    return r == HAIR_OK;
}

/* After every change of a random sequence (and every undo and redo),
 * updated: every strand's first vertex lies within 1e-4 cm of S(u,v) at
 * its root, every cluster's control point 0 on S at its contour's centre. */
static void undo_random_sequence_roots_on_scalp(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    hair_example_desc ex;
    uint32_t seed = 20261216u, steps = 0, guard = 0, i;
    double worst = 0, worst_c = 0, c_off;
    hair_ctx_desc_init(&d);
    d.max_clusters = 2000;
    d.max_strands = 2000;
    d.max_segments = 12;
    d.undo_bytes = 128u << 20;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    hair_example_desc_init(&ex);
    ex.roots = 8;
    ex.children = 3;
    ex.strands = 2000;
    ex.segments = 12;
    CHECK_OK(hair_example_build(ctx, &ex));
    while (steps < 150 && guard++ < 2000) {
        double w;
        if (!random_change(ctx, &seed)) continue;
        steps++;
        CHECK_OK(hair_update(ctx));
        w = test_strand_roots_off_scalp(ctx);
        c_off = test_cluster_roots_off_scalp(ctx);
        CHECK_MSG(w < 1e-4 && c_off < 1e-4, "change %u: a strand's root is %g cm off the scalp, a cluster's %g", steps, w, c_off);
        if (w > worst) worst = w;
        if (c_off > worst_c) worst_c = c_off;
    }
    CHECK(steps >= 100);
    for (i = 0; i < steps; i++) {
        if (hair_undo(ctx) != HAIR_OK) break;
        CHECK_OK(hair_update(ctx));
        CHECK(test_strand_roots_off_scalp(ctx) < 1e-4 && test_cluster_roots_off_scalp(ctx) < 1e-4);
    }
    printf("  undo: %u random changes: strand roots within %.2g cm of the scalp, cluster roots within %.2g cm\n", steps, worst, worst_c);
    test_ctx_free(ctx);
}

static void undo_random_sequence_exact(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    hair_example_desc ex;
    hair_undo_state us;
    uint64_t hashes[301];
    uint32_t update_seed;
    uint32_t seed = 20261212u, steps = 0, i, guard = 0;
    hair_strands_view v;
    float *start, *end;
    size_t bytes;
    hair_ctx_desc_init(&d);
    d.max_clusters = 3000;
    d.max_strands = 3000;
    d.max_segments = 12;
    d.undo_bytes = 256u << 20;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    hair_example_desc_init(&ex);
    ex.roots = 10;
    ex.children = 3;
    ex.strands = 3000;
    ex.segments = 12;
    CHECK_OK(hair_example_build(ctx, &ex));
    /* two roots that are each other's mirror and one on the plane, so that
     * mirrored edits and strokes (symmetry) have pairs to work on */
    {
        hair_subdivide_desc sd;
        hair_cluster pair[3];
        hair_subdivide_desc_init(&sd);
        sd.count = 3;
        pair[0] = test_root_at(ctx, 0.3f, 0.35f, 0.08f, 18);
        pair[1] = test_root_at(ctx, 0.7f, 0.35f, 0.08f, 18);
        pair[2] = test_root_at(ctx, 0.5f, 0.8f, 0.08f, 18);
        for (i = 0; i < 3; i++) CHECK_OK(hair_cluster_subdivide(ctx, pair[i], &sd, NULL, 0));
        hair_undo_clear(ctx);
    }
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    bytes = sizeof(float) * 3 * v.strand_count * v.vertices_per_strand;
    start = malloc(bytes);
    CHECK(start);
    memcpy(start, v.positions, bytes);
    hashes[0] = hair_model_hash(ctx);
    printf("  undo: seed %u\n", seed);
    update_seed = seed ^ 0x9e3779b9u;
    while (steps < 300 && guard++ < 3000) {
        hair_undo_get_state(ctx, &us);
        if (!random_change(ctx, &seed)) {
            hair_undo_state after;
            hair_undo_get_state(ctx, &after);
            CHECK_MSG(after.undo_steps == us.undo_steps, "a failed change left an undo step");
            CHECK_MSG(hair_model_hash(ctx) == hashes[steps], "a failed change altered the model (step %u)", steps);
            continue;
        }
        hair_undo_get_state(ctx, &us);
        if (us.undo_steps == steps) {
            /* a change that changed nothing (releasing an empty binding) */
            CHECK(hair_model_hash(ctx) == hashes[steps]);
            continue;
        }
        CHECK_MSG(us.undo_steps == steps + 1, "step %u: %u undo steps", steps, us.undo_steps);
        hashes[++steps] = hair_model_hash(ctx);
        /* now and then the strands too, so that changes meet frames an
         * edit left to the update both before and after one */
        if (lcg(&update_seed) % 3 == 0) {
            CHECK_OK(hair_update(ctx));
            CHECK(hair_model_hash(ctx) == hashes[steps]);
        }
    }
    CHECK(steps >= 200);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    end = malloc(sizeof(float) * 3 * v.strand_count * v.vertices_per_strand + 1);
    CHECK(end);
    memcpy(end, v.positions, sizeof(float) * 3 * v.strand_count * v.vertices_per_strand);
    bytes = sizeof(float) * 3 * v.strand_count * v.vertices_per_strand;
    for (i = steps; i > 0; i--) {
        CHECK_OK(hair_undo(ctx));
        CHECK_MSG(hair_model_hash(ctx) == hashes[i - 1], "undo to step %u: hash differs", i - 1);
    }
    CHECK(hair_undo(ctx) == HAIR_E_STATE);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(memcmp(v.positions, start, sizeof(float) * 3 * v.strand_count * v.vertices_per_strand) == 0);
    for (i = 1; i <= steps; i++) {
        CHECK_OK(hair_redo(ctx));
        CHECK_MSG(hair_model_hash(ctx) == hashes[i], "redo to step %u: hash differs", i);
    }
    CHECK(hair_redo(ctx) == HAIR_E_STATE);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(sizeof(float) * 3 * v.strand_count * v.vertices_per_strand == bytes);
    CHECK(memcmp(v.positions, end, bytes) == 0);
    printf("  undo: %u random changes undone and redone exactly\n", steps);
    free(start);
    free(end);
}

/* A deleted cluster's handle is valid again after undo; a change after
 * undoing drops the redo steps. */
static void undo_handles_and_redo_branch(void)
{
    hair_ctx *ctx = test_ctx_example(4);
    hair_cluster c;
    hair_subdivide_desc sd;
    hair_undo_state us;
    uint64_t h0;
    CHECK(ctx);
    hair_undo_get_state(ctx, &us);
    CHECK(us.undo_steps == 0); /* building the example is not undoable step by step */
    c = hair_cluster_first_child(ctx, hair_cluster_first_root(ctx));
    h0 = hair_model_hash(ctx);
    CHECK_OK(hair_cluster_delete(ctx, c));
    CHECK(!hair_cluster_valid(ctx, c));
    CHECK_OK(hair_undo(ctx));
    CHECK(hair_cluster_valid(ctx, c));
    CHECK(hair_model_hash(ctx) == h0);
    CHECK_OK(hair_redo(ctx));
    CHECK(!hair_cluster_valid(ctx, c));
    CHECK_OK(hair_undo(ctx));
    hair_undo_get_state(ctx, &us);
    CHECK(us.redo_steps == 1);
    hair_subdivide_desc_init(&sd);
    CHECK_OK(hair_cluster_delete_children(ctx, c));
    hair_undo_get_state(ctx, &us);
    CHECK(us.redo_steps == 0 && us.undo_steps == 1);
    CHECK(hair_redo(ctx) == HAIR_E_STATE);
    CHECK(strstr(hair_ctx_message(ctx), "nothing to redo") != NULL);
}

/* A small journal keeps the newest steps and drops the oldest; a change
 * larger than the whole journal stands, and the history is cleared. */
static void undo_journal_bounded(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    hair_undo_state us;
    hair_cluster c;
    hair_gc g;
    uint64_t hashes[40];
    int i;
    hair_ctx_desc_init(&d);
    d.undo_bytes = 16 * 1024;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    {
        hair_root_desc rd;
        hair_root_desc_init(&rd);
        CHECK_OK(hair_cluster_create_root(ctx, &rd, &c));
    }
    for (i = 0; i < 40; i++) {
        hashes[i] = hair_model_hash(ctx);
        CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
        g.twist[3] += 0.1f;
        CHECK_OK(hair_cluster_set_gc(ctx, c, &g));
    }
    hair_undo_get_state(ctx, &us);
    CHECK(us.undo_steps > 3 && us.undo_steps < 40);
    CHECK(us.bytes_used <= us.bytes_capacity);
    for (i = 39; i >= 40 - (int)us.undo_steps; i--) {
        CHECK_OK(hair_undo(ctx));
        CHECK(hair_model_hash(ctx) == hashes[i]);
    }
    CHECK(hair_undo(ctx) == HAIR_E_STATE);
    /* one subdivision into 40 children does not fit in 16 KiB */
    {
        hair_subdivide_desc sd;
        hair_subdivide_desc_init(&sd);
        sd.count = 40;
        CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, NULL, 0));
        hair_undo_get_state(ctx, &us);
        CHECK(us.history_lost == 1 && us.undo_steps == 0);
        CHECK(hair_cluster_first_child(ctx, c).id != 0);
    }
    /* no journal at all */
    hair_ctx_desc_init(&d);
    d.undo_bytes = HAIR_UNDO_DISABLED;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    {
        hair_root_desc rd;
        hair_root_desc_init(&rd);
        CHECK_OK(hair_cluster_create_root(ctx, &rd, &c));
        CHECK(hair_undo(ctx) == HAIR_E_STATE);
    }
}

/* Cancelling an edit begun before the first update after a change of the
 * strands must not bring back the strand ranges of before the owners were
 * reassigned (hair_update then looped forever). */
static void undo_cancel_after_reassignment(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_example_desc ex;
    hair_strand_desc sd;
    hair_edit_desc ed;
    hair_cluster c;
    CHECK(ctx);
    hair_example_desc_init(&ex);
    CHECK_OK(hair_example_build(ctx, &ex));
    hair_strand_desc_init(&sd);
    sd.count = 5000;
    sd.segments = 30;
    CHECK_OK(hair_strands_configure(ctx, &sd));
    c = hair_cluster_first_root(ctx);
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_twist(ctx, 1.0f));
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_edit_cancel(ctx));
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_twist(ctx, 1.0f));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_undo(ctx));
    CHECK_OK(hair_update(ctx));
    {
        hair_cluster_info info;
        hair_strand_info si;
        hair_strands_view v;
        uint32_t i;
        hair_strands_get_view(ctx, &v);
        for (i = 0; i < v.strand_count; i += 101) { /* every strand lies in its owner's range */
            CHECK_OK(hair_strand_get_info(ctx, i, &si));
            CHECK_OK(hair_cluster_get_info(ctx, si.owner, &info));
            CHECK(i >= info.first_strand && i < info.first_strand + info.strand_count);
        }
    }
}

static uint32_t redo_steps(const hair_ctx *ctx)
{
    hair_undo_state us;
    hair_undo_get_state(ctx, &us);
    return us.redo_steps;
}

/* Only a change that is recorded clears redo: after curl and undo, calls
 * that open a record and change nothing keep the redo step, and redo then
 * brings the curl back exactly. */
static void undo_nothing_changed_keeps_redo(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_root_desc rd;
    hair_curl_desc cd;
    hair_edit_desc ed;
    hair_subdivide_desc sd;
    hair_strand_desc st;
    hair_cluster c, d;
    uint64_t h_curled, h;
    CHECK(ctx);
    hair_root_desc_init(&rd);
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &c));
    rd.contour.center[0] = 0.2f;
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &d));
    hair_curl_desc_init(&cd);
    CHECK_OK(hair_cluster_curl(ctx, c, &cd));
    h_curled = hair_model_hash(ctx);
    CHECK_OK(hair_undo(ctx));
    h = hair_model_hash(ctx);
    CHECK(redo_steps(ctx) == 1);
    hair_edit_desc_init(&ed);
    /* a cancelled edit, with and without steps */
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_cancel(ctx));
    CHECK_MSG(redo_steps(ctx) == 1, "an empty cancelled edit took the redo step");
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_move(ctx, 1.0f, 2.0f, 3.0f));
    CHECK_OK(hair_edit_cancel(ctx));
    CHECK_MSG(redo_steps(ctx) == 1, "a cancelled edit took the redo step");
    /* edits that changed nothing: no step, an identity step, a step undone by the next */
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_move(ctx, 0.0f, 0.0f, 0.0f));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_move(ctx, 0.0f, 2.0f, 0.0f));
    CHECK_OK(hair_edit_move(ctx, 0.0f, 0.0f, 0.0f)); /* every step is relative to the begin */
    CHECK_OK(hair_edit_end(ctx));
    CHECK_MSG(redo_steps(ctx) == 1, "an edit that changed nothing took the redo step");
    /* releasing with nothing bound, setting what is set, deleting no children, a failed subdivision */
    CHECK_OK(hair_cluster_release_temporary(ctx, c));
    CHECK_OK(hair_cluster_set_name(ctx, c, ""));
    CHECK_OK(hair_cluster_set_color(ctx, c, NULL));
    CHECK_OK(hair_cluster_delete_children(ctx, c));
    hair_strands_get_desc(ctx, &st);
    CHECK_OK(hair_strands_configure(ctx, &st));
    hair_subdivide_desc_init(&sd);
    sd.rho_scalp = -1;
    CHECK(hair_cluster_subdivide(ctx, c, &sd, NULL, 0) == HAIR_E_ARGUMENT);
    CHECK_MSG(redo_steps(ctx) == 1, "a call that changed nothing took the redo step");
    CHECK(hair_model_hash(ctx) == h);
    CHECK_OK(hair_redo(ctx));
    CHECK(hair_model_hash(ctx) == h_curled);
    /* a recorded change does clear it */
    CHECK_OK(hair_undo(ctx));
    CHECK_OK(hair_cluster_set_name(ctx, d, "fringe"));
    CHECK(redo_steps(ctx) == 0);
    CHECK(hair_redo(ctx) == HAIR_E_STATE);
}

/* An artist who changes the strand count expects undo to bring it back:
 * hair_strands_configure is one undo step, and the strands after undo and
 * redo are those of the settings, bit for bit. */
static void undo_strands_configure(void)
{
    hair_ctx *ctx = test_ctx_example_sized(5, 4000, 12);
    hair_strand_desc st0, st1, now;
    hair_strands_view v;
    hair_undo_state us;
    float *before, *after;
    size_t b0, b1;
    uint64_t h0, h1;
    CHECK(ctx);
    hair_strands_get_desc(ctx, &st0);
    hair_strands_get_view(ctx, &v);
    b0 = sizeof(float) * 3 * v.strand_count * v.vertices_per_strand;
    before = malloc(b0);
    CHECK(before);
    memcpy(before, v.positions, b0);
    h0 = hair_model_hash(ctx);
    st1 = st0;
    st1.count = 2500;
    st1.segments = 7;
    st1.tip_variation = 0.5f;
    CHECK_OK(hair_strands_configure(ctx, &st1));
    h1 = hair_model_hash(ctx);
    hair_undo_get_state(ctx, &us);
    CHECK(h1 != h0 && us.undo_steps == 1);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(v.vertices_per_strand == 8);
    b1 = sizeof(float) * 3 * v.strand_count * v.vertices_per_strand;
    after = malloc(b1);
    CHECK(after);
    memcpy(after, v.positions, b1);
    CHECK_OK(hair_undo(ctx));
    hair_strands_get_desc(ctx, &now);
    CHECK(!memcmp(&now, &st0, sizeof now) && hair_model_hash(ctx) == h0);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(sizeof(float) * 3 * v.strand_count * v.vertices_per_strand == b0 && !memcmp(v.positions, before, b0));
    CHECK_OK(hair_redo(ctx));
    hair_strands_get_desc(ctx, &now);
    CHECK(!memcmp(&now, &st1, sizeof now) && hair_model_hash(ctx) == h1);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(sizeof(float) * 3 * v.strand_count * v.vertices_per_strand == b1 && !memcmp(v.positions, after, b1));
    free(before);
    free(after);
}

const test_case undo_tests[] = {
    {"undo_nothing_changed_keeps_redo", undo_nothing_changed_keeps_redo},
    {"undo_strands_configure", undo_strands_configure},
    {"undo_random_sequence_roots_on_scalp", undo_random_sequence_roots_on_scalp},
    {"undo_random_sequence_exact", undo_random_sequence_exact},
    {"undo_handles_and_redo_branch", undo_handles_and_redo_branch},
    {"undo_journal_bounded", undo_journal_bounded},
    {"undo_cancel_after_reassignment", undo_cancel_after_reassignment},
    {NULL, NULL},
};
