/*
 * The fitter's input strands: polylines of any vertex count read where the
 * caller keeps them, checked one by one (a strand that cannot be fitted is
 * left out with its reason, never fixed up) and walked by arc length, the
 * parameter every comparison of strands uses (strands of different vertex
 * counts and spacings are compared after arc-length resampling).
 */
#include "fit.h"

uint32_t hair__fit_check_line(const hair__fit_line *l, float *length)
{
    double len = 0;
    uint32_t j;
    *length = 0;
    for (j = 0; j < 3 * l->n; j++)
        if (!hair__finite(l->p[j]) || l->p[j] > 1e6f || l->p[j] < -1e6f) return HAIR_FIT_NOT_FINITE;
    if (l->n < 2) return HAIR_FIT_ONE_VERTEX;
    for (j = 0; j + 1 < l->n; j++) len += sqrtf(hair__dist2(l->p + 3 * j, l->p + 3 * j + 3));
    *length = (float)len;
    /* shorter than a micrometre in cm, or than float rounding at its place */
    if (!(*length > 1e-4f) || !(*length > 1e-6f * (1.0f + sqrtf(hair__dot3(l->p, l->p))))) return HAIR_FIT_ZERO_LENGTH;
    return HAIR_FIT_OK;
}

void hair__fit_walk(const hair__fit_line *l, float s, uint32_t *seg, float *at, float out[3])
{
    uint32_t j = *seg;
    float a = *at;
    for (;;) {
        const float *p = l->p + 3 * j, *q = p + 3;
        float len;
        if (j + 1 >= l->n) {
            memcpy(out, l->p + 3 * (l->n - 1), 3 * sizeof(float));
            break;
        }
        len = sqrtf(hair__dist2(p, q));
        if (s <= a + len || j + 2 >= l->n) {
            float f = len > 0 ? (s - a) / len : 0.0f;
            int c;
            if (f < 0) f = 0;
            if (f > 1) f = 1;
            for (c = 0; c < 3; c++) out[c] = p[c] + f * (q[c] - p[c]);
            break;
        }
        a += len;
        j++;
    }
    *seg = j;
    *at = a;
}

void hair__fit_resample(const hair__fit_line *l, float length, uint32_t count, float *out)
{
    uint32_t seg = 0, i;
    float at = 0;
    for (i = 0; i < count; i++) hair__fit_walk(l, length * (float)i / (float)(count - 1), &seg, &at, out + 3 * i);
    memcpy(out + 3 * (count - 1), l->p + 3 * (l->n - 1), 3 * sizeof(float));
}

/* ---- order statistics ------------------------------------------------------------ */

/* The k-th smallest of a[0..n) (reorders a; Hoare's selection): medians
 * and percentiles of the strands' lengths and errors. */
float hair__fit_select(float *a, uint32_t n, uint32_t k)
{
    uint32_t lo = 0, hi = n - 1;
    while (lo < hi) {
        float pivot = a[lo + (hi - lo) / 2];
        uint32_t i = lo, j = hi;
        while (i <= j) {
            while (a[i] < pivot) i++;
            while (a[j] > pivot) j--;
            if (i <= j) {
                float t = a[i];
                a[i] = a[j];
                a[j] = t;
                i++;
                if (j == 0) break;
                j--;
            }
        }
        if (k <= j) hi = j;
        else if (k >= i) lo = i;
        else break;
    }
    return a[k];
}
