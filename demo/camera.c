/*
 * The demo's orbit camera: yaw/pitch/distance around a target, the GL
 * matrices, picking rays and the pixel-sized world vectors a drag moves by.
 */
#include "app.h"

#include <math.h>
#include <string.h>

void camera_init(camera *c)
{
    memset(c, 0, sizeof *c);
    c->yaw = 0.5f;
    c->pitch = 0.15f;
    c->dist = 58.0f;
    c->target[1] = -5.0f;
    c->fov_y = 0.785f;
}

void camera_eye(const camera *c, float eye[3])
{
    eye[0] = c->target[0] + c->dist * cosf(c->pitch) * sinf(c->yaw);
    eye[1] = c->target[1] + c->dist * sinf(c->pitch);
    eye[2] = c->target[2] + c->dist * cosf(c->pitch) * cosf(c->yaw);
}

static void basis(const camera *c, float f[3], float r[3], float u[3])
{
    float eye[3], n;
    camera_eye(c, eye);
    f[0] = c->target[0] - eye[0];
    f[1] = c->target[1] - eye[1];
    f[2] = c->target[2] - eye[2];
    n = sqrtf(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    f[0] /= n; f[1] /= n; f[2] /= n;
    /* r = f x (0,1,0) */
    r[0] = -f[2]; r[1] = 0; r[2] = f[0];
    n = sqrtf(r[0] * r[0] + r[2] * r[2]);
    if (n < 1e-6f) { r[0] = 1; r[2] = 0; n = 1; }
    r[0] /= n; r[2] /= n;
    /* u = r x f */
    u[0] = r[1] * f[2] - r[2] * f[1];
    u[1] = r[2] * f[0] - r[0] * f[2];
    u[2] = r[0] * f[1] - r[1] * f[0];
}

void camera_matrices(const camera *c, int w, int h, float proj[16], float view[16])
{
    float f[3], r[3], u[3], eye[3];
    float aspect = h > 0 ? (float)w / (float)h : 1.0f;
    float zn = 1.0f, zf = 500.0f, t = 1.0f / tanf(c->fov_y * 0.5f);
    basis(c, f, r, u);
    camera_eye(c, eye);
    memset(proj, 0, 16 * sizeof(float));
    proj[0] = t / aspect;
    proj[5] = t;
    proj[10] = (zf + zn) / (zn - zf);
    proj[11] = -1;
    proj[14] = 2 * zf * zn / (zn - zf);
    memset(view, 0, 16 * sizeof(float));
    view[0] = r[0]; view[4] = r[1]; view[8] = r[2];
    view[1] = u[0]; view[5] = u[1]; view[9] = u[2];
    view[2] = -f[0]; view[6] = -f[1]; view[10] = -f[2];
    view[12] = -(r[0] * eye[0] + r[1] * eye[1] + r[2] * eye[2]);
    view[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    view[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
    view[15] = 1;
}

void camera_ray(const camera *c, int w, int h, float px, float py, float org[3], float dir[3])
{
    float f[3], r[3], u[3], n;
    float aspect = h > 0 ? (float)w / (float)h : 1.0f, t = tanf(c->fov_y * 0.5f);
    float x = (2.0f * px / (float)w - 1.0f) * t * aspect, y = (1.0f - 2.0f * py / (float)h) * t;
    int i;
    basis(c, f, r, u);
    camera_eye(c, org);
    for (i = 0; i < 3; i++) dir[i] = f[i] + x * r[i] + y * u[i];
    n = sqrtf(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    for (i = 0; i < 3; i++) dir[i] /= n;
}

void camera_pixel_axes(const camera *c, int w, int h, const float p[3], float right[3], float up[3])
{
    float f[3], r[3], u[3], eye[3], depth, s;
    int i;
    (void)w;
    basis(c, f, r, u);
    camera_eye(c, eye);
    depth = (p[0] - eye[0]) * f[0] + (p[1] - eye[1]) * f[1] + (p[2] - eye[2]) * f[2];
    if (depth < 1.0f) depth = 1.0f;
    s = 2.0f * depth * tanf(c->fov_y * 0.5f) / (float)(h > 0 ? h : 1);
    for (i = 0; i < 3; i++) {
        right[i] = r[i] * s;
        up[i] = u[i] * s;
    }
}

void camera_orbit(camera *c, float dx, float dy)
{
    c->yaw -= dx * 0.01f;
    c->pitch += dy * 0.01f;
    if (c->pitch > 1.5f) c->pitch = 1.5f;
    if (c->pitch < -1.5f) c->pitch = -1.5f;
}

void camera_pan(camera *c, int w, int h, float dx, float dy)
{
    float r[3], u[3];
    int i;
    camera_pixel_axes(c, w, h, c->target, r, u);
    for (i = 0; i < 3; i++) c->target[i] += -dx * r[i] + dy * u[i];
}

void camera_zoom(camera *c, float steps)
{
    c->dist *= powf(0.9f, steps);
    if (c->dist < 5) c->dist = 5;
    if (c->dist > 400) c->dist = 400;
}

void camera_to_hair(const camera *c, hair_camera *out)
{
    hair_camera_init(out);
    camera_eye(c, out->eye);
    memcpy(out->target, c->target, sizeof out->target);
    out->fov_y = c->fov_y;
}

/* Window position of p in a w x h view; 0 when p is behind the eye. */
int camera_project(const camera *c, int w, int h, const float p[3], float *px, float *py)
{
    float proj[16], view[16], e[4], q[4];
    int i;
    camera_matrices(c, w, h, proj, view);
    for (i = 0; i < 4; i++) e[i] = view[i] * p[0] + view[4 + i] * p[1] + view[8 + i] * p[2] + view[12 + i];
    for (i = 0; i < 4; i++) q[i] = proj[i] * e[0] + proj[4 + i] * e[1] + proj[8 + i] * e[2] + proj[12 + i] * e[3];
    if (q[3] <= 1e-6f) return 0;
    *px = (q[0] / q[3] * 0.5f + 0.5f) * (float)w;
    *py = (0.5f - q[1] / q[3] * 0.5f) * (float)h;
    return 1;
}

/* The views an artist jumps to: the head seen from the front (+z), a side,
 * the back, or from above, at the same distance and target. */
void camera_preset(camera *c, int which)
{
    static const float yaw[] = {0.0f, 1.5707963f, 3.1415927f, -1.5707963f, 0.0f};
    if (which < 0 || which > CAMERA_TOP) return;
    c->yaw = yaw[which];
    c->pitch = which == CAMERA_TOP ? 1.5f : 0.0f;
}

/* Turns to look at a sphere (centre, radius) from where the camera is,
 * near enough that it fills about two thirds of the view's height. */
void camera_frame(camera *c, const float center[3], float radius)
{
    float d = radius / sinf(0.5f * c->fov_y) * 1.5f;
    memcpy(c->target, center, sizeof c->target);
    if (d < 5) d = 5;
    if (d > 400) d = 400;
    c->dist = d;
}
