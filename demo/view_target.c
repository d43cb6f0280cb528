/*
 * The pictures of the 3D view (paper §6, level of detail): two offscreen
 * framebuffers of the view's size, colour and depth, one shown and one
 * being refined. An interactive frame draws straight into the shown one; a
 * refining level is drawn into the other over several frames, in slices,
 * and swapped in when complete, so the screen always holds a whole picture
 * and the panels stay responsive. A third holds the head alone, drawn
 * when the view or the head changes and copied in to start each picture
 * (a drag of a control point does not draw the head again every frame).
 * Each frame the shown picture is copied
 * (colour and depth, so the overlays are hidden by the head) into the back
 * buffer's view rectangle. Without framebuffer objects (an old driver)
 * the view is drawn straight into the back buffer and refining draws each
 * level whole.
 */
#define GLFW_INCLUDE_NONE
#include "render_gl.h"

#include <epoxy/gl.h>
#include <stdlib.h>

typedef struct view_picture {
    GLuint fbo, color, depth;
} view_picture;

struct view_target {
    int available;        /* framebuffer objects and blits work here */
    int w, h;
    view_picture pic[3];     /* shown and work (by `shown`), and the head's */
    int shown;            /* index of the shown picture */
    int bound;            /* -1: the back buffer */
    unsigned generation;  /* bumped when the pictures are made anew */
};

static void release_pictures(struct view_target *t)
{
    int i;
    for (i = 0; i < 3; i++) {
        if (t->pic[i].fbo) glDeleteFramebuffers(1, &t->pic[i].fbo);
        if (t->pic[i].color) glDeleteRenderbuffers(1, &t->pic[i].color);
        if (t->pic[i].depth) glDeleteRenderbuffers(1, &t->pic[i].depth);
        t->pic[i].fbo = t->pic[i].color = t->pic[i].depth = 0;
    }
    t->w = t->h = 0;
}

int view_target_init(app *a)
{
    struct view_target *t = calloc(1, sizeof *t);
    if (!t) return -1;
    t->available = epoxy_gl_version() >= 30 || epoxy_has_gl_extension("GL_ARB_framebuffer_object");
    t->bound = -1;
    a->vt = t;
    return 0;
}

void view_target_shutdown(app *a)
{
    if (!a->vt) return;
    if (a->vt->available) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        release_pictures(a->vt);
    }
    free(a->vt);
    a->vt = NULL;
}

/* (Re)makes both pictures at the view's size; 0 when they are usable. The
 * depth is 24 bits with 8 of stencil, as GLFW's back buffer, so a blit
 * copies it. */
static int ensure(struct view_target *t, int w, int h)
{
    int i;
    if (!t->available) return -1;
    if (t->w == w && t->h == h && t->pic[0].fbo) return 0;
    release_pictures(t);
    for (i = 0; i < 3; i++) {
        view_picture *p = &t->pic[i];
        glGenFramebuffers(1, &p->fbo);
        glGenRenderbuffers(1, &p->color);
        glGenRenderbuffers(1, &p->depth);
        glBindRenderbuffer(GL_RENDERBUFFER, p->color);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, p->depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
        glBindFramebuffer(GL_FRAMEBUFFER, p->fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, p->color);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, p->depth);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            release_pictures(t);
            t->available = 0;
            return -1;
        }
        glClearColor(0.16f, 0.17f, 0.19f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    t->w = w;
    t->h = h;
    t->shown = 0;
    t->bound = -1;
    t->generation++; /* the head's picture is gone */
    return 0;
}

int view_target_offscreen(app *a)
{
    return a->vt && ensure(a->vt, a->view_w, a->view_h) == 0;
}

/* Binds the picture to draw into (VIEW_SHOWN or VIEW_WORK) with a
 * viewport of its size; without pictures, the back buffer's view. */
void view_target_bind(app *a, int which)
{
    struct view_target *t = a->vt;
    if (view_target_offscreen(a)) {
        int i = which == VIEW_SHOWN ? t->shown : 1 - t->shown;
        glBindFramebuffer(GL_FRAMEBUFFER, t->pic[i].fbo);
        glViewport(0, 0, t->w, t->h);
        t->bound = i;
    } else {
        if (t && t->available) glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(a->view_x, a->height - a->view_y - a->view_h, a->view_w, a->view_h);
        if (t) t->bound = -1;
    }
}

/* The head's picture: binds it to draw the head into and returns 1, or
 * returns 0 when pictures are not in use. */
int view_target_bind_head(app *a)
{
    struct view_target *t = a->vt;
    if (!view_target_offscreen(a)) return 0;
    glBindFramebuffer(GL_FRAMEBUFFER, t->pic[2].fbo);
    glViewport(0, 0, t->w, t->h);
    t->bound = 2;
    return 1;
}

unsigned view_target_generation(const app *a)
{
    return a->vt ? a->vt->generation : 0;
}

/* The head's picture, colour and depth, into the picture `which`, which
 * is left bound. */
void view_target_copy_head(app *a, int which)
{
    struct view_target *t = a->vt;
    int i = which == VIEW_SHOWN ? t->shown : 1 - t->shown;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t->pic[2].fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t->pic[i].fbo);
    glBlitFramebuffer(0, 0, t->w, t->h, 0, 0, t->w, t->h, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, t->pic[i].fbo);
    glViewport(0, 0, t->w, t->h);
    t->bound = i;
}

void view_target_swap(app *a)
{
    if (a->vt) a->vt->shown = 1 - a->vt->shown;
}

/* The shown picture into the back buffer's view rectangle; leaves the back
 * buffer bound with the view's viewport. */
void view_target_present(app *a)
{
    struct view_target *t = a->vt;
    int y0 = a->height - a->view_y - a->view_h;
    if (a->view_w != a->width || a->view_h != a->height) { /* around the view: the panels' background, not the last frame */
        if (t && t->available) glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, a->width, a->height);
        glEnable(GL_SCISSOR_TEST);
        glClearColor(0.06f, 0.06f, 0.07f, 1);
        glScissor(0, 0, a->width, a->height);
        if (!view_target_offscreen(a)) { /* the view itself was drawn straight into the back buffer: keep it */
            glScissor(0, 0, a->view_x, a->height);
            glClear(GL_COLOR_BUFFER_BIT);
            glScissor(a->view_x + a->view_w, 0, a->width - a->view_x - a->view_w, a->height);
            glClear(GL_COLOR_BUFFER_BIT);
            glScissor(0, 0, a->width, y0);
            glClear(GL_COLOR_BUFFER_BIT);
            glScissor(0, y0 + a->view_h, a->width, a->height - y0 - a->view_h);
        }
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
    if (!view_target_offscreen(a)) {
        glViewport(a->view_x, y0, a->view_w, a->view_h);
        return;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t->pic[t->shown].fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, t->w, t->h, a->view_x, y0, a->view_x + a->view_w, y0 + a->view_h, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    t->bound = -1;
    glViewport(a->view_x, y0, a->view_w, a->view_h);
}
