/*
 * Fitting a multiresolution hair tree to strands made elsewhere (paper §8:
 * "using MHM as a backend system to refine the results from other modeling
 * methods"). The fit runs in steps over caller memory, so an application
 * can spread it over frames and drop it at any point; the context is
 * written only by hair_fit_finish:
 *
 *   strands  each input strand checked (one vertex, zero length, not
 *            finite: left out with the reason) and its own least-squares
 *            control points made (its shape, for the clustering);
 *   scalp    a patch over the roots' region, onto the head when given
 *            (fit_scalp.c); every root's (u, v) and distance, roots far
 *            from the scalp left out;
 *   roots    the root clusters: a split of every strand (fit_cluster.c);
 *   build    each new cluster's GC fitted to its strands, quickly
 *            (fit_gc.c), then the leaf with the largest error split, top
 *            down: first down to desc.min_depth everywhere, then where the
 *            error is above the tolerance, until the leaf budget (strands
 *            / strands_per_leaf) is spent. A leaf is split in each of a
 *            few ways (by shape, or its worst strands set apart; by root
 *            position), every candidate's children fitted, and the one
 *            that takes away the most error per leaf it adds is kept;
 *   refine   every leaf fitted again in full, each strand's (r, theta,
 *            eta) refined on its own error;
 *   finish   the tree, scalp, explicit roots and strand settings written
 *            into the context, the strands regenerated and the error
 *            report made (fit_report.c).
 */
#include "fit.h"

#define CHUNK 256u
/* a split makes two clusters by default: the leaf budget then goes where
 * the error is in the smallest steps (measured: more accurate at the same
 * budget than 3, 4 or 6 on every file of the shared data) */
#define DEFAULT_CHILDREN 2 /* strands a task of the strand phases handles */

hair_result hair__fit_failed(hair_fit_job *f, hair_result code)
{
    f->failure = code;
    f->phase = FIT__PH_FAILED;
    return code;
}

void hair_fit_desc_init(hair_fit_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->strands_per_leaf = 8;
    d->children = DEFAULT_CHILDREN;
    d->min_depth = 2;
    d->seed = 1;
}

void hair_fit_report_init(hair_fit_report *r)
{
    if (!r) return;
    memset(r, 0, sizeof *r);
    r->struct_size = (uint32_t)sizeof *r;
}

/* Resolves desc (NULL = defaults); returns the fault or NULL. */
static const char *resolve(const hair_fit_desc *in, hair_fit_desc *d)
{
    hair_fit_desc_init(d);
    if (in) {
        hair_fit_desc def = *d;
        if (in->struct_size < 8 || in->struct_size > 4096) return "desc.struct_size is not set (hair_fit_desc_init)";
        memcpy(d, in, in->struct_size < sizeof *d ? in->struct_size : sizeof *d);
        d->struct_size = (uint32_t)sizeof *d;
        if (!d->strands_per_leaf) d->strands_per_leaf = def.strands_per_leaf;
        if (!d->children) d->children = def.children;
        if (!d->seed) d->seed = def.seed;
    }
    if (d->control_points && (d->control_points < HAIR_MIN_CONTROL_POINTS || d->control_points > HAIR_MAX_CONTROL_POINTS))
        return "desc.control_points must be 0 or in 4..16";
    if (d->segments > HAIR_MAX_SEGMENTS) return "desc.segments must be <= 256";
    if (d->strands_per_leaf > 65536) return "desc.strands_per_leaf must be in 1..65536";
    if (d->roots > FIT__MAX_SPLIT) return "desc.roots must be in 0..64";
    if (d->children < 2 || d->children > FIT__MAX_SPLIT) return "desc.children must be in 2..64";
    if (d->min_depth > 16) return "desc.min_depth must be in 0..16";
    if (d->scalp_grid && (d->scalp_grid < 4 || d->scalp_grid > HAIR_MAX_SCALP_GRID)) return "desc.scalp_grid must be 0 or in 4..32";
    if (!hair__finite(d->tolerance) || d->tolerance < 0 || d->tolerance > 1e6f) return "desc.tolerance must be in [0, 1e6] cm";
    if (!hair__finite(d->max_root_distance) || d->max_root_distance < 0 || d->max_root_distance > 1e6f)
        return "desc.max_root_distance must be in [0, 1e6] cm";
    return NULL;
}

/* The strands' shape as hair_ref_strands states it: NULL when fine. */
static const char *check_strands(const hair_ref_strands *s, uint32_t *max_vertices)
{
    uint32_t i;
    *max_vertices = 0;
    if (!s) return "strands is NULL";
    if (s->struct_size < 24) return "strands is not initialised (hair_ref_strands_init)";
    if (!s->strand_count) return "strands holds no strand";
    if (s->strand_count > FIT__MAX_STRANDS) return "more than 4194304 strands";
    if (!s->positions || !s->first_point) return "strands has no positions or first_point";
    if (s->first_point[0] != 0) return "first_point[0] is not 0";
    for (i = 0; i < s->strand_count; i++) {
        uint32_t n;
        if (s->first_point[i + 1] < s->first_point[i] || s->first_point[i + 1] > s->point_count) return "first_point is not increasing within point_count";
        n = s->first_point[i + 1] - s->first_point[i];
        if (n > *max_vertices) *max_vertices = n;
    }
    return NULL;
}

static uint32_t control_points_for(const hair_fit_desc *d, uint32_t max_vertices)
{
    if (d->control_points) return d->control_points;
    return max_vertices < HAIR_MIN_CONTROL_POINTS ? HAIR_MIN_CONTROL_POINTS : (max_vertices > HAIR_MAX_CONTROL_POINTS ? HAIR_MAX_CONTROL_POINTS : max_vertices);
}

static uint32_t segments_for(const hair_fit_desc *d, uint32_t K, uint32_t max_vertices)
{
    uint32_t S = d->segments ? d->segments : (max_vertices > 1 ? max_vertices - 1 : 1);
    if (!d->segments && S < K - 1) S = K - 1;
    return S > HAIR_MAX_SEGMENTS ? HAIR_MAX_SEGMENTS : S;
}

/* Leaves the tree may have for n strands; it has at most twice as many
 * clusters, within a context's 65535. */
static uint32_t leaf_budget(const hair_fit_desc *d, uint32_t n)
{
    uint32_t b = n / d->strands_per_leaf;
    if (b < 1) b = 1;
    return b > 32767 ? 32767 : b;
}

/* Lays the job out after its struct (base NULL: only counts). */
static size_t layout(hair_fit_job *f, unsigned char *base, uint32_t N, uint32_t K, uint32_t max_vertices, uint32_t node_cap)
{
    size_t at = sizeof(hair_fit_job);
    const size_t dims = 3u * K, J = FIT__SAMPLES * (K - 1) + 1;
#define CARVE(field, type, count)                                 \
    do {                                                          \
        at = (at + HAIR__ALIGN - 1) & ~(size_t)(HAIR__ALIGN - 1); \
        if (base) f->field = (type *)(void *)(base + at);         \
        at += sizeof(type) * (size_t)(count);                     \
    } while (0)
    CARVE(status, uint32_t, N);
    CARVE(input_length, float, N);
    CARVE(input_uv, float, 2 * (size_t)N);
    CARVE(input_distance, float, N);
    CARVE(strands, hair__fit_strand, N);
    CARVE(features, float, dims * N);
    CARVE(sampled, float, 3 * J * N);
    CARVE(members, uint32_t, N);
    CARVE(labels, uint32_t, N);
    CARVE(scratch_u32, uint32_t, N);
    CARVE(cand_members, uint32_t, N);
    CARVE(cand_strands, hair__fit_strand, N);
    CARVE(cand_nodes, hair__fit_node, FIT__MAX_SPLIT);
    CARVE(nodes, hair__fit_node, node_cap);
    CARVE(node_order, uint32_t, node_cap);
    CARVE(node_slot, uint32_t, node_cap);
    CARVE(centroids, float, FIT__MAX_SPLIT * dims);
    CARVE(sizes, uint32_t, FIT__MAX_SPLIT);
    CARVE(lsq, float, (K - 1) * J);
    CARVE(lsq_w0, float, J);
    CARVE(rows, float, FIT__MAX_ROWS * 9);
    CARVE(obs, float, 2 * (size_t)(K - 1) * N);
    CARVE(obs_valid, unsigned char, (size_t)(K - 1) * N);
    CARVE(obs_phi, float, (size_t)(K - 1) * N);
    CARVE(rho, float, 2 * (size_t)N);
    CARVE(report_scratch, float, N);
    CARVE(grid_scratch, float, 10 * HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID);
    CARVE(grid_normal, float, HAIR_MAX_SCALP_GRID * HAIR_MAX_SCALP_GRID * FIT__GRID_BAND * FIT__GRID_BAND);
    CARVE(vertex_scratch, float, 2 * (size_t)max_vertices + 2);
#undef CARVE
    return at;
}

size_t hair_fit_size(const hair_ref_strands *strands, const hair_fit_desc *desc, hair_ctx_desc *needs)
{
    hair_fit_desc d;
    uint32_t maxv, K, budget;
    if (resolve(desc, &d) || check_strands(strands, &maxv)) return 0;
    K = control_points_for(&d, maxv);
    budget = leaf_budget(&d, strands->strand_count);
    if (needs) {
        needs->control_points = K;
        needs->max_strands = strands->strand_count;
        needs->max_clusters = 2 * budget + 1;
        needs->max_segments = segments_for(&d, K, maxv);
    }
    return layout(NULL, NULL, strands->strand_count, K, maxv, 2 * budget + 1) + HAIR__ALIGN;
}

hair_result hair_fit_begin(const hair_ref_strands *strands, const hair_mesh *head, const hair_fit_desc *desc, void *mem, size_t bytes, hair_fit_job **out)
{
    hair_fit_desc d;
    hair_fit_job *f;
    uint32_t maxv, K, budget;
    size_t need, pad;
    if (out) *out = NULL;
    if (!out || !mem) return HAIR_E_ARGUMENT;
    if (resolve(desc, &d)) return HAIR_E_ARGUMENT;
    if (check_strands(strands, &maxv)) return strands && strands->strand_count > FIT__MAX_STRANDS ? HAIR_E_CAPACITY : HAIR_E_ARGUMENT;
    if (head && head->magic != HAIR__MESH_MAGIC) return HAIR_E_ARGUMENT;
    K = control_points_for(&d, maxv);
    budget = leaf_budget(&d, strands->strand_count);
    need = layout(NULL, NULL, strands->strand_count, K, maxv, 2 * budget + 1);
    pad = (HAIR__ALIGN - ((uintptr_t)mem & (HAIR__ALIGN - 1))) & (HAIR__ALIGN - 1);
    if (bytes < need + pad) return HAIR_E_MEMORY;
    f = (hair_fit_job *)(void *)((unsigned char *)mem + pad);
    memset(f, 0, sizeof *f);
    layout(f, (unsigned char *)f, strands->strand_count, K, maxv, 2 * budget + 1);
    f->magic = FIT__MAGIC;
    f->d = d;
    f->K = K;
    f->dims = 3 * K;
    f->segments = segments_for(&d, K, maxv);
    f->input_count = strands->strand_count;
    f->positions = strands->positions;
    f->first_point = strands->first_point;
    f->head = head && head->triangle_count ? head : NULL;
    f->grid = d.scalp_grid;
    f->node_cap = 2 * budget + 1;
    f->budget = budget;
    f->max_vertices = maxv;
    f->phase = FIT__PH_STRANDS;
    hair__rng_seed(&f->rng, d.seed);
    hair__fit_gc_setup(f);
    *out = f;
    return HAIR_OK;
}

const char *hair_fit_message(const hair_fit_job *f)
{
    return f && f->magic == FIT__MAGIC ? f->message : "not a fit";
}

/* ---- the phases ---------------------------------------------------------------------- */

static uint32_t phase_strands(hair_fit_job *f)
{
    uint32_t end = f->cursor + CHUNK, i;
    if (end > f->input_count) end = f->input_count;
    for (i = f->cursor; i < end; i++) {
        hair__fit_line l = hair__fit_line_of(f, i);
        float length;
        uint32_t st = hair__fit_check_line(&l, &length);
        f->status[i] = st;
        f->input_length[i] = length;
        f->input_uv[2 * i] = f->input_uv[2 * i + 1] = 0;
        f->input_distance[i] = 0;
        if (st == HAIR_FIT_OK) {
            hair__fit_strand *s = &f->strands[f->count];
            memset(s, 0, sizeof *s);
            s->input = i;
            s->length = length;
            hair__fit_resample(&l, length, f->samples, f->sampled + 3 * (size_t)f->count * f->samples);
            hair__fit_strand_features(f, hair__fit_sampled(f, f->count), f->features + (size_t)f->count * f->dims);
            f->count++;
        }
    }
    f->cursor = end;
    if (end == f->input_count) {
        uint32_t n[HAIR_FIT_STATUS_COUNT] = {0};
        if (!f->count) {
            for (i = 0; i < f->input_count; i++) n[f->status[i]]++;
            hair__fit_fail(f, HAIR_E_STATE, "hair_fit: no strand to fit: of %u, %u have one vertex, %u zero length, %u a coordinate not finite (or beyond 1e6 cm)",
                      f->input_count, n[HAIR_FIT_ONE_VERTEX], n[HAIR_FIT_ZERO_LENGTH], n[HAIR_FIT_NOT_FINITE]);
        } else {
            for (i = 0; i < f->count; i++) f->report_scratch[i] = f->strands[i].length;
            f->median_length = hair__fit_select(f->report_scratch, f->count, f->count / 2);
            f->phase = FIT__PH_SCALP;
        }
        f->cursor = 0;
    }
    return (end - f->cursor + 1) * f->samples / 8 + CHUNK;
}

static uint32_t phase_uv(hair_fit_job *f)
{
    uint32_t end = f->cursor + CHUNK, s;
    if (end > f->count) end = f->count;
    for (s = f->cursor; s < end; s++) {
        hair__fit_strand *st = &f->strands[s];
        const float *root = f->positions + 3 * (size_t)f->first_point[st->input];
        hair__fit_scalp_uv(f, root, st->uv, &st->root_distance);
        hair__patch_eval(f->scalp, f->grid, f->grid, st->uv[0], st->uv[1], st->scalp, 0, 0);
        f->input_uv[2 * st->input] = st->uv[0];
        f->input_uv[2 * st->input + 1] = st->uv[1];
        f->input_distance[st->input] = st->root_distance;
    }
    f->cursor = end;
    if (end == f->count) {
        /* every root is kept, moved onto the scalp (the report says how
         * far), unless the caller set a limit */
        const float limit = f->d.max_root_distance > 0 ? f->d.max_root_distance : 3.4e38f;
        uint32_t kept = 0;
        double len = 0;
        float nearest = 3.4e38f;
        f->max_root_distance = limit;
        for (s = 0; s < f->count; s++) {
            hair__fit_strand st = f->strands[s];
            if (st.root_distance > limit) {
                f->status[st.input] = HAIR_FIT_FAR_FROM_SCALP;
                if (st.root_distance < nearest) nearest = st.root_distance;
                continue;
            }
            if (kept != s) {
                memcpy(f->features + (size_t)kept * f->dims, f->features + (size_t)s * f->dims, sizeof(float) * f->dims);
                memcpy(f->sampled + 3 * (size_t)kept * f->samples, hair__fit_sampled(f, s), 3 * sizeof(float) * f->samples);
            }
            f->strands[kept++] = st;
            len += st.length;
        }
        f->count = kept;
        if (!kept) {
            hair__fit_fail(f, HAIR_E_STATE, "hair_fit: every root is farther than max_root_distance = %g cm from the scalp (the nearest %g cm): fit without the head, or raise it",
                      (double)limit, (double)nearest);
            return CHUNK;
        }
        f->mean_length = (float)(len / kept);
        for (s = 0; s < kept; s++) f->report_scratch[s] = f->strands[s].length;
        f->median_length = hair__fit_select(f->report_scratch, kept, kept / 2);
        f->tolerance = f->d.tolerance > 0 ? f->d.tolerance : 0.01f * f->mean_length;
        f->budget = leaf_budget(&f->d, kept);
        if (2 * f->budget + 1 > f->node_cap) f->budget = (f->node_cap - 1) / 2;
        for (s = 0; s < kept; s++) f->members[s] = s;
        f->cursor = 0;
        f->phase = FIT__PH_ROOTS;
    }
    return CHUNK * 8;
}

/* The cube root of n, rounded (no libm). */
static uint32_t cube_root(uint32_t n)
{
    uint32_t r = 1;
    while ((uint64_t)(r + 1) * (r + 1) * (r + 1) <= n) r++;
    /* round: r or r + 1, whichever cube is nearer */
    if ((uint64_t)(r + 1) * (r + 1) * (r + 1) - n < n - (uint64_t)r * r * r) r++;
    return r;
}

static uint32_t phase_roots(hair_fit_job *f)
{
    uint32_t cost = 0;
    if (!f->split_open) {
        uint32_t k = f->d.roots ? f->d.roots : cube_root(f->count);
        if (k > 32 && !f->d.roots) k = 32;
        if (k > f->budget) k = f->budget;
        if (k > f->count) k = f->count;
        if (k < 1) k = 1;
        hair__fit_split_begin(f, FIT__NONE, 0, f->count, k, 0, FIT__SPLIT_SHAPE);
        return f->count * k / 16 + 1;
    }
    if (hair__fit_split_step(f, &cost)) {
        f->roots_made = f->node_count;
        f->leaves = f->node_count;
        f->fit_queue_first = 0;
        f->phase = FIT__PH_BUILD;
    }
    return cost;
}

/* The leaf to split next, and into how many: those above min_depth first,
 * then the one with the largest total error among those not within the
 * tolerance. FIT__NONE when none is left or the budget is spent. */
static uint32_t next_split(hair_fit_job *f, uint32_t *k)
{
    while (f->leaves < f->budget) {
        uint32_t i, best = FIT__NONE, forced = 0, kk = f->d.children;
        float best_err = -1;
        for (i = 0; i < f->node_count; i++) {
            const hair__fit_node *nd = &f->nodes[i];
            if (nd->flags & (FIT__NODE_SPLIT | FIT__NODE_FINAL) || nd->count < 2) continue;
            if (nd->depth < f->d.min_depth) {
                /* the largest first, so the budget is spread over the strands */
                if (!forced || nd->count > f->nodes[best].count) {
                    best = i;
                    forced = 1;
                }
                continue;
            }
            if (forced) continue;
            if (nd->err_sum <= f->tolerance * (float)nd->count && nd->err_max <= 4 * f->tolerance) continue;
            if (nd->err_sum > best_err) {
                best_err = nd->err_sum;
                best = i;
            }
        }
        if (best == FIT__NONE) return FIT__NONE;
        if (forced) {
            /* children enough for every root to reach min_depth within half
             * the budget (the other half goes where the error is):
             * (budget / 2 roots)^(1 / min_depth), at least 2 */
            uint32_t per = f->budget / (2 * (f->roots_made ? f->roots_made : 1)), c = 2, levels = f->d.min_depth;
            while (c < kk) {
                uint64_t p = 1;
                uint32_t l;
                for (l = 0; l < levels; l++) p *= c + 1;
                if (p > per) break;
                c++;
            }
            kk = c;
        }
        if (kk > f->nodes[best].count) kk = f->nodes[best].count;
        if (kk > f->budget - f->leaves + 1) kk = f->budget - f->leaves + 1;
        if (kk >= 2) {
            *k = kk;
            return best;
        }
        f->nodes[best].flags |= FIT__NODE_FINAL;
    }
    return FIT__NONE;
}

/* ---- splits tried in several ways ---------------------------------------------------- */

/* Candidate i of the split of leaf f->cand_node into f->cand_k clusters:
 * its mode and k, 0 when there is none. 0: its worst strands each alone
 * when a few carry most of its error, else by shape (roots weighted in);
 * 1: by root position alone, which keeps the children's roots compact
 * (strands rooted down a cluster's flow fit its planes badly, and a split
 * by shape whose roots interleave is far from the one ownership gives
 * back). */
static uint32_t candidate(const hair_fit_job *f, uint32_t i, uint32_t *mode)
{
    const hair__fit_node *nd = &f->nodes[f->cand_node];
    uint32_t k;
    switch (i) {
    case 0:
        *mode = f->cand_outliers ? FIT__SPLIT_OUTLIERS : FIT__SPLIT_SHAPE;
        k = f->cand_outliers ? f->cand_outliers + 1 : f->cand_k;
        break;
    case 1:
        *mode = FIT__SPLIT_UV;
        k = f->cand_k;
        break;
    default: return 0;
    }
    if (k > nd->count) k = nd->count;
    if (k > f->budget - f->leaves + 1) k = f->budget - f->leaves + 1;
    if (f->node_count + k > f->node_cap) return 0;
    return k >= 2 ? k : 0;
}

/* Starts the next candidate; returns its cost, 0 when none is left. */
static uint32_t begin_candidate(hair_fit_job *f)
{
    const hair__fit_node *nd = &f->nodes[f->cand_node];
    for (; f->cand_index < FIT__CANDIDATES; f->cand_index++) {
        uint32_t mode = 0, k = candidate(f, f->cand_index, &mode);
        if (!k) continue;
        f->cand_before = f->node_count;
        hair__fit_split_begin(f, f->cand_node, nd->first, nd->count, k, nd->depth + 1, mode);
        return nd->count * k / 16 + 1;
    }
    return 0;
}

/* The candidate's children are fitted: it is kept (children, members'
 * order, the strands' fitted values) when it takes away more error per
 * leaf added than those before it, then taken back. */
static void score_candidate(hair_fit_job *f)
{
    hair__fit_node *nd = &f->nodes[f->cand_node];
    const uint32_t made = f->node_count - f->cand_before;
    uint32_t c, i;
    if (made >= 2) {
        float err = 0, gain;
        for (c = f->cand_before; c < f->node_count; c++) err += f->nodes[c].err_sum;
        gain = (nd->err_sum - err) / (float)(made - 1);
        if (!f->cand_best_made || gain > f->cand_best_gain) {
            f->cand_best_gain = gain;
            f->cand_best_made = made;
            memcpy(f->cand_nodes, f->nodes + f->cand_before, made * sizeof(hair__fit_node));
            memcpy(f->cand_members, f->members + nd->first, nd->count * sizeof(uint32_t));
            for (i = 0; i < nd->count; i++) f->cand_strands[i] = f->strands[f->members[nd->first + i]];
        }
    }
    f->node_count = f->fit_queue_first = f->cand_before;
    nd->first_child = FIT__NONE;
}

/* The best candidate made for good (the leaf final when none split it). */
static void keep_best(hair_fit_job *f)
{
    hair__fit_node *nd = &f->nodes[f->cand_node];
    uint32_t i;
    f->cand_open = 0;
    if (!f->cand_best_made) {
        nd->flags |= FIT__NODE_FINAL;
        return;
    }
    memcpy(f->nodes + f->node_count, f->cand_nodes, f->cand_best_made * sizeof(hair__fit_node));
    memcpy(f->members + nd->first, f->cand_members, nd->count * sizeof(uint32_t));
    for (i = 0; i < nd->count; i++) f->strands[f->members[nd->first + i]] = f->cand_strands[i];
    nd->first_child = f->node_count;
    f->node_count += f->cand_best_made;
    f->fit_queue_first = f->node_count;
    nd->flags |= FIT__NODE_SPLIT;
    f->leaves += f->cand_best_made - 1;
}

static uint32_t phase_build(hair_fit_job *f)
{
    uint32_t cost, node, k;
    if (f->fit_queue_first < f->node_count) {
        node = f->fit_queue_first++;
        hair__fit_gc_fit(f, node, 0);
        f->work_units_done += f->nodes[node].count;
        return f->nodes[node].count * f->K;
    }
    if (f->split_open) {
        cost = 0;
        hair__fit_split_step(f, &cost);
        return cost;
    }
    if (f->cand_open) {
        /* the last candidate's children are fitted */
        score_candidate(f);
        f->cand_index++;
        if ((cost = begin_candidate(f)) != 0) return cost;
        keep_best(f);
        return 1;
    }
    node = next_split(f, &k);
    if (node == FIT__NONE) {
        f->phase = FIT__PH_REFINE;
        f->cursor = 0;
        return 1;
    }
    f->cand_open = 1;
    f->cand_node = node;
    f->cand_index = 0;
    f->cand_k = k;
    /* below min_depth every split is by shape */
    f->cand_outliers = f->nodes[node].depth >= f->d.min_depth ? hair__fit_outliers(f, node, k) : 0;
    f->cand_best_made = 0;
    if ((cost = begin_candidate(f)) != 0) return cost;
    keep_best(f);
    return 1;
}

/* Each leaf fitted again in full. */
static uint32_t phase_refine(hair_fit_job *f)
{
    while (f->cursor < f->node_count && f->nodes[f->cursor].first_child != FIT__NONE) f->cursor++;
    if (f->cursor >= f->node_count) {
        f->phase = FIT__PH_DONE;
        return 1;
    }
    hair__fit_gc_fit(f, f->cursor, 1);
    return f->nodes[f->cursor++].count * f->K * 4;
}

static float estimate_progress(const hair_fit_job *f)
{
    const float n = (float)(f->count ? f->count : 1);
    switch (f->phase) {
    case FIT__PH_STRANDS: return 0.05f * (float)f->cursor / (float)(f->input_count ? f->input_count : 1);
    case FIT__PH_SCALP: return 0.05f;
    case FIT__PH_UV: return 0.05f + 0.05f * (float)f->cursor / n;
    case FIT__PH_ROOTS: return 0.10f;
    case FIT__PH_BUILD: {
        /* each strand is fitted about once per level and candidate: the
         * levels to the budget's leaves */
        float levels = 1 + (float)f->d.min_depth, p;
        uint32_t b = f->budget, l = f->roots_made ? f->roots_made : 1;
        while (l < b && levels < 40) {
            l *= f->d.children;
            levels += 1;
        }
        p = (float)f->work_units_done / (n * levels * FIT__CANDIDATES);
        if (p > 0.99f) p = 0.99f;
        return 0.10f + 0.70f * p;
    }
    case FIT__PH_REFINE: return 0.80f + 0.19f * (float)f->cursor / (float)(f->node_count ? f->node_count : 1);
    case FIT__PH_DONE: return 1.0f;
    default: return 0;
    }
}

hair_result hair_fit_step(hair_fit_job *f, uint32_t work, float *progress)
{
    uint32_t spent = 0;
    if (progress) *progress = 0;
    if (!f || f->magic != FIT__MAGIC) return HAIR_E_ARGUMENT;
    if (work < 1) work = 1;
    while (spent < work && f->phase != FIT__PH_DONE && f->phase != FIT__PH_FAILED) {
        uint32_t c = 1;
        switch (f->phase) {
        case FIT__PH_STRANDS: c = phase_strands(f); break;
        case FIT__PH_SCALP:
            hair__fit_scalp_grid(f);
            c = f->count * 4 + f->grid * f->grid * 8;
            f->cursor = 0;
            f->phase = FIT__PH_UV;
            break;
        case FIT__PH_UV: c = phase_uv(f); break;
        case FIT__PH_ROOTS: c = phase_roots(f); break;
        case FIT__PH_BUILD: c = phase_build(f); break;
        case FIT__PH_REFINE: c = phase_refine(f); break;
        default: break;
        }
        spent += c ? c : 1;
        if (spent < c) spent = work; /* overflow */
    }
    if (f->phase == FIT__PH_FAILED) return f->failure;
    {
        float p = estimate_progress(f);
        if (p < f->progress) p = f->progress;
        f->progress = p;
        if (progress) *progress = p;
    }
    return HAIR_OK;
}

/* ---- writing the model ------------------------------------------------------------------- */

/* The fit's nodes in pre-order (each root, then its sub-tree), into order:
 * a walk by the parent links, no stack. */
static uint32_t preorder(const hair_fit_job *f, uint32_t *order)
{
    uint32_t n = 0, s = f->node_count ? 0 : FIT__NONE;
    while (s != FIT__NONE) {
        order[n++] = s;
        if (f->nodes[s].first_child != FIT__NONE) {
            s = f->nodes[s].first_child;
            continue;
        }
        while (s != FIT__NONE && f->nodes[s].next_sibling == FIT__NONE) s = f->nodes[s].parent;
        if (s != FIT__NONE) s = f->nodes[s].next_sibling;
    }
    return n;
}

hair_result hair_fit_finish(hair_ctx *ctx, hair_fit_job *f, hair_fit_report *report)
{
    uint32_t *order, *slot_of, n, i;
    hair_strand_desc sd;
    hair_result r;
    if (!f || f->magic != FIT__MAGIC || !ctx) return HAIR_E_ARGUMENT;
    if (f->phase == FIT__PH_FAILED) return hair__fail(HAIR__MSG(ctx), f->failure, "%s", f->message);
    if (f->phase != FIT__PH_DONE) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_fit_finish: the fit is not done (call hair_fit_step until its progress is 1)");
    if ((r = hair__check_idle(ctx, "hair_fit_finish")) != HAIR_OK) return r;
    if (report && report->struct_size < sizeof *report) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_fit_finish: report is not initialised (hair_fit_report_init)");
    if (ctx->K != f->K)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_fit_finish: the fit has %u control points, the context %u (make it with hair_fit_size's needs)", f->K, ctx->K);
    if (f->count > ctx->desc.max_strands)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_fit_finish: %u strands, max_strands = %u", f->count, ctx->desc.max_strands);
    if (f->node_count > ctx->desc.max_clusters)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_fit_finish: %u clusters, max_clusters = %u", f->node_count, ctx->desc.max_clusters);
    if (f->segments > ctx->desc.max_segments)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_fit_finish: %u segments per strand, max_segments = %u", f->segments, ctx->desc.max_segments);

    /* everything that goes into the context is checked before anything
     * changes (a fault here would be a libhair bug) */
    if (!hair__finite_n(f->scalp, 3 * f->grid * f->grid))
        return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_fit_finish: the fitted scalp is not finite (a libhair bug)");
    for (i = 0; i < f->node_count; i++) {
        char what[48];
        (void)hair__fail(what, sizeof what, HAIR_OK, "hair_fit_finish: cluster %u", i);
        if ((r = hair__gc_validate(ctx, &f->nodes[i].gc, f->K, what)) != HAIR_OK) {
            char why[HAIR__MESSAGE_BYTES];
            memcpy(why, ctx->message, sizeof why);
            return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "%s (a libhair bug)", why);
        }
    }

    /* the tree: slots in pre-order (the free list of a reset pool runs 0,
     * 1, 2, ...), so each sub-tree's leaves, and their strands in the
     * buffer sorted by owner, are one range */
    order = f->node_order;
    slot_of = f->node_slot;
    hair__tree_reset(ctx);
    n = preorder(f, order);
    for (i = 0; i < n; i++) {
        const hair__fit_node *nd = &f->nodes[order[i]];
        uint32_t s = hair__slot_alloc(ctx);
        slot_of[order[i]] = s;
        ctx->gcs[s] = nd->gc;
        ctx->scalp_contours[s] = nd->contour;
        hair__link_child(ctx, nd->parent == FIT__NONE ? HAIR__NONE : slot_of[nd->parent], s);
    }
    ctx->scalp_cols = ctx->scalp_rows = f->grid;
    memcpy(ctx->scalp_points, f->scalp, sizeof(float) * 3 * f->grid * f->grid);
    for (i = 0; i < n; i++) hair__gc_frames(ctx, slot_of[order[i]]);
    /* the explicit roots, strand i the i-th fitted input strand */
    for (i = 0; i < f->count; i++) {
        const hair__fit_strand *st = &f->strands[i];
        ctx->root_uv[2 * i] = st->uv[0];
        ctx->root_uv[2 * i + 1] = st->uv[1];
        ctx->root_eta[i] = st->eta > 1 ? 1 : (st->eta > 1e-3f ? st->eta : 1e-3f);
        ctx->root_r[i] = st->r;
        ctx->root_theta[i] = st->theta;
        ctx->root_owner[i] = hair__handle_of(ctx, slot_of[st->node]).id;
    }
    ctx->root_count = f->count;
    hair_strand_desc_init(&sd);
    sd.count = f->count;
    sd.segments = f->segments;
    sd.tip_variation = 0;
    ctx->strands = sd;
    hair__strands_resample_weights(ctx);
    ctx->roots_dirty = 1;
    ctx->owners_dirty = 1;
    hair__journal_reset(ctx);
    ctx->journal_lost = 0;
    if ((r = hair_update(ctx)) != HAIR_OK) return r;
    hair__fit_report(f, ctx, slot_of, report);
    ctx->message[0] = '\0';
    return HAIR_OK;
}

hair_result hair_fit(hair_ctx *ctx, const hair_ref_strands *strands, const hair_mesh *head, const hair_fit_desc *desc, void *mem, size_t bytes,
                     hair_fit_report *report)
{
    hair_fit_job *f;
    hair_result r;
    float p = 0;
    hair_fit_desc d;
    uint32_t maxv;
    const char *why;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((why = resolve(desc, &d)) != NULL) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_fit: %s", why);
    if ((why = check_strands(strands, &maxv)) != NULL)
        return hair__fail(HAIR__MSG(ctx), strands && strands->strand_count > FIT__MAX_STRANDS ? HAIR_E_CAPACITY : HAIR_E_ARGUMENT, "hair_fit: %s", why);
    r = hair_fit_begin(strands, head, desc, mem, bytes, &f);
    if (r == HAIR_E_MEMORY)
        return hair__fail(HAIR__MSG(ctx), r, "hair_fit: %u bytes of memory, the fit needs %u (hair_fit_size)", (unsigned)bytes,
                          (unsigned)hair_fit_size(strands, desc, NULL));
    if (r) return hair__fail(HAIR__MSG(ctx), r, "hair_fit: bad arguments (head is not a hair_mesh?)");
    while (p < 1) {
        r = hair_fit_step(f, 1u << 30, &p);
        if (r) return hair__fail(HAIR__MSG(ctx), r, "%s", f->message);
    }
    return hair_fit_finish(ctx, f, report);
}
