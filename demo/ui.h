/*
 * What the panels (ui_*.c) share: ImVec2 literals, widths that keep every
 * label whole in a narrow panel, rows of buttons that wrap, and the probe
 * the Xvfb tests read to find a widget on the screen (ui_probe.c).
 */
#ifndef HAIR_DEMO_UI_H
#define HAIR_DEMO_UI_H

#include "app.h"
#include "imgui_c.h"

static inline ImVec2 v2(float x, float y)
{
    ImVec2 r;
    r.x = x;
    r.y = y;
    return r;
}

/* ui_util.c */
/* Widgets as wide as the panel less its widest label (and a margin), so
 * "control point" or "hair colour" is never cut off; pair with igPopItemWidth. */
void ui_push_label_width(const char *widest_label);
/* A button on the current row when it fits there, else at the start of the
 * next: rows of buttons wrap instead of running out of a narrow panel.
 * first: the first button of its row. Probed as `label`. */
bool ui_flow_button(const char *label, int first);
bool ui_flow_radio(const char *label, int *v, int value, int first); /* the same for a radio button */
/* igButton and igMenuItem_Bool, probed under their label. */
bool ui_button(const char *label);
bool ui_menu_item(const char *label, const char *shortcut, bool enabled);
bool ui_begin_menu(const char *label);

/* ui_browser.c: the file browser of the open and save dialogs. open: a
 * new dialog starting at `start` (a path, or a name in the last folder),
 * listing files with one of the space-separated extensions. ui_browser
 * draws it inside the dialog's popup: 1 when a file was taken (its path
 * in out), -1 cancelled, 0 not yet. */
void ui_browser_open(app *a, const char *start, const char *extensions);
int ui_browser(app *a, char *out, size_t cap);

/* ui_probe.c: with `--ui-probe FILE` (tests only), every frame writes the
 * screen rectangles of the probed widgets and panels, and a line of the
 * model's state, to FILE, so a test driving the real window with xdotool
 * knows where to click and what happened. Costs nothing otherwise. */
void ui_probe_open(const char *path);
int ui_probe_enabled(void);
void ui_probe_item(const char *label);      /* the last item */
void ui_probe_window(const char *name);     /* the current window */
void ui_probe_text(const char *name, const char *value); /* a text field's contents */
void ui_probe_frame_end(app *a);            /* writes the file when it changed */

#endif
