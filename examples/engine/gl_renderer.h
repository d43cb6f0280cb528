/*
 * The engine example's OpenGL 3.3 core renderer: the head as lit
 * triangles, the hair as blended line strips with primitive restart, both
 * under the head's rigid transform. The strand vertices live in one buffer
 * object streamed from libhair's strand buffer as it is; the level of
 * detail is the index buffer.
 */
#ifndef HAIR_ENGINE_GL_RENDERER_H
#define HAIR_ENGINE_GL_RENDERER_H

#include <hair/hair.h>

typedef struct gl_renderer gl_renderer;

/* Needs a current OpenGL 3.3 core context; NULL with the reason on stderr. */
gl_renderer *gl_renderer_create(const hair_mesh *head, uint32_t hair_vertices, uint32_t max_indices);
void gl_renderer_destroy(gl_renderer *r);
/* The strand buffer into the vertex buffer (the old contents orphaned, so
 * the upload does not wait for a frame still drawing from it). */
void gl_renderer_stream_strands(gl_renderer *r, const float *positions, uint32_t vertex_count);
void gl_renderer_set_indices(gl_renderer *r, const uint32_t *indices, uint32_t count);
/* The lines' opacity (0.5 at full detail). */
void gl_renderer_set_alpha(gl_renderer *r, float alpha);
/* Vertices a strand has in the streamed buffer (the shader colours by strand). */
void gl_renderer_set_strand_length(gl_renderer *r, uint32_t vertices_per_strand);
/* One frame: view_proj and the head's model matrix (column-major 4x4). *gpu_ms
 * receives the GPU time of the previous frame's draw (a timer query read one
 * frame late, so the CPU never waits for it), or -1. */
void gl_renderer_draw(gl_renderer *r, const float view_proj[16], const float model[16], int width, int height, double *gpu_ms);

#endif
