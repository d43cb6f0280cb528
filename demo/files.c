/*
 * The demo's files, written so that work is never lost: models saved
 * through hair_model_save and common/atomic_file (a temporary file,
 * fsync, rename), opened through hair_model_load (a bad file leaves the
 * model as it was), an autosave to a recovery file that the next start
 * offers back, and the strands exported through hair_export.
 */
#define _POSIX_C_SOURCE 200809L
#include "app.h"
#include "../common/atomic_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int read_file(const char *path, unsigned char **out, size_t *len)
{
    FILE *f = fopen(path, "rb");
    long n;
    *out = NULL;
    if (!f) return -1;
    if (fseek(f, 0, SEEK_END) || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET)) { fclose(f); return -1; }
    *out = malloc((size_t)n + 1);
    if (!*out || fread(*out, 1, (size_t)n, f) != (size_t)n) { fclose(f); free(*out); *out = NULL; return -1; }
    fclose(f);
    *len = (size_t)n;
    return 0;
}

static int save_model_bytes(app *a, const char *path, char *err, size_t cap)
{
    size_t n = 0;
    unsigned char *buf;
    int rc;
    if (hair_model_save(a->ctx, NULL, 0, &n, err, cap) != HAIR_OK) return -1;
    buf = malloc(n ? n : 1);
    if (!buf) { snprintf(err, cap, "out of memory"); return -1; }
    if (hair_model_save(a->ctx, buf, n, &n, err, cap) != HAIR_OK) {
        free(buf);
        return -1;
    }
    rc = atomic_write_file(path, buf, n, err, cap);
    free(buf);
    return rc;
}

int files_save(app *a, const char *path)
{
    char err[512];
    if (!path || !path[0]) { app_status(a, "save: no file name"); return -1; }
    if (save_model_bytes(a, path, err, sizeof err)) {
        app_status(a, "save %s: %s", path, err);
        return -1;
    }
    if (path != a->path) snprintf(a->path, sizeof a->path, "%s", path);
    a->saved_hash = hair_model_hash(a->ctx);
    a->modified = 0;
    files_discard_recovery(a);
    app_status(a, "saved %s", path);
    return 0;
}

/* Whether the file's model needs another context than the current one
 * (other control points, more clusters, strands or segments); if so,
 * needs receives what it needs. A bad file is left to hair_model_load to
 * name. */
static int needs_other_ctx(const app *a, const unsigned char *buf, size_t len, hair_ctx_desc *needs)
{
    hair_model_file_info info;
    hair_ctx_desc cur;
    hair_model_file_info_init(&info);
    if (hair_model_probe(buf, len, &info, NULL, 0) != HAIR_OK) return 0;
    hair_ctx_get_desc(a->ctx, &cur);
    hair_ctx_desc_init(needs);
    needs->control_points = info.control_points;
    needs->max_clusters = info.min_max_clusters;
    needs->max_strands = info.strands;
    needs->max_segments = info.segments;
    return info.control_points != cur.control_points || info.min_max_clusters > cur.max_clusters || info.strands > cur.max_strands ||
           info.segments > cur.max_segments;
}

int files_open(app *a, const char *path)
{
    unsigned char *buf;
    hair_ctx_desc needs;
    size_t len = 0;
    if (read_file(path, &buf, &len)) {
        app_status(a, "open %s: %s", path, strerror(errno));
        return -1;
    }
    if (hair_edit_is_open(a->ctx)) hair_edit_cancel(a->ctx);
    if (needs_other_ctx(a, buf, len, &needs)) {
        /* a model the current context cannot hold (a fitted one, say):
         * loaded into one made for it, which replaces the current one only
         * once the load succeeded */
        hair_ctx *ctx;
        void *mem;
        if (app_ctx_create(a, &needs, &ctx, &mem)) {
            free(buf);
            return -1;
        }
        if (hair_model_load(ctx, buf, len) != HAIR_OK) {
            app_status(a, "open %s: %s", path, hair_ctx_message(ctx));
            free(mem);
            free(buf);
            return -1;
        }
        app_ctx_replace(a, ctx, mem);
    } else if (hair_model_load(a->ctx, buf, len) != HAIR_OK) {
        app_status(a, "open %s: %s", path, hair_ctx_message(a->ctx));
        free(buf);
        return -1;
    }
    free(buf);
    app_fit_forget(a);
    if (path != a->path) snprintf(a->path, sizeof a->path, "%s", path);
    a->sel.id = a->copy_source.id = a->binder.id = 0;
    a->saved_hash = hair_model_hash(a->ctx);
    a->modified = 0;
    render_invalidate(a);
    app_status(a, "opened %s", path);
    return 0;
}

/* The strands through hair_export, the format chosen by the extension:
 * .hair (cyHair), .usda (USD BasisCurves), .tfx (TressFX), else OBJ. */
int files_export_obj(app *a, const char *path)
{
    const char *dot = strrchr(path, '.');
    int32_t fmt = HAIR_FORMAT_OBJ;
    hair_export_desc d;
    unsigned char *buf;
    size_t n = 0;
    char err[512];
    int rc;
    if (dot && !strcmp(dot, ".hair")) fmt = HAIR_FORMAT_HAIR;
    else if (dot && !strcmp(dot, ".usda")) fmt = HAIR_FORMAT_USDA;
    else if (dot && !strcmp(dot, ".tfx")) fmt = HAIR_FORMAT_TFX;
    hair_export_desc_init(&d);
    d.info = "libhair sculpting demo";
    if (update_pool_run(a->pool, a->ctx) != HAIR_OK) {
        app_status(a, "export %s: %s", path, hair_ctx_message(a->ctx));
        return -1;
    }
    if (hair_export(a->ctx, fmt, &d, NULL, 0, &n, err, sizeof err) != HAIR_OK) {
        app_status(a, "export %s: %s", path, err);
        return -1;
    }
    if (!(buf = malloc(n ? n : 1))) {
        app_status(a, "export %s: out of memory", path);
        return -1;
    }
    if (hair_export(a->ctx, fmt, &d, buf, n, &n, err, sizeof err) != HAIR_OK) {
        app_status(a, "export %s: %s", path, err);
        free(buf);
        return -1;
    }
    rc = atomic_write_file(path, buf, n, err, sizeof err);
    free(buf);
    if (rc) { app_status(a, "export %s: %s", path, err); return -1; }
    app_status(a, "exported the strands to %s (%s)", path, hair_format_name(fmt));
    return 0;
}

static void mkdirs(const char *dir)
{
    char tmp[APP_PATH_MAX];
    char *p;
    snprintf(tmp, sizeof tmp, "%s", dir);
    for (p = tmp + 1; *p; p++)
        if (*p == '/') {
            *p = 0;
            mkdir(tmp, 0700);
            *p = '/';
        }
    mkdir(tmp, 0700);
}

/* dir NULL: $HAIR_DEMO_STATE_DIR, $XDG_STATE_HOME/hair-demo or
 * ~/.local/state/hair-demo. */
void files_recovery_path(app *a, const char *dir)
{
    char d[APP_PATH_MAX - 32];
    const char *e;
    if (dir) snprintf(d, sizeof d, "%s", dir);
    else if ((e = getenv("HAIR_DEMO_STATE_DIR")) && e[0]) snprintf(d, sizeof d, "%s", e);
    else if ((e = getenv("XDG_STATE_HOME")) && e[0]) snprintf(d, sizeof d, "%s/hair-demo", e);
    else if ((e = getenv("HOME")) && e[0]) snprintf(d, sizeof d, "%s/.local/state/hair-demo", e);
    else snprintf(d, sizeof d, ".hair-demo");
    mkdirs(d);
    snprintf(a->recovery, sizeof a->recovery, "%s/recovery.hairmodel", d);
}

static void recovery_meta_path(const app *a, char *out, size_t cap)
{
    snprintf(out, cap, "%s.path", a->recovery);
}

void files_autosave(app *a, double now)
{
    char err[512], meta[APP_PATH_MAX + 8];
    uint64_t h;
    if (!a->autosave || !a->recovery[0] || now - a->last_autosave < 15.0 || hair_edit_is_open(a->ctx)) return;
    a->last_autosave = now;
    if (!a->modified) return;
    h = hair_model_hash(a->ctx);
    if (h == a->autosaved_hash) return;
    if (save_model_bytes(a, a->recovery, err, sizeof err)) {
        app_status(a, "autosave failed: %s", err);
        return;
    }
    recovery_meta_path(a, meta, sizeof meta);
    atomic_write_file(meta, a->path, strlen(a->path), err, sizeof err);
    a->autosaved_hash = h;
}

int files_recovery_available(const app *a)
{
    struct stat st;
    return a->recovery[0] && stat(a->recovery, &st) == 0 && st.st_size > 0;
}

int files_recover(app *a)
{
    char meta[APP_PATH_MAX + 8], orig[APP_PATH_MAX];
    unsigned char *m = NULL;
    size_t len = 0;
    recovery_meta_path(a, meta, sizeof meta);
    orig[0] = 0;
    if (!read_file(meta, &m, &len)) {
        if (len >= sizeof orig) len = sizeof orig - 1;
        memcpy(orig, m, len);
        orig[len] = 0;
        free(m);
    }
    if (files_open(a, a->recovery)) return -1;
    snprintf(a->path, sizeof a->path, "%s", orig);
    a->saved_hash = 0; /* recovered work is unsaved until saved */
    a->modified = 1;
    app_status(a, "recovered the autosaved model%s%s", orig[0] ? " of " : "", orig);
    return 0;
}

void files_discard_recovery(app *a)
{
    char meta[APP_PATH_MAX + 8];
    if (!a->recovery[0]) return;
    unlink(a->recovery);
    recovery_meta_path(a, meta, sizeof meta);
    unlink(meta);
    a->autosaved_hash = 0;
}

/* Where the file dialogs open: the documents folder of the XDG user
 * directories (user-dirs.dirs), else ~/Documents, else the home folder;
 * the working directory only when there is no home. */
const char *files_documents_dir(void)
{
    static char dir[APP_PATH_MAX];
    const char *home = getenv("HOME"), *cfg = getenv("XDG_CONFIG_HOME");
    char conf[APP_PATH_MAX], line[APP_PATH_MAX];
    struct stat st;
    FILE *f;
    dir[0] = 0;
    if (cfg && cfg[0]) snprintf(conf, sizeof conf, "%s/user-dirs.dirs", cfg);
    else snprintf(conf, sizeof conf, "%s/.config/user-dirs.dirs", home ? home : "");
    if (home && (f = fopen(conf, "r"))) {
        while (fgets(line, sizeof line, f)) {
            char *v = line + strlen("XDG_DOCUMENTS_DIR=\""), *q;
            if (strncmp(line, "XDG_DOCUMENTS_DIR=\"", strlen("XDG_DOCUMENTS_DIR=\""))) continue;
            if ((q = strchr(v, '"'))) *q = 0;
            if (!strncmp(v, "$HOME", 5)) snprintf(dir, sizeof dir, "%s%s", home, v + 5);
            else snprintf(dir, sizeof dir, "%s", v);
        }
        fclose(f);
        if (dir[0] && stat(dir, &st) == 0 && S_ISDIR(st.st_mode)) return dir;
    }
    if (home && home[0]) {
        snprintf(dir, sizeof dir, "%s/Documents", home);
        if (stat(dir, &st) == 0 && S_ISDIR(st.st_mode)) return dir;
        snprintf(dir, sizeof dir, "%s", home);
        return dir;
    }
    return ".";
}
