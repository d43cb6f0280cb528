/* An engine's runtime context (HAIR_CTX_RUNTIME, hair_ctx_desc_for_model):
 * sized to a model file, it loads the model and makes the same strands as
 * the context that saved it, in a fraction of the memory, and refuses the
 * edits it holds no memory for. */
#include "test.h"

/* The Table 1 model saved to a malloc'd buffer (free it), and its context. */
static void *saved_example(hair_ctx **ctx, size_t *bytes)
{
    void *buf;
    *ctx = test_ctx_example(3);
    if (!*ctx) return NULL;
    *bytes = hair_model_save_size(*ctx);
    buf = malloc(*bytes);
    if (buf && hair_model_save(*ctx, buf, *bytes, bytes, NULL, 0) != HAIR_OK) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* The runtime context rt holds full's model and makes its strands, bit
 * for bit. */
static void check_same_model_and_strands(const hair_ctx *full, const hair_ctx *rt)
{
    hair_strands_view a, b;
    CHECK(hair_model_hash(rt) == hair_model_hash(full));
    hair_strands_get_view(full, &a);
    hair_strands_get_view(rt, &b);
    CHECK(a.strand_count == b.strand_count && a.vertices_per_strand == b.vertices_per_strand);
    CHECK(memcmp(a.positions, b.positions, sizeof(float) * 3 * a.strand_count * a.vertices_per_strand) == 0);
}

static void runtime_context_makes_the_same_strands(void)
{
    hair_ctx *full, *rt;
    hair_ctx_desc d, got;
    hair_model_stats st;
    hair_strands_view b;
    size_t file_bytes, rt_bytes, full_bytes;
    char msg[256];
    void *file = saved_example(&full, &file_bytes);
    CHECK(file);
    CHECK_OK(hair_ctx_desc_for_model(file, file_bytes, &d, msg, sizeof msg));
    hair_model_get_stats(full, &st);
    CHECK(d.max_strands == st.strands && d.max_segments == st.segments && d.control_points == 8);
    CHECK(d.max_clusters >= st.clusters && d.max_clusters <= st.clusters + 64);
    CHECK(d.undo_bytes == HAIR_UNDO_DISABLED && d.flags == HAIR_CTX_RUNTIME);
    CHECK(hair_ctx_desc_error(&d) == NULL);
    rt_bytes = hair_ctx_size(&d);
    {
        hair_ctx_desc dd;
        hair_ctx_desc_init(&dd);
        full_bytes = hair_ctx_size(&dd);
    }
    printf("  runtime: Table 1 model file %zu bytes; runtime context %zu bytes (%u clusters, %u strands x %u segments), default context %zu\n",
           file_bytes, rt_bytes, d.max_clusters, d.max_strands, d.max_segments, full_bytes);
    /* the engine's budget: <= 12 MB, of which the strand buffer is 4.92 MB */
    CHECK_MSG(rt_bytes <= 12000000, "runtime context of %zu bytes", rt_bytes);
    CHECK(rt_bytes > (size_t)st.strands * (st.segments + 1) * 12);
    rt = test_ctx_new(&d);
    CHECK(rt);
    hair_ctx_get_desc(rt, &got);
    CHECK(got.flags == HAIR_CTX_RUNTIME && got.max_strands == d.max_strands);
    CHECK_OK(hair_model_load(rt, file, file_bytes));
    CHECK_OK(hair_update(rt));
    check_same_model_and_strands(full, rt);
    hair_strands_get_view(rt, &b);
    /* a GC set directly is regenerated as anywhere */
    {
        hair_strand_info info;
        hair_gc g;
        float before[3];
        CHECK_OK(hair_strand_get_info(rt, 0, &info));
        CHECK_OK(hair_cluster_get_gc(rt, info.owner, &g));
        memcpy(before, b.positions + 3 * (b.vertices_per_strand - 1), sizeof before);
        g.points[g.control_points - 1][0] += 2.0f;
        CHECK_OK(hair_cluster_set_gc(rt, info.owner, &g));
        CHECK_OK(hair_update(rt));
        hair_strands_get_view(rt, &b);
        CHECK(b.positions[3 * (b.vertices_per_strand - 1)] != before[0]);
    }
    free(file);
    test_ctx_free(rt);
    test_ctx_free(full);
}

static void runtime_context_refuses_edits(void)
{
    hair_ctx *full, *rt;
    hair_ctx_desc d;
    hair_edit_desc ed;
    hair_brush_desc bd;
    hair_cluster root, other;
    size_t bytes;
    void *file = saved_example(&full, &bytes);
    CHECK(file);
    CHECK_OK(hair_ctx_desc_for_model(file, bytes, &d, NULL, 0));
    rt = test_ctx_new(&d);
    CHECK(rt);
    CHECK_OK(hair_model_load(rt, file, bytes));
    root = hair_cluster_first_root(rt);
    hair_edit_desc_init(&ed);
    CHECK(hair_edit_begin(rt, root, &ed) == HAIR_E_STATE);
    CHECK(strstr(hair_ctx_message(rt), "HAIR_CTX_RUNTIME"));
    other = hair_cluster_next_sibling(rt, root);
    CHECK(hair_cluster_paste(rt, root, &other, 1) == HAIR_E_STATE);
    CHECK(strstr(hair_ctx_message(rt), "HAIR_CTX_RUNTIME"));
    /* a brush stroke binds followers too: the context has no room for them */
    hair_brush_desc_init(&bd);
    CHECK(hair_brush_begin(rt, &bd) == HAIR_E_STATE);
    CHECK(strstr(hair_ctx_message(rt), "HAIR_CTX_RUNTIME"));
    /* and so does a density stroke */
    {
        hair_density_stroke_desc sd;
        hair_density_stroke_desc_init(&sd);
        CHECK(hair_density_stroke_begin(rt, &sd) == HAIR_E_STATE);
        CHECK(strstr(hair_ctx_message(rt), "HAIR_CTX_RUNTIME"));
    }
    CHECK(!hair_edit_is_open(rt));
    /* and nothing else changed: no undo step either */
    {
        hair_undo_state us;
        hair_undo_get_state(rt, &us);
        CHECK(us.undo_steps == 0);
    }
    free(file);
    test_ctx_free(rt);
    test_ctx_free(full);
}

/* A model with a painted density map and a parting: the runtime context
 * loads both (they are model state) and makes the same strands. */
static void runtime_context_keeps_density_and_partings(void)
{
    hair_ctx *full = test_ctx_example(3), *rt;
    hair_ctx_desc d;
    hair_density_stroke_desc sd;
    const float line[6] = {0.6f, 0.05f, 0.6f, 0.5f, 0.62f, 0.9f};
    size_t bytes;
    void *file;
    int i;
    CHECK(full);
    hair_density_stroke_desc_init(&sd);
    sd.radius = 0.1f;
    sd.value = 0.0f;
    sd.strength = 1.0f;
    CHECK_OK(hair_density_stroke_begin(full, &sd));
    for (i = 0; i < 5; i++) CHECK_OK(hair_density_stroke_step(full, 0.3f + 0.02f * (float)i, 0.3f, 1.0f));
    CHECK_OK(hair_density_stroke_end(full));
    CHECK_OK(hair_parting_add(full, line, 3, NULL));
    CHECK_OK(hair_update(full));
    bytes = hair_model_save_size(full);
    file = malloc(bytes);
    CHECK(file);
    CHECK_OK(hair_model_save(full, file, bytes, &bytes, NULL, 0));
    CHECK_OK(hair_ctx_desc_for_model(file, bytes, &d, NULL, 0));
    rt = test_ctx_new(&d);
    CHECK(rt);
    CHECK_OK(hair_model_load(rt, file, bytes));
    CHECK_OK(hair_update(rt));
    check_same_model_and_strands(full, rt);
    free(file);
    test_ctx_free(rt);
    test_ctx_free(full);
}

static void runtime_desc_bad_input(void)
{
    hair_ctx_desc d;
    char msg[256];
    static const unsigned char junk[64] = {1, 2, 3};
    CHECK(hair_ctx_desc_for_model(junk, sizeof junk, &d, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK(msg[0] != 0);
    CHECK(hair_ctx_desc_for_model(NULL, 10, &d, msg, sizeof msg) != HAIR_OK);
    CHECK(hair_ctx_desc_for_model(junk, sizeof junk, NULL, NULL, 0) == HAIR_E_ARGUMENT);
    hair_ctx_desc_init(&d);
    d.flags = 2;
    CHECK(hair_ctx_size(&d) == 0 && strstr(hair_ctx_desc_error(&d), "flags"));
    d.flags = 0;
    d.reserved = 1;
    CHECK(hair_ctx_size(&d) == 0 && strstr(hair_ctx_desc_error(&d), "reserved"));
    /* a caller's older, shorter desc (no flags field) still works */
    hair_ctx_desc_init(&d);
    d.struct_size = 32;
    d.flags = 7; /* beyond its struct_size: not read */
    CHECK(hair_ctx_size(&d) > 0);
}

const test_case runtime_tests[] = {
    {"runtime_context_makes_the_same_strands", runtime_context_makes_the_same_strands},
    {"runtime_context_refuses_edits", runtime_context_refuses_edits},
    {"runtime_context_keeps_density_and_partings", runtime_context_keeps_density_and_partings},
    {"runtime_desc_bad_input", runtime_desc_bad_input},
    {NULL, NULL},
};
