/*
 * Checks the screenshots of tests/demo/basic.script:
 *   compare_shots HEAD.exr BEFORE.exr TWIST.exr UNDO.exr [WHAT]
 * the hair region (pixels where BEFORE differs from the head alone) is not
 * empty; the twist (or WHAT: "the pen stroke") changes it; undo gives the
 * first picture back (exactly,
 * or within a small mean difference for GL nondeterminism). Prints one
 * line per check and "N passed, N failed".
 *   compare_shots --halves BEFORE.exr AFTER.exr both|left|right
 * which halves of the picture (left and right of the middle column) the
 * change from BEFORE to AFTER touched: both, or the one named alone (the
 * other the same picture), as a stroke with and without symmetry does on a
 * head seen from the front.
 *   compare_shots --same A.exr B.exr WHAT
 * checks that two pictures are the same (as undo's check: exactly, or
 * within GL's nondeterminism): the still view after the level of detail
 * against the full model drawn whole.
 *   compare_shots --fill HEAD.exr BEFORE.exr FILL.exr
 * a fill light (FILL: the BEFORE picture with one) only adds light: a
 * quarter of the hair region or more lighter, next to no pixel darker.
 */
#include "../../common/image.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static float *load(const char *path, int *w, int *h)
{
    FILE *f = fopen(path, "rb");
    unsigned char *buf;
    long n;
    float *px = NULL;
    char err[256];
    if (!f) { fprintf(stderr, "%s: cannot open\n", path); return NULL; }
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n);
    if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n) { fclose(f); free(buf); return NULL; }
    fclose(f);
    if (image_decode_exr(buf, (size_t)n, &px, w, h, err, sizeof err)) { fprintf(stderr, "%s: %s\n", path, err); px = NULL; }
    free(buf);
    return px;
}

/* Mean absolute difference over RGB, and the fraction of pixels that
 * differ by more than 0.02 in some channel. */
static void diff(const float *a, const float *b, int n, double *mean, double *frac, int *identical)
{
    double s = 0;
    long changed = 0;
    int i, c;
    *identical = 1;
    for (i = 0; i < n; i++) {
        int ch = 0;
        for (c = 0; c < 3; c++) {
            float d = fabsf(a[4 * i + c] - b[4 * i + c]);
            if (d != 0) *identical = 0;
            s += d;
            if (d > 0.02f) ch = 1;
        }
        changed += ch;
    }
    *mean = s / (3.0 * n);
    *frac = (double)changed / n;
}

static int passed, failed;

static void check(int ok, const char *what, double m, double fr)
{
    printf("%s %s (mean difference %.5f, %.2f%% of pixels)\n", ok ? "ok  " : "FAIL", what, m, 100 * fr);
    if (ok) passed++;
    else failed++;
}

/* diff() over the columns [x0, x1): the mean difference and the fraction
 * of pixels that differ by more than 0.02 in some channel. */
static double changed_in(const float *a, const float *b, int w, int h, int x0, int x1, double *mean)
{
    double s = 0;
    long changed = 0;
    int x, y, c;
    for (y = 0; y < h; y++)
        for (x = x0; x < x1; x++) {
            int ch = 0;
            for (c = 0; c < 3; c++) {
                const float d = fabsf(a[4 * (y * w + x) + c] - b[4 * (y * w + x) + c]);
                s += d;
                if (d > 0.02f) ch = 1;
            }
            changed += ch;
        }
    *mean = s / (3.0 * (x1 - x0) * h);
    return (double)changed / ((double)(x1 - x0) * h);
}

static int halves(int argc, char **argv)
{
    float *a, *b;
    int wa, ha, wb, hb, want_l, want_r;
    double l, r, ml, mr;
    char what[200];
    if (argc != 5 || (strcmp(argv[4], "both") && strcmp(argv[4], "left") && strcmp(argv[4], "right"))) {
        fprintf(stderr, "usage: compare_shots --halves BEFORE.exr AFTER.exr both|left|right\n");
        return 2;
    }
    a = load(argv[2], &wa, &ha);
    b = load(argv[3], &wb, &hb);
    if (!a || !b || wa != wb || ha != hb) {
        printf("FAIL %s, %s: missing, unreadable or of other sizes\n0 passed, 1 failed\n", argv[2], argv[3]);
        return 1;
    }
    l = changed_in(a, b, wa, ha, 0, wa / 2, &ml);
    r = changed_in(a, b, wa, ha, wa / 2, wa, &mr);
    want_l = strcmp(argv[4], "right") != 0;
    want_r = strcmp(argv[4], "left") != 0;
    snprintf(what, sizeof what, "the left half %s", want_l ? "changes" : "stays");
    /* stays: nothing a viewer would see (the strands drawn in another order
     * may move a value by a rounding step) */
    check(want_l ? l > 0.002 : l < 0.0005 && ml < 1e-4, what, ml, l);
    snprintf(what, sizeof what, "the right half %s", want_r ? "changes" : "stays");
    check(want_r ? r > 0.002 : r < 0.0005 && mr < 1e-4, what, mr, r);
    printf("%d passed, %d failed\n", passed, failed);
    free(a);
    free(b);
    return failed ? 1 : 0;
}

/* FILL is BEFORE with a fill light turned on; HEAD the head alone. The
 * fill lights the head too, so the hair's own share is counted over the
 * hair region only (pixels where BEFORE differs from HEAD). */
static int fill_check(const char *head, const char *before, const char *fill)
{
    const char *path[3];
    float *img[3];
    int w[3], h[3], i, k, n, same;
    long darker = 0, hair = 0, hair_lighter = 0;
    double m, fr;
    path[0] = head;
    path[1] = before;
    path[2] = fill;
    for (k = 0; k < 3; k++) {
        img[k] = load(path[k], &w[k], &h[k]);
        if (!img[k] || w[k] != w[0] || h[k] != h[0]) {
            printf("FAIL %s: missing, unreadable or of another size\n0 passed, 1 failed\n", path[k]);
            return 1;
        }
    }
    n = w[0] * h[0];
    for (i = 0; i < n; i++) {
        float d = 0, in_hair = 0;
        int c;
        for (c = 0; c < 3; c++) {
            d += img[2][4 * i + c] - img[1][4 * i + c];
            in_hair = fmaxf(in_hair, fabsf(img[1][4 * i + c] - img[0][4 * i + c]));
        }
        darker += d < -0.02f;
        if (in_hair > 0.02f) {
            hair++;
            hair_lighter += d > 0.02f;
        }
    }
    diff(img[1], img[2], n, &m, &fr, &same);
    check(hair > 0 && hair_lighter > hair / 4, "the fill light lights a quarter of the hair or more", m, (double)hair_lighter / (double)(hair ? hair : 1));
    check(darker * 1000 < n, "the fill light darkens next to nothing", m, (double)darker / n);
    printf("%d passed, %d failed\n", passed, failed);
    for (k = 0; k < 3; k++) free(img[k]);
    return failed ? 1 : 0;
}

int main(int argc, char **argv)
{
    float *img[4];
    int w[4], h[4], i, n, same;
    double m, fr;
    char changes[160];
    if (argc > 1 && !strcmp(argv[1], "--halves")) return halves(argc, argv);
    if (argc == 5 && !strcmp(argv[1], "--fill")) return fill_check(argv[2], argv[3], argv[4]);
    if (argc == 5 && !strcmp(argv[1], "--same")) {
        for (i = 0; i < 2; i++) {
            img[i] = load(argv[i + 2], &w[i], &h[i]);
            if (!img[i] || w[i] != w[0] || h[i] != h[0]) {
                printf("FAIL %s: missing, unreadable or of another size\n0 passed, 1 failed\n", argv[i + 2]);
                return 1;
            }
        }
        diff(img[0], img[1], w[0] * h[0], &m, &fr, &same);
        snprintf(changes, sizeof changes, "%s (%s)", argv[4], same ? "exactly" : "within tolerance");
        check(same || (m < 2e-4 && fr < 0.001), changes, m, fr);
        printf("%d passed, %d failed\n", passed, failed);
        free(img[0]);
        free(img[1]);
        return failed ? 1 : 0;
    }
    if (argc != 5 && argc != 6) {
        fprintf(stderr, "usage: compare_shots HEAD.exr BEFORE.exr TWIST.exr UNDO.exr [WHAT] | --same A.exr B.exr WHAT | --fill HEAD.exr BEFORE.exr FILL.exr\n");
        return 2;
    }
    for (i = 0; i < 4; i++) {
        img[i] = load(argv[i + 1], &w[i], &h[i]);
        if (!img[i] || w[i] != w[0] || h[i] != h[0]) {
            printf("FAIL %s: missing, unreadable or of another size\n0 passed, 1 failed\n", argv[i + 1]);
            return 1;
        }
    }
    n = w[0] * h[0];
    diff(img[0], img[1], n, &m, &fr, &same);
    check(fr > 0.05, "hair region is not empty (before vs head alone)", m, fr);
    diff(img[1], img[2], n, &m, &fr, &same);
    snprintf(changes, sizeof changes, "%s changes the hair", argc == 6 ? argv[5] : "the twist");
    check(fr > 0.005 && m > 1e-3, changes, m, fr);
    diff(img[1], img[3], n, &m, &fr, &same);
    check(same || (m < 2e-4 && fr < 0.001), same ? "undo returns to the first picture exactly" : "undo returns to the first picture (within tolerance)", m, fr);
    printf("%d passed, %d failed\n", passed, failed);
    for (i = 0; i < 4; i++) free(img[i]);
    return failed ? 1 : 0;
}
