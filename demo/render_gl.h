/*
 * The renderer's own parts (paper §6), shared by render_gl.c (the passes
 * and the strands), view_target.c (the pictures of the 3D view) and
 * render_overlay.c (what is drawn over the picture each frame).
 */
#ifndef HAIR_DEMO_RENDER_GL_H
#define HAIR_DEMO_RENDER_GL_H

#include "app.h"

/* view_target.c */
#define VIEW_SHOWN 0
#define VIEW_WORK 1
int view_target_init(app *a);
void view_target_shutdown(app *a);
int view_target_offscreen(app *a);       /* 1: pictures of the view's size are in use */
void view_target_bind(app *a, int which); /* draw into it, viewport of its size */
void view_target_swap(app *a);           /* the work picture becomes the shown one */
int view_target_bind_head(app *a);       /* the head's own picture, to draw it; 0 without pictures */
void view_target_copy_head(app *a, int which); /* the head's picture copied into `which`, left bound */
unsigned view_target_generation(const app *a); /* changes when the pictures are made anew */
void view_target_present(app *a);        /* the shown picture into the back buffer's view */

/* render_overlay.c: skeletons, contours, the selected and the hovered
 * cluster's control points, over the presented picture (depth tested
 * against the head). */
void render_overlays(app *a);
void render_overlays_invalidate(app *a);
void render_overlays_free(app *a);
/* GL_LINES from n/3 xyz vertices in one colour */
void gl_lines(const float *v, size_t n, float r, float g, float b, float al);
/* The camera's matrices for the view's size, loaded. */
void gl_load_camera(const app *a);

#endif
