/*
 * hair-demo: the sculpting application of libhair (demo/README.md; paper §5
 * editing, §6 rendering). GLFW window with an OpenGL 2.1 context through
 * libepoxy, Dear ImGui panels through a C API with cimgui's names, the
 * OpenGL 2 renderer of render_gl.c. This file: arguments, start-up, the
 * frame loop, the benchmark, shut-down.
 *
 *   hair-demo [MODEL]                         interactive (MODEL: a model file; default the built-in style)
 *   hair-demo --script FILE [--screenshot OUT.exr|OUT.png] [--frames N] [--size WxH]
 *   hair-demo --bench [--bench-frames N] [--bench-strands N]   frames per second at the paper's setting (JSON lines)
 */
#define _POSIX_C_SOURCE 200809L
#define GLFW_INCLUDE_NONE
#include "app.h"
#include "devices.h"
#include "imgui_c.h"
#include "../common/timing.h"

#include <GLFW/glfw3.h>
#include <epoxy/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct options {
    const char *script, *screenshot, *model, *state_dir;
    int frames, width, height, bench, bench_frames, bench_strands, autosave, devices;
} options;

static GLFWwindow *g_window;
static int g_close_requested;

static void usage(void)
{
    fprintf(stderr,
            "usage: hair-demo [MODEL] [--size WxH] [--state-dir DIR] [--no-autosave] [--no-devices]\n"
            "       hair-demo --script FILE [--screenshot OUT.exr|OUT.png] [--frames N] [--size WxH]\n"
            "       hair-demo --bench [--bench-frames N] [--bench-strands N (default 5000; 40000 is 1.2 M segments)]\n");
}

static int parse(int argc, char **argv, options *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->width = 1280;
    o->height = 800;
    o->bench_frames = 40;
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
        else if (!strcmp(a, "--bench")) o->bench = 1;
        else if (!strcmp(a, "--bench-frames") && v) o->bench_frames = atoi(argv[++i]);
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
    if (o->bench_frames < 3) o->bench_frames = 3;
    return 0;
}

static void on_close(GLFWwindow *w)
{
    app *a = glfwGetWindowUserPointer(w);
    if (a && a->modified) {
        glfwSetWindowShouldClose(w, GLFW_FALSE);
        g_close_requested = 1; /* ui_files asks: save, discard or cancel */
    }
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    app *a = glfwGetWindowUserPointer(w);
    (void)scancode;
    if (a && (action == GLFW_PRESS || action == GLFW_REPEAT)) ui_keys(a, key, mods);
}

static void on_scroll(GLFWwindow *w, double dx, double dy)
{
    app *a = glfwGetWindowUserPointer(w);
    (void)dx;
    if (a && !igIsWindowHovered(ImGuiHoveredFlags_AnyWindow)) camera_zoom(&a->cam, (float)dy);
}

/* One frame. mode 0: the whole window with the panels, swapped; mode 1:
 * the 3D view only, left in the back buffer for a screenshot. */
static int g_quit;
static void frame(app *a, int mode)
{
    static double last_ui_frame;
    double t0 = app_now(), t1;
    glfwPollEvents();
    glfwGetFramebufferSize(g_window, &a->width, &a->height);
    if (a->width < 1 || a->height < 1) return;
    app_fit_frame(a); /* an import as editable hair: this frame's slice */
    render_prepare(a);
    render_draw(a, a->width, a->height);
    if (a->pending_shot[0]) { /* the back buffer holds the 3D view alone */
        render_screenshot(a, a->pending_shot);
        a->pending_shot[0] = 0;
    }
    t1 = app_now();
    if (mode == 0) {
        ImGui_ImplOpenGL2_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        igNewFrame();
        devices_frame(a, t0, last_ui_frame > 0 ? t0 - last_ui_frame : 0, glfwGetWindowAttrib(g_window, GLFW_FOCUSED));
        last_ui_frame = t0;
        ui_viewport_input(a);
        ui_tree(a);
        ui_tools(a);
        ui_render(a);
        ui_scalp(a);
        ui_brush(a);
        ui_devices(a);
        if (ui_files(a, g_close_requested)) g_quit = 1; /* last: its modals stay on top */
        g_close_requested = 0;
        igRender();
        ImGui_ImplOpenGL2_RenderDrawData(igGetDrawData());
        if (a->pending_ui_shot[0]) {
            render_screenshot(a, a->pending_ui_shot);
            a->pending_ui_shot[0] = 0;
        }
        glfwSwapBuffers(g_window);
        a->stats.ui = (app_now() - t1) * 1e3;
        files_autosave(a, app_now());
    }
    a->stats.frame = (app_now() - t0) * 1e3;
}

/* The paper's interactive setting (§6, Table 1): 5,000 strands x 30
 * segments, alpha 0.5, 512 x 512, antialiased lines, shadows on. Editing:
 * every frame a drag step twists a root cluster (so the update, the
 * shadow maps, shading and ordering all redo their work) and the camera
 * turns a little; view: the camera turns only (update and shadows cached). */
static void bench(app *a, int frames, int strands)
{
    static const char *modes[] = {"editing", "view"};
    double *st[6];
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    int m, path, f, i;
    app_configure_strands(a, (uint32_t)strands, 30);
    a->rs.alpha = 0.5f;
    a->rs.smooth = 1;
    a->rs.show_skeletons = a->rs.show_contours = 0;
    a->sel.id = 0;
    for (i = 0; i < 6; i++) st[i] = malloc(sizeof(double) * (size_t)frames);
    for (path = 0; path < 2; path++)
        for (m = 0; m < 2; m++) {
            a->rs.vertex_arrays = path;
            app_select_root(a, 3);
            if (m == 0) app_edit_begin(a);
            for (f = -3; f < frames; f++) {
                if (m == 0) hair_edit_twist(a->ctx, 0.02f * (float)(f + 4));
                a->cam.yaw += 0.01f;
                frame(a, 1);
                glfwSwapBuffers(g_window);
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
                       modes[m], path ? "vertex_arrays" : "immediate", strands, a->stats.segments, a->width, a->height, frames, 1000.0 / fr, fr, mn,
                       update_pool_threads(a->pool), timing_median(st[0], frames), timing_median(st[1], frames), timing_median(st[2], frames), timing_median(st[3], frames), timing_median(st[4], frames),
                       paper, renderer ? renderer : "?");
                fflush(stdout);
            }
        }
    for (i = 0; i < 6; i++) free(st[i]);
}

int main(int argc, char **argv)
{
    options o;
    app a;
    int status = 0, i;
    if (parse(argc, argv, &o)) return 2;
    if (o.script || o.bench) {
        if (o.width == 1280 && o.height == 800) o.width = o.height = 512;
    }
    if (app_init(&a, 0)) return 1;
    a.headless = o.script || o.bench;
    a.autosave = !a.headless && o.autosave;
    a.width = o.width;
    a.height = o.height;
    if (!glfwInit()) {
        fprintf(stderr, "hair-demo: cannot initialise GLFW (is there a display? headless runs need xvfb-run)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_RESIZABLE, a.headless ? GLFW_FALSE : GLFW_TRUE);
    g_window = glfwCreateWindow(o.width, o.height, "libhair sculpting demo", NULL, NULL);
    if (!g_window) {
        fprintf(stderr, "hair-demo: cannot open an OpenGL 2.1 window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(g_window);
    glfwSwapInterval(a.headless ? 0 : 1);
    glfwSetWindowUserPointer(g_window, &a);
    glfwSetWindowCloseCallback(g_window, on_close);
    glfwSetKeyCallback(g_window, on_key);
    glfwSetScrollCallback(g_window, on_scroll);
    igCreateContext(NULL);
    igStyleColorsDark(NULL);
    ImGui_ImplGlfw_InitForOpenGL(g_window, true); /* chains the callbacks above */
    ImGui_ImplOpenGL2_Init();
    if (devices_start(&a, !a.headless && o.devices) || render_init(&a)) {
        fprintf(stderr, "hair-demo: out of memory\n");
        return 1;
    }
    if (o.model ? files_open(&a, o.model) : app_load_builtin(&a, HAIR_STYLE_DEFAULT)) {
        fprintf(stderr, "hair-demo: %s\n", a.status);
        if (o.model) app_load_builtin(&a, HAIR_STYLE_DEFAULT);
    }
    demo_imgui_set_ini(NULL);
    if (!a.headless) {
        static char ini[APP_PATH_MAX + 16];
        files_recovery_path(&a, o.state_dir);
        snprintf(ini, sizeof ini, "%s", a.recovery);
        if (strrchr(ini, '/')) strcpy(strrchr(ini, '/') + 1, "imgui.ini");
        demo_imgui_set_ini(ini);
        prefs_path_beside(&a, a.recovery);
        prefs_load(&a);
        a.recovery_offered = files_recovery_available(&a);
        a.last_autosave = app_now();
    }
    if (o.bench) {
        bench(&a, o.bench_frames, o.bench_strands);
    } else if (a.headless) {
        if (script_run_file(&a, o.script, frame)) status = 1;
        for (i = 0; i < o.frames && !status; i++) frame(&a, 0);
        if (!status && o.screenshot) {
            frame(&a, 1);
            if (render_screenshot(&a, o.screenshot)) status = 1;
        }
    } else {
        for (i = 0; !g_quit && !(glfwWindowShouldClose(g_window) && !a.modified); i++) {
            frame(&a, 0);
            if (o.frames && i + 1 >= o.frames) break;
        }
        if (!a.modified) files_discard_recovery(&a);
    }
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    igDestroyContext(NULL);
    devices_stop(&a);
    render_shutdown(&a);
    glfwDestroyWindow(g_window);
    glfwTerminate();
    app_fit_cancel(&a); /* a fit still running, and its errors */
    app_fit_forget(&a);
    app_shutdown(&a);
    return status;
}
