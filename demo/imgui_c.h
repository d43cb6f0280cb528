/*
 * The C API of Dear ImGui for the demo: our shim (default) or a real
 * cimgui (built with `make demo CIMGUI=DIR`, which defines HAIR_DEMO_CIMGUI).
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
#else
#include "cimgui_shim.h"
#define demo_imgui_set_ini ImGuiShim_SetIniFilename
#define demo_imgui_shift ImGuiShim_KeyShift
#define demo_imgui_ctrl ImGuiShim_KeyCtrl
#endif

#endif
