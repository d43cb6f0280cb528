/*
 * A pointer drag as an edit step of the chosen tool (paper §5.1): the
 * drag's offset from where it began, in pixels, moves the picked control
 * point in the view plane at its depth (one pixel of drag, one pixel on
 * screen), scales its cluster's cross-section, or twists it. The mouse
 * (ui_view.c) and the pen (device_sculpt.c, the offset weighted by
 * pressure) drag through here, so both edit alike.
 */
#include "app.h"

#include <math.h>

void drag_tool_params(app *a, float dx, float dy, hair_edit_params *p)
{
    hair_edit_params_init(p);
    if (a->tool == TOOL_MOVE) {
        float r[3], u[3], pt[3] = {0, 0, 0};
        hair_gc gc;
        int i;
        hair_gc_init(&gc);
        if (hair_cluster_get_gc(a->ctx, a->sel, &gc) == HAIR_OK) {
            pt[0] = gc.points[a->sel_cp][0];
            pt[1] = gc.points[a->sel_cp][1];
            pt[2] = gc.points[a->sel_cp][2];
        }
        camera_pixel_axes(&a->cam, a->view_w, a->view_h, pt, r, u);
        for (i = 0; i < 3; i++) p->translate[i] = dx * r[i] - dy * u[i];
    } else if (a->tool == TOOL_SCALE) {
        float s = expf(dx * 0.01f);
        p->scale_n = p->scale_b = p->radius_scale = s;
    } else {
        p->twist = dx * 0.01f;
    }
}
