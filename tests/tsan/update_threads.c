/*
 * hair_update_range on several threads at once, under ThreadSanitizer
 * (`make test` builds this with -fsanitize=thread). Drag steps through a
 * binder leave every follower's frames to the ranges (strand.c), so this
 * is where a data race would be: each step's update runs on 4 threads
 * with uneven ranges, and the strands must equal those of the same steps
 * updated on one thread, byte for byte. Exits 0 when they do (TSan makes
 * any race a failure of its own).
 */
#include <hair/hair.h>

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define THREADS 4

typedef struct range_job {
    hair_ctx *ctx;
    uint32_t first, count;
    hair_result result;
} range_job;

static void *run_range(void *arg)
{
    range_job *j = (range_job *)arg;
    j->result = hair_update_range(j->ctx, j->first, j->count);
    return NULL;
}

static int update_threaded(hair_ctx *ctx)
{
    /* uneven cuts, so that leaves are split between ranges */
    static const double cut[THREADS + 1] = {0.0, 0.13, 0.5, 0.71, 1.0};
    pthread_t th[THREADS];
    range_job job[THREADS];
    uint32_t n, i;
    if (hair_update_prepare(ctx, &n) != HAIR_OK) return -1;
    for (i = 0; i < THREADS; i++) {
        uint32_t a = (uint32_t)(cut[i] * n), b = (uint32_t)(cut[i + 1] * n);
        job[i].ctx = ctx;
        job[i].first = a;
        job[i].count = b - a;
        if (pthread_create(&th[i], NULL, run_range, &job[i])) return -1;
    }
    for (i = 0; i < THREADS; i++) pthread_join(th[i], NULL);
    for (i = 0; i < THREADS; i++)
        if (job[i].result != HAIR_OK) return -1;
    return hair_update_finish(ctx) == HAIR_OK ? 0 : -1;
}

/* The example with every other root bound to the first, dragged `steps`
 * times; or (curly) the curly style's first root dragged: its curled
 * middle clusters' frames are left stale to the ranges, which the curls of
 * the leaves below read (curl.c). Returns the context (the caller frees
 * *mem). */
static hair_ctx *dragged(int threaded, int steps, int curly, void **mem)
{
    hair_ctx_desc d;
    hair_example_desc e;
    hair_edit_desc ed;
    hair_ctx *ctx;
    hair_cluster binder, roots[512], k;
    uint32_t n = 0;
    size_t bytes;
    int i;
    hair_ctx_desc_init(&d);
    bytes = hair_ctx_size(&d);
    *mem = malloc(bytes);
    if (!*mem || hair_ctx_init(&d, *mem, bytes, &ctx) != HAIR_OK) return NULL;
    hair_example_desc_init(&e);
    e.strands = 2000; /* TSan is slow; many leaves still own none */
    if (curly) e.style = HAIR_STYLE_CURLY;
    if (hair_example_build(ctx, &e) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    binder = hair_cluster_first_root(ctx);
    for (k = hair_cluster_next_sibling(ctx, binder); k.id && n < 512; k = hair_cluster_next_sibling(ctx, k)) roots[n++] = k;
    if (!curly && hair_cluster_bind_temporary(ctx, binder, roots, n) != HAIR_OK) return NULL;
    hair_edit_desc_init(&ed);
    ed.control_point = 4;
    ed.falloff = 3;
    if (hair_edit_begin(ctx, binder, &ed) != HAIR_OK) return NULL;
    for (i = 0; i < steps; i++) {
        if (hair_edit_move(ctx, 0.3f * (float)(i + 1), -0.2f * (float)i, 0.1f) != HAIR_OK) return NULL;
        if (threaded ? update_threaded(ctx) : (hair_update(ctx) == HAIR_OK ? 0 : -1)) return NULL;
    }
    return hair_edit_end(ctx) == HAIR_OK ? ctx : NULL;
}

/* The same drag on one thread and on THREADS: 1 when the strands and the
 * models are equal. */
static int same_on_threads(int curly, const char *what)
{
    void *m1, *m4;
    hair_ctx *one = dragged(0, 3, curly, &m1), *four = dragged(1, 3, curly, &m4);
    hair_strands_view a, b;
    int same;
    if (!one || !four) {
        printf("update-threads: building or dragging %s failed\n", what);
        return 0;
    }
    hair_strands_get_view(one, &a);
    hair_strands_get_view(four, &b);
    same = a.strand_count == b.strand_count && a.vertices_per_strand == b.vertices_per_strand &&
           !memcmp(a.positions, b.positions, sizeof(float) * 3 * (size_t)a.strand_count * a.vertices_per_strand) &&
           hair_model_hash(one) == hair_model_hash(four);
    printf("update-threads: %u strands after 3 %s drag steps, %d threads %s one\n", a.strand_count, what, THREADS, same ? "equal to" : "DIFFER from");
    free(m1);
    free(m4);
    return same;
}

int main(void)
{
    int ok = same_on_threads(0, "binder");
    ok &= same_on_threads(1, "curly root");
    return ok ? 0 : 1;
}
