/*
 * Imports of hair made by other tools, as reference strands in caller
 * memory: format detection, units and up axis, the bounding box and
 * counts, and the two passes (validate and count, then fill) shared by the
 * TressFX (import_tfx.c) and cyHair (import_hair.c) readers. No paper
 * section: the strands are references to model a style against (§7).
 */
#include "import.h"

void hair_import_desc_init(hair_import_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->scale = 1.0f;
    d->up_axis = HAIR_UP_Y;
}

void hair_import_info_init(hair_import_info *info)
{
    if (!info) return;
    memset(info, 0, sizeof *info);
    info->struct_size = (uint32_t)sizeof *info;
}

void hair_ref_strands_init(hair_ref_strands *s)
{
    if (!s) return;
    memset(s, 0, sizeof *s);
    s->struct_size = (uint32_t)sizeof *s;
}

static int starts_with(const unsigned char *p, size_t len, const char *s)
{
    size_t i;
    for (i = 0; s[i]; i++)
        if (i >= len || p[i] != (unsigned char)s[i]) return 0;
    return 1;
}

int32_t hair_import_detect(const void *buf, size_t len)
{
    const unsigned char *p = (const unsigned char *)buf;
    size_t i = 0;
    float v;
    if (!p) return 0;
    if (starts_with(p, len, "HAIR")) return HAIR_FORMAT_HAIR;
    if (len >= 8 && p[0] == 0x89 && p[1] == 'H' && p[2] == 'M' && p[3] == 'D') return HAIR_FORMAT_MODEL;
    while (i < len && (p[i] == ' ' || p[i] == '\t' || p[i] == '\r' || p[i] == '\n')) i++;
    if (starts_with(p + i, len - i, "version")) return HAIR_FORMAT_TFX;
    if (len >= 4) {
        v = hair__get_f32(p);
        if (v == 3.0f || v == 4.0f) return HAIR_FORMAT_TFX;
    }
    return 0;
}

hair_result hair__imp_fail(hair__imp *m, const char *fmt, ...)
{
    va_list ap;
    if (!m->msg || !m->msg_cap) return HAIR_E_FORMAT;
    va_start(ap, fmt);
    hair__format(m->msg, m->msg_cap, fmt, ap);
    va_end(ap);
    return HAIR_E_FORMAT;
}

void hair__imp_strand_begin(hair__imp *m)
{
    m->strand_points = 0;
    m->strand_length = 0;
    if (m->out) m->out->first_point[m->info.strands] = m->info.points;
}

hair_result hair__imp_point(hair__imp *m, float x, float y, float z, const float *rgb, const char *where, uint32_t at)
{
    float v[3];
    uint32_t c;
    if (!hair__finite(x) || !hair__finite(y) || !hair__finite(z))
        return hair__imp_fail(m, "%s %u: strand %u point %u is not finite", where, at, m->info.strands, m->strand_points);
    if (m->info.points == 0xFFFFFFFFu) return hair__imp_fail(m, "%s %u: more than 2^32 points", where, at);
    if (m->d.up_axis == HAIR_UP_Z) {
        v[0] = x;
        v[1] = z;
        v[2] = -y;
    } else {
        v[0] = x;
        v[1] = y;
        v[2] = z;
    }
    for (c = 0; c < 3; c++) {
        v[c] *= m->d.scale;
        if (!hair__finite(v[c])) return hair__imp_fail(m, "%s %u: strand %u point %u overflows when scaled", where, at, m->info.strands, m->strand_points);
    }
    if (m->strand_points) {
        double dx = (double)v[0] - m->prev[0], dy = (double)v[1] - m->prev[1], dz = (double)v[2] - m->prev[2];
        m->strand_length += (double)sqrtf((float)(dx * dx + dy * dy + dz * dz));
    }
    memcpy(m->prev, v, sizeof v);
    if (!m->out) {
        for (c = 0; c < 3; c++) {
            if (!m->info.points || v[c] < m->info.box_min[c]) m->info.box_min[c] = v[c];
            if (!m->info.points || v[c] > m->info.box_max[c]) m->info.box_max[c] = v[c];
        }
    } else {
        memcpy(m->out->positions + 3 * (size_t)m->info.points, v, sizeof v);
        if (m->out->colors) {
            float *o = m->out->colors + 3 * (size_t)m->info.points;
            if (rgb) memcpy(o, rgb, 3 * sizeof(float));
            else o[0] = o[1] = o[2] = 0;
        }
    }
    m->info.points++;
    m->strand_points++;
    return HAIR_OK;
}

void hair__imp_strand_end(hair__imp *m, const float *uv)
{
    hair_import_info *in = &m->info;
    if (!in->strands || m->strand_points < in->min_points) in->min_points = m->strand_points;
    if (m->strand_points > in->max_points) in->max_points = m->strand_points;
    if (m->strand_length <= m->zero_length) in->zero_length_strands++;
    if (m->out && m->out->strand_uv) {
        float *o = m->out->strand_uv + 2 * (size_t)in->strands;
        if (uv) memcpy(o, uv, 2 * sizeof(float));
        else o[0] = o[1] = 0;
    }
    in->strands++;
    if (m->out) m->out->first_point[in->strands] = in->points;
}

static hair_result run(hair__imp *m)
{
    if (m->d.format == HAIR_FORMAT_TFX) return hair__import_tfx(m);
    return hair__import_hair(m);
}

static double box_diagonal(const hair_import_info *in)
{
    double dx = (double)in->box_max[0] - in->box_min[0], dy = (double)in->box_max[1] - in->box_min[1],
           dz = (double)in->box_max[2] - in->box_min[2];
    return (double)sqrtf((float)(dx * dx + dy * dy + dz * dz));
}

/* The counting pass: validates everything, counts, boxes. */
static hair_result probe(const void *buf, size_t len, const hair_import_desc *desc, hair__imp *m, char *message, size_t message_cap)
{
    hair_result r;
    memset(m, 0, sizeof *m);
    m->p = (const unsigned char *)buf;
    m->len = len;
    m->msg = message;
    m->msg_cap = message_cap;
    if (message && message_cap) message[0] = '\0';
    hair_import_desc_init(&m->d);
    hair_import_info_init(&m->info);
    if (!buf) {
        if (message && message_cap) hair__imp_fail(m, "import: buffer is NULL");
        return HAIR_E_ARGUMENT;
    }
    if (desc) {
        if (desc->struct_size < 8) {
            hair__imp_fail(m, "import: desc is not initialised (hair_import_desc_init)");
            return HAIR_E_ARGUMENT;
        }
        memcpy(&m->d, desc, desc->struct_size < sizeof m->d ? desc->struct_size : sizeof m->d);
        m->d.struct_size = (uint32_t)sizeof m->d;
    }
    if (!hair__finite(m->d.scale) || !(m->d.scale > 0) || m->d.scale > 1e6f) {
        hair__imp_fail(m, "import: scale = %g must be in (0, 1e6]", (double)m->d.scale);
        return HAIR_E_ARGUMENT;
    }
    if (m->d.up_axis != HAIR_UP_Y && m->d.up_axis != HAIR_UP_Z) {
        hair__imp_fail(m, "import: up_axis = %d is not HAIR_UP_Y or HAIR_UP_Z", (int)m->d.up_axis);
        return HAIR_E_ARGUMENT;
    }
    if (!m->d.format) m->d.format = hair_import_detect(buf, len);
    if (m->d.format != HAIR_FORMAT_TFX && m->d.format != HAIR_FORMAT_HAIR) {
        if (m->d.format == HAIR_FORMAT_MODEL) return hair__imp_fail(m, "import: offset 0: a libhair model file, not strands (load it with hair_model_load)");
        if (desc && desc->format) {
            hair__imp_fail(m, "import: format = %d is not HAIR_FORMAT_TFX or HAIR_FORMAT_HAIR", (int)desc->format);
            return HAIR_E_ARGUMENT;
        }
        return hair__imp_fail(m, "import: offset 0: neither TressFX (.tfx) nor cyHair (.hair) data");
    }
    m->info.format = m->d.format;
    if ((r = run(m)) != HAIR_OK) return r;
    /* again with the zero-length threshold the box gives */
    {
        hair_import_info first = m->info;
        m->zero_length = 2e-4 * box_diagonal(&first);
        memset(&m->info, 0, sizeof m->info);
        m->info.struct_size = (uint32_t)sizeof m->info;
        m->info.format = first.format;
        if ((r = run(m)) != HAIR_OK) return r;
        memcpy(m->info.box_min, first.box_min, sizeof first.box_min);
        memcpy(m->info.box_max, first.box_max, sizeof first.box_max);
    }
    return HAIR_OK;
}

hair_result hair_import_probe(const void *buf, size_t len, const hair_import_desc *desc, hair_import_info *info, char *message,
                              size_t message_cap)
{
    hair__imp m;
    hair_result r = probe(buf, len, desc, &m, message, message_cap);
    if (r == HAIR_OK && info) *info = m.info;
    return r;
}

hair_result hair_import(const void *buf, size_t len, const hair_import_desc *desc, hair_ref_strands *out, hair_import_info *info,
                        char *message, size_t message_cap)
{
    hair__imp m;
    hair_import_info counted;
    hair_result r;
    if (!out || out->struct_size < sizeof *out || !out->positions || !out->first_point) {
        if (message && message_cap) {
            hair__imp tmp;
            memset(&tmp, 0, sizeof tmp);
            tmp.msg = message;
            tmp.msg_cap = message_cap;
            hair__imp_fail(&tmp, "hair_import: out is NULL, not initialised (hair_ref_strands_init) or lacks positions / first_point");
        }
        return HAIR_E_ARGUMENT;
    }
    r = probe(buf, len, desc, &m, message, message_cap);
    if (r) return r;
    counted = m.info;
    out->strand_count = counted.strands;
    out->point_count = counted.points;
    if (counted.strands > out->strands_cap || counted.points > out->points_cap) {
        if (message && message_cap)
            hair__imp_fail(&m, "hair_import: %u strands and %u points do not fit strands_cap = %u, points_cap = %u", counted.strands, counted.points,
                           out->strands_cap, out->points_cap);
        return HAIR_E_CAPACITY;
    }
    /* the filling pass reads what the counting pass validated */
    m.out = out;
    memset(&m.info, 0, sizeof m.info);
    m.info.struct_size = (uint32_t)sizeof m.info;
    m.info.format = counted.format;
    out->first_point[0] = 0;
    r = run(&m);
    if (r) return r; /* cannot happen: the same bytes passed */
    if (info) *info = counted;
    if (message && message_cap) message[0] = '\0';
    return HAIR_OK;
}
