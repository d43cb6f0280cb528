/*
 * Level of detail during interaction (paper §6, "Level of Detail and
 * Interactive Rendering"): while the artist drags, orbits or brushes, the
 * 3D view draws a stable prefix of the strands (libhair's hair_lod:
 * strands whose root sample index is below a count, an even subset that
 * does not change from frame to frame) with a segment step, chosen so the
 * frame holds a time budget; when input stops the view refines, level by
 * level, to the full model, each level drawn in slices that hold the same
 * budget, so the demo never stalls and a still view converges within a
 * second or two. The choice follows the measured time of every frame.
 * Pure logic, no GL: tests/demo/test_view_lod.c drives it with a
 * simulated renderer.
 */
#ifndef HAIR_DEMO_VIEW_LOD_H
#define HAIR_DEMO_VIEW_LOD_H

#include <stdint.h>

#define LOD_MAX_STEP 8
#define LOD_DEFAULT_BUDGET_MS 100.0f
#define LOD_SETTLE_S 0.15  /* input quiet this long: refining starts */
#define LOD_REFINE_FACTOR 2.0 /* a refining frame may take this many budgets: the artist is not moving, and the first input ends it */

/* A level: the strand prefix (strands < the full count) and the step. */
typedef struct lod_level {
    uint32_t strands;
    uint32_t step;
} lod_level;

/* What the renderer does this frame. */
#define LOD_SHOW 0        /* the picture shown is current: draw nothing */
#define LOD_DRAW_LEVEL 1  /* draw `level` whole and show it */
#define LOD_DRAW_SLICE 2  /* draw the next `count` segments of `level` into the picture being refined */

typedef struct lod_frame {
    int kind;
    lod_level level;
    uint32_t count;    /* LOD_DRAW_SLICE: segments to draw this frame */
    int restart;       /* LOD_DRAW_SLICE: the first slice of the level (clear, head) */
} lod_frame;

#define LOD_STATE_INTERACTIVE 0
#define LOD_STATE_REFINING 1
#define LOD_STATE_CONVERGED 2

typedef struct view_lod {
    /* settings (the Render panel, the preferences) */
    int enabled;               /* 0: every change is drawn whole (the paper's own path) */
    float budget_ms;           /* frame time to hold while interacting */
    /* the cost model, learned from every frame that drew */
    double seg_ms[LOD_MAX_STEP + 1]; /* draw time per segment, at each step */
    double fixed_ms;           /* the rest of a frame that drew: update, shading, order, head, panels */
    /* state */
    int state;
    double last_input;         /* seconds */
    lod_level interactive;     /* the level drawn while interacting */
    lod_level refining;        /* the level being drawn in slices */
    lod_level shown;           /* the level of the picture on screen */
    uint32_t slice_done;       /* segments of `refining` drawn so far */
    uint32_t refining_total;   /* its segment count, once the renderer knows it (0: not yet) */
    int refine_index;          /* 1, 2, ...: which refinement level */
    lod_level full;            /* the full model of the last frame, */
    uint32_t segments;         /* and its segments per strand */
} view_lod;

void view_lod_init(view_lod *l);
/* Segments of a level of a model of `strands` x `segments`. */
uint32_t lod_level_segments(lod_level v, uint32_t segments);
/* The interactive level for a full model of `full` (strands, step) with
 * `segments` per strand: what fits the budget by the cost model, from a
 * ladder of strand counts (a quarter octave apart) so it stays put while
 * the cost moves a little. */
lod_level view_lod_plan(view_lod *l, lod_level full, uint32_t segments);
/* The level a refinement draws after `shown`: four times the segments, or
 * the full model once that is within a factor of two. */
lod_level view_lod_next(lod_level shown, lod_level full, uint32_t segments);
/* This frame's work. interacting: the artist is dragging, orbiting,
 * brushing or holding a widget now; changed: what the view shows is not
 * what was drawn (the camera, the strands, a setting). */
void view_lod_frame(view_lod *l, double now, int interacting, int changed, lod_level full, uint32_t segments, lod_frame *out);
/* The renderer's report of this frame: what it drew (segments, at step)
 * in draw_ms, the whole frame's frame_ms, and for a slice the level's
 * segment count and whether the level is now complete. */
void view_lod_drew(view_lod *l, const lod_frame *f, uint32_t segments, double draw_ms, double frame_ms, uint32_t level_total);

#endif
