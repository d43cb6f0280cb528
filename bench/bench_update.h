/*
 * The update benchmark (bench_update.c): libhair's full strand update beside
 * the scalar reference update (reference_update.c) and the machine's store
 * bound, timed in turn in the same runs, at one load or over a sweep.
 */
#ifndef HAIR_BENCH_UPDATE_H
#define HAIR_BENCH_UPDATE_H

#include <hair/hair.h>

#include "bench_util.h"

typedef struct bench_load {
    uint32_t strands, segments;
    int32_t style;
} bench_load;

/* A context holding the example model at load, updated; NULL on failure
 * (the message on stderr). mem receives the block to free. */
hair_ctx *bench_model(const bench_load *load, void **mem);

/* Exits with the call's message (naming `what`) when r is not HAIR_OK. */
void bench_must(hair_ctx *ctx, hair_result r, const char *what);

/* hair_update_prepare, hair_update_range on p's threads (each its share of
 * the strands), hair_update_finish, as an engine's job system runs them;
 * a failure is reported on stderr and returned. *pending (may be NULL)
 * receives hair_update_pending after prepare: the strands and frames the
 * ranges make. */
hair_result bench_update_on(hair_ctx *ctx, bench_pool *p, uint32_t *pending);

/* The update at load on 1 thread and on `threads` (when above 1): one
 * record each. Returns 0, or 1 on failure. */
int bench_update_case(const bench_load *load, int threads, int runs);

/* The update over strand counts 1k-200k (40 segments), segment counts
 * 8-128 (10,000 strands) and 1..threads threads: one record a point. */
int bench_update_sweep(const bench_load *load, int threads, int runs);

#endif
