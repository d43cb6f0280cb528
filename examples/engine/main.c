/*
 * hair-engine: what an engine programmer copies to put libhair's hair in a
 * game (examples/engine/README.md). It loads a model file into a runtime
 * context sized to it, regenerates the strands at load time and after
 * edits on a small job system, picks a level of detail by camera distance,
 * streams the strands into an OpenGL 3.3 core vertex buffer and draws them
 * with the head under a moving rigid head transform, printing each frame's
 * timings.
 *
 *   hair-engine [MODEL] [--frames N] [--size WxH] [--threads T] [--start F] [--screenshot OUT.png]
 *   hair-engine [MODEL] --headless N [--threads T] [--start F]   N frames, no window (CI)
 *   hair-engine [MODEL] --tfx FILE.tfx ...             also time loading FILE.tfx's strands
 *
 * MODEL is a .hairmodel file or builtin:STYLE (default builtin:default).
 * The animation runs on a fixed 60 Hz clock, so every run shows the same
 * frames: the camera dollies from 60 to 230 cm and back (every 16 s), the
 * head turns and nods, and every 90 frames a gust bends a tenth of the
 * leaves for 45; --start F begins at frame F.
 */
#define _POSIX_C_SOURCE 200809L
#define GLFW_INCLUDE_NONE
#include "gl_renderer.h"
#include "hair_asset.h"
#include "jobs.h"
#include "../../common/image.h"
#include "../../common/timing.h"

#include <GLFW/glfw3.h>
#include <epoxy/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct options {
    const char *model, *screenshot, *tfx;
    int frames, headless, width, height, threads, start;
} options;

static void usage(FILE *f)
{
    fprintf(f, "usage: hair-engine [MODEL] [--frames N] [--size WxH] [--threads T] [--start F] [--screenshot OUT.png] [--tfx FILE.tfx]\n"
               "       hair-engine [MODEL] --headless N [--threads T] [--start F] [--tfx FILE.tfx]\n"
               "MODEL: a .hairmodel file or builtin:STYLE (default builtin:default); --start F: begin at frame F of the animation\n");
}

static int whole(const char *flag, const char *v, int lo, int hi, int *out)
{
    char *end;
    long n = v ? strtol(v, &end, 10) : 0;
    if (!v || *end || n < lo || n > hi) {
        fprintf(stderr, "hair-engine: %s %s: expected a whole number in %d..%d\n", flag, v ? v : "", lo, hi);
        return -1;
    }
    *out = (int)n;
    return 0;
}

static int parse(int argc, char **argv, options *o)
{
    int i;
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    memset(o, 0, sizeof *o);
    o->model = "builtin:default";
    o->width = 960;
    o->height = 720;
    o->threads = cpus > 0 ? (int)cpus : 1;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--headless")) {
            if (whole(a, v, 1, 1000000, &o->frames)) return -1;
            o->headless = 1;
            i++;
        } else if (!strcmp(a, "--frames")) {
            if (whole(a, v, 1, 1000000, &o->frames)) return -1;
            i++;
        } else if (!strcmp(a, "--start")) {
            if (whole(a, v, 0, 1000000, &o->start)) return -1;
            i++;
        } else if (!strcmp(a, "--threads")) {
            if (whole(a, v, 1, 256, &o->threads)) return -1;
            i++;
        } else if (!strcmp(a, "--screenshot") && v) {
            o->screenshot = argv[++i];
        } else if (!strcmp(a, "--tfx") && v) {
            o->tfx = argv[++i];
        } else if (!strcmp(a, "--size") && v) {
            if (sscanf(v, "%dx%d", &o->width, &o->height) != 2 || o->width < 16 || o->height < 16 || o->width > 8192 || o->height > 8192) {
                fprintf(stderr, "hair-engine: --size %s: expected WxH, 16..8192\n", v);
                return -1;
            }
            i++;
        } else if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            exit(0);
        } else if (a[0] != '-') {
            o->model = a;
        } else {
            fprintf(stderr, "hair-engine: unknown or incomplete option '%s'\n", a);
            usage(stderr);
            return -1;
        }
    }
    if (o->screenshot && o->headless) {
        fprintf(stderr, "hair-engine: --screenshot needs a window (not --headless)\n");
        return -1;
    }
    return 0;
}

/* ---- column-major 4x4 matrices ---- */

static void mat_mul(const float a[16], const float b[16], float out[16])
{
    float r[16];
    int i, j, k;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            float s = 0;
            for (k = 0; k < 4; k++) s += a[k * 4 + i] * b[j * 4 + k];
            r[j * 4 + i] = s;
        }
    memcpy(out, r, sizeof r);
}

static void mat_perspective(float fovy, float aspect, float znear, float zfar, float m[16])
{
    const float f = 1.0f / tanf(0.5f * fovy);
    memset(m, 0, 16 * sizeof(float));
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (zfar + znear) / (znear - zfar);
    m[11] = -1;
    m[14] = 2 * zfar * znear / (znear - zfar);
}

/* A camera on +z at distance d, looking at `at`. */
static void mat_view(float d, const float at[3], float m[16])
{
    memset(m, 0, 16 * sizeof(float));
    m[0] = m[5] = m[10] = m[15] = 1;
    m[12] = -at[0];
    m[13] = -at[1];
    m[14] = -at[2] - d;
}

/* The head's rigid transform: a turn about y and a nod about x, around a
 * pivot at the neck. */
static void head_transform(float yaw, float nod, float m[16])
{
    const float cy = cosf(yaw), sy = sinf(yaw), cx = cosf(nod), sx = sinf(nod), pivot[3] = {0, -9, -1};
    float r[16], t[16], u[16];
    /* R = Ry(yaw) Rx(nod) */
    memset(r, 0, sizeof r);
    r[0] = cy, r[1] = 0, r[2] = -sy;
    r[4] = sy * sx, r[5] = cx, r[6] = cy * sx;
    r[8] = sy * cx, r[9] = -sx, r[10] = cy * cx;
    r[15] = 1;
    memset(t, 0, sizeof t);
    t[0] = t[5] = t[10] = t[15] = 1;
    t[12] = -pivot[0], t[13] = -pivot[1], t[14] = -pivot[2];
    mat_mul(r, t, u);
    memset(t, 0, sizeof t);
    t[0] = t[5] = t[10] = t[15] = 1;
    t[12] = pivot[0], t[13] = pivot[1], t[14] = pivot[2];
    mat_mul(t, u, m);
}

/* ---- .tfx for comparison ---- */

static void *read_all(const char *path, size_t *bytes)
{
    FILE *f = fopen(path, "rb");
    void *buf = NULL;
    long n;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 && (buf = malloc(n ? (size_t)n : 1)))
        if (fread(buf, 1, (size_t)n, f) != (size_t)n) {
            free(buf);
            buf = NULL;
        }
    if (buf) *bytes = (size_t)n;
    fclose(f);
    return buf;
}

/* Time to strands from a .tfx: read the file, size and import its strands
 * (what an engine that stores baked strands does at load). */
static int time_tfx(const char *path)
{
    hair_import_desc d;
    hair_import_info info;
    hair_ref_strands rs;
    char msg[512];
    size_t bytes = 0;
    double t0 = timing_now(), t_read, t_import;
    void *buf = read_all(path, &bytes);
    if (!buf) {
        fprintf(stderr, "hair-engine: cannot read %s\n", path);
        return -1;
    }
    t_read = timing_now() - t0;
    hair_import_desc_init(&d);
    hair_import_info_init(&info);
    if (hair_import_probe(buf, bytes, &d, &info, msg, sizeof msg) != HAIR_OK) {
        fprintf(stderr, "hair-engine: %s: %s\n", path, msg);
        free(buf);
        return -1;
    }
    hair_ref_strands_init(&rs);
    rs.strands_cap = info.strands;
    rs.points_cap = info.points;
    rs.positions = malloc(sizeof(float) * 3 * (info.points ? info.points : 1));
    rs.first_point = malloc(sizeof(uint32_t) * (info.strands + 1));
    if (!rs.positions || !rs.first_point || hair_import(buf, bytes, &d, &rs, &info, msg, sizeof msg) != HAIR_OK) {
        fprintf(stderr, "hair-engine: %s: %s\n", path, msg);
        free(buf);
        free(rs.positions);
        free(rs.first_point);
        return -1;
    }
    t_import = timing_now() - t0 - t_read;
    printf("{\"engine\":\"tfx\",\"file\":\"%s\",\"file_bytes\":%zu,\"strands\":%u,\"points\":%u,\"read_ms\":%.3f,\"import_ms\":%.3f,"
           "\"time_to_strands_ms\":%.3f,\"strand_bytes\":%zu}\n",
           path, bytes, info.strands, info.points, 1e3 * t_read, 1e3 * t_import, 1e3 * (t_read + t_import),
           sizeof(float) * 3 * (size_t)info.points);
    free(buf);
    free(rs.positions);
    free(rs.first_point);
    return 0;
}

/* ---- the frame loop ---- */

typedef struct frame_stats {
    double update, stream, lod, draw, gpu, frame;
} frame_stats;

static double median_of(double *v, int n)
{
    return n ? timing_median(v, n) : 0;
}

static int write_screenshot(const char *path, int w, int h)
{
    unsigned char *px = malloc((size_t)w * h * 4), *png = NULL;
    float *rgba = malloc(sizeof(float) * 4 * (size_t)w * h);
    size_t len = 0;
    char err[256];
    int x, y, c, rc = -1;
    FILE *f;
    if (!px || !rgba) goto done;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    /* bottom-up sRGB bytes to top-down linear floats (the encoder applies sRGB) */
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++)
            for (c = 0; c < 4; c++) {
                const float v = px[4 * ((size_t)(h - 1 - y) * w + x) + c] / 255.0f;
                rgba[4 * ((size_t)y * w + x) + c] = c == 3 ? 1.0f : (v <= 0.04045f ? v / 12.92f : powf((v + 0.055f) / 1.055f, 2.4f));
            }
    if (image_encode_png(rgba, w, h, &png, &len, err, sizeof err) != 0) {
        fprintf(stderr, "hair-engine: screenshot: %s\n", err);
        goto done;
    }
    f = fopen(path, "wb");
    if (f && fwrite(png, 1, len, f) == len) rc = 0;
    if (f) fclose(f);
    if (rc) fprintf(stderr, "hair-engine: cannot write %s\n", path);
done:
    free(px);
    free(rgba);
    free(png);
    return rc;
}

int main(int argc, char **argv)
{
    options o;
    hair_asset a;
    jobs *js;
    GLFWwindow *win = NULL;
    gl_renderer *gr = NULL;
    hair_mesh *head = NULL;
    void *head_mem = NULL;
    uint32_t *indices = NULL, serial = 0, index_count = 0;
    float *staging = NULL;
    hair_lod_pick shown = {0, 0};
    double t_read, t_load, t_first, *st[6];
    int frame, n_frames, rc = 0;
    if (parse(argc, argv, &o) != 0) return 2;
    if (o.tfx && time_tfx(o.tfx) != 0) return 1;
    js = jobs_start(o.threads);
    if (!js) return 1;

    /* read, load and the first regeneration: time to strands (a built-in
     * style is made first, untimed, as an asset pipeline would) */
    {
        const int builtin = !strncmp(o.model, "builtin:", 8);
        double t0 = timing_now();
        size_t bytes = 0;
        void *file = hair_asset_file(o.model, &bytes);
        if (!file) return 1;
        t_read = builtin ? 0 : timing_now() - t0;
        t0 = timing_now();
        if (hair_asset_load(&a, file, bytes, o.model) != 0) return 1;
        free(file);
        t_load = timing_now() - t0;
        t0 = timing_now();
        hair_asset_update(&a, js);
        t_first = timing_now() - t0;
    }
    {
        hair_ctx_desc full;
        hair_ctx_desc_init(&full);
        printf("{\"engine\":\"load\",\"model\":\"%s\",\"file_bytes\":%zu,\"context_bytes\":%zu,\"default_context_bytes\":%zu,"
               "\"strands\":%u,\"vertices_per_strand\":%u,\"strand_bytes\":%zu,\"threads\":%d,\"read_ms\":%.3f,\"load_ms\":%.3f,"
               "\"first_update_ms\":%.3f,\"time_to_strands_ms\":%.3f}\n",
               o.model, a.file_bytes, a.ctx_bytes, hair_ctx_size(&full), a.strands, a.vertices_per_strand,
               sizeof(float) * 3 * (size_t)a.strands * a.vertices_per_strand, jobs_threads(js), 1e3 * t_read, 1e3 * t_load, 1e3 * t_first,
               1e3 * (t_read + t_load + t_first));
    }
    indices = malloc(sizeof(uint32_t) * hair_asset_max_indices(&a));
    if (!indices) return 1;

    if (o.headless) {
        /* the bytes the vertex buffer would get */
        staging = malloc(sizeof(float) * 3 * (size_t)a.strands * a.vertices_per_strand);
        if (!staging) return 1;
    } else {
        hair_mesh_info mi;
        size_t hb = hair_mesh_size(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES);
        head_mem = malloc(hb);
        if (!head_mem || hair_mesh_init(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES, head_mem, hb, &head) != HAIR_OK ||
            hair_mesh_build_default_head(head, NULL) != HAIR_OK) {
            fprintf(stderr, "hair-engine: cannot build the head\n");
            return 1;
        }
        hair_mesh_get_info(head, &mi);
        if (!glfwInit()) {
            fprintf(stderr, "hair-engine: no display (glfwInit failed); --headless N runs without one\n");
            return 1;
        }
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_SAMPLES, 4);
        win = glfwCreateWindow(o.width, o.height, "libhair engine example", NULL, NULL);
        if (!win) {
            fprintf(stderr, "hair-engine: no OpenGL 3.3 core window\n");
            glfwTerminate();
            return 1;
        }
        glfwMakeContextCurrent(win);
        glfwSwapInterval(0);
        printf("{\"engine\":\"gl\",\"renderer\":\"%s\",\"version\":\"%s\",\"head_triangles\":%u}\n", (const char *)glGetString(GL_RENDERER),
               (const char *)glGetString(GL_VERSION), mi.triangle_count);
        gr = gl_renderer_create(head, a.strands * a.vertices_per_strand, hair_asset_max_indices(&a));
        if (!gr) return 1;
        glEnable(GL_MULTISAMPLE);
        gl_renderer_set_strand_length(gr, a.vertices_per_strand);
    }

    n_frames = o.frames ? o.frames : (o.headless ? 1 : 1000000);
    for (st[0] = NULL, frame = 0; frame < 6; frame++) st[frame] = malloc(sizeof(double) * (size_t)n_frames);
    for (frame = 0; frame < n_frames; frame++) {
        const int clock = o.start + frame;
        const float t = (float)clock / 60.0f, dist = 145 - 85 * cosf(0.4f * t);
        const double f0 = timing_now();
        hair_strands_view v;
        hair_lod_pick lod;
        frame_stats fs;
        uint32_t made;
        int w = o.width, h = o.height;
        double t0;
        memset(&fs, 0, sizeof fs);
        fs.gpu = -1;
        if (win && glfwWindowShouldClose(win)) break;
        /* edits: a gust every 90 frames, gone 45 frames later */
        if (clock % 90 == 30) hair_asset_gust(&a, 3.0f);
        if (clock % 90 == 75 && frame >= 45) hair_asset_gust(&a, 0.0f);
        t0 = timing_now();
        made = hair_asset_update(&a, js);
        fs.update = timing_now() - t0;
        /* the level of detail: the index buffer, when it changes */
        t0 = timing_now();
        lod = hair_asset_lod(&a, dist);
        if (lod.strands != shown.strands || lod.step != shown.step) {
            index_count = hair_asset_indices(&a, lod, indices);
            if (gr) {
                /* fewer strands drawn more opaque, so the hair keeps its
                 * coverage far away */
                const float cover = 0.5f * sqrtf((float)a.strands / (float)(lod.strands ? lod.strands : 1));
                gl_renderer_set_indices(gr, indices, index_count);
                gl_renderer_set_alpha(gr, cover < 1 ? cover : 1);
            }
            shown = lod;
        }
        fs.lod = timing_now() - t0;
        /* the strands, when they changed: the buffer as it is */
        t0 = timing_now();
        hair_strands_get_view(a.ctx, &v);
        if (hair_strands_serial(a.ctx) != serial) {
            if (gr) gl_renderer_stream_strands(gr, v.positions, v.strand_count * v.vertices_per_strand);
            else memcpy(staging, v.positions, sizeof(float) * 3 * (size_t)v.strand_count * v.vertices_per_strand);
            serial = hair_strands_serial(a.ctx);
        }
        fs.stream = timing_now() - t0;
        if (win) {
            const float at[3] = {0, 1, 0};
            float proj[16], view[16], vp[16], model[16];
            glfwGetFramebufferSize(win, &w, &h);
            mat_perspective(0.75f, (float)w / (float)(h ? h : 1), 5.0f, 1000.0f, proj);
            mat_view(dist, at, view);
            mat_mul(proj, view, vp);
            head_transform(0.6f * sinf(0.7f * t), 0.15f * sinf(1.1f * t), model);
            t0 = timing_now();
            gl_renderer_draw(gr, vp, model, w, h, &fs.gpu);
            fs.draw = timing_now() - t0;
            if (o.screenshot && frame == n_frames - 1) {
                glFinish();
                if (write_screenshot(o.screenshot, w, h) != 0) rc = 1;
            }
            glfwSwapBuffers(win);
            glfwPollEvents();
        }
        fs.frame = timing_now() - f0;
        printf("{\"engine\":\"frame\",\"frame\":%d,\"clock\":%d,\"distance_cm\":%.1f,\"lod_strands\":%u,\"lod_step\":%u,\"indices\":%u,\"strands_made\":%u,"
               "\"update_ms\":%.3f,\"lod_ms\":%.3f,\"stream_ms\":%.3f,\"draw_ms\":%.3f,\"gpu_ms\":%.3f,\"frame_ms\":%.3f}\n",
               frame, clock, (double)dist, lod.strands, lod.step, index_count, made, 1e3 * fs.update, 1e3 * fs.lod, 1e3 * fs.stream, 1e3 * fs.draw,
               fs.gpu < 0 ? -1.0 : fs.gpu, 1e3 * fs.frame);
        st[0][frame] = fs.update, st[1][frame] = fs.stream, st[2][frame] = fs.lod, st[3][frame] = fs.draw, st[4][frame] = fs.gpu,
        st[5][frame] = fs.frame;
    }
    printf("{\"engine\":\"summary\",\"frames\":%d,\"median_update_ms\":%.3f,\"median_stream_ms\":%.3f,\"median_lod_ms\":%.3f,\"median_draw_ms\":%.3f,"
           "\"median_frame_ms\":%.3f}\n",
           frame, 1e3 * median_of(st[0], frame), 1e3 * median_of(st[1], frame), 1e3 * median_of(st[2], frame), 1e3 * median_of(st[3], frame),
           1e3 * median_of(st[5], frame));
    for (frame = 0; frame < 6; frame++) free(st[frame]);
    if (gr) gl_renderer_destroy(gr);
    if (win) {
        glfwDestroyWindow(win);
        glfwTerminate();
    }
    free(head_mem);
    free(indices);
    free(staging);
    hair_asset_free(&a);
    jobs_stop(js);
    return rc;
}
