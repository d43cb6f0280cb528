/* The OpenGL 3.3 core renderer of the engine example (gl_renderer.h). */
#include "gl_renderer.h"

#include <epoxy/gl.h>
#include <stdio.h>
#include <stdlib.h>

struct gl_renderer {
    GLuint head_prog, hair_prog;
    GLuint head_vao, head_vbo[2], head_ibo;
    GLsizei head_indices;
    GLuint hair_vao, hair_vbo, hair_ibo;
    GLsizeiptr hair_bytes;
    GLsizei hair_indices;
    GLuint query[2];
    int frame;
};

static const char *head_vs =
    "#version 330 core\n"
    "layout(location = 0) in vec3 position;\n"
    "layout(location = 1) in vec3 normal;\n"
    "uniform mat4 view_proj, model;\n"
    "out vec3 n;\n"
    "void main() { n = mat3(model) * normal; gl_Position = view_proj * model * vec4(position, 1.0); }\n";
static const char *head_fs =
    "#version 330 core\n"
    "in vec3 n;\n"
    "out vec4 color;\n"
    "void main() {\n"
    "  float l = max(dot(normalize(n), normalize(vec3(0.4, 0.7, 0.6))), 0.0);\n"
    "  color = vec4(vec3(0.55, 0.42, 0.36) * (0.25 + 0.75 * l), 1.0);\n"
    "}\n";
/* hair: a colour per strand from its index in the buffer (vertices of one
 * strand are consecutive), darker at the root */
static const char *hair_vs =
    "#version 330 core\n"
    "layout(location = 0) in vec3 position;\n"
    "uniform mat4 view_proj, model;\n"
    "uniform int vertices_per_strand;\n"
    "out vec3 c;\n"
    "void main() {\n"
    "  int s = gl_VertexID / vertices_per_strand;\n"
    "  float along = float(gl_VertexID - s * vertices_per_strand) / float(vertices_per_strand - 1);\n"
    "  float h = fract(sin(float(s) * 12.9898) * 43758.5453);\n"
    "  c = mix(vec3(0.16, 0.09, 0.05), vec3(0.55, 0.36, 0.18) * (0.8 + 0.4 * h), 0.35 + 0.65 * along);\n"
    "  gl_Position = view_proj * model * vec4(position, 1.0);\n"
    "}\n";
static const char *hair_fs =
    "#version 330 core\n"
    "in vec3 c;\n"
    "uniform float alpha;\n"
    "out vec4 color;\n"
    "void main() { color = vec4(c, alpha); }\n";

static GLuint shader(GLenum kind, const char *src)
{
    GLuint s = glCreateShader(kind);
    GLint ok = 0;
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "hair-engine: shader: %s\n", log);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

static GLuint program(const char *vs, const char *fs)
{
    GLuint v = shader(GL_VERTEX_SHADER, vs), f = shader(GL_FRAGMENT_SHADER, fs), p;
    GLint ok = 0;
    if (!v || !f) return 0;
    p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        fprintf(stderr, "hair-engine: program: %s\n", log);
        return 0;
    }
    return p;
}

gl_renderer *gl_renderer_create(const hair_mesh *head, uint32_t hair_vertices, uint32_t max_indices)
{
    gl_renderer *r = calloc(1, sizeof *r);
    hair_mesh_info mi;
    if (!r) return NULL;
    r->head_prog = program(head_vs, head_fs);
    r->hair_prog = program(hair_vs, hair_fs);
    if (!r->head_prog || !r->hair_prog) {
        free(r);
        return NULL;
    }
    hair_mesh_get_info(head, &mi);
    glGenVertexArrays(1, &r->head_vao);
    glBindVertexArray(r->head_vao);
    glGenBuffers(2, r->head_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r->head_vbo[0]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * 3 * mi.vertex_count), mi.positions, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, NULL);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, r->head_vbo[1]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * 3 * mi.vertex_count), mi.normals, GL_STATIC_DRAW);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, NULL);
    glEnableVertexAttribArray(1);
    glGenBuffers(1, &r->head_ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->head_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(uint32_t) * 3 * mi.triangle_count), mi.indices, GL_STATIC_DRAW);
    r->head_indices = (GLsizei)(3 * mi.triangle_count);

    glGenVertexArrays(1, &r->hair_vao);
    glBindVertexArray(r->hair_vao);
    glGenBuffers(1, &r->hair_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r->hair_vbo);
    r->hair_bytes = (GLsizeiptr)(sizeof(float) * 3 * hair_vertices);
    glBufferData(GL_ARRAY_BUFFER, r->hair_bytes, NULL, GL_STREAM_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, NULL);
    glEnableVertexAttribArray(0);
    glGenBuffers(1, &r->hair_ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->hair_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(uint32_t) * max_indices), NULL, GL_DYNAMIC_DRAW);
    glBindVertexArray(0);
    glUseProgram(r->hair_prog);
    glUniform1i(glGetUniformLocation(r->hair_prog, "vertices_per_strand"), 2);
    glUniform1f(glGetUniformLocation(r->hair_prog, "alpha"), 0.5f);
    glGenQueries(2, r->query);
    return r;
}

void gl_renderer_destroy(gl_renderer *r)
{
    if (!r) return;
    glDeleteQueries(2, r->query);
    glDeleteBuffers(2, r->head_vbo);
    glDeleteBuffers(1, &r->head_ibo);
    glDeleteBuffers(1, &r->hair_vbo);
    glDeleteBuffers(1, &r->hair_ibo);
    glDeleteVertexArrays(1, &r->head_vao);
    glDeleteVertexArrays(1, &r->hair_vao);
    glDeleteProgram(r->head_prog);
    glDeleteProgram(r->hair_prog);
    free(r);
}

void gl_renderer_stream_strands(gl_renderer *r, const float *positions, uint32_t vertex_count)
{
    const GLsizeiptr bytes = (GLsizeiptr)(sizeof(float) * 3 * vertex_count);
    glBindBuffer(GL_ARRAY_BUFFER, r->hair_vbo);
    glBufferData(GL_ARRAY_BUFFER, r->hair_bytes, NULL, GL_STREAM_DRAW); /* orphan */
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes < r->hair_bytes ? bytes : r->hair_bytes, positions);
}

void gl_renderer_set_indices(gl_renderer *r, const uint32_t *indices, uint32_t count)
{
    glBindVertexArray(r->hair_vao);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, (GLsizeiptr)(sizeof(uint32_t) * count), indices);
    glBindVertexArray(0);
    r->hair_indices = (GLsizei)count;
}

void gl_renderer_draw(gl_renderer *r, const float view_proj[16], const float model[16], int width, int height, double *gpu_ms)
{
    const int q = r->frame & 1;
    *gpu_ms = -1;
    if (r->frame > 0) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(r->query[q ^ 1], GL_QUERY_RESULT, &ns);
        *gpu_ms = 1e-6 * (double)ns;
    }
    glBeginQuery(GL_TIME_ELAPSED, r->query[q]);
    glViewport(0, 0, width, height);
    glClearColor(0.08f, 0.09f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glUseProgram(r->head_prog);
    glUniformMatrix4fv(glGetUniformLocation(r->head_prog, "view_proj"), 1, GL_FALSE, view_proj);
    glUniformMatrix4fv(glGetUniformLocation(r->head_prog, "model"), 1, GL_FALSE, model);
    glBindVertexArray(r->head_vao);
    glDrawElements(GL_TRIANGLES, r->head_indices, GL_UNSIGNED_INT, NULL);
    /* the hair over the head: blended, depth-tested, no depth writes */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glEnable(GL_PRIMITIVE_RESTART);
    glPrimitiveRestartIndex(0xFFFFFFFFu);
    glUseProgram(r->hair_prog);
    glUniformMatrix4fv(glGetUniformLocation(r->hair_prog, "view_proj"), 1, GL_FALSE, view_proj);
    glUniformMatrix4fv(glGetUniformLocation(r->hair_prog, "model"), 1, GL_FALSE, model);
    glBindVertexArray(r->hair_vao);
    glDrawElements(GL_LINE_STRIP, r->hair_indices, GL_UNSIGNED_INT, NULL);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glEndQuery(GL_TIME_ELAPSED);
    r->frame++;
}

void gl_renderer_set_strand_length(gl_renderer *r, uint32_t vertices_per_strand)
{
    glUseProgram(r->hair_prog);
    glUniform1i(glGetUniformLocation(r->hair_prog, "vertices_per_strand"), (GLint)vertices_per_strand);
}

void gl_renderer_set_alpha(gl_renderer *r, float alpha)
{
    glUseProgram(r->hair_prog);
    glUniform1f(glGetUniformLocation(r->hair_prog, "alpha"), alpha);
}
