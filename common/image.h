/*
 * Image encoders shared by the command-line tool and the demo: PNG (8-bit
 * sRGB through libpng) and OpenEXR (RGBA half, ZIP, through OpenEXRCore),
 * from float RGBA pixels, row 0 at the top. Both encode into a malloc'd
 * memory buffer so the caller can write the file atomically. They return
 * 0 on success or -1 with a message in err.
 */
#ifndef HAIR_COMMON_IMAGE_H
#define HAIR_COMMON_IMAGE_H

#include <stddef.h>

/* linear -> sRGB, clamped, alpha kept; *out is malloc'd */
int image_encode_png(const float *rgba, int width, int height, unsigned char **out, size_t *out_len, char *err, size_t err_cap);
/* linear RGBA as half floats (channels A, B, G, R), ZIP compressed */
int image_encode_exr(const float *rgba, int width, int height, unsigned char **out, size_t *out_len, char *err, size_t err_cap);
/* Reads an RGBA EXR back into floats (planar decode: OpenEXR 3.1's
 * interleaved 4-half-to-float path swaps channels); *out is malloc'd. */
int image_decode_exr(const unsigned char *bytes, size_t len, float **out, int *width, int *height, char *err, size_t err_cap);
/* Chooses by the file name's extension (.png or .exr). */
int image_encode_by_name(const char *path, const float *rgba, int width, int height, unsigned char **out, size_t *out_len, char *err,
                         size_t err_cap);

#endif
