/*
 * The hair-tree panel (paper §3, §5.3): the GC hierarchy as a tree to
 * expand, select, rename and delete, each cluster under its name (or its
 * place, "root 3 / 2 / 5"). A cluster picked elsewhere (the 3D view, the
 * scalp, the keys) is opened to and scrolled into view.
 */
#include "ui.h"

#include <stdio.h>
#include <string.h>

static char rename_buf[HAIR_MAX_NAME + 1]; /* the model's own limit */
static uint32_t rename_id;
static uint64_t rename_version; /* the model's version the buffer was filled at (undo renames too) */

/* The path to a selection made outside the tree, to open and scroll to. */
static uint32_t reveal[HAIR_MAX_DEPTH + 2];
static int reveal_n, reveal_pending;
static uint32_t seen_sel;

/* Strands are owned by leaves only (§4.3): a cluster's count is its
 * leaves' sum. The walk is a few thousand nodes at most, cheap per frame. */
static uint32_t subtree_strands(const app *a, hair_cluster c, int depth)
{
    hair_cluster_info ci;
    hair_cluster k;
    uint32_t n = 0;
    ci.struct_size = sizeof ci;
    if (hair_cluster_get_info(a->ctx, c, &ci) != HAIR_OK) return 0;
    if (!ci.children || depth >= HAIR_MAX_DEPTH) return ci.strand_count;
    for (k = ci.first_child; k.id; k = hair_cluster_next_sibling(a->ctx, k)) n += subtree_strands(a, k, depth + 1);
    return n;
}

static int on_reveal_path(uint32_t id)
{
    int i;
    for (i = 0; i < reveal_n; i++)
        if (reveal[i] == id) return 1;
    return 0;
}

static void node(app *a, hair_cluster c, int depth, int *clicked)
{
    hair_cluster_info ci;
    char name[HAIR_MAX_NAME + 64];
    int open, flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick | ImGuiTreeNodeFlags_SpanAvailWidth;
    ci.struct_size = sizeof ci;
    if (hair_cluster_get_info(a->ctx, c, &ci) != HAIR_OK) return;
    if (!ci.children) flags |= ImGuiTreeNodeFlags_Leaf;
    if (c.id == a->sel.id) flags |= ImGuiTreeNodeFlags_Selected;
    app_cluster_name(a, c, name, sizeof name);
    if (reveal_pending && c.id != a->sel.id && on_reveal_path(c.id)) igSetNextItemOpen(true, ImGuiCond_Always);
    open = igTreeNodeEx_Ptr((const void *)(uintptr_t)c.id, flags, "%s  (%u strands)", name, ci.children ? subtree_strands(a, c, depth) : ci.strand_count);
    if (reveal_pending && c.id == a->sel.id) {
        igSetScrollHereY(0.5f);
        reveal_pending = 0;
    }
    if (igIsItemClicked(ImGuiMouseButton_Left)) {
        app_select(a, c, a->sel_cp);
        *clicked = 1;
    }
    if (open) {
        hair_cluster k;
        if (depth < HAIR_MAX_DEPTH)
            for (k = hair_cluster_first_child(a->ctx, c); k.id; k = hair_cluster_next_sibling(a->ctx, k)) node(a, k, depth + 1, clicked);
        igTreePop();
    }
}

/* A selection the tree did not make: open its ancestors, scroll to it. */
static void follow_selection(const app *a)
{
    hair_cluster c = a->sel;
    if (a->sel.id == seen_sel) return;
    seen_sel = a->sel.id;
    reveal_n = 0;
    while (c.id && reveal_n < HAIR_MAX_DEPTH + 2) {
        reveal[reveal_n++] = c.id;
        c = hair_cluster_parent(a->ctx, c);
    }
    reveal_pending = reveal_n > 0;
}

void ui_tree(app *a)
{
    hair_model_stats st;
    hair_cluster c;
    if (layout_begin(a, PANEL_TREE, "Hair tree", 0)) {
        int clicked = 0;
        st.struct_size = sizeof st;
        hair_model_get_stats(a->ctx, &st);
        igTextWrapped("%u clusters: %u roots, %u leaves, depth %u", st.clusters, st.roots, st.leaves, st.max_depth);
        if (a->sel.id) {
            if (rename_id != a->sel.id || rename_version != (uint64_t)a->version) {
                /* its own name, empty when it has none (not its place in the tree) */
                if (hair_cluster_get_name(a->ctx, a->sel, rename_buf, sizeof rename_buf) < 0) rename_buf[0] = 0;
                rename_id = a->sel.id;
                rename_version = (uint64_t)a->version;
            }
            ui_push_label_width("name  Delete");
            if (igInputText("name", rename_buf, sizeof rename_buf, ImGuiInputTextFlags_EnterReturnsTrue, NULL, NULL)) (void)app_rename(a, a->sel, rename_buf);
            ui_probe_item("name");
            igPopItemWidth();
            igSameLine(0, -1);
            if (ui_button("Delete")) app_delete(a);
        }
        igSeparator();
        follow_selection(a);
        if (igBeginChild_Str("tree", v2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar)) {
            for (c = hair_cluster_first_root(a->ctx); c.id; c = hair_cluster_next_sibling(a->ctx, c)) node(a, c, 0, &clicked);
        }
        igEndChild();
        if (clicked) { /* the tree's own click: already in view */
            seen_sel = a->sel.id;
            reveal_pending = 0;
        }
    }
    layout_end(a, PANEL_TREE);
}
