/*
 * The regression pictures of the renderer (tests/render_pictures.c): what
 * the render test compares and make render-references writes.
 */
#ifndef HAIR_TEST_RENDER_PICTURES_H
#define HAIR_TEST_RENDER_PICTURES_H

#include <hair/hair.h>

#define RENDER_PICTURE_STYLES 3
#define RENDER_PICTURE_SIZE 64 /* pixels a side, 8-bit RGB */

/* "default", "curly", "spikes": file names in tests/data/render (.ppm) */
extern const char *const render_picture_names[RENDER_PICTURE_STYLES];

/* Makes ctx's model style `which` (0 the default, 1 curls over every
 * second root, 2 short spikes), updated; 0, or -1 when a call fails. */
int render_picture_style(hair_ctx *ctx, int which);

/* Renders the model at 256 x 256 (head sphere, shadows, shading, order)
 * and averages 4 x 4 blocks into out (RENDER_PICTURE_SIZE^2 RGB bytes);
 * 0, or -1 when a call or an allocation fails. */
int render_picture(const hair_ctx *ctx, unsigned char *out);

#endif
