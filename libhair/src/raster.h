/*
 * The software preview's picture (raster.c), whose message the one-call
 * preview (preview.c) reports into as well. Never installed.
 */
#ifndef HAIR_RASTER_H
#define HAIR_RASTER_H

#include "base.h"

#define HAIR__RASTER_MAGIC 0x54534152u

/* A strand segment on the screen, ready for its columns (raster.c): along
 * the major axis (x, or y when steep) it covers columns [lo, hi]; at a
 * column's centre m, with d = m - m0, the line is at n0 + d ns across, at
 * view depth z0 + d zs, of colour c0 + d cs, and half as thick across as
 * `half` says (sqrt(1 + ns^2) / 2). 64 bytes, one cache line; steep when
 * half is negative. */
typedef struct hair__segment {
    float c0[4], cs[4]; /* RGBA: alpha 1 and 0, so a pixel blends all four at once */
    float m0, n0, ns, z0, zs, half;
    int32_t lo, hi;
} hair__segment;

struct hair_raster {
    uint32_t magic;
    uint32_t width, height;
    uint32_t tiles_x, tiles_y; /* HAIR_RASTER_TILE pixels square, the last ones cut */
    float *rgba;  /* width x height x 4, row 0 at the top */
    float *depth; /* view-space depth per pixel */
    /* the strands binned into tiles (hair_raster_bin_strands), read by
     * hair_raster_draw_tiles; the arrays below tile_start live in the
     * caller's bins */
    uint32_t *tile_start;          /* tiles + 1: tile t lists entries [tile_start[t], tile_start[t + 1]) */
    uint32_t *tile_cursor;         /* tiles: where the scatter writes next */
    uint8_t *tile_depth;           /* tiles: 1 where the triangles wrote depth */
    int32_t binned;                /* 1 after a successful bin */
    const hair__segment *segments; /* by segment id */
    const uint32_t *order;         /* the order drawn (the caller's) */
    const uint32_t *entries;       /* order indices by tile, each tile's in order */
    const uint32_t *wide;          /* order indices of segments over more than 4 tiles: every tile looks at them */
    uint32_t wide_count;
    float alpha;
    char message[HAIR__MESSAGE_BYTES];
};

#endif /* HAIR_RASTER_H */
