/*
 * What the artist calls a cluster, in the tree and in every message: its
 * own name when it has one (saved with the model, hair_cluster_set_name),
 * else its place in the hair tree counted from 1, "root 3 / 2 / 5" (the
 * 5th child of the 2nd child of the 3rd root), never a raw handle.
 */
#include "app.h"

#include <stdio.h>
#include <string.h>

/* 1-based position of c among its siblings. */
static uint32_t sibling_number(const app *a, hair_cluster c)
{
    uint32_t n = 1;
    hair_cluster p = hair_cluster_prev_sibling(a->ctx, c);
    while (p.id && n < 100000) {
        n++;
        p = hair_cluster_prev_sibling(a->ctx, p);
    }
    return n;
}

const char *app_cluster_path(const app *a, hair_cluster c, char *buf, size_t cap)
{
    uint32_t number[HAIR_MAX_DEPTH + 1];
    int depth = 0, i;
    size_t used;
    if (!cap) return buf;
    buf[0] = 0;
    if (!c.id || !hair_cluster_valid(a->ctx, c)) {
        snprintf(buf, cap, "no cluster");
        return buf;
    }
    while (c.id && depth <= HAIR_MAX_DEPTH) {
        number[depth++] = sibling_number(a, c);
        c = hair_cluster_parent(a->ctx, c);
    }
    used = (size_t)snprintf(buf, cap, "root %u", number[depth - 1]);
    for (i = depth - 2; i >= 0 && used < cap; i--) used += (size_t)snprintf(buf + used, cap - used, " / %u", number[i]);
    return buf;
}

const char *app_cluster_name(const app *a, hair_cluster c, char *buf, size_t cap)
{
    if (c.id && hair_cluster_valid(a->ctx, c) && hair_cluster_get_name(a->ctx, c, buf, (uint32_t)cap) > 0) return buf;
    return app_cluster_path(a, c, buf, cap);
}
