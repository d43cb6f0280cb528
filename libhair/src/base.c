/*
 * The bottom layer (docs/architecture.md): result texts, messages without
 * stdio, numbers as text, number checks, and the seeded random generator
 * (PCG32; paper §8 asks nothing of it, the model's determinism does: the
 * same seed gives the same model on every machine). Nothing here knows a
 * context.
 */
#include "base.h"

const char *hair_result_str(hair_result r)
{
#define HAIR__RESULT_CASE(name, value, text) \
    case value: return #name ": " text;
    switch (r) {
        HAIR_RESULTS(HAIR__RESULT_CASE)
    default: return "HAIR_E_UNKNOWN: unknown result code";
    }
#undef HAIR__RESULT_CASE
}

/* ---- numbers -------------------------------------------------------------- */

int hair__finite(float x)
{
    return x == x && x - x == 0.0f;
}

int hair__finite_n(const float *x, uint32_t n)
{
    uint32_t i;
    for (i = 0; i < n; i++)
        if (!hair__finite(x[i])) return 0;
    return 1;
}

int hair__within(float x, float limit)
{
    return hair__finite(x) && x <= limit && x >= -limit;
}

int hair__within_n(const float *x, uint32_t n, float limit)
{
    uint32_t i;
    for (i = 0; i < n; i++)
        if (!hair__within(x[i], limit)) return 0;
    return 1;
}

/* ---- random numbers: PCG32 (O'Neill 2014), portable and seedable --------- */

void hair__rng_seed(hair__rng *rng, uint64_t seed)
{
    rng->state = 0;
    rng->inc = (hair__mix64(seed ^ 0x9E3779B97F4A7C15ull) << 1) | 1u;
    (void)hair__rng_u32(rng);
    rng->state += hair__mix64(seed);
    (void)hair__rng_u32(rng);
}

uint32_t hair__rng_u32(hair__rng *rng)
{
    uint64_t old = rng->state;
    uint32_t xorshifted, rot;
    rng->state = old * 6364136223846793005ull + rng->inc;
    xorshifted = (uint32_t)(((old >> 18) ^ old) >> 27);
    rot = (uint32_t)(old >> 59);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

float hair__rng_unit(hair__rng *rng)
{
    return (float)(hair__rng_u32(rng) >> 8) * (1.0f / 16777216.0f);
}

float hair__hash_unit(uint64_t seed, uint64_t index)
{
    uint64_t h = hair__mix64(hair__mix64(seed) ^ index);
    return (float)(h >> 40) * (1.0f / 16777216.0f);
}

/* ---- numbers as text -------------------------------------------------------- */

size_t hair__uint_text(char *out, uint64_t v, unsigned base)
{
    char rev[24];
    size_t n = 0, i;
    do {
        const unsigned d = (unsigned)(v % base);
        rev[n++] = (char)(d < 10 ? '0' + d : 'a' + d - 10);
        v /= base;
    } while (v);
    for (i = 0; i < n; i++) out[i] = rev[n - 1 - i];
    return n;
}

/* 10^k as a double: exact up to 1e22, then within one rounding per factor,
 * far below the half digit the rounding of hair__float_text needs. */
static double pow10_of(int k)
{
    double r = 1.0, b = 10.0;
    const int neg = k < 0;
    unsigned e = (unsigned)(neg ? -k : k);
    while (e) {
        if (e & 1u) r *= b;
        b *= b;
        e >>= 1;
    }
    return neg ? 1.0 / r : r;
}

/* floor(log10 x) for finite x > 0: an estimate from the binary exponent,
 * fixed up by comparisons. */
static int decimal_exponent(double x)
{
    int bexp = 0, e10;
    double y = x;
    while (y >= 2.0) { y *= 0.5; bexp++; }
    while (y < 1.0) { y *= 2.0; bexp--; }
    e10 = (int)((double)bexp * 0.30102999566398120) - 1;
    while (pow10_of(e10 + 1) <= x) e10++;
    while (pow10_of(e10) > x) e10--;
    return e10;
}

/* x (finite, > 0) rounded to `digits` decimal digits d[0..digits-1];
 * returns the decimal exponent of d[0]. */
static int round_digits(double x, int digits, char *d)
{
    int e10 = decimal_exponent(x), shift, i;
    double scaled;
    uint64_t m, top = 1;
    for (i = 0; i < digits; i++) top *= 10u;
    shift = digits - 1 - e10;
    if (shift > 300) scaled = x * pow10_of(300) * pow10_of(shift - 300); /* below 1e-290: doubles only */
    else scaled = shift <= 0 ? x / pow10_of(-shift) : x * pow10_of(shift);
    m = (uint64_t)(scaled + 0.5);
    if (m >= top) {
        m = (m + 5u) / 10u;
        e10++;
    }
    for (i = digits - 1; i >= 0; i--) {
        d[i] = (char)('0' + (int)(m % 10u));
        m /= 10u;
    }
    return e10;
}

size_t hair__float_text(char *out, double x, int digits)
{
    char d[17];
    size_t n = 0;
    int e10, len, i;
    if (digits < 1) digits = 1;
    if (digits > 17) digits = 17;
    if (x != x) { memcpy(out, "nan", 3); return 3; }
    if (x < 0) { out[n++] = '-'; x = -x; }
    if (x - x != 0.0) { memcpy(out + n, "inf", 3); return n + 3; }
    if (x == 0) { out[0] = '0'; return 1; }
    e10 = round_digits(x, digits, d);
    len = digits; /* the digits shown: trailing zeros dropped */
    while (len > 1 && d[len - 1] == '0') len--;
    if (e10 >= -5 && e10 < 0) {
        out[n++] = '0';
        out[n++] = '.';
        for (i = 0; i < -e10 - 1; i++) out[n++] = '0';
        for (i = 0; i < len; i++) out[n++] = d[i];
    } else if (e10 >= 0 && e10 < digits) {
        for (i = 0; i <= e10; i++) out[n++] = i < len ? d[i] : '0';
        if (len > e10 + 1) {
            out[n++] = '.';
            for (i = e10 + 1; i < len; i++) out[n++] = d[i];
        }
    } else {
        out[n++] = d[0];
        if (len > 1) {
            out[n++] = '.';
            for (i = 1; i < len; i++) out[n++] = d[i];
        }
        out[n++] = 'e';
        out[n++] = e10 < 0 ? '-' : '+';
        n += hair__uint_text(out + n, (uint64_t)(e10 < 0 ? -e10 : e10), 10);
    }
    return n;
}

/* ---- messages: a small formatter so the library needs no stdio ------------ */

typedef struct hair__out {
    char *p;
    size_t n, cap;
} hair__out;

static void out_bytes(hair__out *o, const char *s, size_t len)
{
    size_t i;
    for (i = 0; i < len && o->n + 1 < o->cap; i++) o->p[o->n++] = s[i];
}

static void out_str(hair__out *o, const char *s)
{
    while (*s && o->n + 1 < o->cap) o->p[o->n++] = *s++;
}

static void out_uint(hair__out *o, uint64_t v, unsigned base)
{
    char buf[24];
    out_bytes(o, buf, hair__uint_text(buf, v, base));
}

static void out_int(hair__out *o, int v)
{
    if (v < 0) {
        out_str(o, "-");
        out_uint(o, (uint64_t)(-(int64_t)v), 10);
    } else {
        out_uint(o, (uint64_t)v, 10);
    }
}

static void out_float(hair__out *o, double x)
{
    char buf[32];
    out_bytes(o, buf, hair__float_text(buf, x, 6));
}

static void format(char *out, size_t cap, const char *fmt, va_list ap)
{
    hair__out o;
    o.p = out; o.n = 0; o.cap = cap;
    for (; *fmt; fmt++) {
        if (*fmt != '%') { out_bytes(&o, fmt, 1); continue; }
        switch (*++fmt) {
        case 's': { const char *s = va_arg(ap, const char *); out_str(&o, s ? s : "(null)"); break; }
        case 'd': out_int(&o, va_arg(ap, int)); break;
        case 'u': out_uint(&o, va_arg(ap, unsigned), 10); break;
        case 'x': out_uint(&o, va_arg(ap, unsigned), 16); break;
        case 'g': out_float(&o, va_arg(ap, double)); break;
        case '%': out_str(&o, "%"); break;
        case '\0': fmt--; break;
        default: out_str(&o, "%"); out_bytes(&o, fmt, 1); break;
        }
    }
    o.p[o.n] = '\0';
}

hair_result hair__fail(char *message, size_t cap, hair_result code, const char *fmt, ...)
{
    va_list ap;
    if (!message || !cap) return code;
    va_start(ap, fmt);
    format(message, cap, fmt, ap);
    va_end(ap);
    return code;
}
