/*
 * The devices' transport: hidapi 0.13 (hidraw backend), compiled in when
 * the demo is built with it (HAIR_DEMO_HIDAPI, the default; HIDAPI=0 leaves
 * it out). Nothing here blocks the frame loop: devices are opened
 * non-blocking and drained with hid_read until it returns 0; every 1.5 s
 * the hidraw nodes are listed (one readdir) and only when they changed is
 * the bus enumerated and a new or returning device opened. Enumeration
 * gives one entry per top-level collection of a device, all with one path:
 * they are told apart by usage and opened once. hidapi 0.13 has no
 * hid_get_report_descriptor (0.14 has), so the descriptor is read from
 * sysfs, where it is readable by everyone.
 */
#define _POSIX_C_SOURCE 200809L
#include "devices.h"

#include <stdio.h>
#include <string.h>

#define SCAN_EVERY_S 1.5
#define REPORTS_PER_FRAME 256 /* per device: a bound, far above the 125/s a 3D mouse sends */

#ifdef HAIR_DEMO_HIDAPI

#include <dirent.h>
#include <hidapi.h>
#include <stdlib.h>
#include <wchar.h>

struct hid_transport {
    char nodes[2048];   /* the hidraw nodes at the last scan */
    double next_scan;
    int force;          /* enumerate at the next scan even if the nodes are the same */
};

int hid_transport_built(void) { return 1; }

struct hid_transport *hid_transport_start(char *note, size_t cap)
{
    struct hid_transport *t;
    if (hid_init() != 0) {
        snprintf(note, cap, "hidapi did not start; no devices");
        return NULL;
    }
    t = calloc(1, sizeof *t);
    if (!t) {
        hid_exit();
        snprintf(note, cap, "out of memory; no devices");
        return NULL;
    }
    t->force = 1;
    snprintf(note, cap, "hidapi %s, hidraw", hid_version_str());
    return t;
}

void hid_transport_stop(struct hid_transport *t)
{
    if (!t) return;
    free(t);
    hid_exit();
}

void hid_transport_rescan(struct hid_transport *t)
{
    if (!t) return;
    t->force = 1;
    t->next_scan = 0;
}

void hid_transport_close(app *a, int slot)
{
    device_slot *s = &a->devices->slot[slot];
    if (s->handle) hid_close((hid_device *)s->handle);
    s->handle = NULL;
}

static void utf8_of(const wchar_t *w, char *out, size_t cap)
{
    size_t n = 0;
    for (; w && *w && n + 4 < cap; w++) {
        unsigned long c = (unsigned long)*w;
        if (c < 0x80) out[n++] = (char)c;
        else if (c < 0x800) { out[n++] = (char)(0xC0 | c >> 6); out[n++] = (char)(0x80 | (c & 0x3F)); }
        else if (c < 0x10000) { out[n++] = (char)(0xE0 | c >> 12); out[n++] = (char)(0x80 | (c >> 6 & 0x3F)); out[n++] = (char)(0x80 | (c & 0x3F)); }
        else if (c < 0x110000) {
            out[n++] = (char)(0xF0 | c >> 18); out[n++] = (char)(0x80 | (c >> 12 & 0x3F));
            out[n++] = (char)(0x80 | (c >> 6 & 0x3F)); out[n++] = (char)(0x80 | (c & 0x3F));
        }
    }
    if (cap) out[n] = 0;
}

/* The hidraw node names, sorted, space-separated: a cheap signature of
 * what is plugged in. */
static void list_nodes(char *out, size_t cap)
{
    DIR *dir = opendir("/sys/class/hidraw");
    struct dirent *e;
    char names[64][32];
    int n = 0, i, j;
    size_t used = 0;
    out[0] = 0;
    if (!dir) return;
    while ((e = readdir(dir)) != NULL && n < 64) {
        if (strncmp(e->d_name, "hidraw", 6)) continue;
        snprintf(names[n++], sizeof names[0], "%.31s", e->d_name);
    }
    closedir(dir);
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
            char tmp[32];
            memcpy(tmp, names[j], sizeof tmp);
            memcpy(names[j], names[j - 1], sizeof tmp);
            memcpy(names[j - 1], tmp, sizeof tmp);
        }
    for (i = 0; i < n && used + 34 < cap; i++) used += (size_t)snprintf(out + used, cap - used, "%s ", names[i]);
}

static size_t read_descriptor(const char *path, uint8_t *buf, size_t cap)
{
    const char *node = strrchr(path, '/');
    char sys[320];
    FILE *f;
    size_t n;
    snprintf(sys, sizeof sys, "/sys/class/hidraw/%s/device/report_descriptor", node ? node + 1 : path);
    f = fopen(sys, "rb");
    if (!f) return 0;
    n = fread(buf, 1, cap, f);
    fclose(f);
    return n;
}

static int kind_of(const struct hid_device_info *i)
{
    if (spacemouse_matches(i->vendor_id, i->usage_page, i->usage)) return DEVICE_SPACEMOUSE;
    if (pen_matches(i->usage_page, i->usage)) return DEVICE_PEN;
    /* Wacom's fixed-protocol pens are their interface 0 (their usage is
     * not the Digitizers page in every mode) */
    if (pen_wacom_model_find(i->vendor_id, i->product_id) && i->interface_number == 0) return DEVICE_PEN;
    return DEVICE_NONE;
}

/* The Wacom feature report that turns on the full pen reports: sent and
 * read back a few times, as the kernel driver does (which, when bound,
 * has already done it). */
static void switch_mode(hid_device *h, device_slot *s)
{
    uint8_t buf[PEN_MODE_REPORT_MAX], back[PEN_MODE_REPORT_MAX];
    size_t n = pen_mode_report(&s->pen_layout, buf, sizeof buf);
    int i, r;
    if (!n) return;
    for (i = 0; i < 3; i++) {
        if (hid_send_feature_report(h, buf, n) < 0) break;
        memset(back, 0, n);
        back[0] = buf[0];
        r = hid_get_feature_report(h, back, n);
        if (r > 0 && pen_mode_confirmed(&s->pen_layout, back, (size_t)r)) return;
    }
    snprintf(s->note, sizeof s->note, "did not confirm the switch to its full reports");
}

static int slot_with_path(const devices *d, const char *path, int state)
{
    int i;
    for (i = 0; i < DEVICES_MAX; i++)
        if (d->slot[i].state == state && !d->slot[i].replay && !strcmp(d->slot[i].path, path)) return i;
    return -1;
}

static void open_device(app *a, const struct hid_device_info *info, int kind)
{
    devices *d = a->devices;
    static uint8_t desc[REPORT_DESCRIPTOR_MAX_BYTES];
    char name[128], maker[64], product[64], err[128];
    size_t n = read_descriptor(info->path, desc, sizeof desc);
    hid_device *h = hid_open_path(info->path);
    int slot, old = slot_with_path(d, info->path, DEVICE_NO_ACCESS);
    utf8_of(info->manufacturer_string, maker, sizeof maker);
    utf8_of(info->product_string, product, sizeof product);
    snprintf(name, sizeof name, "%s%s%s", maker, maker[0] && product[0] ? " " : "", product);
    if (old >= 0) d->slot[old].state = DEVICE_FREE; /* tried again */
    if (!h) utf8_of(hid_error(NULL), err, sizeof err);
    slot = devices_add(a, kind, name, info->vendor_id, info->product_id, n ? desc : NULL, n, info->path);
    if (slot < 0) {
        if (h) hid_close(h);
        return;
    }
    if (!h) {
        d->slot[slot].state = DEVICE_NO_ACCESS;
        snprintf(d->slot[slot].note, sizeof d->slot[slot].note, "cannot open %s (%s): see the udev rule in demo/README.md", info->path,
                 err[0] ? err : "no permission?");
        app_status(a, "%s: %s", d->slot[slot].name, d->slot[slot].note);
        return;
    }
    if (d->slot[slot].state != DEVICE_OPEN) {
        hid_close(h);
        return;
    }
    hid_set_nonblocking(h, 1);
    d->slot[slot].handle = h;
    if (kind == DEVICE_PEN) switch_mode(h, &d->slot[slot]);
}

static void enumerate(app *a)
{
    struct hid_device_info *all = hid_enumerate(0, 0), *i, *j;
    for (i = all; i; i = i->next) {
        int kind = kind_of(i), seen = 0;
        if (!kind || !i->path || slot_with_path(a->devices, i->path, DEVICE_OPEN) >= 0) continue;
        for (j = all; j != i; j = j->next) /* one device, several collections */
            if (j->path && !strcmp(j->path, i->path) && kind_of(j)) seen = 1;
        if (!seen) open_device(a, i, kind);
    }
    hid_free_enumeration(all);
}

void hid_transport_poll(app *a, struct hid_transport *t, double now)
{
    devices *d = a->devices;
    uint8_t buf[256];
    int i, k, n;
    char nodes[sizeof t->nodes];
    for (i = 0; i < DEVICES_MAX; i++) {
        device_slot *s = &d->slot[i];
        if (s->state != DEVICE_OPEN || !s->handle) continue;
        for (k = 0; k < REPORTS_PER_FRAME; k++) {
            n = hid_read((hid_device *)s->handle, buf, sizeof buf);
            if (n == 0) break;
            if (n < 0) {
                devices_lost(a, i, "unplugged (its reads fail)");
                break;
            }
            devices_feed(a, i, buf, (size_t)n, now);
        }
    }
    if (now < t->next_scan) return;
    t->next_scan = now + SCAN_EVERY_S;
    list_nodes(nodes, sizeof nodes);
    if (!t->force && !strcmp(nodes, t->nodes)) return;
    memcpy(t->nodes, nodes, sizeof nodes);
    t->force = 0;
    enumerate(a);
}

#else /* built without hidapi: no devices but replayed ones */

int hid_transport_built(void) { return 0; }

struct hid_transport *hid_transport_start(char *note, size_t cap)
{
    snprintf(note, cap, "built without hidapi (make demo HIDAPI=1 to read devices)");
    return NULL;
}

void hid_transport_stop(struct hid_transport *t) { (void)t; }
void hid_transport_rescan(struct hid_transport *t) { (void)t; }
void hid_transport_close(app *a, int slot) { (void)a; (void)slot; }
void hid_transport_poll(app *a, struct hid_transport *t, double now) { (void)a; (void)t; (void)now; }

#endif
