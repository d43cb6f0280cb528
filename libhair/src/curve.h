/*
 * Uniform Catmull-Rom curves and their rotation-minimizing frames (curve.c,
 * paper §4.1 and §4.3) and the closest point on a curve (appendix C): pure
 * functions on caller arrays of points (stride 3), no context.
 */
#ifndef HAIR_CURVE_H
#define HAIR_CURVE_H

#include "hair/hair.h"

#include <stddef.h>

/* Rotation-minimizing frames are stored at HAIR__RMF_SUBSTEPS substeps per
 * control interval: position, unit tangent and normal (9 floats) each. */
#define HAIR__RMF_SUBSTEPS 4
#define HAIR__FRAME_FLOATS 9
static inline uint32_t hair__frame_count(uint32_t K)
{
    return (K - 1) * HAIR__RMF_SUBSTEPS + 1;
}
/* Floats of the frames of the longest skeleton (a scratch buffer's size). */
#define HAIR__FRAMES_MAX_FLOATS (((HAIR_MAX_CONTROL_POINTS - 1) * HAIR__RMF_SUBSTEPS + 1) * HAIR__FRAME_FLOATS)

/* Point and derivative (per unit of t in [0,1]) of the uniform Catmull-Rom
 * curve through n points (stride 3), with phantom end points 2P0-P1 and
 * 2Pn-1 - Pn-2. */
void hair__curve_eval(const float *pts, uint32_t n, float t, float pos[3], float deriv[3]);
/* The control interval of t (clamped to [0,1], NaN to 0) on a curve of n
 * points, and t's fraction in it. */
uint32_t hair__curve_locate(uint32_t n, float t, float *s);
/* Dense Catmull-Rom weights of all n points (phantoms folded in) at
 * parameter u in index units [0, n-1] (a little beyond extrapolates the end
 * segment), and their derivatives per unit of u (dw may be NULL). Phantom
 * end points are linear (2P0 - P1) or, with quadratic_ends, quadratic. */
void hair__catmull_dense(uint32_t n, float u, int quadratic_ends, float *w, float *dw);
/* The normals of rotation-minimizing frames along count rows of stride
 * floats, each holding a point at 0 and a unit tangent at t_off: writes the
 * normal at r_off, starting from n0 made perpendicular to the first
 * tangent (Wang et al. 2008). gc.c runs it on the rows of a GC's table
 * that are the substeps of its stored frames. */
void hair__rmf_chain(float *rows, size_t stride, uint32_t count, uint32_t t_off, uint32_t r_off, const float n0[3]);
/* Frame at t: the stored substep before t carried to t by one double
 * reflection (continuous, rotation-minimizing), orthonormal. */
void hair__curve_frame(const float *pts, const float *frames, uint32_t n, float t, float pos[3], float T[3], float N[3], float B[3]);
/* A unit vector perpendicular to unit T, as close to v as possible. */
void hair__perpendicular(const float T[3], const float v[3], float out[3]);
/* One double-reflection step carrying normal r from point x0 with unit
 * tangent t0 to x1 with tangent t1. */
void hair__double_reflect(const float x0[3], const float t0[3], const float x1[3], const float t1[3], float r[3]);
/* Closest point: returns t in [0,1] minimising |p - C(t)|: the nearest of
 * HAIR__CLOSEST_PER_INTERVAL samples an interval, refined. Many points
 * against one curve share its samples: hair__curve_samples once (3 floats
 * a sample), then hair__curve_closest_from for each point. */
#define HAIR__CLOSEST_PER_INTERVAL 8
#define HAIR__CLOSEST_MAX_SAMPLES (HAIR__CLOSEST_PER_INTERVAL * (HAIR_MAX_CONTROL_POINTS - 1) + 1)
float hair__curve_closest(const float *pts, uint32_t n, const float p[3], float *dist);
void hair__curve_samples(const float *pts, uint32_t n, float *samples);
float hair__curve_closest_from(const float *pts, uint32_t n, const float *samples, const float p[3], float *dist);

#endif /* HAIR_CURVE_H */
