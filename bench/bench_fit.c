/*
 * Fitting hair trees to strands made elsewhere (hair_fit, paper §8): for
 * every hair file of ../shared/data, the time of a fit on one core (median
 * and best of several), the tree's size and the error report, one JSON
 * object per line. The target is 10,000 strands in <= 2 s; the
 * same-run reference is the strand update of the fitted model (the
 * figure the Table 1 benches measure), so a loaded machine shows in both.
 *
 *   hair-bench-fit [--runs N] [--files a.tfx,b.tfx] [--no-head]
 *   hair-bench-fit --file PATH [--head OBJ] [--scale S] [--up z]   one file
 */
#include <hair/hair.h>
#include "../common/timing.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* CPU time of this thread: on a shared machine the wall clock also counts
 * the other programs' turns */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static unsigned char *read_file(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    long len;
    unsigned char *b;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    len = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = malloc((size_t)len + 1);
    if (!b || fread(b, 1, (size_t)len, f) != (size_t)len) {
        fclose(f);
        free(b);
        return NULL;
    }
    fclose(f);
    *n = (size_t)len;
    return b;
}

static const char *data_dir(void)
{
    static const char *dirs[] = {"../shared/data", "../../shared/data"};
    size_t i;
    if (getenv("HAIR_DATA_DIR")) return getenv("HAIR_DATA_DIR");
    for (i = 0; i < 2; i++) {
        char p[512];
        FILE *f;
        snprintf(p, sizeof p, "%s/README.md", dirs[i]);
        if ((f = fopen(p, "rb"))) {
            fclose(f);
            return dirs[i];
        }
    }
    return NULL;
}

typedef struct input {
    hair_ref_strands s;
    hair_mesh *head;
    void *head_mem;
} input;

static int load(const char *path, const char *head_path, float scale, int32_t up, input *in)
{
    size_t n;
    unsigned char *b = read_file(path, &n);
    hair_import_desc d;
    hair_import_info info;
    char msg[256];
    memset(in, 0, sizeof *in);
    if (!b) return -1;
    hair_import_desc_init(&d);
    d.scale = scale;
    d.up_axis = up;
    hair_import_info_init(&info);
    if (hair_import_probe(b, n, &d, &info, msg, sizeof msg) != HAIR_OK) {
        fprintf(stderr, "%s: %s\n", path, msg);
        free(b);
        return -1;
    }
    hair_ref_strands_init(&in->s);
    in->s.strands_cap = info.strands;
    in->s.points_cap = info.points;
    in->s.positions = malloc(12 * (size_t)info.points + 12);
    in->s.first_point = malloc(4 * ((size_t)info.strands + 1));
    if (hair_import(b, n, &d, &in->s, NULL, msg, sizeof msg) != HAIR_OK) {
        fprintf(stderr, "%s: %s\n", path, msg);
        free(b);
        return -1;
    }
    free(b);
    if (head_path) {
        uint32_t nv, nt;
        hair_mesh_load_desc md;
        size_t mb;
        b = read_file(head_path, &n);
        if (!b) return -1;
        hair_mesh_obj_counts((const char *)b, n, &nv, &nt);
        mb = hair_mesh_size(nv, nt);
        in->head_mem = malloc(mb);
        hair_mesh_init(nv, nt, in->head_mem, mb, &in->head);
        hair_mesh_load_desc_init(&md);
        md.scale = scale;
        md.orientation = up == HAIR_UP_Z ? HAIR_MESH_Z_UP : HAIR_MESH_Y_UP;
        md.flags = HAIR_MESH_DROP_DEGENERATE;
        if (hair_mesh_parse_obj(in->head, (const char *)b, n, &md) != HAIR_OK) {
            fprintf(stderr, "%s: %s\n", head_path, hair_mesh_message(in->head));
            free(b);
            return -1;
        }
        free(b);
    }
    return 0;
}

static void release(input *in)
{
    free(in->s.positions);
    free(in->s.first_point);
    free(in->head_mem);
}

/* One file: fits runs times; prints one JSON line. */
static int bench_file(const char *name, const char *path, const char *head_path, float scale, int32_t up, int runs)
{
    input in;
    hair_fit_desc fd;
    hair_ctx_desc cd;
    hair_ctx *ctx;
    hair_fit_report rep;
    void *fit_mem, *ctx_mem;
    size_t fit_bytes, ctx_bytes;
    double t[16], cpu[16], upd[16], fit_min, fit_median, cpu_median, upd_median;
    int i;
    if (load(path, head_path, scale, up, &in)) return -1;
    hair_fit_desc_init(&fd);
    hair_ctx_desc_init(&cd);
    fit_bytes = hair_fit_size(&in.s, &fd, &cd);
    cd.undo_bytes = HAIR_UNDO_DISABLED;
    ctx_bytes = hair_ctx_size(&cd);
    fit_mem = malloc(fit_bytes);
    ctx_mem = malloc(ctx_bytes);
    if (!fit_mem || !ctx_mem || hair_ctx_init(&cd, ctx_mem, ctx_bytes, &ctx) != HAIR_OK) return -1;
    if (runs > 16) runs = 16;
    for (i = 0; i < runs; i++) {
        double t0 = timing_now(), c0 = cpu_now();
        hair_fit_report_init(&rep);
        if (hair_fit(ctx, &in.s, in.head, &fd, fit_mem, fit_bytes, &rep) != HAIR_OK) {
            fprintf(stderr, "%s: %s\n", name, hair_ctx_message(ctx));
            return -1;
        }
        t[i] = timing_now() - t0;
        cpu[i] = cpu_now() - c0;
        hair_strands_invalidate(ctx);
        t0 = timing_now();
        hair_update(ctx);
        upd[i] = timing_now() - t0;
    }
    fit_min = timing_min(t, runs);
    fit_median = timing_median(t, runs);
    cpu_median = timing_median(cpu, runs);
    upd_median = timing_median(upd, runs);
    printf("{\"bench\":\"fit\",\"file\":\"%s\",\"head\":%s,\"strands\":%u,\"fitted\":%u,\"left_out\":%u,\"control_points\":%u,\"segments\":%u,"
           "\"clusters\":%u,\"roots\":%u,\"leaves\":%u,\"max_depth\":%u,\"strands_per_leaf\":%.1f,\"mean_length_cm\":%.4g,"
           "\"error_mean_cm\":%.4g,\"error_p95_cm\":%.4g,\"error_max_cm\":%.4g,\"error_mean_rel\":%.4f,\"error_p95_rel\":%.4f,\"error_max_rel\":%.4f,"
           "\"root_distance_max_cm\":%.3g,\"owner_mismatches\":%u,\"runs\":%d,\"fit_s_median\":%.4f,\"fit_s_min\":%.4f,"
           "\"fit_cpu_s_median\":%.4f,\"target_s_per_10k\":2,\"fit_cpu_s_per_10k_strands\":%.4f,\"update_ms_median\":%.3f}\n",
           name, head_path ? "true" : "false", rep.strands, rep.fitted, rep.strands - rep.fitted, rep.control_points, rep.segments, rep.clusters,
           rep.roots, rep.leaves, rep.max_depth, rep.leaves ? (double)rep.fitted / rep.leaves : 0.0, (double)rep.mean_length, (double)rep.mean,
           (double)rep.p95, (double)rep.max, (double)rep.mean_rel, (double)rep.p95_rel, (double)rep.max_rel, (double)rep.root_distance_max,
           rep.owner_mismatches, runs, fit_median, fit_min, cpu_median, cpu_median * 10000.0 / (rep.strands ? rep.strands : 1), 1e3 * upd_median);
    fflush(stdout);
    free(fit_mem);
    free(ctx_mem);
    release(&in);
    return 0;
}

typedef struct shared_file {
    const char *name, *hair, *head;
    float scale;
} shared_file;

/* Every hair file of ../shared/data, with the head it was made on (the
 * Ratboy mohawk and the ponytail's copies in Ruby's folder have none; the
 * mohawk's metres become cm). */
static const shared_file shared[] = {
    {"ponytail front_top", "tressfx_ponytail/front_top.tfx", "tressfx_ponytail/ponytail_head.obj", 1},
    {"ponytail side", "tressfx_ponytail/side.tfx", "tressfx_ponytail/ponytail_head.obj", 1},
    {"ponytail back", "tressfx_ponytail/back.tfx", "tressfx_ponytail/ponytail_head.obj", 1},
    {"ponytail tail", "tressfx_ponytail/tail.tfx", NULL, 1},
    {"Ruby long", "tressfx2_ascii_ruby/ruby_long_hair_16_guide.tfx", "tressfx2_ascii_ruby/ruby_head.obj", 1},
    {"Ruby short", "tressfx2_ascii_ruby/ruby_short_hair_16_guide.tfx", "tressfx2_ascii_ruby/ruby_head.obj", 1},
    /* the ponytail's hair split otherwise, TressFX 2.0 ASCII; not on Ruby's head */
    {"Ruby-folder free", "tressfx2_ascii_ruby/hair_free_16_guide.tfx", NULL, 1},
    {"Ruby-folder front", "tressfx2_ascii_ruby/hair_front_16_guide.tfx", NULL, 1},
    {"Ruby-folder pulled", "tressfx2_ascii_ruby/hair_pulled_16_guide.tfx", NULL, 1},
    {"Ruby-folder tail", "tressfx2_ascii_ruby/hair_tail_16_guide.tfx", NULL, 1},
    {"Sintel", "sintel/GEO-sintel_hair_emit.001-sintel_hair.tfx", "sintel/sintel.obj", 1},
    {"Ratboy mohawk", "tressfx_ratboy/Ratboy_mohawk.tfx", NULL, 100},
    {"TestHair1", "tressfx_testhair1/TestHair1.tfx", "tressfx_testhair1/TestObject1.obj", 1},
};

/* Whether a comma-separated list names a part of path. */
static int listed(const char *list, const char *path)
{
    char tok[256];
    while (*list) {
        size_t n = strcspn(list, ",");
        if (n && n < sizeof tok) {
            memcpy(tok, list, n);
            tok[n] = 0;
            if (strstr(path, tok)) return 1;
        }
        list += n;
        if (*list == ',') list++;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *file = NULL, *head = NULL, *only = NULL, *dir;
    float scale = 1;
    int32_t up = HAIR_UP_Y;
    int runs = 3, no_head = 0, i;
    size_t k;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--file") && i + 1 < argc) file = argv[++i];
        else if (!strcmp(argv[i], "--head") && i + 1 < argc) head = argv[++i];
        else if (!strcmp(argv[i], "--scale") && i + 1 < argc) scale = (float)atof(argv[++i]);
        else if (!strcmp(argv[i], "--up") && i + 1 < argc) up = !strcmp(argv[++i], "z") ? HAIR_UP_Z : HAIR_UP_Y;
        else if (!strcmp(argv[i], "--runs") && i + 1 < argc) runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--files") && i + 1 < argc) only = argv[++i];
        else if (!strcmp(argv[i], "--no-head")) no_head = 1;
        else {
            fprintf(stderr, "usage: hair-bench-fit [--runs N] [--files NAME,..] [--no-head] | --file PATH [--head OBJ] [--scale S] [--up z]\n");
            return 2;
        }
    }
    if (runs < 1) runs = 1;
    if (file) return bench_file(file, file, head, scale, up, runs) ? 1 : 0;
    dir = data_dir();
    if (!dir) {
        printf("{\"bench\":\"fit\",\"skipped\":\"../shared/data is absent\"}\n");
        return 0;
    }
    for (k = 0; k < sizeof shared / sizeof shared[0]; k++) {
        char hp[600], hd[600];
        if (only && !listed(only, shared[k].hair)) continue;
        snprintf(hp, sizeof hp, "%s/%s", dir, shared[k].hair);
        if (shared[k].head && !no_head) snprintf(hd, sizeof hd, "%s/%s", dir, shared[k].head);
        if (bench_file(shared[k].name, hp, shared[k].head && !no_head ? hd : NULL, shared[k].scale, HAIR_UP_Y, runs)) return 1;
    }
    return 0;
}
