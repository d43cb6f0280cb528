/*
 * Mouse in the 3D view (paper §5.3, §5.1): a click picks the control point
 * under the cursor (hair_select_ray, depth filter applied); dragging it
 * moves, scales or twists its cluster with the chosen tool as one edit
 * (one undo step, drag_tool.c); dragging empty space orbits, the right
 * button pans. In brush mode (the Brush panel, key B) a left drag is a
 * brush stroke (brush_tool.c, one undo step), the brush drawn as a circle
 * on the hair under the cursor, and the middle button orbits. While a pen
 * or 3D mouse holds the pointer or an edit (devices.c), clicks here start
 * nothing.
 */
#include "app.h"
#include "devices.h"
#include "imgui_c.h"

#include <math.h>

static int orbiting, panning;
static float last[2];

/* Brush mode: a left drag strokes; the circle follows the cursor. */
static void brush_input(app *a, int free_view, const ImVec2 *m)
{
    if (igIsMouseClicked(ImGuiMouseButton_Left, false) && free_view && app_brush_begin(a, BRUSH_BY_MOUSE) == 0) app_brush_sample(a, m->x, m->y, 1.0f);
    if (a->brushing == BRUSH_BY_MOUSE) {
        if (!igIsMouseDown(ImGuiMouseButton_Left)) app_brush_end(a);
        else if (m->x != a->brush_last[0] || m->y != a->brush_last[1]) app_brush_sample(a, m->x, m->y, 1.0f);
    }
    if (!a->brushing) {
        if (free_view) app_brush_hover(a, m->x, m->y);
        else if (!devices_own_pointer(a)) a->brush_shown = 0;
    }
    if (igIsMouseClicked(ImGuiMouseButton_Middle, false) && free_view) orbiting = 2;
}


void ui_viewport_input(app *a)
{
    ImVec2 m;
    /* a pen in range also moves the system cursor and clicks: its strokes
     * come from the tablet's own reports (device_sculpt.c), not twice */
    int free_view = !igIsWindowHovered(ImGuiHoveredFlags_AnyWindow) && !devices_own_pointer(a);
    igGetMousePos(&m);
    if (a->brush.on || a->brushing == BRUSH_BY_MOUSE) brush_input(a, free_view, &m);
    else if (igIsMouseClicked(ImGuiMouseButton_Left, false) && free_view) {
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
    if (igIsMouseClicked(ImGuiMouseButton_Right, false) && free_view) {
        panning = 1;
        last[0] = m.x;
        last[1] = m.y;
    }
    if (a->dragging) {
        float dx = m.x - a->drag_start[0], dy = m.y - a->drag_start[1];
        if (igIsMouseDown(ImGuiMouseButton_Left)) {
            hair_edit_params p;
            drag_tool_params(a, dx, dy, &p);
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
        if (igIsMouseDown(ImGuiMouseButton_Right)) camera_pan(&a->cam, a->width, a->height, m.x - last[0], m.y - last[1]);
        else panning = 0;
    }
    last[0] = m.x;
    last[1] = m.y;
}
