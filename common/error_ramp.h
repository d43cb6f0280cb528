/*
 * The colour of a fit error, shared by `hair fit --picture` and the demo's
 * colour-by-fit-error view so both read the same: rel is the error over the
 * mean strand length; blue up to 1%, through green (2.5%) and yellow (4%)
 * to red at 6% (the fit's p95 target) and beyond.
 */
#ifndef HAIR_TOOLS_ERROR_RAMP_H
#define HAIR_TOOLS_ERROR_RAMP_H

void error_ramp(float rel, float rgb[3]);

#endif
