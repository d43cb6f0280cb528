/*
 * The software preview as one call (paper §6): the four rendering passes in
 * the order the paper runs them, shadow -> shade -> order -> draw, over the
 * caller's scratch memory. Each pass is the public call of its own file
 * (shadow.c, shade.c, order.c, raster.c); this file only wires them: the
 * transmittance of the shadow pass feeds the shading, the colours and the
 * visibility order feed the rasterizer. `hair render`, the bindings, the
 * bench and the tests all make their pictures through it.
 *
 * The scratch block holds a small record of what it holds (the strands it
 * was computed for and the passes done) and the buffers of a frame, so a
 * caller may run the passes one at a time (a bench timing each, an
 * application re-ordering only when the view moved) and find the earlier
 * passes' output there.
 */
#include "raster.h"
#include "vec.h"

#define HAIR__PREVIEW_MAGIC 0x57565250u /* "PRVW" */

/* What a scratch block holds, at its (aligned) start. */
typedef struct preview_frame {
    uint32_t magic;
    uint32_t serial;        /* hair_strands_serial of the strands below */
    const hair_ctx *source; /* and the model */
    uint32_t vertices;      /* strand vertices: strands x vertices per strand */
    uint32_t max_segments;  /* capacity of the order, in segment ids */
    uint32_t done;          /* HAIR_PREVIEW_* passes whose output is here */
    uint32_t segments;      /* segment ids the order pass wrote */
} preview_frame;

/* The lights of a desc: the key, then the fills. */
typedef struct preview_lights {
    uint32_t count;
    hair_preview_light light[HAIR_MAX_LIGHTS];
} preview_lights;

/* The buffers of a frame inside a scratch block. */
typedef struct preview_layout {
    preview_frame *frame;
    float *transmittance[HAIR_MAX_LIGHTS]; /* vertices each, for the lights in use */
    float *rgb;            /* 3 x vertices */
    uint32_t *order;       /* max_segments */
    void *bins;            /* the order's counting sort */
    size_t bins_bytes;
    void *tiles;           /* the draw's tiles (hair_raster_bin_strands) */
    size_t tiles_bytes;
    uint32_t vertices;     /* of the model's strand buffer */
    uint32_t max_segments; /* every segment of every strand */
    size_t total;          /* bytes from the unaligned start */
} preview_layout;

void hair_preview_desc_init(hair_preview_desc *d)
{
    uint32_t i;
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->passes = HAIR_PREVIEW_ALL;
    d->light_dir[0] = 0.3f;
    d->light_dir[1] = 0.8f;
    d->light_dir[2] = 0.52f;
    d->order_bins = 2048;
    d->background[0] = 0.92f;
    d->background[1] = 0.92f;
    d->background[2] = 0.94f;
    d->background[3] = 1.0f;
    d->mesh_color[0] = 0.86f;
    d->mesh_color[1] = 0.66f;
    d->mesh_color[2] = 0.55f;
    d->light_color[0] = d->light_color[1] = d->light_color[2] = 1.0f;
    for (i = 0; i < HAIR_MAX_FILL_LIGHTS; i++) d->fill[i].color[0] = d->fill[i].color[1] = d->fill[i].color[2] = 1.0f;
}

static int light_ok(const float dir[3], const float color[3])
{
    return hair__finite_n(dir, 3) && hair__dot3(dir, dir) > 0 && hair__finite_n(color, 3) && color[0] >= 0 && color[1] >= 0 && color[2] >= 0;
}

/* The desc with the defaults filled in; NULL when valid, else what is wrong. */
static const char *resolve(const hair_preview_desc *in, hair_preview_desc *d)
{
    static const char *const bad_fill[HAIR_MAX_FILL_LIGHTS] = {
        "fill[0].dir must be finite and not zero, its color finite and >= 0",
        "fill[1].dir must be finite and not zero, its color finite and >= 0",
        "fill[2].dir must be finite and not zero, its color finite and >= 0",
    };
    uint32_t i;
    hair_preview_desc_init(d);
    if (in) {
        if (in->struct_size < 8) return "desc is not initialised (hair_preview_desc_init)";
        memcpy(d, in, in->struct_size < sizeof *d ? in->struct_size : sizeof *d);
        d->struct_size = (uint32_t)sizeof *d;
    }
    if (!d->passes) d->passes = HAIR_PREVIEW_ALL;
    if (!d->order_bins) d->order_bins = 2048;
    if (d->passes & ~HAIR_PREVIEW_ALL) return "passes has bits other than HAIR_PREVIEW_*";
    if (d->order_bins > (1u << 24)) return "order_bins must be in 1..2^24";
    if (!hair__finite_n(d->light_dir, 3) || !(hair__dot3(d->light_dir, d->light_dir) > 0)) return "light_dir must be finite and not zero";
    if (!light_ok(d->light_dir, d->light_color)) return "light_color must be finite and >= 0";
    if (d->fill_count > HAIR_MAX_FILL_LIGHTS) return "fill_count must be in 0..3 (HAIR_MAX_FILL_LIGHTS)";
    for (i = 0; i < d->fill_count; i++)
        if (!light_ok(d->fill[i].dir, d->fill[i].color)) return bad_fill[i];
    if (!hair__finite_n(d->background, 4)) return "background is not finite";
    if (!hair__finite_n(d->mesh_color, 3)) return "mesh_color is not finite";
    if ((d->mesh_vertex_count && !d->mesh_positions) || (d->mesh_triangle_count && !d->mesh_indices))
        return "mesh_positions or mesh_indices is NULL with a count above 0";
    return 0;
}

static void lights_of(const hair_preview_desc *d, preview_lights *l)
{
    uint32_t i;
    memcpy(l->light[0].dir, d->light_dir, sizeof l->light[0].dir);
    memcpy(l->light[0].color, d->light_color, sizeof l->light[0].color);
    l->light[0].shadow = d->shadow;
    for (i = 0; i < d->fill_count; i++) l->light[i + 1] = d->fill[i];
    l->count = 1 + d->fill_count;
}

static size_t align_up(size_t x)
{
    return (x + HAIR__ALIGN - 1) & ~(size_t)(HAIR__ALIGN - 1);
}

/* Where the record and the buffers for the model's strands lie in a
 * scratch block at base (base 0: the offsets, for the size). */
static void layout(const hair_ctx *ctx, const hair_preview_desc *d, void *base, preview_layout *l)
{
    const uintptr_t first = base ? ((uintptr_t)base + HAIR__ALIGN - 1) & ~(uintptr_t)(HAIR__ALIGN - 1) : 0;
    preview_lights lights;
    hair_strands_view v;
    size_t at;
    uint32_t i;
    hair_strands_get_view(ctx, &v);
    lights_of(d, &lights);
    l->vertices = v.strand_count * v.vertices_per_strand;
    l->max_segments = v.strand_count * (v.vertices_per_strand ? v.vertices_per_strand - 1 : 0);
    l->frame = (preview_frame *)first;
    at = align_up(sizeof(preview_frame));
    /* a transmittance for every light in use, shadowed or not, so the
     * size does not change when shadow maps are attached */
    for (i = 0; i < HAIR_MAX_LIGHTS; i++) {
        l->transmittance[i] = 0;
        if (i >= lights.count) continue;
        l->transmittance[i] = (float *)(first + at);
        at = align_up(at + sizeof(float) * l->vertices);
    }
    l->rgb = (float *)(first + at);
    at = align_up(at + sizeof(float) * 3 * l->vertices);
    l->order = (uint32_t *)(first + at);
    at = align_up(at + sizeof(uint32_t) * l->max_segments);
    l->bins = (void *)(first + at);
    l->bins_bytes = hair_order_scratch_size(d->order_bins);
    at = align_up(at + l->bins_bytes);
    l->tiles = (void *)(first + at);
    l->tiles_bytes = hair_raster_bins_size(ctx);
    l->total = HAIR__ALIGN - 1 + at + l->tiles_bytes;
}

size_t hair_preview_scratch_size(const hair_ctx *ctx, const hair_preview_desc *desc)
{
    hair_preview_desc d;
    preview_layout l;
    if (!ctx || resolve(desc, &d)) return 0;
    layout(ctx, &d, 0, &l);
    return l.total;
}

/* The passes' record: cleared when the scratch holds another model's or
 * older strands, or nothing. */
static void frame_begin(preview_frame *f, const hair_ctx *ctx, const preview_layout *l)
{
    if (f->magic != HAIR__PREVIEW_MAGIC || f->source != ctx || f->serial != hair_strands_serial(ctx) || f->vertices != l->vertices ||
        f->max_segments != l->max_segments) {
        f->magic = HAIR__PREVIEW_MAGIC;
        f->source = ctx;
        f->serial = hair_strands_serial(ctx);
        f->vertices = l->vertices;
        f->max_segments = l->max_segments;
        f->done = 0;
        f->segments = 0;
    }
}

/* Every light's shadow maps built at the level of detail, and its
 * transmittance per vertex. */
static hair_result shadows_pass(hair_raster *r, const hair_ctx *ctx, const hair_preview_desc *d, const preview_layout *l)
{
    preview_lights lights;
    uint32_t i;
    lights_of(d, &lights);
    for (i = 0; i < lights.count; i++) {
        hair_shadow *s = lights.light[i].shadow;
        hair_result rc;
        if (!s) continue;
        rc = hair_shadow_build(s, ctx, lights.light[i].dir, d->lod);
        if (rc == HAIR_OK) rc = hair_shadow_transmittance(s, ctx, l->transmittance[i], l->vertices);
        if (rc != HAIR_OK)
            return hair__fail(HAIR__MSG(r), rc, "hair_preview_render: shadows of %s: %s", i ? "a fill light" : "the key light", hair_shadow_message(s));
    }
    return HAIR_OK;
}

static hair_result shade_pass(hair_raster *r, const hair_ctx *ctx, const hair_camera *cam, const hair_preview_desc *d, const preview_layout *l)
{
    hair_shade_desc sd;
    preview_lights lights;
    uint32_t i;
    hair_shade_desc_init(&sd);
    if (d->shade) {
        if (d->shade->struct_size < 8) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_preview_render: shade is not initialised (hair_shade_desc_init)");
        memcpy(&sd, d->shade, d->shade->struct_size < sizeof sd ? d->shade->struct_size : sizeof sd);
        sd.struct_size = (uint32_t)sizeof sd;
    }
    memcpy(sd.eye, cam->eye, sizeof sd.eye);
    lights_of(d, &lights);
    sd.light_count = lights.count;
    for (i = 0; i < lights.count; i++) {
        memcpy(sd.lights[i].dir, lights.light[i].dir, sizeof sd.lights[i].dir);
        memcpy(sd.lights[i].color, lights.light[i].color, sizeof sd.lights[i].color);
        sd.lights[i].transmittance = lights.light[i].shadow ? l->transmittance[i] : 0;
    }
    if (hair_shade(ctx, &sd, l->rgb, 3 * l->vertices) != HAIR_OK)
        return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_preview_render: shade: a value is not finite or shininess > 100000");
    return HAIR_OK;
}

static hair_result order_pass(hair_raster *r, const hair_ctx *ctx, const hair_camera *cam, const hair_preview_desc *d, const preview_layout *l)
{
    float dir[3];
    dir[0] = cam->target[0] - cam->eye[0];
    dir[1] = cam->target[1] - cam->eye[1];
    dir[2] = cam->target[2] - cam->eye[2];
    if (hair_order_segments(ctx, cam->eye, dir, d->order_bins, d->lod, l->order, l->max_segments, &l->frame->segments, l->bins,
                            l->bins_bytes) != HAIR_OK)
        return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_preview_render: order: the camera's eye and target must differ");
    return HAIR_OK;
}

/* The draw up to the strands, which it bins into tiles for
 * hair_raster_draw_tiles. */
static hair_result draw_pass(hair_raster *r, const hair_ctx *ctx, const hair_camera *cam, const hair_preview_desc *d, const preview_layout *l,
                             uint32_t *tiles)
{
    hair_result rc;
    hair_raster_clear(r, d->background);
    if (d->mesh_triangle_count) {
        rc = hair_raster_triangles(r, cam, d->mesh_positions, d->mesh_vertex_count, d->mesh_indices, d->mesh_triangle_count, d->mesh_color,
                                   d->light_dir);
        if (rc != HAIR_OK) return rc; /* the raster holds the message */
    }
    return hair_raster_bin_strands(r, cam, ctx, l->rgb, 3 * l->vertices, l->order, l->frame->segments, d->lod, l->tiles, l->tiles_bytes, tiles);
}

/* The lights whose transmittance the shading reads. */
static int has_shadows(const hair_preview_desc *d)
{
    preview_lights lights;
    uint32_t i;
    lights_of(d, &lights);
    for (i = 0; i < lights.count; i++)
        if (lights.light[i].shadow) return 1;
    return 0;
}

hair_result hair_preview_begin(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const hair_preview_desc *desc, void *scratch,
                               size_t scratch_bytes, uint32_t *segments, uint32_t *tiles)
{
    hair_preview_desc d;
    preview_layout l;
    const char *why;
    uint32_t need, n = 0;
    hair_result rc;
    if (segments) *segments = 0;
    if (tiles) *tiles = 0;
    if (!hair_raster_pixels(r)) return HAIR_E_ARGUMENT; /* not a raster: nowhere for a message */
    if (!cam || !ctx) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_preview_render: %s is NULL", !cam ? "cam" : "ctx");
    if (!hair__finite_n(cam->eye, 3) || !hair__finite_n(cam->target, 3))
        return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_preview_render: the camera's eye or target is not finite");
    if ((why = resolve(desc, &d)) != 0) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_preview_render: %s", why);
    layout(ctx, &d, scratch, &l);
    if (!scratch || scratch_bytes < l.total)
        return hair__fail(HAIR__MSG(r), HAIR_E_MEMORY, "hair_preview_render: scratch holds %u bytes, hair_preview_scratch_size says %u", (unsigned)(scratch ? scratch_bytes : 0),
                    (unsigned)l.total);
    if (d.passes == HAIR_PREVIEW_ALL) l.frame->magic = 0; /* a whole frame needs nothing from before */
    frame_begin(l.frame, ctx, &l);
    /* a pass reads the output of the passes before it: from this call or,
     * for the same strands, from an earlier call on this scratch */
    need = 0;
    if ((d.passes & HAIR_PREVIEW_SHADE) && has_shadows(&d) && !(d.passes & HAIR_PREVIEW_SHADOWS)) need |= HAIR_PREVIEW_SHADOWS;
    if ((d.passes & HAIR_PREVIEW_DRAW) && !(d.passes & HAIR_PREVIEW_SHADE)) need |= HAIR_PREVIEW_SHADE;
    if ((d.passes & HAIR_PREVIEW_DRAW) && !(d.passes & HAIR_PREVIEW_ORDER)) need |= HAIR_PREVIEW_ORDER;
    if ((l.frame->done & need) != need)
        return hair__fail(HAIR__MSG(r), HAIR_E_STATE, "hair_preview_render: passes 0x%x need the output of passes 0x%x, which this scratch does not hold for these strands",
                    d.passes, need & ~l.frame->done);
    if (d.passes & HAIR_PREVIEW_SHADOWS) {
        l.frame->done &= ~(HAIR_PREVIEW_SHADOWS | HAIR_PREVIEW_SHADE);
        if ((rc = shadows_pass(r, ctx, &d, &l)) != HAIR_OK) return rc;
        if (has_shadows(&d)) l.frame->done |= HAIR_PREVIEW_SHADOWS; /* a transmittance to shade with */
    }
    if (d.passes & HAIR_PREVIEW_SHADE) {
        l.frame->done &= ~HAIR_PREVIEW_SHADE;
        if ((rc = shade_pass(r, ctx, cam, &d, &l)) != HAIR_OK) return rc;
        l.frame->done |= HAIR_PREVIEW_SHADE;
    }
    if (d.passes & HAIR_PREVIEW_ORDER) {
        l.frame->done &= ~HAIR_PREVIEW_ORDER;
        if ((rc = order_pass(r, ctx, cam, &d, &l)) != HAIR_OK) return rc;
        l.frame->done |= HAIR_PREVIEW_ORDER;
    }
    if (d.passes & HAIR_PREVIEW_DRAW) {
        if ((rc = draw_pass(r, ctx, cam, &d, &l, &n)) != HAIR_OK) return rc;
    }
    if (segments) *segments = l.frame->segments;
    if (tiles) *tiles = n;
    return HAIR_OK;
}

hair_result hair_preview_render(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const hair_preview_desc *desc, void *scratch,
                                size_t scratch_bytes, uint32_t *segments)
{
    uint32_t tiles = 0;
    hair_result rc = hair_preview_begin(r, cam, ctx, desc, scratch, scratch_bytes, segments, &tiles);
    if (rc == HAIR_OK && tiles) rc = hair_raster_draw_tiles(r, 0, tiles);
    return rc;
}
