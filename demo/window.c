/*
 * The demo's window: GLFW with an OpenGL 2.1 context through libepoxy.
 * Its key, character, mouse-button, wheel and cursor callbacks only queue
 * events (input_queue.c feeds them to ImGui one transition a frame); focus
 * and cursor-enter go on to ImGui's GLFW backend, which is initialised
 * without callbacks of its own. Closing the window with unsaved changes
 * asks first (ui_files.c).
 */
#define GLFW_INCLUDE_NONE
#include "app.h"
#include "imgui_c.h"

#include <GLFW/glfw3.h>
#include <epoxy/gl.h>
#include <stdio.h>

static GLFWwindow *g_window;
static int g_close_requested;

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
    input_event e = {0};
    (void)w;
    (void)scancode;
    e.type = INPUT_KEY;
    e.code = key;
    e.action = action;
    e.mods = mods;
    input_queue_push(&e);
}

static void on_char(GLFWwindow *w, unsigned int c)
{
    input_event e = {0};
    (void)w;
    e.type = INPUT_CHAR;
    e.ch = c;
    input_queue_push(&e);
}

static void on_button(GLFWwindow *w, int button, int action, int mods)
{
    input_event e = {0};
    double x, y;
    glfwGetCursorPos(w, &x, &y);
    e.type = INPUT_BUTTON;
    e.code = button;
    e.action = action;
    e.mods = mods;
    e.x = (float)x;
    e.y = (float)y;
    input_queue_push(&e);
}

/* A wheel (dx, dy) or a cursor position (x, y) event. */
static void push_xy(int type, double x, double y)
{
    input_event e = {0};
    e.type = type;
    e.x = (float)x;
    e.y = (float)y;
    input_queue_push(&e);
}

static void on_scroll(GLFWwindow *w, double dx, double dy)
{
    (void)w;
    push_xy(INPUT_SCROLL, dx, dy);
}

static void on_cursor(GLFWwindow *w, double x, double y)
{
    (void)w;
    push_xy(INPUT_MOVE, x, y);
}

static void on_focus(GLFWwindow *w, int focused)
{
    ImGui_ImplGlfw_WindowFocusCallback(w, focused);
}

static void on_enter(GLFWwindow *w, int entered)
{
    ImGui_ImplGlfw_CursorEnterCallback(w, entered);
}

int window_open(app *a, int width, int height, int resizable, int x, int y)
{
    if (!glfwInit()) {
        fprintf(stderr, "hair-demo: cannot initialise GLFW (is there a display? headless runs need xvfb-run)\n");
        return -1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_RESIZABLE, resizable ? GLFW_TRUE : GLFW_FALSE);
    g_window = glfwCreateWindow(width, height, "libhair sculpting demo", NULL, NULL);
    if (!g_window) {
        fprintf(stderr, "hair-demo: cannot open an OpenGL 2.1 window\n");
        glfwTerminate();
        return -1;
    }
    if (x >= 0 && y >= 0) glfwSetWindowPos(g_window, x, y);
    glfwMakeContextCurrent(g_window);
    glfwSwapInterval(a->headless ? 0 : 1);
    glfwSetWindowUserPointer(g_window, a);
    glfwSetWindowCloseCallback(g_window, on_close);
    glfwSetKeyCallback(g_window, on_key);
    glfwSetCharCallback(g_window, on_char);
    glfwSetMouseButtonCallback(g_window, on_button);
    glfwSetScrollCallback(g_window, on_scroll);
    glfwSetCursorPosCallback(g_window, on_cursor);
    glfwSetWindowFocusCallback(g_window, on_focus);
    glfwSetCursorEnterCallback(g_window, on_enter);
    igCreateContext(NULL);
    igStyleColorsDark(NULL);
    ImGui_ImplGlfw_InitForOpenGL(g_window, false); /* our callbacks above feed it */
    ImGui_ImplOpenGL2_Init();
    window_sizes(a);
    return 0;
}

void window_close(void)
{
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    igDestroyContext(NULL);
    glfwDestroyWindow(g_window);
    glfwTerminate();
    g_window = NULL;
}

/* The framebuffer's and the window's sizes into a. */
void window_sizes(app *a)
{
    glfwGetFramebufferSize(g_window, &a->width, &a->height);
    glfwGetWindowSize(g_window, &a->win_w, &a->win_h);
    a->fb_scale = a->win_w > 0 ? (float)a->width / (float)a->win_w : 1.0f;
}

/* Events since the last frame; waiting up to `wait` seconds for one when
 * the demo has nothing to draw (a still view, converged), so an idle demo
 * costs no CPU. */
void window_poll(double wait)
{
    if (wait > 0) glfwWaitEventsTimeout(wait);
    else glfwPollEvents();
}

void window_begin_ui(app *a, void (*shortcut)(app *, int, int))
{
    ImGui_ImplOpenGL2_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    input_queue_apply(a, shortcut);
    igNewFrame();
}

void window_end_ui(void)
{
    igRender();
    ImGui_ImplOpenGL2_RenderDrawData(igGetDrawData());
}

void window_swap(void)
{
    glfwSwapBuffers(g_window);
}

int window_should_close(void)
{
    return glfwWindowShouldClose(g_window);
}

int window_take_close_request(void)
{
    int r = g_close_requested;
    g_close_requested = 0;
    return r;
}

int window_focused(void)
{
    return glfwGetWindowAttrib(g_window, GLFW_FOCUSED);
}

void window_set_size(int w, int h)
{
    glfwSetWindowSize(g_window, w, h);
}

void window_set_pos(int x, int y)
{
    glfwSetWindowPos(g_window, x, y);
}

void window_get_geometry(int *x, int *y, int *w, int *h)
{
    glfwGetWindowPos(g_window, x, y);
    glfwGetWindowSize(g_window, w, h);
}

double window_time(void)
{
    return glfwGetTime();
}
