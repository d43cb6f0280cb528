/*
 * ASCII for the text exports (.usda, .obj) without stdio, through the
 * counting writer: strings, unsigned integers, and floats with 9
 * significant digits (hair__float_text, base.c), which always read back as
 * the same binary32 value (9 digits resolve 1e-8 relative, finer than half
 * the spacing of floats, 2^-25), trailing zeros dropped.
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
    hair__wr_bytes(w, buf, hair__uint_text(buf, v, 10));
}

void hair__wr_float(hair__wr *w, float f)
{
    char buf[32];
    if (!hair__finite(f)) { /* never written by the exporters */
        hair__wr_str(w, "0");
        return;
    }
    hair__wr_bytes(w, buf, hair__float_text(buf, (double)f, 9));
}
