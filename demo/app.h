/*
 * The sculpting demo (demo/README.md; paper §5 editing and §6 rendering):
 * the state every part shares, and the operations the UI panels and the
 * headless script both call, so a script does exactly what a click does.
 */
#ifndef HAIR_DEMO_APP_H
#define HAIR_DEMO_APP_H

#include <hair/hair.h>
#include "update_pool.h"
#include <stddef.h>
#include <stdint.h>

#define APP_PATH_MAX 1024
#define APP_MAX_BIND 256

/* Orbit camera around a target (camera.c). */
typedef struct camera {
    float yaw, pitch;  /* radians */
    float dist;        /* cm from the target */
    float target[3];
    float fov_y;       /* radians */
} camera;

void camera_init(camera *c);
void camera_eye(const camera *c, float eye[3]);
/* Column-major OpenGL matrices for a w x h viewport. */
void camera_matrices(const camera *c, int w, int h, float proj[16], float view[16]);
/* The ray through pixel (px, py), origin at the eye, unit direction. */
void camera_ray(const camera *c, int w, int h, float px, float py, float org[3], float dir[3]);
/* World-space vectors of one pixel right and one pixel up at the depth of p. */
void camera_pixel_axes(const camera *c, int w, int h, const float p[3], float right[3], float up[3]);
void camera_orbit(camera *c, float dx_px, float dy_px);
void camera_pan(camera *c, int w, int h, float dx_px, float dy_px);
void camera_zoom(camera *c, float steps);
void camera_to_hair(const camera *c, hair_camera *out);

/* Times of the stages of the last frame, ms. */
typedef struct frame_stats {
    double update, shadow, shade, order, draw, overlay, ui, frame;
    uint32_t segments; /* drawn */
} frame_stats;

#define TOOL_MOVE 0
#define TOOL_SCALE 1
#define TOOL_TWIST 2

typedef struct render_settings {
    float alpha;           /* line opacity */
    int lod_strands;       /* 0 = all */
    int segment_step;      /* draw every n-th vertex */
    int shadows;
    float light[3];        /* toward the light */
    float color[3];        /* base hair colour */
    int vertex_arrays;     /* 0: immediate mode (the paper's path) */
    int show_hair, show_head, show_skeletons, show_contours, smooth;
    int show_reference;    /* reference strands from an imported file */
    int order_bins;
    int fit_error_view;    /* after an import as editable hair: 0 off, 1 per strand, 2 per leaf */
} render_settings;

/* The brush of the 3D view (brush_tool.c, ui_brush.c): strokes on the
 * hair tree through hair_brush_*. */
typedef struct brush_settings {
    int on;              /* the 3D view brushes (else it picks and edits) */
    int tool;            /* HAIR_BRUSH_* */
    int depth;           /* the clusters of this depth; -1 the leaves */
    float radius_px;     /* radius on screen, pixels */
    float strength;      /* [-1, 1] */
    int cut_line;        /* cut along the line the stroke draws */
    float frizz;         /* cm the frizz brush paints toward */
} brush_settings;

struct render_cache; /* render_gl.c */
struct devices;      /* devices.c: 3D mice and pen tablets */
typedef struct fit_import fit_import; /* import_fit.c */

typedef struct app {
    hair_ctx *ctx;
    void *ctx_mem;
    update_pool *pool;     /* the strand update on every core; NULL: on this thread */
    hair_mesh *head;
    void *head_mem;
    hair_cpt *collider;    /* the head's distance grid (collision.c), built on first use */
    void *collider_mem;
    uint32_t collide_flags; /* HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS */
    render_settings rs;
    struct render_cache *rc;
    camera cam;
    int width, height;     /* framebuffer */
    frame_stats stats;
    int headless;
    uint32_t version;      /* bumped by every change of the model or the selection */

    /* selection and tools */
    hair_cluster sel;
    uint32_t sel_cp;       /* picked control point */
    uint32_t depth_limit;  /* 0 = every depth */
    int tool;
    float falloff;
    int whole;
    int sub_count;
    float sub_rho;
    float curl_turns, curl_radius;
    hair_cluster copy_source;
    hair_cluster binder;
    int symmetry;          /* edits and brush strokes mirrored across the head
                              onto the mirror clusters (hair_*_desc.symmetry) */
    int dragging;          /* an edit is open from a mouse drag */
    float drag_start[2];
    brush_settings brush;
    int brushing;          /* a stroke is open: BRUSH_BY_* (0: none) */
    float brush_last[2];   /* window pixels of the stroke's last sample */
    int brush_shown;       /* the circle under the pointer is valid */
    float brush_center[3], brush_radius_cm; /* where the brush is, on the hair */

    /* files */
    char path[APP_PATH_MAX];     /* "" = untitled */
    char recovery[APP_PATH_MAX]; /* autosave file */
    uint64_t saved_hash;         /* model hash at the last save/open/new */
    uint64_t autosaved_hash;
    int modified;
    double last_autosave;        /* seconds (glfwGetTime) */
    int autosave;                /* 0 in headless runs unless asked for */
    char status[256];            /* the last message for the status bar */
    int recovery_offered;
    int quit_requested;    /* Ctrl+Q: ui_files asks about unsaved changes */
    char pending_shot[APP_PATH_MAX]; /* screenshot of the 3D view at the next frame */
    char pending_ui_shot[APP_PATH_MAX]; /* of the whole window, panels included */

    struct devices *devices; /* NULL until devices_start */

    /* reference strands (reference.c): segment pairs for GL_LINES */
    float *ref_lines;
    size_t ref_n;          /* floats */
    uint32_t ref_strands;

    /* import as editable hair (import_fit.c) */
    fit_import *fit;       /* the fit running across frames; NULL when none */
    float *fit_error;      /* cm, each model strand's mean fit error (by sample index) */
    uint32_t fit_error_count;
    float fit_mean_length; /* cm, of the fitted strands */
    int fit_outcome;       /* of the last import: 0 running, 1 done, -1 failed, -2 cancelled */
} app;

/* status.c, the bottom layer every part may call: the clock and the
 * status line (printed to stderr in headless runs). */
double app_now(void);  /* seconds, monotonic */
void app_status(app *a, const char *fmt, ...);

/* app.c: the life cycle (context, head, update pool, defaults), and the
 * context replaced by one a model needs. */
int app_init(app *a, uint32_t max_strands);
void app_shutdown(app *a);
/* A context for a model the current one cannot hold (other control
 * points, more clusters: hair_model_probe's or hair_fit_size's needs),
 * keeping the current capacities; the status says why on failure.
 * app_ctx_replace frees the current context and puts ctx in its place
 * (head avoidance stays as it was; the caller redraws). */
int app_ctx_create(app *a, const hair_ctx_desc *needs, hair_ctx **out, void **mem);
void app_ctx_replace(app *a, hair_ctx *ctx, void *mem);

/* reference.c: hair made by others as an overlay (.tfx, .hair, .data) */
int app_load_reference(app *a, const char *path, float scale, int z_up, int place_on_head);
/* Reads strands of another tool into rs (positions and first_point
 * malloc'd, the caller frees them): scaled, turned y up if the file is z up,
 * and if asked moved onto the head (their box centred over the origin in x
 * and z, its top 1 cm above the crown). On failure the status says why,
 * prefixed by what. */
int app_read_strands(app *a, const char *what, const char *path, float scale, int z_up, int place_on_head, hair_ref_strands *rs);
void app_clear_reference(app *a);
/* import_fit.c: strands of another tool (.tfx, .hair, .data) fitted into an
 * editable hair tree (paper §8), a slice per frame. app_fit_start reads and
 * checks the file and begins; app_fit_frame does a frame's slice and, when
 * done, replaces the model; app_fit_wait runs it to the end (scripts);
 * app_fit_cancel drops it, the model untouched. onto_head: the scalp is laid
 * on the demo's head, else fitted to the strands' roots. */
int app_fit_start(app *a, const char *path, float scale, int z_up, int place_on_head, int onto_head);
int app_fit_frame(app *a);
int app_fit_wait(app *a);
void app_fit_cancel(app *a);
int app_fit_active(const app *a);
float app_fit_progress(const app *a);
/* forgets the fit errors (another model was opened) */
void app_fit_forget(app *a);
/* fit_view.c: recolours the shaded strands by fit error when
 * rs.fit_error_view is on (below render_gl.c, which calls it) */
void app_fit_colour(app *a, float *rgb, uint32_t strands, uint32_t vps);
/* head avoidance, §5.4 (collision.c): flags HAIR_COLLIDE_*, 0 for off */
int app_set_collision(app *a, uint32_t flags);
void app_collision_free(app *a);

/* actions.c: every operation of the UI, reporting into a->status. They
 * return 0 on success, -1 on failure (the message in a->status). */
/* A style of the gallery (HAIR_STYLE_*), as a new untitled model. */
int app_load_builtin(app *a, int32_t style);
void app_new(app *a);
void app_after_change(app *a);  /* recompute hash/modified after any model change */
int app_select(app *a, hair_cluster c, uint32_t cp);
int app_select_root(app *a, uint32_t index);
int app_select_child(app *a, uint32_t index);
int app_select_parent(app *a);
int app_select_next(app *a);
int app_subdivide(app *a, uint32_t count, float rho);
int app_edit_begin(app *a);
int app_edit_step(app *a, const hair_edit_params *p);
int app_edit_end(app *a);
/* drag_tool.c: a drag of (dx, dy) pixels from its start as the chosen tool's edit step */
void drag_tool_params(app *a, float dx, float dy, hair_edit_params *p);
/* brush_tool.c: a brush stroke from window positions (the mouse, the pen
 * with pressure in [0, 1], the script), one undo step; the circle the
 * brush would make at a position (app_brush_hover: a->brush_shown) */
#define BRUSH_BY_MOUSE 1
#define BRUSH_BY_PEN 2
#define BRUSH_BY_SCRIPT 3
int app_brush_begin(app *a, int by);
int app_brush_sample(app *a, float px, float py, float pressure);
int app_brush_end(app *a);
void app_brush_hover(app *a, float px, float py);
/* the script's `brush TOOL DEPTH RADIUS STRENGTH x0 y0 x1 y1 STEPS` */
int app_brush_stroke(app *a, int32_t tool, int depth, float radius_px, float strength, const float from[2], const float to[2], uint32_t steps);
int app_move(app *a, float dx, float dy, float dz);
int app_scale(app *a, float sn, float sb, float r);
int app_twist(app *a, float angle);
int app_curl(app *a, float turns, float radius);
int app_copy(app *a);
int app_paste(app *a);
int app_set_binder(app *a);
int app_bind_to_binder(app *a);
int app_release_binder(app *a);
int app_delete(app *a);
int app_undo(app *a);
int app_redo(app *a);
int app_configure_strands(app *a, uint32_t count, uint32_t segments);
int app_create_root_from_outline(app *a, const float *uv, uint32_t n, float length);
/* a circular root contour at scalp (u, v) (the script's `root`) */
int app_create_root_at(app *a, float u, float v, float radius, float length);
int app_pick(app *a, float px, float py);
const char *app_cluster_name(const app *a, hair_cluster c, char *buf, size_t cap);
int app_rename(app *a, hair_cluster c, const char *name); /* the selected cluster's name, saved with the model */

/* render_gl.c */
int render_init(app *a);
void render_shutdown(app *a);
void render_invalidate(app *a);        /* caches stale (after a load) */
void render_prepare(app *a);           /* update, shadows, shading, ordering */
void render_draw(app *a, int w, int h);
int render_screenshot(app *a, const char *path);

/* files.c */
int files_save(app *a, const char *path);
int files_open(app *a, const char *path);
int files_export_obj(app *a, const char *path);
void files_recovery_path(app *a, const char *dir);
void files_autosave(app *a, double now);
int files_recovery_available(const app *a);
int files_recover(app *a);
void files_discard_recovery(app *a);

/* script.c */
int script_run_file(app *a, const char *path, void (*frame)(app *, int));
int script_exec_line(app *a, const char *line, void (*frame)(app *, int));

/* ui_*.c: one panel each; ui_files owns the menu bar and the modals.
 * ui_files returns 1 when the application should exit. */
void ui_tree(app *a);
void ui_tools(app *a);
void ui_render(app *a);
void ui_scalp(app *a);
void ui_brush(app *a);
int ui_files(app *a, int close_requested);
void ui_viewport_input(app *a);
void ui_keys(app *a, int key, int mods);

#endif
