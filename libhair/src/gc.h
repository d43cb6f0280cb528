/*
 * Generalized cylinders (gc.c, paper §4.1, eq. 4): a cluster's GC evaluated,
 * framed, tabulated for strand generation (§8) and inverted (appendix C).
 * Reads the slot's GC and frames from the context. Never installed.
 */
#ifndef HAIR_GC_H
#define HAIR_GC_H

#include "context.h"
#include "curve.h"

/* Samples of a cluster's tabulated GC per control-point interval (§8).
 * The table lives on the stack of hair_update_range: at most
 * HAIR__TABLE_MAX_SAMPLES * HAIR__TABLE_STRIDE floats. */
#define HAIR__TABLE_PER_INTERVAL 8
#define HAIR__TABLE_MAX_SAMPLES (HAIR__TABLE_PER_INTERVAL * (HAIR_MAX_CONTROL_POINTS - 1) + 1)
/* Fields of the shared table weights, each an array over the table's
 * rows: 4 Catmull-Rom weights for C(t), 4 for C'(t), the row's fraction of
 * its control interval and the interval (gc.c). */
#define HAIR__TW_ROW 12
/* Floats of one table sample: C(t), U(t), V(t), each padded to 4 so the
 * strand loop works on 4-float vectors (see gc.c, strand.c). */
#define HAIR__TABLE_STRIDE 12

static inline uint32_t hair__table_samples(uint32_t K)
{
    return HAIR__TABLE_PER_INTERVAL * (K - 1) + 1;
}

/* The stored rotation-minimizing frames of slot (hair__frame_count(K)
 * substeps of HAIR__FRAME_FLOATS). */
static inline const float *hair__frames_of(const hair_ctx *ctx, uint32_t slot)
{
    return ctx->frames + (size_t)slot * hair__frame_count(ctx->K) * HAIR__FRAME_FLOATS;
}

/* R(theta) of one contour (radius + offsets linear in theta). */
float hair__contour_radius(float radius, const float *offsets, float theta);
/* Recomputes slot's stored frames (and marks them current). */
void hair__gc_frames(hair_ctx *ctx, uint32_t slot);
/* The frames of slot's skeleton as it is now into frames (flags untouched). */
void hair__gc_compute_frames(const hair_ctx *ctx, uint32_t slot, float *frames);
/* Slot's frames as its skeleton is now: the stored ones, or when they are
 * stale computed into scratch (HAIR__FRAMES_MAX_FLOATS floats). */
const float *hair__frames_get(const hair_ctx *ctx, uint32_t slot, float *scratch);
void hair__gc_eval(const hair_ctx *ctx, uint32_t slot, float r, float theta, float t, float out[3]);
/* Eq. 4 in two halves: the offset r R (cos th S_N, sin th S_B) of (r,theta)
 * at t, and C(t) + off_n N(t) + off_b B(t). hair__gc_eval is the two. */
void hair__gc_offset(const hair_ctx *ctx, uint32_t slot, float r, float theta, float t, float *off_n, float *off_b);
void hair__gc_place(const hair_ctx *ctx, uint32_t slot, float t, float off_n, float off_b, float out[3]);
/* Tabulates the GC of slot for strand generation into tab
 * (table_samples * HAIR__TABLE_STRIDE floats). Reads ctx only; if slot's
 * frames are stale and frames_out is not NULL, writes them there (the
 * caller owns that slot's stored frames). */
void hair__gc_tabulate(const hair_ctx *ctx, uint32_t slot, float *tab, float *frames_out);
/* The table without the twist, for a curl's axes (curl.c): rows of C,
 * U = S_N N with 1/|U|^2, V = S_B B with 1/|V|^2. Reads ctx only. */
void hair__gc_tabulate_axes(const hair_ctx *ctx, uint32_t slot, float *tab);
/* The Catmull-Rom weights of every table sample (ctx->table_weights). */
void hair__gc_table_weights(hair_ctx *ctx);
/* §5.4, eq. 6 on control points k >= 1 when skeleton avoidance is on
 * (hair_collision_set, HAIR_COLLIDE_SKELETONS): a skeleton made or moved
 * is kept out of the head; its root stays on the scalp. */
void hair__gc_keep_out(const hair_ctx *ctx, hair_gc *g);
/* Checks a GC given by the caller; the message names `what` and the field. */
hair_result hair__gc_validate(hair_ctx *ctx, const hair_gc *gc, uint32_t K, const char *what);
/* Appendix C: (r, theta, t) of p relative to the GC of slot. samples: the
 * cluster's closest-point samples (hair__curve_samples), or NULL to make
 * them for this point alone. */
void hair__bind_point(const hair_ctx *ctx, uint32_t slot, const float *samples, const float p[3], hair__bound *out);

#endif /* HAIR_GC_H */
