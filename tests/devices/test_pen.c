/*
 * Pen tablets: layouts found in descriptors (a Windows-style pen with tilt
 * and a Device Mode feature next to a touch screen; a Wacom-style one on
 * the vendor page with no report IDs and 24-bit axes) and from the Wacom
 * table, replayed from the fixtures with the sample each report must give;
 * tilt units; the mode-switch feature report; malformed reports.
 */
#include "device_tests.h"

#include "hid_usages.h"
#include "pen.h"

#define DEG (3.14159265358979 / 180.0)

static report_descriptor desc;

static int layout_of(const fixture *f, pen_layout *l)
{
    char msg[160];
    if (report_descriptor_parse(f->descriptor, f->descriptor_len, &desc, msg, sizeof msg)) return -1;
    return pen_layout_from_descriptor(&desc, l, msg, sizeof msg);
}

static int feed(const pen_layout *l, const fixture_event *e, pen_sample *s)
{
    uint8_t *copy = at_end_of_block(e->bytes, e->len);
    int r = pen_parse(l, copy, e->len, s);
    free(copy);
    return r;
}

static void generic_pen_layout_from_descriptor(void)
{
    static fixture f;
    pen_layout l;
    uint8_t mode[8];
    static const uint8_t in_full_mode[] = {0x03, 0x02}, in_boot_mode[] = {0x03, 0x00};
    CHECK(fixture_load("pen-generic.hid", &f) == 0);
    CHECK(layout_of(&f, &l) == 0);
    CHECK(l.protocol == PEN_PROTOCOL_DESCRIPTOR && l.uses_report_ids && l.report_id == 2 && l.report_bytes == 12);
    CHECK(l.caps == (PEN_CAN_PRESSURE | PEN_CAN_TILT | PEN_CAN_TIP_SWITCH | PEN_CAN_IN_RANGE | PEN_CAN_BARREL | PEN_CAN_ERASER));
    CHECK(l.x.logical_max == 20000 && l.y.logical_max == 15000 && l.pressure.logical_max == 4095); /* not the touch screen's */
    CHECK(l.tilt_x.unit == 0x14 && l.tilt_x.unit_exponent == -2);
    CHECK(pen_mode_report(&l, mode, sizeof mode) == 2 && mode[0] == 3 && mode[1] == 2);
    CHECK(pen_mode_report(&l, mode, 1) == 0);
    CHECK(pen_mode_confirmed(&l, in_full_mode, 2) && !pen_mode_confirmed(&l, in_boot_mode, 2) && !pen_mode_confirmed(&l, in_full_mode, 1));
}

static int sample_is(const pen_sample *s, float x, float y, float p, uint32_t flags)
{
    return fabsf(s->x - x) < 1e-6f && fabsf(s->y - y) < 1e-6f && fabsf(s->pressure - p) < 1e-6f && s->flags == flags;
}

static void generic_pen_reports_replayed(void)
{
    static fixture f;
    pen_layout l;
    pen_sample s, before;
    CHECK(fixture_load("pen-generic.hid", &f) == 0 && f.event_count == 10);
    CHECK(layout_of(&f, &l) == 0);
    memset(&s, 0, sizeof s);
    CHECK(feed(&l, &f.events[0], &s) == 1 && sample_is(&s, 0.5f, 0.5f, 0, PEN_IN_RANGE));
    CHECK_NEAR(s.tilt_x, 30 * DEG, 1e-6);
    CHECK_NEAR(s.tilt_y, -45 * DEG, 1e-6);
    CHECK(feed(&l, &f.events[1], &s) == 1 && sample_is(&s, 0.5f, 0.5f, 1024.0f / 4095, PEN_IN_RANGE | PEN_TIP));
    CHECK(feed(&l, &f.events[2], &s) == 1 && sample_is(&s, 0.6f, 0.5f, 2048.0f / 4095, PEN_IN_RANGE | PEN_TIP));
    CHECK(s.tilt_x == 0 && s.tilt_y == 0);
    CHECK(feed(&l, &f.events[3], &s) == 1 && s.flags == (PEN_IN_RANGE | PEN_TIP | PEN_BARREL));
    CHECK(feed(&l, &f.events[4], &s) == 1 && sample_is(&s, 0.6f, 0.5f, 0, PEN_IN_RANGE));
    CHECK(feed(&l, &f.events[5], &s) == 1 && sample_is(&s, 0.2f, 0.2f, 0, PEN_IN_RANGE | PEN_ERASER));
    CHECK(feed(&l, &f.events[6], &s) == 1 && sample_is(&s, 0.2f, 0.2f, 1, PEN_IN_RANGE | PEN_ERASER | PEN_TIP));
    before = s;
    CHECK(feed(&l, &f.events[7], &s) == 0 && !memcmp(&s, &before, sizeof s)); /* the touch screen's report */
    CHECK(feed(&l, &f.events[8], &s) == -1 && !memcmp(&s, &before, sizeof s)); /* cut short */
    CHECK(feed(&l, &f.events[9], &s) == 1 && s.flags == 0);
}

static void wacom_vendor_page_without_report_ids(void)
{
    static fixture f;
    pen_layout l;
    pen_sample s;
    fixture_event shorter;
    CHECK(pen_equivalent_usage(0xFF0D0130u) == HID_GD_X);
    CHECK(pen_equivalent_usage(0xFF0D0030u) == HID_DG_TIP_PRESSURE);
    CHECK(pen_equivalent_usage(0xFF0D005Cu) == 0xFF0D005Cu); /* vendor-only */
    CHECK(pen_equivalent_usage(0xFF0D0930u) == 0xFF0D0930u); /* the buttons subpage stays */
    CHECK(pen_equivalent_usage(HID_DG_TIP_SWITCH) == HID_DG_TIP_SWITCH);
    CHECK(fixture_load("pen-wacom-vendor.hid", &f) == 0 && f.event_count == 2);
    CHECK(layout_of(&f, &l) == 0);
    CHECK(!l.uses_report_ids && l.report_bytes == 9 && l.x.bit_size == 24 && l.x.logical_max == 100000);
    CHECK(l.mode_bytes == 0);
    memset(&s, 0, sizeof s);
    CHECK(feed(&l, &f.events[0], &s) == 1 && sample_is(&s, 0.5f, 0.25f, 1, PEN_IN_RANGE | PEN_TIP));
    CHECK(feed(&l, &f.events[1], &s) == 1 && sample_is(&s, 1, 1, 0, PEN_IN_RANGE | PEN_BARREL));
    shorter = f.events[0];
    shorter.len = 8;
    CHECK(feed(&l, &shorter, &s) == -1);
}

static void wacom_fixed_protocol_from_the_table(void)
{
    static fixture f;
    const pen_wacom_model *m;
    pen_layout l;
    pen_sample s;
    uint8_t mode[4];
    static const float half = 1023.0f / 2047.0f;
    CHECK(pen_wacom_model_find(0x056a, 0x0357) == NULL); /* descriptor-driven */
    CHECK(pen_wacom_model_find(0x046d, 0x037a) == NULL);
    CHECK(fixture_load("wacom-one.hid", &f) == 0 && f.event_count == 7 && f.descriptor_len == 0);
    m = pen_wacom_model_find(f.vendor, f.product);
    CHECK(m && m->max_x == 15200 && m->max_y == 9500 && m->max_pressure == 2047);
    pen_layout_wacom(m, &l);
    CHECK(pen_mode_report(&l, mode, sizeof mode) == 2 && mode[0] == 2 && mode[1] == 2);
    memset(&s, 0, sizeof s);
    CHECK(feed(&l, &f.events[0], &s) == 1 && sample_is(&s, 0, 0, 0, PEN_IN_RANGE));
    CHECK(feed(&l, &f.events[1], &s) == 1 && sample_is(&s, 0.5f, 0.5f, 0, PEN_IN_RANGE));
    CHECK(feed(&l, &f.events[2], &s) == 1 && sample_is(&s, 0.5f, 0.5f, half, PEN_IN_RANGE | PEN_TIP));
    CHECK(feed(&l, &f.events[3], &s) == 1 && sample_is(&s, 1, 0, 1, PEN_IN_RANGE | PEN_TIP | PEN_BARREL));
    CHECK(feed(&l, &f.events[4], &s) == -1 && sample_is(&s, 1, 0, 1, PEN_IN_RANGE | PEN_TIP | PEN_BARREL));
    CHECK(feed(&l, &f.events[5], &s) == 1 && sample_is(&s, 0.25f, 1, 0, PEN_IN_RANGE | PEN_ERASER));
    CHECK(feed(&l, &f.events[6], &s) == 1 && sample_is(&s, 0.25f, 1, 0, 0)); /* the position stays */
}

/* A one-report pen: tip switch, X, Y 0..1000 and an X tilt of the given
 * logical range, unit and exponent. */
static size_t tilt_descriptor(uint8_t *d, int lo, int hi, uint8_t unit, uint8_t exponent)
{
    size_t n = 0;
    static const uint8_t head[] = {0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01, 0x09, 0x42, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x01,
                                   0x81, 0x02, 0x95, 0x07, 0x81, 0x03, 0x05, 0x01, 0x09, 0x30, 0x09, 0x31, 0x26, 0xe8, 0x03, 0x75,
                                   0x10, 0x95, 0x02, 0x81, 0x02, 0x05, 0x0d, 0x09, 0x3d};
    memcpy(d, head, sizeof head);
    n = sizeof head;
    d[n++] = 0x16; d[n++] = (uint8_t)(lo & 0xff); d[n++] = (uint8_t)((lo >> 8) & 0xff);
    d[n++] = 0x26; d[n++] = (uint8_t)(hi & 0xff); d[n++] = (uint8_t)((hi >> 8) & 0xff);
    d[n++] = 0x65; d[n++] = unit;
    d[n++] = 0x55; d[n++] = exponent;
    d[n++] = 0x95; d[n++] = 0x01; d[n++] = 0x81; d[n++] = 0x02; d[n++] = 0xc0;
    return n;
}

static void tilt_units(void)
{
    uint8_t d[80], rep[7] = {0x01, 0xf4, 0x01, 0xfa, 0x00, 0, 0};
    size_t n;
    pen_layout l;
    pen_sample s;
    char msg[160];
    /* no unit: logical degrees; 30 -> 30 degrees */
    n = tilt_descriptor(d, -60, 60, 0, 0);
    CHECK(report_descriptor_parse(d, n, &desc, msg, sizeof msg) == 0 && pen_layout_from_descriptor(&desc, &l, msg, sizeof msg) == 0);
    CHECK(!l.uses_report_ids && l.report_bytes == 7 && (l.caps & PEN_CAN_TILT) && !(l.caps & PEN_CAN_PRESSURE));
    rep[5] = 30;
    memset(&s, 0, sizeof s);
    CHECK(pen_parse(&l, rep, sizeof rep, &s) == 1 && sample_is(&s, 0.5f, 0.25f, 0, PEN_IN_RANGE | PEN_TIP));
    CHECK_NEAR(s.tilt_x, 30 * DEG, 1e-6);
    /* SI rotation (radians), exponent -2: 100 -> 1 radian */
    n = tilt_descriptor(d, -157, 157, 0x12, 0x0e);
    CHECK(report_descriptor_parse(d, n, &desc, msg, sizeof msg) == 0 && pen_layout_from_descriptor(&desc, &l, msg, sizeof msg) == 0);
    rep[5] = 100;
    CHECK(pen_parse(&l, rep, sizeof rep, &s) == 1);
    CHECK_NEAR(s.tilt_x, 1.0, 1e-6);
    /* beyond 90 degrees clamps */
    n = tilt_descriptor(d, -200, 200, 0x14, 0);
    CHECK(report_descriptor_parse(d, n, &desc, msg, sizeof msg) == 0 && pen_layout_from_descriptor(&desc, &l, msg, sizeof msg) == 0);
    rep[5] = 150;
    CHECK(pen_parse(&l, rep, sizeof rep, &s) == 1);
    CHECK_NEAR(s.tilt_x, 90 * DEG, 1e-6);
}

static void descriptors_without_a_pen(void)
{
    static fixture f;
    pen_layout l;
    char msg[160];
    CHECK(fixture_load("spacenavigator.hid", &f) == 0);
    CHECK(report_descriptor_parse(f.descriptor, f.descriptor_len, &desc, msg, sizeof msg) == 0);
    CHECK(pen_layout_from_descriptor(&desc, &l, msg, sizeof msg) == -1 && strstr(msg, "no pen report"));
    CHECK(pen_matches(0x0d, 0x02) && pen_matches(0x0d, 0x01) && pen_matches(0xff0d, 0x01));
    CHECK(!pen_matches(0x0d, 0x04) && !pen_matches(0x01, 0x02)); /* a touch screen; a mouse */
}

/* A tablet that reports fingers (with pressure) and a pen (without) in
 * one Digitizer application: the pen report is the one to read. */
static void fingers_in_the_same_application_are_left_out(void)
{
    static const uint8_t d[] = {0x05, 0x0d, 0x09, 0x01, 0xa1, 0x01,
                                0x85, 0x01, 0x09, 0x22, 0xa1, 0x02, 0x09, 0x42, 0x09, 0x32, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x02,
                                0x81, 0x02, 0x95, 0x06, 0x81, 0x03, 0x09, 0x30, 0x26, 0xff, 0x00, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02,
                                0x05, 0x01, 0x09, 0x30, 0x09, 0x31, 0x26, 0xff, 0x0f, 0x75, 0x10, 0x95, 0x02, 0x81, 0x02, 0xc0,
                                0x05, 0x0d, 0x85, 0x02, 0x09, 0x20, 0xa1, 0x00, 0x09, 0x42, 0x25, 0x01, 0x75, 0x01, 0x95, 0x01, 0x81, 0x02,
                                0x95, 0x07, 0x81, 0x03, 0x05, 0x01, 0x09, 0x30, 0x09, 0x31, 0x26, 0x10, 0x27, 0x75, 0x10, 0x95, 0x02,
                                0x81, 0x02, 0xc0, 0xc0};
    pen_layout l;
    char msg[160];
    CHECK(report_descriptor_parse(d, sizeof d, &desc, msg, sizeof msg) == 0);
    CHECK(pen_layout_from_descriptor(&desc, &l, msg, sizeof msg) == 0);
    CHECK(l.report_id == 2 && l.x.logical_max == 10000 && !(l.caps & PEN_CAN_PRESSURE) && (l.caps & PEN_CAN_TIP_SWITCH));
}

const test_case pen_tests[] = {
    {"pen_generic_layout_from_descriptor", generic_pen_layout_from_descriptor},
    {"pen_generic_reports_replayed", generic_pen_reports_replayed},
    {"pen_wacom_vendor_page_without_report_ids", wacom_vendor_page_without_report_ids},
    {"pen_wacom_fixed_protocol_from_the_table", wacom_fixed_protocol_from_the_table},
    {"pen_tilt_units", tilt_units},
    {"pen_descriptors_without_a_pen", descriptors_without_a_pen},
    {"pen_fingers_in_the_same_application_are_left_out", fingers_in_the_same_application_are_left_out},
    {NULL, NULL},
};
