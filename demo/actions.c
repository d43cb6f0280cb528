/*
 * The operations of the demo's UI (paper §5): selection and traversal,
 * subdivision, move/scale/twist of a picked control point, curl,
 * copy/paste, temporary binding, delete, undo/redo, new root clusters drawn
 * in scalp space. The panels and the headless script both call these, so a
 * scripted session does exactly what the clicks do.
 */
#define _POSIX_C_SOURCE 200809L
#include "app.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The cluster's name for a message (cluster_names.c), in one of a few
 * rotating buffers so a message can name two. */
static const char *nm(const app *a, hair_cluster c)
{
    static char buf[3][HAIR_MAX_NAME + 64];
    static int next;
    char *b = buf[next];
    next = (next + 1) % 3;
    return app_cluster_name(a, c, b, sizeof buf[0]);
}

/* libhair names a cluster by its handle ("cluster 0x9: stale or invalid
 * handle"); the artist knows it by name, or it is gone. */
static void readable_message(const app *a, const char *msg, char *out, size_t cap)
{
    const char *h = strstr(msg, "cluster 0x");
    unsigned long id;
    char *end;
    if (!h) {
        snprintf(out, cap, "%s", msg);
        return;
    }
    id = strtoul(h + 10, &end, 16);
    {
        hair_cluster c;
        char name[HAIR_MAX_NAME + 64];
        c.id = (uint32_t)id;
        if (c.id && hair_cluster_valid(a->ctx, c)) app_cluster_name(a, c, name, sizeof name);
        else snprintf(name, sizeof name, "a cluster that is gone (undone or deleted)");
        snprintf(out, cap, "%.*s%s%s", (int)(h - msg), msg, name, strstr(end, "stale or invalid handle") ? "" : end);
    }
}

static int fail(app *a, const char *what)
{
    char msg[512];
    readable_message(a, hair_ctx_message(a->ctx)[0] ? hair_ctx_message(a->ctx) : "failed", msg, sizeof msg);
    app_status(a, "%s: %s", what, msg);
    return -1;
}

static void reset_selection(app *a)
{
    a->sel.id = 0;
    a->copy_source.id = 0;
    a->binder.id = 0;
}

void app_after_change(app *a)
{
    uint64_t h = hair_model_hash(a->ctx);
    a->modified = h != a->saved_hash;
    a->version++;
    if (a->sel.id && !hair_cluster_valid(a->ctx, a->sel)) a->sel.id = 0;
    if (a->copy_source.id && !hair_cluster_valid(a->ctx, a->copy_source)) a->copy_source.id = 0;
    if (a->binder.id && !hair_cluster_valid(a->ctx, a->binder)) a->binder.id = 0;
}

int app_load_builtin(app *a, int32_t style)
{
    hair_example_desc ex;
    hair_model_stats st;
    char what[64];
    hair_example_desc_init(&ex);
    ex.style = style;
    snprintf(what, sizeof what, "builtin:%s", hair_style_name(style) ? hair_style_name(style) : "?");
    /* hair_example_build keeps the context's scalp and lays the style along
     * it: the scalp is the head's first (a model opened before may have had
     * another) */
    if (app_scalp_to_head(a)) return -1;
    if (hair_example_build(a->ctx, &ex) != HAIR_OK) return fail(a, what);
    app_fit_forget(a);
    reset_selection(a);
    a->path[0] = 0;
    a->saved_hash = hair_model_hash(a->ctx);
    a->modified = 0;
    render_invalidate(a);
    hair_model_get_stats(a->ctx, &st);
    app_status(a, "built-in style %s: %u roots, %u leaves, %u strands", hair_style_name(style), st.roots, st.leaves, st.strands);
    return 0;
}

void app_new(app *a)
{
    hair_model_clear(a->ctx);
    app_fit_forget(a);
    app_scalp_to_head(a);
    reset_selection(a);
    a->path[0] = 0;
    a->saved_hash = hair_model_hash(a->ctx);
    a->modified = 0;
    render_invalidate(a);
    app_status(a, "new model: draw a root cluster's contour in the scalp view");
}

int app_select(app *a, hair_cluster c, uint32_t cp)
{
    hair_ctx_desc d;
    if (c.id && !hair_cluster_valid(a->ctx, c)) {
        app_status(a, "select: that cluster is gone (undone or deleted)");
        return -1;
    }
    hair_ctx_get_desc(a->ctx, &d);
    a->sel = c;
    a->picked_n = 0;
    a->version++;
    a->sel_cp = cp < d.control_points ? cp : d.control_points - 1;
    return 0;
}

int app_select_root(app *a, uint32_t index)
{
    hair_cluster c = hair_cluster_first_root(a->ctx);
    uint32_t i;
    for (i = 0; i < index && c.id; i++) c = hair_cluster_next_sibling(a->ctx, c);
    if (!c.id) { app_status(a, "select root %u: there are fewer roots", index); return -1; }
    return app_select(a, c, a->sel_cp);
}

int app_select_child(app *a, uint32_t index)
{
    hair_cluster c;
    uint32_t i;
    if (!a->sel.id) { app_status(a, "select child: nothing selected"); return -1; }
    c = hair_cluster_first_child(a->ctx, a->sel);
    for (i = 0; i < index && c.id; i++) c = hair_cluster_next_sibling(a->ctx, c);
    if (!c.id) { app_status(a, "select child %u: no such child", index); return -1; }
    return app_select(a, c, a->sel_cp);
}

int app_select_parent(app *a)
{
    hair_cluster c = hair_cluster_parent(a->ctx, a->sel);
    if (!c.id) { app_status(a, "select parent: none"); return -1; }
    return app_select(a, c, a->sel_cp);
}

int app_select_next(app *a)
{
    hair_cluster c = hair_cluster_next_sibling(a->ctx, a->sel);
    if (!c.id) c = a->sel.id ? hair_cluster_first_child(a->ctx, hair_cluster_parent(a->ctx, a->sel)) : hair_cluster_first_root(a->ctx);
    if (!c.id) c = hair_cluster_first_root(a->ctx);
    if (!c.id) { app_status(a, "select next: the model is empty"); return -1; }
    return app_select(a, c, a->sel_cp);
}

static int need_sel(app *a, const char *what)
{
    if (a->sel.id && hair_cluster_valid(a->ctx, a->sel)) return 0;
    app_status(a, "%s: select a cluster first", what);
    return -1;
}

int app_subdivide(app *a, uint32_t count, float rho)
{
    hair_subdivide_desc d;
    if (need_sel(a, "subdivide")) return -1;
    hair_subdivide_desc_init(&d);
    d.count = count;
    d.rho_scalp = rho;
    if (hair_cluster_subdivide(a->ctx, a->sel, &d, NULL, 0) != HAIR_OK) return fail(a, "subdivide");
    app_after_change(a);
    app_status(a, "subdivided %s into %u children (rho %.2f)", nm(a, a->sel), count, rho);
    return 0;
}

int app_edit_begin(app *a)
{
    hair_edit_desc d;
    if (need_sel(a, "edit")) return -1;
    if (hair_edit_is_open(a->ctx)) return 0;
    if (app_fit_refuses(a, "edit")) return -1; /* mouse, pen, 3D mouse and script alike */
    /* Bring the strands up to date first: an edit begun while owners are
     * pending (after hair_strands_configure), updated and then cancelled
     * leaves hair_update_range looping (reported; see the demo README). */
    if (update_pool_run(a->pool, a->ctx) != HAIR_OK) return fail(a, "edit");
    hair_edit_desc_init(&d);
    d.control_point = a->sel_cp;
    d.falloff = a->falloff;
    d.whole = a->whole;
    if (a->symmetry) {
        /* a cluster without a mirror is edited on its side alone, said so
         * rather than refused mid-drag */
        hair_cluster m;
        if (hair_cluster_mirror(a->ctx, a->sel, &m) == HAIR_OK) d.symmetry = 1;
        else app_status(a, "symmetry: cluster %u has no mirror across the head: edited on its side alone", a->sel.id);
    }
    if (hair_edit_begin(a->ctx, a->sel, &d) != HAIR_OK) return fail(a, "edit");
    return 0;
}

int app_edit_step(app *a, const hair_edit_params *p)
{
    if (!hair_edit_is_open(a->ctx)) return -1;
    if (hair_edit_apply(a->ctx, p) != HAIR_OK) return fail(a, "edit");
    return 0;
}

int app_edit_end(app *a)
{
    if (!hair_edit_is_open(a->ctx)) return 0;
    if (hair_edit_end(a->ctx) != HAIR_OK) return fail(a, "edit");
    app_after_change(a);
    return 0;
}

static int one_step(app *a, const hair_edit_params *p, const char *what)
{
    if (app_edit_begin(a)) return -1;
    if (app_edit_step(a, p)) {
        hair_edit_cancel(a->ctx);
        return -1;
    }
    if (app_edit_end(a)) return -1;
    app_status(a, "%s %s at control point %u", what, nm(a, a->sel), a->sel_cp);
    return 0;
}

int app_move(app *a, float dx, float dy, float dz)
{
    hair_edit_params p;
    hair_edit_params_init(&p);
    p.translate[0] = dx; p.translate[1] = dy; p.translate[2] = dz;
    return one_step(a, &p, "moved");
}

int app_scale(app *a, float sn, float sb, float r)
{
    hair_edit_params p;
    hair_edit_params_init(&p);
    p.scale_n = sn; p.scale_b = sb; p.radius_scale = r;
    return one_step(a, &p, "scaled");
}

int app_twist(app *a, float angle)
{
    hair_edit_params p;
    hair_edit_params_init(&p);
    p.twist = angle;
    return one_step(a, &p, "twisted");
}

int app_curl(app *a, float turns, float radius)
{
    hair_curl_desc d;
    if (need_sel(a, "curl")) return -1;
    hair_curl_desc_init(&d);
    d.turns = turns;
    d.radius = radius;
    if (hair_cluster_curl(a->ctx, a->sel, &d) != HAIR_OK) return fail(a, "curl");
    app_after_change(a);
    app_status(a, "curled %s: %.2f turns", nm(a, a->sel), turns);
    return 0;
}

int app_copy(app *a)
{
    if (need_sel(a, "copy")) return -1;
    a->copy_source = a->sel;
    app_status(a, "copied the style of %s", nm(a, a->sel));
    return 0;
}

int app_paste(app *a)
{
    if (need_sel(a, "paste")) return -1;
    if (!a->copy_source.id) { app_status(a, "paste: copy a cluster first"); return -1; }
    if (hair_cluster_paste(a->ctx, a->copy_source, &a->sel, 1) != HAIR_OK) return fail(a, "paste");
    app_after_change(a);
    app_status(a, "pasted the style of %s onto %s", nm(a, a->copy_source), nm(a, a->sel));
    return 0;
}

int app_set_binder(app *a)
{
    if (need_sel(a, "binder")) return -1;
    a->binder = a->sel;
    app_status(a, "binder: %s; select clusters and press Bind", nm(a, a->sel));
    return 0;
}

int app_bind_to_binder(app *a)
{
    if (need_sel(a, "bind")) return -1;
    if (!a->binder.id) { app_status(a, "bind: choose a binder first"); return -1; }
    /* the clusters picked in the scalp panel, or the selected one */
    if (hair_cluster_bind_temporary(a->ctx, a->binder, a->picked_n ? a->picked : &a->sel, a->picked_n ? a->picked_n : 1) != HAIR_OK)
        return fail(a, "bind");
    app_after_change(a);
    app_status(a, "%s follows the binder %s", nm(a, a->sel), nm(a, a->binder));
    return 0;
}

int app_release_binder(app *a)
{
    if (!a->binder.id) { app_status(a, "release: no binder"); return -1; }
    if (hair_cluster_release_temporary(a->ctx, a->binder) != HAIR_OK) return fail(a, "release");
    app_after_change(a);
    app_status(a, "released the clusters bound to %s", nm(a, a->binder));
    return 0;
}

int app_delete(app *a)
{
    char name[HAIR_MAX_NAME + 64];
    if (need_sel(a, "delete")) return -1;
    app_cluster_name(a, a->sel, name, sizeof name);
    if (hair_cluster_delete(a->ctx, a->sel) != HAIR_OK) return fail(a, "delete");
    app_status(a, "deleted %s and its sub-tree", name);
    a->sel.id = 0;
    app_after_change(a);
    return 0;
}

int app_undo(app *a)
{
    if (hair_edit_is_open(a->ctx)) hair_edit_cancel(a->ctx);
    if (hair_undo(a->ctx) != HAIR_OK) return fail(a, "undo");
    app_after_change(a);
    app_status(a, "undone");
    return 0;
}

int app_redo(app *a)
{
    if (hair_redo(a->ctx) != HAIR_OK) return fail(a, "redo");
    app_after_change(a);
    app_status(a, "redone");
    return 0;
}

int app_configure_strands(app *a, uint32_t count, uint32_t segments)
{
    hair_strand_desc d;
    hair_strands_get_desc(a->ctx, &d);
    if (count) d.count = count;
    if (segments) d.segments = segments;
    if (hair_strands_configure(a->ctx, &d) != HAIR_OK) return fail(a, "strands");
    app_after_change(a);
    app_status(a, "%u strands x %u segments", d.count, d.segments);
    return 0;
}

int app_create_root_at(app *a, float u, float v, float radius, float length)
{
    hair_root_desc d;
    hair_cluster c;
    hair_root_desc_init(&d);
    d.contour.center[0] = u;
    d.contour.center[1] = v;
    d.contour.radius = radius;
    d.length = length;
    if (hair_cluster_create_root(a->ctx, &d, &c) != HAIR_OK) return fail(a, "new root");
    app_select(a, c, a->sel_cp);
    app_after_change(a);
    app_status(a, "new root cluster %u at (%.2f, %.2f), radius %.3f", c.id, u, v, radius);
    return 0;
}

/* The contour of a drawn outline: its centroid, and R(theta) where the ray
 * from there at theta last crosses the outline (star-shaped, §4.1). */
/* A star-shaped contour from a closed outline of n (u,v) points: its
 * centre the points' mean, R(theta_i) the farthest crossing of the ray
 * from it at theta_i with the outline. */
static int contour_from_outline(app *a, const char *what, const float *uv, uint32_t n, hair_scalp_contour *out)
{
    float cu = 0, cv = 0, R[HAIR_CONTOUR_SAMPLES], sum = 0;
    uint32_t i, j;
    if (n < 3) { app_status(a, "%s: draw a closed outline", what); return -1; }
    for (i = 0; i < n; i++) { cu += uv[2 * i]; cv += uv[2 * i + 1]; }
    cu /= (float)n; cv /= (float)n;
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) {
        float th = 6.2831853f * (float)i / HAIR_CONTOUR_SAMPLES, dx = cosf(th), dy = sinf(th), best = 0;
        for (j = 0; j < n; j++) {
            float ax = uv[2 * j] - cu, ay = uv[2 * j + 1] - cv;
            float bx = uv[2 * ((j + 1) % n)] - cu, by = uv[2 * ((j + 1) % n) + 1] - cv;
            float ex = bx - ax, ey = by - ay, den = dx * ey - dy * ex, s, t;
            if (fabsf(den) < 1e-12f) continue;
            s = (ax * ey - ay * ex) / den;      /* along the ray */
            t = (ax * dy - ay * dx) / den;      /* along the edge */
            if (s > 0 && t >= 0 && t <= 1 && s > best) best = s;
        }
        if (!(best > 1e-4f)) { app_status(a, "%s: the outline does not surround its centre", what); return -1; }
        R[i] = best;
        sum += best;
    }
    hair_scalp_contour_init(out);
    out->center[0] = cu;
    out->center[1] = cv;
    out->radius = sum / HAIR_CONTOUR_SAMPLES;
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) out->offsets[i] = R[i] - out->radius;
    return 0;
}

int app_create_root_from_outline(app *a, const float *uv, uint32_t n, float length)
{
    hair_root_desc d;
    hair_cluster c;
    hair_root_desc_init(&d);
    if (contour_from_outline(a, "new root", uv, n, &d.contour)) return -1;
    d.length = length;
    if (hair_cluster_create_root(a->ctx, &d, &c) != HAIR_OK) return fail(a, "new root");
    app_select(a, c, a->sel_cp);
    app_after_change(a);
    app_status(a, "new root cluster %s at (%.2f, %.2f), radius %.3f", nm(a, c), d.contour.center[0], d.contour.center[1], d.contour.radius);
    return 0;
}

int app_set_contour_from_outline(app *a, const float *uv, uint32_t n)
{
    hair_scalp_contour sc;
    if (need_sel(a, "outline")) return -1;
    if (contour_from_outline(a, "outline", uv, n, &sc)) return -1;
    if (hair_cluster_set_scalp_contour(a->ctx, a->sel, &sc) != HAIR_OK) return fail(a, "outline");
    app_after_change(a);
    app_status(a, "%s's contour drawn at (%.2f, %.2f), radius %.3f", nm(a, a->sel), sc.center[0], sc.center[1], sc.radius);
    return 0;
}

static hair_result contour_edit(app *a, float du, float dv, float scale, float rotate)
{
    hair_contour_edit e;
    hair_contour_edit_init(&e);
    e.translate[0] = du;
    e.translate[1] = dv;
    e.scale = scale;
    e.rotate = rotate;
    return hair_cluster_edit_contour(a->ctx, a->sel, &e);
}

int app_contour_edit(app *a, float du, float dv, float scale, float rotate)
{
    if (need_sel(a, "contour")) return -1;
    if (contour_edit(a, du, dv, scale, rotate) != HAIR_OK) return fail(a, "contour");
    app_after_change(a);
    app_status(a, "%s's contour moved by (%.3f, %.3f), scaled %.2f, turned %.2f rad", nm(a, a->sel), du, dv, scale, rotate);
    return 0;
}

void app_contour_drag_begin(app *a)
{
    a->contour_dragging = 1;
    a->contour_drag_applied = 0;
}

int app_contour_drag_step(app *a, float du, float dv, float scale, float rotate)
{
    const float *last = a->contour_drag_last;
    if (!a->contour_dragging || need_sel(a, "contour")) return -1;
    /* the step standing is replaced: undone, and the whole change from
     * the start made again (so the drag ends as one undo step) */
    if (a->contour_drag_applied && hair_undo(a->ctx) != HAIR_OK) return fail(a, "contour");
    a->contour_drag_applied = 0;
    if (contour_edit(a, du, dv, scale, rotate) != HAIR_OK) {
        /* off the scalp: the last step that fitted stands */
        char why[256];
        snprintf(why, sizeof why, "%s", hair_ctx_message(a->ctx));
        if ((last[0] != 0 || last[1] != 0 || last[2] != 1 || last[3] != 0) && contour_edit(a, last[0], last[1], last[2], last[3]) == HAIR_OK)
            a->contour_drag_applied = 1;
        app_status(a, "contour: %s", why);
        app_after_change(a);
        return -1;
    }
    a->contour_drag_applied = du != 0 || dv != 0 || scale != 1 || rotate != 0;
    a->contour_drag_last[0] = du;
    a->contour_drag_last[1] = dv;
    a->contour_drag_last[2] = scale;
    a->contour_drag_last[3] = rotate;
    app_after_change(a);
    return 0;
}

void app_contour_drag_end(app *a)
{
    if (a->contour_dragging && a->contour_drag_applied)
        app_status(a, "%s's contour moved by (%.3f, %.3f), scaled %.2f, turned %.2f rad", nm(a, a->sel), a->contour_drag_last[0],
                   a->contour_drag_last[1], a->contour_drag_last[2], a->contour_drag_last[3]);
    a->contour_dragging = a->contour_drag_applied = 0;
    a->contour_drag_last[0] = a->contour_drag_last[1] = a->contour_drag_last[3] = 0;
    a->contour_drag_last[2] = 1;
}

/* The clusters a scalp selection found become the picked set, the first
 * the selected cluster. */
static int picked(app *a, const char *what, hair_result r, uint32_t count)
{
    hair_cluster none = {0};
    if (r != HAIR_OK) return fail(a, what);
    app_select(a, count ? a->picked[0] : none, a->sel_cp);
    a->picked_n = count < APP_MAX_PICKED ? count : APP_MAX_PICKED;
    app_status(a, "%s: %u clusters picked", what, count);
    return 0;
}

int app_select_rect(app *a, float u0, float v0, float u1, float v1)
{
    uint32_t count = 0;
    hair_result r = hair_select_rect(a->ctx, u0, v0, u1, v1, a->depth_limit, a->picked, APP_MAX_PICKED, &count);
    return picked(a, "rectangle", r, count);
}

int app_select_lasso(app *a, const float *uv, uint32_t n)
{
    uint32_t count = 0;
    hair_result r = hair_select_lasso(a->ctx, uv, n, a->depth_limit, a->picked, APP_MAX_PICKED, &count);
    return picked(a, "lasso", r, count);
}

/* Within 10 pixels of the ray (§5.3), the depth filter applied. */
int app_pick_at(const app *a, float wx, float wy, hair_pick *out)
{
    float org[3], dir[3], r[3], u[3];
    float px = wx * a->fb_scale - (float)a->view_x, py = wy * a->fb_scale - (float)a->view_y;
    camera_ray(&a->cam, a->view_w, a->view_h, px, py, org, dir);
    camera_pixel_axes(&a->cam, a->view_w, a->view_h, a->cam.target, r, u);
    out->struct_size = sizeof *out;
    return hair_select_ray(a->ctx, org, dir, 10.0f * sqrtf(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]), a->depth_limit, out) == HAIR_OK ? 0 : -1;
}

int app_pick(app *a, float px, float py)
{
    hair_pick pk;
    char name[HAIR_MAX_NAME + 64];
    if (app_pick_at(a, px, py, &pk)) return -1;
    app_select(a, pk.cluster, pk.control_point);
    app_status(a, "picked %s, control point %u", app_cluster_name(a, pk.cluster, name, sizeof name), pk.control_point);
    return 0;
}

/* Cluster names live in the model (hair_cluster_set_name): they are saved,
 * autosaved and undone with everything else. */
int app_rename(app *a, hair_cluster c, const char *name)
{
    if (hair_cluster_set_name(a->ctx, c, name) != HAIR_OK) {
        app_status(a, "rename: %s", hair_ctx_message(a->ctx));
        return -1;
    }
    app_after_change(a);
    return 0;
}

/* The views an artist jumps to, and framing (View menu and keys). */
void app_frame_selection(app *a)
{
    hair_gc gc;
    float lo[3], hi[3], c[3], r = 0;
    uint32_t k;
    int i;
    hair_gc_init(&gc);
    if (!a->sel.id || hair_cluster_get_gc(a->ctx, a->sel, &gc) != HAIR_OK || !gc.control_points) {
        app_status(a, "frame selection: select a cluster first");
        return;
    }
    for (i = 0; i < 3; i++) lo[i] = hi[i] = gc.points[0][i];
    for (k = 1; k < gc.control_points; k++)
        for (i = 0; i < 3; i++) {
            if (gc.points[k][i] < lo[i]) lo[i] = gc.points[k][i];
            if (gc.points[k][i] > hi[i]) hi[i] = gc.points[k][i];
        }
    for (i = 0; i < 3; i++) {
        c[i] = 0.5f * (lo[i] + hi[i]);
        r += 0.25f * (hi[i] - lo[i]) * (hi[i] - lo[i]);
    }
    camera_frame(&a->cam, c, (r > 4 ? sqrtf(r) : 2.0f) + gc.radius[0]);
}

void app_frame_head(app *a)
{
    hair_mesh_info mi;
    float c[3] = {0, -5, 0};
    hair_mesh_get_info(a->head, &mi);
    if (mi.vertex_count) { /* the head from the chin up, and the hair around it */
        c[0] = 0.5f * (mi.bounds_min[0] + mi.bounds_max[0]);
        c[2] = 0.5f * (mi.bounds_min[2] + mi.bounds_max[2]);
        c[1] = mi.bounds_max[1] - 14.0f;
    }
    camera_frame(&a->cam, c, 24.0f);
}

void app_view_preset(app *a, int which)
{
    static const char *const names[] = {"front", "left side", "back", "right side", "top"};
    camera_preset(&a->cam, which);
    app_status(a, "view: %s", names[which]);
}
