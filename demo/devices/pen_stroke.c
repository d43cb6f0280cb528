/*
 * Pen strokes (see pen_stroke.h): the pressure curve and the stroke edges.
 */
#include "pen_stroke.h"

#include <string.h>

#define BUTTONS (PEN_BARREL | PEN_BARREL2)
/* a touch found by the threshold lifts below this share of it, so a
 * pressure hovering at the threshold does not flicker */
#define RELEASE_SHARE 0.75f

void pen_settings_default(pen_settings *s)
{
    memset(s, 0, sizeof *s);
    s->curve[2] = s->curve[3] = 1;
    s->strength_min = 0.1f;
    s->radius_min = 0.25f;
    s->scale_strength = s->scale_radius = 1;
    s->barrel_action[0] = PEN_ACTION_ORBIT;
    s->barrel_action[1] = PEN_ACTION_UNDO;
    s->position = PEN_POSITION_AUTO;
}

static float clamp01(float v)
{
    return v > 0 ? (v < 1 ? v : 1) : 0; /* NaN to 0 */
}

static double bezier(double a, double b, double t)
{
    double u = 1 - t;
    return 3 * u * u * t * a + 3 * u * t * t * b + t * t * t;
}

float pen_pressure_curve(const float curve[4], float p)
{
    double x1 = clamp01(curve[0]), y1 = clamp01(curve[1]), x2 = clamp01(curve[2]), y2 = clamp01(curve[3]);
    double lo = 0, hi = 1, t = 0.5;
    int i;
    p = clamp01(p);
    if (p <= 0) return 0;
    if (p >= 1) return 1;
    for (i = 0; i < 40; i++) { /* x(t) is monotonic: bisect to 1e-12 */
        t = 0.5 * (lo + hi);
        if (bezier(x1, x2, t) < p) lo = t;
        else hi = t;
    }
    return clamp01((float)bezier(y1, y2, 0.5 * (lo + hi)));
}

float pen_strength(const pen_settings *s, float pressure)
{
    float m = clamp01(s->strength_min);
    return s->scale_strength ? m + (1 - m) * clamp01(pressure) : 1.0f;
}

float pen_radius(const pen_settings *s, float pressure)
{
    float m = clamp01(s->radius_min);
    return s->scale_radius ? m + (1 - m) * clamp01(pressure) : 1.0f;
}

void pen_tracker_init(pen_tracker *t)
{
    memset(t, 0, sizeof *t);
}

static void fill(pen_event *e, int32_t phase, const pen_sample *in, float pressure, float peak)
{
    memset(e, 0, sizeof *e);
    e->phase = phase;
    e->x = in->x;
    e->y = in->y;
    e->pressure = pressure;
    e->peak = peak;
    e->tilt_x = in->tilt_x;
    e->tilt_y = in->tilt_y;
    e->flags = in->flags;
}

int pen_tracker_feed(pen_tracker *t, const pen_settings *s, uint32_t caps, const pen_sample *in, pen_event out[2])
{
    int n = 0, i, touching, in_range = (in->flags & PEN_IN_RANGE) != 0;
    float raw = caps & PEN_CAN_PRESSURE ? clamp01(in->pressure) : 1.0f, thr = clamp01(s->threshold), p;
    uint32_t buttons = in_range ? in->flags & BUTTONS : 0;
    touching = in_range && (in->flags & PEN_TIP) != 0;
    if (touching && thr > 0) touching = raw >= (t->down ? thr * RELEASE_SHARE : thr);
    /* pressure above the threshold, rescaled so a touch starts from 0 */
    p = touching ? pen_pressure_curve(s->curve, thr > 0 ? clamp01((raw - thr) / (1 - thr)) : raw) : 0;
    if (!in_range && !t->in_range) return 0;
    if (touching) {
        if (!t->down) t->peak = 0;
        if (p > t->peak) t->peak = p;
        fill(&out[n++], t->down ? PEN_PHASE_MOVE : PEN_PHASE_DOWN, in, p, t->peak);
    } else if (t->down) {
        fill(&out[n++], PEN_PHASE_UP, in, 0, t->peak);
    } else if (in_range) {
        fill(&out[n++], PEN_PHASE_HOVER, in, 0, 0);
    }
    if (!in_range) fill(&out[n++], PEN_PHASE_LEAVE, in, 0, 0);
    for (i = 0; i < n; i++) out[i].flags = touching ? out[i].flags | PEN_TIP : out[i].flags & ~PEN_TIP;
    out[0].pressed = buttons & ~t->buttons;
    out[0].released = t->buttons & ~buttons;
    t->buttons = buttons;
    t->down = touching;
    t->in_range = in_range;
    t->last = *in;
    return n;
}

int pen_tracker_lost(pen_tracker *t, pen_event out[2])
{
    pen_sample gone = t->last;
    pen_settings s;
    gone.flags = 0;
    gone.pressure = 0;
    pen_settings_default(&s);
    return pen_tracker_feed(t, &s, 0, &gone, out);
}
