/* libFuzzer target: pen reports (demo/devices/pen.c) through the layout
 * of a descriptor in the input or the Wacom fixed protocol (see
 * device_input.h; selector bit 0), and the stroke tracker
 * (pen_stroke.c). Samples must stay in range and strokes well formed:
 * every UP follows a DOWN, no MOVE outside a stroke. */
#include "device_input.h"
#include "pen_stroke.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static report_descriptor d;
    device_input in;
    pen_layout l;
    pen_sample s;
    pen_settings st;
    pen_tracker t;
    pen_event ev[2];
    uint8_t sel, *desc, *rep;
    size_t n, len;
    int down = 0, k, e;
    desc = device_input_begin(&in, data, size, &sel, &n);
    if (sel & 1) {
        pen_layout_wacom(pen_wacom_model_find(PEN_VENDOR_WACOM, 0x037a), &l);
    } else if (report_descriptor_parse(desc, n, &d, NULL, 0) != 0 || pen_layout_from_descriptor(&d, &l, NULL, 0) != 0) {
        free(desc);
        return 0;
    }
    memset(&s, 0, sizeof s);
    pen_settings_default(&st);
    st.threshold = (float)((sel >> 1) & 3) * 0.15f;
    st.curve[0] = (float)((sel >> 3) & 1);
    st.curve[1] = (float)((sel >> 4) & 1);
    pen_tracker_init(&t);
    while ((rep = device_input_next(&in, &len)) != NULL) {
        if (pen_parse(&l, rep, len, &s) == 1) {
            if (!(s.x >= 0 && s.x <= 1 && s.y >= 0 && s.y <= 1 && s.pressure >= 0 && s.pressure <= 1)) abort();
            if (!(s.tilt_x >= -1.5708f && s.tilt_x <= 1.5708f && s.tilt_y >= -1.5708f && s.tilt_y <= 1.5708f)) abort();
            k = pen_tracker_feed(&t, &st, l.caps, &s, ev);
            for (e = 0; e < k; e++) {
                if (ev[e].phase == PEN_PHASE_DOWN && down) abort();
                if ((ev[e].phase == PEN_PHASE_MOVE || ev[e].phase == PEN_PHASE_UP) && !down) abort();
                if (!(ev[e].pressure >= 0 && ev[e].pressure <= 1 && ev[e].peak >= ev[e].pressure)) abort();
                if (ev[e].phase == PEN_PHASE_DOWN) down = 1;
                if (ev[e].phase == PEN_PHASE_UP) down = 0;
            }
        }
        free(rep);
    }
    k = pen_tracker_lost(&t, ev);
    if (down && (k < 1 || ev[0].phase != PEN_PHASE_UP)) abort();
    free(desc);
    return 0;
}
