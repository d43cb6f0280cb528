/*
 * The demo's 3D mice and pen tablets: the connected devices (slots), fed
 * with reports from hidapi (hid_transport.c) or from a recorded stream
 * (the script's `device` command), parsed by the pure report layer in
 * demo/devices/, and mapped to sculpting by device_sculpt.c. With no
 * device, or a demo built with HIDAPI=0, all of this costs one directory
 * listing every 1.5 s (none at all without hidapi).
 */
#ifndef HAIR_DEMO_DEVICES_H
#define HAIR_DEMO_DEVICES_H

#include "app.h"
#include "devices/device_settings.h"
#include "devices/pen.h"
#include "devices/pen_stroke.h"
#include "devices/spacemouse.h"

#include <stddef.h>
#include <stdint.h>

#define DEVICES_MAX 8

#define DEVICE_NONE 0
#define DEVICE_SPACEMOUSE 1
#define DEVICE_PEN 2

/* device_slot.state */
#define DEVICE_FREE 0
#define DEVICE_OPEN 1      /* reports are read */
#define DEVICE_GONE 2      /* unplugged, or a replay that ended; found again when it returns */
#define DEVICE_NO_ACCESS 3 /* found, cannot be opened (permissions: see demo/README.md) */
#define DEVICE_UNUSABLE 4  /* opened, but its reports cannot be read (the note says why) */

typedef struct device_slot {
    int kind, state;
    int replay;                    /* fed by the script, not by hidapi */
    char name[128], path[256], note[192];
    uint16_t vendor, product;
    void *handle;                  /* hid_transport.c's, NULL for a replay */
    spacemouse_layout sm_layout;
    spacemouse_state sm;
    pen_layout pen_layout;
    pen_sample pen;
    pen_tracker tracker;
    uint32_t reports, malformed, ignored;
    double last_report;            /* seconds */
} device_slot;

/* An open gesture of a device: a stroke of the pen, a motion of the 3D mouse. */
#define GESTURE_NONE 0
#define GESTURE_EDIT 1   /* an edit of the picked control point: one undo step */
#define GESTURE_ORBIT 2
#define GESTURE_PAN 3
#define GESTURE_BRUSH 4  /* a brush stroke (brush mode): one undo step */

typedef struct devices {
    device_slot slot[DEVICES_MAX];
    device_settings settings;
    int settings_changed;          /* since the last save of the preferences */
    double settings_changed_at;
    char prefs_path[APP_PATH_MAX]; /* "" in headless runs: nothing saved */
    char *prefs_other;             /* lines of the preferences file that are not device settings, kept as they were */
    struct hid_transport *transport; /* NULL: no hidapi (HIDAPI=0, headless, or it failed to start) */
    char transport_note[160];

    /* the pointer: the window position the pen reaches through the system
     * cursor, filled each interactive frame (device_sculpt.c decides which
     * to use) */
    float cursor[2];
    int cursor_valid, cursor_over_panel, cursor_moved;
    int cursor_follows_pen;        /* auto position: the desktop maps the tablet to the cursor */

    /* pen */
    int pen_gesture;               /* GESTURE_* */
    int pen_slot;                  /* the slot of the open stroke, -1 none */
    float pen_pos[2], pen_last[2]; /* window pixels */
    float pen_drag[2];             /* the stroke's pressure-weighted drag, pixels */
    float pen_falloff;             /* the falloff its edit began with */
    float pen_pressure, pen_peak;
    uint32_t pen_buttons;          /* barrel buttons held */
    double pen_seen;               /* last report of a pen in range, seconds */
    uint32_t pen_strokes;          /* ended, for the panel and the script */

    /* 3D mouse */
    int sm_edit_mode;              /* 1: motion edits the picked control point, 0: the camera */
    int sm_hold;                   /* a hold-to-edit button is down */
    int sm_gesture;                /* GESTURE_NONE or GESTURE_EDIT */
    float sm_axes[SPACEMOUSE_AXES];/* normalised, of the last step */
    float sm_translate[3], sm_twist, sm_swing[9]; /* the gesture so far */
    float sm_point[3], sm_root[3]; /* the picked point and its root at the gesture's start */
    float sm_right[3], sm_up[3], sm_back[3]; /* the view's axes at the gesture's start */
    uint32_t sm_gestures;          /* ended */
    int show_panel;                /* open the Devices panel at the next frame (a device came, or the script asked) */
    double now;
} devices;

/* devices.c */
int devices_start(app *a, int use_hidapi);       /* 0, or -1 out of memory */
void devices_stop(app *a);
/* Once per interactive frame, before the 3D view's mouse handling: reads
 * what the devices sent, applies it (dt: seconds since the last frame),
 * and saves changed settings after a second. */
void devices_frame(app *a, double now, double dt, int window_focused);
/* 1 while a pen is near the tablet or a device holds an edit: the mouse
 * in the 3D view then starts nothing, so nothing happens twice. */
int devices_own_pointer(const app *a);
/* 1 while a pen stroke or a 3D mouse's motion is under way. */
int devices_active(const app *a);
/* A device found: its slot, set up from its descriptor (NULL: the fixed
 * layouts of the model tables); -1 when no slot is free. */
int devices_add(app *a, int kind, const char *name, uint16_t vendor, uint16_t product, const uint8_t *descriptor,
                size_t descriptor_len, const char *path);
void devices_feed(app *a, int slot, const uint8_t *report, size_t len, double t);
/* The device is gone (unplugged, read error, replay ended): an open
 * stroke or motion ends as one undo step, held buttons are released. */
void devices_lost(app *a, int slot, const char *why);
/* A setting changed from the panel or the script. */
void devices_settings_changed(app *a);
/* The script's `device ...` command, its whole line. */
int devices_script(app *a, const char *line, void (*frame)(app *, int));

/* device_sculpt.c: what the devices do to the model and the camera */
void sculpt_pen_event(app *a, int slot, const pen_event *e);
void sculpt_spacemouse_button(app *a, int button, int pressed);
void sculpt_step(app *a, double dt);
void sculpt_end_gestures(app *a);

/* hid_transport.c: hidapi, when the demo is built with it */
struct hid_transport *hid_transport_start(char *note, size_t cap);
void hid_transport_stop(struct hid_transport *t);
/* Reads every open device's pending reports (never blocks) and, every
 * 1.5 s, looks for devices plugged in or back (a directory listing; the
 * full enumeration only when the hidraw nodes changed). */
void hid_transport_poll(app *a, struct hid_transport *t, double now);
void hid_transport_close(app *a, int slot);
void hid_transport_rescan(struct hid_transport *t);
int hid_transport_built(void); /* 0 in a HIDAPI=0 build */

/* prefs.c: the preferences file beside the autosave state */
void prefs_path_beside(app *a, const char *recovery_path);
int prefs_load(app *a);
int prefs_save(app *a);

/* ui_devices.c */
void ui_devices(app *a);

#endif
