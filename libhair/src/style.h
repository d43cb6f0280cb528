/*
 * The styles of the gallery (gallery.c): how each reshapes a root as the
 * example (example.c) lays it out and edits the built tree. Never
 * installed.
 */
#ifndef HAIR_STYLE_H
#define HAIR_STYLE_H

#include "context.h"

#define HAIR__HEAD_RADIUS 9.0f /* the default scalp's sphere */
#define HAIR__EXAMPLE_MAX_ROOTS 400 /* hair_example_desc.roots */

/* Skeleton hanging under gravity from its first two points, `length` long,
 * kept `clearance` from the head centre: the shape every style starts from. */
void hair__style_hang(const hair_ctx *ctx, hair_gc *g, float length, float droop, float clearance, const float gravity[3]);
/* Reshapes a root of the example (laid out at scalp (u, v), hanging) for a style. */
void hair__style_root(hair_ctx *ctx, int32_t style, hair_gc *g, float u, float v);
/* Edits the built tree into the style. */
hair_result hair__style_finish(hair_ctx *ctx, int32_t style);

#endif /* HAIR_STYLE_H */
