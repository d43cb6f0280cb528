/* libFuzzer target: the HID report descriptor parser
 * (demo/devices/report_descriptor.c) on arbitrary bytes, then the pen and
 * 3D-mouse layouts found in whatever it accepted. Checks what must hold of
 * every accepted descriptor: items inside their reports, collections
 * linked inside the table, a message for every rejection. */
#include "pen.h"
#include "spacemouse.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static report_descriptor d;
    uint8_t *buf = malloc(size ? size : 1), mode[PEN_MODE_REPORT_MAX];
    char msg[160];
    uint32_t i;
    if (!buf) return 0;
    if (size) memcpy(buf, data, size);
    msg[0] = 0;
    if (report_descriptor_parse(buf, size, &d, msg, sizeof msg) == 0) {
        pen_layout pl;
        spacemouse_layout sl;
        for (i = 0; i < d.item_count; i++) {
            const report_item *it = &d.items[i];
            if (it->kind > REPORT_FEATURE) abort();
            if ((uint64_t)it->bit_offset + (uint64_t)it->bit_size * it->count > d.report_bits[it->kind][it->report_id]) abort();
            if (it->collection >= (int)d.collection_count || it->usage_count > REPORT_ITEM_USAGES) abort();
            if (report_length(&d, it->kind, it->report_id) > REPORT_MAX_BYTES + 1) abort();
        }
        for (i = 0; i < d.collection_count; i++)
            if (d.collections[i].parent >= (int)i) abort(); /* parents come first: no cycles */
        if (pen_layout_from_descriptor(&d, &pl, msg, sizeof msg) == 0) {
            if (pen_mode_report(&pl, mode, sizeof mode) > sizeof mode) abort();
        } else if (!msg[0]) {
            abort();
        }
        spacemouse_layout_from_descriptor(&d, NULL, &sl, msg, sizeof msg);
        for (i = 0; i < SPACEMOUSE_AXES; i++)
            if (!(sl.full_scale[i] > 0)) abort();
    } else if (!msg[0]) {
        abort(); /* every rejection says why */
    }
    free(buf);
    return 0;
}
