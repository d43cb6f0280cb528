/*
 * Imports of hair made by other tools, as reference strands in caller
 * memory: format detection, the desc (units, up axis), and the two passes
 * over the file (validate and count, then fill) through the TressFX
 * (import_tfx.c), cyHair (import_hair.c) or USC-HairSalon (import_usc.c)
 * reader, which hand their points to the shared collector
 * (import_strands.c). No paper section: the strands are references to
 * model a style against (§7).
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

int32_t hair_import_detect(const void *buf, size_t len)
{
    const unsigned char *p = (const unsigned char *)buf;
    if (!p) return 0;
    if (len >= 4 && !memcmp(p, "HAIR", 4)) return HAIR_FORMAT_HAIR;
    if (len >= 8 && p[0] == 0x89 && p[1] == 'H' && p[2] == 'M' && p[3] == 'D') return HAIR_FORMAT_MODEL;
    if (hair__tfx_signature(p, len)) return HAIR_FORMAT_TFX;
    if (hair__usc_detect(p, len)) return HAIR_FORMAT_USC;
    return 0;
}

static hair_result run(hair__imp *m)
{
    if (m->d.format == HAIR_FORMAT_TFX) return hair__import_tfx(m);
    if (m->d.format == HAIR_FORMAT_USC) return hair__import_usc(m);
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
    if (!buf) return hair__fail(m->msg, m->msg_cap, HAIR_E_ARGUMENT, "import: buffer is NULL");
    if (desc) {
        if (desc->struct_size < 8) return hair__fail(m->msg, m->msg_cap, HAIR_E_ARGUMENT, "import: desc is not initialised (hair_import_desc_init)");
        memcpy(&m->d, desc, desc->struct_size < sizeof m->d ? desc->struct_size : sizeof m->d);
        m->d.struct_size = (uint32_t)sizeof m->d;
    }
    if (!hair__finite(m->d.scale) || !(m->d.scale > 0) || m->d.scale > 1e6f)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_ARGUMENT, "import: scale = %g must be in (0, 1e6]", (double)m->d.scale);
    if (m->d.up_axis != HAIR_UP_Y && m->d.up_axis != HAIR_UP_Z)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_ARGUMENT, "import: up_axis = %d is not HAIR_UP_Y or HAIR_UP_Z", (int)m->d.up_axis);
    if (!m->d.format) m->d.format = hair_import_detect(buf, len);
    if (m->d.format != HAIR_FORMAT_TFX && m->d.format != HAIR_FORMAT_HAIR && m->d.format != HAIR_FORMAT_USC) {
        if (m->d.format == HAIR_FORMAT_MODEL) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "import: offset 0: a libhair model file, not strands (load it with hair_model_load)");
        if (desc && desc->format)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_ARGUMENT, "import: format = %d is not HAIR_FORMAT_TFX, HAIR_FORMAT_HAIR or HAIR_FORMAT_USC", (int)desc->format);
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "import: offset 0: neither TressFX (.tfx), cyHair (.hair) nor USC-HairSalon (.data) data");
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
    if (!out || out->struct_size < sizeof *out || !out->positions || !out->first_point)
        return hair__fail(message, message_cap, HAIR_E_ARGUMENT,
                          "hair_import: out is NULL, not initialised (hair_ref_strands_init) or lacks positions / first_point");
    r = probe(buf, len, desc, &m, message, message_cap);
    if (r) return r;
    counted = m.info;
    out->strand_count = counted.strands;
    out->point_count = counted.points;
    if (counted.strands > out->strands_cap || counted.points > out->points_cap)
        return hair__fail(message, message_cap, HAIR_E_CAPACITY, "hair_import: %u strands and %u points do not fit strands_cap = %u, points_cap = %u",
                          counted.strands, counted.points, out->strands_cap, out->points_cap);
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
