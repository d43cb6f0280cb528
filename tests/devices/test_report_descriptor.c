/*
 * The HID report descriptor parser: the fixtures' descriptors item by
 * item, the spec's and Linux's readings of the corner cases (unsigned
 * maxima, 4-bit unit exponents, Push/Pop, late Usage Pages, extended
 * usages, long items, usage ranges), every malformed descriptor rejected
 * with the byte it stopped at, and every truncated prefix handled.
 */
#include "device_tests.h"

#include "hid_usages.h"
#include "report_descriptor.h"

static report_descriptor desc; /* 30 KB: not on the stack */

static int parse(const uint8_t *b, size_t n, char *msg, size_t cap)
{
    uint8_t *copy = at_end_of_block(b, n);
    int r = report_descriptor_parse(copy, n, &desc, msg, cap);
    free(copy);
    return r;
}

static const report_item *find(int kind, uint8_t id, uint32_t usage)
{
    uint32_t i;
    for (i = 0; i < desc.item_count; i++)
        if (desc.items[i].kind == kind && desc.items[i].report_id == id && report_item_usage(&desc.items[i], 0) == usage) return &desc.items[i];
    return NULL;
}

static void spacenavigator_descriptor_items(void)
{
    static fixture f;
    const report_item *xyz, *rot, *btn;
    char msg[160];
    CHECK(fixture_load("spacenavigator.hid", &f) == 0);
    CHECK_MSG(parse(f.descriptor, f.descriptor_len, msg, sizeof msg) == 0, "%s", msg);
    CHECK(desc.uses_report_ids == 1);
    xyz = find(REPORT_INPUT, 1, HID_GD_X);
    rot = find(REPORT_INPUT, 2, HID_GD_RX);
    btn = find(REPORT_INPUT, 3, HID_USAGE(HID_PAGE_BUTTON, 1));
    CHECK(xyz && rot && btn);
    CHECK(xyz->bit_offset == 0 && xyz->bit_size == 16 && xyz->count == 3);
    CHECK(report_item_usage(xyz, 1) == HID_GD_Y && report_item_usage(xyz, 2) == HID_GD_Z);
    CHECK(xyz->logical_min == -350 && xyz->logical_max == 350);
    CHECK(xyz->physical_min == -1400 && xyz->physical_max == 1400);
    CHECK(xyz->unit_exponent == -4 && xyz->unit == 0x11);
    CHECK(xyz->flags == (REPORT_FLAG_VARIABLE | REPORT_FLAG_RELATIVE));
    CHECK(report_item_usage(rot, 2) == HID_GD_RZ && rot->logical_min == -350); /* globals carry over */
    CHECK(btn->count == 2 && btn->bit_size == 1 && report_item_usage(btn, 1) == HID_USAGE(HID_PAGE_BUTTON, 2));
    CHECK(btn->logical_min == 0 && btn->logical_max == 1);
    CHECK(report_collection_application(&desc, xyz->collection) == HID_GD_MULTI_AXIS);
    CHECK(report_collection_within(&desc, btn->collection, HID_GD_MULTI_AXIS));
    CHECK(report_length(&desc, REPORT_INPUT, 1) == 7);
    CHECK(report_length(&desc, REPORT_INPUT, 2) == 7);
    CHECK(report_length(&desc, REPORT_INPUT, 3) == 3); /* 2 buttons + 14 padding bits */
    CHECK(report_length(&desc, REPORT_OUTPUT, 4) == 2);
    CHECK(report_length(&desc, REPORT_FEATURE, 5) == 5);
    CHECK(report_length(&desc, REPORT_INPUT, 4) == 0);
    CHECK(find(REPORT_OUTPUT, 4, HID_USAGE(0x08, 0x4b)) != NULL);
}

static void field_values_read_bit_exact(void)
{
    /* X: 12 bits at bit 4, signed -2048..2047; Y: 4 bits at bit 0 */
    static const uint8_t d[] = {0x05, 0x01, 0x09, 0x02, 0xa1, 0x01, 0x85, 0x07, 0x09, 0x31, 0x15, 0x00, 0x25, 0x0f, 0x75, 0x04, 0x95, 0x01, 0x81, 0x02,
                                0x09, 0x30, 0x16, 0x00, 0xf8, 0x26, 0xff, 0x07, 0x75, 0x0c, 0x81, 0x02, 0xc0};
    const report_item *x, *y;
    uint8_t rep[3] = {0x07, 0x0a, 0xf8}; /* Y = 0xa, X = 0xf80 = -128 */
    int32_t v;
    CHECK(parse(d, sizeof d, NULL, 0) == 0);
    x = find(REPORT_INPUT, 7, HID_GD_X);
    y = find(REPORT_INPUT, 7, HID_GD_Y);
    CHECK(x && y && x->bit_offset == 4 && y->bit_offset == 0);
    CHECK(report_item_read(&desc, y, 0, rep, sizeof rep, &v) == 0 && v == 10);
    CHECK(report_item_read(&desc, x, 0, rep, sizeof rep, &v) == 0 && v == -128);
    rep[2] = 0x78; /* 0x780 = 1920, positive */
    CHECK(report_item_read(&desc, x, 0, rep, sizeof rep, &v) == 0 && v == 1920);
    CHECK(report_item_read(&desc, x, 0, rep, 2, &v) == -1); /* short */
    rep[0] = 0x08;
    CHECK(report_item_read(&desc, x, 0, rep, sizeof rep, &v) == -1); /* another report */
    CHECK(report_item_read(&desc, x, 1, rep, sizeof rep, &v) == -1); /* past the count */
}

static void field_write_round_trips(void)
{
    report_field f;
    uint8_t buf[4] = {0xff, 0xff, 0xff, 0xff};
    int32_t v;
    memset(&f, 0, sizeof f);
    f.present = 1;
    f.report_id = 3;
    f.bit_offset = 5;
    f.bit_size = 7;
    CHECK(report_field_write(&f, 1, buf, sizeof buf, 0x55) == 0);
    CHECK(buf[0] == 3);
    CHECK(report_field_read(&f, 1, buf, sizeof buf, &v) == 0 && v == 0x55);
    CHECK((buf[1] & 0x1f) == 0x1f && (buf[2] & 0xf0) == 0xf0); /* neighbours untouched */
    CHECK(report_field_write(&f, 1, buf, 2, 1) == -1);
}

static void maxima_units_and_usages_as_linux_reads_them(void)
{
    /* 25 FF after 15 00 is 255; after 15 FF it is -1. Unit Exponent 0x0E
     * is -2, 0x07 is 7, 0x08 is -8, a 2-byte 0xFFFE (not a nibble) -2. */
    static const uint8_t d[] = {0x05, 0x01, 0x09, 0x05, 0xa1, 0x01,
                                0x09, 0x30, 0x15, 0x00, 0x25, 0xff, 0x55, 0x0e, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02,
                                0x09, 0x31, 0x15, 0xff, 0x25, 0xff, 0x55, 0x07, 0x81, 0x02,
                                0x09, 0x32, 0x15, 0x80, 0x25, 0x7f, 0x55, 0x08, 0x81, 0x02,
                                0x09, 0x33, 0x15, 0x00, 0x26, 0xff, 0x00, 0x56, 0xfe, 0xff, 0x81, 0x02,
                                0xc0};
    const report_item *x, *y, *z, *rx;
    CHECK(parse(d, sizeof d, NULL, 0) == 0);
    x = find(REPORT_INPUT, 0, HID_GD_X);
    y = find(REPORT_INPUT, 0, HID_GD_Y);
    z = find(REPORT_INPUT, 0, HID_GD_Z);
    rx = find(REPORT_INPUT, 0, HID_GD_RX);
    CHECK(x && y && z && rx);
    CHECK(x->logical_max == 255 && x->unit_exponent == -2);
    CHECK(y->logical_min == -1 && y->logical_max == -1 && y->unit_exponent == 7);
    CHECK(z->logical_min == -128 && z->logical_max == 127 && z->unit_exponent == -8);
    CHECK(rx->logical_max == 255 && rx->unit_exponent == -2);
    CHECK(x->physical_min == 0 && x->physical_max == 255); /* no physical range: the logical one */
    CHECK(desc.uses_report_ids == 0 && report_length(&desc, REPORT_INPUT, 0) == 4);
}

static void push_pop_late_pages_extended_usages_long_items(void)
{
    static const uint8_t d[] = {0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01,
                                /* Push, another page, Pop: back to Digitizers */
                                0xa4, 0x05, 0x01, 0xb4, 0x09, 0x42, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x01, 0x81, 0x02,
                                /* a long item (tag 0x01, 2 data bytes) is skipped */
                                0xfe, 0x02, 0x01, 0xaa, 0xbb,
                                /* a usage declared before a Usage Page takes that page (as Linux reads it) */
                                0x09, 0x30, 0x05, 0x01, 0x95, 0x01, 0x75, 0x07, 0x81, 0x02,
                                /* a 4-byte usage carries its own page */
                                0x05, 0x09, 0x0b, 0x31, 0x00, 0x01, 0x00, 0x75, 0x08, 0x81, 0x02,
                                0xc0};
    CHECK(parse(d, sizeof d, NULL, 0) == 0);
    CHECK(find(REPORT_INPUT, 0, HID_DG_TIP_SWITCH) != NULL);
    CHECK(find(REPORT_INPUT, 0, HID_GD_X) != NULL && find(REPORT_INPUT, 0, HID_DG_TIP_PRESSURE) == NULL);
    CHECK(find(REPORT_INPUT, 0, HID_GD_Y) != NULL);
    CHECK(find(REPORT_INPUT, 0, HID_GD_Y)->bit_offset == 8);
}

static void usage_ranges_expand_and_truncate(void)
{
    /* Buttons 1..5, then 1..40: the first 16 stored, the rest unknown */
    static const uint8_t d[] = {0x05, 0x09, 0x19, 0x01, 0x29, 0x05, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x05, 0x81, 0x02,
                                0x19, 0x01, 0x29, 0x28, 0x95, 0x28, 0x81, 0x02};
    const report_item *a, *b;
    CHECK(parse(d, sizeof d, NULL, 0) == 0);
    CHECK(desc.item_count == 2);
    a = &desc.items[0];
    b = &desc.items[1];
    CHECK(a->usage_count == 5 && report_item_usage(a, 4) == HID_USAGE(9, 5));
    CHECK(b->usage_count == REPORT_ITEM_USAGES && b->usages_truncated);
    CHECK(report_item_usage(b, 15) == HID_USAGE(9, 16));
    CHECK(report_item_usage(b, 16) == 0 && report_item_usage(b, 39) == 0);
    CHECK(b->usage_min == HID_USAGE(9, 1) && b->usage_max == HID_USAGE(9, 40));
    CHECK(b->bit_offset == 5);
}

typedef struct bad_case {
    const char *what;
    uint8_t bytes[48];
    size_t len;
    const char *message; /* the error must contain this */
} bad_case;

static void malformed_descriptors_fail_naming_the_byte(void)
{
    static const bad_case cases[] = {
        {"truncated item", {0x05, 0x01, 0x26, 0x20}, 4, "byte 2: item 0x26 needs 2 data bytes past the end"},
        {"long item past the end", {0xfe, 0x05, 0x01, 0xaa}, 4, "byte 0: long item runs past the end"},
        {"unclosed collection", {0x05, 0x01, 0xa1, 0x01, 0xa1, 0x00, 0xc0}, 7, "byte 2: this Collection is never closed"},
        {"End Collection alone", {0x05, 0x01, 0xc0}, 3, "byte 2: End Collection without a Collection"},
        {"Pop without Push", {0x05, 0x01, 0xb4}, 3, "byte 2: Pop without a Push"},
        {"Report ID 0", {0x85, 0x00}, 2, "byte 0: Report ID 0 is not 1..255"},
        {"Report ID after reports without one", {0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0x85, 0x01}, 8,
         "byte 6: Report ID 1 after reports without an ID"},
        {"Report Size 300", {0x76, 0x2c, 0x01, 0x95, 0x01, 0x81, 0x02}, 7, "byte 5: Report Size 300 is over 256"},
        {"report past 4096 bytes", {0x75, 0x20, 0x96, 0xff, 0x7f, 0x81, 0x02}, 7, "byte 5: report 0 grows past 4096 bytes"},
        {"unknown global tag", {0xc5, 0x01}, 2, "byte 0: unknown global item tag 12"},
        {"reserved item type", {0x0d, 0x01}, 2, "byte 0: reserved item type in 0x0d"},
        {"Usage Page over 16 bits", {0x07, 0x00, 0x00, 0x01, 0x00}, 5, "byte 0: Usage Page 0x10000 is over 16 bits"},
        {"empty", {0}, 0, "the descriptor is empty"},
    };
    size_t i;
    char msg[160];
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        msg[0] = 0;
        CHECK_MSG(parse(cases[i].bytes, cases[i].len, msg, sizeof msg) == -1, "%s: accepted", cases[i].what);
        CHECK_MSG(strstr(msg, cases[i].message) != NULL, "%s: '%s' lacks '%s'", cases[i].what, msg, cases[i].message);
        CHECK(desc.item_count == 0 && desc.collection_count == 0);
    }
}

static void limits_on_depth_items_and_size(void)
{
    static uint8_t d[REPORT_DESCRIPTOR_MAX_BYTES + 1];
    size_t n = 0, i;
    char msg[160];
    for (i = 0; i < REPORT_MAX_DEPTH + 1; i++) { d[n++] = 0xa1; d[n++] = 0x02; }
    CHECK(parse(d, n, msg, sizeof msg) == -1 && strstr(msg, "nested deeper than 16"));
    n = 0;
    d[n++] = 0x75; d[n++] = 0x01; d[n++] = 0x95; d[n++] = 0x01; d[n++] = 0x09; d[n++] = 0x30;
    for (i = 0; i < REPORT_MAX_ITEMS + 1; i++) { d[n++] = 0x81; d[n++] = 0x02; }
    CHECK(parse(d, n, msg, sizeof msg) == -1 && strstr(msg, "more than 192 data items"));
    CHECK(parse(d, 6 + 2 * REPORT_MAX_ITEMS, msg, sizeof msg) == 0 && desc.item_count == REPORT_MAX_ITEMS);
    memset(d, 0, sizeof d); /* 0x00 is a main item of tag 0, size 0: harmless */
    CHECK(parse(d, REPORT_DESCRIPTOR_MAX_BYTES, msg, sizeof msg) == 0);
    CHECK(parse(d, sizeof d, msg, sizeof msg) == -1 && strstr(msg, "over 4096"));
}

/* Every prefix of every fixture's descriptor parses or fails with a
 * message; none reads past its end (the copy sits at the end of its block). */
static void every_truncated_prefix_is_handled(void)
{
    static const char *files[] = {"spacenavigator.hid", "spacemouse-wireless.hid", "pen-generic.hid", "pen-wacom-vendor.hid"};
    static fixture f;
    size_t i, n;
    char msg[160];
    for (i = 0; i < sizeof files / sizeof files[0]; i++) {
        CHECK(fixture_load(files[i], &f) == 0);
        for (n = 0; n < f.descriptor_len; n++) {
            msg[0] = 0;
            if (parse(f.descriptor, n, msg, sizeof msg) != 0) CHECK_MSG(msg[0] != 0, "%s: prefix %zu failed without a message", files[i], n);
        }
        CHECK(parse(f.descriptor, f.descriptor_len, msg, sizeof msg) == 0);
    }
}

const test_case report_descriptor_tests[] = {
    {"descriptor_spacenavigator_items", spacenavigator_descriptor_items},
    {"descriptor_field_values_read_bit_exact", field_values_read_bit_exact},
    {"descriptor_field_write_round_trips", field_write_round_trips},
    {"descriptor_maxima_units_and_usages_as_linux_reads_them", maxima_units_and_usages_as_linux_reads_them},
    {"descriptor_push_pop_late_pages_extended_usages_long_items", push_pop_late_pages_extended_usages_long_items},
    {"descriptor_usage_ranges_expand_and_truncate", usage_ranges_expand_and_truncate},
    {"descriptor_malformed_fail_naming_the_byte", malformed_descriptors_fail_naming_the_byte},
    {"descriptor_limits_on_depth_items_and_size", limits_on_depth_items_and_size},
    {"descriptor_every_truncated_prefix_is_handled", every_truncated_prefix_is_handled},
    {NULL, NULL},
};
