/* PNG encoding of float RGBA through libpng, into memory. */
#include "image.h"

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct membuf {
    unsigned char *p;
    size_t n, cap;
    int failed;
} membuf;

static void mem_write(png_structp png, png_bytep data, png_size_t len)
{
    membuf *m = (membuf *)png_get_io_ptr(png);
    if (m->failed) return;
    if (m->n + len > m->cap) {
        size_t cap = m->cap ? m->cap * 2 : 65536;
        unsigned char *q;
        while (cap < m->n + len) cap *= 2;
        q = realloc(m->p, cap);
        if (!q) {
            m->failed = 1;
            return;
        }
        m->p = q;
        m->cap = cap;
    }
    memcpy(m->p + m->n, data, len);
    m->n += len;
}

static void mem_flush(png_structp png)
{
    (void)png;
}

static unsigned char to_srgb8(float v)
{
    double c;
    if (!(v > 0)) return 0;
    if (v >= 1) return 255;
    c = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
    return (unsigned char)(c * 255.0 + 0.5);
}

int image_encode_png(const float *rgba, int width, int height, unsigned char **out, size_t *out_len, char *err, size_t err_cap)
{
    png_structp png = NULL;
    png_infop info = NULL;
    unsigned char *volatile row = NULL; /* survives libpng's longjmp */
    membuf m = {0, 0, 0, 0};
    int y, x;
    *out = NULL;
    *out_len = 0;
    if (width < 1 || height < 1) {
        snprintf(err, err_cap, "png: bad size %d x %d", width, height);
        return -1;
    }
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    info = png ? png_create_info_struct(png) : NULL;
    row = malloc((size_t)width * 4);
    if (!png || !info || !row) {
        snprintf(err, err_cap, "png: out of memory");
        goto fail;
    }
    if (setjmp(png_jmpbuf(png))) {
        snprintf(err, err_cap, "png: libpng failed while encoding");
        goto fail;
    }
    png_set_write_fn(png, &m, mem_write, mem_flush);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    for (y = 0; y < height; y++) {
        const float *p = rgba + (size_t)y * width * 4;
        for (x = 0; x < width; x++) {
            float a = p[4 * x + 3];
            row[4 * x] = to_srgb8(p[4 * x]);
            row[4 * x + 1] = to_srgb8(p[4 * x + 1]);
            row[4 * x + 2] = to_srgb8(p[4 * x + 2]);
            row[4 * x + 3] = (unsigned char)(a <= 0 ? 0 : a >= 1 ? 255 : a * 255.0f + 0.5f);
        }
        png_write_row(png, row);
    }
    png_write_end(png, NULL);
    if (m.failed) {
        snprintf(err, err_cap, "png: out of memory");
        goto fail;
    }
    png_destroy_write_struct(&png, &info);
    free(row);
    *out = m.p;
    *out_len = m.n;
    return 0;
fail:
    if (png) png_destroy_write_struct(&png, info ? &info : NULL);
    free(row);
    free(m.p);
    return -1;
}

int image_encode_by_name(const char *path, const float *rgba, int width, int height, unsigned char **out, size_t *out_len, char *err,
                         size_t err_cap)
{
    size_t n = strlen(path);
    if (n >= 4 && (!strcmp(path + n - 4, ".png") || !strcmp(path + n - 4, ".PNG")))
        return image_encode_png(rgba, width, height, out, out_len, err, err_cap);
    if (n >= 4 && (!strcmp(path + n - 4, ".exr") || !strcmp(path + n - 4, ".EXR")))
        return image_encode_exr(rgba, width, height, out, out_len, err, err_cap);
    snprintf(err, err_cap, "%s: unknown image type (use .png or .exr)", path);
    return -1;
}
