/* Reading files for the commands, and model files into a context sized
 * for them (hair_model_probe says what the file needs). */
#include "commands.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

unsigned char *tool_read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    unsigned char *buf = NULL;
    size_t cap = 0, n = 0;
    *len = 0;
    if (!f) {
        fprintf(stderr, "hair: %s: %s\n", path, strerror(errno));
        return NULL;
    }
    for (;;) {
        size_t got;
        if (n == cap) {
            size_t ncap = cap ? cap * 2 : 1 << 16;
            unsigned char *nb = (unsigned char *)realloc(buf, ncap);
            if (!nb) {
                fprintf(stderr, "hair: %s: out of memory\n", path);
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
            cap = ncap;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) break;
    }
    if (ferror(f)) {
        fprintf(stderr, "hair: %s: read error\n", path);
        free(buf);
        fclose(f);
        return NULL;
    }
    fclose(f);
    *len = n;
    return buf;
}

hair_ctx *tool_load_model_file(const char *path, uint32_t strands, uint32_t segments, void **mem_out)
{
    hair_model_file_info info;
    hair_ctx_desc d;
    hair_ctx *ctx;
    unsigned char *buf;
    size_t len, bytes;
    char msg[512];
    void *mem;
    *mem_out = NULL;
    buf = tool_read_file(path, &len);
    if (!buf) return NULL;
    hair_model_file_info_init(&info);
    if (hair_model_probe(buf, len, &info, msg, sizeof msg) != HAIR_OK) {
        fprintf(stderr, "hair: %s: %s\n", path, msg);
        free(buf);
        return NULL;
    }
    hair_ctx_desc_init(&d);
    d.control_points = info.control_points;
    d.max_clusters = info.min_max_clusters > 4096 ? info.min_max_clusters : 4096;
    d.max_strands = info.strands > 20000 ? info.strands : 20000;
    if (strands > d.max_strands) d.max_strands = strands;
    d.max_segments = info.segments > 64 ? info.segments : 64;
    if (segments > d.max_segments) d.max_segments = segments;
    d.undo_bytes = HAIR_UNDO_DISABLED;
    bytes = hair_ctx_size(&d);
    mem = bytes ? malloc(bytes) : NULL;
    if (!mem || hair_ctx_init(&d, mem, bytes, &ctx) != HAIR_OK) {
        fprintf(stderr, "hair: %s: cannot make a context of %zu bytes\n", path, bytes);
        free(mem);
        free(buf);
        return NULL;
    }
    if (hair_model_load(ctx, buf, len) != HAIR_OK) {
        fprintf(stderr, "hair: %s: %s\n", path, hair_ctx_message(ctx));
        free(mem);
        free(buf);
        return NULL;
    }
    free(buf);
    *mem_out = mem;
    return ctx;
}

int tool_parse_up(const char *s, int32_t *up)
{
    if (!strcmp(s, "y") || !strcmp(s, "Y")) *up = HAIR_UP_Y;
    else if (!strcmp(s, "z") || !strcmp(s, "Z")) *up = HAIR_UP_Z;
    else return -1;
    return 0;
}

const char *tool_extension(const char *path)
{
    const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
    return dot && (!slash || dot > slash) ? dot : "";
}
