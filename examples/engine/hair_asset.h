/*
 * A hair asset as an engine holds it: a model file loaded into a libhair
 * runtime context sized to it (HAIR_CTX_RUNTIME, hair_ctx_desc_for_model),
 * its strands regenerated on the engine's job system (hair_update_range),
 * a level of detail picked from the camera distance, and the strands
 * streamed into a vertex array for the GPU.
 */
#ifndef HAIR_ENGINE_HAIR_ASSET_H
#define HAIR_ENGINE_HAIR_ASSET_H

#include <hair/hair.h>

#include "jobs.h"

typedef struct hair_asset {
    hair_ctx *ctx;
    void *ctx_mem;
    size_t ctx_bytes, file_bytes;
    uint32_t strands, vertices_per_strand;
    uint32_t *by_sample;     /* strand indices in root sample order: any prefix is an even subset */
    uint32_t *leaves;        /* the leaves that own strands, for the gusts */
    uint32_t leaf_count;
    hair_gc *rest;           /* those leaves' GCs as loaded */
    unsigned char *bent;     /* per leaf: a gust holds it bent */
    uint64_t gust_seed;
} hair_asset;

/* The level of detail of one frame: the first `strands` in sample order,
 * every `step`-th vertex (the tip always). */
typedef struct hair_lod_pick {
    uint32_t strands, step;
} hair_lod_pick;

/* The bytes of the model file at path, or of a built-in style when path
 * is "builtin:NAME" (made in a full context and saved to memory, as an
 * asset pipeline would): malloc'd, NULL with the reason on stderr. */
void *hair_asset_file(const char *path, size_t *bytes);
/* Loads a model file's bytes (named `what` in messages) into a context
 * sized to it. 0, or -1 with the reason on stderr. */
int hair_asset_load(hair_asset *a, const void *file, size_t bytes, const char *what);
void hair_asset_free(hair_asset *a);

/* Regenerates what changed (everything after a load) on the job system;
 * returns the strands it had to make (hair_update_pending). The first
 * update also indexes the strands (sample order, leaves). */
uint32_t hair_asset_update(hair_asset *a, jobs *j);

/* An edit, as a tool or gameplay makes one: a gust bends the tips of a
 * random tenth of the leaves (hair_cluster_set_gc; they are regenerated
 * by the next update), or restores the bent ones (strength 0). */
void hair_asset_gust(hair_asset *a, float strength);

/* The level of detail for a camera `distance` cm away. */
hair_lod_pick hair_asset_lod(const hair_asset *a, float distance);

/* The strand buffer goes to the GPU as it is (hair_strands_get_view: one
 * contiguous array of xyz floats), whenever hair_strands_serial changes;
 * the level of detail is an index buffer into it: line strips, one per
 * strand of the prefix, with primitive restart (0xFFFFFFFF) between them.
 * Returns the index count written to indices (hair_asset_max_indices). */
uint32_t hair_asset_max_indices(const hair_asset *a);
uint32_t hair_asset_indices(const hair_asset *a, hair_lod_pick lod, uint32_t *indices);

#endif
