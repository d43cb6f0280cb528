/*
 * hair_export: the dispatch by format to the writers (export_hair.c,
 * export_usda.c, export_tfx.c, export_obj.c, which share
 * export_strands.c), the size query through the counting writer (bytes.h)
 * and the formats' names. No paper section: exports are for other tools.
 */
#include "export.h"

hair_result hair_export(const hair_ctx *ctx, int32_t format, const hair_export_desc *desc, void *buf, size_t cap, size_t *written, char *message,
                        size_t message_cap)
{
    hair__wr w;
    hair_result r;
    if (written) *written = 0;
    if (!ctx) return HAIR_E_ARGUMENT;
    w.buf = (unsigned char *)buf;
    w.cap = buf ? cap : 0;
    w.at = 0;
    switch (format) {
    case HAIR_FORMAT_HAIR: r = hair__export_hair(ctx, desc, &w, message, message_cap); break;
    case HAIR_FORMAT_USDA: r = hair__export_usda(ctx, desc, &w, message, message_cap); break;
    case HAIR_FORMAT_TFX: r = hair__export_tfx(ctx, desc, &w, message, message_cap); break;
    case HAIR_FORMAT_OBJ: r = hair__export_obj(ctx, desc, &w, message, message_cap); break;
    default: return hair__fail(message, message_cap, HAIR_E_ARGUMENT, "hair_export: format = %d is not a HAIR_FORMAT_* export format", (int)format);
    }
    if (r) return r;
    if (written) *written = w.at;
    if (buf && w.at > cap)
        return hair__fail(message, message_cap, HAIR_E_CAPACITY, "hair_export: the file needs %u bytes, the buffer has %u", (unsigned)w.at, (unsigned)cap);
    return HAIR_OK;
}

const char *hair_format_name(int32_t format)
{
    switch (format) {
    case HAIR_FORMAT_MODEL: return "libhair model";
    case HAIR_FORMAT_HAIR: return "cyHair .hair";
    case HAIR_FORMAT_USDA: return "USD ASCII .usda";
    case HAIR_FORMAT_TFX: return "TressFX .tfx";
    case HAIR_FORMAT_OBJ: return "OBJ polylines";
    case HAIR_FORMAT_USC: return "USC-HairSalon .data";
    default: return "unknown";
    }
}
