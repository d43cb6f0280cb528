/*
 * Symmetry (symmetry.c): the head's sagittal plane and the mirror of a
 * cluster, which mirrored edits (edit.c) and brush strokes (brush.c) act
 * on. Never installed.
 */
#ifndef HAIR_SYMMETRY_H
#define HAIR_SYMMETRY_H

#include "context.h"

/* The sagittal plane: points p with dot(n, p) = d, n a unit vector. */
typedef struct hair__plane {
    float n[3];
    float d;
} hair__plane;

/* The plane of the context's scalp (symmetry.c says how it is found). */
void hair__sagittal_plane(const hair_ctx *ctx, hair__plane *pl);
/* p reflected through the plane (out may be p). */
void hair__mirror_point(const hair__plane *pl, const float p[3], float out[3]);
/* A direction (a drag, a translation) reflected: v - 2 (n.v) n. */
void hair__mirror_vector(const hair__plane *pl, const float v[3], float out[3]);
/* v without its part across the plane: v - (n.v) n, the half of v and its
 * mirror (what a cluster on the plane, its own mirror, takes). */
void hair__plane_part(const hair__plane *pl, const float v[3], float out[3]);
/* The mirror of a live slot (symmetry.c): another slot, slot itself for a
 * cluster on the plane, or HAIR__NONE when it has none. */
uint32_t hair__mirror_of(const hair_ctx *ctx, uint32_t slot);

#endif /* HAIR_SYMMETRY_H */
