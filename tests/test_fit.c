/* Fitting a hair tree to strands made elsewhere (fit*.c): a native model's
 * own strands come back within a small error; the step API gives the one
 * call's model bit for bit and leaves the context alone until the finish;
 * strands that cannot be fitted are left out with their reason; a fitted
 * model edits like a native one (a root cluster's drag moves its strands,
 * undo is byte-exact, save/load round-trips, it exports); every hair file
 * of ../shared/data fits with a tree of at most one leaf per 8 strands. */
#include "test.h"

typedef struct input {
    hair_ref_strands s;
    float *pos;
    uint32_t *fp;
} input;

static void input_free(input *in)
{
    free(in->pos);
    free(in->fp);
    memset(in, 0, sizeof *in);
}

/* The strands of a small built-in model, as strands made elsewhere. */
static int native_strands(input *in, uint32_t strands, uint32_t segments, uint64_t seed)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_example_desc ex;
    hair_strands_view v;
    uint32_t i;
    memset(in, 0, sizeof *in);
    if (!ctx) return 0;
    hair_example_desc_init(&ex);
    ex.seed = seed;
    ex.roots = 12;
    ex.children = 3;
    ex.strands = strands;
    ex.segments = segments;
    if (hair_example_build(ctx, &ex) != HAIR_OK || hair_update(ctx) != HAIR_OK) return 0;
    hair_strands_get_view(ctx, &v);
    in->pos = (float *)malloc(12 * (size_t)v.strand_count * v.vertices_per_strand);
    in->fp = (uint32_t *)malloc(4 * ((size_t)v.strand_count + 1));
    if (!in->pos || !in->fp) return 0;
    memcpy(in->pos, v.positions, 12 * (size_t)v.strand_count * v.vertices_per_strand);
    for (i = 0; i <= v.strand_count; i++) in->fp[i] = i * v.vertices_per_strand;
    hair_ref_strands_init(&in->s);
    in->s.strand_count = in->s.strands_cap = v.strand_count;
    in->s.point_count = in->s.points_cap = v.strand_count * v.vertices_per_strand;
    in->s.positions = in->pos;
    in->s.first_point = in->fp;
    test_ctx_free(ctx);
    return 1;
}

/* A context sized by hair_fit_size's needs, and the fit's memory. */
static hair_ctx *fit_ctx(const hair_ref_strands *s, const hair_fit_desc *fd, void **mem, size_t *bytes)
{
    hair_ctx_desc cd;
    hair_ctx_desc_init(&cd);
    *bytes = hair_fit_size(s, fd, &cd);
    *mem = *bytes ? malloc(*bytes) : NULL;
    if (!*mem) return NULL;
    return test_ctx_new(&cd);
}

static void fit_reproduces_a_native_model(void)
{
    input in;
    hair_fit_desc fd;
    hair_fit_report rep;
    hair_fit_strand *sr;
    hair_fit_cluster cr[1200];
    hair_ctx *ctx;
    hair_model_stats st;
    void *mem;
    size_t bytes;
    uint32_t i, total = 0;
    CHECK(native_strands(&in, 2000, 15, 3));
    hair_fit_desc_init(&fd);
    ctx = fit_ctx(&in.s, &fd, &mem, &bytes);
    CHECK(ctx);
    sr = (hair_fit_strand *)calloc(in.s.strand_count, sizeof *sr);
    CHECK(sr);
    hair_fit_report_init(&rep);
    rep.strand_reports = sr;
    rep.cluster_reports = cr;
    rep.cluster_reports_cap = 1200;
    CHECK_MSG(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes, &rep) == HAIR_OK, "%s", hair_ctx_message(ctx));
    printf("  fit: native model, %u strands: %u clusters (%u roots, %u leaves, depth %u), error mean %.3f%% p95 %.3f%% max %.2f%% of %.3g cm\n",
           rep.strands, rep.clusters, rep.roots, rep.leaves, rep.max_depth, 100 * (double)rep.mean_rel, 100 * (double)rep.p95_rel,
           100 * (double)rep.max_rel, (double)rep.mean_length);
    CHECK(rep.fitted == in.s.strand_count && rep.owner_mismatches == 0);
    CHECK(rep.leaves <= rep.fitted / 8 && rep.max_depth >= 2 && rep.roots >= 2);
    CHECK(rep.mean_rel <= 0.02f && rep.p95_rel <= 0.06f);
    hair_model_get_stats(ctx, &st);
    CHECK(st.leaves == rep.leaves && st.clusters == rep.clusters && st.owned_strands == rep.fitted);
    CHECK(hair_strands_root_count(ctx) == rep.fitted);
    /* per strand: strand i is sample i, its leaf owns it */
    for (i = 0; i < in.s.strand_count; i++) {
        CHECK(sr[i].status == HAIR_FIT_OK && sr[i].sample == i);
        CHECK(hair_cluster_valid(ctx, sr[i].leaf) && !hair_cluster_first_child(ctx, sr[i].leaf).id);
        CHECK(sr[i].mean <= sr[i].p95 + 1e-6f && sr[i].p95 <= sr[i].max + 1e-6f);
    }
    /* per cluster, in pre-order: the roots' strands add up to all */
    CHECK(rep.cluster_reports_written == rep.clusters);
    for (i = 0; i < rep.cluster_reports_written; i++) {
        CHECK(hair_cluster_valid(ctx, cr[i].cluster));
        if (cr[i].depth == 0) total += cr[i].strands;
        CHECK(cr[i].mean <= rep.max + 1e-6f && cr[i].max <= rep.max);
    }
    CHECK(total == rep.fitted);
    CHECK(cr[0].cluster.id == hair_cluster_first_root(ctx).id);
    free(sr);
    free(mem);
    test_ctx_free(ctx);
    input_free(&in);
}

static void fit_steps_equal_one_call(void)
{
    input in;
    hair_fit_desc fd;
    hair_fit_job *job;
    hair_ctx *a, *b;
    void *mem;
    size_t bytes;
    float p = 0, last = 0;
    uint64_t before;
    uint32_t steps = 0;
    CHECK(native_strands(&in, 600, 12, 5));
    hair_fit_desc_init(&fd);
    a = fit_ctx(&in.s, &fd, &mem, &bytes);
    CHECK(a);
    b = test_ctx_new(NULL);
    CHECK(b);
    {
        hair_ctx_desc cd;
        hair_ctx_get_desc(a, &cd);
        test_ctx_free(b);
        b = test_ctx_new(&cd);
        CHECK(b);
    }
    CHECK_OK(hair_fit(a, &in.s, NULL, &fd, mem, bytes, NULL));
    /* the same in small steps: the context b is untouched until the finish */
    before = hair_model_hash(b);
    CHECK_OK(hair_fit_begin(&in.s, NULL, &fd, mem, bytes, &job));
    CHECK(hair_fit_finish(b, job, NULL) == HAIR_E_STATE); /* not done */
    CHECK_MSG(strstr(hair_ctx_message(b), "not done"), "%s", hair_ctx_message(b));
    while (p < 1) {
        CHECK_OK(hair_fit_step(job, 200, &p));
        CHECK(p >= last && p <= 1);
        last = p;
        CHECK(++steps < 100000);
        CHECK(hair_model_hash(b) == before);
    }
    CHECK(steps > 10); /* a budget of 200 units spreads the fit out */
    CHECK_OK(hair_fit_finish(b, job, NULL));
    CHECK(hair_model_hash(b) == hair_model_hash(a)); /* deterministic */
    CHECK_OK(hair_fit_step(job, 10, &p)); /* done: nothing more to do */
    CHECK(p == 1);
    CHECK(hair_fit_step(NULL, 10, &p) == HAIR_E_ARGUMENT);
    free(mem);
    test_ctx_free(a);
    test_ctx_free(b);
    input_free(&in);
}

static void fit_bad_strands_left_out(void)
{
    input in;
    hair_fit_desc fd;
    hair_fit_report rep;
    hair_fit_strand sr[400];
    hair_ctx *ctx;
    void *mem;
    size_t bytes;
    uint32_t i, vps;
    const uint32_t nan = 0x7FC00000u;
    CHECK(native_strands(&in, 400, 10, 7));
    vps = in.fp[1];
    /* strand 3: one vertex (strand 4 takes the rest of its points) */
    in.fp[4] = in.fp[3] + 1;
    /* strand 10: every vertex at the root (repeated vertices: zero length) */
    for (i = 1; i < vps; i++) memcpy(in.pos + 3 * (in.fp[10] + i), in.pos + 3 * in.fp[10], 12);
    /* strand 20: a NaN */
    memcpy(in.pos + 3 * (in.fp[20] + 4) + 1, &nan, 4);
    /* strand 30: repeated vertices inside a good strand: fitted */
    memcpy(in.pos + 3 * (in.fp[30] + 5), in.pos + 3 * (in.fp[30] + 4), 12);
    hair_fit_desc_init(&fd);
    ctx = fit_ctx(&in.s, &fd, &mem, &bytes);
    CHECK(ctx);
    hair_fit_report_init(&rep);
    rep.strand_reports = sr;
    CHECK_MSG(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes, &rep) == HAIR_OK, "%s", hair_ctx_message(ctx));
    CHECK_MSG(sr[3].status == HAIR_FIT_ONE_VERTEX, "strand 3 status %u", sr[3].status);
    CHECK(sr[10].status == HAIR_FIT_ZERO_LENGTH);
    CHECK(sr[20].status == HAIR_FIT_NOT_FINITE);
    CHECK(sr[30].status == HAIR_FIT_OK);
    CHECK(rep.left_out[HAIR_FIT_ONE_VERTEX] == 1 && rep.left_out[HAIR_FIT_ZERO_LENGTH] == 1 && rep.left_out[HAIR_FIT_NOT_FINITE] == 1);
    CHECK(rep.fitted == 397 && sr[3].sample == UINT32_MAX && sr[41].sample == 38); /* the model's strands skip the left out */
    CHECK(rep.owner_mismatches == 0);
    free(mem);
    test_ctx_free(ctx);
    input_free(&in);
}

static void fit_bad_arguments_refused(void)
{
    input in;
    hair_fit_desc fd;
    hair_fit_job *job;
    hair_ctx *ctx, *small;
    hair_ctx_desc cd;
    void *mem;
    size_t bytes;
    uint64_t h;
    uint32_t i;
    CHECK(native_strands(&in, 300, 8, 11));
    hair_fit_desc_init(&fd);
    ctx = fit_ctx(&in.s, &fd, &mem, &bytes);
    CHECK(ctx);
    h = hair_model_hash(ctx);
    /* every strand bad: nothing to fit, the model kept */
    {
        float *save = (float *)malloc(12 * (size_t)in.s.point_count);
        const uint32_t nan = 0x7FC00000u;
        CHECK(save);
        memcpy(save, in.pos, 12 * (size_t)in.s.point_count);
        for (i = 0; i < in.s.strand_count; i++) memcpy(in.pos + 3 * in.fp[i], &nan, 4);
        CHECK(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes, NULL) == HAIR_E_STATE);
        CHECK_MSG(strstr(hair_ctx_message(ctx), "no strand to fit") && strstr(hair_ctx_message(ctx), "300 a coordinate not finite"), "%s",
                  hair_ctx_message(ctx));
        CHECK(hair_model_hash(ctx) == h);
        memcpy(in.pos, save, 12 * (size_t)in.s.point_count);
        free(save);
    }
    /* too little memory, bad descs, NULLs */
    CHECK(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes - 100, NULL) == HAIR_E_MEMORY);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "hair_fit_size"), "%s", hair_ctx_message(ctx));
    fd.control_points = 3;
    CHECK(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "control_points"), "%s", hair_ctx_message(ctx));
    CHECK(hair_fit_size(&in.s, &fd, NULL) == 0);
    hair_fit_desc_init(&fd);
    fd.tolerance = -1;
    CHECK(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes, NULL) == HAIR_E_ARGUMENT);
    hair_fit_desc_init(&fd);
    CHECK(hair_fit(ctx, NULL, NULL, &fd, mem, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(hair_fit_begin(&in.s, NULL, &fd, NULL, bytes, &job) == HAIR_E_ARGUMENT);
    CHECK(hair_fit_begin(&in.s, (const hair_mesh *)(void *)in.pos, &fd, mem, bytes, &job) == HAIR_E_ARGUMENT); /* not a mesh */
    in.fp[5] = in.fp[6] + 1; /* first_point not increasing */
    CHECK(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "first_point"), "%s", hair_ctx_message(ctx));
    in.fp[5] = in.fp[4] + (in.fp[6] - in.fp[4]) / 2;
    /* millions of strands: refused before anything is read */
    {
        hair_ref_strands huge = in.s;
        huge.strand_count = 5u << 20;
        CHECK(hair_fit_size(&huge, &fd, NULL) == 0);
        CHECK(hair_fit(ctx, &huge, NULL, &fd, mem, bytes, NULL) == HAIR_E_CAPACITY);
        CHECK_MSG(strstr(hair_ctx_message(ctx), "4194304"), "%s", hair_ctx_message(ctx));
    }
    /* a context without room, or with other control points: refused at the
     * finish, the model kept */
    hair_ctx_get_desc(ctx, &cd);
    cd.max_strands = 100;
    small = test_ctx_new(&cd);
    CHECK(small);
    h = hair_model_hash(small);
    CHECK(hair_fit(small, &in.s, NULL, &fd, mem, bytes, NULL) == HAIR_E_CAPACITY);
    CHECK_MSG(strstr(hair_ctx_message(small), "max_strands = 100"), "%s", hair_ctx_message(small));
    CHECK(hair_model_hash(small) == h);
    test_ctx_free(small);
    hair_ctx_get_desc(ctx, &cd);
    cd.control_points = cd.control_points == 8 ? 9 : 8;
    small = test_ctx_new(&cd);
    CHECK(small);
    CHECK(hair_fit(small, &in.s, NULL, &fd, mem, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(small), "control points"), "%s", hair_ctx_message(small));
    test_ctx_free(small);
    /* busy */
    CHECK_OK(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes, NULL));
    {
        hair_edit_desc ed;
        hair_edit_desc_init(&ed);
        CHECK_OK(hair_edit_begin(ctx, hair_cluster_first_root(ctx), &ed));
    }
    CHECK_OK(hair_fit_begin(&in.s, NULL, &fd, mem, bytes, &job));
    {
        float p = 0;
        while (p < 1) CHECK_OK(hair_fit_step(job, 1u << 30, &p));
    }
    CHECK(hair_fit_finish(ctx, job, NULL) == HAIR_E_STATE);
    CHECK_OK(hair_edit_cancel(ctx));
    CHECK_OK(hair_fit_finish(ctx, job, NULL));
    free(mem);
    test_ctx_free(ctx);
    input_free(&in);
}

/* Sum of |a - b| over the strand buffer of two snapshots. */
static double moved(const float *a, const float *b, size_t n)
{
    double d = 0;
    size_t i;
    for (i = 0; i < n; i++) d += fabs((double)a[i] - b[i]);
    return d;
}

static void fit_then_edit_like_native(void)
{
    input in;
    hair_fit_desc fd;
    hair_ctx *ctx, *loaded;
    hair_strands_view v;
    hair_cluster root;
    hair_cluster_info ri;
    hair_edit_desc ed;
    hair_ctx_desc cd;
    void *mem;
    size_t bytes, n;
    float *before, *after;
    uint64_t hash;
    unsigned char *file;
    uint32_t i;
    CHECK(native_strands(&in, 800, 12, 13));
    hair_fit_desc_init(&fd);
    ctx = fit_ctx(&in.s, &fd, &mem, &bytes);
    CHECK(ctx);
    CHECK_OK(hair_fit(ctx, &in.s, NULL, &fd, mem, bytes, NULL));
    hair_strands_get_view(ctx, &v);
    n = (size_t)v.strand_count * v.vertices_per_strand * 3;
    before = (float *)malloc(4 * n);
    after = (float *)malloc(4 * n);
    CHECK(before && after);
    memcpy(before, v.positions, 4 * n);
    hash = hair_model_hash(ctx);
    /* drag the first root cluster's tip: its strands move, no other does */
    root = hair_cluster_first_root(ctx);
    ri.struct_size = sizeof ri;
    CHECK_OK(hair_cluster_get_info(ctx, root, &ri));
    hair_edit_desc_init(&ed);
    hair_ctx_get_desc(ctx, &cd);
    ed.control_point = cd.control_points - 1;
    ed.whole = 1;
    CHECK_OK(hair_edit_begin(ctx, root, &ed));
    CHECK_OK(hair_edit_move(ctx, 0, -3, 2));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    memcpy(after, v.positions, 4 * n);
    {
        /* the root's strands (one range of the buffer: its leaves' slots
         * follow it in pre-order) */
        uint32_t first = 0xFFFFFFFFu, end = 0, vps = v.vertices_per_strand, moved_strands = 0;
        for (i = 0; i < v.strand_count; i++) {
            hair_strand_info si;
            hair_cluster a;
            si.struct_size = sizeof si;
            CHECK_OK(hair_strand_get_info(ctx, i, &si));
            for (a = si.owner; a.id && hair_cluster_parent(ctx, a).id; a = hair_cluster_parent(ctx, a)) {
            }
            if (a.id == root.id) {
                if (i < first) first = i;
                end = i + 1;
                if (moved(before + 3 * (size_t)i * vps, after + 3 * (size_t)i * vps, 3 * vps) > 1.0) moved_strands++;
            } else {
                CHECK_MSG(!memcmp(before + 3 * (size_t)i * vps, after + 3 * (size_t)i * vps, 12 * vps), "strand %u of another root moved", i);
            }
        }
        CHECK(first < end && moved_strands == end - first);
        printf("  fit: the drag of a fitted root cluster moved its %u strands, the other %u stayed\n", moved_strands, v.strand_count - moved_strands);
    }
    /* undo: the model and the strands byte for byte */
    CHECK_OK(hair_undo(ctx));
    CHECK(hair_model_hash(ctx) == hash);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(!memcmp(v.positions, before, 4 * n));
    CHECK_OK(hair_redo(ctx));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(!memcmp(v.positions, after, 4 * n));
    CHECK_OK(hair_undo(ctx));
    CHECK_OK(hair_update(ctx));
    /* save / load: the same model, the same strands */
    CHECK_OK(hair_model_save(ctx, NULL, 0, &bytes, NULL, 0));
    file = (unsigned char *)malloc(bytes);
    CHECK(file);
    CHECK_OK(hair_model_save(ctx, file, bytes, &bytes, NULL, 0));
    loaded = test_ctx_new(&cd);
    CHECK(loaded);
    CHECK_OK(hair_model_load(loaded, file, bytes));
    CHECK(hair_model_hash(loaded) == hash);
    CHECK_OK(hair_update(loaded));
    hair_strands_get_view(loaded, &v);
    CHECK(v.strand_count * v.vertices_per_strand * 3 == n && !memcmp(v.positions, before, 4 * n));
    /* exports like any model; .hair reads back as the strand buffer */
    {
        static const int32_t formats[3] = {HAIR_FORMAT_HAIR, HAIR_FORMAT_TFX, HAIR_FORMAT_USDA};
        int k;
        for (k = 0; k < 3; k++) {
            size_t need = 0;
            unsigned char *out;
            CHECK_OK(hair_export(loaded, formats[k], NULL, NULL, 0, &need, NULL, 0));
            out = (unsigned char *)malloc(need);
            CHECK(out);
            CHECK_OK(hair_export(loaded, formats[k], NULL, out, need, &need, NULL, 0));
            if (formats[k] == HAIR_FORMAT_HAIR) {
                hair_ref_strands rs;
                float *pos = (float *)malloc(4 * n);
                uint32_t *fp = (uint32_t *)malloc(4 * ((size_t)v.strand_count + 1));
                CHECK(pos && fp);
                hair_ref_strands_init(&rs);
                rs.positions = pos;
                rs.first_point = fp;
                rs.strands_cap = v.strand_count;
                rs.points_cap = v.strand_count * v.vertices_per_strand;
                CHECK_OK(hair_import(out, need, NULL, &rs, NULL, NULL, 0));
                CHECK(!memcmp(pos, v.positions, 4 * n));
                free(pos);
                free(fp);
            } else if (formats[k] == HAIR_FORMAT_USDA) {
                CHECK(strstr((const char *)out, "BasisCurves") != NULL);
            }
            free(out);
        }
    }
    free(file);
    free(before);
    free(after);
    free(mem);
    test_ctx_free(loaded);
    test_ctx_free(ctx);
    input_free(&in);
}

/* A head: the fitted scalp lies on it; a far root is moved onto it and
 * reported, or, with max_root_distance, left out. */
static void fit_onto_a_head(void)
{
    input in;
    hair_fit_desc fd;
    hair_fit_report rep;
    hair_fit_strand sr[500];
    hair_ctx *ctx;
    hair_mesh *head;
    void *mem, *head_mem;
    size_t bytes, hb = hair_mesh_size(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES);
    uint32_t cols, rows, i;
    float grid[HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID * 3];
    CHECK(native_strands(&in, 500, 10, 17));
    /* strand 40 lifted 20 cm off the head, out from its centre */
    {
        const float *r0 = in.pos + 3 * in.fp[40];
        float d[3] = {r0[0], r0[1], r0[2]}, len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (i = in.fp[40]; i < in.fp[41]; i++) {
            int c;
            for (c = 0; c < 3; c++) in.pos[3 * i + c] += 20 * d[c] / len;
        }
    }
    head_mem = malloc(hb);
    CHECK(head_mem);
    CHECK_OK(hair_mesh_init(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES, head_mem, hb, &head));
    CHECK_OK(hair_mesh_build_default_head(head, NULL));
    hair_fit_desc_init(&fd);
    ctx = fit_ctx(&in.s, &fd, &mem, &bytes);
    CHECK(ctx);
    hair_fit_report_init(&rep);
    rep.strand_reports = sr;
    CHECK_MSG(hair_fit(ctx, &in.s, head, &fd, mem, bytes, &rep) == HAIR_OK, "%s", hair_ctx_message(ctx));
    CHECK_OK(hair_scalp_get_grid(ctx, &cols, &rows, grid, sizeof grid / sizeof grid[0]));
    for (i = 0; i < cols * rows; i++) {
        float q[3], d;
        CHECK_OK(hair_mesh_closest_point(head, grid + 3 * i, q, NULL, &d));
        CHECK(d < 1e-3f); /* every control point on the head */
    }
    printf("  fit: onto the built-in head: %u of %u strands, roots up to %.3g cm from the scalp, error mean %.2f%%\n", rep.fitted, rep.strands,
           (double)rep.root_distance_max, 100 * (double)rep.mean_rel);
    CHECK(rep.owner_mismatches == 0);
    /* every strand kept: the far root moved onto the scalp, its distance
     * reported and counted, the move part of its error */
    CHECK_MSG(rep.fitted == rep.strands && sr[40].status == HAIR_FIT_OK && sr[40].root_distance > 15, "%u of %u fitted; strand 40: status %u, root distance %g",
              rep.fitted, rep.strands, sr[40].status, (double)sr[40].root_distance);
    CHECK(rep.far_roots >= 1 && rep.root_distance_max >= sr[40].root_distance && sr[40].max >= 0.9f * sr[40].root_distance);
    {
        hair_strands_view v;
        float q[3], d;
        hair_strands_get_view(ctx, &v);
        CHECK(sr[40].sample < v.strand_count);
        CHECK_OK(hair_mesh_closest_point(head, v.positions + 3 * (size_t)sr[40].sample * v.vertices_per_strand, q, NULL, &d));
        CHECK_MSG(d < 1e-2f, "the regenerated root of strand 40 is %g cm off the head", (double)d);
    }
    /* with a limit the far root is left out, named with its reason */
    fd.max_root_distance = 5;
    hair_fit_report_init(&rep);
    rep.strand_reports = sr;
    CHECK_MSG(hair_fit(ctx, &in.s, head, &fd, mem, bytes, &rep) == HAIR_OK, "%s", hair_ctx_message(ctx));
    CHECK_MSG(sr[40].status == HAIR_FIT_FAR_FROM_SCALP && sr[40].sample == UINT32_MAX && sr[40].root_distance > 15, "strand 40: status %u, root distance %g",
              sr[40].status, (double)sr[40].root_distance);
    CHECK(rep.left_out[HAIR_FIT_FAR_FROM_SCALP] >= 1 && rep.fitted == rep.strands - rep.left_out[HAIR_FIT_FAR_FROM_SCALP] && rep.fitted >= 490);
    free(mem);
    free(head_mem);
    test_ctx_free(ctx);
    input_free(&in);
}

/* ---- every hair file of ../shared/data ---------------------------------------- */

typedef struct shared_case {
    const char *path;
    float scale;
    float mean_max, p95_max; /* the 2% / 6%, or the level reached (a regression guard) */
} shared_case;

/* Fitted without their heads (the roots-fitted scalp), as the README's table. */
static const shared_case shared_cases[] = {
    {"tressfx_ponytail/front_top.tfx", 1, 0.06f, 0.16f},
    {"tressfx_ponytail/side.tfx", 1, 0.02f, 0.06f},
    {"tressfx_ponytail/back.tfx", 1, 0.045f, 0.12f},
    {"tressfx_ponytail/tail.tfx", 1, 0.02f, 0.06f},
    {"tressfx2_ascii_ruby/ruby_long_hair_16_guide.tfx", 1, 0.02f, 0.06f},
    {"tressfx2_ascii_ruby/ruby_short_hair_16_guide.tfx", 1, 0.025f, 0.06f},
    /* the ponytail's hair again, in TressFX 2.0 ASCII and split otherwise */
    {"tressfx2_ascii_ruby/hair_free_16_guide.tfx", 1, 0.03f, 0.075f},
    {"tressfx2_ascii_ruby/hair_front_16_guide.tfx", 1, 0.03f, 0.09f},
    {"tressfx2_ascii_ruby/hair_pulled_16_guide.tfx", 1, 0.045f, 0.12f},
    {"tressfx2_ascii_ruby/hair_tail_16_guide.tfx", 1, 0.02f, 0.06f},
    {"sintel/GEO-sintel_hair_emit.001-sintel_hair.tfx", 1, 0.07f, 0.24f},
    {"tressfx_ratboy/Ratboy_mohawk.tfx", 100, 0.025f, 0.06f},
    {"tressfx_testhair1/TestHair1.tfx", 1, 0.02f, 0.06f},
};

static void fit_every_shared_hair_file(void)
{
    size_t k;
    const char *dir;
    REQUIRE_DATA(dir);
    for (k = 0; k < sizeof shared_cases / sizeof shared_cases[0]; k++) {
        const shared_case *c = &shared_cases[k];
        char path[512];
        unsigned char *b;
        size_t n, bytes;
        hair_import_desc id;
        hair_import_info info;
        hair_ref_strands s;
        hair_fit_desc fd;
        hair_fit_report rep;
        hair_ctx *ctx;
        void *mem;
        snprintf(path, sizeof path, "%s/%s", dir, c->path);
        b = test_read_whole_file(path, &n);
        CHECK_MSG(b, "cannot read %s", path);
        hair_import_desc_init(&id);
        id.scale = c->scale;
        hair_import_info_init(&info);
        CHECK_OK(hair_import_probe(b, n, &id, &info, NULL, 0));
        hair_ref_strands_init(&s);
        s.strands_cap = info.strands;
        s.points_cap = info.points;
        s.positions = (float *)malloc(12 * (size_t)info.points);
        s.first_point = (uint32_t *)malloc(4 * ((size_t)info.strands + 1));
        CHECK(s.positions && s.first_point);
        CHECK_OK(hair_import(b, n, &id, &s, NULL, NULL, 0));
        free(b);
        hair_fit_desc_init(&fd);
        ctx = fit_ctx(&s, &fd, &mem, &bytes);
        CHECK(ctx);
        hair_fit_report_init(&rep);
        CHECK_MSG(hair_fit(ctx, &s, NULL, &fd, mem, bytes, &rep) == HAIR_OK, "%s: %s", c->path, hair_ctx_message(ctx));
        printf("  fit: %-48s %5u of %5u strands, %4u leaves (1 per %.1f), depth %2u: error mean %.2f%% p95 %.2f%% of %.3g cm\n", c->path, rep.fitted,
               rep.strands, rep.leaves, (double)rep.fitted / rep.leaves, rep.max_depth, 100 * (double)rep.mean_rel, 100 * (double)rep.p95_rel,
               (double)rep.mean_length);
        CHECK_MSG(rep.leaves <= rep.fitted / 8 && rep.owner_mismatches == 0 && rep.max_depth >= 2, "%s", c->path);
        CHECK_MSG(rep.fitted >= rep.strands * 9 / 10, "%s: %u of %u fitted", c->path, rep.fitted, rep.strands);
        CHECK_MSG(rep.mean_rel <= c->mean_max && rep.p95_rel <= c->p95_max, "%s: mean %g p95 %g above %g / %g", c->path, (double)rep.mean_rel,
                  (double)rep.p95_rel, (double)c->mean_max, (double)c->p95_max);
        free(s.positions);
        free(s.first_point);
        free(mem);
        test_ctx_free(ctx);
    }
}

const test_case fit_tests[] = {
    {"fit_reproduces_a_native_model", fit_reproduces_a_native_model},
    {"fit_steps_equal_one_call", fit_steps_equal_one_call},
    {"fit_bad_strands_left_out", fit_bad_strands_left_out},
    {"fit_bad_arguments_refused", fit_bad_arguments_refused},
    {"fit_then_edit_like_native", fit_then_edit_like_native},
    {"fit_onto_a_head", fit_onto_a_head},
    {"fit_every_shared_hair_file", fit_every_shared_hair_file},
    {NULL, NULL},
};
