/* libFuzzer target: 3D-mouse reports (demo/devices/spacemouse.c) through
 * each fixed layout and the layout of a descriptor in the input (see
 * device_input.h; selector % 4: 0 unknown model, 1 split, 2 combined, 3 the
 * descriptor's), then the normalisation, whose axes must stay in [-1, 1]. */
#include "device_input.h"
#include "spacemouse.h"

#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static report_descriptor d;
    device_input in;
    spacemouse_layout l;
    spacemouse_model m = {0x256f, 0, "fuzz", 0, 2};
    spacemouse_state s;
    spacemouse_settings st;
    uint8_t sel, *desc, *rep;
    size_t n, len;
    float out[SPACEMOUSE_AXES];
    int i;
    desc = device_input_begin(&in, data, size, &sel, &n);
    m.style = (uint8_t)(sel % 4 < 3 ? sel % 4 : 0);
    spacemouse_layout_fixed(&l, sel % 4 ? &m : NULL);
    if (sel % 4 == 3 && report_descriptor_parse(desc, n, &d, NULL, 0) == 0) spacemouse_layout_from_descriptor(&d, &m, &l, NULL, 0);
    spacemouse_state_init(&s);
    spacemouse_settings_default(&st);
    st.gamma = 1 + (float)(sel >> 4) / 8.0f;
    st.dominant = (sel >> 2) & 1;
    st.deadzone[1] = (float)((sel >> 3) & 1) * 0.5f;
    while ((rep = device_input_next(&in, &len)) != NULL) {
        uint32_t before = s.malformed;
        int r = spacemouse_parse(&l, &s, rep, len);
        if ((r < 0) != (s.malformed == before + 1)) abort();
        spacemouse_normalize(&l, &st, s.raw, out);
        for (i = 0; i < SPACEMOUSE_AXES; i++)
            if (!(out[i] >= -1 && out[i] <= 1)) abort();
        free(rep);
    }
    free(desc);
    return 0;
}
