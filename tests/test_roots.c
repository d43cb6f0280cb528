/* Explicit strand roots (roots.c): strand i grows from root i's (u, v)
 * (eq. 5), takes its eta, and its (r, theta) while its owner
 * (FINDOWNEROFHAIRSTRAND) is the leaf the root names, appendix B's
 * otherwise; the roots are hashed, saved in the ROOT chunk (round trip
 * byte for byte, bad records named, older files unchanged) and refused
 * when out of range. */
#include "test.h"

/* Recomputes the chunk at `at` and the END chunk's CRCs after an edit, so
 * that the field checks, not the checksums, must catch it. */
static void fix_crcs(unsigned char *b, size_t len, size_t at)
{
    size_t end = len - 16;
    test_wr32(b + at + 8, test_crc32(b + at + 12, test_rd32(b + at + 4)));
    test_wr32(b + end + 12, test_crc32(b, end));
    test_wr32(b + end + 8, test_crc32(b + end + 12, 4));
}

/* A small built-in model: 4 roots, 2 children each. */
static hair_ctx *small_model(void)
{
    return test_ctx_small(9, 4, 2, 300, 8);
}

/* The output strand whose sample is j, or UINT32_MAX. */
static uint32_t output_of(hair_ctx *ctx, uint32_t j)
{
    hair_strands_view v;
    uint32_t i;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        si.struct_size = sizeof si;
        if (hair_strand_get_info(ctx, i, &si) == HAIR_OK && si.sample == j) return i;
    }
    return UINT32_MAX;
}

/* Roots copied from the model's own sampled ones (so every one is owned). */
static void roots_from_model(hair_ctx *ctx, hair_strand_root *roots, uint32_t n)
{
    uint32_t j;
    for (j = 0; j < n; j++) {
        hair_strand_info si;
        uint32_t i = output_of(ctx, j);
        hair_strand_root_init(&roots[j]);
        si.struct_size = sizeof si;
        if (i == UINT32_MAX || hair_strand_get_info(ctx, i, &si) != HAIR_OK) continue;
        roots[j].uv[0] = si.root_uv[0];
        roots[j].uv[1] = si.root_uv[1];
        roots[j].eta = 0.5f + 0.5f * (float)(j % 5) / 4.0f;
    }
}

static void roots_strands_follow_their_roots(void)
{
    hair_ctx *ctx = small_model();
    hair_strand_root roots[200], back[200];
    hair_strands_view v;
    hair_strand_desc sd;
    uint32_t j;
    CHECK(ctx);
    roots_from_model(ctx, roots, 200);
    /* a few roots moved: strand j must grow from S(u_j, v_j) */
    roots[3].uv[0] = 0.41f;
    roots[3].uv[1] = 0.37f;
    CHECK(hair_strands_root_count(ctx) == 0);
    CHECK_OK(hair_strands_set_roots(ctx, roots, 200));
    CHECK(hair_strands_root_count(ctx) == 200);
    hair_strands_get_desc(ctx, &sd);
    CHECK(sd.count == 200);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(v.strand_count >= 190); /* every sampled root was owned; moved ones may be bald */
    for (j = 0; j < 200; j++) {
        uint32_t i = output_of(ctx, j);
        hair_strand_info si;
        float s[3];
        if (i == UINT32_MAX) continue;
        si.struct_size = sizeof si;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        CHECK(si.root_uv[0] == roots[j].uv[0] && si.root_uv[1] == roots[j].uv[1]);
        CHECK_MSG(si.eta == roots[j].eta, "strand %u eta %g, root %g", j, (double)si.eta, (double)roots[j].eta);
        CHECK_OK(hair_scalp_eval(ctx, roots[j].uv[0], roots[j].uv[1], s, NULL));
        CHECK(!memcmp(s, v.positions + 3 * (size_t)i * v.vertices_per_strand, sizeof s)); /* eq. 5 */
    }
    CHECK_OK(hair_strands_get_roots(ctx, 0, 200, back));
    CHECK(back[7].uv[0] == roots[7].uv[0] && back[7].eta == roots[7].eta && back[7].owner.id == 0);
    CHECK(hair_strands_get_roots(ctx, 190, 20, back) == HAIR_E_ARGUMENT);
    /* a lower count draws the first roots; a higher one is refused */
    sd.count = 50;
    CHECK_OK(hair_strands_configure(ctx, &sd));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(v.strand_count <= 50);
    sd.count = 201;
    CHECK(hair_strands_configure(ctx, &sd) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "explicit roots"), "%s", hair_ctx_message(ctx));
    /* back to sampled roots */
    CHECK_OK(hair_strands_set_roots(ctx, NULL, 0));
    CHECK(hair_strands_root_count(ctx) == 0);
    sd.count = 300;
    CHECK_OK(hair_strands_configure(ctx, &sd));
    test_ctx_free(ctx);
}

static void roots_r_theta_while_owned(void)
{
    hair_ctx *ctx = small_model();
    hair_strand_root roots[100];
    hair_strand_info si, si2;
    hair_strands_view v;
    float before[3 * 9], V[3];
    uint32_t i, k;
    CHECK(ctx);
    roots_from_model(ctx, roots, 100);
    CHECK_OK(hair_strands_set_roots(ctx, roots, 100));
    CHECK_OK(hair_update(ctx));
    i = output_of(ctx, 5);
    CHECK(i != UINT32_MAX);
    si.struct_size = sizeof si;
    CHECK_OK(hair_strand_get_info(ctx, i, &si));
    /* root 5 given (r, theta) in its owner: the strand takes them */
    roots[5].owner = si.owner;
    roots[5].r = 0.25f;
    roots[5].theta = 7.0f; /* kept reduced into [0, 2 pi) */
    roots[5].eta = 1;
    CHECK_OK(hair_strands_set_roots(ctx, roots, 100));
    CHECK_OK(hair_update(ctx));
    i = output_of(ctx, 5);
    si2.struct_size = sizeof si2;
    CHECK_OK(hair_strand_get_info(ctx, i, &si2));
    CHECK(si2.owner.id == si.owner.id);
    CHECK_NEAR(si2.r, 0.25, 0);
    CHECK_NEAR(si2.theta, 7.0 - 2 * 3.14159265358979, 1e-5);
    /* its control point at t = 1 is V(r, theta, 1) (eq. 4), the strand's tip */
    hair_strands_get_view(ctx, &v);
    CHECK_OK(hair_cluster_eval(ctx, si2.owner, 0.25f, si2.theta, 1.0f, V));
    {
        const float *tip = v.positions + 3 * ((size_t)i * v.vertices_per_strand + v.vertices_per_strand - 1);
        CHECK_MSG(sqrtf((tip[0] - V[0]) * (tip[0] - V[0]) + (tip[1] - V[1]) * (tip[1] - V[1]) + (tip[2] - V[2]) * (tip[2] - V[2])) < 0.05f,
                  "tip (%g %g %g), V (%g %g %g)", (double)tip[0], (double)tip[1], (double)tip[2], (double)V[0], (double)V[1], (double)V[2]);
        memcpy(before, v.positions + 3 * (size_t)i * v.vertices_per_strand, sizeof(float) * 3 * v.vertices_per_strand);
    }
    /* the owner subdivided: the strand's owner changes, it takes appendix
     * B's (r_h, theta_h) in the new leaf as any sampled strand */
    {
        hair_subdivide_desc sub;
        hair_subdivide_desc_init(&sub);
        sub.count = 3;
        CHECK_OK(hair_cluster_subdivide(ctx, si2.owner, &sub, NULL, 0));
        CHECK_OK(hair_update(ctx));
        i = output_of(ctx, 5);
        CHECK(i != UINT32_MAX);
        CHECK_OK(hair_strand_get_info(ctx, i, &si2));
        CHECK(si2.owner.id != si.owner.id);
        CHECK(si2.r != 0.25f);
        /* and undo brings the fitted placement back, bit for bit */
        CHECK_OK(hair_undo(ctx));
        CHECK_OK(hair_update(ctx));
        i = output_of(ctx, 5);
        hair_strands_get_view(ctx, &v);
        for (k = 0; k < 3 * v.vertices_per_strand; k++) CHECK(v.positions[3 * (size_t)i * v.vertices_per_strand + k] == before[k]);
    }
    test_ctx_free(ctx);
}

static void roots_bad_values_refused(void)
{
    hair_ctx *ctx = small_model();
    hair_strand_root roots[4];
    uint64_t h;
    uint32_t j;
    CHECK(ctx);
    for (j = 0; j < 4; j++) hair_strand_root_init(&roots[j]);
    h = hair_model_hash(ctx);
    roots[2].uv[0] = 1.5f;
    CHECK(hair_strands_set_roots(ctx, roots, 4) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "root 2: uv"), "%s", hair_ctx_message(ctx));
    roots[2].uv[0] = 0.5f;
    roots[1].eta = 0;
    CHECK(hair_strands_set_roots(ctx, roots, 4) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "root 1: eta"), "%s", hair_ctx_message(ctx));
    roots[1].eta = 1;
    roots[3].r = -1;
    CHECK(hair_strands_set_roots(ctx, roots, 4) == HAIR_E_ARGUMENT);
    roots[3].r = 0;
    {
        uint32_t nan = 0x7FC00000u;
        memcpy(&roots[0].theta, &nan, 4);
    }
    CHECK(hair_strands_set_roots(ctx, roots, 4) == HAIR_E_ARGUMENT);
    CHECK(hair_strands_set_roots(ctx, NULL, 4) == HAIR_E_ARGUMENT);
    CHECK(hair_strands_set_roots(ctx, roots, 2001) == HAIR_E_CAPACITY);
    CHECK(hair_model_hash(ctx) == h); /* nothing changed */
    CHECK(hair_strands_root_count(ctx) == 0);
    roots[0].theta = 0;
    CHECK_OK(hair_strands_set_roots(ctx, roots, 4));
    CHECK(hair_model_hash(ctx) != h);
    /* the built-in styles sample their roots again */
    {
        hair_example_desc ex;
        hair_example_desc_init(&ex);
        ex.roots = 2;
        ex.children = 0;
        ex.strands = 100;
        CHECK_OK(hair_example_build(ctx, &ex));
        CHECK(hair_strands_root_count(ctx) == 0);
    }
    test_ctx_free(ctx);
}

static unsigned char *save_alloc(hair_ctx *ctx, size_t *n)
{
    unsigned char *b;
    *n = 0;
    if (hair_model_save(ctx, NULL, 0, n, NULL, 0) != HAIR_OK) return NULL;
    b = (unsigned char *)malloc(*n);
    if (!b || hair_model_save(ctx, b, *n, n, NULL, 0) != HAIR_OK) {
        free(b);
        return NULL;
    }
    return b;
}

static size_t chunk_at(const unsigned char *b, size_t len, const char *tag)
{
    size_t at = test_rd32(b + 12);
    while (at + 12 <= len) {
        uint32_t size = test_rd32(b + at + 4);
        if (!memcmp(b + at, tag, 4)) return at;
        if (!memcmp(b + at, "END ", 4)) return 0;
        at += 12 + size + ((4 - (size & 3)) & 3);
    }
    return 0;
}

static void roots_model_file_round_trip(void)
{
    hair_ctx *ctx = small_model(), *b;
    hair_strand_root roots[120];
    unsigned char *f1, *f2, *f0;
    size_t n1, n2, n0, at;
    hair_ctx_desc d;
    char msg[256];
    hair_model_file_info info;
    CHECK(ctx);
    f0 = save_alloc(ctx, &n0);
    CHECK(f0 && !chunk_at(f0, n0, "ROOT")); /* sampled roots: no chunk, the file as before */
    roots_from_model(ctx, roots, 120);
    roots[4].owner = hair_cluster_first_root(ctx);
    roots[4].r = 0.5f;
    roots[4].theta = 1;
    CHECK_OK(hair_strands_set_roots(ctx, roots, 120));
    f1 = save_alloc(ctx, &n1);
    CHECK(f1);
    at = chunk_at(f1, n1, "ROOT");
    CHECK(at && test_rd32(f1 + at + 4) == 8 + 24 * 120 && test_rd32(f1 + at + 12) == 120 && test_rd32(f1 + at + 16) == 24);
    hair_ctx_desc_init(&d);
    d.max_clusters = 256;
    d.max_strands = 2000;
    b = test_ctx_new(&d);
    CHECK(b);
    CHECK_OK(hair_model_load(b, f1, n1));
    CHECK(hair_model_hash(b) == hair_model_hash(ctx));
    CHECK(hair_strands_root_count(b) == 120);
    f2 = save_alloc(b, &n2);
    CHECK(f2 && n2 == n1 && !memcmp(f1, f2, n1)); /* byte for byte */
    /* loading a file without roots drops them */
    CHECK_OK(hair_model_load(b, f0, n0));
    CHECK(hair_strands_root_count(b) == 0);
    /* a context too small for the roots is refused, the model kept */
    {
        hair_ctx *c;
        uint64_t h;
        hair_ctx_desc_init(&d);
        d.max_clusters = 256;
        d.max_strands = 100;
        c = test_ctx_new(&d);
        CHECK(c);
        h = hair_model_hash(c);
        CHECK(hair_model_load(c, f1, n1) == HAIR_E_CAPACITY);
        CHECK(hair_model_hash(c) == h);
        test_ctx_free(c);
    }
    /* bad records are named (the CRCs are not what catches them here:
     * the probe of a file with a broken CRC says so first) */
    hair_model_file_info_init(&info);
    {
        unsigned char *g = (unsigned char *)malloc(n1);
        float bad = 2.0f;
        CHECK(g);
        memcpy(g, f1, n1);
        memcpy(g + at + 12 + 8 + 24 * 7 + 8, &bad, 4); /* root 7 eta = 2 */
        CHECK(hair_model_probe(g, n1, &info, msg, sizeof msg) == HAIR_E_FORMAT);
        CHECK_MSG(strstr(msg, "CRC"), "%s", msg);
        fix_crcs(g, n1, at);
        CHECK(hair_model_probe(g, n1, &info, msg, sizeof msg) == HAIR_E_FORMAT);
        CHECK_MSG(strstr(msg, "root 7: eta must be in (0, 1]"), "%s", msg);
        memcpy(g, f1, n1);
        test_wr32(g + at + 12, 100); /* fewer roots than STRD.count */
        fix_crcs(g, n1, at);
        CHECK(hair_model_probe(g, n1, &info, msg, sizeof msg) == HAIR_E_FORMAT);
        CHECK_MSG(strstr(msg, "ROOT.count = 100"), "%s", msg);
        free(g);
    }
    /* every truncated prefix refused */
    {
        size_t len;
        for (len = n1 > 4000 ? n1 - 4000 : 0; len < n1; len += 7) {
            unsigned char *g = (unsigned char *)malloc(len ? len : 1);
            CHECK(g);
            if (len) memcpy(g, f1, len);
            CHECK(hair_model_probe(g, len, &info, NULL, 0) == HAIR_E_FORMAT);
            free(g);
        }
    }
    free(f0);
    free(f1);
    free(f2);
    test_ctx_free(b);
    test_ctx_free(ctx);
}

const test_case roots_tests[] = {
    {"roots_strands_follow_their_roots", roots_strands_follow_their_roots},
    {"roots_r_theta_while_owned", roots_r_theta_while_owned},
    {"roots_bad_values_refused", roots_bad_values_refused},
    {"roots_model_file_round_trip", roots_model_file_round_trip},
    {NULL, NULL},
};
