/*
 * Binding a cluster to another's GC and following it (edit.c, paper §5.1,
 * appendix C): what an edit does to the followers of the edited cluster
 * and what paste (paste.c, §5.2) does to the copied sub-tree. Never
 * installed.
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

#endif /* HAIR_EDIT_H */
