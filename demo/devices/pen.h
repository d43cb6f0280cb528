/*
 * Pen tablets: the layout of a pen's reports, found in its report
 * descriptor (the HID Digitizers page: tip switch, in range, barrel
 * buttons, invert and eraser, X, Y, tip pressure, X and Y tilt) or, for the
 * Wacom models that speak a fixed protocol, taken from a table; parsing one
 * report into a pen_sample; the feature report that switches a device from
 * its boot (mouse-like) mode to its full reports.
 *
 * Pure C99: no hidapi, no I/O. Reports are untrusted: a short one is
 * rejected, never read past its end.
 */
#ifndef HAIR_DEVICES_PEN_H
#define HAIR_DEVICES_PEN_H

#include "report_descriptor.h"

#include <stddef.h>
#include <stdint.h>

/* pen_sample.flags */
#define PEN_IN_RANGE 0x01u /* hovering or touching */
#define PEN_TIP 0x02u      /* touching, with the tip or the eraser end */
#define PEN_BARREL 0x04u   /* the barrel button */
#define PEN_BARREL2 0x08u  /* the second barrel button */
#define PEN_ERASER 0x10u   /* the eraser end is the one near the tablet */

typedef struct pen_sample {
    float x, y;           /* [0, 1] of the tablet's active area, y down */
    float pressure;       /* [0, 1] as the device reports it (the curve is applied later) */
    float tilt_x, tilt_y; /* radians, 0 upright; positive toward +x (+y) */
    uint32_t flags;       /* PEN_* */
} pen_sample;

/* pen_layout.caps: what the device can tell */
#define PEN_CAN_PRESSURE 0x01u
#define PEN_CAN_TILT 0x02u
#define PEN_CAN_TIP_SWITCH 0x04u
#define PEN_CAN_IN_RANGE 0x08u
#define PEN_CAN_BARREL 0x10u
#define PEN_CAN_ERASER 0x20u

#define PEN_PROTOCOL_DESCRIPTOR 0 /* the fields below, from the report descriptor */
#define PEN_PROTOCOL_WACOM_BPT 1  /* Wacom's Bamboo / One by Wacom pen report 2 */

#define PEN_MODE_REPORT_MAX 64

typedef struct pen_layout {
    uint8_t protocol;      /* PEN_PROTOCOL_* */
    uint8_t uses_report_ids;
    uint8_t report_id;     /* of the pen report */
    uint16_t report_bytes; /* its declared length, the ID byte included */
    uint32_t caps;         /* PEN_CAN_* */
    report_field x, y, pressure, tip, in_range, barrel, barrel2, eraser, invert, tilt_x, tilt_y;
    /* The feature report that puts the device in its full mode (Wacom
     * report 2 = 2, or a Digitizers Device Mode field = 2); mode_bytes 0
     * when there is none. */
    report_field mode;
    int32_t mode_value;
    uint16_t mode_bytes;
} pen_layout;

typedef struct pen_wacom_model {
    uint16_t product;
    const char *name;
    uint16_t max_x, max_y, max_pressure;
} pen_wacom_model;

#define PEN_VENDOR_WACOM 0x056a

/* The Wacom models with the fixed pen protocol, NULL for others (which
 * are parsed from their descriptors). */
const pen_wacom_model *pen_wacom_model_find(uint16_t vendor, uint16_t product);
/* 1 when an enumerated HID interface is a pen: Digitizers page (or
 * Wacom's 0xFF0D) with the Digitizer or Pen usage. */
int pen_matches(uint16_t usage_page, uint16_t usage);
/* Wacom's vendor usages 0xFF0Dxxyy as the standard usages they stand
 * for (the Linux wacom driver's equivalent usage); others unchanged. */
uint32_t pen_equivalent_usage(uint32_t usage);

/* The pen report of a descriptor: among the reports with X and Y in a
 * Digitizer or Pen application collection (touch fingers left out), the
 * one that says most (pressure, tip switch, in range). Returns 0, or -1
 * with msg when there is none. */
int pen_layout_from_descriptor(const report_descriptor *d, pen_layout *out, char *msg, size_t cap);
void pen_layout_wacom(const pen_wacom_model *m, pen_layout *out);

/* One report (the ID at rep[0] when the layout uses IDs) into *s, which
 * holds the previous sample: fields a report leaves invalid (a Wacom
 * position out of proximity) keep their last value. Returns 1 for a pen
 * sample, 0 for a report of another ID (ignored), -1 for a malformed one
 * (too short, or an ID it cannot be), which changes nothing. */
int pen_parse(const pen_layout *l, const uint8_t *rep, size_t len, pen_sample *s);

/* The mode-switch feature report into buf (buf[0] = its ID): its length,
 * 0 when the layout has none or cap is too small. */
size_t pen_mode_report(const pen_layout *l, uint8_t *buf, size_t cap);
/* 1 when a feature report read back says the device is in its full mode. */
int pen_mode_confirmed(const pen_layout *l, const uint8_t *buf, size_t len);

#endif
