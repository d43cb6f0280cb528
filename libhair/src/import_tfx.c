/*
 * AMD TressFX strand files as reference strands:
 *  - 2.0 ASCII: header lines of a key and its values ("version 2.0",
 *    "scale s", "rotation x y z", "translation x y z", "numStrands N",
 *    ...), then per strand "strand i numVerts n texcoord u v" followed by
 *    n lines "x y z". Scale and translation are applied; a rotation other
 *    than 0 0 0 is refused (its convention is not documented).
 *  - 3.0 binary, 296-byte header: f32 version, u32 numGuideHairStrands,
 *    numVerticesPerStrand, numFollowHairsPerGuideHair, bothEndsImmovable,
 *    reserved1[31], then u32 verticesOffset, perStrandThicknessOffset,
 *    perStrandTexCoordOffset, perVertexColorOffset, guideHairStrandOffset,
 *    perVertexTexCoordOffset, reserved2[32]; float3 positions.
 *  - 4.0 binary, 160-byte header: f32 version, u32 numHairStrands,
 *    numVerticesPerStrand, offsetVertexPosition, offsetStrandUV,
 *    offsetVertexUV, offsetStrandThickness, offsetVertexColor,
 *    reserved[32]; float4 positions (w: inverse mass), float2 strand UVs.
 * Little-endian. Every count and offset is checked against the buffer.
 */
#include "import.h"

#define TFX3_HEADER 296u
#define TFX4_HEADER 160u
#define TFX_MAX_VERTICES 65536u

/* An array of n records of `stride` bytes at `off` lies inside the buffer. */
static int fits(const hair__imp *m, uint32_t off, uint64_t n, uint64_t stride)
{
    return off <= m->len && n * stride <= (uint64_t)(m->len - off);
}

static hair_result binary(hair__imp *m, uint32_t version)
{
    const unsigned char *p = m->p;
    uint32_t strands, nv, pos, uv = 0, i, j, header = version == 3 ? TFX3_HEADER : TFX4_HEADER, stride = version == 3 ? 12u : 16u;
    if (m->len < header)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx %u.0: %u bytes, shorter than the %u-byte header (truncated)", version, (unsigned)m->len, header);
    strands = hair__get_u32(p + 4);
    nv = hair__get_u32(p + 8);
    if (version == 3) {
        pos = hair__get_u32(p + 144);
        uv = hair__get_u32(p + 152);
    } else {
        pos = hair__get_u32(p + 12);
        uv = hair__get_u32(p + 16);
    }
    if (nv < 1 || nv > TFX_MAX_VERTICES)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx %u.0: offset 8: numVerticesPerStrand = %u must be in 1..65536", version, nv);
    if (pos < header || !fits(m, pos, (uint64_t)strands * nv, stride))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx %u.0: offset %u: %u strands x %u vertices of %u bytes at offset %u run past the %u bytes (truncated?)", version,
                              version == 3 ? 144u : 12u, strands, nv, stride, pos, (unsigned)m->len);
    if (uv && (uv < header || !fits(m, uv, strands, 8)))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx %u.0: offset %u: strand UVs at offset %u run past the %u bytes", version, version == 3 ? 152u : 16u, uv,
                              (unsigned)m->len);
    m->info.version = version;
    m->info.has_strand_uv = uv != 0;
    for (i = 0; i < strands; i++) {
        float st[2];
        hair_result r;
        hair__imp_strand_begin(m);
        for (j = 0; j < nv; j++) {
            size_t o = pos + ((size_t)i * nv + j) * stride;
            r = hair__imp_point(m, hair__get_f32(p + o), hair__get_f32(p + o + 4), hair__get_f32(p + o + 8), NULL, "tfx: offset", (uint32_t)o);
            if (r) return r;
        }
        if (uv) {
            st[0] = hair__get_f32(p + uv + 8u * i);
            st[1] = hair__get_f32(p + uv + 8u * i + 4);
            if (!hair__finite(st[0]) || !hair__finite(st[1]))
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx %u.0: offset %u: strand %u UV is not finite", version, uv + 8u * i, i);
        }
        hair__imp_strand_end(m, uv ? st : NULL);
    }
    return HAIR_OK;
}

/* ---- 2.0 ASCII ------------------------------------------------------------- */

typedef struct lexer {
    const unsigned char *p;
    size_t len, at;
    uint32_t line;
} lexer;

static int is_space(unsigned char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/* The next token; its length is 0 at the end. */
static size_t next_token(lexer *x, const unsigned char **tok)
{
    size_t n = 0;
    while (x->at < x->len && is_space(x->p[x->at])) {
        if (x->p[x->at] == '\n') x->line++;
        x->at++;
    }
    *tok = x->p + x->at;
    while (x->at < x->len && !is_space(x->p[x->at])) {
        x->at++;
        n++;
    }
    return n;
}

static size_t peek_token(const lexer *x, const unsigned char **tok)
{
    lexer y = *x;
    return next_token(&y, tok);
}

static int token_is(const unsigned char *t, size_t n, const char *s)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (!s[i] || t[i] != (unsigned char)s[i]) return 0;
    return s[n] == '\0';
}

static int is_alpha(unsigned char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

/* 10^k for |k| <= 400 as a double (0 or inf beyond the double range). */
static double pow10_of(int k)
{
    double r = 1.0, b = 10.0;
    unsigned e = (unsigned)(k < 0 ? -k : k);
    while (e) {
        if (e & 1u) r *= b;
        b *= b;
        e >>= 1;
    }
    return k < 0 ? 1.0 / r : r;
}

/* A decimal number ([+-]digits[.digits][(e|E)[+-]digits]) filling the
 * whole token; 0 when it is not one. Within an ulp of the nearest float. */
static int parse_number(const unsigned char *t, size_t n, float *out)
{
    size_t i = 0;
    uint64_t m = 0;
    int neg = 0, exp10 = 0, digits = 0, e = 0, eneg = 0, edigits = 0;
    double v;
    if (i < n && (t[i] == '+' || t[i] == '-')) neg = t[i++] == '-';
    for (; i < n && t[i] >= '0' && t[i] <= '9'; i++, digits++) {
        if (m < 100000000000000000ull) m = m * 10u + (uint64_t)(t[i] - '0');
        else exp10++;
    }
    if (i < n && t[i] == '.') {
        for (i++; i < n && t[i] >= '0' && t[i] <= '9'; i++, digits++)
            if (m < 100000000000000000ull) {
                m = m * 10u + (uint64_t)(t[i] - '0');
                exp10--;
            }
    }
    if (!digits) return 0;
    if (i < n && (t[i] == 'e' || t[i] == 'E')) {
        i++;
        if (i < n && (t[i] == '+' || t[i] == '-')) eneg = t[i++] == '-';
        for (; i < n && t[i] >= '0' && t[i] <= '9'; i++, edigits++)
            if (e < 10000) e = e * 10 + (t[i] - '0');
        if (!edigits) return 0;
    }
    if (i != n) return 0;
    exp10 += eneg ? -e : e;
    if (exp10 < -400) exp10 = -400;
    if (exp10 > 400) exp10 = 400;
    v = (double)m;
    v = exp10 < 0 ? v / pow10_of(-exp10) : v * pow10_of(exp10);
    if (v > 3.4028234663852886e38) v = 3.4028234663852886e38 * 2.0; /* inf: refused as not finite */
    *out = (float)(neg ? -v : v);
    return 1;
}

static hair_result ascii_number(hair__imp *m, lexer *x, const char *what, float *out)
{
    const unsigned char *t;
    size_t n = next_token(x, &t);
    if (!n) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: %s expected, the file ends (truncated)", x->line, what);
    if (!parse_number(t, n, out)) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: %s expected, not a number", x->line, what);
    return HAIR_OK;
}

static hair_result ascii_count(hair__imp *m, lexer *x, const char *what, uint32_t max, uint32_t *out)
{
    float f;
    hair_result r = ascii_number(m, x, what, &f);
    if (r) return r;
    if (!(f >= 0) || f > (float)max || f != (float)(uint32_t)f)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: %s = %g must be a whole number in 0..%u", x->line, what, (double)f, max);
    *out = (uint32_t)f;
    return HAIR_OK;
}

static hair_result ascii(hair__imp *m)
{
    lexer x;
    const unsigned char *t;
    size_t n;
    float scale = 1.0f, trans[3] = {0, 0, 0}, version = 0, rot[3] = {0, 0, 0};
    uint32_t strands = 0, i, j, have_count = 0, max_verts = TFX_MAX_VERTICES, last_line;
    hair_result r;
    x.p = m->p;
    x.len = m->len;
    x.at = 0;
    x.line = 1;
    /* header: keys with their values, up to the first "strand" */
    for (;;) {
        n = peek_token(&x, &t);
        if (!n) {
            if (!have_count) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: the file ends before numStrands (truncated)", x.line);
            break;
        }
        if (token_is(t, n, "strand")) break;
        next_token(&x, &t);
        if (!is_alpha(t[0])) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: a header key expected", x.line);
        if (token_is(t, n, "version")) {
            if ((r = ascii_number(m, &x, "version", &version)) != HAIR_OK) return r;
            if (!(version >= 1.0f && version < 3.0f))
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: version %g is not a TressFX ASCII version (2.0)", x.line, (double)version);
        } else if (token_is(t, n, "scale")) {
            if ((r = ascii_number(m, &x, "scale", &scale)) != HAIR_OK) return r;
            if (!hair__finite(scale) || !(scale > 0)) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: scale = %g must be > 0", x.line, (double)scale);
        } else if (token_is(t, n, "rotation") || token_is(t, n, "translation")) {
            float *v = t[0] == 'r' ? rot : trans;
            for (j = 0; j < 3; j++)
                if ((r = ascii_number(m, &x, t[0] == 'r' ? "rotation" : "translation", &v[j])) != HAIR_OK) return r;
            if (!hair__finite_n(v, 3)) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: a value is not finite", x.line);
            if (rot[0] != 0 || rot[1] != 0 || rot[2] != 0)
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: rotation %g %g %g is not supported (only 0 0 0)", x.line, (double)rot[0],
                                      (double)rot[1], (double)rot[2]);
        } else if (token_is(t, n, "numStrands")) {
            if ((r = ascii_count(m, &x, "numStrands", 1u << 24, &strands)) != HAIR_OK) return r;
            have_count = 1;
        } else if (token_is(t, n, "maxNumVerticesInStrand")) {
            if ((r = ascii_count(m, &x, "maxNumVerticesInStrand", TFX_MAX_VERTICES, &max_verts)) != HAIR_OK) return r;
            if (!max_verts) max_verts = TFX_MAX_VERTICES;
        } else {
            /* other keys ("bothEndsImmovable 0", "is sorted 1"): skip their values */
            while ((n = peek_token(&x, &t)) != 0 && !is_alpha(t[0])) next_token(&x, &t);
        }
    }
    if (version == 0) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line 1: no version line");
    if (!have_count) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: no numStrands before the first strand", x.line);
    m->info.version = 2;
    for (i = 0; i < strands; i++) {
        uint32_t verts = 0, have_verts = 0, idx;
        float uv[2] = {0, 0};
        int have_uv = 0;
        n = next_token(&x, &t);
        if (!n) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: strand %u of %u expected, the file ends (truncated)", x.line, i, strands);
        if (!token_is(t, n, "strand")) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: 'strand' expected for strand %u", x.line, i);
        if ((r = ascii_count(m, &x, "strand index", 0xFFFFFFu, &idx)) != HAIR_OK) return r;
        while ((n = peek_token(&x, &t)) != 0 && is_alpha(t[0]) && !token_is(t, n, "strand")) {
            next_token(&x, &t);
            if (token_is(t, n, "numVerts")) {
                if ((r = ascii_count(m, &x, "numVerts", max_verts, &verts)) != HAIR_OK) return r;
                have_verts = 1;
            } else if (token_is(t, n, "texcoord")) {
                if ((r = ascii_number(m, &x, "texcoord u", &uv[0])) != HAIR_OK) return r;
                if ((r = ascii_number(m, &x, "texcoord v", &uv[1])) != HAIR_OK) return r;
                if (!hair__finite_n(uv, 2)) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: texcoord is not finite", x.line);
                have_uv = 1;
            } else {
                while ((n = peek_token(&x, &t)) != 0 && !is_alpha(t[0])) next_token(&x, &t);
            }
        }
        if (!have_verts || verts < 1) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: strand %u has no numVerts >= 1", x.line, i);
        if (have_uv) m->info.has_strand_uv = 1;
        hair__imp_strand_begin(m);
        for (j = 0; j < verts; j++) {
            float v[3];
            uint32_t c;
            for (c = 0; c < 3; c++)
                if ((r = ascii_number(m, &x, "a coordinate", &v[c])) != HAIR_OK) return r;
            for (c = 0; c < 3; c++) v[c] = v[c] * scale + trans[c];
            if ((r = hair__imp_point(m, v[0], v[1], v[2], NULL, "tfx 2.0: line", x.line)) != HAIR_OK) return r;
        }
        hair__imp_strand_end(m, uv);
    }
    last_line = x.line;
    n = next_token(&x, &t);
    if (n) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: more data after the %u strands numStrands announced", x.line, strands);
    /* a text file ends with a line end: without one its last number may
     * have been cut short */
    if (x.line == last_line) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx 2.0: line %u: the file ends without a final line end (truncated?)", x.line);
    return HAIR_OK;
}

static int starts_with(const unsigned char *p, size_t len, const char *s)
{
    size_t i;
    for (i = 0; s[i]; i++)
        if (i >= len || p[i] != (unsigned char)s[i]) return 0;
    return 1;
}

int hair__tfx_signature(const unsigned char *p, size_t len)
{
    size_t i = 0;
    float v;
    while (i < len && (p[i] == ' ' || p[i] == '\t' || p[i] == '\r' || p[i] == '\n')) i++;
    if (starts_with(p + i, len - i, "version")) return 1;
    if (len < 4) return 0;
    v = hair__get_f32(p);
    return v == 3.0f || v == 4.0f;
}

hair_result hair__import_tfx(hair__imp *m)
{
    float v;
    if (m->len >= 4 && hair__tfx_signature(m->p, m->len)) {
        v = hair__get_f32(m->p);
        if (v == 3.0f) return binary(m, 3);
        if (v == 4.0f) return binary(m, 4);
        return ascii(m);
    }
    if (m->len < 4) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx: %u bytes are too few for a TressFX file (truncated)", (unsigned)m->len);
    return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "tfx: offset 0: version is neither 3.0 nor 4.0 (binary) nor a 'version' line (ASCII)");
}
