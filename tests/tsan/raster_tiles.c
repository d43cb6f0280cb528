/*
 * hair_raster_draw_tiles on several threads at once, under
 * ThreadSanitizer (`make test` builds this with -fsanitize=thread): the
 * preview of the example model begun on one thread (hair_preview_begin),
 * its tiles drawn by 4 threads taking every 4th tile, and the picture
 * equal, byte for byte, to hair_preview_render's on one thread. Exits 0
 * when it is (TSan makes any race a failure of its own).
 */
#include <hair/hair.h>

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define THREADS 4

typedef struct tile_job {
    hair_raster *r;
    uint32_t tiles, first;
    hair_result result;
} tile_job;

static void *run_tiles(void *arg)
{
    tile_job *j = (tile_job *)arg;
    uint32_t t;
    j->result = HAIR_OK;
    for (t = j->first; t < j->tiles && j->result == HAIR_OK; t += THREADS) j->result = hair_raster_draw_tiles(j->r, t, 1);
    return NULL;
}

int main(void)
{
    enum { W = 300, H = 220 };
    hair_ctx_desc d;
    hair_example_desc e;
    hair_preview_desc pd;
    hair_camera cam;
    hair_ctx *ctx;
    hair_raster *one, *four;
    pthread_t th[THREADS];
    tile_job job[THREADS];
    void *mem, *m1, *m4, *scratch;
    size_t bytes;
    uint32_t tiles = 0, i;
    int same;
    hair_ctx_desc_init(&d);
    mem = malloc(hair_ctx_size(&d));
    if (!mem || hair_ctx_init(&d, mem, hair_ctx_size(&d), &ctx) != HAIR_OK) return 1;
    hair_example_desc_init(&e);
    e.strands = 3000;
    e.segments = 20;
    if (hair_example_build(ctx, &e) != HAIR_OK || hair_update(ctx) != HAIR_OK) return 1;
    hair_camera_init(&cam);
    hair_preview_desc_init(&pd);
    bytes = hair_preview_scratch_size(ctx, &pd);
    scratch = malloc(bytes);
    m1 = malloc(hair_raster_size(W, H));
    m4 = malloc(hair_raster_size(W, H));
    if (!scratch || !m1 || !m4 || hair_raster_init(W, H, m1, hair_raster_size(W, H), &one) != HAIR_OK ||
        hair_raster_init(W, H, m4, hair_raster_size(W, H), &four) != HAIR_OK)
        return 1;
    if (hair_preview_render(one, &cam, ctx, &pd, scratch, bytes, NULL) != HAIR_OK) return 1;
    if (hair_preview_begin(four, &cam, ctx, &pd, scratch, bytes, NULL, &tiles) != HAIR_OK) return 1;
    for (i = 0; i < THREADS; i++) {
        job[i].r = four;
        job[i].tiles = tiles;
        job[i].first = i;
        if (pthread_create(&th[i], NULL, run_tiles, &job[i])) return 1;
    }
    for (i = 0; i < THREADS; i++) pthread_join(th[i], NULL);
    for (i = 0; i < THREADS; i++)
        if (job[i].result != HAIR_OK) return 1;
    same = !memcmp(hair_raster_pixels(one), hair_raster_pixels(four), sizeof(float) * 4 * W * H);
    printf("raster-tiles: %u tiles of a %d x %d preview on %d threads %s one thread's picture\n", tiles, W, H, THREADS,
           same ? "equal to" : "DIFFER from");
    free(mem);
    free(m1);
    free(m4);
    free(scratch);
    return same ? 0 : 1;
}
