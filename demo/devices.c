/*
 * The demo's devices (see devices.h): slots set up from each device's
 * descriptor or model table, reports fed through the pure report layer
 * (demo/devices/) into held 3D-mouse state and pen strokes, a device lost
 * ending what it held, and the script's `device` command, which replays a
 * recorded stream (hid-recorder's format) on the recording's own clock,
 * one frame every 1/60 s, so a replay does the same thing on every run.
 */
#define _POSIX_C_SOURCE 200809L
#include "devices.h"
#include "devices/hid_recording.h"
#include "imgui_c.h"

#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define REPLAY_FRAME_S (1.0 / 60.0)
#define REPLAY_DRAW_EVERY 6 /* frames of a replay drawn: 10 a second of the recording (drawing is the slow part headless) */
#define PEN_NEAR_S 0.3      /* a pen report this recent holds the pointer */
#define SETTINGS_SAVE_S 1.0 /* changed settings are saved this long after the last change */

int devices_start(app *a, int use_hidapi)
{
    devices *d = calloc(1, sizeof *d);
    if (!d) return -1;
    device_settings_default(&d->settings);
    d->pen_slot = -1;
    if (use_hidapi) d->transport = hid_transport_start(d->transport_note, sizeof d->transport_note);
    else snprintf(d->transport_note, sizeof d->transport_note, "%s", hid_transport_built() ? "devices are not read in headless runs" : "built without hidapi (HIDAPI=0)");
    a->devices = d;
    return 0;
}

void devices_stop(app *a)
{
    devices *d = a->devices;
    int i;
    if (!d) return;
    sculpt_end_gestures(a);
    if (d->settings_changed && d->prefs_path[0]) prefs_save(a);
    for (i = 0; i < DEVICES_MAX; i++)
        if (d->slot[i].handle) hid_transport_close(a, i);
    hid_transport_stop(d->transport);
    free(d->prefs_other);
    free(d);
    a->devices = NULL;
}

int devices_own_pointer(const app *a)
{
    const devices *d = a->devices;
    if (!d) return 0;
    return d->pen_gesture != GESTURE_NONE || d->sm_gesture != GESTURE_NONE || (d->pen_seen > 0 && d->now - d->pen_seen < PEN_NEAR_S);
}

/* 1 while a pen stroke or a 3D mouse's motion is under way: the view
 * draws its level of detail meanwhile (view_lod.c). */
int devices_active(const app *a)
{
    const devices *d = a->devices;
    int k;
    if (!d) return 0;
    if (d->pen_gesture != GESTURE_NONE || d->sm_gesture != GESTURE_NONE) return 1;
    for (k = 0; k < SPACEMOUSE_AXES; k++)
        if (d->sm_axes[k] != 0) return 1;
    return 0;
}

void devices_settings_changed(app *a)
{
    a->devices->settings_changed = 1;
    a->devices->settings_changed_at = a->devices->now;
}

static void read_cursor(devices *d)
{
    ImVec2 m;
    igGetMousePos(&m);
    d->cursor_moved = d->cursor_valid && (m.x != d->cursor[0] || m.y != d->cursor[1]);
    d->cursor_valid = m.x > -FLT_MAX / 2 && m.y > -FLT_MAX / 2;
    d->cursor[0] = m.x;
    d->cursor[1] = m.y;
    d->cursor_over_panel = igIsWindowHovered(ImGuiHoveredFlags_AnyWindow);
}

void devices_frame(app *a, double now, double dt, int window_focused)
{
    devices *d = a->devices;
    int i;
    if (!d) return;
    d->now = now;
    read_cursor(d);
    if (!window_focused) /* axes are held state: zero them when the keys and mouse go elsewhere */
        for (i = 0; i < DEVICES_MAX; i++)
            if (d->slot[i].kind == DEVICE_SPACEMOUSE) spacemouse_state_release(&d->slot[i].sm);
    if (d->transport) hid_transport_poll(a, d->transport, now);
    sculpt_step(a, dt);
    if (d->settings_changed && d->prefs_path[0] && now - d->settings_changed_at > SETTINGS_SAVE_S) prefs_save(a);
}

static int free_slot(devices *d, int kind, uint16_t vendor, uint16_t product)
{
    int i, gone = -1;
    for (i = 0; i < DEVICES_MAX; i++) /* a device back from being unplugged keeps its slot */
        if (d->slot[i].state == DEVICE_GONE && d->slot[i].kind == kind && d->slot[i].vendor == vendor && d->slot[i].product == product) return i;
    for (i = 0; i < DEVICES_MAX; i++) {
        if (d->slot[i].state == DEVICE_FREE) return i;
        if (d->slot[i].state == DEVICE_GONE && gone < 0) gone = i;
    }
    return gone;
}

static void setup_spacemouse(device_slot *s, const report_descriptor *desc, const char *desc_error)
{
    const spacemouse_model *m = spacemouse_model_find(s->vendor, s->product);
    char msg[160];
    if (!s->name[0]) snprintf(s->name, sizeof s->name, "%s", m ? m->name : "3D mouse");
    spacemouse_state_init(&s->sm);
    if (desc && spacemouse_layout_from_descriptor(desc, m, &s->sm_layout, msg, sizeof msg) == 0) return;
    spacemouse_layout_fixed(&s->sm_layout, m);
    if (desc) snprintf(s->note, sizeof s->note, "%.150s; read with the documented layout", msg);
    else if (desc_error) snprintf(s->note, sizeof s->note, "%.150s; read with the documented layout", desc_error);
}

static void setup_pen(device_slot *s, const report_descriptor *desc, const char *desc_error)
{
    const pen_wacom_model *w = pen_wacom_model_find(s->vendor, s->product);
    char msg[160];
    memset(&s->pen, 0, sizeof s->pen);
    pen_tracker_init(&s->tracker);
    if (w) {
        pen_layout_wacom(w, &s->pen_layout);
        if (!s->name[0]) snprintf(s->name, sizeof s->name, "%s", w->name);
        return;
    }
    if (!s->name[0]) snprintf(s->name, sizeof s->name, "pen tablet");
    if (desc && pen_layout_from_descriptor(desc, &s->pen_layout, msg, sizeof msg) == 0) return;
    s->state = DEVICE_UNUSABLE;
    snprintf(s->note, sizeof s->note, "%s", desc ? msg : desc_error ? desc_error : "no report descriptor to read its reports by");
}

int devices_add(app *a, int kind, const char *name, uint16_t vendor, uint16_t product, const uint8_t *descriptor,
                size_t descriptor_len, const char *path)
{
    devices *d = a->devices;
    report_descriptor *desc = NULL;
    char desc_error[192] = "";
    device_slot *s;
    int i = free_slot(d, kind, vendor, product);
    if (i < 0) return -1;
    s = &d->slot[i];
    memset(s, 0, sizeof *s);
    s->kind = kind;
    s->state = DEVICE_OPEN;
    s->vendor = vendor;
    s->product = product;
    snprintf(s->name, sizeof s->name, "%s", name ? name : "");
    snprintf(s->path, sizeof s->path, "%s", path ? path : "");
    if (descriptor && descriptor_len) {
        desc = malloc(sizeof *desc);
        if (!desc) snprintf(desc_error, sizeof desc_error, "out of memory for the report descriptor");
        else if (report_descriptor_parse(descriptor, descriptor_len, desc, desc_error, sizeof desc_error)) {
            free(desc);
            desc = NULL;
        }
    }
    if (kind == DEVICE_SPACEMOUSE) setup_spacemouse(s, desc, desc_error[0] ? desc_error : NULL);
    else setup_pen(s, desc, desc_error[0] ? desc_error : NULL);
    free(desc);
    app_status(a, "%s %04x:%04x %s%s%s", s->name, vendor, product, s->state == DEVICE_OPEN ? "connected" : "cannot be used",
               s->note[0] ? ": " : "", s->note);
    return i;
}

static void feed_spacemouse(app *a, device_slot *s, const uint8_t *rep, size_t len)
{
    uint32_t before = s->sm.buttons, other = s->sm.other, changed;
    int r = spacemouse_parse(&s->sm_layout, &s->sm, rep, len), b;
    if (r < 0) s->malformed++;
    else if (s->sm.other != other) s->ignored++;
    changed = before ^ s->sm.buttons;
    for (b = 0; b < 32 && changed; b++)
        if (changed >> b & 1u) sculpt_spacemouse_button(a, b, (s->sm.buttons >> b) & 1u);
}

static void feed_pen(app *a, int slot, device_slot *s, const uint8_t *rep, size_t len, double t)
{
    pen_event ev[2];
    int r = pen_parse(&s->pen_layout, rep, len, &s->pen), n, i;
    if (r < 0) s->malformed++;
    if (r == 0) s->ignored++;
    if (r != 1) return;
    if (s->pen.flags & PEN_IN_RANGE) a->devices->pen_seen = t;
    n = pen_tracker_feed(&s->tracker, &a->devices->settings.pen, s->pen_layout.caps, &s->pen, ev);
    for (i = 0; i < n; i++) sculpt_pen_event(a, slot, &ev[i]);
}

void devices_feed(app *a, int slot, const uint8_t *report, size_t len, double t)
{
    device_slot *s = &a->devices->slot[slot];
    if (s->state != DEVICE_OPEN) return;
    s->reports++;
    s->last_report = t;
    if (s->kind == DEVICE_SPACEMOUSE) feed_spacemouse(a, s, report, len);
    else feed_pen(a, slot, s, report, len, t);
}

void devices_lost(app *a, int slot, const char *why)
{
    devices *d = a->devices;
    device_slot *s = &d->slot[slot];
    pen_event ev[2];
    int n, i;
    if (s->state != DEVICE_OPEN) return;
    if (s->kind == DEVICE_PEN) {
        n = pen_tracker_lost(&s->tracker, ev);
        for (i = 0; i < n; i++) sculpt_pen_event(a, slot, &ev[i]);
        d->pen_seen = 0;
    } else {
        uint32_t held = s->sm.buttons;
        spacemouse_state_release(&s->sm);
        for (i = 0; i < 32; i++)
            if (held >> i & 1u) sculpt_spacemouse_button(a, i, 0);
        sculpt_step(a, 0); /* centred: an open motion ends */
    }
    if (s->handle) hid_transport_close(a, slot);
    s->state = DEVICE_GONE;
    snprintf(s->note, sizeof s->note, "%s", why);
    app_status(a, "%s: %s", s->name, why);
}

/* ---- the script's `device` command ---------------------------------------- */

static char *read_text(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    long n;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 && (buf = malloc((size_t)n + 1)) != NULL) {
        if (fread(buf, 1, (size_t)n, f) != (size_t)n) {
            free(buf);
            buf = NULL;
        } else {
            *len = (size_t)n;
        }
    }
    fclose(f);
    return buf;
}

static void replay_frame(app *a, double t, void (*frame)(app *, int))
{
    static unsigned n;
    a->devices->now = t;
    sculpt_step(a, REPLAY_FRAME_S);
    if (frame && n++ % REPLAY_DRAW_EVERY == 0) frame(a, 1);
}

/* The recorded stream in path as a device of this kind: its descriptor
 * and ids from its R: and I: lines, its reports on their own clock. */
static int replay(app *a, int kind, const char *path, void (*frame)(app *, int))
{
    devices *d = a->devices;
    static recording_reader r; /* 4 KB of buffers */
    static uint8_t descriptor[RECORDING_MAX_BYTES];
    recording_line l;
    size_t len = 0, desc_len = 0;
    char *text = read_text(path, &len), name[RECORDING_MAX_TEXT] = "";
    uint16_t vendor = 0, product = 0;
    uint32_t device = 0, skipped = 0;
    double next = 0;
    int slot = -1, rc;
    device_slot *s;
    if (!text) {
        app_status(a, "device: cannot read %s", path);
        return -1;
    }
    recording_reader_init(&r, text, len);
    while ((rc = recording_next(&r, &l)) > 0) {
        if (l.kind == 'D') {
            device = l.device;
            continue;
        }
        if (device != 0) { /* a recording of several devices: the first is replayed */
            skipped += l.kind == 'E';
            continue;
        }
        if (l.kind != 'E' && slot >= 0) {
            rc = -1;
            snprintf(r.msg, sizeof r.msg, "line %lu: the device is described after its reports", (unsigned long)l.line);
            break;
        }
        if (l.kind == 'N') snprintf(name, sizeof name, "%s", l.text);
        if (l.kind == 'I') { vendor = l.vendor; product = l.product; }
        if (l.kind == 'R') { memcpy(descriptor, l.bytes, l.len); desc_len = l.len; }
        if (l.kind != 'E') continue;
        if (slot < 0) {
            if ((slot = devices_add(a, kind, name, vendor, product, desc_len ? descriptor : NULL, desc_len, path)) < 0) {
                free(text);
                app_status(a, "device: no free device slot");
                return -1;
            }
            d->slot[slot].replay = 1;
            next = l.time + REPLAY_FRAME_S;
        }
        while (l.time >= next) {
            replay_frame(a, next, frame);
            next += REPLAY_FRAME_S;
        }
        devices_feed(a, slot, l.bytes, l.len, l.time);
    }
    free(text);
    if (rc < 0) {
        if (slot >= 0) devices_lost(a, slot, "its recording is damaged");
        app_status(a, "device %s: %s", path, r.msg);
        return -1;
    }
    if (slot < 0) {
        app_status(a, "device %s: the recording holds no reports", path);
        return -1;
    }
    replay_frame(a, next, frame);
    s = &d->slot[slot];
    if (s->state != DEVICE_OPEN) {
        app_status(a, "device %s: %s", path, s->note);
        return -1;
    }
    devices_lost(a, slot, "its recording ended");
    replay_frame(a, next + REPLAY_FRAME_S, frame);
    app_status(a, "device %s: %s, %u reports (%u malformed, %u ignored%s), %u pen strokes and %u 3D-mouse motions so far", path, s->name,
               s->reports, s->malformed, s->ignored, skipped ? ", other devices' skipped" : "", d->pen_strokes, d->sm_gestures);
    return 0;
}

static int last_replay(const devices *d)
{
    int i, best = -1;
    for (i = 0; i < DEVICES_MAX; i++)
        if (d->slot[i].replay && d->slot[i].state != DEVICE_FREE && (best < 0 || d->slot[i].last_report >= d->slot[best].last_report)) best = i;
    return best;
}

static int script_expect(app *a, const char *what, const char *value)
{
    devices *d = a->devices;
    int i = last_replay(d);
    char *end;
    unsigned long want = strtoul(value, &end, 10), got;
    if (!*value || *end) {
        app_status(a, "device expect %s: '%s' is not a count", what, value);
        return -1;
    }
    if (!strcmp(what, "strokes")) got = d->pen_strokes;
    else if (!strcmp(what, "motions")) got = d->sm_gestures;
    else if (!strcmp(what, "malformed") || !strcmp(what, "ignored") || !strcmp(what, "reports")) {
        if (i < 0) {
            app_status(a, "device expect %s: nothing was replayed", what);
            return -1;
        }
        got = what[0] == 'm' ? d->slot[i].malformed : what[0] == 'i' ? d->slot[i].ignored : d->slot[i].reports;
    } else {
        app_status(a, "device expect strokes|motions|malformed|ignored|reports N");
        return -1;
    }
    if (got != want) {
        app_status(a, "device expect %s %lu: got %lu", what, want, got);
        return -1;
    }
    return 0;
}

/*   device pen|spacemouse FILE        replay a recorded stream (hid-recorder's format)
 *   device set KEY = VALUE...         a device setting, as in the preferences file
 *   device mode camera|edit           what the 3D mouse moves
 *   device prefs save|load DIR        the preferences file in DIR
 *   device panel                      open the Devices panel (for screenshot-ui)
 *   device expect strokes|motions|malformed|ignored|reports N   */
int devices_script(app *a, const char *line, void (*frame)(app *, int))
{
    devices *d = a->devices;
    char buf[1024], *w[4], *rest = NULL, *p;
    int n = 0;
    snprintf(buf, sizeof buf, "%s", line);
    p = buf;
    while (n < 4) { /* "device", then up to 3 words; the rest of the line kept whole */
        while (*p == ' ' || *p == '\t') p++;
        if (!*p || *p == '\r' || *p == '\n') break;
        w[n++] = p;
        while (*p && *p != ' ' && *p != '\t' && *p != '\r' && *p != '\n') p++;
        if (*p) *p++ = 0;
        if (n == 2 && !strcmp(w[1], "set")) { rest = p; break; }
    }
    if (!d) { app_status(a, "device: devices are not started"); return -1; }
    if (n >= 3 && (!strcmp(w[1], "pen") || !strcmp(w[1], "spacemouse")))
        return replay(a, w[1][0] == 'p' ? DEVICE_PEN : DEVICE_SPACEMOUSE, w[2], frame);
    if (n == 2 && rest) {
        char msg[160];
        size_t len = strcspn(rest, "\r\n");
        int r = device_settings_parse_line(&d->settings, rest, len, msg, sizeof msg);
        if (r <= 0) {
            app_status(a, "device set: %s", r < 0 ? msg : "not a device setting");
            return -1;
        }
        devices_settings_changed(a);
        return 0;
    }
    if (n >= 3 && !strcmp(w[1], "mode") && (!strcmp(w[2], "camera") || !strcmp(w[2], "edit"))) {
        sculpt_end_gestures(a);
        d->sm_edit_mode = w[2][0] == 'e';
        return 0;
    }
    if (n >= 4 && !strcmp(w[1], "prefs") && (!strcmp(w[2], "save") || !strcmp(w[2], "load"))) {
        snprintf(d->prefs_path, sizeof d->prefs_path, "%s/preferences", w[3]);
        return w[2][0] == 's' ? prefs_save(a) : prefs_load(a);
    }
    if (n >= 4 && !strcmp(w[1], "expect")) return script_expect(a, w[2], w[3]);
    if (n == 2 && !strcmp(w[1], "panel")) {
        d->show_panel = 1;
        return 0;
    }
    app_status(a, "script: device pen|spacemouse FILE | set KEY = VALUE | mode camera|edit | prefs save|load DIR | panel | expect WHAT N");
    return -1;
}
