/*
 * Export of the generated strands as Wavefront OBJ polylines: one "v x y z"
 * line per vertex, one "l i0 i1 ..." element per strand (1-based indices),
 * a comment header with the counts and units. Numbers read back exactly
 * (text_out.c).
 */
#include "export.h"

hair_result hair__export_obj(const hair_ctx *ctx, const hair_export_desc *desc, hair__wr *w, char *msg, size_t msg_cap)
{
    hair__export e;
    float pts[3 * (HAIR_MAX_SEGMENTS + 1)];
    uint32_t i, j;
    uint64_t base = 1;
    hair_result r = hair__export_begin(ctx, desc, 0, "hair_export (.obj)", msg, msg_cap, &e);
    if (r) return r;
    hair__wr_str(w, "# ");
    hair__wr_str(w, e.d.info ? e.d.info : "libhair export");
    hair__wr_str(w, "\n# ");
    hair__wr_uint(w, e.count);
    hair__wr_str(w, " strands of ");
    hair__wr_uint(w, e.out_vps);
    hair__wr_str(w, " vertices as polylines, ");
    hair__wr_str(w, e.d.up_axis == HAIR_UP_Z ? "z" : "y");
    hair__wr_str(w, " up, 1 unit = ");
    hair__wr_float(w, 1.0f / e.d.scale);
    hair__wr_str(w, " cm\no hair\n");
    for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1)) {
        hair__export_strand(&e, i, pts);
        for (j = 0; j < e.out_vps; j++) {
            hair__wr_str(w, "v ");
            hair__wr_float(w, pts[3 * j]);
            hair__wr_str(w, " ");
            hair__wr_float(w, pts[3 * j + 1]);
            hair__wr_str(w, " ");
            hair__wr_float(w, pts[3 * j + 2]);
            hair__wr_str(w, "\n");
        }
    }
    for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1)) {
        hair__wr_str(w, "l");
        for (j = 0; j < e.out_vps; j++) {
            hair__wr_str(w, " ");
            hair__wr_uint(w, base + j);
        }
        hair__wr_str(w, "\n");
        base += e.out_vps;
    }
    return HAIR_OK;
}
