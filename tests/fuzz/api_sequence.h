/*
 * Sequences of public calls decoded from bytes (api_sequence.c): the one
 * decoder behind the libFuzzer target fuzz_api.c (make fuzz) and the
 * deterministic driver of the C tests (tests/test_api_sequence.c).
 */
#ifndef HAIR_TEST_API_SEQUENCE_H
#define HAIR_TEST_API_SEQUENCE_H

#include <stddef.h>
#include <stdint.h>

/* What one run did, for the driver's report. */
typedef struct api_sequence_stats {
    uint32_t calls;        /* public calls made */
    uint32_t failed_calls; /* of those, calls that returned an error */
    uint32_t updates;      /* strand updates checked */
    uint32_t undone;       /* undo steps taken at the end */
    uint32_t exact_end;    /* 1 when the end state was undone to the start's hash */
    uint32_t brushed;      /* brush samples that changed clusters */
} api_sequence_stats;

/* Runs the calls `data` encodes on a small context (40 clusters, 500
 * strands, a 64 KiB undo journal; the first byte picks the control points
 * and now and then a 4 KiB journal or none), checking after every call the
 * context's guard words, that a failed call left the model's hash and
 * history as they were, the tree's links, the temporary bindings, every
 * skeleton root and strand root on the scalp (after edits that move roots
 * and scalp-contour edits too), that every branch's curls fit the strands'
 * segments and read back as set, the strands' owners, that the updated
 * strands are those a whole regeneration makes, and that
 * undo and redo return each state's hash; at the end, that undoing
 * everything returns the hash the history started from. Returns 0 when
 * every check held; else 1 with the failed check and the call that broke
 * it in why. stats may be NULL. */
int api_sequence_run(const uint8_t *data, size_t size, api_sequence_stats *stats, char *why, size_t why_cap);

#endif
