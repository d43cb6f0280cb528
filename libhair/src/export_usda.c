/*
 * Export of the generated strands to USD's ASCII layer format (.usda): a
 * stage with upAxis and metersPerUnit metadata, an Xform "hair" holding a
 * linear, non-periodic BasisCurves prim "strands" with curveVertexCounts,
 * points, extent (the points' bounds grown by half the width, as
 * UsdGeomCurves computes it), constant widths and primvars:displayColor
 * (uniform: one per curve, from the clusters' colours, §6). Written
 * without stdio; every float reads back exactly (text_out.c).
 */
#include "export.h"

static void wr_vec3(hair__wr *w, const float v[3])
{
    hair__wr_str(w, "(");
    hair__wr_float(w, v[0]);
    hair__wr_str(w, ", ");
    hair__wr_float(w, v[1]);
    hair__wr_str(w, ", ");
    hair__wr_float(w, v[2]);
    hair__wr_str(w, ")");
}

hair_result hair__export_usda(const hair_ctx *ctx, const hair_export_desc *desc, hair__wr *w, char *msg, size_t msg_cap)
{
    hair__export e;
    float pts[3 * (HAIR_MAX_SEGMENTS + 1)], lo[3], hi[3], rgb[3], half;
    uint32_t i, j, c, k;
    const char *info;
    hair_result r = hair__export_begin(ctx, desc, 0, "hair_export (.usda)", msg, msg_cap, &e);
    if (r) return r;
    /* the extent needs every point first */
    for (c = 0; c < 3; c++) {
        lo[c] = 3.4e38f;
        hi[c] = -3.4e38f;
    }
    for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1)) {
        hair__export_strand(&e, i, pts);
        for (j = 0; j < e.out_vps; j++)
            for (c = 0; c < 3; c++) {
                if (pts[3 * j + c] < lo[c]) lo[c] = pts[3 * j + c];
                if (pts[3 * j + c] > hi[c]) hi[c] = pts[3 * j + c];
            }
    }
    half = 0.5f * hair__export_width(&e);
    for (c = 0; c < 3; c++) {
        if (!e.count) lo[c] = hi[c] = 0;
        lo[c] -= half;
        hi[c] += half;
    }

    hair__wr_str(w, "#usda 1.0\n(\n    defaultPrim = \"hair\"\n    doc = \"");
    /* the info text is the caller's: keep it inside the string literal */
    for (info = e.d.info ? e.d.info : "libhair export"; *info; info++) {
        char ch = *info;
        if (ch == '"' || ch == '\\' || (unsigned char)ch < 32 || (unsigned char)ch > 126) ch = '_';
        hair__wr_bytes(w, &ch, 1);
    }
    hair__wr_str(w, "\"\n    metersPerUnit = ");
    hair__wr_float(w, 0.01f / e.d.scale);
    hair__wr_str(w, e.d.up_axis == HAIR_UP_Z ? "\n    upAxis = \"Z\"\n)\n\n" : "\n    upAxis = \"Y\"\n)\n\n");
    hair__wr_str(w, "def Xform \"hair\" (\n    kind = \"component\"\n)\n{\n");
    hair__wr_str(w, "    def BasisCurves \"strands\"\n    {\n");
    hair__wr_str(w, "        uniform token type = \"linear\"\n        uniform token wrap = \"nonperiodic\"\n");
    hair__wr_str(w, "        int[] curveVertexCounts = [");
    for (k = 0; k < e.count; k++) {
        if (k) hair__wr_str(w, ", ");
        hair__wr_uint(w, e.out_vps);
    }
    hair__wr_str(w, "]\n        point3f[] points = [");
    k = 0;
    for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1)) {
        hair__export_strand(&e, i, pts);
        for (j = 0; j < e.out_vps; j++, k++) {
            if (k) hair__wr_str(w, ", ");
            wr_vec3(w, pts + 3 * j);
        }
    }
    hair__wr_str(w, "]\n        float3[] extent = [");
    wr_vec3(w, lo);
    hair__wr_str(w, ", ");
    wr_vec3(w, hi);
    hair__wr_str(w, "]\n        float[] widths = [");
    hair__wr_float(w, hair__export_width(&e));
    hair__wr_str(w, "] (\n            interpolation = \"constant\"\n        )\n");
    hair__wr_str(w, "        color3f[] primvars:displayColor = [");
    if (e.any_color) {
        k = 0;
        for (i = hair__export_next(&e, 0); i < ctx->owned; i = hair__export_next(&e, i + 1), k++) {
            if (k) hair__wr_str(w, ", ");
            hair__export_color(&e, i, rgb);
            wr_vec3(w, rgb);
        }
        hair__wr_str(w, "] (\n            interpolation = \"uniform\"\n        )\n");
    } else {
        rgb[0] = HAIR__EXPORT_BROWN_R;
        rgb[1] = HAIR__EXPORT_BROWN_G;
        rgb[2] = HAIR__EXPORT_BROWN_B;
        wr_vec3(w, rgb);
        hair__wr_str(w, "] (\n            interpolation = \"constant\"\n        )\n");
    }
    hair__wr_str(w, "    }\n}\n");
    return HAIR_OK;
}
