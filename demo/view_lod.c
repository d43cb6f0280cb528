/*
 * Level of detail during interaction (paper §6; see view_lod.h): a cost
 * model of the frame (draw time per segment at each segment step, and the
 * rest of the frame), the interactive level it chooses, and the states
 * interactive -> refining (level by level, in slices) -> converged.
 */
#include "view_lod.h"

#include <math.h>
#include <string.h>

#define EWMA 0.3             /* weight of the newest measurement */
#define MIN_STRANDS 64u
#define MIN_SLICE 1000u      /* segments: below this a slice costs more than it draws */
#define KEEP_LOW 0.7         /* the interactive level is kept while its predicted */
#define KEEP_HIGH 1.2        /* frame time stays within these of the budget */

void view_lod_init(view_lod *l)
{
    int k;
    memset(l, 0, sizeof *l);
    l->enabled = 1;
    l->budget_ms = LOD_DEFAULT_BUDGET_MS;
    /* a software rasteriser's cost until the first frames say otherwise */
    for (k = 0; k <= LOD_MAX_STEP; k++) l->seg_ms[k] = 0.0;
    l->fixed_ms = 20.0;
    l->state = LOD_STATE_INTERACTIVE;
    l->last_input = -1e9;
}

static uint32_t per_strand(uint32_t segments, uint32_t step)
{
    if (!step) step = 1;
    return (segments + step - 1) / step;
}

uint32_t lod_level_segments(lod_level v, uint32_t segments)
{
    return v.strands * per_strand(segments, v.step);
}

static int same_level(lod_level a, lod_level b)
{
    return a.strands == b.strands && a.step == b.step;
}

/* Draw time per segment at step k: measured, or from the nearest measured
 * step (a segment k times longer covers about k times the pixels of a
 * line's length, but its ends and set-up cost the same: 0.4 + 0.6 k). */
static double seg_cost(const view_lod *l, uint32_t k)
{
    uint32_t j, best = 0;
    if (k > LOD_MAX_STEP) k = LOD_MAX_STEP;
    if (l->seg_ms[k] > 0) return l->seg_ms[k];
    for (j = 1; j <= LOD_MAX_STEP; j++)
        if (l->seg_ms[j] > 0 && (!best || (j > k ? j - k : k - j) < (best > k ? best - k : k - best))) best = j;
    if (!best) return 0.003 * (0.4 + 0.6 * k); /* 3 us a segment: Mesa's llvmpipe on two cores */
    return l->seg_ms[best] * (0.4 + 0.6 * k) / (0.4 + 0.6 * best);
}

static double predict(const view_lod *l, lod_level v, uint32_t segments)
{
    return l->fixed_ms + seg_cost(l, v.step) * lod_level_segments(v, segments);
}

/* Time for the hair this frame may spend: the budget less the rest of the
 * frame, but never so little that nothing is drawn. */
static double hair_budget(const view_lod *l, double budget)
{
    double avail = budget - l->fixed_ms;
    return avail < 0.25 * budget ? 0.25 * budget : avail;
}

lod_level view_lod_plan(view_lod *l, lod_level full, uint32_t segments)
{
    lod_level v;
    double fits, reduce, want;
    uint32_t step, max_step, rung;
    if (!full.step) full.step = 1;
    if (l->interactive.step && l->interactive.strands <= full.strands && l->interactive.step >= full.step) {
        double t = predict(l, l->interactive, segments);
        /* keep the prefix while it holds the budget: no strands pop in and out */
        if (t >= KEEP_LOW * l->budget_ms && t <= KEEP_HIGH * l->budget_ms) return l->interactive;
        if (same_level(l->interactive, full) && t <= KEEP_HIGH * l->budget_ms) return full;
    }
    fits = hair_budget(l, l->budget_ms) / seg_cost(l, full.step);
    reduce = (double)lod_level_segments(full, segments) / (fits > 1 ? fits : 1);
    if (reduce <= 1.0) {
        l->interactive = full;
        return full;
    }
    /* a third of the reduction (in octaves) from the step, the rest from
     * the strands, keeping at least 5 segments a strand */
    max_step = segments / 5 > full.step ? segments / 5 : full.step;
    if (max_step > LOD_MAX_STEP) max_step = LOD_MAX_STEP;
    step = full.step * (uint32_t)floor(cbrt(reduce));
    if (step < full.step) step = full.step;
    if (step > max_step) step = max_step;
    want = hair_budget(l, l->budget_ms) / seg_cost(l, step) / per_strand(segments, step);
    /* the strand ladder: full x 2^(-i/4) */
    for (rung = 0; rung < 80; rung++) {
        double n = floor(full.strands * pow(2.0, -0.25 * rung));
        if (n <= want || n <= MIN_STRANDS) {
            v.strands = (uint32_t)n;
            break;
        }
    }
    if (rung == 80) v.strands = MIN_STRANDS;
    if (v.strands < MIN_STRANDS) v.strands = full.strands < MIN_STRANDS ? full.strands : MIN_STRANDS;
    if (v.strands > full.strands) v.strands = full.strands;
    v.step = step;
    l->interactive = v;
    return v;
}

lod_level view_lod_next(lod_level shown, lod_level full, uint32_t segments)
{
    lod_level v;
    double want = 4.0 * lod_level_segments(shown, segments);
    if (!full.step) full.step = 1;
    if (want * 2.0 >= lod_level_segments(full, segments) || shown.strands >= full.strands) return full;
    /* halve the step first: longer strands read better than more of them */
    v.step = shown.step > full.step ? (shown.step + 1) / 2 : full.step;
    if (v.step < full.step) v.step = full.step;
    v.strands = (uint32_t)(want / per_strand(segments, v.step));
    if (v.strands < shown.strands) v.strands = shown.strands;
    if (v.strands > full.strands) v.strands = full.strands;
    return v;
}

void view_lod_frame(view_lod *l, double now, int interacting, int changed, lod_level full, uint32_t segments, lod_frame *out)
{
    memset(out, 0, sizeof *out);
    out->kind = LOD_SHOW;
    if (!full.step) full.step = 1;
    l->full = full;
    l->segments = segments;
    if (!l->enabled) { /* the paper's own path: each change drawn whole */
        if (changed) {
            out->kind = LOD_DRAW_LEVEL;
            out->level = full;
        }
        return;
    }
    if (interacting) l->last_input = now;
    if (changed) {
        /* something moved: the quick level now; refining waits until the
         * input has been quiet (at once after a change made while still) */
        if (!interacting && l->state != LOD_STATE_INTERACTIVE) l->last_input = now - LOD_SETTLE_S;
        l->state = LOD_STATE_INTERACTIVE;
        out->kind = LOD_DRAW_LEVEL;
        out->level = view_lod_plan(l, full, segments);
        return;
    }
    if (l->state == LOD_STATE_INTERACTIVE) {
        if (interacting || now - l->last_input < LOD_SETTLE_S) return;
        if (same_level(l->shown, full)) {
            l->state = LOD_STATE_CONVERGED;
            return;
        }
        l->state = LOD_STATE_REFINING;
        l->refining = view_lod_next(l->shown, full, segments);
        l->slice_done = 0;
        l->refining_total = 0;
        l->refine_index = 1;
    }
    if (l->state == LOD_STATE_REFINING) {
        double n = hair_budget(l, LOD_REFINE_FACTOR * l->budget_ms) / seg_cost(l, l->refining.step);
        out->kind = LOD_DRAW_SLICE;
        out->level = l->refining;
        out->count = n < MIN_SLICE ? MIN_SLICE : (n > 4e9 ? 4000000000u : (uint32_t)n);
        out->restart = l->slice_done == 0;
    }
}

static void learn(view_lod *l, uint32_t step, uint32_t segments, double hair_ms, double frame_ms)
{
    double fixed = frame_ms - hair_ms;
    if (step > LOD_MAX_STEP) step = LOD_MAX_STEP;
    if (segments >= MIN_SLICE && hair_ms > 0) {
        double c = hair_ms / segments;
        l->seg_ms[step] = l->seg_ms[step] > 0 ? (1 - EWMA) * l->seg_ms[step] + EWMA * c : c;
    }
    if (fixed < 0) fixed = 0;
    l->fixed_ms = (1 - EWMA) * l->fixed_ms + EWMA * fixed;
}

void view_lod_drew(view_lod *l, const lod_frame *f, uint32_t segments, double hair_ms, double frame_ms, uint32_t level_total)
{
    if (f->kind == LOD_SHOW) return;
    learn(l, f->level.step ? f->level.step : 1, segments, hair_ms, frame_ms);
    if (f->kind == LOD_DRAW_LEVEL) {
        l->shown = f->level;
        if (!l->enabled) l->state = LOD_STATE_CONVERGED;
        return;
    }
    l->slice_done += segments;
    l->refining_total = level_total;
    if (l->slice_done < level_total) return;
    l->shown = l->refining;
    if (same_level(l->shown, l->full)) {
        l->state = LOD_STATE_CONVERGED;
        return;
    }
    l->refining = view_lod_next(l->shown, l->full, l->segments);
    l->slice_done = 0;
    l->refining_total = 0;
    l->refine_index++;
}
