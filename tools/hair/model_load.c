/* Loading MODEL for the commands: the built-in style or a model file. */
#include "commands.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct loaded {
    hair_ctx *ctx;
    void *mem;
} loaded;

static loaded slots[4];

hair_ctx *tool_load_model(const char *model, uint32_t strands, uint32_t segments, const tool_head *head)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    size_t bytes;
    void *mem;
    int i;
    hair_ctx_desc_init(&d);
    if (strands > d.max_strands && strands) d.max_strands = strands;
    if (segments > 64) d.max_segments = segments;
    d.undo_bytes = HAIR_UNDO_DISABLED;
    bytes = hair_ctx_size(&d);
    if (!bytes) {
        fprintf(stderr, "hair: %s\n", hair_ctx_desc_error(&d));
        return NULL;
    }
    mem = malloc(bytes);
    if (!mem || hair_ctx_init(&d, mem, bytes, &ctx) != HAIR_OK) {
        fprintf(stderr, "hair: cannot make a context of %zu bytes\n", bytes);
        free(mem);
        return NULL;
    }
    if (!strncmp(model, "builtin:", 8)) {
        /* builtin:STYLE, a style of the gallery (hair_style_name) */
        hair_example_desc ex;
        hair_example_desc_init(&ex);
        ex.style = hair_style_from_name(model + 8);
        if (ex.style < 0) {
            int32_t st;
            fprintf(stderr, "hair: %s: no such built-in style; there are", model);
            for (st = 0; st < HAIR_STYLE_COUNT; st++) fprintf(stderr, " builtin:%s", hair_style_name(st));
            fprintf(stderr, "\n");
            free(mem);
            return NULL;
        }
        if (strands) ex.strands = strands;
        if (segments) ex.segments = segments;
        if (head && tool_head_prepare(head, ctx, 1) != 0) {
            free(mem);
            return NULL;
        }
        if (hair_example_build(ctx, &ex) != HAIR_OK) {
            fprintf(stderr, "hair: %s: %s\n", model, hair_ctx_message(ctx));
            free(mem);
            return NULL;
        }
    } else {
        /* a model file: a context sized for it (model_file.c) */
        free(mem);
        ctx = tool_load_model_file(model, strands, segments, &mem);
        if (!ctx) return NULL;
        if (head && tool_head_prepare(head, ctx, 0) != 0) {
            free(mem);
            return NULL;
        }
    }
    for (i = 0; i < 4; i++)
        if (!slots[i].ctx) {
            slots[i].ctx = ctx;
            slots[i].mem = mem;
            break;
        }
    return ctx;
}

void tool_free_model(hair_ctx *ctx)
{
    int i;
    for (i = 0; i < 4; i++)
        if (slots[i].ctx == ctx) {
            free(slots[i].mem);
            slots[i].ctx = NULL;
            slots[i].mem = NULL;
        }
}
