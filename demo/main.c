/*
 * hair-demo: the sculpting application of libhair (demo/README.md; paper §5
 * editing, §6 rendering). GLFW window with an OpenGL 2.1 context through
 * libepoxy (window.c), Dear ImGui panels through a C API with cimgui's
 * names, the OpenGL 2 renderer of render_gl.c, one frame in frame.c. This
 * file: arguments, start-up, the frame loop, shut-down.
 *
 *   hair-demo [MODEL]                         interactive (MODEL: a model file; default the built-in style)
 *   hair-demo --script FILE [--screenshot OUT.exr|OUT.png] [--frames N] [--size WxH]
 *   hair-demo --bench [paper|drag] [--bench-frames N] [--bench-strands N]   frames per second (JSON lines)
 */
#define _POSIX_C_SOURCE 200809L
#include "app.h"
#include "devices.h"
#include "imgui_c.h"
#include "ui.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct options {
    const char *script, *screenshot, *model, *state_dir, *probe, *bench_kind;
    int frames, width, height, size_given, bench, bench_frames, bench_strands, autosave, devices, slow_frames_ms;
} options;

static void usage(void)
{
    fprintf(stderr,
            "usage: hair-demo [MODEL] [--size WxH] [--state-dir DIR] [--no-autosave] [--no-devices]\n"
            "       hair-demo --script FILE [--screenshot OUT.exr|OUT.png] [--frames N] [--size WxH]\n"
            "       hair-demo --bench [paper|drag] [--bench-frames N] [--bench-strands N (paper: default 5000; 40000 is 1.2 M segments)]\n"
            "test hooks: --ui-probe FILE (widget rectangles and state, each frame), --slow-frames MS (each frame at least this long)\n");
}

static int parse(int argc, char **argv, options *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->width = 1280;
    o->height = 800;
    o->bench_frames = 0;
    o->bench_strands = 5000;
    o->autosave = 1;
    o->devices = 1;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--script") && v) o->script = argv[++i];
        else if (!strcmp(a, "--screenshot") && v) o->screenshot = argv[++i];
        else if (!strcmp(a, "--frames") && v) o->frames = atoi(argv[++i]);
        else if (!strcmp(a, "--state-dir") && v) o->state_dir = argv[++i];
        else if (!strcmp(a, "--no-autosave")) o->autosave = 0;
        else if (!strcmp(a, "--no-devices")) o->devices = 0; /* no 3D mouse or pen tablet is looked for */
        else if (!strcmp(a, "--ui-probe") && v) o->probe = argv[++i];
        else if (!strcmp(a, "--slow-frames") && v) o->slow_frames_ms = atoi(argv[++i]);
        else if (!strcmp(a, "--bench")) {
            o->bench = 1;
            if (v && (!strcmp(v, "paper") || !strcmp(v, "drag"))) o->bench_kind = argv[++i];
        } else if (!strcmp(a, "--bench-frames") && v) o->bench_frames = atoi(argv[++i]);
        else if (!strcmp(a, "--bench-strands") && v) {
            o->bench_strands = atoi(argv[++i]);
            if (o->bench_strands < 1 || o->bench_strands > 50000) {
                fprintf(stderr, "hair-demo: --bench-strands %s: expected 1..50000\n", v);
                return -1;
            }
        }
        else if (!strcmp(a, "--size") && v) {
            if (sscanf(v, "%dx%d", &o->width, &o->height) != 2 || o->width < 16 || o->height < 16 || o->width > 8192 || o->height > 8192) {
                fprintf(stderr, "hair-demo: --size %s: expected WxH, 16..8192\n", v);
                return -1;
            }
            o->size_given = 1;
            i++;
        } else if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage();
            exit(0);
        } else if (a[0] != '-' && !o->model) o->model = a;
        else {
            fprintf(stderr, "hair-demo: unknown or incomplete option '%s'\n", a);
            usage();
            return -1;
        }
    }
    if (!o->bench_kind) o->bench_kind = "paper";
    if (o->slow_frames_ms < 0 || o->slow_frames_ms > 10000) {
        fprintf(stderr, "hair-demo: --slow-frames %d: expected 0..10000 ms\n", o->slow_frames_ms);
        return -1;
    }
    return 0;
}

/* A frame that takes at least ms (the Xvfb tests' slow frames: a key
 * pressed and released within one of them must still count). */
static void slow_frame(app *a, int mode, int ms)
{
    double t0 = app_now();
    run_frame(a, mode);
    while (ms > 0 && (app_now() - t0) * 1e3 < ms) {
        struct timespec ts = {0, 5000000};
        nanosleep(&ts, NULL);
    }
}

int main(int argc, char **argv)
{
    options o;
    app a;
    int status = 0, i;
    if (parse(argc, argv, &o)) return 2;
    if (o.bench && !strcmp(o.bench_kind, "paper") && !o.size_given) o.width = o.height = 512; /* the paper's window */
    else if (o.script && !o.size_given) o.width = o.height = 512;
    if (app_init(&a, 0)) return 1;
    app_use_demo_head(&a, argv[0]);
    a.headless = o.script || o.bench;
    a.autosave = !a.headless && o.autosave;
    input_queue_synthetic_only(a.headless);
    if (window_open(&a, o.width, o.height, 1, -1, -1)) return 1;
    if (devices_start(&a, !a.headless && o.devices) || render_init(&a)) {
        fprintf(stderr, "hair-demo: out of memory\n");
        return 1;
    }
    ui_probe_open(o.probe);
    demo_imgui_set_ini(NULL); /* the layout is ours (layout.c), not imgui.ini's */
    /* headless runs draw each change whole, as the paper's renderer did:
     * their pictures do not depend on the machine's speed */
    if (a.headless) a.lod.enabled = 0;
    if (o.model ? files_open(&a, o.model) : app_load_builtin(&a, HAIR_STYLE_DEFAULT)) {
        fprintf(stderr, "hair-demo: %s\n", a.status);
        if (o.model) app_load_builtin(&a, HAIR_STYLE_DEFAULT);
    }
    if (!a.headless) {
        files_recovery_path(&a, o.state_dir);
        prefs_path_beside(&a, a.recovery);
        prefs_load(&a);
        if (a.window_rect[2] >= 16 && a.window_rect[3] >= 16 && !o.size_given) { /* where the artist left it */
            window_set_size(a.window_rect[2], a.window_rect[3]);
            window_set_pos(a.window_rect[0], a.window_rect[1]);
        }
        a.recovery_offered = files_recovery_available(&a);
        a.last_autosave = app_now();
    }
    if (o.bench) {
        if (!strcmp(o.bench_kind, "drag")) bench_drag(&a, o.bench_frames ? o.bench_frames : 40);
        else bench_paper(&a, o.bench_frames ? o.bench_frames : 40, o.bench_strands);
    } else if (a.headless) {
        if (script_run_file(&a, o.script, run_frame)) status = 1;
        for (i = 0; i < o.frames && !status; i++) run_frame(&a, FRAME_UI);
        if (!status && o.screenshot) {
            run_frame(&a, FRAME_VIEW);
            if (render_screenshot(&a, o.screenshot)) status = 1;
        }
    } else {
        for (i = 0; !frame_quit_requested() && !(window_should_close() && !a.modified); i++) {
            slow_frame(&a, FRAME_UI, o.slow_frames_ms);
            if (o.frames && i + 1 >= o.frames) break;
        }
        if (!a.modified) files_discard_recovery(&a);
        view_prefs_frame(&a, app_now());
        if (a.prefs_changed && a.devices && a.devices->prefs_path[0]) prefs_save(&a);
    }
    devices_stop(&a);
    render_shutdown(&a);
    window_close();
    app_fit_cancel(&a); /* a fit still running, and its errors */
    app_fit_forget(&a);
    app_shutdown(&a);
    return status;
}
