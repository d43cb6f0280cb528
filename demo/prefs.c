/*
 * The demo's preferences file, `preferences` beside the autosave state
 * ($HAIR_DEMO_STATE_DIR, $XDG_STATE_HOME/hair-demo or
 * ~/.local/state/hair-demo): `key = value` lines. It holds the device
 * settings (devices/device_settings.h) and the demo's own (view_prefs.c:
 * render settings, window and panel layout); lines it does not know are
 * kept as they were and written back, so a later demo's settings survive
 * this one. A bad line is reported by line number and skipped (the
 * setting keeps its default); the file is rewritten atomically
 * (common/atomic_file.h), never half.
 */
#define _POSIX_C_SOURCE 200809L
#include "devices.h"
#include "../common/atomic_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HEADER "# hair-demo preferences: key = value (see demo/devices/device_settings.h and demo/view_prefs.c)\n"

void prefs_path_beside(app *a, const char *recovery_path)
{
    devices *d = a->devices;
    const char *slash = strrchr(recovery_path, '/');
    int dir = slash ? (int)(slash - recovery_path) : 0;
    if (!d) return;
    if (slash) snprintf(d->prefs_path, sizeof d->prefs_path, "%.*s/preferences", dir, recovery_path);
    else snprintf(d->prefs_path, sizeof d->prefs_path, "preferences");
}

static void keep_line(devices *d, const char *line, size_t n, size_t *used)
{
    size_t have = d->prefs_other ? *used : 0;
    char *p = realloc(d->prefs_other, have + n + 2);
    if (!p) return;
    memcpy(p + have, line, n);
    p[have + n] = '\n';
    p[have + n + 1] = 0;
    d->prefs_other = p;
    *used = have + n + 1;
}

int prefs_load(app *a)
{
    devices *d = a->devices;
    FILE *f = fopen(d->prefs_path, "rb");
    char line[1024], msg[160];
    unsigned n = 0, bad = 0;
    size_t used = 0;
    if (!f) {
        if (errno == ENOENT) return 0; /* first run: defaults */
        app_status(a, "preferences %s: %s", d->prefs_path, strerror(errno));
        return -1;
    }
    free(d->prefs_other);
    d->prefs_other = NULL;
    device_settings_default(&d->settings);
    while (fgets(line, sizeof line, f)) {
        size_t len = strcspn(line, "\r\n");
        int r;
        n++;
        if (len == sizeof line - 1) { /* a line longer than any setting: skip the rest of it */
            int c;
            while ((c = fgetc(f)) != EOF && c != '\n') {}
        }
        r = device_settings_parse_line(&d->settings, line, len, msg, sizeof msg);
        if (r == 0) r = view_prefs_parse_line(a, line, len, msg, sizeof msg);
        if (r < 0) {
            bad++;
            app_status(a, "preferences %s:%u: %s (skipped: the setting keeps its default)", d->prefs_path, n, msg);
        } else if (r == 0 && len && strncmp(line, HEADER, strlen(HEADER) - 1)) {
            keep_line(d, line, len, &used);
        }
    }
    fclose(f);
    d->settings_changed = 0;
    return bad ? -1 : 0;
}

int prefs_save(app *a)
{
    devices *d = a->devices;
    size_t n = device_settings_format(&d->settings, NULL, 0), v = view_prefs_format(a, NULL, 0), other = d->prefs_other ? strlen(d->prefs_other) : 0,
           h = strlen(HEADER);
    char *buf = malloc(h + n + v + other + 1), err[256];
    int rc;
    if (!buf) {
        app_status(a, "preferences: out of memory");
        return -1;
    }
    memcpy(buf, HEADER, h);
    device_settings_format(&d->settings, buf + h, n + 1);
    view_prefs_format(a, buf + h + n, v + 1);
    if (other) memcpy(buf + h + n + v, d->prefs_other, other);
    rc = atomic_write_file(d->prefs_path, buf, h + n + v + other, err, sizeof err);
    free(buf);
    if (rc) {
        app_status(a, "preferences: %s", err);
        return -1;
    }
    d->settings_changed = 0;
    return 0;
}
