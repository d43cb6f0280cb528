/*
 * From pen samples to strokes: the pressure curve, and the edges a tool
 * (a drag edit now, a brush later) acts on -- the pen coming into range,
 * touching down, moving, lifting, leaving -- with the curved pressure, the
 * stroke's peak pressure and the buttons pressed or released. A device
 * lost mid-stroke ends the stroke (UP, then LEAVE) like a lift.
 *
 * Pure C99: no hidapi, no GL, no I/O.
 */
#ifndef HAIR_DEVICES_PEN_STROKE_H
#define HAIR_DEVICES_PEN_STROKE_H

#include "pen.h"

#include <stdint.h>

/* What a barrel button does in the demo. */
#define PEN_ACTION_NONE 0
#define PEN_ACTION_ORBIT 1 /* held: pen motion orbits the camera */
#define PEN_ACTION_PAN 2   /* held: pen motion pans */
#define PEN_ACTION_UNDO 3  /* pressed: undo */
#define PEN_ACTION_COUNT 4

/* Where the pen's window position comes from. */
#define PEN_POSITION_AUTO 0   /* the system cursor while it follows the pen, else the tablet */
#define PEN_POSITION_CURSOR 1 /* the system cursor (the desktop maps the tablet) */
#define PEN_POSITION_TABLET 2 /* the tablet's area stretched over the window */
#define PEN_POSITION_COUNT 3

typedef struct pen_settings {
    float curve[4];       /* x1 y1 x2 y2: the cubic Bezier (0,0) (x1,y1) (x2,y2) (1,1) from device
                             pressure to tool pressure, as Wacom's PressureCurve; default 0 0 1 1 (linear) */
    float threshold;      /* device pressure a touch must reach, 0..0.5 (0: the device's own tip switch) */
    float strength_min;   /* tool strength at the lightest touch, 0..1 (1 at full pressure) */
    float radius_min;     /* tool radius at the lightest touch, 0..1 of the tool's own radius */
    uint8_t scale_strength, scale_radius; /* pressure scales them (else full) */
    uint8_t barrel_action[2]; /* PEN_ACTION_* of the barrel buttons */
    uint8_t position;     /* PEN_POSITION_* */
} pen_settings;

void pen_settings_default(pen_settings *s);

/* The Bezier curve at device pressure p in [0, 1]: solves x(t) = p (x is
 * monotonic for control points in [0, 1]), returns y(t) in [0, 1]. */
float pen_pressure_curve(const float curve[4], float p);
/* min + (1 - min) * pressure when enabled, else 1. */
float pen_strength(const pen_settings *s, float pressure);
float pen_radius(const pen_settings *s, float pressure);

#define PEN_PHASE_HOVER 0 /* in range, not touching */
#define PEN_PHASE_DOWN 1  /* touched: a stroke begins */
#define PEN_PHASE_MOVE 2  /* touching */
#define PEN_PHASE_UP 3    /* lifted (or the device was lost): the stroke ends */
#define PEN_PHASE_LEAVE 4 /* out of range */

typedef struct pen_event {
    int32_t phase;        /* PEN_PHASE_* */
    float x, y;           /* [0, 1] of the tablet area, y down */
    float pressure;       /* after the curve and threshold, [0, 1]; 0 unless touching */
    float peak;           /* the highest pressure of this stroke so far */
    float tilt_x, tilt_y; /* radians */
    uint32_t flags;       /* PEN_* of the sample (PEN_TIP: touching after the threshold) */
    uint32_t pressed;     /* PEN_BARREL / PEN_BARREL2 that went down with this sample */
    uint32_t released;    /* ... and up */
} pen_event;

typedef struct pen_tracker {
    int in_range, down;
    uint32_t buttons;
    float peak;
    pen_sample last;
} pen_tracker;

void pen_tracker_init(pen_tracker *t);
/* One sample: writes up to 2 events (UP then LEAVE when a sample ends both
 * at once) and returns how many. A tracker out of range given a sample
 * out of range writes none. caps: the layout's PEN_CAN_* (a pen without
 * pressure touches at full pressure). */
int pen_tracker_feed(pen_tracker *t, const pen_settings *s, uint32_t caps, const pen_sample *in, pen_event out[2]);
/* The device is gone: UP if touching, LEAVE if in range, buttons released. */
int pen_tracker_lost(pen_tracker *t, pen_event out[2]);

#endif
