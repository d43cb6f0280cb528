/*
 * One frame of the demo: the window's events, the layout of the panels
 * around the 3D view, the strand update, the 3D view (the level of
 * detail's work for this frame, render_gl.c), the panels, the swap. mode
 * FRAME_UI is the whole window; FRAME_VIEW the 3D view alone over the
 * whole window, left in the back buffer (headless screenshots, the
 * paper's bench). An interactive demo whose view is still and converged
 * waits for the next event instead of drawing the same frame again.
 */
#include "app.h"
#include "devices.h"
#include "imgui_c.h"
#include "ui.h"

#include <epoxy/gl.h>
#include <stdio.h>

#define STATUS_BAR_H 24.0f
#define IDLE_WAIT_S 0.25
#define IDLE_AFTER_FRAMES 3 /* ImGui settles hover and popups in a frame or two after an event */

static int quit_requested;

int frame_quit_requested(void)
{
    return quit_requested;
}

static void view_rect(app *a, int mode)
{
    if (mode == FRAME_UI) {
        /* the menu bar's height: ImGui knows its font only after a first frame */
        float menu_h = igGetFontSize() > 0 ? igGetFrameHeight() : 19.0f;
        const float *v;
        layout_show_foot(&a->layout, 0, a->devices != NULL); /* ui_devices draws nothing without them */
        layout_show_foot(&a->layout, 1, 1);
        ui_brush_fold(a);
        layout_compute(&a->layout, a->win_w, a->win_h, menu_h, STATUS_BAR_H);
        v = a->layout.view;
        a->view_x = (int)(v[0] * a->fb_scale + 0.5f);
        a->view_y = (int)(v[1] * a->fb_scale + 0.5f);
        a->view_w = (int)(v[2] * a->fb_scale + 0.5f);
        a->view_h = (int)(v[3] * a->fb_scale + 0.5f);
    } else {
        a->view_x = a->view_y = 0;
        a->view_w = a->width;
        a->view_h = a->height;
    }
    if (a->view_w < 1) a->view_w = 1;
    if (a->view_h < 1) a->view_h = 1;
}

void run_frame(app *a, int mode)
{
    static unsigned last_serial, quiet;
    static double last_ui_frame;
    double t0, t1;
    double wait = 0;
    if (mode == FRAME_UI && !a->headless && a->stats.converged && !a->interacting && !a->pending_shot[0] && !a->pending_ui_shot[0] &&
        quiet >= IDLE_AFTER_FRAMES)
        wait = IDLE_WAIT_S;
    window_poll(wait);
    t0 = app_now();
    quiet = input_queue_serial() == last_serial ? quiet + 1 : 0;
    last_serial = input_queue_serial();
    window_sizes(a);
    if (a->width < 1 || a->height < 1) return;
    view_rect(a, mode);
    collision_poll(a);
    app_fit_frame(a); /* an import as editable hair: this frame's slice */
    render_prepare(a);
    render_draw(a);
    if (a->pending_shot[0]) { /* the back buffer holds the 3D view alone */
        render_screenshot(a, a->pending_shot);
        a->pending_shot[0] = 0;
    }
    t1 = app_now();
    if (mode == FRAME_UI) {
        window_begin_ui(a, ui_keys);
        a->interacting = 0; /* the panels say whether the artist is at it */
        /* the pen and the 3D mouse, before the mouse: a pen's clicks are its own */
        devices_frame(a, t0, last_ui_frame > 0 ? t0 - last_ui_frame : 0, window_focused());
        last_ui_frame = t0;
        if (devices_active(a)) a->interacting = 1;
        ui_viewport_input(a);
        ui_tree(a);
        ui_tools(a);
        ui_render(a);
        ui_scalp(a);
        ui_brush(a);
        ui_devices(a);
        if (ui_files(a, window_take_close_request())) quit_requested = 1; /* last: its modals stay on top */
        if (igIsAnyItemActive()) a->interacting = 1;
        a->stats.ui_build = (app_now() - t1) * 1e3;
        window_end_ui();
        if (a->pending_ui_shot[0]) {
            render_screenshot(a, a->pending_ui_shot);
            a->pending_ui_shot[0] = 0;
        }
        ui_probe_frame_end(a);
        window_swap();
        a->stats.ui = (app_now() - t1) * 1e3;
        files_autosave(a, app_now());
        if (!a->headless) view_prefs_frame(a, app_now());
    }
    a->stats.frame = (app_now() - t0) * 1e3;
    if (a->stats.frame > 0) a->stats.fps = a->stats.fps > 0 ? 0.8 * a->stats.fps + 0.2 * 1000.0 / a->stats.frame : 1000.0 / a->stats.frame;
    render_frame_done(a, a->stats.frame);
}
