/*
 * Reader of hid-recorder's text format (see hid_recording.h): strict, so a
 * damaged fixture or recording fails by line and field, never half-read.
 */
#include "hid_recording.h"

#include <stdio.h>
#include <string.h>

typedef struct cursor {
    const char *p, *end;
} cursor;

static int fail(recording_reader *r, const char *what, const char *token, size_t token_len)
{
    if (token) {
        int n = token_len > 24 ? 24 : (int)token_len;
        snprintf(r->msg, sizeof r->msg, "line %lu: %s '%.*s'", (unsigned long)r->line, what, n, token);
    } else {
        snprintf(r->msg, sizeof r->msg, "line %lu: %s", (unsigned long)r->line, what);
    }
    return -1;
}

static void skip_space(cursor *c)
{
    while (c->p < c->end && (*c->p == ' ' || *c->p == '\t')) c->p++;
}

/* The next whitespace-separated token; 0 when the line has no more. */
static size_t token(cursor *c, const char **start)
{
    skip_space(c);
    *start = c->p;
    while (c->p < c->end && *c->p != ' ' && *c->p != '\t') c->p++;
    return (size_t)(c->p - *start);
}

static int hex_digit(char ch)
{
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
    return -1;
}

/* A whole token as a number in base 10 or 16, at most max. */
static int number(const char *s, size_t n, unsigned base, unsigned long max, unsigned long *out)
{
    unsigned long v = 0;
    size_t i;
    if (n == 0 || n > 10) return -1;
    for (i = 0; i < n; i++) {
        int d = hex_digit(s[i]);
        if (d < 0 || (unsigned)d >= base || v > (max - (unsigned long)d) / base) return -1;
        v = v * base + (unsigned long)d;
    }
    *out = v;
    return 0;
}

/* "<count> <hex byte> ..." to the end of the line */
static int counted_bytes(recording_reader *r, cursor *c, const char *what)
{
    const char *t;
    size_t n = token(c, &t), got = 0;
    unsigned long count;
    char m[96];
    if (number(t, n, 10, RECORDING_MAX_BYTES, &count)) {
        snprintf(m, sizeof m, "%s: the byte count is not a number of 0..%d:", what, RECORDING_MAX_BYTES);
        return fail(r, m, t, n);
    }
    while ((n = token(c, &t)) > 0) {
        int hi, lo;
        if (n != 2 || (hi = hex_digit(t[0])) < 0 || (lo = hex_digit(t[1])) < 0) {
            snprintf(m, sizeof m, "%s: not a hex byte:", what);
            return fail(r, m, t, n);
        }
        if (got >= count) {
            snprintf(m, sizeof m, "%s: the count says %lu bytes, the line holds more", what, count);
            return fail(r, m, NULL, 0);
        }
        r->bytes[got++] = (uint8_t)(hi << 4 | lo);
    }
    if (got != count) {
        snprintf(m, sizeof m, "%s: the count says %lu bytes, the line holds %lu", what, count, (unsigned long)got);
        return fail(r, m, NULL, 0);
    }
    return (int)got;
}

/* "<seconds>.<microseconds>" */
static int timestamp(recording_reader *r, cursor *c, double *out)
{
    const char *t, *dot;
    size_t n = token(c, &t);
    unsigned long sec, frac = 0;
    size_t k, digits = 0;
    dot = memchr(t, '.', n);
    if (number(t, dot ? (size_t)(dot - t) : n, 10, 4000000000ul, &sec)) return fail(r, "E: not a time in seconds:", t, n);
    if (dot) {
        digits = n - (size_t)(dot - t) - 1;
        if (digits == 0 || digits > 9 || number(dot + 1, digits, 10, 999999999ul, &frac)) return fail(r, "E: not a time in seconds:", t, n);
    }
    *out = (double)sec;
    if (digits) {
        double scale = 1;
        for (k = 0; k < digits; k++) scale *= 10;
        *out += (double)frac / scale;
    }
    return 0;
}

static int parse_line(recording_reader *r, cursor *c, char kind, recording_line *out)
{
    const char *t;
    size_t n;
    unsigned long v[3];
    int i, got;
    switch (kind) {
    case 'R':
    case 'E':
        if (kind == 'E') {
            if (timestamp(r, c, &out->time)) return -1;
            if (out->time < r->last_time) return fail(r, "E: the time goes back", NULL, 0);
            r->last_time = out->time;
        }
        got = counted_bytes(r, c, kind == 'R' ? "R" : "E");
        if (got < 0) return -1;
        if (kind == 'R' && got == 0) return fail(r, "R: the descriptor is empty", NULL, 0);
        out->bytes = r->bytes;
        out->len = (size_t)got;
        return 0;
    case 'I':
        for (i = 0; i < 3; i++) {
            n = token(c, &t);
            if (number(t, n, 16, 0xFFFF, &v[i])) return fail(r, i == 0 ? "I: not a hex bus:" : i == 1 ? "I: not a hex vendor id:" : "I: not a hex product id:", t, n);
        }
        if (token(c, &t)) return fail(r, "I: more than bus, vendor and product:", t, (size_t)(c->end - t));
        out->bus = (uint16_t)v[0];
        out->vendor = (uint16_t)v[1];
        out->product = (uint16_t)v[2];
        return 0;
    case 'D':
        n = token(c, &t);
        if (number(t, n, 10, 255, &v[0])) return fail(r, "D: not a device number 0..255:", t, n);
        out->device = (uint32_t)v[0];
        return 0;
    case 'N':
    case 'P':
        skip_space(c);
        n = (size_t)(c->end - c->p);
        if (n >= sizeof r->str) n = sizeof r->str - 1;
        memcpy(r->str, c->p, n);
        r->str[n] = 0;
        for (i = 0; (size_t)i < n; i++)
            if ((unsigned char)r->str[i] < 0x20) r->str[i] = '?'; /* a name is shown, never a control character */
        out->text = r->str;
        return 0;
    default:
        return fail(r, "unknown line kind:", c->p - 2, 2);
    }
}

void recording_reader_init(recording_reader *r, const char *text, size_t len)
{
    memset(r, 0, sizeof *r);
    r->text = text;
    r->len = text ? len : 0;
}

int recording_next(recording_reader *r, recording_line *out)
{
    while (r->pos < r->len) {
        const char *s = r->text + r->pos, *nl = memchr(s, '\n', r->len - r->pos);
        cursor c;
        size_t n = nl ? (size_t)(nl - s) : r->len - r->pos;
        r->pos += n + (nl ? 1 : 0);
        r->line++;
        if (n && s[n - 1] == '\r') n--;
        c.p = s;
        c.end = s + n;
        if (memchr(s, 0, n)) return fail(r, "a NUL byte in the text", NULL, 0);
        skip_space(&c);
        if (c.p == c.end || *c.p == '#') continue;
        memset(out, 0, sizeof *out);
        out->line = r->line;
        if (c.end - c.p < 2 || c.p[1] != ':' || (c.end - c.p > 2 && c.p[2] != ' ' && c.p[2] != '\t'))
            return fail(r, "not a 'X: ...' line:", c.p, (size_t)(c.end - c.p));
        out->kind = c.p[0];
        c.p += 2;
        if (parse_line(r, &c, out->kind, out)) return -1;
        return 1;
    }
    return 0;
}
