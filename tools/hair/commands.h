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

/* Loads MODEL into a new context: "builtin:default" (the Table 1 style)
 * or a model file. Prints the reason and returns NULL on failure; free
 * the context with tool_free_model. */
hair_ctx *tool_load_model(const char *model, uint32_t strands, uint32_t segments);
void tool_free_model(hair_ctx *ctx);

#endif
