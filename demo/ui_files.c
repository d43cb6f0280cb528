/*
 * The menu bar (File, Edit, View), the file dialogs (the browser of
 * ui_browser.c), the confirmation before losing unsaved changes (new, a
 * gallery style, open, quit, the window's close button), the offer of an
 * autosaved recovery file at start, the progress of an import as editable
 * hair (with Cancel), the status bar, and the keys.
 *
 * A menu item only says what it wants; the popups are opened here at the
 * top of the ID stack, where they are drawn (ImGui's OpenPopup resolves
 * its name in the current ID scope, so a popup opened inside a menu is not
 * the one the top level draws).
 */
#include "ui.h"

#include <stdio.h>
#include <string.h>

#define ASK_NONE 0
#define ASK_OPEN 1
#define ASK_SAVE_AS 2
#define ASK_EXPORT 3
#define ASK_SHOT 4
#define ASK_REFERENCE 5
#define ASK_HEAD 6
#define ASK_FIT 7

#define AFTER_NONE 0
#define AFTER_NEW 1
#define AFTER_OPEN 2
#define AFTER_QUIT 3
#define AFTER_BUILTIN 4
#define AFTER_FIT 5

static const char *const ask_title[] = {"", "Open model", "Save model as", "Export strands", "Screenshot", "Reference strands", "Load head",
                                         "Import as editable hair"};
static const char *const ask_exts[] = {"", "hairmodel", "hairmodel", "obj hair usda tfx", "exr png", "tfx hair", "obj", "tfx hair data"};

static int ask, ask_opening;     /* the dialog shown, and whether to open it this frame */
static int confirm_opening;      /* open "Unsaved changes" this frame */
static int32_t after_style;      /* the gallery style of AFTER_BUILTIN */
static int after;                /* what to do once unsaved changes are dealt with */
static int after_save_as;        /* ... once the Save as dialog has saved */
static char path_buf[APP_PATH_MAX];
/* the options of the reference, fit and head dialogs */
static float ask_ref_scale = 1.0f, ask_head_scale = 1.0f;
static bool ask_ref_z_up = false, ask_ref_place = true, ask_head_place = true, ask_fit_on_head = false;
static int ask_head_orientation = 0;

static void start_ask(app *a, int what, const char *initial)
{
    ask = what;
    ask_opening = 1;
    ui_browser_open(a, initial, ask_exts[what]);
}

/* Returns 1 when the application should quit. */
static int do_after(app *a, int what)
{
    switch (what) {
    case AFTER_NEW: app_new(a); break;
    case AFTER_BUILTIN: app_load_builtin(a, after_style); break;
    case AFTER_OPEN: start_ask(a, ASK_OPEN, a->path); break;
    case AFTER_FIT: start_ask(a, ASK_FIT, ""); break;
    case AFTER_QUIT: files_discard_recovery(a); return 1;
    default: break;
    }
    return 0;
}

/* An action that would lose unsaved changes asks first. */
static int guarded(app *a, int what)
{
    if (a->modified) {
        after = what;
        confirm_opening = 1;
        return 0;
    }
    return do_after(a, what);
}

static void save(app *a)
{
    if (a->path[0]) files_save(a, a->path);
    else start_ask(a, ASK_SAVE_AS, "untitled.hairmodel");
}

static void file_menu(app *a, int *quit)
{
    if (!ui_begin_menu("File")) return;
    if (ui_menu_item("New (bald)", NULL, true)) *quit |= guarded(a, AFTER_NEW);
    if (ui_begin_menu("New from the gallery")) {
        /* the paper's figures, made with the editing tools (gallery.c) */
        int32_t st;
        for (st = 0; st < HAIR_STYLE_COUNT; st++)
            if (ui_menu_item(hair_style_name(st), NULL, true)) {
                after_style = st;
                *quit |= guarded(a, AFTER_BUILTIN);
            }
        igEndMenu();
    }
    if (ui_menu_item("Open...", "Ctrl+O", true)) *quit |= guarded(a, AFTER_OPEN);
    if (ui_menu_item("Save", "Ctrl+S", true)) save(a);
    if (ui_menu_item("Save as...", NULL, true)) start_ask(a, ASK_SAVE_AS, a->path[0] ? a->path : "untitled.hairmodel");
    if (ui_menu_item("Export strands (.obj .hair .usda .tfx)...", NULL, true)) start_ask(a, ASK_EXPORT, "strands.obj");
    if (ui_menu_item("Screenshot (.exr .png)...", "F12", true)) start_ask(a, ASK_SHOT, "screenshot.png");
    igSeparator();
    if (ui_menu_item("Load head (.obj)...", NULL, true)) start_ask(a, ASK_HEAD, a->head_path);
    if (ui_menu_item("Use the procedural head", NULL, !a->head_builtin)) {
        app_use_builtin_head(a);
        hair_scalp_set_default(a->ctx);
        app_after_change(a);
        app_status(a, "the procedural head, and the default scalp made for it");
    }
    if (ui_menu_item("Import reference strands (.tfx .hair)...", NULL, true)) start_ask(a, ASK_REFERENCE, "");
    if (ui_menu_item("Hide reference strands", NULL, a->ref_n > 0)) app_clear_reference(a);
    if (ui_menu_item("Import as editable hair (.tfx .hair .data)...", NULL, !app_fit_active(a))) *quit |= guarded(a, AFTER_FIT);
    igSeparator();
    if (ui_menu_item("Quit", "Ctrl+Q", true)) *quit |= guarded(a, AFTER_QUIT);
    igEndMenu();
}

static void view_menu(app *a)
{
    if (!ui_begin_menu("View")) return;
    if (ui_menu_item("Front", "Keypad 1", true)) app_view_preset(a, CAMERA_FRONT);
    if (ui_menu_item("Back", "Ctrl+Keypad 1", true)) app_view_preset(a, CAMERA_BACK);
    if (ui_menu_item("Left side", "Keypad 3", true)) app_view_preset(a, CAMERA_LEFT);
    if (ui_menu_item("Right side", "Ctrl+Keypad 3", true)) app_view_preset(a, CAMERA_RIGHT);
    if (ui_menu_item("Top", "Keypad 7", true)) app_view_preset(a, CAMERA_TOP);
    igSeparator();
    if (ui_menu_item("Frame selection", "F", a->sel.id != 0)) app_frame_selection(a);
    if (ui_menu_item("Frame the head", "Home", true)) app_frame_head(a);
    igSeparator();
    if (ui_menu_item("Reset the panels", NULL, true)) layout_reset(&a->layout);
    igEndMenu();
}

/* The dialog's own options below the browser. */
static void ask_options(void)
{
    static const char *const orient[3] = {"y up, facing +z", "y up, facing -z", "z up (Blender)"};
    int i;
    if (ask == ASK_REFERENCE || ask == ASK_FIT) {
        igSliderFloat("scale", &ask_ref_scale, 0.01f, 100.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
        igCheckbox("the file is z up", &ask_ref_z_up);
        igCheckbox("place on the head", &ask_ref_place);
        if (ask == ASK_FIT) igCheckbox("lay the scalp on the head (else fit it to the roots)", &ask_fit_on_head);
    } else if (ask == ASK_HEAD) {
        igSliderFloat("scale (to cm)", &ask_head_scale, 0.001f, 1000.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
        for (i = 0; i < 3; i++) {
            if (i) igSameLine(0, -1);
            igRadioButton_IntPtr(orient[i], &ask_head_orientation, i);
        }
        igCheckbox("move the cranium's centre to the origin (where the styles expect a head)", &ask_head_place);
    }
}

static void file_dialog(app *a, int *quit)
{
    int r;
    if (ask && ask_opening) {
        igOpenPopup_Str(ask_title[ask], 0);
        ask_opening = 0;
    }
    if (!ask || !igBeginPopupModal(ask_title[ask], NULL, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ui_probe_window(ask_title[ask]);
    r = ui_browser(a, path_buf, sizeof path_buf);
    ask_options();
    if (r < 0) {
        ask = ASK_NONE;
        after_save_as = AFTER_NONE;
        igCloseCurrentPopup();
    } else if (r > 0) {
        int done = 0, what = ask;
        ask = ASK_NONE;
        igCloseCurrentPopup();
        if (what == ASK_OPEN) files_open(a, path_buf);
        else if (what == ASK_SAVE_AS) done = files_save(a, path_buf) == 0;
        else if (what == ASK_EXPORT) files_export_obj(a, path_buf);
        else if (what == ASK_SHOT) snprintf(a->pending_shot, sizeof a->pending_shot, "%s", path_buf);
        else if (what == ASK_REFERENCE) app_load_reference(a, path_buf, ask_ref_scale, ask_ref_z_up, ask_ref_place);
        else if (what == ASK_HEAD) app_load_head(a, path_buf, ask_head_scale, ask_head_orientation, ask_head_place);
        else if (what == ASK_FIT) app_fit_start(a, path_buf, ask_ref_scale, ask_ref_z_up, ask_ref_place, ask_fit_on_head);
        if (done && after_save_as) *quit |= do_after(a, after_save_as);
        after_save_as = AFTER_NONE;
    }
    igEndPopup();
}

static void confirm_dialog(app *a, int *quit)
{
    if (confirm_opening) {
        igOpenPopup_Str("Unsaved changes", 0);
        confirm_opening = 0;
    }
    if (!igBeginPopupModal("Unsaved changes", NULL, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ui_probe_window("Unsaved changes");
    igTextUnformatted("The model has changes that are not saved.", NULL);
    if (ui_button("Save")) {
        if (a->path[0]) {
            if (!files_save(a, a->path)) *quit |= do_after(a, after);
        } else { /* untitled: the Save as dialog, then what was asked for */
            after_save_as = after;
            start_ask(a, ASK_SAVE_AS, "untitled.hairmodel");
        }
        after = AFTER_NONE;
        igCloseCurrentPopup();
    }
    igSameLine(0, -1);
    if (ui_button("Discard")) {
        a->modified = 0;
        *quit |= do_after(a, after);
        after = AFTER_NONE;
        igCloseCurrentPopup();
    }
    igSameLine(0, -1);
    if (ui_button("Cancel")) {
        after = AFTER_NONE;
        igCloseCurrentPopup();
    }
    igEndPopup();
}

static void recovery_dialog(app *a)
{
    if (a->recovery_offered == 1) {
        igOpenPopup_Str("Recover unsaved work?", 0);
        a->recovery_offered = 2;
    }
    if (!igBeginPopupModal("Recover unsaved work?", NULL, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ui_probe_window("Recover unsaved work?");
    igTextUnformatted("An autosaved model from a session that did not end cleanly is here:", NULL);
    igTextUnformatted(a->recovery, NULL);
    if (ui_button("Recover")) {
        files_recover(a);
        igCloseCurrentPopup();
    }
    igSameLine(0, -1);
    if (ui_button("Discard it")) {
        files_discard_recovery(a);
        igCloseCurrentPopup();
    }
    igEndPopup();
}

/* The fit runs a slice a frame (frame.c); here only its progress. */
static void fit_progress_dialog(app *a)
{
    char pct[32];
    if (app_fit_active(a) && !igIsPopupOpen_Str("Fitting strands", 0)) igOpenPopup_Str("Fitting strands", 0);
    if (!igBeginPopupModal("Fitting strands", NULL, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ui_probe_window("Fitting strands");
    if (!app_fit_active(a)) {
        igCloseCurrentPopup();
    } else {
        snprintf(pct, sizeof pct, "%.0f%%", 100.0 * app_fit_progress(a));
        igTextUnformatted("Fitting a hair tree to the strands;", NULL);
        igTextUnformatted("the model is unchanged until it is done.", NULL);
        igProgressBar(app_fit_progress(a), v2(300, 0), pct);
        if (ui_button("Cancel")) {
            app_fit_cancel(a);
            igCloseCurrentPopup();
        }
    }
    igEndPopup();
}

static void status_bar(app *a)
{
    float f;
    igSetNextWindowPos(v2(0, (float)a->win_h - a->layout.status_h), ImGuiCond_Always, v2(0, 0));
    igSetNextWindowSize(v2((float)a->win_w, a->layout.status_h), ImGuiCond_Always);
    /* one line: no room for ImGui's minimum window size and padding */
    igPushStyleVar_Vec2(ImGuiStyleVar_WindowMinSize, v2(1, 1));
    igPushStyleVar_Vec2(ImGuiStyleVar_WindowPadding, v2(8, 4));
    if (igBegin("##status", NULL, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoScrollbar |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus)) {
        ui_probe_window("status");
        if (collision_building(&f)) { /* the head's distance grid, built on its thread */
            char text[48];
            snprintf(text, sizeof text, "distance grid %.0f%%", 100.0 * f);
            igProgressBar(f, v2(160, 0), text);
            igSameLine(0, -1);
        }
        igTextUnformatted(a->status, NULL);
    }
    igEnd();
    igPopStyleVar(2);
}

int ui_files(app *a, int close_requested)
{
    int quit = 0;
    if (igBeginMainMenuBar()) {
        file_menu(a, &quit);
        if (ui_begin_menu("Edit")) {
            hair_undo_state us;
            us.struct_size = sizeof us;
            hair_undo_get_state(a->ctx, &us);
            if (ui_menu_item("Undo", "Ctrl+Z", us.undo_steps > 0)) app_undo(a);
            if (ui_menu_item("Redo", "Ctrl+Shift+Z", us.redo_steps > 0)) app_redo(a);
            igEndMenu();
        }
        view_menu(a);
        igText("   %s%s", a->path[0] ? a->path : "untitled", a->modified ? " *" : "");
        igEndMainMenuBar();
    }
    status_bar(a);
    if (close_requested || a->quit_requested) {
        a->quit_requested = 0;
        quit |= guarded(a, AFTER_QUIT);
    }
    if (a->open_requested) { /* Ctrl+O */
        a->open_requested = 0;
        quit |= guarded(a, AFTER_OPEN);
    }
    recovery_dialog(a);
    confirm_dialog(a, &quit);
    file_dialog(a, &quit);
    fit_progress_dialog(a);
    return quit;
}

/* GLFW key codes and modifier bits (GLFW/glfw3.h), kept here so this file
 * needs no GLFW header. */
#define KEY_DOWN 264
#define KEY_RIGHT 262
#define KEY_UP 265
#define KEY_HOME 268
#define KEY_F12 301
#define KEY_KP_1 321
#define KEY_KP_3 323
#define KEY_KP_7 327
#define MOD_SHIFT 0x0001
#define MOD_CTRL 0x0002

void ui_keys(app *a, int key, int mods)
{
    /* typing in a field (io.WantTextInput would say so a frame late) */
    if (igIsAnyItemActive()) return;
    if ((mods & MOD_CTRL) && key == 'Z') {
        if (mods & MOD_SHIFT) app_redo(a);
        else app_undo(a);
    } else if ((mods & MOD_CTRL) && key == 'Y') app_redo(a);
    else if ((mods & MOD_CTRL) && key == 'S') save(a);
    else if ((mods & MOD_CTRL) && key == 'O') a->open_requested = 1;
    else if ((mods & MOD_CTRL) && key == 'Q') a->quit_requested = 1;
    else if (key == KEY_KP_1) app_view_preset(a, mods & MOD_CTRL ? CAMERA_BACK : CAMERA_FRONT);
    else if (key == KEY_KP_3) app_view_preset(a, mods & MOD_CTRL ? CAMERA_RIGHT : CAMERA_LEFT);
    else if (key == KEY_KP_7) app_view_preset(a, CAMERA_TOP);
    else if (key == 'F' && !mods) app_frame_selection(a);
    else if (key == KEY_HOME) app_frame_head(a);
    else if (mods & MOD_CTRL) return;
    else if (key == KEY_DOWN || key == 'C') app_select_child(a, 0);
    else if (key == KEY_RIGHT || key == 'N') app_select_next(a);
    else if (key == KEY_UP || key == 'P') app_select_parent(a);
    else if (key == KEY_F12) start_ask(a, ASK_SHOT, "screenshot.png");
    else if (key == '1') a->tool = TOOL_MOVE;
    else if (key == '2') a->tool = TOOL_SCALE;
    else if (key == '3') a->tool = TOOL_TWIST;
    else if (key == 'B' && !a->brushing) {
        a->brush.on = !a->brush.on;
        a->brush_shown = 0;
        if (a->brush.on) app_status(a, "brush: left drag strokes with the %s brush (Brush panel)", hair_brush_tool_name(a->brush.tool));
        else app_status(a, "%s brush off: the view picks and edits", hair_brush_tool_name(a->brush.tool));
    }
}
