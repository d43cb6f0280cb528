/*
 * The context layer (docs/architecture.md): the layout of struct hair_ctx,
 * the tree's node slots and the other records it holds, and the state
 * guard every call that changes the model passes first (state.c). The
 * pools the pointers below refer to are carved from the caller's block by
 * hair_ctx_init (context.c); each field names the file that owns it.
 * Geometry (mesh, CPT) and the importers sit below this layer and never
 * see a context. Never installed.
 */
#ifndef HAIR_CONTEXT_H
#define HAIR_CONTEXT_H

#include "base.h"

#define HAIR__MAGIC 0x52494148u /* "HAIR" */
#define HAIR__CS HAIR_CONTOUR_SAMPLES

/* ---- tree nodes ------------------------------------------------------ */

#define HAIR__NODE_ALIVE 1u
#define HAIR__NODE_DIRTY 2u  /* strands of this leaf must be regenerated */
/* The stored frames are older than the skeleton: a follower moved by an
 * edit step keeps them so until the update, whose ranges write them in
 * parallel (a leaf's while tabulating it, strand.c); readers in between use
 * hair__frames_get. Always set together with HAIR__NODE_DIRTY. */
#define HAIR__NODE_FRAMES_STALE 4u
/* Marks of the open brush stroke (brush.c), cleared when it closes: the
 * cluster has been brushed, or bound as a follower of one that has. */
#define HAIR__NODE_BRUSHED 8u
#define HAIR__NODE_BRUSH_FOLLOWS 16u
/* Restored by an undo or redo just now (journal.c), for the moment it
 * takes to mark the leaves below dirty. */
#define HAIR__NODE_RESTORED 32u

/* A cluster's curl (curl.c, §4.1's twist W and §5.1): turns of twist
 * about its axis rising from t = ramp to the tip, and a helix of `radius`
 * cm its axis itself winds, starting at angle `phase`. Not a GC parameter
 * sampled at the control points: the update and every query evaluate it
 * at their own t, so it winds as many turns as asked. turns = radius = 0:
 * no curl. */
typedef struct hair__curl {
    float turns;
    float phase;
    float ramp;
    float radius;
} hair__curl;

/* A cluster's own frizz (frizz.c): noise added to the strands below it at
 * generation. All zero (frequency 0): none of its own, the nearest
 * ancestor's applies. */
typedef struct hair__frizz {
    float amplitude; /* cm */
    float frequency; /* waves over a strand; > 0 for a frizz of its own */
    float ramp;      /* t where it begins */
    uint32_t seed;
} hair__frizz;

typedef struct hair__node {
    uint32_t generation;
    uint32_t flags;
    uint32_t parent; /* slot indices, HAIR__NONE for none */
    uint32_t first_child;
    uint32_t next_sibling;
    uint32_t prev_sibling;
    uint32_t depth;
    uint32_t children;
    uint32_t first_strand; /* owned strands in the sorted buffer */
    uint32_t strand_count;
    uint32_t temp_binder;   /* handle id of a temporary binder (§5.1), 0 for none */
    uint32_t has_color;     /* color is set (else inherited) */
    float color[3];
    char name[HAIR_MAX_NAME + 1]; /* the artist's name for it, "" for none */
    hair__curl curl;        /* its curl (curl.c), winding it and everything below it */
    hair__frizz frizz;      /* its own frizz (frizz.c) */
    uint32_t journal_stamp; /* serial of the undo record that saved this slot */
} hair__node;

/* Context scalars an undo record restores with the slots: the tree's
 * lists, the random state, the strand settings (hair_strands_configure
 * is an undo step too) and the number of partings. */
typedef struct hair__scalars {
    uint32_t first_root;
    uint32_t free_head;
    uint32_t live;
    uint32_t parting_count;
    hair__rng rng;
    hair_strand_desc strands;
} hair__scalars;

/* One point bound to the edited cluster (appendix C). */
typedef struct hair__bound {
    float r, theta, t;
    /* r R(theta,t) (cos th S_N(t), sin th S_B(t)) of eq. 4: the point's
     * offset along N(t) and B(t), which stays the same while the cluster it
     * is bound to keeps its contours, scales and twist (a move). Set by
     * hair__bind_followers. */
    float off_n, off_b;
} hair__bound;

/* A scalp-space contour with its bounding box (appendix B). */
typedef struct hair__scalp_contour {
    float center[2];
    float radius;
    float offsets[HAIR__CS];
    float box[4]; /* u0, v0, u1, v1 */
} hair__scalp_contour;

/* ---- scalp-space maps: the density map and partings ---------------------- */

/* The density map (density.c) is journaled in bands of rows: a stroke
 * saves only the bands it paints. */
#define HAIR__DENSITY_N HAIR_DENSITY_MAP_SIZE
#define HAIR__DENSITY_BAND_ROWS 4
#define HAIR__DENSITY_BANDS (HAIR__DENSITY_N / HAIR__DENSITY_BAND_ROWS)

/* A parting (parting.c): its polyline and bounding box in scalp space. */
typedef struct hair__parting {
    uint32_t points;
    uint32_t pad;
    float box[4]; /* u0, v0, u1, v1 */
    float uv[HAIR_MAX_PARTING_POINTS][2];
} hair__parting;

/* The root a density map thins away has this owner (owner.c): none, and
 * unlike HAIR__NONE (bald) it is no FINDOWNEROFHAIRSTRAND result. */
#define HAIR__THINNED 0xFFFFFFFEu

/* ---- the context ------------------------------------------------------ */

/* HAIR_DEBUG_GUARDS (a compile-time option; make test's sanitizer build
 * sets it): hair_ctx_size leaves HAIR__GUARD_BYTES of guard words after the
 * struct and after every pool, hair_ctx_init fills them and
 * hair__guards_check (context.c) finds any that a write past the end of a
 * pool changed, which no sanitizer can see inside the caller's block. */
#define HAIR__GUARD_BYTES 64
#define HAIR__GUARD_MAX 40

struct hair_ctx {
    uint32_t magic;
    hair_ctx_desc desc; /* resolved */
    uint32_t K;         /* control points per skeleton */
    uint32_t table_samples;
    hair__rng rng;
    uint64_t seed; /* the model's seed: strand roots and tip lengths */

    /* scalp (scalp.c) */
    uint32_t scalp_cols, scalp_rows;
    float scalp_points[HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID * 3];

    /* hair tree (tree.c): pools of max_clusters slots */
    hair__node *nodes;
    hair_gc *gcs;
    hair__scalp_contour *scalp_contours;
    float *frames; /* per slot hair__frame_count(K) substeps of C, T, N (rotation-minimizing) */
    uint32_t *stack; /* max_clusters entries for tree walks */
    /* per slot, the stamp of the last walk that listed it (tree.c's
     * hair__walk): no walk lists a cluster twice */
    uint32_t *visit;
    uint32_t visit_stamp;
    uint32_t first_root;
    uint32_t free_head; /* free slots linked through next_sibling */
    uint32_t live;

    /* strands (owner.c, strand.c) */
    hair_strand_desc strands;
    uint32_t sampled;    /* roots computed in the sample arrays */
    uint32_t owned;      /* output strands */
    /* clusters with stale frames and no strands (inner followers, leaves
     * without strands), listed by hair_update_prepare and spread over
     * [0, owned) so that the update's ranges make their frames too; a range
     * that writes a cluster's frames sets its frames_made byte, which only
     * hair_update_finish reads (strand.c) */
    uint32_t *frames_todo;
    uint32_t frames_todo_count;
    uint32_t frames_stale; /* some cluster's frames are stale (edit.c) */
    unsigned char *frames_made;
    float *sample_uv;    /* 2 per sample */
    float *sample_root;  /* 3 per sample: S(u_h, v_h) */
    float *sample_xi;    /* per sample: the U[0,1) draw behind eta */
    uint32_t *tmp_owner; /* per sample: its owner at the last assignment
                            (HAIR__THINNED: thinned by the density map) */
    float *tmp_r, *tmp_theta;
    /* per output strand, sorted by owner */
    uint32_t *out_sample;
    uint32_t *out_owner;
    float *out_root;  /* 3 per strand: S(u_h, v_h) */
    float *out_r, *out_cos, *out_sin, *out_theta, *out_eta;
    uint32_t *slot_map; /* max_clusters: old slot -> new slot while pasting;
                           a leaf's first strand before a reassignment (owner.c) */
    float *positions; /* owned * (segments+1) * 3 */
    float *resample;  /* (segments+1) rows of 4 broadcast Catmull-Rom weights */
    uint32_t resample_runs[3 * HAIR_MAX_CONTROL_POINTS]; /* first point, first and end vertex */
    uint32_t resample_run_count;
    uint32_t resample_segments; /* the segment count the weights are for */
    float *table_weights; /* HAIR__TW_ROW arrays of table_samples floats (gc.c) */

    /* the density map (density.c): HAIR__DENSITY_N^2 values, row by row;
     * the cells changed since the last assignment of owners (inclusive
     * cell ranges, valid while density_dirty), which only the roots near
     * them need; and the open stroke: each painted band's values at its
     * begin, and every cell's largest weight so far */
    float *density;
    int32_t density_dirty;
    uint32_t density_rect[4]; /* i0, j0, i1, j1 */
    uint32_t density_stamp[HAIR__DENSITY_BANDS]; /* journal serial that saved each band */
    int32_t density_stroke_open;
    uint32_t density_stroke_bands; /* bit b: band b is painted by the open stroke */
    hair_density_stroke_desc density_stroke;
    float *density_start;
    float *density_weight;

    /* partings (parting.c): [0, parting_count) in use */
    hair__parting *partings;
    uint32_t parting_count;
    uint32_t parting_stamp[HAIR_MAX_PARTINGS]; /* journal serial that saved each */

    /* undo journal (journal.c) */
    unsigned char *journal;
    size_t journal_bytes, journal_used, journal_pos, journal_open_at;
    uint32_t journal_serial, journal_undo_count, journal_redo_count;
    int32_t journal_open, journal_overflow, journal_lost, journal_suspended;

    /* the open edit and its followers' bindings (edit.c) */
    int32_t edit_open;
    uint32_t edit_slot, edit_point;
    hair_edit_desc edit_desc;
    hair_gc edit_gc0;         /* the edited cluster at hair_edit_begin */
    hair_gc bind_cross_section; /* the cluster bound to, when its followers were bound */
    uint32_t bound_count;     /* clusters bound to it */
    uint32_t change_serial;   /* bumped by every change of the model */
    uint32_t bind_cache_id;   /* handle whose followers ctx->bound holds, valid */
    uint32_t bind_cache_mirror; /* with the followers of this mirror after them (0: none) */
    uint32_t bind_cache_serial; /* while change_serial still equals this */
    /* a mirrored edit (hair_edit_desc.symmetry): the mirror's slot
     * (HAIR__NONE: none, edit_slot: its own), its begin state, and its
     * followers bound after the edited cluster's, bound_count on */
    uint32_t edit_mirror;
    hair_gc edit_mirror_gc0;
    hair_gc mirror_cross_section;
    uint32_t mirror_bound_count;
    uint32_t *bound_slots;    /* max_clusters */
    hair__bound *bound;       /* max_clusters * (K + 1): control points, then the tip of normal0 */

    /* the open brush stroke (brush.c): the clusters it brushed, first
     * touched first, each with the range of ctx->bound_slots / ctx->bound
     * its followers were bound in (brush_bound_at[i] .. brush_bound_at[i+1]) */
    int32_t brush_open;
    hair_brush_desc brush_desc;
    hair_brush_state brush_state;
    uint32_t brush_count;
    uint32_t *brush_slots;    /* max_clusters */
    uint32_t *brush_bound_at; /* max_clusters + 1 */
    float brush_ray[6];       /* the last sample's ray (a cut along a line) */
    int32_t brush_has_ray;
    /* a mirrored stroke (brush.c): each slot's mirror once looked up
     * (0 not yet, 1 none, else slot + 2), the sample that last changed it
     * as a pair, and the brushed clusters found without a mirror */
    uint32_t *brush_mirror;      /* max_clusters */
    uint32_t *brush_mirror_done; /* max_clusters */
    uint32_t *brush_unmirrored;  /* max_clusters */
    uint32_t brush_unmirrored_count;
    uint32_t brush_unmirrored_serial; /* change_serial when the stroke closed */

    int32_t owners_dirty; /* tree or strand set changed: reassign */
    int32_t owners_full;  /* the roots or the strand settings changed: the
                             reassignment regenerates every strand (else
                             only the leaves whose strands changed, owner.c) */
    int32_t roots_dirty;  /* scalp or count changed: resample roots */
    int32_t update_open;  /* between prepare and finish */
    int32_t update_changes; /* the open update regenerates something */
    uint32_t update_serial; /* updates that changed the strand buffer */
    /* explicit strand roots (roots.c): with root_count > 0 the strands'
     * roots are these instead of the sampled sequence (a fitted model) */
    uint32_t root_count;
    float *root_uv;       /* 2 per root */
    float *root_eta;      /* tip length factor */
    float *root_r;        /* (r, theta) in the GC of root_owner */
    float *root_theta;
    uint32_t *root_owner; /* handle id of the leaf (r, theta) belong to, 0 none */
    /* head collision, set by hair_collision_set (strand.c): the CPT is
     * caller-owned and only read, by the update's ranges and edit steps */
    const struct hair_cpt *collider;
    uint32_t collision_flags; /* HAIR_COLLIDE_* */
    char message[HAIR__MESSAGE_BYTES];
#ifdef HAIR_DEBUG_GUARDS
    /* the guard words after the struct and after every pool (context.c) */
    uint32_t guard_count;
    size_t guard_at[HAIR__GUARD_MAX]; /* byte offsets from the struct */
    const char *guard_after[HAIR__GUARD_MAX]; /* the pool each guard follows */
#endif
};

/* ---- the density map's changed cells ---------------------------------------------- */

/* Notes cells [i0, i1] x [j0, j1] of the density map changed (density.c,
 * and undo in journal.c): the next update thins the roots near them again. */
static inline void hair__density_note(hair_ctx *ctx, uint32_t i0, uint32_t j0, uint32_t i1, uint32_t j1)
{
    uint32_t *r = ctx->density_rect;
    if (!ctx->density_dirty) {
        r[0] = i0; r[1] = j0; r[2] = i1; r[3] = j1;
        ctx->density_dirty = 1;
        return;
    }
    if (i0 < r[0]) r[0] = i0;
    if (j0 < r[1]) r[1] = j0;
    if (i1 > r[2]) r[2] = i1;
    if (j1 > r[3]) r[3] = j1;
}

/* ---- the state guard (state.c) ------------------------------------------------ */

/* HAIR_E_STATE with a message naming `what` when an update or an edit is
 * open: every call that changes the model checks this first. */
hair_result hair__check_idle(hair_ctx *ctx, const char *what);

/* ---- guard words (context.c) ---------------------------------------------------- */

/* HAIR_OK when every guard word of ctx is intact (always without
 * HAIR_DEBUG_GUARDS); else HAIR_E_MEMORY with a message in msg naming the
 * pool the first broken guard follows and the first changed byte. */
hair_result hair__guards_check(const hair_ctx *ctx, char *msg, size_t cap);
/* 1 when the guards are built in (HAIR_DEBUG_GUARDS). */
int hair__guards_built(void);

#endif /* HAIR_CONTEXT_H */
