/*
 * The fit's error report: every input strand against the strand the fitted
 * model regenerates for it (the context's strand buffer after one update),
 * both resampled by arc length to the input strand's vertex count, so that
 * strands of other vertex counts and spacings compare point for point. Per
 * strand the mean, 95th percentile and largest of its vertex distances; per
 * cluster and for the whole the mean and 95th percentile of its strands'
 * means and the largest distance of any, absolute (cm) and relative to the
 * mean strand length.
 */
#include "fit.h"

static float polyline_length(const float *p, uint32_t n)
{
    float len = 0;
    uint32_t j;
    for (j = 0; j + 1 < n; j++) len += sqrtf(hair__dist2(p + 3 * j, p + 3 * j + 3));
    return len;
}

/* The vertex distances of one strand into d (n of them, n = the input's
 * vertex count); returns n. */
static uint32_t distances(const hair_fit_job *f, const hair__fit_strand *st, const float *regen, uint32_t vps, float *d)
{
    hair__fit_line in = hair__fit_line_of(f, st->input), g;
    const uint32_t n = in.n;
    const float glen = polyline_length(regen, vps);
    uint32_t k, s0 = 0, s1 = 0;
    float a0 = 0, a1 = 0;
    g.p = regen;
    g.n = vps;
    for (k = 0; k < n; k++) {
        float x[3], y[3], t = (float)k / (float)(n - 1);
        hair__fit_walk(&in, st->length * t, &s0, &a0, x);
        hair__fit_walk(&g, glen * t, &s1, &a1, y);
        if (k == n - 1) {
            memcpy(x, in.p + 3 * (n - 1), sizeof x);
            memcpy(y, regen + 3 * (vps - 1), sizeof y);
        }
        d[k] = sqrtf(hair__dist2(x, y));
    }
    return n;
}

static uint32_t p95_index(uint32_t n)
{
    uint32_t k = (uint32_t)(0.95 * (double)(n - 1) + 0.5);
    return k < n ? k : n - 1;
}

void hair__fit_report(hair_fit_job *f, hair_ctx *ctx, const uint32_t *slot_of_node, hair_fit_report *rep)
{
    const uint32_t n = ctx->owned, vps = ctx->strands.segments + 1;
    float *mean_of = f->report_scratch, *max_of = f->rho, *len_of = f->rho + f->count, *copy = f->obs;
    double sum = 0, sum_len = 0, sum_root = 0;
    float worst = 0, root_max = 0;
    uint32_t i, mismatches = 0, far = 0;
    hair_fit_report out;
    hair_model_stats stats;
    if (!rep) return;
    out = *rep;
    memset(&out, 0, sizeof out);
    out.struct_size = (uint32_t)sizeof out;
    out.strand_reports = rep->strand_reports;
    out.cluster_reports = rep->cluster_reports;
    out.cluster_reports_cap = rep->cluster_reports_cap;
    out.strands = f->input_count;
    out.fitted = f->count;
    for (i = 0; i < f->input_count; i++) {
        if (f->status[i] != HAIR_FIT_OK) out.left_out[f->status[i]]++;
        if (out.strand_reports) {
            hair_fit_strand *sr = &out.strand_reports[i];
            memset(sr, 0, sizeof *sr);
            sr->status = f->status[i];
            sr->sample = 0xFFFFFFFFu;
            sr->length = f->input_length[i];
            sr->root_distance = f->input_distance[i];
        }
    }
    for (i = 0; i < n; i++) {
        const uint32_t j = ctx->out_sample[i];
        const hair__fit_strand *st = &f->strands[j];
        uint32_t m = distances(f, st, ctx->positions + (size_t)i * vps * 3, vps, f->vertex_scratch), k;
        double acc = 0;
        float mx = 0, p95;
        for (k = 0; k < m; k++) {
            acc += f->vertex_scratch[k];
            if (f->vertex_scratch[k] > mx) mx = f->vertex_scratch[k];
        }
        p95 = hair__fit_select(f->vertex_scratch, m, p95_index(m));
        mean_of[i] = (float)(acc / m);
        max_of[i] = mx;
        len_of[i] = st->length;
        sum += mean_of[i];
        sum_len += st->length;
        sum_root += st->root_distance;
        if (st->root_distance > FIT__FAR_ROOT * f->median_length) far++;
        if (mx > worst) worst = mx;
        if (st->root_distance > root_max) root_max = st->root_distance;
        if (ctx->out_owner[i] != slot_of_node[st->node]) mismatches++;
        if (out.strand_reports) {
            hair_fit_strand *sr = &out.strand_reports[st->input];
            sr->sample = j;
            sr->leaf = hair__handle_of(ctx, slot_of_node[st->node]);
            sr->mean = mean_of[i];
            sr->p95 = p95;
            sr->max = mx;
        }
    }
    hair_model_get_stats(ctx, &stats);
    out.clusters = stats.clusters;
    out.roots = stats.roots;
    out.leaves = stats.leaves;
    out.max_depth = stats.max_depth;
    out.owner_mismatches = mismatches + (f->count - n);
    out.far_roots = far;
    out.control_points = f->K;
    out.segments = f->segments;
    out.tolerance = f->tolerance;
    if (n) {
        memcpy(copy, mean_of, sizeof(float) * n);
        out.mean_length = (float)(sum_len / n);
        out.mean = (float)(sum / n);
        out.p95 = hair__fit_select(copy, n, p95_index(n));
        out.max = worst;
        out.mean_rel = out.mean / out.mean_length;
        out.p95_rel = out.p95 / out.mean_length;
        out.max_rel = out.max / out.mean_length;
        out.root_distance_mean = (float)(sum_root / n);
        out.root_distance_max = root_max;
    }
    /* clusters in pre-order: a sub-tree's leaves have consecutive slots, so
     * its strands are one range of the buffer sorted by owner */
    if (out.cluster_reports) {
        uint32_t s, written = 0;
        for (s = ctx->first_root; s != HAIR__NONE && written < out.cluster_reports_cap;) {
            hair_fit_cluster *cr = &out.cluster_reports[written++];
            const hair__node *nd = &ctx->nodes[s];
            uint32_t last = s, first_strand = 0xFFFFFFFFu, end_strand = 0, t;
            double acc = 0, acc_len = 0;
            float mx = 0;
            /* the last slot of s's sub-tree: the pre-order walk's end */
            while (ctx->nodes[last].first_child != HAIR__NONE) {
                uint32_t c = ctx->nodes[last].first_child;
                while (ctx->nodes[c].next_sibling != HAIR__NONE) c = ctx->nodes[c].next_sibling;
                last = c;
            }
            for (t = s; t <= last; t++)
                if ((ctx->nodes[t].flags & HAIR__NODE_ALIVE) && ctx->nodes[t].first_child == HAIR__NONE && ctx->nodes[t].strand_count) {
                    if (ctx->nodes[t].first_strand < first_strand) first_strand = ctx->nodes[t].first_strand;
                    if (ctx->nodes[t].first_strand + ctx->nodes[t].strand_count > end_strand) end_strand = ctx->nodes[t].first_strand + ctx->nodes[t].strand_count;
                }
            memset(cr, 0, sizeof *cr);
            cr->cluster = hair__handle_of(ctx, s);
            cr->depth = nd->depth;
            if (first_strand < end_strand) {
                const uint32_t cnt = end_strand - first_strand;
                for (t = first_strand; t < end_strand; t++) {
                    acc += mean_of[t];
                    acc_len += len_of[t];
                    if (max_of[t] > mx) mx = max_of[t];
                }
                memcpy(copy, mean_of + first_strand, sizeof(float) * cnt);
                cr->strands = cnt;
                cr->mean_length = (float)(acc_len / cnt);
                cr->mean = (float)(acc / cnt);
                cr->p95 = hair__fit_select(copy, cnt, p95_index(cnt));
                cr->max = mx;
            }
            /* next in pre-order */
            if (nd->first_child != HAIR__NONE) s = nd->first_child;
            else {
                while (s != HAIR__NONE && ctx->nodes[s].next_sibling == HAIR__NONE) s = ctx->nodes[s].parent;
                s = s == HAIR__NONE ? HAIR__NONE : ctx->nodes[s].next_sibling;
            }
        }
        out.cluster_reports_written = written;
    }
    *rep = out;
}
