/*
 * hair info FILE: what a model file (.hairmodel), a cyHair .hair, a
 * TressFX .tfx or a USC-HairSalon .data file holds: format and version, strands, points, bounding
 * box and units. hair validate FILE: the same checks, silent but for the
 * verdict; exit status 0 for a valid file, 1 with the error message.
 */
#include "commands.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct file_facts {
    int32_t format;
    uint32_t version, strands, points, min_points, max_points, zero_length;
    float lo[3], hi[3];
    char units[96];
    hair_model_file_info model;
} file_facts;

static int examine(const char *path, const hair_import_desc *id, file_facts *f, char *err, size_t cap)
{
    unsigned char *buf;
    size_t len;
    int32_t format;
    memset(f, 0, sizeof *f);
    buf = tool_read_file(path, &len);
    if (!buf) {
        snprintf(err, cap, "cannot read the file");
        return -1;
    }
    format = hair_import_detect(buf, len);
    if (format == HAIR_FORMAT_MODEL) {
        hair_ctx *ctx;
        void *mem;
        hair_strands_view v;
        uint32_t i, c;
        char msg[512];
        hair_model_file_info_init(&f->model);
        if (hair_model_probe(buf, len, &f->model, msg, sizeof msg) != HAIR_OK) {
            snprintf(err, cap, "%s", msg);
            free(buf);
            return -1;
        }
        free(buf);
        ctx = tool_load_model_file(path, 0, 0, &mem);
        if (!ctx) {
            snprintf(err, cap, "the model does not load (see above)");
            return -1;
        }
        if (hair_update(ctx) != HAIR_OK) {
            snprintf(err, cap, "%s", hair_ctx_message(ctx));
            free(mem);
            return -1;
        }
        hair_strands_get_view(ctx, &v);
        f->format = format;
        f->version = f->model.version;
        f->strands = v.strand_count;
        f->points = v.strand_count * v.vertices_per_strand;
        f->min_points = f->max_points = v.strand_count ? v.vertices_per_strand : 0;
        for (i = 0; i < f->points; i++)
            for (c = 0; c < 3; c++) {
                float x = v.positions[3 * (size_t)i + c];
                if (!i || x < f->lo[c]) f->lo[c] = x;
                if (!i || x > f->hi[c]) f->hi[c] = x;
            }
        snprintf(f->units, sizeof f->units, "cm, y up");
        free(mem);
        return 0;
    } else {
        hair_import_info info;
        char msg[512];
        hair_import_info_init(&info);
        if (hair_import_probe(buf, len, id, &info, msg, sizeof msg) != HAIR_OK) {
            snprintf(err, cap, "%s", msg);
            free(buf);
            return -1;
        }
        free(buf);
        f->format = info.format;
        f->version = info.version;
        f->strands = info.strands;
        f->points = info.points;
        f->min_points = info.min_points;
        f->max_points = info.max_points;
        f->zero_length = info.zero_length_strands;
        memcpy(f->lo, info.box_min, sizeof f->lo);
        memcpy(f->hi, info.box_max, sizeof f->hi);
        if (id->scale == 1.0f)
            snprintf(f->units, sizeof f->units, "the file's own (not stated in %s files), %s up", f->format == HAIR_FORMAT_TFX ? "TressFX" : f->format == HAIR_FORMAT_USC ? "USC-HairSalon" : "cyHair",
                     id->up_axis == HAIR_UP_Z ? "z turned to y" : "y");
        else
            snprintf(f->units, sizeof f->units, "file units x %g, %s up", (double)id->scale, id->up_axis == HAIR_UP_Z ? "z turned to y" : "y");
        return 0;
    }
}

static int parse_import_opts(int argc, char **argv, const char **path, hair_import_desc *id, const char *cmd)
{
    int i;
    *path = NULL;
    hair_import_desc_init(id);
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--scale") && i + 1 < argc) {
            char *end;
            id->scale = strtof(argv[++i], &end);
            if (*end || !(id->scale > 0)) {
                fprintf(stderr, "hair %s: --scale %s: a positive number expected\n", cmd, argv[i]);
                return -1;
            }
        } else if (!strcmp(a, "--up") && i + 1 < argc) {
            if (tool_parse_up(argv[++i], &id->up_axis)) {
                fprintf(stderr, "hair %s: --up %s: y or z expected\n", cmd, argv[i]);
                return -1;
            }
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "hair %s: unknown option %s\n", cmd, a);
            return -1;
        } else if (!*path) {
            *path = a;
        } else {
            fprintf(stderr, "hair %s: one FILE expected\n", cmd);
            return -1;
        }
    }
    if (!*path) {
        fprintf(stderr, "usage: hair %s FILE [--scale F] [--up y|z]\n", cmd);
        return -1;
    }
    return 0;
}

int cmd_info(int argc, char **argv)
{
    const char *path;
    hair_import_desc id;
    file_facts f;
    char err[600];
    if (parse_import_opts(argc, argv, &path, &id, "info")) return 2;
    if (examine(path, &id, &f, err, sizeof err)) {
        fprintf(stderr, "hair info: %s: %s\n", path, err);
        return 1;
    }
    printf("file: %s\n", path);
    if (f.format == HAIR_FORMAT_TFX) printf("format: TressFX %u.0 (%s)\n", f.version, f.version == 2 ? "ASCII" : "binary");
    else if (f.format == HAIR_FORMAT_USC) printf("format: %s (no version field)\n", hair_format_name(f.format));
    else printf("format: %s, version %u\n", hair_format_name(f.format), f.version);
    if (f.format == HAIR_FORMAT_MODEL)
        printf("model: %u clusters (%u roots, %u leaves, depth %u), %u control points, seed %llu, hash %016llx\n", f.model.clusters, f.model.roots,
               f.model.leaves, f.model.max_depth, f.model.control_points, (unsigned long long)f.model.seed,
               (unsigned long long)f.model.model_hash);
    printf("strands: %u\n", f.strands);
    printf("points: %u (%u to %u per strand)\n", f.points, f.min_points, f.max_points);
    if (f.format != HAIR_FORMAT_MODEL) printf("zero-length strands: %u\n", f.zero_length);
    printf("bounding box: (%g, %g, %g) .. (%g, %g, %g)\n", (double)f.lo[0], (double)f.lo[1], (double)f.lo[2], (double)f.hi[0], (double)f.hi[1],
           (double)f.hi[2]);
    printf("size: %g x %g x %g\n", (double)(f.hi[0] - f.lo[0]), (double)(f.hi[1] - f.lo[1]), (double)(f.hi[2] - f.lo[2]));
    printf("units: %s\n", f.units);
    return 0;
}

int cmd_validate(int argc, char **argv)
{
    const char *path;
    hair_import_desc id;
    file_facts f;
    char err[600];
    if (parse_import_opts(argc, argv, &path, &id, "validate")) return 2;
    if (examine(path, &id, &f, err, sizeof err)) {
        fprintf(stderr, "hair validate: %s: invalid: %s\n", path, err);
        return 1;
    }
    printf("%s: valid %s (%u strands, %u points)\n", path, hair_format_name(f.format), f.strands, f.points);
    return 0;
}
