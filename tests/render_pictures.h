/*
 * The regression pictures of the renderer (tests/render_pictures.c): four
 * scenes of the built-in model rendered by hair_preview_render at full
 * resolution, compared byte for byte with tests/data/render/NAME.ppm. Shared
 * by the render test (which only reads the references) and by
 * gen-render-references (which writes them: make render-references, or
 * checks a build against them: --check, as the mutation check does).
 */
#ifndef HAIR_TESTS_RENDER_PICTURES_H
#define HAIR_TESTS_RENDER_PICTURES_H

#include "hair/hair.h"

#define RENDER_PICTURE_SIZE 128
#define RENDER_PICTURE_STYLES 4
#define RENDER_PICTURE_BYTES (RENDER_PICTURE_SIZE * RENDER_PICTURE_SIZE * 3)

/* The renderer is deterministic (no FMA contraction, tabulated trig, a
 * fixed order of every sum): a build that keeps its behaviour makes the
 * same bytes, and one that reorders float operations can at most flip a
 * byte by a level where a value sits on a rounding edge. So a picture
 * passes when no byte is off by more than one level and the RMS is below
 * RENDER_PICTURE_RMS (in [0, 1]): 1.8e-5 per flipped byte, about 30 of the
 * 49,152. The smallest change tests/check-picture-mutations.sh makes
 * measures 7.6e-3 (twice the kappa, on the default scene). */
#define RENDER_PICTURE_RMS 1e-4
#define RENDER_PICTURE_MAX_LEVELS 1

extern const char *const render_picture_names[RENDER_PICTURE_STYLES];

/* Builds scene `which` (0..RENDER_PICTURE_STYLES-1) into ctx, a fresh
 * context of the default desc, and updates it. 0 or -1. */
int render_picture_style(hair_ctx *ctx, int which);
/* Renders scene `which` of ctx (after render_picture_style) as 8-bit RGB,
 * RENDER_PICTURE_BYTES, row 0 at the top. 0 or -1 (the reason on stderr). */
int render_picture(const hair_ctx *ctx, int which, unsigned char *out);
/* The RMS (in [0, 1]) and the largest difference in levels of two 8-bit
 * pictures; 1 when they pass RENDER_PICTURE_RMS and
 * RENDER_PICTURE_MAX_LEVELS, else 0. */
int render_picture_compare(const unsigned char *a, const unsigned char *b, double *rms, int *max_levels);
/* Reads an RENDER_PICTURE_SIZE-square binary PPM; 0 or -1. */
int render_picture_read(const char *path, unsigned char *out);

#endif
