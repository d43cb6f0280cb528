/* Model files (model_io.c, docs/model-format.md): save -> load round trips
 * the hash and the bytes, later edits go on identically, every truncated
 * prefix and every flipped byte is rejected cleanly with the model
 * untouched, bad fields are named with their offset, older files keep
 * loading. Inputs sit at the very end of a malloc'd block so an over-read
 * trips ASan. */
#include "test.h"

#define V1_FILE "tests/data/model-v1.hairmodel"

/* ---- helpers ------------------------------------------------------------- */

static void wrf(unsigned char *p, float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    test_wr32(p, u);
}

/* Offset of the payload of chunk `tag` ("NODE"), or 0. */
static size_t chunk_payload(const unsigned char *b, size_t len, const char *tag)
{
    size_t at = test_rd32(b + 12);
    while (at + 12 <= len) {
        uint32_t size = test_rd32(b + at + 4);
        if (!memcmp(b + at, tag, 4)) return at + 12;
        if (!memcmp(b + at, "END ", 4)) return 0;
        at += 12 + size + ((4 - (size & 3)) & 3);
    }
    return 0;
}

/* Recomputes every chunk CRC and the END CRC after a deliberate edit, so
 * the loader's field checks (not the checksum) must catch it. */
static void fix_crcs(unsigned char *b, size_t len)
{
    size_t at = test_rd32(b + 12);
    while (at + 12 <= len) {
        uint32_t size = test_rd32(b + at + 4);
        if (!memcmp(b + at, "END ", 4)) {
            test_wr32(b + at + 12, test_crc32(b, at));
            test_wr32(b + at + 8, test_crc32(b + at + 12, 4));
            return;
        }
        test_wr32(b + at + 8, test_crc32(b + at + 12, size));
        at += 12 + size + ((4 - (size & 3)) & 3);
    }
}

/* A copy of data at the very end of a malloc'd block. */
static unsigned char *at_end(const unsigned char *data, size_t n, void **block)
{
    unsigned char *m = (unsigned char *)malloc(n ? n : 1);
    *block = m;
    if (!m) return NULL;
    if (n) memcpy(m, data, n);
    return n ? m : m + 1;
}

/* Saves ctx into a malloc'd buffer; *n receives its size. */
static unsigned char *save_alloc(hair_ctx *ctx, size_t *n)
{
    size_t need = hair_model_save_size(ctx), got = 0;
    unsigned char *b = (unsigned char *)malloc(need ? need : 1);
    *n = 0;
    if (!b) return NULL;
    if (hair_model_save(ctx, b, need, &got, NULL, 0) != HAIR_OK || got != need) {
        free(b);
        return NULL;
    }
    *n = got;
    return b;
}


/* A live cluster by pre-order index (0 = first root), or id 0. */
static hair_cluster nth_cluster(hair_ctx *ctx, uint32_t n)
{
    hair_cluster stack[1024], k, none = {0};
    uint32_t top = 0, i = 0, m = 0;
    hair_cluster order[1024];
    for (k = hair_cluster_first_root(ctx); k.id; k = hair_cluster_next_sibling(ctx, k)) order[m++] = k;
    while (m && top < 1024) stack[top++] = order[--m];
    while (top) {
        hair_cluster s = stack[--top];
        if (i++ == n) return s;
        m = 0;
        for (k = hair_cluster_first_child(ctx, s); k.id && m < 1024; k = hair_cluster_next_sibling(ctx, k)) order[m++] = k;
        while (m && top < 1024) stack[top++] = order[--m];
    }
    return none;
}

/* The recipe of the committed first-version file: a small example with a
 * curl, a temporary binding, an edit and a deleted sub-tree (so the free
 * list and the generations are not trivial). */
static hair_result build_recipe(hair_ctx *ctx)
{
    hair_example_desc ex;
    hair_curl_desc curl;
    hair_subdivide_desc sd;
    hair_cluster a, b, c;
    hair_result r;
    hair_example_desc_init(&ex);
    ex.seed = 7;
    ex.roots = 3;
    ex.children = 2;
    ex.strands = 600;
    ex.segments = 12;
    if ((r = hair_example_build(ctx, &ex)) != HAIR_OK) return r;
    hair_curl_desc_init(&curl);
    curl.turns = 1.5f;
    if ((r = hair_cluster_curl(ctx, nth_cluster(ctx, 1), &curl)) != HAIR_OK) return r;
    {
        const float brown[3] = {0.35f, 0.2f, 0.1f}, blond[3] = {0.9f, 0.75f, 0.45f};
        if ((r = hair_cluster_set_color(ctx, hair_cluster_first_root(ctx), brown)) != HAIR_OK) return r;
        if ((r = hair_cluster_set_color(ctx, nth_cluster(ctx, 3), blond)) != HAIR_OK) return r;
    }
    a = nth_cluster(ctx, 2);
    b = hair_cluster_next_sibling(ctx, hair_cluster_first_root(ctx));
    c = hair_cluster_first_child(ctx, b);
    if ((r = hair_cluster_delete_children(ctx, c)) != HAIR_OK) return r;
    if ((r = hair_cluster_bind_temporary(ctx, a, &c, 1)) != HAIR_OK) return r;
    {
        hair_edit_desc d;
        hair_edit_desc_init(&d);
        d.control_point = 5;
        if ((r = hair_edit_begin(ctx, a, &d)) != HAIR_OK) return r;
    }
    if ((r = hair_edit_move(ctx, 0.5f, -1.0f, 0.25f)) != HAIR_OK) return r;
    if ((r = hair_edit_end(ctx)) != HAIR_OK) return r;
    hair_subdivide_desc_init(&sd);
    sd.count = 3;
    return hair_cluster_subdivide(ctx, c, &sd, NULL, 0); /* reuses freed slots */
}

static hair_ctx *small_ctx(void)
{
    hair_ctx_desc d;
    hair_ctx_desc_init(&d);
    d.max_clusters = 256;
    d.max_strands = 2000;
    d.max_segments = 32;
    return test_ctx_new(&d);
}

/* Two roots, one subdivided in two: a file of a few KiB. */
static hair_ctx *tiny_model(void)
{
    hair_ctx *ctx = small_ctx();
    hair_root_desc rd;
    hair_subdivide_desc sd;
    hair_cluster c;
    hair_strand_desc st;
    if (!ctx) return NULL;
    hair_root_desc_init(&rd);
    rd.contour.center[0] = 0.3f;
    if (hair_cluster_create_root(ctx, &rd, &c) != HAIR_OK) return NULL;
    rd.contour.center[0] = 0.7f;
    if (hair_cluster_create_root(ctx, &rd, &c) != HAIR_OK) return NULL;
    hair_subdivide_desc_init(&sd);
    sd.count = 2;
    if (hair_cluster_subdivide(ctx, c, &sd, NULL, 0) != HAIR_OK) return NULL;
    hair_strand_desc_init(&st);
    st.count = 300;
    st.segments = 8;
    if (hair_strands_configure(ctx, &st) != HAIR_OK) return NULL;
    return ctx;
}

static int same_strands(hair_ctx *a, hair_ctx *b)
{
    hair_strands_view va, vb;
    hair_strands_get_view(a, &va);
    hair_strands_get_view(b, &vb);
    return va.strand_count == vb.strand_count && va.vertices_per_strand == vb.vertices_per_strand &&
           !memcmp(va.positions, vb.positions, sizeof(float) * 3 * va.strand_count * va.vertices_per_strand);
}

/* ---- tests ----------------------------------------------------------------- */

static void model_io_crc_reference(void)
{
    /* the loader's CRC is zlib's: a file whose CRC fields were written by a
     * bitwise reference implementation loads */
    hair_ctx *ctx = tiny_model(), *back = small_ctx();
    unsigned char *b;
    size_t n;
    CHECK(ctx && back);
    b = save_alloc(ctx, &n);
    CHECK(b);
    CHECK(test_crc32((const unsigned char *)"123456789", 9) == 0xCBF43926u);
    fix_crcs(b, n); /* rewrites them all with the reference */
    CHECK_OK(hair_model_load(back, b, n));
    CHECK(hair_model_hash(back) == hair_model_hash(ctx));
    free(b);
}

static void model_io_round_trip(void)
{
    hair_ctx *a = small_ctx(), *b = small_ctx();
    unsigned char *f1, *f2;
    size_t n1, n2, w = 0;
    hair_model_file_info info;
    hair_undo_state us;
    CHECK(a && b);
    CHECK_MSG(build_recipe(a) == HAIR_OK, "%s", hair_ctx_message(a));
    f1 = save_alloc(a, &n1);
    CHECK(f1);
    CHECK_OK(hair_model_save(a, NULL, 0, &w, NULL, 0));
    CHECK(w == n1);
    hair_model_file_info_init(&info);
    CHECK_OK(hair_model_probe(f1, n1, &info, NULL, 0));
    CHECK(info.version == HAIR_MODEL_FORMAT_VERSION && info.control_points == 8);
    CHECK(info.model_hash == hair_model_hash(a));
    CHECK(info.seed == 7 && info.strands == 600 && info.segments == 12);
    {
        hair_model_stats st;
        hair_model_get_stats(a, &st);
        CHECK(info.clusters == st.clusters && info.roots == st.roots && info.leaves == st.leaves && info.max_depth == st.max_depth);
    }
    CHECK_OK(hair_model_load(b, f1, n1));
    CHECK(hair_model_hash(b) == hair_model_hash(a));
    hair_undo_get_state(b, &us);
    CHECK(us.undo_steps == 0 && us.redo_steps == 0);
    /* save -> load -> save is byte-identical */
    f2 = save_alloc(b, &n2);
    CHECK(f2);
    CHECK(n1 == n2 && !memcmp(f1, f2, n1));
    /* the strands regenerate bit for bit */
    CHECK_OK(hair_update(a));
    CHECK_OK(hair_update(b));
    CHECK(same_strands(a, b));
    /* colours came back */
    {
        float rgb[3];
        CHECK_OK(hair_cluster_get_color(b, nth_cluster(b, 3), rgb));
        CHECK(rgb[0] == 0.9f && rgb[1] == 0.75f && rgb[2] == 0.45f);
        CHECK_OK(hair_cluster_get_color(b, nth_cluster(b, 1), rgb));
        CHECK(rgb[0] == 0.35f);
    }
    /* the temporary binding came back */
    {
        hair_cluster c = hair_cluster_first_child(b, hair_cluster_next_sibling(b, hair_cluster_first_root(b)));
        CHECK(hair_cluster_temporary_binder(b, c).id == nth_cluster(b, 2).id);
    }
    free(f1);
    free(f2);
}

static void model_io_edits_continue_identically(void)
{
    /* slots, generations, free list and random state are restored: the
     * same edits after a load give the same model as without the load */
    hair_ctx *a = small_ctx(), *b = small_ctx();
    hair_subdivide_desc sd;
    unsigned char *f;
    size_t n;
    uint32_t i;
    CHECK(a && b);
    CHECK_MSG(build_recipe(a) == HAIR_OK, "%s", hair_ctx_message(a));
    f = save_alloc(a, &n);
    CHECK(f);
    CHECK_OK(hair_model_load(b, f, n));
    free(f);
    hair_subdivide_desc_init(&sd);
    sd.count = 4;
    for (i = 0; i < 3; i++) {
        hair_cluster ca = nth_cluster(a, 3 + 5 * i), cb = nth_cluster(b, 3 + 5 * i);
        CHECK(ca.id == cb.id);
        if (hair_cluster_first_child(a, ca).id) {
            CHECK_OK(hair_cluster_delete_children(a, ca));
            CHECK_OK(hair_cluster_delete_children(b, cb));
        }
        CHECK_OK(hair_cluster_subdivide(a, ca, &sd, NULL, 0));
        CHECK_OK(hair_cluster_subdivide(b, cb, &sd, NULL, 0));
        CHECK(hair_model_hash(a) == hair_model_hash(b));
    }
    CHECK_OK(hair_update(a));
    CHECK_OK(hair_update(b));
    CHECK(same_strands(a, b));
}

static void model_io_empty_and_defaults(void)
{
    hair_ctx *a = test_ctx_new(NULL), *b = test_ctx_new(NULL);
    unsigned char *f;
    size_t n;
    hair_model_file_info info;
    CHECK(a && b);
    f = save_alloc(a, &n);
    CHECK(f);
    CHECK_OK(hair_model_probe(f, n, &info, NULL, 0));
    CHECK(info.clusters == 0 && info.min_max_clusters == 1);
    CHECK_OK(hair_model_load(b, f, n));
    CHECK(hair_model_hash(a) == hair_model_hash(b));
    CHECK_OK(hair_update(b));
    free(f);
}

static void model_io_capacity_and_size_query(void)
{
    hair_ctx *a = tiny_model(), *b;
    hair_ctx_desc d;
    unsigned char *f, small[16];
    size_t n, w = 0;
    uint64_t h;
    CHECK(a);
    f = save_alloc(a, &n);
    CHECK(f);
    {
        char msg[256];
        CHECK(hair_model_save(a, small, sizeof small, &w, msg, sizeof msg) == HAIR_E_CAPACITY);
        CHECK(w == n);
        CHECK(strstr(msg, "bytes") != NULL);
        CHECK(hair_model_save(a, small, sizeof small, &w, NULL, 0) == HAIR_E_CAPACITY); /* no message wanted */
    }
    /* a context too small, or with other control points: refused, untouched */
    hair_ctx_desc_init(&d);
    d.max_clusters = 2;
    b = test_ctx_new(&d);
    CHECK(b);
    h = hair_model_hash(b);
    CHECK(hair_model_load(b, f, n) == HAIR_E_CAPACITY);
    CHECK(strstr(hair_ctx_message(b), "max_clusters") != NULL);
    CHECK(hair_model_hash(b) == h);
    hair_ctx_desc_init(&d);
    d.max_strands = 100;
    b = test_ctx_new(&d);
    CHECK(b);
    CHECK(hair_model_load(b, f, n) == HAIR_E_CAPACITY);
    CHECK(strstr(hair_ctx_message(b), "max_strands") != NULL);
    hair_ctx_desc_init(&d);
    d.control_points = 6;
    b = test_ctx_new(&d);
    CHECK(b);
    h = hair_model_hash(b);
    CHECK(hair_model_load(b, f, n) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(b), "control_points = 8") != NULL);
    CHECK(hair_model_hash(b) == h);
    /* a larger context loads it, and still hashes equal */
    hair_ctx_desc_init(&d);
    d.max_clusters = 5000;
    b = test_ctx_new(&d);
    CHECK(b);
    CHECK_OK(hair_model_load(b, f, n));
    CHECK(hair_model_hash(b) == hair_model_hash(a));
    CHECK(hair_model_load(NULL, f, n) == HAIR_E_ARGUMENT);
    CHECK(hair_model_load(b, NULL, n) == HAIR_E_ARGUMENT);
    CHECK(hair_model_save_size(NULL) == 0);
    free(f);
}

static void model_io_every_prefix_rejected(void)
{
    hair_ctx *a = tiny_model(), *b;
    unsigned char *f;
    size_t n, len;
    uint64_t h;
    CHECK(a);
    b = test_ctx_example(3);
    CHECK(b);
    h = hair_model_hash(b);
    f = save_alloc(a, &n);
    CHECK(f);
    for (len = 0; len < n; len++) {
        void *block;
        unsigned char *p = at_end(f, len, &block);
        hair_result r;
        CHECK(block);
        r = hair_model_load(b, p, len);
        if (hair_model_probe(p, len, NULL, NULL, 0) != HAIR_E_FORMAT) r = HAIR_OK;
        free(block);
        CHECK_MSG(r == HAIR_E_FORMAT, "prefix of %u bytes: %s", (unsigned)len, hair_result_str(r));
    }
    CHECK(hair_model_hash(b) == h);
    CHECK(strstr(hair_ctx_message(b), "truncated") != NULL);
    free(f);
}

static void model_io_every_byte_flip_rejected(void)
{
    hair_ctx *a = tiny_model(), *b = small_ctx();
    unsigned char *f;
    size_t n, i;
    uint64_t h;
    CHECK(a && b);
    f = save_alloc(a, &n);
    CHECK(f);
    h = hair_model_hash(b);
    for (i = 0; i < n; i++) {
        hair_result r;
        f[i] ^= 0x5A;
        r = hair_model_load(b, f, n);
        f[i] ^= 0x5A;
        CHECK_MSG(r == HAIR_E_FORMAT, "byte %u flipped: %s", (unsigned)i, hair_result_str(r));
    }
    CHECK(hair_model_hash(b) == h);
    CHECK_OK(hair_model_load(b, f, n));
    free(f);
}

/* Loads a deliberately broken copy of a valid file (CRCs fixed up) and
 * checks the code, that the message names `field` and `offset`, and that
 * the model is untouched. */
static int broken_load(hair_ctx *b, const unsigned char *f, size_t n, size_t at, const unsigned char *bytes, size_t nb,
                       const char *field, char *why, size_t cap)
{
    unsigned char *c = (unsigned char *)malloc(n);
    uint64_t h = hair_model_hash(b);
    char want[64];
    hair_result r;
    int ok;
    if (!c) return 0;
    memcpy(c, f, n);
    memcpy(c + at, bytes, nb);
    fix_crcs(c, n);
    r = hair_model_load(b, c, n);
    free(c);
    snprintf(want, sizeof want, "offset %u:", (unsigned)at);
    ok = r == HAIR_E_FORMAT && strstr(hair_ctx_message(b), field) && strstr(hair_ctx_message(b), want) && hair_model_hash(b) == h;
    if (!ok) snprintf(why, cap, "%s at %u: %s / %s", field, (unsigned)at, hair_result_str(r), hair_ctx_message(b));
    return ok;
}

static void model_io_bad_fields_named(void)
{
    hair_ctx *a = tiny_model(), *b = test_ctx_example(5);
    unsigned char *f, v[4];
    size_t n, node, rec, strd, sclp, slot, info, rand;
    char why[512];
    float nan;
    uint32_t one_nan = 0x7FC00000u;
    CHECK(a && b);
    memcpy(&nan, &one_nan, 4);
    f = save_alloc(a, &n);
    CHECK(f);
    node = chunk_payload(f, n, "NODE");
    strd = chunk_payload(f, n, "STRD");
    sclp = chunk_payload(f, n, "SCLP");
    slot = chunk_payload(f, n, "SLOT");
    info = chunk_payload(f, n, "INFO");
    rand = chunk_payload(f, n, "RAND");
    CHECK(node && strd && sclp && slot && info && rand);
    CHECK(test_rd32(f + node) == 4);
    rec = test_rd32(f + node + 4);
    /* record layout: slot, parent, binder, reserved, contour (35), gc */
#define REC(i) (node + 8 + (size_t)(i) * rec)
#define GC(i) (REC(i) + 16 + 4 * 35)
    wrf(v, nan);
    CHECK_MSG(broken_load(b, f, n, GC(1) + 12 * 8 + 4 * 3, v, 4, "gc value", why, sizeof why), "%s", why);
    wrf(v, -1.0f);
    CHECK_MSG(broken_load(b, f, n, GC(1) + 12 * 8 + 4 * 3, v, 4, "gc.radius[3] = -1", why, sizeof why), "%s", why);
    wrf(v, 0.0f);
    CHECK_MSG(broken_load(b, f, n, GC(2) + 12 * 8 + 4 * 8 + 4 * 32 * 8 + 4 * 2, v, 4, "gc.scale_n[2]", why, sizeof why), "%s", why);
    wrf(v, -5.0f);
    CHECK_MSG(broken_load(b, f, n, REC(0) + 16 + 12 + 4 * 7, v, 4, "contour.radius + offsets[7]", why, sizeof why), "%s", why);
    wrf(v, nan);
    CHECK_MSG(broken_load(b, f, n, REC(3) + 16, v, 4, "contour value 0", why, sizeof why), "%s", why);
    wrf(v, -1.0f);
    CHECK_MSG(broken_load(b, f, n, REC(1) + rec - 8, v, 4, "color[1] = -1", why, sizeof why), "%s", why);
    test_wr32(v, 6);
    CHECK_MSG(broken_load(b, f, n, REC(1) + 12, v, 4, "flags = 0x6", why, sizeof why), "%s", why);
    /* tree structure */
    test_wr32(v, test_rd32(f + REC(0)));
    CHECK_MSG(broken_load(b, f, n, REC(1), v, 4, "is used twice", why, sizeof why), "%s", why);
    test_wr32(v, 70000);
    CHECK_MSG(broken_load(b, f, n, REC(2), v, 4, "slot = 70000", why, sizeof why), "%s", why);
    test_wr32(v, test_rd32(f + REC(3)));
    CHECK_MSG(broken_load(b, f, n, REC(2) + 4, v, 4, "not an earlier node", why, sizeof why), "%s", why);
    test_wr32(v, test_rd32(f + REC(0)));
    CHECK_MSG(broken_load(b, f, n, REC(2) + 4, v, 4, "not an earlier node", why, sizeof why), "%s", why);
    test_wr32(v, 0x30000u);
    CHECK_MSG(broken_load(b, f, n, REC(2) + 8, v, 4, "temp_binder", why, sizeof why), "%s", why);
    /* counts */
    test_wr32(v, 5);
    CHECK_MSG(broken_load(b, f, n, node, v, 4, "too small for 5 records", why, sizeof why), "%s", why);
    test_wr32(v, 17);
    CHECK_MSG(broken_load(b, f, n, info, v, 4, "INFO.control_points = 17", why, sizeof why), "%s", why);
    test_wr32(v, 0);
    CHECK_MSG(broken_load(b, f, n, strd + 4, v, 4, "STRD.segments = 0", why, sizeof why), "%s", why);
    test_wr32(v, 9);
    CHECK_MSG(broken_load(b, f, n, strd + 12, v, 4, "STRD.sampling = 9", why, sizeof why), "%s", why);
    wrf(v, nan);
    CHECK_MSG(broken_load(b, f, n, strd + 8, v, 4, "STRD.tip_variation", why, sizeof why), "%s", why);
    test_wr32(v, 40);
    CHECK_MSG(broken_load(b, f, n, sclp, v, 4, "SCLP grid 40 x", why, sizeof why), "%s", why);
    wrf(v, nan);
    CHECK_MSG(broken_load(b, f, n, sclp + 8 + 4 * 7, v, 4, "SCLP point 2 coordinate 1", why, sizeof why), "%s", why);
    test_wr32(v, 2);
    CHECK_MSG(broken_load(b, f, n, rand + 16, v, 4, "RAND.inc", why, sizeof why), "%s", why);
    test_wr32(v, 1000);
    CHECK_MSG(broken_load(b, f, n, slot + 8, v, 4, "cover", why, sizeof why), "%s", why);
    test_wr32(v, 99);
    CHECK_MSG(broken_load(b, f, n, 8, v, 4, "version = 99", why, sizeof why), "%s", why);
#undef REC
#undef GC
    free(f);
}

static void model_io_chunks_forward_compatible(void)
{
    /* an unknown ancillary chunk (lower-case tag) is skipped, an unknown
     * critical one (upper-case) is refused */
    hair_ctx *a = tiny_model(), *b = small_ctx();
    unsigned char *f, *g;
    size_t n, first, i;
    CHECK(a && b);
    f = save_alloc(a, &n);
    CHECK(f);
    g = (unsigned char *)malloc(n + 20);
    CHECK(g);
    first = test_rd32(f + 12);
    memcpy(g, f, first);
    memcpy(g + first, "colr", 4);
    test_wr32(g + first + 4, 5);
    for (i = 0; i < 8; i++) g[first + 12 + i] = (unsigned char)(i < 5 ? 'a' + i : 0);
    test_wr32(g + first + 8, test_crc32(g + first + 12, 5));
    memcpy(g + first + 20, f + first, n - first);
    fix_crcs(g, n + 20);
    CHECK_OK(hair_model_load(b, g, n + 20));
    CHECK(hair_model_hash(b) == hair_model_hash(a));
    g[first] = 'C';
    fix_crcs(g, n + 20);
    CHECK(hair_model_load(b, g, n + 20) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(hair_ctx_message(b), "unknown required chunk 'Colr'") != NULL, "%s", hair_ctx_message(b));
    free(g);
    free(f);
}

static void model_io_probe_messages(void)
{
    char msg[256];
    unsigned char junk[64];
    memset(junk, 'x', sizeof junk);
    CHECK(hair_model_probe(junk, sizeof junk, NULL, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK(strstr(msg, "signature") != NULL);
    CHECK(hair_model_probe(junk, 3, NULL, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK(strstr(msg, "truncated") != NULL);
    CHECK(hair_model_probe(NULL, 3, NULL, msg, sizeof msg) == HAIR_E_ARGUMENT);
    CHECK(hair_model_probe(junk, sizeof junk, NULL, msg, 4) == HAIR_E_FORMAT && strlen(msg) == 3);
}

static void model_io_table1_model(void)
{
    /* the paper's Table 1 load round trips too */
    hair_ctx *a = test_ctx_example(1), *b = test_ctx_new(NULL);
    unsigned char *f;
    size_t n;
    CHECK(a && b);
    f = save_alloc(a, &n);
    CHECK(f);
    CHECK(n > 1000000 && n < 3000000);
    CHECK_OK(hair_model_load(b, f, n));
    CHECK(hair_model_hash(b) == hair_model_hash(a));
    CHECK_OK(hair_update(b));
    CHECK(same_strands(a, b));
    free(f);
}

static void model_io_v1_file_keeps_loading(void)
{
    /* the committed file written by the first format version */
    hair_ctx *b = small_ctx(), *c = small_ctx();
    unsigned char *f, *g;
    size_t n, m;
    hair_model_file_info info;
    hair_model_stats st;
    f = test_read_whole_file(V1_FILE, &n);
    CHECK(b && c);
    if (getenv("HAIR_WRITE_MODEL_V1")) {
        /* regenerates the file (only ever for format version 1) */
        FILE *out;
        CHECK(HAIR_MODEL_FORMAT_VERSION == 1);
        free(f);
        CHECK_OK(build_recipe(c));
        f = save_alloc(c, &n);
        CHECK(f);
        out = fopen(V1_FILE, "wb");
        CHECK(out);
        CHECK(fwrite(f, 1, n, out) == n);
        fclose(out);
    }
    CHECK_MSG(f, "cannot read %s (run the tests from the repository root)", V1_FILE);
    CHECK_OK(hair_model_probe(f, n, &info, NULL, 0));
    CHECK(info.version == 1);
    CHECK_OK(hair_model_load(b, f, n));
    hair_model_get_stats(b, &st);
    CHECK(st.clusters == info.clusters && st.clusters > 10);
    CHECK(st.strands == 600 && st.segments == 12);
    CHECK_OK(hair_update(b));
    CHECK(hair_model_hash(b) == info.model_hash);
    /* saved again it is the same file while version 1 is current */
    g = save_alloc(b, &m);
    CHECK(g);
    if (HAIR_MODEL_FORMAT_VERSION == 1) CHECK(m == n && !memcmp(f, g, n));
    free(f);
    free(g);
}

static void model_io_names(void)
{
    /* names travel in the ancillary 'name' chunk; files without names are
     * unchanged, so older readers skip the chunk and newer ones need it
     * valid */
    hair_ctx *a = tiny_model(), *b = small_ctx();
    unsigned char *f0, *f, *g;
    size_t n0, n, at;
    char out[HAIR_MAX_NAME + 1];
    hair_cluster r0, r1, kid;
    CHECK(a && b);
    f0 = save_alloc(a, &n0);
    CHECK(f0);
    CHECK(chunk_payload(f0, n0, "name") == 0);
    r0 = hair_cluster_first_root(a);
    r1 = hair_cluster_next_sibling(a, r0);
    kid = hair_cluster_first_child(a, r1);
    CHECK_OK(hair_cluster_set_name(a, r0, "left"));
    CHECK_OK(hair_cluster_set_name(a, kid, "curl one"));
    f = save_alloc(a, &n);
    CHECK(f);
    at = chunk_payload(f, n, "name");
    CHECK(at != 0 && test_rd32(f + at) == 2);
    CHECK(n == n0 + 12 + 4 + (8 + 4) + (8 + 8));
    CHECK_OK(hair_model_load(b, f, n));
    CHECK(hair_model_hash(b) == hair_model_hash(a));
    CHECK(hair_cluster_get_name(b, hair_cluster_first_root(b), out, sizeof out) == 4 && !strcmp(out, "left"));
    CHECK(hair_cluster_get_name(b, hair_cluster_next_sibling(b, hair_cluster_first_root(b)), out, sizeof out) == 0);
    CHECK(hair_cluster_get_name(b, hair_cluster_first_child(b, hair_cluster_next_sibling(b, hair_cluster_first_root(b))), out, sizeof out) == 8 &&
          !strcmp(out, "curl one"));
    /* loading a file without names clears the ones in memory */
    CHECK_OK(hair_model_load(b, f0, n0));
    CHECK(hair_cluster_get_name(b, hair_cluster_first_root(b), out, sizeof out) == 0);
    /* bad entries are named with their offset, the model left alone */
    g = (unsigned char *)malloc(n);
    CHECK(g);
    {
        struct { size_t off; uint32_t v; const char *what; } bad[] = {
            {0, 3, "name.count = 3"},    /* more entries than the chunk holds */
            {4, 999, "slot = 999 is not a cluster"},
            {8, 0, "length = 0 must be 1..31"},
            {8, 40, "length = 40 must be 1..31"},
            {8, 31, "runs past the end"},
        };
        size_t i;
        for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            uint64_t h = hair_model_hash(b);
            memcpy(g, f, n);
            test_wr32(g + at + bad[i].off, bad[i].v);
            fix_crcs(g, n);
            CHECK(hair_model_load(b, g, n) == HAIR_E_FORMAT);
            CHECK_MSG(strstr(hair_ctx_message(b), bad[i].what) != NULL, "%s", hair_ctx_message(b));
            CHECK(hair_model_hash(b) == h);
        }
        /* the second entry names the first's slot */
        memcpy(g, f, n);
        memcpy(g + at + 16, g + at + 4, 4);
        fix_crcs(g, n);
        CHECK(hair_model_load(b, g, n) == HAIR_E_FORMAT);
        CHECK_MSG(strstr(hair_ctx_message(b), "named twice") != NULL, "%s", hair_ctx_message(b));
        /* a control character */
        memcpy(g, f, n);
        g[at + 13] = 0x0A;
        fix_crcs(g, n);
        CHECK(hair_model_load(b, g, n) == HAIR_E_FORMAT);
        CHECK_MSG(strstr(hair_ctx_message(b), "byte 1 = 0xa is a control character") != NULL, "%s", hair_ctx_message(b));
    }
    free(g);
    free(f);
    free(f0);
}

static void model_io_curls(void)
{
    /* curls travel in the CURL chunk, written only when some cluster is
     * curled; bad entries are named with their offset, the model left alone */
    hair_ctx *a = tiny_model(), *b = small_ctx();
    unsigned char *f0, *f, *g;
    size_t n0, n, at;
    hair_cluster r0, r1, kid;
    hair_curl_desc cd, got;
    CHECK(a && b);
    f0 = save_alloc(a, &n0);
    CHECK(f0);
    CHECK(chunk_payload(f0, n0, "CURL") == 0);
    r0 = hair_cluster_first_root(a);
    r1 = hair_cluster_next_sibling(a, r0);
    kid = hair_cluster_first_child(a, r1);
    hair_curl_desc_init(&cd);
    cd.turns = 1.0f; /* 8 segments hold 2 turns per unit of t */
    CHECK_OK(hair_cluster_curl(a, r1, &cd));
    cd.turns = -0.5f;
    cd.ramp = 0.5f;
    cd.radius = 0.3f;
    cd.phase = 1.25f;
    CHECK_OK(hair_cluster_curl(a, kid, &cd));
    CHECK_OK(hair_update(a));
    f = save_alloc(a, &n);
    CHECK(f);
    at = chunk_payload(f, n, "CURL");
    CHECK(at != 0 && test_rd32(f + at) == 2 && n == n0 + 12 + 4 + 2 * 20);
    CHECK_OK(hair_model_load(b, f, n));
    CHECK(hair_model_hash(b) == hair_model_hash(a));
    CHECK_OK(hair_update(b));
    CHECK(same_strands(a, b));
    CHECK_OK(hair_cluster_get_curl(b, hair_cluster_first_child(b, hair_cluster_next_sibling(b, hair_cluster_first_root(b))), &got));
    CHECK(got.turns == -0.5f && got.ramp == 0.5f && got.radius == 0.3f && got.phase == 1.25f);
    /* a file without curls clears the ones in memory */
    CHECK_OK(hair_model_load(b, f0, n0));
    CHECK_OK(hair_cluster_get_curl(b, hair_cluster_next_sibling(b, hair_cluster_first_root(b)), &got));
    CHECK(got.turns == 0 && got.radius == 0);
    g = (unsigned char *)malloc(n);
    CHECK(g);
    {
        struct { size_t off; uint32_t v; int as_float; float fv; const char *what; } bad[] = {
            {0, 3, 0, 0, "CURL.count = 3"},
            {4, 999, 0, 0, "slot = 999 is not a cluster"},
            {8, 0, 1, 1000.0f, "turns = 1000"},
            {8, 0, 2, 0, "turns = nan"},
            {12, 0, 1, 5000.0f, "phase = 5000"},
            {16, 0, 1, 1.0f, "ramp = 1 must be in [0, 1)"},
            {20, 0, 1, -1.0f, "radius = -1"},
            {8, 0, 1, 0.0f, "winds nothing"},
            {8, 0, 1, 2.5f, "more than STRD.segments = 8"}, /* 2.5 turns need 10 segments */
            {24, 0, 0, 0, "out of the nodes' pre-order"}, /* the second entry names slot 0, before the first */
        };
        size_t i;
        for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            uint64_t h = hair_model_hash(b);
            memcpy(g, f, n);
            if (bad[i].as_float == 1) wrf(g + at + bad[i].off, bad[i].fv);
            else if (bad[i].as_float == 2) test_wr32(g + at + bad[i].off, 0x7FC00000u);
            else test_wr32(g + at + bad[i].off, bad[i].v);
            if (bad[i].as_float == 1 && bad[i].fv == 0.0f) wrf(g + at + bad[i].off + 12, 0.0f); /* and radius 0 */
            fix_crcs(g, n);
            CHECK(hair_model_load(b, g, n) == HAIR_E_FORMAT);
            CHECK_MSG(strstr(hair_ctx_message(b), bad[i].what) != NULL, "%s: %s", bad[i].what, hair_ctx_message(b));
            CHECK(hair_model_hash(b) == h);
        }
    }
    free(g);
    free(f);
    free(f0);
    test_ctx_free(a);
    test_ctx_free(b);
}

static void model_io_refused_while_busy(void)
{
    hair_ctx *a = tiny_model(), *b = tiny_model();
    unsigned char *f;
    size_t n;
    uint32_t cnt;
    CHECK(a && b);
    f = save_alloc(a, &n);
    CHECK(f);
    {
        hair_edit_desc d;
        hair_edit_desc_init(&d);
        CHECK_OK(hair_edit_begin(b, hair_cluster_first_root(b), &d));
    }
    CHECK(hair_model_load(b, f, n) == HAIR_E_STATE);
    {
        /* saving during an edit is allowed: the model as the drag left it */
        size_t w;
        CHECK_OK(hair_model_save(b, NULL, 0, &w, NULL, 0));
    }
    CHECK_OK(hair_edit_end(b));
    CHECK_OK(hair_update_prepare(b, &cnt));
    CHECK(hair_model_load(b, f, n) == HAIR_E_STATE);
    {
        char msg[256];
        CHECK(hair_model_save(b, f, n, NULL, msg, sizeof msg) == HAIR_E_STATE);
        CHECK(strstr(msg, "update is open") != NULL);
    }
    CHECK_OK(hair_update_finish(b));
    free(f);
}

/* Temporary binders in a file are clusters of the file, never the node
 * itself, and bindings never make a cluster follow itself (the rule of
 * hair.h): each is refused with the model untouched. */
static void model_io_binders_checked(void)
{
    hair_ctx *a = tiny_model(), *b = small_ctx();
    hair_cluster r0, r1, k0;
    unsigned char *f, v[4];
    size_t n, node, rec;
    char why[512];
    uint64_t h;
    CHECK(a && b);
    r0 = hair_cluster_first_root(a);
    r1 = hair_cluster_next_sibling(a, r0);
    k0 = hair_cluster_first_child(a, r1);
    f = save_alloc(a, &n);
    CHECK(f);
    node = chunk_payload(f, n, "NODE");
    rec = test_rd32(f + node + 4);
#define REC(i) (node + 8 + (size_t)(i) * rec)
    /* pre-order: r0, r1, then r1's children */
    CHECK(test_rd32(f + REC(1)) == (r1.id & 0xFFFFu) - 1 && test_rd32(f + REC(2)) == (k0.id & 0xFFFFu) - 1);
    test_wr32(v, r1.id);
    CHECK_MSG(broken_load(b, f, n, REC(1) + 8, v, 4, "is the node itself", why, sizeof why), "%s", why);
    test_wr32(v, (7u << 16) | 1u); /* slot 0 with another generation */
    CHECK_MSG(broken_load(b, f, n, REC(1) + 8, v, 4, "is not a cluster of this file", why, sizeof why), "%s", why);
    test_wr32(v, 30u); /* a free slot */
    CHECK_MSG(broken_load(b, f, n, REC(1) + 8, v, 4, "is not a cluster of this file", why, sizeof why), "%s", why);
    /* r1 bound to its own child k0: r1 follows k0, which follows r1 */
    test_wr32(v, k0.id);
    memcpy(f + REC(1) + 8, v, 4);
    fix_crcs(f, n);
    h = hair_model_hash(b);
    CHECK(hair_model_load(b, f, n) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(hair_ctx_message(b), "follows itself") != NULL, "%s", hair_ctx_message(b));
    CHECK(hair_model_hash(b) == h);
    /* r0 bound to k0 is no cycle, and loads */
    test_wr32(v, 0);
    memcpy(f + REC(1) + 8, v, 4);
    test_wr32(v, k0.id);
    memcpy(f + REC(0) + 8, v, 4);
    fix_crcs(f, n);
    CHECK_OK(hair_model_load(b, f, n));
    CHECK(hair_cluster_temporary_binder(b, hair_cluster_first_root(b)).id == k0.id);
#undef REC
    free(f);
}

const test_case model_io_tests[] = {
    {"model_io_binders_checked", model_io_binders_checked},
    {"model_io_crc_reference", model_io_crc_reference},
    {"model_io_curls", model_io_curls},
    {"model_io_round_trip", model_io_round_trip},
    {"model_io_edits_continue_identically", model_io_edits_continue_identically},
    {"model_io_empty_and_defaults", model_io_empty_and_defaults},
    {"model_io_capacity_and_size_query", model_io_capacity_and_size_query},
    {"model_io_every_prefix_rejected", model_io_every_prefix_rejected},
    {"model_io_every_byte_flip_rejected", model_io_every_byte_flip_rejected},
    {"model_io_bad_fields_named", model_io_bad_fields_named},
    {"model_io_chunks_forward_compatible", model_io_chunks_forward_compatible},
    {"model_io_probe_messages", model_io_probe_messages},
    {"model_io_table1_model", model_io_table1_model},
    {"model_io_v1_file_keeps_loading", model_io_v1_file_keeps_loading},
    {"model_io_names", model_io_names},
    {"model_io_refused_while_busy", model_io_refused_while_busy},
    {NULL, NULL},
};
