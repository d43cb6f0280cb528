/*
 * The strand update on every core, as an engine's job system runs it:
 * hair_update_prepare on the calling thread, hair_update_range on disjoint
 * ranges from a pool of threads started once, hair_update_finish. libhair
 * has no threads of its own; this is the demo's.
 */
#ifndef HAIR_DEMO_UPDATE_POOL_H
#define HAIR_DEMO_UPDATE_POOL_H

#include <hair/hair.h>

typedef struct update_pool update_pool;

/* threads <= 0: one per core (at most 16). NULL when no thread could be
 * started; update_pool_run(NULL, ctx) is hair_update(ctx). */
update_pool *update_pool_start(int threads);
/* The whole update: every range has run when it returns. */
hair_result update_pool_run(update_pool *p, hair_ctx *ctx);
int update_pool_threads(const update_pool *p);
void update_pool_stop(update_pool *p);

#endif
