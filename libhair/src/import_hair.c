/*
 * Cem Yuksel's cyHair .hair files as reference strands: the 128-byte header
 * ("HAIR", u32 strand count, u32 point count, u32 array flags, u32 default
 * segments, f32 default thickness, transparency, colour[3], 88 bytes of
 * info), then the arrays present, in order: segments (u16 per strand),
 * points (3 f32 per point), thickness, transparency (f32 per point),
 * colours (3 f32 per point). Without a segments array every strand has the
 * default count. The point count must equal the sum of segments + 1 and
 * every array must lie inside the buffer (bytes after them are ignored).
 */
#include "import.h"

#define CYHAIR_HEADER 128u

hair_result hair__import_hair(hair__imp *m)
{
    const unsigned char *p = m->p;
    uint32_t strands, points, flags, dseg, i, j, at_point = 0;
    uint64_t off, seg_off, pts_off, col_off, total = 0;
    float dcol[3];
    if (m->len < CYHAIR_HEADER)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: %u bytes, shorter than the 128-byte header (truncated)", (unsigned)m->len);
    if (memcmp(p, "HAIR", 4) != 0) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: offset 0: signature is not \"HAIR\"");
    strands = hair__get_u32(p + 4);
    points = hair__get_u32(p + 8);
    flags = hair__get_u32(p + 12);
    dseg = hair__get_u32(p + 16);
    dcol[0] = hair__get_f32(p + 28);
    dcol[1] = hair__get_f32(p + 32);
    dcol[2] = hair__get_f32(p + 36);
    if (flags & ~31u) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: offset 12: arrays = 0x%x has undefined bits (only 0x1f)", flags);
    if (!(flags & HAIR_CYHAIR_POINTS)) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: offset 12: arrays = 0x%x has no points array", flags);
    if (!hair__finite_n(dcol, 3)) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: offset 28: the default colour is not finite");
    /* array offsets, in their fixed order */
    off = CYHAIR_HEADER;
    seg_off = off;
    if (flags & HAIR_CYHAIR_SEGMENTS) off += 2ull * strands;
    pts_off = off;
    off += 12ull * points;
    if (flags & HAIR_CYHAIR_THICKNESS) off += 4ull * points;
    if (flags & HAIR_CYHAIR_TRANSPARENCY) off += 4ull * points;
    col_off = off;
    if (flags & HAIR_CYHAIR_COLORS) off += 12ull * points;
    if (off > m->len)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: offset 4: %u strands and %u points need %u bytes, the file has %u (truncated)", strands, points,
                              (unsigned)(off > 0xFFFFFFFFu ? 0xFFFFFFFFu : off), (unsigned)m->len);
    if (!(flags & HAIR_CYHAIR_SEGMENTS) && dseg > 0xFFFFu)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: offset 16: default segments = %u must be <= 65535", dseg);
    /* (a segments array lies inside the buffer: its loop is bounded by
     * the file; without one, the count is a product) */
    if (flags & HAIR_CYHAIR_SEGMENTS)
        for (i = 0; i < strands; i++) total += 1u + hair__get_u16(p + seg_off + 2u * i);
    else
        total = (uint64_t)strands * (1u + dseg);
    if (total != points)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: offset 8: point count = %u but the strands' segments add up to %u points", points,
                              (unsigned)(total > 0xFFFFFFFFu ? 0xFFFFFFFFu : total));
    m->info.version = 1;
    m->info.has_colors = (flags & HAIR_CYHAIR_COLORS) != 0;
    for (i = 0; i < strands; i++) {
        uint32_t n = 1u + ((flags & HAIR_CYHAIR_SEGMENTS) ? hair__get_u16(p + seg_off + 2u * i) : dseg);
        hair__imp_strand_begin(m);
        for (j = 0; j < n; j++, at_point++) {
            size_t o = (size_t)pts_off + 12u * (size_t)at_point;
            float rgb[3];
            const float *c = dcol;
            hair_result r;
            if (flags & HAIR_CYHAIR_COLORS) {
                size_t co = (size_t)col_off + 12u * (size_t)at_point;
                rgb[0] = hair__get_f32(p + co);
                rgb[1] = hair__get_f32(p + co + 4);
                rgb[2] = hair__get_f32(p + co + 8);
                if (!hair__finite_n(rgb, 3)) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "hair: offset %u: colour of point %u is not finite", (unsigned)co, at_point);
                c = rgb;
            }
            r = hair__imp_point(m, hair__get_f32(p + o), hair__get_f32(p + o + 4), hair__get_f32(p + o + 8), c, "hair: offset", (uint32_t)o);
            if (r) return r;
        }
        hair__imp_strand_end(m, NULL);
    }
    return HAIR_OK;
}
