/*
 * The styles of the gallery: what each builds on (the head, hang.h), how
 * it reshapes a root as the example (example.c) lays it out, and how it
 * edits the built tree with the editing calls of §5. style_tools.c holds
 * the edits they share; style_long.c, style_short.c, style_tail.c and
 * style_plait.c the styles themselves; gallery.c the table of styles that
 * dispatches to them. Never installed.
 */
#ifndef HAIR_STYLE_H
#define HAIR_STYLE_H

#include "context.h"
#include "hang.h"

#define HAIR__EXAMPLE_MAX_ROOTS 400 /* hair_example_desc.roots */

/* The tree and strands a style is made of. */
typedef struct hair__style_plan {
    uint32_t root_factor; /* roots laid out per hair_example_desc.roots: short hair needs small ones */
    uint32_t children[2]; /* the roots' and their children's subdivision; 0: hair_example_desc.children */
    float tip_variation;  /* the strands' k (§4.3) */
    float rho_world;      /* the children's world contours, rho/sqrt(N) (§4.4): above 1, clumps overlap */
} hair__style_plan;

/* What a root shaper knows: the head, the root's scalp place, its length. */
typedef struct hair__root_at {
    const hair__head *head;
    float u, v;
} hair__root_at;

void hair__style_plan_of(int32_t style, hair__style_plan *p);
/* Reshapes a root of the example (a straight skeleton of appendix A at
 * scalp (u, v)) into the style's. */
void hair__style_root(hair_ctx *ctx, int32_t style, const hair__root_at *at, hair_gc *g);
/* Edits the built tree into the style. */
hair_result hair__style_finish(hair_ctx *ctx, int32_t style, const hair__head *h);

/* ---- shared by the styles (style_tools.c) ---- */

/* The live clusters of one depth, in slot order, into out (returns count). */
uint32_t hair__clusters_at_depth(const hair_ctx *ctx, uint32_t depth, hair_cluster *out, uint32_t cap);
/* hair_cluster_curl from the cluster's present twist at its root. */
hair_result hair__style_curl(hair_ctx *ctx, hair_cluster c, float turns, float ramp, float radius);
/* What a style's curls are multiplied by so the strands can draw them: 1
 * when their segments hold `turns_per_length` (the most a branch of the
 * style winds per unit of t, curl.c: 4 segments a turn), less in
 * proportion when they do not (the style then still builds, looser). */
float hair__style_loosen(const hair_ctx *ctx, float turns_per_length);
/* c's cross-section narrowed toward its tip to `tip` of its size, its
 * followers with it: the edit an artist makes picking the last control
 * point and scaling it down, the falloff reaching the root (§5.1). */
hair_result hair__style_taper(hair_ctx *ctx, hair_cluster c, float tip);
/* Every leaf's cross-section narrowed toward its tip to `tip` of its size
 * (S_N and S_B, from control point `from`): clumps that end in points. */
hair_result hair__style_pinch_leaves(hair_ctx *ctx, float tip, uint32_t from);
/* The head's frame: p relative to its centre, in radii. */
void hair__head_local(const hair__head *h, const float p[3], float out[3]);

/* ---- the styles ---- */

void hair__long_root(hair_ctx *ctx, int32_t style, const hair__root_at *at, hair_gc *g);
hair_result hair__long_finish(hair_ctx *ctx, int32_t style, const hair__head *h);
void hair__spikes_root(hair_ctx *ctx, const hair__root_at *at, hair_gc *g);
hair_result hair__spikes_finish(hair_ctx *ctx, const hair__head *h);
void hair__tail_root(hair_ctx *ctx, const hair__root_at *at, hair_gc *g);
/* The tied styles' tie on head h, and the control point every root passes it at. */
void hair__tail_tie(const hair__head *h, float out[3]);
uint32_t hair__tail_tie_index(const hair_ctx *ctx);
hair_result hair__tail_finish(hair_ctx *ctx, int32_t style, const hair__head *h);
void hair__plait_root(hair_ctx *ctx, const hair__root_at *at, hair_gc *g);
hair_result hair__plait_finish(hair_ctx *ctx, int32_t style, const hair__head *h);

#endif /* HAIR_STYLE_H */
