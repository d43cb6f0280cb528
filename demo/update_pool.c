/*
 * A pool of worker threads for hair_update_range (see update_pool.h). The
 * calling thread takes the first range and the workers the others; a
 * generation counter under one mutex starts them, a count of finished
 * ranges tells the caller when all are done.
 */
#include "update_pool.h"

#include <pthread.h>
#include <stdlib.h>
#include <unistd.h>

#define MAX_THREADS 16
/* Below this much work (hair_update_pending: strands, about 0.2 us each)
 * the calling thread does the update alone. */
#define SMALL_UPDATE 1024u

typedef struct worker_arg {
    struct update_pool *p;
    int index; /* its range: 1 .. threads-1 */
} worker_arg;

struct update_pool {
    pthread_mutex_t lock;
    pthread_cond_t start, done;
    pthread_t th[MAX_THREADS];
    int threads;        /* ranges per update, the caller's included */
    int workers;        /* threads started */
    unsigned generation;
    int finished;       /* workers done with this generation */
    int quit;
    hair_ctx *ctx;
    uint32_t count;
    hair_result result[MAX_THREADS];
    worker_arg args[MAX_THREADS];
};

static void range_of(const update_pool *p, int index, uint32_t *first, uint32_t *count)
{
    uint32_t a = (uint32_t)((uint64_t)p->count * (uint64_t)index / (uint64_t)p->threads);
    uint32_t b = (uint32_t)((uint64_t)p->count * (uint64_t)(index + 1) / (uint64_t)p->threads);
    *first = a;
    *count = b - a;
}

static void *worker(void *arg)
{
    worker_arg *w = (worker_arg *)arg;
    update_pool *p = w->p;
    unsigned seen = 0;
    for (;;) {
        uint32_t first, count;
        pthread_mutex_lock(&p->lock);
        while (!p->quit && p->generation == seen) pthread_cond_wait(&p->start, &p->lock);
        if (p->quit) {
            pthread_mutex_unlock(&p->lock);
            return NULL;
        }
        seen = p->generation;
        range_of(p, w->index, &first, &count);
        pthread_mutex_unlock(&p->lock);
        p->result[w->index] = hair_update_range(p->ctx, first, count);
        pthread_mutex_lock(&p->lock);
        if (++p->finished == p->workers) pthread_cond_signal(&p->done);
        pthread_mutex_unlock(&p->lock);
    }
}

update_pool *update_pool_start(int threads)
{
    update_pool *p;
    int i;
    if (threads <= 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        threads = n > 0 ? (int)n : 1;
    }
    if (threads > MAX_THREADS) threads = MAX_THREADS;
    if (threads < 2 || !(p = calloc(1, sizeof *p))) return NULL;
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->start, NULL);
    pthread_cond_init(&p->done, NULL);
    p->threads = threads;
    for (i = 1; i < threads; i++) {
        p->args[i].p = p;
        p->args[i].index = i;
        if (pthread_create(&p->th[p->workers], NULL, worker, &p->args[i])) break;
        p->workers++;
    }
    if (!p->workers) {
        update_pool_stop(p);
        return NULL;
    }
    p->threads = p->workers + 1;
    return p;
}

hair_result update_pool_run(update_pool *p, hair_ctx *ctx)
{
    uint32_t n, first, count;
    hair_result r;
    int i;
    if (!p) return hair_update(ctx);
    if ((r = hair_update_prepare(ctx, &n)) != HAIR_OK) return r;
    if (hair_update_pending(ctx) < SMALL_UPDATE) {
        /* waking the workers would cost more than it saves */
        hair_result f;
        r = hair_update_range(ctx, 0, n);
        f = hair_update_finish(ctx);
        return r != HAIR_OK ? r : f;
    }
    pthread_mutex_lock(&p->lock);
    p->ctx = ctx;
    p->count = n;
    p->finished = 0;
    p->generation++;
    pthread_cond_broadcast(&p->start);
    pthread_mutex_unlock(&p->lock);
    range_of(p, 0, &first, &count);
    p->result[0] = hair_update_range(ctx, first, count);
    pthread_mutex_lock(&p->lock);
    while (p->finished < p->workers) pthread_cond_wait(&p->done, &p->lock);
    pthread_mutex_unlock(&p->lock);
    r = hair_update_finish(ctx);
    for (i = 0; i < p->threads; i++)
        if (p->result[i] != HAIR_OK) return p->result[i];
    return r;
}

int update_pool_threads(const update_pool *p)
{
    return p ? p->threads : 1;
}

void update_pool_stop(update_pool *p)
{
    int i;
    if (!p) return;
    pthread_mutex_lock(&p->lock);
    p->quit = 1;
    pthread_cond_broadcast(&p->start);
    pthread_mutex_unlock(&p->lock);
    for (i = 0; i < p->workers; i++) pthread_join(p->th[i], NULL);
    pthread_cond_destroy(&p->done);
    pthread_cond_destroy(&p->start);
    pthread_mutex_destroy(&p->lock);
    free(p);
}
