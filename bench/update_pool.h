/*
 * The benches' strand update on threads (update_pool.c): hair_update with
 * its ranges spread over a persistent pool of threads, each pinned to its
 * own core, as an engine's job system would have them.
 */
#ifndef HAIR_BENCH_UPDATE_POOL_H
#define HAIR_BENCH_UPDATE_POOL_H

#include <hair/hair.h>

#include <pthread.h>

/* Worker `index` of `threads` does its share of a job. */
typedef void (*pool_job)(void *arg, int index, int threads);

typedef struct pool {
    hair_ctx *ctx;
    int threads;
    uint32_t count;
    pool_job job;
    void *arg;
    pthread_barrier_t start, done;
    pthread_t th[16];
    int quit;
} pool;

/* A context of the default capacities in *mem (malloc'd); exits on failure. */
hair_ctx *new_ctx(void **mem);
/* Exits with the call's message when r is not HAIR_OK. */
void must(hair_ctx *ctx, hair_result r, const char *what);
/* Pins the calling thread to a CPU (cpu modulo the online CPUs), so that
 * figures do not depend on where the scheduler puts threads. */
void pin_to_cpu(int cpu);
/* The online CPUs (at least 1). */
int online_cpus(void);
/* threads (<= 16) workers running hair_update_range on disjoint ranges of
 * ctx when update_on asks (ctx may be NULL for a pool that only runs
 * pool_run's jobs); pool_stop joins them. */
void pool_start(pool *p, hair_ctx *ctx, int threads);
/* job(arg, i, threads) on every worker i; returns when all are done. */
void pool_run(pool *p, pool_job job, void *arg);
void pool_stop(pool *p);
/* hair_update on the pool's threads (the calling one when p is NULL);
 * returns the seconds prepare took. *pending (may be NULL) receives
 * hair_update_pending: the strands and frames the ranges made. */
double update_on(hair_ctx *ctx, pool *p, uint32_t *pending);

#endif
