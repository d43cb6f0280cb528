/*
 * What the tests share besides CHECK (tests/test.h): contexts on the heap
 * that the runner frees after every test, the built-in model at any size,
 * the shared data directory, whole files, random numbers.
 */
#include "test.h"

/* Live contexts are tracked so a test that fails early leaks nothing. */
#define MAX_LIVE 64
static test_ctx live[MAX_LIVE];

hair_ctx *test_ctx_new(const hair_ctx_desc *desc)
{
    hair_ctx_desc d;
    size_t bytes;
    int i;
    if (!desc) {
        hair_ctx_desc_init(&d);
        desc = &d;
    }
    bytes = hair_ctx_size(desc);
    if (!bytes) return NULL;
    for (i = 0; i < MAX_LIVE; i++) {
        if (live[i].mem) continue;
        live[i].mem = malloc(bytes);
        if (!live[i].mem) return NULL;
        if (hair_ctx_init(desc, live[i].mem, bytes, &live[i].ctx) != HAIR_OK) {
            free(live[i].mem);
            live[i].mem = NULL;
            return NULL;
        }
        return live[i].ctx;
    }
    return NULL;
}

void test_ctx_free(hair_ctx *ctx)
{
    int i;
    for (i = 0; i < MAX_LIVE; i++)
        if (live[i].mem && live[i].ctx == ctx) {
            test__check_guards(ctx, "the test (at its end)", __FILE__, __LINE__);
            free(live[i].mem);
            live[i].mem = NULL;
            live[i].ctx = NULL;
        }
}

void test_ctx_free_all(void)
{
    int i;
    for (i = 0; i < MAX_LIVE; i++)
        if (live[i].mem) {
            test__check_guards(live[i].ctx, "the test (at its end)", __FILE__, __LINE__);
            free(live[i].mem);
            live[i].mem = NULL;
        }
}

hair_ctx *test_ctx_example_sized(uint64_t seed, uint32_t strands, uint32_t segments)
{
    hair_example_desc ex;
    hair_ctx *ctx = test_ctx_new(NULL);
    if (!ctx) return NULL;
    hair_example_desc_init(&ex);
    ex.seed = seed;
    if (strands) ex.strands = strands;
    if (segments) ex.segments = segments;
    if (hair_example_build(ctx, &ex) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

hair_ctx *test_ctx_small(uint64_t seed, uint32_t roots, uint32_t children, uint32_t strands, uint32_t segments)
{
    hair_ctx_desc d;
    hair_example_desc ex;
    hair_ctx *ctx;
    uint32_t clusters = roots * (children + 1) * 4;
    hair_ctx_desc_init(&d);
    d.max_clusters = clusters > 256 ? clusters : 256;
    d.max_strands = 4 * strands;
    ctx = test_ctx_new(&d);
    if (!ctx) return NULL;
    hair_example_desc_init(&ex);
    ex.seed = seed;
    ex.roots = roots;
    ex.children = children;
    ex.strands = strands;
    ex.segments = segments;
    if (hair_example_build(ctx, &ex) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

uint32_t test_rd32(const unsigned char *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

void test_wr32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

uint32_t test_crc32(const unsigned char *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

hair_result test_flat_scalp(hair_ctx *ctx, float height, int down)
{
    float grid[4 * 4 * 3];
    int i, j;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) { /* z runs the other way for the normal -y */
            grid[3 * (4 * j + i)] = -6.0f + 4.0f * (float)i;
            grid[3 * (4 * j + i) + 1] = height;
            grid[3 * (4 * j + i) + 2] = down ? -6.0f + 4.0f * (float)j : 6.0f - 4.0f * (float)j;
        }
    return hair_scalp_set_grid(ctx, 4, 4, grid);
}

hair_ctx *test_ctx_example(uint64_t seed)
{
    return test_ctx_example_sized(seed, 0, 0);
}

hair_cluster test_root_at(hair_ctx *ctx, float u, float v, float radius, float length)
{
    hair_root_desc rd;
    hair_cluster c = {0};
    hair_root_desc_init(&rd);
    rd.contour.center[0] = u;
    rd.contour.center[1] = v;
    rd.contour.radius = radius;
    rd.length = length;
    rd.flags = HAIR_ROOT_STRAIGHT; /* the hand-computed checks start from appendix A's line */
    hair_cluster_create_root(ctx, &rd, &c);
    return c;
}

static int has_readme(const char *dir)
{
    char path[512];
    FILE *f;
    snprintf(path, sizeof path, "%s/README.md", dir);
    f = fopen(path, "rb");
    if (f) fclose(f);
    return f != NULL;
}

/* The shared data is where HAIR_DATA_DIR says (nowhere when it holds no
 * README.md: a way to see the skips), else ../shared/data or
 * ../../shared/data. */
const char *test_data_dir(void)
{
    static const char *candidates[] = {"../shared/data", "../../shared/data", NULL};
    const char *env = getenv("HAIR_DATA_DIR");
    int i;
    if (env && *env) return has_readme(env) ? env : NULL;
    for (i = 0; candidates[i]; i++)
        if (has_readme(candidates[i])) return candidates[i];
    return NULL;
}

unsigned char *test_read_whole_file(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    long sz;
    unsigned char *b;
    *n = 0;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    sz = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = (unsigned char *)malloc(sz > 0 ? (size_t)sz : 1);
    if (b && fread(b, 1, (size_t)sz, f) != (size_t)sz) {
        free(b);
        b = NULL;
    }
    fclose(f);
    if (b) *n = (size_t)sz;
    return b;
}

float test_rand_in(uint64_t *s, float lo, float hi)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * (float)((*s >> 40) & 0xFFFFFF) / 16777216.0f;
}

static double dist3(const float *a, const float *b)
{
    double d0 = (double)a[0] - b[0], d1 = (double)a[1] - b[1], d2 = (double)a[2] - b[2];
    return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

double test_strand_roots_off_scalp(const hair_ctx *ctx)
{
    hair_strands_view v;
    uint32_t i;
    double worst = 0;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info info;
        float p[3];
        double d;
        hair_strand_get_info(ctx, i, &info);
        hair_scalp_eval(ctx, info.root_uv[0], info.root_uv[1], p, NULL);
        d = dist3(p, v.positions + (size_t)3 * i * v.vertices_per_strand);
        if (d > worst) worst = d;
    }
    return worst;
}

double test_cluster_roots_off_scalp(const hair_ctx *ctx)
{
    hair_cluster stack[4096], k;
    uint32_t top = 0;
    double worst = 0;
    for (k = hair_cluster_first_root(ctx); k.id; k = hair_cluster_next_sibling(ctx, k))
        if (top < 4096) stack[top++] = k;
    while (top) {
        hair_cluster s = stack[--top];
        hair_scalp_contour sc;
        hair_gc g;
        float p[3];
        double d;
        hair_cluster_get_scalp_contour(ctx, s, &sc);
        hair_cluster_get_gc(ctx, s, &g);
        hair_scalp_eval(ctx, sc.center[0], sc.center[1], p, NULL);
        d = dist3(p, g.points[0]);
        if (d > worst) worst = d;
        for (k = hair_cluster_first_child(ctx, s); k.id; k = hair_cluster_next_sibling(ctx, k))
            if (top < 4096) stack[top++] = k;
    }
    return worst;
}

/* A stroke of `steps` samples with world-point centres from `from` to
 * `to`, each sample's drag the step between centres. */
hair_result test_brush_stroke(hair_ctx *ctx, const hair_brush_desc *d, const float from[3], const float to[3], int steps, float radius)
{
    hair_brush_sample s;
    hair_result r;
    int i, c;
    if ((r = hair_brush_begin(ctx, d)) != HAIR_OK) return r;
    for (i = 0; i <= steps; i++) {
        hair_brush_sample_init(&s);
        for (c = 0; c < 3; c++) {
            s.point[c] = from[c] + (to[c] - from[c]) * (float)i / (float)steps;
            s.drag[c] = i ? (to[c] - from[c]) / (float)steps : 0.0f;
        }
        s.radius = radius;
        if ((r = hair_brush_step(ctx, &s)) != HAIR_OK) {
            hair_brush_cancel(ctx);
            return r;
        }
    }
    return hair_brush_end(ctx);
}
