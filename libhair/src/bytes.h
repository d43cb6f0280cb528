/*
 * Little-endian reads and writes on byte buffers, shared by the file
 * readers and writers (model_io.c, export_*.c, import_*.c). Private, never
 * installed. Every read is bounds-checked by its caller: these helpers only
 * assemble bytes, they never look past the pointer they are given.
 */
#ifndef HAIR_BYTES_H
#define HAIR_BYTES_H

#include <stdint.h>
#include <string.h>

static inline uint16_t hair__get_u16(const unsigned char *p)
{
    return (uint16_t)(p[0] | (p[1] << 8));
}

static inline uint32_t hair__get_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static inline uint64_t hair__get_u64(const unsigned char *p)
{
    return (uint64_t)hair__get_u32(p) | ((uint64_t)hair__get_u32(p + 4) << 32);
}

static inline float hair__get_f32(const unsigned char *p)
{
    uint32_t u = hair__get_u32(p);
    float f;
    memcpy(&f, &u, 4);
    return f;
}

static inline void hair__put_u16(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
}

static inline void hair__put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

static inline void hair__put_u64(unsigned char *p, uint64_t v)
{
    hair__put_u32(p, (uint32_t)v);
    hair__put_u32(p + 4, (uint32_t)(v >> 32));
}

static inline void hair__put_f32(unsigned char *p, float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    hair__put_u32(p, u);
}

/* A writer that counts what it would write when buf is NULL or full, so
 * one code path serves the size query and the write (cgltf-style). */
typedef struct hair__wr {
    unsigned char *buf;
    size_t cap;
    size_t at;
} hair__wr;

static inline void hair__wr_bytes(hair__wr *w, const void *src, size_t n)
{
    if (w->buf && w->at <= w->cap && n <= w->cap - w->at) memcpy(w->buf + w->at, src, n);
    w->at += n;
}

static inline void hair__wr_zeros(hair__wr *w, size_t n)
{
    if (w->buf && w->at <= w->cap && n <= w->cap - w->at) memset(w->buf + w->at, 0, n);
    w->at += n;
}

static inline void hair__wr_u16(hair__wr *w, uint32_t v)
{
    unsigned char b[2];
    hair__put_u16(b, v);
    hair__wr_bytes(w, b, 2);
}

static inline void hair__wr_u32(hair__wr *w, uint32_t v)
{
    unsigned char b[4];
    hair__put_u32(b, v);
    hair__wr_bytes(w, b, 4);
}

static inline void hair__wr_u64(hair__wr *w, uint64_t v)
{
    unsigned char b[8];
    hair__put_u64(b, v);
    hair__wr_bytes(w, b, 8);
}

static inline void hair__wr_f32(hair__wr *w, float f)
{
    unsigned char b[4];
    hair__put_f32(b, f);
    hair__wr_bytes(w, b, 4);
}

static inline void hair__wr_f32s(hair__wr *w, const float *f, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) hair__wr_f32(w, f[i]);
}

/* Overwrites 4 bytes already written at offset `at` (when they fit). */
static inline void hair__wr_patch_u32(hair__wr *w, size_t at, uint32_t v)
{
    if (w->buf && at <= w->cap && 4 <= w->cap - at) hair__put_u32(w->buf + at, v);
}

/* 1 when everything written so far fitted into the buffer. */
static inline int hair__wr_fits(const hair__wr *w)
{
    return w->buf && w->at <= w->cap;
}

#endif /* HAIR_BYTES_H */
