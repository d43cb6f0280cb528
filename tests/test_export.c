/* Exports of the generated strands (export*.c): cyHair .hair, USD .usda,
 * TressFX 4.0 .tfx and OBJ polylines; the level of detail (strand subset,
 * Catmull-Rom resampling), units and axes, size queries, and that text
 * floats read back exactly. */
#include "test.h"
#include "export.h"

static float rdf(const unsigned char *p)
{
    uint32_t u = test_rd32(p);
    float f;
    memcpy(&f, &u, 4);
    return f;
}

/* The message of the last failed export_alloc. */
static char export_message[256];

/* Exports into a malloc'd buffer (checking the size query on the way). */
static unsigned char *export_alloc(hair_ctx *ctx, int32_t format, const hair_export_desc *d, size_t *n)
{
    size_t need = 0, got = 0;
    unsigned char *b;
    *n = 0;
    if (hair_export(ctx, format, d, NULL, 0, &need, export_message, sizeof export_message) != HAIR_OK || !need) return NULL;
    b = (unsigned char *)malloc(need + 1);
    if (!b) return NULL;
    if (hair_export(ctx, format, d, b, need, &got, export_message, sizeof export_message) != HAIR_OK || got != need) {
        free(b);
        return NULL;
    }
    b[need] = 0; /* text formats: a C string */
    *n = need;
    return b;
}

static hair_ctx *small_model(void)
{
    return test_ctx_small(11, 6, 3, 1500, 20);
}

static void export_float_text_round_trips(void)
{
    /* 9 significant digits read back as the same float, for every kind
     * of value: random bit patterns, small integers, powers of ten */
    uint32_t seed = 12345u, i;
    char buf[64], ref[64];
    printf("  export: float text seed %u\n", seed);
    for (i = 0; i < 200000; i++) {
        hair__wr w;
        float f, g;
        uint32_t bits;
        seed = seed * 1664525u + 1013904223u;
        bits = i < 100000 ? seed : (i < 150000 ? 0 : 1);
        if (i < 100000) memcpy(&f, &bits, 4);
        else if (i < 150000) f = (float)(i - 125000) * 0.25f;
        else f = (float)(i - 175000) * 1e-3f;
        if (!isfinite(f)) continue;
        w.buf = (unsigned char *)buf;
        w.cap = sizeof buf - 1;
        w.at = 0;
        hair__wr_float(&w, f);
        CHECK(w.at < sizeof buf);
        buf[w.at] = 0;
        g = strtof(buf, NULL);
        CHECK_MSG(g == f || (g == 0 && f == 0), "%.9g written as %s reads %.9g", (double)f, buf, (double)g);
        /* the float's value rounded to 9 significant digits: within half
         * a unit of the 9th (ties may go either way) */
        if (f != 0) {
            double unit;
            snprintf(ref, sizeof ref, "%.8e", (double)f);
            unit = pow(10.0, atoi(strchr(ref, 'e') + 1) - 8);
            CHECK_MSG(fabs(strtod(buf, NULL) - (double)f) <= 0.5000001 * unit, "%.12g written as %s, not rounded to 9 digits (%s)",
                      (double)f, buf, ref);
        }
        CHECK_MSG(w.at <= 16, "%s is long", buf);
    }
    {
        hair__wr w;
        w.buf = (unsigned char *)buf;
        w.cap = sizeof buf;
        w.at = 0;
        hair__wr_float(&w, 0.5f);
        hair__wr_str(&w, " ");
        hair__wr_float(&w, -12.0f);
        hair__wr_str(&w, " ");
        hair__wr_float(&w, 1e-7f);
        hair__wr_str(&w, " ");
        hair__wr_float(&w, 3e20f);
        buf[w.at] = 0;
        /* 3e20f is 3.0000000601e20; exponents are not padded */
        CHECK_MSG(!strcmp(buf, "0.5 -12 1.00000001e-7 3.00000006e+20"), "%s", buf);
    }
}

static void export_size_queries_and_errors(void)
{
    hair_ctx *ctx = small_model();
    hair_export_desc d;
    int32_t f;
    unsigned char tiny[64];
    char msg[256];
    size_t need, w;
    CHECK(ctx);
    for (f = HAIR_FORMAT_HAIR; f <= HAIR_FORMAT_OBJ; f++) {
        unsigned char *b = export_alloc(ctx, f, NULL, &need);
        CHECK_MSG(b, "format %d: %s", (int)f, export_message);
        free(b);
        CHECK(hair_export(ctx, f, NULL, tiny, sizeof tiny, &w, msg, sizeof msg) == HAIR_E_CAPACITY);
        CHECK(w == need);
        CHECK(strstr(msg, "bytes") != NULL);
        CHECK(hair_export(ctx, f, NULL, tiny, sizeof tiny, &w, NULL, 0) == HAIR_E_CAPACITY); /* no message wanted */
    }
    CHECK(hair_export(ctx, 99, NULL, NULL, 0, &w, msg, sizeof msg) == HAIR_E_ARGUMENT);
    CHECK(strstr(msg, "format = 99") != NULL);
    CHECK(hair_export(ctx, HAIR_FORMAT_MODEL, NULL, NULL, 0, &w, NULL, 0) == HAIR_E_ARGUMENT);
    hair_export_desc_init(&d);
    d.scale = -1;
    CHECK(hair_export(ctx, HAIR_FORMAT_OBJ, &d, NULL, 0, &w, msg, sizeof msg) == HAIR_E_ARGUMENT);
    CHECK(strstr(msg, "scale") != NULL);
    CHECK(strcmp(hair_ctx_message(ctx), "") == 0); /* a read of the context leaves no message in it */
    hair_export_desc_init(&d);
    d.segments = 300;
    CHECK(hair_export(ctx, HAIR_FORMAT_OBJ, &d, NULL, 0, &w, msg, sizeof msg) == HAIR_E_ARGUMENT);
    CHECK(strstr(msg, "segments = 300") != NULL);
    hair_export_desc_init(&d);
    d.up_axis = 7;
    CHECK(hair_export(ctx, HAIR_FORMAT_OBJ, &d, NULL, 0, &w, msg, 8) == HAIR_E_ARGUMENT);
    CHECK(strlen(msg) == 7); /* truncated to the buffer */
    /* stale strands are refused */
    {
        hair_gc g;
        hair_cluster c = hair_cluster_first_root(ctx);
        while (hair_cluster_first_child(ctx, c).id) c = hair_cluster_first_child(ctx, c);
        CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
        g.points[g.control_points - 1][0] += 1.0f;
        CHECK_OK(hair_cluster_set_gc(ctx, c, &g));
        CHECK(hair_export(ctx, HAIR_FORMAT_HAIR, NULL, NULL, 0, &w, msg, sizeof msg) == HAIR_E_STATE);
        CHECK(strstr(msg, "hair_update") != NULL);
        CHECK_OK(hair_update(ctx));
        CHECK_OK(hair_export(ctx, HAIR_FORMAT_HAIR, NULL, NULL, 0, &w, NULL, 0));
    }
    CHECK(strcmp(hair_format_name(HAIR_FORMAT_USDA), "USD ASCII .usda") == 0);
    CHECK(strcmp(hair_format_name(0), "unknown") == 0);
}

static void export_hair_layout(void)
{
    hair_ctx *ctx = small_model();
    hair_strands_view v;
    unsigned char *b;
    size_t n;
    uint32_t i;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    b = export_alloc(ctx, HAIR_FORMAT_HAIR, NULL, &n);
    CHECK(b);
    CHECK(!memcmp(b, "HAIR", 4));
    CHECK(test_rd32(b + 4) == v.strand_count);
    CHECK(test_rd32(b + 8) == v.strand_count * v.vertices_per_strand);
    CHECK(test_rd32(b + 12) == HAIR_CYHAIR_POINTS); /* no colours set */
    CHECK(test_rd32(b + 16) == v.vertices_per_strand - 1);
    CHECK(rdf(b + 20) == 0.01f && rdf(b + 24) == 1.0f);
    CHECK(!strncmp((const char *)b + 40, "libhair export", 14));
    CHECK(n == 128 + 12 * (size_t)v.strand_count * v.vertices_per_strand);
    for (i = 0; i < 3 * v.strand_count * v.vertices_per_strand; i++) CHECK(rdf(b + 128 + 4 * i) == v.positions[i]);
    free(b);
    /* colours: one cluster coloured, every point gets its strand's colour */
    {
        const float red[3] = {0.8f, 0.1f, 0.05f};
        hair_cluster root = hair_cluster_first_root(ctx);
        hair_cluster_info ci;
        uint32_t pts;
        CHECK_OK(hair_cluster_set_color(ctx, root, red));
        b = export_alloc(ctx, HAIR_FORMAT_HAIR, NULL, &n);
        CHECK(b);
        CHECK(test_rd32(b + 12) == (HAIR_CYHAIR_POINTS | HAIR_CYHAIR_COLORS));
        pts = test_rd32(b + 8);
        CHECK(n == 128 + 24 * (size_t)pts);
        /* the first leaf of the root owns its strands' colour */
        {
            hair_cluster c = root;
            while (hair_cluster_first_child(ctx, c).id) c = hair_cluster_first_child(ctx, c);
            CHECK_OK(hair_cluster_get_info(ctx, c, &ci));
        }
        if (ci.strand_count) {
            size_t at = 128 + 12 * (size_t)pts + 12 * (size_t)ci.first_strand * v.vertices_per_strand;
            CHECK(rdf(b + at) == 0.8f && rdf(b + at + 4) == 0.1f && rdf(b + at + 8) == 0.05f);
        }
        free(b);
    }
}

static void export_level_of_detail(void)
{
    hair_ctx *ctx = small_model();
    hair_strands_view v;
    hair_export_desc d;
    unsigned char *b;
    size_t n;
    uint32_t i, expect = 0, k = 0, nv;
    float maxdev = 0;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    hair_export_desc_init(&d);
    d.max_strands = 500;
    d.segments = 7;
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        if (si.sample < 500) expect++;
    }
    CHECK(expect > 300 && expect <= 500);
    b = export_alloc(ctx, HAIR_FORMAT_HAIR, &d, &n);
    CHECK(b);
    CHECK(test_rd32(b + 4) == expect);
    CHECK(test_rd32(b + 16) == 7);
    nv = 8;
    /* roots and tips are kept exactly; inner points lie near the strand */
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        const float *src = v.positions + 3 * (size_t)i * v.vertices_per_strand;
        const unsigned char *dst;
        uint32_t j;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        if (si.sample >= 500) continue;
        dst = b + 128 + 12 * (size_t)k * nv;
        for (j = 0; j < 3; j++) {
            CHECK(rdf(dst + 4 * j) == src[j]);
            CHECK(rdf(dst + 12 * (nv - 1) + 4 * j) == src[3 * (v.vertices_per_strand - 1) + j]);
        }
        for (j = 1; j + 1 < nv; j++) {
            /* vertex j sits at u = j * 20 / 7 of the input: near the chord there */
            float u = (float)j * 20.0f / 7.0f, f = u - (float)(uint32_t)u, dd = 0;
            uint32_t a = (uint32_t)u, c;
            for (c = 0; c < 3; c++) {
                float lin = src[3 * a + c] + f * (src[3 * (a + 1) + c] - src[3 * a + c]);
                float e = rdf(dst + 12 * j + 4 * c) - lin;
                dd += e * e;
            }
            if (sqrtf(dd) > maxdev) maxdev = sqrtf(dd);
        }
        k++;
    }
    CHECK(k == expect);
    printf("  export: resampled 21 -> 8 vertices, at most %.3g cm off the polyline\n", (double)maxdev);
    CHECK(maxdev < 0.5f);
    free(b);
    /* the subset is stable: a larger max_strands keeps every strand */
    d.max_strands = 0;
    d.segments = 0;
    b = export_alloc(ctx, HAIR_FORMAT_HAIR, &d, &n);
    CHECK(b && test_rd32(b + 4) == v.strand_count);
    free(b);
}

static void export_obj_and_usda_text(void)
{
    hair_ctx *ctx = small_model();
    hair_strands_view v;
    hair_export_desc d;
    char *t, *p;
    size_t n;
    uint32_t verts = 0, lines = 0, i = 0;
    int ok = 1;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    hair_export_desc_init(&d);
    t = (char *)export_alloc(ctx, HAIR_FORMAT_OBJ, &d, &n);
    CHECK(t);
    for (p = t; *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : p + strlen(p)) {
        if (p[0] == 'v' && p[1] == ' ') {
            char *e;
            float x = strtof(p + 2, &e), y = strtof(e, &e), z = strtof(e, &e);
            if (x != v.positions[3 * i] || y != v.positions[3 * i + 1] || z != v.positions[3 * i + 2]) ok = 0;
            verts++;
            i++;
        } else if (p[0] == 'l' && p[1] == ' ') {
            lines++;
        }
    }
    CHECK(ok); /* every coordinate read back exactly */
    CHECK(verts == v.strand_count * v.vertices_per_strand);
    CHECK(lines == v.strand_count);
    CHECK(strstr(t, "\nl 1 2 3 ") != NULL);
    free(t);
    d.scale = 0.01f;
    d.up_axis = HAIR_UP_Z;
    d.info = "a \"quoted\" note";
    t = (char *)export_alloc(ctx, HAIR_FORMAT_USDA, &d, &n);
    CHECK(t);
    CHECK(!strncmp(t, "#usda 1.0\n", 10));
    CHECK(strstr(t, "upAxis = \"Z\"") && strstr(t, "metersPerUnit = 1\n"));
    CHECK(strstr(t, "def BasisCurves \"strands\"") && strstr(t, "uniform token type = \"linear\""));
    CHECK(strstr(t, "doc = \"a _quoted_ note\""));
    {
        const char *wd = strstr(t, "float[] widths = [");
        CHECK(wd && strtof(wd + 18, NULL) == 0.01f * 0.01f);
    }
    {
        /* curveVertexCounts lists one count per strand */
        char *c = strstr(t, "curveVertexCounts = [");
        uint32_t count = 0;
        CHECK(c);
        for (c += 21; *c && *c != ']'; c++)
            if (*c == ',') count++;
        CHECK(count + 1 == v.strand_count);
    }
    free(t);
}

static void export_tfx_layout(void)
{
    hair_ctx *ctx = small_model();
    hair_strands_view v;
    hair_export_desc d;
    unsigned char *b;
    size_t n;
    uint32_t i, nv;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    b = export_alloc(ctx, HAIR_FORMAT_TFX, NULL, &n); /* 20 segments: 32 vertices */
    CHECK(b);
    CHECK(rdf(b) == 4.0f);
    CHECK(test_rd32(b + 4) == v.strand_count);
    nv = test_rd32(b + 8);
    CHECK(nv == 32);
    CHECK(test_rd32(b + 12) == 160);
    CHECK(test_rd32(b + 16) == 160 + 16 * v.strand_count * nv);
    CHECK(test_rd32(b + 20) == 0 && test_rd32(b + 24) == 0 && test_rd32(b + 28) == 0);
    CHECK(n == 160 + 16 * (size_t)v.strand_count * nv + 8 * (size_t)v.strand_count);
    for (i = 0; i < v.strand_count; i++) {
        const unsigned char *s = b + 160 + 16 * (size_t)i * nv;
        hair_strand_info si;
        CHECK(rdf(s + 12) == 0 && rdf(s + 28) == 0 && rdf(s + 44) == 1);
        CHECK(rdf(s) == v.positions[3 * (size_t)i * v.vertices_per_strand]);
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        CHECK(rdf(b + 160 + 16 * (size_t)v.strand_count * nv + 8 * i) == si.root_uv[0]);
    }
    free(b);
    hair_export_desc_init(&d);
    d.segments = 2;
    b = export_alloc(ctx, HAIR_FORMAT_TFX, &d, &n);
    CHECK(b && test_rd32(b + 8) == 4);
    free(b);
    d.segments = 200;
    b = export_alloc(ctx, HAIR_FORMAT_TFX, &d, &n);
    CHECK(b && test_rd32(b + 8) == 64);
    free(b);
}

static void export_table1_sizes(void)
{
    /* the paper's Table 1 load in every format (sizes for the report) */
    hair_ctx *ctx = test_ctx_example(1);
    int32_t f;
    CHECK(ctx);
    for (f = HAIR_FORMAT_HAIR; f <= HAIR_FORMAT_OBJ; f++) {
        size_t need = 0;
        CHECK_OK(hair_export(ctx, f, NULL, NULL, 0, &need, NULL, 0));
        printf("  export: Table 1 model as %s: %.2f MB\n", hair_format_name(f), (double)need / 1e6);
        CHECK(need > 1000000);
    }
}

const test_case export_tests[] = {
    {"export_float_text_round_trips", export_float_text_round_trips},
    {"export_size_queries_and_errors", export_size_queries_and_errors},
    {"export_hair_layout", export_hair_layout},
    {"export_level_of_detail", export_level_of_detail},
    {"export_obj_and_usda_text", export_obj_and_usda_text},
    {"export_tfx_layout", export_tfx_layout},
    {"export_table1_sizes", export_table1_sizes},
    {NULL, NULL},
};
