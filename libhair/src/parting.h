/*
 * Partings (parting.c, paper §4.4 Figure 10b: "user controlled tiling ...
 * note the clear borders between contours"): polylines in scalp space that
 * hair ownership never crosses. Never installed.
 */
#ifndef HAIR_PARTING_H
#define HAIR_PARTING_H

#include "context.h"

/* No partings (a new or cleared model). */
void hair__partings_reset(hair_ctx *ctx);
/* The parting of `points` (u, v) pairs (checked): its box, its unused
 * points zero. */
void hair__parting_make(hair__parting *pt, const float *uv, uint32_t points);
/* The first parting the scalp segment (u0, v0)-(u1, v1) crosses, or
 * HAIR__NONE: the two points lie on one side of every parting. */
uint32_t hair__parting_crossed(const hair_ctx *ctx, float u0, float v0, float u1, float v1);

#endif /* HAIR_PARTING_H */
