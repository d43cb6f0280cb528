/*
 * The render panel (paper §6): opacity, level of detail, strand count and
 * segments, shadows, light, colour, the drawing path, overlays, and the
 * frame time by stage.
 */
#include "app.h"
#include "imgui_c.h"

static ImVec2 v2(float x, float y)
{
    ImVec2 r;
    r.x = x;
    r.y = y;
    return r;
}

static void toggle(const char *label, int *v)
{
    bool b = *v != 0;
    if (igCheckbox(label, &b)) *v = b;
}

void ui_render(app *a)
{
    hair_strand_desc sd;
    static int strands = -1, segments = -1;
    hair_strands_get_desc(a->ctx, &sd);
    if (strands < 0) { strands = (int)sd.count; segments = (int)sd.segments; }
    igSetNextWindowPos(v2((float)a->width - 330, 30), ImGuiCond_FirstUseEver, v2(0, 0));
    igSetNextWindowSize(v2(320, 420), ImGuiCond_FirstUseEver);
    if (igBegin("Render", NULL, 0)) {
        igSliderFloat("alpha", &a->rs.alpha, 0.02f, 1, "%.2f", 0);
        igSliderInt("draw strands", &a->rs.lod_strands, 0, (int)sd.count, a->rs.lod_strands ? "%d" : "all", 0);
        igSliderInt("segment step", &a->rs.segment_step, 1, 8, "%d", 0);
        igSliderInt("strands", &strands, 100, 50000, "%d", ImGuiSliderFlags_Logarithmic);
        igSliderInt("segments", &segments, 2, 64, "%d", 0);
        if (igButton("Apply strands", v2(0, 0))) app_configure_strands(a, (uint32_t)strands, (uint32_t)segments);
        toggle("shadows (opacity maps)", &a->rs.shadows);
        igSliderFloat3("light", a->rs.light, -1, 1, "%.2f", 0);
        igColorEdit3("hair colour", a->rs.color, 0);
        toggle("vertex arrays (else immediate mode)", &a->rs.vertex_arrays);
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
        igText("frame %.1f ms (%.1f fps), %u segments", a->stats.frame, a->stats.frame > 0 ? 1000.0 / a->stats.frame : 0.0, a->stats.segments);
        igText("update %.2f (%d threads)  shadows %.2f  shading %.2f", a->stats.update, update_pool_threads(a->pool), a->stats.shadow,
               a->stats.shade);
        igText("ordering %.2f  draw %.2f  overlays %.2f  ui %.2f ms", a->stats.order, a->stats.draw, a->stats.overlay, a->stats.ui);
        igText("orbit: drag empty space; pan: right drag; zoom: wheel");
    }
    igEnd();
}
