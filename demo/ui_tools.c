/*
 * The tool panel (paper §5): traversal, depth filter, subdivision (N, rho),
 * move/scale/twist around the picked control point with a falloff, curl,
 * copy/paste of sub-tree styles, temporary binding, cluster colour,
 * undo/redo. Its rows of buttons wrap in a narrow panel.
 */
#include "ui.h"

#include <stdio.h>

static void move_buttons(app *a, float step)
{
    static const char *const labels[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};
    int i;
    for (i = 0; i < 6; i++)
        if (ui_flow_button(labels[i], i == 0)) {
            float d[3] = {0, 0, 0};
            d[i / 2] = i % 2 ? step : -step;
            app_move(a, d[0], d[1], d[2]);
        }
}

void ui_tools(app *a)
{
    hair_ctx_desc d;
    hair_undo_state us;
    int cp, depth;
    static float step_move = 1.0f, step_twist = 0.5f, step_scale = 1.2f;
    static float color[3] = {0.5f, 0.3f, 0.15f};
    char name[HAIR_MAX_NAME + 64];
    hair_ctx_get_desc(a->ctx, &d);
    if (layout_begin(a, PANEL_TOOLS, "Tools", 0)) {
        hair_cluster_info ci;
        ci.struct_size = sizeof ci;
        ui_push_label_width("control point");
        if (a->sel.id && hair_cluster_get_info(a->ctx, a->sel, &ci) == HAIR_OK)
            igTextWrapped("selected: %s, depth %u, %u children", app_cluster_name(a, a->sel, name, sizeof name), ci.depth, ci.children);
        else
            igTextWrapped("selected: none (click a control point, the tree or the scalp)");
        if (ui_flow_button("First child", 1)) app_select_child(a, 0);
        if (ui_flow_button("Next sibling", 0)) app_select_next(a);
        if (ui_flow_button("Parent", 0)) app_select_parent(a);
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
        if (ui_button("Subdivide")) app_subdivide(a, (uint32_t)a->sub_count, a->sub_rho);
        igSeparator();
        igTextWrapped("drag the picked control point (keys 1 2 3):");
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
            /* the same toggle as the Brush panel's, on the line above so
             * that the panel keeps its height */
            bool sym = a->symmetry != 0;
            igSameLine(0, -1);
            if (igCheckbox("symmetry", &sym)) a->symmetry = sym;
            if (igIsItemHovered(0)) igSetTooltip("edits mirrored across the head onto the mirror clusters");
        }
        {
            /* §5.4: keep strands and dragged skeletons out of the head */
            bool hs = (a->collide_flags & HAIR_COLLIDE_STRANDS) != 0, ks = (a->collide_flags & HAIR_COLLIDE_SKELETONS) != 0;
            bool ch;
            igTextUnformatted("avoid the head:", NULL);
            ch = igCheckbox("strands", &hs);
            igSameLine(0, -1);
            ch |= igCheckbox("skeletons", &ks);
            if (ch) (void)app_set_collision(a, (hs ? HAIR_COLLIDE_STRANDS : 0u) | (ks ? HAIR_COLLIDE_SKELETONS : 0u));
            ui_collision_progress(a);
        }
        igSliderFloat("move step", &step_move, 0.1f, 5, "%.1f cm", 0);
        move_buttons(a, step_move);
        igSliderFloat("twist step", &step_twist, 0.05f, 3.14f, "%.2f rad", 0);
        if (ui_flow_button("twist -", 1)) app_twist(a, -step_twist);
        if (ui_flow_button("twist +", 0)) app_twist(a, step_twist);
        igSliderFloat("scale step", &step_scale, 1.01f, 2, "%.2f", 0);
        if (ui_flow_button("shrink", 1)) app_scale(a, 1 / step_scale, 1 / step_scale, 1 / step_scale);
        if (ui_flow_button("grow", 0)) app_scale(a, step_scale, step_scale, step_scale);
        igSeparator();
        igSliderFloat("turns", &a->curl_turns, -10, 10, "%.2f", 0);
        igSliderFloat("helix radius", &a->curl_radius, 0, 3, "%.2f cm", 0);
        if (ui_button("Curl")) app_curl(a, a->curl_turns, a->curl_radius);
        igSeparator();
        if (ui_flow_button("Copy", 1)) app_copy(a);
        if (ui_flow_button("Paste", 0)) app_paste(a);
        if (a->copy_source.id) igTextWrapped("copied: %s", app_cluster_name(a, a->copy_source, name, sizeof name));
        if (ui_flow_button("Set binder", 1)) app_set_binder(a);
        if (ui_flow_button("Bind to binder", 0)) app_bind_to_binder(a);
        if (ui_flow_button("Release", 0)) app_release_binder(a);
        if (a->binder.id) igTextWrapped("binder: %s", app_cluster_name(a, a->binder, name, sizeof name));
        igColorEdit3("cluster colour", color, 0);
        if (ui_button("Set colour") && a->sel.id) {
            if (hair_cluster_set_color(a->ctx, a->sel, color) == HAIR_OK) app_after_change(a);
        }
        igSeparator();
        us.struct_size = sizeof us;
        hair_undo_get_state(a->ctx, &us);
        if (ui_flow_button("Undo", 1)) app_undo(a);
        if (ui_flow_button("Redo", 0)) app_redo(a);
        igTextWrapped("%u undo, %u redo steps", us.undo_steps, us.redo_steps);
        igPopItemWidth();
    }
    layout_end(a, PANEL_TOOLS);
}
