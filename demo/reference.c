/*
 * Reference strands: hair made by others (TressFX .tfx 2.0/3.0/4.0, cyHair
 * .hair, USC-HairSalon .data) read through libhair's importers and drawn as
 * an overlay, so an artist can sculpt toward them (the same reading serves
 * the import as editable hair, import_fit.c). The file's coordinates are scaled, turned
 * to y up if the file is z up, and, if asked, moved so the strands sit on
 * the head: their box centred over the origin in x and z, its top 1 cm
 * above the crown.
 */
#include "app.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void app_clear_reference(app *a)
{
    free(a->ref_lines);
    a->ref_lines = NULL;
    a->ref_n = 0;
    a->ref_strands = 0;
    a->ref_version++;
}

static unsigned char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    unsigned char *b = NULL;
    long n;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0) {
        b = malloc((size_t)n + 1);
        if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
            free(b);
            b = NULL;
        }
        *len = (size_t)n;
    }
    fclose(f);
    return b;
}

int app_read_strands(app *a, const char *what, const char *path, float scale, int z_up, int place_on_head, hair_ref_strands *rs)
{
    hair_import_desc d;
    hair_import_info info;
    unsigned char *bytes;
    char msg[256];
    size_t len = 0;
    uint32_t i;
    int c;
    hair_ref_strands_init(rs);
    bytes = read_all(path, &len);
    if (!bytes) {
        app_status(a, "%s: cannot read %.200s", what, path);
        return -1;
    }
    hair_import_desc_init(&d);
    d.scale = scale > 0 ? scale : 1.0f;
    d.up_axis = z_up ? HAIR_UP_Z : HAIR_UP_Y;
    hair_import_info_init(&info);
    if (hair_import_probe(bytes, len, &d, &info, msg, sizeof msg) != HAIR_OK) {
        app_status(a, "%s: %.100s: %.140s", what, path, msg);
        free(bytes);
        return -1;
    }
    rs->strands_cap = info.strands;
    rs->points_cap = info.points;
    rs->positions = malloc(sizeof(float) * 3 * (info.points ? info.points : 1));
    rs->first_point = malloc(sizeof(uint32_t) * ((size_t)info.strands + 1));
    if (!rs->positions || !rs->first_point || hair_import(bytes, len, &d, rs, &info, msg, sizeof msg) != HAIR_OK) {
        app_status(a, "%s: %.100s: %.140s", what, path, rs->positions && rs->first_point ? msg : "out of memory");
        free(rs->positions);
        free(rs->first_point);
        hair_ref_strands_init(rs);
        free(bytes);
        return -1;
    }
    free(bytes);
    if (place_on_head) {
        float shift[3];
        shift[0] = -0.5f * (info.box_min[0] + info.box_max[0]);
        shift[1] = 10.0f - info.box_max[1];
        shift[2] = -0.5f * (info.box_min[2] + info.box_max[2]);
        for (i = 0; i < rs->point_count; i++)
            for (c = 0; c < 3; c++) rs->positions[3 * i + c] += shift[c];
    }
    return 0;
}

int app_load_reference(app *a, const char *path, float scale, int z_up, int place_on_head)
{
    hair_ref_strands rs;
    float *lines = NULL;
    size_t n = 0;
    uint32_t i, k;
    if (app_read_strands(a, "reference", path, scale, z_up, place_on_head, &rs)) return -1;
    /* GL_LINES: two vertices per segment */
    lines = malloc(sizeof(float) * 6 * (rs.point_count ? rs.point_count : 1));
    if (!lines) {
        app_status(a, "reference: out of memory");
        free(rs.positions);
        free(rs.first_point);
        return -1;
    }
    for (i = 0; i < rs.strand_count; i++)
        for (k = rs.first_point[i]; k + 1 < rs.first_point[i + 1]; k++) {
            int c;
            for (c = 0; c < 3; c++) {
                lines[n + c] = rs.positions[3 * k + c];
                lines[n + 3 + c] = rs.positions[3 * (k + 1) + c];
            }
            n += 6;
        }
    free(rs.positions);
    free(rs.first_point);
    app_clear_reference(a);
    a->ref_lines = lines;
    a->ref_n = n;
    a->ref_strands = rs.strand_count;
    a->rs.show_reference = 1;
    app_status(a, "reference: %.180s: %u strands, %u points", path, rs.strand_count, rs.point_count);
    return 0;
}
