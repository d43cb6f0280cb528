/*
 * Colour by fit error, after an import as editable hair (import_fit.c):
 * each strand, or each leaf cluster as the tree is now, coloured from blue
 * (within 1% of the mean strand length) through green and yellow to red
 * (6% and beyond), the ramp of `hair fit --picture` (common/error_ramp.h),
 * at the brightness the shading gave it. Strands the fit did not make
 * (added since) are grey. render_gl.c calls it after shading; it calls
 * nothing of the demo.
 */
#include "app.h"
#include "../common/error_ramp.h"

#include <stdlib.h>

typedef struct strand_error {
    uint32_t owner, strand;
    float rel;
} strand_error;

static int by_owner(const void *x, const void *y)
{
    const strand_error *p = x, *q = y;
    return p->owner != q->owner ? (p->owner < q->owner ? -1 : 1) : (p->strand > q->strand) - (p->strand < q->strand);
}

/* Each drawn strand's relative error: its own, or its leaf's mean (the
 * leaves as they are now, after any edit); -1 for strands the fit did not
 * make (added since). */
static int strand_errors(app *a, strand_error *e, uint32_t strands)
{
    uint32_t i, j;
    for (i = 0; i < strands; i++) {
        hair_strand_info si;
        si.struct_size = sizeof si;
        if (hair_strand_get_info(a->ctx, i, &si) != HAIR_OK) return -1;
        e[i].owner = si.owner.id;
        e[i].strand = i;
        e[i].rel = si.sample < a->fit_error_count ? a->fit_error[si.sample] / a->fit_mean_length : -1;
    }
    if (a->rs.fit_error_view != 2) return 0;
    qsort(e, strands, sizeof *e, by_owner);
    for (i = 0; i < strands; i = j) {
        double sum = 0;
        uint32_t n = 0, k;
        for (j = i; j < strands && e[j].owner == e[i].owner; j++)
            if (e[j].rel >= 0) sum += e[j].rel, n++;
        for (k = i; k < j; k++)
            if (e[k].rel >= 0) e[k].rel = (float)(sum / n);
    }
    return 0;
}

void app_fit_colour(app *a, float *rgb, uint32_t strands, uint32_t vps)
{
    strand_error *e;
    uint32_t i, k;
    if (!a->rs.fit_error_view || !a->fit_error || !strands || !(a->fit_mean_length > 0)) return;
    e = malloc(sizeof *e * strands);
    if (!e || strand_errors(a, e, strands)) {
        free(e);
        return;
    }
    for (i = 0; i < strands; i++) {
        float c[3] = {0.5f, 0.5f, 0.5f}; /* grey: a strand the fit did not make */
        if (e[i].rel >= 0) error_ramp(e[i].rel, c);
        for (k = 0; k < vps; k++) {
            /* the ramp's hue at the shading's brightness */
            float *q = rgb + 3 * ((size_t)e[i].strand * vps + k), lum = 0.35f + 0.65f * (q[0] + q[1] + q[2]) / 1.2f;
            q[0] = c[0] * lum;
            q[1] = c[1] * lum;
            q[2] = c[2] * lum;
        }
    }
    free(e);
}
