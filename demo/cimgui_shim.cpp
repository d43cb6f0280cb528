// The C API of Dear ImGui that the demo uses, with cimgui's names and
// signatures (see cimgui_shim.h), over Debian's libimgui 1.86 and its GLFW
// and OpenGL 2 backends. Forwarding only: no logic lives here. The backend
// wrappers keep cimgui's C names (ImGui_ImplGlfw_InitForOpenGL, ...) through
// asm labels, since the C++ functions of the same name are in scope here.
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <stdarg.h>

#define CIMGUI_SHIM_DEFINING_BACKENDS
#include "cimgui_shim.h"

extern "C" {

ImGuiContext *igCreateContext(ImFontAtlas *a) { return ImGui::CreateContext(a); }
void igDestroyContext(ImGuiContext *c) { ImGui::DestroyContext(c); }
void igStyleColorsDark(ImGuiStyle *d) { ImGui::StyleColorsDark(d); }
void igNewFrame(void) { ImGui::NewFrame(); }
void igRender(void) { ImGui::Render(); }
ImDrawData *igGetDrawData(void) { return ImGui::GetDrawData(); }

bool igBegin(const char *name, bool *p_open, ImGuiWindowFlags flags) { return ImGui::Begin(name, p_open, flags); }
void igEnd(void) { ImGui::End(); }
bool igBeginChild_Str(const char *id, const ImVec2 size, bool border, ImGuiWindowFlags flags) { return ImGui::BeginChild(id, size, border, flags); }
void igEndChild(void) { ImGui::EndChild(); }
void igSetNextWindowPos(const ImVec2 pos, ImGuiCond cond, const ImVec2 pivot) { ImGui::SetNextWindowPos(pos, cond, pivot); }
void igSetNextWindowSize(const ImVec2 size, ImGuiCond cond) { ImGui::SetNextWindowSize(size, cond); }
void igSetNextWindowCollapsed(bool collapsed, ImGuiCond cond) { ImGui::SetNextWindowCollapsed(collapsed, cond); }
bool igIsWindowHovered(ImGuiHoveredFlags flags) { return ImGui::IsWindowHovered(flags); }
bool igIsAnyItemActive(void) { return ImGui::IsAnyItemActive(); }
ImDrawList *igGetWindowDrawList(void) { return ImGui::GetWindowDrawList(); }
void igGetCursorScreenPos(ImVec2 *out) { *out = ImGui::GetCursorScreenPos(); }
void igGetContentRegionAvail(ImVec2 *out) { *out = ImGui::GetContentRegionAvail(); }
void igGetWindowPos(ImVec2 *out) { *out = ImGui::GetWindowPos(); }
void igGetWindowSize(ImVec2 *out) { *out = ImGui::GetWindowSize(); }
bool igIsWindowAppearing(void) { return ImGui::IsWindowAppearing(); }
bool igIsWindowCollapsed(void) { return ImGui::IsWindowCollapsed(); }
void igSetScrollHereY(float r) { ImGui::SetScrollHereY(r); }
void igPushItemWidth(float w) { ImGui::PushItemWidth(w); }
void igPopItemWidth(void) { ImGui::PopItemWidth(); }
void igPushStyleVar_Vec2(ImGuiStyleVar idx, const ImVec2 v) { ImGui::PushStyleVar(idx, v); }
void igPopStyleVar(int count) { ImGui::PopStyleVar(count); }
void igCalcTextSize(ImVec2 *out, const char *t, const char *e, bool hide, float wrap) { *out = ImGui::CalcTextSize(t, e, hide, wrap); }
float igGetFrameHeight(void) { return ImGui::GetFrameHeight(); }
float igGetFontSize(void) { return ImGui::GetFontSize(); }
float igGetFrameHeightWithSpacing(void) { return ImGui::GetFrameHeightWithSpacing(); }
float igGetTextLineHeightWithSpacing(void) { return ImGui::GetTextLineHeightWithSpacing(); }
float igGetCursorPosX(void) { return ImGui::GetCursorPosX(); }
void igSetCursorPosX(float x) { ImGui::SetCursorPosX(x); }

void igText(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    ImGui::TextV(fmt, ap);
    va_end(ap);
}
void igTextUnformatted(const char *text, const char *end) { ImGui::TextUnformatted(text, end); }
void igTextWrapped(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    ImGui::TextWrappedV(fmt, ap);
    va_end(ap);
}
void igTextDisabled(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    ImGui::TextDisabledV(fmt, ap);
    va_end(ap);
}
void igProgressBar(float f, const ImVec2 size, const char *overlay) { ImGui::ProgressBar(f, size, overlay); }
void igSetTooltip(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    ImGui::SetTooltipV(fmt, ap);
    va_end(ap);
}
void igSeparator(void) { ImGui::Separator(); }
void igSameLine(float x, float spacing) { ImGui::SameLine(x, spacing); }
void igNewLine(void) { ImGui::NewLine(); }
void igSpacing(void) { ImGui::Spacing(); }
bool igButton(const char *label, const ImVec2 size) { return ImGui::Button(label, size); }
bool igInvisibleButton(const char *id, const ImVec2 size, ImGuiButtonFlags flags) { return ImGui::InvisibleButton(id, size, flags); }
bool igCheckbox(const char *label, bool *v) { return ImGui::Checkbox(label, v); }
bool igRadioButton_IntPtr(const char *label, int *v, int b) { return ImGui::RadioButton(label, v, b); }
bool igSliderFloat(const char *l, float *v, float a, float b, const char *f, ImGuiSliderFlags fl) { return ImGui::SliderFloat(l, v, a, b, f, fl); }
bool igSliderFloat3(const char *l, float v[3], float a, float b, const char *f, ImGuiSliderFlags fl) { return ImGui::SliderFloat3(l, v, a, b, f, fl); }
bool igSliderInt(const char *l, int *v, int a, int b, const char *f, ImGuiSliderFlags fl) { return ImGui::SliderInt(l, v, a, b, f, fl); }
bool igInputText(const char *l, char *buf, size_t n, ImGuiInputTextFlags fl, ImGuiInputTextCallback cb, void *u) { return ImGui::InputText(l, buf, n, fl, cb, u); }
bool igColorEdit3(const char *l, float c[3], ImGuiColorEditFlags fl) { return ImGui::ColorEdit3(l, c, fl); }
bool igTreeNodeEx_Str(const char *label, ImGuiTreeNodeFlags flags) { return ImGui::TreeNodeEx(label, flags); }
bool igTreeNodeEx_Ptr(const void *id, ImGuiTreeNodeFlags flags, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    bool r = ImGui::TreeNodeExV(id, flags, fmt, ap);
    va_end(ap);
    return r;
}
void igTreePop(void) { ImGui::TreePop(); }
bool igSelectable_Bool(const char *l, bool sel, ImGuiSelectableFlags fl, const ImVec2 size) { return ImGui::Selectable(l, sel, fl, size); }
bool igIsItemClicked(ImGuiMouseButton b) { return ImGui::IsItemClicked(b); }
void igGetItemRectMin(ImVec2 *out) { *out = ImGui::GetItemRectMin(); }
void igGetItemRectMax(ImVec2 *out) { *out = ImGui::GetItemRectMax(); }
void igSetNextItemOpen(bool open, ImGuiCond cond) { ImGui::SetNextItemOpen(open, cond); }
void igSetItemDefaultFocus(void) { ImGui::SetItemDefaultFocus(); }
bool igIsMouseDoubleClicked(ImGuiMouseButton b) { return ImGui::IsMouseDoubleClicked(b); }
bool igIsItemHovered(ImGuiHoveredFlags fl) { return ImGui::IsItemHovered(fl); }
bool igIsItemActive(void) { return ImGui::IsItemActive(); }
bool igIsItemVisible(void) { return ImGui::IsItemVisible(); }
void igSetKeyboardFocusHere(int offset) { ImGui::SetKeyboardFocusHere(offset); }
void igPushID_Int(int id) { ImGui::PushID(id); }
void igPopID(void) { ImGui::PopID(); }

bool igBeginMainMenuBar(void) { return ImGui::BeginMainMenuBar(); }
void igEndMainMenuBar(void) { ImGui::EndMainMenuBar(); }
bool igBeginMenu(const char *label, bool enabled) { return ImGui::BeginMenu(label, enabled); }
void igEndMenu(void) { ImGui::EndMenu(); }
bool igMenuItem_Bool(const char *l, const char *sc, bool sel, bool en) { return ImGui::MenuItem(l, sc, sel, en); }
void igOpenPopup_Str(const char *id, ImGuiPopupFlags fl) { ImGui::OpenPopup(id, fl); }
bool igBeginPopupModal(const char *name, bool *p_open, ImGuiWindowFlags fl) { return ImGui::BeginPopupModal(name, p_open, fl); }
void igEndPopup(void) { ImGui::EndPopup(); }
void igCloseCurrentPopup(void) { ImGui::CloseCurrentPopup(); }
bool igIsPopupOpen_Str(const char *id, ImGuiPopupFlags fl) { return ImGui::IsPopupOpen(id, fl); }

void igGetMousePos(ImVec2 *out) { *out = ImGui::GetMousePos(); }
bool igIsMouseClicked(ImGuiMouseButton b, bool repeat) { return ImGui::IsMouseClicked(b, repeat); }
bool igIsMouseDown(ImGuiMouseButton b) { return ImGui::IsMouseDown(b); }
bool igIsMouseReleased(ImGuiMouseButton b) { return ImGui::IsMouseReleased(b); }

void ImDrawList_AddLine(ImDrawList *s, const ImVec2 a, const ImVec2 b, ImU32 c, float t) { s->AddLine(a, b, c, t); }
void ImDrawList_AddRect(ImDrawList *s, const ImVec2 a, const ImVec2 b, ImU32 c, float r, int fl, float t) { s->AddRect(a, b, c, r, fl, t); }
void ImDrawList_AddRectFilled(ImDrawList *s, const ImVec2 a, const ImVec2 b, ImU32 c, float r, int fl) { s->AddRectFilled(a, b, c, r, fl); }
void ImDrawList_AddCircleFilled(ImDrawList *s, const ImVec2 c, float r, ImU32 col, int n) { s->AddCircleFilled(c, r, col, n); }
void ImDrawList_AddPolyline(ImDrawList *s, const ImVec2 *p, int n, ImU32 c, int fl, float t) { s->AddPolyline(p, n, c, fl, t); }
void ImDrawList_PushClipRect(ImDrawList *s, ImVec2 a, ImVec2 b, bool in) { s->PushClipRect(a, b, in); }
void ImDrawList_PopClipRect(ImDrawList *s) { s->PopClipRect(); }
void ImDrawList_AddImage(ImDrawList *s, ImTextureID t, const ImVec2 a, const ImVec2 b, const ImVec2 ua, const ImVec2 ub, ImU32 c) { s->AddImage(t, a, b, ua, ub, c); }
void ImDrawList_AddText_Vec2(ImDrawList *s, const ImVec2 p, ImU32 c, const char *b, const char *e) { s->AddText(p, c, b, e); }

void ImGuiShim_SetIniFilename(const char *path) { ImGui::GetIO().IniFilename = path; }
bool ImGuiShim_KeyShift(void) { return ImGui::GetIO().KeyShift; }
bool ImGuiShim_KeyCtrl(void) { return ImGui::GetIO().KeyCtrl; }
void ImGuiShim_SetKey(int key, bool down)
{
    ImGuiIO &io = ImGui::GetIO();
    if (key >= 0 && key < IM_ARRAYSIZE(io.KeysDown)) io.KeysDown[key] = down;
}
void ImGuiShim_SetModifiers(bool ctrl, bool shift, bool alt, bool super_key)
{
    ImGuiIO &io = ImGui::GetIO();
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    io.KeyAlt = alt;
    io.KeySuper = super_key;
}
void ImGuiShim_SetMouseButton(int b, bool down)
{
    ImGuiIO &io = ImGui::GetIO();
    if (b >= 0 && b < IM_ARRAYSIZE(io.MouseDown)) io.MouseDown[b] = down;
}
void ImGuiShim_SetMousePos(float x, float y) { ImGui::GetIO().MousePos = ImVec2(x, y); }
void ImGuiShim_AddInputCharacter(unsigned int c) { ImGui::GetIO().AddInputCharacter(c); }
void ImGuiShim_AddMouseWheel(float h, float v)
{
    ImGuiIO &io = ImGui::GetIO();
    io.MouseWheelH += h;
    io.MouseWheel += v;
}
float ImGuiShim_GetMouseWheel(void) { return ImGui::GetIO().MouseWheel; }
bool ImGuiShim_WantTextInput(void) { return ImGui::GetIO().WantTextInput; }

bool cimgui_glfw_init(GLFWwindow *w, bool cb) __asm__("ImGui_ImplGlfw_InitForOpenGL");
bool cimgui_glfw_init(GLFWwindow *w, bool cb) { return ImGui_ImplGlfw_InitForOpenGL(w, cb); }
void cimgui_glfw_shutdown(void) __asm__("ImGui_ImplGlfw_Shutdown");
void cimgui_glfw_shutdown(void) { ImGui_ImplGlfw_Shutdown(); }
void cimgui_glfw_newframe(void) __asm__("ImGui_ImplGlfw_NewFrame");
void cimgui_glfw_newframe(void) { ImGui_ImplGlfw_NewFrame(); }
void cimgui_glfw_focus(GLFWwindow *w, int f) __asm__("ImGui_ImplGlfw_WindowFocusCallback");
void cimgui_glfw_focus(GLFWwindow *w, int f) { ImGui_ImplGlfw_WindowFocusCallback(w, f); }
void cimgui_glfw_enter(GLFWwindow *w, int e) __asm__("ImGui_ImplGlfw_CursorEnterCallback");
void cimgui_glfw_enter(GLFWwindow *w, int e) { ImGui_ImplGlfw_CursorEnterCallback(w, e); }
bool cimgui_gl2_init(void) __asm__("ImGui_ImplOpenGL2_Init");
bool cimgui_gl2_init(void) { return ImGui_ImplOpenGL2_Init(); }
void cimgui_gl2_shutdown(void) __asm__("ImGui_ImplOpenGL2_Shutdown");
void cimgui_gl2_shutdown(void) { ImGui_ImplOpenGL2_Shutdown(); }
void cimgui_gl2_newframe(void) __asm__("ImGui_ImplOpenGL2_NewFrame");
void cimgui_gl2_newframe(void) { ImGui_ImplOpenGL2_NewFrame(); }
void cimgui_gl2_render(ImDrawData *d) __asm__("ImGui_ImplOpenGL2_RenderDrawData");
void cimgui_gl2_render(ImDrawData *d) { ImGui_ImplOpenGL2_RenderDrawData(d); }

} // extern "C"
