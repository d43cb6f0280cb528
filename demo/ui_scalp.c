/*
 * The scalp-space view (paper §4.2-4.4, Figures 5, 7 and 10): the unit
 * square of (u, v), the scalp contours of the clusters the depth filter
 * shows, every strand root coloured by its owner. Four modes:
 *   select   a click selects the cluster there; a drag picks the clusters
 *            whose contour centre lies in the rectangle (with Shift: in the
 *            lasso drawn), §5.3
 *   move     dragging moves the selected cluster's contour over the scalp
 *            (Figure 5), with Shift scales it, with Ctrl turns it; its
 *            skeleton, its descendants and the owners follow, and the drag
 *            is one undo step
 *   new root an outline drawn becomes a new root cluster (appendix A)
 *   outline  an outline drawn becomes the selected cluster's contour: the
 *            user-designed tiling of Figure 10b, drawn by hand
 */
#include "app.h"
#include "imgui_c.h"

#include <math.h>
#include <stdlib.h>

static ImVec2 v2(float x, float y)
{
    ImVec2 r;
    r.x = x;
    r.y = y;
    return r;
}

static ImU32 rgba(unsigned r, unsigned g, unsigned b, unsigned al) { return (al << 24) | (b << 16) | (g << 8) | r; }

static ImU32 owner_color(uint32_t id)
{
    uint32_t h = id * 2654435761u;
    h ^= h >> 15;
    return rgba(80 + (h & 127), 80 + ((h >> 8) & 127), 80 + ((h >> 16) & 127), 255);
}

static float *roots_uv;
static ImU32 *roots_col;
static uint32_t roots_n, roots_cap, roots_serial = 0xFFFFFFFFu, roots_version;
static float outline[2 * 4096];
static uint32_t outline_n;
enum { MODE_SELECT, MODE_MOVE, MODE_NEW_ROOT, MODE_OUTLINE };
static int mode;
static float new_length = 20.0f;
static int dragging, lasso;
static float drag_start[2], drag_last[4];

static void refresh_roots(app *a)
{
    hair_strands_view v;
    uint32_t i, serial = hair_strands_serial(a->ctx);
    if (serial == roots_serial && roots_version == a->version) return;
    hair_strands_get_view(a->ctx, &v);
    if (v.strand_count > roots_cap) {
        float *u = realloc(roots_uv, sizeof(float) * 2 * v.strand_count);
        ImU32 *c;
        if (!u) return;
        roots_uv = u;
        c = realloc(roots_col, sizeof(ImU32) * v.strand_count);
        if (!c) return;
        roots_col = c;
        roots_cap = v.strand_count;
    }
    roots_n = 0;
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        si.struct_size = sizeof si;
        if (hair_strand_get_info(a->ctx, i, &si) != HAIR_OK) continue;
        roots_uv[2 * roots_n] = si.root_uv[0];
        roots_uv[2 * roots_n + 1] = si.root_uv[1];
        roots_col[roots_n++] = owner_color(si.owner.id);
    }
    roots_serial = serial;
    roots_version = a->version;
}

static void contour(app *a, ImDrawList *dl, ImVec2 o, float size, hair_cluster c, ImU32 col, float thick)
{
    hair_scalp_contour sc;
    ImVec2 pts[HAIR_CONTOUR_SAMPLES + 1];
    int i;
    sc.struct_size = sizeof sc;
    if (hair_cluster_get_scalp_contour(a->ctx, c, &sc) != HAIR_OK) return;
    for (i = 0; i <= HAIR_CONTOUR_SAMPLES; i++) {
        int k = i % HAIR_CONTOUR_SAMPLES;
        float th = 6.2831853f * (float)k / HAIR_CONTOUR_SAMPLES, R = sc.radius + sc.offsets[k];
        pts[i] = v2(o.x + size * (sc.center[0] + R * cosf(th)), o.y + size * (sc.center[1] + R * sinf(th)));
    }
    ImDrawList_AddPolyline(dl, pts, HAIR_CONTOUR_SAMPLES + 1, col, 0, thick);
}

/* Appends (u,v) to the outline being drawn when it moved far enough. */
static void add_outline_point(float u, float v)
{
    u = u < 0 ? 0 : (u > 1 ? 1 : u);
    v = v < 0 ? 0 : (v > 1 ? 1 : v);
    if (outline_n >= 4096) return;
    if (outline_n && fabsf(u - outline[2 * outline_n - 2]) + fabsf(v - outline[2 * outline_n - 1]) <= 0.004f) return;
    outline[2 * outline_n] = u;
    outline[2 * outline_n + 1] = v;
    outline_n++;
}

static void draw_outline(ImDrawList *dl, ImVec2 o, float size, int closed)
{
    uint32_t i;
    for (i = 1; i < outline_n; i++)
        ImDrawList_AddLine(dl, v2(o.x + size * outline[2 * i - 2], o.y + size * outline[2 * i - 1]), v2(o.x + size * outline[2 * i], o.y + size * outline[2 * i + 1]),
                           rgba(255, 200, 0, 255), 2.0f);
    if (closed && outline_n > 2)
        ImDrawList_AddLine(dl, v2(o.x + size * outline[2 * outline_n - 2], o.y + size * outline[2 * outline_n - 1]), v2(o.x + size * outline[0], o.y + size * outline[1]),
                           rgba(255, 200, 0, 120), 1.0f);
}

/* A click: the cluster owning the strands there, at the depth shown. */
static void click_select(app *a, float u, float v)
{
    hair_cluster owner;
    if (hair_strands_find_owner(a->ctx, u, v, &owner, NULL, NULL) == HAIR_OK) {
        hair_cluster_info ci;
        ci.struct_size = sizeof ci;
        while (a->depth_limit && hair_cluster_get_info(a->ctx, owner, &ci) == HAIR_OK && ci.depth >= a->depth_limit) owner = ci.parent;
        app_select(a, owner, a->sel_cp);
    }
}

/* The mouse over the canvas at (u, v) while the canvas item is `active`. */
static void interact(app *a, ImDrawList *dl, ImVec2 o, float size, float u, float v, int active)
{
    if (active && !dragging) {
        dragging = 1;
        drag_start[0] = u;
        drag_start[1] = v;
        lasso = demo_imgui_shift();
        outline_n = 0;
        drag_last[0] = drag_last[1] = drag_last[3] = 0;
        drag_last[2] = 1;
        if (mode == MODE_MOVE) app_contour_drag_begin(a);
    }
    if (mode == MODE_SELECT && dragging) {
        if (lasso) {
            if (active) add_outline_point(u, v);
            draw_outline(dl, o, size, 1);
        } else {
            ImDrawList_AddRect(dl, v2(o.x + size * drag_start[0], o.y + size * drag_start[1]), v2(o.x + size * u, o.y + size * v), rgba(255, 200, 0, 255), 0, 0, 1.5f);
        }
        if (!active) {
            if (fabsf(u - drag_start[0]) + fabsf(v - drag_start[1]) < 0.005f) click_select(a, u, v);
            else if (lasso && outline_n >= 3) app_select_lasso(a, outline, outline_n);
            else if (!lasso) app_select_rect(a, drag_start[0], drag_start[1], u, v);
        }
    }
    if (mode == MODE_MOVE && dragging) {
        /* drag: move; Shift: up and down scale; Ctrl: left and right turn */
        float du = u - drag_start[0], dv = v - drag_start[1], scale = 1, rotate = 0;
        if (demo_imgui_shift()) {
            scale = expf(-4.0f * dv);
            du = dv = 0;
        } else if (demo_imgui_ctrl()) {
            rotate = 6.2831853f * du;
            du = dv = 0;
        }
        if (active && (du != drag_last[0] || dv != drag_last[1] || scale != drag_last[2] || rotate != drag_last[3])) {
            app_contour_drag_step(a, du, dv, scale, rotate);
            drag_last[0] = du;
            drag_last[1] = dv;
            drag_last[2] = scale;
            drag_last[3] = rotate;
        }
        if (!active) app_contour_drag_end(a);
    }
    if ((mode == MODE_NEW_ROOT || mode == MODE_OUTLINE) && dragging) {
        if (active) add_outline_point(u, v);
        draw_outline(dl, o, size, 0);
        if (!active && outline_n) {
            if (mode == MODE_NEW_ROOT) app_create_root_from_outline(a, outline, outline_n, new_length);
            else app_set_contour_from_outline(a, outline, outline_n);
        }
    }
    if (!active) {
        dragging = 0;
        outline_n = 0;
    }
}

void ui_scalp(app *a)
{
    igSetNextWindowPos(v2((float)a->width - 330, 460), ImGuiCond_FirstUseEver, v2(0, 0));
    igSetNextWindowSize(v2(320, 420), ImGuiCond_FirstUseEver);
    if (igBegin("Scalp", NULL, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        ImVec2 o, avail, m;
        ImDrawList *dl;
        float size;
        uint32_t i;
        hair_cluster stack[HAIR_MAX_DEPTH + 1];
        int sp = 0;
        igRadioButton_IntPtr("select", &mode, MODE_SELECT);
        igSameLine(0, -1);
        igRadioButton_IntPtr("move", &mode, MODE_MOVE);
        igSameLine(0, -1);
        igRadioButton_IntPtr("new root", &mode, MODE_NEW_ROOT);
        igSameLine(0, -1);
        igRadioButton_IntPtr("outline", &mode, MODE_OUTLINE);
        if (mode == MODE_SELECT) igText("click: pick; drag: rectangle; Shift: lasso");
        if (mode == MODE_MOVE) igText("drag: move; Shift: scale; Ctrl: turn");
        if (mode == MODE_OUTLINE) igText("draw the selected cluster's new contour");
        if (mode == MODE_NEW_ROOT) igSliderFloat("length", &new_length, 2, 60, "%.0f cm", 0);
        igGetCursorScreenPos(&o);
        igGetContentRegionAvail(&avail);
        size = avail.x < avail.y ? avail.x : avail.y;
        if (size < 50) size = 50;
        igInvisibleButton("scalp canvas", v2(size, size), ImGuiButtonFlags_MouseButtonLeft);
        dl = igGetWindowDrawList();
        ImDrawList_AddRectFilled(dl, o, v2(o.x + size, o.y + size), rgba(25, 25, 30, 255), 0, 0);
        ImDrawList_PushClipRect(dl, o, v2(o.x + size, o.y + size), true);
        refresh_roots(a);
        for (i = 0; i < roots_n; i++) {
            float x = o.x + size * roots_uv[2 * i], y = o.y + size * roots_uv[2 * i + 1];
            ImDrawList_AddRectFilled(dl, v2(x - 0.7f, y - 0.7f), v2(x + 0.7f, y + 0.7f), roots_col[i], 0, 0);
        }
        stack[sp++] = hair_cluster_first_root(a->ctx);
        while (sp > 0) {
            hair_cluster c = stack[--sp];
            if (!c.id) continue;
            stack[sp++] = hair_cluster_next_sibling(a->ctx, c);
            if (!hair_cluster_visible(a->ctx, c, a->depth_limit)) continue;
            contour(a, dl, o, size, c, rgba(60, 220, 60, 200), 1.0f);
            if (sp <= HAIR_MAX_DEPTH) stack[sp++] = hair_cluster_first_child(a->ctx, c);
        }
        for (i = 0; i < a->picked_n; i++) contour(a, dl, o, size, a->picked[i], rgba(255, 200, 0, 255), 1.5f);
        if (a->sel.id) contour(a, dl, o, size, a->sel, rgba(255, 255, 255, 255), 2.0f);
        igGetMousePos(&m);
        interact(a, dl, o, size, (m.x - o.x) / size, (m.y - o.y) / size, igIsItemActive());
        ImDrawList_PopClipRect(dl);
    }
    igEnd();
}
