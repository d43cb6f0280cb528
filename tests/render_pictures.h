/*
 * The regression pictures of the renderer (tests/render_pictures.c): what
 * the render test compares and make render-references writes.
 */
#ifndef HAIR_TEST_RENDER_PICTURES_H
#define HAIR_TEST_RENDER_PICTURES_H

#include <hair/hair.h>

#define RENDER_PICTURE_STYLES 3
#define RENDER_PICTURE_MAX_SIZE 128 /* pixels a side, 8-bit RGB */

/* "default", "curly", "spikes": file names in tests/data/render (.ppm) */
extern const char *const render_picture_names[RENDER_PICTURE_STYLES];
/* Their sizes: 64, and 128 for curly, whose spirals 64 pixels cannot show. */
extern const int render_picture_sizes[RENDER_PICTURE_STYLES];

/* Makes ctx's model style `which` (0 the default, 1 the gallery's curly
 * style, 2 short spikes), updated; 0, or -1 when a call fails. */
int render_picture_style(hair_ctx *ctx, int which);

/* Renders the model at 4 size x 4 size (head sphere, shadows, shading,
 * order) and averages 4 x 4 blocks into out (size^2 RGB bytes); 0, or -1
 * when a call or an allocation fails. */
int render_picture(const hair_ctx *ctx, int size, unsigned char *out);

#endif
