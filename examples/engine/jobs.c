/* The job system (jobs.h): workers wait on a condition variable for a
 * generation change, then take chunks from an atomic-free shared counter
 * under the mutex (the chunks are large: a lock per chunk costs nothing
 * beside a hair_update_range of thousands of strands). */
#include "jobs.h"

#include <pthread.h>
#include <stdlib.h>

struct jobs {
    pthread_mutex_t lock;
    pthread_cond_t wake, done;
    pthread_t *th;
    int threads, quit, busy;
    unsigned generation;
    /* the current parallel for */
    job_fn fn;
    void *user;
    uint32_t count, chunk, next;
};

/* Takes and runs chunks until none are left; called with the lock held,
 * returns with it held. */
static void work(jobs *j)
{
    while (j->next < j->count) {
        const uint32_t first = j->next, n = j->count - first < j->chunk ? j->count - first : j->chunk;
        j->next += n;
        pthread_mutex_unlock(&j->lock);
        j->fn(j->user, first, n);
        pthread_mutex_lock(&j->lock);
    }
}

static void *worker(void *arg)
{
    jobs *j = (jobs *)arg;
    unsigned seen = 0;
    pthread_mutex_lock(&j->lock);
    for (;;) {
        while (!j->quit && j->generation == seen) pthread_cond_wait(&j->wake, &j->lock);
        if (j->quit) break;
        seen = j->generation;
        j->busy++;
        work(j);
        if (--j->busy == 0) pthread_cond_signal(&j->done);
    }
    pthread_mutex_unlock(&j->lock);
    return NULL;
}

jobs *jobs_start(int threads)
{
    jobs *j = calloc(1, sizeof *j);
    int i;
    if (!j) return NULL;
    if (threads < 1) threads = 1;
    j->threads = threads;
    pthread_mutex_init(&j->lock, NULL);
    pthread_cond_init(&j->wake, NULL);
    pthread_cond_init(&j->done, NULL);
    j->th = calloc((size_t)threads, sizeof *j->th);
    if (!j->th) {
        free(j);
        return NULL;
    }
    for (i = 0; i + 1 < threads; i++)
        if (pthread_create(&j->th[i], NULL, worker, j) != 0) {
            j->threads = i + 1;
            break;
        }
    return j;
}

void jobs_stop(jobs *j)
{
    int i;
    if (!j) return;
    pthread_mutex_lock(&j->lock);
    j->quit = 1;
    pthread_cond_broadcast(&j->wake);
    pthread_mutex_unlock(&j->lock);
    for (i = 0; i + 1 < j->threads; i++) pthread_join(j->th[i], NULL);
    pthread_mutex_destroy(&j->lock);
    pthread_cond_destroy(&j->wake);
    pthread_cond_destroy(&j->done);
    free(j->th);
    free(j);
}

int jobs_threads(const jobs *j)
{
    return j ? j->threads : 1;
}

void jobs_for(jobs *j, uint32_t count, uint32_t chunk, job_fn fn, void *user)
{
    if (!count) return;
    if (!j || j->threads == 1 || count <= chunk) {
        fn(user, 0, count);
        return;
    }
    pthread_mutex_lock(&j->lock);
    j->fn = fn;
    j->user = user;
    j->count = count;
    j->chunk = chunk ? chunk : 1;
    j->next = 0;
    j->generation++;
    pthread_cond_broadcast(&j->wake);
    j->busy++;
    work(j);
    j->busy--;
    while (j->busy > 0 || j->next < j->count) pthread_cond_wait(&j->done, &j->lock);
    pthread_mutex_unlock(&j->lock);
}
