/*
 * USC-HairSalon .data files as reference strands (Hu, Ma, Luo & Li,
 * "Single-View Hair Modeling Using a Hairstyle Database", SIGGRAPH 2015):
 * little-endian int32 strand count, then per strand an int32 vertex count
 * and that many float32 x, y, z. A strand of one vertex is a bald root (it
 * is imported as a strand of one point, so strand i stays the file's strand
 * i; hair_fit leaves it out). The layout has no signature, so every count
 * is checked against the bytes and the strands must account for every byte
 * of the file: a file that stops short, runs on or holds a count that is
 * negative or beyond what is left is malformed.
 */
#include "import.h"

/* Strand count and vertex counts bounded by the buffer, so a hostile count
 * can neither overflow nor run the parser long. */
#define USC_MAX_VERTICES (1u << 24)

int hair__usc_detect(const unsigned char *p, size_t len)
{
    size_t at = 4;
    uint32_t n, i;
    if (len < 4) return 0;
    n = hair__get_u32(p);
    if (n > (len - 4) / 8) return 0; /* each strand takes 4 + 12 bytes at least */
    for (i = 0; i < n; i++) {
        uint32_t v;
        if (len - at < 4) return 0;
        v = hair__get_u32(p + at);
        if (v < 1 || v > USC_MAX_VERTICES || (uint64_t)v * 12u > len - at - 4) return 0;
        at += 4 + 12u * (size_t)v;
    }
    return at == len;
}

hair_result hair__import_usc(hair__imp *m)
{
    const unsigned char *p = m->p;
    uint32_t n, i, j;
    size_t at = 4;
    if (m->len < 4) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "usc .data: %u bytes, shorter than the strand count (truncated)", (unsigned)m->len);
    n = hair__get_u32(p);
    if (n > 0x7FFFFFFFu) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "usc .data: offset 0: strand count = %d is negative", (int)(int32_t)n);
    if (n > (m->len - 4) / 8)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "usc .data: offset 0: %u strands need at least %u bytes, the file has %u (truncated?)", n, (unsigned)(4 + 8 * (uint64_t)n > 0xFFFFFFFFu ? 0xFFFFFFFFu : 4 + 8 * (uint64_t)n),
                              (unsigned)m->len);
    m->info.version = 1;
    for (i = 0; i < n; i++) {
        uint32_t v;
        if (m->len - at < 4) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "usc .data: offset %u: strand %u of %u: no vertex count (truncated)", (unsigned)at, i, n);
        v = hair__get_u32(p + at);
        if (v > 0x7FFFFFFFu) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "usc .data: offset %u: strand %u vertex count = %d is negative", (unsigned)at, i, (int)(int32_t)v);
        if (v < 1) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "usc .data: offset %u: strand %u vertex count = 0 (a bald root has 1)", (unsigned)at, i);
        if (v > USC_MAX_VERTICES || (uint64_t)v * 12u > m->len - at - 4)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "usc .data: offset %u: strand %u: %u vertices run past the end of the %u bytes (truncated)", (unsigned)at, i, v, (unsigned)m->len);
        at += 4;
        hair__imp_strand_begin(m);
        for (j = 0; j < v; j++, at += 12) {
            hair_result r = hair__imp_point(m, hair__get_f32(p + at), hair__get_f32(p + at + 4), hair__get_f32(p + at + 8), NULL, "usc .data: offset", (uint32_t)at);
            if (r) return r;
        }
        hair__imp_strand_end(m, NULL);
    }
    if (at != m->len) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "usc .data: offset %u: %u bytes after the last of %u strands", (unsigned)at, (unsigned)(m->len - at), n);
    return HAIR_OK;
}
