/* The software preview's lines (raster.c, paper §6): half-open box-filtered
 * segments, their tiles drawn on several threads, and the picture against
 * a 4 x 4-supersampled brute-force reference. */
#include "test.h"
#include "raster_reference.h"

#include <pthread.h>

/* One straight strand, 10 cm up from a flat scalp, in `segments`
 * segments: its cluster made a thin cylinder whose axis rises straight
 * from the strand's root, so every vertex lies on one line. */
static hair_ctx *one_line(uint32_t segments)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    float root_at[3];
    hair_root_desc rd;
    hair_strand_desc sd;
    hair_strands_view v;
    hair_cluster root;
    hair_gc gc;
    uint32_t k;
    if (!ctx || test_flat_scalp(ctx, 0.0f, 0) != HAIR_OK) return NULL;
    hair_root_desc_init(&rd);
    rd.contour.radius = 1.0f;
    rd.length = 10.0f;
    if (hair_cluster_create_root(ctx, &rd, &root) != HAIR_OK) return NULL;
    hair_strand_desc_init(&sd);
    sd.count = 1;
    sd.segments = segments;
    sd.tip_variation = 0;
    if (hair_strands_configure(ctx, &sd) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    hair_strands_get_view(ctx, &v);
    if (v.strand_count != 1) return NULL;
    memcpy(root_at, v.positions, sizeof root_at);
    hair_gc_init(&gc);
    if (hair_cluster_get_gc(ctx, root, &gc) != HAIR_OK) return NULL;
    for (k = 0; k < gc.control_points; k++) {
        gc.points[k][0] = root_at[0];
        gc.points[k][1] = 10.0f * (float)k / (float)(gc.control_points - 1);
        gc.points[k][2] = root_at[2];
        gc.radius[k] = 1e-3f;
        memset(gc.offsets[k], 0, sizeof gc.offsets[k]);
        gc.scale_n[k] = gc.scale_b[k] = 1.0f;
        gc.twist[k] = 0.0f;
    }
    if (hair_cluster_set_gc(ctx, root, &gc) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

/* The line on a black 128 x 128 picture, white, alpha 1, seen from 40 cm
 * with the camera rolled by `roll` radians, drawn with the given segment
 * step (its whole order). Returns the raster (mem: free it). */
static hair_raster *draw_line(hair_ctx *ctx, float roll, uint32_t step, void **mem)
{
    const float black[4] = {0, 0, 0, 0};
    hair_strands_view v;
    hair_camera cam;
    hair_lod lod;
    hair_raster *r = NULL;
    uint32_t order[HAIR_MAX_SEGMENTS], n = 0, j;
    float rgb[3 * (HAIR_MAX_SEGMENTS + 1)];
    hair_strands_get_view(ctx, &v);
    for (j = 0; j < 3 * v.vertices_per_strand; j++) rgb[j] = 1.0f;
    for (j = 0; j + 1 < v.vertices_per_strand; j += step) order[n++] = j;
    hair_camera_init(&cam);
    hair_strands_get_view(ctx, &v);
    cam.eye[0] = v.positions[0] + 0.3f; cam.eye[1] = 5; cam.eye[2] = v.positions[2] + 40;
    cam.target[0] = v.positions[0] + 0.3f; cam.target[1] = 5; cam.target[2] = v.positions[2];
    cam.up[0] = hair_sinf(roll);
    cam.up[1] = hair_cosf(roll);
    cam.fov_y = 0.317f; /* the 10 cm line about 100 pixels long */
    hair_lod_init(&lod);
    lod.alpha = 1.0f;
    lod.segment_step = step;
    *mem = malloc(hair_raster_size(128, 128));
    if (!*mem || hair_raster_init(128, 128, *mem, hair_raster_size(128, 128), &r) != HAIR_OK) return NULL;
    hair_raster_clear(r, black);
    if (hair_raster_strands(r, &cam, ctx, rgb, 3 * v.vertices_per_strand, order, n, &lod) != HAIR_OK) {
        fprintf(stderr, "draw_line: %s\n", hair_raster_message(r));
        return NULL;
    }
    return r;
}

/* The camera rolls of the line tests: 30 and 69 degrees from vertical
 * (steep, then shallow), the line drawn up the picture, toward smaller
 * screen coordinates along its major axis; and the same rolled by pi, the
 * line drawn down it, toward larger ones (segment_setup's other branch). */
#define LINE_ROLLS 4
static const float line_rolls[LINE_ROLLS] = {0.52f, 1.2f, 0.52f + 3.14159265f, 1.2f + 3.14159265f};

/* A straight line drawn as one segment and as 40 collinear ones gives the
 * same picture within 1/255 a pixel: the joints add nothing (half-open
 * segments), at a shallow and at a steep slope, drawn either way. */
static void raster_polyline_is_its_line(void)
{
    hair_ctx *ctx = one_line(40);
    const float *rolls = line_rolls;
    int k;
    CHECK(ctx);
    for (k = 0; k < LINE_ROLLS; k++) {
        void *m1, *m40;
        hair_raster *one = draw_line(ctx, rolls[k], 40, &m1), *many = draw_line(ctx, rolls[k], 1, &m40);
        double worst = 0, ink = 0;
        size_t i;
        CHECK(one && many);
        for (i = 0; i < 4 * 128 * 128; i++) {
            double d = fabs((double)hair_raster_pixels(one)[i] - hair_raster_pixels(many)[i]);
            if (d > worst) worst = d;
            ink += hair_raster_pixels(many)[i];
        }
        CHECK_MSG(ink > 100, "roll %.2f: the line is not in the picture (%.1f)", (double)rolls[k], ink);
        CHECK_MSG(worst <= 1.0 / 255, "roll %.2f: 40 segments differ from one by %.4f in a pixel", (double)rolls[k], worst);
        free(m1);
        free(m40);
    }
}

/* Coverage per column (across the line's major axis) of picture px. */
static void column_sums(const float *px, int steep, double sums[128])
{
    int x, y;
    for (x = 0; x < 128; x++) sums[x] = 0;
    for (y = 0; y < 128; y++)
        for (x = 0; x < 128; x++) sums[steep ? y : x] += px[4 * (y * 128 + x)];
}

/* max / mean - 1 and 1 - min / mean of the columns with ink, leaving out
 * the two at each end of the line. */
static double column_spread(const double sums[128])
{
    double lo = 1e30, hi = 0, mean = 0;
    int a = 0, b = 127, i, n = 0;
    while (a < 128 && sums[a] == 0) a++;
    while (b >= 0 && sums[b] == 0) b--;
    for (i = a + 2; i <= b - 2; i++) {
        if (sums[i] < lo) lo = sums[i];
        if (sums[i] > hi) hi = sums[i];
        mean += sums[i];
        n++;
    }
    if (n < 20) return 1e30;
    mean /= n;
    return hi / mean - 1 > 1 - lo / mean ? hi / mean - 1 : 1 - lo / mean;
}

/* The coverage measured along a 40-segment line is uniform within 5%, at
 * both slopes, drawn either way: each
 * column of it sums to the line's 1 / cos(slope), joints included. Wu's
 * lines with both ends drawn (the renderer before) put a bead at every
 * joint and fail the same measure. */
static void raster_coverage_is_uniform(void)
{
    hair_ctx *ctx = one_line(40);
    const float *rolls = line_rolls;
    int k;
    CHECK(ctx);
    for (k = 0; k < LINE_ROLLS; k++) {
        hair_camera cam;
        hair_strands_view v;
        hair_lod lod;
        void *mem;
        hair_raster *r = draw_line(ctx, rolls[k], 1, &mem);
        double sums[128], spread, old_spread;
        float *old = calloc(4 * 128 * 128, sizeof(float)), depth[128 * 128], rgb[3 * 41];
        uint32_t order[40], j;
        const int steep = k % 2 == 0;
        CHECK(r && old);
        column_sums(hair_raster_pixels(r), steep, sums);
        spread = column_spread(sums);
        /* the same line, camera and colours through the old renderer */
        hair_strands_get_view(ctx, &v);
        for (j = 0; j < 128 * 128; j++) depth[j] = 3.4e38f;
        for (j = 0; j < 3 * 41; j++) rgb[j] = 1.0f;
        for (j = 0; j < 40; j++) order[j] = j;
        hair_camera_init(&cam);
        cam.eye[0] = v.positions[0] + 0.3f; cam.eye[1] = 5; cam.eye[2] = v.positions[2] + 40;
        cam.target[0] = v.positions[0] + 0.3f; cam.target[1] = 5; cam.target[2] = v.positions[2];
        cam.up[0] = hair_sinf(rolls[k]);
        cam.up[1] = hair_cosf(rolls[k]);
        cam.fov_y = 0.317f;
        hair_lod_init(&lod);
        lod.alpha = 1.0f;
        reference_wu(old, depth, 128, 128, &cam, &v, rgb, order, 40, &lod);
        column_sums(old, steep, sums);
        old_spread = column_spread(sums);
        printf("  raster: coverage along a 40-segment line (roll %.2f): within %.2g%%; Wu's lines with both ends: %.0f%%\n",
               (double)rolls[k], 100 * spread, 100 * old_spread);
        CHECK_MSG(spread < 0.05, "roll %.2f: coverage along the line varies by %.1f%%", (double)rolls[k], 100 * spread);
        CHECK_MSG(old_spread > 0.05, "roll %.2f: the old lines measured uniform (%.1f%%): the measure cannot fail", (double)rolls[k],
                  100 * old_spread);
        free(mem);
        free(old);
    }
}

/* ---- tiles on threads ------------------------------------------------------ */

typedef struct tile_job {
    hair_raster *r;
    uint32_t tiles, first, stride;
    hair_result rc;
} tile_job;

/* Every stride-th tile from first, one call each, last to first: an order
 * no single thread would use. */
static void *draw_tiles_job(void *p)
{
    tile_job *j = p;
    uint32_t t, n = (j->tiles + j->stride - 1 - j->first) / j->stride;
    j->rc = HAIR_OK;
    for (t = n; t-- > 0;) {
        hair_result rc = hair_raster_draw_tiles(j->r, j->first + t * j->stride, 1);
        if (rc != HAIR_OK) j->rc = rc;
    }
    return NULL;
}

/* The tiles of r drawn by 4 threads at once. */
static hair_result draw_tiles_on_threads(hair_raster *r, uint32_t tiles)
{
    pthread_t th[4];
    tile_job jobs[4];
    int k;
    for (k = 0; k < 4; k++) {
        jobs[k].r = r;
        jobs[k].tiles = tiles;
        jobs[k].first = (uint32_t)k;
        jobs[k].stride = 4;
        if (pthread_create(&th[k], NULL, draw_tiles_job, &jobs[k])) return HAIR_E_STATE;
    }
    for (k = 0; k < 4; k++) pthread_join(th[k], NULL);
    for (k = 0; k < 4; k++)
        if (jobs[k].rc != HAIR_OK) return jobs[k].rc;
    return HAIR_OK;
}

/* The scene of the tile tests: the example seen from the side above a grey
 * quad that hides part of the hair, 200 x 150 pixels (tiles cut at both
 * edges), a level of detail with a segment step. */
typedef struct scene {
    hair_ctx *ctx;
    hair_camera cam;
    hair_lod lod;
    hair_preview_desc pd;
    float *rgb;
    uint32_t *order, count, vertices;
    void *bins;
} scene;

static const float scene_quad[12] = {-40, -40, 2, 40, -40, 2, 40, -6, 2, -40, -6, 2};
static const uint32_t scene_tris[6] = {0, 1, 2, 0, 2, 3};

static int scene_make(scene *s, uint32_t strands, uint32_t step)
{
    hair_shade_desc sd;
    hair_strands_view v;
    float dir[3];
    void *sort;
    int c;
    memset(s, 0, sizeof *s);
    s->ctx = test_ctx_example_sized(11, strands, 24);
    if (!s->ctx) return -1;
    hair_strands_get_view(s->ctx, &v);
    s->vertices = v.strand_count * v.vertices_per_strand;
    hair_camera_init(&s->cam);
    s->cam.eye[0] = 30; s->cam.eye[1] = 6; s->cam.eye[2] = 42;
    s->cam.target[1] = -5;
    hair_lod_init(&s->lod);
    s->lod.alpha = 0.45f;
    s->lod.segment_step = step;
    hair_preview_desc_init(&s->pd);
    s->pd.lod = &s->lod;
    s->pd.order_bins = 700;
    s->pd.mesh_positions = scene_quad;
    s->pd.mesh_vertex_count = 4;
    s->pd.mesh_indices = scene_tris;
    s->pd.mesh_triangle_count = 2;
    s->rgb = malloc(sizeof(float) * 3 * s->vertices);
    s->order = malloc(sizeof(uint32_t) * s->vertices);
    s->bins = malloc(hair_raster_bins_size(s->ctx));
    sort = malloc(hair_order_scratch_size(700));
    if (!s->rgb || !s->order || !s->bins || !sort) return -1;
    hair_shade_desc_init(&sd);
    memcpy(sd.eye, s->cam.eye, sizeof sd.eye);
    if (hair_shade(s->ctx, &sd, s->rgb, 3 * s->vertices) != HAIR_OK) return -1;
    for (c = 0; c < 3; c++) dir[c] = s->cam.target[c] - s->cam.eye[c];
    if (hair_order_segments(s->ctx, s->cam.eye, dir, 700, &s->lod, s->order, s->vertices, &s->count, sort, hair_order_scratch_size(700)) != HAIR_OK)
        return -1;
    free(sort);
    return 0;
}

static void scene_free(scene *s)
{
    free(s->rgb);
    free(s->order);
    free(s->bins);
}

/* A raster of the scene's size, cleared, with the quad drawn. */
static hair_raster *scene_raster(const scene *s, uint32_t w, uint32_t h, void **mem)
{
    hair_raster *r = NULL;
    *mem = malloc(hair_raster_size(w, h));
    if (!*mem || hair_raster_init(w, h, *mem, hair_raster_size(w, h), &r) != HAIR_OK) return NULL;
    hair_raster_clear(r, s->pd.background);
    if (hair_raster_triangles(r, &s->cam, scene_quad, 4, scene_tris, 2, s->pd.mesh_color, s->pd.light_dir) != HAIR_OK) return NULL;
    return r;
}

/* The strands drawn in one pass, tile by tile on one thread, and tile by
 * tile on 4 threads in a scrambled order make the same bits; so do
 * hair_preview_render and hair_preview_begin with the tiles on threads. */
static void raster_tiles_are_bit_identical(void)
{
    const size_t px = 4 * 200 * 150 * sizeof(float);
    scene s;
    hair_raster *one, *tiled, *threads;
    void *m1, *m2, *m3, *scratch;
    uint32_t tiles = 0, tiles2 = 0, segments = 0;
    size_t bytes;
    CHECK(scene_make(&s, 3000, 2) == 0);
    one = scene_raster(&s, 200, 150, &m1);
    tiled = scene_raster(&s, 200, 150, &m2);
    threads = scene_raster(&s, 200, 150, &m3);
    CHECK(one && tiled && threads);
    CHECK(hair_raster_draw_tiles(tiled, 0, 1) == HAIR_E_STATE); /* nothing binned yet */
    CHECK_OK(hair_raster_strands(one, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod));
    CHECK_OK(hair_raster_bin_strands(tiled, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod, s.bins,
                                     hair_raster_bins_size(s.ctx), &tiles));
    CHECK(tiles == 4 * 3); /* 200 x 150 in tiles of 64 */
    CHECK(hair_raster_draw_tiles(tiled, tiles - 1, 2) == HAIR_E_CAPACITY);
    CHECK_OK(hair_raster_draw_tiles(tiled, 0, tiles));
    CHECK_MSG(memcmp(hair_raster_pixels(one), hair_raster_pixels(tiled), px) == 0, "the tiles differ from the one pass");
    {
        void *bins2 = malloc(hair_raster_bins_size(s.ctx));
        CHECK(bins2);
        CHECK_OK(hair_raster_bin_strands(threads, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod, bins2,
                                         hair_raster_bins_size(s.ctx), &tiles2));
        CHECK_OK(draw_tiles_on_threads(threads, tiles2));
        CHECK_MSG(memcmp(hair_raster_pixels(one), hair_raster_pixels(threads), px) == 0, "the tiles on 4 threads differ from one thread");
        free(bins2);
    }
    CHECK(hair_raster_bin_strands(tiled, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod, s.bins,
                                  hair_raster_bins_size(s.ctx) - 1, &tiles) == HAIR_E_MEMORY);
    CHECK(strstr(hair_raster_message(tiled), "hair_raster_bins_size") != NULL);
    {
        /* an order naming a segment twice: refused, and nothing left binned */
        uint32_t first = s.order[100];
        s.order[200] = first;
        CHECK(hair_raster_bin_strands(tiled, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod, s.bins,
                                      hair_raster_bins_size(s.ctx), &tiles) == HAIR_E_ARGUMENT);
        CHECK(strstr(hair_raster_message(tiled), "order[200]") != NULL);
        CHECK(hair_raster_draw_tiles(tiled, 0, 1) == HAIR_E_STATE);
    }
    /* the preview: in one call, and begun here with its tiles on threads */
    bytes = hair_preview_scratch_size(s.ctx, &s.pd);
    scratch = malloc(bytes);
    CHECK(scratch);
    CHECK_OK(hair_preview_render(one, &s.cam, s.ctx, &s.pd, scratch, bytes, &segments));
    CHECK(segments == s.count);
    CHECK_OK(hair_preview_begin(threads, &s.cam, s.ctx, &s.pd, scratch, bytes, &segments, &tiles2));
    CHECK(tiles2 == 12 && segments == s.count);
    CHECK_OK(draw_tiles_on_threads(threads, tiles2));
    CHECK_MSG(memcmp(hair_raster_pixels(one), hair_raster_pixels(threads), px) == 0, "hair_preview_begin + tiles on threads differ");
    free(scratch);
    free(m1);
    free(m2);
    free(m3);
    scene_free(&s);
}

/* Segments over more than 4 tiles are not listed in their tiles but on the
 * wide list every tile reads (raster.c): a level of detail that draws each
 * strand as one segment, root to tip, at 400 x 300 (7 x 5 tiles) makes
 * many of them, and the tiles, on one thread and on 4, still draw the one
 * pass's bits. (The scene above, with short segments, has none.) */
static void raster_wide_segments_in_tiles(void)
{
    const size_t px = 4 * 400 * 300 * sizeof(float);
    scene s;
    hair_raster *one, *tiled, *threads;
    void *m1, *m2, *m3, *bins2;
    uint32_t tiles = 0, i;
    double ink = 0;
    CHECK(scene_make(&s, 3000, 24) == 0);
    one = scene_raster(&s, 400, 300, &m1);
    tiled = scene_raster(&s, 400, 300, &m2);
    threads = scene_raster(&s, 400, 300, &m3);
    bins2 = malloc(hair_raster_bins_size(s.ctx));
    CHECK(one && tiled && threads && bins2);
    CHECK_OK(hair_raster_strands(one, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod));
    CHECK_OK(hair_raster_bin_strands(tiled, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod, s.bins,
                                     hair_raster_bins_size(s.ctx), &tiles));
    CHECK(tiles == 7 * 5);
    CHECK_OK(hair_raster_draw_tiles(tiled, 0, tiles));
    CHECK_OK(hair_raster_bin_strands(threads, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod, bins2,
                                     hair_raster_bins_size(s.ctx), &tiles));
    CHECK_OK(draw_tiles_on_threads(threads, tiles));
    for (i = 0; i < 400 * 300; i++) ink += fabs((double)hair_raster_pixels(one)[4 * i] - s.pd.background[0]);
    CHECK_MSG(ink > 1000, "the strands are not in the picture (%.1f)", ink);
    CHECK_MSG(memcmp(hair_raster_pixels(one), hair_raster_pixels(tiled), px) == 0, "wide segments: the tiles differ from the one pass");
    CHECK_MSG(memcmp(hair_raster_pixels(one), hair_raster_pixels(threads), px) == 0, "wide segments: the tiles on 4 threads differ");
    free(bins2);
    free(m1);
    free(m2);
    free(m3);
    scene_free(&s);
}

/* The preview's lines against the 4 x 4-supersampled brute-force picture
 * of the same scene (no quad: the references test depth against an empty
 * z-buffer), 6,000 strands of 24 segments at 256 x 192 over the
 * background. RASTER_SUPERSAMPLED_RMS is the bound; the test prints the
 * measured differences, and the Wu lines of the renderer before must be
 * further from the reference than the new ones. */
#define RASTER_SUPERSAMPLED_RMS 0.01

static void raster_matches_supersampled(void)
{
    enum { W = 256, H = 192 };
    scene s;
    hair_raster *r = NULL;
    hair_strands_view v;
    void *mem;
    float *ref, *wu, *depth;
    double rms, wu_rms;
    uint32_t tiles, i;
    CHECK(scene_make(&s, 6000, 1) == 0);
    mem = malloc(hair_raster_size(W, H));
    ref = malloc(sizeof(float) * 4 * W * H);
    wu = malloc(sizeof(float) * 4 * W * H);
    depth = malloc(sizeof(float) * W * H);
    CHECK(mem && ref && wu && depth);
    CHECK_OK(hair_raster_init(W, H, mem, hair_raster_size(W, H), &r));
    hair_raster_clear(r, s.pd.background);
    for (i = 0; i < W * H; i++) {
        memcpy(ref + 4 * i, s.pd.background, 4 * sizeof(float));
        depth[i] = 3.4e38f;
    }
    memcpy(wu, ref, sizeof(float) * 4 * W * H);
    CHECK_OK(hair_raster_bin_strands(r, &s.cam, s.ctx, s.rgb, 3 * s.vertices, s.order, s.count, &s.lod, s.bins, hair_raster_bins_size(s.ctx),
                                     &tiles));
    CHECK_OK(hair_raster_draw_tiles(r, 0, tiles));
    hair_strands_get_view(s.ctx, &v);
    reference_supersampled(ref, depth, W, H, &s.cam, &v, s.rgb, s.order, s.count, &s.lod);
    reference_wu(wu, depth, W, H, &s.cam, &v, s.rgb, s.order, s.count, &s.lod);
    rms = reference_rms(hair_raster_pixels(r), ref, W, H);
    wu_rms = reference_rms(wu, ref, W, H);
    printf("  raster: %u segments at %d x %d: RMS %.4f from the 4 x 4-supersampled reference (bound %.3f); Wu's lines %.4f\n", s.count, W, H,
           rms, RASTER_SUPERSAMPLED_RMS, wu_rms);
    CHECK_MSG(rms < RASTER_SUPERSAMPLED_RMS, "RMS %.4f from the supersampled reference", rms);
    CHECK_MSG(wu_rms > rms, "the old lines (%.4f) are nearer the reference than the new (%.4f)", wu_rms, rms);
    free(mem);
    free(ref);
    free(wu);
    free(depth);
    scene_free(&s);
}

const test_case raster_tests[] = {
    {"raster_polyline_is_its_line", raster_polyline_is_its_line},
    {"raster_coverage_is_uniform", raster_coverage_is_uniform},
    {"raster_tiles_are_bit_identical", raster_tiles_are_bit_identical},
    {"raster_wide_segments_in_tiles", raster_wide_segments_in_tiles},
    {"raster_matches_supersampled", raster_matches_supersampled},
    {NULL, NULL},
};
