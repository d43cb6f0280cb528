/*
 * Benchmarks of the head side (§5.4): CPT build of a 128^3 grid for the
 * built-in head and the Lee Perry-Smith scan, trilinear lookups of 1M random
 * points near the head, and the strand update with penetration avoidance on
 * and off. One JSON object per line; medians and minima of several runs.
 */
#include <hair/hair.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static hair_mesh *builtin(void **block)
{
    size_t b = hair_mesh_size(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES);
    hair_mesh *m;
    *block = malloc(b);
    if (hair_mesh_init(*block, b, HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES, &m) != HAIR_OK) return NULL;
    return hair_mesh_build_default_head(m, NULL) == HAIR_OK ? m : NULL;
}

/* The Lee Perry-Smith scan, placed as in tests/test_mesh.c; NULL if absent. */
static hair_mesh *lee_perry_smith(void **block)
{
    const char *dirs[] = {getenv("HAIR_DATA_DIR"), "../shared/data", "../../shared/data"};
    char path[1024];
    FILE *f = NULL;
    long n;
    char *bytes;
    uint32_t nv, nt;
    hair_mesh *m;
    hair_mesh_load_desc d;
    size_t i, b;
    for (i = 0; i < 3 && !f; i++) {
        if (!dirs[i]) continue;
        snprintf(path, sizeof path, "%s/heads/lee_perry_smith/LeePerrySmith.obj", dirs[i]);
        f = fopen(path, "rb");
    }
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    bytes = malloc((size_t)n);
    if (fread(bytes, 1, (size_t)n, f) != (size_t)n) n = 0;
    fclose(f);
    hair_mesh_obj_counts(bytes, (size_t)n, &nv, &nt);
    b = hair_mesh_size(nv, nt);
    *block = malloc(b);
    hair_mesh_init(*block, b, nv, nt, &m);
    hair_mesh_load_desc_init(&d);
    d.scale = 4.2f;
    d.translate[1] = -4.2f * (3.98f - 9.0f / 4.2f);
    d.translate[2] = -0.42f;
    d.flags = HAIR_MESH_DROP_DEGENERATE;
    if (hair_mesh_parse_obj(m, bytes, (size_t)n, &d) != HAIR_OK) m = NULL;
    free(bytes);
    return m;
}

static hair_cpt *new_cpt(uint32_t n, void **mem)
{
    hair_cpt_desc d;
    size_t b;
    hair_cpt *c;
    hair_cpt_desc_init(&d);
    d.nx = d.ny = d.nz = n;
    b = hair_cpt_size(&d);
    *mem = malloc(b);
    return hair_cpt_init(&d, *mem, b, &c) == HAIR_OK ? c : NULL;
}

static void bench_build(const char *name, const hair_mesh *m, int runs)
{
    void *mem;
    hair_cpt *c = new_cpt(128, &mem);
    hair_cpt_stats st;
    hair_mesh_info in;
    double t[9];
    int r;
    for (r = 0; r < runs; r++) {
        double t0 = now();
        hair_cpt_build(c, m, NULL, NULL);
        t[r] = now() - t0;
    }
    hair_cpt_get_stats(c, &st);
    hair_mesh_get_info(m, &in);
    {
        double med = median(t, runs);
        printf("{\"bench\":\"cpt_build\",\"mesh\":\"%s\",\"triangles\":%u,\"grid\":128,\"band_nodes\":%u,\"runs\":%d,\"ms\":%.1f,\"min_ms\":%.1f,"
               "\"target_ms\":1000,\"paper\":\"precomputed once per head\"}\n",
               name, in.triangle_count, st.band_nodes, runs, 1e3 * med, 1e3 * t[0]);
    }
    free(mem);
}

static void bench_lookup(const hair_mesh *m)
{
    const uint32_t N = 1u << 20;
    void *mem;
    hair_cpt *c = new_cpt(128, &mem);
    hair_mesh_info in;
    float *pts = malloc(sizeof(float) * 3 * N);
    double t[5], sum = 0;
    uint64_t s = 12345;
    uint32_t i;
    int r, k;
    hair_cpt_build(c, m, NULL, NULL);
    hair_mesh_get_info(m, &in);
    for (i = 0; i < 3 * N; i++) {
        k = (int)(i % 3);
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        pts[i] = in.bounds_min[k] - 1.0f + (in.bounds_max[k] - in.bounds_min[k] + 2.0f) * (float)((s >> 40) & 0xFFFFFF) / 16777216.0f;
    }
    for (r = 0; r < 5; r++) {
        double t0 = now();
        float acc = 0;
        for (i = 0; i < N; i++) {
            float d, g[3];
            hair_cpt_query(c, pts + 3 * (size_t)i, &d, g);
            acc += d + g[0];
        }
        t[r] = now() - t0;
        sum += acc;
    }
    {
        double med = median(t, 5);
        printf("{\"bench\":\"cpt_lookup\",\"points\":%u,\"grid\":128,\"runs\":5,\"lookups_per_s\":%.0f,\"best_lookups_per_s\":%.0f,"
               "\"target\":100000000,\"bytes_per_lookup\":128,\"checksum\":%.3g}\n",
               N, N / med, N / t[0], sum);
    }
    {
        /* the same points through hair_cpt_query_points, one call */
        float *d = malloc(sizeof(float) * N), *g = malloc(sizeof(float) * 3 * N);
        double tb[5], acc2 = 0, medb;
        uint32_t in_grid = 0;
        for (r = 0; r < 5; r++) {
            double t0 = now();
            hair_cpt_query_points(c, pts, N, 3, d, g, &in_grid);
            tb[r] = now() - t0;
            for (i = 0; i < N; i += 97) acc2 += d[i] + g[3 * i];
        }
        medb = median(tb, 5);
        printf("{\"bench\":\"cpt_lookup_points\",\"points\":%u,\"inside_grid\":%u,\"grid\":128,\"runs\":5,\"lookups_per_s\":%.0f,"
               "\"best_lookups_per_s\":%.0f,\"target\":100000000,\"checksum\":%.3g}\n",
               N, in_grid, N / medb, N / tb[0], acc2);
        free(d);
        free(g);
    }
    free(pts);
    free(mem);
}

static void bench_update(const hair_mesh *m)
{
    hair_ctx_desc cd;
    hair_example_desc ex;
    hair_ctx *ctx;
    void *mem, *cmem;
    hair_cpt *c = new_cpt(128, &cmem);
    double on[7], off[7];
    uint32_t moved = 0;
    int r;
    hair_strands_view v;
    hair_ctx_desc_init(&cd);
    mem = malloc(hair_ctx_size(&cd));
    hair_ctx_init(&cd, mem, hair_ctx_size(&cd), &ctx);
    hair_example_desc_init(&ex);
    hair_example_build(ctx, &ex);
    hair_update(ctx);
    hair_cpt_build(c, m, NULL, NULL);
    for (r = 0; r < 7; r++) {
        double t0;
        hair_collision_set(ctx, NULL, 0);
        hair_strands_invalidate(ctx);
        t0 = now();
        hair_update(ctx);
        off[r] = now() - t0;
        hair_collision_set(ctx, c, HAIR_COLLIDE_STRANDS);
        t0 = now();
        hair_update(ctx);
        on[r] = now() - t0;
    }
    hair_strands_get_view(ctx, &v);
    {
        /* how many vertices avoidance moved: the same update's buffer against
         * a copy pushed again (a pushed vertex no longer moves) */
        uint32_t i, nvert = v.strand_count * v.vertices_per_strand;
        float *copy = malloc(sizeof(float) * 3 * nvert);
        hair_collision_set(ctx, NULL, 0);
        hair_update(ctx);
        hair_strands_get_view(ctx, &v);
        memcpy(copy, v.positions, sizeof(float) * 3 * nvert);
        for (i = 0; i < v.strand_count; i++) moved += hair_cpt_push_out(c, copy + 3 * ((size_t)i * v.vertices_per_strand + 1), v.vertices_per_strand - 1, 3);
        free(copy);
    }
    printf("{\"bench\":\"update_avoidance\",\"strands\":%u,\"segments\":%u,\"grid\":128,\"runs\":7,\"on\":%.3f,\"off\":%.3f,\"unit\":\"ms\","
           "\"on_strands_per_s\":%.0f,\"vertices_pushed\":%u,\"lookups\":%u}\n",
           v.strand_count, v.vertices_per_strand - 1, 1e3 * median(on, 7), 1e3 * median(off, 7), v.strand_count / median(on, 7), moved,
           v.strand_count * (v.vertices_per_strand - 1));
    free(mem);
    free(cmem);
}

int main(void)
{
    void *b1, *b2 = NULL;
    hair_mesh *head = builtin(&b1), *lps = lee_perry_smith(&b2);
    if (!head) return 1;
    bench_build("builtin_head", head, 5);
    if (lps) bench_build("lee_perry_smith", lps, 5);
    else printf("{\"bench\":\"cpt_build\",\"mesh\":\"lee_perry_smith\",\"skipped\":\"no shared data\"}\n");
    bench_lookup(head);
    bench_update(head);
    free(b1);
    free(b2);
    return 0;
}
