/*
 * The regression pictures of the renderer (paper §6): three styles of the
 * built-in model, each rendered in software at 4 times its size through
 * hair_preview_render (a head, the opacity shadow maps, Kajiya-Kay shading
 * and the visibility order), then averaged to 64 x 64 (curly: 128 x 128). tests/test_render.c compares them with the pictures
 * in tests/data/render, which only tests/gen_render_references.c writes
 * (make render-references).
 */
#include "render_pictures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

const char *const render_picture_names[RENDER_PICTURE_STYLES] = {"default", "curly", "spikes"};
const int render_picture_sizes[RENDER_PICTURE_STYLES] = {64, 128, 64};

int render_picture_style(hair_ctx *ctx, int which)
{
    hair_example_desc ex;
    hair_cluster c;
    int n = 0;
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
    for (c = hair_cluster_first_root(ctx); c.id; c = hair_cluster_next_sibling(ctx, c), n++) {
        if (which == 2) { /* spikes: every root scaled toward its root point */
            hair_gc g;
            uint32_t k;
            hair_cluster_get_gc(ctx, c, &g);
            for (k = 1; k < g.control_points; k++) {
                float d[3] = {g.points[0][0], g.points[0][1], g.points[0][2]};
                g.points[k][0] = d[0] * (1.0f + 0.12f * (float)k);
                g.points[k][1] = d[1] * (1.0f + 0.12f * (float)k);
                g.points[k][2] = d[2] * (1.0f + 0.12f * (float)k);
                {
                    float f = 1.0f - 0.12f * (float)k;
                    int m;
                    g.radius[k] = g.radius[0] * f;
                    for (m = 0; m < HAIR_CONTOUR_SAMPLES; m++) g.offsets[k][m] = g.offsets[0][m] * f;
                }
            }
            if (hair_cluster_set_gc(ctx, c, &g)) {
                fprintf(stderr, "style: %s\n", hair_ctx_message(ctx));
                return -1;
            }
        }
    }
    return hair_update(ctx) == HAIR_OK ? 0 : -1;
}

/* The head of the regression pictures: a 9 cm sphere, 16 x 32 quads. */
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

int render_picture(const hair_ctx *ctx, int S, unsigned char *out)
{
    const int W = 4 * S;
    hair_shadow_desc shd;
    hair_preview_desc pd;
    hair_lod lod;
    hair_camera cam;
    hair_raster *r;
    const float light[3] = {0.3f, 0.8f, 0.52f}, bg[4] = {0.9f, 0.9f, 0.9f, 1}, skin[3] = {0.8f, 0.62f, 0.5f};
    float hv[3 * 17 * 33];
    uint32_t ht[6 * 16 * 32];
    void *shm, *rm, *scratch;
    size_t scratch_bytes;
    int x, y, c, rc;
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
    scratch_bytes = hair_preview_scratch_size(ctx, &pd);
    shm = malloc(hair_shadow_size(&shd));
    rm = malloc(hair_raster_size(W, W));
    scratch = malloc(scratch_bytes);
    rc = !shm || !rm || !scratch || hair_shadow_init(&shd, shm, hair_shadow_size(&shd), &pd.shadow) ||
         hair_raster_init(W, W, rm, hair_raster_size(W, W), &r) || hair_preview_render(r, &cam, ctx, &pd, scratch, scratch_bytes, NULL);
    for (y = 0; !rc && y < S; y++)
        for (x = 0; x < S; x++)
            for (c = 0; c < 3; c++) {
                float sum = 0;
                int a, b;
                for (a = 0; a < 4; a++)
                    for (b = 0; b < 4; b++) sum += hair_raster_pixels(r)[4 * ((y * 4 + a) * W + x * 4 + b) + c];
                sum /= 16;
                out[3 * (y * S + x) + c] = (unsigned char)(sum <= 0 ? 0 : sum >= 1 ? 255 : sum * 255 + 0.5f);
            }
    free(shm); free(rm); free(scratch);
    return rc ? -1 : 0;
}
