/*
 * Shading (paper §6): the anisotropic model of Kajiya and Kay (1989) per
 * strand vertex, computed in software as the paper does with OpenGL's
 * lighting off. With T the strand tangent, L the direction to a light and
 * E the direction to the eye (all unit; hair.h states the conventions):
 *
 *   diffuse  = Kd sin(T, L)                       = Kd sqrt(1 - (T.L)^2)
 *   specular = Ks cos(theta_L + theta_E - pi)^p
 *            = Ks (sqrt(1-(T.L)^2) sqrt(1-(T.E)^2) - (T.L)(T.E))^p
 *
 * The specular peaks on the mirror cone T.E = -T.L: a thin cylinder lit
 * from L reflects into the cone of directions making the same angle with
 * -T as L makes with T. (The sum (T.L)(T.E) + sin sin, cos(theta_L -
 * theta_E), peaks with the eye on the light's side instead: retro-
 * reflection, a highlight on every strand when the light is at the eye.)
 *
 * colour = base ambient + sum over the lights of color s (base diffuse +
 * specular), s the light's transmittance from its shadow maps (1 without).
 * The hair colour comes from the owner cluster (inherited from its
 * ancestors, else the desc's base colour) or from a colour map over scalp
 * space. The power p is an integer, raised by repeated squaring: no libm.
 */
#include "context.h"
#include "vec.h"

void hair_shade_desc_init(hair_shade_desc *d)
{
    uint32_t i;
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->eye[2] = 60.0f;
    d->ambient = 0.15f;
    d->diffuse = 0.75f;
    d->specular = 0.35f;
    d->shininess = 40;
    d->base_color[0] = 0.36f;
    d->base_color[1] = 0.22f;
    d->base_color[2] = 0.12f;
    d->light_count = 1;
    d->lights[0].dir[0] = 0.3f;
    d->lights[0].dir[1] = 0.8f;
    d->lights[0].dir[2] = 0.52f;
    for (i = 0; i < HAIR_MAX_LIGHTS; i++) d->lights[i].color[0] = d->lights[i].color[1] = d->lights[i].color[2] = 1.0f;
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
    uint32_t i;
    if (!d || d->struct_size != sizeof *d) return HAIR_E_ARGUMENT;
    if (!hair__finite_n(d->eye, 3) || !hair__finite_n(d->base_color, 3) || !hair__finite(d->ambient) || !hair__finite(d->diffuse) ||
        !hair__finite(d->specular) || d->shininess > 100000)
        return HAIR_E_ARGUMENT;
    if (d->light_count < 1 || d->light_count > HAIR_MAX_LIGHTS) return HAIR_E_ARGUMENT;
    for (i = 0; i < d->light_count; i++) {
        const hair_light *l = &d->lights[i];
        if (!hair__finite_n(l->dir, 3) || !(hair__dot3(l->dir, l->dir) > 0) || !hair__finite_n(l->color, 3)) return HAIR_E_ARGUMENT;
        if (l->color[0] < 0 || l->color[1] < 0 || l->color[2] < 0) return HAIR_E_ARGUMENT;
    }
    return HAIR_OK;
}

/* x^p for every vertex by repeated squaring, the same steps for all (x is
 * consumed). A value below 1e-18 is flushed to 0 after each step: on the
 * mirror cone most vertices' bases are small, and their powers would go
 * subnormal, which costs a hundred times a normal multiply on common CPUs;
 * what is flushed is below 1e-18 of the highlight, nothing a picture
 * shows. */
static void power(float *restrict x, float *restrict out, uint32_t n, uint32_t p)
{
    uint32_t j;
    for (j = 0; j < n; j++) out[j] = 1.0f;
    for (; p; p >>= 1) {
        if (p & 1u)
            for (j = 0; j < n; j++) {
                const float o = out[j] * x[j];
                out[j] = o < 1e-18f ? 0.0f : o;
            }
        for (j = 0; j < n; j++) {
            const float q = x[j] * x[j];
            x[j] = q < 1e-18f ? 0.0f : q;
        }
    }
}

/* A strand's positions out of their xyz triples and its tangents by
 * central differences along the polyline (one-sided at the ends), in
 * structure-of-arrays form so the per-vertex arithmetic (square roots and
 * divisions included) vectorises: strided reads would halve the vectors. */
typedef struct strand_frame {
    float px[HAIR_MAX_SEGMENTS + 1], py[HAIR_MAX_SEGMENTS + 1], pz[HAIR_MAX_SEGMENTS + 1];
    float tx[HAIR_MAX_SEGMENTS + 1], ty[HAIR_MAX_SEGMENTS + 1], tz[HAIR_MAX_SEGMENTS + 1];
} strand_frame;

static void strand_frame_of(const float *p, uint32_t vps, strand_frame *f)
{
    uint32_t j;
    for (j = 0; j < vps; j++) {
        f->px[j] = p[3 * j];
        f->py[j] = p[3 * j + 1];
        f->pz[j] = p[3 * j + 2];
    }
    f->tx[0] = f->px[1] - f->px[0];
    f->ty[0] = f->py[1] - f->py[0];
    f->tz[0] = f->pz[1] - f->pz[0];
    for (j = 1; j + 1 < vps; j++) {
        f->tx[j] = f->px[j + 1] - f->px[j - 1];
        f->ty[j] = f->py[j + 1] - f->py[j - 1];
        f->tz[j] = f->pz[j + 1] - f->pz[j - 1];
    }
    f->tx[vps - 1] = f->px[vps - 1] - f->px[vps - 2];
    f->ty[vps - 1] = f->py[vps - 1] - f->py[vps - 2];
    f->tz[vps - 1] = f->pz[vps - 1] - f->pz[vps - 2];
}

hair_result hair_shade(const hair_ctx *ctx, const hair_shade_desc *d, float *rgb, uint32_t rgb_floats)
{
    const uint32_t vps = ctx ? ctx->strands.segments + 1 : 0;
    strand_frame f;
    /* per vertex: the lights' diffuse and specular sums per channel, when
     * there is more than one light */
    float dr[HAIR_MAX_SEGMENTS + 1], dg[HAIR_MAX_SEGMENTS + 1], db[HAIR_MAX_SEGMENTS + 1];
    float sr[HAIR_MAX_SEGMENTS + 1], sg[HAIR_MAX_SEGMENTS + 1], sb[HAIR_MAX_SEGMENTS + 1];
    float dif[HAIR_MAX_SEGMENTS + 1], sp[HAIR_MAX_SEGMENTS + 1], pw[HAIR_MAX_SEGMENTS + 1];
    float ones[HAIR_MAX_SEGMENTS + 1]; /* the transmittance of an unshadowed light */
    float L[HAIR_MAX_LIGHTS][3];
    uint32_t i, j, k;
    if (!ctx || !rgb || check_desc(d)) return HAIR_E_ARGUMENT;
    if ((uint64_t)ctx->owned * vps * 3 > rgb_floats) return HAIR_E_CAPACITY;
    for (k = 0; k < d->light_count; k++) {
        memcpy(L[k], d->lights[k].dir, sizeof L[k]);
        hair__normalize3(L[k]);
    }
    for (j = 0; j < vps; j++) ones[j] = 1.0f;
    for (i = 0; i < ctx->owned; i++) {
        const float *p = ctx->positions + (size_t)i * vps * 3;
        float *out = rgb + (size_t)i * vps * 3, base[3];
        strand_color(ctx, d, i, base);
        strand_frame_of(p, vps, &f);
        for (k = 0; k < d->light_count; k++) {
            const hair_light *l = &d->lights[k];
            const float *tr = l->transmittance ? l->transmittance + (size_t)i * vps : ones;
            const float lx = L[k][0], ly = L[k][1], lz = L[k][2], kd = d->diffuse, ks = d->specular, am = d->ambient;
            const float cr = l->color[0], cg = l->color[1], cb = l->color[2];
            /* one loop for everything of a vertex (each light computes T.E
             * again: that is cheaper than a pass more over the strand) */
            for (j = 0; j < vps; j++) {
                const float tx = f.tx[j], ty = f.ty[j], tz = f.tz[j];
                const float ex = d->eye[0] - f.px[j], ey = d->eye[1] - f.py[j], ez = d->eye[2] - f.pz[j];
                /* the tiny term keeps a zero-length tangent finite without a branch */
                const float it = 1.0f / sqrtf(tx * tx + ty * ty + tz * tz + 1e-30f), ie = 1.0f / sqrtf(ex * ex + ey * ey + ez * ez + 1e-30f);
                const float cl = (tx * lx + ty * ly + tz * lz) * it, ce = (tx * ex + ty * ey + tz * ez) * it * ie;
                float sl = 1.0f - cl * cl, se = 1.0f - ce * ce, m;
                sl = sqrtf(sl > 0 ? sl : 0.0f);
                se = sqrtf(se > 0 ? se : 0.0f);
                m = sl * se - cl * ce; /* cos(theta_L + theta_E - pi): 1 on the mirror cone */
                dif[j] = kd * sl * tr[j];
                sp[j] = m > 0 ? m : 0.0f;
            }
            power(sp, pw, vps, d->shininess);
            /* the first light starts the sums, the last writes the colours;
             * the same operations in the same order however many there are */
            if (k + 1 == d->light_count && k == 0)
                for (j = 0; j < vps; j++) {
                    const float spec = ks * pw[j] * tr[j];
                    out[3 * j] = base[0] * (am + cr * dif[j]) + cr * spec;
                    out[3 * j + 1] = base[1] * (am + cg * dif[j]) + cg * spec;
                    out[3 * j + 2] = base[2] * (am + cb * dif[j]) + cb * spec;
                }
            else if (k + 1 == d->light_count)
                for (j = 0; j < vps; j++) {
                    const float spec = ks * pw[j] * tr[j];
                    out[3 * j] = base[0] * (am + (dr[j] + cr * dif[j])) + (sr[j] + cr * spec);
                    out[3 * j + 1] = base[1] * (am + (dg[j] + cg * dif[j])) + (sg[j] + cg * spec);
                    out[3 * j + 2] = base[2] * (am + (db[j] + cb * dif[j])) + (sb[j] + cb * spec);
                }
            else if (k == 0)
                for (j = 0; j < vps; j++) {
                    const float spec = ks * pw[j] * tr[j];
                    dr[j] = cr * dif[j];
                    dg[j] = cg * dif[j];
                    db[j] = cb * dif[j];
                    sr[j] = cr * spec;
                    sg[j] = cg * spec;
                    sb[j] = cb * spec;
                }
            else
                for (j = 0; j < vps; j++) {
                    const float spec = ks * pw[j] * tr[j];
                    dr[j] += cr * dif[j];
                    dg[j] += cg * dif[j];
                    db[j] += cb * dif[j];
                    sr[j] += cr * spec;
                    sg[j] += cg * spec;
                    sb[j] += cb * spec;
                }
        }
    }
    return HAIR_OK;
}
