/*
 * hair render MODEL -o OUT.png|OUT.exr: the software preview of libhair
 * (paper §6): the head, then the strands shaded (Kajiya-Kay), shadowed
 * (opacity shadow maps) and drawn as antialiased lines in visibility order.
 */
#include "commands.h"
#include "../../common/atomic_file.h"
#include "../../common/image.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct render_opts {
    const char *model, *out;
    int width, height, shadows, deep, head, avoid; /* avoid: -1 as the head says */
    tool_head_desc head_desc;
    float eye[3], target[3], light[3], fov_deg, alpha;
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
        } else if ((!strcmp(a, "--eye") || !strcmp(a, "--target") || !strcmp(a, "--light") || !strcmp(a, "--head-translate") ||
                    !strcmp(a, "--scalp-center")) && v) {
            float *dst = a[2] == 'e' ? o->eye : (a[2] == 't' ? o->target : a[2] == 'l' ? o->light : a[2] == 'h' ? o->head_desc.translate : o->head_desc.scalp_center);
            if (!parse3(v, dst)) {
                fprintf(stderr, "hair render: %s %s: expected X,Y,Z\n", a, v);
                return -1;
            }
            i++;
        } else if (!strcmp(a, "--fov") && v) {
            o->fov_deg = (float)atof(argv[++i]);
            if (!(o->fov_deg > 1 && o->fov_deg < 170)) { fprintf(stderr, "hair render: --fov %s: expected 1..170 degrees\n", v); return -1; }
        } else if (!strcmp(a, "--alpha") && v) {
            o->alpha = (float)atof(argv[++i]);
            if (!(o->alpha > 0 && o->alpha <= 1)) { fprintf(stderr, "hair render: --alpha %s: expected (0, 1]\n", v); return -1; }
        } else if (!strcmp(a, "--strands") && v) o->strands = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(a, "--segment-step") && v) o->step = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(a, "--no-shadows")) o->shadows = 0;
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

int cmd_render(int argc, char **argv)
{
    render_opts o;
    hair_ctx *ctx;
    hair_strands_view v;
    hair_preview_desc pd;
    hair_lod lod;
    hair_camera cam;
    hair_raster *r;
    hair_shadow_desc shd;
    tool_head head;
    void *raster_mem = NULL, *shadow_mem = NULL, *scratch = NULL;
    unsigned char *img = NULL;
    size_t img_len, raster_bytes, scratch_bytes;
    uint32_t count = 0;
    char err[512];
    int status = 1;
    if (parse_args(argc, argv, &o)) return 2;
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
    hair_lod_init(&lod);
    lod.alpha = o.alpha;
    lod.max_strands = o.strands;
    lod.segment_step = o.step ? o.step : 1;
    pd.lod = &lod;
    if (o.shadows) {
        hair_shadow_desc_init(&shd);
        shd.deep = o.deep;
        shadow_mem = malloc(hair_shadow_size(&shd));
        if (!shadow_mem || hair_shadow_init(&shd, shadow_mem, hair_shadow_size(&shd), &pd.shadow) != HAIR_OK) {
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
    if (!raster_mem || !scratch || hair_raster_init((uint32_t)o.width, (uint32_t)o.height, raster_mem, raster_bytes, &r) != HAIR_OK) {
        fprintf(stderr, "hair render: out of memory for a %d x %d picture\n", o.width, o.height);
        goto done;
    }
    if (hair_preview_render(r, &cam, ctx, &pd, scratch, scratch_bytes, &count) != HAIR_OK) {
        fprintf(stderr, "hair render: %s\n", hair_raster_message(r));
        goto done;
    }
    if (image_encode_by_name(o.out, hair_raster_pixels(r), o.width, o.height, &img, &img_len, err, sizeof err) ||
        atomic_write_file(o.out, img, img_len, err, sizeof err)) {
        fprintf(stderr, "hair render: %s\n", err);
        goto done;
    }
    hair_strands_get_view(ctx, &v);
    printf("%s: %d x %d, %u strands, %u segments drawn%s\n", o.out, o.width, o.height, v.strand_count, count,
           o.shadows ? (o.deep ? ", deep opacity maps" : ", opacity shadow maps") : "");
    status = 0;
done:
    tool_free_model(ctx);
    free(raster_mem);
    free(shadow_mem);
    free(scratch);
    tool_head_free(&head);
    free(img);
    return status;
}
