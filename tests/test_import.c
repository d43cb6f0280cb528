/* Imports of hair made by others (import*.c): every TressFX hairstyle of
 * ../shared/data (2.0 ASCII, 3.0 and 4.0 binary) with its documented
 * counts, the ASCII and binary ponytails agreeing, exporter -> importer
 * identical for .hair, units and axes, and bad files: every truncated
 * prefix rejected, input at the very end of its buffer, faults named. */
#include "test.h"

typedef struct strands {
    hair_ref_strands s;
    hair_import_info info;
} strands;

static void strands_free(strands *st)
{
    free(st->s.positions);
    free(st->s.first_point);
    free(st->s.strand_uv);
    free(st->s.colors);
    memset(st, 0, sizeof *st);
}


/* Probes and imports buf; 0 on failure with the message in why. */
static int import_all(const unsigned char *buf, size_t n, const hair_import_desc *d, strands *st, char *why, size_t cap)
{
    hair_result r;
    memset(st, 0, sizeof *st);
    hair_import_info_init(&st->info);
    r = hair_import_probe(buf, n, d, &st->info, why, cap);
    if (r) return 0;
    hair_ref_strands_init(&st->s);
    st->s.strands_cap = st->info.strands;
    st->s.points_cap = st->info.points;
    st->s.positions = (float *)malloc(12 * (size_t)st->info.points + 12);
    st->s.first_point = (uint32_t *)malloc(4 * ((size_t)st->info.strands + 1));
    st->s.strand_uv = (float *)malloc(8 * (size_t)st->info.strands + 8);
    st->s.colors = (float *)malloc(12 * (size_t)st->info.points + 12);
    if (!st->s.positions || !st->s.first_point || !st->s.strand_uv || !st->s.colors) return 0;
    r = hair_import(buf, n, d, &st->s, NULL, why, cap);
    return r == HAIR_OK;
}

static int import_file(const char *rel, const hair_import_desc *d, strands *st, char *why, size_t cap)
{
    char path[512];
    size_t n;
    unsigned char *b;
    int ok;
    snprintf(path, sizeof path, "%s/%s", test_data_dir(), rel);
    b = test_read_whole_file(path, &n);
    if (!b) {
        snprintf(why, cap, "cannot read %.200s", path);
        return 0;
    }
    ok = import_all(b, n, d, st, why, cap);
    free(b);
    return ok;
}

typedef struct known {
    const char *path;
    uint32_t version, strands, points_per_strand;
} known;

static const known shared_files[] = {
    {"tressfx_ponytail/front_top.tfx", 3, 876, 16},
    {"tressfx_ponytail/side.tfx", 3, 3066, 16},
    {"tressfx_ponytail/back.tfx", 3, 517, 16},
    {"tressfx_ponytail/tail.tfx", 3, 474, 16},
    {"tressfx_testhair1/TestHair1.tfx", 3, 10027, 4},
    {"tressfx_ratboy/Ratboy_mohawk.tfx", 4, 2228, 32},
    {"sintel/GEO-sintel_hair_emit.001-sintel_hair.tfx", 4, 228, 32},
    {"tressfx2_ascii_ruby/ruby_long_hair_16_guide.tfx", 2, 3000, 16},
    {"tressfx2_ascii_ruby/ruby_short_hair_16_guide.tfx", 2, 1867, 16},
    {"tressfx2_ascii_ruby/hair_free_16_guide.tfx", 2, 3942, 16},
    {"tressfx2_ascii_ruby/hair_front_16_guide.tfx", 2, 93, 16},
    {"tressfx2_ascii_ruby/hair_pulled_16_guide.tfx", 2, 517, 16},
    {"tressfx2_ascii_ruby/hair_tail_16_guide.tfx", 2, 474, 16},
};

static void import_shared_tressfx_files(void)
{
    size_t i;
    char why[256];
    const char *dir;
    REQUIRE_DATA(dir);
    for (i = 0; i < sizeof shared_files / sizeof shared_files[0]; i++) {
        const known *k = &shared_files[i];
        strands st;
        int ok = import_file(k->path, NULL, &st, why, sizeof why);
        CHECK_MSG(ok, "%s: %s", k->path, why);
        CHECK_MSG(st.info.format == HAIR_FORMAT_TFX && st.info.version == k->version, "%s: version %u", k->path, st.info.version);
        CHECK_MSG(st.info.strands == k->strands && st.s.strand_count == k->strands, "%s: %u strands", k->path, st.info.strands);
        CHECK(st.info.points == k->strands * k->points_per_strand);
        CHECK(st.info.min_points == k->points_per_strand && st.info.max_points == k->points_per_strand);
        CHECK(st.s.first_point[k->strands] == st.info.points);
        if (i == 5) {
            /* the mohawk's near-zero-length strands import (and are counted) */
            printf("  import: Ratboy mohawk: %u strands, %u of them (almost) zero-length, box (%.3f %.3f %.3f)..(%.3f %.3f %.3f) m\n",
                   st.info.strands, st.info.zero_length_strands, (double)st.info.box_min[0], (double)st.info.box_min[1],
                   (double)st.info.box_min[2], (double)st.info.box_max[0], (double)st.info.box_max[1], (double)st.info.box_max[2]);
            CHECK(st.info.has_strand_uv);
            CHECK(st.info.zero_length_strands == 4);
            CHECK_NEAR(st.info.box_min[1], 0.214, 0.001);
            CHECK_NEAR(st.info.box_max[1], 1.11, 0.01);
        }
        strands_free(&st);
    }
}

/* Largest vertex distance between ASCII strand a (z negated) and binary strand b. */
static float strand_gap(const strands *A, uint32_t a, const strands *B, uint32_t b)
{
    uint32_t j, n = A->s.first_point[a + 1] - A->s.first_point[a];
    float worst = 0;
    for (j = 0; j < n; j++) {
        const float *p = A->s.positions + 3 * (size_t)(A->s.first_point[a] + j), *q = B->s.positions + 3 * (size_t)(B->s.first_point[b] + j);
        float dx = p[0] - q[0], dy = p[1] - q[1], dz = -p[2] - q[2], d = sqrtf(dx * dx + dy * dy + dz * dz);
        if (d > worst) worst = d;
    }
    return worst;
}

/* Every ASCII strand matches one of the binary parts' strands. */
static int ascii_matches(const strands *A, const strands *parts, uint32_t nparts, float tol, float *worst_out, char *why, size_t cap)
{
    uint32_t a, k, b;
    float worst_all = 0;
    for (a = 0; a < A->s.strand_count; a++) {
        const float *r = A->s.positions + 3 * (size_t)A->s.first_point[a];
        float best = 1e30f;
        for (k = 0; k < nparts; k++)
            for (b = 0; b < parts[k].s.strand_count; b++) {
                const float *q = parts[k].s.positions + 3 * (size_t)parts[k].s.first_point[b];
                float dx = r[0] - q[0], dy = r[1] - q[1], dz = -r[2] - q[2];
                if (dx * dx + dy * dy + dz * dz > 0.01f) continue; /* roots far apart */
                {
                    float g = strand_gap(A, a, &parts[k], b);
                    if (g < best) best = g;
                }
            }
        if (best > tol) {
            snprintf(why, cap, "ASCII strand %u: nearest binary strand %.4g away", a, (double)best);
            return 0;
        }
        if (best > worst_all) worst_all = best;
    }
    *worst_out = worst_all;
    return 1;
}

static void import_ponytail_ascii_matches_binary(void)
{
    strands fr, side, back, freeh, pulled;
    char why[256];
    float worst1, worst2;
    const char *dir;
    REQUIRE_DATA(dir);
    CHECK_MSG(import_file("tressfx_ponytail/front_top.tfx", NULL, &fr, why, sizeof why), "%s", why);
    CHECK_MSG(import_file("tressfx_ponytail/side.tfx", NULL, &side, why, sizeof why), "%s", why);
    CHECK_MSG(import_file("tressfx_ponytail/back.tfx", NULL, &back, why, sizeof why), "%s", why);
    CHECK_MSG(import_file("tressfx2_ascii_ruby/hair_free_16_guide.tfx", NULL, &freeh, why, sizeof why), "%s", why);
    CHECK_MSG(import_file("tressfx2_ascii_ruby/hair_pulled_16_guide.tfx", NULL, &pulled, why, sizeof why), "%s", why);
    /* hair_free = front_top + side, hair_pulled = back: z mirrored, reordered */
    CHECK(freeh.s.strand_count == fr.s.strand_count + side.s.strand_count);
    CHECK(pulled.s.strand_count == back.s.strand_count);
    {
        strands parts[2];
        parts[0] = fr;
        parts[1] = side;
        CHECK_MSG(ascii_matches(&freeh, parts, 2, 0.0015f, &worst1, why, sizeof why), "hair_free: %s", why);
    }
    CHECK_MSG(ascii_matches(&pulled, &back, 1, 0.0015f, &worst2, why, sizeof why), "hair_pulled: %s", why);
    printf("  import: ponytail ASCII vs binary: every strand within %.2g (free) and %.2g (pulled) units\n", (double)worst1, (double)worst2);
    strands_free(&fr);
    strands_free(&side);
    strands_free(&back);
    strands_free(&freeh);
    strands_free(&pulled);
}

static hair_ctx *small_model(void)
{
    return test_ctx_small(4, 4, 2, 120, 6);
}

static unsigned char *export_alloc(hair_ctx *ctx, int32_t format, const hair_export_desc *d, size_t *n)
{
    size_t need = 0;
    unsigned char *b;
    *n = 0;
    if (hair_export(ctx, format, d, NULL, 0, &need, NULL, 0) != HAIR_OK) return NULL;
    b = (unsigned char *)malloc(need ? need : 1);
    if (!b || hair_export(ctx, format, d, b, need, n, NULL, 0) != HAIR_OK) {
        free(b);
        return NULL;
    }
    return b;
}

static void import_hair_export_round_trip(void)
{
    hair_ctx *ctx = small_model();
    hair_strands_view v;
    unsigned char *b;
    size_t n;
    strands st;
    char why[256];
    const float gold[3] = {0.9f, 0.7f, 0.2f};
    uint32_t i;
    CHECK(ctx);
    CHECK_OK(hair_cluster_set_color(ctx, hair_cluster_first_root(ctx), gold));
    hair_strands_get_view(ctx, &v);
    b = export_alloc(ctx, HAIR_FORMAT_HAIR, NULL, &n);
    CHECK(b);
    CHECK(hair_import_detect(b, n) == HAIR_FORMAT_HAIR);
    CHECK_MSG(import_all(b, n, NULL, &st, why, sizeof why), "%s", why);
    CHECK(st.info.format == HAIR_FORMAT_HAIR && st.info.has_colors);
    CHECK(st.s.strand_count == v.strand_count && st.s.point_count == v.strand_count * v.vertices_per_strand);
    CHECK(!memcmp(st.s.positions, v.positions, 12 * (size_t)st.s.point_count)); /* bit for bit */
    for (i = 0; i <= v.strand_count; i++) CHECK(st.s.first_point[i] == i * v.vertices_per_strand);
    CHECK(st.s.colors[0] == 0.9f || st.s.colors[0] == 0.36f);
    strands_free(&st);
    free(b);
    /* z-up export read back as z-up is the y-up strand buffer, exactly;
     * scaled to metres and back, within rounding */
    {
        hair_export_desc ed;
        hair_import_desc id;
        hair_export_desc_init(&ed);
        ed.up_axis = HAIR_UP_Z;
        b = export_alloc(ctx, HAIR_FORMAT_HAIR, &ed, &n);
        CHECK(b);
        hair_import_desc_init(&id);
        id.up_axis = HAIR_UP_Z;
        CHECK_MSG(import_all(b, n, &id, &st, why, sizeof why), "%s", why);
        for (i = 0; i < 3 * st.s.point_count; i++) CHECK(st.s.positions[i] == v.positions[i] || (st.s.positions[i] == 0 && v.positions[i] == 0));
        strands_free(&st);
        free(b);
        ed.up_axis = HAIR_UP_Y;
        ed.scale = 0.01f;
        b = export_alloc(ctx, HAIR_FORMAT_TFX, &ed, &n);
        CHECK(b);
        id.up_axis = HAIR_UP_Y;
        id.scale = 100.0f;
        CHECK_MSG(import_all(b, n, &id, &st, why, sizeof why), "%s", why);
        CHECK(st.info.version == 4 && st.info.has_strand_uv && st.info.min_points == 8);
        for (i = 0; i < v.strand_count; i++) CHECK_NEAR(st.s.positions[3 * (size_t)i * 8 + 1], v.positions[3 * (size_t)i * v.vertices_per_strand + 1], 1e-4);
        strands_free(&st);
        free(b);
    }
}

/* Every prefix of buf is rejected, read from the very end of a block. */
static int every_prefix_rejected(const unsigned char *buf, size_t n, size_t step, char *why, size_t cap)
{
    size_t len;
    for (len = 0; len < n; len += (len < 512 || len + 600 > n) ? 1 : step) {
        unsigned char *m = (unsigned char *)malloc(len ? len : 1);
        hair_import_info info;
        hair_result r;
        if (!m) return 0;
        if (len) memcpy(m, buf, len);
        r = hair_import_probe(len ? m : m + 1, len, NULL, &info, NULL, 0);
        free(m);
        if (r != HAIR_E_FORMAT) {
            snprintf(why, cap, "the prefix of %u of %u bytes: %s", (unsigned)len, (unsigned)n, hair_result_str(r));
            return 0;
        }
    }
    return 1;
}

static void import_truncated_prefixes(void)
{
    hair_ctx *ctx = small_model();
    unsigned char *b;
    size_t n;
    char why[256];
    int32_t f;
    CHECK(ctx);
    for (f = HAIR_FORMAT_HAIR; f <= HAIR_FORMAT_TFX; f += HAIR_FORMAT_TFX - HAIR_FORMAT_HAIR) {
        b = export_alloc(ctx, f, NULL, &n);
        CHECK(b);
        CHECK_MSG(every_prefix_rejected(b, n, 1, why, sizeof why), "%s: %s", hair_format_name(f), why);
        free(b);
    }
    {
        /* a small TressFX 2.0 ASCII file, and the same in binary 3.0 */
        static const char text[] = "version 2.0\nscale 2.0\nrotation 0 0 0\ntranslation 1 0 0\nbothEndsImmovable 0\n"
                                   "maxNumVerticesInStrand 3\nnumStrands 2\nis sorted 1\n"
                                   "strand 0 numVerts 3 texcoord 0.5 0.25\n0 0 0\n0 -1 0\n0 -2.5 0.5e1\n"
                                   "strand 1 numVerts 3 texcoord 0.000000 000000\n1 0 0\n1 -1 0\n1 -2 0\n";
        strands st;
        CHECK_MSG(import_all((const unsigned char *)text, sizeof text - 1, NULL, &st, why, sizeof why), "%s", why);
        CHECK(st.info.version == 2 && st.s.strand_count == 2 && st.s.point_count == 6);
        CHECK(st.s.positions[0] == 1 && st.s.positions[7] == -5 && st.s.positions[8] == 10);
        CHECK(st.s.strand_uv[0] == 0.5f && st.s.strand_uv[1] == 0.25f);
        strands_free(&st);
        CHECK_MSG(every_prefix_rejected((const unsigned char *)text, sizeof text - 1, 1, why, sizeof why), "tfx 2.0: %s", why);
    }
}

/* Real files: every prefix near both ends, a stride in between. */
static void import_shared_truncated_prefixes(void)
{
    static const char *const files[] = {"tressfx_ponytail/back.tfx", "sintel/GEO-sintel_hair_emit.001-sintel_hair.tfx",
                                        "tressfx2_ascii_ruby/hair_front_16_guide.tfx"};
    const char *dir;
    unsigned char *b;
    size_t i, n;
    char why[256];
    REQUIRE_DATA(dir);
    for (i = 0; i < 3; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        b = test_read_whole_file(path, &n);
        CHECK_MSG(b, "cannot read %s", path);
        CHECK_MSG(every_prefix_rejected(b, n, 997, why, sizeof why), "%s: %s", files[i], why);
        free(b);
    }
}

static void import_bad_files_named(void)
{
    hair_ctx *ctx = small_model();
    unsigned char *b;
    size_t n;
    char why[256];
    hair_import_info info;
    uint32_t nan = 0x7FC00000u;
    CHECK(ctx);
    b = export_alloc(ctx, HAIR_FORMAT_HAIR, NULL, &n);
    CHECK(b);
    memcpy(b + 128 + 12 * 5 + 4, &nan, 4);
    CHECK(hair_import_probe(b, n, NULL, &info, why, sizeof why) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(why, "offset 188: strand 0 point 5 is not finite"), "%s", why);
    b[8] = (unsigned char)(b[8] - 1); /* the point count */
    CHECK(hair_import_probe(b, n, NULL, &info, why, sizeof why) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(why, "offset 8: point count"), "%s", why);
    b[12] = 0x40;
    CHECK(hair_import_probe(b, n, NULL, &info, why, sizeof why) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(why, "offset 12"), "%s", why);
    free(b);
    b = export_alloc(ctx, HAIR_FORMAT_TFX, NULL, &n);
    CHECK(b);
    b[5] = 0x7F; /* a huge strand count */
    CHECK(hair_import_probe(b, n, NULL, &info, why, sizeof why) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(why, "run past"), "%s", why);
    free(b);
    {
        static const char text[] = "version 2.0\nnumStrands 1\nstrand 0 numVerts 2\n0 0 0\n0 nan 0\n";
        static const char rot[] = "version 2.0\nrotation 0 90 0\nnumStrands 0\n";
        static const char more[] = "version 2.0\nnumStrands 0\nstrand 0 numVerts 1\n0 0 0\n";
        CHECK(hair_import_probe(text, sizeof text - 1, NULL, &info, why, sizeof why) == HAIR_E_FORMAT);
        CHECK_MSG(strstr(why, "line 5: a coordinate expected, not a number"), "%s", why);
        CHECK(hair_import_probe(rot, sizeof rot - 1, NULL, &info, why, sizeof why) == HAIR_E_FORMAT);
        CHECK_MSG(strstr(why, "rotation 0 90 0 is not supported"), "%s", why);
        CHECK(hair_import_probe(more, sizeof more - 1, NULL, &info, why, sizeof why) == HAIR_E_FORMAT);
        CHECK_MSG(strstr(why, "more data"), "%s", why);
    }
    {
        unsigned char junk[16] = {1, 2, 3};
        hair_import_desc d;
        hair_ref_strands s;
        CHECK(hair_import_probe(junk, sizeof junk, NULL, &info, why, sizeof why) == HAIR_E_FORMAT);
        CHECK(hair_import_detect(junk, sizeof junk) == 0);
        CHECK(hair_import_probe(NULL, 0, NULL, &info, why, sizeof why) == HAIR_E_ARGUMENT);
        hair_import_desc_init(&d);
        d.scale = 0;
        CHECK(hair_import_probe(junk, sizeof junk, &d, &info, why, sizeof why) == HAIR_E_ARGUMENT);
        hair_ref_strands_init(&s);
        CHECK(hair_import(junk, sizeof junk, NULL, &s, NULL, why, sizeof why) == HAIR_E_ARGUMENT);
    }
    {
        /* too small a capacity: the counts are reported, nothing written */
        hair_ref_strands s;
        float pos[6];
        uint32_t fp[3];
        b = export_alloc(ctx, HAIR_FORMAT_HAIR, NULL, &n);
        CHECK(b);
        hair_ref_strands_init(&s);
        s.positions = pos;
        s.first_point = fp;
        s.strands_cap = 2;
        s.points_cap = 2;
        CHECK(hair_import(b, n, NULL, &s, NULL, why, sizeof why) == HAIR_E_CAPACITY);
        CHECK(s.strand_count == 120 && s.point_count == 120 * 7);
        free(b);
    }
}

const test_case import_tests[] = {
    {"import_shared_tressfx_files", import_shared_tressfx_files},
    {"import_ponytail_ascii_matches_binary", import_ponytail_ascii_matches_binary},
    {"import_hair_export_round_trip", import_hair_export_round_trip},
    {"import_truncated_prefixes", import_truncated_prefixes},
    {"import_shared_truncated_prefixes", import_shared_truncated_prefixes},
    {"import_bad_files_named", import_bad_files_named},
    {NULL, NULL},
};
