/*
 * Pen tablet reports (see pen.h). Generic digitizers are read from their
 * report descriptors (HID Usage Tables, Digitizers page 0x0D; Microsoft's
 * "Pen sample report descriptors"); Wacom's vendor page 0xFF0D is mapped
 * to the standard usages as the Linux wacom driver does; the Bamboo and
 * One by Wacom pens, whose report 2 is not described by their descriptor,
 * follow the driver's wacom_bpt_pen() and its table of maxima.
 */
#include "pen.h"
#include "hid_usages.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI_F 3.14159265358979f
#define WACOM_BPT_REPORT 2
#define WACOM_BPT_RANGE 0x80u /* in range: the fields below may follow */
#define WACOM_BPT_PROX 0x40u  /* X and Y valid */
#define WACOM_BPT_READY 0x20u /* pressure and buttons valid */
#define WACOM_BPT_ERASER 0x08u
#define WACOM_BPT_BUTTON2 0x04u
#define WACOM_BPT_BUTTON1 0x02u
#define WACOM_BPT_TIP 0x01u

static const pen_wacom_model wacom_models[] = {
    {0x00D4, "Wacom Bamboo Pen (CTL-460)", 14720, 9200, 1023},
    {0x037A, "One by Wacom S (CTL-472)", 15200, 9500, 2047},
    {0x037B, "One by Wacom M (CTL-672)", 21600, 13500, 2047},
};

const pen_wacom_model *pen_wacom_model_find(uint16_t vendor, uint16_t product)
{
    size_t i;
    if (vendor != PEN_VENDOR_WACOM) return NULL;
    for (i = 0; i < sizeof wacom_models / sizeof wacom_models[0]; i++)
        if (wacom_models[i].product == product) return &wacom_models[i];
    return NULL;
}

int pen_matches(uint16_t usage_page, uint16_t usage)
{
    return (usage_page == HID_PAGE_DIGITIZER || usage_page == HID_PAGE_WACOM_DIGITIZER) && (usage == 0x01 || usage == 0x02);
}

uint32_t pen_equivalent_usage(uint32_t usage)
{
    uint32_t sub = (usage >> 8) & 0xFFu, id = usage & 0xFFu;
    if (HID_USAGE_PAGE_OF(usage) != HID_PAGE_WACOM_DIGITIZER) return usage;
    /* vendor-only: serial number high bits, tool type; and the subpages of
     * pad, buttons and digitizer information */
    if (usage == 0xFF0D005Cu || usage == 0xFF0D0077u) return usage;
    if (sub == 0x04 || sub == 0x09 || sub == 0x0D || sub == 0x10) return usage;
    return (uint32_t)HID_USAGE(sub ? sub : HID_PAGE_DIGITIZER, id);
}

static int is_pen_application(uint32_t app)
{
    app = pen_equivalent_usage(app);
    return app == HID_DG_DIGITIZER || app == HID_DG_PEN;
}

static int in_finger(const report_descriptor *d, int c)
{
    return report_collection_within(d, c, HID_DG_FINGER) || report_collection_within(d, c, HID_USAGE(0xFF0D, 0x22));
}

static report_field *slot_for(pen_layout *l, uint32_t usage)
{
    switch (usage) {
    case HID_GD_X: return &l->x;
    case HID_GD_Y: return &l->y;
    case HID_DG_TIP_PRESSURE: return &l->pressure;
    case HID_DG_TIP_SWITCH: return &l->tip;
    case HID_DG_IN_RANGE: return &l->in_range;
    case HID_DG_BARREL_SWITCH: return &l->barrel;
    case HID_DG_SECONDARY_BARREL_SWITCH: return &l->barrel2;
    case HID_DG_ERASER: return &l->eraser;
    case HID_DG_INVERT: return &l->invert;
    case HID_DG_X_TILT: return &l->tilt_x;
    case HID_DG_Y_TILT: return &l->tilt_y;
    default: return NULL;
    }
}

/* Fields of report `id` in pen collections into l; returns how much they
 * say (X and Y are required; pressure counts most). */
static int gather(const report_descriptor *d, int id, pen_layout *l)
{
    uint32_t i, e;
    int score;
    memset(l, 0, sizeof *l);
    for (i = 0; i < d->item_count; i++) {
        const report_item *it = &d->items[i];
        if (it->kind != REPORT_INPUT || it->report_id != id || !(it->flags & REPORT_FLAG_VARIABLE)) continue;
        if (!is_pen_application(report_collection_application(d, it->collection)) || in_finger(d, it->collection)) continue;
        for (e = 0; e < it->count; e++) {
            report_field *f = slot_for(l, pen_equivalent_usage(report_item_usage(it, e)));
            if (f && !f->present) report_field_from_item(it, e, f);
        }
    }
    if (!l->x.present || !l->y.present || l->x.logical_max <= l->x.logical_min || l->y.logical_max <= l->y.logical_min) return 0;
    score = 1 + (l->pressure.present ? 8 : 0) + (l->tip.present ? 4 : 0) + (l->in_range.present ? 2 : 0);
    return score;
}

static void find_mode_feature(const report_descriptor *d, pen_layout *l)
{
    uint32_t i, e;
    for (i = 0; i < d->item_count; i++) {
        const report_item *it = &d->items[i];
        if (it->kind != REPORT_FEATURE) continue;
        for (e = 0; e < it->count; e++) {
            size_t n;
            if (pen_equivalent_usage(report_item_usage(it, e)) != HID_DG_DEVICE_MODE) continue;
            n = report_length(d, REPORT_FEATURE, it->report_id);
            if (n > PEN_MODE_REPORT_MAX || report_field_from_item(it, e, &l->mode)) continue;
            l->mode_value = 2; /* "multiple input" (pen with its full reports) */
            l->mode_bytes = (uint16_t)(d->uses_report_ids ? n : n + 1); /* hidapi wants a leading 0 without IDs */
            return;
        }
    }
}

int pen_layout_from_descriptor(const report_descriptor *d, pen_layout *out, char *msg, size_t cap)
{
    int id, best = -1, best_score = 0;
    for (id = 0; id < 256; id++) {
        int sc;
        if (!d->report_bits[REPORT_INPUT][id]) continue;
        sc = gather(d, id, out);
        if (sc > best_score) {
            best_score = sc;
            best = id;
        }
    }
    if (best < 0) {
        memset(out, 0, sizeof *out);
        if (msg && cap) snprintf(msg, cap, "the report descriptor has no pen report (X and Y in a Digitizer or Pen collection)");
        return -1;
    }
    gather(d, best, out);
    out->protocol = PEN_PROTOCOL_DESCRIPTOR;
    out->uses_report_ids = (uint8_t)d->uses_report_ids;
    out->report_id = (uint8_t)best;
    out->report_bytes = (uint16_t)report_length(d, REPORT_INPUT, (uint8_t)best);
    if (out->pressure.present && out->pressure.logical_max > out->pressure.logical_min) out->caps |= PEN_CAN_PRESSURE;
    else out->pressure.present = 0;
    if (out->tilt_x.present || out->tilt_y.present) out->caps |= PEN_CAN_TILT;
    if (out->tip.present) out->caps |= PEN_CAN_TIP_SWITCH;
    if (out->in_range.present) out->caps |= PEN_CAN_IN_RANGE;
    if (out->barrel.present || out->barrel2.present) out->caps |= PEN_CAN_BARREL;
    if (out->eraser.present || out->invert.present) out->caps |= PEN_CAN_ERASER;
    find_mode_feature(d, out);
    return 0;
}

static void fixed_field(report_field *f, uint32_t bit_offset, uint8_t bits, int32_t max)
{
    memset(f, 0, sizeof *f);
    f->present = 1;
    f->report_id = WACOM_BPT_REPORT;
    f->bit_offset = bit_offset;
    f->bit_size = bits;
    f->logical_max = f->physical_max = max;
}

void pen_layout_wacom(const pen_wacom_model *m, pen_layout *out)
{
    memset(out, 0, sizeof *out);
    out->protocol = PEN_PROTOCOL_WACOM_BPT;
    out->uses_report_ids = 1;
    out->report_id = WACOM_BPT_REPORT;
    out->report_bytes = 9;
    out->caps = PEN_CAN_PRESSURE | PEN_CAN_TIP_SWITCH | PEN_CAN_IN_RANGE | PEN_CAN_BARREL | PEN_CAN_ERASER;
    fixed_field(&out->x, 8, 16, m->max_x);
    fixed_field(&out->y, 24, 16, m->max_y);
    fixed_field(&out->pressure, 40, 16, m->max_pressure);
    /* the driver's wacom_set_device_mode: feature report 2, byte 1 = 2 */
    fixed_field(&out->mode, 0, 8, 255);
    out->mode_value = 2;
    out->mode_bytes = 2;
}

static int flag_of(const report_field *f, int with_id, const uint8_t *rep, size_t len)
{
    int32_t v;
    return f->present && report_field_read(f, with_id, rep, len, &v) == 0 && v != 0;
}

/* A tilt field in radians: logical to physical, times 10^exponent, in the
 * descriptor's unit (SI rotation: radians; English rotation: degrees). A
 * tilt without a unit is taken as degrees, as the cheap tablets that omit
 * it mean; the result is clamped to +-90 degrees. */
static float tilt_radians(const report_field *f, int32_t v)
{
    double span = (double)f->logical_max - f->logical_min, phys, t;
    unsigned system = f->unit & 0xFu;
    int e;
    if (span <= 0) return 0;
    phys = f->physical_min + ((double)v - f->logical_min) * ((double)f->physical_max - f->physical_min) / span;
    for (e = f->unit_exponent; e > 0; e--) phys *= 10;
    for (e = f->unit_exponent; e < 0; e++) phys /= 10;
    t = system == 2 ? phys : phys * (PI_F / 180.0);
    if (t > PI_F / 2) t = PI_F / 2;
    if (t < -PI_F / 2) t = -PI_F / 2;
    return (float)t;
}

static int parse_descriptor_report(const pen_layout *l, const uint8_t *rep, size_t len, pen_sample *s)
{
    pen_sample o = *s;
    int w = l->uses_report_ids;
    int32_t v;
    if (l->uses_report_ids && rep[0] != l->report_id) return 0;
    if (len < l->report_bytes) return -1;
    o.flags = 0;
    if (report_field_read(&l->x, w, rep, len, &v)) return -1;
    o.x = report_field_unit_interval(&l->x, v);
    if (report_field_read(&l->y, w, rep, len, &v)) return -1;
    o.y = report_field_unit_interval(&l->y, v);
    o.pressure = 0;
    if ((l->caps & PEN_CAN_PRESSURE) && report_field_read(&l->pressure, w, rep, len, &v) == 0)
        o.pressure = report_field_unit_interval(&l->pressure, v);
    o.tilt_x = o.tilt_y = 0;
    if (l->tilt_x.present && report_field_read(&l->tilt_x, w, rep, len, &v) == 0) o.tilt_x = tilt_radians(&l->tilt_x, v);
    if (l->tilt_y.present && report_field_read(&l->tilt_y, w, rep, len, &v) == 0) o.tilt_y = tilt_radians(&l->tilt_y, v);
    if (!l->in_range.present || flag_of(&l->in_range, w, rep, len)) o.flags |= PEN_IN_RANGE;
    if (l->tip.present ? flag_of(&l->tip, w, rep, len) : o.pressure > 0) o.flags |= PEN_TIP;
    if (flag_of(&l->eraser, w, rep, len)) o.flags |= PEN_TIP | PEN_ERASER; /* the eraser end touching */
    if (flag_of(&l->invert, w, rep, len)) o.flags |= PEN_ERASER;           /* the eraser end hovering */
    if (flag_of(&l->barrel, w, rep, len)) o.flags |= PEN_BARREL;
    if (flag_of(&l->barrel2, w, rep, len)) o.flags |= PEN_BARREL2;
    if (o.flags & PEN_TIP) o.flags |= PEN_IN_RANGE;
    *s = o;
    return 1;
}

/* Wacom's wacom_bpt_pen(): position valid in proximity, pressure and
 * buttons when ready, nothing out of range. */
static int parse_wacom_bpt(const pen_layout *l, const uint8_t *rep, size_t len, pen_sample *s)
{
    pen_sample o = *s;
    uint8_t f;
    int32_t v;
    if (rep[0] != WACOM_BPT_REPORT) return 0;
    if (len < l->report_bytes) return -1;
    f = rep[1];
    o.flags = 0;
    o.pressure = 0;
    o.tilt_x = o.tilt_y = 0;
    if (f & WACOM_BPT_RANGE) {
        o.flags |= PEN_IN_RANGE;
        if (f & WACOM_BPT_PROX) {
            report_field_read(&l->x, 1, rep, len, &v);
            o.x = report_field_unit_interval(&l->x, v);
            report_field_read(&l->y, 1, rep, len, &v);
            o.y = report_field_unit_interval(&l->y, v);
            if (f & WACOM_BPT_ERASER) o.flags |= PEN_ERASER;
        }
        if (f & WACOM_BPT_READY) {
            report_field_read(&l->pressure, 1, rep, len, &v);
            o.pressure = report_field_unit_interval(&l->pressure, v);
            if (f & WACOM_BPT_TIP) o.flags |= PEN_TIP;
            if (f & WACOM_BPT_BUTTON1) o.flags |= PEN_BARREL;
            if (f & WACOM_BPT_BUTTON2) o.flags |= PEN_BARREL2;
        }
    }
    *s = o;
    return 1;
}

int pen_parse(const pen_layout *l, const uint8_t *rep, size_t len, pen_sample *s)
{
    if (!rep || len < 1) return -1;
    if (l->protocol == PEN_PROTOCOL_WACOM_BPT) return parse_wacom_bpt(l, rep, len, s);
    return parse_descriptor_report(l, rep, len, s);
}

size_t pen_mode_report(const pen_layout *l, uint8_t *buf, size_t cap)
{
    if (!l->mode_bytes || l->mode_bytes > cap) return 0;
    memset(buf, 0, l->mode_bytes);
    if (l->uses_report_ids) {
        if (report_field_write(&l->mode, 1, buf, l->mode_bytes, l->mode_value)) return 0;
    } else if (report_field_write(&l->mode, 0, buf + 1, (size_t)l->mode_bytes - 1, l->mode_value)) {
        return 0;
    }
    return l->mode_bytes;
}

int pen_mode_confirmed(const pen_layout *l, const uint8_t *buf, size_t len)
{
    int32_t v;
    if (!l->mode_bytes || !buf || len < 1) return 0;
    if (l->uses_report_ids) return report_field_read(&l->mode, 1, buf, len, &v) == 0 && v == l->mode_value;
    return report_field_read(&l->mode, 0, buf + 1, len - 1, &v) == 0 && v == l->mode_value;
}
