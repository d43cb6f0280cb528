/*
 * The part of cimgui's C API the demo uses (Dear ImGui 1.86), with cimgui's
 * names and signatures: ImVec2 by value, ImVec2 results through a pOut
 * pointer, overloads suffixed (_Str, _Bool, _Ptr). demo/cimgui_shim.cpp
 * implements it over Debian's libimgui; `make demo CIMGUI=DIR` links a real
 * cimgui build instead and includes its cimgui.h (see demo/imgui_c.h).
 * Flag values are ImGui 1.86's.
 */
#ifndef HAIR_DEMO_CIMGUI_SHIM_H
#define HAIR_DEMO_CIMGUI_SHIM_H

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ImVec2_c { float x, y; } ImVec2_c;
#ifndef __cplusplus
typedef ImVec2_c ImVec2;
typedef struct ImGuiContext ImGuiContext;
typedef struct ImDrawData ImDrawData;
typedef struct ImDrawList ImDrawList;
typedef struct ImFontAtlas ImFontAtlas;
typedef struct ImGuiStyle ImGuiStyle;
typedef struct GLFWwindow GLFWwindow;
typedef unsigned int ImU32;
typedef int ImGuiWindowFlags;
typedef int ImGuiTreeNodeFlags;
typedef int ImGuiCond;
typedef int ImGuiHoveredFlags;
typedef int ImGuiFocusedFlags;
typedef int ImGuiInputTextFlags;
typedef int ImGuiSliderFlags;
typedef int ImGuiButtonFlags;
typedef int ImGuiPopupFlags;
typedef int ImGuiSelectableFlags;
typedef int ImGuiMouseButton;
typedef int ImGuiColorEditFlags;
typedef int ImGuiStyleVar;
typedef int (*ImGuiInputTextCallback)(void *data);
typedef void *ImTextureID;

enum {
    ImGuiWindowFlags_None = 0,
    ImGuiWindowFlags_NoTitleBar = 1 << 0,
    ImGuiWindowFlags_NoResize = 1 << 1,
    ImGuiWindowFlags_NoMove = 1 << 2,
    ImGuiWindowFlags_NoScrollbar = 1 << 3,
    ImGuiWindowFlags_NoScrollWithMouse = 1 << 4,
    ImGuiWindowFlags_NoCollapse = 1 << 5,
    ImGuiWindowFlags_AlwaysAutoResize = 1 << 6,
    ImGuiWindowFlags_NoSavedSettings = 1 << 8,
    ImGuiWindowFlags_MenuBar = 1 << 10,
    ImGuiWindowFlags_HorizontalScrollbar = 1 << 11,
    ImGuiWindowFlags_NoFocusOnAppearing = 1 << 12,
    ImGuiWindowFlags_NoBringToFrontOnFocus = 1 << 13,
    ImGuiTreeNodeFlags_Selected = 1 << 0,
    ImGuiTreeNodeFlags_DefaultOpen = 1 << 5,
    ImGuiTreeNodeFlags_OpenOnDoubleClick = 1 << 6,
    ImGuiTreeNodeFlags_OpenOnArrow = 1 << 7,
    ImGuiTreeNodeFlags_Leaf = 1 << 8,
    ImGuiTreeNodeFlags_SpanAvailWidth = 1 << 11,
    ImGuiCond_Always = 1 << 0,
    ImGuiCond_Once = 1 << 1,
    ImGuiCond_FirstUseEver = 1 << 2,
    ImGuiHoveredFlags_AnyWindow = 1 << 2,
    ImGuiFocusedFlags_AnyWindow = 1 << 2,
    ImGuiInputTextFlags_AutoSelectAll = 1 << 4,
    ImGuiInputTextFlags_EnterReturnsTrue = 1 << 5,
    ImGuiSelectableFlags_DontClosePopups = 1 << 0,
    ImGuiSelectableFlags_AllowDoubleClick = 1 << 2,
    ImGuiSliderFlags_AlwaysClamp = 1 << 4,
    ImGuiSliderFlags_Logarithmic = 1 << 5,
    ImGuiButtonFlags_MouseButtonLeft = 1 << 0,
    ImGuiStyleVar_WindowPadding = 2,
    ImGuiStyleVar_WindowMinSize = 5,
    ImGuiMouseButton_Left = 0,
    ImGuiMouseButton_Right = 1,
    ImGuiMouseButton_Middle = 2
};
#endif

/* context, frame */
ImGuiContext *igCreateContext(ImFontAtlas *shared_font_atlas);
void igDestroyContext(ImGuiContext *ctx);
void igStyleColorsDark(ImGuiStyle *dst);
void igNewFrame(void);
void igRender(void);
ImDrawData *igGetDrawData(void);

/* windows */
bool igBegin(const char *name, bool *p_open, ImGuiWindowFlags flags);
void igEnd(void);
bool igBeginChild_Str(const char *str_id, const ImVec2 size, bool border, ImGuiWindowFlags flags);
void igEndChild(void);
void igSetNextWindowPos(const ImVec2 pos, ImGuiCond cond, const ImVec2 pivot);
void igSetNextWindowSize(const ImVec2 size, ImGuiCond cond);
void igSetNextWindowCollapsed(bool collapsed, ImGuiCond cond);
bool igIsWindowHovered(ImGuiHoveredFlags flags);
bool igIsAnyItemActive(void);
ImDrawList *igGetWindowDrawList(void);
void igGetCursorScreenPos(ImVec2 *pOut);
void igGetContentRegionAvail(ImVec2 *pOut);
void igGetWindowPos(ImVec2 *pOut);
void igGetWindowSize(ImVec2 *pOut);
bool igIsWindowAppearing(void);
bool igIsWindowCollapsed(void);
void igSetScrollHereY(float center_y_ratio);
void igPushItemWidth(float item_width);
void igPopItemWidth(void);
void igPushStyleVar_Vec2(ImGuiStyleVar idx, const ImVec2 val);
void igPopStyleVar(int count);
void igCalcTextSize(ImVec2 *pOut, const char *text, const char *text_end, bool hide_text_after_double_hash, float wrap_width);
float igGetFrameHeight(void);
float igGetFontSize(void);
float igGetFrameHeightWithSpacing(void);
float igGetTextLineHeightWithSpacing(void);
float igGetCursorPosX(void);
void igSetCursorPosX(float local_x);

/* widgets */
void igText(const char *fmt, ...);
void igTextUnformatted(const char *text, const char *text_end);
void igTextWrapped(const char *fmt, ...);
void igTextDisabled(const char *fmt, ...);
void igProgressBar(float fraction, const ImVec2 size_arg, const char *overlay);
void igSetTooltip(const char *fmt, ...);
void igSeparator(void);
void igSameLine(float offset_from_start_x, float spacing);
void igNewLine(void);
void igSpacing(void);
bool igButton(const char *label, const ImVec2 size);
bool igInvisibleButton(const char *str_id, const ImVec2 size, ImGuiButtonFlags flags);
bool igCheckbox(const char *label, bool *v);
bool igRadioButton_IntPtr(const char *label, int *v, int v_button);
bool igSliderFloat(const char *label, float *v, float v_min, float v_max, const char *format, ImGuiSliderFlags flags);
bool igSliderFloat3(const char *label, float v[3], float v_min, float v_max, const char *format, ImGuiSliderFlags flags);
bool igSliderInt(const char *label, int *v, int v_min, int v_max, const char *format, ImGuiSliderFlags flags);
bool igInputText(const char *label, char *buf, size_t buf_size, ImGuiInputTextFlags flags, ImGuiInputTextCallback callback, void *user_data);
bool igColorEdit3(const char *label, float col[3], ImGuiColorEditFlags flags);
bool igTreeNodeEx_Str(const char *label, ImGuiTreeNodeFlags flags);
bool igTreeNodeEx_Ptr(const void *ptr_id, ImGuiTreeNodeFlags flags, const char *fmt, ...);
void igTreePop(void);
bool igSelectable_Bool(const char *label, bool selected, ImGuiSelectableFlags flags, const ImVec2 size);
bool igIsItemClicked(ImGuiMouseButton mouse_button);
void igGetItemRectMin(ImVec2 *pOut);
void igGetItemRectMax(ImVec2 *pOut);
void igSetNextItemOpen(bool is_open, ImGuiCond cond);
void igSetItemDefaultFocus(void);
bool igIsMouseDoubleClicked(ImGuiMouseButton button);
bool igIsItemHovered(ImGuiHoveredFlags flags);
bool igIsItemActive(void);
bool igIsItemVisible(void);
void igSetKeyboardFocusHere(int offset);
void igPushID_Int(int int_id);
void igPopID(void);

/* menus, popups */
bool igBeginMainMenuBar(void);
void igEndMainMenuBar(void);
bool igBeginMenu(const char *label, bool enabled);
void igEndMenu(void);
bool igMenuItem_Bool(const char *label, const char *shortcut, bool selected, bool enabled);
void igOpenPopup_Str(const char *str_id, ImGuiPopupFlags popup_flags);
bool igBeginPopupModal(const char *name, bool *p_open, ImGuiWindowFlags flags);
void igEndPopup(void);
void igCloseCurrentPopup(void);
bool igIsPopupOpen_Str(const char *str_id, ImGuiPopupFlags flags);

/* input */
void igGetMousePos(ImVec2 *pOut);
bool igIsMouseClicked(ImGuiMouseButton button, bool repeat);
bool igIsMouseDown(ImGuiMouseButton button);
bool igIsMouseReleased(ImGuiMouseButton button);

/* draw lists */
void ImDrawList_AddLine(ImDrawList *self, const ImVec2 p1, const ImVec2 p2, ImU32 col, float thickness);
void ImDrawList_AddRect(ImDrawList *self, const ImVec2 p_min, const ImVec2 p_max, ImU32 col, float rounding, int flags, float thickness);
void ImDrawList_AddRectFilled(ImDrawList *self, const ImVec2 p_min, const ImVec2 p_max, ImU32 col, float rounding, int flags);
void ImDrawList_AddCircleFilled(ImDrawList *self, const ImVec2 center, float radius, ImU32 col, int num_segments);
void ImDrawList_AddPolyline(ImDrawList *self, const ImVec2 *points, int num_points, ImU32 col, int flags, float thickness);
void ImDrawList_PushClipRect(ImDrawList *self, ImVec2 clip_rect_min, ImVec2 clip_rect_max, bool intersect_with_current_clip_rect);
void ImDrawList_PopClipRect(ImDrawList *self);
void ImDrawList_AddImage(ImDrawList *self, ImTextureID user_texture_id, const ImVec2 p_min, const ImVec2 p_max, const ImVec2 uv_min, const ImVec2 uv_max, ImU32 col);
void ImDrawList_AddText_Vec2(ImDrawList *self, const ImVec2 pos, ImU32 col, const char *text_begin, const char *text_end);

/* not in cimgui (which exposes ImGuiIO itself; imgui_c.h writes these
 * through igGetIO() there): io.IniFilename = path, and the input fields the
 * demo's event queue (input_queue.c) sets one transition at a time */
void ImGuiShim_SetIniFilename(const char *path);
bool ImGuiShim_KeyShift(void);
bool ImGuiShim_KeyCtrl(void);
void ImGuiShim_SetKey(int key, bool down);
void ImGuiShim_SetModifiers(bool ctrl, bool shift, bool alt, bool super_key);
void ImGuiShim_SetMouseButton(int button, bool down);
void ImGuiShim_SetMousePos(float x, float y);
void ImGuiShim_AddInputCharacter(unsigned int c);
void ImGuiShim_AddMouseWheel(float h, float v);
float ImGuiShim_GetMouseWheel(void);
bool ImGuiShim_WantTextInput(void);

/* backends (cimgui's imgui_impl_glfw / imgui_impl_opengl2 names) */
#ifndef CIMGUI_SHIM_DEFINING_BACKENDS /* the shim defines them under asm labels */
bool ImGui_ImplGlfw_InitForOpenGL(GLFWwindow *window, bool install_callbacks);
void ImGui_ImplGlfw_Shutdown(void);
void ImGui_ImplGlfw_NewFrame(void);
void ImGui_ImplGlfw_WindowFocusCallback(GLFWwindow *window, int focused);
void ImGui_ImplGlfw_CursorEnterCallback(GLFWwindow *window, int entered);
bool ImGui_ImplOpenGL2_Init(void);
void ImGui_ImplOpenGL2_Shutdown(void);
void ImGui_ImplOpenGL2_NewFrame(void);
void ImGui_ImplOpenGL2_RenderDrawData(ImDrawData *draw_data);
#endif

#ifdef __cplusplus
}
#endif

#endif
