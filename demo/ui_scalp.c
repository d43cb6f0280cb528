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
 * The edges are marked with the head's sides: v = 0 is the front hairline,
 * v = 1 the nape, u runs from the head's right ear (-x) to its left (+x;
 * the head faces +z). A drawn outline ends its mode (back to select).
 */
#include "ui.h"

#include <math.h>
#include <stdlib.h>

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

/* The roots' texture: every root a dot of its owner's colour, drawn on
 * the CPU when the roots or their owners change (not while a drag only
 * moves strands) and drawn by ImGui as one picture; ten thousand little
 * quads cost a software rasteriser more than the rest of the panels. */
static unsigned roots_tex;
static uint8_t *tex_px;
static int tex_size;
static uint64_t tex_hash, roots_hash;

static void dots_texture(int size)
{
    uint32_t i;
    int x, y;
    uint8_t *p;
    if (size != tex_size) {
        p = realloc(tex_px, (size_t)size * (size_t)size * 4);
        if (!p) return;
        tex_px = p;
    } else if (tex_hash == roots_hash)
        return;
    for (i = 0; i < (uint32_t)(size * size); i++) {
        tex_px[4 * i] = 25;
        tex_px[4 * i + 1] = 25;
        tex_px[4 * i + 2] = 30;
        tex_px[4 * i + 3] = 255;
    }
    for (i = 0; i < roots_n; i++) {
        ImU32 c = roots_col[i];
        x = (int)(roots_uv[2 * i] * (float)size);
        y = (int)(roots_uv[2 * i + 1] * (float)size);
        if (x < 0 || y < 0 || x >= size || y >= size) continue;
        p = tex_px + 4 * ((size_t)y * (size_t)size + (size_t)x);
        p[0] = (uint8_t)(c & 255);
        p[1] = (uint8_t)((c >> 8) & 255);
        p[2] = (uint8_t)((c >> 16) & 255);
    }
    roots_tex = gl_texture_rgba(roots_tex, size, size, tex_px);
    tex_size = size;
    tex_hash = roots_hash;
}

static void refresh_roots(app *a)
{
    hair_strands_view v;
    uint32_t i, serial = hair_strands_serial(a->ctx);
    uint64_t h = 1469598103934665603ull;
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
        h = (h ^ si.owner.id ^ ((uint64_t)(si.root_uv[0] * 65536.0f) << 20) ^ ((uint64_t)(si.root_uv[1] * 65536.0f) << 40)) * 1099511628211ull;
    }
    roots_hash = h ^ v.strand_count;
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
            mode = MODE_SELECT; /* one outline, one change: a click selects again */
        }
    }
    if (!active) {
        dragging = 0;
        outline_n = 0;
    }
}

/* The sides of the head at the canvas' edges. */
static void side_marks(ImDrawList *dl, ImVec2 o, float size)
{
    static const char *const marks[4] = {"front", "back", "right", "left"};
    ImU32 col = rgba(230, 230, 160, 235);
    int i;
    for (i = 0; i < 4; i++) {
        ImVec2 t, at;
        igCalcTextSize(&t, marks[i], NULL, false, -1);
        if (i == 0) at = v2(o.x + 0.5f * (size - t.x), o.y + 2);
        else if (i == 1) at = v2(o.x + 0.5f * (size - t.x), o.y + size - t.y - 2);
        else if (i == 2) at = v2(o.x + 3, o.y + 0.5f * (size - t.y));
        else at = v2(o.x + size - t.x - 3, o.y + 0.5f * (size - t.y));
        ImDrawList_AddRectFilled(dl, v2(at.x - 2, at.y), v2(at.x + t.x + 2, at.y + t.y), rgba(25, 25, 30, 190), 2, 0);
        ImDrawList_AddText_Vec2(dl, at, col, marks[i], NULL);
    }
}

void ui_scalp(app *a)
{
    if (layout_begin(a, PANEL_SCALP, "Scalp", ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        ImVec2 o, avail, m;
        ImDrawList *dl;
        float size;
        uint32_t i;
        hair_cluster stack[HAIR_MAX_DEPTH + 1];
        int sp = 0;
        ui_flow_radio("select", &mode, MODE_SELECT, 1);
        ui_flow_radio("move", &mode, MODE_MOVE, 0);
        ui_flow_radio("new root", &mode, MODE_NEW_ROOT, 0);
        ui_flow_radio("outline", &mode, MODE_OUTLINE, 0);
        if (mode == MODE_SELECT) igTextWrapped("click: pick; drag: rectangle; Shift: lasso");
        if (mode == MODE_MOVE) igTextWrapped("drag: move; Shift: scale; Ctrl: turn");
        if (mode == MODE_OUTLINE) igTextWrapped("draw the selected cluster's new contour");
        if (mode == MODE_NEW_ROOT) {
            ui_push_label_width("length");
            igSliderFloat("length", &new_length, 2, 60, "%.0f cm", 0);
            igPopItemWidth();
        }
        igGetCursorScreenPos(&o);
        igGetContentRegionAvail(&avail);
        size = avail.x < avail.y ? avail.x : avail.y;
        if (size < 50) size = 50;
        igInvisibleButton("scalp canvas", v2(size, size), ImGuiButtonFlags_MouseButtonLeft);
        ui_probe_item("scalp canvas");
        dl = igGetWindowDrawList();
        ImDrawList_AddRectFilled(dl, o, v2(o.x + size, o.y + size), rgba(25, 25, 30, 255), 0, 0);
        ImDrawList_PushClipRect(dl, o, v2(o.x + size, o.y + size), true);
        refresh_roots(a);
        dots_texture((int)size);
        if (roots_tex) ImDrawList_AddImage(dl, (ImTextureID)(uintptr_t)roots_tex, o, v2(o.x + size, o.y + size), v2(0, 0), v2(1, 1), rgba(255, 255, 255, 255));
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
        side_marks(dl, o, size);
        ImDrawList_PopClipRect(dl);
    }
    layout_end(a, PANEL_SCALP);
}
