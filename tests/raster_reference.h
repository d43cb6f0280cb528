/*
 * Two renderers of the strands kept beside libhair's (raster.c) to judge
 * it: the brute-force picture its lines approximate, and the lines it drew
 * before. Both draw segment ids in the order given (hair_order_segments)
 * over float RGBA (row 0 at the top) with a z-buffer they test and never
 * write, as hair_raster_strands does, from the public strand view alone.
 *
 * reference_supersampled: every segment is the band one pixel wide around
 * its line, cut across its major axis at its ends, half-open at the far
 * one (the shape raster.c draws). A pixel's coverage is the share of its
 * 4 x 4 subsamples inside the band (centres of a regular grid), its colour
 * and depth the segment's at the pixel centre. In double precision, a
 * pixel at a time: slow, and independent of raster.c's column sampling.
 *
 * reference_wu: the preview's strand drawing before lines were box
 * filtered and tiled: Wu's lines with both ends drawn (a bead at every
 * joint), one segment after another over the whole picture. The bench
 * times it beside the new draw in the same run.
 */
#ifndef HAIR_TESTS_RASTER_REFERENCE_H
#define HAIR_TESTS_RASTER_REFERENCE_H

#include "hair/hair.h"

void reference_supersampled(float *rgba, const float *depth, uint32_t width, uint32_t height, const hair_camera *cam, const hair_strands_view *v,
                            const float *rgb, const uint32_t *order, uint32_t count, const hair_lod *lod);
void reference_wu(float *rgba, const float *depth, uint32_t width, uint32_t height, const hair_camera *cam, const hair_strands_view *v,
                  const float *rgb, const uint32_t *order, uint32_t count, const hair_lod *lod);
/* Root mean square difference of the RGB of two float RGBA pictures. */
double reference_rms(const float *a, const float *b, uint32_t width, uint32_t height);

#endif
