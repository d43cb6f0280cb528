/*
 * The demo's life cycle: app_init makes the libhair context, libhair's
 * procedural head (main.c then loads the scanned one), the update pool and
 * the default settings; app_shutdown releases them with the head's
 * distance grid and the reference strands; a model the context cannot
 * hold (a fitted one) gets a context made for it. It calls collision.c,
 * reference.c and update_pool.c, none of which calls back.
 */
#include "app.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The demo's context: room for 50,000 strands of 64 segments (or more when
 * asked) and a deep undo journal. */
static void demo_desc(hair_ctx_desc *d, uint32_t max_strands)
{
    hair_ctx_desc_init(d);
    d->max_clusters = 4096;
    d->max_strands = max_strands > 50000 ? max_strands : 50000;
    d->max_segments = 64;
    d->control_points = 8;
    d->undo_bytes = 64u << 20;
}

static uint32_t at_least(uint32_t x, uint32_t y) { return x > y ? x : y; }

int app_ctx_create(app *a, const hair_ctx_desc *needs, hair_ctx **out, void **mem)
{
    hair_ctx_desc d, cur;
    size_t bytes;
    demo_desc(&d, needs->max_strands);
    hair_ctx_get_desc(a->ctx, &cur);
    /* the current capacities kept, so what fitted before still fits */
    d.max_clusters = at_least(at_least(cur.max_clusters, needs->max_clusters), d.max_clusters);
    d.max_strands = at_least(cur.max_strands, d.max_strands);
    d.max_segments = at_least(at_least(cur.max_segments, needs->max_segments), d.max_segments);
    d.control_points = needs->control_points ? needs->control_points : cur.control_points;
    if (d.max_clusters > 65535) d.max_clusters = 65535;
    *out = NULL;
    bytes = hair_ctx_size(&d);
    *mem = bytes ? malloc(bytes) : NULL;
    if (!*mem || hair_ctx_init(&d, *mem, bytes, out) != HAIR_OK) {
        app_status(a, "cannot make a context of %zu bytes for %u clusters of %u control points", bytes, d.max_clusters, d.control_points);
        free(*mem);
        *mem = NULL;
        return -1;
    }
    return 0;
}

void app_ctx_replace(app *a, hair_ctx *ctx, void *mem)
{
    if (hair_edit_is_open(a->ctx)) hair_edit_cancel(a->ctx);
    a->dragging = 0;
    hair_collision_set(a->ctx, NULL, 0);
    free(a->ctx_mem);
    a->ctx = ctx;
    a->ctx_mem = mem;
    /* head avoidance goes on as it was */
    if (a->collide_flags && hair_collision_set(a->ctx, a->collider, a->collide_flags) != HAIR_OK) a->collide_flags = 0;
    a->sel.id = a->copy_source.id = a->binder.id = 0;
    a->version++;
}

int app_init(app *a, uint32_t max_strands)
{
    hair_ctx_desc d;
    size_t bytes;
    memset(a, 0, sizeof *a);
    demo_desc(&d, max_strands);
    bytes = hair_ctx_size(&d);
    a->ctx_mem = malloc(bytes);
    if (!a->ctx_mem || hair_ctx_init(&d, a->ctx_mem, bytes, &a->ctx) != HAIR_OK) {
        fprintf(stderr, "hair-demo: cannot make a context of %zu bytes\n", bytes);
        return -1;
    }
    if (app_use_builtin_head(a)) { /* main.c then looks for the scanned head */
        fprintf(stderr, "hair-demo: cannot build the head mesh\n");
        return -1;
    }
    a->pool = update_pool_start(0);
    camera_init(&a->cam);
    a->rs.alpha = 0.5f;
    a->rs.segment_step = 1;
    a->rs.shadows = 1;
    a->rs.light[0] = 0.3f; a->rs.light[1] = 0.8f; a->rs.light[2] = 0.52f;
    a->rs.light_color[0] = a->rs.light_color[1] = a->rs.light_color[2] = 1.0f;
    a->rs.fill_dir[0] = -0.8f; a->rs.fill_dir[1] = 0.2f; a->rs.fill_dir[2] = 0.4f; /* from the other side, low */
    a->rs.fill_color[0] = a->rs.fill_color[1] = 0.3f; a->rs.fill_color[2] = 0.36f;
    a->rs.color[0] = 0.36f; a->rs.color[1] = 0.22f; a->rs.color[2] = 0.12f;
    a->rs.show_hair = a->rs.show_head = a->rs.show_skeletons = a->rs.smooth = 1;
    a->rs.show_contours = 0; /* a cloud of green rings hides the hair: on when asked for */
    a->rs.draw_path = DRAW_BUFFERS;
    view_lod_init(&a->lod);
    a->rs.order_bins = 1024;
    a->sel_cp = 4;
    a->depth_limit = 1;
    a->falloff = 2;
    a->brush.tool = HAIR_BRUSH_COMB;
    a->brush.radius_px = 40;
    a->brush.strength = 0.6f;
    a->brush.frizz = 0.5f;
    a->sub_count = 4;
    a->sub_rho = 1.4f;
    a->curl_turns = 2;
    a->contour_drag_last[2] = 1;
    a->width = 512;
    a->height = 512;
    return 0;
}

void app_shutdown(app *a)
{
    app_collision_free(a);
    update_pool_stop(a->pool);
    a->pool = NULL;
    free(a->ctx_mem);
    free(a->head_mem);
    app_clear_reference(a);
    a->ctx = NULL;
}
