/*
 * The scalp-space view (paper §4.2-4.4, Figures 5, 7 and 10): the unit
 * square of (u, v), the scalp contours of the clusters the depth filter
 * shows, every strand root coloured by its owner; a click selects the
 * cluster there, and in "draw" mode an outline dragged with the mouse
 * becomes a new root cluster (appendix A).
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
static int draw_mode;
static float new_length = 20.0f;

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

void ui_scalp(app *a)
{
    igSetNextWindowPos(v2((float)a->width - 330, 460), ImGuiCond_FirstUseEver, v2(0, 0));
    igSetNextWindowSize(v2(320, 400), ImGuiCond_FirstUseEver);
    if (igBegin("Scalp", NULL, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        ImVec2 o, avail, m;
        ImDrawList *dl;
        float size;
        uint32_t i;
        hair_cluster stack[HAIR_MAX_DEPTH + 1];
        int sp = 0;
        bool dm = draw_mode != 0;
        if (igCheckbox("draw a new root cluster", &dm)) draw_mode = dm;
        if (draw_mode) {
            igSameLine(0, -1);
            igSliderFloat("length", &new_length, 2, 60, "%.0f cm", 0);
        }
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
        if (a->sel.id) contour(a, dl, o, size, a->sel, rgba(255, 255, 255, 255), 2.0f);
        igGetMousePos(&m);
        if (draw_mode) {
            if (igIsItemActive() && outline_n < 4096) {
                float u = (m.x - o.x) / size, v = (m.y - o.y) / size;
                u = u < 0 ? 0 : (u > 1 ? 1 : u);
                v = v < 0 ? 0 : (v > 1 ? 1 : v);
                if (!outline_n || fabsf(u - outline[2 * outline_n - 2]) + fabsf(v - outline[2 * outline_n - 1]) > 0.004f) {
                    outline[2 * outline_n] = u;
                    outline[2 * outline_n + 1] = v;
                    outline_n++;
                }
            }
            for (i = 1; i < outline_n; i++)
                ImDrawList_AddLine(dl, v2(o.x + size * outline[2 * i - 2], o.y + size * outline[2 * i - 1]),
                                   v2(o.x + size * outline[2 * i], o.y + size * outline[2 * i + 1]), rgba(255, 200, 0, 255), 2.0f);
            if (!igIsItemActive() && outline_n) {
                app_create_root_from_outline(a, outline, outline_n, new_length);
                outline_n = 0;
            }
        } else if (igIsItemClicked(ImGuiMouseButton_Left)) {
            hair_cluster owner;
            float u = (m.x - o.x) / size, v = (m.y - o.y) / size;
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
