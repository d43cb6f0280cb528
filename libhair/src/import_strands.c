/*
 * The collector the reference-strand readers share (paper §7: strands to
 * model a style against): one point at a time in file coordinates, turned
 * to the desc's up axis and units and checked; in the counting pass
 * (out NULL) it validates, counts and boxes, in the filling pass it writes
 * the caller's arrays. No context: imports fill caller memory only.
 */
#include "import.h"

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
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "%s %u: strand %u point %u is not finite", where, at, m->info.strands, m->strand_points);
    if (m->info.points == 0xFFFFFFFFu) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "%s %u: more than 2^32 points", where, at);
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
        if (!hair__finite(v[c])) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "%s %u: strand %u point %u overflows when scaled", where, at, m->info.strands, m->strand_points);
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

