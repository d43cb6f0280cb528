/*
 * hair-bench: libhair's figures beside the paper's Table 1 (PIII 700 MHz,
 * 10,000 strands x 40 segments) and beside references timed in the same
 * run on the same machine (the scalar reference update, the store bound),
 * so that figures compare across machines and noisy hours.
 *
 *   hair-bench [CASE...] [--strands N] [--segments S] [--threads T]
 *              [--style NAME] [--runs R] [--json] [--quick]
 *   hair-bench --list      the cases
 *   hair-bench --sweep     the update over strands, segments and threads
 *
 * Without a CASE every case runs. Figures are medians of R runs (15 by
 * default) and the minimum; --threads is the most threads (default: the
 * online CPUs), cases run on 1 and on that many. Threads are pinned to
 * CPUs. One JSON object per line with --json, else readable lines.
 * The render case's preview_draw times the strands drawn at 512 x 512 on one
 * thread (bin + tiles) beside the Wu lines of the renderer before in the
 * same run (the clock's medians and the thread's CPU time's, which a loaded
 * machine inflates less); preview_draw_threads the tiles on T threads (and
 * whether the picture is bit for bit the one thread's); preview_rms the
 * picture against the 4 x 4-supersampled reference.
 */
#include "bench_update.h"
#include "bench_util.h"
#include "../common/timing.h"
#include "raster_reference.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_RUNS 64

typedef struct bench_opts {
    bench_load load;
    int threads, runs;
    int style_given; /* --style: build_example in that style only */
} bench_opts;

/* The update on a pool of threads, as an engine's job system runs it. */
static void update_on(hair_ctx *ctx, bench_pool *p)
{
    if (bench_update_on(ctx, p, NULL) != HAIR_OK) exit(1);
}

/* ---- update_one_leaf: the incremental update after editing one leaf ---- */

static void case_one_leaf(hair_ctx *ctx, const bench_opts *o)
{
    hair_strand_info info;
    hair_cluster_info ci;
    hair_gc g;
    bench_record r;
    double t[MAX_RUNS];
    int i;
    bench_must(ctx, hair_strand_get_info(ctx, 0, &info), "hair_strand_get_info");
    bench_must(ctx, hair_cluster_get_gc(ctx, info.owner, &g), "hair_cluster_get_gc");
    for (i = 0; i < o->runs; i++) {
        double t0;
        g.points[g.control_points - 1][0] += (i & 1) ? 0.5f : -0.5f;
        t0 = timing_now();
        bench_must(ctx, hair_cluster_set_gc(ctx, info.owner, &g), "hair_cluster_set_gc");
        bench_must(ctx, hair_update(ctx), "hair_update");
        t[i] = timing_now() - t0;
    }
    hair_cluster_get_info(ctx, info.owner, &ci);
    bench_record_start(&r, "update_one_leaf");
    bench_int(&r, "strands_regenerated", ci.strand_count);
    bench_int(&r, "runs", o->runs);
    bench_num(&r, "median_us", 1e6 * timing_median(t, o->runs), 2);
    bench_num(&r, "min_us", 1e6 * timing_min(t, o->runs), 2);
    bench_print(&r);
}

/* ---- assign_owners: FINDOWNEROFHAIRSTRAND for every root, and the update ---- */

static void case_owners(hair_ctx *ctx, const bench_opts *o)
{
    hair_strand_desc sd;
    hair_model_stats st;
    bench_record r;
    double t[MAX_RUNS];
    int i;
    hair_strands_get_desc(ctx, &sd);
    for (i = 0; i < o->runs; i++) {
        double t0;
        /* tip variation changes eta only, but the call reassigns owners and
         * regenerates, which is what a subdivision costs */
        sd.tip_variation = (i & 1) ? 0.2f : 0.21f;
        t0 = timing_now();
        bench_must(ctx, hair_strands_configure(ctx, &sd), "hair_strands_configure");
        bench_must(ctx, hair_update(ctx), "hair_update");
        t[i] = timing_now() - t0;
    }
    sd.tip_variation = 0.2f;
    bench_must(ctx, hair_strands_configure(ctx, &sd), "hair_strands_configure");
    bench_must(ctx, hair_update(ctx), "hair_update");
    hair_model_get_stats(ctx, &st);
    bench_record_start(&r, "assign_owners_and_update");
    bench_int(&r, "strands", st.strands);
    bench_int(&r, "clusters", st.clusters);
    bench_int(&r, "runs", o->runs);
    bench_num(&r, "median_ms", 1e3 * timing_median(t, o->runs), 3);
    bench_num(&r, "min_ms", 1e3 * timing_min(t, o->runs), 3);
    bench_print(&r);
}

/* ---- build_example: the model from a seed in a style, and its first update ---- */

static void case_build(hair_ctx *ctx, const bench_opts *o)
{
    hair_example_desc ex;
    hair_model_stats st;
    int32_t style;
    hair_example_desc_init(&ex);
    ex.strands = o->load.strands;
    ex.segments = o->load.segments;
    for (style = 0; style < HAIR_STYLE_COUNT; style++) {
        bench_record r;
        double t[MAX_RUNS];
        const int runs = o->runs < 9 ? o->runs : 9;
        int i;
        if (o->style_given && style != o->load.style) continue;
        ex.style = style;
        for (i = 0; i < runs; i++) {
            const double t0 = timing_now();
            bench_must(ctx, hair_example_build(ctx, &ex), "hair_example_build");
            bench_must(ctx, hair_update(ctx), "hair_update");
            t[i] = timing_now() - t0;
        }
        hair_model_get_stats(ctx, &st);
        bench_record_start(&r, "build_example");
        bench_str(&r, "style", hair_style_name(style));
        bench_int(&r, "clusters", st.clusters);
        bench_int(&r, "leaves", st.leaves);
        bench_int(&r, "strands", ex.strands);
        bench_int(&r, "runs", runs);
        bench_num(&r, "median_ms", 1e3 * timing_median(t, runs), 3);
        bench_num(&r, "min_ms", 1e3 * timing_min(t, runs), 3);
        bench_print(&r);
    }
    ex.style = o->load.style;
    bench_must(ctx, hair_example_build(ctx, &ex), "hair_example_build");
    bench_must(ctx, hair_update(ctx), "hair_update");
}

/* ---- edit_step: drag steps (bind/update of the followers, then the dirty strands) ---- */

/* The clusters that move with c: its descendants and those temporarily
 * bound to it, with theirs. */
static uint32_t count_followers(hair_ctx *ctx, hair_cluster c)
{
    hair_cluster_info info;
    hair_cluster k;
    uint32_t *stack = malloc(sizeof(uint32_t) * 65536), top = 0, n = 0;
    if (!stack) return 0;
    for (k = hair_cluster_first_child(ctx, c); k.id; k = hair_cluster_next_sibling(ctx, k)) stack[top++] = k.id;
    for (k = hair_cluster_first_root(ctx); k.id; k = hair_cluster_next_sibling(ctx, k))
        if (hair_cluster_temporary_binder(ctx, k).id == c.id) stack[top++] = k.id;
    while (top) {
        hair_cluster s;
        s.id = stack[--top];
        n++;
        hair_cluster_get_info(ctx, s, &info);
        for (k = info.first_child; k.id && top < 65536; k = hair_cluster_next_sibling(ctx, k)) stack[top++] = k.id;
    }
    free(stack);
    return n;
}

static void edit_steps(hair_ctx *ctx, hair_cluster c, const char *what, bench_pool *p, int runs)
{
    hair_edit_desc ed;
    hair_undo_state us;
    bench_record r;
    double t[MAX_RUNS], t_apply[MAX_RUNS], begin_t[MAX_RUNS], t0;
    int i;
    hair_edit_desc_init(&ed);
    ed.control_point = 4;
    ed.falloff = 3;
    for (i = 0; i < runs; i++) {
        /* a fresh binding each time: an edit right after another edit of
         * the same cluster reuses the binding and costs nothing here */
        hair_undo_clear(ctx);
        t0 = timing_now();
        bench_must(ctx, hair_edit_begin(ctx, c, &ed), "hair_edit_begin");
        begin_t[i] = timing_now() - t0;
        bench_must(ctx, hair_edit_cancel(ctx), "hair_edit_cancel");
    }
    bench_must(ctx, hair_edit_begin(ctx, c, &ed), "hair_edit_begin");
    for (i = 0; i < runs; i++) {
        t0 = timing_now();
        bench_must(ctx, hair_edit_move(ctx, 0.1f * (float)(i % 7), -0.05f * (float)(i % 5), 0.02f * (float)i), "hair_edit_move");
        t_apply[i] = timing_now() - t0;
        update_on(ctx, p);
        t[i] = timing_now() - t0;
    }
    bench_must(ctx, hair_edit_end(ctx), "hair_edit_end");
    hair_undo_get_state(ctx, &us);
    bench_record_start(&r, "edit_step");
    bench_str(&r, "edit", what);
    bench_int(&r, "followers", count_followers(ctx, c));
    bench_int(&r, "update_threads", bench_pool_threads(p));
    bench_int(&r, "runs", runs);
    bench_num(&r, "median_ms", 1e3 * timing_median(t, runs), 3);
    bench_num(&r, "min_ms", 1e3 * timing_min(t, runs), 3);
    bench_num(&r, "apply_median_ms", 1e3 * timing_median(t_apply, runs), 3);
    bench_num(&r, "begin_median_ms", 1e3 * timing_median(begin_t, runs), 3);
    bench_num(&r, "target_ms", 2, 0);
    bench_int(&r, "undo_record_bytes", us.bytes_used);
    bench_print(&r);
    bench_must(ctx, hair_undo(ctx), "hair_undo");
    bench_must(ctx, hair_update(ctx), "hair_update");
}

static void case_edits(hair_ctx *ctx, const bench_opts *o)
{
    hair_cluster binder = hair_cluster_first_root(ctx), roots[512], k;
    const int threads[2] = {1, o->threads};
    uint32_t n = 0;
    int t;
    for (k = hair_cluster_next_sibling(ctx, binder); k.id && n < 512; k = hair_cluster_next_sibling(ctx, k)) roots[n++] = k;
    for (t = 0; t < (o->threads > 1 ? 2 : 1); t++) {
        bench_pool *p = bench_pool_start(threads[t]);
        edit_steps(ctx, binder, "root_with_descendants", p, o->runs);
        bench_must(ctx, hair_cluster_bind_temporary(ctx, binder, roots, n), "hair_cluster_bind_temporary");
        edit_steps(ctx, binder, "all_roots_through_binder", p, o->runs);
        bench_must(ctx, hair_cluster_release_temporary(ctx, binder), "hair_cluster_release_temporary");
        bench_pool_stop(p);
    }
}

/* ---- render: the §6 passes on the load ---- */

/* One pass of the preview (HAIR_PREVIEW_*), timed; exits on failure. */
static double preview_pass(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, hair_preview_desc *pd, uint32_t pass, void *scratch,
                           size_t bytes, uint32_t *count)
{
    const double t0 = timing_now();
    pd->passes = pass;
    if (hair_preview_render(r, cam, ctx, pd, scratch, bytes, count) != HAIR_OK) {
        fprintf(stderr, "hair-bench: preview pass %u: %s\n", pass, hair_raster_message(r));
        exit(1);
    }
    return timing_now() - t0;
}

static void print_pass(const char *bench, const char *count_key, double count, int runs, double *t, double target_ms, double paper_ms)
{
    bench_record r;
    const double med = timing_median(t, runs);
    bench_record_start(&r, bench);
    bench_num(&r, count_key, count, 0);
    bench_int(&r, "runs", runs);
    bench_num(&r, "median_ms", 1e3 * med, 3);
    bench_num(&r, "min_ms", 1e3 * timing_min(t, runs), 3);
    if (target_ms > 0) bench_num(&r, "target_ms", target_ms, 0);
    if (paper_ms > 0) {
        bench_num(&r, "paper_ms", paper_ms, 0);
        bench_num(&r, "ratio_to_paper", paper_ms / (1e3 * med), 0);
    }
    bench_print(&r);
}

/* The tiles of a raster on the pool, as an engine's job system would draw
 * them: worker i of n draws every n-th tile from the i-th. */
typedef struct tiles_job {
    hair_raster *r;
    uint32_t tiles;
} tiles_job;

static void tiles_share(void *arg, int index, int threads)
{
    const tiles_job *j = (const tiles_job *)arg;
    uint32_t t;
    for (t = (uint32_t)index; t < j->tiles; t += (uint32_t)threads)
        if (hair_raster_draw_tiles(j->r, t, 1) != HAIR_OK) fprintf(stderr, "hair-bench: draw_tiles failed\n");
}

/* The preview's draw pass three ways in one run: Wu's lines of the
 * renderer before (tests/raster_reference.c), the tiled draw on one
 * thread (bin + tiles, as hair_preview_render), and its tiles on `threads`
 * workers; and the picture against the 4 x 4-supersampled reference. */
static void bench_preview_draw(hair_ctx *ctx, hair_raster *r, const hair_camera *cam, hair_preview_desc *pd, void *scratch,
                               size_t scratch_bytes, int runs, int threads)
{
    const size_t px = 512 * 512;
    hair_strands_view v;
    hair_shade_desc sd;
    bench_pool *tp;
    tiles_job tj;
    float *rgb, *old, *mt, *ref, *depth, dir[3];
    uint32_t *order, count = 0, tiles = 0, i;
    void *sort;
    double t_old[MAX_RUNS], t_one[MAX_RUNS], t_bin[MAX_RUNS], t_mt[MAX_RUNS], c_old[MAX_RUNS], c_one[MAX_RUNS], rms, old_rms;
    int k, identical = 1;
    hair_strands_get_view(ctx, &v);
    rgb = malloc(sizeof(float) * 3 * v.strand_count * v.vertices_per_strand);
    order = malloc(sizeof(uint32_t) * v.strand_count * v.vertices_per_strand);
    old = malloc(sizeof(float) * 4 * px);
    mt = malloc(sizeof(float) * 4 * px);
    ref = malloc(sizeof(float) * 4 * px);
    depth = malloc(sizeof(float) * px);
    sort = malloc(hair_order_scratch_size(pd->order_bins));
    if (!rgb || !order || !old || !mt || !ref || !depth || !sort) exit(1);
    /* the colours and order the preview's scratch holds, for the old draw */
    hair_shade_desc_init(&sd);
    memcpy(sd.eye, cam->eye, sizeof sd.eye);
    bench_must(ctx, hair_shade(ctx, &sd, rgb, 3 * v.strand_count * v.vertices_per_strand), "shade");
    for (k = 0; k < 3; k++) dir[k] = cam->target[k] - cam->eye[k];
    bench_must(ctx, hair_order_segments(ctx, cam->eye, dir, pd->order_bins, pd->lod, order, v.strand_count * v.vertices_per_strand, &count, sort,
                                  hair_order_scratch_size(pd->order_bins)), "order");
    pd->shadow = NULL; /* the draw pass alone: the scratch's colours without shadows */
    preview_pass(r, cam, ctx, pd, HAIR_PREVIEW_SHADE | HAIR_PREVIEW_ORDER, scratch, scratch_bytes, NULL);
    for (i = 0; i < px; i++) depth[i] = 3.4e38f;
    tp = bench_pool_start(threads);
    for (k = 0; k < runs; k++) {
        double t0, c0;
        for (i = 0; i < px; i++) memcpy(old + 4 * i, pd->background, sizeof(float) * 4);
        c0 = timing_thread_cpu();
        t0 = timing_now();
        reference_wu(old, depth, 512, 512, cam, &v, rgb, order, count, pd->lod);
        t_old[k] = timing_now() - t0;
        c_old[k] = timing_thread_cpu() - c0;
        c0 = timing_thread_cpu();
        t_one[k] = preview_pass(r, cam, ctx, pd, HAIR_PREVIEW_DRAW, scratch, scratch_bytes, NULL);
        c_one[k] = timing_thread_cpu() - c0;
        memcpy(ref, hair_raster_pixels(r), sizeof(float) * 4 * px);
        t0 = timing_now();
        pd->passes = HAIR_PREVIEW_DRAW;
        if (hair_preview_begin(r, cam, ctx, pd, scratch, scratch_bytes, NULL, &tiles) != HAIR_OK) exit(1);
        t_bin[k] = timing_now() - t0;
        tj.r = r;
        tj.tiles = tiles;
        bench_pool_run(tp, tiles_share, &tj);
        t_mt[k] = timing_now() - t0;
        identical &= !memcmp(ref, hair_raster_pixels(r), sizeof(float) * 4 * px);
    }
    bench_pool_stop(tp);
    memcpy(mt, hair_raster_pixels(r), sizeof(float) * 4 * px);
    for (i = 0; i < px; i++) memcpy(ref + 4 * i, pd->background, sizeof(float) * 4);
    reference_supersampled(ref, depth, 512, 512, cam, &v, rgb, order, count, pd->lod);
    rms = reference_rms(mt, ref, 512, 512);
    old_rms = reference_rms(old, ref, 512, 512);
    {
        bench_record rd;
        bench_record_start(&rd, "preview_draw");
        bench_int(&rd, "width", 512);
        bench_int(&rd, "height", 512);
        bench_int(&rd, "segments", count);
        bench_num(&rd, "alpha", (double)pd->lod->alpha, 2);
        bench_int(&rd, "runs", runs);
        bench_num(&rd, "median_ms", 1e3 * timing_median(t_one, runs), 3);
        bench_num(&rd, "min_ms", 1e3 * timing_min(t_one, runs), 3);
        bench_num(&rd, "bin_median_ms", 1e3 * timing_median(t_bin, runs), 3);
        bench_num(&rd, "old_wu_median_ms", 1e3 * timing_median(t_old, runs), 3);
        bench_num(&rd, "speedup_vs_old", timing_median(t_old, runs) / timing_median(t_one, runs), 2);
        bench_num(&rd, "cpu_median_ms", 1e3 * timing_median(c_one, runs), 3);
        bench_num(&rd, "old_wu_cpu_median_ms", 1e3 * timing_median(c_old, runs), 3);
        bench_int(&rd, "target_ms", 20);
        bench_print(&rd);
        bench_record_start(&rd, "preview_draw_threads");
        bench_int(&rd, "threads", threads);
        bench_int(&rd, "tiles", tiles);
        bench_int(&rd, "runs", runs);
        bench_num(&rd, "median_ms", 1e3 * timing_median(t_mt, runs), 3);
        bench_num(&rd, "min_ms", 1e3 * timing_min(t_mt, runs), 3);
        bench_num(&rd, "one_thread_median_ms", 1e3 * timing_median(t_one, runs), 3);
        bench_num(&rd, "speedup", timing_median(t_one, runs) / timing_median(t_mt, runs), 2);
        bench_int(&rd, "bit_identical", identical);
        bench_print(&rd);
        bench_record_start(&rd, "preview_rms");
        bench_int(&rd, "width", 512);
        bench_int(&rd, "height", 512);
        bench_str(&rd, "reference", "4x4 supersampled");
        bench_num(&rd, "rms", rms, 5);
        bench_num(&rd, "old_wu_rms", old_rms, 5);
        bench_print(&rd);
    }
    free(rgb); free(order); free(old); free(mt); free(ref); free(depth); free(sort);
}

static void case_render(hair_ctx *ctx, const bench_opts *o)
{
    hair_strands_view v;
    hair_shadow_desc shd;
    hair_lod lod;
    hair_preview_desc pd;
    hair_camera cam;
    hair_raster *r;
    const float bg[4] = {0, 0, 0, 0};
    double ts[MAX_RUNS], to[MAX_RUNS], tb[MAX_RUNS], tt[MAX_RUNS], tl[MAX_RUNS];
    void *shadow_mem, *scratch, *raster_mem;
    uint32_t count = 0;
    size_t nv, scratch_bytes;
    int i;
    hair_strands_get_view(ctx, &v);
    nv = (size_t)v.strand_count * v.vertices_per_strand;
    hair_shadow_desc_init(&shd); /* 40 maps of 200 x 200, as Table 1 */
    hair_camera_init(&cam);      /* the default view along -z */
    hair_lod_init(&lod);
    hair_preview_desc_init(&pd);
    memcpy(pd.background, bg, sizeof bg);
    pd.order_bins = 1024;
    pd.lod = &lod;
    scratch_bytes = hair_preview_scratch_size(ctx, &pd);
    shadow_mem = malloc(hair_shadow_size(&shd));
    scratch = malloc(scratch_bytes);
    raster_mem = malloc(hair_raster_size(512, 512));
    if (!shadow_mem || !scratch || !raster_mem) exit(1);
    bench_must(ctx, hair_shadow_init(&shd, shadow_mem, hair_shadow_size(&shd), &pd.shadow), "hair_shadow_init");
    bench_must(ctx, hair_raster_init(512, 512, raster_mem, hair_raster_size(512, 512), &r), "hair_raster_init");
    /* each pass of the preview timed on its own, on one scratch (the later
     * passes read what the earlier ones left there); the shadow maps' build
     * timed apart from the per-vertex lookup by building them first: the
     * preview's own build then finds them cached */
    for (i = 0; i < o->runs; i++) {
        double t0;
        hair_strands_invalidate(ctx); /* new geometry: the shadow cache must rebuild */
        bench_must(ctx, hair_update(ctx), "hair_update");
        t0 = timing_now();
        bench_must(ctx, hair_shadow_build(pd.shadow, ctx, pd.light_dir, pd.lod), "hair_shadow_build");
        tb[i] = timing_now() - t0;
        tt[i] = preview_pass(r, &cam, ctx, &pd, HAIR_PREVIEW_SHADOWS, scratch, scratch_bytes, NULL);
        tl[i] = tb[i] + tt[i];
        ts[i] = preview_pass(r, &cam, ctx, &pd, HAIR_PREVIEW_SHADE, scratch, scratch_bytes, NULL);
        to[i] = preview_pass(r, &cam, ctx, &pd, HAIR_PREVIEW_ORDER, scratch, scratch_bytes, &count);
    }
    print_pass("shade", "vertices", (double)nv, o->runs, ts, 4, 1200);
    print_pass("visibility_order", "segments", count, o->runs, to, 3, 430);
    print_pass("opacity_shadow_maps", "vertices", (double)nv, o->runs, tl, 15, 5880);
    print_pass("shadow_map_build", "vertices", (double)nv, o->runs, tb, 0, 0);
    print_pass("shadow_map_lookup", "vertices", (double)nv, o->runs, tt, 0, 0);
    bench_preview_draw(ctx, r, &cam, &pd, scratch, scratch_bytes, o->runs, o->threads > 1 ? o->threads : 2);
    free(shadow_mem);
    free(scratch);
    free(raster_mem);
}

/* ---- the cases ---- */

typedef struct bench_case {
    const char *name, *what;
} bench_case;

static const bench_case cases[] = {
    {"update", "every strand regenerated (GC tables included), 1 and T threads, beside the scalar reference update and the store bound; the default style and the curly one (or --style)"},
    {"update_one_leaf", "the incremental update after editing one leaf"},
    {"assign_owners", "FINDOWNEROFHAIRSTRAND for every root after a change of the strand set, and the update"},
    {"edit_step", "drag steps: a root and its descendants, and all roots through one binder; update on 1 and T threads; binding at drag start"},
    {"render", "shading, visibility ordering, opacity shadow maps, software preview of the strands"},
    {"build_example", "the example model from a seed in every style of the gallery, and its first update"},
};
#define CASE_COUNT (int)(sizeof cases / sizeof cases[0])

static void usage(FILE *f)
{
    fprintf(f, "usage: hair-bench [CASE...] [--strands N] [--segments S] [--threads T] [--style NAME] [--runs R] [--json] [--quick]\n"
               "       hair-bench --list | --sweep [--threads T] [--runs R] [--json]\n");
}

static int case_index(const char *name)
{
    int i;
    for (i = 0; i < CASE_COUNT; i++)
        if (!strcmp(cases[i].name, name)) return i;
    return -1;
}

static long number_arg(int argc, char **argv, int *i, long lo, long hi)
{
    char *end;
    long v;
    if (*i + 1 >= argc) {
        fprintf(stderr, "hair-bench: %s needs a value\n", argv[*i]);
        exit(2);
    }
    v = strtol(argv[*i + 1], &end, 10);
    if (*end || v < lo || v > hi) {
        fprintf(stderr, "hair-bench: %s %s: expected a whole number in %ld..%ld\n", argv[*i], argv[*i + 1], lo, hi);
        exit(2);
    }
    (*i)++;
    return v;
}

int main(int argc, char **argv)
{
    bench_opts o;
    int selected[CASE_COUNT], any = 0, sweep = 0, i, rc = 0;
    memset(selected, 0, sizeof selected);
    o.load.strands = 10000;
    o.load.segments = 40;
    o.load.style = HAIR_STYLE_DEFAULT;
    o.threads = bench_cpus();
    o.runs = 15;
    o.style_given = 0;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--strands")) o.load.strands = (uint32_t)number_arg(argc, argv, &i, 1, 1 << 22);
        else if (!strcmp(a, "--segments")) o.load.segments = (uint32_t)number_arg(argc, argv, &i, 1, HAIR_MAX_SEGMENTS);
        else if (!strcmp(a, "--threads")) o.threads = (int)number_arg(argc, argv, &i, 1, 64);
        else if (!strcmp(a, "--runs")) o.runs = (int)number_arg(argc, argv, &i, 1, MAX_RUNS);
        else if (!strcmp(a, "--quick")) o.runs = 5;
        else if (!strcmp(a, "--json")) bench_json = 1;
        else if (!strcmp(a, "--sweep")) sweep = 1;
        else if (!strcmp(a, "--style")) {
            if (i + 1 >= argc || (o.load.style = hair_style_from_name(argv[i + 1])) < 0) {
                fprintf(stderr, "hair-bench: --style %s: not a style (", i + 1 < argc ? argv[i + 1] : "");
                for (o.load.style = 0; o.load.style < HAIR_STYLE_COUNT; o.load.style++)
                    fprintf(stderr, "%s%s", o.load.style ? ", " : "", hair_style_name(o.load.style));
                fprintf(stderr, ")\n");
                return 2;
            }
            o.style_given = 1;
            i++;
        } else if (!strcmp(a, "--list")) {
            for (i = 0; i < CASE_COUNT; i++) printf("%-16s %s\n", cases[i].name, cases[i].what);
            return 0;
        } else if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (case_index(a) >= 0) {
            selected[case_index(a)] = any = 1;
        } else {
            fprintf(stderr, "hair-bench: %s: not a case or option (hair-bench --list)\n", a);
            usage(stderr);
            return 2;
        }
    }
    bench_pin(0);
    if (sweep) return bench_update_sweep(&o.load, o.threads, o.runs);
    for (i = 0; i < CASE_COUNT; i++)
        if (!any) selected[i] = 1;
    if (selected[case_index("update")]) {
        rc |= bench_update_case(&o.load, o.threads, o.runs);
        if (!o.style_given) {
            /* and the curly style: every strand wound by two curls (curl.c) */
            bench_load curly = o.load;
            curly.style = HAIR_STYLE_CURLY;
            rc |= bench_update_case(&curly, o.threads, o.runs);
        }
    }
    {
        void *mem;
        hair_ctx *ctx = bench_model(&o.load, &mem);
        if (!ctx) return 1;
        if (selected[case_index("update_one_leaf")]) case_one_leaf(ctx, &o);
        if (selected[case_index("assign_owners")]) case_owners(ctx, &o);
        if (selected[case_index("edit_step")]) case_edits(ctx, &o);
        if (selected[case_index("render")]) case_render(ctx, &o);
        if (selected[case_index("build_example")]) case_build(ctx, &o);
        free(mem);
    }
    return rc;
}
