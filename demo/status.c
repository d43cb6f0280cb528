/*
 * The bottom layer of the demo: its clock and the status line. Every other
 * part (actions, rendering, collision, files, script, panels) reports
 * through app_status and times itself with app_now; this file calls none
 * of them.
 */
#include "app.h"
#include "../common/timing.h"

#include <stdarg.h>
#include <stdio.h>

double app_now(void)
{
    return timing_now();
}

void app_status(app *a, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(a->status, sizeof a->status, fmt, ap);
    va_end(ap);
    if (a->headless) fprintf(stderr, "hair-demo: %s\n", a->status);
}
