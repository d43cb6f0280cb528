/*
 * Vectors of 4 floats for the loops that make strands (strand.c) and GC
 * tables (gc.c): a strand's point as (x, y, z, 0), or one coordinate of 4
 * table rows. With gcc and clang they are the compilers' vector types, so
 * each operation is one SIMD instruction (SSE on x86-64, NEON on ARM)
 * whatever the optimiser makes of the loop around it; elsewhere a struct
 * of 4 floats. Every arithmetic operation is the same IEEE single-precision
 * operation on each lane (correctly rounded, square root included), and
 * with -ffp-contract=off, which the Makefile sets, no multiply and add are
 * fused, so both forms, any vector width and any compiler give the same
 * bits (HAIR_V4_SCALAR builds the struct form with any compiler, which
 * tests/check-compilers.sh compares). Never installed.
 */
#ifndef HAIR_V4_H
#define HAIR_V4_H

#include <math.h> /* sqrtf */
#include <string.h>

#if (defined(__GNUC__) || defined(__clang__)) && !defined(HAIR_V4_SCALAR)

typedef float hair__v4 __attribute__((vector_size(16)));
typedef int hair__v4i __attribute__((vector_size(16)));

#if defined(__SSE__)
#include <xmmintrin.h>
#elif defined(__aarch64__)
#include <arm_neon.h>
#endif

static inline hair__v4 hair__v4_load(const float *p)
{
    hair__v4 v;
    memcpy(&v, p, sizeof v);
    return v;
}

static inline void hair__v4_store(float *p, hair__v4 v)
{
    memcpy(p, &v, sizeof v);
}

static inline hair__v4 hair__v4_set(float x, float y, float z, float w)
{
    hair__v4 v = {x, y, z, w};
    return v;
}

static inline hair__v4 hair__v4_set1(float x)
{
    hair__v4 v = {x, x, x, x};
    return v;
}

static inline float hair__v4_get(hair__v4 v, int i) { return v[i]; }
static inline hair__v4 hair__v4_add(hair__v4 a, hair__v4 b) { return a + b; }
static inline hair__v4 hair__v4_sub(hair__v4 a, hair__v4 b) { return a - b; }
static inline hair__v4 hair__v4_mul(hair__v4 a, hair__v4 b) { return a * b; }
static inline hair__v4 hair__v4_div(hair__v4 a, hair__v4 b) { return a / b; }
static inline hair__v4 hair__v4_neg(hair__v4 a) { return -a; }

static inline hair__v4 hair__v4_sqrt(hair__v4 a)
{
#if defined(__SSE__)
    return (hair__v4)_mm_sqrt_ps((__m128)a);
#elif defined(__aarch64__)
    return (hair__v4)vsqrtq_f32((float32x4_t)a);
#else
    hair__v4 r = {sqrtf(a[0]), sqrtf(a[1]), sqrtf(a[2]), sqrtf(a[3])};
    return r;
#endif
}

/* Per lane: a > b ? x : y (y where either of a, b is NaN). */
static inline hair__v4 hair__v4_gt_select(hair__v4 a, hair__v4 b, hair__v4 x, hair__v4 y)
{
    const hair__v4i m = (hair__v4i)(a > b);
    return (hair__v4)(((hair__v4i)x & m) | ((hair__v4i)y & ~m));
}

/* Lanes i, j of a then k, l of b (each 0..3). */
#if defined(__clang__)
#define HAIR__V4_PICK(a, b, i, j, k, l) __builtin_shufflevector((a), (b), i, j, 4 + (k), 4 + (l))
#else
#define HAIR__V4_PICK(a, b, i, j, k, l) __builtin_shuffle((a), (b), (hair__v4i){i, j, 4 + (k), 4 + (l)})
#endif
/* Lanes (a_i, b_i, a_j, b_j). */
#if defined(__clang__)
#define HAIR__V4_ZIP(a, b, i, j) __builtin_shufflevector((a), (b), i, 4 + (i), j, 4 + (j))
#else
#define HAIR__V4_ZIP(a, b, i, j) __builtin_shuffle((a), (b), (hair__v4i){i, 4 + (i), j, 4 + (j)})
#endif

#else /* another compiler: the same operations lane by lane */

typedef struct hair__v4 {
    float v[4];
} hair__v4;

static inline hair__v4 hair__v4_load(const float *p)
{
    hair__v4 r;
    memcpy(r.v, p, sizeof r.v);
    return r;
}

static inline void hair__v4_store(float *p, hair__v4 v)
{
    memcpy(p, v.v, sizeof v.v);
}

static inline hair__v4 hair__v4_set(float x, float y, float z, float w)
{
    hair__v4 r;
    r.v[0] = x;
    r.v[1] = y;
    r.v[2] = z;
    r.v[3] = w;
    return r;
}

static inline hair__v4 hair__v4_set1(float x)
{
    return hair__v4_set(x, x, x, x);
}

static inline float hair__v4_get(hair__v4 v, int i) { return v.v[i]; }

#define HAIR__V4_LANEWISE(name, expr)                      \
    static inline hair__v4 name(hair__v4 a, hair__v4 b)    \
    {                                                      \
        int i;                                             \
        for (i = 0; i < 4; i++) a.v[i] = expr;             \
        return a;                                          \
    }
HAIR__V4_LANEWISE(hair__v4_add, a.v[i] + b.v[i])
HAIR__V4_LANEWISE(hair__v4_sub, a.v[i] - b.v[i])
HAIR__V4_LANEWISE(hair__v4_mul, a.v[i] * b.v[i])
HAIR__V4_LANEWISE(hair__v4_div, a.v[i] / b.v[i])
#undef HAIR__V4_LANEWISE

static inline hair__v4 hair__v4_neg(hair__v4 a)
{
    int i;
    for (i = 0; i < 4; i++) a.v[i] = -a.v[i];
    return a;
}

static inline hair__v4 hair__v4_sqrt(hair__v4 a)
{
    int i;
    for (i = 0; i < 4; i++) a.v[i] = sqrtf(a.v[i]);
    return a;
}

static inline hair__v4 hair__v4_gt_select(hair__v4 a, hair__v4 b, hair__v4 x, hair__v4 y)
{
    int i;
    for (i = 0; i < 4; i++) x.v[i] = a.v[i] > b.v[i] ? x.v[i] : y.v[i];
    return x;
}

static inline hair__v4 hair__v4_pick(hair__v4 a, hair__v4 b, int i, int j, int k, int l)
{
    return hair__v4_set(a.v[i], a.v[j], b.v[k], b.v[l]);
}
#define HAIR__V4_PICK(a, b, i, j, k, l) hair__v4_pick((a), (b), i, j, k, l)
#define HAIR__V4_ZIP(a, b, i, j) hair__v4_set((a).v[i], (b).v[i], (a).v[j], (b).v[j])

#endif

/* a + s (b - a): the linear interpolation every table lookup makes */
static inline hair__v4 hair__v4_lerp(hair__v4 a, hair__v4 b, hair__v4 s)
{
    return hair__v4_add(a, hair__v4_mul(s, hair__v4_sub(b, a)));
}

/* Rows to columns: lane i of v[r] becomes lane r of v[i]. */
static inline void hair__v4_transpose(hair__v4 v[4])
{
    const hair__v4 t0 = HAIR__V4_ZIP(v[0], v[1], 0, 1), t1 = HAIR__V4_ZIP(v[0], v[1], 2, 3);
    const hair__v4 t2 = HAIR__V4_ZIP(v[2], v[3], 0, 1), t3 = HAIR__V4_ZIP(v[2], v[3], 2, 3);
    v[0] = HAIR__V4_PICK(t0, t2, 0, 1, 0, 1);
    v[1] = HAIR__V4_PICK(t0, t2, 2, 3, 2, 3);
    v[2] = HAIR__V4_PICK(t1, t3, 0, 1, 0, 1);
    v[3] = HAIR__V4_PICK(t1, t3, 2, 3, 2, 3);
}

#endif /* HAIR_V4_H */
