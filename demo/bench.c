/*
 * The demo's benchmarks (`make bench-demo`), one JSON object per line,
 * timed with common/timing.h as bench/ is.
 *
 * paper: the paper's interactive setting (§6, §8): 5,000 strands x 30
 *   segments, alpha 0.5, 512 x 512, antialiased lines, shadows on, every
 *   frame drawn whole. Editing: every frame a drag step twists a root
 *   cluster (so the update, the shadow maps, shading and ordering all redo
 *   their work) and the camera turns a little; view: the camera turns only.
 *   Each drawing path (immediate mode, vertex arrays, vertex buffers).
 * drag: what an artist sees: the demo's default model (10,000 strands x
 *   40 segments, the default style) in the whole window with its panels,
 *   a control point dragged with the mouse (the events go through the
 *   input queue as a real drag's do) and, apart, an orbit; frames per
 *   second during the drag with the level of detail on (view_lod.c) and
 *   off (every frame the full model, the demo as it was), then how long
 *   the still view takes to converge and whether it is the full model.
 */
#include "app.h"
#include "../common/timing.h"

#include <epoxy/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const path_names[] = {"immediate", "vertex_arrays", "vertex_buffers"};

static const char *renderer_name(void)
{
    const char *r = (const char *)glGetString(GL_RENDERER);
    return r ? r : "?";
}

void bench_paper(app *a, int frames, int strands)
{
    static const char *modes[] = {"editing", "view"};
    double *st[6];
    int m, path, f, i;
    if (frames < 3) frames = 3;
    app_configure_strands(a, (uint32_t)strands, 30);
    a->rs.alpha = 0.5f;
    a->rs.smooth = 1;
    a->rs.show_skeletons = a->rs.show_contours = 0;
    a->lod.enabled = 0; /* the paper's frames: the whole model each time */
    a->sel.id = 0;
    for (i = 0; i < 6; i++) st[i] = malloc(sizeof(double) * (size_t)frames);
    for (path = 0; path < 3; path++)
        for (m = 0; m < 2; m++) {
            a->rs.draw_path = path;
            app_select_root(a, 3);
            if (m == 0) app_edit_begin(a);
            for (f = -3; f < frames; f++) {
                if (m == 0) hair_edit_twist(a->ctx, 0.02f * (float)(f + 4));
                a->cam.yaw += 0.01f;
                run_frame(a, FRAME_VIEW);
                window_swap();
                if (getenv("HAIR_DEMO_BENCH_TRACE"))
                    fprintf(stderr, "bench %s %d: frame %.1f update %.2f draw %.1f\n", modes[m], f, a->stats.frame, a->stats.update, a->stats.draw);
                if (f < 0) continue;
                st[0][f] = a->stats.update;
                st[1][f] = a->stats.shadow;
                st[2][f] = a->stats.shade;
                st[3][f] = a->stats.order;
                st[4][f] = a->stats.draw;
                st[5][f] = a->stats.frame;
            }
            if (m == 0) hair_edit_cancel(a->ctx);
            {
                double mn = timing_min(st[5], frames), fr = timing_median(st[5], frames);
                char paper[64];
                /* the paper's 5 fps is for its 150,000 segments only */
                if (strands == 5000) snprintf(paper, sizeof paper, "\"paper_fps\":5,\"ratio\":%.2f", 1000.0 / fr / 5.0);
                else snprintf(paper, sizeof paper, "\"paper_fps\":null,\"ratio\":null");
                printf("{\"bench\":\"demo_frame\",\"mode\":\"%s\",\"path\":\"%s\",\"strands\":%d,\"segments_per_strand\":30,"
                       "\"segments_drawn\":%u,\"width\":%d,\"height\":%d,\"alpha\":0.5,\"antialiased\":true,\"shadows\":true,"
                       "\"frames\":%d,\"fps_median\":%.2f,\"frame_ms_median\":%.2f,\"frame_ms_min\":%.2f,"
                       "\"update_threads\":%d,\"update_ms\":%.3f,\"shadow_ms\":%.3f,\"shade_ms\":%.3f,\"order_ms\":%.3f,\"draw_ms\":%.3f,"
                       "%s,\"gl_renderer\":\"%s\"}\n",
                       modes[m], path_names[path], strands, a->stats.segments, a->width, a->height, frames, 1000.0 / fr, fr, mn,
                       update_pool_threads(a->pool), timing_median(st[0], frames), timing_median(st[1], frames), timing_median(st[2], frames),
                       timing_median(st[3], frames), timing_median(st[4], frames), paper, renderer_name());
                fflush(stdout);
            }
        }
    for (i = 0; i < 6; i++) free(st[i]);
}


/* Frames until the still view is the full model (at most 30 s): the time
 * taken, in ms; -1 if it never converged. */
static double converge(app *a, int *frames)
{
    double t0 = app_now();
    *frames = 0;
    while (!a->stats.converged && app_now() - t0 < 30.0) {
        run_frame(a, FRAME_UI);
        (*frames)++;
    }
    return a->stats.converged ? (app_now() - t0) * 1e3 : -1;
}

/* One drag of `frames` steps from (x, y), `dx` pixels a frame, with the
 * left button: of a control point (an edit) or of empty space (an orbit). */
static void drag(app *a, const char *what, float x, float y, float dx, float dy, int frames, int lod)
{
    double *ms = malloc(sizeof(double) * (size_t)frames), *segs = malloc(sizeof(double) * (size_t)frames), still_ms;
    int f, still_frames, edited;
    uint32_t hash0 = 0;
    if (!ms || !segs) return;
    a->lod.enabled = lod;
    (void)converge(a, &still_frames);
    hash0 = (uint32_t)hair_model_hash(a->ctx);
    input_push_pointer(INPUT_MOVE, 0, 0, x, y);
    run_frame(a, FRAME_UI);
    input_push_pointer(INPUT_BUTTON, 0, INPUT_PRESS, x, y);
    run_frame(a, FRAME_UI);
    for (f = 0; f < frames; f++) {
        input_push_pointer(INPUT_MOVE, 0, 0, x + dx * (float)(f + 1), y + dy * (float)(f + 1));
        run_frame(a, FRAME_UI);
        ms[f] = a->stats.frame;
        segs[f] = (double)a->stats.segments;
        if (getenv("HAIR_DEMO_BENCH_TRACE"))
            fprintf(stderr, "drag %d: frame %.1f update %.2f shadow %.1f shade %.1f order %.1f draw %.1f (head %.1f hair %.1f, %u segments) present %.1f overlay %.1f panels %.1f (built in %.1f)\n", f,
                    a->stats.frame, a->stats.update, a->stats.shadow, a->stats.shade, a->stats.order, a->stats.draw, a->stats.head, a->stats.hair, a->stats.segments,
                    a->stats.present, a->stats.overlay, a->stats.ui, a->stats.ui_build);
    }
    input_push_pointer(INPUT_BUTTON, 0, INPUT_RELEASE, x + dx * (float)frames, y + dy * (float)frames);
    run_frame(a, FRAME_UI);
    edited = (uint32_t)hair_model_hash(a->ctx) != hash0;
    still_ms = converge(a, &still_frames);
    printf("{\"bench\":\"demo_drag\",\"drag\":\"%s\",\"lod\":%s,\"budget_ms\":%.0f,\"path\":\"%s\",\"strands\":%u,\"segments_per_strand\":%u,"
           "\"full_segments\":%u,\"width\":%d,\"height\":%d,\"view\":[%d,%d],\"frames\":%d,\"fps_median\":%.2f,\"frame_ms_median\":%.1f,"
           "\"frame_ms_max\":%.1f,\"segments_drawn_median\":%.0f,\"model_changed\":%s,\"still_converge_ms\":%.0f,\"still_frames\":%d,"
           "\"still_segments\":%u,\"still_is_full_model\":%s,\"update_threads\":%d,\"gl_renderer\":\"%s\"}\n",
           what, lod ? "true" : "false", (double)a->lod.budget_ms, path_names[a->rs.draw_path], a->lod.full.strands, a->lod.segments,
           a->stats.full_segments, a->width, a->height, a->view_w, a->view_h, frames, 1000.0 / timing_median(ms, frames),
           timing_median(ms, frames), timing_max(ms, frames), timing_median(segs, frames), edited ? "true" : "false", still_ms, still_frames,
           a->stats.shown_segments, a->stats.converged && a->stats.shown_segments == a->stats.full_segments ? "true" : "false",
           update_pool_threads(a->pool), renderer_name());
    fflush(stdout);
    free(ms);
    free(segs);
}

void bench_drag(app *a, int frames)
{
    float p[3], px, py, ox, oy;
    hair_gc gc;
    int lod;
    a->autosave = 0;
    if (frames < 3) frames = 3;
    run_frame(a, FRAME_UI); /* the layout: the view's place in the window */
    for (lod = 1; lod >= 0; lod--) {
        /* the "before" run: the full model every frame, as the demo drew
         * before the level of detail, in immediate mode; fewer frames,
         * each is seconds long */
        int n = lod ? frames : (frames < 8 ? frames : 8);
        a->rs.draw_path = lod ? DRAW_BUFFERS : DRAW_IMMEDIATE;
        /* a control point of a root cluster in the middle of the view */
        app_select_root(a, 3);
        app_select(a, a->sel, 6);
        hair_gc_init(&gc);
        hair_cluster_get_gc(a->ctx, a->sel, &gc);
        memcpy(p, gc.points[6], sizeof p);
        if (!camera_project(&a->cam, a->view_w, a->view_h, p, &px, &py)) px = py = 0;
        px = px / a->fb_scale + (float)a->view_x / a->fb_scale;
        py = py / a->fb_scale + (float)a->view_y / a->fb_scale;
        drag(a, "control_point", px, py, 3, 1, n, lod);
        app_undo(a);
        /* an orbit: empty space near the view's top left corner */
        ox = (float)(a->view_x + 12) / a->fb_scale;
        oy = (float)(a->view_y + 12) / a->fb_scale;
        drag(a, "orbit", ox, oy, 4, 0, n, lod);
    }
}
