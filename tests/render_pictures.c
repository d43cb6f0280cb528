/*
 * The regression pictures of the renderer (paper §6; see render_pictures.h):
 * the default style, the gallery's curly style, short spikes, and the
 * default under a key and a fill light, each rendered at 128 x 128 with a
 * sphere for a head, opacity shadow maps for every light, Kajiya-Kay
 * shading and the visibility order, in one hair_preview_render.
 */
#include "render_pictures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

const char *const render_picture_names[RENDER_PICTURE_STYLES] = {"default", "curly", "spikes", "fill"};

int render_picture_style(hair_ctx *ctx, int which)
{
    hair_example_desc ex;
    hair_cluster c;
    hair_example_desc_init(&ex);
    ex.strands = 4000;
    ex.segments = 24;
    if (which == 1) { /* the gallery's curly: two levels of curls, 3 to 5 turns below 1.5 to 2.5, at the segments they are made for */
        ex.style = HAIR_STYLE_CURLY;
        ex.segments = 40;
    }
    if (which == 2) { /* spikes: roots are the leaves, straight out from the head */
        ex.seed = 3;
        ex.children = 0;
    }
    if (hair_example_build(ctx, &ex)) return -1;
    for (c = hair_cluster_first_root(ctx); c.id; c = hair_cluster_next_sibling(ctx, c)) {
        if (which == 2) { /* spikes: every root scaled toward its root point */
            hair_gc g;
            uint32_t k;
            hair_cluster_get_gc(ctx, c, &g);
            for (k = 1; k < g.control_points; k++) {
                float d[3] = {g.points[0][0], g.points[0][1], g.points[0][2]}, f = 1.0f - 0.12f * (float)k;
                int m;
                g.points[k][0] = d[0] * (1.0f + 0.12f * (float)k);
                g.points[k][1] = d[1] * (1.0f + 0.12f * (float)k);
                g.points[k][2] = d[2] * (1.0f + 0.12f * (float)k);
                g.radius[k] = g.radius[0] * f;
                for (m = 0; m < HAIR_CONTOUR_SAMPLES; m++) g.offsets[k][m] = g.offsets[0][m] * f;
            }
            if (hair_cluster_set_gc(ctx, c, &g)) return -1;
        }
    }
    return hair_update(ctx) == HAIR_OK ? 0 : -1;
}

/* The head: a 9 cm sphere, 16 x 32 quads. */
static void sphere_head(float v[3 * 17 * 33], uint32_t t[6 * 16 * 32])
{
    uint32_t i, j, k = 0;
    for (i = 0; i <= 16; i++)
        for (j = 0; j <= 32; j++) {
            float th = (float)M_PI * (float)i / 16, ph = 2 * (float)M_PI * (float)j / 32;
            v[k++] = 8.9f * hair_sinf(th) * hair_cosf(ph);
            v[k++] = 8.9f * hair_cosf(th);
            v[k++] = 8.9f * hair_sinf(th) * hair_sinf(ph);
        }
    k = 0;
    for (i = 0; i < 16; i++)
        for (j = 0; j < 32; j++) {
            uint32_t a = i * 33 + j, b = a + 1, c = a + 33, d = c + 1;
            t[k++] = a; t[k++] = c; t[k++] = b;
            t[k++] = b; t[k++] = c; t[k++] = d;
        }
}

int render_picture(const hair_ctx *ctx, int which, unsigned char *out)
{
    enum { W = RENDER_PICTURE_SIZE };
    static float hv[3 * 17 * 33];
    static uint32_t ht[6 * 16 * 32];
    const float light[3] = {0.3f, 0.8f, 0.52f}, fill[3] = {-0.8f, 0.2f, 0.4f}, bg[4] = {0.9f, 0.9f, 0.9f, 1}, skin[3] = {0.8f, 0.62f, 0.5f};
    hair_shadow_desc shd;
    hair_preview_desc pd;
    hair_lod lod;
    hair_camera cam;
    hair_raster *r = NULL;
    void *shm, *fill_shm, *rm, *scratch;
    size_t bytes, i;
    int rc;
    hair_shadow_desc_init(&shd);
    shd.width = shd.height = 96;
    hair_lod_init(&lod);
    lod.alpha = 0.4f;
    hair_camera_init(&cam);
    cam.eye[0] = 30; cam.eye[1] = 8; cam.eye[2] = 45;
    cam.target[1] = -6;
    cam.fov_y = 0.8f;
    sphere_head(hv, ht);
    hair_preview_desc_init(&pd);
    memcpy(pd.light_dir, light, sizeof light);
    memcpy(pd.background, bg, sizeof bg);
    memcpy(pd.mesh_color, skin, sizeof skin);
    pd.order_bins = 512;
    pd.lod = &lod;
    pd.mesh_positions = hv;
    pd.mesh_vertex_count = 17 * 33;
    pd.mesh_indices = ht;
    pd.mesh_triangle_count = 2 * 16 * 32;
    if (which == 3) {
        pd.fill_count = 1;
        memcpy(pd.fill[0].dir, fill, sizeof fill);
        pd.fill[0].color[0] = pd.fill[0].color[1] = 0.3f;
        pd.fill[0].color[2] = 0.36f;
    }
    bytes = hair_preview_scratch_size(ctx, &pd);
    shm = malloc(hair_shadow_size(&shd));
    fill_shm = malloc(hair_shadow_size(&shd));
    rm = malloc(hair_raster_size(W, W));
    scratch = malloc(bytes);
    rc = !shm || !fill_shm || !rm || !scratch || hair_shadow_init(&shd, shm, hair_shadow_size(&shd), &pd.shadow) ||
         hair_shadow_init(&shd, fill_shm, hair_shadow_size(&shd), &pd.fill[0].shadow) || hair_raster_init(W, W, rm, hair_raster_size(W, W), &r);
    if (!rc && hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL)) {
        fprintf(stderr, "render_picture: %s\n", hair_raster_message(r));
        rc = 1;
    }
    for (i = 0; !rc && i < (size_t)W * W * 3; i++) {
        float v = hair_raster_pixels(r)[4 * (i / 3) + i % 3];
        out[i] = (unsigned char)(v <= 0 ? 0 : v >= 1 ? 255 : v * 255 + 0.5f);
    }
    free(shm);
    free(fill_shm);
    free(rm);
    free(scratch);
    return rc ? -1 : 0;
}

int render_picture_compare(const unsigned char *a, const unsigned char *b, double *rms, int *max_levels)
{
    double se = 0;
    size_t i;
    *max_levels = 0;
    for (i = 0; i < RENDER_PICTURE_BYTES; i++) {
        int d = a[i] > b[i] ? a[i] - b[i] : b[i] - a[i];
        se += (double)d * d;
        if (d > *max_levels) *max_levels = d;
    }
    *rms = sqrt(se / RENDER_PICTURE_BYTES) / 255.0;
    return *rms < RENDER_PICTURE_RMS && *max_levels <= RENDER_PICTURE_MAX_LEVELS;
}

int render_picture_read(const char *path, unsigned char *out)
{
    FILE *f = fopen(path, "rb");
    char magic[3] = {0};
    int w = 0, h = 0, maxv = 0, ok;
    if (!f) return -1;
    ok = fscanf(f, "%2s %d %d %d", magic, &w, &h, &maxv) == 4 && !strcmp(magic, "P6") && w == RENDER_PICTURE_SIZE && h == RENDER_PICTURE_SIZE &&
         maxv == 255 && fgetc(f) != EOF && fread(out, 1, RENDER_PICTURE_BYTES, f) == RENDER_PICTURE_BYTES;
    fclose(f);
    return ok ? 0 : -1;
}
