/*
 * The scalar reference update: the same strands libhair's update makes
 * (paper §4.3: eq. 5 at the root, eq. 4 at the other spline control points,
 * Catmull-Rom resampling, then the curls that wind the strands at each
 * vertex's own t), written the straightforward way, one strand and one
 * point at a time, so that the bench can report the library's update as a
 * ratio to it, timed in the same run on the same machine. Frizz is not in
 * it (no built-in style has any).
 *
 * ref_model_load reads the model through the public API only (the GCs of
 * the leaves, each strand's owner, r, theta, eta and root, the curls of the
 * leaves and their ancestors) and makes each GC's rotation-minimizing
 * frames once, as the library keeps them stored
 * between updates; ref_update is the part that is timed. Its strands match
 * the library's within REF_TOLERANCE_CM, REF_CURLED_TOLERANCE_CM when
 * curled (the library tabulates each GC at 8 samples a control interval,
 * the reference evaluates eq. 4 and the curls exactly): tests/test_bench.c
 * checks it.
 */
#ifndef HAIR_BENCH_REFERENCE_UPDATE_H
#define HAIR_BENCH_REFERENCE_UPDATE_H

#include <hair/hair.h>

/* Largest distance between a reference vertex and the library's: the
 * library's table interpolation (test_strand bounds it, 0.6 mm on the
 * Table 1 style); under curls, whose axes the library reads from a table
 * too, three times as much. */
#define REF_TOLERANCE_CM 0.05
#define REF_CURLED_TOLERANCE_CM 0.15

/* One cluster's GC as the reference evaluates it. */
typedef struct ref_shape {
    hair_gc gc;
    /* rotation-minimizing frames at REF_SUBSTEPS per control interval:
     * point, unit tangent, normal */
    float frames[(HAIR_MAX_CONTROL_POINTS - 1) * 4 + 1][9];
} ref_shape;

/* A curled cluster: its GC and its curl. */
typedef struct ref_curl {
    ref_shape shape;
    hair_curl_desc curl;
    uint32_t cluster; /* its handle's id */
} ref_curl;

/* A leaf: its GC, and the curls that wind its strands, innermost first
 * (indices into ref_model.curls). */
typedef struct ref_leaf {
    ref_shape shape;
    int curl_count;
    uint32_t curl_of[HAIR_MAX_DEPTH];
} ref_leaf;

typedef struct ref_model {
    uint32_t K, segments, strand_count, leaf_count, curl_count;
    ref_leaf *leaves;
    ref_curl *curls;
    uint32_t *leaf_of; /* per strand */
    float *r, *theta, *eta, *root; /* per strand; root 3 floats */
} ref_model;

/* Reads ctx's strands (after an update) into m; 0 on success, -1 when
 * memory runs out. */
int ref_model_load(ref_model *m, const hair_ctx *ctx);
void ref_model_free(ref_model *m);
/* Strands [first, first + count) into out, laid out as the library's
 * buffer ((segments + 1) xyz vertices a strand, out pointing at strand 0). */
void ref_update(const ref_model *m, uint32_t first, uint32_t count, float *out);

#endif
