/*
 * The demo's device layer (demo/devices): how long a report descriptor
 * takes to parse, how many 3D-mouse and pen reports a second the parsers
 * and the stroke tracker take, and what looking for devices costs when
 * none is plugged in (a listing of /sys/class/hidraw every 1.5 s, and
 * hid_enumerate when the demo is built with hidapi). Each figure comes
 * with its share of what it is measured against: the report rate of the
 * device (a SpaceNavigator sends 125 reports/s) or the 16.7 ms of a 60 Hz
 * frame. Reads the fixtures in tests/data/devices; one JSON object a line.
 */
#define _POSIX_C_SOURCE 200809L
#include "device_settings.h"
#include "hid_recording.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef HAIR_DEMO_HIDAPI
#include <hidapi.h>
#endif

#define RUNS 7

typedef struct stream {
    uint8_t desc[RECORDING_MAX_BYTES];
    size_t desc_len;
    uint8_t reports[64][64];
    size_t lens[64], n;
} stream;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return v[n / 2];
}

static int load(const char *file, stream *s)
{
    static char text[65536];
    static recording_reader r;
    char path[256];
    recording_line l;
    FILE *f;
    size_t n;
    memset(s, 0, sizeof *s);
    snprintf(path, sizeof path, "tests/data/devices/%s", file);
    if (!(f = fopen(path, "rb"))) return -1;
    n = fread(text, 1, sizeof text, f);
    fclose(f);
    recording_reader_init(&r, text, n);
    while (recording_next(&r, &l) > 0) {
        if (l.kind == 'R') memcpy(s->desc, l.bytes, s->desc_len = l.len);
        if (l.kind == 'E' && s->n < 64 && l.len <= 64) {
            memcpy(s->reports[s->n], l.bytes, l.len);
            s->lens[s->n++] = l.len;
        }
    }
    return 0;
}

static void descriptor_parse(const char *file)
{
    static stream s;
    static report_descriptor d;
    double t[RUNS];
    int r, i, reps = 2000;
    if (load(file, &s)) return;
    for (r = 0; r < RUNS; r++) {
        double t0 = now_s();
        for (i = 0; i < reps; i++) report_descriptor_parse(s.desc, s.desc_len, &d, NULL, 0);
        t[r] = (now_s() - t0) / reps;
    }
    printf("{\"bench\":\"hid_descriptor_parse\",\"fixture\":\"%s\",\"bytes\":%zu,\"items\":%u,\"us_median\":%.2f,\"runs\":%d}\n", file, s.desc_len,
           d.item_count, median(t, RUNS) * 1e6, RUNS);
}

static void spacemouse_reports(void)
{
    static stream s;
    static report_descriptor d;
    spacemouse_layout l;
    spacemouse_state st;
    spacemouse_settings set;
    float out[SPACEMOUSE_AXES], sink = 0;
    double t[RUNS], rate;
    long i, reps = 2000000;
    int r;
    if (load("spacenavigator.hid", &s) || report_descriptor_parse(s.desc, s.desc_len, &d, NULL, 0)) return;
    spacemouse_layout_from_descriptor(&d, NULL, &l, NULL, 0);
    spacemouse_state_init(&st);
    spacemouse_settings_default(&set);
    for (r = 0; r < RUNS; r++) {
        double t0 = now_s();
        for (i = 0; i < reps; i++) {
            size_t k = (size_t)i % s.n;
            spacemouse_parse(&l, &st, s.reports[k], s.lens[k]);
            spacemouse_normalize(&l, &set, st.raw, out);
            sink += out[0];
        }
        t[r] = (now_s() - t0) / (double)reps;
    }
    rate = 1 / median(t, RUNS);
    printf("{\"bench\":\"spacemouse_report\",\"what\":\"parse + normalise, descriptor layout\",\"reports_per_s\":%.0f,"
           "\"device_reports_per_s\":125,\"cpu_share_at_device_rate\":%.2e,\"runs\":%d,\"sink\":%g}\n", rate, 125 / rate, RUNS, (double)sink);
}

static void pen_reports(void)
{
    static stream s;
    static report_descriptor d;
    pen_layout l;
    pen_sample smp;
    pen_settings set;
    pen_tracker tr;
    pen_event ev[2];
    double t[RUNS], rate;
    long i, reps = 2000000, events = 0;
    int r;
    if (load("pen-generic.hid", &s) || report_descriptor_parse(s.desc, s.desc_len, &d, NULL, 0)) return;
    pen_layout_from_descriptor(&d, &l, NULL, 0);
    pen_settings_default(&set);
    set.curve[1] = 0.4f; /* a curve that is not the identity: the Bezier is solved */
    memset(&smp, 0, sizeof smp);
    pen_tracker_init(&tr);
    for (r = 0; r < RUNS; r++) {
        double t0 = now_s();
        for (i = 0; i < reps; i++) {
            size_t k = (size_t)i % s.n;
            if (pen_parse(&l, s.reports[k], s.lens[k], &smp) == 1) events += pen_tracker_feed(&tr, &set, l.caps, &smp, ev);
        }
        t[r] = (now_s() - t0) / (double)reps;
    }
    rate = 1 / median(t, RUNS);
    printf("{\"bench\":\"pen_report\",\"what\":\"parse + stroke tracker with a pressure curve\",\"reports_per_s\":%.0f,"
           "\"device_reports_per_s\":200,\"cpu_share_at_device_rate\":%.2e,\"runs\":%d,\"events\":%ld}\n", rate, 200 / rate, RUNS, events);
}

/* What hid_transport.c does every 1.5 s with nothing plugged in. */
static void scan_cost(void)
{
    double t[RUNS], frame = 1.0 / 60;
    int r, i, nodes = 0;
    for (r = 0; r < RUNS; r++) {
        double t0 = now_s();
        for (i = 0; i < 200; i++) {
            DIR *dir = opendir("/sys/class/hidraw");
            struct dirent *e;
            nodes = 0;
            if (dir) {
                while ((e = readdir(dir)) != NULL) nodes += !strncmp(e->d_name, "hidraw", 6);
                closedir(dir);
            }
        }
        t[r] = (now_s() - t0) / 200;
    }
    printf("{\"bench\":\"device_scan\",\"what\":\"list /sys/class/hidraw (every 1.5 s)\",\"hidraw_nodes\":%d,\"us_median\":%.2f,"
           "\"share_of_a_60hz_frame\":%.2e,\"runs\":%d}\n", nodes, median(t, RUNS) * 1e6, median(t, RUNS) / frame, RUNS);
#ifdef HAIR_DEMO_HIDAPI
    if (hid_init() == 0) {
        int found = 0;
        for (r = 0; r < RUNS; r++) {
            double t0 = now_s();
            struct hid_device_info *all = hid_enumerate(0, 0), *it;
            t[r] = now_s() - t0;
            for (found = 0, it = all; it; it = it->next) found++;
            hid_free_enumeration(all);
        }
        printf("{\"bench\":\"device_scan\",\"what\":\"hid_enumerate (only when the nodes change)\",\"interfaces\":%d,\"us_median\":%.1f,"
               "\"share_of_a_60hz_frame\":%.2e,\"runs\":%d}\n", found, median(t, RUNS) * 1e6, median(t, RUNS) / frame, RUNS);
        hid_exit();
    }
#endif
}

int main(void)
{
    descriptor_parse("spacenavigator.hid");
    descriptor_parse("pen-generic.hid");
    spacemouse_reports();
    pen_reports();
    scan_cost();
    return 0;
}
