/*
 * The scalp panel's painting tools (paper §4.3, §4.4): density strokes on
 * the model's density map (where the hair grows thick, thin or not at all)
 * and partings (polylines the hair's ownership never crosses). The panel
 * (ui_scalp.c) and the headless script (script.c) call these, so a
 * scripted stroke does what a painted one does: one undo step each.
 */
#include "app.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static int fail(app *a, const char *what)
{
    app_status(a, "%s: %s", what, hair_ctx_message(a->ctx)[0] ? hair_ctx_message(a->ctx) : "failed");
    return -1;
}

/* ---- density strokes ------------------------------------------------------------ */

int app_density_begin(app *a)
{
    if (hair_density_stroke_is_open(a->ctx)) return 0;
    if (app_fit_refuses(a, "paint density")) return -1;
    if (hair_edit_is_open(a->ctx)) hair_edit_end(a->ctx);
    if (hair_density_stroke_begin(a->ctx, &a->density) != HAIR_OK) return fail(a, "paint density");
    return 0;
}

int app_density_dab(app *a, float u, float v, float pressure)
{
    if (!hair_density_stroke_is_open(a->ctx)) return -1;
    if (hair_density_stroke_step(a->ctx, u, v, pressure) != HAIR_OK) return fail(a, "paint density");
    a->version++;
    return 0;
}

int app_density_end(app *a)
{
    hair_model_stats st;
    if (!hair_density_stroke_is_open(a->ctx)) return 0;
    if (hair_density_stroke_end(a->ctx) != HAIR_OK) return fail(a, "paint density");
    app_after_change(a);
    hair_model_get_stats(a->ctx, &st);
    app_status(a, "painted density %.2f (radius %.3f, strength %.2f)", (double)a->density.value, (double)a->density.radius,
               (double)a->density.strength);
    return 0;
}

/* A stroke of `steps` dabs from (u0, v0) to (u1, v1), the strands updated
 * after every dab as the panel does while painting. */
int app_density_stroke(app *a, float u0, float v0, float u1, float v1, uint32_t steps)
{
    uint32_t i;
    if (steps < 1) steps = 1;
    if (app_density_begin(a)) return -1;
    for (i = 0; i < steps; i++) {
        float t = steps > 1 ? (float)i / (float)(steps - 1) : 0.0f;
        if (app_density_dab(a, u0 + t * (u1 - u0), v0 + t * (v1 - v0), 1.0f)) {
            hair_density_stroke_cancel(a->ctx);
            return -1;
        }
        if (update_pool_run(a->pool, a->ctx) != HAIR_OK) {
            hair_density_stroke_cancel(a->ctx);
            return fail(a, "paint density");
        }
    }
    return app_density_end(a);
}

int app_density_clear(app *a)
{
    if (app_fit_refuses(a, "clear density")) return -1;
    if (hair_density_clear(a->ctx) != HAIR_OK) return fail(a, "clear density");
    app_after_change(a);
    app_status(a, "density map cleared: hair grows everywhere its clusters reach");
    return 0;
}

/* ---- partings ------------------------------------------------------------------- */

static float seg_dist2(const float *p, const float *a, const float *b)
{
    float ex = b[0] - a[0], ey = b[1] - a[1], t = 0, dx, dy, l2 = ex * ex + ey * ey;
    if (l2 > 0) t = ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    dx = a[0] + t * ex - p[0];
    dy = a[1] + t * ey - p[1];
    return dx * dx + dy * dy;
}

/* Douglas-Peucker on points [first, last] of uv: marks the kept ones. */
static void simplify(const float *uv, unsigned char *keep, uint32_t first, uint32_t last, float tol2)
{
    uint32_t i, worst = first;
    float wd = 0;
    if (last <= first + 1) return;
    for (i = first + 1; i < last; i++) {
        float d = seg_dist2(uv + 2 * i, uv + 2 * first, uv + 2 * last);
        if (d > wd) { wd = d; worst = i; }
    }
    if (wd <= tol2) return;
    keep[worst] = 1;
    simplify(uv, keep, first, worst, tol2);
    simplify(uv, keep, worst, last, tol2);
}

/* The drawn polyline with at most HAIR_MAX_PARTING_POINTS points (the
 * tolerance grows until it fits), in out; returns the count. */
static uint32_t fit_parting(const float *uv, uint32_t n, float *out)
{
    static unsigned char keep[4096];
    float tol = 0.002f;
    uint32_t i, m;
    if (n > sizeof keep) n = sizeof keep;
    for (;;) {
        memset(keep, 0, n);
        keep[0] = keep[n - 1] = 1;
        simplify(uv, keep, 0, n - 1, tol * tol);
        for (i = 0, m = 0; i < n; i++) m += keep[i];
        if (m <= HAIR_MAX_PARTING_POINTS) break;
        tol *= 1.5f;
    }
    for (i = 0, m = 0; i < n; i++)
        if (keep[i]) {
            out[2 * m] = uv[2 * i];
            out[2 * m + 1] = uv[2 * i + 1];
            m++;
        }
    return m;
}

int app_parting_add(app *a, const float *uv, uint32_t n)
{
    float pts[2 * HAIR_MAX_PARTING_POINTS];
    uint32_t m, index;
    if (app_fit_refuses(a, "parting")) return -1;
    if (n < 2) { app_status(a, "parting: draw a line of two points at least"); return -1; }
    m = fit_parting(uv, n, pts);
    if (hair_parting_add(a->ctx, pts, m, &index) != HAIR_OK) return fail(a, "parting");
    app_after_change(a);
    app_status(a, "parting %u: %u points (drawn with %u)", index + 1, m, n);
    return 0;
}

int app_parting_remove(app *a, uint32_t index)
{
    if (app_fit_refuses(a, "remove parting")) return -1;
    if (hair_parting_remove(a->ctx, index) != HAIR_OK) return fail(a, "remove parting");
    app_after_change(a);
    app_status(a, "parting %u removed", index + 1);
    return 0;
}

int app_parting_move_point(app *a, uint32_t index, uint32_t point, float u, float v)
{
    float pts[2 * HAIR_MAX_PARTING_POINTS];
    int32_t n = hair_parting_get(a->ctx, index, pts, HAIR_MAX_PARTING_POINTS);
    if (app_fit_refuses(a, "move parting point")) return -1;
    if (n < 0) { app_status(a, "move parting point: there is no parting %u", index + 1); return -1; }
    if (point >= (uint32_t)n) { app_status(a, "move parting point: parting %u has %d points", index + 1, (int)n); return -1; }
    pts[2 * point] = u;
    pts[2 * point + 1] = v;
    if (hair_parting_set(a->ctx, index, pts, (uint32_t)n) != HAIR_OK) return fail(a, "move parting point");
    app_after_change(a);
    return 0;
}

/* The parting with a point or a segment within `reach` of (u, v), -1 for
 * none; *point is its vertex within reach, -1 when only a segment is
 * (vertices win over segments). */
int app_parting_near(const app *a, float u, float v, float reach, int *point)
{
    float pts[2 * HAIR_MAX_PARTING_POINTS], p[2];
    uint32_t i, count = hair_parting_count(a->ctx);
    int best = -1;
    float bestd = reach * reach;
    p[0] = u;
    p[1] = v;
    *point = -1;
    for (i = 0; i < count; i++) {
        int32_t n = hair_parting_get(a->ctx, i, pts, HAIR_MAX_PARTING_POINTS), k;
        for (k = 0; k < n; k++) {
            float dx = pts[2 * k] - u, dy = pts[2 * k + 1] - v;
            if (dx * dx + dy * dy <= bestd) { bestd = dx * dx + dy * dy; best = (int)i; *point = k; }
        }
        for (k = 1; k < n && *point < 0; k++)
            if (seg_dist2(p, pts + 2 * k - 2, pts + 2 * k) <= bestd) { bestd = seg_dist2(p, pts + 2 * k - 2, pts + 2 * k); best = (int)i; }
    }
    return best;
}
