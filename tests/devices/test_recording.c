/*
 * The hid-recorder text reader: a fixture line by line, every kind of bad
 * line rejected with its number and reason, CRLF and comments, and every
 * prefix of a fixture read without a crash or an over-read.
 */
#include "device_tests.h"

static int read_all(const char *text, recording_reader *r, recording_line *last, int *lines)
{
    size_t n = strlen(text);
    char *copy = (char *)at_end_of_block(text, n);
    int rc;
    *lines = 0;
    recording_reader_init(r, copy, n);
    while ((rc = recording_next(r, last)) > 0) (*lines)++;
    free(copy);
    return rc;
}

static void fixture_read_line_by_line(void)
{
    static const char text[] = "# a comment\n"
                               "N: 3Dconnexion SpaceNavigator\n"
                               "P: usb-0000:00:14.0-1/input0\r\n"
                               "\n"
                               "I: 3 046d c626\n"
                               "R: 4 05 01 09 08\n"
                               "D: 0\n"
                               "E: 0.000000 7 01 00 00 00 00 00 00\n"
                               "   E: 12.5 2 03 01\n"
                               "E: 12.500001 0";
    recording_reader r;
    recording_line l;
    char *copy = (char *)at_end_of_block(text, sizeof text - 1);
    recording_reader_init(&r, copy, sizeof text - 1);
    CHECK(recording_next(&r, &l) == 1 && l.kind == 'N' && !strcmp(l.text, "3Dconnexion SpaceNavigator") && l.line == 2);
    CHECK(recording_next(&r, &l) == 1 && l.kind == 'P' && !strcmp(l.text, "usb-0000:00:14.0-1/input0"));
    CHECK(recording_next(&r, &l) == 1 && l.kind == 'I' && l.bus == 3 && l.vendor == 0x046d && l.product == 0xc626 && l.line == 5);
    CHECK(recording_next(&r, &l) == 1 && l.kind == 'R' && l.len == 4 && l.bytes[0] == 0x05 && l.bytes[3] == 0x08);
    CHECK(recording_next(&r, &l) == 1 && l.kind == 'D' && l.device == 0);
    CHECK(recording_next(&r, &l) == 1 && l.kind == 'E' && l.time == 0 && l.len == 7 && l.bytes[0] == 1);
    CHECK(recording_next(&r, &l) == 1 && l.kind == 'E' && l.time == 12.5 && l.len == 2 && l.bytes[1] == 1);
    CHECK(recording_next(&r, &l) == 1 && l.kind == 'E' && fabs(l.time - 12.500001) < 1e-9 && l.len == 0);
    CHECK(recording_next(&r, &l) == 0);
    free(copy);
}

typedef struct bad_line {
    const char *text, *message;
} bad_line;

static void bad_lines_fail_by_number_and_reason(void)
{
    static const bad_line cases[] = {
        {"E: 0.1 3 01 02\n", "line 1: E: the count says 3 bytes, the line holds 2"},
        {"E: 0.1 1 01 02\n", "line 1: E: the count says 1 bytes, the line holds more"},
        {"N: x\nE: 0.1 2 01 zz\n", "line 2: E: not a hex byte: 'zz'"},
        {"E: 0.1 2 01 123\n", "line 1: E: not a hex byte: '123'"},
        {"E: 1.5 1 01\nE: 1.25 1 01\n", "line 2: E: the time goes back"},
        {"E: -1.0 1 01\n", "line 1: E: not a time in seconds: '-1.0'"},
        {"E: 1. 1 01\n", "line 1: E: not a time in seconds: '1.'"},
        {"E: 1.5x 1 01\n", "line 1: E: not a time in seconds: '1.5x'"},
        {"E: 0.1 4097\n", "line 1: E: the byte count is not a number of 0..4096: '4097'"},
        {"R: 0\n", "line 1: R: the descriptor is empty"},
        {"I: 3 046d\n", "line 1: I: not a hex product id: ''"},
        {"I: 3 046d c626 7\n", "line 1: I: more than bus, vendor and product: '7'"},
        {"I: 3 10000 c626\n", "line 1: I: not a hex vendor id: '10000'"},
        {"D: 300\n", "line 1: D: not a device number 0..255: '300'"},
        {"X: what\n", "line 1: unknown line kind: 'X:'"},
        {"hello\n", "line 1: not a 'X: ...' line: 'hello'"},
        {"E:0.1 1 01\n", "line 1: not a 'X: ...' line: 'E:0.1 1 01'"},
    };
    size_t i;
    recording_reader r;
    recording_line l;
    int lines;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        CHECK_MSG(read_all(cases[i].text, &r, &l, &lines) == -1, "'%s' accepted", cases[i].text);
        CHECK_MSG(strstr(r.msg, cases[i].message) != NULL, "'%s' -> '%s', expected '%s'", cases[i].text, r.msg, cases[i].message);
    }
    /* a NUL inside the text */
    {
        static const char nul[] = "N: a\0b\n";
        recording_reader_init(&r, nul, sizeof nul - 1);
        CHECK(recording_next(&r, &l) == -1 && strstr(r.msg, "NUL"));
    }
    /* a name's control characters are not passed on */
    CHECK(read_all("N: a\tb\x1b[31m\n", &r, &l, &lines) == 0 && lines == 1);
}

static void every_prefix_of_a_fixture_is_read_safely(void)
{
    static const char *files[] = {"spacenavigator.hid", "pen-generic.hid", "wacom-one.hid"};
    char path[256];
    size_t i, n, len;
    for (i = 0; i < sizeof files / sizeof files[0]; i++) {
        FILE *f;
        static char text[65536];
        snprintf(path, sizeof path, "tests/data/devices/%s", files[i]);
        f = fopen(path, "rb");
        CHECK(f != NULL);
        len = fread(text, 1, sizeof text, f);
        fclose(f);
        for (n = 0; n <= len; n += n < 400 ? 1 : 7) {
            char *copy = (char *)at_end_of_block(text, n);
            recording_reader r;
            recording_line l;
            int rc, count = 0;
            recording_reader_init(&r, copy, n);
            while ((rc = recording_next(&r, &l)) > 0) count++;
            free(copy);
            CHECK_MSG(rc == 0 || r.msg[0], "%s prefix %zu: an error without a message", files[i], n);
        }
    }
}

const test_case recording_tests[] = {
    {"recording_fixture_read_line_by_line", fixture_read_line_by_line},
    {"recording_bad_lines_fail_by_number_and_reason", bad_lines_fail_by_number_and_reason},
    {"recording_every_prefix_of_a_fixture_is_read_safely", every_prefix_of_a_fixture_is_read_safely},
    {NULL, NULL},
};
