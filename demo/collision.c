/*
 * Keeping the hair out of the head (paper §5.4): the head's closest point
 * transform, built the first time the artist turns avoidance on (a third of
 * a second at 128^3, so start-up does not pay for it), then attached to the
 * model for strands, skeletons or both.
 */
#include "app.h"

#include <stdio.h>
#include <stdlib.h>

/* 128^3 nodes over the head's box (about 0.5 cm voxels on the built-in
 * head: the grid of the README's figures). */
#define COLLIDER_NODES 128u

static int build_collider(app *a)
{
    hair_cpt_desc d;
    size_t bytes;
    double t0 = app_now();
    hair_cpt_desc_init(&d);
    d.nx = d.ny = d.nz = COLLIDER_NODES;
    bytes = hair_cpt_size(&d);
    a->collider_mem = malloc(bytes);
    if (!a->collider_mem || hair_cpt_init(&d, a->collider_mem, bytes, &a->collider) != HAIR_OK) {
        app_status(a, "head avoidance: cannot allocate %zu bytes for the distance grid", bytes);
        app_collision_free(a);
        return -1;
    }
    if (hair_cpt_build(a->collider, a->head, NULL, NULL) != HAIR_OK) {
        app_status(a, "head avoidance: %s", hair_cpt_message(a->collider));
        app_collision_free(a);
        return -1;
    }
    app_status(a, "head avoidance: distance grid %u^3 built in %.0f ms", COLLIDER_NODES, 1e3 * (app_now() - t0));
    return 0;
}

int app_set_collision(app *a, uint32_t flags)
{
    if (flags & ~(uint32_t)(HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS)) {
        app_status(a, "head avoidance: flags = %u, expected 0..3 (1 strands, 2 skeletons)", flags);
        return -1;
    }
    if (flags && !a->collider && build_collider(a) != 0) return -1;
    if (hair_collision_set(a->ctx, flags ? a->collider : NULL, flags) != HAIR_OK) {
        app_status(a, "head avoidance: %s", hair_ctx_message(a->ctx));
        return -1;
    }
    a->collide_flags = flags;
    render_invalidate(a); /* the strands regenerate at the next frame */
    return 0;
}

void app_collision_free(app *a)
{
    if (a->ctx) hair_collision_set(a->ctx, NULL, 0);
    free(a->collider_mem);
    a->collider_mem = NULL;
    a->collider = NULL;
    a->collide_flags = 0;
}
