/*
 * The menu bar, the file dialogs (a path typed in: no native dialog), the
 * confirmation before losing unsaved changes (new, open, quit), the offer
 * of an autosaved recovery file at start, the progress of an import as
 * editable hair (with Cancel), and the status bar.
 */
#include "app.h"
#include "imgui_c.h"

#include <stdio.h>
#include <string.h>

#define ASK_NONE 0
#define ASK_OPEN 1
#define ASK_SAVE_AS 2
#define ASK_EXPORT 3
#define ASK_SHOT 4
#define ASK_REFERENCE 5
#define ASK_FIT 6

#define AFTER_NONE 0
#define AFTER_NEW 1
#define AFTER_OPEN 2
#define AFTER_QUIT 3
#define AFTER_BUILTIN 4
#define AFTER_FIT 5

static int ask;                 /* which path dialog to open */
static int32_t after_style;     /* the gallery style of AFTER_BUILTIN */
static int after;               /* what to do once unsaved changes are dealt with */
static char path_buf[APP_PATH_MAX];

static ImVec2 v2(float x, float y)
{
    ImVec2 r;
    r.x = x;
    r.y = y;
    return r;
}

static void start_ask(int what, const char *initial)
{
    ask = what;
    snprintf(path_buf, sizeof path_buf, "%s", initial);
}

/* Returns 1 when the application should quit. */
static int do_after(app *a, int what)
{
    switch (what) {
    case AFTER_NEW: app_new(a); break;
    case AFTER_BUILTIN: app_load_builtin(a, after_style); break;
    case AFTER_OPEN: start_ask(ASK_OPEN, a->path); break;
    case AFTER_FIT: start_ask(ASK_FIT, "hair.tfx"); break;
    case AFTER_QUIT: files_discard_recovery(a); return 1;
    default: break;
    }
    return 0;
}

static int guarded(app *a, int what)
{
    if (a->modified) {
        after = what;
        igOpenPopup_Str("Unsaved changes", 0);
        return 0;
    }
    return do_after(a, what);
}

static void save(app *a)
{
    if (a->path[0]) files_save(a, a->path);
    else start_ask(ASK_SAVE_AS, "untitled.hairmodel");
}

int ui_files(app *a, int close_requested)
{
    int quit = 0;
    const char *title[] = {"", "Open model", "Save model as", "Export strands", "Screenshot (.exr or .png)", "Reference strands (.tfx .hair)",
                           "Import as editable hair (.tfx .hair .data)"};
    static float ref_scale = 1.0f;
    static bool ref_z_up = false, ref_place = true, fit_on_head = false;
    if (igBeginMainMenuBar()) {
        if (igBeginMenu("File", true)) {
            if (igMenuItem_Bool("New (bald)", NULL, false, true)) quit |= guarded(a, AFTER_NEW);
            if (igBeginMenu("New from the gallery", true)) {
                /* the paper's figures, made with the editing tools (gallery.c) */
                int32_t st;
                for (st = 0; st < HAIR_STYLE_COUNT; st++)
                    if (igMenuItem_Bool(hair_style_name(st), NULL, false, true)) {
                        after_style = st;
                        quit |= guarded(a, AFTER_BUILTIN);
                    }
                igEndMenu();
            }
            if (igMenuItem_Bool("Open...", "Ctrl+O", false, true)) quit |= guarded(a, AFTER_OPEN);
            if (igMenuItem_Bool("Save", "Ctrl+S", false, true)) save(a);
            if (igMenuItem_Bool("Save as...", NULL, false, true)) start_ask(ASK_SAVE_AS, a->path[0] ? a->path : "untitled.hairmodel");
            if (igMenuItem_Bool("Export strands (.obj .hair .usda .tfx)...", NULL, false, true)) start_ask(ASK_EXPORT, "strands.obj");
            if (igMenuItem_Bool("Screenshot...", "F12", false, true)) start_ask(ASK_SHOT, "screenshot.exr");
            if (igMenuItem_Bool("Import reference strands (.tfx .hair)...", NULL, false, true)) start_ask(ASK_REFERENCE, "hair.tfx");
            if (igMenuItem_Bool("Hide reference strands", NULL, false, a->ref_n > 0)) app_clear_reference(a);
            if (igMenuItem_Bool("Import as editable hair (.tfx .hair .data)...", NULL, false, !app_fit_active(a))) quit |= guarded(a, AFTER_FIT);
            igSeparator();
            if (igMenuItem_Bool("Quit", "Ctrl+Q", false, true)) quit |= guarded(a, AFTER_QUIT);
            igEndMenu();
        }
        if (igBeginMenu("Edit", true)) {
            hair_undo_state us;
            us.struct_size = sizeof us;
            hair_undo_get_state(a->ctx, &us);
            if (igMenuItem_Bool("Undo", "Ctrl+Z", false, us.undo_steps > 0)) app_undo(a);
            if (igMenuItem_Bool("Redo", "Ctrl+Shift+Z", false, us.redo_steps > 0)) app_redo(a);
            igEndMenu();
        }
        igText("   %s%s", a->path[0] ? a->path : "untitled", a->modified ? " *" : "");
        igEndMainMenuBar();
    }
    /* status bar */
    igSetNextWindowPos(v2(0, (float)a->height - 24), ImGuiCond_Always, v2(0, 0));
    igSetNextWindowSize(v2((float)a->width, 24), ImGuiCond_Always);
    if (igBegin("##status", NULL, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoScrollbar)) {
        igText("%s", a->status);
    }
    igEnd();
    if (close_requested || a->quit_requested) {
        a->quit_requested = 0;
        quit |= guarded(a, AFTER_QUIT);
    }
    if (a->recovery_offered == 1) {
        igOpenPopup_Str("Recover unsaved work?", 0);
        a->recovery_offered = 2;
    }
    if (ask) {
        igOpenPopup_Str(title[ask], 0);
    }
    if (ask && igBeginPopupModal(title[ask], NULL, ImGuiWindowFlags_AlwaysAutoResize)) {
        int go;
        igText("File:");
        igSetKeyboardFocusHere(0);
        go = igInputText("##path", path_buf, sizeof path_buf, ImGuiInputTextFlags_EnterReturnsTrue, NULL, NULL);
        if (ask == ASK_REFERENCE || ask == ASK_FIT) {
            igSliderFloat("scale", &ref_scale, 0.01f, 100.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
            igCheckbox("the file is z up", &ref_z_up);
            igCheckbox("place on the head", &ref_place);
        }
        if (ask == ASK_FIT) igCheckbox("lay the scalp on the head (else fit it to the roots)", &fit_on_head);
        go |= igButton("OK", v2(120, 0));
        igSameLine(0, -1);
        if (igButton("Cancel", v2(120, 0))) {
            ask = ASK_NONE;
            igCloseCurrentPopup();
        } else if (go && path_buf[0]) {
            if (ask == ASK_OPEN) files_open(a, path_buf);
            else if (ask == ASK_SAVE_AS) files_save(a, path_buf);
            else if (ask == ASK_EXPORT) files_export_obj(a, path_buf);
            else if (ask == ASK_SHOT) snprintf(a->pending_shot, sizeof a->pending_shot, "%s", path_buf);
            else if (ask == ASK_REFERENCE) app_load_reference(a, path_buf, ref_scale, ref_z_up, ref_place);
            else if (ask == ASK_FIT) app_fit_start(a, path_buf, ref_scale, ref_z_up, ref_place, fit_on_head);
            ask = ASK_NONE;
            igCloseCurrentPopup();
        }
        igEndPopup();
    }
    /* the fit runs a slice a frame (main.c); here only its progress */
    if (app_fit_active(a) && !igIsPopupOpen_Str("Fitting strands", 0)) igOpenPopup_Str("Fitting strands", 0);
    if (igBeginPopupModal("Fitting strands", NULL, ImGuiWindowFlags_AlwaysAutoResize)) {
        if (!app_fit_active(a)) igCloseCurrentPopup();
        else {
            char pct[32];
            snprintf(pct, sizeof pct, "%.0f%%", 100.0 * app_fit_progress(a));
            igText("Fitting a hair tree to the strands;");
            igText("the model is unchanged until it is done.");
            igProgressBar(app_fit_progress(a), v2(300, 0), pct);
            if (igButton("Cancel", v2(120, 0))) {
                app_fit_cancel(a);
                igCloseCurrentPopup();
            }
        }
        igEndPopup();
    }
    if (igBeginPopupModal("Unsaved changes", NULL, ImGuiWindowFlags_AlwaysAutoResize)) {
        igText("The model has changes that are not saved.");
        if (igButton("Save", v2(110, 0))) {
            if (a->path[0] && !files_save(a, a->path)) quit |= do_after(a, after);
            else if (!a->path[0]) start_ask(ASK_SAVE_AS, "untitled.hairmodel");
            after = AFTER_NONE;
            igCloseCurrentPopup();
        }
        igSameLine(0, -1);
        if (igButton("Discard", v2(110, 0))) {
            a->modified = 0;
            quit |= do_after(a, after);
            after = AFTER_NONE;
            igCloseCurrentPopup();
        }
        igSameLine(0, -1);
        if (igButton("Cancel", v2(110, 0))) {
            after = AFTER_NONE;
            igCloseCurrentPopup();
        }
        igEndPopup();
    }
    if (igBeginPopupModal("Recover unsaved work?", NULL, ImGuiWindowFlags_AlwaysAutoResize)) {
        igText("An autosaved model from a session that did not end cleanly is here:");
        igText("%s", a->recovery);
        if (igButton("Recover", v2(120, 0))) {
            files_recover(a);
            igCloseCurrentPopup();
        }
        igSameLine(0, -1);
        if (igButton("Discard it", v2(120, 0))) {
            files_discard_recovery(a);
            igCloseCurrentPopup();
        }
        igEndPopup();
    }
    return quit;
}

void ui_keys(app *a, int key, int mods)
{
    /* GLFW key codes and modifier bits (GLFW/glfw3.h), kept here so this
     * file needs no GLFW header. */
    const int CTRL = 0x0002, SHIFT = 0x0001;
    if (igIsAnyItemActive()) return;
    if ((mods & CTRL) && key == 'Z') {
        if (mods & SHIFT) app_redo(a);
        else app_undo(a);
    } else if ((mods & CTRL) && key == 'Y') app_redo(a);
    else if ((mods & CTRL) && key == 'S') save(a);
    else if ((mods & CTRL) && key == 'O') { if (!a->modified) start_ask(ASK_OPEN, a->path); else app_status(a, "save or discard first (File > Open)"); }
    else if ((mods & CTRL) && key == 'Q') a->quit_requested = 1;
    else if (key == 264 /* down */ || key == 'C') app_select_child(a, 0);
    else if (key == 262 /* right */ || key == 'N') app_select_next(a);
    else if (key == 265 /* up */ || key == 'P') app_select_parent(a);
    else if (key == 301 /* F12 */) start_ask(ASK_SHOT, "screenshot.exr");
    else if (key == '1') a->tool = TOOL_MOVE;
    else if (key == '2') a->tool = TOOL_SCALE;
    else if (key == '3') a->tool = TOOL_TWIST;
    else if (key == 'B' && !a->brushing) {
        a->brush.on = !a->brush.on;
        a->brush_shown = 0;
        app_status(a, a->brush.on ? "brush: left drag strokes with the %s brush (Brush panel)" : "%s brush off: the view picks and edits", hair_brush_tool_name(a->brush.tool));
    }
}
