/*
 * The render test's reference pictures (tests/render_pictures.c) as binary
 * PPMs in DIR:
 *   gen-render-references DIR           writes them (make render-references;
 *                                       never the tests: a reference changes
 *                                       only in a commit that says why the new
 *                                       picture is right, after looking at it)
 *   gen-render-references --check DIR   compares this build's pictures with
 *                                       them, one line each (RMS, largest
 *                                       difference in levels); exit 1 when one
 *                                       fails (the mutation check's probe)
 */
#include "render_pictures.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int write_ppm(const char *path, const unsigned char *rgb)
{
    FILE *f = fopen(path, "wb");
    int ok;
    if (!f) return -1;
    ok = fprintf(f, "P6\n%d %d\n255\n", RENDER_PICTURE_SIZE, RENDER_PICTURE_SIZE) > 0 && fwrite(rgb, 1, RENDER_PICTURE_BYTES, f) == RENDER_PICTURE_BYTES;
    return fclose(f) == 0 && ok ? 0 : -1;
}

int main(int argc, char **argv)
{
    static unsigned char pic[RENDER_PICTURE_BYTES], ref[RENDER_PICTURE_BYTES];
    const int check = argc == 3 && !strcmp(argv[1], "--check");
    const char *dir = argv[argc - 1];
    hair_ctx_desc d;
    size_t bytes;
    int i, failed = 0;
    if (argc != 2 && !check) {
        fprintf(stderr, "usage: gen-render-references [--check] DIR\n");
        return 2;
    }
    hair_ctx_desc_init(&d);
    bytes = hair_ctx_size(&d);
    for (i = 0; i < RENDER_PICTURE_STYLES; i++) {
        const char *name = render_picture_names[i];
        void *mem = malloc(bytes); /* a fresh context for every scene, as the test makes */
        hair_ctx *ctx;
        char path[1024];
        if (!mem || hair_ctx_init(&d, mem, bytes, &ctx) != HAIR_OK) {
            fprintf(stderr, "gen-render-references: cannot make a context\n");
            return 1;
        }
        snprintf(path, sizeof path, "%s/%s.ppm", dir, name);
        if (render_picture_style(ctx, i) != 0 || render_picture(ctx, i, pic) != 0) {
            fprintf(stderr, "gen-render-references: %s: %s\n", name, hair_ctx_message(ctx));
            return 1;
        }
        if (check) {
            double rms;
            int levels, ok;
            if (render_picture_read(path, ref) != 0) {
                fprintf(stderr, "gen-render-references: %s: missing or not a %d x %d PPM\n", path, RENDER_PICTURE_SIZE, RENDER_PICTURE_SIZE);
                return 1;
            }
            ok = render_picture_compare(pic, ref, &rms, &levels);
            printf("%s %s: RMS %.6f, largest difference %d levels\n", ok ? "same" : "DIFFERS", name, rms, levels);
            failed += !ok;
        } else {
            if (write_ppm(path, pic) != 0) {
                fprintf(stderr, "gen-render-references: cannot write %s\n", path);
                return 1;
            }
            printf("wrote %s\n", path);
        }
        free(mem);
    }
    return failed ? 1 : 0;
}
