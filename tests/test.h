/*
 * A minimal test harness: TEST functions registered in tests/main.c, CHECK
 * macros that record the first failure of a test and return from it. The
 * runner prints "N passed, N failed" last.
 */
#ifndef HAIR_TEST_H
#define HAIR_TEST_H

#include <hair/hair.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern int test__failed;
void test__fail(const char *file, int line, const char *fmt, ...);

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

/* A context on the heap, freed by test_ctx_free. */
typedef struct test_ctx {
    hair_ctx *ctx;
    void *mem;
} test_ctx;

hair_ctx *test_ctx_new(const hair_ctx_desc *desc); /* NULL desc = defaults */
void test_ctx_free(hair_ctx *ctx);
/* The built-in Table 1 model, updated. */
hair_ctx *test_ctx_example(uint64_t seed);
/* The built-in style with another strand count and segments, updated. */
hair_ctx *test_ctx_example_sized(uint64_t seed, uint32_t strands, uint32_t segments);
/* Path to ../shared/data style inputs, or NULL when absent. */
const char *test_data_dir(void);
/* R(theta) of a scalp contour: radius + offsets linear in theta between
 * theta_i = 2 pi i / HAIR_CONTOUR_SAMPLES (the reference for §4.2). */
double test_contour_R(const hair_scalp_contour *c, double theta);
/* The largest angle (rad) by which frame(user, t, f) -- f = point, T, N, B
 * -- turns its N away from N parallel-transported in double precision
 * along the frame's own tangents, over `steps` steps of t in [0, 1]. */
typedef void (*test_frame_fn)(void *user, float t, float f[12]);
double test_rmf_turn(test_frame_fn frame, void *user, int steps);
/* Distance and angle in [0, 2pi) of (u,v) from the contour's centre. */
void test_contour_polar(const hair_scalp_contour *c, double u, double v, double *d, double *theta);
/* A whole file in a malloc'd buffer (free() it), NULL when it cannot be read. */
unsigned char *test_read_whole_file(const char *path, size_t *n);

typedef void (*test_fn)(void);
typedef struct test_case {
    const char *name;
    test_fn fn;
} test_case;

#endif
