/* Bad inputs: every one returns the documented negative code, names the
 * offending field in hair_ctx_message, and leaves the model exactly as it
 * was (hair_model_hash and the strand buffer bytes after another update). */
#include "test.h"

/* ---- the unchanged-model check ---------------------------------------- */

typedef struct snapshot {
    uint64_t hash;
    uint32_t strands, vps;
    size_t bytes;
    float *positions; /* malloc'd copy */
    hair_model_stats stats;
} snapshot;

/* The snapshots of a test, freed at its start so a test that fails early
 * leaks at most one set until the next test. */
#define MAX_SNAPS 4
static snapshot snaps[MAX_SNAPS];
static int snap_used;

static void snaps_reset(void)
{
    int i;
    for (i = 0; i < MAX_SNAPS; i++) {
        free(snaps[i].positions);
        memset(&snaps[i], 0, sizeof snaps[i]);
    }
    snap_used = 0;
}

/* Updates ctx and records its hash and strand buffer. NULL on failure. */
static snapshot *snap_take(hair_ctx *ctx)
{
    hair_strands_view view;
    snapshot *s;
    if (snap_used >= MAX_SNAPS) return NULL;
    if (hair_update(ctx) != HAIR_OK) return NULL;
    s = &snaps[snap_used++];
    hair_strands_get_view(ctx, &view);
    s->hash = hair_model_hash(ctx);
    s->strands = view.strand_count;
    s->vps = view.vertices_per_strand;
    s->bytes = sizeof(float) * 3 * (size_t)view.strand_count * view.vertices_per_strand;
    s->positions = (float *)malloc(s->bytes ? s->bytes : 1);
    if (!s->positions) return NULL;
    if (s->bytes) memcpy(s->positions, view.positions, s->bytes);
    hair_model_get_stats(ctx, &s->stats);
    return s;
}

/* 0 when ctx still matches the snapshot; else writes why. */
static int snap_differs(hair_ctx *ctx, const snapshot *s, char *why, size_t cap)
{
    hair_strands_view view;
    hair_model_stats st;
    uint64_t h = hair_model_hash(ctx);
    hair_result r;
    if (h != s->hash) {
        snprintf(why, cap, "model hash changed");
        return 1;
    }
    r = hair_update(ctx);
    if (r != HAIR_OK) {
        snprintf(why, cap, "hair_update after the failure returned %s", hair_result_str(r));
        return 1;
    }
    if (hair_model_hash(ctx) != s->hash) {
        snprintf(why, cap, "model hash changed by the update after the failure");
        return 1;
    }
    hair_strands_get_view(ctx, &view);
    if (view.strand_count != s->strands || view.vertices_per_strand != s->vps) {
        snprintf(why, cap, "strand buffer %u x %u, was %u x %u", view.strand_count, view.vertices_per_strand, s->strands, s->vps);
        return 1;
    }
    if (s->bytes && memcmp(view.positions, s->positions, s->bytes) != 0) {
        snprintf(why, cap, "strand buffer bytes changed");
        return 1;
    }
    hair_model_get_stats(ctx, &st);
    if (st.clusters != s->stats.clusters || st.leaves != s->stats.leaves || st.strands != s->stats.strands ||
        st.segments != s->stats.segments) {
        snprintf(why, cap, "model stats changed");
        return 1;
    }
    return 0;
}

/* Replaces the context's message with one naming none of the fields
 * checked below, so every message check sees a fresh message. */
static void reset_message(hair_ctx *ctx)
{
    (void)hair_strands_configure(ctx, NULL);
}

/* call must return code, name field in the message and change nothing. */
#define EXPECT_FAIL(ctx, snap, call, code, field)                                                                       \
    do {                                                                                                                 \
        char why_[256];                                                                                                  \
        const char *msg_;                                                                                                \
        hair_result r_;                                                                                                  \
        reset_message(ctx);                                                                                              \
        r_ = (call);                                                                                                     \
        CHECK_MSG(r_ == (code), "%s returned %s, expected %s", #call, hair_result_str(r_), hair_result_str(code));       \
        msg_ = hair_ctx_message(ctx);                                                                                    \
        CHECK_MSG(msg_ && msg_[0], "%s: empty message", #call);                                                         \
        CHECK_MSG(strstr(msg_, (field)) != NULL, "%s: message \"%s\" does not name \"%s\"", #call, msg_, (field));      \
        CHECK_MSG(!snap_differs((ctx), (snap), why_, sizeof why_), "%s: %s", #call, why_);                              \
    } while (0)

/* For const entry points that cannot write a message. */
#define EXPECT_CODE(ctx, snap, call, code)                                                                              \
    do {                                                                                                                 \
        char why_[256];                                                                                                  \
        hair_result r_ = (call);                                                                                         \
        CHECK_MSG(r_ == (code), "%s returned %s, expected %s", #call, hair_result_str(r_), hair_result_str(code));       \
        CHECK_MSG(!snap_differs((ctx), (snap), why_, sizeof why_), "%s: %s", #call, why_);                              \
    } while (0)

/* A leaf and a cluster with children of the example model. */
static hair_cluster example_leaf(const hair_ctx *ctx)
{
    hair_cluster c = hair_cluster_first_root(ctx), ch;
    while ((ch = hair_cluster_first_child(ctx, c)).id) c = ch;
    return c;
}

/* ---- root clusters ------------------------------------------------------ */

static hair_root_desc good_root(void)
{
    hair_root_desc rd;
    hair_root_desc_init(&rd);
    rd.contour.center[0] = 0.5f;
    rd.contour.center[1] = 0.4f;
    rd.contour.radius = 0.1f;
    rd.length = 15.0f;
    return rd;
}

static void error_create_root(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_root_desc rd;
    hair_cluster out;
    snapshot *s;
    int i;
    snaps_reset();
    CHECK(ctx);
    CHECK((s = snap_take(ctx)) != NULL);

    rd = good_root(); rd.contour.center[0] = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "center");
    CHECK(out.id == 0);
    rd = good_root(); rd.contour.center[1] = INFINITY;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "center");
    rd = good_root(); rd.contour.center[0] = -INFINITY;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "center");
    rd = good_root(); rd.contour.center[0] = 1.2f;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "center");
    rd = good_root(); rd.contour.center[1] = -0.01f;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "center");
    rd = good_root(); rd.contour.radius = 0.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "radius");
    rd = good_root(); rd.contour.radius = -0.1f;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "radius");
    rd = good_root(); rd.contour.radius = 0.0f; /* R(theta) = 0.1 > 0 everywhere, but s = 0 */
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) rd.contour.offsets[i] = 0.1f;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "radius");
    rd = good_root(); rd.contour.radius = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "radius");
    rd = good_root(); rd.contour.offsets[5] = -0.1f; /* R(theta_5) = 0 */
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "offsets");
    rd = good_root(); rd.contour.offsets[31] = -0.25f; /* R(theta_31) < 0 */
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "offsets");
    rd = good_root(); rd.contour.offsets[0] = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "offsets");
    rd = good_root(); rd.length = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "length");
    rd = good_root(); rd.length = 0.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "length");
    rd = good_root(); rd.length = -3.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "length");
    rd = good_root(); rd.length = INFINITY;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &out), HAIR_E_ARGUMENT, "length");
    /* the good one works (the checks above are not vacuous) */
    rd = good_root();
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &out));
    CHECK(hair_cluster_valid(ctx, out));
    CHECK(hair_model_hash(ctx) != s->hash);
    snaps_reset();
}

/* ---- subdivision ---------------------------------------------------------- */

static void error_subdivide(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_subdivide_desc sd;
    hair_cluster leaf, parent, tmp, kids[4];
    hair_root_desc rd;
    snapshot *s;
    snaps_reset();
    CHECK(ctx);
    leaf = example_leaf(ctx);
    parent = hair_cluster_first_root(ctx);
    CHECK(leaf.id && parent.id && leaf.id != parent.id);
    /* a stale handle: create and delete a root; that leaves the model as it was */
    {
        uint64_t h0 = hair_model_hash(ctx);
        rd = good_root();
        CHECK_OK(hair_cluster_create_root(ctx, &rd, &tmp));
        CHECK_OK(hair_cluster_delete(ctx, tmp));
        CHECK(!hair_cluster_valid(ctx, tmp));
        CHECK(hair_model_hash(ctx) == h0);
    }
    CHECK((s = snap_take(ctx)) != NULL);

    hair_subdivide_desc_init(&sd); sd.count = 0;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "count");
    hair_subdivide_desc_init(&sd); sd.count = 257;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "count");
    hair_subdivide_desc_init(&sd); sd.rho_scalp = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "rho_scalp");
    hair_subdivide_desc_init(&sd); sd.rho_scalp = 0.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "rho_scalp");
    hair_subdivide_desc_init(&sd); sd.rho_scalp = 5.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "rho_scalp");
    hair_subdivide_desc_init(&sd); sd.rho_world = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "rho_world");
    hair_subdivide_desc_init(&sd); sd.rho_world = 0.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "rho_world");
    hair_subdivide_desc_init(&sd); sd.rho_world = 5.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "rho_world");
    hair_subdivide_desc_init(&sd); sd.relax_iterations = 1001;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, &sd, kids, 4), HAIR_E_ARGUMENT, "relax_iterations");
    hair_subdivide_desc_init(&sd);
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, tmp, &sd, kids, 4), HAIR_E_HANDLE, "handle");
    {
        hair_cluster zero = {0};
        EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, zero, &sd, kids, 4), HAIR_E_HANDLE, "handle");
    }
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, parent, &sd, kids, 4), HAIR_E_STATE, "children");
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, leaf, NULL, kids, 4), HAIR_E_ARGUMENT, "desc");
    /* the same call with good values goes through */
    CHECK_OK(hair_cluster_subdivide(ctx, leaf, &sd, kids, 4));
    CHECK(hair_model_hash(ctx) != s->hash);
    snaps_reset();
}

/* A child whose GC fails validation (normal0 parallel to its first
 * tangent, forced by a huge S_N) must roll the whole subdivision back:
 * clusters, free list and random state. */
static void error_subdivide_rolls_back(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    hair_cluster root, other, c2;
    hair_gc g;
    hair_subdivide_desc sd;
    hair_root_desc rd;
    snapshot *s;
    hair_result r;
    uint32_t k;
    snaps_reset();
    hair_ctx_desc_init(&d);
    d.max_clusters = 64;
    d.max_strands = 2000;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    rd = good_root();
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &root));
    rd.contour.center[0] = 0.8f;
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &other));
    CHECK_OK(hair_cluster_get_gc(ctx, root, &g));
    for (k = 0; k < g.control_points; k++) g.scale_n[k] = 1e4f;
    CHECK_OK(hair_cluster_set_gc(ctx, root, &g));
    CHECK((s = snap_take(ctx)) != NULL);
    hair_subdivide_desc_init(&sd);
    sd.count = 6;
    reset_message(ctx);
    r = hair_cluster_subdivide(ctx, root, &sd, 0, 0);
    CHECK_MSG(r == HAIR_E_ARGUMENT, "subdividing a cluster with S_N = 1e4 returned %s", hair_result_str(r));
    CHECK_MSG(strstr(hair_ctx_message(ctx), "normal0") != NULL, "message \"%s\"", hair_ctx_message(ctx));
    {
        char why[256];
        CHECK_MSG(!snap_differs(ctx, s, why, sizeof why), "after the rolled-back subdivision: %s", why);
    }
    CHECK(hair_cluster_first_child(ctx, root).id == 0);
    /* the pool is intact: a new subdivision elsewhere gives valid, distinct children */
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, other, &sd, 0, 0));
    c2 = hair_cluster_first_child(ctx, other);
    CHECK(hair_cluster_valid(ctx, c2) && c2.id != root.id && c2.id != other.id);
    snaps_reset();
}

/* ---- capacity --------------------------------------------------------------- */

static void error_capacity(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    hair_cluster root, kids[4], extra;
    hair_subdivide_desc sd;
    hair_strand_desc st;
    hair_root_desc rd;
    hair_model_stats ms;
    snapshot *s;
    uint32_t i;
    snaps_reset();
    hair_ctx_desc_init(&d);
    d.max_clusters = 10;
    d.max_strands = 500;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    rd = good_root();
    rd.contour.radius = 0.3f;
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &root));
    hair_subdivide_desc_init(&sd);
    sd.count = 4;
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, kids, 4));
    hair_strand_desc_init(&st);
    st.count = 500;
    CHECK_OK(hair_strands_configure(ctx, &st));
    CHECK((s = snap_take(ctx)) != NULL);
    CHECK(s->strands > 0);
    /* 5 live of 10: 6 more do not fit */
    sd.count = 6;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, kids[0], &sd, 0, 0), HAIR_E_CAPACITY, "clusters");
    sd.count = 200;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, kids[1], &sd, 0, 0), HAIR_E_CAPACITY, "clusters");
    st.count = 501;
    EXPECT_FAIL(ctx, s, hair_strands_configure(ctx, &st), HAIR_E_CAPACITY, "count");
    /* exactly filling the pool works, then a root does not fit */
    sd.count = 5;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[0], &sd, 0, 0));
    hair_model_get_stats(ctx, &ms);
    CHECK(ms.clusters == 10);
    snaps_reset();
    CHECK((s = snap_take(ctx)) != NULL);
    rd.contour.center[0] = 0.2f;
    EXPECT_FAIL(ctx, s, hair_cluster_create_root(ctx, &rd, &extra), HAIR_E_CAPACITY, "clusters");
    CHECK(extra.id == 0);
    sd.count = 1;
    EXPECT_FAIL(ctx, s, hair_cluster_subdivide(ctx, kids[2], &sd, 0, 0), HAIR_E_CAPACITY, "clusters");
    for (i = 1; i < 4; i++) CHECK(hair_cluster_first_child(ctx, kids[i]).id == 0);
    snaps_reset();
}

static void error_example_capacity(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    hair_cluster root;
    hair_subdivide_desc sd;
    hair_example_desc ex;
    hair_root_desc rd;
    snapshot *s;
    snaps_reset();
    hair_ctx_desc_init(&d);
    d.max_clusters = 100;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    rd = good_root();
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &root));
    hair_subdivide_desc_init(&sd);
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, 0, 0));
    CHECK((s = snap_take(ctx)) != NULL);
    CHECK(s->strands > 0);
    hair_example_desc_init(&ex);
    EXPECT_FAIL(ctx, s, hair_example_build(ctx, &ex), HAIR_E_CAPACITY, "max_clusters");
    ex.seed = 99; /* a different seed fails the same way and does not reseed */
    EXPECT_FAIL(ctx, s, hair_example_build(ctx, &ex), HAIR_E_CAPACITY, "max_clusters");
    hair_example_desc_init(&ex);
    ex.strands = 20001;
    ex.roots = 2;
    ex.children = 2;
    EXPECT_FAIL(ctx, s, hair_example_build(ctx, &ex), HAIR_E_CAPACITY, "strands");
    snaps_reset();
}

/* ---- strands -------------------------------------------------------------- */

static void error_strands_configure(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_strand_desc sd, cur, alt;
    snapshot *s;
    snaps_reset();
    CHECK(ctx);
    CHECK((s = snap_take(ctx)) != NULL);
    hair_strands_get_desc(ctx, &cur);
    /* every bad desc also carries valid changes, so a partly applied
     * call would show in the hash */
    alt = cur;
    alt.count = cur.count / 2;
    alt.segments = 12;
    alt.tip_variation = 0.5f;
    alt.sampling = HAIR_SAMPLING_AREA;
    sd = alt; sd.count = 20001;
    EXPECT_FAIL(ctx, s, hair_strands_configure(ctx, &sd), HAIR_E_CAPACITY, "count");
    sd = alt; sd.segments = 0;
    EXPECT_FAIL(ctx, s, hair_strands_configure(ctx, &sd), HAIR_E_ARGUMENT, "segments");
    sd = alt; sd.segments = 65;
    EXPECT_FAIL(ctx, s, hair_strands_configure(ctx, &sd), HAIR_E_ARGUMENT, "segments");
    sd = alt; sd.tip_variation = -0.1f;
    EXPECT_FAIL(ctx, s, hair_strands_configure(ctx, &sd), HAIR_E_ARGUMENT, "tip_variation");
    sd = alt; sd.tip_variation = 1.5f;
    EXPECT_FAIL(ctx, s, hair_strands_configure(ctx, &sd), HAIR_E_ARGUMENT, "tip_variation");
    sd = alt; sd.tip_variation = NAN;
    EXPECT_FAIL(ctx, s, hair_strands_configure(ctx, &sd), HAIR_E_ARGUMENT, "tip_variation");
    sd = alt; sd.sampling = 7;
    EXPECT_FAIL(ctx, s, hair_strands_configure(ctx, &sd), HAIR_E_ARGUMENT, "sampling");
    /* the current settings are accepted again, and the model is the same */
    {
        char why[256];
        CHECK_OK(hair_strands_configure(ctx, &cur));
        CHECK_MSG(!snap_differs(ctx, s, why, sizeof why), "re-applying the settings: %s", why);
    }
    sd = alt;
    CHECK_OK(hair_strands_configure(ctx, &sd));
    CHECK(hair_model_hash(ctx) != s->hash);
    snaps_reset();
}

/* ---- GC parameters ---------------------------------------------------------- */

static void error_set_gc(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_cluster leaf;
    hair_gc g0, g1, g;
    snapshot *s;
    uint32_t k;
    int c;
    snaps_reset();
    CHECK(ctx);
    leaf = example_leaf(ctx);
    CHECK_OK(hair_cluster_get_gc(ctx, leaf, &g0));
    CHECK((s = snap_take(ctx)) != NULL);
    /* every bad GC also carries valid changes, so a partly applied call
     * would show in the hash */
    g1 = g0;
    for (k = 0; k < g1.control_points; k++) {
        g1.points[k][0] += 0.05f * (float)k;
        g1.radius[k] *= 1.1f;
        g1.scale_n[k] = 1.2f;
        g1.scale_b[k] = 0.9f;
        g1.twist[k] += 0.3f;
    }

    g = g1; g.points[3][1] = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "points[");
    g = g1; g.points[0][2] = INFINITY;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "points[");
    g = g1; g.radius[2] = 0.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "radius");
    g = g1; g.radius[0] = -1.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "radius");
    g = g1; g.offsets[4][7] = -g.radius[4] - 0.01f; /* R(theta_7, t_4) < 0 */
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "offsets");
    g = g1; g.scale_n[1] = -1.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "scale_n");
    g = g1; g.scale_b[g.control_points - 1] = 0.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "scale_b");
    g = g1; g.twist[4] = INFINITY;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "twist");
    g = g1; g.twist[2] = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "twist");
    /* the first tangent of the Catmull-Rom skeleton is along P1 - P0 */
    g = g1;
    for (c = 0; c < 3; c++) g.normal0[c] = 2.5f * (g.points[1][c] - g.points[0][c]);
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "normal0");
    g = g1;
    for (c = 0; c < 3; c++) g.normal0[c] = -(g.points[1][c] - g.points[0][c]);
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "normal0");
    g = g1; g.normal0[0] = g.normal0[1] = g.normal0[2] = 0.0f;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "normal0");
    g = g1; g.normal0[1] = NAN;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "normal0");
    g = g1; memcpy(g.points[3], g.points[2], sizeof g.points[3]);
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "points[");
    g = g1; g.struct_size -= 4;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "struct_size");
    g = g1; g.struct_size = 0;
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, &g), HAIR_E_ARGUMENT, "struct_size");
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, leaf, NULL), HAIR_E_ARGUMENT, "gc");
    /* the unmodified GC is accepted and changes nothing */
    {
        char why[256];
        g = g0;
        CHECK_OK(hair_cluster_set_gc(ctx, leaf, &g));
        CHECK_MSG(!snap_differs(ctx, s, why, sizeof why), "setting the same GC: %s", why);
    }
    /* the valid changes alone are accepted and do change the model */
    g = g1;
    CHECK_OK(hair_cluster_set_gc(ctx, leaf, &g));
    CHECK(hair_model_hash(ctx) != s->hash);
    snaps_reset();
}

/* ---- scalp -------------------------------------------------------------------- */

static void error_scalp_grid(void)
{
    static float big[HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID * 3 * 2];
    hair_ctx *ctx = test_ctx_example(1);
    float grid[9 * 9 * 3];
    uint32_t cols, rows, i;
    snapshot *s;
    snaps_reset();
    CHECK(ctx);
    CHECK_OK(hair_scalp_get_grid(ctx, &cols, &rows, grid, 9 * 9 * 3));
    CHECK(cols == 9 && rows == 9);
    for (i = 0; i < sizeof big / sizeof big[0]; i++) big[i] = (float)(i % 97) * 0.1f;
    CHECK((s = snap_take(ctx)) != NULL);
    EXPECT_FAIL(ctx, s, hair_scalp_set_grid(ctx, 2, 2, grid), HAIR_E_ARGUMENT, "grid");
    EXPECT_FAIL(ctx, s, hair_scalp_set_grid(ctx, 33, 3, big), HAIR_E_ARGUMENT, "grid");
    EXPECT_FAIL(ctx, s, hair_scalp_set_grid(ctx, 3, 33, big), HAIR_E_ARGUMENT, "grid");
    EXPECT_FAIL(ctx, s, hair_scalp_set_grid(ctx, 9, 2, grid), HAIR_E_ARGUMENT, "grid");
    grid[3 * 40 + 1] = NAN;
    EXPECT_FAIL(ctx, s, hair_scalp_set_grid(ctx, 9, 9, grid), HAIR_E_ARGUMENT, "point");
    grid[3 * 40 + 1] = 1.0f;
    grid[3 * 80 + 2] = -INFINITY;
    EXPECT_FAIL(ctx, s, hair_scalp_set_grid(ctx, 9, 9, grid), HAIR_E_ARGUMENT, "point");
    EXPECT_FAIL(ctx, s, hair_scalp_set_grid(ctx, 9, 9, NULL), HAIR_E_ARGUMENT, "points");
    /* restoring the exact grid is not an error and keeps the model */
    {
        char why[256];
        CHECK_OK(hair_scalp_get_grid(ctx, &cols, &rows, grid, 9 * 9 * 3));
        CHECK_OK(hair_scalp_set_grid(ctx, 9, 9, grid));
        CHECK_MSG(!snap_differs(ctx, s, why, sizeof why), "setting the same grid: %s", why);
    }
    snaps_reset();
}

/* ---- contexts ----------------------------------------------------------------- */

static void error_ctx_size_and_init(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx = (hair_ctx *)&d;
    size_t bytes;
    void *mem;
    hair_ctx_desc_init(&d);
    d.control_points = 3;
    CHECK(hair_ctx_size(&d) == 0);
    d.control_points = 17;
    CHECK(hair_ctx_size(&d) == 0);
    d.control_points = 4;
    CHECK(hair_ctx_size(&d) > 0);
    d.control_points = 16;
    CHECK(hair_ctx_size(&d) > 0);
    CHECK(hair_ctx_size(NULL) == 0);
    hair_ctx_desc_init(&d);
    d.max_clusters = 65536;
    CHECK(hair_ctx_size(&d) == 0);
    hair_ctx_desc_init(&d);
    d.max_segments = HAIR_MAX_SEGMENTS + 1;
    CHECK(hair_ctx_size(&d) == 0);
    hair_ctx_desc_init(&d);
    d.struct_size = 0;
    CHECK(hair_ctx_size(&d) == 0);

    hair_ctx_desc_init(&d);
    d.max_clusters = 32;
    d.max_strands = 100;
    bytes = hair_ctx_size(&d);
    CHECK(bytes > 256);
    mem = malloc(bytes);
    CHECK(mem);
    CHECK(hair_ctx_init(&d, mem, bytes - 2 * 64 - 1, &ctx) == HAIR_E_MEMORY);
    CHECK(ctx == NULL);
    ctx = (hair_ctx *)&d;
    CHECK(hair_ctx_init(&d, mem, 16, &ctx) == HAIR_E_MEMORY);
    CHECK(ctx == NULL);
    CHECK(hair_ctx_init(&d, mem, 0, &ctx) == HAIR_E_MEMORY);
    d.control_points = 3;
    CHECK(hair_ctx_init(&d, mem, bytes, &ctx) == HAIR_E_ARGUMENT);
    CHECK(ctx == NULL);
    d.control_points = 0;
    CHECK(hair_ctx_init(&d, NULL, bytes, &ctx) == HAIR_E_ARGUMENT);
    CHECK(hair_ctx_init(&d, mem, bytes, NULL) == HAIR_E_ARGUMENT);
    /* the advertised size is enough */
    CHECK_OK(hair_ctx_init(&d, mem, bytes, &ctx));
    CHECK(ctx != NULL);
    CHECK(hair_ctx_message(ctx)[0] == '\0');
    free(mem);

    /* at any alignment: hair_ctx_size bytes suffice, and a smaller block
     * is either refused or used without writing past its end */
    {
        enum { CANARY = 256 };
        unsigned char *block = (unsigned char *)malloc(bytes + 64 + CANARY);
        size_t off, less, i;
        CHECK(block);
        for (off = 0; off < 64; off += 7) {
            for (less = 0; less <= 128; less += (less < 70 ? 1 : 29)) {
                size_t b = bytes - less;
                hair_result r;
                memset(block, 0xA5, bytes + 64 + CANARY);
                r = hair_ctx_init(&d, block + off, b, &ctx);
                if (less == 0) CHECK_MSG(r == HAIR_OK, "offset %u: hair_ctx_size bytes refused (%s)", (unsigned)off, hair_result_str(r));
                CHECK_MSG(r == HAIR_OK || r == HAIR_E_MEMORY, "offset %u bytes %u: %s", (unsigned)off, (unsigned)b, hair_result_str(r));
                for (i = off + b; i < bytes + 64 + CANARY; i++)
                    if (block[i] != 0xA5) break;
                if (i < bytes + 64 + CANARY) {
                    free(block);
                    CHECK_MSG(0, "offset %u, %u bytes given: byte %u past the end written (init %s)", (unsigned)off, (unsigned)b,
                              (unsigned)(i - off - b), hair_result_str(r));
                }
            }
        }
        free(block);
    }
}

/* ---- stale handles -------------------------------------------------------------- */

static void error_stale_handles(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_cluster stale, zero = {0}, bogus;
    hair_root_desc rd;
    hair_gc g;
    hair_scalp_contour sc;
    hair_cluster_info info;
    float p[3] = {0, 0, 0}, frame[12], t, dist;
    snapshot *s;
    snaps_reset();
    CHECK(ctx);
    rd = good_root();
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &stale));
    CHECK_OK(hair_cluster_get_gc(ctx, stale, &g));
    CHECK_OK(hair_cluster_delete(ctx, stale));
    bogus.id = 0xFFFFFFFFu;
    CHECK((s = snap_take(ctx)) != NULL);
    EXPECT_CODE(ctx, s, hair_cluster_get_gc(ctx, stale, &g), HAIR_E_HANDLE);
    EXPECT_CODE(ctx, s, hair_cluster_get_gc(ctx, zero, &g), HAIR_E_HANDLE);
    EXPECT_CODE(ctx, s, hair_cluster_get_scalp_contour(ctx, stale, &sc), HAIR_E_HANDLE);
    EXPECT_CODE(ctx, s, hair_cluster_get_info(ctx, stale, &info), HAIR_E_HANDLE);
    EXPECT_CODE(ctx, s, hair_cluster_eval(ctx, stale, 0.5f, 1.0f, 0.5f, p), HAIR_E_HANDLE);
    EXPECT_CODE(ctx, s, hair_cluster_eval(ctx, bogus, 0.5f, 1.0f, 0.5f, p), HAIR_E_HANDLE);
    EXPECT_CODE(ctx, s, hair_cluster_eval_frame(ctx, stale, 0.5f, frame), HAIR_E_HANDLE);
    EXPECT_CODE(ctx, s, hair_cluster_closest_point(ctx, stale, p, &t, &dist), HAIR_E_HANDLE);
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, stale, &g), HAIR_E_HANDLE, "handle");
    EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, bogus, &g), HAIR_E_HANDLE, "handle");
    EXPECT_FAIL(ctx, s, hair_cluster_delete(ctx, stale), HAIR_E_HANDLE, "handle");
    EXPECT_FAIL(ctx, s, hair_cluster_delete(ctx, zero), HAIR_E_HANDLE, "handle");
    EXPECT_FAIL(ctx, s, hair_cluster_delete_children(ctx, stale), HAIR_E_HANDLE, "handle");
    /* a handle made stale by deleting its parent */
    {
        hair_cluster root = hair_cluster_first_root(ctx), child = hair_cluster_first_child(ctx, root);
        hair_cluster grand = hair_cluster_first_child(ctx, child);
        CHECK(grand.id);
        CHECK_OK(hair_cluster_delete_children(ctx, root));
        snaps_reset();
        CHECK((s = snap_take(ctx)) != NULL);
        EXPECT_FAIL(ctx, s, hair_cluster_set_gc(ctx, grand, &g), HAIR_E_HANDLE, "handle");
        EXPECT_FAIL(ctx, s, hair_cluster_delete(ctx, child), HAIR_E_HANDLE, "handle");
        EXPECT_CODE(ctx, s, hair_cluster_eval(ctx, grand, 0.0f, 0.0f, 0.0f, p), HAIR_E_HANDLE);
    }
    snaps_reset();
}

/* ---- update state ------------------------------------------------------------------ */

static void error_update_state(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_subdivide_desc sd;
    hair_cluster leaf;
    uint32_t n, n2;
    snapshot *s;
    char why[256], before[300];
    snaps_reset();
    CHECK(ctx);
    leaf = example_leaf(ctx);
    CHECK((s = snap_take(ctx)) != NULL);
    hair_subdivide_desc_init(&sd);

    /* outside an update, hair_update_range has nothing to work on */
    CHECK(hair_update_range(ctx, 0, 1) == HAIR_E_STATE);
    CHECK(hair_update_finish(ctx) == HAIR_E_STATE);

    CHECK_OK(hair_update_prepare(ctx, &n));
    CHECK(n == s->strands);
    reset_message(ctx); /* not allowed inside an update either: a STATE message */
    CHECK(hair_update_prepare(ctx, &n2) == HAIR_E_STATE);
    reset_message(ctx);
    CHECK(hair_cluster_subdivide(ctx, leaf, &sd, 0, 0) == HAIR_E_STATE);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "update") != NULL, "message \"%s\"", hair_ctx_message(ctx));
    CHECK(hair_cluster_first_child(ctx, leaf).id == 0);
    CHECK(hair_model_hash(ctx) == s->hash);
    /* hair_update_range: the range must lie in [0, strand_count), and it
     * never writes the message */
    reset_message(ctx);
    snprintf(before, sizeof before, "%s", hair_ctx_message(ctx));
    CHECK(hair_update_range(ctx, n, 1) == HAIR_E_ARGUMENT);
    CHECK(hair_update_range(ctx, n + 1, 0) == HAIR_E_ARGUMENT);
    CHECK(hair_update_range(ctx, 0, n + 1) == HAIR_E_ARGUMENT);
    CHECK(hair_update_range(ctx, n - 1, 2) == HAIR_E_ARGUMENT);
    CHECK(hair_update_range(ctx, 0xFFFFFFFFu, 2) == HAIR_E_ARGUMENT);
    CHECK(hair_update_range(ctx, 1, 0xFFFFFFFFu) == HAIR_E_ARGUMENT);
    CHECK(strcmp(before, hair_ctx_message(ctx)) == 0);
    CHECK_OK(hair_update_range(ctx, n, 0));
    CHECK_OK(hair_update_range(ctx, 0, n));
    CHECK_OK(hair_update_finish(ctx));
    CHECK_MSG(!snap_differs(ctx, s, why, sizeof why), "after the refused calls inside an update: %s", why);
    /* and after finish the subdivision is allowed again */
    CHECK_OK(hair_cluster_subdivide(ctx, leaf, &sd, 0, 0));
    snaps_reset();
}

const test_case error_tests[] = {
    {"error_create_root", error_create_root},
    {"error_subdivide", error_subdivide},
    {"error_subdivide_rolls_back", error_subdivide_rolls_back},
    {"error_capacity", error_capacity},
    {"error_example_capacity", error_example_capacity},
    {"error_strands_configure", error_strands_configure},
    {"error_set_gc", error_set_gc},
    {"error_scalp_grid", error_scalp_grid},
    {"error_ctx_size_and_init", error_ctx_size_and_init},
    {"error_stale_handles", error_stale_handles},
    {"error_update_state", error_update_state},
    {NULL, NULL},
};
