/*
 * The update benchmark: every strand of the example model regenerated
 * (hair_strands_invalidate, then prepare, hair_update_range on the pool's
 * threads, finish: the GC tables are made again too), beside, in the same
 * runs and in turn,
 *  - the scalar reference update (reference_update.c) on the same threads,
 *    which makes the same strands the straightforward way;
 *  - the store bound: memset of the same bytes on the same threads, into a
 *    buffer in cache and into one flushed out of every cache first.
 * Each is timed "cold" (its output flushed from the caches first, as after
 * other work) and "warm" (right after the same call wrote it). The ratios
 * of medians compare like with like: cold with cold, warm with warm.
 */
#include "bench_update.h"
#include "bench_util.h"
#include "../common/timing.h"
#include "reference_update.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_RUNS 64

hair_ctx *bench_model(const bench_load *load, void **mem)
{
    hair_ctx_desc d;
    hair_example_desc ex;
    hair_ctx *ctx;
    hair_result r;
    size_t bytes;
    hair_ctx_desc_init(&d);
    d.max_strands = load->strands;
    d.max_segments = load->segments;
    bytes = hair_ctx_size(&d);
    *mem = malloc(bytes);
    if (!*mem || hair_ctx_init(&d, *mem, bytes, &ctx) != HAIR_OK) {
        fprintf(stderr, "hair-bench: cannot make a context of %zu bytes\n", bytes);
        free(*mem);
        return NULL;
    }
    hair_example_desc_init(&ex);
    ex.strands = load->strands;
    ex.segments = load->segments;
    ex.style = load->style;
    if ((r = hair_example_build(ctx, &ex)) != HAIR_OK || (r = hair_update(ctx)) != HAIR_OK) {
        fprintf(stderr, "hair-bench: example model: %s: %s\n", hair_result_str(r), hair_ctx_message(ctx));
        free(*mem);
        return NULL;
    }
    return ctx;
}

/* ---- the three things timed ---- */

typedef struct range_job {
    hair_ctx *ctx;
    uint32_t count;
    hair_result result;
} range_job;

static void range_share(void *user, int index, int threads)
{
    range_job *j = (range_job *)user;
    uint32_t first, end;
    bench_share(j->count, index, threads, &first, &end);
    if (hair_update_range(j->ctx, first, end - first) != HAIR_OK) j->result = HAIR_E_STATE;
}

void bench_must(hair_ctx *ctx, hair_result r, const char *what)
{
    if (r != HAIR_OK) {
        fprintf(stderr, "hair-bench: %s: %s: %s\n", what, hair_result_str(r), hair_ctx_message(ctx));
        exit(1);
    }
}

hair_result bench_update_on(hair_ctx *ctx, bench_pool *p, uint32_t *pending)
{
    range_job j;
    hair_result r;
    j.ctx = ctx;
    j.result = HAIR_OK;
    if ((r = hair_update_prepare(ctx, &j.count)) != HAIR_OK) {
        fprintf(stderr, "hair-bench: hair_update_prepare: %s\n", hair_ctx_message(ctx));
        return r;
    }
    if (pending) *pending = hair_update_pending(ctx);
    bench_pool_run(p, range_share, &j);
    if (j.result != HAIR_OK) fprintf(stderr, "hair-bench: hair_update_range failed\n");
    if ((r = hair_update_finish(ctx)) != HAIR_OK) fprintf(stderr, "hair-bench: hair_update_finish: %s\n", hair_ctx_message(ctx));
    return j.result != HAIR_OK ? j.result : r;
}

typedef struct update_job {
    hair_ctx *ctx;
    const ref_model *ref;
    float *ref_out;
} update_job;

static void reference_share(void *user, int index, int threads)
{
    update_job *u = (update_job *)user;
    uint32_t first, end;
    bench_share(u->ref->strand_count, index, threads, &first, &end);
    ref_update(u->ref, first, end - first, u->ref_out);
}

/* One full update of every strand; seconds. */
static double library_seconds(update_job *u, bench_pool *p)
{
    double t0;
    hair_strands_invalidate(u->ctx);
    t0 = timing_now();
    bench_update_on(u->ctx, p, NULL);
    return timing_now() - t0;
}

static double reference_seconds(update_job *u, bench_pool *p)
{
    const double t0 = timing_now();
    bench_pool_run(p, reference_share, u);
    return timing_now() - t0;
}

/* The 1-minute load average (-1 where unknown): the machine is shared. */
static double load_average(void)
{
    FILE *f = fopen("/proc/loadavg", "r");
    double l = -1;
    if (f) {
        if (fscanf(f, "%lf", &l) != 1) l = -1;
        fclose(f);
    }
    return l;
}

/* Largest distance between the reference's vertices and the library's. */
static double reference_distance(const float *a, const float *b, size_t floats)
{
    double worst = 0;
    size_t i;
    for (i = 0; i + 2 < floats; i += 3) {
        const double dx = a[i] - b[i], dy = a[i + 1] - b[i + 1], dz = a[i + 2] - b[i + 2];
        const double d = sqrt(dx * dx + dy * dy + dz * dz);
        if (d > worst) worst = d;
    }
    return worst;
}

typedef struct update_figures {
    double lib, lib_min, lib_warm, ref, ref_warm, store_out, store_in, ref_distance, load;
} update_figures;

/* Runs the four in turn, `runs` times, on `threads` threads. */
static int measure(hair_ctx *ctx, const ref_model *ref, int threads, int runs, update_figures *f)
{
    double lib[MAX_RUNS], lib_warm[MAX_RUNS], rc[MAX_RUNS], rw[MAX_RUNS], so[MAX_RUNS], si[MAX_RUNS];
    hair_strands_view v;
    update_job u;
    bench_pool *p = bench_pool_start(threads);
    unsigned char *store;
    size_t bytes;
    int i;
    hair_strands_get_view(ctx, &v);
    bytes = (size_t)v.strand_count * v.vertices_per_strand * 3 * sizeof(float);
    u.ctx = ctx;
    u.ref = ref;
    u.ref_out = malloc(bytes ? bytes : 1);
    store = malloc(bytes ? bytes : 1);
    if (!u.ref_out || !store) {
        fprintf(stderr, "hair-bench: out of memory for %zu bytes\n", bytes);
        free(u.ref_out);
        free(store);
        bench_pool_stop(p);
        return 1;
    }
    memset(store, 0, bytes);
    f->load = load_average();
    library_seconds(&u, p);
    reference_seconds(&u, p);
    hair_strands_get_view(ctx, &v);
    f->ref_distance = reference_distance(u.ref_out, v.positions, bytes / sizeof(float));
    for (i = 0; i < runs; i++) {
        bench_flush(v.positions, bytes);
        lib[i] = library_seconds(&u, p);
        lib_warm[i] = library_seconds(&u, p);
        bench_flush(u.ref_out, bytes);
        rc[i] = reference_seconds(&u, p);
        rw[i] = reference_seconds(&u, p);
        so[i] = bench_store_seconds(p, store, bytes, 0);
        si[i] = bench_store_seconds(p, store, bytes, 1);
    }
    f->lib_min = timing_min(lib, runs);
    f->lib = timing_median(lib, runs);
    f->lib_warm = timing_median(lib_warm, runs);
    f->ref = timing_median(rc, runs);
    f->ref_warm = timing_median(rw, runs);
    f->store_out = timing_median(so, runs);
    f->store_in = timing_median(si, runs);
    free(u.ref_out);
    free(store);
    bench_pool_stop(p);
    return 0;
}

static void print_update(const char *bench, const char *sweep, hair_ctx *ctx, const bench_load *load, int threads, int runs,
                         const update_figures *f)
{
    hair_strands_view v;
    hair_model_stats st;
    bench_record r;
    double n, bytes;
    hair_strands_get_view(ctx, &v);
    hair_model_get_stats(ctx, &st);
    n = v.strand_count;
    bytes = n * v.vertices_per_strand * 3 * sizeof(float);
    bench_record_start(&r, bench);
    if (sweep) bench_str(&r, "sweep", sweep);
    bench_int(&r, "strands", v.strand_count);
    bench_int(&r, "segments", st.segments);
    bench_int(&r, "leaves", st.leaves);
    bench_str(&r, "style", hair_style_name(load->style));
    bench_int(&r, "threads", threads);
    bench_int(&r, "runs", runs);
    bench_num(&r, "ratio_to_reference", f->ref / f->lib, 2);
    bench_num(&r, "ratio_to_reference_warm", f->ref_warm / f->lib_warm, 2);
    bench_num(&r, "fraction_of_store_bound_out_of_cache", f->store_out / f->lib, 3);
    bench_num(&r, "fraction_of_store_bound_in_cache", f->store_in / f->lib_warm, 3);
    bench_num(&r, "median_ms", 1e3 * f->lib, 3);
    bench_num(&r, "min_ms", 1e3 * f->lib_min, 3);
    bench_num(&r, "warm_median_ms", 1e3 * f->lib_warm, 3);
    bench_num(&r, "strands_per_s", n / f->lib, 0);
    bench_num(&r, "warm_strands_per_s", n / f->lib_warm, 0);
    bench_num(&r, "reference_ms", 1e3 * f->ref, 3);
    bench_num(&r, "reference_warm_ms", 1e3 * f->ref_warm, 3);
    bench_num(&r, "reference_strands_per_s", n / f->ref, 0);
    bench_num(&r, "reference_max_cm", f->ref_distance, 5);
    bench_num(&r, "store_out_of_cache_ms", 1e3 * f->store_out, 3);
    bench_num(&r, "store_in_cache_ms", 1e3 * f->store_in, 3);
    bench_num(&r, "store_out_of_cache_gb_per_s", bytes / f->store_out * 1e-9, 2);
    bench_num(&r, "paper_strands_per_s", 5000, 0);
    bench_num(&r, "ratio_to_paper", n / f->lib / 5000.0, 0);
    bench_num(&r, "bytes_written", bytes, 0);
    bench_num(&r, "bytes_per_strand", n ? bytes / n : 0, 0);
    {
        /* the work: r R(theta) of K contours (5 flops each), eq. 4 at K-1
         * control points from the table (3 lerps of 3 coordinates and the
         * combination: 27 + 15 flops each), 3 x (4 mul + 3 add) a vertex */
        hair_ctx_desc d;
        hair_ctx_get_desc(ctx, &d);
        bench_int(&r, "flops_per_strand", (long long)(5 * d.control_points + 42 * (d.control_points - 1) + 21 * st.segments));
    }
    bench_num(&r, "load_average", f->load, 2);
    bench_print(&r);
}

static int update_at(const char *sweep, const bench_load *load, int threads, int runs)
{
    void *mem;
    hair_ctx *ctx = bench_model(load, &mem);
    ref_model ref;
    update_figures f;
    int rc = 1;
    if (!ctx) return 1;
    if (ref_model_load(&ref, ctx) == 0) {
        rc = measure(ctx, &ref, threads, runs, &f);
        if (!rc) print_update("update", sweep, ctx, load, threads, runs, &f);
        ref_model_free(&ref);
    } else {
        fprintf(stderr, "hair-bench: out of memory for the reference model\n");
    }
    free(mem);
    return rc;
}

int bench_update_case(const bench_load *load, int threads, int runs)
{
    int rc = update_at(NULL, load, 1, runs);
    if (!rc && threads > 1) rc = update_at(NULL, load, threads, runs);
    return rc;
}

int bench_update_sweep(const bench_load *load, int threads, int runs)
{
    static const uint32_t strands[] = {1000, 2000, 5000, 10000, 20000, 50000, 100000, 200000};
    static const uint32_t segments[] = {8, 16, 24, 32, 40, 64, 96, 128};
    size_t i;
    int t, rc = 0;
    for (t = 1; t <= threads; t++)
        for (i = 0; i < sizeof strands / sizeof strands[0]; i++) {
            bench_load l = *load;
            l.strands = strands[i];
            l.segments = 40;
            rc |= update_at("strands", &l, t, runs);
        }
    for (t = 1; t <= threads; t++)
        for (i = 0; i < sizeof segments / sizeof segments[0]; i++) {
            bench_load l = *load;
            l.strands = 10000;
            l.segments = segments[i];
            rc |= update_at("segments", &l, t, runs);
        }
    return rc;
}
