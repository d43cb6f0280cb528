/*
 * The sculpting demo (demo/README.md; paper §5 editing and §6 rendering):
 * the state every part shares, and the operations the UI panels and the
 * headless script both call, so a script does exactly what a click does.
 */
#ifndef HAIR_DEMO_APP_H
#define HAIR_DEMO_APP_H

#include <hair/hair.h>
#include "update_pool.h"
#include "view_lod.h"
#include <stdbool.h>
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
int camera_project(const camera *c, int w, int h, const float p[3], float *px, float *py);
/* The head faces +z, so its own left ear is at +x. */
#define CAMERA_FRONT 0 /* from +z, facing the face */
#define CAMERA_LEFT 1  /* from +x: the head's left side */
#define CAMERA_BACK 2
#define CAMERA_RIGHT 3 /* from -x: the head's right side */
#define CAMERA_TOP 4
void camera_preset(camera *c, int which);
void camera_frame(camera *c, const float center[3], float radius);

/* Times of the stages of the last frame, ms, and what it drew. */
typedef struct frame_stats {
    double update, shadow, shade, order, draw, head, hair, present, overlay, ui, ui_build, frame;
    double fps;              /* smoothed over the last frames */
    uint32_t segments;       /* drawn this frame */
    uint32_t shown_segments; /* in the picture on screen */
    uint32_t full_segments;  /* of the full model */
    int converged;           /* the picture on screen is the full model, current */
} frame_stats;

/* How the strands are sent to OpenGL (render_settings.draw_path). */
#define DRAW_IMMEDIATE 0 /* glBegin/glEnd per segment: the paper's path */
#define DRAW_ARRAYS 1    /* client vertex arrays, glDrawElements */
#define DRAW_BUFFERS 2   /* vertex buffer objects: positions, colours and the visibility order on the GPU */

/* The docked panels (layout.c). */
#define PANEL_TREE 0
#define PANEL_TOOLS 1
#define PANEL_RENDER 2
#define PANEL_SCALP 3
#define PANEL_DEVICES 4 /* at the foot of the left column, a title bar until opened */
#define PANEL_BRUSH 5   /* at the foot of the right column, the same */
#define PANEL_COUNT 6

typedef struct ui_layout {
    /* asked for by the artist (0: from the window's size); remembered */
    float left_w, right_w;         /* column widths, px */
    float left_split, right_split; /* the upper panel's share of its column */
    /* as laid out for the window */
    int win_w, win_h;
    float menu_h, status_h;
    float col_w[2], split[2];
    float rect[PANEL_COUNT][4];    /* x, y, w, h in window pixels */
    float view[4];                 /* the 3D view between the columns */
    float drawn[PANEL_COUNT][4];   /* where ImGui drew each panel last */
    int foot_shown[2], foot_open[2]; /* each column's foot panel (Devices, Brush) is there, and open */
    int foot_forced[2];              /* opened or folded by the demo, not by a click on its title */
    int dirty;
    unsigned generation, applied[PANEL_COUNT];
    int settled[PANEL_COUNT];
} ui_layout;

#define TOOL_MOVE 0
#define TOOL_SCALE 1
#define TOOL_TWIST 2

/* What a drag in the scalp panel does (ui_scalp.c); the script's
 * `scalp MODE` names them in this order. */
#define SCALP_SELECT 0   /* a click selects the cluster there, a drag picks by rectangle or lasso */
#define SCALP_MOVE 1     /* a drag moves, scales or turns the selected cluster's contour */
#define SCALP_NEW_ROOT 2 /* a drawn outline becomes a root cluster */
#define SCALP_OUTLINE 3  /* a drawn outline becomes the selected cluster's contour */
#define SCALP_DENSITY 4  /* paints the density map */
#define SCALP_PARTING 5  /* draws, moves and removes partings */
#define SCALP_MODE_COUNT 6

typedef struct render_settings {
    float alpha;           /* line opacity */
    int lod_strands;       /* 0 = all */
    int segment_step;      /* draw every n-th vertex */
    int shadows;           /* opacity shadow maps, one set per light */
    float light[3];        /* toward the key light */
    float light_color[3];  /* its RGB intensity */
    int fill;              /* a second, fill light */
    float fill_dir[3];     /* toward it */
    float fill_color[3];
    float color[3];        /* base hair colour */
    int draw_path;         /* DRAW_IMMEDIATE, DRAW_ARRAYS or DRAW_BUFFERS */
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
    int move_root;       /* comb: the roots slide over the scalp */
    float frizz;         /* cm the frizz brush paints toward */
} brush_settings;

struct render_cache; /* render_gl.c */
struct devices;      /* devices.c: 3D mice and pen tablets */
typedef struct fit_import fit_import; /* import_fit.c */
struct view_target;  /* view_target.c */

#define APP_MAX_PICKED 1024 /* clusters a rectangle or lasso selection keeps */

typedef struct app {
    hair_ctx *ctx;
    void *ctx_mem;
    update_pool *pool;     /* the strand update on every core; NULL: on this thread */
    hair_mesh *head;
    void *head_mem;
    uint32_t head_version; /* bumped when the head changes */
    int head_builtin;      /* libhair's procedural head (the default scalp fits it) */
    char head_path[APP_PATH_MAX]; /* the OBJ it came from, "" for the procedural head */
    hair_cpt *collider;    /* the head's distance grid (collision.c), built on first use */
    void *collider_mem;
    uint32_t collide_flags; /* HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS, in effect */
    uint32_t collide_wanted; /* asked for (in effect once the grid is built) */
    render_settings rs;
    struct render_cache *rc;
    struct view_target *vt;
    camera cam;
    int width, height;     /* framebuffer */
    int win_w, win_h;      /* window (ImGui's coordinates) */
    float fb_scale;        /* framebuffer pixels per window pixel */
    int view_x, view_y, view_w, view_h; /* the 3D view in the framebuffer, y from the top */
    ui_layout layout;
    view_lod lod;          /* level of detail while interacting (view_lod.c) */
    int interacting;       /* the artist drags, orbits, brushes or holds a widget (set by the panels each frame) */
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
    hair_cluster hover;    /* the cluster whose control point is under the cursor */
    uint32_t hover_cp;
    hair_cluster copy_source;
    hair_cluster binder;
    int scalp_tool;                    /* SCALP_* */
    hair_density_stroke_desc density;  /* the density brush: radius, value, strength, falloff */
    int symmetry;          /* edits and brush strokes mirrored across the head
                              onto the mirror clusters (hair_*_desc.symmetry) */
    /* clusters picked by a rectangle or lasso in the scalp panel (§5.3);
     * sel is the first of them */
    hair_cluster picked[APP_MAX_PICKED];
    uint32_t picked_n;
    /* a contour dragged in the scalp panel: each step replaces the last
     * (undone and done again from the start), so a drag is one undo step */
    int contour_dragging, contour_drag_applied;
    float contour_drag_last[4]; /* du, dv, scale, rotate of the step standing */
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
    int open_requested;    /* Ctrl+O: the same */
    char last_dir[APP_PATH_MAX]; /* the file browser's last folder ("": the documents folder) */
    int window_rect[4];    /* x, y, w, h of the window, remembered (w 0: none yet) */
    int prefs_changed;     /* a remembered setting changed since the last save */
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
    uint32_t ref_version;  /* bumped when they change */
} app;

/* input_queue.c: the window's input, fed to ImGui one transition per key
 * and button a frame (no press is lost however slow a frame is) */
#define INPUT_KEY 1
#define INPUT_CHAR 2
#define INPUT_BUTTON 3
#define INPUT_SCROLL 4
#define INPUT_MOVE 5
#define INPUT_RELEASE 0 /* GLFW's actions */
#define INPUT_PRESS 1
#define INPUT_REPEAT 2
typedef struct input_event {
    int type;
    int code;          /* key (GLFW_KEY_*) or button */
    int action;        /* INPUT_PRESS, INPUT_RELEASE, INPUT_REPEAT */
    int mods;          /* GLFW_MOD_* */
    unsigned ch;       /* INPUT_CHAR: the code point */
    float x, y;        /* the cursor (window pixels); INPUT_SCROLL: the wheel */
    int synthetic;     /* pushed by a script or the bench, not the window system */
} input_event;
void input_queue_push(const input_event *e);
/* A pointer event of a script or the bench (INPUT_MOVE or INPUT_BUTTON). */
void input_push_pointer(int type, int button, int action, float x, float y);
/* Before igNewFrame (after the backend's NewFrame): the queued events, in
 * order, at most one transition per key and button; shortcut() gets each
 * key press and repeat as it is applied. */
void input_queue_apply(app *a, void (*shortcut)(app *, int key, int mods));
unsigned input_queue_pending(void);
unsigned input_queue_serial(void); /* events pushed so far */
int input_key_down(int key);
void input_queue_reset(void);
void input_queue_synthetic_only(int on); /* headless runs: only the script's pointer counts */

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
/* While a fit runs its model will replace this one: a change begun now
 * would be lost. Says so in the status line (what: the change) and returns
 * 1; 0 when no fit runs. */
int app_fit_refuses(app *a, const char *what);
float app_fit_progress(const app *a);
/* forgets the fit errors (another model was opened) */
void app_fit_forget(app *a);
/* fit_view.c: recolours the shaded strands by fit error when
 * rs.fit_error_view is on (below render_gl.c, which calls it) */
void app_fit_colour(app *a, float *rgb, uint32_t strands, uint32_t vps);
/* head avoidance, §5.4 (collision.c): flags HAIR_COLLIDE_*, 0 for off */
int app_set_collision(app *a, uint32_t flags);
void app_collision_free(app *a);
void collision_poll(app *a);               /* each frame: a grid built in the background is attached */
int collision_building(float *fraction);   /* 1 while a grid is being built */
void collision_head_changed(app *a);       /* a new head: its grid is built anew */
void ui_collision_progress(app *a);        /* the build's progress bar, in a panel */

/* head.c: the head sculpted on */
int app_use_demo_head(app *a, const char *argv0); /* the scanned head of assets/heads/, else the procedural one */
int app_use_builtin_head(app *a);
/* Any OBJ: scale (its units to cm), orientation HAIR_MESH_Y_UP,
 * HAIR_MESH_Y_UP_FACE_NEG_Z or HAIR_MESH_Z_UP, place: the cranium's
 * centre moved to the origin. Refits the scalp, rebuilds the grid. */
int app_load_head(app *a, const char *path, float scale, int orientation, int place);
int app_scalp_to_head(app *a); /* the scalp fitted to the head (the procedural one: the default scalp); the status says why not */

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
/* scalp contours (§4.2 Figure 5, §4.4 Figure 10b): the selected cluster's
 * moved by (du, dv), scaled and turned about its centre, one undo step;
 * a drawn outline (n points) made its contour; a drag in the panel as
 * begin, steps (each the whole change from the start), end */
int app_contour_edit(app *a, float du, float dv, float scale, float rotate);
int app_set_contour_from_outline(app *a, const float *uv, uint32_t n);
void app_contour_drag_begin(app *a);
int app_contour_drag_step(app *a, float du, float dv, float scale, float rotate);
void app_contour_drag_end(app *a);
/* selection in scalp space (§5.3): clusters whose contour centre lies in
 * the rectangle or inside the lasso of n (u,v) points, depth filter applied */
int app_select_rect(app *a, float u0, float v0, float u1, float v1);
int app_select_lasso(app *a, const float *uv, uint32_t n);
/* The control point under (wx, wy), window pixels (where the cursor is):
 * app_pick selects it, app_pick_at only says which it is. */
int app_pick(app *a, float wx, float wy);
int app_pick_at(const app *a, float wx, float wy, hair_pick *out);
/* scalp_paint.c: density strokes and partings (the scalp panel's tools) */
int app_density_begin(app *a);
int app_density_dab(app *a, float u, float v, float pressure);
int app_density_end(app *a);
int app_density_stroke(app *a, float u0, float v0, float u1, float v1, uint32_t steps);
int app_density_clear(app *a);
int app_parting_add(app *a, const float *uv, uint32_t n); /* a drawn line, simplified to fit */
int app_parting_remove(app *a, uint32_t index);
int app_parting_move_point(app *a, uint32_t index, uint32_t point, float u, float v);
int app_parting_near(const app *a, float u, float v, float reach, int *point);
/* cluster_names.c: its own name, else "root 3 / 2 / 5" */
const char *app_cluster_name(const app *a, hair_cluster c, char *buf, size_t cap);
const char *app_cluster_path(const app *a, hair_cluster c, char *buf, size_t cap);
int app_rename(app *a, hair_cluster c, const char *name);
void app_view_preset(app *a, int which);  /* CAMERA_FRONT ... CAMERA_TOP */
void app_frame_selection(app *a);         /* the selected cluster fills the view */
void app_frame_head(app *a); /* the selected cluster's name, saved with the model */

/* render_gl.c */
int render_init(app *a);
void render_shutdown(app *a);
void render_invalidate(app *a);        /* caches stale (after a load) */
void render_prepare(app *a);           /* the strand update */
/* The 3D view into the back buffer's view rectangle: the level of detail's
 * work for this frame (shadows, shading, ordering, drawing), the picture,
 * the overlays. */
void render_draw(app *a);
void render_frame_done(app *a, double frame_ms); /* the frame's cost, for the level of detail */
int render_screenshot(app *a, const char *path);
/* render_overlay.c: an RGBA picture as a texture (tex 0: a new one), for a panel to draw */
unsigned gl_texture_rgba(unsigned tex, int w, int h, const uint8_t *px);

/* layout.c: the panels docked around the 3D view */
/* Whether a column's foot panel (0: Devices, 1: Brush) is drawn, before layout_compute. */
void layout_show_foot(ui_layout *l, int column_index, int shown);
/* A foot panel opened or folded by the demo (before layout_compute: laid out this frame). */
void layout_open_foot(ui_layout *l, int column_index, int open);
void layout_compute(ui_layout *l, int win_w, int win_h, float menu_h, float status_h);
bool layout_begin(app *a, int panel, const char *title, int flags); /* igBegin at the panel's place */
void layout_end(app *a, int panel);                                 /* igEnd, following a resize by the artist */
void layout_reset(ui_layout *l);
int layout_inside_window(const app *a);

/* files.c */
int files_save(app *a, const char *path);
int files_open(app *a, const char *path);
int files_export_obj(app *a, const char *path);
const char *files_documents_dir(void);  /* XDG_DOCUMENTS_DIR, ~/Documents, else home */
void files_recovery_path(app *a, const char *dir);
void files_autosave(app *a, double now);
int files_recovery_available(const app *a);
int files_recover(app *a);
void files_discard_recovery(app *a);

/* window.c: the GLFW window; its callbacks queue the input */
int window_open(app *a, int width, int height, int resizable, int x, int y);
void window_close(void);
void window_sizes(app *a);             /* framebuffer and window sizes into a */
void window_poll(double wait);         /* events; waits up to `wait` s for one when > 0 */
void window_begin_ui(app *a, void (*shortcut)(app *, int, int)); /* backend frames, the queue, igNewFrame */
void window_end_ui(void);              /* igRender and its draw data */
void window_swap(void);
int window_should_close(void);
int window_take_close_request(void);   /* the window's close button with unsaved changes */
int window_focused(void);
void window_set_size(int w, int h);
void window_set_pos(int x, int y);
void window_get_geometry(int *x, int *y, int *w, int *h);
double window_time(void);

/* frame.c: one frame */
#define FRAME_UI 0   /* the whole window: the 3D view, the panels, swapped */
#define FRAME_VIEW 1 /* the 3D view alone over the window, left in the back buffer */
void run_frame(app *a, int mode);
int frame_quit_requested(void);        /* File > Quit or Ctrl+Q went through */

/* bench.c: `hair-demo --bench paper|drag` (JSON lines) */
void bench_paper(app *a, int frames, int strands);
void bench_drag(app *a, int frames);

/* view_prefs.c: the demo's own preferences (render settings, window and
 * panels, the last folder) as lines of the preferences file (prefs.c) */
int view_prefs_parse_line(app *a, const char *line, size_t len, char *msg, size_t cap); /* 1 ours, 0 not, -1 bad */
size_t view_prefs_format(const app *a, char *buf, size_t cap);
void view_prefs_frame(app *a, double now); /* saves a second after a change */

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
void ui_brush_fold(app *a); /* before the layout: brush mode turned on opens the Brush panel, off folds it */
int ui_files(app *a, int close_requested);
void ui_viewport_input(app *a);
void ui_keys(app *a, int key, int mods);

#endif
