/*
 * Private declarations shared by libhair's source files. Never installed.
 * Names are hair__ (two underscores); nothing here is part of the ABI.
 */
#ifndef HAIR_INTERNAL_H
#define HAIR_INTERNAL_H

#include "hair/hair.h"

#include <stdarg.h>
#include <string.h>
#include <math.h> /* sqrtf, isfinite only: no transcendental function */

#ifndef HAIR_ASSERT
#define HAIR_ASSERT(c) ((void)0)
#endif

#define HAIR__NONE 0xFFFFFFFFu
#define HAIR__MAGIC 0x52494148u /* "HAIR" */
#define HAIR__PI 3.14159265358979323846f
#define HAIR__TWO_PI 6.28318530717958647692f
#define HAIR__ALIGN 64
#define HAIR__MESSAGE_BYTES 256
#define HAIR__CS HAIR_CONTOUR_SAMPLES

/* Samples of a cluster's tabulated GC per control-point interval (§8).
 * The table lives on the stack of hair_update_range: at most
 * HAIR__TABLE_MAX_SAMPLES * HAIR__TABLE_STRIDE floats. */
#define HAIR__TABLE_PER_INTERVAL 8
#define HAIR__TABLE_MAX_SAMPLES (HAIR__TABLE_PER_INTERVAL * (HAIR_MAX_CONTROL_POINTS - 1) + 1)
/* Per table sample: Catmull-Rom window start, 4 weights for C(t), 4 for
 * C'(t), control interval and fraction for the linear terms (gc.c). */
#define HAIR__TW_ROW 12
/* Floats of one table sample: C(t), U(t), V(t), each padded to 4 so the
 * strand loop works on 4-float vectors (see gc.c, strand.c). */
#define HAIR__TABLE_STRIDE 12

/* ---- small vector helpers --------------------------------------------- */

static inline float hair__dot3(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void hair__cross3(const float a[3], const float b[3], float out[3])
{
    float x = a[1] * b[2] - a[2] * b[1];
    float y = a[2] * b[0] - a[0] * b[2];
    float z = a[0] * b[1] - a[1] * b[0];
    out[0] = x; out[1] = y; out[2] = z;
}

/* |a - b|^2 */
static inline float hair__dist2(const float a[3], const float b[3])
{
    const float x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return x * x + y * y + z * z;
}

/* Normalises v in place; returns its former length (v unchanged if 0). */
static inline float hair__normalize3(float v[3])
{
    float len = sqrtf(hair__dot3(v, v));
    if (len > 0) { v[0] /= len; v[1] /= len; v[2] /= len; }
    return len;
}

/* ---- core.c --------------------------------------------------------- */

typedef struct hair__rng {
    uint64_t state;
    uint64_t inc;
} hair__rng;

void hair__rng_seed(hair__rng *rng, uint64_t seed);
uint32_t hair__rng_u32(hair__rng *rng);
float hair__rng_unit(hair__rng *rng); /* [0,1) */
uint64_t hair__mix64(uint64_t x);     /* splitmix64 finaliser */
float hair__hash_unit(uint64_t seed, uint64_t index); /* [0,1), stateless */

/* Formats into ctx->message and returns code. Supports %s %d %u %g %x. */
hair_result hair__fail(hair_ctx *ctx, hair_result code, const char *fmt, ...);
void hair__format(char *out, size_t cap, const char *fmt, va_list ap);
void hair__format_to(char *out, size_t cap, const char *fmt, ...);

int hair__finite(float x);
int hair__finite_n(const float *x, uint32_t n);

/* ---- tree nodes ------------------------------------------------------ */

#define HAIR__NODE_ALIVE 1u
#define HAIR__NODE_DIRTY 2u  /* strands of this leaf must be regenerated */
/* The stored frames are older than the skeleton: a follower moved by an
 * edit step keeps them so until the update, whose ranges write them in
 * parallel (a leaf's while tabulating it, strand.c); readers in between use
 * hair__frames_get. Always set together with HAIR__NODE_DIRTY. */
#define HAIR__NODE_FRAMES_STALE 4u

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
    uint32_t journal_stamp; /* serial of the undo record that saved this slot */
} hair__node;

/* Context scalars an undo record restores with the slots. */
typedef struct hair__scalars {
    uint32_t first_root;
    uint32_t free_head;
    uint32_t live;
    uint32_t pad;
    hair__rng rng;
} hair__scalars;

#define HAIR__REC_TOPOLOGY 1u /* the tree changed: reassign owners after undo */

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

/* ---- the context ------------------------------------------------------ */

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
    uint32_t *tmp_owner; /* per sample, during assignment */
    float *tmp_r, *tmp_theta;
    /* per output strand, sorted by owner */
    uint32_t *out_sample;
    uint32_t *out_owner;
    float *out_root;  /* 3 per strand: S(u_h, v_h) */
    float *out_r, *out_cos, *out_sin, *out_theta, *out_eta;
    uint32_t *slot_map; /* max_clusters: old slot -> new slot while pasting */
    float *positions; /* owned * (segments+1) * 3 */
    float *resample;  /* (segments+1) rows of 4 broadcast Catmull-Rom weights */
    uint32_t resample_runs[3 * HAIR_MAX_CONTROL_POINTS]; /* first point, first and end vertex */
    uint32_t resample_run_count;
    float *table_weights; /* table_samples rows of HAIR__TW_ROW (gc.c) */

    /* undo journal (journal.c) */
    unsigned char *journal;
    size_t journal_bytes, journal_used, journal_pos, journal_open_at;
    uint32_t journal_serial, journal_undo_count, journal_redo_count;
    int32_t journal_open, journal_overflow, journal_lost, journal_suspended;

    /* the open edit (edit.c, bind.c) */
    int32_t edit_open;
    uint32_t edit_slot, edit_point;
    hair_edit_desc edit_desc;
    hair_gc edit_gc0;         /* the edited cluster at hair_edit_begin */
    hair_gc bind_cross_section; /* the cluster bound to, when its followers were bound */
    uint32_t bound_count;     /* clusters bound to it */
    uint32_t change_serial;   /* bumped by every change of the model */
    uint32_t bind_cache_id;   /* handle whose followers ctx->bound holds, valid */
    uint32_t bind_cache_serial; /* while change_serial still equals this */
    uint32_t *bound_slots;    /* max_clusters */
    hair__bound *bound;       /* max_clusters * (K + 1): control points, then the tip of normal0 */

    int32_t owners_dirty; /* tree or strand set changed: reassign */
    int32_t roots_dirty;  /* scalp or count changed: resample roots */
    int32_t update_open;  /* between prepare and finish */
    int32_t update_changes; /* the open update regenerates something */
    uint32_t update_serial; /* updates that changed the strand buffer */
    /* head collision (cpt.c, issue 4): caller-owned, read-only */
    const struct hair_cpt *collider;
    uint32_t collision_flags; /* HAIR_COLLIDE_* */
    char message[HAIR__MESSAGE_BYTES];
};

/* ---- example.c, gallery.c: the built-in styles ----------------------- */

#define HAIR__HEAD_RADIUS 9.0f /* the default scalp's sphere */
#define HAIR__EXAMPLE_MAX_ROOTS 400 /* hair_example_desc.roots */
void hair__example_hang(const hair_ctx *ctx, hair_gc *g, float length, float droop, float clearance, const float gravity[3]);
/* Reshapes a root of the example (laid out at scalp (u, v), hanging) for a style. */
void hair__style_root(hair_ctx *ctx, int32_t style, hair_gc *g, float u, float v);
/* Edits the built tree into the style. */
hair_result hair__style_finish(hair_ctx *ctx, int32_t style);

/* ---- trig.c ----------------------------------------------------------- */

/* Fast paths for angles already reduced to [-4pi, 4pi] and similar. */
void hair__sincos(float x, float *s, float *c);

/* ---- curve.c: uniform Catmull-Rom curves and frames (§4.1) ------------ */

/* Rotation-minimizing frames are stored at HAIR__RMF_SUBSTEPS substeps per
 * control interval: position, unit tangent and normal (9 floats) each. */
#define HAIR__RMF_SUBSTEPS 4
#define HAIR__FRAME_FLOATS 9
static inline uint32_t hair__frame_count(uint32_t K)
{
    return (K - 1) * HAIR__RMF_SUBSTEPS + 1;
}
static inline const float *hair__frames_of(const hair_ctx *ctx, uint32_t slot)
{
    return ctx->frames + (size_t)slot * hair__frame_count(ctx->K) * HAIR__FRAME_FLOATS;
}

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

/* ---- gc.c: generalized cylinders (§4.1, eq. 4) ------------------------ */

/* R(theta) of one contour (radius + offsets linear in theta). */
float hair__contour_radius(float radius, const float *offsets, float theta);
/* Recomputes slot's stored frames (and marks them current). */
void hair__gc_frames(hair_ctx *ctx, uint32_t slot);
/* The frames of slot's skeleton as it is now into frames (flags untouched). */
void hair__gc_compute_frames(const hair_ctx *ctx, uint32_t slot, float *frames);
/* Slot's frames as its skeleton is now: the stored ones, or when they are
 * stale computed into scratch (HAIR__FRAMES_MAX_FLOATS floats). */
#define HAIR__FRAMES_MAX_FLOATS (((HAIR_MAX_CONTROL_POINTS - 1) * HAIR__RMF_SUBSTEPS + 1) * HAIR__FRAME_FLOATS)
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
void hair__gc_table_weights(hair_ctx *ctx);
hair_result hair__gc_validate(hair_ctx *ctx, const hair_gc *gc, uint32_t K, const char *what);

/* ---- scalp.c (§4.2, appendix A) ---------------------------------------- */

void hair__scalp_eval(const hair_ctx *ctx, float u, float v, float pos[3], float du[3], float dv[3]);
void hair__scalp_default(hair_ctx *ctx);
float hair__scalp_contour_radius(const hair__scalp_contour *c, float theta);
void hair__scalp_contour_box(hair__scalp_contour *c);
/* World GC of a root cluster from its scalp contour (appendix A). */
void hair__gc_from_scalp(const hair_ctx *ctx, const hair__scalp_contour *sc, float length, hair_gc *gc);

/* ---- tree.c ------------------------------------------------------------ */

uint32_t hair__slot_of(const hair_ctx *ctx, hair_cluster c); /* HAIR__NONE if stale */
hair_cluster hair__handle_of(const hair_ctx *ctx, uint32_t slot);
hair_result hair__check_cluster(hair_ctx *ctx, hair_cluster c, uint32_t *slot);
/* Marks the leaves at or below slot dirty. */
void hair__mark_subtree_dirty(hair_ctx *ctx, uint32_t slot);
void hair__tree_reset(hair_ctx *ctx);

/* ---- owner.c (§4.3, §4.4, appendix B) ----------------------------------- */

/* Distance and angle of (u,v) from the contour's centre (eq. B.1). */
void hair__contour_polar(const hair__scalp_contour *c, float u, float v, float *dist, float *theta);
/* Inclusion test of appendix B, bounding box first. */
int hair__contour_contains(const hair__scalp_contour *c, float u, float v);
/* FINDOWNEROFHAIRSTRAND; returns the slot or HAIR__NONE. */
uint32_t hair__find_owner(const hair_ctx *ctx, float u, float v, float *r, float *theta);
void hair__sample_roots(hair_ctx *ctx);
void hair__assign_owners(hair_ctx *ctx);

/* ---- tree.c internals shared with edit.c ---------------------------------- */

uint32_t hair__slot_alloc(hair_ctx *ctx);
void hair__slot_release(hair_ctx *ctx, uint32_t s, int bump);
void hair__link_child(hair_ctx *ctx, uint32_t parent, uint32_t s); /* parent NONE: a root */
void hair__free_descendants(hair_ctx *ctx, uint32_t slot);
/* A byte allowed in a cluster name (tree.c). */
int hair__name_byte_ok(unsigned char b);
/* Clears temporary bindings whose binder is no longer alive (tree.c). */
void hair__drop_stale_binders(hair_ctx *ctx);
int hair__is_ancestor(const hair_ctx *ctx, uint32_t a, uint32_t d); /* a strictly above d */

/* ---- journal.c -------------------------------------------------------------- */

size_t hair__journal_image_bytes(uint32_t K);
/* HAIR_E_STATE with a message when an update or an edit is open. */
hair_result hair__check_idle(hair_ctx *ctx, const char *what);
void hair__journal_reset(hair_ctx *ctx);
/* Opens a record (or adds flags to the open one). */
void hair__journal_open(hair_ctx *ctx, uint32_t flags);
/* Saves slot into the open record before it changes (once per record). */
void hair__touch(hair_ctx *ctx, uint32_t slot);
void hair__journal_close(hair_ctx *ctx);
/* Drops the open record: the operation failed and restored itself. */
void hair__journal_discard(hair_ctx *ctx);
/* Restores the model from the open record and drops it; 0 if the record
 * cannot (no journal, or it overflowed). */
int hair__journal_revert(hair_ctx *ctx);

/* ---- bind.c (appendix C, §5.1) ------------------------------------------------ */

/* (r, theta, t) of p relative to the GC of slot. */
/* samples: the cluster's closest-point samples (hair__curve_samples), or
 * NULL to make them for this point alone. */
void hair__bind_point(const hair_ctx *ctx, uint32_t slot, const float *samples, const float p[3], hair__bound *out);
/* Binds a cluster's control points and the tip of its reference normal
 * (K + 1 points) to the GC of `to`; hair__follow puts them back on the
 * (changed) GC of `to`: points 1..K-1, point 0 too with move_root, and the
 * reference normal turned with it. */
void hair__bind_cluster(const hair_ctx *ctx, uint32_t to, const float *samples, uint32_t slot, hair__bound *b);
void hair__follow(const hair_ctx *ctx, uint32_t to, const hair__bound *b, int move_root, int offsets_hold, hair_gc *g);
/* Binds every cluster that follows slot (descendants and temporarily bound
 * clusters with their descendants) into ctx->bound. */
void hair__bind_followers(hair_ctx *ctx, uint32_t slot);
/* Moves the bound clusters to follow slot's current GC (update); their
 * control point 0 too when move_roots. */
void hair__update_followers(hair_ctx *ctx, uint32_t slot, int move_roots);

/* ---- order.c: level of detail shared by the render passes ------------------ */

int hair__lod_keep(const hair_ctx *ctx, const hair_lod *lod, uint32_t strand);
uint32_t hair__lod_step(const hair_lod *lod);

/* ---- strand.c (§4.3) ----------------------------------------------------- */

void hair__strands_resample_weights(hair_ctx *ctx);
void hair__strand_generate(const hair_ctx *ctx, uint32_t index, const float *tab, float *out);

#endif /* HAIR_INTERNAL_H */
