#include "error_ramp.h"

#include <string.h>

void error_ramp(float rel, float rgb[3])
{
    static const float stops[4][4] = {{0.01f, 0.15f, 0.35f, 0.85f}, {0.025f, 0.1f, 0.65f, 0.2f}, {0.04f, 0.85f, 0.75f, 0.1f}, {0.06f, 0.85f, 0.1f, 0.05f}};
    int i, k;
    if (!(rel > stops[0][0])) { /* NaN too */
        memcpy(rgb, stops[0] + 1, 3 * sizeof(float));
        return;
    }
    for (i = 0; i < 3; i++)
        if (rel <= stops[i + 1][0]) {
            float t = (rel - stops[i][0]) / (stops[i + 1][0] - stops[i][0]);
            for (k = 0; k < 3; k++) rgb[k] = stops[i][1 + k] + t * (stops[i + 1][1 + k] - stops[i][1 + k]);
            return;
        }
    memcpy(rgb, stops[3] + 1, 3 * sizeof(float));
}
