/*
 * Heads from OBJ files (see head_file.h): the file read whole, counted and
 * parsed by libhair (hair_mesh_obj_counts, hair_mesh_parse_obj, whose
 * messages name the line), the cranium found by a sphere fitted to the
 * crown, and the scalp fitted from its centre (paper §4.2).
 */
#define _POSIX_C_SOURCE 200809L
#include "head_file.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define CROWN_CM 6.0f /* the top of a head that is cranium */

static char *read_all(const char *path, size_t *len, char *err, size_t cap)
{
    FILE *f = fopen(path, "rb");
    char *b;
    long n;
    if (!f) {
        snprintf(err, cap, "%s: %s", path, strerror(errno));
        return NULL;
    }
    if (fseek(f, 0, SEEK_END) || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET)) {
        snprintf(err, cap, "%s: cannot read its size", path);
        fclose(f);
        return NULL;
    }
    b = malloc((size_t)n + 1);
    if (!b || fread(b, 1, (size_t)n, f) != (size_t)n) {
        snprintf(err, cap, "%s: %s", path, b ? "read failed" : "out of memory");
        free(b);
        fclose(f);
        return NULL;
    }
    fclose(f);
    *len = (size_t)n;
    return b;
}

static int parse(const char *path, const char *bytes, size_t len, const hair_mesh_load_desc *desc, hair_mesh **out, void **mem, char *err,
                 size_t cap)
{
    uint32_t nv = 0, nt = 0;
    size_t bytes_needed;
    if (hair_mesh_obj_counts(bytes, len, &nv, &nt) != HAIR_OK || !nv || !nt) {
        snprintf(err, cap, "%s: no vertices or faces (not an OBJ mesh?)", path);
        return -1;
    }
    bytes_needed = hair_mesh_size(nv, nt);
    if (!bytes_needed) {
        snprintf(err, cap, "%s: %u vertices, %u triangles: more than a head mesh may have", path, nv, nt);
        return -1;
    }
    if (!(*mem = malloc(bytes_needed)) || hair_mesh_init(nv, nt, *mem, bytes_needed, out) != HAIR_OK) {
        snprintf(err, cap, "%s: out of memory for %u vertices", path, nv);
        free(*mem);
        *mem = NULL;
        return -1;
    }
    if (hair_mesh_parse_obj(*out, bytes, len, desc) != HAIR_OK) {
        snprintf(err, cap, "%s: %s", path, hair_mesh_message(*out));
        free(*mem);
        *mem = NULL;
        return -1;
    }
    return 0;
}

int head_file_load(const char *path, const hair_mesh_load_desc *desc, int place, hair_mesh **out, void **mem, char *err, size_t cap)
{
    size_t len = 0;
    char *bytes = read_all(path, &len, err, cap);
    hair_mesh_load_desc d;
    int rc;
    *out = NULL;
    *mem = NULL;
    if (!bytes) return -1;
    if (desc) d = *desc;
    else hair_mesh_load_desc_init(&d);
    rc = parse(path, bytes, len, &d, out, mem, err, cap);
    if (!rc && place) { /* again, moved so the cranium's centre is the origin */
        float c[3], r;
        if (head_cranium(*out, c, &r) == 0) {
            int i;
            for (i = 0; i < 3; i++) d.translate[i] -= c[i];
            free(*mem);
            rc = parse(path, bytes, len, &d, out, mem, err, cap);
        }
    }
    free(bytes);
    return rc;
}

/* Solves the 4 x 4 system m x = b in place (Gaussian elimination with
 * partial pivoting); -1 when it is singular. */
static int solve4(double m[4][4], double b[4], double x[4])
{
    int i, j, k;
    for (i = 0; i < 4; i++) {
        int p = i;
        for (j = i + 1; j < 4; j++)
            if (fabs(m[j][i]) > fabs(m[p][i])) p = j;
        if (fabs(m[p][i]) < 1e-12) return -1;
        if (p != i) {
            double t;
            for (k = 0; k < 4; k++) { t = m[i][k]; m[i][k] = m[p][k]; m[p][k] = t; }
            t = b[i]; b[i] = b[p]; b[p] = t;
        }
        for (j = i + 1; j < 4; j++) {
            double f = m[j][i] / m[i][i];
            for (k = i; k < 4; k++) m[j][k] -= f * m[i][k];
            b[j] -= f * b[i];
        }
    }
    for (i = 3; i >= 0; i--) {
        double s = b[i];
        for (k = i + 1; k < 4; k++) s -= m[i][k] * x[k];
        x[i] = s / m[i][i];
    }
    return 0;
}

int head_cranium(const hair_mesh *mesh, float center[3], float *radius)
{
    hair_mesh_info mi;
    double m[4][4], b[4], x[4], r2;
    uint32_t i, n = 0;
    int j, k;
    hair_mesh_get_info(mesh, &mi);
    if (!mi.vertex_count) return -1;
    memset(m, 0, sizeof m);
    memset(b, 0, sizeof b);
    /* |p|^2 = 2 c.p + (r^2 - |c|^2): linear in (c, r^2 - |c|^2) */
    for (i = 0; i < mi.vertex_count; i++) {
        const float *p = mi.positions + 3 * i;
        double row[4], rhs;
        if (p[1] < mi.bounds_max[1] - CROWN_CM) continue;
        row[0] = 2.0 * p[0];
        row[1] = 2.0 * p[1];
        row[2] = 2.0 * p[2];
        row[3] = 1.0;
        rhs = (double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2];
        for (j = 0; j < 4; j++) {
            for (k = 0; k < 4; k++) m[j][k] += row[j] * row[k];
            b[j] += row[j] * rhs;
        }
        n++;
    }
    if (n < 8 || solve4(m, b, x)) return -1;
    r2 = x[3] + x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    if (!(r2 > 0)) return -1;
    for (j = 0; j < 3; j++) center[j] = (float)x[j];
    *radius = (float)sqrt(r2);
    return 0;
}

hair_result head_fit_scalp(hair_ctx *ctx, const hair_mesh *mesh)
{
    hair_scalp_fit_desc fd;
    float c[3], r;
    hair_scalp_fit_desc_init(&fd);
    if (head_cranium(mesh, c, &r) == 0) memcpy(fd.center, c, sizeof c);
    return hair_scalp_fit(ctx, mesh, &fd);
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

int head_find_asset(const char *name, const char *argv0, char *out, size_t cap)
{
    const char *env = getenv("HAIR_ASSETS");
    char exe[4096];
    ssize_t n = -1;
    if (env && env[0]) {
        snprintf(out, cap, "%s/%s", env, name);
        if (exists(out)) return 0;
    }
    n = readlink("/proc/self/exe", exe, sizeof exe - 1); /* Linux; elsewhere argv[0] */
    if (n <= 0 && argv0) {
        snprintf(exe, sizeof exe, "%s", argv0);
        n = (ssize_t)strlen(exe);
    }
    if (n > 0) {
        char *slash;
        exe[n] = 0;
        if ((slash = strrchr(exe, '/'))) {
            *slash = 0;
            snprintf(out, cap, "%s/../assets/%s", exe, name);
            if (exists(out)) return 0;
            snprintf(out, cap, "%s/../share/libhair/assets/%s", exe, name);
            if (exists(out)) return 0;
        }
    }
    snprintf(out, cap, "assets/%s", name);
    return exists(out) ? 0 : -1;
}
