/* The head a command draws and builds hair on: the built-in head, or a
 * head mesh from an OBJ file placed in cm; and its closest point transform
 * (paper §5.4), which the built-in styles lie on and the strands avoid. */
#include "commands.h"
#include "../../common/head_file.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tool_head_desc_init(tool_head_desc *d)
{
    memset(d, 0, sizeof *d);
    d->scale = 1.0f;
}

/* The mesh of d into h (its block malloc'd). */
static int load_mesh(const tool_head_desc *d, tool_head *h)
{
    size_t bytes;
    if (!d->path) {
        bytes = hair_mesh_size(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES);
        h->mesh_mem = malloc(bytes);
        if (!h->mesh_mem || hair_mesh_init(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES, h->mesh_mem, bytes, &h->mesh) != HAIR_OK ||
            hair_mesh_build_default_head(h->mesh, NULL) != HAIR_OK) {
            fprintf(stderr, "hair: building the built-in head failed\n");
            return -1;
        }
        return 0;
    } else {
        /* an OBJ head, read and parsed as the demo reads one */
        hair_mesh_load_desc ld;
        char err[512];
        hair_mesh_load_desc_init(&ld);
        ld.scale = d->scale;
        memcpy(ld.translate, d->translate, sizeof ld.translate);
        if (head_file_load(d->path, &ld, 0, &h->mesh, &h->mesh_mem, err, sizeof err)) {
            fprintf(stderr, "hair: %s\n", err);
            return -1;
        }
        return 0;
    }
}

/* 128^3 nodes over the head's box, as the demo builds it. */
static int build_cpt(tool_head *h)
{
    hair_cpt_desc cd;
    size_t bytes;
    hair_cpt_desc_init(&cd);
    cd.nx = cd.ny = cd.nz = 128;
    bytes = hair_cpt_size(&cd);
    h->cpt_mem = malloc(bytes);
    if (!h->cpt_mem || hair_cpt_init(&cd, h->cpt_mem, bytes, &h->cpt) != HAIR_OK) {
        fprintf(stderr, "hair: out of memory for the head's distance grid (%zu bytes)\n", bytes);
        return -1;
    }
    if (hair_cpt_build(h->cpt, h->mesh, NULL, NULL) != HAIR_OK) {
        fprintf(stderr, "hair: the head's distance grid: %s\n", hair_cpt_message(h->cpt));
        return -1;
    }
    return 0;
}

int tool_head_load(const tool_head_desc *d, tool_head *h)
{
    memset(h, 0, sizeof *h);
    h->desc = *d;
    if (load_mesh(d, h) != 0 || (d->avoid && build_cpt(h) != 0)) {
        tool_head_free(h);
        return -1;
    }
    return 0;
}

int tool_head_prepare(const tool_head *h, hair_ctx *ctx, int fit)
{
    if (fit && h->desc.path) {
        hair_scalp_fit_desc fd;
        hair_scalp_fit_desc_init(&fd);
        memcpy(fd.center, h->desc.scalp_center, sizeof fd.center);
        if (hair_scalp_fit(ctx, h->mesh, &fd) != HAIR_OK) {
            fprintf(stderr, "hair: fitting the scalp to %s: %s\n", h->desc.path, hair_ctx_message(ctx));
            return -1;
        }
    }
    if (h->cpt && hair_collision_set(ctx, h->cpt, HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS) != HAIR_OK) {
        fprintf(stderr, "hair: head avoidance: %s\n", hair_ctx_message(ctx));
        return -1;
    }
    return 0;
}

void tool_head_free(tool_head *h)
{
    free(h->mesh_mem);
    free(h->cpt_mem);
    memset(h, 0, sizeof *h);
}
