/*
 * Brush strokes and frizz on the Table 1 model (10,000 strands x 40
 * segments, 30 roots x 6 x 6 leaves). One JSON object per line.
 *
 *   hair-bench-brush [--samples N] [--runs N] [--quick]
 *
 * brush_step      one stroke sample of each tool at depth 0 and at the
 *                 leaves, with the strand update it causes on 2 threads
 *                 (and on 1): the brush moving 0.5 cm a sample along an arc
 *                 around the head through the hanging hair; beside it, in
 *                 the same run, the full update of every strand on the same
 *                 threads (the most a sample's update can cost)
 * frizz_update    the full update with no frizz and with frizz on every
 *                 root cluster (every strand frizzed), run in turn
 */
#include "bench_update.h"
#include "bench_util.h"
#include "../common/timing.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SAMPLES 256
#define MAX_RUNS 64

/* The brush's path: points at half the length of the root clusters'
 * skeletons, by their angle around the head (y), joined by steps of 0.5 cm. */
static int make_path(hair_ctx *ctx, float (*path)[3], int n)
{
    float pts[512][3], ang[512];
    int count = 0, i, j, out = 0;
    hair_cluster c;
    for (c = hair_cluster_first_root(ctx); c.id && count < 512; c = hair_cluster_next_sibling(ctx, c)) {
        hair_cluster_eval(ctx, c, 0, 0, 0.5f, pts[count]);
        ang[count] = atan2f(pts[count][0], pts[count][2]);
        if (pts[count][1] < 0) count++; /* the hanging ones, around the sides and back */
    }
    /* sorted by angle */
    for (i = 1; i < count; i++)
        for (j = i; j > 0 && ang[j] < ang[j - 1]; j--) {
            float t = ang[j], p[3];
            ang[j] = ang[j - 1];
            ang[j - 1] = t;
            memcpy(p, pts[j], sizeof p);
            memcpy(pts[j], pts[j - 1], sizeof p);
            memcpy(pts[j - 1], p, sizeof p);
        }
    for (i = 0; i + 1 < count && out < n; i++) {
        float d[3], len;
        int k, steps;
        for (k = 0; k < 3; k++) d[k] = pts[i + 1][k] - pts[i][k];
        len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        steps = (int)(len / 0.5f) + 1;
        for (j = 0; j < steps && out < n; j++, out++)
            for (k = 0; k < 3; k++) path[out][k] = pts[i][k] + d[k] * (float)j / (float)steps;
    }
    return out;
}

/* One stroke of n samples along the path, the update after each, timed
 * sample by sample; cancelled at the end, so every stroke starts from the
 * same model. Returns the median sample, in t[0] the median step alone and
 * in t[1] the median update. */
typedef struct stroke_figures {
    double sample_ms, step_ms, update_ms, worst_ms;
    double clusters, strands; /* per sample: clusters changed, strands regenerated */
    uint32_t brushed, followers;
} stroke_figures;

static void stroke(hair_ctx *ctx, bench_pool *p, int32_t tool, uint32_t depth, int symmetry, const float (*path)[3], int n, stroke_figures *f)
{
    double sample[MAX_SAMPLES], step[MAX_SAMPLES], update[MAX_SAMPLES];
    hair_brush_desc d;
    hair_brush_state st;
    uint64_t clusters = 0, strands = 0;
    int i, k;
    hair_brush_desc_init(&d);
    d.tool = tool;
    d.depth = depth;
    d.strength = 0.6f;
    d.frizz.amplitude = 0.5f;
    d.symmetry = symmetry;
    bench_must(ctx, hair_brush_begin(ctx, &d), "brush_begin");
    for (i = 0; i < n; i++) {
        hair_brush_sample s;
        uint32_t pending = 0;
        double t0, t1;
        hair_brush_sample_init(&s);
        for (k = 0; k < 3; k++) {
            s.point[k] = path[i][k];
            s.drag[k] = i ? path[i][k] - path[i - 1][k] : 0.5f * (k == 0);
        }
        s.radius = 3;
        t0 = timing_now();
        bench_must(ctx, hair_brush_step(ctx, &s), "brush_step");
        t1 = timing_now();
        bench_update_on(ctx, p, &pending);
        sample[i] = timing_now() - t0;
        step[i] = t1 - t0;
        update[i] = sample[i] - step[i];
        hair_brush_get_state(ctx, &st);
        clusters += st.clusters;
        strands += pending;
    }
    hair_brush_get_state(ctx, &st);
    f->brushed = st.stroke_clusters;
    f->followers = st.followers;
    f->clusters = (double)clusters / n;
    f->strands = (double)strands / n;
    f->worst_ms = 0;
    for (i = 0; i < n; i++)
        if (1e3 * sample[i] > f->worst_ms) f->worst_ms = 1e3 * sample[i];
    f->sample_ms = 1e3 * timing_median(sample, n);
    f->step_ms = 1e3 * timing_median(step, n);
    f->update_ms = 1e3 * timing_median(update, n);
    bench_must(ctx, hair_brush_cancel(ctx), "brush_cancel");
    bench_update_on(ctx, p, NULL);
}

/* The full update of every strand on p's threads, seconds. */
static double full_update(hair_ctx *ctx, bench_pool *p)
{
    double t0;
    hair_strands_invalidate(ctx);
    t0 = timing_now();
    bench_update_on(ctx, p, NULL);
    return timing_now() - t0;
}

static void bench_strokes(hair_ctx *ctx, int threads, const float (*path)[3], int n, int runs)
{
    static const uint32_t depths[2] = {0, HAIR_BRUSH_LEAVES};
    bench_pool *p = bench_pool_start(threads);
    int32_t tool;
    int dk, r;
    for (tool = 1; tool < HAIR_BRUSH_TOOL_COUNT; tool++)
        for (dk = 0; dk < 2; dk++) {
            double sample[MAX_RUNS], step[MAX_RUNS], update[MAX_RUNS], worst[MAX_RUNS], ref[MAX_RUNS];
            stroke_figures f;
            for (r = 0; r < runs; r++) {
                /* the reference first, in the same run, on the same threads */
                ref[r] = 1e3 * full_update(ctx, p);
                stroke(ctx, p, tool, depths[dk], 0, path, n, &f);
                sample[r] = f.sample_ms;
                step[r] = f.step_ms;
                update[r] = f.update_ms;
                worst[r] = f.worst_ms;
            }
            printf("{\"bench\":\"brush_step\",\"tool\":\"%s\",\"depth\":\"%s\",\"update_threads\":%d,\"samples\":%d,\"runs\":%d,"
                   "\"median_ms\":%.3f,\"min_ms\":%.3f,\"step_median_ms\":%.3f,\"update_median_ms\":%.3f,\"worst_sample_ms\":%.3f,"
                   "\"clusters_per_sample\":%.1f,\"strands_per_sample\":%.0f,\"brushed\":%u,\"followers\":%u,"
                   "\"reference_full_update_ms\":%.3f,\"target_ms\":2}\n",
                   hair_brush_tool_name(tool), dk ? "leaves" : "0", threads, n, runs, timing_median(sample, runs), timing_min(sample, runs),
                   timing_median(step, runs), timing_median(update, runs), timing_median(worst, runs), f.clusters, f.strands, f.brushed,
                   f.followers, timing_median(ref, runs));
            fflush(stdout);
        }
    bench_pool_stop(p);
}

/* The comb's sample with symmetry beside the same stroke without, in the
 * same run: the mirror looked up for each cluster the stroke first brushes
 * (the example model's roots lie on a jittered grid, so most have none and
 * are brushed alone and listed). */
static void bench_symmetry(hair_ctx *ctx, const float (*path)[3], int n, int runs)
{
    static const uint32_t depths[2] = {0, HAIR_BRUSH_LEAVES};
    bench_pool *pl = bench_pool_start(2);
    int dk, r;
    for (dk = 0; dk < 2; dk++) {
        double plain[MAX_RUNS], mirrored[MAX_RUNS];
        stroke_figures f;
        uint32_t listed = 0;
        for (r = 0; r < runs; r++) {
            stroke(ctx, pl, HAIR_BRUSH_COMB, depths[dk], 0, path, n, &f);
            plain[r] = f.sample_ms;
            stroke(ctx, pl, HAIR_BRUSH_COMB, depths[dk], 1, path, n, &f);
            mirrored[r] = f.sample_ms;
            listed = hair_brush_unmirrored(ctx, NULL, 0);
        }
        printf("{\"bench\":\"brush_step_symmetry\",\"tool\":\"comb\",\"depth\":\"%s\",\"update_threads\":2,\"samples\":%d,\"runs\":%d,"
               "\"plain_median_ms\":%.3f,\"symmetry_median_ms\":%.3f,\"ratio\":%.3f,\"brushed\":%u,\"unmirrored\":%u,\"target_ms\":2}\n",
               dk ? "leaves" : "0", n, runs, timing_median(plain, runs), timing_median(mirrored, runs),
               timing_median(mirrored, runs) / timing_median(plain, runs), f.brushed, listed);
        fflush(stdout);
    }
    bench_pool_stop(pl);
}

/* The update with no frizz and with frizz on every root (every strand
 * frizzed), in turn, on 1 and 2 threads. */
static void bench_frizz(hair_ctx *ctx, int runs)
{
    int threads, r;
    for (threads = 1; threads <= 2; threads++) {
        bench_pool *p = bench_pool_start(threads);
        double plain[MAX_RUNS], frizzed[MAX_RUNS];
        hair_frizz f;
        hair_cluster c;
        hair_frizz_init(&f);
        f.amplitude = 0.5f;
        for (r = 0; r < runs; r++) {
            for (c = hair_cluster_first_root(ctx); c.id; c = hair_cluster_next_sibling(ctx, c)) bench_must(ctx, hair_cluster_set_frizz(ctx, c, NULL), "frizz");
            full_update(ctx, p);
            plain[r] = 1e3 * full_update(ctx, p);
            for (c = hair_cluster_first_root(ctx); c.id; c = hair_cluster_next_sibling(ctx, c)) bench_must(ctx, hair_cluster_set_frizz(ctx, c, &f), "frizz");
            full_update(ctx, p);
            frizzed[r] = 1e3 * full_update(ctx, p);
        }
        for (c = hair_cluster_first_root(ctx); c.id; c = hair_cluster_next_sibling(ctx, c)) bench_must(ctx, hair_cluster_set_frizz(ctx, c, NULL), "frizz");
        hair_undo_clear(ctx);
        full_update(ctx, p);
        printf("{\"bench\":\"frizz_update\",\"threads\":%d,\"runs\":%d,\"no_frizz_median_ms\":%.3f,\"all_frizzed_median_ms\":%.3f,"
               "\"no_frizz_min_ms\":%.3f,\"all_frizzed_min_ms\":%.3f,\"ratio\":%.3f}\n",
               threads, runs, timing_median(plain, runs), timing_median(frizzed, runs), timing_min(plain, runs), timing_min(frizzed, runs),
               timing_median(frizzed, runs) / timing_median(plain, runs));
        fflush(stdout);
        bench_pool_stop(p);
    }
}

int main(int argc, char **argv)
{
    static float path[MAX_SAMPLES][3];
    bench_load load;
    void *mem;
    hair_ctx *ctx;
    int samples = 60, runs = 5, i, n;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--samples") && i + 1 < argc) samples = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--runs") && i + 1 < argc) runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--quick")) samples = 20, runs = 3;
        else {
            fprintf(stderr, "usage: hair-bench-brush [--samples N] [--runs N] [--quick]\n");
            return 2;
        }
    }
    if (samples < 4) samples = 4;
    if (samples > MAX_SAMPLES) samples = MAX_SAMPLES;
    if (runs < 1) runs = 1;
    if (runs > MAX_RUNS) runs = MAX_RUNS;
    bench_pin(0);
    load.strands = 10000;
    load.segments = 40;
    load.style = HAIR_STYLE_DEFAULT;
    if (!(ctx = bench_model(&load, &mem))) return 1;
    n = make_path(ctx, path, samples);
    if (n < 4) {
        fprintf(stderr, "hair-bench-brush: no path through the hair\n");
        return 1;
    }
    bench_strokes(ctx, 2, (const float(*)[3])path, n, runs);
    bench_strokes(ctx, 1, (const float(*)[3])path, n, runs);
    bench_symmetry(ctx, (const float(*)[3])path, n, runs);
    bench_frizz(ctx, runs < 5 ? 5 : runs);
    free(mem);
    return 0;
}
