/* The USC-HairSalon .data importer (import_usc.c): fixtures written here
 * from the documented layout (int32 strand count, then per strand an int32
 * vertex count and that many float32 xyz; one vertex = a bald root), read
 * back exactly, detected without a signature, and bad files refused with
 * the offset named: every truncated prefix, bytes after the strands,
 * negative and zero counts, counts past the end, NaN. Inputs sit at the
 * very end of a malloc'd block so an over-read trips ASan. */
#include "test.h"

typedef struct bytes {
    unsigned char b[4096];
    size_t n;
} bytes;

static void put32(bytes *w, uint32_t v)
{
    w->b[w->n++] = (unsigned char)v;
    w->b[w->n++] = (unsigned char)(v >> 8);
    w->b[w->n++] = (unsigned char)(v >> 16);
    w->b[w->n++] = (unsigned char)(v >> 24);
}

static void putf(bytes *w, float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    put32(w, u);
}

/* Three strands: 3 vertices, a bald root, 2 vertices. */
static const float fixture_points[6][3] = {{0, 1, 2}, {0.5f, -1, 2.25f}, {1, -3, 2.5f}, {4, 5, 6}, {-1, 0, 0}, {-1, -2, 0.125f}};
static const uint32_t fixture_counts[3] = {3, 1, 2};

static void fixture(bytes *w)
{
    uint32_t s, v, at = 0;
    w->n = 0;
    put32(w, 3);
    for (s = 0; s < 3; s++) {
        put32(w, fixture_counts[s]);
        for (v = 0; v < fixture_counts[s]; v++, at++) {
            putf(w, fixture_points[at][0]);
            putf(w, fixture_points[at][1]);
            putf(w, fixture_points[at][2]);
        }
    }
}

/* The bytes placed at the very end of a block of their own. */
static unsigned char *at_end(const unsigned char *p, size_t n, void **block)
{
    unsigned char *b = (unsigned char *)malloc(n ? n : 1);
    *block = b;
    if (!b) return NULL;
    if (n) memcpy(b, p, n);
    return b;
}

static hair_result probe(const unsigned char *p, size_t n, hair_import_info *info, char *msg, size_t cap)
{
    void *block;
    unsigned char *b = at_end(p, n, &block);
    hair_import_desc d;
    hair_result r;
    hair_import_desc_init(&d);
    d.format = HAIR_FORMAT_USC;
    hair_import_info_init(info);
    r = hair_import_probe(b, n, &d, info, msg, cap);
    free(block);
    return r;
}

static void usc_fixture_reads_back(void)
{
    bytes w;
    hair_import_info info;
    hair_ref_strands s;
    float pos[3 * 6];
    uint32_t fp[4], i;
    char msg[256];
    fixture(&w);
    CHECK(hair_import_detect(w.b, w.n) == HAIR_FORMAT_USC);
    CHECK_MSG(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_OK, "%s", msg);
    CHECK(info.format == HAIR_FORMAT_USC && info.strands == 3 && info.points == 6);
    CHECK(info.min_points == 1 && info.max_points == 3);
    CHECK(info.zero_length_strands == 1); /* the bald root */
    CHECK(info.box_min[1] == -3 && info.box_max[1] == 5);
    hair_ref_strands_init(&s);
    s.positions = pos;
    s.first_point = fp;
    s.strands_cap = 3;
    s.points_cap = 6;
    CHECK_OK(hair_import(w.b, w.n, NULL, &s, &info, msg, sizeof msg)); /* detected */
    CHECK(s.strand_count == 3 && s.point_count == 6);
    CHECK(fp[0] == 0 && fp[1] == 3 && fp[2] == 4 && fp[3] == 6);
    for (i = 0; i < 6; i++) CHECK(!memcmp(pos + 3 * i, fixture_points[i], 12)); /* bit for bit */
    CHECK(!strcmp(hair_format_name(HAIR_FORMAT_USC), "USC-HairSalon .data"));
    /* units and axes as for the other formats */
    {
        hair_import_desc d;
        hair_import_desc_init(&d);
        d.scale = 100;
        d.up_axis = HAIR_UP_Z;
        CHECK_OK(hair_import(w.b, w.n, &d, &s, NULL, msg, sizeof msg));
        CHECK(pos[0] == 0 && pos[1] == 200 && pos[2] == -100); /* (x, z, -y) x 100 */
    }
    /* an empty database entry: no strands at all */
    w.n = 0;
    put32(&w, 0);
    CHECK(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_OK && info.strands == 0);
}

static void usc_every_prefix_and_suffix_refused(void)
{
    bytes w;
    hair_import_info info;
    char msg[256];
    size_t len;
    fixture(&w);
    for (len = 0; len < w.n; len++) {
        hair_result r = probe(w.b, len, &info, msg, sizeof msg);
        CHECK_MSG(r == HAIR_E_FORMAT, "prefix of %u of %u bytes: %s", (unsigned)len, (unsigned)w.n, hair_result_str(r));
        CHECK(hair_import_detect(w.b, len) != HAIR_FORMAT_USC || len == 4);
    }
    w.b[w.n++] = 0; /* one byte too many */
    CHECK(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(msg, "1 bytes after the last of 3 strands"), "%s", msg);
    CHECK(hair_import_detect(w.b, w.n) == 0);
}

static void usc_bad_counts_named(void)
{
    bytes w;
    hair_import_info info;
    char msg[256];
    fixture(&w);
    w.b[4] = 0; /* strand 0 vertex count 0 */
    CHECK(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(msg, "offset 4: strand 0 vertex count = 0"), "%s", msg);
    fixture(&w);
    w.b[7] = 0x80; /* negative vertex count */
    CHECK(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(msg, "is negative"), "%s", msg);
    fixture(&w);
    w.b[3] = 0x80; /* negative strand count */
    CHECK(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(msg, "offset 0: strand count = "), "%s", msg);
    fixture(&w);
    w.b[0] = 0xFF; /* 255 strands: far more than the bytes hold */
    CHECK(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(msg, "255 strands need"), "%s", msg);
    fixture(&w);
    w.b[4] = 0xFF; /* strand 0 claims 255 vertices */
    CHECK(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(msg, "run past the end"), "%s", msg);
    fixture(&w);
    {
        uint32_t nan = 0x7FC00000u;
        memcpy(w.b + 8 + 12 + 4, &nan, 4); /* strand 0 point 1 y */
    }
    CHECK(probe(w.b, w.n, &info, msg, sizeof msg) == HAIR_E_FORMAT);
    CHECK_MSG(strstr(msg, "offset 20: strand 0 point 1 is not finite"), "%s", msg);
    /* counts of every size near the limits end quickly and cleanly */
    {
        static unsigned char big[16] = {0xFF, 0xFF, 0xFF, 0x7F, 0xFF, 0xFF, 0xFF, 0x7F};
        CHECK(probe(big, sizeof big, &info, msg, sizeof msg) == HAIR_E_FORMAT);
        big[0] = 1;
        big[1] = big[2] = big[3] = 0;
        CHECK(probe(big, sizeof big, &info, msg, sizeof msg) == HAIR_E_FORMAT);
    }
}

const test_case import_usc_tests[] = {
    {"usc_fixture_reads_back", usc_fixture_reads_back},
    {"usc_every_prefix_and_suffix_refused", usc_every_prefix_and_suffix_refused},
    {"usc_bad_counts_named", usc_bad_counts_named},
    {NULL, NULL},
};
