/*
 * The level of detail the render passes share (order.c, paper §6). Never
 * installed.
 */
#ifndef HAIR_ORDER_H
#define HAIR_ORDER_H

#include "context.h"

/* Vertices from one drawn vertex to the next (hair_lod.segment_step, >= 1). */
uint32_t hair__lod_step(const hair_lod *lod);

#endif /* HAIR_ORDER_H */
