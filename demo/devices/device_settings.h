/*
 * The device settings a user keeps between sessions (3D-mouse dead zones,
 * response, sensitivity, axis mapping and inversion, button actions; the
 * pen's pressure curve, threshold, strength and radius scaling, barrel
 * buttons, position source) as `key = value` lines of the demo's
 * preferences file:
 *
 *   spacemouse.deadzone = 0.06 0.06              translation, rotation: share of full scale, 0..0.5
 *   spacemouse.gamma = 1.5                       response curve exponent, 1..3
 *   spacemouse.sensitivity = 1 1                 translation, rotation, 0.1..4
 *   spacemouse.axes = tx ty tz rx ry rz          output axis i reads the named view-frame axis
 *   spacemouse.invert = 0 0 0 0 0 0
 *   spacemouse.enable = 1 1                      translation, rotation
 *   spacemouse.dominant = 0
 *   spacemouse.buttons = toggle-edit reset-view none none
 *                        buttons 1..4: none toggle-edit hold-edit undo redo reset-view
 *   pen.curve = 0 0 1 1                          the pressure Bezier's x1 y1 x2 y2, 0..1
 *   pen.threshold = 0                            device pressure a touch needs, 0..0.5
 *   pen.scale = 1 1                              pressure scales strength, radius
 *   pen.minimum = 0.1 0.25                       strength, radius at the lightest touch, 0..1
 *   pen.barrel = orbit undo                      barrel buttons 1, 2: none orbit pan undo
 *   pen.position = auto                          auto cursor tablet
 *
 * A value out of range or misspelt is an error naming the key and the
 * value; the setting keeps its value. Pure C99 (strtod), no I/O.
 */
#ifndef HAIR_DEVICES_DEVICE_SETTINGS_H
#define HAIR_DEVICES_DEVICE_SETTINGS_H

#include "pen_stroke.h"
#include "spacemouse.h"

#include <stddef.h>

/* What a 3D-mouse button does in the demo. */
#define SPACEMOUSE_ACTION_NONE 0
#define SPACEMOUSE_ACTION_TOGGLE_EDIT 1 /* camera mode <-> edit mode */
#define SPACEMOUSE_ACTION_HOLD_EDIT 2   /* edit mode while held */
#define SPACEMOUSE_ACTION_UNDO 3
#define SPACEMOUSE_ACTION_REDO 4
#define SPACEMOUSE_ACTION_RESET_VIEW 5
#define SPACEMOUSE_ACTION_COUNT 6
#define SPACEMOUSE_BUTTON_ACTIONS 4     /* buttons 1..4 can be given actions */

typedef struct device_settings {
    spacemouse_settings spacemouse;
    uint8_t spacemouse_buttons[SPACEMOUSE_BUTTON_ACTIONS]; /* SPACEMOUSE_ACTION_* */
    pen_settings pen;
} device_settings;

void device_settings_default(device_settings *s);

/* One line of the preferences file (len bytes, no newline needed).
 * Returns 1 when it set a device setting, 0 when the line is not one
 * (another key, a blank or '#' line), -1 with msg when it is one but
 * wrong. */
int device_settings_parse_line(device_settings *s, const char *line, size_t len, char *msg, size_t cap);
/* Every setting as lines, in a fixed order: the bytes written (without
 * the NUL), or the bytes needed when cap is too small. */
size_t device_settings_format(const device_settings *s, char *buf, size_t cap);

/* Names used in the file and the panels. */
extern const char *const spacemouse_action_names[SPACEMOUSE_ACTION_COUNT];
extern const char *const pen_action_names[PEN_ACTION_COUNT];
extern const char *const pen_position_names[PEN_POSITION_COUNT];
extern const char *const spacemouse_axis_keys[SPACEMOUSE_AXES]; /* "tx" ... "rz" */

#endif
