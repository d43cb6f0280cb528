/*
 * The density map (density.c, paper §4.3): its values, painted by strokes,
 * and the bilinear lookup the root thinning (owner.c) runs for every root.
 * Never installed.
 */
#ifndef HAIR_DENSITY_H
#define HAIR_DENSITY_H

#include "context.h"

/* The map back to 1 everywhere, no stroke open (a new or cleared model). */
void hair__density_reset(hair_ctx *ctx);
/* 1 when some cell is below 1: the map thins the roots. */
int hair__density_active(const hair_ctx *ctx);
/* The density at (u, v): bilinear between cell centres, clamped at the
 * border. Inline: the thinning looks it up for every root. */
static inline float hair__density_at(const hair_ctx *ctx, float u, float v)
{
    const float n = (float)HAIR__DENSITY_N;
    float x = u * n - 0.5f, y = v * n - 0.5f, fx, fy;
    uint32_t i, j, i1, j1;
    const float *d = ctx->density;
    if (!(x > 0)) x = 0; /* NaN too */
    if (!(y > 0)) y = 0;
    if (x > n - 1) x = n - 1;
    if (y > n - 1) y = n - 1;
    i = (uint32_t)x;
    j = (uint32_t)y;
    fx = x - (float)i;
    fy = y - (float)j;
    i1 = i + 1 < HAIR__DENSITY_N ? i + 1 : i;
    j1 = j + 1 < HAIR__DENSITY_N ? j + 1 : j;
    {
        const float a = d[j * HAIR__DENSITY_N + i], b = d[j * HAIR__DENSITY_N + i1];
        const float c = d[j1 * HAIR__DENSITY_N + i], e = d[j1 * HAIR__DENSITY_N + i1];
        const float top = a + fx * (b - a), bottom = c + fx * (e - c);
        return top + fy * (bottom - top);
    }
}

#endif /* HAIR_DENSITY_H */
