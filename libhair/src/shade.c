/*
 * Shading (paper §6): the anisotropic model of Kajiya and Kay (1989) per
 * strand vertex, computed in software as the paper does with OpenGL's
 * lighting off. With T the strand tangent, L the direction to the light
 * and E the direction to the eye:
 *
 *   diffuse  = Kd sin(T, L)                      = Kd sqrt(1 - (T.L)^2)
 *   specular = Ks (cos(T,L) cos(T,E) + sin(T,L) sin(T,E))^p
 *            = Ks ((T.L)(T.E) + sqrt(1-(T.L)^2) sqrt(1-(T.E)^2))^p
 *
 * colour = base (ambient + diffuse s) + light specular s, s the
 * transmittance from the shadow pass (1 without shadows). The hair colour
 * comes from the owner cluster (inherited from its ancestors, else the
 * desc's base colour) or from a colour map over scalp space. The power p is
 * an integer, raised by repeated squaring: no libm.
 */
#include "context.h"
#include "vec.h"

void hair_shade_desc_init(hair_shade_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->eye[2] = 60.0f;
    d->light_dir[0] = 0.3f;
    d->light_dir[1] = 0.8f;
    d->light_dir[2] = 0.52f;
    d->light_color[0] = d->light_color[1] = d->light_color[2] = 1.0f;
    d->ambient = 0.15f;
    d->diffuse = 0.75f;
    d->specular = 0.35f;
    d->shininess = 40;
    d->base_color[0] = 0.36f;
    d->base_color[1] = 0.22f;
    d->base_color[2] = 0.12f;
}

/* The colour of output strand i: the colour map at its root, else the
 * nearest coloured cluster on the way up from its owner, else base. */
static void strand_color(const hair_ctx *ctx, const hair_shade_desc *d, uint32_t i, float rgb[3])
{
    uint32_t s = ctx->out_owner[i];
    if (d->color_map && d->color_map_width && d->color_map_height) {
        const uint32_t j = ctx->out_sample[i], w = d->color_map_width, h = d->color_map_height;
        float u = ctx->sample_uv[2 * j] * (float)(w - 1), v = ctx->sample_uv[2 * j + 1] * (float)(h - 1), fu, fv;
        uint32_t x = (uint32_t)u, y = (uint32_t)v, c;
        if (x > w - 2) x = w > 1 ? w - 2 : 0;
        if (y > h - 2) y = h > 1 ? h - 2 : 0;
        fu = u - (float)x;
        fv = v - (float)y;
        for (c = 0; c < 3; c++) {
            const float *m = d->color_map;
            uint32_t x1 = w > 1 ? x + 1 : x, y1 = h > 1 ? y + 1 : y;
            float a = m[3 * (y * w + x) + c] + fu * (m[3 * (y * w + x1) + c] - m[3 * (y * w + x) + c]);
            float b = m[3 * (y1 * w + x) + c] + fu * (m[3 * (y1 * w + x1) + c] - m[3 * (y1 * w + x) + c]);
            rgb[c] = a + fv * (b - a);
        }
        return;
    }
    while (s != HAIR__NONE) {
        const hair__node *nd = &ctx->nodes[s];
        if (nd->has_color) {
            memcpy(rgb, nd->color, 3 * sizeof(float));
            return;
        }
        s = nd->parent;
    }
    memcpy(rgb, d->base_color, 3 * sizeof(float));
}

static hair_result check_desc(const hair_shade_desc *d)
{
    if (!d || d->struct_size != sizeof *d) return HAIR_E_ARGUMENT;
    if (!hair__finite_n(d->eye, 3) || !hair__finite_n(d->light_dir, 3) || !hair__finite_n(d->light_color, 3) ||
        !hair__finite_n(d->base_color, 3) || !hair__finite(d->ambient) || !hair__finite(d->diffuse) || !hair__finite(d->specular))
        return HAIR_E_ARGUMENT;
    if (!(hair__dot3(d->light_dir, d->light_dir) > 0) || d->shininess > 100000) return HAIR_E_ARGUMENT;
    return HAIR_OK;
}

hair_result hair_shade(const hair_ctx *ctx, const hair_shade_desc *d, const float *transmittance, float *rgb, uint32_t rgb_floats)
{
    const uint32_t vps = ctx ? ctx->strands.segments + 1 : 0;
    /* one strand at a time in structure-of-arrays form, so the per-vertex
     * arithmetic (square roots and divisions included) vectorises */
    float px[HAIR_MAX_SEGMENTS + 1], py[HAIR_MAX_SEGMENTS + 1], pz[HAIR_MAX_SEGMENTS + 1];
    float tl[HAIR_MAX_SEGMENTS + 1], te[HAIR_MAX_SEGMENTS + 1], sh[HAIR_MAX_SEGMENTS + 1]; /* scratch */
    float dif[HAIR_MAX_SEGMENTS + 1], spc[HAIR_MAX_SEGMENTS + 1];
    float L[3];
    uint32_t i, j;
    if (!ctx || !rgb || check_desc(d)) return HAIR_E_ARGUMENT;
    if ((uint64_t)ctx->owned * vps * 3 > rgb_floats) return HAIR_E_CAPACITY;
    memcpy(L, d->light_dir, sizeof L);
    hair__normalize3(L);
    for (i = 0; i < ctx->owned; i++) {
        const float *p = ctx->positions + (size_t)i * vps * 3;
        float *out = rgb + (size_t)i * vps * 3, base[3];
        uint32_t bit;
        strand_color(ctx, d, i, base);
        for (j = 0; j < vps; j++) {
            px[j] = p[3 * j];
            py[j] = p[3 * j + 1];
            pz[j] = p[3 * j + 2];
            sh[j] = transmittance ? transmittance[(size_t)i * vps + j] : 1.0f;
        }
        /* tangents by central differences along the polyline (one-sided at
         * the ends), kept in tl/te until the cosines replace them */
        dif[0] = px[1] - px[0];
        tl[0] = py[1] - py[0];
        te[0] = pz[1] - pz[0];
        for (j = 1; j + 1 < vps; j++) {
            dif[j] = px[j + 1] - px[j - 1];
            tl[j] = py[j + 1] - py[j - 1];
            te[j] = pz[j + 1] - pz[j - 1];
        }
        dif[vps - 1] = px[vps - 1] - px[vps - 2];
        tl[vps - 1] = py[vps - 1] - py[vps - 2];
        te[vps - 1] = pz[vps - 1] - pz[vps - 2];
        for (j = 0; j < vps; j++) {
            float tx = dif[j], ty = tl[j], tz = te[j];
            float ex = d->eye[0] - px[j], ey = d->eye[1] - py[j], ez = d->eye[2] - pz[j];
            /* the tiny term keeps a zero-length tangent finite without a branch */
            float it = 1.0f / sqrtf(tx * tx + ty * ty + tz * tz + 1e-30f), ie = 1.0f / sqrtf(ex * ex + ey * ey + ez * ez + 1e-30f);
            float cl = (tx * L[0] + ty * L[1] + tz * L[2]) * it;
            float ce = (tx * ex + ty * ey + tz * ez) * it * ie;
            float sl = 1.0f - cl * cl, se = 1.0f - ce * ce, sp;
            sl = sqrtf(sl > 0 ? sl : 0.0f);
            se = sqrtf(se > 0 ? se : 0.0f);
            sp = cl * ce + sl * se;
            dif[j] = d->diffuse * sl;
            spc[j] = sp > 0 ? sp : 0.0f;
        }
        /* spc^p by repeated squaring, the same steps for every vertex */
        for (j = 0; j < vps; j++) te[j] = 1.0f;
        for (bit = d->shininess; bit; bit >>= 1) {
            if (bit & 1u)
                for (j = 0; j < vps; j++) te[j] *= spc[j];
            for (j = 0; j < vps; j++) spc[j] *= spc[j];
        }
        for (j = 0; j < vps; j++) {
            float s = sh[j], spec = d->specular * te[j] * s, diff = d->ambient + dif[j] * s;
            out[3 * j] = base[0] * diff + d->light_color[0] * spec;
            out[3 * j + 1] = base[1] * diff + d->light_color[1] * spec;
            out[3 * j + 2] = base[2] * diff + d->light_color[2] * spec;
        }
    }
    return HAIR_OK;
}
