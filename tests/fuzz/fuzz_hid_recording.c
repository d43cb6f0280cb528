/* libFuzzer target: the hid-recorder text reader
 * (demo/devices/hid_recording.c) on arbitrary text, and what it reads fed
 * on: each descriptor to the descriptor parser and the pen and 3D-mouse
 * layouts, each report to both report parsers. */
#include "hid_recording.h"
#include "pen.h"
#include "spacemouse.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static report_descriptor d;
    static recording_reader r;
    char *text = malloc(size ? size : 1);
    recording_line l;
    pen_layout pl;
    spacemouse_layout sl;
    spacemouse_state ss;
    pen_sample ps;
    int rc, have_pen = 0;
    if (!text) return 0;
    if (size) memcpy(text, data, size);
    spacemouse_layout_fixed(&sl, NULL);
    spacemouse_state_init(&ss);
    memset(&ps, 0, sizeof ps);
    recording_reader_init(&r, text, size);
    while ((rc = recording_next(&r, &l)) > 0) {
        if (l.kind == 'R' && report_descriptor_parse(l.bytes, l.len, &d, NULL, 0) == 0) {
            have_pen = pen_layout_from_descriptor(&d, &pl, NULL, 0) == 0;
            spacemouse_layout_from_descriptor(&d, NULL, &sl, NULL, 0);
        }
        if (l.kind == 'E') {
            spacemouse_parse(&sl, &ss, l.bytes, l.len);
            if (have_pen) pen_parse(&pl, l.bytes, l.len, &ps);
        }
        if ((l.kind == 'R' || l.kind == 'E') && l.len > RECORDING_MAX_BYTES) abort();
    }
    if (rc < 0 && !r.msg[0]) abort(); /* every error says which line */
    free(text);
    return 0;
}
