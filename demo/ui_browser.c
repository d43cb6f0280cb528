/*
 * The file browser of the open and save dialogs: the folder's entries
 * (folders first, then the files whose extension the dialog takes), a
 * click to choose, a double click to open a folder or take a file, the
 * path typed in (a name in the folder, or a whole path; Enter takes it),
 * up, home and documents. It opens in the folder used last, else the
 * documents folder (files_documents_dir), never the working directory.
 */
#define _POSIX_C_SOURCE 200809L
#include "ui.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAX_ENTRIES 4096

typedef struct entry {
    char name[256];
    int dir;
} entry;

static entry *entries;
static int entry_count, listed, chosen = -1;
static char dir[APP_PATH_MAX], typed[APP_PATH_MAX], exts[128], list_error[256];

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* The extensions ("obj hair usda tfx"), empty for any file. */
static int wanted(const char *name)
{
    const char *dot = strrchr(name, '.'), *p = exts;
    size_t n;
    if (!exts[0]) return 1;
    if (!dot) return 0;
    dot++;
    n = strlen(dot);
    while (*p) {
        size_t k = strcspn(p, " ");
        if (k == n && !strncmp(p, dot, n)) return 1;
        p += k;
        while (*p == ' ') p++;
    }
    return 0;
}

static int by_kind_then_name(const void *x, const void *y)
{
    const entry *a = x, *b = y;
    if (a->dir != b->dir) return b->dir - a->dir;
    return strcmp(a->name, b->name);
}

static void list(void)
{
    DIR *d;
    struct dirent *e;
    listed = 1;
    entry_count = 0;
    chosen = -1;
    list_error[0] = 0;
    if (!entries && !(entries = malloc(sizeof *entries * MAX_ENTRIES))) return;
    if (!(d = opendir(dir))) {
        snprintf(list_error, sizeof list_error, "cannot list %.200s", dir);
        return;
    }
    while ((e = readdir(d)) && entry_count < MAX_ENTRIES) {
        char full[APP_PATH_MAX + 260];
        int isdir;
        if (e->d_name[0] == '.') continue; /* hidden files, . and .. (Up goes up) */
        snprintf(full, sizeof full, "%s/%s", dir, e->d_name);
        isdir = is_dir(full);
        if (!isdir && !wanted(e->d_name)) continue;
        snprintf(entries[entry_count].name, sizeof entries[0].name, "%s", e->d_name);
        entries[entry_count].dir = isdir;
        entry_count++;
    }
    closedir(d);
    qsort(entries, (size_t)entry_count, sizeof *entries, by_kind_then_name);
}

static void go_to(const char *path)
{
    char real[APP_PATH_MAX];
    if (!realpath(path, real)) snprintf(real, sizeof real, "%s", path);
    snprintf(dir, sizeof dir, "%s", real);
    listed = 0;
}

void ui_browser_open(app *a, const char *start, const char *extensions)
{
    char folder[APP_PATH_MAX];
    const char *slash;
    snprintf(exts, sizeof exts, "%s", extensions ? extensions : "");
    typed[0] = 0;
    folder[0] = 0;
    /* a path given: its folder and its name; else the last folder used */
    if (start && start[0]) {
        slash = strrchr(start, '/');
        if (slash) {
            snprintf(folder, sizeof folder, "%.*s", (int)(slash - start), start);
            if (!folder[0]) snprintf(folder, sizeof folder, "/");
            snprintf(typed, sizeof typed, "%s", slash + 1);
        } else
            snprintf(typed, sizeof typed, "%s", start);
    }
    if (!folder[0] || !is_dir(folder)) snprintf(folder, sizeof folder, "%s", a->last_dir[0] && is_dir(a->last_dir) ? a->last_dir : files_documents_dir());
    go_to(folder);
}

/* The path the dialog takes: the typed text, in the folder unless it is a
 * whole path. */
static void result_path(char *out, size_t cap)
{
    if (typed[0] == '/') snprintf(out, cap, "%s", typed);
    else if (typed[0] == '~' && typed[1] == '/' && getenv("HOME")) snprintf(out, cap, "%s%s", getenv("HOME"), typed + 1);
    else snprintf(out, cap, "%s/%s", strcmp(dir, "/") ? dir : "", typed);
}

int ui_browser(app *a, char *path_out, size_t cap)
{
    char candidate[APP_PATH_MAX * 2];
    int go = 0, i;
    ImVec2 avail;
    if (!listed) list();
    igTextWrapped("in %s", dir);
    if (ui_button("Up")) {
        char up[APP_PATH_MAX + 4];
        snprintf(up, sizeof up, "%s/..", dir);
        go_to(up);
    }
    igSameLine(0, -1);
    if (ui_button("Home") && getenv("HOME")) go_to(getenv("HOME"));
    igSameLine(0, -1);
    if (ui_button("Documents")) go_to(files_documents_dir());
    igGetContentRegionAvail(&avail);
    if (igBeginChild_Str("entries", v2(avail.x > 420 ? avail.x : 420, 220), true, 0)) {
        if (list_error[0]) igTextUnformatted(list_error, NULL);
        for (i = 0; i < entry_count && listed; i++) {
            char label[300];
            snprintf(label, sizeof label, "%s%s", entries[i].name, entries[i].dir ? "/" : "");
            if (igSelectable_Bool(label, i == chosen, ImGuiSelectableFlags_AllowDoubleClick | ImGuiSelectableFlags_DontClosePopups, v2(0, 0))) {
                chosen = i;
                if (!entries[i].dir) snprintf(typed, sizeof typed, "%s", entries[i].name);
                if (igIsMouseDoubleClicked(ImGuiMouseButton_Left)) {
                    char next[APP_PATH_MAX + 260];
                    snprintf(next, sizeof next, "%s/%s", dir, entries[i].name);
                    if (entries[i].dir) go_to(next);
                    else go = 1;
                }
            }
        }
    }
    igEndChild();
    igTextUnformatted("File:", NULL);
    igSameLine(0, -1);
    /* typing goes to the path whenever nothing else holds the keyboard */
    if (!igIsAnyItemActive()) igSetKeyboardFocusHere(0);
    ui_push_label_width("");
    go |= igInputText("##path", typed, sizeof typed, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll, NULL, NULL);
    ui_probe_item("path");
    ui_probe_text("path", typed);
    igPopItemWidth();
    go |= ui_button("OK");
    igSameLine(0, -1);
    if (ui_button("Cancel")) return -1;
    if (!go || !typed[0]) return 0;
    result_path(candidate, sizeof candidate);
    if (is_dir(candidate)) { /* a folder typed in: go there */
        go_to(candidate);
        typed[0] = 0;
        return 0;
    }
    snprintf(path_out, cap, "%s", candidate);
    snprintf(a->last_dir, sizeof a->last_dir, "%s", dir);
    return 1;
}
