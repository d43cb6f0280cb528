/*
 * Self-shadowing (paper §6) by opacity shadow maps (Kim & Neumann 2001):
 * N maps sliced perpendicular to the light across the hair's depth range;
 * map i holds the opacity of all hair in front of its plane. Every drawn
 * strand vertex splats the opacity of the length of strand it stands for
 * (opacity_per_cm times half the strand to its drawn neighbours) into the
 * slice it falls in (bilinearly over the map's pixels), so the maps measure
 * hair, not vertices: they stay the same when the strands have more
 * segments or the level of detail skips some. A level of detail that
 * draws fewer strands scales each one's deposit by strands / drawn. A
 * prefix sum over the slices turns the slices into maps. A point's opacity
 * sigma is interpolated between the two maps around its depth, and its
 * transmittance is exp(-kappa sigma) (tabulated exp).
 *
 * Deep opacity maps (Yuksel & Keyser 2008) as an option: the slices start
 * at the depth of the first hair seen from the light through each pixel
 * and are `layer_spacing` apart, so the few layers follow the hair.
 *
 * The maps are cached: built again only when the strands (their update
 * serial), the level of detail or the light changed. One hair_shadow per
 * light.
 */
#include "order.h"
#include "vec.h"

struct hair_shadow {
    uint32_t magic;
    hair_shadow_desc desc;
    float basis[9];  /* rows: u, v (map axes) and w (away from the light) */
    float box[6];    /* light-space bounds: u0, v0, w0, u1, v1, w1 */
    float light[3];
    float scale[3];  /* pixels per unit of u and v, slices per unit of w */
    uint32_t serial; /* strands serial the maps were built from */
    const hair_ctx *source; /* and the model */
    uint32_t lod_strands, lod_step; /* and the level of detail */
    int32_t built;
    char message[HAIR__MESSAGE_BYTES];
    float *maps;     /* maps x width x height */
    float *first;    /* deep: first hair depth per pixel */
};

#define HAIR__SHADOW_MAGIC 0x574F4453u

void hair_shadow_desc_init(hair_shadow_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->maps = 40;
    d->width = d->height = 200;
    d->kappa = 1.0f;
    d->opacity_per_cm = 0.04f;
    d->layer_spacing = 1.0f;
}

static const char *resolve(const hair_shadow_desc *in, hair_shadow_desc *d)
{
    if (!in || in->struct_size < 8) return "desc is NULL or not initialised";
    hair_shadow_desc_init(d);
    memcpy(d, in, in->struct_size < sizeof *d ? in->struct_size : sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    if (d->maps < 1 || d->maps > 1024) return "maps must be in 1..1024";
    if (d->width < 2 || d->width > 8192 || d->height < 2 || d->height > 8192) return "width and height must be in 2..8192";
    if (!hair__finite(d->kappa) || d->kappa < 0) return "kappa must be finite and >= 0";
    if (!hair__finite(d->opacity_per_cm) || d->opacity_per_cm < 0) return "opacity_per_cm must be finite and >= 0";
    if (!hair__finite(d->layer_spacing) || !(d->layer_spacing > 0)) return "layer_spacing must be > 0";
    return 0;
}

const char *hair_shadow_desc_error(const hair_shadow_desc *desc)
{
    hair_shadow_desc d;
    return resolve(desc, &d);
}

size_t hair_shadow_size(const hair_shadow_desc *desc)
{
    hair_shadow_desc d;
    size_t px;
    if (resolve(desc, &d)) return 0;
    px = (size_t)d.width * d.height;
    return sizeof(hair_shadow) + HAIR__ALIGN * 3 + sizeof(float) * px * (d.maps + 1);
}

hair_result hair_shadow_init(const hair_shadow_desc *desc, void *mem, size_t bytes, hair_shadow **out)
{
    hair_shadow_desc d;
    hair_shadow *s;
    uintptr_t at;
    size_t px;
    if (out) *out = 0;
    if (!out || !mem || resolve(desc, &d)) return HAIR_E_ARGUMENT;
    if (bytes < hair_shadow_size(&d)) return HAIR_E_MEMORY;
    at = ((uintptr_t)mem + HAIR__ALIGN - 1) & ~(uintptr_t)(HAIR__ALIGN - 1);
    s = (hair_shadow *)at;
    memset(s, 0, sizeof *s);
    s->magic = HAIR__SHADOW_MAGIC;
    s->message[0] = '\0';
    s->desc = d;
    px = (size_t)d.width * d.height;
    at = (at + sizeof *s + HAIR__ALIGN - 1) & ~(uintptr_t)(HAIR__ALIGN - 1);
    s->maps = (float *)at;
    s->first = s->maps + px * d.maps;
    *out = s;
    return HAIR_OK;
}

/* An orthonormal basis with w pointing away from the light. */
static void light_basis(const float light[3], float b[9])
{
    float w[3], u[3], v[3], a[3] = {0, 1, 0};
    w[0] = -light[0]; w[1] = -light[1]; w[2] = -light[2];
    hair__normalize3(w);
    if (w[1] > 0.9f || w[1] < -0.9f) { a[0] = 1; a[1] = 0; }
    hair__cross3(a, w, u);
    hair__normalize3(u);
    hair__cross3(w, u, v);
    memcpy(b, u, sizeof u);
    memcpy(b + 3, v, sizeof v);
    memcpy(b + 6, w, sizeof w);
}

static void to_light(const hair_shadow *s, const float p[3], float q[3])
{
    q[0] = hair__dot3(s->basis, p);
    q[1] = hair__dot3(s->basis + 3, p);
    q[2] = hair__dot3(s->basis + 6, p);
}

/* Pixel coordinates (continuous) of a light-space point. */
static void to_pixel(const hair_shadow *s, const float q[3], float *x, float *y)
{
    *x = (q[0] - s->box[0]) * s->scale[0];
    *y = (q[1] - s->box[1]) * s->scale[1];
}

/* The map texel below-left of pixel position (x, y), x, y >= 0, and the
 * fractions for bilinear weights (the last row and column clamp). */
static void pixel_cell(const hair_shadow *s, float x, float y, uint32_t *x0, uint32_t *y0, float *fx, float *fy)
{
    *x0 = (uint32_t)x;
    *y0 = (uint32_t)y;
    if (*x0 > s->desc.width - 2) *x0 = s->desc.width - 2;
    if (*y0 > s->desc.height - 2) *y0 = s->desc.height - 2;
    *fx = x - (float)*x0;
    *fy = y - (float)*y0;
}

/* Continuous slice coordinate of depth w at pixel (x, y). */
static float slice_of(const hair_shadow *s, float w, uint32_t x, uint32_t y)
{
    if (s->desc.deep) return (w - s->first[(size_t)y * s->desc.width + x]) * s->scale[2];
    return (w - s->box[2]) * s->scale[2];
}

const char *hair_shadow_message(const hair_shadow *s)
{
    return s && s->magic == HAIR__SHADOW_MAGIC ? s->message : "not a hair_shadow";
}

/* The length of the full polyline of strand p from vertex j0 to j1. */
static float run_length(const float *p, uint32_t j0, uint32_t j1)
{
    float run = 0.0f;
    uint32_t j;
    for (j = j0; j < j1; j++) {
        const float dx = p[3 * j + 3] - p[3 * j], dy = p[3 * j + 4] - p[3 * j + 1], dz = p[3 * j + 5] - p[3 * j + 2];
        run += sqrtf(dx * dx + dy * dy + dz * dz);
    }
    return run;
}

/* The first hair depth through every pixel (deep opacity maps), spread by
 * one pixel: a pixel's neighbours may see hair it does not, and splats near
 * it must not land in front of it. */
static void first_depths(hair_shadow *s, const hair_ctx *ctx, size_t nv)
{
    const uint32_t W = s->desc.width, H = s->desc.height;
    size_t v, px = (size_t)W * H;
    uint32_t i;
    for (v = 0; v < px; v++) s->first[v] = s->box[5];
    for (v = 0; v < nv; v++) {
        float q[3], x, y;
        size_t at;
        to_light(s, ctx->positions + 3 * v, q);
        to_pixel(s, q, &x, &y);
        at = (size_t)(uint32_t)(y + 0.5f) * W + (uint32_t)(x + 0.5f);
        if (q[2] < s->first[at]) s->first[at] = q[2];
    }
    for (i = 0; i < 2; i++) {
        uint32_t x, y;
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++) {
                float *f = &s->first[(size_t)y * W + x];
                if (x + 1 < W && f[1] < *f) *f = f[1];
                if (y + 1 < H && f[W] < *f) *f = f[W];
                if (x > 0 && f[-1] < *f) *f = f[-1];
                if (y > 0 && f[-(ptrdiff_t)W] < *f) *f = f[-(ptrdiff_t)W];
            }
    }
}

/* Opacity a into the slice behind point p, bilinearly over the pixels. */
static inline void splat(hair_shadow *s, const float p[3], float a)
{
    const uint32_t W = s->desc.width;
    float q[3], x, y, fx, fy, sl;
    uint32_t x0, y0, layer;
    float *m;
    to_light(s, p, q);
    to_pixel(s, q, &x, &y);
    pixel_cell(s, x, y, &x0, &y0, &fx, &fy);
    sl = slice_of(s, q[2], (uint32_t)(x + 0.5f), (uint32_t)(y + 0.5f));
    /* a vertex in slice k counts for the maps behind its plane: k+1.. */
    layer = sl < 0 ? 0u : (uint32_t)sl + 1;
    if (layer >= s->desc.maps) return;
    m = s->maps + (size_t)W * s->desc.height * layer + (size_t)y0 * W + x0;
    m[0] += a * (1 - fx) * (1 - fy);
    m[1] += a * fx * (1 - fy);
    m[W] += a * (1 - fx) * fy;
    m[W + 1] += a * fx * fy;
}

hair_result hair_shadow_build(hair_shadow *s, const hair_ctx *ctx, const float light_dir[3], const hair_lod *lod)
{
    const uint32_t S = ctx ? ctx->strands.segments : 0, vps = S + 1, step = hair__lod_step(lod), lod_strands = lod ? lod->max_strands : 0;
    float per_cm;
    size_t px, v, nv;
    uint32_t W, H, N, k, i, j, drawn = 0;
    if (!s || s->magic != HAIR__SHADOW_MAGIC) return HAIR_E_ARGUMENT;
    s->message[0] = '\0';
    if (!ctx || !light_dir) return hair__fail(HAIR__MSG(s), HAIR_E_ARGUMENT, "hair_shadow_build: ctx or light_dir is NULL");
    if (!hair__finite_n(light_dir, 3) || !(hair__dot3(light_dir, light_dir) > 0))
        return hair__fail(HAIR__MSG(s), HAIR_E_ARGUMENT, "hair_shadow_build: light_dir (%g, %g, %g) must be finite and not zero",
                          (double)light_dir[0], (double)light_dir[1], (double)light_dir[2]);
    if (s->built && s->source == ctx && s->serial == ctx->update_serial && !memcmp(s->light, light_dir, sizeof s->light) &&
        s->lod_strands == lod_strands && s->lod_step == step)
        return HAIR_OK; /* cached: the same model, strands, level of detail and light */
    W = s->desc.width;
    H = s->desc.height;
    N = s->desc.maps;
    px = (size_t)W * H;
    nv = (size_t)ctx->owned * vps;
    memcpy(s->light, light_dir, sizeof s->light);
    light_basis(light_dir, s->basis);
    /* light-space bounds of all the hair, drawn or not (the same maps at
     * every level of detail), a pixel's margin around */
    s->box[0] = s->box[1] = s->box[2] = 3.4e38f;
    s->box[3] = s->box[4] = s->box[5] = -3.4e38f;
    for (v = 0; v < nv; v++) {
        float q[3];
        to_light(s, ctx->positions + 3 * v, q);
        for (k = 0; k < 3; k++) {
            if (q[k] < s->box[k]) s->box[k] = q[k];
            if (q[k] > s->box[3 + k]) s->box[3 + k] = q[k];
        }
    }
    if (!nv) {
        for (k = 0; k < 3; k++) { s->box[k] = -1; s->box[3 + k] = 1; }
    }
    for (k = 0; k < 3; k++) {
        float m = (s->box[3 + k] - s->box[k]) * 0.02f + 1e-3f;
        s->box[k] -= m;
        s->box[3 + k] += m;
    }
    s->scale[0] = (float)(W - 1) / (s->box[3] - s->box[0]);
    s->scale[1] = (float)(H - 1) / (s->box[4] - s->box[1]);
    s->scale[2] = s->desc.deep ? 1.0f / s->desc.layer_spacing : (float)N / (s->box[5] - s->box[2]);
    memset(s->maps, 0, sizeof(float) * px * N);
    if (s->desc.deep) first_depths(s, ctx, nv);
    /* the drawn strands stand for all: each deposits strands / drawn */
    for (i = 0; i < ctx->owned; i++) drawn += hair__lod_keep(ctx, lod, i);
    per_cm = drawn ? s->desc.opacity_per_cm * ((float)ctx->owned / (float)drawn) : 0.0f;
    /* splat every drawn vertex into the slice behind it */
    for (i = 0; i < ctx->owned; i++) {
        const float *p = ctx->positions + (size_t)i * vps * 3;
        float before = 0.0f; /* half the run from the drawn vertex before */
        if (!hair__lod_keep(ctx, lod, i)) continue;
        /* each drawn vertex (every step-th and the tip, as order.c draws
         * them) stands for half the full polyline to the drawn vertex
         * before it and half to the one after */
        for (j = 0; j < S; j += step) {
            const float after = 0.5f * run_length(p, j, j + step < S ? j + step : S);
            splat(s, p + 3 * j, per_cm * (before + after));
            before = after;
        }
        splat(s, p + 3 * S, per_cm * before); /* the tip, drawn whatever the step */
    }
    /* prefix sum over slices: map k holds everything in front of plane k */
    for (k = 1; k < N; k++) {
        float *m = s->maps + px * k, *prev = m - px;
        for (v = 0; v < px; v++) m[v] += prev[v];
    }
    s->serial = ctx->update_serial;
    s->source = ctx;
    s->lod_strands = lod_strands;
    s->lod_step = step;
    s->built = 1;
    return HAIR_OK;
}

float hair_shadow_opacity(const hair_shadow *s, const float p[3])
{
    uint32_t W, H, N, x0, y0, k, i;
    size_t px;
    float q[3], x, y, fx, fy, sl, f, o[2];
    if (!s || s->magic != HAIR__SHADOW_MAGIC || !s->built || !p) return 0.0f;
    W = s->desc.width;
    H = s->desc.height;
    N = s->desc.maps;
    px = (size_t)W * H;
    to_light(s, p, q);
    to_pixel(s, q, &x, &y);
    if (!(x >= 0 && y >= 0 && x <= (float)(W - 1) && y <= (float)(H - 1))) return 0.0f; /* outside the light's view of the hair */
    pixel_cell(s, x, y, &x0, &y0, &fx, &fy);
    sl = slice_of(s, q[2], (uint32_t)(x + 0.5f), (uint32_t)(y + 0.5f));
    if (!(sl > 0)) return 0.0f;
    if (sl >= (float)(N - 1)) sl = (float)(N - 1);
    k = (uint32_t)sl;
    f = sl - (float)k;
    /* between the maps at the planes before and after the point */
    for (i = 0; i < 2; i++) {
        uint32_t layer = k + i < N ? k + i : N - 1;
        const float *m = s->maps + px * layer + (size_t)y0 * W + x0;
        o[i] = (m[0] * (1 - fx) + m[1] * fx) * (1 - fy) + (m[W] * (1 - fx) + m[W + 1] * fx) * fy;
    }
    return o[0] + f * (o[1] - o[0]);
}

hair_result hair_shadow_transmittance(const hair_shadow *s, const hair_ctx *ctx, float *out, uint32_t cap)
{
    const uint32_t vps = ctx ? ctx->strands.segments + 1 : 0;
    size_t v, nv;
    if (!s || s->magic != HAIR__SHADOW_MAGIC || !ctx || !out) return HAIR_E_ARGUMENT;
    if (!s->built) return HAIR_E_STATE;
    nv = (size_t)ctx->owned * vps;
    if (nv > cap) return HAIR_E_CAPACITY;
    for (v = 0; v < nv; v++) out[v] = hair_expf_neg(s->desc.kappa * hair_shadow_opacity(s, ctx->positions + 3 * v));
    return HAIR_OK;
}
