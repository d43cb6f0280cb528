/*
 * What the 3D view draws over its picture each frame (paper §5.3, picking
 * and editing): the skeletons (yellow) and contours (green) of the
 * clusters the depth filter shows, the selected cluster's skeleton and
 * control points (the picked one red), and the control points of the
 * cluster under the cursor (cyan), so the artist sees what a click will
 * take before clicking; in brush mode, the brush's circle. Skeletons and contours are depth tested against
 * the head; control points are drawn on top.
 */
#define GLFW_INCLUDE_NONE
#include "render_gl.h"

#include <epoxy/gl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static struct overlay_cache {
    float *skel, *cont;
    size_t skel_n, cont_n, skel_cap, cont_cap;
    uint32_t version, serial;
    int valid, skeletons, contours;
} oc;

void render_overlays_invalidate(app *a)
{
    (void)a;
    oc.valid = 0;
}

void render_overlays_free(app *a)
{
    (void)a;
    free(oc.skel);
    free(oc.cont);
    memset(&oc, 0, sizeof oc);
}

static int push(float **buf, size_t *n, size_t *cap, const float *p)
{
    if (*n + 3 > *cap) {
        size_t c = *cap < 1024 ? 1024 : 2 * *cap;
        float *b = realloc(*buf, c * sizeof(float));
        if (!b) return -1;
        *buf = b;
        *cap = c;
    }
    memcpy(*buf + *n, p, 3 * sizeof(float));
    *n += 3;
    return 0;
}

static void add_segment(float **buf, size_t *n, size_t *cap, const float *p0, const float *p1)
{
    push(buf, n, cap, p0);
    push(buf, n, cap, p1);
}

/* Skeletons and contours of the clusters the depth filter shows, as
 * GL_LINES vertex pairs; rebuilt when the model or the selection changes. */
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

static void build(app *a)
{
    hair_cluster stack[HAIR_MAX_DEPTH + 1];
    hair_ctx_desc d;
    int sp = 0;
    uint32_t K, k, i, serial = hair_strands_serial(a->ctx);
    if (oc.valid && oc.version == a->version && oc.serial == serial && oc.skeletons == a->rs.show_skeletons && oc.contours == a->rs.show_contours)
        return;
    oc.skel_n = oc.cont_n = 0;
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
                add_segment(&oc.skel, &oc.skel_n, &oc.skel_cap, prev, cur);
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
                    add_segment(&oc.cont, &oc.cont_n, &oc.cont_cap, p0, p1);
                    memcpy(p0, p1, sizeof p0);
                }
            }
        if (sp <= HAIR_MAX_DEPTH && (!a->depth_limit || hair_cluster_visible(a->ctx, c, a->depth_limit)))
            stack[sp++] = hair_cluster_first_child(a->ctx, c);
    }
    oc.valid = 1;
    oc.version = a->version;
    oc.serial = serial;
    oc.skeletons = a->rs.show_skeletons;
    oc.contours = a->rs.show_contours;
}

void gl_lines(const float *v, size_t n, float r, float g, float b, float al)
{
    if (!n) return;
    glColor4f(r, g, b, al);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v);
    glDrawArrays(GL_LINES, 0, (GLsizei)(n / 3));
    glDisableClientState(GL_VERTEX_ARRAY);
}

void gl_load_camera(const app *a)
{
    float proj[16], view[16];
    camera_matrices(&a->cam, a->view_w, a->view_h, proj, view);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(view);
}

/* A cluster's control points joined by its skeleton polygon, the one at
 * `cp` marked: the selection white and red, the hovered one cyan. */
static void control_points(app *a, hair_cluster c, uint32_t cp, int hovered)
{
    hair_gc gc;
    uint32_t k;
    hair_gc_init(&gc);
    if (hair_cluster_get_gc(a->ctx, c, &gc) != HAIR_OK) return;
    if (hovered) glColor3f(0.3f, 0.85f, 1.0f);
    else glColor3f(1, 1, 1);
    glBegin(GL_LINE_STRIP);
    for (k = 0; k < gc.control_points; k++) glVertex3fv(gc.points[k]);
    glEnd();
    glPointSize(hovered ? 6.0f : 7.0f);
    glBegin(GL_POINTS);
    for (k = 0; k < gc.control_points; k++) {
        if (hovered) glColor3f(0.3f, 0.85f, 1.0f);
        else if (k == cp) glColor3f(1, 0.1f, 0.1f);
        else glColor3f(0.2f, 0.6f, 1);
        glVertex3fv(gc.points[k]);
    }
    glEnd();
    if (hovered && cp < gc.control_points) { /* the point a click takes */
        glPointSize(11.0f);
        glColor3f(0.6f, 0.95f, 1.0f);
        glBegin(GL_POINTS);
        glVertex3fv(gc.points[cp]);
        glEnd();
    }
}

/* The brush's circle on the hair (brush_tool.c): its radius around where
 * it is, in the plane facing the eye, drawn over everything. */
static void brush_circle(app *a)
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
}

void render_overlays(app *a)
{
    double t0 = app_now();
    gl_load_camera(a);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    if (a->rs.show_skeletons || a->rs.show_contours) {
        build(a);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        if (a->rs.show_contours) gl_lines(oc.cont, oc.cont_n, 0.2f, 0.9f, 0.2f, 0.6f);
        if (a->rs.show_skeletons) gl_lines(oc.skel, oc.skel_n, 1.0f, 0.9f, 0.1f, 0.9f);
        glDisable(GL_BLEND);
    }
    glDisable(GL_DEPTH_TEST);
    if (a->hover.id && a->hover.id != a->sel.id && hair_cluster_valid(a->ctx, a->hover)) control_points(a, a->hover, a->hover_cp, 1);
    if (a->sel.id && hair_cluster_valid(a->ctx, a->sel)) control_points(a, a->sel, a->sel_cp, 0);
    if (a->brush.on && a->brush_shown) brush_circle(a);
    glEnable(GL_DEPTH_TEST);
    a->stats.overlay = (app_now() - t0) * 1e3;
}

/* An RGBA picture of w x h as a texture (made when tex is 0), nearest
 * filtered: the scalp panel's roots. Returns the texture. */
unsigned gl_texture_rgba(unsigned tex, int w, int h, const uint8_t *px)
{
    GLuint t = tex;
    if (!t) glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}
