/*
 * The context's state guard and its last message. An open update (from
 * hair_update_prepare to hair_update_finish) and an open edit (from
 * hair_edit_begin to hair_edit_end) and an open brush stroke (from
 * hair_brush_begin to hair_brush_end) hold the model still: the calls that
 * change it check hair__check_idle first and refuse with HAIR_E_STATE, so
 * the update's ranges may run on many threads (paper §8) and every edit
 * step starts again from the state the edit began with (§5.1).
 */
#include "context.h"

hair_result hair__check_idle(hair_ctx *ctx, const char *what)
{
    if (ctx->update_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: an update is open", what);
    if (ctx->edit_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: an edit is open (hair_edit_end first)", what);
    if (ctx->brush_open) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s: a brush stroke is open (hair_brush_end first)", what);
    return HAIR_OK;
}

const char *hair_ctx_message(const hair_ctx *ctx)
{
    return ctx ? ctx->message : "no context";
}
