/* The check shared by the importer fuzz targets: a probe that succeeds
 * must import the same counts into buffers of exactly the probed size
 * (colours and root uv asked for too, so their paths run). */
#ifndef HAIR_FUZZ_IMPORT_CHECK_H
#define HAIR_FUZZ_IMPORT_CHECK_H

#include <hair/hair.h>

#include <stdint.h>
#include <stdlib.h>

static int fuzz_import(const uint8_t *data, size_t size, int32_t format)
{
    hair_import_desc d;
    hair_import_info info, info2;
    hair_ref_strands s;
    char msg[256];
    hair_import_desc_init(&d);
    d.format = format;
    hair_import_info_init(&info);
    if (hair_import_probe(data, size, &d, &info, msg, sizeof msg) != HAIR_OK) return 0;
    if (info.points > (1u << 24)) return 0; /* valid but too large to copy here */
    hair_ref_strands_init(&s);
    s.strands_cap = info.strands;
    s.points_cap = info.points;
    s.positions = (float *)malloc(12 * (size_t)info.points + 1);
    s.first_point = (uint32_t *)malloc(4 * ((size_t)info.strands + 1));
    s.colors = (float *)malloc(12 * (size_t)info.points + 1);
    s.strand_uv = (float *)malloc(8 * (size_t)info.strands + 1);
    if (!s.positions || !s.first_point || !s.colors || !s.strand_uv) abort();
    if (hair_import(data, size, &d, &s, &info2, msg, sizeof msg) != HAIR_OK) abort();
    if (s.strand_count != info.strands || s.point_count != info.points || s.first_point[s.strand_count] != s.point_count) abort();
    free(s.positions);
    free(s.first_point);
    free(s.colors);
    free(s.strand_uv);
    return 0;
}

#endif
