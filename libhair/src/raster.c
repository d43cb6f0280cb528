/*
 * The software preview renderer (paper §6, headless): what the demo draws
 * with OpenGL, into a float RGBA buffer in caller memory, so tools, tests
 * and the bindings make pictures without a GPU.
 *
 * Triangles (a head mesh) are drawn first with a z-buffer and a simple
 * Lambert light. Strands follow as antialiased lines in visibility order
 * (order.c) with depth tested against the z-buffer but not written, each
 * pixel blended over with alpha = the level of detail's alpha times the
 * line's coverage there (Wu's algorithm: two pixels across the line's
 * minor axis, weighted by distance), colours interpolated along the
 * segment from the per-vertex shading (shade.c).
 */
#include "order.h"
#include "raster.h"
#include "vec.h"

const char *hair_raster_message(const hair_raster *r)
{
    return r && r->magic == HAIR__RASTER_MAGIC ? r->message : "not a hair_raster";
}


void hair_camera_init(hair_camera *c)
{
    if (!c) return;
    memset(c, 0, sizeof *c);
    c->struct_size = (uint32_t)sizeof *c;
    c->eye[2] = 60.0f;
    c->up[1] = 1.0f;
    c->fov_y = 0.6f;
    c->znear = 1.0f;
}

size_t hair_raster_size(uint32_t width, uint32_t height)
{
    if (width < 1 || height < 1 || width > 16384 || height > 16384) return 0;
    return sizeof(hair_raster) + 2 * HAIR__ALIGN + sizeof(float) * (size_t)width * height * 5;
}

hair_result hair_raster_init(uint32_t width, uint32_t height, void *mem, size_t bytes, hair_raster **out)
{
    hair_raster *r;
    uintptr_t at;
    if (out) *out = 0;
    if (!mem || !out || !hair_raster_size(width, height)) return HAIR_E_ARGUMENT;
    if (bytes < hair_raster_size(width, height)) return HAIR_E_MEMORY;
    at = ((uintptr_t)mem + HAIR__ALIGN - 1) & ~(uintptr_t)(HAIR__ALIGN - 1);
    r = (hair_raster *)at;
    r->magic = HAIR__RASTER_MAGIC;
    r->message[0] = '\0';
    r->width = width;
    r->height = height;
    at = (at + sizeof *r + HAIR__ALIGN - 1) & ~(uintptr_t)(HAIR__ALIGN - 1);
    r->rgba = (float *)at;
    r->depth = r->rgba + (size_t)width * height * 4;
    *out = r;
    return HAIR_OK;
}

void hair_raster_clear(hair_raster *r, const float rgba[4])
{
    size_t i, n;
    if (!r || r->magic != HAIR__RASTER_MAGIC) return;
    n = (size_t)r->width * r->height;
    for (i = 0; i < n; i++) {
        memcpy(r->rgba + 4 * i, rgba, 4 * sizeof(float));
        r->depth[i] = 3.4e38f;
    }
}

const float *hair_raster_pixels(const hair_raster *r)
{
    return r && r->magic == HAIR__RASTER_MAGIC ? r->rgba : 0;
}

/* The camera as a view basis and a projection scale. */
typedef struct view {
    float eye[3], right[3], up[3], fwd[3];
    float focal; /* pixels per unit of x/z */
    float cx, cy, znear;
} view;

static int make_view(const hair_camera *c, const hair_raster *r, view *v)
{
    float s, co;
    if (!c || c->struct_size != sizeof *c || !hair__finite_n(c->eye, 3) || !hair__finite_n(c->target, 3) || !hair__finite_n(c->up, 3) ||
        !hair__finite(c->fov_y) || !(c->fov_y > 0.01f && c->fov_y < 3.0f) || !hair__finite(c->znear) || !(c->znear > 0))
        return 0;
    memcpy(v->eye, c->eye, sizeof v->eye);
    v->fwd[0] = c->target[0] - c->eye[0];
    v->fwd[1] = c->target[1] - c->eye[1];
    v->fwd[2] = c->target[2] - c->eye[2];
    if (hair__normalize3(v->fwd) == 0) return 0;
    hair__cross3(v->fwd, c->up, v->right);
    if (hair__normalize3(v->right) == 0) return 0;
    hair__cross3(v->right, v->fwd, v->up);
    hair_sincosf(0.5f * c->fov_y, &s, &co);
    v->focal = 0.5f * (float)r->height * co / s;
    v->cx = 0.5f * (float)r->width;
    v->cy = 0.5f * (float)r->height;
    v->znear = c->znear;
    return 1;
}

/* View space (x right, y up, z forward) of a world point. */
static void to_view(const view *v, const float p[3], float q[3])
{
    float d[3];
    d[0] = p[0] - v->eye[0];
    d[1] = p[1] - v->eye[1];
    d[2] = p[2] - v->eye[2];
    q[0] = hair__dot3(d, v->right);
    q[1] = hair__dot3(d, v->up);
    q[2] = hair__dot3(d, v->fwd);
}

/* Screen position (pixels, y down) and depth of a view-space point. */
static void project(const view *v, const float q[3], float s[3])
{
    s[0] = v->cx + v->focal * q[0] / q[2];
    s[1] = v->cy - v->focal * q[1] / q[2];
    s[2] = q[2];
}

/* ---- triangles ---------------------------------------------------------------- */

static float edge(const float *a, const float *b, float x, float y)
{
    return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
}

hair_result hair_raster_triangles(hair_raster *r, const hair_camera *cam, const float *positions, uint32_t vertex_count, const uint32_t *indices,
                                  uint32_t triangle_count, const float rgb[3], const float light_dir[3])
{
    view v;
    float L[3];
    uint32_t t;
    if (!r || r->magic != HAIR__RASTER_MAGIC) return HAIR_E_ARGUMENT;
    if (!positions || !indices || !rgb || !light_dir) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_triangles: a pointer is NULL");
    if (!make_view(cam, r, &v)) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_triangles: bad camera (struct_size, finite eye/target/up, fov_y in (0.01, 3), znear > 0)");
    if (!hair__finite_n(rgb, 3) || !hair__finite_n(light_dir, 3)) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_triangles: rgb or light_dir is not finite");
    /* everything is checked before anything is drawn */
    for (t = 0; t < 3 * triangle_count; t++)
        if (indices[t] >= vertex_count)
            return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_triangles: indices[%u] = %u is not below vertex_count %u", t, indices[t], vertex_count);
    if (!hair__finite_n(positions, 3 * vertex_count)) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_triangles: a position is not finite");
    memcpy(L, light_dir, sizeof L);
    hair__normalize3(L);
    for (t = 0; t < triangle_count; t++) {
        const uint32_t *ix = indices + 3 * t;
        float q[3][3], s[3][3], n[3], e1[3], e2[3], shade, area;
        int x0, x1, y0, y1, x, y, k;
        for (k = 0; k < 3; k++) to_view(&v, positions + 3 * ix[k], q[k]);
        if (q[0][2] < v.znear || q[1][2] < v.znear || q[2][2] < v.znear) continue; /* no near clipping: drop */
        for (k = 0; k < 3; k++) project(&v, q[k], s[k]);
        /* far off screen (or a projection blown up near the eye): skip,
         * and never convert an out-of-range float to int */
        for (k = 0; k < 3; k++)
            if (!(s[k][0] > -1e6f && s[k][0] < 1e6f && s[k][1] > -1e6f && s[k][1] < 1e6f)) break;
        if (k < 3) continue;
        area = edge(s[0], s[1], s[2][0], s[2][1]);
        if (area == 0) continue;
        /* Lambert from the world normal, both sides lit */
        for (k = 0; k < 3; k++) {
            e1[k] = positions[3 * ix[1] + k] - positions[3 * ix[0] + k];
            e2[k] = positions[3 * ix[2] + k] - positions[3 * ix[0] + k];
        }
        hair__cross3(e1, e2, n);
        hair__normalize3(n);
        shade = hair__dot3(n, L);
        if (shade < 0) shade = -shade * 0.25f;
        shade = 0.25f + 0.75f * shade;
        x0 = (int)(s[0][0] < s[1][0] ? (s[0][0] < s[2][0] ? s[0][0] : s[2][0]) : (s[1][0] < s[2][0] ? s[1][0] : s[2][0]));
        x1 = (int)(s[0][0] > s[1][0] ? (s[0][0] > s[2][0] ? s[0][0] : s[2][0]) : (s[1][0] > s[2][0] ? s[1][0] : s[2][0])) + 1;
        y0 = (int)(s[0][1] < s[1][1] ? (s[0][1] < s[2][1] ? s[0][1] : s[2][1]) : (s[1][1] < s[2][1] ? s[1][1] : s[2][1]));
        y1 = (int)(s[0][1] > s[1][1] ? (s[0][1] > s[2][1] ? s[0][1] : s[2][1]) : (s[1][1] > s[2][1] ? s[1][1] : s[2][1])) + 1;
        if (x0 < 0) x0 = 0;
        if (y0 < 0) y0 = 0;
        if (x1 > (int)r->width - 1) x1 = (int)r->width - 1;
        if (y1 > (int)r->height - 1) y1 = (int)r->height - 1;
        for (y = y0; y <= y1; y++)
            for (x = x0; x <= x1; x++) {
                float px = (float)x + 0.5f, py = (float)y + 0.5f;
                float w0 = edge(s[1], s[2], px, py) / area, w1 = edge(s[2], s[0], px, py) / area, w2 = 1 - w0 - w1, z;
                size_t at = (size_t)y * r->width + (size_t)x;
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                /* perspective-correct depth: interpolate 1/z */
                z = 1.0f / (w0 / s[0][2] + w1 / s[1][2] + w2 / s[2][2]);
                if (z >= r->depth[at]) continue;
                r->depth[at] = z;
                r->rgba[4 * at] = rgb[0] * shade;
                r->rgba[4 * at + 1] = rgb[1] * shade;
                r->rgba[4 * at + 2] = rgb[2] * shade;
                r->rgba[4 * at + 3] = 1.0f;
            }
    }
    return HAIR_OK;
}

/* ---- antialiased lines --------------------------------------------------------- */

static void plot(hair_raster *r, int x, int y, float z, const float c[3], float a)
{
    size_t at;
    float *p;
    if (x < 0 || y < 0 || x >= (int)r->width || y >= (int)r->height || a <= 0) return;
    at = (size_t)y * r->width + (size_t)x;
    if (z >= r->depth[at]) return; /* behind the head; hair does not write depth */
    p = r->rgba + 4 * at;
    p[0] = c[0] * a + p[0] * (1 - a);
    p[1] = c[1] * a + p[1] * (1 - a);
    p[2] = c[2] * a + p[2] * (1 - a);
    p[3] = a + p[3] * (1 - a);
}

/* Wu's line from s0 to s1 (pixels, depth), colours c0 to c1. */
static void line(hair_raster *r, const float s0[3], const float s1[3], const float c0[3], const float c1[3], float alpha)
{
    float dx = s1[0] - s0[0], dy = s1[1] - s0[1], adx = dx < 0 ? -dx : dx, ady = dy < 0 ? -dy : dy;
    int steep = ady > adx, i, n;
    float len = steep ? ady : adx, c[3];
    if (len < 1e-6f) {
        plot(r, (int)s0[0], (int)s0[1], s0[2], c0, alpha);
        return;
    }
    if (len > 8192) return; /* a segment across an absurd screen: skip */
    n = (int)len + 1;
    for (i = 0; i <= n; i++) {
        float t = (float)i / (float)n, x = s0[0] + t * dx, y = s0[1] + t * dy, z = s0[2] + t * (s1[2] - s0[2]), f;
        int k;
        for (k = 0; k < 3; k++) c[k] = c0[k] + t * (c1[k] - c0[k]);
        /* two pixels across the minor axis, weighted by the distance of the
         * line's centre from each pixel centre */
        if (steep) {
            float xc = x - 0.5f;
            int xi = (int)(xc < 0 ? xc - 1 : xc);
            f = xc - (float)xi;
            plot(r, xi, (int)y, z, c, alpha * (1 - f));
            plot(r, xi + 1, (int)y, z, c, alpha * f);
        } else {
            float yc = y - 0.5f;
            int yi = (int)(yc < 0 ? yc - 1 : yc);
            f = yc - (float)yi;
            plot(r, (int)x, yi, z, c, alpha * (1 - f));
            plot(r, (int)x, yi + 1, z, c, alpha * f);
        }
    }
}

hair_result hair_raster_strands(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const float *rgb, uint32_t rgb_floats,
                                const uint32_t *order, uint32_t segment_count, const hair_lod *lod)
{
    const uint32_t S = ctx ? ctx->strands.segments : 0, step = hair__lod_step(lod);
    const float alpha = lod ? lod->alpha : 0.5f;
    view v;
    uint32_t i;
    if (!r || r->magic != HAIR__RASTER_MAGIC) return HAIR_E_ARGUMENT;
    if (!ctx || !rgb || (!order && segment_count)) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_strands: a pointer is NULL");
    if (!make_view(cam, r, &v)) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_strands: bad camera (struct_size, finite eye/target/up, fov_y in (0.01, 3), znear > 0)");
    if (!hair__finite(alpha) || alpha < 0 || alpha > 1) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_strands: lod.alpha = %g must be in [0, 1]", (double)alpha);
    if ((uint64_t)ctx->owned * (S + 1) * 3 > rgb_floats)
        return hair__fail(HAIR__MSG(r), HAIR_E_CAPACITY, "hair_raster_strands: rgb holds %u floats, the strands need %u", rgb_floats, ctx->owned * (S + 1) * 3);
    for (i = 0; i < segment_count; i++)
        if (order[i] >= ctx->owned * S)
            return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_strands: order[%u] = %u is not a segment id (below %u)", i, order[i], ctx->owned * S);
    for (i = 0; i < segment_count; i++) {
        uint32_t id = order[i], strand = S ? id / S : 0, j0 = S ? id % S : 0, j1 = j0 + step < S ? j0 + step : S;
        size_t a = (size_t)strand * (S + 1) + j0, b = (size_t)strand * (S + 1) + j1;
        float q0[3], q1[3], s0[3], s1[3];
        to_view(&v, ctx->positions + 3 * a, q0);
        to_view(&v, ctx->positions + 3 * b, q1);
        /* clip to the near plane */
        if (q0[2] < v.znear && q1[2] < v.znear) continue;
        if (q0[2] < v.znear || q1[2] < v.znear) {
            float *lo = q0[2] < v.znear ? q0 : q1, *hi = lo == q0 ? q1 : q0, t = (v.znear - lo[2]) / (hi[2] - lo[2]);
            int k;
            for (k = 0; k < 3; k++) lo[k] += t * (hi[k] - lo[k]);
        }
        project(&v, q0, s0);
        project(&v, q1, s1);
        if (!(s0[0] > -1e6f && s0[0] < 1e6f && s0[1] > -1e6f && s0[1] < 1e6f && s1[0] > -1e6f && s1[0] < 1e6f && s1[1] > -1e6f &&
              s1[1] < 1e6f))
            continue; /* not finite, or absurdly far off screen */
        line(r, s0, s1, rgb + 3 * a, rgb + 3 * b, alpha);
    }
    return HAIR_OK;
}
