/*
 * Device settings as preference lines (see device_settings.h): one table
 * of keys, each a fixed number of values of one kind at one place in the
 * struct, so reading, checking and writing cannot drift apart.
 */
#include "device_settings.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const spacemouse_action_names[SPACEMOUSE_ACTION_COUNT] = {"none", "toggle-edit", "hold-edit", "undo", "redo", "reset-view"};
const char *const pen_action_names[PEN_ACTION_COUNT] = {"none", "orbit", "pan", "undo"};
const char *const pen_position_names[PEN_POSITION_COUNT] = {"auto", "cursor", "tablet"};
const char *const spacemouse_axis_keys[SPACEMOUSE_AXES] = {"tx", "ty", "tz", "rx", "ry", "rz"};

enum { FLOATS, BITS, NAMES };

typedef struct key_spec {
    const char *key;
    int kind;
    size_t count;
    size_t offset;
    float lo, hi;                 /* FLOATS */
    const char *const *names;     /* NAMES */
    size_t names_n;
} key_spec;

#define AT(field) offsetof(device_settings, field)
static const key_spec keys[] = {
    {"spacemouse.deadzone", FLOATS, 2, AT(spacemouse.deadzone), 0, 0.5f, NULL, 0},
    {"spacemouse.gamma", FLOATS, 1, AT(spacemouse.gamma), 1, 3, NULL, 0},
    {"spacemouse.sensitivity", FLOATS, 2, AT(spacemouse.sensitivity), 0.1f, 4, NULL, 0},
    {"spacemouse.axes", NAMES, 6, AT(spacemouse.source), 0, 0, spacemouse_axis_keys, SPACEMOUSE_AXES},
    {"spacemouse.invert", BITS, 6, AT(spacemouse.invert), 0, 0, NULL, 0},
    {"spacemouse.enable", BITS, 2, AT(spacemouse.enable), 0, 0, NULL, 0},
    {"spacemouse.dominant", BITS, 1, AT(spacemouse.dominant), 0, 0, NULL, 0},
    {"spacemouse.buttons", NAMES, SPACEMOUSE_BUTTON_ACTIONS, AT(spacemouse_buttons), 0, 0, spacemouse_action_names, SPACEMOUSE_ACTION_COUNT},
    {"pen.curve", FLOATS, 4, AT(pen.curve), 0, 1, NULL, 0},
    {"pen.threshold", FLOATS, 1, AT(pen.threshold), 0, 0.5f, NULL, 0},
    {"pen.scale", BITS, 2, AT(pen.scale_strength), 0, 0, NULL, 0},
    {"pen.minimum", FLOATS, 2, AT(pen.strength_min), 0, 1, NULL, 0},
    {"pen.barrel", NAMES, 2, AT(pen.barrel_action), 0, 0, pen_action_names, PEN_ACTION_COUNT},
    {"pen.position", NAMES, 1, AT(pen.position), 0, 0, pen_position_names, PEN_POSITION_COUNT},
};
#undef AT

/* the two pairs read as one key must stay side by side in their structs */
typedef char scale_flags_adjacent[offsetof(pen_settings, scale_radius) == offsetof(pen_settings, scale_strength) + 1 ? 1 : -1];
typedef char minimum_adjacent[offsetof(pen_settings, radius_min) == offsetof(pen_settings, strength_min) + sizeof(float) ? 1 : -1];

void device_settings_default(device_settings *s)
{
    memset(s, 0, sizeof *s);
    spacemouse_settings_default(&s->spacemouse);
    s->spacemouse_buttons[0] = SPACEMOUSE_ACTION_TOGGLE_EDIT;
    s->spacemouse_buttons[1] = SPACEMOUSE_ACTION_RESET_VIEW;
    pen_settings_default(&s->pen);
}

static void trim(const char **p, const char **end)
{
    while (*p < *end && (**p == ' ' || **p == '\t')) (*p)++;
    while (*end > *p && ((*end)[-1] == ' ' || (*end)[-1] == '\t' || (*end)[-1] == '\r' || (*end)[-1] == '\n')) (*end)--;
}

static int error(char *msg, size_t cap, const char *key, const char *what, const char *tok, size_t n)
{
    if (msg && cap) {
        if (tok) snprintf(msg, cap, "%s: '%.*s' %s", key, (int)(n > 32 ? 32 : n), tok, what);
        else snprintf(msg, cap, "%s: %s", key, what);
    }
    return -1;
}

static int parse_value(const key_spec *k, const char *t, size_t n, unsigned char *dst, char *msg, size_t cap)
{
    char buf[40], *end, what[64];
    size_t i;
    if (k->kind == NAMES) {
        for (i = 0; i < k->names_n; i++)
            if (strlen(k->names[i]) == n && !memcmp(k->names[i], t, n)) {
                *dst = (unsigned char)i;
                return 0;
            }
        return error(msg, cap, k->key, "is not one of the names this setting takes", t, n);
    }
    if (n >= sizeof buf) return error(msg, cap, k->key, "is not a number", t, n);
    memcpy(buf, t, n);
    buf[n] = 0;
    if (k->kind == BITS) {
        if (n != 1 || (buf[0] != '0' && buf[0] != '1')) return error(msg, cap, k->key, "is not 0 or 1", t, n);
        *dst = (unsigned char)(buf[0] - '0');
        return 0;
    }
    {
        double v = strtod(buf, &end);
        float f;
        if (end == buf || *end || !isfinite(v)) return error(msg, cap, k->key, "is not a number", t, n);
        if (v < k->lo || v > k->hi) {
            snprintf(what, sizeof what, "is not in %g..%g", (double)k->lo, (double)k->hi);
            return error(msg, cap, k->key, what, t, n);
        }
        f = (float)v;
        memcpy(dst, &f, sizeof f);
    }
    return 0;
}

int device_settings_parse_line(device_settings *s, const char *line, size_t len, char *msg, size_t cap)
{
    const char *p = line, *end = line + len, *eq, *kend, *vp;
    unsigned char tmp[SPACEMOUSE_AXES * sizeof(float)];
    size_t i, width, got = 0, n;
    const key_spec *k = NULL;
    char key[48];
    if (msg && cap) msg[0] = 0;
    if (!line) return 0;
    trim(&p, &end);
    if (p == end || *p == '#') return 0;
    if (!((end - p > 11 && !memcmp(p, "spacemouse.", 11)) || (end - p > 4 && !memcmp(p, "pen.", 4)))) return 0;
    eq = memchr(p, '=', (size_t)(end - p));
    kend = eq ? eq : end;
    while (kend > p && (kend[-1] == ' ' || kend[-1] == '\t')) kend--;
    n = (size_t)(kend - p) < sizeof key - 1 ? (size_t)(kend - p) : sizeof key - 1;
    memcpy(key, p, n);
    key[n] = 0;
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (strlen(keys[i].key) == (size_t)(kend - p) && !memcmp(keys[i].key, p, (size_t)(kend - p))) k = &keys[i];
    if (!k) return error(msg, cap, key, "is not a device setting", NULL, 0);
    if (!eq) return error(msg, cap, key, "has no '= value'", NULL, 0);
    width = k->kind == FLOATS ? sizeof(float) : 1;
    vp = eq + 1;
    for (;;) {
        const char *t;
        while (vp < end && (*vp == ' ' || *vp == '\t')) vp++;
        if (vp == end) break;
        t = vp;
        while (vp < end && *vp != ' ' && *vp != '\t') vp++;
        if (got == k->count) return error(msg, cap, key, "has more values than it takes", NULL, 0);
        if (parse_value(k, t, (size_t)(vp - t), tmp + got * width, msg, cap)) return -1;
        got++;
    }
    if (got != k->count) {
        char what[48];
        snprintf(what, sizeof what, "takes %u value%s, the line has %u", (unsigned)k->count, k->count == 1 ? "" : "s", (unsigned)got);
        return error(msg, cap, key, what, NULL, 0);
    }
    memcpy((unsigned char *)s + k->offset, tmp, got * width); /* all or nothing */
    return 1;
}

/* the shortest of %g and %.9g that reads back as the same float */
static int format_float(char *buf, size_t cap, float f)
{
    char t[32];
    snprintf(t, sizeof t, "%g", (double)f);
    if (strtof(t, NULL) != f) snprintf(t, sizeof t, "%.9g", (double)f);
    return snprintf(buf, cap, " %s", t);
}

size_t device_settings_format(const device_settings *s, char *buf, size_t cap)
{
    size_t i, j, used = 0;
    char tmp[64];
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const key_spec *k = &keys[i];
        const unsigned char *src = (const unsigned char *)s + k->offset;
        int n = snprintf(tmp, sizeof tmp, "%s =", k->key);
        if (used + (size_t)n < cap) memcpy(buf + used, tmp, (size_t)n);
        used += (size_t)n;
        for (j = 0; j < k->count; j++) {
            float f;
            if (k->kind == FLOATS) {
                memcpy(&f, src + j * sizeof f, sizeof f);
                n = format_float(tmp, sizeof tmp, f);
            } else if (k->kind == BITS) {
                n = snprintf(tmp, sizeof tmp, " %d", src[j] ? 1 : 0);
            } else {
                n = snprintf(tmp, sizeof tmp, " %s", src[j] < k->names_n ? k->names[src[j]] : k->names[0]);
            }
            if (used + (size_t)n < cap) memcpy(buf + used, tmp, (size_t)n);
            used += (size_t)n;
        }
        if (used + 1 < cap) buf[used] = '\n';
        used++;
    }
    if (cap) buf[used < cap ? used : cap - 1] = 0;
    return used;
}
