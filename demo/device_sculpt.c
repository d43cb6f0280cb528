/*
 * What the devices do in the demo (paper §5.1 editing, through the same
 * edit path as the mouse):
 *
 * Pen, brush mode (the Brush panel): touching down begins a brush stroke
 * (brush_tool.c) and every report of the pen on the tablet is a sample,
 * its pressure scaling the brush's strength and, with the device setting,
 * its radius; lifting ends the stroke, one undo step.
 *
 * Pen, otherwise. Touching down where a control point is picks it and begins an edit
 * with the chosen tool (drag_tool.c), as a mouse click does; the stroke's
 * drag is the pen's motion weighted by its pressure (strength), and the
 * edit's falloff follows the stroke's peak pressure (radius: the edit is
 * begun again, still one undo step, when the peak grows by a quarter
 * control point); lifting ends it as one undo step. Touching empty space
 * orbits. A barrel button held orbits or pans; pressed, it can undo. The
 * pen's window position is the system cursor while the desktop moves it
 * with the pen, else the tablet's area stretched over the window.
 *
 * 3D mouse. In camera mode the cap turns (tilt, spin), pans and zooms the
 * view as if holding the model; in edit mode (a button or the panel) a
 * motion moves the picked control point with the cap (translation in the
 * view's frame), swings it about its cluster's root (tilt) and twists the
 * cluster (spin), from its leaving the centre to its return: one undo step.
 */
#include "devices.h"

#include <math.h>
#include <string.h>

#define MOVE_CM_S 20.0f     /* 3D mouse, edit mode, at full deflection */
#define TWIST_RAD_S 3.0f
#define SWING_RAD_S 1.5f
#define ORBIT_RAD_S 1.5f    /* camera mode */
#define PAN_PX_S 500.0f
#define ZOOM_STEPS_S 8.0f
#define ORBIT_PX_RAD 100.0f /* camera_orbit turns 0.01 rad a pixel */
#define FALLOFF_STEP 0.25f  /* the pen's radius changes in steps of this many control points */

/* ---- pen ------------------------------------------------------------------ */

static void pen_window_position(app *a, const pen_event *e, float out[2])
{
    devices *d = a->devices;
    int pos = d->settings.pen.position, cursor;
    if (d->cursor_moved && (e->flags & PEN_IN_RANGE)) d->cursor_follows_pen = 1;
    cursor = d->cursor_valid && (pos == PEN_POSITION_CURSOR || (pos == PEN_POSITION_AUTO && d->cursor_follows_pen));
    if (cursor) {
        out[0] = d->cursor[0];
        out[1] = d->cursor[1];
    } else {
        out[0] = e->x * (float)a->width;
        out[1] = e->y * (float)a->height;
    }
}

static int begin_edit_with_falloff(app *a, float falloff)
{
    float keep = a->falloff;
    int r;
    a->falloff = falloff;
    r = app_edit_begin(a);
    a->falloff = keep;
    return r;
}

static float pen_falloff(app *a, float peak)
{
    float f = a->falloff * pen_radius(&a->devices->settings.pen, peak);
    return floorf(f / FALLOFF_STEP + 0.5f) * FALLOFF_STEP;
}

/* Brush mode: the pen's pressure scales the strength (pen_strength) and
 * the radius (pen_radius) of each sample; the radius setting is the
 * panel's, put back after the sample. */
static void pen_brush_sample(app *a, const pen_event *e)
{
    devices *d = a->devices;
    const float keep = a->brush.radius_px;
    a->brush.radius_px = keep * pen_radius(&d->settings.pen, e->pressure);
    if (a->brush.radius_px < 1) a->brush.radius_px = 1;
    app_brush_sample(a, d->pen_pos[0], d->pen_pos[1], pen_strength(&d->settings.pen, e->pressure));
    a->brush.radius_px = keep;
}

static void pen_down(app *a, int slot, const pen_event *e)
{
    devices *d = a->devices;
    int held = (d->pen_buttons & PEN_BARREL) ? d->settings.pen.barrel_action[0] : (d->pen_buttons & PEN_BARREL2) ? d->settings.pen.barrel_action[1] : 0;
    d->pen_slot = slot;
    d->pen_drag[0] = d->pen_drag[1] = 0;
    d->pen_gesture = GESTURE_NONE;
    if (held == PEN_ACTION_ORBIT || held == PEN_ACTION_PAN) {
        d->pen_gesture = held == PEN_ACTION_ORBIT ? GESTURE_ORBIT : GESTURE_PAN;
        return;
    }
    if (d->cursor_follows_pen && d->cursor_over_panel) return; /* the desktop's click goes to the panel */
    if (a->brush.on) {
        if (app_brush_begin(a, BRUSH_BY_PEN) == 0) {
            d->pen_gesture = GESTURE_BRUSH;
            pen_brush_sample(a, e);
        }
        return;
    }
    if (hair_edit_is_open(a->ctx)) {
        app_status(a, "pen: another edit is open");
        return;
    }
    if (app_pick(a, d->pen_pos[0], d->pen_pos[1]) == 0) {
        d->pen_falloff = pen_falloff(a, e->peak);
        if (begin_edit_with_falloff(a, d->pen_falloff) == 0) d->pen_gesture = GESTURE_EDIT;
    } else {
        d->pen_gesture = GESTURE_ORBIT; /* empty space, as with the mouse */
    }
}

static void pen_edit_step(app *a, const pen_event *e, const float delta[2])
{
    devices *d = a->devices;
    hair_edit_params p;
    float strength = pen_strength(&d->settings.pen, e->pressure), falloff = pen_falloff(a, e->peak);
    d->pen_drag[0] += delta[0] * strength;
    d->pen_drag[1] += delta[1] * strength;
    if (!a->whole && falloff > d->pen_falloff) { /* pressed harder: a wider region follows */
        hair_edit_cancel(a->ctx);
        if (begin_edit_with_falloff(a, falloff)) {
            d->pen_gesture = GESTURE_NONE;
            return;
        }
        d->pen_falloff = falloff;
    }
    drag_tool_params(a, d->pen_drag[0], d->pen_drag[1], &p);
    app_edit_step(a, &p);
}

static void pen_up(app *a)
{
    devices *d = a->devices;
    if (d->pen_gesture == GESTURE_BRUSH && app_brush_end(a) == 0) d->pen_strokes++;
    if (d->pen_gesture == GESTURE_EDIT) {
        if (d->pen_drag[0] == 0 && d->pen_drag[1] == 0) {
            hair_edit_cancel(a->ctx); /* a tap selects: no undo step */
        } else if (app_edit_end(a) == 0) {
            d->pen_strokes++;
            app_status(a, "pen: edited cluster %u (falloff %.2f, peak pressure %.2f): one undo step", a->sel.id, d->pen_falloff, d->pen_peak);
        }
    }
    d->pen_gesture = GESTURE_NONE;
    d->pen_slot = -1;
}

static void pen_buttons(app *a, const pen_event *e)
{
    devices *d = a->devices;
    int k;
    for (k = 0; k < 2; k++) {
        uint32_t bit = k ? PEN_BARREL2 : PEN_BARREL;
        if ((e->pressed & bit) && d->settings.pen.barrel_action[k] == PEN_ACTION_UNDO && d->pen_gesture == GESTURE_NONE) app_undo(a);
    }
    d->pen_buttons = (d->pen_buttons | e->pressed) & ~e->released;
}

void sculpt_pen_event(app *a, int slot, const pen_event *e)
{
    devices *d = a->devices;
    float delta[2];
    int held;
    pen_buttons(a, e);
    pen_window_position(a, e, d->pen_pos);
    delta[0] = d->pen_pos[0] - d->pen_last[0];
    delta[1] = d->pen_pos[1] - d->pen_last[1];
    d->pen_pressure = e->pressure;
    d->pen_peak = e->peak;
    switch (e->phase) {
    case PEN_PHASE_HOVER: /* a barrel button held turns or pans the view without touching */
        held = (d->pen_buttons & PEN_BARREL) ? d->settings.pen.barrel_action[0] : (d->pen_buttons & PEN_BARREL2) ? d->settings.pen.barrel_action[1] : 0;
        if (held == PEN_ACTION_ORBIT) camera_orbit(&a->cam, delta[0], delta[1]);
        if (held == PEN_ACTION_PAN) camera_pan(&a->cam, a->view_w, a->view_h, delta[0], delta[1]);
        break;
    case PEN_PHASE_DOWN: pen_down(a, slot, e); break;
    case PEN_PHASE_MOVE:
        if (d->pen_slot != slot) break;
        if (d->pen_gesture == GESTURE_EDIT) pen_edit_step(a, e, delta);
        if (d->pen_gesture == GESTURE_BRUSH) pen_brush_sample(a, e);
        if (d->pen_gesture == GESTURE_ORBIT) camera_orbit(&a->cam, delta[0], delta[1]);
        if (d->pen_gesture == GESTURE_PAN) camera_pan(&a->cam, a->view_w, a->view_h, delta[0], delta[1]);
        break;
    case PEN_PHASE_UP:
        if (d->pen_slot == slot) pen_up(a);
        break;
    case PEN_PHASE_LEAVE:
        d->cursor_follows_pen = 0; /* decided again on the next approach */
        d->pen_seen = 0;
        break;
    default: break;
    }
    d->pen_last[0] = d->pen_pos[0];
    d->pen_last[1] = d->pen_pos[1];
}

/* ---- 3D mouse --------------------------------------------------------------- */

static void rotation(const float axis[3], float angle, float m[9])
{
    float c = cosf(angle), s = sinf(angle), t = 1 - c, x = axis[0], y = axis[1], z = axis[2];
    m[0] = t * x * x + c;     m[1] = t * x * y - s * z; m[2] = t * x * z + s * y;
    m[3] = t * x * y + s * z; m[4] = t * y * y + c;     m[5] = t * y * z - s * x;
    m[6] = t * x * z - s * y; m[7] = t * y * z + s * x; m[8] = t * z * z + c;
}

static void multiply(const float a[9], const float b[9], float out[9])
{
    float r[9];
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    memcpy(out, r, sizeof r);
}

static void unit(float v[3])
{
    float n = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (n > 0) { v[0] /= n; v[1] /= n; v[2] /= n; }
}

static int sm_begin(app *a)
{
    devices *d = a->devices;
    hair_gc gc;
    int i;
    if (!a->sel.id || hair_edit_is_open(a->ctx) || a->dragging) return -1;
    hair_gc_init(&gc);
    if (hair_cluster_get_gc(a->ctx, a->sel, &gc) != HAIR_OK || app_edit_begin(a) != 0) return -1;
    for (i = 0; i < 3; i++) {
        d->sm_point[i] = gc.points[a->sel_cp][i];
        d->sm_root[i] = gc.points[0][i];
    }
    camera_pixel_axes(&a->cam, a->view_w, a->view_h, d->sm_point, d->sm_right, d->sm_up);
    unit(d->sm_right);
    unit(d->sm_up);
    d->sm_back[0] = d->sm_right[1] * d->sm_up[2] - d->sm_right[2] * d->sm_up[1];
    d->sm_back[1] = d->sm_right[2] * d->sm_up[0] - d->sm_right[0] * d->sm_up[2];
    d->sm_back[2] = d->sm_right[0] * d->sm_up[1] - d->sm_right[1] * d->sm_up[0];
    memset(d->sm_translate, 0, sizeof d->sm_translate);
    memset(d->sm_swing, 0, sizeof d->sm_swing);
    d->sm_swing[0] = d->sm_swing[4] = d->sm_swing[8] = 1;
    d->sm_twist = 0;
    d->sm_gesture = GESTURE_EDIT;
    return 0;
}

static void sm_edit_step(app *a, const float *v, float dt)
{
    devices *d = a->devices;
    hair_edit_params p;
    float r[9], arm[3], turned[3];
    int i;
    for (i = 0; i < 3; i++) d->sm_translate[i] += (v[0] * d->sm_right[i] + v[1] * d->sm_up[i] + v[2] * d->sm_back[i]) * MOVE_CM_S * dt;
    d->sm_twist += v[4] * TWIST_RAD_S * dt;
    rotation(d->sm_right, v[3] * SWING_RAD_S * dt, r);
    multiply(r, d->sm_swing, d->sm_swing);
    rotation(d->sm_back, v[5] * SWING_RAD_S * dt, r);
    multiply(r, d->sm_swing, d->sm_swing);
    for (i = 0; i < 3; i++) arm[i] = d->sm_point[i] - d->sm_root[i];
    for (i = 0; i < 3; i++) turned[i] = d->sm_swing[3 * i] * arm[0] + d->sm_swing[3 * i + 1] * arm[1] + d->sm_swing[3 * i + 2] * arm[2];
    hair_edit_params_init(&p);
    for (i = 0; i < 3; i++) p.translate[i] = turned[i] - arm[i] + d->sm_translate[i];
    p.twist = d->sm_twist;
    app_edit_step(a, &p);
}

static void sm_end(app *a)
{
    devices *d = a->devices;
    if (d->sm_gesture != GESTURE_EDIT) return;
    d->sm_gesture = GESTURE_NONE;
    if (app_edit_end(a) == 0) {
        d->sm_gestures++;
        app_status(a, "3D mouse: edited cluster %u (twist %.2f rad): one undo step", a->sel.id, d->sm_twist);
    }
}

/* camera mode: the model follows the cap */
static void sm_camera_step(app *a, const float *v, float dt)
{
    camera_orbit(&a->cam, v[4] * ORBIT_RAD_S * dt * ORBIT_PX_RAD, v[3] * ORBIT_RAD_S * dt * ORBIT_PX_RAD);
    camera_pan(&a->cam, a->view_w, a->view_h, v[0] * PAN_PX_S * dt, -v[1] * PAN_PX_S * dt);
    camera_zoom(&a->cam, v[2] * ZOOM_STEPS_S * dt);
}

void sculpt_step(app *a, double dt)
{
    devices *d = a->devices;
    float v[SPACEMOUSE_AXES] = {0}, one[SPACEMOUSE_AXES];
    int i, k, any = 0, editing = d->sm_edit_mode || d->sm_hold;
    for (i = 0; i < DEVICES_MAX; i++) {
        device_slot *s = &d->slot[i];
        if (s->kind != DEVICE_SPACEMOUSE || s->state != DEVICE_OPEN) continue;
        spacemouse_normalize(&s->sm_layout, &d->settings.spacemouse, s->sm.raw, one);
        for (k = 0; k < SPACEMOUSE_AXES; k++) {
            v[k] += one[k];
            if (v[k] > 1) v[k] = 1;
            if (v[k] < -1) v[k] = -1;
        }
    }
    memcpy(d->sm_axes, v, sizeof v);
    for (k = 0; k < SPACEMOUSE_AXES; k++) any |= v[k] != 0;
    if (d->sm_gesture == GESTURE_EDIT && (!any || !editing)) sm_end(a); /* back at the centre */
    if (!any || dt <= 0) return;
    if (editing && (d->sm_gesture == GESTURE_EDIT || sm_begin(a) == 0)) sm_edit_step(a, v, (float)dt);
    else sm_camera_step(a, v, (float)dt); /* camera mode, or nothing picked to edit */
}

void sculpt_spacemouse_button(app *a, int button, int pressed)
{
    devices *d = a->devices;
    int action = button < SPACEMOUSE_BUTTON_ACTIONS ? d->settings.spacemouse_buttons[button] : SPACEMOUSE_ACTION_NONE;
    if (action == SPACEMOUSE_ACTION_HOLD_EDIT) {
        d->sm_hold = pressed;
        if (!pressed) sm_end(a);
        return;
    }
    if (!pressed) return;
    switch (action) {
    case SPACEMOUSE_ACTION_TOGGLE_EDIT:
        sm_end(a);
        d->sm_edit_mode = !d->sm_edit_mode;
        app_status(a, "3D mouse: %s", d->sm_edit_mode ? "edit mode (moves the picked control point)" : "camera mode");
        break;
    case SPACEMOUSE_ACTION_UNDO: sm_end(a); app_undo(a); break;
    case SPACEMOUSE_ACTION_REDO: sm_end(a); app_redo(a); break;
    case SPACEMOUSE_ACTION_RESET_VIEW: camera_init(&a->cam); break;
    default: break;
    }
}

void sculpt_end_gestures(app *a)
{
    devices *d = a->devices;
    if (!d) return;
    if (d->pen_gesture != GESTURE_NONE) pen_up(a);
    sm_end(a);
}
