/*
 * Wavefront OBJ from a byte buffer into a hair_mesh (the head of §5.4).
 * One pass over the bytes, no allocation, no libc number parsing: v, vt,
 * vn and f statements; polygons fanned into triangles (a, b, c), (a, c, d)
 * ...; corners v, v/t, v//n, v/t/n with negative indices relative to the
 * elements defined so far; everything else ignored. Every count is checked
 * against the mesh's capacity and HAIR_MESH_MAX_* before it grows, so a
 * hostile file can neither overflow a counter nor write past the mesh.
 */
#include "geom.h"

typedef struct obj_cursor {
    const char *p, *end;
    uint32_t line;
} obj_cursor;

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

static void skip_space(obj_cursor *c)
{
    while (c->p < c->end && is_space(*c->p)) c->p++;
}

static void skip_line(obj_cursor *c)
{
    while (c->p < c->end && *c->p != '\n') c->p++;
    if (c->p < c->end) c->p++;
    c->line++;
}

static int at_line_end(const obj_cursor *c)
{
    return c->p >= c->end || *c->p == '\n' || *c->p == '#';
}

/* Powers of ten exactly representable as doubles, and beyond them by
 * repeated multiplication (at most 1 ulp of double per step: far below a
 * float's precision). */
static double pow10_int(int e)
{
    static const double small[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    double r = 1.0;
    int neg = e < 0;
    if (neg) e = -e;
    while (e > 22) {
        r *= 1e22;
        e -= 22;
    }
    r *= small[e];
    return neg ? 1.0 / r : r;
}

/* A decimal float: [+-]digits[.digits][(e|E)[+-]digits]. Returns 0 on a
 * malformed number or one outside the float range. */
static int parse_float(obj_cursor *c, float *out)
{
    const char *p = c->p;
    uint64_t mant = 0;
    int neg = 0, digits = 0, exp10 = 0, dropped = 0;
    double v;
    if (p < c->end && (*p == '+' || *p == '-')) neg = *p++ == '-';
    while (p < c->end && *p >= '0' && *p <= '9') {
        if (mant < 100000000000000000ull) mant = mant * 10 + (uint64_t)(*p - '0');
        else dropped++;
        digits++;
        p++;
    }
    if (p < c->end && *p == '.') {
        p++;
        while (p < c->end && *p >= '0' && *p <= '9') {
            if (mant < 100000000000000000ull) {
                mant = mant * 10 + (uint64_t)(*p - '0');
                exp10--;
            }
            digits++;
            p++;
        }
    }
    if (!digits) return 0;
    if (p < c->end && (*p == 'e' || *p == 'E')) {
        int eneg = 0, e = 0, ed = 0;
        p++;
        if (p < c->end && (*p == '+' || *p == '-')) eneg = *p++ == '-';
        while (p < c->end && *p >= '0' && *p <= '9') {
            if (e < 10000) e = e * 10 + (*p - '0');
            ed++;
            p++;
        }
        if (!ed) return 0;
        exp10 += eneg ? -e : e;
    }
    if (p < c->end && !is_space(*p) && *p != '\n' && *p != '#') return 0;
    exp10 += dropped;
    if (mant == 0) v = 0;
    else if (exp10 > 60) return 0; /* beyond any float */
    else if (exp10 < -80) v = 0;
    else v = (double)mant * pow10_int(exp10);
    if (v > 3.4028234663852886e38) return 0;
    *out = (float)(neg ? -v : v);
    c->p = p;
    return 1;
}

/* A signed integer index of an f corner; stops at '/', space or line end. */
static int parse_index(obj_cursor *c, int64_t *out)
{
    const char *p = c->p;
    int neg = 0, digits = 0;
    int64_t v = 0;
    if (p < c->end && (*p == '+' || *p == '-')) neg = *p++ == '-';
    while (p < c->end && *p >= '0' && *p <= '9') {
        if (v < ((int64_t)1 << 40)) v = v * 10 + (*p - '0');
        digits++;
        p++;
    }
    if (!digits) return 0;
    *out = neg ? -v : v;
    c->p = p;
    return 1;
}

/* Resolves an OBJ index (1-based, or negative relative to count) into
 * 0..count-1; returns 0 when it names no element defined so far. */
static int resolve(int64_t i, uint32_t count, uint32_t *out)
{
    if (i > 0 && i <= (int64_t)count) {
        *out = (uint32_t)(i - 1);
        return 1;
    }
    if (i < 0 && -i <= (int64_t)count) {
        *out = (uint32_t)((int64_t)count + i);
        return 1;
    }
    return 0;
}

/* The keyword at the start of a line: "v", "vt", "vn", "f", or other. */
enum { KW_OTHER, KW_V, KW_VT, KW_VN, KW_F };

static int keyword(obj_cursor *c)
{
    const char *p = c->p;
    size_t n = 0;
    while (p + n < c->end && !is_space(p[n]) && p[n] != '\n' && p[n] != '#') n++;
    c->p += n;
    if (n == 1 && p[0] == 'v') return KW_V;
    if (n == 1 && p[0] == 'f') return KW_F;
    if (n == 2 && p[0] == 'v' && p[1] == 't') return KW_VT;
    if (n == 2 && p[0] == 'v' && p[1] == 'n') return KW_VN;
    return KW_OTHER;
}

hair_result hair_mesh_obj_counts(const char *bytes, size_t len, uint32_t *vertices, uint32_t *triangles)
{
    obj_cursor c;
    uint64_t nv = 0, nt = 0;
    if (vertices) *vertices = 0;
    if (triangles) *triangles = 0;
    if (!bytes && len) return HAIR_E_ARGUMENT;
    c.p = bytes;
    c.end = bytes + len;
    c.line = 1;
    while (c.p < c.end) {
        int kw;
        skip_space(&c);
        kw = keyword(&c);
        if (kw == KW_V) nv++;
        else if (kw == KW_F) {
            uint32_t corners = 0;
            for (;;) {
                skip_space(&c);
                if (at_line_end(&c)) break;
                corners++;
                while (c.p < c.end && !is_space(*c.p) && *c.p != '\n' && *c.p != '#') c.p++;
            }
            if (corners >= 3) nt += corners - 2;
        }
        skip_line(&c);
    }
    if (vertices) *vertices = nv > 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)nv;
    if (triangles) *triangles = nt > 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)nt;
    return HAIR_OK;
}

static hair_result obj_fail(hair_mesh *m, hair_result code, uint32_t line, const char *problem)
{
    m->vertex_count = m->triangle_count = 0;
    return hair__fail(HAIR__MSG(m), code, "hair_mesh_parse_obj: line %u: %s", line, problem);
}

hair_result hair_mesh_parse_obj(hair_mesh *m, const char *bytes, size_t len, const hair_mesh_load_desc *desc)
{
    hair_mesh_load_desc d;
    obj_cursor c;
    uint32_t nv = 0, nt = 0, nvt = 0, nvn = 0;
    hair_result r;
    if (!m || m->magic != HAIR__MESH_MAGIC) return HAIR_E_ARGUMENT;
    if ((r = hair__mesh_load_desc(m, desc, &d, "hair_mesh_parse_obj")) != HAIR_OK) return r;
    if (!bytes && len) return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "hair_mesh_parse_obj: bytes is NULL");
    m->vertex_count = m->triangle_count = 0;
    c.p = bytes;
    c.end = bytes + len;
    c.line = 1;
    while (c.p < c.end) {
        int kw, i;
        skip_space(&c);
        kw = keyword(&c);
        if (kw == KW_V || kw == KW_VN || kw == KW_VT) {
            float x[3] = {0, 0, 0};
            int need = kw == KW_VT ? 1 : 3, got = 0;
            for (i = 0; i < 7; i++) {
                float f;
                skip_space(&c);
                if (at_line_end(&c)) break;
                if (!parse_float(&c, &f)) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "malformed or out-of-range number");
                if (got < 3) x[got] = f;
                got++;
            }
            skip_space(&c);
            if (!at_line_end(&c)) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "too many numbers");
            if (got < need) return obj_fail(m, HAIR_E_ARGUMENT, c.line, kw == KW_VT ? "vt needs at least 1 number" : "needs 3 numbers");
            if (kw == KW_V) {
                if (nv >= m->max_vertices) return obj_fail(m, HAIR_E_CAPACITY, c.line, "more vertices than the mesh holds");
                memcpy(m->positions + 3 * (size_t)nv, x, sizeof x);
                nv++;
            } else if (kw == KW_VT) {
                if (nvt >= HAIR_MESH_MAX_VERTICES * 4u) return obj_fail(m, HAIR_E_CAPACITY, c.line, "too many texture coordinates");
                nvt++;
            } else {
                if (nvn >= HAIR_MESH_MAX_VERTICES * 4u) return obj_fail(m, HAIR_E_CAPACITY, c.line, "too many normals");
                nvn++;
            }
        } else if (kw == KW_F) {
            uint32_t corners = 0, first = 0, prev = 0;
            for (;;) {
                int64_t iv, it, in;
                uint32_t v, ignored;
                skip_space(&c);
                if (at_line_end(&c)) break;
                if (!parse_index(&c, &iv)) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "malformed face corner");
                if (!resolve(iv, nv, &v)) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "vertex index out of range");
                if (c.p < c.end && *c.p == '/') {
                    c.p++;
                    if (c.p < c.end && *c.p != '/') {
                        if (!parse_index(&c, &it)) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "malformed texture index");
                        if (!resolve(it, nvt, &ignored)) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "texture index out of range");
                    }
                    if (c.p < c.end && *c.p == '/') {
                        c.p++;
                        if (!parse_index(&c, &in)) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "malformed normal index");
                        if (!resolve(in, nvn, &ignored)) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "normal index out of range");
                    }
                }
                if (c.p < c.end && !is_space(*c.p) && *c.p != '\n' && *c.p != '#')
                    return obj_fail(m, HAIR_E_ARGUMENT, c.line, "malformed face corner");
                if (corners == 0) first = v;
                else if (corners >= 2) {
                    if (nt >= m->max_triangles) return obj_fail(m, HAIR_E_CAPACITY, c.line, "more triangles than the mesh holds");
                    m->indices[3 * (size_t)nt] = first;
                    m->indices[3 * (size_t)nt + 1] = prev;
                    m->indices[3 * (size_t)nt + 2] = v;
                    nt++;
                }
                prev = v;
                corners++;
            }
            if (corners < 3) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "a face needs at least 3 corners");
        }
        /* anything after a statement we keep, and every other statement
         * (comments, g, o, s, usemtl, mtllib, l, p, ...), is skipped */
        skip_line(&c);
    }
    if (nt == 0) return obj_fail(m, HAIR_E_ARGUMENT, c.line, "no faces in the file");
    m->vertex_count = nv;
    m->triangle_count = nt;
    r = hair__mesh_finish(m, &d, "hair_mesh_parse_obj");
    return r;
}
