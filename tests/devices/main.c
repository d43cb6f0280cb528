/*
 * The device layer's tests (demo/devices: HID report descriptors, 3D-mouse
 * and pen reports, recorded streams, strokes, settings): replays of the
 * fixtures in tests/data/devices with the events each report must give,
 * hand-computed cases of every formula, and malformed and truncated input.
 * Prints one line per failure and "N passed, N failed" last; an argument
 * runs only the tests whose name contains it.
 */
#include "device_tests.h"

#include <stdarg.h>

int test__failed;
static const char *current;

void test__fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    test__failed = 1;
    fprintf(stderr, "FAIL %s (%s:%d): ", current, file, line);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n");
}

extern const test_case report_descriptor_tests[], spacemouse_tests[], pen_tests[], pen_stroke_tests[], recording_tests[],
    device_settings_tests[];

int main(int argc, char **argv)
{
    const test_case *suites[] = {report_descriptor_tests, spacemouse_tests, pen_tests, pen_stroke_tests, recording_tests,
                                 device_settings_tests, NULL};
    const char *filter = argc > 1 ? argv[1] : NULL;
    int passed = 0, failed = 0, i, j;
    for (i = 0; suites[i]; i++)
        for (j = 0; suites[i][j].name; j++) {
            if (filter && !strstr(suites[i][j].name, filter)) continue;
            current = suites[i][j].name;
            test__failed = 0;
            suites[i][j].fn();
            if (test__failed) failed++;
            else passed++;
        }
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
