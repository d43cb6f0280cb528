/*
 * Runs every registered test, printing one line per failure and the closing
 * line "N passed, N failed". An optional argument runs only the tests whose
 * name contains it.
 */
#include "test.h"

#include <stdarg.h>

int test__failed;
static const char *current;

void test__fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    test__failed = 1;
    fprintf(stderr, "FAIL %s (%s:%d): ", current, file, line);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n");
}

/* Live contexts are tracked so a test that fails early leaks nothing. */
#define MAX_LIVE 64
static test_ctx live[MAX_LIVE];

hair_ctx *test_ctx_new(const hair_ctx_desc *desc)
{
    hair_ctx_desc d;
    size_t bytes;
    int i;
    if (!desc) {
        hair_ctx_desc_init(&d);
        desc = &d;
    }
    bytes = hair_ctx_size(desc);
    if (!bytes) return NULL;
    for (i = 0; i < MAX_LIVE; i++) {
        if (live[i].mem) continue;
        live[i].mem = malloc(bytes);
        if (!live[i].mem) return NULL;
        if (hair_ctx_init(desc, live[i].mem, bytes, &live[i].ctx) != HAIR_OK) {
            free(live[i].mem);
            live[i].mem = NULL;
            return NULL;
        }
        return live[i].ctx;
    }
    return NULL;
}

void test_ctx_free(hair_ctx *ctx)
{
    int i;
    for (i = 0; i < MAX_LIVE; i++)
        if (live[i].mem && live[i].ctx == ctx) {
            free(live[i].mem);
            live[i].mem = NULL;
            live[i].ctx = NULL;
        }
}

static void free_all(void)
{
    int i;
    for (i = 0; i < MAX_LIVE; i++)
        if (live[i].mem) {
            free(live[i].mem);
            live[i].mem = NULL;
        }
}

hair_ctx *test_ctx_example_sized(uint64_t seed, uint32_t strands, uint32_t segments)
{
    hair_example_desc ex;
    hair_ctx *ctx = test_ctx_new(NULL);
    if (!ctx) return NULL;
    hair_example_desc_init(&ex);
    ex.seed = seed;
    if (strands) ex.strands = strands;
    if (segments) ex.segments = segments;
    if (hair_example_build(ctx, &ex) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

hair_ctx *test_ctx_example(uint64_t seed)
{
    return test_ctx_example_sized(seed, 0, 0);
}

const char *test_data_dir(void)
{
    static const char *candidates[] = {"../shared/data", "../../shared/data", NULL};
    const char *env = getenv("HAIR_DATA_DIR");
    int i;
    FILE *f;
    char path[512];
    if (env && *env) return env;
    for (i = 0; candidates[i]; i++) {
        snprintf(path, sizeof path, "%s/README.md", candidates[i]);
        f = fopen(path, "rb");
        if (f) {
            fclose(f);
            return candidates[i];
        }
    }
    return NULL;
}

#define SUITE(name) extern const test_case name[];
#include "suites.h"
#undef SUITE

int main(int argc, char **argv)
{
    const test_case *suites[] = {
#define SUITE(name) name,
#include "suites.h"
#undef SUITE
        NULL};
    const char *filter = argc > 1 ? argv[1] : NULL;
    int passed = 0, failed = 0, i, j;
    for (i = 0; suites[i]; i++) {
        for (j = 0; suites[i][j].name; j++) {
            if (filter && !strstr(suites[i][j].name, filter)) continue;
            current = suites[i][j].name;
            test__failed = 0;
            suites[i][j].fn();
            free_all();
            if (test__failed) failed++;
            else passed++;
        }
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}

unsigned char *test_read_whole_file(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    long sz;
    unsigned char *b;
    *n = 0;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    sz = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = (unsigned char *)malloc(sz > 0 ? (size_t)sz : 1);
    if (b && fread(b, 1, (size_t)sz, f) != (size_t)sz) {
        free(b);
        b = NULL;
    }
    fclose(f);
    if (b) *n = (size_t)sz;
    return b;
}

#define TEST_PI 3.14159265358979323846

double test_rmf_turn(test_frame_fn frame, void *user, int steps)
{
    double r[3], prevT[3], worst = 0;
    float f[12];
    int i, c;
    frame(user, 0, f);
    for (c = 0; c < 3; c++) {
        r[c] = f[6 + c];
        prevT[c] = f[3 + c];
    }
    for (i = 1; i <= steps; i++) {
        double T[3], axis[3], s, co, d, ang;
        frame(user, (float)i / (float)steps, f);
        for (c = 0; c < 3; c++) T[c] = f[3 + c];
        /* rotate r by the rotation taking prevT to T (parallel transport) */
        axis[0] = prevT[1] * T[2] - prevT[2] * T[1];
        axis[1] = prevT[2] * T[0] - prevT[0] * T[2];
        axis[2] = prevT[0] * T[1] - prevT[1] * T[0];
        s = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        co = prevT[0] * T[0] + prevT[1] * T[1] + prevT[2] * T[2];
        if (s > 1e-12) {
            double k[3] = {axis[0] / s, axis[1] / s, axis[2] / s}, kr, kx[3];
            kr = k[0] * r[0] + k[1] * r[1] + k[2] * r[2];
            kx[0] = k[1] * r[2] - k[2] * r[1];
            kx[1] = k[2] * r[0] - k[0] * r[2];
            kx[2] = k[0] * r[1] - k[1] * r[0];
            for (c = 0; c < 3; c++) r[c] = r[c] * co + kx[c] * s + k[c] * kr * (1 - co);
        }
        d = r[0] * T[0] + r[1] * T[1] + r[2] * T[2];
        for (c = 0; c < 3; c++) r[c] -= d * T[c];
        d = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        for (c = 0; c < 3; c++) {
            r[c] /= d;
            prevT[c] = T[c];
        }
        ang = acos(fmin(1.0, r[0] * f[6] + r[1] * f[7] + r[2] * f[8]));
        if (ang > worst) worst = ang;
    }
    return worst;
}

double test_contour_R(const hair_scalp_contour *c, double theta)
{
    double u, f;
    int j;
    while (theta < 0) theta += 2 * TEST_PI;
    while (theta >= 2 * TEST_PI) theta -= 2 * TEST_PI;
    u = theta * HAIR_CONTOUR_SAMPLES / (2 * TEST_PI);
    j = (int)u;
    if (j >= HAIR_CONTOUR_SAMPLES) j = HAIR_CONTOUR_SAMPLES - 1;
    f = u - j;
    return c->radius + c->offsets[j] + f * (c->offsets[(j + 1) % HAIR_CONTOUR_SAMPLES] - c->offsets[j]);
}

void test_contour_polar(const hair_scalp_contour *c, double u, double v, double *d, double *theta)
{
    double du = u - c->center[0], dv = v - c->center[1], th = atan2(dv, du);
    if (th < 0) th += 2 * TEST_PI;
    *d = sqrt(du * du + dv * dv);
    *theta = th;
}
