/*
 * The hair tree (tree.c, paper §3, §4.4): handles and slots, and the slot
 * operations the editing files (edit.c, paste.c) build on. Never installed.
 */
#ifndef HAIR_TREE_H
#define HAIR_TREE_H

#include "context.h"

uint32_t hair__slot_of(const hair_ctx *ctx, hair_cluster c); /* HAIR__NONE if stale */
hair_cluster hair__handle_of(const hair_ctx *ctx, uint32_t slot);
/* HAIR_E_HANDLE with a message when c is stale or invalid. */
hair_result hair__check_cluster(hair_ctx *ctx, hair_cluster c, uint32_t *slot);
/* Marks the leaves at or below slot dirty. */
void hair__mark_subtree_dirty(hair_ctx *ctx, uint32_t slot);

/* ---- walks: lists of clusters in the context's pools ------------------------ */

/* A list (or a stack) of slots in one of the context's pools of
 * max_clusters entries (stack, bound_slots). hair__walk_push is the only
 * way in: it never writes past the pool and never lists a slot the walk
 * has listed before (visit marks), so even a broken tree cannot make a
 * walk loop or overflow. One walk at a time uses the marks. */
typedef struct hair__walk {
    uint32_t *at;
    uint32_t count; /* entries in at[]; a stack pops from the end */
    uint32_t cap;
} hair__walk;

void hair__walk_begin(hair_ctx *ctx, hair__walk *w, uint32_t *pool);
/* Lists slot unless it was listed (or marked) before in this walk; 1 if
 * it was added. */
int hair__walk_push(hair_ctx *ctx, hair__walk *w, uint32_t slot);
/* Marks slot as seen without listing it (the cluster a walk starts from). */
void hair__walk_mark(hair_ctx *ctx, uint32_t slot);
/* Pushes slot's children in sibling order; stops at one already seen. */
void hair__walk_push_children(hair_ctx *ctx, hair__walk *w, uint32_t slot);
/* Lists every cluster strictly below slot, parents before children
 * (breadth first, siblings in order). */
void hair__walk_subtree(hair_ctx *ctx, hair__walk *w, uint32_t slot);
/* An empty tree: every slot free, generations kept. */
void hair__tree_reset(hair_ctx *ctx);
/* Takes the first free slot; HAIR__NONE when every slot is in use (the
 * caller checks capacity first, so that never happens). */
uint32_t hair__slot_alloc(hair_ctx *ctx);
void hair__link_child(hair_ctx *ctx, uint32_t parent, uint32_t s); /* parent NONE: a root */
void hair__free_descendants(hair_ctx *ctx, uint32_t slot);
/* A byte allowed in a cluster name. */
int hair__name_byte_ok(unsigned char b);
/* Clears temporary bindings whose binder is no longer alive. */
void hair__drop_stale_binders(hair_ctx *ctx);
int hair__is_ancestor(const hair_ctx *ctx, uint32_t a, uint32_t d); /* a strictly above d */

#endif /* HAIR_TREE_H */
