/*
 * 3D mice: model table, report parsing into held axis state, and the
 * normalisation of that state (see spacemouse.h). The fixed report layouts
 * and axis conventions are 3Dconnexion's as spacenavd, Blender's GHOST
 * NDOF manager, OpenSCAD and PySpaceMouse read them: little-endian int16
 * axes, full scale 350, +z pointing down in the device frame.
 */
#include "spacemouse.h"
#include "hid_usages.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FULL_SCALE 350.0f
#define REPORT_TRANSLATION 1
#define REPORT_ROTATION 2
#define REPORT_BUTTONS 3
#define REPORT_BATTERY 0x17

const char *const spacemouse_axis_names[SPACEMOUSE_AXES] = {"right", "up", "toward you", "tilt to you", "spin left", "roll left"};

static const spacemouse_model models[] = {
    {0x046d, 0xc603, "SpaceMouse Plus XT", SPACEMOUSE_STYLE_ANY, 0},
    {0x046d, 0xc605, "CADman", SPACEMOUSE_STYLE_ANY, 0},
    {0x046d, 0xc606, "SpaceMouse Classic", SPACEMOUSE_STYLE_ANY, 0},
    {0x046d, 0xc621, "Spaceball 5000", SPACEMOUSE_STYLE_SPLIT, 12},
    {0x046d, 0xc623, "SpaceTraveler", SPACEMOUSE_STYLE_SPLIT, 8},
    {0x046d, 0xc625, "SpacePilot", SPACEMOUSE_STYLE_SPLIT, 21},
    {0x046d, 0xc626, "SpaceNavigator", SPACEMOUSE_STYLE_SPLIT, 2},
    {0x046d, 0xc627, "SpaceExplorer", SPACEMOUSE_STYLE_SPLIT, 15},
    {0x046d, 0xc628, "SpaceNavigator for Notebooks", SPACEMOUSE_STYLE_SPLIT, 2},
    {0x046d, 0xc629, "SpacePilot Pro", SPACEMOUSE_STYLE_SPLIT, 31},
    {0x046d, 0xc62b, "SpaceMouse Pro", SPACEMOUSE_STYLE_SPLIT, 27},
    {0x256f, 0xc62e, "SpaceMouse Wireless (cable)", SPACEMOUSE_STYLE_COMBINED, 2},
    {0x256f, 0xc62f, "SpaceMouse Wireless (receiver)", SPACEMOUSE_STYLE_COMBINED, 2},
    {0x256f, 0xc631, "SpaceMouse Pro Wireless (cable)", SPACEMOUSE_STYLE_COMBINED, 27},
    {0x256f, 0xc632, "SpaceMouse Pro Wireless (receiver)", SPACEMOUSE_STYLE_COMBINED, 27},
    {0x256f, 0xc633, "SpaceMouse Enterprise", SPACEMOUSE_STYLE_COMBINED, 31},
    {0x256f, 0xc635, "SpaceMouse Compact", SPACEMOUSE_STYLE_SPLIT, 2},
    {0x256f, 0xc636, "SpaceMouse Module", SPACEMOUSE_STYLE_ANY, 0},
    {0x256f, 0xc638, "SpaceMouse Pro Wireless (Bluetooth)", SPACEMOUSE_STYLE_COMBINED, 27},
    {0x256f, 0xc63a, "SpaceMouse Wireless (Bluetooth)", SPACEMOUSE_STYLE_COMBINED, 2},
    {0x256f, 0xc652, "3Dconnexion Universal Receiver", SPACEMOUSE_STYLE_COMBINED, 32},
};

const spacemouse_model *spacemouse_model_find(uint16_t vendor, uint16_t product)
{
    size_t i;
    for (i = 0; i < sizeof models / sizeof models[0]; i++)
        if (models[i].vendor == vendor && models[i].product == product) return &models[i];
    return NULL;
}

const spacemouse_model *spacemouse_model_at(size_t n)
{
    return n < sizeof models / sizeof models[0] ? &models[n] : NULL;
}

int spacemouse_matches(uint16_t vendor, uint16_t usage_page, uint16_t usage)
{
    return (vendor == 0x046d || vendor == 0x256f) && usage_page == HID_PAGE_GENERIC_DESKTOP && usage == 0x08;
}

void spacemouse_layout_fixed(spacemouse_layout *out, const spacemouse_model *m)
{
    int i;
    memset(out, 0, sizeof *out);
    out->style = m ? m->style : SPACEMOUSE_STYLE_ANY;
    out->button_count = m && m->buttons ? m->buttons : 2;
    out->uses_report_ids = 1;
    for (i = 0; i < SPACEMOUSE_AXES; i++) out->full_scale[i] = FULL_SCALE;
}

static int note_report(spacemouse_layout *l, const report_descriptor *d, uint8_t id)
{
    int k;
    for (k = 0; k < 4; k++) {
        if (l->report_ids[k] == id && l->report_bytes[k]) return 0;
        if (!l->report_bytes[k]) {
            l->report_ids[k] = id;
            l->report_bytes[k] = (uint16_t)report_length(d, REPORT_INPUT, id);
            return 0;
        }
    }
    return -1;
}

int spacemouse_layout_from_descriptor(const report_descriptor *d, const spacemouse_model *m, spacemouse_layout *out,
                                      char *msg, size_t cap)
{
    spacemouse_layout l;
    uint32_t i, e, found = 0;
    int a;
    spacemouse_layout_fixed(&l, m);
    l.from_descriptor = 1;
    l.uses_report_ids = (uint8_t)d->uses_report_ids;
    l.button_count = 0;
    for (i = 0; i < d->item_count; i++) {
        const report_item *it = &d->items[i];
        if (it->kind != REPORT_INPUT || !(it->flags & REPORT_FLAG_VARIABLE)) continue;
        if (!report_collection_within(d, it->collection, HID_GD_MULTI_AXIS)) continue;
        for (e = 0; e < it->count; e++) {
            uint32_t u = report_item_usage(it, e);
            if (u >= HID_GD_X && u <= HID_GD_RZ) {
                a = (int)(u - HID_GD_X);
                if (l.axis[a].present || report_field_from_item(it, e, &l.axis[a])) continue;
                l.full_scale[a] = (float)(it->logical_max > -it->logical_min ? it->logical_max : -it->logical_min);
                if (!(l.full_scale[a] > 0)) l.full_scale[a] = FULL_SCALE;
                found |= 1u << a;
                if (note_report(&l, d, it->report_id)) goto too_many;
            } else if (u == HID_USAGE(HID_PAGE_BUTTON, 1) && !l.button.present && it->bit_size == 1) {
                uint32_t n = 1;
                while (e + n < it->count && report_item_usage(it, e + n) == HID_USAGE(HID_PAGE_BUTTON, 1 + n) && n < 32) n++;
                report_field_from_item(it, e, &l.button);
                l.button_count = (uint8_t)n;
                if (note_report(&l, d, it->report_id)) goto too_many;
            }
        }
    }
    if (found != 0x3Fu) {
        if (msg && cap) snprintf(msg, cap, "the report descriptor has no six axes in a Multi-axis Controller collection (found mask 0x%02x)", (unsigned)found);
        spacemouse_layout_fixed(out, m);
        return -1;
    }
    *out = l;
    return 0;
too_many:
    if (msg && cap) snprintf(msg, cap, "the axes and buttons are spread over more than 4 reports");
    spacemouse_layout_fixed(out, m);
    return -1;
}

void spacemouse_state_init(spacemouse_state *s)
{
    memset(s, 0, sizeof *s);
    s->battery = -1;
}

void spacemouse_state_release(spacemouse_state *s)
{
    memset(s->raw, 0, sizeof s->raw);
    s->buttons = 0;
}

static int32_t le16(const uint8_t *p)
{
    return (int16_t)(uint16_t)(p[0] | p[1] << 8);
}

/* The documented layout: report 1 = X Y Z (or all six axes in 13 bytes),
 * 2 = Rx Ry Rz, 3 = a little-endian button mask of at least one byte. */
static int parse_fixed(const spacemouse_layout *l, spacemouse_state *s, const uint8_t *rep, size_t len)
{
    int i;
    switch (rep[0]) {
    case REPORT_TRANSLATION:
        if (len >= 13 && l->style != SPACEMOUSE_STYLE_SPLIT) {
            for (i = 0; i < 6; i++) s->raw[i] = le16(rep + 1 + 2 * i);
            return 0;
        }
        if (len < 7 || l->style == SPACEMOUSE_STYLE_COMBINED) return -1;
        for (i = 0; i < 3; i++) s->raw[i] = le16(rep + 1 + 2 * i);
        return 0;
    case REPORT_ROTATION:
        if (len < 7) return -1;
        for (i = 0; i < 3; i++) s->raw[3 + i] = le16(rep + 1 + 2 * i);
        return 0;
    case REPORT_BUTTONS:
        if (len < 2) return -1;
        s->buttons = 0;
        for (i = 1; i < 5 && (size_t)i < len; i++) s->buttons |= (uint32_t)rep[i] << (8 * (i - 1));
        return 0;
    default:
        return 1;
    }
}

static int parse_described(const spacemouse_layout *l, spacemouse_state *s, const uint8_t *rep, size_t len)
{
    uint8_t id = l->uses_report_ids ? rep[0] : 0;
    int32_t v, raw[SPACEMOUSE_AXES];
    int k, i, known = -1;
    for (k = 0; k < 4 && l->report_bytes[k]; k++)
        if (l->report_ids[k] == id) known = k;
    if (known < 0) return 1;
    if (len < l->report_bytes[known]) return -1;
    memcpy(raw, s->raw, sizeof raw);
    for (i = 0; i < SPACEMOUSE_AXES; i++) {
        if (l->axis[i].report_id != id) continue;
        if (report_field_read(&l->axis[i], l->uses_report_ids, rep, len, &v)) return -1;
        raw[i] = v;
    }
    if (l->button.present && l->button.report_id == id) {
        report_field b = l->button;
        uint32_t mask = 0, k2;
        for (k2 = 0; k2 < l->button_count; k2++) {
            b.bit_offset = l->button.bit_offset + k2;
            if (report_field_read(&b, l->uses_report_ids, rep, len, &v)) return -1;
            if (v & 1) mask |= 1u << k2;
        }
        s->buttons = mask;
    }
    memcpy(s->raw, raw, sizeof raw);
    return 0;
}

int spacemouse_parse(const spacemouse_layout *l, spacemouse_state *s, const uint8_t *rep, size_t len)
{
    int32_t before[SPACEMOUSE_AXES];
    uint32_t buttons = s->buttons;
    int r, changed = 0;
    s->reports++;
    if (!rep || len < 1) {
        s->malformed++;
        return -1;
    }
    memcpy(before, s->raw, sizeof before);
    r = l->from_descriptor ? parse_described(l, s, rep, len) : parse_fixed(l, s, rep, len);
    if (r < 0) {
        s->malformed++;
        return -1;
    }
    if (r > 0) { /* another report: the battery level is worth keeping */
        if (rep[0] == REPORT_BATTERY && len >= 2 && rep[1] <= 100) s->battery = rep[1];
        s->other++;
        return 0;
    }
    if (memcmp(before, s->raw, sizeof before)) changed |= SPACEMOUSE_CHANGED_AXES;
    if (buttons != s->buttons) changed |= SPACEMOUSE_CHANGED_BUTTONS;
    return changed;
}

void spacemouse_settings_default(spacemouse_settings *s)
{
    int i;
    memset(s, 0, sizeof *s);
    s->deadzone[0] = s->deadzone[1] = 0.06f;
    s->gamma = 1.5f;
    s->sensitivity[0] = s->sensitivity[1] = 1.0f;
    for (i = 0; i < SPACEMOUSE_AXES; i++) s->source[i] = (uint8_t)i;
    s->enable[0] = s->enable[1] = 1;
}

static float shape(float v, float dz, float gamma, float sensitivity)
{
    float a = fabsf(v);
    if (!(dz < 1)) return 0;
    a = a < dz ? 0 : (a - dz) / (1 - dz);
    if (a > 0 && gamma != 1) a = powf(a, gamma);
    a *= sensitivity;
    if (a > 1) a = 1;
    return v < 0 ? -a : a;
}

void spacemouse_normalize(const spacemouse_layout *l, const spacemouse_settings *s, const int32_t raw[SPACEMOUSE_AXES],
                          float out[SPACEMOUSE_AXES])
{
    float dev[SPACEMOUSE_AXES], view[SPACEMOUSE_AXES], best = 0;
    int i, g, keep = -1;
    for (i = 0; i < SPACEMOUSE_AXES; i++) {
        float v = l->full_scale[i] > 0 ? (float)raw[i] / l->full_scale[i] : 0;
        dev[i] = v > 1 ? 1 : v < -1 ? -1 : v;
    }
    /* device frame (+x right, +y toward the user, +z down) to the view frame */
    view[0] = dev[0];
    view[1] = -dev[2];
    view[2] = dev[1];
    view[3] = dev[3];
    view[4] = -dev[5];
    view[5] = dev[4];
    for (i = 0; i < SPACEMOUSE_AXES; i++) {
        g = i < 3 ? 0 : 1;
        out[i] = s->enable[g] && s->source[i] < SPACEMOUSE_AXES ? shape(view[s->source[i]], s->deadzone[g], s->gamma, s->sensitivity[g]) : 0;
        if (s->invert[i]) out[i] = -out[i];
        if (fabsf(out[i]) > best) {
            best = fabsf(out[i]);
            keep = i;
        }
    }
    if (s->dominant)
        for (i = 0; i < SPACEMOUSE_AXES; i++)
            if (i != keep) out[i] = 0;
}
