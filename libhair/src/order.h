/*
 * The level of detail the render passes share (order.c, paper §6). Never
 * installed.
 */
#ifndef HAIR_ORDER_H
#define HAIR_ORDER_H

#include "context.h"

/* 1 when output strand `strand` is drawn at this level of detail (lod
 * NULL: every strand). */
int hair__lod_keep(const hair_ctx *ctx, const hair_lod *lod, uint32_t strand);

/* Vertices from one drawn vertex to the next (hair_lod.segment_step, >= 1). */
uint32_t hair__lod_step(const hair_lod *lod);

#endif /* HAIR_ORDER_H */
