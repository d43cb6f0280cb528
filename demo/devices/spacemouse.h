/*
 * 3D mice of the 3Dconnexion SpaceNavigator / SpaceMouse family (vendor
 * ids 0x046d and 0x256f): the model table, the report layouts (separate
 * translation, rotation and button reports, or one six-axis report),
 * parsing a report into the held axis state, and turning that state into
 * six normalised axes in [-1, 1] with dead zones, response curve,
 * sensitivity, axis mapping, inversion and a dominant-axis filter.
 *
 * Axis values are state, not events: a 3D mouse sends a report only when
 * a value changes (and some stop sending while held still off centre), so
 * the last value of each axis holds until a report says otherwise, and the
 * caller applies it as a velocity every frame.
 *
 * Pure C99 (libm for the response curve): no hidapi, no I/O.
 */
#ifndef HAIR_DEVICES_SPACEMOUSE_H
#define HAIR_DEVICES_SPACEMOUSE_H

#include "report_descriptor.h"

#include <stddef.h>
#include <stdint.h>

#define SPACEMOUSE_AXES 6 /* tx ty tz rx ry rz */

/* How a model sends its axes. */
#define SPACEMOUSE_STYLE_ANY 0      /* unknown: decided by each report's length */
#define SPACEMOUSE_STYLE_SPLIT 1    /* report 1 = X Y Z, report 2 = Rx Ry Rz, 7 bytes each */
#define SPACEMOUSE_STYLE_COMBINED 2 /* report 1 = X Y Z Rx Ry Rz, 13 bytes */

typedef struct spacemouse_model {
    uint16_t vendor, product;
    const char *name;
    uint8_t style;   /* SPACEMOUSE_STYLE_* */
    uint8_t buttons; /* buttons the model has (report 3 bits) */
} spacemouse_model;

/* The table entry of a model, NULL when it is not in the table. */
const spacemouse_model *spacemouse_model_find(uint16_t vendor, uint16_t product);
/* The n-th table entry (for listing), NULL past the end. */
const spacemouse_model *spacemouse_model_at(size_t n);
/* 1 when an enumerated HID interface is a 3D mouse: a 3Dconnexion vendor id
 * and the Multi-axis Controller usage (01:08). The usage, not the table,
 * tells them apart: it excludes the CadMice and keyboards on the same
 * vendor ids and picks the right interface of the Universal Receiver. */
int spacemouse_matches(uint16_t vendor, uint16_t usage_page, uint16_t usage);

/* Where the axes and buttons are. */
typedef struct spacemouse_layout {
    uint8_t style;                     /* for the fixed layout */
    uint8_t from_descriptor;           /* 1: the fields below; 0: the documented fixed layout */
    uint8_t uses_report_ids;
    uint8_t button_count;
    report_field axis[SPACEMOUSE_AXES];
    report_field button;               /* button 1; button k is k-1 bits on */
    uint8_t report_ids[4];             /* reports the fields live in (0 = unused) */
    uint16_t report_bytes[4];          /* their declared lengths, the ID byte included */
    float full_scale[SPACEMOUSE_AXES]; /* raw value of full deflection */
} spacemouse_layout;

/* The documented fixed layout for a model (NULL: an unknown model, report
 * style decided by length), full scale 350. */
void spacemouse_layout_fixed(spacemouse_layout *out, const spacemouse_model *m);
/* The layout from a parsed report descriptor: X Y Z Rx Ry Rz (01:30..35)
 * and the buttons (page 09) in a Multi-axis Controller collection, full
 * scale from each axis's logical range. Returns 0, or -1 with msg when
 * the descriptor holds no six axes; out is then the fixed layout. */
int spacemouse_layout_from_descriptor(const report_descriptor *d, const spacemouse_model *m, spacemouse_layout *out,
                                      char *msg, size_t cap);

typedef struct spacemouse_state {
    int32_t raw[SPACEMOUSE_AXES]; /* the last value of each axis, device order and sign */
    uint32_t buttons;             /* bit k: button k+1 held */
    int32_t battery;              /* percent, -1 when the device has not said */
    uint32_t reports;             /* reports parsed */
    uint32_t malformed;           /* reports ignored as too short or inconsistent */
    uint32_t other;               /* reports of other IDs (LED echo, vendor), ignored */
} spacemouse_state;

void spacemouse_state_init(spacemouse_state *s);
/* Axes to centre and buttons up (the device is gone or the window lost
 * focus): the only way besides a report that the held state changes. */
void spacemouse_state_release(spacemouse_state *s);

#define SPACEMOUSE_CHANGED_AXES 1
#define SPACEMOUSE_CHANGED_BUTTONS 2
/* One report as hid_read gives it (the report ID at rep[0]). Returns the
 * SPACEMOUSE_CHANGED_* bits of what it changed (0 for a report that
 * changed nothing or is not an axis or button report), or -1 for a
 * malformed one, which is counted and changes nothing. */
int spacemouse_parse(const spacemouse_layout *l, spacemouse_state *s, const uint8_t *rep, size_t len);

typedef struct spacemouse_settings {
    float deadzone[2];    /* translation, rotation: fraction of full scale, 0..0.5 */
    float gamma;          /* response curve |v|^gamma, 1..3 (finer near the centre) */
    float sensitivity[2]; /* translation, rotation: output factor, 0.1..4 (2: full speed at half travel) */
    uint8_t source[SPACEMOUSE_AXES]; /* output axis i reads axis source[i] of the view frame */
    uint8_t invert[SPACEMOUSE_AXES];
    uint8_t enable[2];    /* translation, rotation */
    uint8_t dominant;     /* 1: only the axis deflected most, the others 0 */
} spacemouse_settings;

void spacemouse_settings_default(spacemouse_settings *s);

/* The six axes in the view frame (x right, y up, z toward the viewer;
 * rotations right-handed about them), each in [-1, 1]:
 *   v = clamp(raw / full_scale)             in the device frame
 *   view frame: tx, -tz, ty, rx, -rz, ry    (a proper rotation of the device's +z-down frame)
 *   v = settings.source mapping
 *   v = |v| < dz ? 0 : sign(v) (|v| - dz) / (1 - dz)   no jump at the dead zone's edge
 *   v = sign(v) min(1, sensitivity |v|^gamma), inverted, enabled, dominant axis. */
void spacemouse_normalize(const spacemouse_layout *l, const spacemouse_settings *s, const int32_t raw[SPACEMOUSE_AXES],
                          float out[SPACEMOUSE_AXES]);

/* Names of the view-frame axes, for settings and panels. */
extern const char *const spacemouse_axis_names[SPACEMOUSE_AXES];

#endif
