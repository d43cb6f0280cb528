/*
 * Export of the generated strands to AMD TressFX 4.0 binary .tfx, as game
 * engines load it: a 160-byte header (f32 version 4.0, u32 strand count,
 * u32 vertices per strand, then the offsets of the vertex positions, strand
 * UVs, vertex UVs, strand thickness and vertex colours, 0 for an absent
 * array, and 32 reserved u32), float4 positions (w = inverse mass: 0 on the
 * first two vertices of each strand, which TressFX keeps fixed, else 1),
 * then one float2 strand UV per strand: the root's (u, v) on the scalp.
 * TressFX needs one power-of-two vertex count per strand, 4 to 64: strands
 * are resampled (Catmull-Rom) to the smallest such count above the
 * requested segments.
 */
#include "export.h"

#define TFX4_HEADER 160u

/* Vertices per strand: the smallest power of two in 4..64 that holds
 * segments + 1. */
static uint32_t tfx_vertices(uint32_t segments)
{
    uint32_t v = 4;
    while (v < segments + 1 && v < 64) v *= 2;
    return v;
}

hair_result hair__export_tfx(const hair_ctx *ctx, const hair_export_desc *desc, hair__wr *w, char *msg, size_t msg_cap)
{
    hair__export e;
    float pts[3 * 64];
    uint32_t i, j, nv, segments;
    uint64_t bytes;
    hair_result r;
    segments = desc && desc->struct_size >= 12 && desc->segments ? desc->segments : ctx->strands.segments;
    nv = tfx_vertices(segments);
    r = hair__export_begin(ctx, desc, nv, "hair_export (.tfx)", msg, msg_cap, &e);
    if (r) return r;
    bytes = TFX4_HEADER + (uint64_t)e.count * nv * 16u + (uint64_t)e.count * 8u;
    if (bytes > 0xFFFFFFFFull)
        return hair__fail(msg, msg_cap, HAIR_E_CAPACITY, "hair_export (.tfx): %u strands need more than the 4 GiB the offsets address", e.count);
    hair__wr_f32(w, 4.0f);
    hair__wr_u32(w, e.count);
    hair__wr_u32(w, nv);
    hair__wr_u32(w, TFX4_HEADER);                                    /* offsetVertexPosition */
    hair__wr_u32(w, TFX4_HEADER + e.count * nv * 16u);               /* offsetStrandUV */
    hair__wr_u32(w, 0);                                              /* offsetVertexUV */
    hair__wr_u32(w, 0);                                              /* offsetStrandThickness */
    hair__wr_u32(w, 0);                                              /* offsetVertexColor */
    hair__wr_zeros(w, 32u * 4u);
    for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1)) {
        hair__export_strand(&e, i, pts);
        for (j = 0; j < nv; j++) {
            hair__wr_f32s(w, pts + 3 * j, 3);
            hair__wr_f32(w, j < 2 ? 0.0f : 1.0f);
        }
    }
    for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1)) {
        uint32_t sample = ctx->out_sample[i];
        hair__wr_f32s(w, ctx->sample_uv + 2u * sample, 2);
    }
    return HAIR_OK;
}
