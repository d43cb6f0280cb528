/*
 * The software preview's picture (raster.c), whose message the one-call
 * preview (preview.c) reports into as well. Never installed.
 */
#ifndef HAIR_RASTER_H
#define HAIR_RASTER_H

#include "base.h"

#define HAIR__RASTER_MAGIC 0x54534152u

struct hair_raster {
    uint32_t magic;
    uint32_t width, height;
    float *rgba;  /* width x height x 4, row 0 at the top */
    float *depth; /* view-space depth per pixel */
    char message[HAIR__MESSAGE_BYTES];
};

#endif /* HAIR_RASTER_H */
