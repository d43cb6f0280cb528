/*
 * Strand generation (strand.c, paper §4.3, §8). Never installed.
 */
#ifndef HAIR_STRAND_H
#define HAIR_STRAND_H

#include "context.h"

/* The (segments + 1) x 4 Catmull-Rom weights every strand resamples its
 * control points with; remade when the segment count changes. */
void hair__strands_resample_weights(hair_ctx *ctx);

/* 1 when the next update regenerates the strands of leaf: it is dirty, or
 * a curled cluster above it is (a curl winds every strand below it about
 * its axis, curl.c, so when the axis moves or the curl changes the leaf's
 * strands change though the leaf itself did not move: it may be bound to
 * another binder, or missing from the undo record that brought the curl
 * back or took it away). */
int hair__leaf_stale(const hair_ctx *ctx, uint32_t leaf);

#endif /* HAIR_STRAND_H */
