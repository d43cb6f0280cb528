/*
 * Device settings as preference lines: written and read back unchanged,
 * every kind of wrong line rejected by key and value with the setting
 * left as it was, and lines that are not device settings passed over.
 */
#include "device_tests.h"

#include "device_settings.h"

static int set(device_settings *s, const char *line, char *msg, size_t cap)
{
    return device_settings_parse_line(s, line, strlen(line), msg, cap);
}

static void written_settings_read_back_unchanged(void)
{
    device_settings a, b;
    char buf[2048], *line, *next;
    size_t n;
    device_settings_default(&a);
    a.spacemouse.deadzone[0] = 0.0612345f;
    a.spacemouse.gamma = 2.25f;
    a.spacemouse.source[1] = 2;
    a.spacemouse.source[2] = 1;
    a.spacemouse.invert[4] = 1;
    a.spacemouse.dominant = 1;
    a.spacemouse_buttons[2] = SPACEMOUSE_ACTION_UNDO;
    a.pen.curve[1] = 0.3f;
    a.pen.threshold = 0.05f;
    a.pen.scale_radius = 0;
    a.pen.radius_min = 0.4f;
    a.pen.barrel_action[1] = PEN_ACTION_PAN;
    a.pen.position = PEN_POSITION_TABLET;
    n = device_settings_format(&a, buf, sizeof buf);
    CHECK(n > 0 && n < sizeof buf && buf[n] == 0);
    CHECK(device_settings_format(&a, buf, 10) == n); /* too small: says how much */
    device_settings_format(&a, buf, sizeof buf);
    CHECK(strstr(buf, "spacemouse.deadzone = 0.0612345 0.06\n") != NULL);
    CHECK(strstr(buf, "spacemouse.axes = tx tz ty rx ry rz\n") != NULL);
    CHECK(strstr(buf, "spacemouse.buttons = toggle-edit reset-view undo none\n") != NULL);
    CHECK(strstr(buf, "pen.barrel = orbit pan\n") != NULL && strstr(buf, "pen.position = tablet\n") != NULL);
    device_settings_default(&b);
    for (line = buf; *line; line = next) {
        char msg[160];
        next = strchr(line, '\n');
        CHECK(next != NULL);
        *next++ = 0;
        CHECK_MSG(set(&b, line, msg, sizeof msg) == 1, "'%s': %s", line, msg);
    }
    CHECK(!memcmp(&a, &b, sizeof a));
}

typedef struct bad_setting {
    const char *line, *message;
} bad_setting;

static void wrong_lines_name_key_and_value(void)
{
    static const bad_setting cases[] = {
        {"spacemouse.gamma = 7", "spacemouse.gamma: '7' is not in 1..3"},
        {"spacemouse.gamma = nan", "spacemouse.gamma: 'nan' is not a number"},
        {"spacemouse.gamma = 1.5x", "spacemouse.gamma: '1.5x' is not a number"},
        {"spacemouse.deadzone = 0.1", "spacemouse.deadzone: takes 2 values, the line has 1"},
        {"spacemouse.deadzone = 0.1 0.1 0.1", "spacemouse.deadzone: has more values than it takes"},
        {"spacemouse.invert = 0 0 2 0 0 0", "spacemouse.invert: '2' is not 0 or 1"},
        {"spacemouse.axes = tx ty tz rx ry yaw", "spacemouse.axes: 'yaw' is not one of the names"},
        {"pen.barrel = orbit jump", "pen.barrel: 'jump' is not one of the names"},
        {"pen.colour = 1", "pen.colour: is not a device setting"},
        {"pen.curve", "pen.curve: has no '= value'"},
        {"pen.threshold = -0.1", "pen.threshold: '-0.1' is not in 0..0.5"},
    };
    device_settings s, before;
    char msg[160];
    size_t i;
    device_settings_default(&s);
    before = s;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        CHECK_MSG(set(&s, cases[i].line, msg, sizeof msg) == -1, "'%s' accepted", cases[i].line);
        CHECK_MSG(strstr(msg, cases[i].message) != NULL, "'%s' -> '%s'", cases[i].line, msg);
        CHECK_MSG(!memcmp(&s, &before, sizeof s), "'%s' changed a setting", cases[i].line);
    }
}

static void other_lines_are_not_ours(void)
{
    device_settings s, before;
    char msg[160];
    device_settings_default(&s);
    before = s;
    CHECK(set(&s, "", msg, sizeof msg) == 0);
    CHECK(set(&s, "   # pen.curve = 1 1 1 1", msg, sizeof msg) == 0);
    CHECK(set(&s, "render.alpha = 0.5", msg, sizeof msg) == 0);
    CHECK(set(&s, "penalty = 3", msg, sizeof msg) == 0);
    CHECK(device_settings_parse_line(&s, NULL, 0, msg, sizeof msg) == 0);
    CHECK(!memcmp(&s, &before, sizeof s));
    CHECK(set(&s, "\tpen.position=cursor \r\n", msg, sizeof msg) == 1 && s.pen.position == PEN_POSITION_CURSOR);
}

const test_case device_settings_tests[] = {
    {"settings_written_read_back_unchanged", written_settings_read_back_unchanged},
    {"settings_wrong_lines_name_key_and_value", wrong_lines_name_key_and_value},
    {"settings_other_lines_are_not_ours", other_lines_are_not_ours},
    {NULL, NULL},
};
