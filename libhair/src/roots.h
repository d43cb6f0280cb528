/*
 * Explicit strand roots (roots.c): a model that carries its strands' own
 * roots instead of sampling them (a fitted one). Never installed.
 */
#ifndef HAIR_ROOTS_H
#define HAIR_ROOTS_H

#include "context.h"
#include "bytes.h"

/* hair__sample_roots with explicit roots: their (u, v) and scalp points. */
void hair__roots_sample(hair_ctx *ctx);
/* Output strand i (sample j, owner slot o) takes its root's eta, and its
 * (r, theta) when o is the leaf they were given for. */
void hair__roots_apply(hair_ctx *ctx, uint32_t i, uint32_t j, uint32_t o);
/* Back to sampled roots (a built-in style, a cleared model). */
void hair__roots_clear(hair_ctx *ctx);
/* The model file's ROOT chunk (docs/model-format.md): its payload written,
 * validated (message: "field = value ...", the fault's offset in the
 * payload in *at) and read into the context. */
#define HAIR__ROOT_RECORD 24u
void hair__roots_write(const hair_ctx *ctx, hair__wr *w);
hair_result hair__roots_check(const unsigned char *p, size_t size, uint32_t strands, size_t *at, char *msg, size_t cap);
void hair__roots_read(hair_ctx *ctx, const unsigned char *p);

#endif /* HAIR_ROOTS_H */
