/* Partings (parting.c) and the ownership they constrain (owner.c): no
 * strand is owned across one, hand-computed crossings, subdivision keeps
 * the children on their side, a new parting regenerates only the leaves
 * whose strands it moves, bad input is refused by field and value,
 * every change undoes byte-exactly, and partings survive a save. */
#include "test.h"

/* The reference crossing: segments ab and cd cross properly (each one's
 * ends strictly on two sides of the other's line), in double. */
static int segments_cross(const double a[2], const double b[2], const double c[2], const double d[2])
{
    double o1 = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    double o2 = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
    double o3 = (d[0] - c[0]) * (a[1] - c[1]) - (d[1] - c[1]) * (a[0] - c[0]);
    double o4 = (d[0] - c[0]) * (b[1] - c[1]) - (d[1] - c[1]) * (b[0] - c[0]);
    return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

/* Does the scalp segment p-q cross any of the model's partings? */
static int crosses_any(const hair_ctx *ctx, const float p[2], const float q[2])
{
    float uv[2 * HAIR_MAX_PARTING_POINTS];
    uint32_t i;
    int32_t k, n;
    double a[2], b[2];
    a[0] = p[0], a[1] = p[1], b[0] = q[0], b[1] = q[1];
    for (i = 0; i < hair_parting_count(ctx); i++) {
        n = hair_parting_get(ctx, i, uv, HAIR_MAX_PARTING_POINTS);
        for (k = 1; k < n; k++) {
            double c[2], d[2];
            c[0] = uv[2 * k - 2], c[1] = uv[2 * k - 1], d[0] = uv[2 * k], d[1] = uv[2 * k + 1];
            if (segments_cross(a, b, c, d)) return 1;
        }
    }
    return 0;
}

/* Strands whose root-to-owner-centre segment crosses a parting. */
static uint32_t owned_across(const hair_ctx *ctx)
{
    hair_strands_view v;
    uint32_t i, n = 0;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        hair_scalp_contour sc;
        if (hair_strand_get_info(ctx, i, &si) != HAIR_OK || hair_cluster_get_scalp_contour(ctx, si.owner, &sc) != HAIR_OK) return UINT32_MAX;
        n += (uint32_t)crosses_any(ctx, si.root_uv, sc.center);
    }
    return n;
}

static const float centre_line[] = {0.5f, 0.0f, 0.5f, 0.35f, 0.52f, 0.7f, 0.5f, 1.0f};
static const float swoop[] = {0.15f, 0.3f, 0.3f, 0.22f, 0.45f, 0.25f, 0.6f, 0.4f, 0.7f, 0.62f};

static void parting_crossings_by_hand(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    const float vert[] = {0.5f, 0.2f, 0.5f, 0.5f, 0.5f, 0.8f};
    const float zig[] = {0.1f, 0.2f, 0.2f, 0.6f, 0.3f, 0.2f};
    uint32_t idx = 99;
    CHECK(ctx);
    CHECK(hair_parting_between(ctx, 0.4f, 0.5f, 0.6f, 0.5f) == HAIR_E_NOT_FOUND); /* none yet */
    CHECK_OK(hair_parting_add(ctx, vert, 3, &idx));
    CHECK(idx == 0 && hair_parting_count(ctx) == 1);
    CHECK(hair_parting_between(ctx, 0.4f, 0.3f, 0.6f, 0.35f) == 0);  /* across the first edge */
    CHECK(hair_parting_between(ctx, 0.4f, 0.5f, 0.6f, 0.5f) == 0);   /* through the middle vertex */
    CHECK(hair_parting_between(ctx, 0.6f, 0.7f, 0.4f, 0.75f) == 0);  /* either way round */
    CHECK(hair_parting_between(ctx, 0.4f, 0.1f, 0.6f, 0.1f) == HAIR_E_NOT_FOUND); /* below its end */
    CHECK(hair_parting_between(ctx, 0.4f, 0.9f, 0.6f, 0.85f) == HAIR_E_NOT_FOUND); /* above it */
    CHECK(hair_parting_between(ctx, 0.3f, 0.3f, 0.45f, 0.7f) == HAIR_E_NOT_FOUND); /* on one side */
    CHECK(hair_parting_between(ctx, 0.5f, 0.3f, 0.6f, 0.3f) == HAIR_E_NOT_FOUND);  /* ends on it */
    CHECK(hair_parting_between(ctx, 0.5f, 0.1f, 0.5f, 0.9f) == HAIR_E_NOT_FOUND);  /* along it */
    CHECK(hair_parting_between(ctx, NAN, 0.1f, 0.5f, 0.9f) == HAIR_E_ARGUMENT);
    /* a V of its own: a segment crossing both arms crosses it, one inside
     * the V or beside it does not; the second of two partings is named
     * when only it is crossed */
    CHECK_OK(hair_parting_add(ctx, zig, 3, &idx));
    CHECK(idx == 1);
    CHECK(hair_parting_between(ctx, 0.105f, 0.25f, 0.295f, 0.25f) == 1);
    CHECK(hair_parting_between(ctx, 0.105f, 0.25f, 0.2f, 0.25f) == 1);
    CHECK(hair_parting_between(ctx, 0.15f, 0.3f, 0.25f, 0.3f) == HAIR_E_NOT_FOUND);
    CHECK(hair_parting_between(ctx, 0.3f, 0.25f, 0.45f, 0.25f) == HAIR_E_NOT_FOUND);
    CHECK(hair_parting_between(ctx, 0.45f, 0.3f, 0.55f, 0.3f) == 0);
    CHECK(hair_parting_between(ctx, 0.15f, 0.3f, 0.55f, 0.3f) == 0); /* both: the first is named */
    {
        float back[6];
        CHECK(hair_parting_get(ctx, 1, back, 3) == 3 && !memcmp(back, zig, sizeof zig));
        CHECK(hair_parting_get(ctx, 1, NULL, 0) == 3);
        CHECK(hair_parting_get(ctx, 1, back, 2) == HAIR_E_CAPACITY);
        CHECK(hair_parting_get(ctx, 2, back, 3) == HAIR_E_ARGUMENT);
    }
}

static void parting_refused_by_field(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    float uv[2 * (HAIR_MAX_PARTING_POINTS + 1)];
    uint64_t h;
    uint32_t i;
    CHECK(ctx);
    for (i = 0; i < 2 * (HAIR_MAX_PARTING_POINTS + 1); i++) uv[i] = 0.2f + 0.6f * (float)(i % 7) / 7.0f;
    CHECK_OK(hair_parting_add(ctx, uv, 4, NULL));
    h = hair_model_hash(ctx);
    uv[5] = NAN;
    CHECK(hair_parting_add(ctx, uv, 4, NULL) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "hair_parting_add: uv[5] (point 2, v) = nan must be finite and in [0, 1]") != NULL, "message: %s",
              hair_ctx_message(ctx));
    uv[5] = 1.25f;
    CHECK(hair_parting_set(ctx, 0, uv, 4) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "hair_parting_set: uv[5] (point 2, v) = 1.25") != NULL);
    uv[5] = -0.5f;
    CHECK(hair_parting_add(ctx, uv, 4, NULL) == HAIR_E_ARGUMENT);
    uv[5] = 0.5f;
    CHECK(hair_parting_add(ctx, uv, 1, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "points = 1 must be in 2..64") != NULL);
    CHECK(hair_parting_add(ctx, uv, HAIR_MAX_PARTING_POINTS + 1, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "points = 65 must be in 2..64") != NULL);
    CHECK(hair_parting_add(ctx, NULL, 4, NULL) == HAIR_E_ARGUMENT);
    CHECK(hair_parting_set(ctx, 1, uv, 4) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "index = 1, the model has 1 parting") != NULL);
    CHECK(hair_parting_remove(ctx, 7) == HAIR_E_ARGUMENT);
    CHECK(hair_model_hash(ctx) == h);
    for (i = 1; i < HAIR_MAX_PARTINGS; i++) CHECK_OK(hair_parting_add(ctx, uv, 2 + i % 5, NULL));
    CHECK(hair_parting_add(ctx, uv, 3, NULL) == HAIR_E_CAPACITY);
    CHECK(strstr(hair_ctx_message(ctx), "the model has 16 partings") != NULL);
    /* a full-length parting is fine */
    CHECK_OK(hair_parting_remove(ctx, 3));
    CHECK_OK(hair_parting_add(ctx, uv, HAIR_MAX_PARTING_POINTS, NULL));
    CHECK(hair_parting_get(ctx, HAIR_MAX_PARTINGS - 1, NULL, 0) == HAIR_MAX_PARTING_POINTS);
}

/* The property: no strand is owned by a leaf whose centre is across a
 * parting; without the partings the same model has many such strands
 * (the check can fail), and the partings cost little hair. */
static void parting_ownership_never_crosses(void)
{
    hair_ctx *ctx = test_ctx_example_sized(11, 10000, 12);
    hair_model_stats before, after;
    uint32_t across_before, across;
    CHECK(ctx);
    hair_model_get_stats(ctx, &before);
    CHECK_OK(hair_parting_add(ctx, centre_line, 4, NULL));
    CHECK_OK(hair_parting_add(ctx, swoop, 5, NULL));
    across_before = owned_across(ctx); /* the strands are still those of no partings */
    CHECK_OK(hair_update(ctx));
    across = owned_across(ctx);
    hair_model_get_stats(ctx, &after);
    printf("  parting: %u of %u strands were owned across the partings, %u now; %u strands grow\n", across_before, before.owned_strands, across,
           after.owned_strands);
    CHECK_MSG(across_before > 100, "only %u strands were owned across the lines before", across_before);
    CHECK_MSG(across == 0, "%u strands are owned across a parting", across);
    CHECK(after.owned_strands > before.owned_strands * 97 / 100);
    /* removing them gives the paper's ownership back, bit for bit */
    CHECK_OK(hair_parting_remove(ctx, 1));
    CHECK_OK(hair_parting_remove(ctx, 0));
    CHECK_OK(hair_update(ctx));
    hair_model_get_stats(ctx, &after);
    CHECK(after.owned_strands == before.owned_strands && owned_across(ctx) == 0);
}

/* Subdivision keeps every child on the side of the partings it starts on:
 * relaxed centres are the unrelaxed ones moved without crossing. */
static void parting_subdivision_keeps_sides(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_subdivide_desc sd;
    hair_cluster root, kids0[24], kids1[24];
    float c0[24][2], moved = 0;
    int i;
    CHECK(ctx);
    root = test_root_at(ctx, 0.5f, 0.5f, 0.3f, 15.0f);
    CHECK(root.id);
    CHECK_OK(hair_parting_add(ctx, centre_line, 4, NULL));
    hair_subdivide_desc_init(&sd);
    sd.count = 24;
    sd.relax_iterations = 0;
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, kids0, 24));
    for (i = 0; i < 24; i++) {
        hair_scalp_contour sc;
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids0[i], &sc));
        c0[i][0] = sc.center[0];
        c0[i][1] = sc.center[1];
    }
    CHECK_OK(hair_undo(ctx)); /* the random state too: the same samples again */
    sd.relax_iterations = 300;
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, kids1, 24));
    for (i = 0; i < 24; i++) {
        hair_scalp_contour sc;
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids1[i], &sc));
        CHECK_MSG(!crosses_any(ctx, c0[i], sc.center), "child %d moved across the parting: (%g, %g) -> (%g, %g)", i, (double)c0[i][0],
                  (double)c0[i][1], (double)sc.center[0], (double)sc.center[1]);
        CHECK(sc.center[0] >= 0 && sc.center[0] <= 1 && sc.center[1] >= 0 && sc.center[1] <= 1);
        moved += fabsf(sc.center[0] - c0[i][0]) + fabsf(sc.center[1] - c0[i][1]);
    }
    CHECK(moved > 0.05f); /* the relaxation did move them */
    CHECK_OK(hair_update(ctx));
    CHECK(owned_across(ctx) == 0);
}

/* A parting added to an updated model regenerates the leaves whose
 * strands it moves to another owner, and those alone (owner.c keeps the
 * others' strands, moved to their new place): fewer strands than the
 * model's are regenerated, yet the buffer is, to the bit, the one a whole
 * regeneration of the same model makes in another context. */
static void parting_regenerates_changed_owners(void)
{
    hair_ctx *ctx = test_ctx_example_sized(11, 10000, 12), *other = test_ctx_new(NULL);
    hair_strands_view a, b;
    hair_model_stats st;
    unsigned char *buf;
    size_t n, w;
    uint32_t count, pending;
    char msg[256];
    CHECK(ctx && other);
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_parting_add(ctx, swoop, 5, NULL));
    CHECK_OK(hair_update_prepare(ctx, &count));
    pending = hair_update_pending(ctx);
    CHECK_OK(hair_update_range(ctx, 0, count));
    CHECK_OK(hair_update_finish(ctx));
    hair_model_get_stats(ctx, &st);
    printf("  parting: %u of %u strands regenerated for a new parting\n", pending, st.owned_strands);
    CHECK_MSG(pending > 0 && pending < st.owned_strands / 2, "%u of %u strands regenerated", pending, st.owned_strands);
    CHECK(owned_across(ctx) == 0);
    n = hair_model_save_size(ctx);
    buf = (unsigned char *)malloc(n);
    CHECK(buf && hair_model_save(ctx, buf, n, &w, msg, sizeof msg) == HAIR_OK);
    CHECK_OK(hair_model_load(other, buf, n));
    free(buf);
    CHECK_OK(hair_update(other));
    hair_strands_get_view(ctx, &a);
    hair_strands_get_view(other, &b);
    CHECK(a.strand_count == b.strand_count && a.vertices_per_strand == b.vertices_per_strand);
    CHECK_MSG(!memcmp(a.positions, b.positions, sizeof(float) * 3 * a.strand_count * a.vertices_per_strand),
              "the strands after the parting differ from a whole regeneration's");
}

/* Every change of the partings is one undo step, byte-exact both ways,
 * the strands too. */
static void parting_undo_byte_exact(void)
{
    hair_ctx *ctx = test_ctx_example_sized(2, 4000, 10);
    hair_strands_view v;
    uint64_t h[4];
    float *pos[4];
    size_t bytes[4];
    float moved[8];
    int i;
    CHECK(ctx);
    memcpy(moved, centre_line, sizeof moved);
    moved[2] = 0.4f;
    for (i = 0; i < 4; i++) {
        if (i == 1) CHECK_OK(hair_parting_add(ctx, centre_line, 4, NULL));
        if (i == 2) CHECK_OK(hair_parting_set(ctx, 0, moved, 4));
        if (i == 3) CHECK_OK(hair_parting_remove(ctx, 0));
        CHECK_OK(hair_update(ctx));
        h[i] = hair_model_hash(ctx);
        hair_strands_get_view(ctx, &v);
        bytes[i] = sizeof(float) * 3 * v.strand_count * v.vertices_per_strand;
        pos[i] = (float *)malloc(bytes[i] + 1);
        CHECK(pos[i]);
        memcpy(pos[i], v.positions, bytes[i]);
    }
    CHECK(h[1] != h[0] && h[2] != h[1] && h[3] == h[0]);
    CHECK(hair_parting_set(ctx, 0, moved, 4) == HAIR_E_ARGUMENT); /* none left to set */
    for (i = 2; i >= 0; i--) {
        CHECK_OK(hair_undo(ctx));
        CHECK_MSG(hair_model_hash(ctx) == h[i], "undo to state %d: hash differs", i);
        CHECK_OK(hair_update(ctx));
        hair_strands_get_view(ctx, &v);
        CHECK(sizeof(float) * 3 * v.strand_count * v.vertices_per_strand == bytes[i] && !memcmp(v.positions, pos[i], bytes[i]));
    }
    for (i = 1; i <= 3; i++) {
        CHECK_OK(hair_redo(ctx));
        CHECK(hair_model_hash(ctx) == h[i]);
        CHECK_OK(hair_update(ctx));
        hair_strands_get_view(ctx, &v);
        CHECK(sizeof(float) * 3 * v.strand_count * v.vertices_per_strand == bytes[i] && !memcmp(v.positions, pos[i], bytes[i]));
    }
    /* setting the points it has is no step */
    CHECK_OK(hair_undo(ctx));
    CHECK_OK(hair_parting_set(ctx, 0, moved, 4));
    {
        hair_undo_state us;
        hair_undo_get_state(ctx, &us);
        CHECK(us.redo_steps == 1);
    }
    for (i = 0; i < 4; i++) free(pos[i]);
}

/* Partings are saved (a PART chunk) and load back; damaged values are
 * refused by offset and field. */
static void parting_saved_and_loaded(void)
{
    hair_ctx *ctx = test_ctx_example_sized(4, 3000, 10), *other = test_ctx_new(NULL);
    size_t n, w, at;
    unsigned char *b;
    char msg[256];
    float back[10];
    CHECK(ctx && other);
    CHECK_OK(hair_parting_add(ctx, centre_line, 4, NULL));
    CHECK_OK(hair_parting_add(ctx, swoop, 5, NULL));
    n = hair_model_save_size(ctx);
    b = (unsigned char *)malloc(n);
    CHECK(b && hair_model_save(ctx, b, n, &w, msg, sizeof msg) == HAIR_OK && w == n);
    CHECK_OK(hair_model_load(other, b, n));
    CHECK(hair_model_hash(other) == hair_model_hash(ctx) && hair_parting_count(other) == 2);
    CHECK(hair_parting_get(other, 1, back, 5) == 5 && !memcmp(back, swoop, sizeof swoop));
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_update(other));
    {
        hair_strands_view a, c;
        hair_strands_get_view(ctx, &a);
        hair_strands_get_view(other, &c);
        CHECK(a.strand_count == c.strand_count && !memcmp(a.positions, c.positions, sizeof(float) * 3 * a.strand_count * a.vertices_per_strand));
    }
    /* the probe reads it; a reader without partings would refuse it by name */
    for (at = 0; at + 4 <= n && memcmp(b + at, "PART", 4); at++) {}
    CHECK(at + 4 <= n);
    CHECK_OK(hair_model_probe(b, n, NULL, msg, sizeof msg));
    /* every truncated prefix around the chunk fails cleanly */
    for (w = at - 8; w < at + 64; w++) CHECK(hair_model_probe(b, w, NULL, msg, sizeof msg) == HAIR_E_FORMAT);
    free(b);
}

const test_case parting_tests[] = {
    {"parting_crossings_by_hand", parting_crossings_by_hand},
    {"parting_refused_by_field", parting_refused_by_field},
    {"parting_ownership_never_crosses", parting_ownership_never_crosses},
    {"parting_subdivision_keeps_sides", parting_subdivision_keeps_sides},
    {"parting_regenerates_changed_owners", parting_regenerates_changed_owners},
    {"parting_undo_byte_exact", parting_undo_byte_exact},
    {"parting_saved_and_loaded", parting_saved_and_loaded},
    {NULL, NULL},
};
