/*
 * hair fit INPUT -o OUT.hairmodel: a hair tree fitted to strands made
 * elsewhere (hair_fit, paper §8), saved atomically, and its error report
 * printed: the whole, per root cluster, the strands left out and why.
 * --picture draws the input beside the regenerated strands; --report
 * writes every strand's figures as CSV.
 */
#include "commands.h"
#include "fit_picture.h"
#include "../../common/atomic_file.h"
#include "../../common/image.h"
#include "../../common/head_file.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct fit_opts {
    const char *input, *out, *head, *picture, *view, *report;
    float scale;
    int32_t up;
    hair_fit_desc d;
    uint32_t panel; /* --picture-size: pixels of each side's square */
    int quiet;
} fit_opts;

static int parse_u32(const char *s, uint32_t *out)
{
    char *end;
    unsigned long v = strtoul(s, &end, 10);
    if (!*s || *end || v > 0xFFFFFFFFul) return -1;
    *out = (uint32_t)v;
    return 0;
}

static int parse_pos(const char *s, float *out)
{
    char *end;
    float v = strtof(s, &end);
    if (!*s || *end || !(v >= 0) || v > 1e6f) return -1;
    *out = v;
    return 0;
}

static void usage(void)
{
    fprintf(stderr, "usage: hair fit INPUT.tfx|.hair|.data -o OUT.hairmodel [--head HEAD.obj] [--scale S] [--up y|z] [--tolerance CM]\n"
                    "                [--strands-per-leaf N] [--control-points K] [--segments S] [--roots N] [--min-depth D]\n"
                    "                [--max-root-distance CM] [--picture OUT.png [--view front|back|left|right|top] [--picture-size PX]]\n"
                    "                [--report OUT.csv] [--quiet]\n");
}

static int parse_args(int argc, char **argv, fit_opts *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->scale = 1;
    o->up = HAIR_UP_Y;
    o->view = "front";
    o->panel = 480;
    hair_fit_desc_init(&o->d);
    for (i = 0; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int bad = 0;
        if (!strcmp(a, "-o") && v) o->out = argv[++i];
        else if (!strcmp(a, "--head") && v) o->head = argv[++i];
        else if (!strcmp(a, "--picture") && v) o->picture = argv[++i];
        else if (!strcmp(a, "--view") && v) o->view = argv[++i];
        else if (!strcmp(a, "--picture-size") && v) bad = parse_u32(argv[++i], &o->panel) || o->panel < 32 || o->panel > 4096;
        else if (!strcmp(a, "--report") && v) o->report = argv[++i];
        else if (!strcmp(a, "--scale") && v) bad = parse_pos(argv[++i], &o->scale) || !(o->scale > 0);
        else if (!strcmp(a, "--up") && v) bad = tool_parse_up(argv[++i], &o->up);
        else if (!strcmp(a, "--tolerance") && v) bad = parse_pos(argv[++i], &o->d.tolerance);
        else if (!strcmp(a, "--max-root-distance") && v) bad = parse_pos(argv[++i], &o->d.max_root_distance);
        else if (!strcmp(a, "--strands-per-leaf") && v) bad = parse_u32(argv[++i], &o->d.strands_per_leaf);
        else if (!strcmp(a, "--control-points") && v) bad = parse_u32(argv[++i], &o->d.control_points);
        else if (!strcmp(a, "--segments") && v) bad = parse_u32(argv[++i], &o->d.segments);
        else if (!strcmp(a, "--roots") && v) bad = parse_u32(argv[++i], &o->d.roots);
        else if (!strcmp(a, "--min-depth") && v) bad = parse_u32(argv[++i], &o->d.min_depth);
        else if (!strcmp(a, "--quiet")) o->quiet = 1;
        else if (a[0] != '-' && !o->input) o->input = a;
        else {
            fprintf(stderr, "hair fit: unknown or incomplete option '%s'\n", a);
            usage();
            return -1;
        }
        if (bad) {
            fprintf(stderr, "hair fit: %s %s: bad value\n", a, argv[i]);
            return -1;
        }
    }
    if (!o->input || !o->out) {
        usage();
        return -1;
    }
    return 0;
}

static int read_strands(const fit_opts *o, hair_ref_strands *s)
{
    size_t n;
    unsigned char *b = tool_read_file(o->input, &n);
    hair_import_desc d;
    hair_import_info info;
    char msg[512];
    if (!b) return -1;
    hair_import_desc_init(&d);
    d.scale = o->scale;
    d.up_axis = o->up;
    hair_import_info_init(&info);
    if (hair_import_probe(b, n, &d, &info, msg, sizeof msg) != HAIR_OK) {
        fprintf(stderr, "hair fit: %s: %s\n", o->input, msg);
        free(b);
        return -1;
    }
    hair_ref_strands_init(s);
    s->strands_cap = info.strands;
    s->points_cap = info.points;
    s->positions = (float *)malloc(12 * (size_t)info.points + 12);
    s->first_point = (uint32_t *)malloc(4 * ((size_t)info.strands + 1));
    if (!s->positions || !s->first_point || hair_import(b, n, &d, s, NULL, msg, sizeof msg) != HAIR_OK) {
        fprintf(stderr, "hair fit: %s: %s\n", o->input, s->positions && s->first_point ? msg : "out of memory");
        free(b);
        return -1;
    }
    free(b);
    if (!o->quiet)
        printf("input: %s: %s, %u strands, %u points (%u to %u a strand)\n", o->input, hair_format_name(info.format), info.strands, info.points,
               info.min_points, info.max_points);
    return 0;
}

/* The head, in the strands' units and axes (common/head_file.h). */
static hair_mesh *read_head(const fit_opts *o, void **mem)
{
    hair_mesh_load_desc md;
    hair_mesh *m;
    char err[512];
    hair_mesh_load_desc_init(&md);
    md.scale = o->scale;
    md.orientation = o->up == HAIR_UP_Z ? HAIR_MESH_Z_UP : HAIR_MESH_Y_UP;
    md.flags = HAIR_MESH_DROP_DEGENERATE;
    if (head_file_load(o->head, &md, 0, &m, mem, err, sizeof err)) {
        fprintf(stderr, "hair fit: %s\n", err);
        return NULL;
    }
    return m;
}

static const char *status_name(uint32_t s)
{
    static const char *const names[HAIR_FIT_STATUS_COUNT] = {"fitted", "one vertex (bald root)", "zero length", "not finite", "root far from the scalp"};
    return s < HAIR_FIT_STATUS_COUNT ? names[s] : "?";
}

static void print_report(const hair_fit_report *r, double seconds)
{
    uint32_t i;
    printf("model: %u clusters (%u roots, %u leaves, depth %u), one leaf per %.1f strands, %u control points, %u segments\n", r->clusters, r->roots,
           r->leaves, r->max_depth, r->leaves ? (double)r->fitted / r->leaves : 0.0, r->control_points, r->segments);
    printf("strands: %u fitted of %u", r->fitted, r->strands);
    for (i = 1; i < HAIR_FIT_STATUS_COUNT; i++)
        if (r->left_out[i]) printf(", %u left out: %s", r->left_out[i], status_name(i));
    printf("\nroots: %.3g cm from the scalp on average, %.3g at most", (double)r->root_distance_mean, (double)r->root_distance_max);
    if (r->far_roots) printf("; %u farther than 10%% of the median strand length, moved onto it", r->far_roots);
    printf("\n");
    printf("error (distance to the regenerated strand, both resampled by arc length):\n");
    printf("  mean %.4g cm (%.2f%% of the mean strand length %.4g cm), p95 %.4g cm (%.2f%%), max %.4g cm (%.1f%%)\n", (double)r->mean,
           100 * (double)r->mean_rel, (double)r->mean_length, (double)r->p95, 100 * (double)r->p95_rel, (double)r->max, 100 * (double)r->max_rel);
    if (r->owner_mismatches) printf("  %u strands are owned by another leaf than the fit's\n", r->owner_mismatches);
    if (r->cluster_reports) {
        printf("per root cluster:  strands   mean (cm)   p95 (cm)   max (cm)   of length\n");
        for (i = 0; i < r->cluster_reports_written; i++) {
            const hair_fit_cluster *c = &r->cluster_reports[i];
            if (c->depth) continue;
            printf("  cluster %08x %7u %11.4g %10.4g %10.4g %8.2f%%\n", c->cluster.id, c->strands, (double)c->mean, (double)c->p95, (double)c->max,
                   c->mean_length > 0 ? 100 * (double)(c->mean / c->mean_length) : 0.0);
        }
    }
    printf("fit: %.3f s\n", seconds);
}

static int write_csv(const char *path, const hair_fit_report *r)
{
    size_t cap = 128 + (size_t)r->strands * 120, n = 0;
    char *buf = (char *)malloc(cap), err[512];
    uint32_t i;
    int rc;
    if (!buf) return -1;
    n += (size_t)snprintf(buf + n, cap - n, "strand,status,model_strand,leaf,length_cm,root_distance_cm,mean_cm,p95_cm,max_cm\n");
    for (i = 0; i < r->strands; i++) {
        const hair_fit_strand *s = &r->strand_reports[i];
        n += (size_t)snprintf(buf + n, cap - n, "%u,%s,%d,%u,%.6g,%.6g,%.6g,%.6g,%.6g\n", i, status_name(s->status),
                              s->sample == 0xFFFFFFFFu ? -1 : (int)s->sample, s->leaf.id, (double)s->length, (double)s->root_distance, (double)s->mean,
                              (double)s->p95, (double)s->max);
    }
    rc = atomic_write_file(path, buf, n, err, sizeof err);
    if (rc) fprintf(stderr, "hair fit: %s\n", err);
    free(buf);
    return rc;
}

int cmd_fit(int argc, char **argv)
{
    fit_opts o;
    hair_ref_strands s;
    hair_mesh *head = NULL;
    hair_ctx_desc cd;
    hair_ctx *ctx = NULL;
    hair_fit_report rep;
    void *head_mem = NULL, *fit_mem = NULL, *ctx_mem = NULL;
    unsigned char *file = NULL;
    size_t fit_bytes, ctx_bytes, file_len = 0;
    char err[512];
    struct timespec t0, t1;
    int status = 1;
    if (parse_args(argc, argv, &o)) return 2;
    memset(&s, 0, sizeof s);
    hair_fit_report_init(&rep);
    if (read_strands(&o, &s)) goto done;
    if (o.head && !(head = read_head(&o, &head_mem))) goto done;
    hair_ctx_desc_init(&cd);
    fit_bytes = hair_fit_size(&s, &o.d, &cd);
    if (!fit_bytes) {
        fprintf(stderr, "hair fit: the options do not make a fit (see hair fit --help)\n");
        goto done;
    }
    ctx_bytes = hair_ctx_size(&cd);
    rep.strand_reports = (hair_fit_strand *)calloc(s.strand_count ? s.strand_count : 1, sizeof(hair_fit_strand));
    rep.cluster_reports_cap = cd.max_clusters;
    rep.cluster_reports = (hair_fit_cluster *)calloc(cd.max_clusters, sizeof(hair_fit_cluster));
    fit_mem = malloc(fit_bytes);
    ctx_mem = ctx_bytes ? malloc(ctx_bytes) : NULL;
    if (!fit_mem || !ctx_mem || !rep.strand_reports || !rep.cluster_reports || hair_ctx_init(&cd, ctx_mem, ctx_bytes, &ctx) != HAIR_OK) {
        fprintf(stderr, "hair fit: out of memory (%zu + %zu bytes)\n", fit_bytes, ctx_bytes);
        goto done;
    }
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (hair_fit(ctx, &s, head, &o.d, fit_mem, fit_bytes, &rep) != HAIR_OK) {
        fprintf(stderr, "hair fit: %s: %s\n", o.input, hair_ctx_message(ctx));
        goto done;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (!o.quiet) print_report(&rep, (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    err[0] = '\0';
    if (hair_model_save(ctx, NULL, 0, &file_len, err, sizeof err) != HAIR_OK || !(file = (unsigned char *)malloc(file_len)) ||
        hair_model_save(ctx, file, file_len, &file_len, err, sizeof err) != HAIR_OK || atomic_write_file(o.out, file, file_len, err, sizeof err)) {
        fprintf(stderr, "hair fit: %s: %s\n", o.out, err[0] ? err : "out of memory");
        goto done;
    }
    printf("%s: %s, %zu bytes\n", o.out, hair_format_name(HAIR_FORMAT_MODEL), file_len);
    if (o.report && write_csv(o.report, &rep)) goto done;
    if (o.picture) {
        int w, h;
        float *img = fit_picture(&s, ctx, &rep, o.view, (int)o.panel, &w, &h);
        unsigned char *png = NULL;
        size_t png_len;
        if (!img) {
            fprintf(stderr, "hair fit: --view %s: front, back, left, right or top\n", o.view);
            goto done;
        }
        if (image_encode_by_name(o.picture, img, w, h, &png, &png_len, err, sizeof err) || atomic_write_file(o.picture, png, png_len, err, sizeof err)) {
            fprintf(stderr, "hair fit: %s\n", err);
            free(img);
            free(png);
            goto done;
        }
        printf("%s: %d x %d, input left, fitted right (blue within 1%% of the mean length, red beyond 6%%)\n", o.picture, w, h);
        free(img);
        free(png);
    }
    status = 0;
done:
    free(file);
    free(fit_mem);
    free(ctx_mem);
    free(head_mem);
    free(rep.strand_reports);
    free(rep.cluster_reports);
    free(s.positions);
    free(s.first_point);
    return status;
}
