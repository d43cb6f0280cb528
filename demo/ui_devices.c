/*
 * The Devices panel: what is connected (3D mice and pen tablets, their
 * state, reports read and ignored, live axes and pen values), the 3D
 * mouse's mode, and the device settings (dead zones, response, sensitivity,
 * axis mapping and inversion, button actions; the pressure curve with a
 * plot, threshold, strength and radius scaling, barrel buttons, position
 * source), saved to the preferences file a second after a change.
 */
#include "devices.h"
#include "ui.h"

#include <stdio.h>


static int toggle_u8(const char *label, uint8_t *v)
{
    bool b = *v != 0;
    if (!igCheckbox(label, &b)) return 0;
    *v = b;
    return 1;
}

/* a choice among names, as a slider showing the chosen name */
static int choose(const char *label, uint8_t *v, const char *const *names, int n)
{
    int i = *v < n ? *v : 0;
    if (!igSliderInt(label, &i, 0, n - 1, names[i], 0)) return 0;
    *v = (uint8_t)i;
    return 1;
}

/* a horizontal bar of a value in [-1, 1], filled from the middle */
static void axis_bar(const char *id, float v)
{
    ImDrawList *dl = igGetWindowDrawList();
    ImVec2 p, q, m0, m1;
    igGetCursorScreenPos(&p);
    q = v2(p.x + 120, p.y + 10);
    ImDrawList_AddRect(dl, p, q, 0xFF808080u, 0, 0, 1);
    m0 = v2(p.x + 60, p.y + 1);
    m1 = v2(p.x + 60 + 59 * (v < -1 ? -1 : v > 1 ? 1 : v), p.y + 9);
    ImDrawList_AddRectFilled(dl, v < 0 ? m1 : m0, v < 0 ? v2(m0.x, m1.y) : m1, 0xFF40C0F0u, 0, 0);
    igInvisibleButton(id, v2(120, 10), 0);
}

static void pressure_plot(const pen_settings *s, float now_raw, int show_now)
{
    ImDrawList *dl = igGetWindowDrawList();
    ImVec2 p, pts[33];
    int i;
    igGetCursorScreenPos(&p);
    ImDrawList_AddRect(dl, p, v2(p.x + 100, p.y + 100), 0xFF808080u, 0, 0, 1);
    for (i = 0; i <= 32; i++) {
        float x = (float)i / 32;
        pts[i] = v2(p.x + 100 * x, p.y + 100 * (1 - pen_pressure_curve(s->curve, x)));
    }
    ImDrawList_AddPolyline(dl, pts, 33, 0xFF40C0F0u, 0, 2);
    if (show_now) ImDrawList_AddCircleFilled(dl, v2(p.x + 100 * now_raw, p.y + 100 * (1 - pen_pressure_curve(s->curve, now_raw))), 4, 0xFF4040FFu, 8);
    igInvisibleButton("pressure curve", v2(100, 100), 0);
}

static const char *state_name(int state)
{
    switch (state) {
    case DEVICE_OPEN: return "connected";
    case DEVICE_GONE: return "gone";
    case DEVICE_NO_ACCESS: return "no access";
    case DEVICE_UNUSABLE: return "cannot be read";
    default: return "";
    }
}

static void slot_lines(app *a, int i)
{
    devices *d = a->devices;
    device_slot *s = &d->slot[i];
    int k;
    igPushID_Int(i);
    igTextUnformatted(s->name, NULL);
    igText("  %s %04x:%04x%s: %s", s->kind == DEVICE_PEN ? "pen" : "3D mouse", s->vendor, s->product, s->replay ? ", replayed" : "",
           state_name(s->state));
    if (s->note[0]) igTextUnformatted(s->note, NULL);
    igText("  %u reports, %u malformed, %u ignored", s->reports, s->malformed, s->ignored);
    if (s->state == DEVICE_OPEN && s->kind == DEVICE_SPACEMOUSE) {
        for (k = 0; k < SPACEMOUSE_AXES; k++) {
            char id[16];
            snprintf(id, sizeof id, "axis%d", k);
            axis_bar(id, d->sm_axes[k]);
            igSameLine(0, -1);
            igText("%s", spacemouse_axis_names[k]);
        }
        igText("  buttons held 0x%x", s->sm.buttons);
        if (s->sm.battery >= 0) igText("  battery %d %%", s->sm.battery);
    }
    if (s->state == DEVICE_OPEN && s->kind == DEVICE_PEN) {
        igText("  x %.3f y %.3f pressure %.2f tilt %.0f %.0f deg", s->pen.x, s->pen.y, s->pen.pressure, s->pen.tilt_x * 57.29578f,
               s->pen.tilt_y * 57.29578f);
        igText("  %s%s%s%s%s", s->pen.flags & PEN_IN_RANGE ? "in range " : "", s->pen.flags & PEN_TIP ? "touching " : "",
               s->pen.flags & PEN_BARREL ? "barrel " : "", s->pen.flags & PEN_BARREL2 ? "barrel2 " : "", s->pen.flags & PEN_ERASER ? "eraser" : "");
    }
    igPopID();
}

static int spacemouse_settings_ui(app *a)
{
    device_settings *s = &a->devices->settings;
    spacemouse_settings *m = &s->spacemouse;
    int changed = 0, k;
    changed |= igSliderFloat("dead zone: move", &m->deadzone[0], 0, 0.5f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= igSliderFloat("dead zone: turn", &m->deadzone[1], 0, 0.5f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= igSliderFloat("response curve", &m->gamma, 1, 3, "|v|^%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= igSliderFloat("sensitivity: move", &m->sensitivity[0], 0.1f, 4, "%.2f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    changed |= igSliderFloat("sensitivity: turn", &m->sensitivity[1], 0.1f, 4, "%.2f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    changed |= toggle_u8("move", &m->enable[0]);
    igSameLine(0, -1);
    changed |= toggle_u8("turn", &m->enable[1]);
    igSameLine(0, -1);
    changed |= toggle_u8("dominant axis only", &m->dominant);
    for (k = 0; k < SPACEMOUSE_AXES; k++) {
        char label[48];
        igPushID_Int(100 + k);
        snprintf(label, sizeof label, "%s from", spacemouse_axis_names[k]);
        changed |= choose(label, &m->source[k], spacemouse_axis_names, SPACEMOUSE_AXES);
        igSameLine(0, -1);
        changed |= toggle_u8("invert", &m->invert[k]);
        igPopID();
    }
    for (k = 0; k < SPACEMOUSE_BUTTON_ACTIONS; k++) {
        char label[16];
        snprintf(label, sizeof label, "button %d", k + 1);
        changed |= choose(label, &s->spacemouse_buttons[k], spacemouse_action_names, SPACEMOUSE_ACTION_COUNT);
    }
    return changed;
}

static int pen_settings_ui(app *a, float raw, int show_raw)
{
    pen_settings *p = &a->devices->settings.pen;
    int changed = 0;
    pressure_plot(p, raw, show_raw);
    changed |= igSliderFloat("curve x1", &p->curve[0], 0, 1, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= igSliderFloat("curve y1", &p->curve[1], 0, 1, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= igSliderFloat("curve x2", &p->curve[2], 0, 1, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= igSliderFloat("curve y2", &p->curve[3], 0, 1, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= igSliderFloat("touch threshold", &p->threshold, 0, 0.5f, p->threshold > 0 ? "%.2f" : "the pen's own", ImGuiSliderFlags_AlwaysClamp);
    changed |= toggle_u8("pressure scales strength", &p->scale_strength);
    changed |= igSliderFloat("lightest strength", &p->strength_min, 0, 1, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= toggle_u8("pressure scales radius", &p->scale_radius);
    changed |= igSliderFloat("lightest radius", &p->radius_min, 0, 1, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    changed |= choose("barrel button", &p->barrel_action[0], pen_action_names, PEN_ACTION_COUNT);
    changed |= choose("second barrel", &p->barrel_action[1], pen_action_names, PEN_ACTION_COUNT);
    changed |= choose("position", &p->position, pen_position_names, PEN_POSITION_COUNT);
    return changed;
}

void ui_devices(app *a)
{
    devices *d = a->devices;
    static int shown_open;
    int i, listed = 0, changed = 0, mode, mode_changed, open = 0;
    float raw = 0;
    int have_pen = 0;
    if (!d) return;
    for (i = 0; i < DEVICES_MAX; i++) open += d->slot[i].state == DEVICE_OPEN;
    /* a title bar until a device is plugged in, then open */
    igSetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    if (open > shown_open || d->show_panel) igSetNextWindowCollapsed(false, ImGuiCond_Always);
    shown_open = open;
    d->show_panel = 0;
    if (layout_begin(a, PANEL_DEVICES, "Devices", 0)) {
        igTextUnformatted(d->transport_note, NULL);
        for (i = 0; i < DEVICES_MAX; i++) {
            if (d->slot[i].state == DEVICE_FREE) continue;
            slot_lines(a, i);
            listed++;
            if (d->slot[i].kind == DEVICE_PEN && d->slot[i].state == DEVICE_OPEN) {
                raw = d->slot[i].pen.pressure;
                have_pen = 1;
            }
        }
        if (!listed) igText("no 3D mouse or pen tablet (they are found when plugged in)");
        if (d->transport && igButton("Look again", v2(0, 0))) hid_transport_rescan(d->transport);
        igSeparator();
        mode = d->sm_edit_mode;
        igText("3D mouse moves:");
        igSameLine(0, -1);
        mode_changed = igRadioButton_IntPtr("the view", &mode, 0);
        igSameLine(0, -1);
        mode_changed |= igRadioButton_IntPtr("the picked point", &mode, 1);
        if (mode_changed) {
            sculpt_end_gestures(a);
            d->sm_edit_mode = mode;
        }
        igText("pen strokes %u, 3D mouse edits %u", d->pen_strokes, d->sm_gestures);
        if (igTreeNodeEx_Str("3D mouse settings", 0)) {
            changed |= spacemouse_settings_ui(a);
            igTreePop();
        }
        if (igTreeNodeEx_Str("Pen settings", 0)) {
            changed |= pen_settings_ui(a, raw, have_pen);
            igTreePop();
        }
        if (igButton("Default settings", v2(0, 0))) {
            device_settings_default(&d->settings);
            changed = 1;
        }
    }
    layout_end(a, PANEL_DEVICES);
    if (changed) devices_settings_changed(a);
}
