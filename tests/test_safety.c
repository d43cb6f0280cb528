/* Memory safety of a context under sequences of public calls: the follower
 * list of an edit with overlapping temporary bindings, paste onto several
 * targets at full capacity. */
#include "test.h"
#include "context.h"

static hair_ctx *small_ctx(uint32_t max_clusters)
{
    hair_ctx_desc d;
    hair_ctx_desc_init(&d);
    d.max_clusters = max_clusters;
    d.max_strands = 500;
    d.max_segments = 16;
    d.undo_bytes = 256u << 10;
    return test_ctx_new(&d);
}

static hair_cluster root_at(hair_ctx *ctx, float u, float v)
{
    return test_root_at(ctx, u, v, 0.08f, 20.0f);
}

static hair_result subdivide(hair_ctx *ctx, hair_cluster c, uint32_t count, hair_cluster *kids)
{
    hair_subdivide_desc sd;
    hair_subdivide_desc_init(&sd);
    sd.count = count;
    return hair_cluster_subdivide(ctx, c, &sd, kids, kids ? count : 0);
}

/* Root X; root A with one child B, B with 30 children; A and then, in a
 * second call, B temporarily bound to X; a whole-skeleton move of X; undo.
 * The follower list once collected A's sub-tree and B's again, 63 entries
 * for 40 slots, past its pool into the undo journal. */
static void safety_nested_temporary_binding(void)
{
    hair_ctx *ctx = small_ctx(40);
    hair_cluster x, a, b;
    hair_edit_desc ed;
    hair_undo_state us;
    uint64_t h_empty, h0;
    int i;
    CHECK(ctx);
    h_empty = hair_model_hash(ctx);
    x = root_at(ctx, 0.3f, 0.5f);
    a = root_at(ctx, 0.7f, 0.5f);
    CHECK_OK(subdivide(ctx, a, 1, &b));
    CHECK_OK(subdivide(ctx, b, 30, NULL));
    h0 = hair_model_hash(ctx);
    CHECK_OK(hair_cluster_bind_temporary(ctx, x, &a, 1));
    CHECK_OK(hair_cluster_bind_temporary(ctx, x, &b, 1));
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    CHECK_OK(hair_edit_begin(ctx, x, &ed));
    CHECK_OK(hair_edit_move(ctx, 1.0f, 0.5f, -0.25f));
    CHECK_OK(hair_edit_end(ctx));
    for (i = 0; i < 3; i++) CHECK_OK(hair_undo(ctx));
    CHECK(hair_model_hash(ctx) == h0);
    CHECK_OK(hair_update(ctx));
    /* the records made before the edit replay too */
    for (hair_undo_get_state(ctx, &us); us.undo_steps; hair_undo_get_state(ctx, &us)) CHECK_OK(hair_undo(ctx));
    CHECK(hair_model_hash(ctx) == h_empty);
}

/* Source S with 9 children, target T1 a root, T2 a root with 20 children,
 * 40 slots: S onto [T1, T2] fits in the end (30 in use) but not if T1's
 * copies are made before T2's old sub-tree is freed (41). */
static void safety_paste_several_targets_at_capacity(void)
{
    hair_ctx *ctx = small_ctx(40);
    hair_cluster s, t[2];
    hair_model_stats st;
    CHECK(ctx);
    s = root_at(ctx, 0.5f, 0.3f);
    t[0] = root_at(ctx, 0.3f, 0.6f);
    t[1] = root_at(ctx, 0.7f, 0.6f);
    CHECK_OK(subdivide(ctx, s, 9, NULL));
    CHECK_OK(subdivide(ctx, t[1], 20, NULL));
    CHECK_OK(hair_cluster_paste(ctx, s, t, 2));
    hair_model_get_stats(ctx, &st);
    CHECK(st.clusters == 30);
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_undo(ctx));
    hair_model_get_stats(ctx, &st);
    CHECK(st.clusters == 32);
}

/* In the debug layout every pool of the context is followed by guard
 * words: a byte written past any pool's end is found and named, and the
 * guards are whole again once it is put back. */
static void safety_guards_name_the_pool(void)
{
    hair_ctx *ctx = small_ctx(40);
    char msg[256];
    uint32_t g;
    CHECK(ctx);
    CHECK_OK(hair__guards_check(ctx, msg, sizeof msg));
    if (!hair__guards_built()) {
        printf("  safety: guard words are built in the sanitizer build only (HAIR_DEBUG_GUARDS)\n");
        return;
    }
#ifdef HAIR_DEBUG_GUARDS
    CHECK(ctx->guard_count >= 30);
    for (g = 0; g < ctx->guard_count; g++) {
        unsigned char *at = (unsigned char *)ctx + ctx->guard_at[g] + (g % HAIR__GUARD_BYTES), was = *at;
        *at ^= 0x40;
        CHECK(hair__guards_check(ctx, msg, sizeof msg) == HAIR_E_MEMORY);
        CHECK_MSG(strstr(msg, ctx->guard_after[g]) != NULL, "guard %u after %s: \"%s\"", g, ctx->guard_after[g], msg);
        *at = was;
        CHECK_OK(hair__guards_check(ctx, msg, sizeof msg));
    }
    /* a write just past the follower bindings, as the overlapping temporary
     * bindings once made */
    {
        unsigned char *end = (unsigned char *)(ctx->bound + (size_t)ctx->desc.max_clusters * (ctx->K + 1)), was = *end;
        *end = (unsigned char)~was;
        CHECK(hair__guards_check(ctx, msg, sizeof msg) == HAIR_E_MEMORY);
        CHECK_MSG(strstr(msg, "the guard after bound ") != NULL, "%s", msg);
        *end = was;
    }
    printf("  safety: %u guards, each found when one byte of it changes\n", ctx->guard_count);
#else
    (void)g;
#endif
}

/* 1 when the model saves (hair_model_save checks its own output). */
static int saves(hair_ctx *ctx)
{
    size_t n = 0, w = 0;
    unsigned char *b;
    char msg[256];
    int ok;
    if (hair_model_save(ctx, NULL, 0, &n, msg, sizeof msg) != HAIR_OK || !(b = (unsigned char *)malloc(n))) return 0;
    ok = hair_model_save(ctx, b, n, &w, msg, sizeof msg) == HAIR_OK && w == n;
    free(b);
    return ok;
}

/* Every value a call accepts is one a model file can hold: a GC, a colour
 * or a scalp point beyond 1e6 is refused, naming it, and a model that
 * edits scale up step by step stays savable (the step that would pass the
 * bound is refused). The random API sequences found a set_gc that made a
 * model no file could hold. */
static void safety_values_stay_savable(void)
{
    hair_ctx *ctx = small_ctx(40);
    hair_cluster c;
    hair_gc g;
    hair_edit_desc ed;
    float rgb[3] = {2e6f, 0, 0}, grid[27];
    uint64_t h;
    int i, refused = 0;
    CHECK(ctx);
    c = root_at(ctx, 0.5f, 0.5f);
    CHECK(c.id);
    h = hair_model_hash(ctx);
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
    g.points[3][0] = 2e6f;
    CHECK(hair_cluster_set_gc(ctx, c, &g) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "points[3] (2e+6") != NULL, "%s", hair_ctx_message(ctx));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
    g.scale_n[1] = 3e6f;
    CHECK(hair_cluster_set_gc(ctx, c, &g) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "scale_n[1] = 3e+6") != NULL, "%s", hair_ctx_message(ctx));
    CHECK(hair_cluster_set_color(ctx, c, rgb) == HAIR_E_ARGUMENT);
    for (i = 0; i < 27; i++) grid[i] = i == 13 ? 5e6f : (float)(i % 3) + (float)(i / 9);
    CHECK(hair_scalp_set_grid(ctx, 3, 3, grid) == HAIR_E_ARGUMENT);
    CHECK(hair_model_hash(ctx) == h);
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    for (i = 0; i < 10 && !refused; i++) {
        CHECK_OK(hair_edit_begin(ctx, c, &ed));
        refused = hair_edit_scale(ctx, 100.0f, 1.0f, 1.0f) != HAIR_OK;
        CHECK_OK(hair_edit_end(ctx));
        CHECK_MSG(saves(ctx), "after %d edits scaling by 100 the model does not save", i + 1);
    }
    CHECK_MSG(refused && strstr(hair_ctx_message(ctx), "scale_n") != NULL, "%s", hair_ctx_message(ctx));
}

const test_case safety_tests[] = {
    {"safety_values_stay_savable", safety_values_stay_savable},
    {"safety_guards_name_the_pool", safety_guards_name_the_pool},
    {"safety_nested_temporary_binding", safety_nested_temporary_binding},
    {"safety_paste_several_targets_at_capacity", safety_paste_several_targets_at_capacity},
    {NULL, NULL},
};
