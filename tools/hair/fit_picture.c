/*
 * The picture of a fit: the input strands and the fitted model's
 * regenerated strands side by side, the same view, scale and line drawing
 * for both (antialiased lines blended over a light background), the
 * regenerated strands coloured by their fit error (blue within 1% of the
 * mean strand length, through green and yellow to red at 6% and beyond),
 * so the eye goes to where the fit falls short.
 */
#include "fit_picture.h"
#include "../../common/error_ramp.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct view {
    float right[3], up[3], center[3];
    float scale; /* pixels per cm */
    int width, height, x0;
} view;

static void project(const view *v, const float p[3], float *x, float *y)
{
    float d[3] = {p[0] - v->center[0], p[1] - v->center[1], p[2] - v->center[2]};
    *x = (float)v->x0 + 0.5f * (float)v->width + v->scale * (d[0] * v->right[0] + d[1] * v->right[1] + d[2] * v->right[2]);
    *y = 0.5f * (float)v->height - v->scale * (d[0] * v->up[0] + d[1] * v->up[1] + d[2] * v->up[2]);
}

/* Blends colour c at alpha a into pixel (x, y) of the image. */
static void blend(float *img, int w, int h, int x, int y, const float c[3], float a)
{
    float *p;
    if (x < 0 || y < 0 || x >= w || y >= h || !(a > 0)) return;
    p = img + 4 * ((size_t)y * w + x);
    p[0] += a * (c[0] - p[0]);
    p[1] += a * (c[1] - p[1]);
    p[2] += a * (c[2] - p[2]);
}

/* A line by samples half a pixel apart, each splatted bilinearly. */
static void line(float *img, int w, int h, float x0, float y0, float x1, float y1, const float c[3], float alpha)
{
    float len = sqrtf((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
    int n = (int)(2 * len) + 1, i;
    if (n > 100000) return; /* off any sensible view */
    for (i = 0; i <= n; i++) {
        float t = (float)i / (float)n, x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0), fx, fy;
        int ix = (int)floorf(x), iy = (int)floorf(y);
        fx = x - (float)ix;
        fy = y - (float)iy;
        /* alpha per sample so a line's density does not depend on its length */
        blend(img, w, h, ix, iy, c, alpha * 0.5f * (1 - fx) * (1 - fy));
        blend(img, w, h, ix + 1, iy, c, alpha * 0.5f * fx * (1 - fy));
        blend(img, w, h, ix, iy + 1, c, alpha * 0.5f * (1 - fx) * fy);
        blend(img, w, h, ix + 1, iy + 1, c, alpha * 0.5f * fx * fy);
    }
}

static int view_axes(const char *name, float right[3], float up[3])
{
    static const struct {
        const char *name;
        float right[3], up[3];
    } views[] = {
        {"front", {1, 0, 0}, {0, 1, 0}},  {"back", {-1, 0, 0}, {0, 1, 0}}, {"left", {0, 0, 1}, {0, 1, 0}},
        {"right", {0, 0, -1}, {0, 1, 0}}, {"top", {1, 0, 0}, {0, 0, -1}},
    };
    size_t i;
    for (i = 0; i < sizeof views / sizeof views[0]; i++)
        if (!strcmp(name, views[i].name)) {
            memcpy(right, views[i].right, sizeof views[i].right);
            memcpy(up, views[i].up, sizeof views[i].up);
            return 0;
        }
    return -1;
}

float *fit_picture(const hair_ref_strands *in, const hair_ctx *ctx, const hair_fit_report *rep, const char *view_name, int panel, int *width,
                   int *height)
{
    const int W = 2 * panel, H = panel;
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f}, *img, ext = 0;
    const float brown[3] = {0.35f, 0.22f, 0.12f}, bg[4] = {0.93f, 0.93f, 0.94f, 1};
    hair_strands_view sv;
    uint32_t *input_of = NULL;
    view v;
    uint32_t i, k;
    int c;
    if (view_axes(view_name, v.right, v.up)) return NULL;
    for (i = 0; i < in->point_count; i++)
        for (c = 0; c < 3; c++) {
            float x = in->positions[3 * (size_t)i + c];
            if (x == x && x < lo[c]) lo[c] = x;
            if (x == x && x > hi[c]) hi[c] = x;
        }
    for (c = 0; c < 3; c++) {
        v.center[c] = 0.5f * (lo[c] + hi[c]);
        if (hi[c] - lo[c] > ext) ext = hi[c] - lo[c];
    }
    v.scale = ext > 0 ? 0.9f * (float)panel / ext : 1;
    v.width = panel;
    v.height = panel;
    img = (float *)malloc(sizeof(float) * 4 * (size_t)W * H);
    if (!img) return NULL;
    for (i = 0; i < (uint32_t)(W * H); i++) memcpy(img + 4 * (size_t)i, bg, sizeof bg);
    /* the input, left */
    v.x0 = 0;
    for (i = 0; i < in->strand_count; i++)
        for (k = in->first_point[i]; k + 1 < in->first_point[i + 1]; k++) {
            float x0, y0, x1, y1;
            project(&v, in->positions + 3 * (size_t)k, &x0, &y0);
            project(&v, in->positions + 3 * (size_t)k + 3, &x1, &y1);
            if (x0 == x0 && x1 == x1) line(img, W, H, x0, y0, x1, y1, brown, 0.5f);
        }
    /* the regenerated strands, right, by error: the report is by input
     * strand, the buffer by the model's sample */
    v.x0 = panel;
    hair_strands_get_view(ctx, &sv);
    if (rep && rep->strand_reports && rep->fitted && (input_of = (uint32_t *)malloc(sizeof(uint32_t) * rep->fitted)) != NULL)
        for (i = 0; i < rep->strands; i++)
            if (rep->strand_reports[i].sample < rep->fitted) input_of[rep->strand_reports[i].sample] = i;
    for (i = 0; i < sv.strand_count; i++) {
        const float *p = sv.positions + 3 * (size_t)i * sv.vertices_per_strand;
        float col[3];
        hair_strand_info si;
        si.struct_size = sizeof si;
        memcpy(col, brown, sizeof col);
        if (input_of && hair_strand_get_info(ctx, i, &si) == HAIR_OK && si.sample < rep->fitted && rep->mean_length > 0)
            error_ramp(rep->strand_reports[input_of[si.sample]].mean / rep->mean_length, col);
        for (k = 0; k + 1 < sv.vertices_per_strand; k++) {
            float x0, y0, x1, y1;
            project(&v, p + 3 * k, &x0, &y0);
            project(&v, p + 3 * k + 3, &x1, &y1);
            line(img, W, H, x0, y0, x1, y1, col, 0.5f);
        }
    }
    free(input_of);
    /* a divider */
    for (i = 0; i < (uint32_t)H; i++) {
        float *q = img + 4 * ((size_t)i * W + panel);
        q[0] = q[1] = q[2] = 0.6f;
    }
    *width = W;
    *height = H;
    return img;
}
