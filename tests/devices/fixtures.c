/*
 * The device fixtures (the .hid files of tests/data/devices, hid-recorder's format)
 * read into memory for the tests.
 */
#include "device_tests.h"

static unsigned char *read_text(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    unsigned char *b = NULL;
    size_t cap = 0, got;
    *n = 0;
    if (!f) return NULL;
    do {
        unsigned char *nb = realloc(b, cap += 65536);
        if (!nb) { free(b); fclose(f); return NULL; }
        b = nb;
        got = fread(b + *n, 1, cap - *n, f);
        *n += got;
    } while (*n == cap);
    fclose(f);
    return b;
}

int fixture_load(const char *file, fixture *out)
{
    char path[512];
    size_t n;
    unsigned char *text;
    recording_reader r;
    recording_line l;
    int rc;
    memset(out, 0, sizeof *out);
    snprintf(path, sizeof path, "tests/data/devices/%s", file);
    text = read_text(path, &n);
    if (!text) {
        fprintf(stderr, "cannot read %s (run the tests from the repository root)\n", path);
        return -1;
    }
    recording_reader_init(&r, (const char *)text, n);
    while ((rc = recording_next(&r, &l)) > 0) {
        if (l.kind == 'N') snprintf(out->name, sizeof out->name, "%s", l.text);
        if (l.kind == 'I') {
            out->vendor = l.vendor;
            out->product = l.product;
        }
        if (l.kind == 'R') {
            memcpy(out->descriptor, l.bytes, l.len);
            out->descriptor_len = l.len;
        }
        if (l.kind == 'E') {
            fixture_event *e = &out->events[out->event_count];
            if (out->event_count == FIXTURE_MAX_EVENTS || l.len > sizeof e->bytes) {
                fprintf(stderr, "%s: too many or too long events for the test\n", path);
                rc = -1;
                break;
            }
            e->time = l.time;
            memcpy(e->bytes, l.bytes, l.len);
            e->len = l.len;
            out->event_count++;
        }
    }
    if (rc < 0) fprintf(stderr, "%s: %s\n", path, r.msg);
    free(text);
    return rc < 0 ? -1 : 0;
}

uint8_t *at_end_of_block(const void *bytes, size_t len)
{
    uint8_t *b = malloc(len ? len : 1);
    if (b && len) memcpy(b, bytes, len);
    return b;
}
