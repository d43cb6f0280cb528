/*
 * The demo's OpenGL 2.1 renderer (paper §6): the head lit, then the strands
 * as GL_LINES with GL_LINE_SMOOTH and alpha blending, drawn far to near in
 * libhair's visibility order with depth writes off, coloured per vertex by
 * libhair's Kajiya-Kay shading times the opacity-shadow-map transmittance.
 * Immediate mode (glBegin/glEnd, the paper's path) or vertex arrays. Each
 * stage is cached: shadows only when the strands or the light change,
 * shading and ordering when the strands or the view change. Overlays:
 * skeletons (yellow), contours (green), the selected control points.
 */
#define GLFW_INCLUDE_NONE
#include "app.h"
#include "../common/atomic_file.h"
#include "../common/image.h"

#include <epoxy/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct render_cache {
    float *rgb, *trans;
    uint32_t *order;
    size_t rgb_cap, trans_cap, order_cap;
    void *scratch;
    size_t scratch_bytes;
    void *shadow_mem;
    hair_shadow *shadow;
    uint32_t order_count;
    /* keys of what the caches were computed for */
    int valid_shade, valid_trans, valid_order;
    uint32_t serial_shade, serial_trans, serial_order;
    float eye_shade[3], eye_order[3], light_trans[3], light_shade[3], color_shade[3];
    int shadows_shade, lod_strands, lod_step, fit_view_shade;
    /* vertex-array path */
    float *va;
    size_t va_cap;
    /* overlays */
    float *skel, *cont;
    size_t skel_n, cont_n, skel_cap, cont_cap;
    uint32_t overlay_version, overlay_serial;
    int overlay_valid;
} render_cache;

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    void *n;
    if (need <= *cap) return 0;
    n = realloc(*p, need * elem);
    if (!n) return -1;
    *p = n;
    *cap = need;
    return 0;
}

int render_init(app *a)
{
    hair_shadow_desc sd;
    size_t bytes;
    render_cache *rc = calloc(1, sizeof *rc);
    if (!rc) return -1;
    a->rc = rc;
    rc->scratch_bytes = hair_order_scratch_size(4096);
    rc->scratch = malloc(rc->scratch_bytes);
    hair_shadow_desc_init(&sd);
    bytes = hair_shadow_size(&sd);
    rc->shadow_mem = malloc(bytes);
    if (!rc->scratch || !rc->shadow_mem || hair_shadow_init(&sd, rc->shadow_mem, bytes, &rc->shadow) != HAIR_OK) return -1;
    return 0;
}

void render_shutdown(app *a)
{
    render_cache *rc = a->rc;
    if (!rc) return;
    free(rc->rgb); free(rc->trans); free(rc->order); free(rc->scratch); free(rc->shadow_mem);
    free(rc->va); free(rc->skel); free(rc->cont);
    free(rc);
    a->rc = NULL;
}

void render_invalidate(app *a)
{
    render_cache *rc = a->rc;
    a->version++;
    if (!rc) return;
    rc->valid_shade = rc->valid_trans = rc->valid_order = rc->overlay_valid = 0;
}

static int same3(const float *x, const float *y) { return x[0] == y[0] && x[1] == y[1] && x[2] == y[2]; }

/* Stages 1-4 of a frame, each timed into a->stats. */
void render_prepare(app *a)
{
    render_cache *rc = a->rc;
    hair_strands_view v;
    hair_lod lod;
    uint32_t serial;
    size_t nv;
    float eye[3], dir[3];
    double t0 = app_now(), t1;
    int i;
    if (update_pool_run(a->pool, a->ctx) != HAIR_OK) app_status(a, "update: %s", hair_ctx_message(a->ctx));
    t1 = app_now();
    a->stats.update = (t1 - t0) * 1e3;
    hair_strands_get_view(a->ctx, &v);
    serial = hair_strands_serial(a->ctx);
    nv = (size_t)v.strand_count * v.vertices_per_strand;
    if (grow((void **)&rc->rgb, &rc->rgb_cap, nv ? nv : 1, 3 * sizeof(float)) ||
        grow((void **)&rc->trans, &rc->trans_cap, nv ? nv : 1, sizeof(float)))
        return;
    camera_eye(&a->cam, eye);

    /* shadows: rebuilt only when the strands or the light changed */
    t0 = app_now();
    if (a->rs.shadows && nv) {
        if (!rc->valid_trans || rc->serial_trans != serial || !same3(rc->light_trans, a->rs.light)) {
            if (hair_shadow_build(rc->shadow, a->ctx, a->rs.light) != HAIR_OK ||
                hair_shadow_transmittance(rc->shadow, a->ctx, rc->trans, (uint32_t)nv) != HAIR_OK) {
                app_status(a, "shadows failed");
                a->rs.shadows = 0;
            } else {
                rc->valid_trans = 1;
                rc->serial_trans = serial;
                memcpy(rc->light_trans, a->rs.light, sizeof rc->light_trans);
                rc->valid_shade = 0;
            }
        }
    }
    t1 = app_now();
    a->stats.shadow = (t1 - t0) * 1e3;

    /* shading: per vertex, view dependent */
    t0 = t1;
    if (nv && (!rc->valid_shade || rc->serial_shade != serial || !same3(rc->eye_shade, eye) || !same3(rc->light_shade, a->rs.light) ||
               !same3(rc->color_shade, a->rs.color) || rc->shadows_shade != a->rs.shadows || rc->fit_view_shade != a->rs.fit_error_view)) {
        hair_shade_desc sd;
        hair_shade_desc_init(&sd);
        memcpy(sd.eye, eye, sizeof sd.eye);
        memcpy(sd.light_dir, a->rs.light, sizeof sd.light_dir);
        memcpy(sd.base_color, a->rs.color, sizeof sd.base_color);
        if (hair_shade(a->ctx, &sd, a->rs.shadows ? rc->trans : NULL, rc->rgb, (uint32_t)(3 * nv)) == HAIR_OK) {
            app_fit_colour(a, rc->rgb, v.strand_count, v.vertices_per_strand);
            rc->fit_view_shade = a->rs.fit_error_view;
            rc->valid_shade = 1;
            rc->serial_shade = serial;
            memcpy(rc->eye_shade, eye, sizeof eye);
            memcpy(rc->light_shade, a->rs.light, sizeof eye);
            memcpy(rc->color_shade, a->rs.color, sizeof eye);
            rc->shadows_shade = a->rs.shadows;
        }
    }
    t1 = app_now();
    a->stats.shade = (t1 - t0) * 1e3;

    /* visibility order: far to near along the view */
    t0 = t1;
    hair_lod_init(&lod);
    lod.max_strands = (uint32_t)a->rs.lod_strands;
    lod.segment_step = (uint32_t)(a->rs.segment_step > 0 ? a->rs.segment_step : 1);
    lod.alpha = a->rs.alpha;
    if (!rc->valid_order || rc->serial_order != serial || !same3(rc->eye_order, eye) || rc->lod_strands != a->rs.lod_strands ||
        rc->lod_step != a->rs.segment_step) {
        uint32_t need = v.strand_count * (v.vertices_per_strand ? v.vertices_per_strand - 1 : 0), count = 0;
        for (i = 0; i < 3; i++) dir[i] = a->cam.target[i] - eye[i];
        rc->order_count = 0;
        if (need && !grow((void **)&rc->order, &rc->order_cap, need, sizeof(uint32_t)) &&
            hair_order_segments(a->ctx, eye, dir, (uint32_t)a->rs.order_bins, &lod, rc->order, (uint32_t)rc->order_cap, &count, rc->scratch,
                                rc->scratch_bytes) == HAIR_OK)
            rc->order_count = count;
        rc->valid_order = 1;
        rc->serial_order = serial;
        memcpy(rc->eye_order, eye, sizeof eye);
        rc->lod_strands = a->rs.lod_strands;
        rc->lod_step = a->rs.segment_step;
    }
    a->stats.order = (app_now() - t0) * 1e3;
}

static void draw_head(app *a)
{
    hair_mesh_info mi;
    GLfloat pos[4], amb[4] = {0.35f, 0.35f, 0.35f, 1}, dif[4] = {0.75f, 0.75f, 0.75f, 1}, skin[4] = {0.86f, 0.66f, 0.55f, 1};
    hair_mesh_get_info(a->head, &mi);
    if (!mi.triangle_count) return;
    pos[0] = a->rs.light[0]; pos[1] = a->rs.light[1]; pos[2] = a->rs.light[2]; pos[3] = 0;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, skin);
    glEnable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mi.positions);
    glNormalPointer(GL_FLOAT, 0, mi.normals);
    glDrawElements(GL_TRIANGLES, (GLsizei)(3 * mi.triangle_count), GL_UNSIGNED_INT, mi.indices);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_LIGHTING);
}

static void draw_hair(app *a)
{
    render_cache *rc = a->rc;
    hair_strands_view v;
    uint32_t S, k, step = (uint32_t)(a->rs.segment_step > 0 ? a->rs.segment_step : 1);
    const float *P, *C = rc->rgb;
    float al = a->rs.alpha;
    hair_strands_get_view(a->ctx, &v);
    if (!v.strand_count || v.vertices_per_strand < 2 || !rc->order_count || !rc->valid_shade) return;
    S = v.vertices_per_strand - 1;
    P = v.positions;
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    if (a->rs.smooth) {
        glEnable(GL_LINE_SMOOTH);
        glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    }
    glLineWidth(1.0f);
    if (!a->rs.vertex_arrays) {
        glBegin(GL_LINES);
        for (k = 0; k < rc->order_count; k++) {
            uint32_t id = rc->order[k], s = id / S, i = id % S, j = i + step > S ? S : i + step;
            size_t p0 = (size_t)s * (S + 1) + i, p1 = (size_t)s * (S + 1) + j;
            glColor4f(C[3 * p0], C[3 * p0 + 1], C[3 * p0 + 2], al);
            glVertex3fv(P + 3 * p0);
            glColor4f(C[3 * p1], C[3 * p1 + 1], C[3 * p1 + 2], al);
            glVertex3fv(P + 3 * p1);
        }
        glEnd();
    } else if (!grow((void **)&rc->va, &rc->va_cap, (size_t)rc->order_count * 14, sizeof(float))) {
        float *o = rc->va;
        for (k = 0; k < rc->order_count; k++) {
            uint32_t id = rc->order[k], s = id / S, i = id % S, j = i + step > S ? S : i + step;
            size_t p0 = (size_t)s * (S + 1) + i, p1 = (size_t)s * (S + 1) + j;
            memcpy(o, P + 3 * p0, 3 * sizeof(float));
            memcpy(o + 3, C + 3 * p0, 3 * sizeof(float));
            o[6] = al;
            memcpy(o + 7, P + 3 * p1, 3 * sizeof(float));
            memcpy(o + 10, C + 3 * p1, 3 * sizeof(float));
            o[13] = al;
            o += 14;
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 7 * sizeof(float), rc->va);
        glColorPointer(4, GL_FLOAT, 7 * sizeof(float), rc->va + 3);
        glDrawArrays(GL_LINES, 0, (GLsizei)(2 * rc->order_count));
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    a->stats.segments = rc->order_count;
}

static int push(float **buf, size_t *n, size_t *cap, const float *p)
{
    if (grow((void **)buf, cap, *n + 3 < 1024 ? 1024 : (*n + 3) * 2, sizeof(float))) return -1;
    memcpy(*buf + *n, p, 3 * sizeof(float));
    *n += 3;
    return 0;
}

/* Skeletons and contours of the clusters the depth filter shows, as
 * GL_LINES vertex pairs; rebuilt when the model or selection changes. */
/* Samples a curled skeleton needs beyond its control intervals' 4 each:
 * 16 a turn of the curls of its ancestors (and of its own helix), which
 * wind it between its control points (hair_cluster_curl). */
static uint32_t skeleton_curl_samples(const hair_ctx *ctx, hair_cluster c)
{
    float turns = 0;
    hair_curl_desc d;
    hair_cluster k;
    if (hair_cluster_get_curl(ctx, c, &d) == HAIR_OK && d.radius > 0) turns += (d.turns < 0 ? -d.turns : d.turns) / (1.0f - d.ramp);
    for (k = hair_cluster_parent(ctx, c); k.id; k = hair_cluster_parent(ctx, k))
        if (hair_cluster_get_curl(ctx, k, &d) == HAIR_OK) turns += (d.turns < 0 ? -d.turns : d.turns) / (1.0f - d.ramp);
    return (uint32_t)(16.0f * turns);
}

static void build_overlays(app *a)
{
    render_cache *rc = a->rc;
    hair_cluster stack[HAIR_MAX_DEPTH + 1];
    hair_ctx_desc d;
    int sp = 0;
    uint32_t K, k, i, serial = hair_strands_serial(a->ctx);
    if (rc->overlay_valid && rc->overlay_version == a->version && rc->overlay_serial == serial) return;
    rc->skel_n = rc->cont_n = 0;
    hair_ctx_get_desc(a->ctx, &d);
    K = d.control_points;
    stack[sp++] = hair_cluster_first_root(a->ctx);
    while (sp > 0) {
        hair_cluster c = stack[--sp];
        if (!c.id) continue;
        stack[sp++] = hair_cluster_next_sibling(a->ctx, c);
        if (!hair_cluster_visible(a->ctx, c, a->depth_limit) && c.id != a->sel.id) continue;
        if (a->rs.show_skeletons) {
            float prev[12], cur[12];
            uint32_t n = 4 * (K - 1) + skeleton_curl_samples(a->ctx, c);
            hair_cluster_eval_frame(a->ctx, c, 0, prev);
            for (i = 1; i <= n; i++) {
                hair_cluster_eval_frame(a->ctx, c, (float)i / (float)n, cur);
                push(&rc->skel, &rc->skel_n, &rc->skel_cap, prev);
                push(&rc->skel, &rc->skel_n, &rc->skel_cap, cur);
                memcpy(prev, cur, sizeof prev);
            }
        }
        if (a->rs.show_contours)
            for (k = 0; k < K; k++) {
                float t = (float)k / (float)(K - 1), p0[3], p1[3], first[3];
                hair_cluster_eval(a->ctx, c, 1, 0, t, first);
                memcpy(p0, first, sizeof p0);
                for (i = 1; i <= 16; i++) {
                    if (i < 16) hair_cluster_eval(a->ctx, c, 1, 6.2831853f * (float)i / 16.0f, t, p1);
                    else memcpy(p1, first, sizeof p1);
                    push(&rc->cont, &rc->cont_n, &rc->cont_cap, p0);
                    push(&rc->cont, &rc->cont_n, &rc->cont_cap, p1);
                    memcpy(p0, p1, sizeof p0);
                }
            }
        if (sp <= HAIR_MAX_DEPTH && (!a->depth_limit || hair_cluster_visible(a->ctx, c, a->depth_limit)))
            stack[sp++] = hair_cluster_first_child(a->ctx, c);
    }
    rc->overlay_valid = 1;
    rc->overlay_version = a->version;
    rc->overlay_serial = serial;
}

static void draw_lines(const float *v, size_t n, float r, float g, float b, float al)
{
    if (!n) return;
    glColor4f(r, g, b, al);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v);
    glDrawArrays(GL_LINES, 0, (GLsizei)(n / 3));
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* The brush's circle on the hair (brush_tool.c): its radius around where
 * it is, in the plane facing the eye, drawn over everything. */
static void draw_brush(app *a)
{
    float eye[3], f[3], r[3], u[3], len;
    int i;
    camera_eye(&a->cam, eye);
    for (i = 0; i < 3; i++) f[i] = a->brush_center[i] - eye[i];
    /* r = f x y (horizontal on screen), u = r x f */
    len = sqrtf(f[2] * f[2] + f[0] * f[0]);
    r[0] = len > 1e-6f ? f[2] / len : 1.0f;
    r[1] = 0;
    r[2] = len > 1e-6f ? -f[0] / len : 0.0f;
    u[0] = r[1] * f[2] - r[2] * f[1];
    u[1] = r[2] * f[0] - r[0] * f[2];
    u[2] = r[0] * f[1] - r[1] * f[0];
    len = sqrtf(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (i = 0; i < 3; i++) u[i] /= len > 0 ? len : 1.0f;
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 0.55f, 0.2f, a->brushing ? 0.95f : 0.6f);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 48; i++) {
        const float t = 6.2831853f * (float)i / 48.0f, c = a->brush_radius_cm * cosf(t), sn = a->brush_radius_cm * sinf(t);
        glVertex3f(a->brush_center[0] + c * r[0] + sn * u[0], a->brush_center[1] + c * r[1] + sn * u[1], a->brush_center[2] + c * r[2] + sn * u[2]);
    }
    glEnd();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}

static void draw_overlays(app *a)
{
    render_cache *rc = a->rc;
    double t0 = app_now();
    if (a->rs.show_skeletons || a->rs.show_contours || a->sel.id) {
        build_overlays(a);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        if (a->rs.show_contours) draw_lines(rc->cont, rc->cont_n, 0.2f, 0.9f, 0.2f, 0.6f);
        if (a->rs.show_skeletons) draw_lines(rc->skel, rc->skel_n, 1.0f, 0.9f, 0.1f, 0.9f);
        glDisable(GL_BLEND);
    }
    if (a->sel.id && hair_cluster_valid(a->ctx, a->sel)) {
        hair_gc gc;
        uint32_t k;
        hair_gc_init(&gc);
        if (hair_cluster_get_gc(a->ctx, a->sel, &gc) == HAIR_OK) {
            glDisable(GL_DEPTH_TEST);
            glColor3f(1, 1, 1);
            glBegin(GL_LINE_STRIP);
            for (k = 0; k < gc.control_points; k++) glVertex3fv(gc.points[k]);
            glEnd();
            glPointSize(7.0f);
            glBegin(GL_POINTS);
            for (k = 0; k < gc.control_points; k++) {
                if (k == a->sel_cp) glColor3f(1, 0.1f, 0.1f);
                else glColor3f(0.2f, 0.6f, 1);
                glVertex3fv(gc.points[k]);
            }
            glEnd();
            glEnable(GL_DEPTH_TEST);
        }
    }
    if (a->brush.on && a->brush_shown) draw_brush(a);
    a->stats.overlay = (app_now() - t0) * 1e3;
}

void render_draw(app *a, int w, int h)
{
    float proj[16], view[16];
    double t0;
    glViewport(0, 0, w, h);
    glClearColor(0.16f, 0.17f, 0.19f, 1);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    camera_matrices(&a->cam, w, h, proj, view);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(view);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    t0 = app_now();
    a->stats.segments = 0;
    if (a->rs.show_head) draw_head(a);
    if (a->rs.show_hair) draw_hair(a);
    if (a->rs.show_reference && a->ref_n) { /* over the hair, depth-tested against the head */
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        draw_lines(a->ref_lines, a->ref_n, 0.35f, 0.65f, 1.0f, 0.5f);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
    glFinish();
    a->stats.draw = (app_now() - t0) * 1e3;
    if (!a->headless || a->rs.show_skeletons || a->rs.show_contours) draw_overlays(a);
}

static float srgb_to_linear(float c)
{
    c = c < 0 ? 0 : (c > 1 ? 1 : c);
    return c <= 0.04045f ? c / 12.92f : powf((c + 0.055f) / 1.055f, 2.4f);
}

/* The 3D view as it is in the back buffer after render_draw, row 0 at the
 * top, as linear RGBA (the encoders turn it back into sRGB for PNG). */
int render_screenshot(app *a, const char *path)
{
    int w = a->width, h = a->height, x, y, rc = -1;
    float *px = malloc(sizeof(float) * 4 * (size_t)w * (size_t)h), *img = malloc(sizeof(float) * 4 * (size_t)w * (size_t)h);
    unsigned char *bytes = NULL;
    size_t len = 0;
    char err[512];
    if (!px || !img) goto done;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, px);
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            const float *s = px + 4 * ((size_t)(h - 1 - y) * (size_t)w + (size_t)x);
            float *d = img + 4 * ((size_t)y * (size_t)w + (size_t)x);
            d[0] = srgb_to_linear(s[0]);
            d[1] = srgb_to_linear(s[1]);
            d[2] = srgb_to_linear(s[2]);
            d[3] = 1;
        }
    if (image_encode_by_name(path, img, w, h, &bytes, &len, err, sizeof err) || atomic_write_file(path, bytes, len, err, sizeof err)) {
        app_status(a, "screenshot: %s", err);
        goto done;
    }
    app_status(a, "screenshot %s (%d x %d)", path, w, h);
    rc = 0;
done:
    free(px);
    free(img);
    free(bytes);
    return rc;
}
