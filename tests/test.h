/*
 * A minimal test harness: test functions listed in each file's table
 * (tests/suites.h names the tables), CHECK macros that record the first
 * failure of a test and return from it, SKIP for a test whose inputs are
 * absent. The runner (tests/main.c) prints "N passed, N failed, N skipped"
 * last; with HAIR_TEST_NO_SKIP=1 in the environment a skip is a failure.
 * The helpers are in tests/support.c and the references in
 * tests/reference.c.
 */
#ifndef HAIR_TEST_H
#define HAIR_TEST_H

#include <hair/hair.h>

/* In the debug layout (HAIR_DEBUG_GUARDS, make test's sanitizer build)
 * every call that takes a hair_ctx * is followed by a check of the
 * context's guard words: one that a call overwrote fails the running test
 * by name and stops the run (the context's memory is corrupt). */
#ifdef HAIR_DEBUG_GUARDS
hair_result test_guards_result(hair_result r, const hair_ctx *ctx, const char *call, const char *file, int line);
void test_guards_after(const hair_ctx *ctx, const char *call, const char *file, int line);
#include "guarded_calls.h"
#endif

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern int test__failed;
void test__fail(const char *file, int line, const char *fmt, ...);
/* Stops the run, naming the running test, when a guard word of ctx is
 * broken (never without HAIR_DEBUG_GUARDS); the runner checks every
 * context of test_ctx_new when its test ends. */
void test__check_guards(const hair_ctx *ctx, const char *call, const char *file, int line);
void test__skip(const char *fmt, ...);

#define CHECK(cond)                                                   \
    do {                                                              \
        if (!(cond)) {                                                \
            test__fail(__FILE__, __LINE__, "CHECK(%s)", #cond);       \
            return;                                                   \
        }                                                             \
    } while (0)

#define CHECK_MSG(cond, ...)                                          \
    do {                                                              \
        if (!(cond)) {                                                \
            test__fail(__FILE__, __LINE__, __VA_ARGS__);              \
            return;                                                   \
        }                                                             \
    } while (0)

#define CHECK_OK(expr)                                                \
    do {                                                              \
        hair_result check_r_ = (expr);                                \
        if (check_r_ != HAIR_OK) {                                    \
            test__fail(__FILE__, __LINE__, "%s returned %s", #expr,   \
                       hair_result_str(check_r_));                    \
            return;                                                   \
        }                                                             \
    } while (0)

#define CHECK_NEAR(a, b, tol)                                         \
    do {                                                              \
        double check_a_ = (a), check_b_ = (b);                        \
        if (!(fabs(check_a_ - check_b_) <= (tol))) {                  \
            test__fail(__FILE__, __LINE__, "%s = %.9g, %s = %.9g, tolerance %g", #a, \
                       check_a_, #b, check_b_, (double)(tol));        \
            return;                                                   \
        }                                                             \
    } while (0)

/* Ends the test as skipped (not passed), the reason printed. */
#define SKIP(...)                                                     \
    do {                                                              \
        test__skip(__VA_ARGS__);                                      \
        return;                                                       \
    } while (0)

/* Sets dir to the shared data directory, or skips the test without it. */
#define REQUIRE_DATA(dir)                                             \
    do {                                                              \
        (dir) = test_data_dir();                                      \
        if (!(dir)) SKIP("no shared data (../shared/data, or HAIR_DATA_DIR)");     \
    } while (0)

/* ---- tests/support.c: contexts, the shared data, files ---------------- */

/* A context on the heap, freed by test_ctx_free. */
typedef struct test_ctx {
    hair_ctx *ctx;
    void *mem;
} test_ctx;

hair_ctx *test_ctx_new(const hair_ctx_desc *desc); /* NULL desc = defaults */
void test_ctx_free(hair_ctx *ctx);
/* Frees every context still live (the runner, after each test). */
void test_ctx_free_all(void);
/* The built-in Table 1 model, updated. */
hair_ctx *test_ctx_example(uint64_t seed);
/* The built-in style with another strand count and segments, updated. */
hair_ctx *test_ctx_example_sized(uint64_t seed, uint32_t strands, uint32_t segments);
/* A root cluster with a round contour at (u, v), appendix A's straight
 * skeleton (HAIR_ROOT_STRAIGHT); id 0 when it fails. */
hair_cluster test_root_at(hair_ctx *ctx, float u, float v, float radius, float length);
/* A small built-in model, updated: `roots` roots of `children` children,
 * in a context of room for 4 x strands and 256 clusters (or more). */
hair_ctx *test_ctx_small(uint64_t seed, uint32_t roots, uint32_t children, uint32_t strands, uint32_t segments);
/* Little-endian words and the model file's CRC-32 (IEEE), for tests that
 * edit saved bytes. */
uint32_t test_rd32(const unsigned char *p);
void test_wr32(unsigned char *p, uint32_t v);
uint32_t test_crc32(const unsigned char *p, size_t n);
/* A flat 12 x 12 cm scalp in the plane y = height, centred on the y axis,
 * its normal +y (or -y with down); HAIR_OK or the scalp call's code. */
hair_result test_flat_scalp(hair_ctx *ctx, float height, int down);
/* Path to the shared data (HAIR_DATA_DIR, else ../shared/data or
 * ../../shared/data), or NULL when absent: use REQUIRE_DATA. */
const char *test_data_dir(void);
/* A whole file in a malloc'd buffer (free() it), NULL when it cannot be read. */
unsigned char *test_read_whole_file(const char *path, size_t *n);
/* A uniform float in [lo, hi) from a 64-bit LCG state (print the seed). */
float test_rand_in(uint64_t *s, float lo, float hi);
/* Hair grows from the scalp (eq. 5, §4.2): the largest distance (cm) of a
 * strand's first vertex from S(u,v) at its root (the last update's
 * strands), and of a cluster's control point 0 from S at its contour's
 * centre. */
double test_strand_roots_off_scalp(const hair_ctx *ctx);
double test_cluster_roots_off_scalp(const hair_ctx *ctx);

/* ---- tests/reference.c: the paper's formulas in double precision ------- */

/* R(theta) of a scalp contour: radius + offsets linear in theta between
 * theta_i = 2 pi i / HAIR_CONTOUR_SAMPLES (the reference for §4.2). */
double test_contour_R(const hair_scalp_contour *c, double theta);
/* Distance and angle in [0, 2pi) of (u,v) from the contour's centre. */
void test_contour_polar(const hair_scalp_contour *c, double u, double v, double *d, double *theta);
/* The largest angle (rad) by which frame(user, t, f) -- f = point, T, N, B
 * -- turns its N away from N parallel-transported in double precision
 * along the frame's own tangents, over `steps` steps of t in [0, 1]. */
typedef void (*test_frame_fn)(void *user, float t, float f[12]);
double test_rmf_turn(test_frame_fn frame, void *user, int steps);

/* A brush stroke (hair_brush_begin, steps + 1 samples, hair_brush_end):
 * world-point centres from `from` to `to`, each sample's drag the step
 * between centres; a failed sample cancels the stroke. */
hair_result test_brush_stroke(hair_ctx *ctx, const hair_brush_desc *d, const float from[3], const float to[3], int steps, float radius);

/* ---- the tables of tests (tests/suites.h) ------------------------------ */

typedef void (*test_fn)(void);
typedef struct test_case {
    const char *name;
    test_fn fn;
} test_case;

#endif
