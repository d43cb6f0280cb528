/*
 * The head the demo sculpts on (paper §4.2, §5.4): at start the scanned
 * Lee Perry-Smith head of assets/heads/ (common/head_file.h), or libhair's
 * procedural head when the assets are not there; File > Load head... any
 * OBJ with its scale and orientation. A head other than the procedural one
 * gets the scalp fitted to it (hair_scalp_fit from its cranium's centre),
 * the procedural one the default scalp, whenever a model starts afresh (a
 * gallery style, built on that scalp, or New); a new head rebuilds the
 * distance grid of head avoidance.
 */
#include "app.h"
#include "../common/head_file.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Replaces the head with mesh (in mem, the demo's from now on). */
static void take_head(app *a, hair_mesh *mesh, void *mem, const char *path, int builtin)
{
    collision_head_changed(a); /* stops a build reading the old head first */
    free(a->head_mem);
    a->head = mesh;
    a->head_mem = mem;
    a->head_builtin = builtin;
    snprintf(a->head_path, sizeof a->head_path, "%s", path ? path : "");
    a->head_version++;
    render_invalidate(a);
}

int app_scalp_to_head(app *a)
{
    hair_result r = a->head_builtin ? hair_scalp_set_default(a->ctx) /* made for it */ : head_fit_scalp(a->ctx, a->head);
    if (r != HAIR_OK) {
        app_status(a, "scalp fit: %s", hair_ctx_message(a->ctx));
        return -1;
    }
    render_invalidate(a);
    return 0;
}

int app_load_head(app *a, const char *path, float scale, int orientation, int place)
{
    hair_mesh_load_desc d;
    hair_mesh *mesh;
    hair_mesh_info mi;
    void *mem;
    char err[512];
    hair_mesh_load_desc_init(&d);
    if (!(scale > 0 && scale <= 1e6f)) {
        app_status(a, "load head %s: scale = %g must be in (0, 1e6]", path, (double)scale);
        return -1;
    }
    if (orientation < HAIR_MESH_Y_UP || orientation > HAIR_MESH_Z_UP) {
        app_status(a, "load head %s: orientation = %d must be 0 (y up, facing +z), 1 (y up, facing -z) or 2 (z up)", path, orientation);
        return -1;
    }
    d.scale = scale;
    d.orientation = orientation;
    d.flags = HAIR_MESH_DROP_DEGENERATE;
    if (head_file_load(path, &d, place, &mesh, &mem, err, sizeof err)) {
        app_status(a, "load head %s", err); /* err names the file */
        return -1;
    }
    take_head(a, mesh, mem, path, 0);
    app_scalp_to_head(a);
    app_after_change(a);
    hair_mesh_get_info(a->head, &mi);
    app_status(a, "head %s: %u vertices, %u triangles, %.0f cm tall; the scalp is fitted to it", path, mi.vertex_count, mi.triangle_count,
               (double)(mi.bounds_max[1] - mi.bounds_min[1]));
    return 0;
}

int app_use_builtin_head(app *a)
{
    void *mem;
    hair_mesh *mesh;
    size_t bytes = hair_mesh_size(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES);
    mem = malloc(bytes);
    if (!mem || hair_mesh_init(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES, mem, bytes, &mesh) != HAIR_OK ||
        hair_mesh_build_default_head(mesh, NULL) != HAIR_OK) {
        free(mem);
        app_status(a, "cannot build the procedural head");
        return -1;
    }
    take_head(a, mesh, mem, NULL, 1);
    return 0;
}

int app_use_demo_head(app *a, const char *argv0)
{
    char path[APP_PATH_MAX];
    if (head_find_asset(HEAD_ASSET, argv0, path, sizeof path) == 0 && app_load_head(a, path, 1.0f, HAIR_MESH_Y_UP, 0) == 0) return 0;
    fprintf(stderr, "hair-demo: the scanned head (assets/%s) is not here: the procedural head instead\n", HEAD_ASSET);
    return app_use_builtin_head(a);
}
