/*
 * Mouse in the 3D view (paper §5.3, §5.1): a click picks the control point
 * under the cursor (hair_select_ray, depth filter applied); dragging it
 * moves, scales or twists its cluster with the chosen tool as one edit
 * (one undo step); dragging empty space orbits, the right button pans.
 */
#include "app.h"
#include "imgui_c.h"

#include <math.h>

static int orbiting, panning;
static float last[2];


void ui_viewport_input(app *a)
{
    ImVec2 m;
    igGetMousePos(&m);
    if (igIsMouseClicked(ImGuiMouseButton_Left, false) && !igIsWindowHovered(ImGuiHoveredFlags_AnyWindow)) {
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
    if (igIsMouseClicked(ImGuiMouseButton_Right, false) && !igIsWindowHovered(ImGuiHoveredFlags_AnyWindow)) {
        panning = 1;
        last[0] = m.x;
        last[1] = m.y;
    }
    if (a->dragging) {
        float dx = m.x - a->drag_start[0], dy = m.y - a->drag_start[1];
        if (igIsMouseDown(ImGuiMouseButton_Left)) {
            hair_edit_params p;
            hair_gc gc;
            hair_edit_params_init(&p);
            if (a->tool == TOOL_MOVE) {
                float r[3], u[3], pt[3] = {0, 0, 0};
                int i;
                hair_gc_init(&gc);
                if (hair_cluster_get_gc(a->ctx, a->sel, &gc) == HAIR_OK) {
                    pt[0] = gc.points[a->sel_cp][0];
                    pt[1] = gc.points[a->sel_cp][1];
                    pt[2] = gc.points[a->sel_cp][2];
                }
                camera_pixel_axes(&a->cam, a->width, a->height, pt, r, u);
                for (i = 0; i < 3; i++) p.translate[i] = dx * r[i] - dy * u[i];
            } else if (a->tool == TOOL_SCALE) {
                float s = expf(dx * 0.01f);
                p.scale_n = p.scale_b = p.radius_scale = s;
            } else {
                p.twist = dx * 0.01f;
            }
            if (dx != 0 || dy != 0) app_edit_step(a, &p);
        } else {
            if (dx == 0 && dy == 0) hair_edit_cancel(a->ctx); /* a click selects, no undo step */
            else app_edit_end(a);
            a->dragging = 0;
        }
    }
    if (orbiting) {
        if (igIsMouseDown(ImGuiMouseButton_Left)) camera_orbit(&a->cam, m.x - last[0], m.y - last[1]);
        else orbiting = 0;
    }
    if (panning) {
        if (igIsMouseDown(ImGuiMouseButton_Right)) camera_pan(&a->cam, a->width, a->height, m.x - last[0], m.y - last[1]);
        else panning = 0;
    }
    last[0] = m.x;
    last[1] = m.y;
}
