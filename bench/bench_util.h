/*
 * What the benches share beside common/timing.h (the clock, medians and
 * minima): result records printed as one JSON object per line (--json) or as a readable
 * line, a pool of pinned worker threads (an engine's job system in small),
 * and the machine's store bound: memset of the same bytes into a buffer in
 * cache and into one flushed out of every cache first.
 */
#ifndef HAIR_BENCH_UTIL_H
#define HAIR_BENCH_UTIL_H

#include <stddef.h>
#include <stdint.h>

/* ---- records: one line of results ---- */

#define BENCH_MAX_FIELDS 48

typedef struct bench_record {
    int count;
    char key[BENCH_MAX_FIELDS][40];
    char value[BENCH_MAX_FIELDS][64];
    int quoted[BENCH_MAX_FIELDS];
} bench_record;

/* Output as JSON lines (1) or readable lines (0); set once by main. */
extern int bench_json;

void bench_record_start(bench_record *r, const char *bench);
void bench_str(bench_record *r, const char *key, const char *value);
void bench_int(bench_record *r, const char *key, long long value);
/* A number with `digits` digits after the point. */
void bench_num(bench_record *r, const char *key, double value, int digits);
void bench_print(const bench_record *r);

/* ---- threads ---- */

/* A job the pool runs on each of its threads: (user, thread index,
 * threads). */
typedef void (*bench_job)(void *user, int index, int threads);

typedef struct bench_pool bench_pool;

/* Pins the calling thread to a CPU (cpu modulo the online CPUs). */
void bench_pin(int cpu);
int bench_cpus(void);
/* threads - 1 workers pinned to CPUs 1.. (the caller, pinned to 0, is
 * thread 0); NULL when threads <= 1 or when threads cannot be made. */
bench_pool *bench_pool_start(int threads);
void bench_pool_stop(bench_pool *p);
int bench_pool_threads(const bench_pool *p);
/* Runs job on every thread of p (or once on the caller when p is NULL)
 * and returns when all are done. */
void bench_pool_run(bench_pool *p, bench_job job, void *user);
/* [*first, *end) of n items for thread index of threads. */
void bench_share(uint32_t n, int index, int threads, uint32_t *first, uint32_t *end);

/* ---- memory ---- */

/* Writes back and evicts bytes at p from every cache level (clflush on
 * x86, dc civac on ARM; elsewhere by writing a 512 MiB buffer). */
void bench_flush(const void *p, size_t bytes);

/* The store bound: seconds to memset `bytes` on p's threads, each its
 * share. in_cache: the buffer was just written (timed the second time);
 * else it is flushed out of the caches first. buf holds bytes. */
double bench_store_seconds(bench_pool *p, unsigned char *buf, size_t bytes, int in_cache);

#endif
