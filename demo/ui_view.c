/*
 * Mouse in the 3D view (paper §5.3, §5.1): the control point under the
 * cursor is highlighted with its cluster before any click (hair_select_ray,
 * depth filter applied); a click picks it, and dragging it moves, scales or
 * twists its cluster with the chosen tool as one edit (one undo step,
 * drag_tool.c); dragging empty space orbits, the right button pans, the
 * wheel zooms. In brush mode (the Brush panel, key B) a left drag is a
 * brush stroke (brush_tool.c, one undo step), the brush drawn as a circle
 * on the hair under the cursor, and the middle button orbits. While any of
 * these is under way the view draws its level of detail (a->interacting).
 * While a pen or 3D mouse holds the pointer or an edit (devices.c), clicks
 * here start nothing.
 */
#include "ui.h"
#include "devices.h"

#include <math.h>

static int orbiting, panning;
static float last[2];

/* The cursor in the 3D view's framebuffer pixels; 0 when it is outside
 * the view or over a panel. */
static int in_view(const app *a, const ImVec2 m, float *px, float *py)
{
    *px = m.x * a->fb_scale - (float)a->view_x;
    *py = m.y * a->fb_scale - (float)a->view_y;
    return *px >= 0 && *py >= 0 && *px < (float)a->view_w && *py < (float)a->view_h && !igIsWindowHovered(ImGuiHoveredFlags_AnyWindow);
}

/* What a click would take: the hovered cluster and control point. */
static void hover(app *a, int inside, ImVec2 m, float px, float py)
{
    static float hx = -1, hy = -1;
    static uint32_t hversion;
    hair_pick pk;
    if (!inside || a->dragging || orbiting || panning) {
        a->hover.id = 0;
        hx = -1;
        return;
    }
    if (px == hx && py == hy && hversion == a->version) return;
    hx = px;
    hy = py;
    hversion = a->version;
    a->hover.id = 0;
    if (app_pick_at(a, m.x, m.y, &pk) == 0) {
        a->hover = pk.cluster;
        a->hover_cp = pk.control_point;
    }
}

/* Brush mode: a left drag strokes; the circle follows the cursor. */
static void brush_input(app *a, int inside, ImVec2 m)
{
    if (igIsMouseClicked(ImGuiMouseButton_Left, false) && inside && app_brush_begin(a, BRUSH_BY_MOUSE) == 0) app_brush_sample(a, m.x, m.y, 1.0f);
    if (a->brushing == BRUSH_BY_MOUSE) {
        if (!igIsMouseDown(ImGuiMouseButton_Left)) app_brush_end(a);
        else if (m.x != a->brush_last[0] || m.y != a->brush_last[1]) app_brush_sample(a, m.x, m.y, 1.0f);
    }
    if (!a->brushing) {
        if (inside) app_brush_hover(a, m.x, m.y);
        else if (!devices_own_pointer(a)) a->brush_shown = 0;
    }
    if (igIsMouseClicked(ImGuiMouseButton_Middle, false) && inside) {
        orbiting = 2;
        last[0] = m.x;
        last[1] = m.y;
    }
}

/* A left click: the control point under it begins an edit, else the view orbits. */
static void pick_or_orbit(app *a, ImVec2 m)
{
    if (app_pick(a, m.x, m.y) == 0 && app_edit_begin(a) == 0) {
        a->dragging = 1;
        a->drag_start[0] = m.x;
        a->drag_start[1] = m.y;
    } else {
        orbiting = 1;
    }
    last[0] = m.x;
    last[1] = m.y;
}

void ui_viewport_input(app *a)
{
    ImVec2 m;
    float px, py, wheel;
    int inside;
    igGetMousePos(&m);
    /* a pen in range also moves the system cursor and clicks: its strokes
     * come from the tablet's own reports (device_sculpt.c), not twice */
    inside = in_view(a, m, &px, &py) && !devices_own_pointer(a);
    if (a->brush.on || a->brushing == BRUSH_BY_MOUSE) {
        a->hover.id = 0; /* the brush's circle shows what a stroke takes */
        brush_input(a, inside, m);
    } else {
        hover(a, inside, m, px, py);
        if (igIsMouseClicked(ImGuiMouseButton_Left, false) && inside) pick_or_orbit(a, m);
    }
    if (igIsMouseClicked(ImGuiMouseButton_Right, false) && inside) {
        panning = 1;
        last[0] = m.x;
        last[1] = m.y;
    }
    if (a->dragging) {
        float dx = m.x - a->drag_start[0], dy = m.y - a->drag_start[1];
        if (igIsMouseDown(ImGuiMouseButton_Left)) {
            hair_edit_params p;
            drag_tool_params(a, dx * a->fb_scale, dy * a->fb_scale, &p);
            if (dx != 0 || dy != 0) app_edit_step(a, &p);
        } else {
            if (dx == 0 && dy == 0) hair_edit_cancel(a->ctx); /* a click selects, no undo step */
            else app_edit_end(a);
            a->dragging = 0;
        }
    }
    if (orbiting) {
        if (igIsMouseDown(orbiting == 2 ? ImGuiMouseButton_Middle : ImGuiMouseButton_Left)) camera_orbit(&a->cam, m.x - last[0], m.y - last[1]);
        else orbiting = 0;
    }
    if (panning) {
        if (igIsMouseDown(ImGuiMouseButton_Right)) camera_pan(&a->cam, a->view_w, a->view_h, (m.x - last[0]) * a->fb_scale, (m.y - last[1]) * a->fb_scale);
        else panning = 0;
    }
    wheel = demo_imgui_mouse_wheel();
    if (wheel != 0 && inside) camera_zoom(&a->cam, wheel);
    if (a->dragging || a->brushing || orbiting || panning || (wheel != 0 && inside)) a->interacting = 1;
    last[0] = m.x;
    last[1] = m.y;
}
