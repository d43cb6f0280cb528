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
/* An empty tree: every slot free, generations kept. */
void hair__tree_reset(hair_ctx *ctx);
/* Takes the first free slot. The caller has checked capacity. */
uint32_t hair__slot_alloc(hair_ctx *ctx);
void hair__link_child(hair_ctx *ctx, uint32_t parent, uint32_t s); /* parent NONE: a root */
void hair__free_descendants(hair_ctx *ctx, uint32_t slot);
/* A byte allowed in a cluster name. */
int hair__name_byte_ok(unsigned char b);
/* Clears temporary bindings whose binder is no longer alive. */
void hair__drop_stale_binders(hair_ctx *ctx);
int hair__is_ancestor(const hair_ctx *ctx, uint32_t a, uint32_t d); /* a strictly above d */

#endif /* HAIR_TREE_H */
