/*
 * What the benches that time strand updates share (update_pool.h): a
 * context of the default capacities, failing loudly, and hair_update on a
 * persistent pool of pinned threads, as an engine's job system would run it.
 */
#define _GNU_SOURCE /* pthread_setaffinity_np, CPU_SET: the benches only */
#include "update_pool.h"
#include "../common/timing.h"

#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

hair_ctx *new_ctx(void **mem)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    size_t bytes;
    hair_ctx_desc_init(&d);
    bytes = hair_ctx_size(&d);
    *mem = malloc(bytes);
    if (!*mem || hair_ctx_init(&d, *mem, bytes, &ctx) != HAIR_OK) {
        fprintf(stderr, "hair-bench: cannot make a context\n");
        exit(1);
    }
    return ctx;
}

void must(hair_ctx *ctx, hair_result r, const char *what)
{
    if (r != HAIR_OK) {
        fprintf(stderr, "hair-bench: %s: %s: %s\n", what, hair_result_str(r), hair_ctx_message(ctx));
        exit(1);
    }
}


typedef struct worker_arg {
    pool *p;
    int index;
} worker_arg;

static worker_arg args[16];

/* Each worker on its own core, so figures do not depend on where the
 * scheduler happens to put threads (seen to vary 2.1-3.2 ms unpinned). */
void pin_to_cpu(int cpu)
{
    cpu_set_t set;
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    CPU_ZERO(&set);
    CPU_SET(n > 0 ? cpu % (int)n : 0, &set);
    pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

int online_cpus(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

static void *worker(void *a)
{
    worker_arg *w = (worker_arg *)a;
    pool *p = w->p;
    pin_to_cpu(w->index);
    for (;;) {
        pthread_barrier_wait(&p->start);
        if (p->quit) return NULL;
        p->job(p->arg, w->index, p->threads);
        pthread_barrier_wait(&p->done);
    }
}

/* The update's ranges: worker i of n takes the i-th n-th of the strands. */
static void update_share(void *arg, int index, int threads)
{
    const pool *p = (const pool *)arg;
    const uint32_t first = (uint32_t)((uint64_t)p->count * (uint64_t)index / (uint64_t)threads);
    const uint32_t end = (uint32_t)((uint64_t)p->count * (uint64_t)(index + 1) / (uint64_t)threads);
    if (hair_update_range(p->ctx, first, end - first) != HAIR_OK) fprintf(stderr, "hair-bench: update_range failed\n");
}

void pool_start(pool *p, hair_ctx *ctx, int threads)
{
    int i;
    p->ctx = ctx;
    p->threads = threads;
    p->quit = 0;
    pthread_barrier_init(&p->start, NULL, (unsigned)threads + 1);
    pthread_barrier_init(&p->done, NULL, (unsigned)threads + 1);
    for (i = 0; i < threads; i++) {
        args[i].p = p;
        args[i].index = i;
        pthread_create(&p->th[i], NULL, worker, &args[i]);
    }
}

void pool_run(pool *p, pool_job job, void *arg)
{
    p->job = job;
    p->arg = arg;
    pthread_barrier_wait(&p->start);
    pthread_barrier_wait(&p->done);
}

void pool_stop(pool *p)
{
    int i;
    p->quit = 1;
    pthread_barrier_wait(&p->start);
    for (i = 0; i < p->threads; i++) pthread_join(p->th[i], NULL);
    pthread_barrier_destroy(&p->start);
    pthread_barrier_destroy(&p->done);
}

double update_on(hair_ctx *ctx, pool *p, uint32_t *pending)
{
    double t0 = timing_now(), t1;
    uint32_t n;
    must(ctx, hair_update_prepare(ctx, &n), "prepare");
    t1 = timing_now();
    if (pending) *pending = hair_update_pending(ctx);
    if (p) {
        p->count = n;
        pool_run(p, update_share, p);
    } else {
        must(ctx, hair_update_range(ctx, 0, n), "update_range");
    }
    must(ctx, hair_update_finish(ctx), "finish");
    return t1 - t0;
}

