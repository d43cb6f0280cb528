/* hair: command-line access to libhair (render, export, info, validate, styles). */
#include "commands.h"

#include <stdio.h>
#include <string.h>

static int cmd_styles(int argc, char **argv);

static const hair_command commands[] = {
    {"render", "MODEL -o OUT.png|OUT.exr [--size WxH] [--eye X,Y,Z] [--target X,Y,Z] [--fov DEG] [--light X,Y,Z] [--light-color R,G,B] "
               "[--fill X,Y,Z] [--fill-color R,G,B] [--no-shadows] [--deep] [--alpha A] [--strands N] [--segment-step K] [--no-head] "
               "[--head HEAD.obj [--head-scale S] [--head-translate X,Y,Z] [--scalp-center X,Y,Z]] [--avoid|--no-avoid] "
               "[--threads N] [--front-back]",
     cmd_render},
    /* files: model save, exports, checks of model and reference-strand files */
    {"export", "MODEL OUT.hair|OUT.usda|OUT.tfx|OUT.obj|OUT.hairmodel [--strands N] [--segments S] [--scale F] [--width CM] [--up y|z]",
     cmd_export},
    {"info", "FILE (.hairmodel, .hair, .tfx, .data) [--scale F] [--up y|z]: format, version, strands, points, bounding box, units", cmd_info},
    {"validate", "FILE: exit status 0 when FILE is valid, else 1 and the error", cmd_validate},
    {"fit", "INPUT.tfx|.hair|.data -o OUT.hairmodel [--head HEAD.obj] [--scale S] [--up y|z] [--tolerance CM] [--strands-per-leaf N] "
            "[--picture OUT.png [--view V] [--picture-size PX]] [--report OUT.csv]: a hair tree fitted to the strands, and its error report",
     cmd_fit},
    {"styles", ": the built-in styles of the gallery (MODEL builtin:STYLE), one a line", cmd_styles},
};

/* hair styles: the gallery's names, for scripts that make a picture of
 * each (make pictures). */
static int cmd_styles(int argc, char **argv)
{
    int32_t s;
    (void)argv;
    if (argc) {
        fprintf(stderr, "hair styles: takes no arguments\n");
        return 2;
    }
    for (s = 0; s < HAIR_STYLE_COUNT; s++) printf("%s\n", hair_style_name(s));
    return 0;
}

static void usage(FILE *f)
{
    size_t i;
    fprintf(f, "usage: hair COMMAND [ARGS]\n  MODEL is builtin:STYLE or a model file; the styles:");
    for (i = 0; i < HAIR_STYLE_COUNT; i++) fprintf(f, " %s", hair_style_name((int32_t)i));
    fprintf(f, "\n");
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++) fprintf(f, "  hair %s %s\n", commands[i].name, commands[i].usage);
}

int main(int argc, char **argv)
{
    size_t i;
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name)) return commands[i].run(argc - 2, argv + 2);
    fprintf(stderr, "hair: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return 2;
}
