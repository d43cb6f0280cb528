/*
 * Brush strokes in the 3D view (hair_brush_*: comb, length, cut, puff,
 * smooth, clump, frizz on the clusters of one depth of the hair tree, their
 * descendants following by bind/update): a window position becomes a ray
 * from the eye, the radius is in pixels of the view (the library turns it
 * into cm at the hair's depth), and the pointer's motion between samples
 * becomes the drag in the view plane at the brush's depth, one pixel of
 * motion one pixel on screen. The mouse (ui_view.c), the pen with its
 * pressure (device_sculpt.c) and the script's `brush` command all stroke
 * through here; a stroke is one undo step.
 */
#include "app.h"

#include <string.h>

/* The stroke's desc from the panel's settings. */
static void brush_desc(const app *a, hair_brush_desc *d)
{
    hair_brush_desc_init(d);
    d->tool = a->brush.tool;
    d->depth = a->brush.depth < 0 ? HAIR_BRUSH_LEAVES : (uint32_t)a->brush.depth;
    d->strength = a->brush.strength;
    d->cut_line = a->brush.tool == HAIR_BRUSH_CUT && a->brush.cut_line;
    d->move_root = a->brush.tool == HAIR_BRUSH_COMB && a->brush.move_root;
    d->frizz.amplitude = a->brush.frizz;
    d->symmetry = a->symmetry != 0;
}

/* A sample at window position (wx, wy): the ray through it, the radius in
 * window pixels; drag from (dx, dy) window pixels at the depth of `at`.
 * The 3D view is the part of the window the panels leave (layout.c), in
 * framebuffer pixels, as picking has it (actions.c). */
static void make_sample(app *a, float wx, float wy, float dx, float dy, const float at[3], float pressure, hair_camera *hc,
                        hair_brush_sample *s)
{
    float right[3], up[3];
    const float px = wx * a->fb_scale - (float)a->view_x, py = wy * a->fb_scale - (float)a->view_y;
    int i;
    hair_brush_sample_init(s);
    s->flags = HAIR_BRUSH_RAY;
    camera_ray(&a->cam, a->view_w, a->view_h, px, py, s->point, s->dir);
    camera_to_hair(&a->cam, hc);
    s->camera = hc;
    s->viewport_height = (uint32_t)a->view_h;
    s->radius = a->brush.radius_px * a->fb_scale;
    s->pressure = pressure < 0 ? 0 : (pressure > 1 ? 1 : pressure);
    if (at && (dx != 0 || dy != 0)) {
        camera_pixel_axes(&a->cam, a->view_w, a->view_h, at, right, up);
        for (i = 0; i < 3; i++) s->drag[i] = a->fb_scale * (dx * right[i] - dy * up[i]);
    }
}

int app_brush_begin(app *a, int by)
{
    hair_brush_desc d;
    if (a->brushing) {
        app_status(a, "brush: a stroke is open already");
        return -1;
    }
    if (hair_edit_is_open(a->ctx) || hair_brush_is_open(a->ctx)) {
        app_status(a, "brush: an edit or another stroke is open");
        return -1;
    }
    if (app_fit_refuses(a, "brush")) return -1;
    /* the strands up to date first, as an edit does (actions.c) */
    if (update_pool_run(a->pool, a->ctx) != HAIR_OK) {
        app_status(a, "brush: %s", hair_ctx_message(a->ctx));
        return -1;
    }
    brush_desc(a, &d);
    if (hair_brush_begin(a->ctx, &d) != HAIR_OK) {
        app_status(a, "brush: %s", hair_ctx_message(a->ctx));
        return -1;
    }
    a->brushing = by;
    a->brush_last[0] = a->brush_last[1] = -1;
    return 0;
}

int app_brush_sample(app *a, float px, float py, float pressure)
{
    hair_brush_sample s;
    hair_brush_state st;
    hair_camera hc;
    const int first = a->brush_last[0] < 0;
    if (!a->brushing) return -1;
    /* the drag at the depth where the brush was */
    make_sample(a, px, py, first ? 0 : px - a->brush_last[0], first ? 0 : py - a->brush_last[1], a->brush_shown ? a->brush_center : NULL, pressure,
                &hc, &s);
    if (hair_brush_step(a->ctx, &s) != HAIR_OK) {
        app_status(a, "brush: %s", hair_ctx_message(a->ctx));
        return -1;
    }
    hair_brush_get_state(a->ctx, &st);
    a->brush_last[0] = px;
    a->brush_last[1] = py;
    if (st.hit && st.radius > 0) {
        memcpy(a->brush_center, st.center, sizeof a->brush_center);
        a->brush_radius_cm = st.radius;
        a->brush_shown = 1;
    }
    if (st.clusters) a->version++; /* the overlays and caches see the change */
    return 0;
}

int app_brush_end(app *a)
{
    hair_brush_state st;
    if (!a->brushing) return 0;
    hair_brush_get_state(a->ctx, &st);
    a->brushing = 0;
    if (hair_brush_end(a->ctx) != HAIR_OK) {
        app_status(a, "brush: %s", hair_ctx_message(a->ctx));
        return -1;
    }
    app_after_change(a);
    if (st.unmirrored)
        app_status(a, "%s brush: %u clusters brushed (%u of them without a mirror, brushed on their side alone), %u following, %u samples: one undo step",
                   hair_brush_tool_name(a->brush.tool), st.stroke_clusters, st.unmirrored, st.followers, st.samples);
    else
        app_status(a, "%s brush: %u clusters brushed, %u following, %u samples: one undo step", hair_brush_tool_name(a->brush.tool), st.stroke_clusters,
                   st.followers, st.samples);
    return 0;
}

void app_brush_hover(app *a, float px, float py)
{
    hair_brush_desc d;
    hair_brush_sample s;
    hair_camera hc;
    if (a->brushing) return; /* the stroke's samples place it */
    brush_desc(a, &d);
    make_sample(a, px, py, 0, 0, NULL, 1, &hc, &s);
    a->brush_shown = hair_brush_locate(a->ctx, &d, &s, a->brush_center, &a->brush_radius_cm) == HAIR_OK;
}

/* As the panel would have it: the settings stay the script's. */
int app_brush_stroke(app *a, int32_t tool, int depth, float radius_px, float strength, const float from[2], const float to[2], uint32_t steps)
{
    uint32_t i;
    int r = 0;
    if (!hair_brush_tool_name(tool)) {
        app_status(a, "brush: tool %d is not a brush", (int)tool);
        return -1;
    }
    a->brush.tool = tool;
    a->brush.depth = depth;
    a->brush.radius_px = radius_px;
    a->brush.strength = strength;
    a->brush_shown = 0;
    if (app_brush_begin(a, BRUSH_BY_SCRIPT)) return -1;
    for (i = 0; i <= steps && !r; i++) {
        const float f = steps ? (float)i / (float)steps : 0.0f;
        r = app_brush_sample(a, from[0] + f * (to[0] - from[0]), from[1] + f * (to[1] - from[1]), 1.0f);
    }
    if (r) {
        hair_brush_cancel(a->ctx);
        a->brushing = 0;
    } else {
        r = app_brush_end(a);
    }
    return r;
}
