/*
 * The scalp (scalp.c, paper §4.2, appendices A and B): the surface S(u,v),
 * scalp-space contours with their geometry (polar coordinates and the
 * inclusion test), and a root cluster's GC made from its contour. Never
 * installed.
 */
#ifndef HAIR_SCALP_H
#define HAIR_SCALP_H

#include "context.h"

/* S(u,v) and its partial derivatives (any output may be NULL). */
void hair__scalp_eval(const hair_ctx *ctx, float u, float v, float pos[3], float du[3], float dv[3]);
/* The (u,v) in [0,1]^2 of the scalp point nearest to p, searched from
 * start (a nearby (u,v)). */
void hair__scalp_project(const hair_ctx *ctx, const float p[3], const float start[2], float uv[2]);
/* The same patch over any control grid (the fitter's own scalp too), and
 * the point of it nearest to p. */
void hair__patch_eval(const float *points, uint32_t cols, uint32_t rows, float u, float v, float pos[3], float du[3], float dv[3]);
void hair__patch_project(const float *points, uint32_t cols, uint32_t rows, const float p[3], const float start[2], float uv[2]);
/* The default grid: a cap of a 9 cm sphere over the built-in head's cranium. */
#define HAIR__DEFAULT_SCALP_GRID 9
void hair__scalp_default(hair_ctx *ctx);
/* Whether the scalp is the default grid, exactly. */
int hair__scalp_is_default(const hair_ctx *ctx);
/* R^s(theta) of a scalp contour. */
float hair__scalp_contour_radius(const hair__scalp_contour *c, float theta);
/* Sets the contour's bounding box from its centre and offsets. */
void hair__scalp_contour_box(hair__scalp_contour *c);
/* Distance and angle of (u,v) from the contour's centre (eq. B.1). Inline:
 * the owner search tests every sibling's contour for every root. */
static inline void hair__contour_polar(const hair__scalp_contour *c, float u, float v, float *dist, float *theta)
{
    float du = u - c->center[0], dv = v - c->center[1];
    float th = hair_atan2f(dv, du); /* = eq. B.1: acos(du/d), 2pi - that below the axis */
    if (th < 0) th += HAIR__TWO_PI;
    *dist = sqrtf(du * du + dv * dv);
    *theta = th;
}

/* Inclusion test of appendix B, bounding box first. */
static inline int hair__contour_contains(const hair__scalp_contour *c, float u, float v)
{
    float d, th;
    if (u < c->box[0] || u > c->box[2] || v < c->box[1] || v > c->box[3]) return 0;
    hair__contour_polar(c, u, v, &d, &th);
    return d <= hair__scalp_contour_radius(c, th);
}
/* The world contour appendix A makes of a scalp contour at its root: the
 * radius R''(theta_i) of each sample, cm. */
void hair__scalp_world_radii(const hair_ctx *ctx, const hair__scalp_contour *sc, float dist[HAIR__CS]);
/* World GC of a root cluster from its scalp contour (appendix A). */
void hair__gc_from_scalp(const hair_ctx *ctx, const hair__scalp_contour *sc, float length, hair_gc *gc);

#endif /* HAIR_SCALP_H */
