/*
 * Pen strokes: the pressure Bezier at hand-computed points, strength and
 * radius factors, the stroke edges of the generic pen fixture, the
 * threshold with its hysteresis, and a device lost mid-stroke.
 */
#include "device_tests.h"

#include "pen_stroke.h"

static report_descriptor desc;

static void pressure_curve_by_hand(void)
{
    static const float linear[4] = {0, 0, 1, 1}, soft[4] = {0, 1, 0, 1}, firm[4] = {1, 0, 1, 0};
    float p;
    for (p = 0; p <= 1.0f; p += 0.125f) CHECK_NEAR(pen_pressure_curve(linear, p), p, 1e-6);
    /* (0,1) (0,1): x = t^3, y = 1 - (1-t)^3; p = 1/8 -> t = 1/2 -> 7/8 */
    CHECK_NEAR(pen_pressure_curve(soft, 0.125f), 0.875, 1e-6);
    CHECK_NEAR(pen_pressure_curve(soft, 0.008f), 1 - 0.8 * 0.8 * 0.8, 1e-6); /* t = 0.2 */
    /* (1,0) (1,0): x = 1 - (1-t)^3, y = t^3; p = 7/8 -> 1/8 */
    CHECK_NEAR(pen_pressure_curve(firm, 0.875f), 0.125, 1e-6);
    CHECK(pen_pressure_curve(soft, 0) == 0 && pen_pressure_curve(soft, 1) == 1);
    CHECK(pen_pressure_curve(soft, -3) == 0 && pen_pressure_curve(soft, 7) == 1);
    CHECK(pen_pressure_curve(soft, (float)NAN) == 0);
}

static void strength_and_radius_factors(void)
{
    pen_settings s;
    pen_settings_default(&s);
    s.strength_min = 0.1f;
    s.radius_min = 0.25f;
    CHECK_NEAR(pen_strength(&s, 0.5f), 0.55, 1e-6);
    CHECK_NEAR(pen_strength(&s, 0), 0.1, 1e-6);
    CHECK_NEAR(pen_radius(&s, 1), 1.0, 1e-6);
    CHECK_NEAR(pen_radius(&s, 0.5f), 0.625, 1e-6);
    s.scale_strength = s.scale_radius = 0;
    CHECK(pen_strength(&s, 0.2f) == 1 && pen_radius(&s, 0.2f) == 1);
}

static void stroke_edges_of_the_generic_pen(void)
{
    static fixture f;
    pen_layout l;
    pen_sample s;
    pen_settings set;
    pen_tracker t;
    pen_event ev[2];
    int n;
    size_t i;
    static const int phases[][2] = {{PEN_PHASE_HOVER, -1}, {PEN_PHASE_DOWN, -1}, {PEN_PHASE_MOVE, -1}, {PEN_PHASE_MOVE, -1},
                                    {PEN_PHASE_UP, -1}, {PEN_PHASE_HOVER, -1}, {PEN_PHASE_DOWN, -1}, {-1, -1},
                                    {-1, -1}, {PEN_PHASE_UP, PEN_PHASE_LEAVE}};
    char msg[160];
    CHECK(fixture_load("pen-generic.hid", &f) == 0 && f.event_count == 10);
    CHECK(report_descriptor_parse(f.descriptor, f.descriptor_len, &desc, msg, sizeof msg) == 0);
    CHECK(pen_layout_from_descriptor(&desc, &l, msg, sizeof msg) == 0);
    pen_settings_default(&set);
    pen_tracker_init(&t);
    memset(&s, 0, sizeof s);
    for (i = 0; i < f.event_count; i++) {
        int expect = (phases[i][0] >= 0) + (phases[i][1] >= 0);
        if (pen_parse(&l, f.events[i].bytes, f.events[i].len, &s) != 1) {
            CHECK_MSG(expect == 0, "event %zu: no sample", i);
            continue;
        }
        n = pen_tracker_feed(&t, &set, l.caps, &s, ev);
        CHECK_MSG(n == expect, "event %zu: %d events, expected %d", i, n, expect);
        CHECK_MSG(ev[0].phase == phases[i][0], "event %zu: phase %d", i, ev[0].phase);
        if (n == 2) CHECK(ev[1].phase == phases[i][1]);
        if (i == 1) CHECK(fabsf(ev[0].pressure - 1024.0f / 4095) < 1e-6f && ev[0].peak == ev[0].pressure && (ev[0].flags & PEN_TIP));
        if (i == 2) CHECK(fabsf(ev[0].peak - 2048.0f / 4095) < 1e-6f && ev[0].x == s.x);
        if (i == 3) CHECK(ev[0].pressed == PEN_BARREL && ev[0].released == 0);
        if (i == 4) CHECK(ev[0].released == PEN_BARREL && ev[0].pressure == 0 && !(ev[0].flags & PEN_TIP));
        if (i == 6) CHECK((ev[0].flags & PEN_ERASER) && ev[0].pressure == 1 && ev[0].peak == 1); /* a new stroke's peak */
    }
    /* out of range stays quiet */
    CHECK(pen_tracker_feed(&t, &set, l.caps, &s, ev) == 0);
}

static void threshold_with_hysteresis(void)
{
    pen_settings set;
    pen_tracker t;
    pen_sample s;
    pen_event ev[2];
    pen_settings_default(&set);
    set.threshold = 0.3f;
    pen_tracker_init(&t);
    memset(&s, 0, sizeof s);
    s.flags = PEN_IN_RANGE | PEN_TIP;
    s.pressure = 0.25f; /* the device says touching, below the threshold */
    CHECK(pen_tracker_feed(&t, &set, PEN_CAN_PRESSURE, &s, ev) == 1 && ev[0].phase == PEN_PHASE_HOVER && !(ev[0].flags & PEN_TIP));
    s.pressure = 0.5f; /* (0.5 - 0.3) / 0.7 */
    CHECK(pen_tracker_feed(&t, &set, PEN_CAN_PRESSURE, &s, ev) == 1 && ev[0].phase == PEN_PHASE_DOWN);
    CHECK_NEAR(ev[0].pressure, 0.2 / 0.7, 1e-6);
    s.pressure = 0.24f; /* above 0.75 x 0.3: still down, pressure 0 */
    CHECK(pen_tracker_feed(&t, &set, PEN_CAN_PRESSURE, &s, ev) == 1 && ev[0].phase == PEN_PHASE_MOVE && ev[0].pressure == 0);
    CHECK_NEAR(ev[0].peak, 0.2 / 0.7, 1e-6);
    s.pressure = 0.2f;
    CHECK(pen_tracker_feed(&t, &set, PEN_CAN_PRESSURE, &s, ev) == 1 && ev[0].phase == PEN_PHASE_UP);
    /* a pen without pressure touches at full pressure */
    pen_tracker_init(&t);
    set.threshold = 0;
    CHECK(pen_tracker_feed(&t, &set, PEN_CAN_TIP_SWITCH, &s, ev) == 1 && ev[0].phase == PEN_PHASE_DOWN && ev[0].pressure == 1);
}

static void device_lost_mid_stroke_ends_it(void)
{
    pen_settings set;
    pen_tracker t;
    pen_sample s;
    pen_event ev[2];
    pen_settings_default(&set);
    pen_tracker_init(&t);
    CHECK(pen_tracker_lost(&t, ev) == 0);
    memset(&s, 0, sizeof s);
    s.flags = PEN_IN_RANGE | PEN_TIP | PEN_BARREL;
    s.pressure = 0.7f;
    s.x = 0.3f;
    CHECK(pen_tracker_feed(&t, &set, PEN_CAN_PRESSURE, &s, ev) == 1 && ev[0].phase == PEN_PHASE_DOWN && ev[0].pressed == PEN_BARREL);
    CHECK(pen_tracker_lost(&t, ev) == 2);
    CHECK(ev[0].phase == PEN_PHASE_UP && ev[1].phase == PEN_PHASE_LEAVE && ev[0].released == PEN_BARREL);
    CHECK(ev[0].x == 0.3f && fabsf(ev[0].peak - 0.7f) < 1e-6f);
    CHECK(pen_tracker_lost(&t, ev) == 0);
}

const test_case pen_stroke_tests[] = {
    {"pen_stroke_pressure_curve_by_hand", pressure_curve_by_hand},
    {"pen_stroke_strength_and_radius_factors", strength_and_radius_factors},
    {"pen_stroke_edges_of_the_generic_pen", stroke_edges_of_the_generic_pen},
    {"pen_stroke_threshold_with_hysteresis", threshold_with_hysteresis},
    {"pen_stroke_device_lost_mid_stroke_ends_it", device_lost_mid_stroke_ends_it},
    {NULL, NULL},
};
