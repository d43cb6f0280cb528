/* Records, the worker pool, cache flushes and the store bound of the
 * benches (bench_util.h). */
#define _GNU_SOURCE /* pthread_setaffinity_np, CPU_SET */
#include "bench_util.h"
#include "../common/timing.h"

#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#if defined(__x86_64__) || defined(__i386__)
#include <emmintrin.h>
#endif

int bench_json = 0;

/* ---- records ---- */

static void add_field(bench_record *r, const char *key, const char *value, int quoted)
{
    if (r->count >= BENCH_MAX_FIELDS) return;
    snprintf(r->key[r->count], sizeof r->key[0], "%s", key);
    snprintf(r->value[r->count], sizeof r->value[0], "%s", value);
    r->quoted[r->count] = quoted;
    r->count++;
}

void bench_record_start(bench_record *r, const char *bench)
{
    r->count = 0;
    add_field(r, "bench", bench, 1);
}

void bench_str(bench_record *r, const char *key, const char *value)
{
    add_field(r, key, value, 1);
}

void bench_int(bench_record *r, const char *key, long long value)
{
    char v[64];
    snprintf(v, sizeof v, "%lld", value);
    add_field(r, key, v, 0);
}

void bench_num(bench_record *r, const char *key, double value, int digits)
{
    char v[64];
    if (value != value || value > 1e300 || value < -1e300) snprintf(v, sizeof v, "null");
    else if (value > 1e15 || value < -1e15) snprintf(v, sizeof v, "%.6e", value);
    else snprintf(v, sizeof v, "%.*f", digits, value);
    add_field(r, key, v, 0);
}

void bench_print(const bench_record *r)
{
    int i;
    if (bench_json) {
        printf("{");
        for (i = 0; i < r->count; i++)
            printf(r->quoted[i] ? "%s\"%s\":\"%s\"" : "%s\"%s\":%s", i ? "," : "", r->key[i], r->value[i]);
        printf("}\n");
    } else {
        printf("%-18s", r->value[0]);
        for (i = 1; i < r->count; i++) printf(" %s=%s", r->key[i], r->value[i]);
        printf("\n");
    }
    fflush(stdout);
}

/* ---- threads ---- */

struct bench_pool {
    int threads, quit;
    bench_job job;
    void *user;
    pthread_barrier_t start, done;
    pthread_t th[64];
    struct worker {
        struct bench_pool *p;
        int index;
    } w[64];
};

int bench_cpus(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

void bench_pin(int cpu)
{
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu % bench_cpus(), &set);
    pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

static void *worker(void *arg)
{
    struct worker *w = (struct worker *)arg;
    bench_pool *p = w->p;
    bench_pin(w->index);
    for (;;) {
        pthread_barrier_wait(&p->start);
        if (p->quit) return NULL;
        p->job(p->user, w->index, p->threads);
        pthread_barrier_wait(&p->done);
    }
}

bench_pool *bench_pool_start(int threads)
{
    bench_pool *p;
    int i;
    if (threads <= 1) return NULL;
    if (threads > 64) threads = 64;
    p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->threads = threads;
    pthread_barrier_init(&p->start, NULL, (unsigned)threads);
    pthread_barrier_init(&p->done, NULL, (unsigned)threads);
    for (i = 1; i < threads; i++) {
        p->w[i].p = p;
        p->w[i].index = i;
        pthread_create(&p->th[i], NULL, worker, &p->w[i]);
    }
    return p;
}

void bench_pool_stop(bench_pool *p)
{
    int i;
    if (!p) return;
    p->quit = 1;
    pthread_barrier_wait(&p->start);
    for (i = 1; i < p->threads; i++) pthread_join(p->th[i], NULL);
    pthread_barrier_destroy(&p->start);
    pthread_barrier_destroy(&p->done);
    free(p);
}

int bench_pool_threads(const bench_pool *p)
{
    return p ? p->threads : 1;
}

void bench_pool_run(bench_pool *p, bench_job job, void *user)
{
    if (!p) {
        job(user, 0, 1);
        return;
    }
    p->job = job;
    p->user = user;
    pthread_barrier_wait(&p->start);
    job(user, 0, p->threads);
    pthread_barrier_wait(&p->done);
}

void bench_share(uint32_t n, int index, int threads, uint32_t *first, uint32_t *end)
{
    *first = (uint32_t)((uint64_t)n * (uint64_t)index / (uint64_t)threads);
    *end = (uint32_t)((uint64_t)n * (uint64_t)(index + 1) / (uint64_t)threads);
}

/* ---- memory ---- */

void bench_flush(const void *p, size_t bytes)
{
    const unsigned char *c = (const unsigned char *)p;
    size_t i;
#if defined(__x86_64__) || defined(__i386__)
    for (i = 0; i < bytes; i += 64) _mm_clflush(c + i);
    if (bytes) _mm_clflush(c + bytes - 1);
    _mm_mfence();
#elif defined(__aarch64__)
    for (i = 0; i < bytes; i += 64) __asm__ __volatile__("dc civac, %0" : : "r"(c + i) : "memory");
    __asm__ __volatile__("dsb ish" : : : "memory");
#else
    static unsigned char *evict;
    (void)c;
    (void)i;
    if (!evict) evict = malloc((size_t)512 << 20);
    if (evict) memset(evict, (int)(bytes & 0xFF), (size_t)512 << 20);
#endif
}

typedef struct store_job {
    unsigned char *buf;
    size_t bytes;
    int value;
} store_job;

static void store_share(void *user, int index, int threads)
{
    store_job *s = (store_job *)user;
    uint32_t first, end;
    /* in 4 KiB pages, so that no two threads share a cache line */
    const uint32_t pages = (uint32_t)((s->bytes + 4095) / 4096);
    size_t a, b;
    bench_share(pages, index, threads, &first, &end);
    a = (size_t)first * 4096;
    b = (size_t)end * 4096;
    if (b > s->bytes) b = s->bytes;
    if (a < b) memset(s->buf + a, s->value, b - a);
    __asm__ __volatile__("" : : "r"(s->buf) : "memory");
}

double bench_store_seconds(bench_pool *p, unsigned char *buf, size_t bytes, int in_cache)
{
    static int value;
    store_job s;
    double t0;
    s.buf = buf;
    s.bytes = bytes;
    s.value = ++value & 0x7F;
    if (in_cache) bench_pool_run(p, store_share, &s);
    else bench_flush(buf, bytes);
    s.value = ++value & 0x7F;
    t0 = timing_now();
    bench_pool_run(p, store_share, &s);
    return timing_now() - t0;
}
