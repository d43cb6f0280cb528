/*
 * The undo/redo journal: a byte ring in the context's own memory, bounded
 * by hair_ctx_desc.undo_bytes, the oldest record dropped when full.
 *
 * Every operation that changes the model opens a record and, before it
 * changes a cluster slot, "touches" it: the slot's whole image (node, GC,
 * scalp contour) is copied into the record once. The record also keeps the
 * context's scalars (root list, free list, random state). Undo swaps every image with the slot's current content, in
 * reverse order, which restores the model byte for byte and leaves the
 * record holding the state to redo; redo swaps again. Handles come back to
 * life too, since generations are part of the image.
 *
 * Layout of a record: header | count x (slot, image) | trailer of 8 bytes
 * holding the record's total size, so undo can walk back from the end and
 * every record starts 8-byte aligned.
 *
 * The ring holds, in order: the undo records [0, journal_pos), the redo
 * records, and while an operation runs its open record [journal_open_at,
 * journal_used). Only a record that changed something clears redo: when it
 * closes, the redo records are dropped and it moves down to journal_pos. A
 * record that changed nothing (a cancelled edit, an edit that ended where
 * it began, releasing with nothing bound) is dropped and leaves the redo
 * records as they were.
 */
#include "journal.h"
#include "gc.h"

typedef struct hair__record {
    uint32_t bytes;  /* whole record, header to trailer */
    uint32_t flags;  /* HAIR__REC_* */
    uint32_t count;  /* slot images */
    uint32_t serial; /* stamps nodes touched in this record */
    hair__scalars scalars;
} hair__record;

#define HAIR__REC_ALIGN 8
#define HAIR__TRAILER 8

static size_t gc_floats(uint32_t K)
{
    return (size_t)K * (3 + 1 + HAIR__CS + 3) + 3;
}

/* Bytes of one slot image: slot index, node, packed GC, scalp contour. */
static size_t image_bytes(uint32_t K)
{
    size_t b = 4 + sizeof(hair__node) + sizeof(float) * gc_floats(K) + sizeof(hair__scalp_contour);
    return (b + HAIR__REC_ALIGN - 1) & ~(size_t)(HAIR__REC_ALIGN - 1);
}

/* image_bytes for the most control points. */
#define HAIR__IMAGE_MAX                                                                                                  \
    ((4 + sizeof(hair__node) + sizeof(float) * (HAIR_MAX_CONTROL_POINTS * (3 + 1 + HAIR__CS + 3) + 3) + sizeof(hair__scalp_contour) + \
      HAIR__REC_ALIGN) & ~(size_t)(HAIR__REC_ALIGN - 1))

static void pack_gc(const hair_gc *g, uint32_t K, float *buf)
{
    uint32_t k, n = 0;
    for (k = 0; k < K; k++) {
        buf[n++] = g->points[k][0];
        buf[n++] = g->points[k][1];
        buf[n++] = g->points[k][2];
        buf[n++] = g->radius[k];
        memcpy(buf + n, g->offsets[k], sizeof g->offsets[k]);
        n += HAIR__CS;
        buf[n++] = g->scale_n[k];
        buf[n++] = g->scale_b[k];
        buf[n++] = g->twist[k];
    }
    memcpy(buf + n, g->normal0, sizeof g->normal0);
}

static void unpack_gc(hair_gc *g, uint32_t K, const float *buf)
{
    uint32_t k, n = 0;
    for (k = 0; k < K; k++) {
        memcpy(g->points[k], buf + n, sizeof g->points[k]);
        g->radius[k] = buf[n + 3];
        memcpy(g->offsets[k], buf + n + 4, sizeof g->offsets[k]);
        n += 4 + HAIR__CS;
        g->scale_n[k] = buf[n];
        g->scale_b[k] = buf[n + 1];
        g->twist[k] = buf[n + 2];
        n += 3;
    }
    memcpy(g->normal0, buf + n, sizeof g->normal0);
    g->struct_size = (uint32_t)sizeof *g;
    g->control_points = K;
}

/* Saves a slot into an image, or swaps slot and image. */
static void image_io(hair_ctx *ctx, uint32_t slot, unsigned char *img, int swap)
{
    const uint32_t K = ctx->K;
    const size_t gbytes = sizeof(float) * gc_floats(K);
    float cur[HAIR_MAX_CONTROL_POINTS * (3 + 1 + HAIR__CS + 3) + 3];
    float old[HAIR_MAX_CONTROL_POINTS * (3 + 1 + HAIR__CS + 3) + 3];
    hair__node nd;
    hair__scalp_contour sc;
    memcpy(img, &slot, 4);
    img += 4;
    nd = ctx->nodes[slot];
    if (swap) {
        /* the strand range is not model state but the last update's layout
         * of the strand buffer, which must stay as it is: swapping in the
         * range saved before a reassignment would leave hair_update_range
         * walking runs that no longer exist */
        hair__node *live = &ctx->nodes[slot];
        memcpy(live, img, sizeof nd);
        live->first_strand = nd.first_strand;
        live->strand_count = nd.strand_count;
    }
    memcpy(img, &nd, sizeof nd);
    img += sizeof nd;
    pack_gc(&ctx->gcs[slot], K, cur);
    if (swap) {
        memcpy(old, img, gbytes);
        unpack_gc(&ctx->gcs[slot], K, old);
    }
    memcpy(img, cur, gbytes);
    img += gbytes;
    sc = ctx->scalp_contours[slot];
    if (swap) memcpy(&ctx->scalp_contours[slot], img, sizeof sc);
    memcpy(img, &sc, sizeof sc);
}

static void save_scalars(const hair_ctx *ctx, hair__scalars *s)
{
    memset(s, 0, sizeof *s);
    s->first_root = ctx->first_root;
    s->free_head = ctx->free_head;
    s->live = ctx->live;
    s->rng = ctx->rng;
    s->strands = ctx->strands;
}

static void swap_scalars(hair_ctx *ctx, hair__scalars *s)
{
    hair__scalars cur;
    save_scalars(ctx, &cur);
    ctx->first_root = s->first_root;
    ctx->free_head = s->free_head;
    ctx->live = s->live;
    ctx->rng = s->rng;
    if (memcmp(&ctx->strands, &s->strands, sizeof s->strands)) {
        /* the strand settings come back: roots, owners and the buffer's
         * layout are made again by the next update (strand.c) */
        if (ctx->strands.count != s->strands.count || ctx->strands.sampling != s->strands.sampling) ctx->roots_dirty = 1;
        ctx->strands = s->strands;
        ctx->owners_dirty = 1;
        ctx->owners_full = 1; /* every strand's shape depends on them */
    }
    *s = cur;
}

/* The parts of a node that are model state, its curl included (not the
 * strand range, the dirty flags or the journal's stamp). */
static int same_node(const hair__node *a, const hair__node *b)
{
    return a->generation == b->generation && (a->flags & HAIR__NODE_ALIVE) == (b->flags & HAIR__NODE_ALIVE) && a->parent == b->parent &&
           a->first_child == b->first_child && a->next_sibling == b->next_sibling && a->prev_sibling == b->prev_sibling &&
           a->depth == b->depth && a->children == b->children && a->temp_binder == b->temp_binder && a->has_color == b->has_color &&
           !memcmp(a->color, b->color, sizeof a->color) && !memcmp(a->name, b->name, sizeof a->name) &&
           !memcmp(&a->curl, &b->curl, sizeof a->curl) && !memcmp(&a->frizz, &b->frizz, sizeof a->frizz);
}

static hair__record *record_at(hair_ctx *ctx, size_t offset)
{
    return (hair__record *)(void *)(ctx->journal + offset);
}

/* Drops the oldest undo record; returns 0 when there is none. */
static int drop_oldest(hair_ctx *ctx)
{
    size_t first;
    hair__record *r;
    if (ctx->journal_pos == 0) return 0;
    r = record_at(ctx, 0);
    first = r->bytes;
    memmove(ctx->journal, ctx->journal + first, ctx->journal_used - first);
    ctx->journal_used -= first;
    ctx->journal_pos -= first;
    if (ctx->journal_open) ctx->journal_open_at -= first;
    ctx->journal_undo_count--;
    return 1;
}

/* Drops the redo records (the open record, if any, moves down over them). */
static void drop_redo(hair_ctx *ctx)
{
    size_t end = ctx->journal_open ? ctx->journal_open_at : ctx->journal_used, gap = end - ctx->journal_pos;
    if (gap) {
        memmove(ctx->journal + ctx->journal_pos, ctx->journal + end, ctx->journal_used - end);
        ctx->journal_used -= gap;
        if (ctx->journal_open) ctx->journal_open_at -= gap;
    }
    ctx->journal_redo_count = 0;
}

/* Makes room for `need` more bytes at the end, dropping the oldest undo
 * records and, last, the redo records; 0 if impossible. */
static int reserve(hair_ctx *ctx, size_t need)
{
    while (ctx->journal_used + need > ctx->journal_bytes) {
        if (drop_oldest(ctx)) continue;
        if (!ctx->journal_redo_count) return 0;
        drop_redo(ctx);
    }
    return 1;
}

/* The only write into the ring: n bytes at `at`, inside it (reserve made
 * the room). */
static void put(hair_ctx *ctx, size_t at, const void *src, size_t n)
{
    HAIR_ASSERT(at <= ctx->journal_bytes && n <= ctx->journal_bytes - at);
    if (at > ctx->journal_bytes || n > ctx->journal_bytes - at) return;
    memcpy(ctx->journal + at, src, n);
}

void hair__journal_reset(hair_ctx *ctx)
{
    ctx->change_serial++;
    ctx->journal_used = ctx->journal_pos = 0;
    ctx->journal_undo_count = ctx->journal_redo_count = 0;
    ctx->journal_open = 0;
    ctx->journal_overflow = 0;
}

void hair__journal_open(hair_ctx *ctx, uint32_t flags)
{
    hair__record r;
    ctx->change_serial++; /* every change of the model comes through here */
    if (ctx->journal_suspended) return;
    if (ctx->journal_open) {
        /* an overflowed record has no header to mark */
        if (!ctx->journal_overflow) record_at(ctx, ctx->journal_open_at)->flags |= flags;
        return;
    }
    ctx->journal_serial++;
    /* the redo records stay until the record closes with a change */
    ctx->journal_open = 1;
    ctx->journal_overflow = 0;
    ctx->journal_open_at = ctx->journal_used;
    if (!ctx->journal_bytes || !reserve(ctx, sizeof(hair__record) + HAIR__TRAILER)) {
        ctx->journal_open_at = ctx->journal_used;
        ctx->journal_overflow = 1;
        return;
    }
    ctx->journal_open_at = ctx->journal_used;
    memset(&r, 0, sizeof r);
    r.flags = flags;
    r.serial = ctx->journal_serial;
    save_scalars(ctx, &r.scalars);
    put(ctx, ctx->journal_used, &r, sizeof r);
    ctx->journal_used += sizeof(hair__record);
}

void hair__touch(hair_ctx *ctx, uint32_t slot)
{
    const size_t img = image_bytes(ctx->K);
    unsigned char buf[HAIR__IMAGE_MAX];
    hair__node *nd = &ctx->nodes[slot];
    if (!ctx->journal_open || ctx->journal_overflow) return;
    if (nd->journal_stamp == ctx->journal_serial) return;
    nd->journal_stamp = ctx->journal_serial;
    if (!reserve(ctx, img + HAIR__TRAILER)) {
        ctx->journal_overflow = 1;
        return;
    }
    memset(buf, 0, img);
    image_io(ctx, slot, buf, 0);
    put(ctx, ctx->journal_used, buf, img);
    ctx->journal_used += img;
    record_at(ctx, ctx->journal_open_at)->count++;
}

/* 1 when the open record's images or scalars differ from the model now:
 * the operation changed something. */
static int record_changed(hair_ctx *ctx, const hair__record *r)
{
    const size_t img = image_bytes(ctx->K), gbytes = sizeof(float) * gc_floats(ctx->K);
    const unsigned char *p = (const unsigned char *)(r + 1);
    unsigned char cur[HAIR__IMAGE_MAX];
    hair__scalars now;
    uint32_t i;
    save_scalars(ctx, &now);
    if (memcmp(&now, &r->scalars, sizeof now)) return 1;
    for (i = 0; i < r->count; i++, p += img) {
        hair__node a, b;
        uint32_t slot;
        memcpy(&slot, p, 4);
        image_io(ctx, slot, cur, 0);
        memcpy(&a, p + 4, sizeof a);
        memcpy(&b, cur + 4, sizeof b);
        if (!same_node(&a, &b) || memcmp(p + 4 + sizeof a, cur + 4 + sizeof b, gbytes + sizeof(hair__scalp_contour))) return 1;
    }
    return 0;
}

void hair__journal_close(hair_ctx *ctx)
{
    hair__record *r;
    unsigned char trailer[HAIR__TRAILER];
    uint32_t total;
    if (!ctx->journal_open) return;
    if (ctx->journal_overflow) {
        /* the change was too large for the journal: it stands, but nothing
         * before it can be undone any more (the slots' history is gone) */
        hair__journal_reset(ctx);
        ctx->journal_lost = 1;
        return;
    }
    if (!record_changed(ctx, record_at(ctx, ctx->journal_open_at))) {
        ctx->journal_open = 0;
        ctx->journal_used = ctx->journal_open_at; /* nothing changed: redo stays */
        return;
    }
    drop_redo(ctx); /* the open record moves down over them */
    ctx->journal_open = 0;
    r = record_at(ctx, ctx->journal_open_at);
    total = (uint32_t)(ctx->journal_used + HAIR__TRAILER - ctx->journal_open_at);
    memset(trailer, 0, sizeof trailer);
    memcpy(trailer, &total, 4);
    put(ctx, ctx->journal_used, trailer, sizeof trailer);
    ctx->journal_used += HAIR__TRAILER;
    r->bytes = total;
    ctx->journal_pos = ctx->journal_used;
    ctx->journal_undo_count++;
}

void hair__journal_discard(hair_ctx *ctx)
{
    if (!ctx->journal_open) return;
    ctx->journal_open = 0;
    /* the operation put the model back itself: the history still holds,
     * even when the record overflowed */
    ctx->journal_used = ctx->journal_open_at;
}

/* The strands below a restored cluster are made again too: what a cluster
 * gives its whole sub-tree (its curl, curl.c; its frizz, frizz.c) changes theirs without
 * their slots being in the record. Clears the restored marks. */
static void mark_restored_subtrees(hair_ctx *ctx)
{
    uint32_t s, p, n;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        hair__node *nd = &ctx->nodes[s];
        if (!(nd->flags & HAIR__NODE_ALIVE) || (nd->flags & HAIR__NODE_DIRTY)) continue;
        for (p = nd->parent, n = 0; p != HAIR__NONE && n < HAIR_MAX_DEPTH; p = ctx->nodes[p].parent, n++)
            if (ctx->nodes[p].flags & HAIR__NODE_RESTORED) {
                nd->flags |= HAIR__NODE_DIRTY;
                break;
            }
    }
    for (s = 0; s < ctx->desc.max_clusters; s++) ctx->nodes[s].flags &= ~HAIR__NODE_RESTORED;
}

/* Swaps a record's images and scalars with the model (undo or redo). */
static void apply_record(hair_ctx *ctx, hair__record *r, int undo)
{
    const size_t img = image_bytes(ctx->K), contour_at = 4 + sizeof(hair__node) + sizeof(float) * gc_floats(ctx->K);
    unsigned char *first = (unsigned char *)(r + 1);
    uint32_t i;
    for (i = 0; i < r->count; i++) {
        /* undo restores in reverse order of touching; the order does not
         * matter for correctness (each slot appears once) but keeps the
         * swap symmetric */
        uint32_t idx = undo ? r->count - 1 - i : i, slot;
        unsigned char *p = first + (size_t)idx * img;
        memcpy(&slot, p, 4);
        image_io(ctx, slot, p, 1);
    }
    swap_scalars(ctx, &r->scalars);
    ctx->change_serial++;
    for (i = 0; i < r->count; i++) {
        uint32_t slot;
        memcpy(&slot, first + (size_t)i * img, 4);
        if (ctx->nodes[slot].flags & HAIR__NODE_ALIVE) {
            ctx->nodes[slot].flags |= HAIR__NODE_DIRTY | HAIR__NODE_RESTORED;
            hair__gc_frames(ctx, slot);
        }
        /* a scalp contour moved back (an edit that moved roots, a contour
         * edit): the strands' owners are found again */
        if (memcmp(first + (size_t)i * img + contour_at, &ctx->scalp_contours[slot], sizeof(hair__scalp_contour))) ctx->owners_dirty = 1;
    }
    mark_restored_subtrees(ctx);
    if (r->flags & HAIR__REC_TOPOLOGY) ctx->owners_dirty = 1;
}

int hair__journal_revert(hair_ctx *ctx)
{
    if (!ctx->journal_open || ctx->journal_overflow) return 0;
    apply_record(ctx, record_at(ctx, ctx->journal_open_at), 1);
    ctx->journal_open = 0;
    ctx->journal_used = ctx->journal_open_at; /* the redo records stay */
    return 1;
}

hair_result hair_undo(hair_ctx *ctx)
{
    uint32_t total;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    r = hair__check_idle(ctx, "hair_undo");
    if (r) return r;
    if (!ctx->journal_undo_count) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_undo: nothing to undo");
    memcpy(&total, ctx->journal + ctx->journal_pos - HAIR__TRAILER, 4);
    ctx->journal_pos -= total;
    apply_record(ctx, record_at(ctx, ctx->journal_pos), 1);
    ctx->journal_undo_count--;
    ctx->journal_redo_count++;
    return HAIR_OK;
}

hair_result hair_redo(hair_ctx *ctx)
{
    hair__record *rec;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    r = hair__check_idle(ctx, "hair_redo");
    if (r) return r;
    if (!ctx->journal_redo_count) return hair__fail(HAIR__MSG(ctx), HAIR_E_STATE, "hair_redo: nothing to redo");
    rec = record_at(ctx, ctx->journal_pos);
    apply_record(ctx, rec, 0);
    ctx->journal_pos += rec->bytes;
    ctx->journal_undo_count++;
    ctx->journal_redo_count--;
    return HAIR_OK;
}

void hair_undo_get_state(const hair_ctx *ctx, hair_undo_state *out)
{
    if (!out) return;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (!ctx) return;
    out->undo_steps = ctx->journal_undo_count;
    out->redo_steps = ctx->journal_redo_count;
    out->bytes_used = (uint32_t)ctx->journal_pos;
    out->bytes_capacity = (uint32_t)ctx->journal_bytes;
    out->history_lost = ctx->journal_lost;
}

void hair_undo_clear(hair_ctx *ctx)
{
    if (!ctx || ctx->edit_open || ctx->brush_open) return;
    hair__journal_reset(ctx);
}
