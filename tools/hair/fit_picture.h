/* The picture of a fit for `hair fit --picture` (fit_picture.c). */
#ifndef HAIR_TOOLS_FIT_PICTURE_H
#define HAIR_TOOLS_FIT_PICTURE_H

#include <hair/hair.h>

/* Float RGBA of 2 panel x panel pixels, row 0 at the top (malloc'd; NULL
 * for an unknown view or no memory): the input strands left, the model's
 * (updated) strands right coloured by the report's per-strand errors (when
 * it has them), seen along view: "front" (looking down -z), "back", "left",
 * "right" or "top". */
float *fit_picture(const hair_ref_strands *in, const hair_ctx *ctx, const hair_fit_report *rep, const char *view, int panel, int *width, int *height);

#endif
