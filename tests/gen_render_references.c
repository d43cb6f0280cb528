/*
 * Writes the render test's reference pictures (tests/render_pictures.c) as
 * binary PPMs: gen-render-references DIR writes DIR/default.ppm,
 * DIR/curly.ppm and DIR/spikes.ppm. Run by make render-references, never by
 * the tests: a reference changes only in a commit that says why the new
 * picture is right (look at it first).
 */
#include "render_pictures.h"

#include <stdio.h>
#include <stdlib.h>

static int write_ppm(const char *path, int size, const unsigned char *rgb)
{
    FILE *f = fopen(path, "wb");
    const size_t n = (size_t)size * size * 3;
    int ok;
    if (!f) return -1;
    ok = fprintf(f, "P6\n%d %d\n255\n", size, size) > 0 && fwrite(rgb, 1, n, f) == n;
    return fclose(f) == 0 && ok ? 0 : -1;
}

int main(int argc, char **argv)
{
    static unsigned char pic[RENDER_PICTURE_MAX_SIZE * RENDER_PICTURE_MAX_SIZE * 3];
    hair_ctx_desc d;
    size_t bytes;
    int i;
    if (argc != 2) {
        fprintf(stderr, "usage: gen-render-references DIR\n");
        return 2;
    }
    hair_ctx_desc_init(&d);
    bytes = hair_ctx_size(&d);
    for (i = 0; i < RENDER_PICTURE_STYLES; i++) {
        const char *name = render_picture_names[i];
        void *mem = malloc(bytes); /* a fresh context for every style, as the test makes */
        hair_ctx *ctx;
        char path[1024];
        if (!mem || hair_ctx_init(&d, mem, bytes, &ctx) != HAIR_OK) {
            fprintf(stderr, "gen-render-references: cannot make a context\n");
            return 1;
        }
        snprintf(path, sizeof path, "%s/%s.ppm", argv[1], name);
        if (render_picture_style(ctx, i) != 0 || render_picture(ctx, render_picture_sizes[i], pic) != 0) {
            fprintf(stderr, "gen-render-references: %s: %s\n", name, hair_ctx_message(ctx));
            return 1;
        }
        if (write_ppm(path, render_picture_sizes[i], pic) != 0) {
            fprintf(stderr, "gen-render-references: cannot write %s\n", path);
            return 1;
        }
        printf("wrote %s\n", path);
        free(mem);
    }
    return 0;
}
