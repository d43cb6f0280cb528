/*
 * The C API of Dear ImGui for the demo: our shim (default) or a real
 * cimgui (built with `make demo CIMGUI=DIR`, which defines HAIR_DEMO_CIMGUI).
 * The demo_imgui_* names are the few ImGuiIO fields the demo writes (the
 * ini file, and the input its event queue feeds one transition at a time):
 * cimgui exposes ImGuiIO itself, the shim has a function for each.
 */
#ifndef HAIR_DEMO_IMGUI_C_H
#define HAIR_DEMO_IMGUI_C_H

#ifdef HAIR_DEMO_CIMGUI
#define CIMGUI_DEFINE_ENUMS_AND_STRUCTS
#include <cimgui.h>
#include <cimgui_impl.h>
/* where ImGui keeps window positions (NULL: nowhere) */
static inline void demo_imgui_set_ini(const char *path) { igGetIO()->IniFilename = path; }
static inline bool demo_imgui_shift(void) { return igGetIO()->KeyShift; }
static inline bool demo_imgui_ctrl(void) { return igGetIO()->KeyCtrl; }
static inline void demo_imgui_set_key(int key, bool down)
{
    if (key >= 0 && key < (int)(sizeof igGetIO()->KeysDown / sizeof igGetIO()->KeysDown[0])) igGetIO()->KeysDown[key] = down;
}
static inline void demo_imgui_set_modifiers(bool ctrl, bool shift, bool alt, bool super_key)
{
    ImGuiIO *io = igGetIO();
    io->KeyCtrl = ctrl;
    io->KeyShift = shift;
    io->KeyAlt = alt;
    io->KeySuper = super_key;
}
static inline void demo_imgui_set_mouse_button(int b, bool down)
{
    if (b >= 0 && b < 5) igGetIO()->MouseDown[b] = down;
}
static inline void demo_imgui_set_mouse_pos(float x, float y)
{
    igGetIO()->MousePos.x = x;
    igGetIO()->MousePos.y = y;
}
static inline void demo_imgui_add_char(unsigned int c) { ImGuiIO_AddInputCharacter(igGetIO(), c); }
static inline void demo_imgui_add_wheel(float h, float v)
{
    igGetIO()->MouseWheelH += h;
    igGetIO()->MouseWheel += v;
}
static inline float demo_imgui_mouse_wheel(void) { return igGetIO()->MouseWheel; }
static inline bool demo_imgui_want_text_input(void) { return igGetIO()->WantTextInput; }
#else
#include "cimgui_shim.h"
#define demo_imgui_set_ini ImGuiShim_SetIniFilename
#define demo_imgui_set_key ImGuiShim_SetKey
#define demo_imgui_set_modifiers ImGuiShim_SetModifiers
#define demo_imgui_set_mouse_button ImGuiShim_SetMouseButton
#define demo_imgui_set_mouse_pos ImGuiShim_SetMousePos
#define demo_imgui_add_char ImGuiShim_AddInputCharacter
#define demo_imgui_add_wheel ImGuiShim_AddMouseWheel
#define demo_imgui_mouse_wheel ImGuiShim_GetMouseWheel
#define demo_imgui_want_text_input ImGuiShim_WantTextInput
#define demo_imgui_shift ImGuiShim_KeyShift
#define demo_imgui_ctrl ImGuiShim_KeyCtrl
#endif

#endif
