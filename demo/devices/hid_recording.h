/*
 * Recorded HID streams in the text format of hid-recorder (hid-tools),
 * the format the project's fixtures are written in and a developer with a
 * device records with `hid-recorder /dev/hidrawN > stream.hid`:
 *
 *   # comment
 *   N: 3Dconnexion SpaceNavigator          the device's name
 *   P: usb-0000:00:14.0-1/input0           its physical path
 *   I: 3 046d c626                         bus, vendor and product id (hex)
 *   R: 217 05 01 09 08 a1 01 ...           the report descriptor: byte count, bytes (hex)
 *   D: 0                                   the device the next lines belong to
 *   E: 0.008000 7 01 00 00 e2 ff 00 00     a report: seconds.microseconds, byte count, bytes
 *
 * Read one line at a time from a buffer; every malformed line is an error
 * naming its line number and what was wrong. Pure C99, no allocation.
 */
#ifndef HAIR_DEVICES_HID_RECORDING_H
#define HAIR_DEVICES_HID_RECORDING_H

#include <stddef.h>
#include <stdint.h>

#define RECORDING_MAX_BYTES 4096 /* a descriptor or a report */
#define RECORDING_MAX_TEXT 256

typedef struct recording_line {
    char kind;              /* 'R', 'E', 'N', 'P', 'I' or 'D' */
    uint32_t line;          /* 1-based */
    const uint8_t *bytes;   /* R, E: the reader's buffer, valid until the next call */
    size_t len;
    double time;            /* E: seconds from the start of the recording */
    uint16_t bus, vendor, product; /* I */
    uint32_t device;        /* D */
    const char *text;       /* N, P: NUL-terminated, at most RECORDING_MAX_TEXT - 1 characters */
} recording_line;

typedef struct recording_reader {
    const char *text;
    size_t len, pos;
    uint32_t line;
    double last_time;
    uint8_t bytes[RECORDING_MAX_BYTES];
    char str[RECORDING_MAX_TEXT];
    char msg[160];          /* the error of the last call that returned -1 */
} recording_reader;

void recording_reader_init(recording_reader *r, const char *text, size_t len);
/* The next line that says something (blank lines and comments skipped).
 * Returns 1 with *out, 0 at the end, -1 with r->msg ("line 7: E: the
 * count says 7 bytes, the line holds 6"). Event times must not go back. */
int recording_next(recording_reader *r, recording_line *out);

#endif
