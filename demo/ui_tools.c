/*
 * The tool panel (paper §5): traversal, depth filter, subdivision (N, rho),
 * move/scale/twist around the picked control point with a falloff, curl,
 * copy/paste of sub-tree styles, temporary binding, cluster colour,
 * undo/redo.
 */
#include "app.h"
#include "imgui_c.h"

#include <stdio.h>

static ImVec2 v2(float x, float y)
{
    ImVec2 r;
    r.x = x;
    r.y = y;
    return r;
}

void ui_tools(app *a)
{
    hair_ctx_desc d;
    hair_undo_state us;
    int cp, depth, n;
    static float step_move = 1.0f, step_twist = 0.5f, step_scale = 1.2f;
    static float color[3] = {0.5f, 0.3f, 0.15f};
    hair_ctx_get_desc(a->ctx, &d);
    igSetNextWindowPos(v2(10, 370), ImGuiCond_FirstUseEver, v2(0, 0));
    igSetNextWindowSize(v2(330, 400), ImGuiCond_FirstUseEver);
    if (igBegin("Tools", NULL, 0)) {
        hair_cluster_info ci;
        ci.struct_size = sizeof ci;
        if (a->sel.id && hair_cluster_get_info(a->ctx, a->sel, &ci) == HAIR_OK) {
            char name[HAIR_MAX_NAME + 16];
            igText("selected: %s, depth %u, %u children", app_cluster_name(a, a->sel, name, sizeof name), ci.depth, ci.children);
        } else
            igText("selected: none (click a control point, the tree or the scalp)");
        if (igButton("First child", v2(0, 0))) app_select_child(a, 0);
        igSameLine(0, -1);
        if (igButton("Next sibling", v2(0, 0))) app_select_next(a);
        igSameLine(0, -1);
        if (igButton("Parent", v2(0, 0))) app_select_parent(a);
        depth = (int)a->depth_limit;
        if (igSliderInt("depth filter", &depth, 0, 8, depth ? "depth < %d" : "all", 0)) {
            a->depth_limit = (uint32_t)depth;
            render_invalidate(a);
        }
        cp = (int)a->sel_cp;
        if (igSliderInt("control point", &cp, 0, (int)d.control_points - 1, "%d", 0)) app_select(a, a->sel, (uint32_t)cp);
        igSeparator();
        igSliderInt("N", &a->sub_count, 1, 64, "%d", 0);
        igSliderFloat("rho", &a->sub_rho, 0.5f, 3.0f, "%.2f", 0);
        if (igButton("Subdivide", v2(0, 0))) app_subdivide(a, (uint32_t)a->sub_count, a->sub_rho);
        igSeparator();
        igText("drag the picked control point (keys 1 2 3):");
        igRadioButton_IntPtr("move", &a->tool, TOOL_MOVE);
        igSameLine(0, -1);
        igRadioButton_IntPtr("scale", &a->tool, TOOL_SCALE);
        igSameLine(0, -1);
        igRadioButton_IntPtr("twist", &a->tool, TOOL_TWIST);
        igSliderFloat("falloff", &a->falloff, 0, 16, "%.1f", 0);
        {
            bool w = a->whole != 0;
            if (igCheckbox("whole skeleton", &w)) a->whole = w;
        }
        {
            /* the same toggle as the Brush panel's */
            bool sym = a->symmetry != 0;
            if (igCheckbox("symmetry: mirror across the head", &sym)) a->symmetry = sym;
        }
        {
            /* §5.4: keep strands and dragged skeletons out of the head */
            bool hs = (a->collide_flags & HAIR_COLLIDE_STRANDS) != 0, ks = (a->collide_flags & HAIR_COLLIDE_SKELETONS) != 0;
            bool ch = igCheckbox("avoid head: strands", &hs);
            igSameLine(0, -1);
            ch |= igCheckbox("skeletons", &ks);
            if (ch) (void)app_set_collision(a, (hs ? HAIR_COLLIDE_STRANDS : 0u) | (ks ? HAIR_COLLIDE_SKELETONS : 0u));
        }
        igSliderFloat("move step cm", &step_move, 0.1f, 5, "%.1f", 0);
        if (igButton("-x", v2(0, 0))) app_move(a, -step_move, 0, 0);
        igSameLine(0, -1);
        if (igButton("+x", v2(0, 0))) app_move(a, step_move, 0, 0);
        igSameLine(0, -1);
        if (igButton("-y", v2(0, 0))) app_move(a, 0, -step_move, 0);
        igSameLine(0, -1);
        if (igButton("+y", v2(0, 0))) app_move(a, 0, step_move, 0);
        igSameLine(0, -1);
        if (igButton("-z", v2(0, 0))) app_move(a, 0, 0, -step_move);
        igSameLine(0, -1);
        if (igButton("+z", v2(0, 0))) app_move(a, 0, 0, step_move);
        igSliderFloat("twist step", &step_twist, 0.05f, 3.14f, "%.2f rad", 0);
        if (igButton("twist -", v2(0, 0))) app_twist(a, -step_twist);
        igSameLine(0, -1);
        if (igButton("twist +", v2(0, 0))) app_twist(a, step_twist);
        igSliderFloat("scale step", &step_scale, 1.01f, 2, "%.2f", 0);
        if (igButton("shrink", v2(0, 0))) app_scale(a, 1 / step_scale, 1 / step_scale, 1 / step_scale);
        igSameLine(0, -1);
        if (igButton("grow", v2(0, 0))) app_scale(a, step_scale, step_scale, step_scale);
        igSeparator();
        igSliderFloat("turns", &a->curl_turns, -10, 10, "%.2f", 0);
        igSliderFloat("helix radius", &a->curl_radius, 0, 3, "%.2f cm", 0);
        if (igButton("Curl", v2(0, 0))) app_curl(a, a->curl_turns, a->curl_radius);
        igSeparator();
        if (igButton("Copy", v2(0, 0))) app_copy(a);
        igSameLine(0, -1);
        if (igButton("Paste", v2(0, 0))) app_paste(a);
        igSameLine(0, -1);
        igText(a->copy_source.id ? "source %u" : "", a->copy_source.id);
        if (igButton("Set binder", v2(0, 0))) app_set_binder(a);
        igSameLine(0, -1);
        if (igButton("Bind to binder", v2(0, 0))) app_bind_to_binder(a);
        igSameLine(0, -1);
        if (igButton("Release", v2(0, 0))) app_release_binder(a);
        if (a->binder.id) igText("binder: cluster %u", a->binder.id);
        igColorEdit3("cluster colour", color, 0);
        if (igButton("Set colour", v2(0, 0)) && a->sel.id) {
            if (hair_cluster_set_color(a->ctx, a->sel, color) == HAIR_OK) app_after_change(a);
        }
        igSeparator();
        us.struct_size = sizeof us;
        hair_undo_get_state(a->ctx, &us);
        if (igButton("Undo", v2(0, 0))) app_undo(a);
        igSameLine(0, -1);
        if (igButton("Redo", v2(0, 0))) app_redo(a);
        igSameLine(0, -1);
        n = (int)us.undo_steps;
        igText("%d undo, %u redo steps", n, us.redo_steps);
    }
    igEnd();
}
