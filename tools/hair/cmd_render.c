/*
 * hair render MODEL -o OUT.png|OUT.exr: the software preview of libhair
 * (paper §6): the head, then the strands shaded (Kajiya-Kay) by a key and
 * an optional fill light, each shadowed by its own opacity shadow maps,
 * and drawn as antialiased lines in visibility order, the picture's tiles
 * on every core (hair_preview_begin, then hair_raster_draw_tiles on a
 * thread each; the picture is bit for bit the one thread's). --front-back
 * puts the view from behind (the eye and the lights turned half way round
 * the target's vertical, so the back is lit as the front is) beside the
 * view asked for, in one picture twice as wide. --head HEAD.obj puts the
 * styles on a head from a file (fitted to it, the strands avoiding it).
 */
#include "commands.h"
#include "../../common/atomic_file.h"
#include "../../common/image.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_THREADS 64

typedef struct render_opts {
    const char *model, *out;
    int width, height, shadows, deep, head, avoid, fill, threads, front_back; /* avoid: -1 as the head says */
    tool_head_desc head_desc;
    float eye[3], target[3], light[3], light_color[3], fill_dir[3], fill_color[3], fov_deg, alpha;
    uint32_t strands, step;
} render_opts;

static int parse3(const char *s, float v[3])
{
    return sscanf(s, "%f,%f,%f", &v[0], &v[1], &v[2]) == 3 && isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

static int parse_args(int argc, char **argv, render_opts *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->width = o->height = 512;
    o->shadows = 1;
    o->head = 1;
    o->eye[0] = 28; o->eye[1] = 8; o->eye[2] = 48;
    o->target[1] = -6;
    o->light[0] = 0.3f; o->light[1] = 0.8f; o->light[2] = 0.52f;
    o->light_color[0] = o->light_color[1] = o->light_color[2] = 1.0f;
    o->fill_color[0] = o->fill_color[1] = 0.3f; /* a dim, cool fill when --fill is given */
    o->fill_color[2] = 0.36f;
    o->fov_deg = 45;
    o->alpha = 0.4f;
    o->step = 1;
    o->avoid = -1;
    tool_head_desc_init(&o->head_desc);
    for (i = 0; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-o") && v) o->out = argv[++i];
        else if (!strcmp(a, "--size") && v) {
            if (sscanf(v, "%dx%d", &o->width, &o->height) != 2 || o->width < 1 || o->height < 1 || o->width > 16384 || o->height > 16384) {
                fprintf(stderr, "hair render: --size %s: expected WxH, 1..16384\n", v);
                return -1;
            }
            i++;
        } else if ((!strcmp(a, "--eye") || !strcmp(a, "--target") || !strcmp(a, "--light") || !strcmp(a, "--fill") ||
                    !strcmp(a, "--head-translate") || !strcmp(a, "--scalp-center")) && v) {
            float *dst = !strcmp(a, "--eye")              ? o->eye
                         : !strcmp(a, "--target")         ? o->target
                         : !strcmp(a, "--light")          ? o->light
                         : !strcmp(a, "--fill")           ? o->fill_dir
                         : !strcmp(a, "--head-translate") ? o->head_desc.translate
                                                          : o->head_desc.scalp_center;
            if (!parse3(v, dst)) {
                fprintf(stderr, "hair render: %s %s: expected X,Y,Z\n", a, v);
                return -1;
            }
            if (!strcmp(a, "--fill")) o->fill = 1;
            if ((!strcmp(a, "--light") || !strcmp(a, "--fill")) && dst[0] == 0 && dst[1] == 0 && dst[2] == 0) {
                fprintf(stderr, "hair render: %s %s: a direction toward the light, not zero\n", a, v);
                return -1;
            }
            i++;
        } else if ((!strcmp(a, "--light-color") || !strcmp(a, "--fill-color")) && v) {
            float *dst = a[2] == 'l' ? o->light_color : o->fill_color;
            if (!parse3(v, dst) || dst[0] < 0 || dst[1] < 0 || dst[2] < 0) {
                fprintf(stderr, "hair render: %s %s: expected R,G,B, each >= 0\n", a, v);
                return -1;
            }
            i++;
        } else if (!strcmp(a, "--threads") && v) {
            char *end;
            long n = strtol(argv[++i], &end, 10);
            if (*end || n < 1 || n > MAX_THREADS) { fprintf(stderr, "hair render: --threads %s: expected 1..%d\n", v, MAX_THREADS); return -1; }
            o->threads = (int)n;
        } else if (!strcmp(a, "--fov") && v) {
            o->fov_deg = (float)atof(argv[++i]);
            if (!(o->fov_deg > 1 && o->fov_deg < 170)) { fprintf(stderr, "hair render: --fov %s: expected 1..170 degrees\n", v); return -1; }
        } else if (!strcmp(a, "--alpha") && v) {
            o->alpha = (float)atof(argv[++i]);
            if (!(o->alpha > 0 && o->alpha <= 1)) { fprintf(stderr, "hair render: --alpha %s: expected (0, 1]\n", v); return -1; }
        } else if (!strcmp(a, "--strands") && v) o->strands = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(a, "--segment-step") && v) o->step = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(a, "--no-shadows")) o->shadows = 0;
        else if (!strcmp(a, "--front-back")) o->front_back = 1;
        else if (!strcmp(a, "--deep")) o->deep = 1;
        else if (!strcmp(a, "--no-head")) o->head = 0;
        else if (!strcmp(a, "--head") && v) o->head_desc.path = argv[++i];
        else if (!strcmp(a, "--head-scale") && v) {
            o->head_desc.scale = (float)atof(argv[++i]);
            if (!(o->head_desc.scale > 0 && o->head_desc.scale <= 1e6f)) { fprintf(stderr, "hair render: --head-scale %s: expected (0, 1e6]\n", v); return -1; }
        } else if (!strcmp(a, "--avoid")) o->avoid = 1;
        else if (!strcmp(a, "--no-avoid")) o->avoid = 0;
        else if (a[0] != '-' && !o->model) o->model = a;
        else {
            fprintf(stderr, "hair render: unknown or incomplete option '%s'\n", a);
            return -1;
        }
    }
    if (!o->model || !o->out) {
        fprintf(stderr, "hair render: MODEL and -o OUT are required\n");
        return -1;
    }
    return 0;
}

/* Shadow maps in *mem (malloc'd), NULL when out of memory. */
static hair_shadow *new_shadow(int deep, void **mem)
{
    hair_shadow_desc shd;
    hair_shadow *s;
    hair_shadow_desc_init(&shd);
    shd.deep = deep;
    *mem = malloc(hair_shadow_size(&shd));
    if (!*mem || hair_shadow_init(&shd, *mem, hair_shadow_size(&shd), &s) != HAIR_OK) return NULL;
    return s;
}

/* The picture's tiles, every threads-th from `first`, on one thread. */
typedef struct tile_range {
    hair_raster *r;
    uint32_t tiles, first, stride;
    hair_result rc;
} tile_range;

static void *draw_tiles(void *p)
{
    tile_range *t = p;
    uint32_t i;
    t->rc = HAIR_OK;
    for (i = t->first; i < t->tiles && t->rc == HAIR_OK; i += t->stride) t->rc = hair_raster_draw_tiles(t->r, i, 1);
    return NULL;
}

/* The tiles of the begun preview on `threads` threads (the calling one
 * among them). */
static hair_result draw_on_threads(hair_raster *r, uint32_t tiles, int threads)
{
    pthread_t th[MAX_THREADS];
    tile_range ranges[MAX_THREADS];
    int k, started = 0;
    hair_result rc = HAIR_OK;
    if (threads > (int)tiles) threads = tiles ? (int)tiles : 1;
    for (k = 0; k < threads; k++) {
        ranges[k].r = r;
        ranges[k].tiles = tiles;
        ranges[k].first = (uint32_t)k;
        ranges[k].stride = (uint32_t)threads;
    }
    for (k = 1; k < threads; k++, started++)
        if (pthread_create(&th[k], NULL, draw_tiles, &ranges[k])) break;
    if (started < threads - 1) /* no more threads: the rest on this one */
        for (k = started + 1; k < threads; k++) draw_tiles(&ranges[k]);
    draw_tiles(&ranges[0]);
    for (k = 1; k <= started; k++) pthread_join(th[k], NULL);
    for (k = 0; k < threads; k++)
        if (ranges[k].rc != HAIR_OK) rc = ranges[k].rc;
    return rc;
}

int cmd_render(int argc, char **argv)
{
    render_opts o;
    hair_ctx *ctx;
    hair_strands_view v;
    hair_preview_desc pd;
    hair_lod lod;
    hair_camera cam;
    hair_raster *r;
    tool_head head;
    void *raster_mem = NULL, *shadow_mem = NULL, *fill_shadow_mem = NULL, *scratch = NULL;
    unsigned char *img = NULL;
    float *picture = NULL;
    size_t img_len, raster_bytes, scratch_bytes;
    uint32_t count = 0, tiles = 0;
    char err[512];
    int status = 1, views = 1, k;
    hair_result rc;
    if (parse_args(argc, argv, &o)) return 2;
    if (!o.threads) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        o.threads = n < 1 ? 1 : n > MAX_THREADS ? MAX_THREADS : (int)n;
    }
    /* a head from a file: the styles lie on it and the strands avoid it */
    o.head_desc.avoid = o.avoid < 0 ? o.head_desc.path != NULL : o.avoid;
    if ((o.head || o.head_desc.path || o.head_desc.avoid) && tool_head_load(&o.head_desc, &head) != 0) return 1;
    if (!(o.head || o.head_desc.path || o.head_desc.avoid)) memset(&head, 0, sizeof head);
    ctx = tool_load_model(o.model, 0, 0, head.mesh ? &head : NULL);
    if (!ctx) {
        tool_head_free(&head);
        return 1;
    }
    if (hair_update(ctx) != HAIR_OK) {
        fprintf(stderr, "hair render: %s\n", hair_ctx_message(ctx));
        goto done;
    }
    hair_preview_desc_init(&pd); /* background, head colour and bins as the defaults say */
    memcpy(pd.light_dir, o.light, sizeof pd.light_dir);
    memcpy(pd.light_color, o.light_color, sizeof pd.light_color);
    if (o.fill) {
        pd.fill_count = 1;
        memcpy(pd.fill[0].dir, o.fill_dir, sizeof pd.fill[0].dir);
        memcpy(pd.fill[0].color, o.fill_color, sizeof pd.fill[0].color);
    }
    hair_lod_init(&lod);
    lod.alpha = o.alpha;
    lod.max_strands = o.strands;
    lod.segment_step = o.step ? o.step : 1;
    pd.lod = &lod;
    if (o.shadows) { /* each light its own maps */
        if (!(pd.shadow = new_shadow(o.deep, &shadow_mem)) || (o.fill && !(pd.fill[0].shadow = new_shadow(o.deep, &fill_shadow_mem)))) {
            fprintf(stderr, "hair render: out of memory for the shadow maps\n");
            goto done;
        }
    }
    if (o.head) {
        hair_mesh_info mi;
        hair_mesh_get_info(head.mesh, &mi);
        pd.mesh_positions = mi.positions;
        pd.mesh_vertex_count = mi.vertex_count;
        pd.mesh_indices = mi.indices;
        pd.mesh_triangle_count = mi.triangle_count;
    }
    hair_camera_init(&cam);
    memcpy(cam.eye, o.eye, sizeof cam.eye);
    memcpy(cam.target, o.target, sizeof cam.target);
    cam.fov_y = o.fov_deg * (float)(M_PI / 180.0);
    raster_bytes = hair_raster_size((uint32_t)o.width, (uint32_t)o.height);
    scratch_bytes = hair_preview_scratch_size(ctx, &pd);
    raster_mem = malloc(raster_bytes);
    scratch = malloc(scratch_bytes);
    views = o.front_back ? 2 : 1;
    picture = malloc(sizeof(float) * 4 * (size_t)o.width * (size_t)o.height * (size_t)views);
    if (!raster_mem || !scratch || !picture ||
        hair_raster_init((uint32_t)o.width, (uint32_t)o.height, raster_mem, raster_bytes, &r) != HAIR_OK) {
        fprintf(stderr, "hair render: out of memory for a %d x %d picture\n", o.width * views, o.height);
        goto done;
    }
    for (k = 0; k < views; k++) {
        int y;
        if (k == 1) { /* from behind: the eye and the lights half way round the target's vertical */
            cam.eye[0] = 2 * cam.target[0] - o.eye[0];
            cam.eye[2] = 2 * cam.target[2] - o.eye[2];
            pd.light_dir[0] = -pd.light_dir[0];
            pd.light_dir[2] = -pd.light_dir[2];
            pd.fill[0].dir[0] = -pd.fill[0].dir[0];
            pd.fill[0].dir[2] = -pd.fill[0].dir[2];
        }
        if (hair_preview_begin(r, &cam, ctx, &pd, scratch, scratch_bytes, &count, &tiles) != HAIR_OK) {
            fprintf(stderr, "hair render: %s\n", hair_raster_message(r));
            goto done;
        }
        if ((rc = draw_on_threads(r, tiles, o.threads)) != HAIR_OK) {
            fprintf(stderr, "hair render: drawing the tiles: %s\n", hair_result_str(rc));
            goto done;
        }
        for (y = 0; y < o.height; y++) /* the views side by side */
            memcpy(picture + 4 * ((size_t)y * (size_t)(o.width * views) + (size_t)(k * o.width)),
                   hair_raster_pixels(r) + 4 * (size_t)y * (size_t)o.width, sizeof(float) * 4 * (size_t)o.width);
    }
    if (image_encode_by_name(o.out, picture, o.width * views, o.height, &img, &img_len, err, sizeof err) ||
        atomic_write_file(o.out, img, img_len, err, sizeof err)) {
        fprintf(stderr, "hair render: %s\n", err);
        goto done;
    }
    hair_strands_get_view(ctx, &v);
    printf("%s: %d x %d%s, %u strands, %u segments drawn%s%s\n", o.out, o.width * views, o.height, views == 2 ? " (front and back)" : "",
           v.strand_count, count, o.shadows ? (o.deep ? ", deep opacity maps" : ", opacity shadow maps") : "",
           o.fill ? ", key and fill light" : "");
    status = 0;
done:
    tool_free_model(ctx);
    free(raster_mem);
    free(shadow_mem);
    free(fill_shadow_mem);
    free(scratch);
    free(picture);
    tool_head_free(&head);
    free(img);
    return status;
}
