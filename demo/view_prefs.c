/*
 * The demo's own lines of the preferences file (prefs.c reads and writes
 * the file; the device settings have theirs): the render settings, the
 * level of detail, the window's place and size, the panels' columns and
 * splits, and the file browser's last folder, remembered between runs.
 * One table of keys, each a fixed number of values of one kind at one
 * place in struct app, so reading, checking and writing cannot drift
 * apart. A changed setting is saved a second after the last change and
 * when the demo ends.
 */
#include "app.h"
#include "devices.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { FLOATS, INTS, NAMES, TEXT };

typedef struct pref_key {
    const char *key;
    int kind;
    size_t count;
    size_t offset;
    double lo, hi;            /* FLOATS, INTS */
    const char *const *names; /* NAMES: an int's value by name */
    size_t names_n;
} pref_key;

static const char *const path_names[] = {"immediate", "arrays", "buffers"};

#define AT(field) offsetof(app, field)
static const pref_key keys[] = {
    {"render.alpha", FLOATS, 1, AT(rs.alpha), 0.02, 1, NULL, 0},
    {"render.draw_strands", INTS, 1, AT(rs.lod_strands), 0, 4194304, NULL, 0},
    {"render.segment_step", INTS, 1, AT(rs.segment_step), 1, 8, NULL, 0},
    {"render.shadows", INTS, 1, AT(rs.shadows), 0, 1, NULL, 0},
    {"render.light", FLOATS, 3, AT(rs.light), -1, 1, NULL, 0},
    {"render.light_colour", FLOATS, 3, AT(rs.light_color), 0, 4, NULL, 0},
    {"render.fill", INTS, 1, AT(rs.fill), 0, 1, NULL, 0},
    {"render.fill_light", FLOATS, 3, AT(rs.fill_dir), -1, 1, NULL, 0},
    {"render.fill_colour", FLOATS, 3, AT(rs.fill_color), 0, 4, NULL, 0},
    {"render.colour", FLOATS, 3, AT(rs.color), 0, 1, NULL, 0},
    {"render.path", NAMES, 1, AT(rs.draw_path), 0, 0, path_names, 3},
    /* hair, head, skeletons, contours, antialiased lines */
    {"render.show", INTS, 5, AT(rs.show_hair), 0, 1, NULL, 0},
    {"lod.interactive", INTS, 1, AT(lod.enabled), 0, 1, NULL, 0},
    {"lod.budget_ms", FLOATS, 1, AT(lod.budget_ms), 20, 500, NULL, 0},
    {"window.geometry", INTS, 4, AT(window_rect), -100000, 100000, NULL, 0},
    {"layout.columns", FLOATS, 2, AT(layout.left_w), 0, 10000, NULL, 0},
    {"layout.splits", FLOATS, 2, AT(layout.left_split), 0, 1, NULL, 0},
    {"files.folder", TEXT, 1, AT(last_dir), 0, 0, NULL, 0},
};
#undef AT

/* the fields read as one key must stay side by side in struct app */
typedef char show_adjacent[offsetof(render_settings, smooth) == offsetof(render_settings, show_hair) + 4 * sizeof(int) ? 1 : -1];
typedef char columns_adjacent[offsetof(ui_layout, right_w) == offsetof(ui_layout, left_w) + sizeof(float) ? 1 : -1];
typedef char splits_adjacent[offsetof(ui_layout, right_split) == offsetof(ui_layout, left_split) + sizeof(float) ? 1 : -1];

static int bad(char *msg, size_t cap, const char *key, const char *what, const char *tok, size_t n)
{
    if (tok) snprintf(msg, cap, "%s: '%.*s' %s", key, (int)(n > 40 ? 40 : n), tok, what);
    else snprintf(msg, cap, "%s: %s", key, what);
    return -1;
}

/* One value of k into out (a float or an int). */
static int parse_one(const pref_key *k, const char *t, size_t n, void *out, char *msg, size_t cap)
{
    char buf[48], *end, what[64];
    double v;
    size_t i;
    if (k->kind == NAMES) {
        for (i = 0; i < k->names_n; i++)
            if (strlen(k->names[i]) == n && !memcmp(k->names[i], t, n)) {
                int x = (int)i;
                memcpy(out, &x, sizeof x);
                return 0;
            }
        return bad(msg, cap, k->key, "is not one of the names this setting takes", t, n);
    }
    if (n >= sizeof buf) return bad(msg, cap, k->key, "is not a number", t, n);
    memcpy(buf, t, n);
    buf[n] = 0;
    v = strtod(buf, &end);
    if (end == buf || *end || !isfinite(v) || (k->kind == INTS && v != floor(v))) return bad(msg, cap, k->key, k->kind == INTS ? "is not a whole number" : "is not a number", t, n);
    if (v < k->lo || v > k->hi) {
        snprintf(what, sizeof what, "is not in %g..%g", k->lo, k->hi);
        return bad(msg, cap, k->key, what, t, n);
    }
    if (k->kind == INTS) {
        int x = (int)v;
        memcpy(out, &x, sizeof x);
    } else {
        float f = (float)v;
        memcpy(out, &f, sizeof f);
    }
    return 0;
}

int view_prefs_parse_line(app *a, const char *line, size_t len, char *msg, size_t cap)
{
    const char *p = line, *end = line + len, *eq, *kend, *vp;
    const pref_key *k = NULL;
    unsigned char vals[4 * sizeof(float)];
    size_t i, got = 0;
    msg[0] = 0;
    while (p < end && (*p == ' ' || *p == '\t')) p++;
    while (end > p && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r')) end--;
    if (p == end || *p == '#') return 0;
    eq = memchr(p, '=', (size_t)(end - p));
    kend = eq ? eq : end;
    while (kend > p && (kend[-1] == ' ' || kend[-1] == '\t')) kend--;
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (strlen(keys[i].key) == (size_t)(kend - p) && !memcmp(keys[i].key, p, (size_t)(kend - p))) k = &keys[i];
    if (!k) return 0; /* another program's, or a later demo's: kept as it is */
    if (!eq) return bad(msg, cap, k->key, "has no '= value'", NULL, 0);
    vp = eq + 1;
    while (vp < end && (*vp == ' ' || *vp == '\t')) vp++;
    if (k->kind == TEXT) { /* the rest of the line */
        if ((size_t)(end - vp) >= APP_PATH_MAX) return bad(msg, cap, k->key, "is longer than a path may be", NULL, 0);
        memcpy((char *)a + k->offset, vp, (size_t)(end - vp));
        ((char *)a + k->offset)[end - vp] = 0;
        return 1;
    }
    while (vp < end) {
        const char *t = vp;
        while (vp < end && *vp != ' ' && *vp != '\t') vp++;
        if (got == k->count) return bad(msg, cap, k->key, "has more values than it takes", t, (size_t)(end - t));
        if (parse_one(k, t, (size_t)(vp - t), vals + got * 4, msg, cap)) return -1;
        got++;
        while (vp < end && (*vp == ' ' || *vp == '\t')) vp++;
    }
    if (got != k->count) {
        char what[48];
        snprintf(what, sizeof what, "takes %u values, the line has %u", (unsigned)k->count, (unsigned)got);
        return bad(msg, cap, k->key, what, NULL, 0);
    }
    memcpy((char *)a + k->offset, vals, got * 4); /* floats and ints are 4 bytes each */
    if (k->offset == offsetof(app, layout.left_w) || k->offset == offsetof(app, layout.left_split)) a->layout.dirty = 1;
    return 1;
}

size_t view_prefs_format(const app *a, char *buf, size_t cap)
{
    size_t used = 0, i, j;
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const pref_key *k = &keys[i];
        const char *at = (const char *)a + k->offset;
        char line[APP_PATH_MAX + 64];
        size_t n = (size_t)snprintf(line, sizeof line, "%s =", k->key);
        if (k->kind == TEXT && !at[0]) continue;
        for (j = 0; j < k->count && n < sizeof line; j++) {
            if (k->kind == TEXT) n += (size_t)snprintf(line + n, sizeof line - n, " %s", at);
            else if (k->kind == FLOATS) {
                float f;
                memcpy(&f, at + 4 * j, sizeof f);
                n += (size_t)snprintf(line + n, sizeof line - n, " %g", (double)f);
            } else {
                int x;
                memcpy(&x, at + 4 * j, sizeof x);
                if (k->kind == NAMES) n += (size_t)snprintf(line + n, sizeof line - n, " %s", x >= 0 && (size_t)x < k->names_n ? k->names[x] : k->names[0]);
                else n += (size_t)snprintf(line + n, sizeof line - n, " %d", x);
            }
        }
        if (n + 1 < sizeof line) line[n++] = '\n';
        if (buf && used + n < cap) memcpy(buf + used, line, n);
        used += n;
    }
    if (buf && used < cap) buf[used] = 0;
    return used;
}

/* Each interactive frame: the window's place, and a save a second after
 * the settings last changed. */
void view_prefs_frame(app *a, double now)
{
    static char last[4096];
    static double changed_at = -1;
    char cur[4096];
    int x, y, w, h;
    window_get_geometry(&x, &y, &w, &h);
    a->window_rect[0] = x;
    a->window_rect[1] = y;
    a->window_rect[2] = w;
    a->window_rect[3] = h;
    if (view_prefs_format(a, cur, sizeof cur) >= sizeof cur) return;
    if (!last[0]) memcpy(last, cur, sizeof cur); /* as loaded */
    if (strcmp(cur, last)) {
        memcpy(last, cur, sizeof cur);
        changed_at = now;
        a->prefs_changed = 1;
    }
    if (a->prefs_changed && changed_at >= 0 && now - changed_at > 1.0 && a->devices && a->devices->prefs_path[0] && prefs_save(a) == 0)
        a->prefs_changed = 0;
}
