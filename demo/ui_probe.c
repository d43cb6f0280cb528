/*
 * The probe of the Xvfb tests (`hair-demo --ui-probe FILE`): each frame the
 * panels report the screen rectangles of the widgets a test clicks
 * (buttons, menus, menu items, text fields: "item LABEL x0 y0 x1 y1") and
 * of the panels ("window NAME x y w h"; only what is on the screen), and the frame ends with the
 * model's state ("state key=value ..."). The file is replaced (written
 * beside, then renamed) whenever its text changes, so a test polling it
 * never reads half of it. Without --ui-probe every call returns at once.
 */
#define _POSIX_C_SOURCE 200809L
#include "ui.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PROBE_BYTES 65536

static char probe_path[APP_PATH_MAX];
static char text[PROBE_BYTES], last[PROBE_BYTES];
static size_t used;

void ui_probe_open(const char *path)
{
    snprintf(probe_path, sizeof probe_path, "%s", path ? path : "");
    used = 0;
    last[0] = 0;
}

int ui_probe_enabled(void)
{
    return probe_path[0] != 0;
}

static void add(const char *fmt_kind, const char *name, float a, float b, float c, float d)
{
    int n;
    char clean[160];
    size_t i;
    /* one token: spaces become underscores ("Save as..." -> "Save_as...") */
    snprintf(clean, sizeof clean, "%s", name);
    for (i = 0; clean[i]; i++)
        if (clean[i] == ' ' || clean[i] == '\n' || clean[i] == '\t') clean[i] = '_';
    n = snprintf(text + used, sizeof text - used, "%s %s %.0f %.0f %.0f %.0f\n", fmt_kind, clean, (double)a, (double)b, (double)c, (double)d);
    if (n > 0 && (size_t)n < sizeof text - used) used += (size_t)n;
}

/* A window's first frame is laid out unseen (an auto-sized popup is
 * placed once its size is known): nothing of it is reported until then. */
void ui_probe_item(const char *label)
{
    ImVec2 lo, hi;
    if (!probe_path[0] || igIsWindowAppearing() || !igIsItemVisible()) return; /* scrolled out of its panel: not clickable */
    igGetItemRectMin(&lo);
    igGetItemRectMax(&hi);
    add("item", label, lo.x, lo.y, hi.x, hi.y);
}

void ui_probe_text(const char *name, const char *value)
{
    int n;
    if (!probe_path[0] || igIsWindowAppearing()) return;
    n = snprintf(text + used, sizeof text - used, "text %s %s\n", name, value);
    if (n > 0 && (size_t)n < sizeof text - used) used += (size_t)n;
}

void ui_probe_window(const char *name)
{
    ImVec2 p, s;
    if (!probe_path[0] || igIsWindowAppearing()) return;
    igGetWindowPos(&p);
    igGetWindowSize(&s);
    add("window", name, p.x, p.y, s.x, s.y);
}

void ui_probe_frame_end(app *a)
{
    hair_model_stats st;
    FILE *f;
    char tmp[APP_PATH_MAX + 8], name[HAIR_MAX_NAME + 64];
    int n;
    size_t i;
    if (!probe_path[0]) return;
    st.struct_size = sizeof st;
    hair_model_get_stats(a->ctx, &st);
    app_cluster_name(a, a->sel, name, sizeof name);
    for (i = 0; name[i]; i++)
        if (name[i] == ' ') name[i] = '_';
    n = snprintf(text + used, sizeof text - used,
                 "state modified=%d clusters=%u selected=%u name=%s hash=%016llx segments=%u full_segments=%u converged=%d window=%dx%d "
                 "view=%d,%d,%d,%d active=%d typing=%d shadows=%d brush=%d head=%s path=%s\n",
                 a->modified, st.clusters, a->sel.id, a->sel.id ? name : "-", (unsigned long long)hair_model_hash(a->ctx), a->stats.segments,
                 a->stats.full_segments, a->stats.converged, a->win_w, a->win_h, a->view_x, a->view_y, a->view_w, a->view_h,
                 igIsAnyItemActive(), demo_imgui_want_text_input(), a->rs.shadows, a->brush.on,
                 a->head_builtin ? "procedural" : a->head_path, a->path[0] ? a->path : "-");
    if (n > 0 && (size_t)n < sizeof text - used) used += (size_t)n;
    n = snprintf(text + used, sizeof text - used, "status %s\n", a->status);
    if (n > 0 && (size_t)n < sizeof text - used) used += (size_t)n;
    if (strcmp(text, last)) {
        snprintf(tmp, sizeof tmp, "%s.tmp", probe_path);
        if ((f = fopen(tmp, "w"))) {
            fputs(text, f);
            if (fclose(f) == 0) rename(tmp, probe_path);
        }
        memcpy(last, text, used + 1);
    }
    used = 0;
    text[0] = 0;
}
