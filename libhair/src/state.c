/*
 * The context's state guard and its last message. An open update (from
 * hair_update_prepare to hair_update_finish), an open edit (from
 * hair_edit_begin to hair_edit_end), an open brush stroke (from
 * hair_brush_begin to hair_brush_end) and an open density stroke (from
 * hair_density_stroke_begin to its end) hold the model still: the calls that
 * change it check hair__check_idle first and refuse with HAIR_E_STATE, so
 * the update's ranges may run on many threads (paper §8), every edit
 * step starts again from the state the edit began with (§5.1) and a
 * stroke's undo record holds the stroke alone.
 */
#include "context.h"

hair_result hair__check_idle(hair_ctx *ctx, const char *what)
{
    if (ctx->update_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: an update is open", what);
    if (ctx->edit_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: an edit is open (hair_edit_end first)", what);
    if (ctx->brush_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: a brush stroke is open (hair_brush_end first)", what);
    if (ctx->density_stroke_open)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: a density stroke is open (hair_density_stroke_end first)", what);
    return HAIR_OK;
}

const char *hair_ctx_message(const hair_ctx *ctx)
{
    return ctx ? ctx->message : "no context";
}
