/*
 * Private declarations shared by the fitter's files: the state of a fit in
 * caller memory (fit.c), the input strands (fit_strands.c), the scalp
 * fitted to their roots (fit_scalp.c), the clustering into a tree
 * (fit_cluster.c), the GC fit of one cluster (fit_gc.c) and the error
 * report (fit_report.c). Never installed.
 */
#ifndef HAIR_FIT_H
#define HAIR_FIT_H

#include "context.h"
#include "curve.h"
#include "geom.h"
#include "gc.h"
#include "journal.h"
#include "scalp.h"
#include "strand.h"
#include "tree.h"
#include "trig.h"
#include "vec.h"

#define FIT__NONE 0xFFFFFFFFu
/* A root this far from the scalp, over the median strand length, is
 * counted as far in the report (hair_fit_report.far_roots). */
#define FIT__FAR_ROOT 0.1f
#define FIT__MAX_STRANDS (1u << 22)
/* The largest k of a split, and of the root clusters. */
#define FIT__MAX_SPLIT 64u
/* A skeleton's dense table: rows per control interval. */
#define FIT__ROWS 16u
#define FIT__MAX_ROWS (FIT__ROWS * (HAIR_MAX_CONTROL_POINTS - 1) + 1)
/* Samples per control interval of a strand resampled by arc length, once
 * (fit_strands.c): its least-squares control points, where it meets the
 * skeleton's planes, the cluster's mean curve and the error estimate all
 * read them. */
#define FIT__SAMPLES 4u
#define FIT__MAX_SAMPLES (FIT__SAMPLES * (HAIR_MAX_CONTROL_POINTS - 1) + 1)

/* ---- fit_strands.c: the input, read where it lies ------------------------ */

/* A strand of the input: its polyline in caller memory. */
typedef struct hair__fit_line {
    const float *p; /* 3 floats a vertex */
    uint32_t n;     /* vertices */
} hair__fit_line;

/* Status of input strand i (HAIR_FIT_*) and, when fine, its length. */
uint32_t hair__fit_check_line(const hair__fit_line *l, float *length);
/* The point at arc length s (clamped to [0, length]) by a walk from the
 * start; *seg and *at carry a walk forward between calls (start at 0). */
void hair__fit_walk(const hair__fit_line *l, float s, uint32_t *seg, float *at, float out[3]);
/* count points evenly spaced by arc length, first and last vertex
 * included (count >= 2), into out (3 floats each). */
void hair__fit_resample(const hair__fit_line *l, float length, uint32_t count, float *out);

/* ---- the state of a fit ---------------------------------------------------- */

/* One strand being fitted. */
typedef struct hair__fit_strand {
    uint32_t input;      /* index of the input strand */
    uint32_t node;       /* the leaf it is in */
    float length;        /* cm */
    float uv[2];         /* its root on the scalp */
    float scalp[3];      /* S(u, v) */
    float root_distance; /* |root - S(u, v)| */
    float eta, r, theta; /* in the leaf's GC */
    float err;           /* mean distance of its regeneration, cm */
} hair__fit_strand;

#define FIT__NODE_SPLIT 1u    /* split into children */
#define FIT__NODE_FINAL 2u    /* will not be split (too few strands or no split found) */

typedef struct hair__fit_node {
    uint32_t parent, first_child, next_sibling, depth;
    uint32_t first, count; /* its strands: members[first .. first+count) */
    uint32_t flags;
    float err_sum, err_max; /* over its strands as a leaf */
    hair__scalp_contour contour;
    hair_gc gc;
} hair__fit_node;

#define FIT__PH_STRANDS 0
#define FIT__PH_SCALP 1
#define FIT__PH_UV 2
#define FIT__PH_ROOTS 3
#define FIT__PH_BUILD 4
#define FIT__PH_REFINE 5
#define FIT__PH_DONE 6
#define FIT__PH_FAILED 7

/* A split under way: k-means iterations are steps of their own. */
typedef struct hair__fit_split {
    uint32_t node;        /* FIT__NONE: the root clusters */
    uint32_t k;
    uint32_t iteration;
    uint32_t first, count; /* the strands split (members[first ..]) */
    uint32_t depth;        /* of the clusters it makes */
    uint32_t mode;         /* FIT__SPLIT_* */
} hair__fit_split;

/* How a split groups the strands: k-means on their shapes (each strand's
 * least-squares control points, its root weighted in); the k - 1 strands of
 * largest error each alone and the rest together; k-means on the roots'
 * (u, v) alone. */
#define FIT__SPLIT_SHAPE 0u
#define FIT__SPLIT_OUTLIERS 1u
#define FIT__SPLIT_UV 2u
/* The ways each leaf's split is tried (fit.c). */
#define FIT__CANDIDATES 2u

struct hair_fit_job {
    uint32_t magic;
    hair_fit_desc d;           /* resolved */
    uint32_t K, segments, dims; /* dims = 3K: a strand's feature vector */
    uint32_t input_count;
    const float *positions;    /* the input, in caller memory */
    const uint32_t *first_point;
    const hair_mesh *head;
    int32_t phase;
    hair_result failure;
    char message[HAIR__MESSAGE_BYTES];
    uint32_t cursor;           /* progress within the phase */
    float progress;
    hair__rng rng;

    /* strands */
    uint32_t *status;          /* per input strand: HAIR_FIT_* */
    float *input_length;       /* per input strand */
    float *input_uv;           /* per input strand: 2 */
    float *input_distance;     /* per input strand */
    uint32_t count;            /* strands kept */
    hair__fit_strand *strands;      /* count of them */
    float *features;           /* dims per kept strand: least-squares control points */
    float *sampled;            /* 3 x samples per kept strand: resampled by arc length */
    uint32_t *members;         /* strand indices, each node's a range */
    uint32_t *labels;          /* per strand during a split */
    uint32_t *scratch_u32;     /* per strand */
    float mean_length, median_length, tolerance, max_root_distance;

    /* scalp */
    uint32_t grid;             /* control points a side */
    float scalp[HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID * 3];
    float sphere_c[3], sphere_r;
    int32_t planar;
    float pole[3], e1[3], e2[3]; /* the map's frame */
    float map_center[2], map_half; /* the (u, v) square in map units */
    int32_t concentric;        /* a wide cap: the disc of radius map_half about the
                                  pole mapped onto the square (Shirley-Chiu) */

    /* tree */
    hair__fit_node *nodes;
    uint32_t *node_order, *node_slot; /* node_cap each: the pre-order and the
                                         context's slot of each node */
    uint32_t node_cap, node_count;
    uint32_t budget;           /* leaves allowed */
    uint32_t leaves;
    uint32_t roots_made;
    uint32_t fit_queue_first;  /* nodes from here on are still to be fitted */
    hair__fit_split split;
    int32_t split_open;
    float *centroids;          /* FIT__MAX_SPLIT * dims */
    uint32_t *sizes;           /* FIT__MAX_SPLIT */
    uint32_t work_units_done;
    /* the split of one leaf tried in each way, the best kept (fit.c) */
    int32_t cand_open;
    uint32_t cand_node, cand_k, cand_outliers, cand_index, cand_before, cand_best_made;
    float cand_best_gain;
    hair__fit_node *cand_nodes;        /* FIT__MAX_SPLIT: the best's children */
    uint32_t *cand_members;            /* the leaf's members in the best's order */
    hair__fit_strand *cand_strands;    /* their values in the best's children */

    /* a curve's least squares through its samples, the same for a strand
     * and a cluster's mean curve (fit_gc.c) */
    uint32_t samples;          /* per strand: FIT__SAMPLES (K - 1) + 1 */
    float *lsq;                /* (K-1) x samples: P[1..K-1] = lsq * (y - w0 P0) */
    float *lsq_w0;             /* samples: weight of P0 at each sample */
    float error_weights[5 * FIT__MAX_SAMPLES];
    /* scratch of one GC fit, sized for the largest cluster */
    float *rows;               /* a skeleton's dense table: FIT__MAX_ROWS x 9 */
    float *obs;                /* per strand (K-1) x 2 offsets */
    unsigned char *obs_valid;  /* per strand (K-1) */
    float *obs_phi;            /* per strand (K-1): the offsets' angles */
    float *rho;                /* per strand 2: theta and r during a GC fit */
    float *report_scratch;     /* per strand (percentiles) */
    float *grid_scratch;       /* the scalp's least squares: 10 x grid^2 */
    float *grid_normal;        /* its W^T W, banded: grid^2 x FIT__GRID_BAND^2 */
    float *vertex_scratch;     /* the most vertices of a strand, x 2 */
    uint32_t max_vertices;
};

/* A root's patch weights span 4 x 4 grid points, so W^T W couples a point
 * with those up to 3 away in each direction. */
#define FIT__GRID_BAND 7u

#define FIT__MAGIC 0x54494648u /* "HFIT" */

/* Ends the fit with code and a message (hair_fit_message): the one
 * formatter, hair__fail, writes it. */
hair_result hair__fit_failed(hair_fit_job *f, hair_result code);
#define hair__fit_fail(f, code, ...) hair__fit_failed((f), hair__fail((f)->message, sizeof (f)->message, (code), __VA_ARGS__))

/* ---- fit_scalp.c ------------------------------------------------------------ */

/* The scalp grid: from the roots (a sphere or plane through them, mapped
 * so that (u, v) distances follow distances on it), projected onto the
 * head when there is one. */
void hair__fit_scalp_grid(hair_fit_job *f);
/* (u, v) and distance of input strand i's root on the grid. */
void hair__fit_scalp_uv(const hair_fit_job *f, const float root[3], float uv[2], float *distance);

/* ---- fit_cluster.c ------------------------------------------------------------ */

/* Starts a split of members[first .. first+count) into k clusters the way
 * mode says (FIT__SPLIT_*). */
void hair__fit_split_begin(hair_fit_job *f, uint32_t node, uint32_t first, uint32_t count, uint32_t k, uint32_t depth, uint32_t mode);
/* How many of node's strands a split should set apart as outliers (their
 * error dominating the node's), at most k - 1; 0 for a k-means split. */
uint32_t hair__fit_outliers(hair_fit_job *f, uint32_t node, uint32_t k);
/* One step of the open split; returns 1 when it is done (its clusters are
 * nodes, to be fitted), 0 when more steps are needed. *cost: units. */
int hair__fit_split_step(hair_fit_job *f, uint32_t *cost);
/* FINDOWNEROFHAIRSTRAND on the fit's own tree (for its checks). */
uint32_t hair__fit_find_leaf(const hair_fit_job *f, float u, float v);

/* ---- fit_gc.c ---------------------------------------------------------------- */

/* Precomputes the least-squares solves shared by every cluster. */
void hair__fit_gc_setup(hair_fit_job *f);
/* A strand's own least-squares control points (its feature vector) from
 * its samples. */
void hair__fit_strand_features(const hair_fit_job *f, const float *sampled, float *out);
/* Fits node's GC to its strands (and their eta, r, theta, err): quickly
 * (a cluster on the tree's way down), or in full (a leaf of the result). */
void hair__fit_gc_fit(hair_fit_job *f, uint32_t node, int full);

/* The k-th smallest of a[0..n) (reorders a). */
float hair__fit_select(float *a, uint32_t n, uint32_t k);

/* ---- fit_report.c -------------------------------------------------------------- */

/* The report of the fitted model in ctx (updated). */
void hair__fit_report(hair_fit_job *f, hair_ctx *ctx, const uint32_t *slot_of_node, hair_fit_report *report);

/* The samples of kept strand s. */
static inline const float *hair__fit_sampled(const hair_fit_job *f, uint32_t s)
{
    return f->sampled + 3 * (size_t)s * f->samples;
}

/* The input line of input strand i. */
static inline hair__fit_line hair__fit_line_of(const hair_fit_job *f, uint32_t input)
{
    hair__fit_line l;
    l.p = f->positions + 3 * (size_t)f->first_point[input];
    l.n = f->first_point[input + 1] - f->first_point[input];
    return l;
}

#endif /* HAIR_FIT_H */
