/*
 * Keeping the hair out of the head (paper §5.4): the head's closest point
 * transform, built the first time the artist turns avoidance on and again
 * for every head loaded, then attached to the model for strands,
 * skeletons or both. An interactive demo builds it on a thread of its own
 * (a third of a second or more at 128^3) with a progress bar while the
 * artist goes on working; avoidance starts when it is done. Headless runs
 * build it at once, so a script's next line sees it.
 */
#include "ui.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

/* 128^3 nodes over the head's box (about 0.5 cm voxels on a head). */
#define COLLIDER_NODES 128u

static struct grid_build {
    pthread_t thread;
    pthread_mutex_t lock;
    int running, finished, cancel;
    float progress;
    hair_result result;
    hair_cpt *cpt;
    void *mem;
    const hair_mesh *mesh;
    double t0;
} gb = {.lock = PTHREAD_MUTEX_INITIALIZER};

static int32_t on_progress(void *user, float fraction)
{
    int cancel;
    (void)user;
    pthread_mutex_lock(&gb.lock);
    gb.progress = fraction;
    cancel = gb.cancel;
    pthread_mutex_unlock(&gb.lock);
    return cancel;
}

static void *builder(void *arg)
{
    hair_result r;
    (void)arg;
    r = hair_cpt_build(gb.cpt, gb.mesh, on_progress, NULL);
    pthread_mutex_lock(&gb.lock);
    gb.result = r;
    gb.finished = 1;
    pthread_mutex_unlock(&gb.lock);
    return NULL;
}

static int allocate(app *a, hair_cpt **cpt, void **mem)
{
    hair_cpt_desc d;
    size_t bytes;
    hair_cpt_desc_init(&d);
    d.nx = d.ny = d.nz = COLLIDER_NODES;
    bytes = hair_cpt_size(&d);
    *mem = malloc(bytes);
    if (!*mem || hair_cpt_init(&d, *mem, bytes, cpt) != HAIR_OK) {
        app_status(a, "head avoidance: cannot allocate %zu bytes for the distance grid", bytes);
        free(*mem);
        *mem = NULL;
        return -1;
    }
    return 0;
}

/* The grid is ready: attach it with the flags asked for. */
static int attach(app *a)
{
    if (hair_collision_set(a->ctx, a->collide_wanted ? a->collider : NULL, a->collide_wanted) != HAIR_OK) {
        app_status(a, "head avoidance: %s", hair_ctx_message(a->ctx));
        return -1;
    }
    a->collide_flags = a->collide_wanted;
    render_invalidate(a); /* the strands regenerate at the next frame */
    return 0;
}

static int build_now(app *a)
{
    double t0 = app_now();
    if (allocate(a, &a->collider, &a->collider_mem)) return -1;
    if (hair_cpt_build(a->collider, a->head, NULL, NULL) != HAIR_OK) {
        app_status(a, "head avoidance: %s", hair_cpt_message(a->collider));
        free(a->collider_mem);
        a->collider_mem = NULL;
        a->collider = NULL;
        return -1;
    }
    app_status(a, "head avoidance: distance grid %u^3 built in %.0f ms", COLLIDER_NODES, 1e3 * (app_now() - t0));
    return 0;
}

static int build_in_background(app *a)
{
    if (gb.running) return 0;
    if (allocate(a, &gb.cpt, &gb.mem)) return -1;
    gb.mesh = a->head;
    gb.finished = gb.cancel = 0;
    gb.progress = 0;
    gb.t0 = app_now();
    if (pthread_create(&gb.thread, NULL, builder, NULL)) {
        free(gb.mem);
        gb.mem = NULL;
        return build_now(a);
    }
    gb.running = 1;
    app_status(a, "building the head's distance grid (%u^3)...", COLLIDER_NODES);
    return 0;
}

/* Stops a build under way (its grid is dropped). */
static void cancel_build(void)
{
    if (!gb.running) return;
    pthread_mutex_lock(&gb.lock);
    gb.cancel = 1;
    pthread_mutex_unlock(&gb.lock);
    pthread_join(gb.thread, NULL);
    gb.running = 0;
    free(gb.mem);
    gb.mem = NULL;
    gb.cpt = NULL;
}

void collision_poll(app *a)
{
    int finished;
    if (!gb.running) return;
    pthread_mutex_lock(&gb.lock);
    finished = gb.finished;
    pthread_mutex_unlock(&gb.lock);
    if (!finished) return;
    pthread_join(gb.thread, NULL);
    gb.running = 0;
    if (gb.result != HAIR_OK) {
        app_status(a, "head avoidance: %s", hair_cpt_message(gb.cpt));
        free(gb.mem);
        gb.mem = NULL;
        return;
    }
    a->collider = gb.cpt;
    a->collider_mem = gb.mem;
    gb.cpt = NULL;
    gb.mem = NULL;
    app_status(a, "head avoidance: distance grid %u^3 built in %.0f ms", COLLIDER_NODES, 1e3 * (app_now() - gb.t0));
    attach(a);
}

int collision_building(float *fraction)
{
    if (!gb.running) return 0;
    pthread_mutex_lock(&gb.lock);
    if (fraction) *fraction = gb.progress;
    pthread_mutex_unlock(&gb.lock);
    return 1;
}

int app_set_collision(app *a, uint32_t flags)
{
    if (flags & ~(uint32_t)(HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS)) {
        app_status(a, "head avoidance: flags = %u, expected 0..3 (1 strands, 2 skeletons)", flags);
        return -1;
    }
    a->collide_wanted = flags;
    if (flags && !a->collider) {
        if (!a->headless) return build_in_background(a); /* attached when built */
        if (build_now(a)) return -1;
    }
    return attach(a);
}

/* A new head: the old grid is dropped and, if there was one or
 * avoidance is on, a new one built (in the background), avoidance going
 * on with it when it is done. The first grid is built when the artist
 * first asks for avoidance. */
void collision_head_changed(app *a)
{
    int had = a->collider != NULL || gb.running;
    app_collision_free(a);
    if (!had && !a->collide_wanted) return;
    if (a->headless) {
        if (build_now(a) == 0) attach(a);
    } else
        build_in_background(a);
}

void app_collision_free(app *a)
{
    cancel_build();
    if (a->ctx) hair_collision_set(a->ctx, NULL, 0);
    free(a->collider_mem);
    a->collider_mem = NULL;
    a->collider = NULL;
    a->collide_flags = 0;
}

void ui_collision_progress(app *a)
{
    float f = 0;
    (void)a;
    if (collision_building(&f)) {
        char text[64];
        snprintf(text, sizeof text, "distance grid %.0f%%", 100.0 * f);
        igProgressBar(f, v2(-1, 0), text);
    }
}
