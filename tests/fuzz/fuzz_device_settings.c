/* libFuzzer target: device settings lines (demo/devices/device_settings.c)
 * on arbitrary text, one line at a time; whatever they set must be
 * written out and read back to exactly the same settings. */
#include "device_settings.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    device_settings s, back;
    char msg[160], out[4096], *line, *next;
    const char *p = (const char *)data, *end = p + size;
    size_t n;
    device_settings_default(&s);
    while (p < end) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t len = nl ? (size_t)(nl - p) : (size_t)(end - p);
        char *copy = malloc(len ? len : 1);
        int r;
        if (!copy) return 0;
        memcpy(copy, p, len);
        msg[0] = 0;
        r = device_settings_parse_line(&s, copy, len, msg, sizeof msg);
        if (r < 0 && !msg[0]) abort();
        free(copy);
        p += len + (nl ? 1 : 0);
    }
    n = device_settings_format(&s, out, sizeof out);
    if (n >= sizeof out) abort();
    device_settings_default(&back);
    for (line = out; *line; line = next) {
        next = strchr(line, '\n');
        if (!next) abort();
        *next++ = 0;
        if (device_settings_parse_line(&back, line, strlen(line), msg, sizeof msg) != 1) abort();
    }
    if (memcmp(&s, &back, sizeof s)) abort();
    return 0;
}
