/*
 * The `hair` command-line tool: one file per command, each a function
 * taking the arguments after the command's name and returning the exit
 * status. main.c dispatches.
 */
#ifndef HAIR_TOOLS_COMMANDS_H
#define HAIR_TOOLS_COMMANDS_H

#include <hair/hair.h>

typedef struct hair_command {
    const char *name;
    const char *usage; /* one line, after "hair NAME " */
    int (*run)(int argc, char **argv);
} hair_command;

int cmd_render(int argc, char **argv);
/* files: cmd_export.c, cmd_info.c, model_file.c */
int cmd_export(int argc, char **argv);
int cmd_info(int argc, char **argv);
int cmd_validate(int argc, char **argv);
/* hair made elsewhere as an editable model (cmd_fit.c, fit_picture.c) */
int cmd_fit(int argc, char **argv);
/* The whole file in a malloc'd buffer (NULL with a message on stderr). */
unsigned char *tool_read_file(const char *path, size_t *len);
/* A model file in a new context sized for it (*mem: the block to free). */
hair_ctx *tool_load_model_file(const char *path, uint32_t strands, uint32_t segments, void **mem);
/* "y" / "z" -> HAIR_UP_*; -1 for anything else. */
int tool_parse_up(const char *s, int32_t *up);
/* The extension of path's file name with its dot, or "". */
const char *tool_extension(const char *path);

/* Loads MODEL into a new context: "builtin:default" (the Table 1 style)
 * or a model file. Prints the reason and returns NULL on failure; free
 * the context with tool_free_model. */
hair_ctx *tool_load_model(const char *model, uint32_t strands, uint32_t segments);
void tool_free_model(hair_ctx *ctx);

#endif
