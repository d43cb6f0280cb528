/*
 * The scalp-space view (paper §4.2-4.4, Figures 5, 7 and 10): the unit
 * square of (u, v), the scalp contours of the clusters the depth filter
 * shows, every strand root coloured by its owner, the density map (red
 * where it thins the hair) and the partings (orange). Its tools
 * (app.scalp_tool): select (a click selects the cluster there), new root (a
 * dragged outline becomes a root cluster, appendix A), density (the brush,
 * its circle under the mouse, paints the density map as you drag; the
 * strands follow every frame) and parting (a dragged line becomes a
 * parting, dragging one of its points moves it, a right click removes it).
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
static float new_length = 20.0f;
static float density_map[HAIR_DENSITY_MAP_CELLS];
static float last_dab[2];
static int drag_parting = -1, drag_point = -1; /* a parting point being moved */
static float drag_uv[2];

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

/* The density map where it is below 1: per row, runs of equal shade (16
 * levels), red the thinner the hair. */
static void draw_density(app *a, ImDrawList *dl, ImVec2 o, float size)
{
    const float cell = size / HAIR_DENSITY_MAP_SIZE;
    int i, j;
    if (!hair_density_is_set(a->ctx) || hair_density_get(a->ctx, density_map, HAIR_DENSITY_MAP_CELLS) != HAIR_OK) return;
    for (j = 0; j < HAIR_DENSITY_MAP_SIZE; j++) {
        const float *row = density_map + j * HAIR_DENSITY_MAP_SIZE;
        for (i = 0; i < HAIR_DENSITY_MAP_SIZE;) {
            int q = (int)(row[i] * 16.0f + 0.5f), k = i + 1;
            while (k < HAIR_DENSITY_MAP_SIZE && (int)(row[k] * 16.0f + 0.5f) == q) k++;
            if (q < 16)
                ImDrawList_AddRectFilled(dl, v2(o.x + cell * (float)i, o.y + cell * (float)j), v2(o.x + cell * (float)k, o.y + cell * (float)(j + 1)),
                                         rgba(190, 40, 40, (unsigned)(20 + 9 * (16 - q))), 0, 0);
            i = k;
        }
    }
}

/* Every parting, the one whose point is dragged where the mouse has it. */
static void draw_partings(app *a, ImDrawList *dl, ImVec2 o, float size)
{
    float uv[2 * HAIR_MAX_PARTING_POINTS];
    ImVec2 pts[HAIR_MAX_PARTING_POINTS];
    uint32_t i, count = hair_parting_count(a->ctx);
    for (i = 0; i < count; i++) {
        int32_t n = hair_parting_get(a->ctx, i, uv, HAIR_MAX_PARTING_POINTS), k;
        if (n < 2) continue;
        if ((int)i == drag_parting && drag_point >= 0 && drag_point < n) {
            uv[2 * drag_point] = drag_uv[0];
            uv[2 * drag_point + 1] = drag_uv[1];
        }
        for (k = 0; k < n; k++) pts[k] = v2(o.x + size * uv[2 * k], o.y + size * uv[2 * k + 1]);
        ImDrawList_AddPolyline(dl, pts, n, rgba(255, 150, 30, 255), 0, 2.5f);
        if (a->scalp_tool == SCALP_PARTING)
            for (k = 0; k < n; k++) ImDrawList_AddRectFilled(dl, v2(pts[k].x - 2, pts[k].y - 2), v2(pts[k].x + 2, pts[k].y + 2), rgba(255, 230, 180, 255), 0, 0);
    }
}

static void brush_circle(ImDrawList *dl, ImVec2 m, float r)
{
    ImVec2 pts[49];
    int i;
    for (i = 0; i <= 48; i++) pts[i] = v2(m.x + r * cosf(6.2831853f * (float)i / 48), m.y + r * sinf(6.2831853f * (float)i / 48));
    ImDrawList_AddPolyline(dl, pts, 49, rgba(255, 255, 255, 200), 0, 1.0f);
}

static void tool_settings(app *a)
{
    static const char *falloffs[] = {"smooth", "linear", "sphere", "sharp", "constant"};
    int t = a->scalp_tool, f;
    igRadioButton_IntPtr("select", &t, SCALP_SELECT);
    igSameLine(0, -1);
    igRadioButton_IntPtr("root", &t, SCALP_NEW_ROOT);
    igSameLine(0, -1);
    igRadioButton_IntPtr("density", &t, SCALP_DENSITY);
    igSameLine(0, -1);
    igRadioButton_IntPtr("parting", &t, SCALP_PARTING);
    a->scalp_tool = t;
    switch (a->scalp_tool) {
    case SCALP_NEW_ROOT:
        igText("draw the outline of a new root cluster");
        igSliderFloat("length", &new_length, 2, 60, "%.0f cm", 0);
        break;
    case SCALP_DENSITY:
        igSliderFloat("radius", &a->density.radius, 0.01f, 0.3f, "%.3f", 0);
        igSliderFloat("density", &a->density.value, 0, 1, "%.2f (0: bald)", 0);
        igSliderFloat("strength", &a->density.strength, 0, 1, "%.2f", 0);
        f = a->density.falloff;
        for (t = 0; t < HAIR_FALLOFF_COUNT; t++) {
            if (t) igSameLine(0, -1);
            igRadioButton_IntPtr(falloffs[t], &f, t);
        }
        a->density.falloff = f;
        if (igButton("clear the map", v2(0, 0))) app_density_clear(a);
        break;
    case SCALP_PARTING: {
        uint32_t i, count = hair_parting_count(a->ctx);
        igText("drag: draw one; drag a point: move it;");
        igText("right click on one: remove it");
        for (i = 0; i < count; i++) {
            igPushID_Int((int)i);
            if (i) igSameLine(0, -1);
            if (igButton("remove", v2(0, 0))) app_parting_remove(a, i);
            igSameLine(0, -1);
            igText("%u (%d points)", i + 1, (int)hair_parting_get(a->ctx, i, NULL, 0));
            igPopID();
        }
        break;
    }
    default: break;
    }
}

/* The density tool: a stroke from press to release, a dab wherever the
 * mouse has moved a quarter of the radius. */
static void paint(app *a, float u, float v)
{
    if (igIsItemActive()) {
        float du = u - last_dab[0], dv = v - last_dab[1], step = 0.25f * a->density.radius;
        if (!hair_density_stroke_is_open(a->ctx)) {
            if (app_density_begin(a)) return;
            du = dv = step;
        }
        if (du * du + dv * dv >= step * step && !app_density_dab(a, u, v, 1.0f)) {
            last_dab[0] = u;
            last_dab[1] = v;
        }
    } else if (hair_density_stroke_is_open(a->ctx)) {
        app_density_end(a);
    }
}

/* The parting tool: a drawn line, a dragged point, a right click. */
static void parting_tool(app *a, float u, float v, float reach)
{
    int point;
    if (igIsItemClicked(ImGuiMouseButton_Left)) {
        drag_parting = app_parting_near(a, u, v, reach, &point);
        drag_point = drag_parting >= 0 ? point : -1;
        if (drag_point < 0) drag_parting = -1;
        outline_n = 0;
    }
    if (igIsItemHovered(0) && igIsMouseClicked(ImGuiMouseButton_Right, false)) {
        int k = app_parting_near(a, u, v, reach, &point);
        if (k >= 0) app_parting_remove(a, (uint32_t)k);
    }
    if (igIsItemActive()) {
        if (drag_parting >= 0) {
            drag_uv[0] = u < 0 ? 0 : (u > 1 ? 1 : u);
            drag_uv[1] = v < 0 ? 0 : (v > 1 ? 1 : v);
        } else {
            /* the mouse may leave the canvas: the line stays on its border */
            const float cu = u < 0 ? 0 : (u > 1 ? 1 : u), cv = v < 0 ? 0 : (v > 1 ? 1 : v);
            if (outline_n < 2048 && (!outline_n || fabsf(cu - outline[2 * outline_n - 2]) + fabsf(cv - outline[2 * outline_n - 1]) > 0.004f)) {
                outline[2 * outline_n] = cu;
                outline[2 * outline_n + 1] = cv;
                outline_n++;
            }
        }
        return;
    }
    if (drag_parting >= 0) {
        app_parting_move_point(a, (uint32_t)drag_parting, (uint32_t)drag_point, drag_uv[0], drag_uv[1]);
        drag_parting = drag_point = -1;
    } else if (outline_n) {
        app_parting_add(a, outline, outline_n);
        outline_n = 0;
    }
}

void ui_scalp(app *a)
{
    igSetNextWindowPos(v2((float)a->width - 330, 460), ImGuiCond_FirstUseEver, v2(0, 0));
    igSetNextWindowSize(v2(320, 440), ImGuiCond_FirstUseEver);
    if (igBegin("Scalp", NULL, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        ImVec2 o, avail, m;
        ImDrawList *dl;
        float size, u, v;
        uint32_t i;
        hair_cluster stack[HAIR_MAX_DEPTH + 1];
        int sp = 0;
        tool_settings(a);
        igGetCursorScreenPos(&o);
        igGetContentRegionAvail(&avail);
        size = avail.x < avail.y ? avail.x : avail.y;
        if (size < 50) size = 50;
        igInvisibleButton("scalp canvas", v2(size, size), ImGuiButtonFlags_MouseButtonLeft);
        igGetMousePos(&m);
        u = (m.x - o.x) / size;
        v = (m.y - o.y) / size;
        /* the tools first, so the picture shows what they did this frame */
        if (a->scalp_tool == SCALP_DENSITY) paint(a, u, v);
        else if (hair_density_stroke_is_open(a->ctx)) app_density_end(a); /* the tool changed mid-stroke */
        if (a->scalp_tool == SCALP_PARTING) parting_tool(a, u, v, 6.0f / size);
        dl = igGetWindowDrawList();
        ImDrawList_AddRectFilled(dl, o, v2(o.x + size, o.y + size), rgba(25, 25, 30, 255), 0, 0);
        ImDrawList_PushClipRect(dl, o, v2(o.x + size, o.y + size), true);
        draw_density(a, dl, o, size);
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
        if (a->sel.id) contour(a, dl, o, size, a->sel, rgba(255, 255, 255, 255), 2.0f);
        draw_partings(a, dl, o, size);
        if ((a->scalp_tool == SCALP_NEW_ROOT || a->scalp_tool == SCALP_PARTING) && drag_parting < 0)
            for (i = 1; i < outline_n; i++)
                ImDrawList_AddLine(dl, v2(o.x + size * outline[2 * i - 2], o.y + size * outline[2 * i - 1]),
                                   v2(o.x + size * outline[2 * i], o.y + size * outline[2 * i + 1]), rgba(255, 200, 0, 255), 2.0f);
        if (a->scalp_tool == SCALP_DENSITY && (igIsItemHovered(0) || igIsItemActive())) brush_circle(dl, m, a->density.radius * size);
        if (a->scalp_tool == SCALP_NEW_ROOT) {
            if (igIsItemActive() && outline_n < 4096) {
                float cu = u < 0 ? 0 : (u > 1 ? 1 : u), cv = v < 0 ? 0 : (v > 1 ? 1 : v);
                if (!outline_n || fabsf(cu - outline[2 * outline_n - 2]) + fabsf(cv - outline[2 * outline_n - 1]) > 0.004f) {
                    outline[2 * outline_n] = cu;
                    outline[2 * outline_n + 1] = cv;
                    outline_n++;
                }
            }
            if (!igIsItemActive() && outline_n) {
                app_create_root_from_outline(a, outline, outline_n, new_length);
                outline_n = 0;
            }
        } else if (a->scalp_tool == SCALP_SELECT && igIsItemClicked(ImGuiMouseButton_Left)) {
            hair_cluster owner;
            if (hair_strands_find_owner(a->ctx, u, v, &owner, NULL, NULL) == HAIR_OK) {
                hair_cluster_info ci;
                ci.struct_size = sizeof ci;
                while (a->depth_limit && hair_cluster_get_info(a->ctx, owner, &ci) == HAIR_OK && ci.depth >= a->depth_limit)
                    owner = ci.parent;
                app_select(a, owner, a->sel_cp);
            }
        }
        ImDrawList_PopClipRect(dl);
    }
    igEnd();
}
