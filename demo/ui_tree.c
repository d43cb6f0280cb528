/*
 * The hair-tree panel (paper §3, §5.3): the GC hierarchy as a tree to
 * expand, select, rename and delete.
 */
#include "app.h"
#include "imgui_c.h"

#include <stdio.h>
#include <string.h>

static char rename_buf[HAIR_MAX_NAME + 1]; /* the model's own limit */
static uint32_t rename_id;
static uint64_t rename_version; /* the model's version the buffer was filled at (undo renames too) */

static ImVec2 v2(float x, float y)
{
    ImVec2 r;
    r.x = x;
    r.y = y;
    return r;
}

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

static void node(app *a, hair_cluster c, int depth)
{
    hair_cluster_info ci;
    char name[64];
    int open, flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick | ImGuiTreeNodeFlags_SpanAvailWidth;
    ci.struct_size = sizeof ci;
    if (hair_cluster_get_info(a->ctx, c, &ci) != HAIR_OK) return;
    if (!ci.children) flags |= ImGuiTreeNodeFlags_Leaf;
    if (c.id == a->sel.id) flags |= ImGuiTreeNodeFlags_Selected;
    app_cluster_name(a, c, name, sizeof name);
    open = igTreeNodeEx_Ptr((const void *)(uintptr_t)c.id, flags, "%s  (%u children, %u strands)", name, ci.children,
                           ci.children ? subtree_strands(a, c, depth) : ci.strand_count);
    if (igIsItemClicked(ImGuiMouseButton_Left)) app_select(a, c, a->sel_cp);
    if (open) {
        hair_cluster k;
        if (depth < HAIR_MAX_DEPTH)
            for (k = hair_cluster_first_child(a->ctx, c); k.id; k = hair_cluster_next_sibling(a->ctx, k)) node(a, k, depth + 1);
        igTreePop();
    }
}

void ui_tree(app *a)
{
    hair_model_stats st;
    hair_cluster c;
    igSetNextWindowPos(v2(10, 30), ImGuiCond_FirstUseEver, v2(0, 0));
    igSetNextWindowSize(v2(330, 330), ImGuiCond_FirstUseEver);
    if (igBegin("Hair tree", NULL, 0)) {
        st.struct_size = sizeof st;
        hair_model_get_stats(a->ctx, &st);
        igText("%u clusters: %u roots, %u leaves, depth %u", st.clusters, st.roots, st.leaves, st.max_depth);
        if (a->sel.id) {
            if (rename_id != a->sel.id || rename_version != (uint64_t)a->version) {
                /* its own name, empty when it has none (not "cluster N") */
                if (hair_cluster_get_name(a->ctx, a->sel, rename_buf, sizeof rename_buf) < 0) rename_buf[0] = 0;
                rename_id = a->sel.id;
                rename_version = (uint64_t)a->version;
            }
            if (igInputText("name", rename_buf, sizeof rename_buf, ImGuiInputTextFlags_EnterReturnsTrue, NULL, NULL)) (void)app_rename(a, a->sel, rename_buf);
            igSameLine(0, -1);
            if (igButton("Delete", v2(0, 0))) app_delete(a);
        }
        igSeparator();
        if (igBeginChild_Str("tree", v2(0, 0), false, 0)) {
            for (c = hair_cluster_first_root(a->ctx); c.id; c = hair_cluster_next_sibling(a->ctx, c)) node(a, c, 0);
        }
        igEndChild();
    }
    igEnd();
}
