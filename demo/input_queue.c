/*
 * No lost input: the window's key, character, mouse-button, wheel and
 * cursor events are queued as they come (window.c's GLFW callbacks), and
 * before each ImGui frame the queue is fed to ImGui in order, at most one
 * transition (press or release) per button and per key that ImGui reads
 * as key state (Enter, Backspace, the arrows...) a frame, the rest kept
 * for the next frames. Dear ImGui 1.86 reads key state once a frame
 * (io.KeysDown), so without this a quick Enter tap that is pressed and
 * released within one slow frame never happens. A press is applied with
 * the cursor where it was when it happened. Key presses (and repeats)
 * also go to the demo's shortcuts when they are applied, so a shortcut
 * sees the same order of events as the panels. Scripts and the bench push
 * events here too (a scripted drag goes the way a real one does).
 */
#include "app.h"
#include "imgui_c.h"

#include <float.h>
#include <string.h>

#define QUEUE_CAP 1024
#define KEYS 512
#define BUTTONS 8

static input_event queue[QUEUE_CAP];
static unsigned head, count, pushed;
static unsigned char key_down[KEYS], button_down[BUTTONS];
/* where the last applied event had the cursor; synthetic: pushed by a
 * script or the bench, whose cursor is not the window system's */
static float pos_x, pos_y;
static int pos_valid, pos_synthetic;
static int synthetic_only; /* headless: the window system's cursor is not the artist's */

static input_event *at(unsigned i)
{
    return &queue[(head + i) % QUEUE_CAP];
}

void input_queue_push(const input_event *e)
{
    pushed++;
    if (e->type == INPUT_MOVE && count && at(count - 1)->type == INPUT_MOVE) {
        *at(count - 1) = *e; /* consecutive moves: only the last matters */
        return;
    }
    if (count == QUEUE_CAP) { /* a stalled app: drop the oldest move, else the oldest event */
        unsigned i;
        for (i = 0; i < count && at(i)->type != INPUT_MOVE; i++) {}
        if (i == count) i = 0;
        for (; i + 1 < count; i++) *at(i) = *at(i + 1);
        count--;
    }
    *at(count) = *e;
    count++;
}

void input_push_pointer(int type, int button, int action, float x, float y)
{
    input_event e;
    memset(&e, 0, sizeof e);
    e.type = type;
    e.code = button;
    e.action = action;
    e.x = x;
    e.y = y;
    e.synthetic = 1;
    input_queue_push(&e);
}

unsigned input_queue_pending(void)
{
    return count;
}

unsigned input_queue_serial(void)
{
    return pushed;
}

int input_key_down(int key)
{
    return key >= 0 && key < KEYS && key_down[key];
}

/* GLFW's modifier keys (GLFW/glfw3.h), kept here so this file needs no
 * GLFW header. */
#define KEY_LEFT_SHIFT 340
#define KEY_LEFT_CONTROL 341
#define KEY_LEFT_ALT 342
#define KEY_LEFT_SUPER 343
#define KEY_RIGHT_SHIFT 344
#define KEY_RIGHT_CONTROL 345
#define KEY_RIGHT_ALT 346
#define KEY_RIGHT_SUPER 347

/* The keys ImGui 1.86 reads as key state (its GLFW backend's io.KeyMap:
 * editing and navigation keys, Ctrl+A/C/V/X/Y/Z) and the modifiers: a
 * second transition of one of these waits for the next frame. Other keys
 * reach ImGui as characters, queued by ImGui itself, so their presses and
 * releases need not wait (typing stays as fast as the frames allow). */
static int read_as_state(int key)
{
    switch (key) {
    case 32: case 65: case 67: case 86: case 88: case 89: case 90:   /* space, A C V X Y Z */
    case 256: case 257: case 258: case 259: case 260: case 261:      /* escape enter tab backspace insert delete */
    case 262: case 263: case 264: case 265: case 266: case 267: case 268: case 269: /* arrows, page up/down, home, end */
    case 335:                                                        /* keypad enter */
        return 1;
    default:
        return key >= KEY_LEFT_SHIFT && key <= KEY_RIGHT_SUPER;
    }
}

static void set_modifiers(void)
{
    demo_imgui_set_modifiers(key_down[KEY_LEFT_CONTROL] || key_down[KEY_RIGHT_CONTROL], key_down[KEY_LEFT_SHIFT] || key_down[KEY_RIGHT_SHIFT],
                             key_down[KEY_LEFT_ALT] || key_down[KEY_RIGHT_ALT], key_down[KEY_LEFT_SUPER] || key_down[KEY_RIGHT_SUPER]);
}

void input_queue_apply(app *a, void (*shortcut)(app *, int key, int mods))
{
    unsigned char key_moved[KEYS], button_moved[BUTTONS];
    int b, typed = 0;
    memset(key_moved, 0, sizeof key_moved);
    memset(button_moved, 0, sizeof button_moved);
    while (count) {
        input_event *e = at(0);
        if (e->type == INPUT_KEY && e->code >= 0 && e->code < KEYS) {
            if (e->action != INPUT_REPEAT) {
                int down = e->action == INPUT_PRESS;
                if (key_moved[e->code] && down != key_down[e->code] && read_as_state(e->code)) break; /* its second transition: next frame */
                key_moved[e->code] = 1;
                key_down[e->code] = (unsigned char)down;
                demo_imgui_set_key(e->code, down != 0);
                set_modifiers();
            }
            if (e->action != INPUT_RELEASE && shortcut) shortcut(a, e->code, e->mods);
            typed = 1;
        } else if (e->type == INPUT_BUTTON && e->code >= 0 && e->code < BUTTONS) {
            int down = e->action == INPUT_PRESS;
            if (button_moved[e->code] && down != button_down[e->code]) break;
            /* keys typed before a click go where the keyboard was, not
             * into the field the click is about to activate */
            if (typed && down) break;
            button_moved[e->code] = 1;
            button_down[e->code] = (unsigned char)down;
            pos_x = e->x;
            pos_y = e->y;
            pos_valid = 1;
            pos_synthetic = e->synthetic;
        } else if (e->type == INPUT_CHAR) {
            demo_imgui_add_char(e->ch);
            typed = 1;
        } else if (e->type == INPUT_SCROLL) {
            demo_imgui_add_wheel(e->x, e->y);
        } else if (e->type == INPUT_MOVE) {
            pos_x = e->x;
            pos_y = e->y;
            pos_valid = 1;
            pos_synthetic = e->synthetic;
        }
        head = (head + 1) % QUEUE_CAP;
        count--;
    }
    /* the backend set the buttons and the cursor from their state now;
     * ImGui sees them as the queue has them instead */
    for (b = 0; b < BUTTONS && b < 5; b++) demo_imgui_set_mouse_button(b, button_down[b] != 0);
    /* while events wait, the cursor stays where the applied ones left it */
    if (pos_valid && (count || pos_synthetic)) demo_imgui_set_mouse_pos(pos_x, pos_y);
    else if (synthetic_only) demo_imgui_set_mouse_pos(-FLT_MAX, -FLT_MAX);
}

void input_queue_synthetic_only(int on)
{
    synthetic_only = on;
}

void input_queue_reset(void)
{
    head = count = 0;
    memset(key_down, 0, sizeof key_down);
    memset(button_down, 0, sizeof button_down);
    pos_valid = pos_synthetic = 0;
}
