/*
 * Scalp fitting (paper §4.2): the user wraps the scalp patch over the head.
 * From a few parameters, the hairline's elevation at the front and back and
 * its reach down the sides, a control grid laid out like the default
 * scalp's (scalp.c) is cast from the head's centre onto the mesh, each
 * control point at the ray's first hit (lifted by an offset along the
 * surface normal); or picked points are projected to their closest points
 * on the mesh. The patch interpolates its control points, so it lies on the
 * mesh at every one of them; each stays editable through
 * hair_scalp_set_grid.
 */
#include "geom.h"
#include "context.h"
#include "trig.h"

void hair_scalp_fit_desc_init(hair_scalp_fit_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->cols = d->rows = 9;
    d->front = 30.0f * HAIR__PI / 180.0f;
    d->back = 35.0f * HAIR__PI / 180.0f;
    d->side = 80.0f * HAIR__PI / 180.0f;
}

hair_result hair_scalp_fit(hair_ctx *ctx, const hair_mesh *mesh, const hair_scalp_fit_desc *desc)
{
    hair_scalp_fit_desc d;
    float grid[HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID * 3];
    uint32_t i, j;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_scalp_fit")) != HAIR_OK) return r;
    if (!mesh || mesh->magic != HAIR__MESH_MAGIC) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: mesh is NULL or not a hair_mesh");
    if (!mesh->triangle_count) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_scalp_fit: the mesh is empty");
    if (!desc || desc->struct_size < 12) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: desc is NULL or not initialised");
    hair_scalp_fit_desc_init(&d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    if (d.cols < 3 || d.cols > HAIR_MAX_SCALP_GRID || d.rows < 3 || d.rows > HAIR_MAX_SCALP_GRID)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: grid %u x %u outside 3..32", d.cols, d.rows);
    if (!hair__finite_n(d.center, 3)) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: center is not finite");
    if (!hair__finite(d.front) || d.front < -HAIR__PI / 2 || d.front > HAIR__PI / 2)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: front = %g must be in [-pi/2, pi/2]", (double)d.front);
    if (!hair__finite(d.back) || d.back < -HAIR__PI / 2 || d.back > HAIR__PI / 2)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: back = %g must be in [-pi/2, pi/2]", (double)d.back);
    if (!hair__finite(d.side) || !(d.side > 0) || !(d.side < HAIR__PI / 2))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: side = %g must be in (0, pi/2)", (double)d.side);
    if (!hair__finite(d.offset) || d.offset < 0 || d.offset > 10)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: offset = %g must be in [0, 10] cm", (double)d.offset);
    if (d.points && !hair__finite_n(d.points, 3 * d.cols * d.rows))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_scalp_fit: a picked point is not finite");
    for (j = 0; j < d.rows; j++)
        for (i = 0; i < d.cols; i++) {
            float *q = grid + 3 * (j * d.cols + i), n[3], dist;
            uint32_t c;
            if (d.points) {
                hair_mesh_closest_point(mesh, d.points + 3 * (j * d.cols + i), q, n, &dist);
            } else {
                float a = -d.side + 2 * d.side * (float)i / (float)(d.cols - 1);
                float e = d.front + (HAIR__PI + d.back - d.front) * (float)j / (float)(d.rows - 1);
                float sa, ca, se, ce, dir[3], s;
                hair__sincos(a, &sa, &ca);
                hair__sincos(e, &se, &ce);
                dir[0] = sa;
                dir[1] = ca * se;
                dir[2] = ca * ce;
                if (hair_mesh_raycast(mesh, d.center, dir, &s, q) == HAIR_OK) {
                    hair_mesh_closest_point(mesh, q, 0, n, &dist);
                } else {
                    /* an open mesh the ray escapes through */
                    float p[3];
                    for (c = 0; c < 3; c++) p[c] = d.center[c] + 9.0f * dir[c];
                    hair_mesh_closest_point(mesh, p, q, n, &dist);
                }
            }
            for (c = 0; c < 3; c++) q[c] += d.offset * n[c];
        }
    /* the patch's normal (dS/du x dS/dv) must point out: u runs -x to +x
     * and v front to back for the parametric grid; picked grids are taken
     * as given */
    return hair_scalp_set_grid(ctx, d.cols, d.rows, grid);
}
