/*
 * The window's layout: the panels docked in two columns at the sides (the
 * hair tree over the tools on the left, and the devices at its foot when
 * there are any; render over the scalp on the right, and the brush at its
 * foot), the 3D view in the centre between them, the menu bar above and
 * the status bar below. A foot panel is a title bar until it is opened,
 * then 40% of its column. Everything is laid out from the window's size, so
 * a resize re-flows the panels and none can be left outside the window;
 * panels cannot be dragged away, but the artist may drag their inner
 * edges: a column's width and the split between its two panels follow,
 * clamped to the window, and are remembered in the preferences. ImGui's
 * own imgui.ini is not used.
 */
#include "ui.h"

#include <math.h>

#define MIN_COLUMN 170.0f /* px: the narrowest a panel keeps its labels whole */
#define MIN_VIEW 160.0f   /* px: the 3D view never shrinks below this */
#define MIN_PANEL 90.0f   /* px: height of the smaller panel of a column */

static float clampf(float v, float lo, float hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* Column widths and splits that fit a window of w x h, from the ones asked
 * for (0: from the window's size). */
static void fit(ui_layout *l, float w, float col_h)
{
    float want_l = l->left_w > 0 ? l->left_w : clampf(0.22f * w, 240.0f, 380.0f);
    float want_r = l->right_w > 0 ? l->right_w : clampf(0.22f * w, 240.0f, 380.0f);
    float room = w - (0.38f * w > MIN_VIEW ? 0.38f * w : MIN_VIEW), split_l, split_r;
    want_l = want_l < MIN_COLUMN ? MIN_COLUMN : want_l;
    want_r = want_r < MIN_COLUMN ? MIN_COLUMN : want_r;
    if (want_l + want_r > room) { /* a narrow window: both columns give way alike */
        float s = room / (want_l + want_r);
        want_l *= s;
        want_r *= s;
    }
    l->col_w[0] = floorf(want_l);
    l->col_w[1] = floorf(want_r);
    /* the scalp wants a square as wide as its column, under its title and its first row */
    split_l = l->left_split > 0 ? l->left_split : 0.42f;
    split_r = l->right_split > 0 ? l->right_split : 1.0f - (l->col_w[1] + 62.0f) / col_h;
    l->split[0] = clampf(split_l, MIN_PANEL / col_h, 1.0f - MIN_PANEL / col_h);
    l->split[1] = clampf(split_r, MIN_PANEL / col_h, 1.0f - MIN_PANEL / col_h);
}

void layout_compute(ui_layout *l, int win_w, int win_h, float menu_h, float status_h)
{
    float w = (float)win_w, h = (float)win_h, top = menu_h, col_h = h - menu_h - status_h;
    int c;
    if (col_h < 2 * MIN_PANEL) col_h = 2 * MIN_PANEL;
    if (win_w != l->win_w || win_h != l->win_h || menu_h != l->menu_h || status_h != l->status_h) l->dirty = 1;
    if (!l->dirty) return;
    l->win_w = win_w;
    l->win_h = win_h;
    l->menu_h = menu_h;
    l->status_h = status_h;
    fit(l, w, col_h);
    for (c = 0; c < 2; c++) {
        float foot = l->foot_shown[c] ? (l->foot_open[c] ? floorf(0.4f * col_h) : menu_h) : 0, h2 = col_h - foot;
        float x = c == 0 ? 0 : w - l->col_w[1], upper = floorf(h2 * l->split[c]);
        float *u = l->rect[c == 0 ? PANEL_TREE : PANEL_RENDER], *d = l->rect[c == 0 ? PANEL_TOOLS : PANEL_SCALP];
        float *f = l->rect[c == 0 ? PANEL_DEVICES : PANEL_BRUSH];
        u[0] = x; u[1] = top; u[2] = l->col_w[c]; u[3] = upper;
        d[0] = x; d[1] = top + upper; d[2] = l->col_w[c]; d[3] = h2 - upper;
        f[0] = x; f[1] = top + h2; f[2] = l->col_w[c]; f[3] = foot > 0 ? foot : menu_h;
    }
    l->view[0] = l->col_w[0];
    l->view[1] = top;
    l->view[2] = w - l->col_w[0] - l->col_w[1];
    l->view[3] = col_h;
    l->dirty = 0;
    l->generation++;
}

static int is_foot(int panel) { return panel == PANEL_DEVICES || panel == PANEL_BRUSH; }
static int column(int panel) { return panel == PANEL_TREE || panel == PANEL_TOOLS || panel == PANEL_DEVICES ? 0 : 1; }

void layout_show_foot(ui_layout *l, int column_index, int shown)
{
    if ((l->foot_shown[column_index] != 0) == (shown != 0)) return;
    l->foot_shown[column_index] = shown != 0;
    l->dirty = 1;
}

void layout_open_foot(ui_layout *l, int column_index, int open)
{
    if ((l->foot_open[column_index] != 0) == (open != 0)) return;
    l->foot_open[column_index] = open != 0;
    l->foot_forced[column_index] = 1; /* ImGui's window follows at layout_begin */
    l->dirty = 1;
}

bool layout_begin(app *a, int panel, const char *title, int flags)
{
    ui_layout *l = &a->layout;
    const float *r = l->rect[panel];
    bool open;
    if (l->applied[panel] != l->generation) {
        igSetNextWindowPos(v2(r[0], r[1]), ImGuiCond_Always, v2(0, 0));
        igSetNextWindowSize(v2(r[2], r[3]), ImGuiCond_Always);
        l->applied[panel] = l->generation;
        l->settled[panel] = 0;
    }
    if (!is_foot(panel)) flags |= ImGuiWindowFlags_NoCollapse;
    else {
        const int c = column(panel);
        /* opened, it needs its room: laid out again (its size is for the open panel) */
        if (!l->foot_open[c]) igSetNextWindowSize(v2(r[2], floorf(0.4f * (float)(l->win_h - l->menu_h - l->status_h))), ImGuiCond_Always);
        if (l->foot_forced[c]) {
            igSetNextWindowCollapsed(!l->foot_open[c], ImGuiCond_Always);
            l->foot_forced[c] = 0;
        }
    }
    open = igBegin(title, NULL, flags | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    if (is_foot(panel) && igIsWindowCollapsed() == (l->foot_open[column(panel)] != 0)) {
        l->foot_open[column(panel)] = !igIsWindowCollapsed();
        l->dirty = 1;
    }
    ui_probe_window(title);
    return open;
}

/* An inner edge dragged by the artist: the column's width and its split. */
static void follow_resize(ui_layout *l, int panel, const ImVec2 p, const ImVec2 s)
{
    int c = column(panel), upper = panel == PANEL_TREE || panel == PANEL_RENDER;
    float col_h = (float)l->win_h - l->menu_h - l->status_h, width;
    width = c == 0 ? p.x + s.x : (float)l->win_w - p.x;
    if (c == 1 && s.x != l->rect[panel][2] && p.x == l->rect[panel][0]) width = s.x; /* the corner grip */
    if (c == 0) l->left_w = width;
    else l->right_w = width;
    if (col_h > 0) {
        float edge = upper ? p.y + s.y : p.y;
        float split = (edge - l->menu_h) / col_h;
        if (c == 0) l->left_split = split;
        else l->right_split = split;
    }
    l->dirty = 1;
}

void layout_end(app *a, int panel)
{
    ui_layout *l = &a->layout;
    const float *r = l->rect[panel];
    ImVec2 p, s;
    igGetWindowPos(&p);
    igGetWindowSize(&s);
    /* the frame the rectangle was set in is ImGui's own; after it, a
     * difference is the artist's drag */
    if (!is_foot(panel) && l->settled[panel] && (fabsf(p.x - r[0]) > 0.5f || fabsf(p.y - r[1]) > 0.5f || fabsf(s.x - r[2]) > 0.5f || fabsf(s.y - r[3]) > 0.5f))
        follow_resize(l, panel, p, s);
    l->settled[panel] = 1;
    l->drawn[panel][0] = p.x;
    l->drawn[panel][1] = p.y;
    l->drawn[panel][2] = s.x;
    l->drawn[panel][3] = s.y;
    igEnd();
}

void layout_reset(ui_layout *l)
{
    l->left_w = l->right_w = l->left_split = l->right_split = 0;
    l->dirty = 1;
}

/* 1 when every panel as ImGui drew it lies inside the window, between
 * the menu bar and the status bar (the layout test's check). */
int layout_inside_window(const app *a)
{
    const ui_layout *l = &a->layout;
    int i;
    for (i = 0; i < PANEL_COUNT; i++) {
        const float *r = l->drawn[i];
        if (is_foot(i) && !l->foot_shown[column(i)]) continue;
        if (r[2] <= 0 || r[3] <= 0) return 0; /* not drawn */
        if (r[0] < -0.5f || r[1] < l->menu_h - 0.5f || r[0] + r[2] > (float)l->win_w + 0.5f || r[1] + r[3] > (float)l->win_h - l->status_h + 0.5f)
            return 0;
    }
    return 1;
}
