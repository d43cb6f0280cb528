/*
 * Benchmarks of the head side (§5.4): CPT build of a 128^3 grid for the
 * built-in head and the Lee Perry-Smith scan, trilinear lookups (1M random
 * points near the head, one at a time and in one call; the memory ceiling of
 * those points; random points inside one small region of the grid, in cache;
 * the 410k vertices of the built-in style in strand order), and the strand
 * update with penetration avoidance on and off, and the strand segments
 * that pass through the head in every style with avoidance off, on for
 * strands, and on for strands and skeletons. Each lookup figure is timed
 * in the same runs, in turn, as the memory ceiling of the same points (the
 * locate and the loads of the cells' nodes alone, from a grid of the same
 * size and layout), and reported as a fraction of it. One JSON object per
 * line (--json, else readable lines); medians and best of several runs.
 *
 *   hair-bench-cpt [build|lookup|update|crossings] [--json]
 */
#include <hair/hair.h>
#include "bench_util.h"
#include "../common/timing.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static hair_mesh *builtin(void **block)
{
    size_t b = hair_mesh_size(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES);
    hair_mesh *m;
    *block = malloc(b);
    if (hair_mesh_init(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES, *block, b, &m) != HAIR_OK) return NULL;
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
    hair_mesh_init(nv, nt, *block, b, &m);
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
    bench_record r;
    double t[9];
    int i;
    for (i = 0; i < runs; i++) {
        double t0 = timing_now();
        hair_cpt_build(c, m, NULL, NULL);
        t[i] = timing_now() - t0;
    }
    hair_cpt_get_stats(c, &st);
    hair_mesh_get_info(m, &in);
    bench_record_start(&r, "cpt_build");
    bench_str(&r, "mesh", name);
    bench_int(&r, "triangles", in.triangle_count);
    bench_int(&r, "grid", 128);
    bench_int(&r, "band_nodes", st.band_nodes);
    bench_int(&r, "runs", runs);
    bench_num(&r, "median_ms", 1e3 * timing_median(t, runs), 1);
    bench_num(&r, "min_ms", 1e3 * timing_min(t, runs), 1);
    bench_num(&r, "target_ms", 1000, 0);
    bench_print(&r);
    free(mem);
}

#define LOOKUP_RUNS 7

/* Random points, uniform in the box lo..hi (one LCG, the same every run). */
static float *random_points(uint32_t n, const float lo[3], const float hi[3], uint64_t seed)
{
    float *pts = malloc(sizeof(float) * 3 * (size_t)n);
    uint64_t s = seed;
    size_t i;
    for (i = 0; i < 3 * (size_t)n; i++) {
        int k = (int)(i % 3);
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        pts[i] = lo[k] + (hi[k] - lo[k]) * (float)((s >> 40) & 0xFFFFFF) / 16777216.0f;
    }
    return pts;
}

/* Seconds of one pass of hair_cpt_query over every point; *checksum sums
 * what it read so nothing is optimised out. */
static double pass_single(const hair_cpt *c, const float *pts, uint32_t n, double *checksum, uint32_t *inside)
{
    const double t0 = timing_now();
    float acc = 0;
    uint32_t i, in_grid = 0;
    for (i = 0; i < n; i++) {
        float d, g[3];
        in_grid += (uint32_t)hair_cpt_query(c, pts + 3 * (size_t)i, &d, g);
        acc += d + g[0];
    }
    *checksum += acc;
    *inside = in_grid;
    return timing_now() - t0;
}

/* The same through one hair_cpt_query_points call, D and grad out. */
static double pass_points(const hair_cpt *c, const float *pts, uint32_t n, float *d, float *g, double *checksum, uint32_t *inside)
{
    const double t0 = timing_now();
    double t;
    uint32_t i;
    hair_cpt_query_points(c, pts, n, 3, d, g, inside);
    t = timing_now() - t0;
    for (i = 0; i < n; i += 97) *checksum += d[i] + g[3 * (size_t)i];
    return t;
}

/* The memory system's own figure for these points: the same locate as
 * cpt.c's cell_locate, then only loads, no interpolation, from a grid of
 * the same size and layout (one float a node, 64-byte aligned).
 * loads = 1: the cell's first node, one cache line a point; loads = 8: the
 * cell's 8 nodes, 4 pairs of adjacent floats, exactly the lines a trilinear
 * lookup touches (4, or 5 when a pair straddles a line). */
static double pass_ceiling(const hair_cpt_stats *st, const float *grid, const float *pts, uint32_t n, int loads, double *checksum)
{
    const float o[3] = {st->bounds_min[0], st->bounds_min[1], st->bounds_min[2]};
    const float inv[3] = {1.0f / st->voxel[0], 1.0f / st->voxel[1], 1.0f / st->voxel[2]};
    const float hi[3] = {(float)(st->nx - 1), (float)(st->ny - 1), (float)(st->nz - 1)};
    const size_t sy = st->nx, sz = sy * st->ny;
    const double t0 = timing_now();
    float acc = 0;
    uint32_t i;
    for (i = 0; i < n; i++) {
        const float *p = pts + 3 * (size_t)i, *n0;
        float fx = (p[0] - o[0]) * inv[0], fy = (p[1] - o[1]) * inv[1], fz = (p[2] - o[2]) * inv[2];
        uint32_t ix, iy, iz;
        if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx <= hi[0] && fy <= hi[1] && fz <= hi[2])) continue;
        ix = (uint32_t)fx;
        iy = (uint32_t)fy;
        iz = (uint32_t)fz;
        if (ix > st->nx - 2) ix = st->nx - 2;
        if (iy > st->ny - 2) iy = st->ny - 2;
        if (iz > st->nz - 2) iz = st->nz - 2;
        n0 = grid + (((size_t)iz * st->ny + iy) * st->nx + ix);
        if (loads == 1) acc += n0[0];
        else acc += n0[0] + n0[1] + n0[sy] + n0[sy + 1] + n0[sz] + n0[sz + 1] + n0[sz + sy] + n0[sz + sy + 1];
    }
    *checksum += acc;
    return timing_now() - t0;
}

/* A lookup figure: points a second over `counted` points, median and best
 * of the runs, beside the ceiling's (the same points, the same runs). */
static void print_lookup(const char *bench, const char *pattern, uint32_t points, uint32_t inside, uint32_t counted, double *t, double *ceiling,
                         int runs, double checksum)
{
    bench_record r;
    const double med = timing_median(t, runs);
    bench_record_start(&r, bench);
    bench_str(&r, "pattern", pattern);
    bench_int(&r, "points", points);
    bench_int(&r, "inside_grid", inside);
    bench_int(&r, "grid", 128);
    bench_int(&r, "runs", runs);
    bench_num(&r, "lookups_per_s", counted / med, 0);
    bench_num(&r, "best_lookups_per_s", counted / timing_min(t, runs), 0);
    bench_num(&r, "ms", 1e3 * med, 3);
    if (ceiling) {
        const double cmed = timing_median(ceiling, runs);
        bench_num(&r, "ceiling_lookups_per_s", counted / cmed, 0);
        bench_num(&r, "fraction_of_ceiling", cmed / med, 3);
        bench_num(&r, "target_fraction", 0.8, 1);
    } else {
        bench_num(&r, "target", 1e8, 0);
    }
    bench_num(&r, "checksum", checksum, 6);
    bench_print(&r);
}

static void bench_lookup(const hair_mesh *m)
{
    const uint32_t N = 1u << 20;
    void *mem, *g = NULL;
    hair_cpt *c = new_cpt(128, &mem);
    hair_cpt_stats st;
    hair_mesh_info in;
    float *pts, lo[3], hi[3], *d = malloc(sizeof(float) * N), *gr = malloc(sizeof(float) * 3 * N);
    double ts[LOOKUP_RUNS], tp[LOOKUP_RUNS], c1[LOOKUP_RUNS], c8[LOOKUP_RUNS], sum = 0, sum1 = 0, sum8 = 0;
    size_t bytes;
    uint32_t k, in_grid = 0;
    int r;
    hair_cpt_build(c, m, NULL, NULL);
    hair_cpt_get_stats(c, &st);
    hair_mesh_get_info(m, &in);
    for (k = 0; k < 3; k++) {
        lo[k] = in.bounds_min[k] - 1.0f;
        hi[k] = in.bounds_max[k] + 1.0f;
    }
    pts = random_points(N, lo, hi, 12345);
    memset(d, 0, sizeof(float) * N); /* fault the pages in outside the timing */
    memset(gr, 0, sizeof(float) * 3 * N);
    /* a grid of the transform's size and layout for the ceiling */
    bytes = (size_t)st.nx * st.ny * st.nz * sizeof(float);
    if (posix_memalign(&g, 64, bytes) != 0) exit(1);
    {
        size_t i;
        for (i = 0; i < bytes / sizeof(float); i++) ((float *)g)[i] = (float)(i & 1023);
    }
    /* random points near the head: every lookup misses the caches (an 8 MB
     * grid), one at a time, in one call, and the ceiling, in turn */
    for (r = 0; r < LOOKUP_RUNS; r++) {
        ts[r] = pass_single(c, pts, N, &sum, &in_grid);
        tp[r] = pass_points(c, pts, N, d, gr, &sum, &in_grid);
        c1[r] = pass_ceiling(&st, g, pts, N, 1, &sum1);
        c8[r] = pass_ceiling(&st, g, pts, N, 8, &sum8);
    }
    print_lookup("cpt_lookup", "random", N, in_grid, in_grid, ts, c8, LOOKUP_RUNS, sum);
    print_lookup("cpt_lookup_points", "random", N, in_grid, in_grid, tp, c8, LOOKUP_RUNS, sum);
    print_lookup("cpt_lookup_ceiling", "random, 1 load a point", N, in_grid, in_grid, c1, NULL, LOOKUP_RUNS, sum1);
    print_lookup("cpt_lookup_ceiling", "random, the cell's 8 loads", N, in_grid, in_grid, c8, NULL, LOOKUP_RUNS, sum8);
    free(pts);
    /* the arithmetic's own figure: random points in an 8-voxel cube, whose
     * 9^3 nodes stay in L1 */
    {
        float clo[3], chi[3];
        for (k = 0; k < 3; k++) {
            clo[k] = 0.5f * (st.bounds_min[k] + st.bounds_max[k]);
            chi[k] = clo[k] + 8 * st.voxel[k];
        }
        pts = random_points(N, clo, chi, 777);
        sum = 0;
        for (r = 0; r < LOOKUP_RUNS; r++) {
            ts[r] = pass_single(c, pts, N, &sum, &in_grid);
            tp[r] = pass_points(c, pts, N, d, gr, &sum, &in_grid);
        }
        print_lookup("cpt_lookup_in_cache", "random in 8^3 voxels, hair_cpt_query_points", N, in_grid, in_grid, tp, NULL, LOOKUP_RUNS, sum);
        print_lookup("cpt_lookup_in_cache", "random in 8^3 voxels, hair_cpt_query", N, in_grid, in_grid, ts, NULL, LOOKUP_RUNS, sum);
        free(pts);
    }
    /* the realistic case: every vertex of the built-in style, in strand order
     * (what penetration avoidance looks up); counted over the vertices
     * inside the grid only (those outside cost a bounds test) */
    {
        hair_ctx_desc cd;
        hair_example_desc ex;
        hair_ctx *ctx;
        hair_strands_view v;
        void *cmem;
        uint32_t nv;
        hair_ctx_desc_init(&cd);
        cmem = malloc(hair_ctx_size(&cd));
        hair_ctx_init(&cd, cmem, hair_ctx_size(&cd), &ctx);
        hair_example_desc_init(&ex);
        hair_example_build(ctx, &ex);
        hair_update(ctx);
        hair_strands_get_view(ctx, &v);
        nv = v.strand_count * v.vertices_per_strand;
        sum = sum8 = 0;
        for (r = 0; r < LOOKUP_RUNS; r++) {
            tp[r] = pass_points(c, v.positions, nv, d, gr, &sum, &in_grid);
            ts[r] = pass_single(c, v.positions, nv, &sum, &in_grid);
            c8[r] = pass_ceiling(&st, g, v.positions, nv, 8, &sum8);
        }
        print_lookup("cpt_lookup_strands", "strand order, hair_cpt_query_points", nv, in_grid, in_grid, tp, c8, LOOKUP_RUNS, sum);
        print_lookup("cpt_lookup_strands", "strand order, hair_cpt_query", nv, in_grid, in_grid, ts, c8, LOOKUP_RUNS, sum);
        free(cmem);
    }
    free(g);
    free(d);
    free(gr);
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
        t0 = timing_now();
        hair_update(ctx);
        off[r] = timing_now() - t0;
        hair_collision_set(ctx, c, HAIR_COLLIDE_STRANDS);
        t0 = timing_now();
        hair_update(ctx);
        on[r] = timing_now() - t0;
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
    {
        bench_record rec;
        bench_record_start(&rec, "update_avoidance");
        bench_int(&rec, "strands", v.strand_count);
        bench_int(&rec, "segments", v.vertices_per_strand - 1);
        bench_int(&rec, "grid", 128);
        bench_int(&rec, "runs", 7);
        bench_num(&rec, "on_median_ms", 1e3 * timing_median(on, 7), 3);
        bench_num(&rec, "off_median_ms", 1e3 * timing_median(off, 7), 3);
        bench_num(&rec, "on_strands_per_s", v.strand_count / timing_median(on, 7), 0);
        bench_int(&rec, "vertices_pushed", moved);
        bench_int(&rec, "lookups", (long long)v.strand_count * (v.vertices_per_strand - 1));
        bench_print(&rec);
    }
    free(mem);
    free(cmem);
}

/* Strand segments whose two ends lie outside the head but which pass
 * through it (§5.4 pushes vertices out, not the segments between them):
 * each gallery style built and updated with avoidance off, on for strands,
 * and on for strands and skeletons (subdivision and paste push the
 * skeletons they make too), each segment between two outside vertices
 * looked up at 7 points between them (D < 0: inside). */
static void bench_crossings(const hair_mesh *m)
{
    static const uint32_t modes[3] = {0, HAIR_COLLIDE_STRANDS, HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS};
    static const char *const mode_names[3] = {"off", "strands", "strands+skeletons"};
    hair_ctx_desc cd;
    hair_ctx *ctx;
    void *mem, *cmem;
    hair_cpt *c = new_cpt(128, &cmem);
    int32_t style;
    int mode;
    hair_ctx_desc_init(&cd);
    mem = malloc(hair_ctx_size(&cd));
    if (!c || !mem || hair_ctx_init(&cd, mem, hair_ctx_size(&cd), &ctx) != HAIR_OK || hair_cpt_build(c, m, NULL, NULL) != HAIR_OK) {
        bench_record r;
        bench_record_start(&r, "head_crossings");
        bench_str(&r, "skipped", "no memory");
        bench_print(&r);
        free(mem);
        free(cmem);
        return;
    }
    for (style = 0; style < HAIR_STYLE_COUNT; style++)
        for (mode = 0; mode < 3; mode++) {
            hair_example_desc ex;
            hair_strands_view v;
            uint32_t i, j, segs = 0, outside = 0, crossing = 0, deep = 0, inside_vertices = 0;
            double deepest = 0;
            hair_example_desc_init(&ex);
            ex.style = style;
            hair_collision_set(ctx, modes[mode] ? c : NULL, modes[mode]);
            if (hair_example_build(ctx, &ex) != HAIR_OK || hair_update(ctx) != HAIR_OK) continue;
            hair_strands_get_view(ctx, &v);
            for (i = 0; i < v.strand_count; i++) {
                const float *p = v.positions + (size_t)3 * i * v.vertices_per_strand;
                for (j = 0; j + 1 < v.vertices_per_strand; j++) {
                    float d0, d1;
                    int k, in = 0, in_deep = 0;
                    segs++;
                    hair_cpt_query(c, p + 3 * j, &d0, NULL);
                    hair_cpt_query(c, p + 3 * j + 3, &d1, NULL);
                    if (j && d0 < 0) inside_vertices++;
                    if (d0 < 0 || d1 < 0) continue;
                    outside++;
                    for (k = 1; k < 8; k++) {
                        float q[3], d;
                        int a;
                        for (a = 0; a < 3; a++) q[a] = p[3 * j + a] + (float)k / 8.0f * (p[3 * j + 3 + a] - p[3 * j + a]);
                        hair_cpt_query(c, q, &d, NULL);
                        if (d < 0) {
                            in = 1;
                            if (d < -0.1f) in_deep = 1;
                            if (-d > deepest) deepest = -d;
                        }
                    }
                    crossing += in;
                    deep += in_deep;
                }
            }
            {
                bench_record r;
                bench_record_start(&r, "head_crossings");
                bench_str(&r, "style", hair_style_name(style));
                bench_str(&r, "avoidance", mode_names[mode]);
                bench_int(&r, "segments", segs);
                bench_int(&r, "between_outside_vertices", outside);
                bench_int(&r, "through_the_head", crossing);
                bench_num(&r, "fraction", outside ? (double)crossing / outside : 0.0, 6);
                bench_int(&r, "deeper_than_1mm", deep);
                bench_num(&r, "deepest_cm", deepest, 3);
                bench_int(&r, "vertices_inside", inside_vertices);
                bench_print(&r);
            }
        }
    hair_collision_set(ctx, NULL, 0);
    free(mem);
    free(cmem);
}

/* hair-bench-cpt [build|lookup|update|crossings] [--json]: all groups, or
 * the one named */
int main(int argc, char **argv)
{
    void *b1, *b2 = NULL;
    const char *only = NULL;
    hair_mesh *head = builtin(&b1), *lps;
    int i;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--json")) bench_json = 1;
        else if (!strcmp(argv[i], "build") || !strcmp(argv[i], "lookup") || !strcmp(argv[i], "update") || !strcmp(argv[i], "crossings")) only = argv[i];
        else {
            fprintf(stderr, "usage: hair-bench-cpt [build|lookup|update|crossings] [--json]\n");
            return 2;
        }
    }
    if (!head) return 1;
    bench_pin(0);
    if (!only || !strcmp(only, "build")) {
        lps = lee_perry_smith(&b2);
        bench_build("builtin_head", head, 5);
        if (lps) {
            bench_build("lee_perry_smith", lps, 5);
        } else {
            bench_record r;
            bench_record_start(&r, "cpt_build");
            bench_str(&r, "mesh", "lee_perry_smith");
            bench_str(&r, "skipped", "no shared data");
            bench_print(&r);
        }
    }
    if (!only || !strcmp(only, "lookup")) bench_lookup(head);
    if (!only || !strcmp(only, "update")) bench_update(head);
    if (!only || !strcmp(only, "crossings")) bench_crossings(head);
    free(b1);
    free(b2);
    return 0;
}
