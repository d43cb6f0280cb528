/*
 * File > Import as editable hair: strands made by another tool (TressFX,
 * cyHair, USC-HairSalon) fitted into a hair tree the artist then sculpts
 * like any model (hair_fit, paper §8). The fit runs through libhair's step
 * API a slice per frame, so the window stays live, a progress bar moves
 * and Cancel drops it at once; the model being edited is untouched (and
 * not editable) until the fit is done. Then the fitted model replaces it
 * in a context sized for it (its control points and capacities, with room
 * to subdivide), and its error report stays for the colour-by-fit-error
 * view (fit_view.c). Calls app.c, reference.c and render_gl.c.
 */
#include "app.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct fit_import {
    char path[APP_PATH_MAX];
    hair_ref_strands strands;
    hair_fit_job *job;
    void *mem;
    hair_ctx_desc needs;
    float progress;
    uint32_t budget; /* work units a frame, tuned to FRAME_MS */
    double started;
};

/* the slice of a frame the fit may take */
#define FRAME_MS 25.0

static void drop(app *a)
{
    fit_import *fi = a->fit;
    a->fit_outcome = -1; /* unless finish or cancel says otherwise */
    if (!fi) return;
    free(fi->strands.positions);
    free(fi->strands.first_point);
    free(fi->mem);
    free(fi);
    a->fit = NULL;
}

int app_fit_active(const app *a)
{
    return a->fit != NULL;
}

float app_fit_progress(const app *a)
{
    return a->fit ? a->fit->progress : 0;
}

void app_fit_cancel(app *a)
{
    if (!a->fit) return;
    app_status(a, "import as editable hair: %s cancelled at %.0f%%; the model is as it was", a->fit->path, 100.0 * a->fit->progress);
    drop(a);
    a->fit_outcome = -2;
}

int app_fit_start(app *a, const char *path, float scale, int z_up, int place_on_head, int onto_head)
{
    fit_import *fi;
    hair_fit_desc fd;
    size_t need;
    if (a->fit) {
        app_status(a, "import as editable hair: a fit is already running");
        return -1;
    }
    fi = calloc(1, sizeof *fi);
    if (!fi) {
        app_status(a, "import as editable hair: out of memory");
        return -1;
    }
    a->fit = fi;
    if (app_read_strands(a, "import as editable hair", path, scale, z_up, place_on_head, &fi->strands)) {
        drop(a);
        return -1;
    }
    snprintf(fi->path, sizeof fi->path, "%s", path);
    hair_fit_desc_init(&fd);
    hair_ctx_desc_init(&fi->needs);
    need = hair_fit_size(&fi->strands, &fd, &fi->needs);
    fi->mem = need ? malloc(need) : NULL;
    if (!need) {
        app_status(a, "import as editable hair: %.100s: no strand to fit, or more than a context can hold", path);
        drop(a);
        return -1;
    }
    if (!fi->mem || hair_fit_begin(&fi->strands, onto_head ? a->head : NULL, &fd, fi->mem, need, &fi->job) != HAIR_OK) {
        app_status(a, "import as editable hair: %.100s: %s", path, fi->mem ? "the strands cannot be fitted" : "out of memory");
        drop(a);
        return -1;
    }
    fi->budget = 2000; /* a first slice, then sized to FRAME_MS */
    a->fit_outcome = 0;
    fi->started = app_now();
    app_status(a, "import as editable hair: fitting %u strands of %.100s...", fi->strands.strand_count, path);
    return 0;
}

/* Swaps the fitted model in, in a context made for it (its control points,
 * its clusters and more, the demo's strand capacity). */
static int finish(app *a)
{
    fit_import *fi = a->fit;
    hair_fit_report rep;
    hair_fit_strand *sr;
    hair_ctx *ctx;
    void *mem;
    uint32_t i;
    sr = calloc(fi->strands.strand_count, sizeof *sr);
    if (!sr) {
        app_status(a, "import as editable hair: out of memory for the report");
        drop(a);
        return -1;
    }
    if (app_ctx_create(a, &fi->needs, &ctx, &mem)) {
        free(sr);
        drop(a);
        return -1;
    }
    hair_fit_report_init(&rep);
    rep.strand_reports = sr;
    if (hair_fit_finish(ctx, fi->job, &rep) != HAIR_OK) {
        app_status(a, "import as editable hair: %s", hair_ctx_message(ctx));
        free(mem);
        free(sr);
        drop(a);
        return -1;
    }
    app_ctx_replace(a, ctx, mem);
    /* the errors by the model's strand (its sample index) */
    app_fit_forget(a);
    a->fit_error = calloc(rep.fitted ? rep.fitted : 1, sizeof(float));
    a->fit_error_count = a->fit_error ? rep.fitted : 0;
    a->fit_mean_length = rep.mean_length;
    for (i = 0; i < fi->strands.strand_count && a->fit_error; i++)
        if (sr[i].sample < rep.fitted) a->fit_error[sr[i].sample] = sr[i].mean;
    a->path[0] = 0;
    a->saved_hash = 0; /* a new model, not saved yet */
    a->modified = 1;
    app_clear_reference(a);
    render_invalidate(a);
    app_status(a, "imported %.80s as editable hair in %.1f s: %u of %u strands in %u clusters (%u roots, %u leaves, depth %u); error mean %.2f%% p95 %.2f%% of %.3g cm",
               fi->path, app_now() - fi->started, rep.fitted, fi->strands.strand_count, rep.clusters, rep.roots, rep.leaves, rep.max_depth,
               100 * (double)rep.mean_rel, 100 * (double)rep.p95_rel, (double)rep.mean_length);
    free(sr);
    drop(a);
    a->fit_outcome = 1;
    return 0;
}

int app_fit_frame(app *a)
{
    fit_import *fi = a->fit;
    double t0;
    float p = 0;
    if (!fi) return 0;
    t0 = app_now();
    if (hair_fit_step(fi->job, fi->budget, &p) != HAIR_OK) {
        app_status(a, "import as editable hair: %s", hair_fit_message(fi->job));
        drop(a);
        return -1;
    }
    fi->progress = p;
    {
        /* the next slice sized to take about FRAME_MS */
        double ms = 1e3 * (app_now() - t0);
        double scale = ms > 0.1 ? FRAME_MS / ms : 4.0;
        if (scale > 4) scale = 4;
        if (scale < 0.25) scale = 0.25;
        fi->budget = (uint32_t)(fi->budget * scale) > 100 ? (uint32_t)(fi->budget * scale) : 100;
    }
    if (p >= 1) return finish(a);
    return 0;
}

int app_fit_wait(app *a)
{
    while (a->fit)
        if (app_fit_frame(a)) return -1;
    return 0;
}

void app_fit_forget(app *a)
{
    free(a->fit_error);
    a->fit_error = NULL;
    a->fit_error_count = 0;
    a->rs.fit_error_view = 0;
}
