/*
 * The software preview renderer (paper §6, headless): what the demo draws
 * with OpenGL, into a float RGBA buffer in caller memory, so tools, tests
 * and the bindings make pictures without a GPU.
 *
 * Triangles (a head mesh) are drawn first with a z-buffer and a simple
 * Lambert light. Strands follow as antialiased lines in visibility order
 * (order.c) with depth tested against the z-buffer but not written, each
 * pixel blended over with alpha = the level of detail's alpha times the
 * line's coverage there, colours interpolated along the segment from the
 * per-vertex shading (shade.c).
 *
 * A line is one pixel wide. Along its major axis it is sampled at the
 * pixel centres in [start, end): half-open, so consecutive segments of a
 * polyline share no column and a joint is not blended twice (Wu's lines,
 * with both ends drawn, put a bead at every joint). Across, a column sees
 * the line 1 / cos(slope) thick, centred where the line crosses the column's
 * centre, and each of the 2 or 3 pixels it overlaps is covered by the
 * overlap (a box filter): the coverage summed over a column is the line's
 * length per column, the same at every slope and along the whole polyline.
 *
 * The strands can be drawn in one pass (hair_raster_strands) or binned into
 * tiles first and drawn tile by tile, on any threads (hair_raster_bin_strands,
 * hair_raster_draw_tiles): a tile clips every line to itself and computes
 * each column from the segment's setup and the column's index alone, never
 * from the column before, so a pixel gets the same bits whichever tile or
 * pass draws it.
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

static uint32_t tiles_of(uint32_t pixels)
{
    return (pixels + HAIR_RASTER_TILE - 1) / HAIR_RASTER_TILE;
}

size_t hair_raster_size(uint32_t width, uint32_t height)
{
    if (width < 1 || height < 1 || width > 16384 || height > 16384) return 0;
    return sizeof(hair_raster) + 2 * HAIR__ALIGN + sizeof(float) * (size_t)width * height * 5 +
           (2 * sizeof(uint32_t) + 1) * (size_t)tiles_of(width) * tiles_of(height) + sizeof(uint32_t);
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
    r->tiles_x = tiles_of(width);
    r->tiles_y = tiles_of(height);
    r->tile_start = (uint32_t *)(r->depth + (size_t)width * height);
    r->tile_cursor = r->tile_start + (size_t)r->tiles_x * r->tiles_y + 1;
    r->tile_depth = (uint8_t *)(r->tile_cursor + (size_t)r->tiles_x * r->tiles_y);
    memset(r->tile_depth, 0, (size_t)r->tiles_x * r->tiles_y);
    r->binned = 0;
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
    memset(r->tile_depth, 0, (size_t)r->tiles_x * r->tiles_y);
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
                r->tile_depth[(size_t)(y / HAIR_RASTER_TILE) * r->tiles_x + (size_t)(x / HAIR_RASTER_TILE)] = 1;
                r->rgba[4 * at] = rgb[0] * shade;
                r->rgba[4 * at + 1] = rgb[1] * shade;
                r->rgba[4 * at + 2] = rgb[2] * shade;
                r->rgba[4 * at + 3] = 1.0f;
            }
    }
    return HAIR_OK;
}

/* ---- antialiased lines --------------------------------------------------------- */

/* A hint that *p will be read soon (the tiles read segments in an order no
 * hardware prefetcher follows); nothing where the compiler has no such
 * builtin. */
#if defined(__GNUC__) || defined(__clang__)
#define HAIR__PREFETCH(p) __builtin_prefetch(p)
#else
#define HAIR__PREFETCH(p) ((void)0)
#endif

/* The column loop is made twice, with and without the depth test, by
 * inlining it into both branches of draw_segment. */
#if defined(__GNUC__) || defined(__clang__)
#define HAIR__ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define HAIR__ALWAYS_INLINE inline
#endif

static int ifloor(float x)
{
    int i = (int)x;
    return i - (x < (float)i);
}

/* Pixels [x0, x1) x [y0, y1) a draw may write. */
typedef struct clip_rect {
    int x0, y0, x1, y1;
} clip_rect;

/* Blends RGBA colour c (alpha 1) with alpha a over pixel p, unless the
 * head is in front when depth is tested (hair tests depth but does not
 * write it). */
static HAIR__ALWAYS_INLINE void blend(float *restrict p, const float *restrict depth, int test_depth, float z, const float c[4], float a)
{
    if (test_depth && z >= *depth) return;
    p[0] = c[0] * a + p[0] * (1 - a);
    p[1] = c[1] * a + p[1] * (1 - a);
    p[2] = c[2] * a + p[2] * (1 - a);
    p[3] = c[3] * a + p[3] * (1 - a);
}

/* The segment from screen point s0 to s1 (pixels, view depth), colours c0
 * to c1, made ready for its columns; 0 when it covers none. All a column
 * needs is here, so drawing it costs no division, root or branch. */
static int segment_setup(const float s0[3], const float s1[3], const float c0[3], const float c1[3], hair__segment *o)
{
    const float dx = s1[0] - s0[0], dy = s1[1] - s0[1];
    const int steep = (dy < 0 ? -dy : dy) > (dx < 0 ? -dx : dx);
    const float m0 = steep ? s0[1] : s0[0], m1 = steep ? s1[1] : s1[0];
    const float n0 = steep ? s0[0] : s0[1], n1 = steep ? s1[0] : s1[1], dm = m1 - m0;
    float inv, half;
    int k;
    if (dm == 0) return 0; /* no length: covers no column centre */
    inv = 1.0f / dm;
    o->m0 = m0;
    o->n0 = n0;
    o->ns = (n1 - n0) * inv;
    o->z0 = s0[2];
    o->zs = (s1[2] - s0[2]) * inv;
    for (k = 0; k < 3; k++) {
        o->c0[k] = c0[k];
        o->cs[k] = (c1[k] - c0[k]) * inv;
    }
    o->c0[3] = 1.0f;
    o->cs[3] = 0.0f;
    half = 0.5f * sqrtf(1.0f + o->ns * o->ns); /* half of 1 / cos(slope) */
    o->half = steep ? -half : half;
    /* the columns whose centres lie in [m0, m1), or (m1, m0] going back:
     * half-open, so the next segment of the strand takes over at m1 */
    if (dm > 0) {
        o->lo = -ifloor(0.5f - m0);
        o->hi = -ifloor(0.5f - m1) - 1;
    } else {
        o->lo = ifloor(m1 - 0.5f) + 1;
        o->hi = ifloor(m0 - 0.5f);
    }
    return o->lo <= o->hi;
}

/* Where segment s crosses the centre of column i, across. */
static float column_n(const hair__segment *s, int i)
{
    return s->n0 + ((float)i + 0.5f - s->m0) * s->ns;
}

/* One segment clipped to the rectangle (its depth tested or not). Each
 * column's values come from the segment and the column's index alone, so
 * any clip draws the same bits where it draws, and a tile that draws the
 * segment in part draws what the whole would have there. */
static HAIR__ALWAYS_INLINE void segment_columns(hair_raster *r, const hair__segment *seg, float alpha, const clip_rect *clip, const int test_depth)
{
    const hair__segment s = *seg; /* a copy the pixel stores cannot alias */
    float *restrict rgba = r->rgba;
    const float *restrict depth = r->depth;
    const int steep = s.half < 0;
    const float half = steep ? -s.half : s.half;
    const int mlo = steep ? clip->y0 : clip->x0, mhi = steep ? clip->y1 : clip->x1;
    const int nlo = steep ? clip->x0 : clip->y0, nhi = steep ? clip->x1 : clip->y1;
    const size_t mstride = steep ? r->width : 1, nstride = steep ? 1 : r->width;
    const int lo = s.lo > mlo ? s.lo : mlo, hi = s.hi < mhi - 1 ? s.hi : mhi - 1;
    int i, k;
    for (i = lo; i <= hi; i++) {
        /* the line crosses the column's centre at n; it covers [e0, e1)
         * across, at most 3 pixels as 1 <= e1 - e0 <= sqrt 2 */
        const float d = (float)i + 0.5f - s.m0, n = s.n0 + d * s.ns, z = s.z0 + d * s.zs;
        const float e0 = n - half, e1 = n + half;
        const int k0 = ifloor(e0);
        const float f1 = (float)(k0 + 1), f2 = f1 + 1.0f;
        const size_t at = (size_t)i * mstride + (size_t)k0 * nstride;
        float c[4];
        for (k = 0; k < 4; k++) c[k] = s.c0[k] + d * s.cs[k];
        if (k0 >= nlo && k0 < nhi) blend(rgba + 4 * at, depth + at, test_depth, z, c, alpha * ((e1 < f1 ? e1 : f1) - e0));
        if (k0 + 1 >= nlo && k0 + 1 < nhi)
            blend(rgba + 4 * (at + nstride), depth + at + nstride, test_depth, z, c, alpha * (e1 - f1 < 1.0f ? e1 - f1 : 1.0f));
        if (e1 > f2 && k0 + 2 >= nlo && k0 + 2 < nhi)
            blend(rgba + 4 * (at + 2 * nstride), depth + at + 2 * nstride, test_depth, z, c, alpha * (e1 - f2));
    }
}

/* A depth test where the triangles left nothing to test against changes
 * nothing, so such a clip skips it. */
static void draw_segment(hair_raster *r, const hair__segment *s, float alpha, const clip_rect *clip, int test_depth)
{
    if (test_depth) segment_columns(r, s, alpha, clip, 1);
    else segment_columns(r, s, alpha, clip, 0);
}

/* The pixels a segment may write, [*x0, *x1] x [*y0, *y1] (from its end
 * columns, as draw_segment computes them). */
static void segment_box(const hair__segment *s, int *x0, int *y0, int *x1, int *y1)
{
    const float na = column_n(s, s->lo), nb = column_n(s, s->hi), half = s->half < 0 ? -s->half : s->half;
    const int k0 = ifloor((na < nb ? na : nb) - half), k1 = ifloor((na < nb ? nb : na) + half) + 1;
    const int steep = s->half < 0;
    *x0 = steep ? k0 : s->lo;
    *x1 = steep ? k1 : s->hi;
    *y0 = steep ? s->lo : k0;
    *y1 = steep ? s->hi : k1;
}

/* A strand's drawn vertices (every step-th and the tip) in view space (q,
 * for the near plane's clip) and on the screen (s). */
typedef struct strand_screen {
    float q[HAIR_MAX_SEGMENTS + 1][3], s[HAIR_MAX_SEGMENTS + 1][3];
} strand_screen;

static void strand_to_screen(const view *v, const float *p, uint32_t S, uint32_t step, strand_screen *out)
{
    uint32_t j;
    for (j = 0;; j = j + step < S ? j + step : S) {
        to_view(v, p + 3 * j, out->q[j]);
        project(v, out->q[j], out->s[j]);
        if (j == S) break;
    }
}

/* Segment j0 -> j1 of a strand on the screen (out): clipped to the near
 * plane; 0 when nothing of it can be seen (behind the near plane, not
 * finite, absurdly far off screen, no column). box (may be NULL) receives
 * pixels [box[0], box[2]] x [box[1], box[3]] that hold every pixel it
 * writes: its columns lie within half a pixel of its ends, and a column's
 * pixels within sqrt(2) / 2 of the line. */
static int strand_segment(const view *v, const strand_screen *st, const float *rgb, uint32_t j0, uint32_t j1, hair__segment *out, int box[4])
{
    const float *s0 = st->s[j0], *s1 = st->s[j1];
    float c0[3], c1[3], q0[3], q1[3], n0[3], n1[3];
    if (st->q[j0][2] < v->znear || st->q[j1][2] < v->znear) {
        float *lo, *hi, t;
        int k;
        if (st->q[j0][2] < v->znear && st->q[j1][2] < v->znear) return 0;
        memcpy(q0, st->q[j0], sizeof q0);
        memcpy(q1, st->q[j1], sizeof q1);
        lo = q0[2] < v->znear ? q0 : q1;
        hi = lo == q0 ? q1 : q0;
        t = (v->znear - lo[2]) / (hi[2] - lo[2]);
        for (k = 0; k < 3; k++) lo[k] += t * (hi[k] - lo[k]);
        project(v, q0, n0);
        project(v, q1, n1);
        s0 = n0;
        s1 = n1;
    }
    if (!(s0[0] > -1e6f && s0[0] < 1e6f && s0[1] > -1e6f && s0[1] < 1e6f && s1[0] > -1e6f && s1[0] < 1e6f && s1[1] > -1e6f &&
          s1[1] < 1e6f))
        return 0; /* not finite, or absurdly far off screen */
    memcpy(c0, rgb + 3 * j0, sizeof c0);
    memcpy(c1, rgb + 3 * j1, sizeof c1);
    if (box) {
        box[0] = ifloor((s0[0] < s1[0] ? s0[0] : s1[0]) - 1.0f);
        box[1] = ifloor((s0[1] < s1[1] ? s0[1] : s1[1]) - 1.0f);
        box[2] = ifloor((s0[0] < s1[0] ? s1[0] : s0[0]) + 1.0f);
        box[3] = ifloor((s0[1] < s1[1] ? s1[1] : s0[1]) + 1.0f);
    }
    return segment_setup(s0, s1, c0, c1, out);
}

/* The checks hair_raster_strands and hair_raster_bin_strands share; the
 * view and the alpha on success. */
static hair_result check_strands(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const float *rgb, uint32_t rgb_floats,
                                 const uint32_t *order, uint32_t segment_count, const hair_lod *lod, const char *fn, view *v, float *alpha)
{
    const uint32_t S = ctx ? ctx->strands.segments : 0;
    uint32_t i;
    *alpha = lod ? lod->alpha : 0.5f;
    if (!r || r->magic != HAIR__RASTER_MAGIC) return HAIR_E_ARGUMENT;
    if (!ctx || !rgb || (!order && segment_count)) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "%s: a pointer is NULL", fn);
    if (!make_view(cam, r, v)) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "%s: bad camera (struct_size, finite eye/target/up, fov_y in (0.01, 3), znear > 0)", fn);
    if (!hair__finite(*alpha) || *alpha < 0 || *alpha > 1) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "%s: lod.alpha = %g must be in [0, 1]", fn, (double)*alpha);
    if ((uint64_t)ctx->owned * (S + 1) * 3 > rgb_floats)
        return hair__fail(HAIR__MSG(r), HAIR_E_CAPACITY, "%s: rgb holds %u floats, the strands need %u", fn, rgb_floats, ctx->owned * (S + 1) * 3);
    for (i = 0; i < segment_count; i++)
        if (order[i] >= ctx->owned * S)
            return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "%s: order[%u] = %u is not a segment id (below %u)", fn, i, order[i], ctx->owned * S);
    return HAIR_OK;
}

hair_result hair_raster_strands(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const float *rgb, uint32_t rgb_floats,
                                const uint32_t *order, uint32_t segment_count, const hair_lod *lod)
{
    const uint32_t S = ctx ? ctx->strands.segments : 0, step = hair__lod_step(lod);
    clip_rect all;
    hair_result rc;
    view v;
    float alpha;
    uint32_t i;
    rc = check_strands(r, cam, ctx, rgb, rgb_floats, order, segment_count, lod, "hair_raster_strands", &v, &alpha);
    if (rc != HAIR_OK) return rc;
    all.x0 = all.y0 = 0;
    all.x1 = (int)r->width;
    all.y1 = (int)r->height;
    for (i = 0; i < segment_count; i++) {
        /* one segment's two drawn vertices projected as a strand's are */
        const uint32_t strand = order[i] / S, j0 = order[i] % S, j1 = j0 + step < S ? j0 + step : S;
        const float *p = ctx->positions + (size_t)strand * (S + 1) * 3;
        strand_screen st;
        hair__segment s;
        if (!hair__lod_keep(ctx, lod, strand) || j0 % step) continue; /* not drawn at this level of detail */
        to_view(&v, p + 3 * j0, st.q[j0]);
        project(&v, st.q[j0], st.s[j0]);
        to_view(&v, p + 3 * j1, st.q[j1]);
        project(&v, st.q[j1], st.s[j1]);
        if (strand_segment(&v, &st, rgb + (size_t)strand * (S + 1) * 3, j0, j1, &s, NULL)) draw_segment(r, &s, alpha, &all, 1);
    }
    return HAIR_OK;
}

/* ---- tiles ----------------------------------------------------------------------- */

/* A segment over at most this many tiles is listed in each of them; a
 * longer one goes to the wide list every tile reads, so the lists hold at
 * most 4 entries a segment. */
#define HAIR__TILES_LISTED 4u
/* The tiles of a segment packed in 32 bits: first tile x and y (8 bits
 * each), the spans in x and y minus one (7 bits each, saturated), and a bit
 * the listing sets (an order that names a segment twice is refused); none:
 * not drawn. */
#define HAIR__TILES_NONE 0x7FFFFFFFu
#define HAIR__TILES_SEEN 0x80000000u

size_t hair_raster_bins_size(const hair_ctx *ctx)
{
    hair_strands_view v;
    size_t n;
    if (!ctx) return 0;
    hair_strands_get_view(ctx, &v);
    n = (size_t)v.strand_count * (v.vertices_per_strand ? v.vertices_per_strand - 1 : 0);
    /* per segment id: the segment and its tiles; per order entry: up to 4
     * tile entries and a wide one */
    return HAIR__ALIGN + n * (sizeof(hair__segment) + sizeof(uint32_t) + (HAIR__TILES_LISTED + 1) * sizeof(uint32_t));
}

/* The packed tiles of pixels [x0, x1] x [y0, y1]; HAIR__TILES_NONE off the
 * picture. */
static uint32_t box_tiles(const hair_raster *r, int x0, int y0, int x1, int y1)
{
    uint32_t tx0, ty0, tx1, ty1;
    if (x1 < 0 || y1 < 0 || x0 >= (int)r->width || y0 >= (int)r->height) return HAIR__TILES_NONE;
    tx0 = x0 < 0 ? 0 : (uint32_t)x0 / HAIR_RASTER_TILE;
    ty0 = y0 < 0 ? 0 : (uint32_t)y0 / HAIR_RASTER_TILE;
    tx1 = (x1 >= (int)r->width ? r->width - 1 : (uint32_t)x1) / HAIR_RASTER_TILE;
    ty1 = (y1 >= (int)r->height ? r->height - 1 : (uint32_t)y1) / HAIR_RASTER_TILE;
    tx1 = tx1 - tx0 > 127 ? 127 : tx1 - tx0;
    ty1 = ty1 - ty0 > 127 ? 127 : ty1 - ty0;
    return tx0 | ty0 << 8 | tx1 << 16 | ty1 << 23;
}

static uint32_t tiles_listed(uint32_t code)
{
    return ((code >> 16 & 127) + 1) * ((code >> 23 & 127) + 1);
}

hair_result hair_raster_bin_strands(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const float *rgb, uint32_t rgb_floats,
                                    const uint32_t *order, uint32_t segment_count, const hair_lod *lod, void *bins, size_t bins_bytes,
                                    uint32_t *tiles)
{
    const uint32_t S = ctx ? ctx->strands.segments : 0, step = hair__lod_step(lod);
    hair__segment *segs;
    uint32_t *codes, *entries, *wide, *start, *cursor, ntiles, i, t, x, y, strand, j;
    size_t ids;
    hair_result rc;
    view v;
    float alpha;
    if (tiles) *tiles = 0;
    rc = check_strands(r, cam, ctx, rgb, rgb_floats, order, segment_count, lod, "hair_raster_bin_strands", &v, &alpha);
    if (rc != HAIR_OK) return rc;
    if (!tiles) return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_bin_strands: tiles is NULL");
    if (!bins || bins_bytes < hair_raster_bins_size(ctx))
        return hair__fail(HAIR__MSG(r), HAIR_E_MEMORY, "hair_raster_bin_strands: bins hold %u bytes, hair_raster_bins_size says %u",
                          (unsigned)(bins ? bins_bytes : 0), (unsigned)hair_raster_bins_size(ctx));
    ids = (size_t)ctx->owned * S;
    segs = (hair__segment *)(((uintptr_t)bins + HAIR__ALIGN - 1) & ~(uintptr_t)(HAIR__ALIGN - 1));
    codes = (uint32_t *)(segs + ids);
    entries = codes + ids;
    wide = entries + (size_t)HAIR__TILES_LISTED * ids;
    ntiles = r->tiles_x * r->tiles_y;
    start = r->tile_start;
    cursor = r->tile_cursor;
    /* every segment drawn at the level of detail made ready, placed in its
     * tiles and counted there, strand by strand in memory order */
    for (i = 0; i < ids; i++) codes[i] = HAIR__TILES_NONE;
    memset(start, 0, sizeof(uint32_t) * ((size_t)ntiles + 1));
    for (strand = 0; strand < ctx->owned; strand++) {
        strand_screen st;
        if (!hair__lod_keep(ctx, lod, strand)) continue;
        strand_to_screen(&v, ctx->positions + (size_t)strand * (S + 1) * 3, S, step, &st);
        for (j = 0; j < S; j += step) {
            const size_t id = (size_t)strand * S + j;
            uint32_t code;
            int box[4];
            if (!strand_segment(&v, &st, rgb + (size_t)strand * (S + 1) * 3, j, j + step < S ? j + step : S, &segs[id], box)) continue;
            codes[id] = code = box_tiles(r, box[0], box[1], box[2], box[3]);
            if (code == HAIR__TILES_NONE || tiles_listed(code) > HAIR__TILES_LISTED) continue;
            for (y = (code >> 8 & 255); y <= (code >> 8 & 255) + (code >> 23 & 127); y++)
                for (x = (code & 255); x <= (code & 255) + (code >> 16 & 127); x++) start[y * r->tiles_x + x + 1]++;
        }
    }
    for (t = 0; t < ntiles; t++) {
        start[t + 1] += start[t];
        cursor[t] = start[t];
    }
    /* then list them in order: the one pass with the order's random reach,
     * over 4 bytes a segment; a tile's list ends at its cursor (an order
     * may hold fewer segments than the level of detail draws) */
    r->wide_count = 0;
    r->binned = 0;
    for (i = 0; i < segment_count; i++) {
        const uint32_t code = codes[order[i]];
        if (code == HAIR__TILES_NONE) continue;
        if (code & HAIR__TILES_SEEN)
            return hair__fail(HAIR__MSG(r), HAIR_E_ARGUMENT, "hair_raster_bin_strands: order[%u] = %u names a segment the order named before", i, order[i]);
        codes[order[i]] = code | HAIR__TILES_SEEN;
        if (tiles_listed(code) > HAIR__TILES_LISTED) {
            wide[r->wide_count++] = i;
            continue;
        }
        for (y = (code >> 8 & 255); y <= (code >> 8 & 255) + (code >> 23 & 127); y++)
            for (x = (code & 255); x <= (code & 255) + (code >> 16 & 127); x++) entries[cursor[y * r->tiles_x + x]++] = i;
    }
    r->segments = segs;
    r->order = order;
    r->entries = entries;
    r->wide = wide;
    r->alpha = alpha;
    r->binned = 1;
    *tiles = ntiles;
    return HAIR_OK;
}

/* Tile t's segments, its own list merged with the wide list in order. */
static void draw_tile(hair_raster *r, uint32_t t)
{
    const uint32_t tx = t % r->tiles_x, ty = t / r->tiles_x;
    const uint32_t *e = r->entries + r->tile_start[t], *end = r->entries + r->tile_cursor[t];
    const uint32_t *w = r->wide, *wend = r->wide + r->wide_count;
    const int test_depth = r->tile_depth[t];
    clip_rect clip;
    clip.x0 = (int)(tx * HAIR_RASTER_TILE);
    clip.y0 = (int)(ty * HAIR_RASTER_TILE);
    clip.x1 = clip.x0 + HAIR_RASTER_TILE < (int)r->width ? clip.x0 + HAIR_RASTER_TILE : (int)r->width;
    clip.y1 = clip.y0 + HAIR_RASTER_TILE < (int)r->height ? clip.y0 + HAIR_RASTER_TILE : (int)r->height;
    while (e < end || w < wend) {
        const hair__segment *s;
        if (e + 8 < end) HAIR__PREFETCH(&r->segments[r->order[e[8]]]);
        if (w == wend || (e < end && *e < *w)) s = &r->segments[r->order[*e++]];
        else {
            int x0, y0, x1, y1;
            s = &r->segments[r->order[*w++]]; /* a wide segment: only where it may write */
            segment_box(s, &x0, &y0, &x1, &y1);
            if (x1 < clip.x0 || x0 >= clip.x1 || y1 < clip.y0 || y0 >= clip.y1) continue;
        }
        draw_segment(r, s, r->alpha, &clip, test_depth);
    }
}

hair_result hair_raster_draw_tiles(hair_raster *r, uint32_t first, uint32_t count)
{
    uint32_t t;
    if (!r || r->magic != HAIR__RASTER_MAGIC) return HAIR_E_ARGUMENT;
    if (!r->binned) return HAIR_E_STATE;
    if ((uint64_t)first + count > (uint64_t)r->tiles_x * r->tiles_y) return HAIR_E_CAPACITY;
    for (t = first; t < first + count; t++) draw_tile(r, t);
    return HAIR_OK;
}
