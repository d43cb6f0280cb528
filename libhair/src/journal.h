/*
 * The undo journal (journal.c): records of slot images (and of the
 * scalp-space areas: density map bands, partings) in the context's own
 * memory, opened and closed around every change of the model. Never
 * installed.
 */
#ifndef HAIR_JOURNAL_H
#define HAIR_JOURNAL_H

#include "context.h"

#define HAIR__REC_TOPOLOGY 1u /* the tree changed: reassign owners after undo */

/* Forgets every record (the slots they refer to are gone or remade). */
void hair__journal_reset(hair_ctx *ctx);
/* Opens a record (or adds flags to the open one). */
void hair__journal_open(hair_ctx *ctx, uint32_t flags);
/* Saves slot into the open record before it changes (once per record). */
void hair__touch(hair_ctx *ctx, uint32_t slot);
/* Areas of scalp-space state a record saves apart from the slots: one band
 * of HAIR__DENSITY_BAND_ROWS rows of the density map, one parting. */
#define HAIR__AREA_DENSITY 1u
#define HAIR__AREA_PARTING 2u
/* Saves area `kind`'s part `index` into the open record before it changes
 * (once per record). */
void hair__touch_area(hair_ctx *ctx, uint32_t kind, uint32_t index);
void hair__journal_close(hair_ctx *ctx);
/* Drops the open record: the operation failed and restored itself. */
void hair__journal_discard(hair_ctx *ctx);
/* Restores the model from the open record and drops it; 0 if the record
 * cannot (no journal, or it overflowed). */
int hair__journal_revert(hair_ctx *ctx);

#endif /* HAIR_JOURNAL_H */
