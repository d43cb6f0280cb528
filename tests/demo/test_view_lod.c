/*
 * The interactive level of detail (demo/view_lod.c) against a simulated
 * renderer: a frame costs `fixed` ms plus a cost per segment drawn that
 * grows with the segment step, with noise. Checks that a drag holds the
 * budget after a few frames and keeps one strand prefix (no popping), that
 * a still view refines to the full model within two seconds in frames that
 * each hold the budget, that a change while refining starts again from a
 * quick level, and that with the level of detail off every change is
 * drawn whole. Prints one line per check and "N passed, N failed".
 */
#include "../../demo/view_lod.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int passed, failed;

static void check(int ok, const char *what)
{
    printf("%s %s\n", ok ? "ok  " : "FAIL", what);
    if (ok) passed++;
    else failed++;
}

typedef struct sim {
    double fixed_ms, seg_us, now;
    unsigned seed;
    uint32_t segments;   /* per strand */
    uint32_t level_total;
} sim;

static double noise(sim *s)
{
    s->seed = s->seed * 1103515245u + 12345u;
    return 0.9 + 0.2 * ((s->seed >> 8) & 0xFFFF) / 65535.0;
}

/* One frame: returns its time in ms; *drawn the segments drawn. */
static double frame(view_lod *l, sim *s, int interacting, int changed, lod_level full, lod_frame *f, uint32_t *drawn)
{
    double hair_ms = 0, t;
    uint32_t n = 0;
    view_lod_frame(l, s->now, interacting, changed, full, s->segments, f);
    if (f->kind == LOD_DRAW_LEVEL) n = lod_level_segments(f->level, s->segments);
    if (f->kind == LOD_DRAW_SLICE) {
        uint32_t total = lod_level_segments(f->level, s->segments);
        if (f->restart) s->level_total = 0;
        n = f->count;
        if (s->level_total + n > total) n = total - s->level_total;
        s->level_total += n;
    }
    hair_ms = n * s->seg_us * 1e-3 * (0.4 + 0.6 * f->level.step) * noise(s);
    t = s->fixed_ms * (f->kind == LOD_SHOW ? 0.3 : 1.0) + hair_ms;
    view_lod_drew(l, f, n, hair_ms, t, lod_level_segments(f->level, s->segments));
    s->now += t * 1e-3;
    *drawn = n;
    return t;
}

int main(void)
{
    view_lod l;
    sim s = {18.0, 3.0, 0, 7u, 40, 0};
    lod_level full = {10000, 1}, first = {0, 0};
    lod_frame f;
    uint32_t drawn, changes = 0;
    double t, worst = 0, start;
    int i, over = 0, frames;

    view_lod_init(&l);
    /* a drag: every frame the strands or the camera change */
    for (i = 0; i < 120; i++) {
        t = frame(&l, &s, 1, 1, full, &f, &drawn);
        if (i >= 6) {
            if (t > worst) worst = t;
            if (t > 1.25 * l.budget_ms) over++;
            if (first.step && (f.level.strands != first.strands || f.level.step != first.step)) {
                changes++;
                first = f.level;
            }
            if (!first.step) first = f.level;
        }
    }
    printf("     drag: level %u strands, step %u; worst frame %.1f ms of a %.0f ms budget\n", first.strands, first.step, worst, l.budget_ms);
    check(over == 0, "a drag holds the frame budget (no frame over 1.25x after six)");
    check(changes <= 2, "a drag keeps one strand prefix and step (at most 2 changes in 114 frames)");
    check(first.strands < full.strands && first.strands >= 64, "the interactive level is a strand prefix of the full model");
    check(fabs((double)lod_level_segments(first, 40) * 3e-3 * (0.4 + 0.6 * first.step) + 18.0 - l.budget_ms) < 0.5 * l.budget_ms,
          "the interactive level uses the budget (within half of it)");

    /* input stops: refining, level by level, in slices that hold the budget */
    start = s.now;
    worst = 0;
    for (frames = 0; frames < 400 && l.state != LOD_STATE_CONVERGED; frames++) {
        t = frame(&l, &s, 0, 0, full, &f, &drawn);
        if (t > worst) worst = t;
    }
    printf("     still: converged after %.2f s in %d frames, worst frame %.1f ms\n", s.now - start, frames, worst);
    check(l.state == LOD_STATE_CONVERGED && l.shown.strands == full.strands && l.shown.step == full.step, "a still view converges to the full model");
    check(s.now - start < 2.0, "it converges within 2 s (1.2 s of drawing at 3 us a segment)");
    check(worst <= 1.25 * LOD_REFINE_FACTOR * l.budget_ms, "every refining frame holds its budget (LOD_REFINE_FACTOR budgets)");
    t = frame(&l, &s, 0, 0, full, &f, &drawn);
    check(f.kind == LOD_SHOW && drawn == 0, "a converged view draws nothing more");

    /* a change while refining: the quick level, then refining again */
    {
        double drag_start = s.now, began = -1;
        frame(&l, &s, 1, 1, full, &f, &drawn);
        for (i = 0; i < 200 && l.state != LOD_STATE_REFINING; i++) {
            began = s.now;
            frame(&l, &s, 0, 0, full, &f, &drawn);
        }
        printf("     refining started %.3f s after the drag's last input\n", began - drag_start);
        check(l.state == LOD_STATE_REFINING && began - drag_start >= LOD_SETTLE_S && began - drag_start < LOD_SETTLE_S + 0.02,
              "after a drag, refining starts once the input has been quiet for the settle time");
    }
    frame(&l, &s, 0, 1, full, &f, &drawn);
    check(f.kind == LOD_DRAW_LEVEL && f.level.strands < full.strands, "a change while refining draws the quick level at once");
    frame(&l, &s, 0, 0, full, &f, &drawn);
    check(f.kind == LOD_DRAW_SLICE && f.restart, "and refining starts over at the next frame");

    /* a small model fits the budget whole */
    {
        lod_level small = {500, 1};
        view_lod_init(&l);
        for (i = 0; i < 10; i++) frame(&l, &s, 1, 1, small, &f, &drawn);
        check(f.level.strands == 500 && f.level.step == 1, "a model that fits the budget is drawn whole while interacting");
    }
    /* off: every change whole, nothing while nothing changes */
    view_lod_init(&l);
    l.enabled = 0;
    frame(&l, &s, 1, 1, full, &f, &drawn);
    check(f.kind == LOD_DRAW_LEVEL && f.level.strands == full.strands && drawn == 400000, "with the level of detail off, a change is drawn whole");
    frame(&l, &s, 1, 0, full, &f, &drawn);
    check(f.kind == LOD_SHOW, "and nothing is drawn while nothing changes");
    /* the Render panel's own level (every 2nd vertex) is the full model */
    {
        lod_level half = {10000, 2};
        view_lod_init(&l);
        for (i = 0; i < 10; i++) frame(&l, &s, 1, 1, half, &f, &drawn);
        check(f.level.step >= 2, "the interactive step is never finer than the panel's");
        for (i = 0; i < 400 && l.state != LOD_STATE_CONVERGED; i++) frame(&l, &s, 0, 0, half, &f, &drawn);
        check(l.shown.strands == 10000 && l.shown.step == 2, "and a still view converges to the panel's level");
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
