/*
 * The demo's OpenGL 2.1 renderer (paper §6): the head lit, then the strands
 * as GL_LINES with GL_LINE_SMOOTH and alpha blending, drawn far to near in
 * libhair's visibility order with depth writes off, coloured per vertex by
 * libhair's Kajiya-Kay shading under a key and an optional fill light, each
 * times the transmittance of its own opacity shadow maps.
 * Three ways to send them: immediate mode (glBegin/glEnd, the paper's
 * path), client vertex arrays, or vertex buffer objects (the default: the
 * positions are uploaded when the strands change, the colours when the
 * shading does, the order as an index buffer).
 *
 * What is drawn each frame is view_lod.c's choice: while the artist
 * interacts, a strand prefix and segment step that hold the frame budget,
 * drawn whole into the shown picture; when the input stops, larger levels
 * up to the full model, drawn in slices into the other picture and shown
 * when complete (view_target.c). Each pass is cached: a light's shadow
 * maps are rebuilt only when the strands, the full model's level of detail
 * or that light change (and not while interacting: the last ones still
 * shade the strands well), the shading when the strands, the view or the
 * lights change, the order per level.
 */
#define GLFW_INCLUDE_NONE
#include "render_gl.h"
#include "../common/atomic_file.h"
#include "../common/image.h"

#include <epoxy/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Everything the picture of the 3D view depends on: when this differs
 * from the shown picture's, the view has changed. Zeroed before it is
 * filled, so padding compares equal. */
typedef struct scene_key {
    float eye[3], target[3], fov;
    int view_w, view_h;
    uint32_t serial, strands;
    render_settings rs;
    uint32_t head_version, ref_version;
    uint32_t tint_cluster, tint_cp;
    float tint_falloff;
    int tint_whole;
} scene_key;

/* What the head's picture depends on. */
typedef struct head_key {
    float eye[3], target[3], light[3], light_color[3], fill_dir[3], fill_color[3], fov;
    int fill;
    int view_w, view_h, show_head;
    uint32_t head_version;
    unsigned generation;
} head_key;

/* One light's shadow maps and the transmittance they give every strand
 * vertex, with what they were built for. */
typedef struct light_shadow {
    void *mem;
    hair_shadow *maps;
    float *trans;
    size_t trans_cap;
    int valid;
    uint32_t serial, count; /* the strands' update serial, their vertices */
    float dir[3];
    lod_level level;        /* the full model's strands and step */
} light_shadow;

#define KEY 0
#define FILL 1

typedef struct render_cache {
    float *rgb;
    uint8_t *rgba;          /* the colours drawn: shading x transmittance, alpha, the twist tint */
    uint32_t *order, *pairs; /* the level's segments far to near, and their vertex pairs */
    size_t rgb_cap, rgba_cap, order_cap, pairs_cap;
    void *scratch;
    size_t scratch_bytes;
    light_shadow light[2]; /* KEY, FILL */
    /* keys of what the caches were computed for */
    int valid_shade, valid_order, valid_rgba;
    uint32_t serial_shade, serial_order, serial_rgba;
    render_settings rs_shade; /* the settings the colours were shaded with */
    float eye_shade[3], eye_order[3];
    unsigned shade_generation, rgba_generation;
    lod_level order_level;
    uint32_t order_count;
    float alpha_rgba;
    scene_key tint_rgba;
    /* vertex buffers */
    GLuint vbo_pos, vbo_col, vbo_idx;
    uint32_t vbo_pos_serial, vbo_idx_count;
    unsigned vbo_col_generation, order_generation, vbo_idx_generation;
    int vbo_pos_valid;
    /* the picture on screen and this frame's work */
    scene_key shown_key;
    int shown_valid, shown_stale;
    head_key head;
    int head_valid;
    lod_frame frame;
    uint32_t frame_segments;
    double frame_hair_ms;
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
    int k;
    render_cache *rc = calloc(1, sizeof *rc);
    if (!rc) return -1;
    a->rc = rc;
    rc->scratch_bytes = hair_order_scratch_size(4096);
    rc->scratch = malloc(rc->scratch_bytes);
    if (!rc->scratch) return -1;
    hair_shadow_desc_init(&sd);
    bytes = hair_shadow_size(&sd);
    for (k = 0; k < 2; k++) {
        rc->light[k].mem = malloc(bytes);
        if (!rc->light[k].mem || hair_shadow_init(&sd, rc->light[k].mem, bytes, &rc->light[k].maps) != HAIR_OK) return -1;
    }
    return view_target_init(a);
}

void render_shutdown(app *a)
{
    render_cache *rc = a->rc;
    int k;
    if (!rc) return;
    if (rc->vbo_pos) glDeleteBuffers(1, &rc->vbo_pos);
    if (rc->vbo_col) glDeleteBuffers(1, &rc->vbo_col);
    if (rc->vbo_idx) glDeleteBuffers(1, &rc->vbo_idx);
    view_target_shutdown(a);
    render_overlays_free(a);
    for (k = 0; k < 2; k++) {
        free(rc->light[k].mem);
        free(rc->light[k].trans);
    }
    free(rc->rgb); free(rc->rgba); free(rc->order); free(rc->pairs); free(rc->scratch);
    free(rc);
    a->rc = NULL;
}

void render_invalidate(app *a)
{
    render_cache *rc = a->rc;
    a->version++;
    if (!rc) return;
    rc->valid_shade = rc->valid_order = rc->valid_rgba = rc->vbo_pos_valid = rc->shown_valid = rc->head_valid = 0;
    rc->light[KEY].valid = rc->light[FILL].valid = 0;
    render_overlays_invalidate(a);
}

static int same3(const float *x, const float *y) { return x[0] == y[0] && x[1] == y[1] && x[2] == y[2]; }

/* The settings the shading reads are the same (the fit's error view
 * recolours the shaded strands). */
static int same_lighting(const render_settings *x, const render_settings *y)
{
    return same3(x->light, y->light) && same3(x->light_color, y->light_color) && x->fill == y->fill && same3(x->fill_dir, y->fill_dir) &&
           same3(x->fill_color, y->fill_color) && same3(x->color, y->color) && x->shadows == y->shadows &&
           x->fit_error_view == y->fit_error_view;
}

/* The full model: the Render panel's own strands and step. */
static lod_level full_level(const app *a, uint32_t strand_count)
{
    lod_level f;
    f.strands = a->rs.lod_strands > 0 && (uint32_t)a->rs.lod_strands < strand_count ? (uint32_t)a->rs.lod_strands : strand_count;
    f.step = a->rs.segment_step > 0 ? (uint32_t)a->rs.segment_step : 1;
    return f;
}

/* The strand update (every frame, before the panels: picking and the
 * overlays read the strands). */
void render_prepare(app *a)
{
    double t0 = app_now();
    if (update_pool_run(a->pool, a->ctx) != HAIR_OK) app_status(a, "update: %s", hair_ctx_message(a->ctx));
    a->stats.update = (app_now() - t0) * 1e3;
}

/* The twist's region (paper §5.1): while a twist is dragged, the strands
 * below the edited cluster are tinted by how much each vertex turns, the
 * weight of libhair's falloff at its control-point position. */
static int twist_tint_on(const app *a)
{
    return a->dragging && a->tool == TOOL_TWIST && a->sel.id && hair_edit_is_open(a->ctx);
}

static void make_key(const app *a, scene_key *k)
{
    hair_strands_view v;
    memset(k, 0, sizeof *k);
    camera_eye(&a->cam, k->eye);
    memcpy(k->target, a->cam.target, sizeof k->target);
    k->fov = a->cam.fov_y;
    k->view_w = a->view_w;
    k->view_h = a->view_h;
    k->serial = hair_strands_serial(a->ctx);
    hair_strands_get_view(a->ctx, &v);
    k->strands = v.strand_count;
    k->rs = a->rs;
    k->rs.show_skeletons = k->rs.show_contours = 0; /* overlays: drawn over the picture */
    k->head_version = a->head_version;
    k->ref_version = a->ref_version;
    if (twist_tint_on(a)) {
        k->tint_cluster = a->sel.id;
        k->tint_cp = a->sel_cp;
        k->tint_falloff = a->falloff;
        k->tint_whole = a->whole;
    }
}

/* One light's shadow maps, for the full model's strands and step (the
 * drawn strands stand for the others, hair_shadow_build), and their
 * transmittance. stale_ok: maps of moved strands may stand in. Returns
 * 0 when the maps are current, 1 when stale ones stand in, -1 when the
 * build failed. */
static int shadow_pass(app *a, light_shadow *ls, const float toward[3], int stale_ok)
{
    hair_strands_view v;
    hair_lod lod;
    uint32_t serial = hair_strands_serial(a->ctx);
    size_t nv;
    lod_level full;
    int same;
    hair_strands_get_view(a->ctx, &v);
    nv = (size_t)v.strand_count * v.vertices_per_strand;
    full = full_level(a, v.strand_count);
    same = ls->valid && same3(ls->dir, toward) && ls->level.strands == full.strands && ls->level.step == full.step;
    if (same && ls->serial == serial) return 0;
    if (same && stale_ok && ls->count == nv) return 1;
    hair_lod_init(&lod);
    lod.max_strands = full.strands;
    lod.segment_step = full.step;
    if (grow((void **)&ls->trans, &ls->trans_cap, nv, sizeof(float)) || hair_shadow_build(ls->maps, a->ctx, toward, &lod) != HAIR_OK ||
        hair_shadow_transmittance(ls->maps, a->ctx, ls->trans, (uint32_t)nv) != HAIR_OK) {
        app_status(a, "shadows failed: %s", hair_shadow_message(ls->maps));
        ls->valid = 0;
        return -1;
    }
    ls->valid = 1;
    ls->serial = serial;
    ls->count = (uint32_t)nv;
    memcpy(ls->dir, toward, sizeof ls->dir);
    ls->level = full;
    a->rc->valid_shade = 0;
    return 0;
}

/* Shadows, shading and the colours drawn, for the strands as they are.
 * stale_ok: the last shadow maps may stand in for the moved strands'.
 * Returns 1 when a transmittance used is not the strands' own. */
static int shade_pass(app *a, int stale_ok, float alpha)
{
    render_cache *rc = a->rc;
    hair_strands_view v;
    uint32_t serial = hair_strands_serial(a->ctx);
    size_t nv;
    float eye[3];
    double t0 = app_now(), t1;
    int k, stale = 0;
    hair_strands_get_view(a->ctx, &v);
    nv = (size_t)v.strand_count * v.vertices_per_strand;
    if (grow((void **)&rc->rgb, &rc->rgb_cap, nv ? nv : 1, 3 * sizeof(float)) || grow((void **)&rc->rgba, &rc->rgba_cap, nv ? nv : 1, 4))
        return 0;
    camera_eye(&a->cam, eye);
    /* each light's shadows: rebuilt when the strands, the full model or
     * the light changed; while the artist interacts the last maps still
     * shade the moved strands well */
    if (a->rs.shadows && nv)
        for (k = 0; k < (a->rs.fill ? 2 : 1); k++) {
            int r = shadow_pass(a, &rc->light[k], k == KEY ? a->rs.light : a->rs.fill_dir, stale_ok);
            if (r < 0) {
                a->rs.shadows = 0;
                break;
            }
            stale |= r;
        }
    t1 = app_now();
    a->stats.shadow = (t1 - t0) * 1e3;
    if (nv && (!rc->valid_shade || rc->serial_shade != serial || !same3(rc->eye_shade, eye) || !same_lighting(&rc->rs_shade, &a->rs))) {
        hair_shade_desc sd;
        hair_shade_desc_init(&sd);
        memcpy(sd.eye, eye, sizeof sd.eye);
        memcpy(sd.base_color, a->rs.color, sizeof sd.base_color);
        memcpy(sd.lights[KEY].dir, a->rs.light, sizeof sd.lights[KEY].dir);
        memcpy(sd.lights[KEY].color, a->rs.light_color, sizeof sd.lights[KEY].color);
        sd.lights[KEY].transmittance = a->rs.shadows && rc->light[KEY].valid ? rc->light[KEY].trans : NULL;
        if (a->rs.fill) {
            sd.light_count = 2;
            memcpy(sd.lights[FILL].dir, a->rs.fill_dir, sizeof sd.lights[FILL].dir);
            memcpy(sd.lights[FILL].color, a->rs.fill_color, sizeof sd.lights[FILL].color);
            sd.lights[FILL].transmittance = a->rs.shadows && rc->light[FILL].valid ? rc->light[FILL].trans : NULL;
        }
        if (hair_shade(a->ctx, &sd, rc->rgb, (uint32_t)(3 * nv)) == HAIR_OK) {
            app_fit_colour(a, rc->rgb, v.strand_count, v.vertices_per_strand);
            rc->valid_shade = 1;
            rc->serial_shade = serial;
            memcpy(rc->eye_shade, eye, sizeof eye);
            rc->rs_shade = a->rs;
            rc->shade_generation++;
        } else {
            app_status(a, "shading: a light is zero or a colour negative");
        }
    }
    /* the colours drawn: bytes, with the line opacity and the twist tint */
    if (nv && rc->valid_shade) {
        scene_key tint;
        make_key(a, &tint);
        if (!rc->valid_rgba || rc->rgba_generation != rc->shade_generation || rc->alpha_rgba != alpha ||
            rc->tint_rgba.tint_cluster != tint.tint_cluster || (tint.tint_cluster && rc->serial_rgba != serial) ||
            rc->tint_rgba.tint_cp != tint.tint_cp || rc->tint_rgba.tint_falloff != tint.tint_falloff || rc->tint_rgba.tint_whole != tint.tint_whole) {
            size_t i;
            uint8_t al = (uint8_t)(alpha <= 0 ? 0 : alpha >= 1 ? 255 : alpha * 255.0f + 0.5f);
            for (i = 0; i < nv; i++) {
                int c;
                for (c = 0; c < 3; c++) {
                    float x = rc->rgb[3 * i + c];
                    rc->rgba[4 * i + c] = (uint8_t)(x <= 0 ? 0 : x >= 1 ? 255 : x * 255.0f + 0.5f);
                }
                rc->rgba[4 * i + 3] = al;
            }
            if (tint.tint_cluster) {
                hair_cluster stack[HAIR_MAX_DEPTH + 2];
                hair_ctx_desc d;
                int sp = 0;
                uint32_t S = v.vertices_per_strand - 1, K;
                hair_ctx_get_desc(a->ctx, &d);
                K = d.control_points;
                stack[sp++] = a->sel;
                while (sp > 0) { /* the edited cluster's leaves own its strands */
                    hair_cluster c = stack[--sp];
                    hair_cluster_info ci;
                    ci.struct_size = sizeof ci;
                    if (!c.id || hair_cluster_get_info(a->ctx, c, &ci) != HAIR_OK) continue;
                    if (c.id != a->sel.id) stack[sp++] = ci.next_sibling;
                    if (ci.children && sp <= HAIR_MAX_DEPTH) stack[sp++] = ci.first_child;
                    if (!ci.children) {
                        uint32_t s, j;
                        for (s = ci.first_strand; s < ci.first_strand + ci.strand_count && s < v.strand_count; s++)
                            for (j = 0; j <= S; j++) {
                                float at = (float)j / (float)(S ? S : 1) * (float)(K - 1), dist = fabsf(at - (float)a->sel_cp), w;
                                uint8_t *px = rc->rgba + 4 * ((size_t)s * (S + 1) + j);
                                w = a->whole ? 1.0f : dist >= a->falloff + 1 ? 0.0f : 0.5f * (1.0f + cosf(3.14159265f * dist / (a->falloff + 1)));
                                w *= 0.65f;
                                px[0] = (uint8_t)(px[0] + w * (255 - px[0]));
                                px[1] = (uint8_t)(px[1] + w * (140 - px[1]));
                                px[2] = (uint8_t)(px[2] * (1 - w) + w * 30);
                            }
                    }
                }
            }
            rc->valid_rgba = 1;
            rc->rgba_generation = rc->shade_generation;
            rc->serial_rgba = serial;
            rc->alpha_rgba = alpha;
            rc->tint_rgba = tint;
            rc->vbo_col_generation = 0; /* upload again */
        }
    }
    a->stats.shade = (app_now() - t1) * 1e3;
    return a->rs.shadows && stale;
}

/* The level's segments far to near (§6, visibility ordering by depth
 * bins), as segment ids and as the vertex pairs the array paths draw. */
static void order_pass(app *a, lod_level level)
{
    render_cache *rc = a->rc;
    hair_strands_view v;
    hair_lod lod;
    uint32_t serial = hair_strands_serial(a->ctx), S, k;
    float eye[3], dir[3];
    double t0 = app_now();
    int i;
    hair_strands_get_view(a->ctx, &v);
    camera_eye(&a->cam, eye);
    if (rc->valid_order && rc->serial_order == serial && same3(rc->eye_order, eye) && rc->order_level.strands == level.strands &&
        rc->order_level.step == level.step) {
        a->stats.order = 0;
        return;
    }
    hair_lod_init(&lod);
    lod.max_strands = level.strands;
    lod.segment_step = level.step ? level.step : 1;
    lod.alpha = a->rs.alpha;
    S = v.vertices_per_strand ? v.vertices_per_strand - 1 : 0;
    rc->order_count = 0;
    {
        uint32_t need = v.strand_count * S, count = 0;
        for (i = 0; i < 3; i++) dir[i] = a->cam.target[i] - eye[i];
        if (need && !grow((void **)&rc->order, &rc->order_cap, need, sizeof(uint32_t)) &&
            !grow((void **)&rc->pairs, &rc->pairs_cap, 2 * (size_t)need, sizeof(uint32_t)) &&
            hair_order_segments(a->ctx, eye, dir, (uint32_t)a->rs.order_bins, &lod, rc->order, (uint32_t)rc->order_cap, &count, rc->scratch,
                                rc->scratch_bytes) == HAIR_OK)
            rc->order_count = count;
    }
    for (k = 0; k < rc->order_count; k++) {
        uint32_t id = rc->order[k], s = id / S, j = id % S, e = j + lod.segment_step > S ? S : j + lod.segment_step;
        rc->pairs[2 * k] = s * (S + 1) + j;
        rc->pairs[2 * k + 1] = s * (S + 1) + e;
    }
    rc->valid_order = 1;
    rc->serial_order = serial;
    memcpy(rc->eye_order, eye, sizeof eye);
    rc->order_level = level;
    rc->order_generation++;
    a->stats.order = (app_now() - t0) * 1e3;
}

/* GL's light n: directional, toward dir, diffuse 0.75 of its colour. */
static void head_light(GLenum n, const float dir[3], const float color[3], float ambient)
{
    GLfloat pos[4], amb[4], dif[4];
    int c;
    for (c = 0; c < 3; c++) {
        pos[c] = dir[c];
        amb[c] = ambient;
        dif[c] = 0.75f * color[c];
    }
    pos[3] = 0;
    amb[3] = dif[3] = 1;
    glEnable(n);
    glLightfv(n, GL_POSITION, pos);
    glLightfv(n, GL_AMBIENT, amb);
    glLightfv(n, GL_DIFFUSE, dif);
}

/* The head lit as the hair is: the key light, and the fill when on. */
static void draw_head(app *a)
{
    hair_mesh_info mi;
    GLfloat skin[4] = {0.86f, 0.66f, 0.55f, 1};
    hair_mesh_get_info(a->head, &mi);
    if (!mi.triangle_count) return;
    glEnable(GL_LIGHTING);
    head_light(GL_LIGHT0, a->rs.light, a->rs.light_color, 0.35f);
    if (a->rs.fill) head_light(GL_LIGHT1, a->rs.fill_dir, a->rs.fill_color, 0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, skin);
    glEnable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mi.positions);
    glNormalPointer(GL_FLOAT, 0, mi.normals);
    glDrawElements(GL_TRIANGLES, (GLsizei)(3 * mi.triangle_count), GL_UNSIGNED_INT, mi.indices);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_LIGHT1);
    glDisable(GL_LIGHTING);
}

/* The vertex buffers of the fast path, brought up to date. */
static void upload_buffers(app *a, const hair_strands_view *v)
{
    render_cache *rc = a->rc;
    size_t nv = (size_t)v->strand_count * v->vertices_per_strand;
    uint32_t serial = hair_strands_serial(a->ctx);
    if (!rc->vbo_pos) glGenBuffers(1, &rc->vbo_pos);
    if (!rc->vbo_col) glGenBuffers(1, &rc->vbo_col);
    if (!rc->vbo_idx) glGenBuffers(1, &rc->vbo_idx);
    if (!rc->vbo_pos_valid || rc->vbo_pos_serial != serial) {
        glBindBuffer(GL_ARRAY_BUFFER, rc->vbo_pos);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(nv * 3 * sizeof(float)), v->positions, GL_STREAM_DRAW);
        rc->vbo_pos_valid = 1;
        rc->vbo_pos_serial = serial;
    }
    if (rc->vbo_col_generation != rc->rgba_generation + 1) {
        glBindBuffer(GL_ARRAY_BUFFER, rc->vbo_col);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(nv * 4), rc->rgba, GL_STREAM_DRAW);
        rc->vbo_col_generation = rc->rgba_generation + 1;
    }
    if (rc->vbo_idx_generation != rc->order_generation) {
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, rc->vbo_idx);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(2 * (size_t)rc->order_count * sizeof(uint32_t)), rc->pairs, GL_STREAM_DRAW);
        rc->vbo_idx_generation = rc->order_generation;
    }
}

/* Segments [first, first + n) of the level's order, by the chosen path. */
static void draw_strands(app *a, uint32_t first, uint32_t n)
{
    render_cache *rc = a->rc;
    hair_strands_view v;
    hair_strands_get_view(a->ctx, &v);
    if (!n || !v.strand_count || v.vertices_per_strand < 2 || !rc->valid_rgba) return;
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    if (a->rs.smooth) {
        glEnable(GL_LINE_SMOOTH);
        glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    }
    glLineWidth(1.0f);
    if (a->rs.draw_path == DRAW_IMMEDIATE) {
        const float *P = v.positions;
        const uint8_t *C = rc->rgba;
        uint32_t k;
        glBegin(GL_LINES);
        for (k = first; k < first + n; k++) {
            uint32_t p0 = rc->pairs[2 * k], p1 = rc->pairs[2 * k + 1];
            glColor4ubv(C + 4 * (size_t)p0);
            glVertex3fv(P + 3 * (size_t)p0);
            glColor4ubv(C + 4 * (size_t)p1);
            glVertex3fv(P + 3 * (size_t)p1);
        }
        glEnd();
    } else {
        int buffers = a->rs.draw_path == DRAW_BUFFERS;
        if (buffers) upload_buffers(a, &v);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        if (buffers) {
            glBindBuffer(GL_ARRAY_BUFFER, rc->vbo_pos);
            glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
            glBindBuffer(GL_ARRAY_BUFFER, rc->vbo_col);
            glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const void *)0);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, rc->vbo_idx);
            glDrawElements(GL_LINES, (GLsizei)(2 * n), GL_UNSIGNED_INT, (const void *)(2 * (size_t)first * sizeof(uint32_t)));
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
            glBindBuffer(GL_ARRAY_BUFFER, 0);
        } else {
            glVertexPointer(3, GL_FLOAT, 0, v.positions);
            glColorPointer(4, GL_UNSIGNED_BYTE, 0, rc->rgba);
            glDrawElements(GL_LINES, (GLsizei)(2 * n), GL_UNSIGNED_INT, rc->pairs + 2 * (size_t)first);
        }
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
}

/* The background and the head: drawn into the head's own picture when
 * the view or the head changed, then copied in. */
static void begin_picture(app *a, int which)
{
    render_cache *rc = a->rc;
    head_key hk;
    int own = 0;
    memset(&hk, 0, sizeof hk);
    camera_eye(&a->cam, hk.eye);
    memcpy(hk.target, a->cam.target, sizeof hk.target);
    memcpy(hk.light, a->rs.light, sizeof hk.light);
    memcpy(hk.light_color, a->rs.light_color, sizeof hk.light_color);
    hk.fill = a->rs.fill;
    if (hk.fill) {
        memcpy(hk.fill_dir, a->rs.fill_dir, sizeof hk.fill_dir);
        memcpy(hk.fill_color, a->rs.fill_color, sizeof hk.fill_color);
    }
    hk.fov = a->cam.fov_y;
    hk.view_w = a->view_w;
    hk.view_h = a->view_h;
    hk.head_version = a->head_version;
    hk.show_head = a->rs.show_head;
    hk.generation = view_target_generation(a);
    if (rc->head_valid && !memcmp(&hk, &rc->head, sizeof hk)) {
        view_target_copy_head(a, which);
        gl_load_camera(a);
        return;
    }
    if (view_target_bind_head(a)) own = 1;
    glClearColor(0.16f, 0.17f, 0.19f, 1);
    glClearDepth(1);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl_load_camera(a);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    if (a->rs.show_head) draw_head(a);
    if (own) {
        rc->head = hk;
        rc->head_valid = 1;
        view_target_copy_head(a, which);
    }
}

static void end_picture(app *a)
{
    if (a->rs.show_reference && a->ref_n) { /* over the hair, depth-tested against the head */
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        gl_lines(a->ref_lines, a->ref_n, 0.35f, 0.65f, 1.0f, 0.5f);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
}

/* The opacity a level draws with (§6: alpha is the third parameter of
 * the level of detail): a fraction f of the strands drawn at alpha / sqrt(f),
 * up to opaque, so a sparse quick level still reads as a head of hair. */
static float level_alpha(const app *a, lod_level level, lod_level full)
{
    float al = a->rs.alpha;
    if (level.strands && level.strands < full.strands) al *= sqrtf((float)full.strands / (float)level.strands);
    return al > 1 ? 1 : al;
}

void render_draw(app *a)
{
    render_cache *rc = a->rc;
    hair_strands_view v;
    scene_key key;
    lod_frame *f = &rc->frame;
    lod_level full;
    uint32_t S, first = 0, n = 0;
    int changed, offscreen, picture_done = 0, stale = 0;
    double t0 = app_now(), t_hair = 0;
    hair_strands_get_view(a->ctx, &v);
    S = v.vertices_per_strand ? v.vertices_per_strand - 1 : 0;
    full = full_level(a, v.strand_count);
    make_key(a, &key);
    changed = !rc->shown_valid || memcmp(&key, &rc->shown_key, sizeof key) != 0;
    /* the full model drawn during a drag with the last shadow maps: once
     * the input stops, drawn again with its own */
    if (!a->interacting && rc->shown_stale) changed = 1;
    offscreen = view_target_offscreen(a);
    view_lod_frame(&a->lod, app_now(), a->interacting, changed, full, S, f);
    if (!offscreen) { /* the back buffer keeps nothing: draw a whole level every frame */
        if (f->kind == LOD_SHOW) {
            f->kind = LOD_DRAW_LEVEL;
            f->level = a->lod.shown.step ? a->lod.shown : full;
        } else if (f->kind == LOD_DRAW_SLICE) {
            f->restart = 1;
            f->count = 0xFFFFFFFFu;
        }
    }
    a->stats.segments = 0;
    a->stats.shadow = a->stats.shade = a->stats.order = a->stats.hair = a->stats.draw = 0;
    if (f->kind != LOD_SHOW) {
        int quick = f->kind == LOD_DRAW_LEVEL && (f->level.strands != full.strands || f->level.step != full.step);
        stale = shade_pass(a, a->lod.enabled && (a->interacting || quick), level_alpha(a, f->level, full));
        if (f->kind == LOD_DRAW_LEVEL || f->restart) order_pass(a, f->level);
        if (f->kind == LOD_DRAW_LEVEL) {
            first = 0;
            n = rc->order_count;
        } else {
            first = f->restart ? 0 : a->lod.slice_done;
            if (first > rc->order_count) first = rc->order_count;
            n = rc->order_count - first < f->count ? rc->order_count - first : f->count;
        }
        t_hair = app_now();
        view_target_bind(a, f->kind == LOD_DRAW_LEVEL ? VIEW_SHOWN : VIEW_WORK);
        if (f->kind == LOD_DRAW_LEVEL || f->restart) begin_picture(a, f->kind == LOD_DRAW_LEVEL ? VIEW_SHOWN : VIEW_WORK);
        else gl_load_camera(a);
        glFinish(); /* the head apart from the strands: the level of detail times only them */
        a->stats.head = (app_now() - t_hair) * 1e3;
        t_hair = app_now();
        if (a->rs.show_hair) draw_strands(a, first, n);
        glFinish();
        a->stats.hair = (app_now() - t_hair) * 1e3;
        picture_done = f->kind == LOD_DRAW_LEVEL || first + n >= rc->order_count;
        if (picture_done) end_picture(a);
        if (f->kind == LOD_DRAW_SLICE && picture_done && offscreen) view_target_swap(a);
        if (picture_done) {
            rc->shown_key = key;
            rc->shown_valid = 1;
            rc->shown_stale = stale && f->level.strands == full.strands && f->level.step == full.step;
            a->stats.shown_segments = a->rs.show_hair ? rc->order_count : 0;
        }
        a->stats.segments = a->rs.show_hair ? n : 0;
        a->stats.draw = (app_now() - t0) * 1e3;
    }
    rc->frame_segments = a->rs.show_hair ? n : 0;
    rc->frame_hair_ms = a->stats.hair;
    t0 = app_now();
    view_target_present(a);
    a->stats.present = (app_now() - t0) * 1e3;
    a->stats.full_segments = lod_level_segments(full, S);
    if (!a->headless || a->rs.show_skeletons || a->rs.show_contours) render_overlays(a);
}

/* After the frame (panels and swap included): what it cost, for the level
 * of detail's cost model. */
void render_frame_done(app *a, double frame_ms)
{
    render_cache *rc = a->rc;
    uint32_t total = rc->order_count;
    view_lod_drew(&a->lod, &rc->frame, rc->frame_segments, rc->frame_hair_ms, frame_ms, total);
    /* the picture on screen is the full model's, current */
    a->stats.converged = rc->shown_valid && !rc->shown_stale && (a->lod.state == LOD_STATE_CONVERGED || !a->lod.enabled || !a->rs.show_hair);
}

static float srgb_to_linear(float c)
{
    c = c < 0 ? 0 : (c > 1 ? 1 : c);
    return c <= 0.04045f ? c / 12.92f : powf((c + 0.055f) / 1.055f, 2.4f);
}

/* The back buffer as it is after render_draw (the 3D view alone) or after
 * the panels, row 0 at the top, as linear RGBA (the encoders turn it back
 * into sRGB for PNG). */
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
