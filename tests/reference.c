/*
 * References the tests compare libhair against, computed here in double
 * precision from the paper's definitions: a contour's R(theta) and polar
 * coordinates (§4.1, §4.2), and the turn of a frame away from parallel
 * transport (rotation-minimizing frames, §4.1).
 */
#include "test.h"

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
