/*
 * hair export MODEL OUT: the model's strands in another tool's format,
 * chosen by OUT's extension (.hair cyHair, .usda USD BasisCurves, .tfx
 * TressFX 4.0, .obj polylines) at the level of detail asked for, or the
 * model itself (.hairmodel). Written atomically: a crash never leaves a
 * half-written OUT.
 */
#include "commands.h"
#include "../../common/atomic_file.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int parse_u32(const char *s, uint32_t max, uint32_t *out)
{
    char *end;
    unsigned long v = strtoul(s, &end, 10);
    if (!*s || *end || v > max) return -1;
    *out = (uint32_t)v;
    return 0;
}

static int parse_float(const char *s, float *out)
{
    char *end;
    float v = strtof(s, &end);
    if (!*s || *end || !(v == v)) return -1;
    *out = v;
    return 0;
}

int cmd_export(int argc, char **argv)
{
    const char *model = NULL, *out = NULL, *ext;
    hair_export_desc d;
    hair_ctx *ctx;
    int32_t format;
    unsigned char *buf;
    size_t need = 0, written = 0;
    char err[512];
    hair_result r;
    int i, rc = 1;
    hair_export_desc_init(&d);
    for (i = 0; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int bad = 0;
        if (!strcmp(a, "--strands") && v) bad = parse_u32(argv[++i], 1u << 22, &d.max_strands);
        else if (!strcmp(a, "--segments") && v) bad = parse_u32(argv[++i], HAIR_MAX_SEGMENTS, &d.segments);
        else if (!strcmp(a, "--scale") && v) bad = parse_float(argv[++i], &d.scale);
        else if (!strcmp(a, "--width") && v) bad = parse_float(argv[++i], &d.width);
        else if (!strcmp(a, "--up") && v) bad = tool_parse_up(argv[++i], &d.up_axis);
        else if (!strcmp(a, "--info") && v) d.info = argv[++i];
        else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "hair export: unknown option %s\n", a);
            return 2;
        } else if (!model) model = a;
        else if (!out) out = a;
        else {
            fprintf(stderr, "hair export: one MODEL and one OUT expected\n");
            return 2;
        }
        if (bad) {
            fprintf(stderr, "hair export: %s %s: bad value\n", a, argv[i]);
            return 2;
        }
    }
    if (!model || !out) {
        fprintf(stderr, "usage: hair export MODEL OUT.hair|.usda|.tfx|.obj|.hairmodel [--strands N] [--segments S] [--scale F] [--width CM] [--up y|z]\n");
        return 2;
    }
    ext = tool_extension(out);
    if (!strcmp(ext, ".hair")) format = HAIR_FORMAT_HAIR;
    else if (!strcmp(ext, ".usda")) format = HAIR_FORMAT_USDA;
    else if (!strcmp(ext, ".tfx")) format = HAIR_FORMAT_TFX;
    else if (!strcmp(ext, ".obj")) format = HAIR_FORMAT_OBJ;
    else if (!strcmp(ext, ".hairmodel")) format = HAIR_FORMAT_MODEL;
    else {
        fprintf(stderr, "hair export: %s: unknown extension '%s' (.hair, .usda, .tfx, .obj or .hairmodel)\n", out, ext);
        return 2;
    }
    ctx = tool_load_model(model, 0, 0, NULL);
    if (!ctx) return 1;
    if (format == HAIR_FORMAT_MODEL) {
        need = hair_model_save_size(ctx);
    } else {
        if (hair_update(ctx) != HAIR_OK) {
            fprintf(stderr, "hair export: %s\n", hair_ctx_message(ctx));
            tool_free_model(ctx);
            return 1;
        }
        if (hair_export(ctx, format, &d, NULL, 0, &need, err, sizeof err) != HAIR_OK) {
            fprintf(stderr, "hair export: %s\n", err);
            tool_free_model(ctx);
            return 1;
        }
    }
    buf = (unsigned char *)malloc(need ? need : 1);
    if (!buf) {
        fprintf(stderr, "hair export: out of memory for %zu bytes\n", need);
        tool_free_model(ctx);
        return 1;
    }
    r = format == HAIR_FORMAT_MODEL ? hair_model_save(ctx, buf, need, &written, err, sizeof err)
                                    : hair_export(ctx, format, &d, buf, need, &written, err, sizeof err);
    if (r != HAIR_OK) {
        fprintf(stderr, "hair export: %s\n", err);
    } else if (atomic_write_file(out, buf, written, err, sizeof err) != 0) {
        fprintf(stderr, "hair export: %s\n", err);
    } else {
        printf("%s: %s, %zu bytes\n", out, hair_format_name(format), written);
        rc = 0;
    }
    free(buf);
    tool_free_model(ctx);
    return rc;
}
