/*
 * The density map (paper §4.3: "the root position (u_h, v_h) of each hair
 * strand is uniformly sampled on the scalp grid"; here the artist paints
 * where the hair grows thick, thin or not at all). A grid of
 * HAIR__DENSITY_N^2 values in [0, 1] over scalp space, 1 everywhere when
 * there is no map; owner.c thins the sampled roots by it (a root grows a
 * strand where its own threshold lies below the density), so painting
 * changes only the roots under the brush.
 *
 * A stroke paints as an opacity-limited brush: every cell keeps the
 * largest weight any dab of the stroke gave it and is the lerp from its
 * value at the stroke's begin toward the painted value by that weight, so
 * the result does not depend on how densely the stroke was sampled. The
 * open stroke keeps the begin values of the bands it painted (cancel
 * restores them bit for bit, with or without a journal), and the undo
 * journal saves each band once per stroke.
 */
#include "density.h"
#include "falloff.h"
#include "journal.h"

#define N HAIR__DENSITY_N
#define BAND_CELLS (HAIR__DENSITY_BAND_ROWS * N)

void hair__density_reset(hair_ctx *ctx)
{
    uint32_t i;
    for (i = 0; i < N * N; i++) ctx->density[i] = 1.0f;
    ctx->density_dirty = 0;
    ctx->density_stroke_open = 0;
    ctx->density_stroke_bands = 0;
}

int hair__density_active(const hair_ctx *ctx)
{
    uint32_t i;
    for (i = 0; i < N * N; i++)
        if (ctx->density[i] < 1.0f) return 1;
    return 0;
}

/* ---- the whole map ------------------------------------------------------------ */

/* Writes values over the map, journaling the bands that change; returns 0
 * when nothing does. values NULL: 1 everywhere. */
static int write_map(hair_ctx *ctx, const float *values)
{
    uint32_t b, i, lo = N * N, hi = 0;
    for (b = 0; b < HAIR__DENSITY_BANDS; b++) {
        float *band = ctx->density + b * BAND_CELLS;
        const float *src = values ? values + b * BAND_CELLS : 0;
        int touched = 0;
        for (i = 0; i < BAND_CELLS; i++) {
            const float v = src ? src[i] : 1.0f;
            if (!memcmp(&band[i], &v, sizeof v)) continue;
            if (!touched) {
                hair__touch_area(ctx, HAIR__AREA_DENSITY, b);
                touched = 1;
            }
            band[i] = v;
            if (b * BAND_CELLS + i < lo) lo = b * BAND_CELLS + i;
            hi = b * BAND_CELLS + i;
        }
    }
    if (lo > hi) return 0;
    /* the rows between the first and the last changed cell, every column */
    hair__density_note(ctx, 0, lo / N, N - 1, hi / N);
    return 1;
}

/* 1 when values equal the map bit for bit (NULL: 1 everywhere). */
static int same_map(const hair_ctx *ctx, const float *values)
{
    uint32_t i;
    if (values) return !memcmp(ctx->density, values, sizeof(float) * N * N);
    for (i = 0; i < N * N; i++)
        if (ctx->density[i] != 1.0f) return 0;
    return 1;
}

static hair_result set_map(hair_ctx *ctx, const float *values, const char *what)
{
    hair_result r;
    if ((r = hair__check_idle(ctx, what)) != HAIR_OK) return r;
    if (same_map(ctx, values)) return HAIR_OK; /* no undo step */
    hair__journal_open(ctx, 0);
    write_map(ctx, values);
    hair__journal_close(ctx);
    return HAIR_OK;
}

hair_result hair_density_set(hair_ctx *ctx, const float *values, uint32_t count)
{
    uint32_t i;
    if (!ctx) return HAIR_E_ARGUMENT;
    if (!values) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_set: values is NULL (hair_density_clear removes the map)");
    if (count != N * N)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_set: count = %u must be %u (a %u x %u map)", count, (unsigned)(N * N),
                          (unsigned)N, (unsigned)N);
    for (i = 0; i < count; i++)
        if (!hair__finite(values[i]) || values[i] < 0 || values[i] > 1)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_set: values[%u] (cell %u, %u) = %g must be in [0, 1]", i, i % N, i / N,
                              (double)values[i]);
    return set_map(ctx, values, "hair_density_set");
}

hair_result hair_density_clear(hair_ctx *ctx)
{
    if (!ctx) return HAIR_E_ARGUMENT;
    return set_map(ctx, 0, "hair_density_clear");
}

hair_result hair_density_get(const hair_ctx *ctx, float *values, uint32_t cap)
{
    if (!ctx || !values) return HAIR_E_ARGUMENT;
    if (cap < N * N) return HAIR_E_CAPACITY;
    memcpy(values, ctx->density, sizeof(float) * N * N);
    return HAIR_OK;
}

int32_t hair_density_is_set(const hair_ctx *ctx)
{
    return ctx ? hair__density_active(ctx) : 0;
}

hair_result hair_density_eval(const hair_ctx *ctx, float u, float v, float *out)
{
    if (!ctx || !out || !hair__finite(u) || !hair__finite(v)) return HAIR_E_ARGUMENT;
    *out = hair__density_at(ctx, u < 0 ? 0 : (u > 1 ? 1 : u), v < 0 ? 0 : (v > 1 ? 1 : v));
    return HAIR_OK;
}

/* ---- strokes ------------------------------------------------------------------- */

void hair_density_stroke_desc_init(hair_density_stroke_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->radius = 0.05f;
    d->value = 0.0f;
    d->strength = 1.0f;
    d->falloff = HAIR_FALLOFF_SMOOTH;
}

/* floor(x) for |x| far below 2^31, without libm. */
static int32_t floor_int(float x)
{
    int32_t i = (int32_t)x;
    return (float)i > x ? i - 1 : i;
}

static hair_result check_stroke_idle(hair_ctx *ctx, const char *what)
{
    if (!ctx->density_stroke_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: no density stroke is open (hair_density_stroke_begin)", what);
    if (ctx->update_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: an update is open", what);
    return HAIR_OK;
}

hair_result hair_density_stroke_begin(hair_ctx *ctx, const hair_density_stroke_desc *desc)
{
    hair_density_stroke_desc d;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_density_stroke_begin")) != HAIR_OK) return r;
    if (ctx->desc.flags & HAIR_CTX_RUNTIME)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_density_stroke_begin: the context was made with HAIR_CTX_RUNTIME, which holds no stroke state");
    if (!desc || desc->struct_size < 8)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_stroke_begin: desc is NULL or not initialised (hair_density_stroke_desc_init)");
    hair_density_stroke_desc_init(&d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    if (!hair__finite(d.radius) || !(d.radius > 0) || d.radius > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_stroke_begin: radius = %g must be in (0, 1]", (double)d.radius);
    if (!hair__finite(d.value) || d.value < 0 || d.value > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_stroke_begin: value = %g must be in [0, 1]", (double)d.value);
    if (!hair__finite(d.strength) || d.strength < 0 || d.strength > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_stroke_begin: strength = %g must be in [0, 1]", (double)d.strength);
    if (d.falloff < 0 || d.falloff >= HAIR_FALLOFF_COUNT)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_stroke_begin: falloff = %d is not a HAIR_FALLOFF_* curve", (int)d.falloff);
    hair__journal_open(ctx, 0);
    ctx->density_stroke = d;
    ctx->density_stroke_open = 1;
    ctx->density_stroke_bands = 0;
    return HAIR_OK;
}

/* Band b joins the stroke: its begin values kept, its weights zero, and
 * saved into the stroke's undo record. */
static void stroke_takes_band(hair_ctx *ctx, uint32_t b)
{
    if (ctx->density_stroke_bands & (1u << b)) return;
    ctx->density_stroke_bands |= 1u << b;
    hair__touch_area(ctx, HAIR__AREA_DENSITY, b);
    memcpy(ctx->density_start + b * BAND_CELLS, ctx->density + b * BAND_CELLS, sizeof(float) * BAND_CELLS);
    memset(ctx->density_weight + b * BAND_CELLS, 0, sizeof(float) * BAND_CELLS);
}

hair_result hair_density_stroke_step(hair_ctx *ctx, float u, float v, float pressure)
{
    const hair_density_stroke_desc *d;
    int32_t i0, i1, j0, j1, i, j;
    float r2;
    uint32_t ci0 = N, cj0 = N, ci1 = 0, cj1 = 0;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = check_stroke_idle(ctx, "hair_density_stroke_step")) != HAIR_OK) return r;
    if (!hair__finite(u) || !hair__finite(v) || u < -2 || u > 2 || v < -2 || v > 2)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_stroke_step: (u, v) = (%g, %g) must be finite and within [-2, 2]^2", (double)u,
                          (double)v);
    if (!hair__finite(pressure) || pressure < 0 || pressure > 1)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_density_stroke_step: pressure = %g must be in [0, 1]", (double)pressure);
    d = &ctx->density_stroke;
    r2 = d->radius * d->radius;
    /* the cells whose centres (i + 0.5) / N may lie within the radius */
    i0 = floor_int((u - d->radius) * (float)N - 0.5f);
    i1 = floor_int((u + d->radius) * (float)N - 0.5f) + 1;
    j0 = floor_int((v - d->radius) * (float)N - 0.5f);
    j1 = floor_int((v + d->radius) * (float)N - 0.5f) + 1;
    if (i0 < 0) i0 = 0;
    if (j0 < 0) j0 = 0;
    if (i1 > (int32_t)N - 1) i1 = N - 1;
    if (j1 > (int32_t)N - 1) j1 = N - 1;
    for (j = j0; j <= j1; j++) {
        const float dv = ((float)j + 0.5f) / (float)N - v;
        for (i = i0; i <= i1; i++) {
            const float du = ((float)i + 0.5f) / (float)N - u, q = du * du + dv * dv;
            const uint32_t at = (uint32_t)j * N + (uint32_t)i;
            float w, s;
            if (q > r2) continue;
            w = d->strength * pressure * hair__falloff(d->falloff, sqrtf(q) / d->radius);
            if (!(w > 0)) continue;
            stroke_takes_band(ctx, (uint32_t)j / HAIR__DENSITY_BAND_ROWS);
            if (!(w > ctx->density_weight[at])) continue;
            ctx->density_weight[at] = w;
            s = ctx->density_start[at];
            s = (1.0f - w) * s + w * d->value; /* w = 1 gives value exactly */
            ctx->density[at] = s < 0 ? 0 : (s > 1 ? 1 : s);
            if ((uint32_t)i < ci0) ci0 = (uint32_t)i;
            if ((uint32_t)i > ci1) ci1 = (uint32_t)i;
            if ((uint32_t)j < cj0) cj0 = (uint32_t)j;
            if ((uint32_t)j > cj1) cj1 = (uint32_t)j;
        }
    }
    if (ci0 <= ci1) hair__density_note(ctx, ci0, cj0, ci1, cj1);
    return HAIR_OK;
}

hair_result hair_density_stroke_end(hair_ctx *ctx)
{
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = check_stroke_idle(ctx, "hair_density_stroke_end")) != HAIR_OK) return r;
    ctx->density_stroke_open = 0;
    hair__journal_close(ctx); /* no step when nothing changed */
    return HAIR_OK;
}

hair_result hair_density_stroke_cancel(hair_ctx *ctx)
{
    uint32_t b;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = check_stroke_idle(ctx, "hair_density_stroke_cancel")) != HAIR_OK) return r;
    for (b = 0; b < HAIR__DENSITY_BANDS; b++) {
        if (!(ctx->density_stroke_bands & (1u << b))) continue;
        if (memcmp(ctx->density + b * BAND_CELLS, ctx->density_start + b * BAND_CELLS, sizeof(float) * BAND_CELLS)) {
            memcpy(ctx->density + b * BAND_CELLS, ctx->density_start + b * BAND_CELLS, sizeof(float) * BAND_CELLS);
            hair__density_note(ctx, 0, b * HAIR__DENSITY_BAND_ROWS, N - 1, b * HAIR__DENSITY_BAND_ROWS + HAIR__DENSITY_BAND_ROWS - 1);
        }
    }
    ctx->density_stroke_open = 0;
    ctx->density_stroke_bands = 0;
    hair__journal_discard(ctx); /* the map is as it was: the history holds */
    return HAIR_OK;
}

int32_t hair_density_stroke_is_open(const hair_ctx *ctx)
{
    return ctx ? ctx->density_stroke_open : 0;
}
