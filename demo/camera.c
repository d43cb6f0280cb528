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
