/*
 * libhair benchmarks. One JSON object per line, the paper's figure beside
 * ours (Table 1: PIII 700 MHz, 10,000 strands x 40 segments) and the
 * machine's own limit where one applies.
 *
 *   hair-bench [--runs N] [--quick]
 *
 * update          full regeneration of every strand of the Table 1 model
 *                 (tabulate the GC of each leaf, then eq. 4 + Catmull-Rom
 *                 resampling per strand), on 1 and 2 threads; the store
 *                 bound is a memset of the same bytes in the same run
 * update_one_leaf the incremental case of an edit: one leaf dirty
 * assign_owners   FINDOWNEROFHAIRSTRAND for every root, after a subdivision
 * build_example   the whole Table 1 model from a seed, in every style of
 *                 the gallery
 * edit_step       one drag step (update of the bound followers, then
 *                 regeneration of the dirty strands on 1 and 2 threads): a
 *                 root cluster with its descendants, and all root clusters
 *                 through one binder
 * edit_begin      binding the followers when a drag starts
 * shade, visibility_order, opacity_shadow_maps
 *                 the preview's passes on the Table 1 load (paper §6)
 * preview_draw    the strands of the Table 1 load drawn at 512 x 512 on one
 *                 thread (bin + tiles), beside the Wu lines of the renderer
 *                 before in the same run (the clock's medians and the
 *                 thread's CPU time's, which a loaded machine inflates
 *                 less); preview_draw_threads the tiles on
 *                 every core (and whether the picture is bit for bit the
 *                 one thread's); preview_rms the picture against the 4 x 4-
 *                 supersampled reference
 */
#include <hair/hair.h>
#include "../common/timing.h"
#include "raster_reference.h"
#include "update_pool.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One full update; returns seconds, and the prepare part in *prep. */
static double full_update(hair_ctx *ctx, pool *p, double *prep)
{
    double t0, t1;
    hair_strands_invalidate(ctx);
    t0 = timing_now();
    t1 = update_on(ctx, p, NULL);
    if (prep) *prep = t1;
    return timing_now() - t0;
}

static double memset_seconds(size_t bytes, int runs)
{
    unsigned char *buf = malloc(bytes);
    double t[64], t0;
    int i;
    if (!buf) return 0;
    memset(buf, 1, bytes);
    for (i = 0; i < runs; i++) {
        t0 = timing_now();
        memset(buf, i & 0xFF, bytes);
        __asm__ __volatile__("" : : "r"(buf) : "memory");
        t[i] = timing_now() - t0;
    }
    free(buf);
    return timing_median(t, runs);
}

static void bench_update(hair_ctx *ctx, const char *style, int threads, int runs, double store_s)
{
    hair_strands_view v;
    hair_model_stats st;
    double t[64], prep[64], med, best, bytes;
    pool p;
    int i;
    hair_model_get_stats(ctx, &st);
    if (threads > 1) pool_start(&p, ctx, threads);
    full_update(ctx, threads > 1 ? &p : NULL, NULL); /* warm caches */
    for (i = 0; i < runs; i++) t[i] = full_update(ctx, threads > 1 ? &p : NULL, &prep[i]);
    if (threads > 1) pool_stop(&p);
    hair_strands_get_view(ctx, &v);
    med = timing_median(t, runs);
    best = timing_min(t, runs);
    bytes = (double)v.strand_count * v.vertices_per_strand * 3 * sizeof(float);
    printf("{\"bench\":\"update\",\"style\":\"%s\",\"strands\":%u,\"segments\":%u,\"leaves\":%u,\"threads\":%d,"
           "\"runs\":%d,\"median_ms\":%.3f,\"min_ms\":%.3f,\"prepare_ms\":%.3f,"
           "\"strands_per_s\":%.0f,\"paper_strands_per_s\":5000,\"ratio_to_paper\":%.0f,"
           "\"bytes_written\":%.0f,\"bytes_per_strand\":%.0f,\"spline_evals_per_strand\":%u,"
           "\"resample_macs_per_strand\":%u,\"store_bound_strands_per_s\":%.0f,\"fraction_of_store_bound\":%.3f}\n",
           style, v.strand_count, st.segments, st.leaves, threads, runs, 1e3 * med, 1e3 * best, 1e3 * timing_median(prep, runs),
           v.strand_count / med, v.strand_count / med / 5000.0, bytes, bytes / v.strand_count, 8u,
           v.vertices_per_strand * 4u * 3u, store_s > 0 ? v.strand_count / store_s : 0.0,
           store_s > 0 ? store_s / med : 0.0);
}

static void bench_one_leaf(hair_ctx *ctx, int runs)
{
    hair_strand_info info;
    hair_gc g;
    double t[64];
    uint32_t n = 0;
    int i;
    must(ctx, hair_strand_get_info(ctx, 0, &info), "strand info");
    must(ctx, hair_cluster_get_gc(ctx, info.owner, &g), "get_gc");
    for (i = 0; i < runs; i++) {
        double t0;
        hair_cluster_info ci;
        g.points[g.control_points - 1][0] += (i & 1) ? 0.5f : -0.5f;
        t0 = timing_now();
        must(ctx, hair_cluster_set_gc(ctx, info.owner, &g), "set_gc");
        must(ctx, hair_update(ctx), "update");
        t[i] = timing_now() - t0;
        hair_cluster_get_info(ctx, info.owner, &ci);
        n = ci.strand_count;
    }
    printf("{\"bench\":\"update_one_leaf\",\"strands_regenerated\":%u,\"runs\":%d,\"median_us\":%.2f,\"min_us\":%.2f}\n", n, runs,
           1e6 * timing_median(t, runs), 1e6 * timing_min(t, runs));
}

static void bench_owners(hair_ctx *ctx, int runs)
{
    hair_strand_desc sd;
    hair_model_stats st;
    double t[64];
    int i;
    hair_strands_get_desc(ctx, &sd);
    for (i = 0; i < runs; i++) {
        double t0;
        /* tip variation changes eta only, but the call reassigns owners and
         * regenerates, which is what a subdivision costs */
        sd.tip_variation = (i & 1) ? 0.2f : 0.21f;
        t0 = timing_now();
        must(ctx, hair_strands_configure(ctx, &sd), "configure");
        must(ctx, hair_update(ctx), "update");
        t[i] = timing_now() - t0;
    }
    hair_model_get_stats(ctx, &st);
    printf("{\"bench\":\"assign_owners_and_update\",\"strands\":%u,\"clusters\":%u,\"runs\":%d,\"median_ms\":%.3f,\"min_ms\":%.3f}\n",
           st.strands, st.clusters, runs, 1e3 * timing_median(t, runs), 1e3 * timing_min(t, runs));
}

/* The example in every style of the gallery: building it (the style's
 * edits included) and its first update. */
static void bench_build(hair_ctx *ctx, int runs)
{
    hair_example_desc ex;
    hair_model_stats st;
    double t[64];
    int i;
    int32_t style;
    hair_example_desc_init(&ex);
    for (style = 0; style < HAIR_STYLE_COUNT; style++) {
        ex.style = style;
        for (i = 0; i < runs; i++) {
            double t0 = timing_now();
            must(ctx, hair_example_build(ctx, &ex), "example_build");
            must(ctx, hair_update(ctx), "update");
            t[i] = timing_now() - t0;
        }
        hair_model_get_stats(ctx, &st);
        printf("{\"bench\":\"build_example\",\"style\":\"%s\",\"clusters\":%u,\"leaves\":%u,\"strands\":%u,\"runs\":%d,"
               "\"median_ms\":%.3f,\"min_ms\":%.3f}\n",
               hair_style_name(style), st.clusters, st.leaves, ex.strands, runs, 1e3 * timing_median(t, runs), 1e3 * timing_min(t, runs));
    }
    ex.style = HAIR_STYLE_DEFAULT;
    must(ctx, hair_example_build(ctx, &ex), "example_build");
    must(ctx, hair_update(ctx), "update");
}

/* Drag steps of an edit on `c`: begin, then runs x (apply + update), the
 * update on the pool's threads (the calling thread alone without one). */
static void bench_edit(hair_ctx *ctx, hair_cluster c, const char *what, pool *p, int runs)
{
    hair_edit_desc ed;
    hair_undo_state us;
    hair_model_stats st;
    double t[64], t_apply[64], begin_t[64], t0;
    uint32_t followers = 0;
    int i;
    hair_edit_desc_init(&ed);
    ed.control_point = 4;
    ed.falloff = 3;
    for (i = 0; i < runs; i++) {
        /* a fresh binding each time: an edit right after another edit of
         * the same cluster reuses the binding and costs nothing here */
        hair_undo_clear(ctx);
        t0 = timing_now();
        must(ctx, hair_edit_begin(ctx, c, &ed), "edit_begin");
        begin_t[i] = timing_now() - t0;
        must(ctx, hair_edit_cancel(ctx), "edit_cancel");
    }
    must(ctx, hair_edit_begin(ctx, c, &ed), "edit_begin");
    for (i = 0; i < runs; i++) {
        t0 = timing_now();
        must(ctx, hair_edit_move(ctx, 0.1f * (float)(i % 7), -0.05f * (float)(i % 5), 0.02f * (float)i), "edit_move");
        t_apply[i] = timing_now() - t0;
        update_on(ctx, p, NULL);
        t[i] = timing_now() - t0;
    }
    hair_model_get_stats(ctx, &st);
    must(ctx, hair_edit_end(ctx), "edit_end");
    hair_undo_get_state(ctx, &us);
    {
        /* count the clusters that moved: the followers */
        hair_cluster_info info;
        hair_cluster k;
        uint32_t stack[4096], top = 0;
        for (k = hair_cluster_first_child(ctx, c); k.id; k = hair_cluster_next_sibling(ctx, k)) stack[top++] = k.id;
        for (k = hair_cluster_first_root(ctx); k.id; k = hair_cluster_next_sibling(ctx, k))
            if (hair_cluster_temporary_binder(ctx, k).id == c.id) stack[top++] = k.id;
        while (top) {
            hair_cluster s;
            s.id = stack[--top];
            followers++;
            hair_cluster_get_info(ctx, s, &info);
            for (k = info.first_child; k.id; k = hair_cluster_next_sibling(ctx, k)) stack[top++] = k.id;
        }
    }
    printf("{\"bench\":\"edit_step\",\"edit\":\"%s\",\"followers\":%u,\"update_threads\":%d,\"runs\":%d,\"median_ms\":%.3f,"
           "\"min_ms\":%.3f,\"apply_median_ms\":%.3f,\"begin_median_ms\":%.3f,\"target_ms\":2,\"undo_record_bytes\":%u}\n",
           what, followers, p ? p->threads : 1, runs, 1e3 * timing_median(t, runs), 1e3 * timing_min(t, runs), 1e3 * timing_median(t_apply, runs),
           1e3 * timing_median(begin_t, runs), us.bytes_used);
    must(ctx, hair_undo(ctx), "undo");
    must(ctx, hair_update(ctx), "update");
}

static void bench_edits(hair_ctx *ctx, int runs)
{
    hair_cluster binder = hair_cluster_first_root(ctx), roots[512], k;
    uint32_t n = 0;
    pool p;
    int threads;
    for (k = hair_cluster_next_sibling(ctx, binder); k.id && n < 512; k = hair_cluster_next_sibling(ctx, k)) roots[n++] = k;
    for (threads = 1; threads <= 2; threads++) {
        pool *pp = threads > 1 ? &p : NULL;
        if (pp) pool_start(pp, ctx, threads);
        bench_edit(ctx, binder, "root_with_descendants", pp, runs);
        must(ctx, hair_cluster_bind_temporary(ctx, binder, roots, n), "bind_temporary");
        bench_edit(ctx, binder, "all_roots_through_binder", pp, runs);
        must(ctx, hair_cluster_release_temporary(ctx, binder), "release_temporary");
        if (pp) pool_stop(pp);
    }
}

/* ---- rendering passes (§6) on the Table 1 load ------------------------------ */

/* One pass of the preview (HAIR_PREVIEW_*), timed; exits on failure. */
static double preview_pass(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, hair_preview_desc *pd, uint32_t pass, void *scratch,
                           size_t bytes, uint32_t *count)
{
    double t0 = timing_now();
    pd->passes = pass;
    if (hair_preview_render(r, cam, ctx, pd, scratch, bytes, count) != HAIR_OK) {
        fprintf(stderr, "hair-bench: preview pass %u: %s\n", pass, hair_raster_message(r));
        exit(1);
    }
    return timing_now() - t0;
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
    pool tp;
    tiles_job tj;
    float *rgb, *old, *mt, *ref, *depth, dir[3];
    uint32_t *order, count = 0, tiles = 0, i;
    void *sort;
    double t_old[64], t_one[64], t_bin[64], t_mt[64], c_old[64], c_one[64], rms, old_rms;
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
    must(ctx, hair_shade(ctx, &sd, rgb, 3 * v.strand_count * v.vertices_per_strand), "shade");
    for (k = 0; k < 3; k++) dir[k] = cam->target[k] - cam->eye[k];
    must(ctx, hair_order_segments(ctx, cam->eye, dir, pd->order_bins, pd->lod, order, v.strand_count * v.vertices_per_strand, &count, sort,
                                  hair_order_scratch_size(pd->order_bins)), "order");
    pd->shadow = NULL; /* the draw pass alone: the scratch's colours without shadows */
    preview_pass(r, cam, ctx, pd, HAIR_PREVIEW_SHADE | HAIR_PREVIEW_ORDER, scratch, scratch_bytes, NULL);
    for (i = 0; i < px; i++) depth[i] = 3.4e38f;
    pool_start(&tp, NULL, threads);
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
        pool_run(&tp, tiles_share, &tj);
        t_mt[k] = timing_now() - t0;
        identical &= !memcmp(ref, hair_raster_pixels(r), sizeof(float) * 4 * px);
    }
    pool_stop(&tp);
    memcpy(mt, hair_raster_pixels(r), sizeof(float) * 4 * px);
    for (i = 0; i < px; i++) memcpy(ref + 4 * i, pd->background, sizeof(float) * 4);
    reference_supersampled(ref, depth, 512, 512, cam, &v, rgb, order, count, pd->lod);
    rms = reference_rms(mt, ref, 512, 512);
    old_rms = reference_rms(old, ref, 512, 512);
    printf("{\"bench\":\"preview_draw\",\"width\":512,\"height\":512,\"segments\":%u,\"alpha\":%.2f,\"runs\":%d,\"median_ms\":%.3f,\"min_ms\":%.3f,"
           "\"bin_median_ms\":%.3f,\"old_wu_median_ms\":%.3f,\"speedup_vs_old\":%.2f,\"cpu_median_ms\":%.3f,\"old_wu_cpu_median_ms\":%.3f,"
           "\"target_ms\":20}\n",
           count, (double)pd->lod->alpha, runs, 1e3 * timing_median(t_one, runs), 1e3 * timing_min(t_one, runs), 1e3 * timing_median(t_bin, runs),
           1e3 * timing_median(t_old, runs), timing_median(t_old, runs) / timing_median(t_one, runs), 1e3 * timing_median(c_one, runs),
           1e3 * timing_median(c_old, runs));
    printf("{\"bench\":\"preview_draw_threads\",\"threads\":%d,\"tiles\":%u,\"runs\":%d,\"median_ms\":%.3f,\"min_ms\":%.3f,\"one_thread_median_ms\":%.3f,"
           "\"speedup\":%.2f,\"bit_identical\":%s}\n",
           threads, tiles, runs, 1e3 * timing_median(t_mt, runs), 1e3 * timing_min(t_mt, runs), 1e3 * timing_median(t_one, runs),
           timing_median(t_one, runs) / timing_median(t_mt, runs), identical ? "true" : "false");
    printf("{\"bench\":\"preview_rms\",\"width\":512,\"height\":512,\"reference\":\"4x4 supersampled\",\"rms\":%.5f,\"old_wu_rms\":%.5f}\n", rms,
           old_rms);
    free(rgb); free(order); free(old); free(mt); free(ref); free(depth); free(sort);
}

static void bench_render(hair_ctx *ctx, int runs)
{
    hair_strands_view v;
    hair_shadow_desc shd;
    hair_lod lod;
    hair_preview_desc pd;
    hair_camera cam;
    hair_raster *r;
    const float bg[4] = {0, 0, 0, 0};
    double ts[64], to[64], tb[64], tt[64];
    void *shadow_mem, *scratch, *raster_mem;
    uint32_t count = 0;
    size_t nv, scratch_bytes;
    const int cores = online_cpus();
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
    must(ctx, hair_shadow_init(&shd, shadow_mem, hair_shadow_size(&shd), &pd.shadow), "shadow_init");
    must(ctx, hair_raster_init(512, 512, raster_mem, hair_raster_size(512, 512), &r), "raster_init");
    /* each pass of the preview timed on its own, on one scratch (the later
     * passes read what the earlier ones left there); the shadow maps' build
     * timed apart from the per-vertex lookup by building them first: the
     * preview's own build then finds them cached */
    for (i = 0; i < runs; i++) {
        double t0;
        hair_strands_invalidate(ctx); /* new geometry: the shadow cache must rebuild */
        must(ctx, hair_update(ctx), "update");
        t0 = timing_now();
        must(ctx, hair_shadow_build(pd.shadow, ctx, pd.light_dir, pd.lod), "shadow_build");
        tb[i] = timing_now() - t0;
        tt[i] = preview_pass(r, &cam, ctx, &pd, HAIR_PREVIEW_SHADOWS, scratch, scratch_bytes, NULL);
        ts[i] = preview_pass(r, &cam, ctx, &pd, HAIR_PREVIEW_SHADE, scratch, scratch_bytes, NULL);
        to[i] = preview_pass(r, &cam, ctx, &pd, HAIR_PREVIEW_ORDER, scratch, scratch_bytes, &count);
    }
    printf("{\"bench\":\"shade\",\"vertices\":%zu,\"runs\":%d,\"median_ms\":%.3f,\"min_ms\":%.3f,\"target_ms\":4,\"paper_ms\":1200,\"ratio_to_paper\":%.0f}\n",
           nv, runs, 1e3 * timing_median(ts, runs), 1e3 * timing_min(ts, runs), 1.2 / timing_median(ts, runs));
    printf("{\"bench\":\"visibility_order\",\"segments\":%u,\"bins\":1024,\"runs\":%d,\"median_ms\":%.3f,\"min_ms\":%.3f,\"target_ms\":3,\"paper_ms\":430,\"ratio_to_paper\":%.0f}\n",
           count, runs, 1e3 * timing_median(to, runs), 1e3 * timing_min(to, runs), 0.43 / timing_median(to, runs));
    printf("{\"bench\":\"opacity_shadow_maps\",\"maps\":40,\"size\":200,\"vertices\":%zu,\"runs\":%d,\"build_median_ms\":%.3f,\"lookup_median_ms\":%.3f,"
           "\"total_median_ms\":%.3f,\"target_ms\":15,\"paper_ms\":5880,\"ratio_to_paper\":%.0f}\n",
           nv, runs, 1e3 * timing_median(tb, runs), 1e3 * timing_median(tt, runs), 1e3 * (timing_median(tb, runs) + timing_median(tt, runs)),
           5.88 / (timing_median(tb, runs) + timing_median(tt, runs)));
    bench_preview_draw(ctx, r, &cam, &pd, scratch, scratch_bytes, runs, cores > 1 ? (cores < 16 ? cores : 16) : 2);
    free(shadow_mem);
    free(scratch);
    free(raster_mem);
}

int main(int argc, char **argv)
{
    hair_example_desc ex;
    hair_strands_view v;
    void *mem;
    hair_ctx *ctx;
    int runs = 15, i;
    double store;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc) runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--quick")) runs = 5;
        else {
            fprintf(stderr, "usage: hair-bench [--runs N] [--quick]\n");
            return 2;
        }
    }
    if (runs < 5) runs = 5;
    if (runs > 64) runs = 64;
    pin_to_cpu(0);
    ctx = new_ctx(&mem);
    hair_example_desc_init(&ex);
    must(ctx, hair_example_build(ctx, &ex), "example_build");
    must(ctx, hair_update(ctx), "update");
    hair_strands_get_view(ctx, &v);
    store = memset_seconds((size_t)v.strand_count * v.vertices_per_strand * 3 * sizeof(float), runs);
    bench_update(ctx, "default", 1, runs, store);
    bench_update(ctx, "default", 2, runs, store);
    /* the curly style: every strand wound by two curls (curl.c) */
    ex.style = HAIR_STYLE_CURLY;
    must(ctx, hair_example_build(ctx, &ex), "example_build");
    bench_update(ctx, "curly", 1, runs, store);
    ex.style = HAIR_STYLE_DEFAULT;
    must(ctx, hair_example_build(ctx, &ex), "example_build");
    must(ctx, hair_update(ctx), "update");
    bench_one_leaf(ctx, runs);
    bench_owners(ctx, runs);
    bench_edits(ctx, runs);
    bench_render(ctx, runs);
    bench_build(ctx, runs < 9 ? runs : 9);
    free(mem);
    return 0;
}
