/*
 * Tests of the command-line tool's pure parts and of `hair render` end to
 * end: EXR and PNG encoding (decoded again), atomic writes, a rendered
 * picture. Ends with "N passed, N failed".
 */
#define _POSIX_C_SOURCE 200809L
#include "../../common/atomic_file.h"
#include "../../common/image.h"

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int passed, failed;

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond)) {                                                     \
            fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);\
            failed++;                                                      \
            return;                                                        \
        }                                                                  \
    } while (0)

static char dir[256];

/* A picture whose channels all differ, so a swap of any two shows. */
static float *pattern(int w, int h)
{
    float *p = malloc(sizeof(float) * 4 * w * h);
    int i;
    for (i = 0; p && i < w * h; i++) {
        p[4 * i] = 0.1f + 0.8f * (float)(i % w) / (float)w;
        p[4 * i + 1] = 0.25f;
        p[4 * i + 2] = 0.9f - 0.5f * (float)(i / w) / (float)h;
        p[4 * i + 3] = 0.6f;
    }
    return p;
}

static void exr_round_trip_keeps_channels(void)
{
    const int w = 67, h = 45; /* odd, with a partial last chunk */
    float *p = pattern(w, h), *q = NULL;
    unsigned char *b = NULL;
    size_t n, i;
    int W, H;
    char err[256];
    double worst = 0;
    CHECK(p);
    CHECK(image_encode_exr(p, w, h, &b, &n, err, sizeof err) == 0);
    CHECK(n > 100 && !memcmp(b, "\x76\x2f\x31\x01", 4));
    CHECK(image_decode_exr(b, n, &q, &W, &H, err, sizeof err) == 0);
    CHECK(W == w && H == h);
    for (i = 0; i < (size_t)(4 * w * h); i++)
        if (fabs(q[i] - p[i]) > worst) worst = fabs(q[i] - p[i]);
    CHECK(worst < 1e-3); /* half precision */
    CHECK(fabs(q[1] - 0.25f) < 1e-3 && fabs(q[3] - 0.6f) < 1e-3); /* G and A where they belong */
    CHECK(image_decode_exr(b, n / 2, &q, &W, &H, err, sizeof err) != 0); /* truncated */
    free(p);
    free(q);
    free(b);
    passed++;
}

/* Linear to 8-bit sRGB by IEC 61966-2-1. */
static int srgb8(double v)
{
    double c = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
    return (int)floor(c * 255 + 0.5);
}

/* The PNG decoded by libpng (its simplified reader, not our encoder's
 * code): the size, every pixel in sRGB from the linear pattern within one
 * level, row 0 at the top, channels in order; green is linear 0.25 = sRGB
 * 0.537, 137 exactly, alpha 0.6 is 153. */
static void png_encodes(void)
{
    const int w = 31, h = 17;
    float *p = pattern(w, h);
    unsigned char *b = NULL, *px = NULL;
    png_image img;
    size_t n, i;
    int worst = 0;
    char err[256];
    CHECK(p);
    CHECK(image_encode_png(p, w, h, &b, &n, err, sizeof err) == 0);
    CHECK(n > 50 && !memcmp(b, "\x89PNG\r\n\x1a\n", 8));
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    CHECK(png_image_begin_read_from_memory(&img, b, n));
    CHECK(img.width == (png_uint_32)w && img.height == (png_uint_32)h);
    img.format = PNG_FORMAT_RGBA;
    px = malloc(PNG_IMAGE_SIZE(img));
    CHECK(px && png_image_finish_read(&img, NULL, px, 0, NULL));
    for (i = 0; i < (size_t)w * h; i++) {
        int c;
        for (c = 0; c < 3; c++) {
            int e = abs((int)px[4 * i + c] - srgb8(p[4 * i + c]));
            if (e > worst) worst = e;
        }
        CHECK(px[4 * i + 1] == 137 && px[4 * i + 3] == 153);
    }
    CHECK(worst <= 1);
    CHECK(px[0] < px[4 * (w - 1)] && px[2] > px[4 * (size_t)w * (h - 1) + 2]); /* red grows to the right, blue falls downwards */
    free(px);
    free(b);
    CHECK(image_encode_by_name("x.tga", p, w, h, &b, &n, err, sizeof err) != 0 && strstr(err, "unknown image type"));
    free(p);
    passed++;
}

static void atomic_write_replaces(void)
{
    char path[512], buf[64], err[256];
    FILE *f;
    size_t n;
    snprintf(path, sizeof path, "%s/a.txt", dir);
    CHECK(atomic_write_file(path, "first", 5, err, sizeof err) == 0);
    CHECK(atomic_write_file(path, "second", 6, err, sizeof err) == 0);
    f = fopen(path, "rb");
    CHECK(f);
    n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    CHECK(n == 6 && !memcmp(buf, "second", 6));
    snprintf(path, sizeof path, "%s/no/such/dir/a.txt", dir);
    CHECK(atomic_write_file(path, "x", 1, err, sizeof err) != 0 && strstr(err, "cannot create"));
    passed++;
}

static unsigned char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    unsigned char *b;
    long n;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) { free(b); b = NULL; }
    fclose(f);
    *len = (size_t)n;
    return b;
}

/* hair render builtin:default: the hair covers a good part of the picture
 * in hair colours, a picture without shadows is lighter, the same picture
 * as PNG is the EXR's in sRGB, a fill light lightens it, --front-back puts
 * two views side by side, and `hair styles` names the gallery. */
static void render_command(const char *tool)
{
    char cmd[1024], path[512], path2[512], err[256];
    unsigned char *b, *png;
    float *px, *px2;
    size_t n, i, hair = 0;
    int W, H, worst = 0;
    double sum = 0, sum2 = 0;
    png_image img;
    snprintf(path, sizeof path, "%s/r.exr", dir);
    snprintf(path2, sizeof path2, "%s/r2.exr", dir);
    snprintf(cmd, sizeof cmd, "%s render builtin:default -o %s --size 128x128 > /dev/null", tool, path);
    CHECK(system(cmd) == 0);
    snprintf(cmd, sizeof cmd, "%s render builtin:default -o %s --size 128x128 --no-shadows > /dev/null", tool, path2);
    CHECK(system(cmd) == 0);
    b = slurp(path, &n);
    CHECK(b && image_decode_exr(b, n, &px, &W, &H, err, sizeof err) == 0);
    free(b);
    b = slurp(path2, &n);
    CHECK(b && image_decode_exr(b, n, &px2, &W, &H, err, sizeof err) == 0);
    free(b);
    CHECK(W == 128 && H == 128);
    for (i = 0; i < (size_t)W * H; i++) {
        const float *p = px + 4 * i;
        if (p[0] > p[2] + 0.05f) hair++; /* brown, not the grey-blue background */
        sum += p[0] + p[1] + p[2];
        sum2 += px2[4 * i] + px2[4 * i + 1] + px2[4 * i + 2];
    }
    CHECK(hair > (size_t)W * H / 10);
    CHECK(sum < sum2); /* shadows darken */
    snprintf(path2, sizeof path2, "%s/r.png", dir);
    snprintf(cmd, sizeof cmd, "%s render builtin:default -o %s --size 128x128 > /dev/null", tool, path2);
    CHECK(system(cmd) == 0);
    b = slurp(path2, &n);
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    CHECK(b && png_image_begin_read_from_memory(&img, b, n) && img.width == 128 && img.height == 128);
    img.format = PNG_FORMAT_RGBA;
    png = malloc(PNG_IMAGE_SIZE(img));
    CHECK(png && png_image_finish_read(&img, NULL, png, 0, NULL));
    free(b);
    for (i = 0; i < (size_t)W * H * 4; i++) { /* the EXR is half floats: within a level or two */
        int e = abs((int)png[i] - (i % 4 == 3 ? (int)floor(px[i] * 255 + 0.5) : srgb8(px[i] < 0 ? 0 : px[i] > 1 ? 1 : px[i])));
        if (e > worst) worst = e;
    }
    free(png);
    printf("  tools: hair render's PNG differs from its EXR in sRGB by at most %d of 255\n", worst);
    CHECK(worst <= 2);
    /* a fill light adds light; --front-back puts the view from behind beside it */
    snprintf(path2, sizeof path2, "%s/r3.exr", dir);
    snprintf(cmd, sizeof cmd, "%s render builtin:default -o %s --size 128x128 --fill -0.8,0.2,0.4 --front-back --threads 3 > /dev/null", tool, path2);
    CHECK(system(cmd) == 0);
    free(px2);
    b = slurp(path2, &n);
    CHECK(b && image_decode_exr(b, n, &px2, &W, &H, err, sizeof err) == 0);
    free(b);
    CHECK(W == 256 && H == 128);
    sum2 = 0;
    for (i = 0; i < 128; i++) {
        size_t x;
        for (x = 0; x < 128; x++) sum2 += px2[4 * (i * 256 + x)] + px2[4 * (i * 256 + x) + 1] + px2[4 * (i * 256 + x) + 2];
    }
    CHECK(sum2 > sum); /* the front half, lit by the key and the fill */
    snprintf(cmd, sizeof cmd, "%s render builtin:default -o %s --fill 0,0,0 2> /dev/null", tool, path2);
    CHECK(system(cmd) != 0);
    snprintf(cmd, sizeof cmd, "%s styles | grep -qx ponytail", tool);
    CHECK(system(cmd) == 0);
    snprintf(cmd, sizeof cmd, "%s render builtin:default -o %s/x.tga 2> /dev/null", tool, dir);
    CHECK(system(cmd) != 0);
    snprintf(cmd, sizeof cmd, "%s render 2> /dev/null", tool);
    CHECK(system(cmd) != 0);
    free(px);
    free(px2);
    passed++;
}

int main(int argc, char **argv)
{
    char rm[300];
    snprintf(dir, sizeof dir, "%s/hair-tools-test-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(dir)) return 1;
    exr_round_trip_keeps_channels();
    png_encodes();
    atomic_write_replaces();
    if (argc > 1) render_command(argv[1]);
    snprintf(rm, sizeof rm, "rm -rf %s", dir);
    if (system(rm) != 0) fprintf(stderr, "could not remove %s\n", dir);
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
