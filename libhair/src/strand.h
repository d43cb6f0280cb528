/*
 * Strand generation (strand.c, paper §4.3, §8). Never installed.
 */
#ifndef HAIR_STRAND_H
#define HAIR_STRAND_H

#include "context.h"

/* The (segments + 1) x 4 Catmull-Rom weights every strand resamples its
 * control points with; remade when the segment count changes. */
void hair__strands_resample_weights(hair_ctx *ctx);

#endif /* HAIR_STRAND_H */
