/*
 * The Brush panel, at the foot of the right column: the 3D view's brush
 * mode (strokes on the hair tree, brush_tool.c): the tool, the depth it
 * works at (a depth of the tree, or the leaves), its radius on screen
 * (drawn as a circle on the hair), its strength (negative inverts length,
 * puff, clump and frizz), the cut's line mode, and symmetry (strokes
 * mirrored onto the mirror clusters across the head, shared with the edit
 * tools). The pen's pressure scales the strength (and the radius, by the
 * device settings). A title bar until opened; turning brush mode on (key
 * B) opens it, and off folds it back.
 */
#include "ui.h"

static int shown_on; /* brush mode as the panel last showed it (it starts off, app_init) */

void ui_brush_fold(app *a)
{
    /* turned on or off by key B, the script or the pen: the Render and
     * Scalp panels above get their room back when it is off */
    if ((a->brush.on != 0) == (shown_on != 0)) return;
    shown_on = a->brush.on != 0;
    layout_open_foot(&a->layout, 1, shown_on);
}

void ui_brush(app *a)
{
    int32_t t;
    igSetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    if (layout_begin(a, PANEL_BRUSH, "Brush (B)", 0)) {
        bool on = a->brush.on != 0;
        hair_model_stats st;
        int leaves = a->brush.depth < 0, depth = a->brush.depth < 0 ? 0 : a->brush.depth;
        ui_push_label_width("strength");
        if (igCheckbox("brush in the 3D view", &on)) { /* the panel stays as it is */
            a->brush.on = shown_on = on ? 1 : 0;
            a->brush_shown = 0;
        }
        ui_probe_item("brush in the 3D view");
        igTextWrapped(on ? "left drag strokes, middle drag orbits, right drag pans" : "the 3D view picks and edits control points");
        for (t = 1; t < HAIR_BRUSH_TOOL_COUNT; t++) ui_flow_radio(hair_brush_tool_name(t), &a->brush.tool, t, t == 1);
        st.struct_size = sizeof st;
        hair_model_get_stats(a->ctx, &st);
        {
            bool lv = leaves != 0;
            if (igCheckbox("at the leaves", &lv)) leaves = lv;
        }
        if (!leaves) igSliderInt("depth", &depth, 0, st.max_depth > 0 ? (int)st.max_depth : 1, "%d", 0);
        a->brush.depth = leaves ? -1 : depth;
        igSliderFloat("radius", &a->brush.radius_px, 4, 200, "%.0f px", 0);
        igSliderFloat("strength", &a->brush.strength, a->brush.tool == HAIR_BRUSH_COMB || a->brush.tool == HAIR_BRUSH_SMOOTH ? 0.0f : -1.0f, 1,
                      "%.2f", 0);
        if (a->brush.tool == HAIR_BRUSH_CUT) {
            bool cl = a->brush.cut_line != 0;
            if (igCheckbox("cut along the line drawn", &cl)) a->brush.cut_line = cl;
        }
        if (a->brush.tool == HAIR_BRUSH_COMB) {
            bool mr = a->brush.move_root != 0;
            if (igCheckbox("roots slide over the scalp", &mr)) a->brush.move_root = mr;
        }
        if (a->brush.tool == HAIR_BRUSH_FRIZZ) igSliderFloat("frizz", &a->brush.frizz, 0, 3, "%.2f cm", 0);
        {
            bool sym = a->symmetry != 0;
            if (igCheckbox("symmetry: mirror across the head", &sym)) a->symmetry = sym;
        }
        if (a->brush_shown) igText("on the hair: %.2f cm across", 2 * a->brush_radius_cm);
        igPopItemWidth();
    }
    layout_end(a, PANEL_BRUSH);
}
