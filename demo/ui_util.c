/*
 * Helpers every panel uses: label-preserving item widths and button rows
 * that wrap (so panels can be narrow without clipping), and probed
 * versions of the buttons and menu items the Xvfb tests click.
 */
#include "ui.h"

void ui_push_label_width(const char *widest_label)
{
    ImVec2 t;
    igCalcTextSize(&t, widest_label, NULL, true, -1.0f);
    /* the label, the inner spacing before it and a little room */
    igPushItemWidth(-(t.x + igGetFontSize()));
}

/* The next item on the current row when `extra` (its width beyond the
 * label's text) and the text fit there, else at the start of the next. */
static void flow(const char *label, float extra)
{
    ImVec2 t, avail;
    igCalcTextSize(&t, label, NULL, true, -1.0f);
    igSameLine(0, -1);
    igGetContentRegionAvail(&avail);
    if (avail.x < t.x + extra) igNewLine();
}

bool ui_flow_button(const char *label, int first)
{
    bool r;
    /* a button is its text plus the frame padding on both sides */
    if (!first) flow(label, igGetFontSize() * 0.7f);
    r = igButton(label, v2(0, 0));
    ui_probe_item(label);
    return r;
}

bool ui_flow_radio(const char *label, int *v, int value, int first)
{
    bool r;
    /* a radio button is its circle (a frame high), the spacing and its text */
    if (!first) flow(label, igGetFrameHeight() + igGetFontSize() * 0.5f);
    r = igRadioButton_IntPtr(label, v, value);
    ui_probe_item(label);
    return r;
}

bool ui_button(const char *label)
{
    bool r = igButton(label, v2(0, 0));
    ui_probe_item(label);
    return r;
}

bool ui_menu_item(const char *label, const char *shortcut, bool enabled)
{
    bool r = igMenuItem_Bool(label, shortcut, false, enabled);
    ui_probe_item(label);
    return r;
}

bool ui_begin_menu(const char *label)
{
    bool r = igBeginMenu(label, true);
    if (!r) ui_probe_item(label); /* open, the last item is its popup's */
    return r;
}
