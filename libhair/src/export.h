/*
 * The exporters (export.c, export_strands.c, text_out.c, export_hair.c,
 * export_usda.c, export_tfx.c, export_obj.c): the strands an export
 * writes, the text writer, and the formats export.c dispatches to. Never
 * installed.
 */
#ifndef HAIR_EXPORT_H
#define HAIR_EXPORT_H

#include "context.h"
#include "bytes.h"

/* Default colour of a strand whose clusters have none (shade.c's brown). */
#define HAIR__EXPORT_BROWN_R 0.36f
#define HAIR__EXPORT_BROWN_G 0.22f
#define HAIR__EXPORT_BROWN_B 0.12f

/* One export: the resolved desc, the selected strands (level of detail) and
 * the resampling weights shared by every strand (Catmull-Rom through the
 * generated vertices, uniform in the vertex index, phantom ends 2P0 - P1). */
typedef struct hair__export {
    const hair_ctx *ctx;
    char *msg;        /* the caller's message buffer (may be NULL) */
    size_t msg_cap;
    hair_export_desc d;
    uint32_t count;   /* selected strands */
    uint32_t in_vps;  /* vertices per strand in the strand buffer */
    uint32_t out_vps; /* vertices per exported strand */
    int32_t any_color; /* some selected strand has a cluster colour */
    int32_t identity; /* out_vps == in_vps: vertices copied as they are */
    uint32_t seg[HAIR_MAX_SEGMENTS + 1];  /* per output vertex: the input interval i */
    float w[HAIR_MAX_SEGMENTS + 1][4];    /* weights of P(i-1), P(i), P(i+1), P(i+2) */
} hair__export;

/* ---- the strands an export writes (export_strands.c) ---- */

/* Checks the desc and the context (strands up to date), selects the
 * strands. out_vps 0: desc.segments + 1 (or the model's). Errors are
 * reported in msg (may be NULL) naming `what`. */
hair_result hair__export_begin(const hair_ctx *ctx, const hair_export_desc *desc, uint32_t out_vps, const char *what, char *msg, size_t msg_cap,
                               hair__export *e);
/* The first selected strand index >= i (strand_count when none). */
uint32_t hair__export_next(const hair__export *e, uint32_t i);
/* Strand i of the buffer resampled to out_vps vertices, scaled and turned
 * to the desc's up axis: out holds 3 * out_vps floats. */
void hair__export_strand(const hair__export *e, uint32_t i, float *out);
/* The colour strand i draws with (its owner's, inherited, else brown). */
void hair__export_color(const hair__export *e, uint32_t i, float rgb[3]);
/* Strand width in output units. */
float hair__export_width(const hair__export *e);

/* ---- ASCII output through the counting writer (text_out.c) ---- */
void hair__wr_str(hair__wr *w, const char *s);
void hair__wr_uint(hair__wr *w, uint64_t v);
/* Shortest of %.9g's digits that still reads back as the same float: 9
 * significant digits, trailing zeros dropped, -0 as 0, exponent form
 * outside 1e-5..1e9. Non-finite values never reach it. */
void hair__wr_float(hair__wr *w, float f);

/* ---- the formats (export_*.c), called by hair_export (export.c) ---- */
hair_result hair__export_hair(const hair_ctx *ctx, const hair_export_desc *desc, hair__wr *w, char *msg, size_t msg_cap);
hair_result hair__export_usda(const hair_ctx *ctx, const hair_export_desc *desc, hair__wr *w, char *msg, size_t msg_cap);
hair_result hair__export_tfx(const hair_ctx *ctx, const hair_export_desc *desc, hair__wr *w, char *msg, size_t msg_cap);
hair_result hair__export_obj(const hair_ctx *ctx, const hair_export_desc *desc, hair__wr *w, char *msg, size_t msg_cap);

#endif /* HAIR_EXPORT_H */
