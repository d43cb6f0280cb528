/*
 * Timing for the benches and the demo's --bench: a monotonic clock and the
 * median, minimum and maximum of a set of runs (the figures bench/ reports).
 */
#ifndef HAIR_COMMON_TIMING_H
#define HAIR_COMMON_TIMING_H

/* Seconds since an arbitrary start, monotonic. */
double timing_now(void);
/* CPU seconds the calling thread has used: a figure a loaded machine
 * inflates less than the clock (no waiting for a core in it). */
double timing_thread_cpu(void);
/* The median of v[0..n) (n >= 1); sorts v in place. */
double timing_median(double *v, int n);
/* The smallest and the largest of v[0..n) (n >= 1). */
double timing_min(const double *v, int n);
double timing_max(const double *v, int n);

#endif
