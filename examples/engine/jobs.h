/*
 * A small job system, as an engine has one: worker threads that run a
 * parallel for over [0, count) in chunks taken from a shared counter, the
 * calling thread working too. The engine example runs libhair's strand
 * update on it (hair_update_range on disjoint ranges).
 */
#ifndef HAIR_ENGINE_JOBS_H
#define HAIR_ENGINE_JOBS_H

#include <stdint.h>

/* One chunk [first, first + count) of a parallel for. */
typedef void (*job_fn)(void *user, uint32_t first, uint32_t count);

typedef struct jobs jobs;

/* threads - 1 workers (the caller is the last); NULL when out of memory. */
jobs *jobs_start(int threads);
void jobs_stop(jobs *j);
int jobs_threads(const jobs *j);
/* fn over [0, count) in chunks of `chunk` (the last may be shorter), on
 * every thread; returns when all chunks are done. */
void jobs_for(jobs *j, uint32_t count, uint32_t chunk, job_fn fn, void *user);

#endif
