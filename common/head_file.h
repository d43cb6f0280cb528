/*
 * Heads from OBJ files for the programs around libhair (the demo, the
 * hair tool, the tests): read, loaded into a hair_mesh with an
 * orientation, scale and placement, their cranium found, and the scalp
 * fitted to them. The demo's head is assets/heads/lee_perry_smith.obj,
 * already in libhair's head frame (cm, y up, facing +z, the cranium's
 * centre at the origin), so it loads with the default desc.
 */
#ifndef HAIR_COMMON_HEAD_FILE_H
#define HAIR_COMMON_HEAD_FILE_H

#include <hair/hair.h>
#include <stddef.h>

#define HEAD_ASSET "heads/lee_perry_smith.obj"

/* A head read from path into a new mesh (*mem, malloc'd, the caller
 * frees it), loaded with desc (NULL: as it is). place: moved so the
 * centre of its cranium is at the origin, where the default scalp and the
 * gallery's styles expect a head. Returns 0, or -1 with err naming the
 * file and what is wrong with it. */
int head_file_load(const char *path, const hair_mesh_load_desc *desc, int place, hair_mesh **out, void **mem, char *err, size_t cap);
/* The cranium: a sphere fitted by least squares to the top 6 cm of the
 * mesh (the crown: above the ears, whatever hangs below). Returns 0, or -1
 * for an empty or flat mesh. */
int head_cranium(const hair_mesh *mesh, float center[3], float *radius);
/* The scalp wrapped over the head from its cranium's centre
 * (hair_scalp_fit, the fit's default hairline). */
hair_result head_fit_scalp(hair_ctx *ctx, const hair_mesh *mesh);
/* Where the assets are: $HAIR_ASSETS, else the assets folder beside the
 * program's folder (build/../assets, an installed share/../assets), else
 * ./assets. Writes the path of `name` in it to out; returns 0 when that
 * file exists, -1 when it was found nowhere. */
int head_find_asset(const char *name, const char *argv0, char *out, size_t cap);

#endif
