/*
 * Binding clusters to another's GC and following it (edit.c, paper §5.1,
 * appendix C): what an edit does to the followers of the edited cluster,
 * what a brush stroke (brush.c) does to the followers of every cluster it
 * brushes, and what paste (paste.c, §5.2) does to the copied sub-tree.
 * Never installed.
 */
#ifndef HAIR_EDIT_H
#define HAIR_EDIT_H

#include "context.h"

/* Binds a cluster's control points and the tip of its reference normal
 * (K + 1 points) to the GC of `to` (samples: to's closest-point samples,
 * or NULL); hair__follow puts them back on the (changed) GC of `to`:
 * points 1..K-1, point 0 too with move_root, and the reference normal
 * turned with it. offsets_hold: `to` kept the contours, scales and twist
 * it had at binding, so the stored offsets of eq. 4 still hold. */
void hair__bind_cluster(const hair_ctx *ctx, uint32_t to, const float *samples, uint32_t slot, hair__bound *b);
void hair__follow(const hair_ctx *ctx, uint32_t to, const hair__bound *b, int move_root, int offsets_hold, hair_gc *g);
/* Every descendant of slot, breadth first (parents before children), into
 * ctx->bound_slots (a bounded walk, tree.c), each bound to slot into
 * ctx->bound: what paste copies and what a scalp-contour edit carries. */
void hair__bind_descendants(hair_ctx *ctx, uint32_t slot);

/* The followers of a cluster, in ranges of ctx->bound_slots and ctx->bound
 * (entry i of one is entry i of the other), so that an edit (one range from
 * 0) and a brush stroke (one range per brushed cluster) bind alike:
 *  - hair__followers_list writes slot's followers (the clusters whose
 *    chain of leaders reaches it, edit.c) to bound_slots from entry `at`
 *    and returns how many; the caller has room for them (every cluster is
 *    listed once over all the ranges);
 *  - hair__followers_bind binds entries [at, at + count) to slot's GC as it
 *    is now (its frames current), hair__follower_rebind one entry again
 *    (samples: slot's closest-point samples);
 *  - hair__followers_update puts them on slot's GC as it is now, touching
 *    each for the journal and marking it for the update (frames stale,
 *    dirty), eq. 6 applied to its skeleton with HAIR_COLLIDE_SKELETONS;
 *    with move_roots their control point 0 too, slid onto the scalp and
 *    their scalp contours moved under it. */
uint32_t hair__followers_list(hair_ctx *ctx, uint32_t slot, uint32_t at);
void hair__followers_bind(hair_ctx *ctx, uint32_t slot, uint32_t at, uint32_t count);
void hair__follower_rebind(hair_ctx *ctx, uint32_t to, const float *samples, uint32_t i);
void hair__followers_update(hair_ctx *ctx, uint32_t slot, uint32_t at, uint32_t count, int move_roots, int offsets_hold);

/* A root dragged in 3D slides over the scalp (hair grows from it, eq. 5,
 * §4.2): hair__root_on_scalp moves p, control point 0 of slot moved by an
 * edit with move_root, to the scalp point nearest to it (searched from
 * slot's contour centre) and gives its (u, v); hair__move_contour moves
 * slot's scalp contour, its shape kept, to centre uv (slot touched for the
 * journal already; the strands' owners follow at the next update). */
void hair__root_on_scalp(const hair_ctx *ctx, uint32_t slot, float p[3], float uv[2]);
void hair__move_contour(hair_ctx *ctx, uint32_t slot, const float uv[2]);

#endif /* HAIR_EDIT_H */
