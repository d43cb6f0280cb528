/* Reference renderers of the strands (see raster_reference.h). */
#include "raster_reference.h"

#include <math.h>
#include <string.h>

/* The camera: a view basis and the pixels per unit of x/z, as raster.c
 * sets it up. */
typedef struct ref_view {
    double eye[3], right[3], up[3], fwd[3];
    double focal, cx, cy;
} ref_view;

static void cross(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static void normalize(double a[3])
{
    double l = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    a[0] /= l;
    a[1] /= l;
    a[2] /= l;
}

static void make_view(const hair_camera *c, uint32_t width, uint32_t height, ref_view *v)
{
    double up[3];
    int k;
    for (k = 0; k < 3; k++) {
        v->eye[k] = c->eye[k];
        v->fwd[k] = (double)c->target[k] - c->eye[k];
        up[k] = c->up[k];
    }
    normalize(v->fwd);
    cross(v->fwd, up, v->right);
    normalize(v->right);
    cross(v->right, v->fwd, v->up);
    v->focal = 0.5 * height / tan(0.5 * c->fov_y);
    v->cx = 0.5 * width;
    v->cy = 0.5 * height;
}

/* Screen position (pixels, y down) and view depth of a world point; 0 when
 * it is behind the near plane. */
static int to_screen(const ref_view *v, const hair_camera *c, const float p[3], double s[3])
{
    double d[3] = {p[0] - v->eye[0], p[1] - v->eye[1], p[2] - v->eye[2]};
    double x = d[0] * v->right[0] + d[1] * v->right[1] + d[2] * v->right[2];
    double y = d[0] * v->up[0] + d[1] * v->up[1] + d[2] * v->up[2];
    double z = d[0] * v->fwd[0] + d[1] * v->fwd[1] + d[2] * v->fwd[2];
    if (z < c->znear) return 0;
    s[0] = v->cx + v->focal * x / z;
    s[1] = v->cy - v->focal * y / z;
    s[2] = z;
    return 1;
}

/* The two vertices of segment `id` drawn with segment step `step`. */
static void segment_vertices(const hair_strands_view *v, uint32_t id, uint32_t step, size_t *a, size_t *b)
{
    const uint32_t S = v->vertices_per_strand - 1, strand = id / S, j0 = id % S, j1 = j0 + step < S ? j0 + step : S;
    *a = (size_t)strand * (S + 1) + j0;
    *b = (size_t)strand * (S + 1) + j1;
}

/* Blends colour c with alpha a over pixel (x, y) unless the z-buffer is in
 * front, in float as the old renderer did. */
static void plot(float *rgba, const float *depth, uint32_t w, uint32_t h, int x, int y, float z, const float c[3], float a)
{
    size_t at;
    float *p;
    if (x < 0 || y < 0 || x >= (int)w || y >= (int)h || a <= 0) return;
    at = (size_t)y * w + (size_t)x;
    if (z >= depth[at]) return;
    p = rgba + 4 * at;
    p[0] = c[0] * a + p[0] * (1 - a);
    p[1] = c[1] * a + p[1] * (1 - a);
    p[2] = c[2] * a + p[2] * (1 - a);
    p[3] = a + p[3] * (1 - a);
}

/* ---- 4 x 4 supersampled bands ------------------------------------------ */

/* Share of pixel (x, y)'s 16 subsamples inside the band of s0 -> s1. */
static double band_coverage(const double s0[3], const double s1[3], int steep, int x, int y)
{
    const double m0 = steep ? s0[1] : s0[0], m1 = steep ? s1[1] : s1[0];
    const double n0 = steep ? s0[0] : s0[1], n1 = steep ? s1[0] : s1[1];
    const double slope = (n1 - n0) / (m1 - m0), half = 0.5 * sqrt(1 + slope * slope);
    int i, j, in = 0;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            const double px = x + (i + 0.5) / 4, py = y + (j + 0.5) / 4;
            const double m = steep ? py : px, n = steep ? px : py;
            const int along = m1 > m0 ? (m >= m0 && m < m1) : (m > m1 && m <= m0);
            in += along && fabs(n - (n0 + (m - m0) * slope)) < half;
        }
    return in / 16.0;
}

void reference_supersampled(float *rgba, const float *depth, uint32_t width, uint32_t height, const hair_camera *cam, const hair_strands_view *v,
                            const float *rgb, const uint32_t *order, uint32_t count, const hair_lod *lod)
{
    const uint32_t step = lod && lod->segment_step > 1 ? lod->segment_step : 1;
    const double alpha = lod ? lod->alpha : 0.5;
    ref_view view;
    uint32_t i;
    make_view(cam, width, height, &view);
    for (i = 0; i < count; i++) {
        double s0[3], s1[3], m0, m1;
        float c[3];
        size_t a, b;
        int steep, x, y, x0, x1, y0, y1, k;
        segment_vertices(v, order[i], step, &a, &b);
        if (!to_screen(&view, cam, v->positions + 3 * a, s0) || !to_screen(&view, cam, v->positions + 3 * b, s1)) continue;
        steep = fabs(s1[1] - s0[1]) > fabs(s1[0] - s0[0]);
        m0 = steep ? s0[1] : s0[0];
        m1 = steep ? s1[1] : s1[0];
        if (m0 == m1) continue;
        x0 = (int)floor(fmin(s0[0], s1[0]) - 1.5);
        x1 = (int)floor(fmax(s0[0], s1[0]) + 1.5);
        y0 = (int)floor(fmin(s0[1], s1[1]) - 1.5);
        y1 = (int)floor(fmax(s0[1], s1[1]) + 1.5);
        for (y = y0 < 0 ? 0 : y0; y <= y1 && y < (int)height; y++)
            for (x = x0 < 0 ? 0 : x0; x <= x1 && x < (int)width; x++) {
                double cover = band_coverage(s0, s1, steep, x, y), t;
                if (cover <= 0) continue;
                t = ((steep ? y + 0.5 : x + 0.5) - m0) / (m1 - m0);
                t = t < 0 ? 0 : t > 1 ? 1 : t;
                for (k = 0; k < 3; k++) c[k] = (float)(rgb[3 * a + k] + t * ((double)rgb[3 * b + k] - rgb[3 * a + k]));
                plot(rgba, depth, width, height, x, y, (float)(s0[2] + t * (s1[2] - s0[2])), c, (float)(alpha * cover));
            }
    }
}

/* ---- Wu's lines, both ends drawn (the preview before) ------------------- */

static void wu_line(float *rgba, const float *depth, uint32_t w, uint32_t h, const float s0[3], const float s1[3], const float *c0,
                    const float *c1, float alpha)
{
    float dx = s1[0] - s0[0], dy = s1[1] - s0[1], adx = dx < 0 ? -dx : dx, ady = dy < 0 ? -dy : dy;
    int steep = ady > adx, i, n;
    float len = steep ? ady : adx, c[3];
    if (len < 1e-6f) {
        plot(rgba, depth, w, h, (int)s0[0], (int)s0[1], s0[2], c0, alpha);
        return;
    }
    if (len > 8192) return;
    n = (int)len + 1;
    for (i = 0; i <= n; i++) {
        float t = (float)i / (float)n, x = s0[0] + t * dx, y = s0[1] + t * dy, z = s0[2] + t * (s1[2] - s0[2]), f;
        int k;
        for (k = 0; k < 3; k++) c[k] = c0[k] + t * (c1[k] - c0[k]);
        if (steep) {
            float xc = x - 0.5f;
            int xi = (int)(xc < 0 ? xc - 1 : xc);
            f = xc - (float)xi;
            plot(rgba, depth, w, h, xi, (int)y, z, c, alpha * (1 - f));
            plot(rgba, depth, w, h, xi + 1, (int)y, z, c, alpha * f);
        } else {
            float yc = y - 0.5f;
            int yi = (int)(yc < 0 ? yc - 1 : yc);
            f = yc - (float)yi;
            plot(rgba, depth, w, h, (int)x, yi, z, c, alpha * (1 - f));
            plot(rgba, depth, w, h, (int)x, yi + 1, z, c, alpha * f);
        }
    }
}

void reference_wu(float *rgba, const float *depth, uint32_t width, uint32_t height, const hair_camera *cam, const hair_strands_view *v,
                  const float *rgb, const uint32_t *order, uint32_t count, const hair_lod *lod)
{
    const uint32_t step = lod && lod->segment_step > 1 ? lod->segment_step : 1;
    const float alpha = lod ? lod->alpha : 0.5f;
    ref_view view;
    uint32_t i;
    make_view(cam, width, height, &view);
    for (i = 0; i < count; i++) {
        double d0[3], d1[3];
        float s0[3], s1[3];
        size_t a, b;
        int k;
        segment_vertices(v, order[i], step, &a, &b);
        if (!to_screen(&view, cam, v->positions + 3 * a, d0) || !to_screen(&view, cam, v->positions + 3 * b, d1)) continue;
        for (k = 0; k < 3; k++) {
            s0[k] = (float)d0[k];
            s1[k] = (float)d1[k];
        }
        if (!(fabsf(s0[0]) < 1e6f && fabsf(s0[1]) < 1e6f && fabsf(s1[0]) < 1e6f && fabsf(s1[1]) < 1e6f)) continue;
        wu_line(rgba, depth, width, height, s0, s1, rgb + 3 * a, rgb + 3 * b, alpha);
    }
}

double reference_rms(const float *a, const float *b, uint32_t width, uint32_t height)
{
    double se = 0;
    size_t i, n = (size_t)width * height;
    int c;
    for (i = 0; i < n; i++)
        for (c = 0; c < 3; c++) {
            double d = (double)a[4 * i + c] - b[4 * i + c];
            se += d * d;
        }
    return sqrt(se / (3.0 * (double)n));
}
