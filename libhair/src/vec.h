/*
 * Small 3-vector helpers shared by every layer above the base
 * (docs/architecture.md): inline, on float[3], no context.
 */
#ifndef HAIR_VEC_H
#define HAIR_VEC_H

#include <math.h> /* sqrtf */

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

#endif /* HAIR_VEC_H */
