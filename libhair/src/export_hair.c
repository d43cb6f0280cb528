/*
 * Export of the generated strands to Cem Yuksel's cyHair .hair format
 * (cemyuksel.com/research/hairmodels): a 128-byte header ("HAIR", strand
 * and point counts, array flags, defaults for segments, thickness,
 * transparency and colour, 88 bytes of info text), then the arrays present
 * in their fixed order: segments (u16 per strand), points (3 f32 per point),
 * thickness, transparency (f32 per point), colours (3 f32 per point).
 * Little-endian. Every exported strand has the same segment count, so the
 * segments array is left out (the default applies); colours are written
 * per point when some cluster has one (§6), else the default colour.
 */
#include "export.h"

hair_result hair__export_hair(const hair_ctx *ctx, const hair_export_desc *desc, hair__wr *w, char *msg, size_t msg_cap)
{
    hair__export e;
    float pts[3 * (HAIR_MAX_SEGMENTS + 1)], rgb[3];
    uint32_t i, j, flags;
    char info[88];
    const char *text;
    hair_result r = hair__export_begin(ctx, desc, 0, "hair_export (.hair)", msg, msg_cap, &e);
    size_t n = 0;
    if (r) return r;
    if ((uint64_t)e.count * e.out_vps > 0xFFFFFFFFull)
        return hair__fail(msg, msg_cap, HAIR_E_CAPACITY, "hair_export (.hair): %u strands x %u points overflow the 32-bit point count", e.count, e.out_vps);
    flags = HAIR_CYHAIR_POINTS | (e.any_color ? HAIR_CYHAIR_COLORS : 0u);
    memset(info, 0, sizeof info);
    text = e.d.info ? e.d.info : "libhair export (y up, cm unless scaled)";
    while (n < sizeof info - 1 && text[n]) {
        info[n] = text[n];
        n++;
    }
    hair__wr_bytes(w, "HAIR", 4);
    hair__wr_u32(w, e.count);
    hair__wr_u32(w, e.count * e.out_vps);
    hair__wr_u32(w, flags);
    hair__wr_u32(w, e.out_vps - 1);
    hair__wr_f32(w, hair__export_width(&e));
    hair__wr_f32(w, 1.0f); /* transparency: opaque */
    hair__wr_f32(w, HAIR__EXPORT_BROWN_R);
    hair__wr_f32(w, HAIR__EXPORT_BROWN_G);
    hair__wr_f32(w, HAIR__EXPORT_BROWN_B);
    hair__wr_bytes(w, info, sizeof info);
    for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1)) {
        hair__export_strand(&e, i, pts);
        hair__wr_f32s(w, pts, 3u * e.out_vps);
    }
    if (e.any_color)
        for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1)) {
            hair__export_color(&e, i, rgb);
            for (j = 0; j < e.out_vps; j++) hair__wr_f32s(w, rgb, 3);
        }
    return HAIR_OK;
}
