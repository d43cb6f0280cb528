/*
 * Brushes on the hair tree: what the stroke engine (brush.c) shares with
 * the tools that reshape a brushed cluster's GC (brush_shape.c) and with the
 * cut's geometry (brush_cut.c). Never installed.
 */
#ifndef HAIR_BRUSH_H
#define HAIR_BRUSH_H

#include "context.h"

/* One sample of a stroke as brush.c resolves it: the brush's centre and
 * radius in cm, the strength times the pressure, how far the brush moved in
 * its own radii (at most 1) and by what, cm. */
typedef struct hair__brush_at {
    float center[3];
    float radius;
    float strength;
    float travel;
    float drag[3];
} hair__brush_at;

/* How much of one cluster lies under the brush: the falloff from the
 * centre sampled along its skeleton, each control point taking the largest
 * under its hat (1 within half an interval of the point, 0 at its
 * neighbours), and the cluster's largest of all. */
typedef struct hair__brush_weights {
    float w[HAIR_MAX_CONTROL_POINTS];
    float most;
} hair__brush_weights;

/* ---- brush_shape.c: the tools that reshape a cluster --------------------- */

/* Gives g, moved from `was`, the lengths of was's spline over each control
 * interval back, from the root out (follow the leader), so hair bends
 * without stretching: its length stays within a few parts in 10^4. */
void hair__brush_restore_lengths(hair_gc *g, uint32_t K, const hair_gc *was);
/* Each tool changes g, a copy of slot's GC, for one sample (desc: the
 * stroke's); returns 1 when it changed something. The comb with move_root
 * moves control point 0 too, slid over the scalp (g's root then at S(u, v)
 * of the point it landed on; the caller moves slot's scalp contour there). */
int hair__brush_comb(const hair_ctx *ctx, uint32_t slot, const hair_brush_desc *desc, const hair__brush_at *at, const hair__brush_weights *w,
                     hair_gc *g);
int hair__brush_length(const hair_ctx *ctx, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g);
int hair__brush_puff(const hair_ctx *ctx, uint32_t slot, const hair_brush_desc *desc, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g);
int hair__brush_smooth(const hair_ctx *ctx, const hair_brush_desc *desc, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g);
int hair__brush_clump(const hair_ctx *ctx, const hair__brush_at *at, const hair__brush_weights *w, hair_gc *g);
/* The frizz slot gets from one sample (its own, or its inherited one moved
 * toward desc->frizz); returns 1 when it differs from slot's own. */
int hair__brush_frizz(const hair_ctx *ctx, uint32_t slot, const hair_brush_desc *desc, const hair__brush_at *at, const hair__brush_weights *w,
                      hair__frizz *out);

/* ---- brush_cut.c: where skeletons meet the cut, and trimming -------------- */

/* What a cut sample cuts: the brush's sphere, or the wedge of the plane
 * through apex spanned by the rays d0 and d1 (a line drawn in the view
 * from one eye), normal = d0 x d1 normalised. */
typedef struct hair__cut_region {
    int wedge;
    float center[3], radius;
    float apex[3], d0[3], d1[3], normal[3];
} hair__cut_region;

/* The first t in [0, 1] where the skeleton of g (frames: its stored or
 * computed frames) meets the region: its cross-section grown by `reach`
 * (0: the skeleton alone) and `margin` cm reaches the sphere or, on the
 * side away from the root, the plane within the wedge. Returns 0 when it
 * never does. */
int hair__brush_cut_at(const hair_ctx *ctx, const hair_gc *g, const float *frames, const hair__cut_region *region, float reach, float margin,
                       float *t);
/* g trimmed to its part t' in [0, t] (t >= HAIR__CUT_MIN_T): control points
 * fitted by least squares to C(t s), s in [0, 1], the root and C(t)
 * exactly; contours, scales and twist taken at t s. */
#define HAIR__CUT_MIN_T 0.02f
void hair__brush_trim(const hair_ctx *ctx, const hair_gc *g, float t, hair_gc *out);
/* Most a Catmull-Rom curve through g's points strays from their polygon's
 * side of a plane, bounded from the points' second differences (the cut's
 * margin for the strands' splines). */
float hair__brush_spline_overshoot(const hair_gc *g, uint32_t K);

/* ---- brush_mirror.c: mirrored strokes (hair_brush_desc.symmetry) ----------- */

/* Forgets the last stroke's mirrors and its unmirrored list. */
void hair__brush_mirror_reset(hair_ctx *ctx);
/* slot's mirror (symmetry.c), looked up once a stroke: another slot, slot
 * itself, or HAIR__NONE (none, or listed as unmirrored already). */
uint32_t hair__brush_mirror(hair_ctx *ctx, uint32_t slot);
/* Lists slot as brushed without a mirror (once); it is brushed alone from
 * then on. */
void hair__brush_unmirrored_add(hair_ctx *ctx, uint32_t slot);
/* The sample as the mirror takes it: centre and drag reflected through the
 * sagittal plane; for a cluster that is its own mirror (self), the drag's
 * part along the plane. */
void hair__brush_mirror_at(const hair_ctx *ctx, const hair__brush_at *at, int self, hair__brush_at *out);
/* The cut region reflected through the sagittal plane. */
void hair__brush_mirror_region(const hair_ctx *ctx, const hair__cut_region *rg, hair__cut_region *out);

#endif /* HAIR_BRUSH_H */
