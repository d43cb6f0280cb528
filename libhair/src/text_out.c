/*
 * ASCII numbers for the text exports (.usda, .obj) without stdio: unsigned
 * integers, and floats with 9 significant digits, which always read back
 * as the same binary32 value (9 digits resolve 1e-8 relative, finer than
 * half the spacing of floats, 2^-25), trailing zeros dropped.
 */
#include "export.h"

void hair__wr_str(hair__wr *w, const char *s)
{
    /* copied through a small buffer: a plain length loop would become a
     * call of strlen, which libhair does not import */
    char buf[64];
    size_t n = 0;
    while (*s) {
        buf[n++] = *s++;
        if (n == sizeof buf) {
            hair__wr_bytes(w, buf, n);
            n = 0;
        }
    }
    hair__wr_bytes(w, buf, n);
}

void hair__wr_uint(hair__wr *w, uint64_t v)
{
    char buf[24];
    int n = 0, i;
    char out[24];
    do {
        buf[n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v);
    for (i = 0; i < n; i++) out[i] = buf[n - 1 - i];
    hair__wr_bytes(w, out, (size_t)n);
}

/* 10^k as a double for k in [-60, 60]: exact up to 1e22, then within one
 * rounding per factor, far below the half digit the rounding below needs. */
static double pow10_of(int k)
{
    double r = 1.0, b = 10.0;
    int neg = k < 0;
    unsigned e = (unsigned)(neg ? -k : k);
    while (e) {
        if (e & 1u) r *= b;
        b *= b;
        e >>= 1;
    }
    return neg ? 1.0 / r : r;
}

void hair__wr_float(hair__wr *w, float f)
{
    char out[32];
    int n = 0, e10 = 0, digits = 9, i;
    double x = (double)f, scaled;
    uint64_t m;
    char d[9];
    if (!(x == x) || x - x != 0.0) { /* never written by the exporters */
        hair__wr_str(w, "0");
        return;
    }
    if (x < 0) {
        out[n++] = '-';
        x = -x;
    }
    if (x == 0) {
        hair__wr_str(w, "0");
        return;
    }
    /* e10 = floor(log10 x), from an estimate fixed up by comparisons */
    {
        int bexp = 0;
        double y = x;
        while (y >= 2.0) { y *= 0.5; bexp++; }
        while (y < 1.0) { y *= 2.0; bexp--; }
        e10 = (int)((double)bexp * 0.30102999566398120) - 1;
        while (pow10_of(e10 + 1) <= x) e10++;
        while (pow10_of(e10) > x) e10--;
    }
    /* m = round(x / 10^(e10 - 8)), 9 digits */
    scaled = e10 - 8 >= 0 ? x / pow10_of(e10 - 8) : x * pow10_of(8 - e10);
    m = (uint64_t)(scaled + 0.5);
    if (m >= 1000000000u) {
        m = (m + 5u) / 10u;
        e10++;
    }
    for (i = 8; i >= 0; i--) {
        d[i] = (char)('0' + (int)(m % 10u));
        m /= 10u;
    }
    while (digits > 1 && d[digits - 1] == '0') digits--;
    if (e10 >= -5 && e10 < 9) {
        if (e10 < 0) {
            out[n++] = '0';
            out[n++] = '.';
            for (i = 0; i < -e10 - 1; i++) out[n++] = '0';
            for (i = 0; i < digits; i++) out[n++] = d[i];
        } else {
            for (i = 0; i <= e10; i++) out[n++] = i < digits ? d[i] : '0';
            if (digits > e10 + 1) {
                out[n++] = '.';
                for (i = e10 + 1; i < digits; i++) out[n++] = d[i];
            }
        }
    } else {
        int ae = e10 < 0 ? -e10 : e10;
        out[n++] = d[0];
        if (digits > 1) {
            out[n++] = '.';
            for (i = 1; i < digits; i++) out[n++] = d[i];
        }
        out[n++] = 'e';
        out[n++] = e10 < 0 ? '-' : '+';
        if (ae >= 10) out[n++] = (char)('0' + ae / 10);
        out[n++] = (char)('0' + ae % 10);
    }
    hair__wr_bytes(w, out, (size_t)n);
}
