/*
 * The demo's headless command language: one UI-level command per line
 * (blank lines and '#' comments skipped), each calling the same operation
 * as the panel or key that does it. Used by `hair-demo --script FILE`.
 *
 *   load builtin:STYLE | load FILE     new     open FILE   save FILE   export FILE.obj|.hair|.usda|.tfx
 *   select root N | child N | parent | next | none | cp K | pick X Y
 *   depth N   falloff F   whole 0|1   collide FLAGS (head avoidance: 1 strands, 2 skeletons, 3 both, 0 off)
 *   subdivide N RHO   move DX DY DZ   scale SN SB R   twist RADIANS   curl TURNS [RADIUS]
 *   contour DU DV [SCALE [ROTATE]]   (the selected cluster's scalp contour moved, scaled, turned)
 *   contour-drag DU DV SCALE ROTATE STEPS   (the same as a drag in the scalp panel: STEPS steps, one undo step)
 *   outline U V U V U V ...   (the selected cluster's contour drawn: a closed outline of 3..64 points)
 *   root-outline U V U V U V ...   (a new root cluster of 20 cm drawn so)
 *   select rect U0 V0 U1 V1 | lasso U V U V U V ...   (clusters picked in scalp space, §5.3)
 *   copy   paste   binder   bind   release   rename NAME   delete   undo   redo
 *   brush TOOL DEPTH RADIUS STRENGTH x0 y0 x1 y1 STEPS   (a stroke of STEPS samples from window pixel (x0, y0)
 *            to (x1, y1): TOOL comb|length|cut|puff|smooth|clump|frizz, DEPTH a depth or "leaves", RADIUS pixels)
 *   brush-mode 0|1 (the 3D view's mouse and the pen brush)
 *   brush-option tool NAME | depth N|leaves | radius PX | strength S | cut-line 0|1 | move-root 0|1 | frizz CM   (the Brush panel)
 *   symmetry on|off|1|0 (edits and strokes mirrored across the head, as the panels' toggle)
 *   root U V RADIUS [LENGTH]   (a root cluster with a circular scalp contour)
 *   strands COUNT SEGMENTS   alpha A   lod STRANDS (the full model's)   step N   shadows 0|1   light X Y Z   light_color R G B
 *   fill X Y Z (turns the fill light on) | fill 0|1   fill_color R G B   color R G B   arrays 0|1   path immediate|arrays|buffers   smooth 0|1   show hair|head|skeletons|contours 0|1
 *   lod on|off   budget MS   (the level of detail while interacting; scripts start with it off)
 *   camera YAW PITCH DIST   view front|back|left|right|top   frame selection|head
 *   frames N   converge (frames until the view is the full model)
 *   screenshot FILE.exr|FILE.png   screenshot-ui FILE (with the panels)   window W H (resize)
 *   drag X0 Y0 X1 Y1 FRAMES [BUTTON [SHOT]]   (the mouse through the input queue, as a real drag;
 *            SHOT: a picture of the window at its last frame, before the button is let go)
 *   drag selected DX DY FRAMES   (from the selected cluster's picked control point, where it is on the screen)
 *   head builtin|demo|FILE [SCALE [ORIENTATION [PLACE]]]   (the head: procedural, the scanned one, any OBJ)
 *   autosave DIR   recover DIR   (the autosave timer and the start-up recovery, now)
 *   reference FILE [SCALE [ZUP [PLACE]]]   (hair made by others as an overlay)
 *   fit FILE [SCALE [ZUP [PLACE [ONHEAD]]]]   (import as editable hair, a slice per frame, to the end)
 *   fit-start FILE [...] (begins it: `frames N` advance it)   fit-cancel   fit-view off|strand|leaf
 *   density RADIUS VALUE STRENGTH U0 V0 U1 V1 STEPS   (a density stroke of STEPS dabs along a line, the
 *            strands updated after each) | density clear | density falloff smooth|linear|sphere|sharp|constant
 *   parting add U0 V0 U1 V1 ... | parting remove N | parting move N K U V   (partings numbered from 1)
 *   scalp select|move|root|outline|density|parting   (the scalp panel's mode)
 *   expect modified 0|1 | expect clusters N | expect selected 0|1 | expect reference N | expect picked N
 *   expect undo N (undo steps)   expect contour U V (the selected contour's centre, within 1e-3)   expect converged 0|1
 *   expect full 0|1 (the view shows the full model) | expect panels-inside 1 | expect interactive-lod 1
 *   expect scalp-on-head 1 (every scalp control point within 0.5 cm of the head) | expect head-vertices N
 *   expect fitting 0|1 | expect fitted N (strands with a fit error) | expect strands N | expect partings N
 *          | expect density 0|1   echo TEXT   quit
 *   device pen|spacemouse FILE | set KEY = VALUE | mode camera|edit | prefs save|load DIR | panel | expect WHAT N
 *            (3D mice and pen tablets: a recorded stream replayed, settings; devices.c)
 */
#include "app.h"
#include "devices.h"

#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ARGS (3 + 2 * HAIR_MAX_PARTING_POINTS) /* parting add, an outline or a lasso: 64 points */

/* the segments the frames of the last `drag` drew */
static uint32_t drag_max_segments, drag_min_segments;

/* Splits s into argv; -1 when it holds more than MAX_ARGS words. */
static int tokenize(char *s, char **argv)
{
    int n = 0;
    char *p = strtok(s, " \t\r\n");
    while (p) {
        if (n == MAX_ARGS) return -1;
        argv[n++] = p;
        p = strtok(NULL, " \t\r\n");
    }
    return n;
}

static int want(app *a, const char *cmd, int argc, int need)
{
    if (argc - 1 >= need) return 0;
    app_status(a, "script: '%s' needs %d argument%s", cmd, need, need == 1 ? "" : "s");
    return -1;
}

/* A numeric argument, parsed whole: anything else ("abc", "1x", nan, a
 * negative or fractional count) stops the line before it changes anything,
 * naming the command, the argument and its text. */
enum { ARG_REAL, ARG_COUNT, ARG_BIT };
static double number_arg(app *a, jmp_buf *bad, char **argv, int i, int kind)
{
    static const char *const what[] = {"a number", "a whole number >= 0", "0 or 1"};
    char *end;
    double v = strtod(argv[i], &end);
    int ok = end != argv[i] && !*end && isfinite(v);
    if (ok && kind != ARG_REAL) ok = v >= 0 && v == floor(v) && v <= 4294967295.0;
    if (ok && kind == ARG_BIT) ok = v <= 1;
    if (!ok) {
        app_status(a, "script: '%s' argument %d = '%s' is not %s", argv[0], i, argv[i], what[kind]);
        longjmp(*bad, 1);
    }
    return v;
}

static int flag(app *a, jmp_buf *bad, int argc, char **argv, int *dst)
{
    if (want(a, argv[0], argc, 1)) return -1;
    *dst = number_arg(a, bad, argv, 1, ARG_BIT) != 0;
    render_invalidate(a);
    return 0;
}

/* The selected cluster's picked control point in window pixels. */
static int selected_point_on_screen(app *a, float *x, float *y)
{
    hair_gc gc;
    float px, py;
    hair_gc_init(&gc);
    if (!a->sel.id || hair_cluster_get_gc(a->ctx, a->sel, &gc) != HAIR_OK || a->sel_cp >= gc.control_points ||
        !camera_project(&a->cam, a->view_w, a->view_h, gc.points[a->sel_cp], &px, &py)) {
        app_status(a, "drag selected: select a cluster in view first");
        return -1;
    }
    *x = (px + (float)a->view_x) / a->fb_scale;
    *y = (py + (float)a->view_y) / a->fb_scale;
    return 0;
}

/* 1 when every control point of the scalp lies on the head (within 0.5
 * cm: the fit places them on it, lifted by its offset, 0 here). */
static long scalp_on_head(const app *a)
{
    float grid[3 * HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID], d;
    uint32_t cols, rows, i;
    if (hair_scalp_get_grid(a->ctx, &cols, &rows, grid, (uint32_t)(sizeof grid / sizeof grid[0])) != HAIR_OK) return 0;
    for (i = 0; i < cols * rows; i++)
        if (hair_mesh_closest_point(a->head, grid + 3 * i, NULL, NULL, &d) != HAIR_OK || d > 0.5f) return 0;
    return 1;
}

/* Returns 0, -1 on error, 1 for quit. */
int script_exec_line(app *a, const char *line, void (*frame)(app *, int))
{
    char buf[1024], *argv[MAX_ARGS];
    const char *c;
    int argc;
    float f[3];
    jmp_buf bad;
    if (setjmp(bad)) return -1; /* a bad numeric argument: the status says which */
    snprintf(buf, sizeof buf, "%s", line);
    if (strchr(buf, '#')) *strchr(buf, '#') = 0;
    argc = tokenize(buf, argv);
    if (argc < 0) {
        app_status(a, "script: a line of more than %d words", MAX_ARGS);
        return -1;
    }
    if (!argc) return 0;
    c = argv[0];
#define F(i) ((float)number_arg(a, &bad, argv, (i), ARG_REAL))
#define U(i) ((uint32_t)number_arg(a, &bad, argv, (i), ARG_COUNT))
#define B(i) ((int)number_arg(a, &bad, argv, (i), ARG_BIT))
    if (!strcmp(c, "device")) return devices_script(a, line, frame);
    if (!strcmp(c, "load")) {
        if (want(a, c, argc, 1)) return -1;
        if (!strncmp(argv[1], "builtin:", 8)) {
            int32_t style = hair_style_from_name(argv[1] + 8);
            if (style < 0) {
                app_status(a, "load %s: no such built-in style (default, curly, ponytail, spikes, bangs, twists)", argv[1]);
                return -1;
            }
            return app_load_builtin(a, style);
        }
        return files_open(a, argv[1]);
    }
    if (!strcmp(c, "new")) { app_new(a); return 0; }
    if (!strcmp(c, "open")) return want(a, c, argc, 1) ? -1 : files_open(a, argv[1]);
    if (!strcmp(c, "save")) return want(a, c, argc, 1) ? -1 : files_save(a, argv[1]);
    if (!strcmp(c, "export")) return want(a, c, argc, 1) ? -1 : files_export_obj(a, argv[1]);
    if (!strcmp(c, "reference")) { /* reference PATH [SCALE [z-up [place]]] */
        if (want(a, c, argc, 1)) return -1;
        return app_load_reference(a, argv[1], argc > 2 ? F(2) : 1.0f, argc > 3 && B(3), argc > 4 ? B(4) : 1);
    }
    if (!strcmp(c, "fit") || !strcmp(c, "fit-start")) { /* fit PATH [SCALE [z-up [place [on-head]]]] */
        if (want(a, c, argc, 1)) return -1;
        if (app_fit_start(a, argv[1], argc > 2 ? F(2) : 1.0f, argc > 3 && B(3), argc > 4 ? B(4) : 1, argc > 5 && B(5))) return -1;
        if (!strcmp(c, "fit-start")) return 0;
        while (app_fit_active(a)) { /* as the window does it: a slice a frame */
            if (frame) frame(a, FRAME_UI);
            else app_fit_frame(a);
        }
        return a->fit_outcome == 1 ? 0 : -1;
    }
    if (!strcmp(c, "fit-cancel")) {
        if (!app_fit_active(a)) { app_status(a, "fit-cancel: no fit is running"); return -1; }
        app_fit_cancel(a);
        return 0;
    }
    if (!strcmp(c, "fit-view")) {
        static const char *const views[] = {"off", "strand", "leaf"};
        int v;
        if (want(a, c, argc, 1)) return -1;
        for (v = 0; v < 3 && strcmp(argv[1], views[v]); v++) continue;
        if (v == 3) { app_status(a, "fit-view %s: expected off, strand or leaf", argv[1]); return -1; }
        if (v && !a->fit_error) { app_status(a, "fit-view %s: the model was not imported as editable hair", argv[1]); return -1; }
        a->rs.fit_error_view = v;
        return 0;
    }
    if (!strcmp(c, "select")) {
        const char *w = argc > 1 ? argv[1] : "";
        if (!strcmp(w, "root")) return want(a, c, argc, 2) ? -1 : app_select_root(a, U(2));
        if (!strcmp(w, "child")) return want(a, c, argc, 2) ? -1 : app_select_child(a, U(2));
        if (!strcmp(w, "parent")) return app_select_parent(a);
        if (!strcmp(w, "next")) return app_select_next(a);
        if (!strcmp(w, "none")) { hair_cluster z = {0}; return app_select(a, z, a->sel_cp); }
        if (!strcmp(w, "cp")) return want(a, c, argc, 2) ? -1 : app_select(a, a->sel, U(2));
        if (!strcmp(w, "pick")) {
            if (want(a, c, argc, 3)) return -1;
            if (frame) frame(a, FRAME_VIEW); /* the view must be current */
            if (app_pick(a, F(2), F(3))) { app_status(a, "select pick: nothing there"); return -1; }
            return 0;
        }
        if (!strcmp(w, "rect")) return want(a, c, argc, 5) ? -1 : app_select_rect(a, F(2), F(3), F(4), F(5));
        if (!strcmp(w, "lasso")) {
            float uv[128];
            int i;
            if (argc < 8 || (argc - 2) % 2) {
                app_status(a, "script: select lasso needs 3 to 64 (u, v) points");
                return -1;
            }
            for (i = 2; i < argc; i++) uv[i - 2] = F(i);
            return app_select_lasso(a, uv, (uint32_t)(argc - 2) / 2);
        }
        app_status(a, "script: select root|child|parent|next|none|cp|pick|rect|lasso");
        return -1;
    }
    if (!strcmp(c, "contour")) return want(a, c, argc, 2) ? -1 : app_contour_edit(a, F(1), F(2), argc > 3 ? F(3) : 1.0f, argc > 4 ? F(4) : 0.0f);
    if (!strcmp(c, "contour-drag")) { /* what a drag in the scalp panel's move mode does */
        uint32_t n, i;
        float du, dv, sc, ro;
        int r = 0;
        if (want(a, c, argc, 5)) return -1;
        du = F(1), dv = F(2), sc = F(3), ro = F(4), n = U(5);
        app_contour_drag_begin(a);
        for (i = 1; i <= n && !r; i++) {
            const float w = (float)i / (float)n;
            r = app_contour_drag_step(a, w * du, w * dv, 1.0f + w * (sc - 1.0f), w * ro);
            if (frame) frame(a, 0);
        }
        app_contour_drag_end(a);
        return r;
    }
    if (!strcmp(c, "outline") || !strcmp(c, "root-outline")) {
        float uv[128];
        int i;
        if (argc < 7 || (argc - 1) % 2) {
            app_status(a, "script: %s needs 3 to 64 (u, v) points", c);
            return -1;
        }
        for (i = 1; i < argc; i++) uv[i - 1] = F(i);
        if (!strcmp(c, "root-outline")) return app_create_root_from_outline(a, uv, (uint32_t)(argc - 1) / 2, 20.0f);
        return app_set_contour_from_outline(a, uv, (uint32_t)(argc - 1) / 2);
    }
    if (!strcmp(c, "depth")) { if (want(a, c, argc, 1)) return -1; a->depth_limit = U(1); render_invalidate(a); return 0; }
    if (!strcmp(c, "falloff")) { if (want(a, c, argc, 1)) return -1; a->falloff = F(1); return 0; }
    if (!strcmp(c, "whole")) return flag(a, &bad, argc, argv, &a->whole);
    if (!strcmp(c, "subdivide")) return want(a, c, argc, 1) ? -1 : app_subdivide(a, U(1), argc > 2 ? F(2) : a->sub_rho);
    if (!strcmp(c, "move")) return want(a, c, argc, 3) ? -1 : app_move(a, F(1), F(2), F(3));
    if (!strcmp(c, "scale")) return want(a, c, argc, 3) ? -1 : app_scale(a, F(1), F(2), F(3));
    if (!strcmp(c, "twist")) return want(a, c, argc, 1) ? -1 : app_twist(a, F(1));
    if (!strcmp(c, "curl")) return want(a, c, argc, 1) ? -1 : app_curl(a, F(1), argc > 2 ? F(2) : 0);
    if (!strcmp(c, "copy")) return app_copy(a);
    if (!strcmp(c, "paste")) return app_paste(a);
    if (!strcmp(c, "binder")) return app_set_binder(a);
    if (!strcmp(c, "bind")) return app_bind_to_binder(a);
    if (!strcmp(c, "release")) return app_release_binder(a);
    if (!strcmp(c, "collide")) return want(a, c, argc, 1) ? -1 : app_set_collision(a, U(1));
    if (!strcmp(c, "rename")) return want(a, c, argc, 1) ? -1 : app_rename(a, a->sel, argv[1]);
    if (!strcmp(c, "delete")) return app_delete(a);
    if (!strcmp(c, "brush")) {
        float from[2], to[2];
        int32_t tool;
        int depth;
        if (want(a, c, argc, 9)) return -1;
        if (!(tool = hair_brush_tool_from_name(argv[1]))) {
            app_status(a, "script: brush %s: no such tool (comb, length, cut, puff, smooth, clump, frizz)", argv[1]);
            return -1;
        }
        depth = !strcmp(argv[2], "leaves") ? -1 : (int)U(2);
        from[0] = F(5); from[1] = F(6); to[0] = F(7); to[1] = F(8);
        if (frame) frame(a, FRAME_VIEW); /* the view must be current */
        return app_brush_stroke(a, tool, depth, F(3), F(4), from, to, U(9));
    }
    if (!strcmp(c, "brush-mode")) return flag(a, &bad, argc, argv, &a->brush.on);
    if (!strcmp(c, "symmetry")) { /* on|off, or 1|0 as the other switches */
        if (argc == 2 && (!strcmp(argv[1], "on") || !strcmp(argv[1], "off"))) {
            a->symmetry = !strcmp(argv[1], "on");
            return 0;
        }
        return flag(a, &bad, argc, argv, &a->symmetry);
    }
    if (!strcmp(c, "root")) return want(a, c, argc, 3) ? -1 : app_create_root_at(a, F(1), F(2), F(3), argc > 4 ? F(4) : 20.0f);
    if (!strcmp(c, "brush-option")) { /* what the Brush panel sets */
        int32_t tool;
        if (want(a, c, argc, 2)) return -1;
        if (!strcmp(argv[1], "cut-line")) { a->brush.cut_line = B(2); return 0; }
        if (!strcmp(argv[1], "move-root")) { a->brush.move_root = B(2); return 0; }
        if (!strcmp(argv[1], "frizz")) { a->brush.frizz = F(2); return 0; }
        if (!strcmp(argv[1], "radius")) { a->brush.radius_px = F(2); return 0; }
        if (!strcmp(argv[1], "strength")) { a->brush.strength = F(2); return 0; }
        if (!strcmp(argv[1], "depth")) { a->brush.depth = !strcmp(argv[2], "leaves") ? -1 : (int)U(2); return 0; }
        if (!strcmp(argv[1], "tool") && (tool = hair_brush_tool_from_name(argv[2])) != 0) { a->brush.tool = tool; return 0; }
        app_status(a, "script: brush-option tool NAME | depth N|leaves | radius PX | strength S | cut-line 0|1 | move-root 0|1 | frizz CM");
        return -1;
    }
    if (!strcmp(c, "undo")) return app_undo(a);
    if (!strcmp(c, "redo")) return app_redo(a);
    if (!strcmp(c, "strands")) return want(a, c, argc, 2) ? -1 : app_configure_strands(a, U(1), U(2));
    if (!strcmp(c, "alpha")) { if (want(a, c, argc, 1)) return -1; a->rs.alpha = F(1); return 0; }
    if (!strcmp(c, "step")) { if (want(a, c, argc, 1)) return -1; a->rs.segment_step = U(1) > 0 ? (int)U(1) : 1; return 0; }
    if (!strcmp(c, "shadows")) return flag(a, &bad, argc, argv, &a->rs.shadows);
    if (!strcmp(c, "arrays")) {
        if (want(a, c, argc, 1)) return -1;
        a->rs.draw_path = B(1) ? DRAW_ARRAYS : DRAW_IMMEDIATE;
        return 0;
    }
    if (!strcmp(c, "path")) {
        const char *w = argc > 1 ? argv[1] : "";
        if (!strcmp(w, "immediate")) a->rs.draw_path = DRAW_IMMEDIATE;
        else if (!strcmp(w, "arrays")) a->rs.draw_path = DRAW_ARRAYS;
        else if (!strcmp(w, "buffers")) a->rs.draw_path = DRAW_BUFFERS;
        else { app_status(a, "script: path immediate|arrays|buffers"); return -1; }
        return 0;
    }
    if (!strcmp(c, "lod")) {
        if (want(a, c, argc, 1)) return -1;
        if (!strcmp(argv[1], "on") || !strcmp(argv[1], "off")) { a->lod.enabled = argv[1][1] == 'n'; return 0; }
        a->rs.lod_strands = (int)U(1); /* the Render panel's own "draw strands" */
        return 0;
    }
    if (!strcmp(c, "budget")) {
        if (want(a, c, argc, 1)) return -1;
        a->lod.budget_ms = F(1);
        if (!(a->lod.budget_ms >= 5 && a->lod.budget_ms <= 5000)) { app_status(a, "script: budget %s: expected 5..5000 ms", argv[1]); return -1; }
        return 0;
    }
    if (!strcmp(c, "view")) {
        static const char *const names[] = {"front", "left", "back", "right", "top"};
        int i;
        for (i = 0; i < 5; i++)
            if (argc > 1 && !strcmp(argv[1], names[i])) { app_view_preset(a, i); return 0; }
        app_status(a, "script: view front|back|left|right|top");
        return -1;
    }
    if (!strcmp(c, "frame")) {
        if (argc > 1 && !strcmp(argv[1], "selection")) { app_frame_selection(a); return a->sel.id ? 0 : -1; }
        if (argc > 1 && !strcmp(argv[1], "head")) { app_frame_head(a); return 0; }
        app_status(a, "script: frame selection|head");
        return -1;
    }
    if (!strcmp(c, "head")) {
        if (want(a, c, argc, 1)) return -1;
        if (!strcmp(argv[1], "builtin")) { int r = app_use_builtin_head(a); hair_scalp_set_default(a->ctx); app_after_change(a); return r; }
        if (!strcmp(argv[1], "demo")) return app_use_demo_head(a, NULL);
        return app_load_head(a, argv[1], argc > 2 ? F(2) : 1.0f, argc > 3 ? (int)U(3) : HAIR_MESH_Y_UP, argc > 4 ? B(4) : 1);
    }
    if (!strcmp(c, "window")) { /* a resize, as the window manager does it */
        if (want(a, c, argc, 2)) return -1;
        window_set_size((int)U(1), (int)U(2));
        if (frame) { frame(a, FRAME_UI); frame(a, FRAME_UI); }
        return 0;
    }
    if (!strcmp(c, "drag")) { /* drag X0 Y0 X1 Y1 FRAMES [BUTTON]: window pixels */
        float x0, y0, x1, y1;
        uint32_t n, i, button = 0;
        if (argc > 1 && !strcmp(argv[1], "selected")) { /* drag selected DX DY FRAMES */
            if (want(a, c, argc, 4)) return -1;
            if (frame) frame(a, FRAME_UI); /* the view's place in the window */
            if (selected_point_on_screen(a, &x0, &y0)) return -1;
            x1 = x0 + F(2);
            y1 = y0 + F(3);
            n = U(4);
        } else {
            if (want(a, c, argc, 5)) return -1;
            x0 = F(1); y0 = F(2); x1 = F(3); y1 = F(4); n = U(5);
            button = argc > 6 ? U(6) : 0;
        }
        if (n < 1 || n > 10000 || button > 2) { app_status(a, "script: drag needs 1..10000 frames and a button 0..2"); return -1; }
        input_push_pointer(INPUT_MOVE, 0, 0, x0, y0);
        if (frame) frame(a, FRAME_UI);
        input_push_pointer(INPUT_BUTTON, (int)button, INPUT_PRESS, x0, y0);
        if (frame) frame(a, FRAME_UI);
        drag_max_segments = drag_min_segments = 0;
        for (i = 1; i <= n; i++) {
            input_push_pointer(INPUT_MOVE, 0, 0, x0 + (x1 - x0) * (float)i / (float)n, y0 + (y1 - y0) * (float)i / (float)n);
            if (i == n && argc > 7) snprintf(a->pending_ui_shot, sizeof a->pending_ui_shot, "%s", argv[7]);
            if (frame) frame(a, FRAME_UI);
            if (a->stats.segments > drag_max_segments) drag_max_segments = a->stats.segments;
            if (a->stats.segments && (!drag_min_segments || a->stats.segments < drag_min_segments)) drag_min_segments = a->stats.segments;
        }
        input_push_pointer(INPUT_BUTTON, (int)button, INPUT_RELEASE, x1, y1);
        if (frame) frame(a, FRAME_UI);
        return 0;
    }
    if (!strcmp(c, "converge")) {
        int i;
        for (i = 0; i < 2000 && frame && !a->stats.converged; i++) frame(a, FRAME_UI);
        if (!a->stats.converged) { app_status(a, "converge: the view is still not the full model after 2000 frames"); return -1; }
        return 0;
    }
    if (!strcmp(c, "smooth")) return flag(a, &bad, argc, argv, &a->rs.smooth);
    if (!strcmp(c, "fill") && argc == 2) return flag(a, &bad, argc, argv, &a->rs.fill);
    if (!strcmp(c, "light") || !strcmp(c, "color") || !strcmp(c, "light_color") || !strcmp(c, "fill") || !strcmp(c, "fill_color")) {
        float *dst = !strcmp(c, "light") ? a->rs.light : !strcmp(c, "color") ? a->rs.color : !strcmp(c, "light_color") ? a->rs.light_color
                     : !strcmp(c, "fill") ? a->rs.fill_dir : a->rs.fill_color;
        if (want(a, c, argc, 3)) return -1;
        f[0] = F(1); f[1] = F(2); f[2] = F(3);
        memcpy(dst, f, sizeof f);
        if (!strcmp(c, "fill")) a->rs.fill = 1;
        return 0;
    }
    if (!strcmp(c, "show")) {
        int *dst = NULL;
        if (want(a, c, argc, 2)) return -1;
        if (!strcmp(argv[1], "hair")) dst = &a->rs.show_hair;
        else if (!strcmp(argv[1], "head")) dst = &a->rs.show_head;
        else if (!strcmp(argv[1], "skeletons")) dst = &a->rs.show_skeletons;
        else if (!strcmp(argv[1], "contours")) dst = &a->rs.show_contours;
        if (!dst) { app_status(a, "script: show hair|head|skeletons|contours"); return -1; }
        *dst = B(2) != 0;
        render_invalidate(a);
        return 0;
    }
    if (!strcmp(c, "camera")) {
        if (want(a, c, argc, 3)) return -1;
        a->cam.yaw = F(1); a->cam.pitch = F(2); a->cam.dist = F(3);
        return 0;
    }
    if (!strcmp(c, "frames")) {
        uint32_t i, n;
        if (want(a, c, argc, 1)) return -1;
        n = U(1);
        for (i = 0; i < n && frame; i++) frame(a, FRAME_UI);
        return 0;
    }
    if (!strcmp(c, "screenshot")) { /* the still view: the full model */
        int i;
        if (want(a, c, argc, 1)) return -1;
        for (i = 0; frame && i < 2000; i++) {
            frame(a, FRAME_VIEW);
            if (a->stats.converged) break;
        }
        return render_screenshot(a, argv[1]);
    }
    if (!strcmp(c, "screenshot-ui")) { /* the whole window with its panels */
        int i;
        if (want(a, c, argc, 1)) return -1;
        for (i = 0; frame && i < 2000 && !a->stats.converged; i++) frame(a, FRAME_UI);
        snprintf(a->pending_ui_shot, sizeof a->pending_ui_shot, "%s", argv[1]);
        if (frame) frame(a, FRAME_UI);
        return a->pending_ui_shot[0] ? -1 : 0;
    }
    if (!strcmp(c, "density")) {
        static const char *const curves[HAIR_FALLOFF_COUNT] = {"smooth", "linear", "sphere", "sharp", "constant"};
        if (argc == 2 && !strcmp(argv[1], "clear")) return app_density_clear(a);
        if (argc == 3 && !strcmp(argv[1], "falloff")) {
            int k;
            for (k = 0; k < HAIR_FALLOFF_COUNT; k++)
                if (!strcmp(argv[2], curves[k])) { a->density.falloff = k; return 0; }
            app_status(a, "density falloff: '%s' is not smooth, linear, sphere, sharp or constant", argv[2]);
            return -1;
        }
        if (want(a, c, argc, 8)) return -1;
        a->density.radius = F(1);
        a->density.value = F(2);
        a->density.strength = F(3);
        return app_density_stroke(a, F(4), F(5), F(6), F(7), U(8));
    }
    if (!strcmp(c, "parting")) {
        const char *w = argc > 1 ? argv[1] : "";
        if (!strcmp(w, "add")) {
            float uv[2 * HAIR_MAX_PARTING_POINTS];
            int i, n = argc - 2;
            if (n < 4 || n % 2 || n > 2 * HAIR_MAX_PARTING_POINTS) {
                app_status(a, "parting add: give U V pairs, 2..%d points", HAIR_MAX_PARTING_POINTS);
                return -1;
            }
            for (i = 0; i < n; i++) uv[i] = F(2 + i);
            return app_parting_add(a, uv, (uint32_t)n / 2);
        }
        if (!strcmp(w, "remove")) {
            if (want(a, c, argc, 2)) return -1;
            if (U(2) < 1) { app_status(a, "parting remove: partings are numbered from 1"); return -1; }
            return app_parting_remove(a, U(2) - 1);
        }
        if (!strcmp(w, "move")) {
            if (want(a, c, argc, 5)) return -1;
            if (U(2) < 1) { app_status(a, "parting move: partings are numbered from 1"); return -1; }
            return app_parting_move_point(a, U(2) - 1, U(3), F(4), F(5));
        }
        app_status(a, "script: parting add|remove|move");
        return -1;
    }
    if (!strcmp(c, "scalp")) {
        static const char *const tools[SCALP_MODE_COUNT] = {"select", "move", "root", "outline", "density", "parting"};
        int k;
        if (want(a, c, argc, 1)) return -1;
        for (k = 0; k < SCALP_MODE_COUNT; k++)
            if (!strcmp(argv[1], tools[k])) { a->scalp_tool = k; return 0; }
        app_status(a, "script: scalp select|move|root|outline|density|parting");
        return -1;
    }
    if (!strcmp(c, "expect") && argc > 1 && !strcmp(argv[1], "contour")) {
        hair_scalp_contour sc;
        float u, v;
        if (want(a, c, argc, 3)) return -1;
        u = F(2), v = F(3);
        sc.struct_size = sizeof sc;
        if (!a->sel.id || hair_cluster_get_scalp_contour(a->ctx, a->sel, &sc) != HAIR_OK) { app_status(a, "expect contour: nothing selected"); return -1; }
        if (fabsf(sc.center[0] - u) > 1e-3f || fabsf(sc.center[1] - v) > 1e-3f) {
            app_status(a, "expect contour %g %g: the centre is at (%g, %g)", u, v, sc.center[0], sc.center[1]);
            return -1;
        }
        return 0;
    }
    if (!strcmp(c, "expect")) {
        long want_v, got;
        hair_model_stats st;
        if (want(a, c, argc, 2)) return -1;
        want_v = (long)U(2);
        st.struct_size = sizeof st;
        hair_model_get_stats(a->ctx, &st);
        if (!strcmp(argv[1], "modified")) got = a->modified;
        else if (!strcmp(argv[1], "clusters")) got = (long)st.clusters;
        else if (!strcmp(argv[1], "selected")) got = a->sel.id != 0;
        else if (!strcmp(argv[1], "reference")) got = (long)a->ref_strands;
        else if (!strcmp(argv[1], "picked")) got = (long)a->picked_n;
        else if (!strcmp(argv[1], "fitting")) got = app_fit_active(a);
        else if (!strcmp(argv[1], "fitted")) got = (long)a->fit_error_count;
        else if (!strcmp(argv[1], "strands")) { update_pool_run(a->pool, a->ctx); hair_model_get_stats(a->ctx, &st); got = (long)st.owned_strands; }
        else if (!strcmp(argv[1], "partings")) got = (long)hair_parting_count(a->ctx);
        else if (!strcmp(argv[1], "density")) got = hair_density_is_set(a->ctx);
        else if (!strcmp(argv[1], "undo")) {
            hair_undo_state us;
            hair_undo_get_state(a->ctx, &us);
            got = (long)us.undo_steps;
        }
        else if (!strcmp(argv[1], "converged")) got = a->stats.converged;
        else if (!strcmp(argv[1], "full")) got = a->stats.converged && a->stats.shown_segments == a->stats.full_segments;
        else if (!strcmp(argv[1], "panels-inside")) got = layout_inside_window(a);
        else if (!strcmp(argv[1], "interactive-lod")) /* the last drag drew fewer segments than the full model, every frame */
            got = drag_max_segments > 0 && drag_max_segments < a->stats.full_segments;
        else if (!strcmp(argv[1], "scalp-on-head")) got = scalp_on_head(a);
        else if (!strcmp(argv[1], "head-vertices")) {
            hair_mesh_info mi;
            hair_mesh_get_info(a->head, &mi);
            got = (long)mi.vertex_count;
        }
        else {
            app_status(a, "script: expect modified|clusters|selected|reference|picked|undo|contour|fitting|fitted|strands|partings|density|converged|full|panels-inside|interactive-lod|scalp-on-head|head-vertices");
            return -1;
        }
        if (got != want_v) { app_status(a, "expect %s %ld: got %ld", argv[1], want_v, got); return -1; }
        return 0;
    }
    if (!strcmp(c, "autosave")) { /* what the 15-second timer does, now, into DIR */
        if (want(a, c, argc, 1)) return -1;
        files_recovery_path(a, argv[1]);
        a->autosave = 1;
        a->last_autosave = -1e9;
        files_autosave(a, app_now());
        a->autosave = 0;
        if (!files_recovery_available(a)) { app_status(a, "autosave: no recovery file written (nothing modified?)"); return -1; }
        return 0;
    }
    if (!strcmp(c, "recover")) { /* what "Recover" in the start-up dialog does */
        if (want(a, c, argc, 1)) return -1;
        files_recovery_path(a, argv[1]);
        if (!files_recovery_available(a)) { app_status(a, "recover: no recovery file in %s", argv[1]); return -1; }
        return files_recover(a);
    }
    if (!strcmp(c, "echo")) { app_status(a, "%s", line + 5 <= line + strlen(line) ? line + 5 : ""); return 0; }
    if (!strcmp(c, "quit")) return 1;
    app_status(a, "script: unknown command '%s'", c);
    return -1;
#undef F
#undef U
#undef B
}

/* Runs every line; stops at the first failing one (its number and the
 * reason on stderr). Returns 0 or -1. */
int script_run_file(app *a, const char *path, void (*frame)(app *, int))
{
    FILE *f = fopen(path, "r");
    char line[1024];
    int n = 0, r;
    if (!f) {
        fprintf(stderr, "hair-demo: cannot open script %s\n", path);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        n++;
        r = script_exec_line(a, line, frame);
        if (r < 0) {
            fprintf(stderr, "hair-demo: %s:%d: %s\n", path, n, a->status);
            fclose(f);
            return -1;
        }
        if (r > 0) break;
    }
    fclose(f);
    return 0;
}
