/*
 * The render panel (paper §6): opacity, the full model's strands and
 * segment step, strand count and segments, the level of detail while
 * interacting (its frame budget, and what the view draws now), shadows,
 * the key and fill lights with their colours, the hair colour, the drawing
 * path, overlays, and the frame time by stage.
 */
#include "ui.h"

#include <stdio.h>

static void toggle(const char *label, int *v)
{
    bool b = *v != 0;
    if (igCheckbox(label, &b)) *v = b;
    ui_probe_item(label);
}

/* What the 3D view draws now, in two short lines whatever happens (so
 * the widgets below do not jump while it changes). */
static void lod_state(const app *a)
{
    const view_lod *l = &a->lod;
    const frame_stats *s = &a->stats;
    if (s->converged) {
        igText("still: the full model");
        igText("%u segments", s->full_segments);
    } else if (l->state == LOD_STATE_REFINING) {
        igText("refining: level %d, %.0f%%", l->refine_index, l->refining_total ? 100.0 * l->slice_done / l->refining_total : 0.0);
        igText("%u strands, step %u", l->refining.strands, l->refining.step);
    } else {
        igText("moving: %u strands, step %u", l->shown.strands, l->shown.step);
        igText("%u of %u segments", s->shown_segments, s->full_segments);
    }
}

void ui_render(app *a)
{
    hair_strand_desc sd;
    static int strands = -1, segments = -1;
    hair_strands_get_desc(a->ctx, &sd);
    if (strands < 0) { strands = (int)sd.count; segments = (int)sd.segments; }
    if (layout_begin(a, PANEL_RENDER, "Render", 0)) {
        int path = a->rs.draw_path;
        ui_push_label_width("segment step");
        igSliderFloat("alpha", &a->rs.alpha, 0.02f, 1, "%.2f", 0);
        igSliderInt("draw strands", &a->rs.lod_strands, 0, (int)sd.count, a->rs.lod_strands ? "%d" : "all", 0);
        igSliderInt("segment step", &a->rs.segment_step, 1, 8, "%d", 0);
        igSliderInt("strands", &strands, 100, 50000, "%d", ImGuiSliderFlags_Logarithmic);
        igSliderInt("segments", &segments, 2, 64, "%d", 0);
        if (ui_button("Apply strands")) app_configure_strands(a, (uint32_t)strands, (uint32_t)segments);
        igSeparator();
        /* §6: fewer strands and segments while the artist interacts */
        {
            bool on = a->lod.enabled != 0;
            if (igCheckbox("interactive level of detail", &on)) a->lod.enabled = on;
            ui_probe_item("interactive level of detail");
        }
        igSliderFloat("frame budget", &a->lod.budget_ms, 20, 500, "%.0f ms", ImGuiSliderFlags_Logarithmic);
        lod_state(a);
        igSeparator();
        toggle("shadows (opacity maps)", &a->rs.shadows); /* one set per light */
        igSliderFloat3("key light", a->rs.light, -1, 1, "%.2f", 0);
        igColorEdit3("key colour", a->rs.light_color, 0);
        toggle("fill light", &a->rs.fill);
        if (a->rs.fill) {
            igSliderFloat3("fill light", a->rs.fill_dir, -1, 1, "%.2f", 0);
            igColorEdit3("fill colour", a->rs.fill_color, 0);
        }
        igColorEdit3("hair colour", a->rs.color, 0);
        igTextUnformatted("draw the strands from:", NULL);
        igRadioButton_IntPtr("vertex buffers", &path, DRAW_BUFFERS);
        igSameLine(0, -1);
        igRadioButton_IntPtr("arrays", &path, DRAW_ARRAYS);
        igRadioButton_IntPtr("immediate (the paper's)", &path, DRAW_IMMEDIATE);
        a->rs.draw_path = path;
        toggle("antialiased lines", &a->rs.smooth);
        toggle("hair", &a->rs.show_hair);
        igSameLine(0, -1);
        toggle("head", &a->rs.show_head);
        toggle("skeletons", &a->rs.show_skeletons);
        igSameLine(0, -1);
        toggle("contours", &a->rs.show_contours);
        if (a->fit_error) {
            /* after an import as editable hair: where the tree misses its input */
            igText("colour by fit error:");
            igSameLine(0, -1);
            igRadioButton_IntPtr("off", &a->rs.fit_error_view, 0);
            igSameLine(0, -1);
            igRadioButton_IntPtr("strand", &a->rs.fit_error_view, 1);
            igSameLine(0, -1);
            igRadioButton_IntPtr("leaf", &a->rs.fit_error_view, 2);
            if (a->rs.fit_error_view) igText("blue <= 1%%, green 2.5%%, yellow 4%%, red >= 6%% of %.3g cm", (double)a->fit_mean_length);
        }
        igSeparator();
        igTextWrapped("frame %.1f ms (%.1f fps), %u segments drawn", a->stats.frame, a->stats.fps, a->stats.segments);
        igTextWrapped("update %.2f ms (%d threads), shadows %.2f, shading %.2f, ordering %.2f", a->stats.update, update_pool_threads(a->pool),
                      a->stats.shadow, a->stats.shade, a->stats.order);
        igTextWrapped("head and strands %.1f ms, copy %.1f, overlays %.1f, panels %.1f", a->stats.draw, a->stats.present, a->stats.overlay,
                      a->stats.ui);
        igTextDisabled("orbit: drag empty space; pan: right drag; zoom: wheel");
        igPopItemWidth();
    }
    layout_end(a, PANEL_RENDER);
}
