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

/* The head a command draws (head.c): the built-in one (path NULL) or an
 * OBJ file placed in cm, and with `avoid` its closest point transform. */
typedef struct tool_head_desc {
    const char *path;      /* NULL: the built-in head */
    float scale;           /* source units to cm */
    float translate[3];    /* cm, after the scale */
    float scalp_center[3]; /* where the scalp fit casts its rays from (hair_scalp_fit) */
    int avoid;             /* build the transform: styles lie on the head, strands avoid it */
} tool_head_desc;

typedef struct tool_head {
    tool_head_desc desc;
    hair_mesh *mesh;
    hair_cpt *cpt; /* NULL unless desc.avoid */
    void *mesh_mem, *cpt_mem;
} tool_head;

void tool_head_desc_init(tool_head_desc *d);
/* Loads the head (prints the reason and returns -1 on failure). */
int tool_head_load(const tool_head_desc *d, tool_head *h);
/* Readies ctx for hair on the head: with `fit`, a head from a file gets
 * the scalp fitted to it; with avoidance, the transform is attached for
 * strands and skeletons. */
int tool_head_prepare(const tool_head *h, hair_ctx *ctx, int fit);
void tool_head_free(tool_head *h);

/* Loads MODEL into a new context: "builtin:STYLE" (a style of the gallery)
 * or a model file. A built-in style is built on `head` when one is given
 * (the scalp fitted to a head from a file, its transform attached); a
 * model file keeps its own scalp, and only avoids the head. Prints the
 * reason and returns NULL on failure; free the context with
 * tool_free_model. */
hair_ctx *tool_load_model(const char *model, uint32_t strands, uint32_t segments, const tool_head *head);
void tool_free_model(hair_ctx *ctx);

#endif
