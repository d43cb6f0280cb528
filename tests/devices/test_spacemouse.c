/*
 * 3D mice: the model table and interface match, both report styles
 * replayed from the fixtures through both layouts (the documented fixed
 * one and the one read from the descriptor) with the held state each
 * report must leave, malformed reports ignored and counted, and the
 * normalisation (dead zone, curve, sensitivity, mapping, inversion,
 * dominant axis) against hand-computed values.
 */
#include "device_tests.h"

#include "spacemouse.h"

static report_descriptor desc;

static void model_table_and_interface_match(void)
{
    const spacemouse_model *m = spacemouse_model_find(0x046d, 0xc626);
    CHECK(m && !strcmp(m->name, "SpaceNavigator") && m->style == SPACEMOUSE_STYLE_SPLIT && m->buttons == 2);
    m = spacemouse_model_find(0x256f, 0xc62e);
    CHECK(m && m->style == SPACEMOUSE_STYLE_COMBINED);
    m = spacemouse_model_find(0x256f, 0xc635);
    CHECK(m && !strcmp(m->name, "SpaceMouse Compact") && m->style == SPACEMOUSE_STYLE_SPLIT);
    CHECK(spacemouse_model_find(0x256f, 0xc650) == NULL); /* a CadMouse */
    CHECK(spacemouse_model_find(0x1234, 0xc626) == NULL);
    CHECK(spacemouse_matches(0x046d, 0x01, 0x08) && spacemouse_matches(0x256f, 0x01, 0x08));
    CHECK(!spacemouse_matches(0x256f, 0x01, 0x02)); /* the receiver's mouse interface */
    CHECK(!spacemouse_matches(0x256f, 0x0c, 0x01)); /* a keyboard's consumer page */
    CHECK(!spacemouse_matches(0x045e, 0x01, 0x08));
    CHECK(spacemouse_model_at(0) != NULL && spacemouse_model_at(1000) == NULL);
}

/* Both layouts of a fixture: [0] fixed from the table, [1] from the descriptor. */
static int layouts(const fixture *f, spacemouse_layout l[2])
{
    char msg[160];
    const spacemouse_model *m = spacemouse_model_find(f->vendor, f->product);
    spacemouse_layout_fixed(&l[0], m);
    if (report_descriptor_parse(f->descriptor, f->descriptor_len, &desc, msg, sizeof msg)) return -1;
    return spacemouse_layout_from_descriptor(&desc, m, &l[1], msg, sizeof msg);
}

static int feed(const spacemouse_layout *l, spacemouse_state *s, const fixture_event *e)
{
    uint8_t *copy = at_end_of_block(e->bytes, e->len);
    int r = spacemouse_parse(l, s, copy, e->len);
    free(copy);
    return r;
}

static int raw_is(const spacemouse_state *s, int32_t a, int32_t b, int32_t c, int32_t d, int32_t e, int32_t f)
{
    return s->raw[0] == a && s->raw[1] == b && s->raw[2] == c && s->raw[3] == d && s->raw[4] == e && s->raw[5] == f;
}

static void spacenavigator_split_reports_replayed(void)
{
    static fixture f;
    spacemouse_layout l[2];
    int k;
    CHECK(fixture_load("spacenavigator.hid", &f) == 0 && f.event_count == 10);
    CHECK(layouts(&f, l) == 0);
    CHECK(l[1].from_descriptor && l[1].button_count == 2 && l[1].full_scale[0] == 350 && l[1].report_bytes[0] == 7);
    for (k = 0; k < 2; k++) {
        spacemouse_state s;
        spacemouse_state_init(&s);
        CHECK_MSG(feed(&l[k], &s, &f.events[0]) == 0, "layout %d: a zero report over zero changes nothing", k);
        CHECK(feed(&l[k], &s, &f.events[1]) == SPACEMOUSE_CHANGED_AXES && raw_is(&s, 0, 0, 0, 0, -30, 0));
        CHECK(feed(&l[k], &s, &f.events[2]) == SPACEMOUSE_CHANGED_AXES && raw_is(&s, 175, 0, -350, 0, -30, 0));
        CHECK(feed(&l[k], &s, &f.events[3]) == SPACEMOUSE_CHANGED_AXES && raw_is(&s, 175, 0, -350, 350, 0, -100));
        CHECK(feed(&l[k], &s, &f.events[4]) == SPACEMOUSE_CHANGED_BUTTONS && s.buttons == 1);
        CHECK(feed(&l[k], &s, &f.events[5]) == SPACEMOUSE_CHANGED_BUTTONS && s.buttons == 3);
        CHECK(feed(&l[k], &s, &f.events[6]) == SPACEMOUSE_CHANGED_BUTTONS && s.buttons == 2);
        CHECK(feed(&l[k], &s, &f.events[7]) == SPACEMOUSE_CHANGED_BUTTONS && s.buttons == 0);
        CHECK(feed(&l[k], &s, &f.events[8]) == SPACEMOUSE_CHANGED_AXES && raw_is(&s, 0, 0, 0, 350, 0, -100));
        CHECK(feed(&l[k], &s, &f.events[9]) == SPACEMOUSE_CHANGED_AXES && raw_is(&s, 0, 0, 0, 0, 0, 0));
        CHECK(s.reports == 10 && s.malformed == 0 && s.other == 0 && s.battery == -1);
    }
}

static void spacemouse_wireless_combined_report_replayed(void)
{
    static fixture f;
    spacemouse_layout l[2];
    int k;
    CHECK(fixture_load("spacemouse-wireless.hid", &f) == 0 && f.event_count == 5);
    CHECK(layouts(&f, l) == 0);
    CHECK(l[0].style == SPACEMOUSE_STYLE_COMBINED && l[1].report_bytes[0] == 13);
    for (k = 0; k < 2; k++) {
        spacemouse_state s;
        spacemouse_state_init(&s);
        CHECK(feed(&l[k], &s, &f.events[0]) == SPACEMOUSE_CHANGED_AXES && raw_is(&s, 100, -200, 300, -50, 25, -350));
        CHECK(feed(&l[k], &s, &f.events[1]) == 0 && s.battery == 75 && s.other == 1);
        CHECK(feed(&l[k], &s, &f.events[2]) == SPACEMOUSE_CHANGED_BUTTONS && s.buttons == 1);
        CHECK(feed(&l[k], &s, &f.events[3]) == SPACEMOUSE_CHANGED_AXES && raw_is(&s, 0, 0, 0, 0, 0, 0));
        CHECK(feed(&l[k], &s, &f.events[4]) == SPACEMOUSE_CHANGED_BUTTONS && s.buttons == 0);
        /* a 7-byte report 1 cannot be this model's: malformed, nothing changes */
        {
            fixture_event e = f.events[0];
            e.len = 7;
            CHECK(feed(&l[k], &s, &e) == -1 && s.malformed == 1 && raw_is(&s, 0, 0, 0, 0, 0, 0));
        }
    }
}

static void malformed_reports_ignored_and_counted(void)
{
    static fixture f;
    spacemouse_layout l[2];
    static const int expect[] = {1, -1, -1, -1, -1, 0, 0, 1, 1};
    int k;
    size_t i;
    CHECK(fixture_load("spacenavigator-malformed.hid", &f) == 0 && f.event_count == 9);
    CHECK(layouts(&f, l) == 0);
    for (k = 0; k < 2; k++) {
        spacemouse_state s;
        spacemouse_state_init(&s);
        for (i = 0; i < f.event_count; i++) {
            int r = feed(&l[k], &s, &f.events[i]);
            CHECK_MSG((expect[i] < 0 ? r == -1 : expect[i] > 0 ? r > 0 : r == 0), "layout %d, event %zu: %d", k, i, r);
        }
        CHECK(s.malformed == 4 && s.other == 2 && s.reports == 9);
        CHECK(raw_is(&s, 35, -70, 0, 0, 0, 350));
    }
    /* no bytes at all */
    {
        spacemouse_state s;
        spacemouse_state_init(&s);
        CHECK(spacemouse_parse(&l[0], &s, NULL, 0) == -1 && s.malformed == 1);
    }
}

static void descriptor_full_scale_and_missing_axes(void)
{
    /* six axes of logical -511..511 in one report: full scale 511 */
    static const uint8_t d[] = {0x05, 0x01, 0x09, 0x08, 0xa1, 0x01, 0x85, 0x01, 0x16, 0x01, 0xfe, 0x26, 0xff, 0x01, 0x09, 0x30, 0x09, 0x31,
                                0x09, 0x32, 0x09, 0x33, 0x09, 0x34, 0x09, 0x35, 0x75, 0x10, 0x95, 0x06, 0x81, 0x02, 0xc0};
    static const uint8_t only_xyz[] = {0x05, 0x01, 0x09, 0x08, 0xa1, 0x01, 0x85, 0x01, 0x16, 0x01, 0xfe, 0x26, 0xff, 0x01, 0x09, 0x30,
                                       0x09, 0x31, 0x09, 0x32, 0x75, 0x10, 0x95, 0x03, 0x81, 0x02, 0xc0};
    spacemouse_layout l;
    spacemouse_settings st;
    int32_t raw[6] = {511, -511, 0, 0, 0, 0};
    float out[6];
    char msg[160];
    CHECK(report_descriptor_parse(d, sizeof d, &desc, msg, sizeof msg) == 0);
    CHECK(spacemouse_layout_from_descriptor(&desc, NULL, &l, msg, sizeof msg) == 0);
    CHECK(l.full_scale[0] == 511 && l.full_scale[5] == 511 && l.button_count == 0);
    spacemouse_settings_default(&st);
    st.deadzone[0] = 0;
    st.gamma = 1;
    spacemouse_normalize(&l, &st, raw, out);
    CHECK(out[0] == 1.0f && out[2] == -1.0f); /* device +y (toward the user) is the view's -z... */
    CHECK(report_descriptor_parse(only_xyz, sizeof only_xyz, &desc, msg, sizeof msg) == 0);
    CHECK(spacemouse_layout_from_descriptor(&desc, NULL, &l, msg, sizeof msg) == -1 && strstr(msg, "no six axes"));
    CHECK(!l.from_descriptor && l.full_scale[0] == 350); /* the fixed layout instead */
}

static void normalization_by_hand(void)
{
    spacemouse_layout l;
    spacemouse_settings s;
    int32_t raw[6] = {175, 0, -350, 350, 0, -100};
    float v[6];
    spacemouse_layout_fixed(&l, NULL);
    spacemouse_settings_default(&s);
    s.deadzone[0] = s.deadzone[1] = 0;
    s.gamma = 1;
    /* device (0.5, 0, -1, 1, 0, -2/7) -> view (tx, -tz, ty, rx, -rz, ry) */
    spacemouse_normalize(&l, &s, raw, v);
    CHECK_NEAR(v[0], 0.5, 1e-6);
    CHECK_NEAR(v[1], 1.0, 1e-6);
    CHECK_NEAR(v[2], 0.0, 1e-6);
    CHECK_NEAR(v[3], 1.0, 1e-6);
    CHECK_NEAR(v[4], 2.0 / 7.0, 1e-6);
    CHECK_NEAR(v[5], 0.0, 1e-6);
    /* dead zone 0.1, rescaled: (0.5 - 0.1) / 0.9 and (2/7 - 0.1) / 0.9 */
    s.deadzone[0] = s.deadzone[1] = 0.1f;
    spacemouse_normalize(&l, &s, raw, v);
    CHECK_NEAR(v[0], 0.4 / 0.9, 1e-6);
    CHECK_NEAR(v[4], (2.0 / 7.0 - 0.1) / 0.9, 1e-6);
    CHECK_NEAR(v[1], 1.0, 1e-6);
    /* gamma 2, rotation sensitivity 2 (clamped at 1), Y inverted */
    s.gamma = 2;
    s.sensitivity[1] = 2;
    s.invert[1] = 1;
    spacemouse_normalize(&l, &s, raw, v);
    CHECK_NEAR(v[0], (0.4 / 0.9) * (0.4 / 0.9), 1e-6);
    CHECK_NEAR(v[1], -1.0, 1e-6);
    CHECK_NEAR(v[3], 1.0, 1e-6);
    CHECK_NEAR(v[4], 2 * ((2.0 / 7.0 - 0.1) / 0.9) * ((2.0 / 7.0 - 0.1) / 0.9), 1e-6);
    /* inside the dead zone: exactly 0 */
    {
        int32_t small[6] = {30, -30, 34, 0, 0, 0};
        spacemouse_normalize(&l, &s, small, v);
        CHECK(v[0] == 0 && v[1] == 0 && v[2] == 0);
    }
    /* mapping: output 0 reads the view's "up" axis; rotation off; dominant */
    spacemouse_settings_default(&s);
    s.deadzone[0] = s.deadzone[1] = 0;
    s.gamma = 1;
    s.source[0] = 1;
    s.enable[1] = 0;
    spacemouse_normalize(&l, &s, raw, v);
    CHECK_NEAR(v[0], 1.0, 1e-6);
    CHECK(v[3] == 0 && v[4] == 0 && v[5] == 0);
    s.dominant = 1;
    s.source[0] = 0;
    spacemouse_normalize(&l, &s, raw, v);
    CHECK(v[0] == 0 && v[1] == 1.0f && v[2] == 0);
    /* out of range raw values clamp */
    {
        int32_t big[6] = {2595, 0, 0, 0, 0, 0};
        spacemouse_settings_default(&s);
        spacemouse_normalize(&l, &s, big, v);
        CHECK(v[0] == 1.0f);
    }
}

static void release_centres_and_lifts(void)
{
    spacemouse_state s;
    spacemouse_state_init(&s);
    s.raw[2] = 100;
    s.buttons = 3;
    spacemouse_state_release(&s);
    CHECK(raw_is(&s, 0, 0, 0, 0, 0, 0) && s.buttons == 0);
}

const test_case spacemouse_tests[] = {
    {"spacemouse_model_table_and_interface_match", model_table_and_interface_match},
    {"spacemouse_spacenavigator_split_reports_replayed", spacenavigator_split_reports_replayed},
    {"spacemouse_wireless_combined_report_replayed", spacemouse_wireless_combined_report_replayed},
    {"spacemouse_malformed_reports_ignored_and_counted", malformed_reports_ignored_and_counted},
    {"spacemouse_descriptor_full_scale_and_missing_axes", descriptor_full_scale_and_missing_axes},
    {"spacemouse_normalization_by_hand", normalization_by_hand},
    {"spacemouse_release_centres_and_lifts", release_centres_and_lifts},
    {NULL, NULL},
};
