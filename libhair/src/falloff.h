/*
 * The brushes' falloff curves (hair.h HAIR_FALLOFF_*): a brush's weight at
 * x = distance / radius, 1 at the centre, 0 at the rim and beyond. The
 * cluster brushes (brush.c) and the density brush (density.c) share it.
 * Never installed.
 */
#ifndef HAIR_FALLOFF_H
#define HAIR_FALLOFF_H

#include "base.h"

static inline float hair__falloff(int32_t curve, float x)
{
    if (!(x < 1)) return 0;
    if (x < 0) x = 0;
    switch (curve) {
    case HAIR_FALLOFF_LINEAR: return 1 - x;
    case HAIR_FALLOFF_SPHERE: return sqrtf(1 - x * x);
    case HAIR_FALLOFF_SHARP: return (1 - x) * (1 - x);
    case HAIR_FALLOFF_CONSTANT: return 1;
    default: return 1 - x * x * (3 - 2 * x);
    }
}

#endif /* HAIR_FALLOFF_H */
