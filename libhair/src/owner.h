/*
 * Strand roots and their owners (owner.c, paper §4.3, §4.4, appendix B).
 * Never installed.
 */
#ifndef HAIR_OWNER_H
#define HAIR_OWNER_H

#include "context.h"

/* Samples ctx->strands.count roots (u_h, v_h) on the scalp. */
void hair__sample_roots(hair_ctx *ctx);
/* Finds every root's owning leaf (none for the roots the density map thins
 * away) and lays the strand buffer out by owner; every strand is
 * regenerated. */
void hair__assign_owners(hair_ctx *ctx);
/* After a change of the density map alone (density_dirty): only the roots
 * near the changed cells, and the leaves that gain or lose strands.
 * Returns 1 when the strand buffer changes. */
int hair__reassign_thinned(hair_ctx *ctx);

#endif /* HAIR_OWNER_H */
