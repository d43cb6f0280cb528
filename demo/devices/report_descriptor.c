/*
 * HID report descriptor parser (HID 1.11 §6.2.2 items, §5.8 report
 * layout). Walks the short items keeping the global state (with Push/Pop),
 * the local usages and the collection stack, and turns each Input, Output
 * and Feature main item into one report_item whose bit offset counts from
 * the start of its report's data. Long items are skipped. Where the spec
 * leaves room, the Linux HID core's reading is followed, since it is what
 * real descriptors were tested against:
 *  - a logical (physical) maximum is read unsigned unless the minimum is
 *    negative (so `25 FF` after `15 00` means 255, not -1);
 *  - a Unit Exponent of 0..15 is a 4-bit two's complement number;
 *  - 1- and 2-byte usages take the usage page in effect, and those at the
 *    end of the local list take the last Usage Page before the main item;
 *  - unknown global tags are errors, unknown local and main tags are not.
 */
#include "report_descriptor.h"

#include <stdio.h>
#include <string.h>

typedef struct globals {
    uint32_t usage_page;
    int32_t logical_min, physical_min;
    int32_t logical_max_s, physical_max_s; /* the maxima read both ways; */
    uint32_t logical_max_u, physical_max_u; /* the minima decide at the main item */
    int8_t unit_exponent;
    uint32_t unit;
    uint32_t report_size, report_count;
    uint32_t report_id;
} globals;

typedef struct locals {
    uint32_t usages[REPORT_ITEM_USAGES];
    uint32_t extended;                    /* bit i: usage i carried its own page */
    uint32_t count;                       /* declared, may exceed the stored */
    uint32_t usage_min, usage_max;
    int have_min, have_max, min_extended;
} locals;

typedef struct parser {
    report_descriptor *out;
    globals g;
    globals stack[REPORT_MAX_PUSH];
    int depth;
    locals l;
    int16_t open[REPORT_MAX_DEPTH];
    size_t open_at[REPORT_MAX_DEPTH];
    int open_n;
    int items_without_id;
    char *msg;
    size_t cap;
    size_t at; /* byte offset of the item being parsed */
} parser;

static int fail(parser *p, const char *fmt, unsigned long a, unsigned long b)
{
    char what[96];
    if (p->msg && p->cap) {
        snprintf(what, sizeof what, fmt, a, b);
        snprintf(p->msg, p->cap, "report descriptor byte %lu: %s", (unsigned long)p->at, what);
    }
    return -1;
}

static void add_usage(locals *l, uint32_t usage, int extended)
{
    if (l->count < REPORT_ITEM_USAGES) {
        l->usages[l->count] = usage;
        if (extended) l->extended |= 1u << l->count;
    }
    l->count++;
}

/* Usages declared before a later Usage Page in the same local set take that
 * page (the Linux HID core's hid_concatenate_last_usage_page): those after
 * the last usage already on it. (The extended flags are a mask, not a
 * byte array beside the usages: GCC 12.2 at -O1/-O2 dropped this loop's
 * stores when it walked both arrays with one induction variable --
 * local-pure-const took the address ivopts made for a NULL access.) */
static void complete_usages(locals *l, uint32_t page)
{
    uint32_t n = l->count < REPORT_ITEM_USAGES ? l->count : REPORT_ITEM_USAGES, i;
    for (i = n; i > 0; i--) {
        uint32_t u = l->usages[i - 1];
        if (l->extended >> (i - 1) & 1u) continue;
        if (u >> 16 == page) break;
        l->usages[i - 1] = page << 16 | (u & 0xFFFFu);
    }
}

static int32_t resolve_max(int32_t min, int32_t as_signed, uint32_t as_unsigned)
{
    if (min < 0) return as_signed;
    return as_unsigned > 0x7FFFFFFFu ? 0x7FFFFFFF : (int32_t)as_unsigned;
}

static int main_data(parser *p, int kind, uint32_t data)
{
    report_descriptor *d = p->out;
    uint32_t id = p->g.report_id, bits, *used;
    report_item *it;
    uint32_t i, stored;
    if (p->g.report_size > 256) return fail(p, "Report Size %lu is over 256", p->g.report_size, 0);
    if (p->g.report_count > REPORT_MAX_BYTES * 8u) return fail(p, "Report Count %lu is over %lu", p->g.report_count, REPORT_MAX_BYTES * 8u);
    bits = p->g.report_size * p->g.report_count;
    used = &d->report_bits[kind][id];
    if (*used + bits > REPORT_MAX_BYTES * 8u)
        return fail(p, "report %lu grows past %lu bytes", id, REPORT_MAX_BYTES);
    if (id == 0 && bits) p->items_without_id = 1;
    if (bits && !(data & REPORT_FLAG_CONSTANT)) {
        if (d->item_count >= REPORT_MAX_ITEMS) return fail(p, "more than %lu data items", REPORT_MAX_ITEMS, 0);
        it = &d->items[d->item_count++];
        memset(it, 0, sizeof *it);
        complete_usages(&p->l, p->g.usage_page);
        it->kind = (uint8_t)kind;
        it->report_id = (uint8_t)id;
        it->flags = (uint16_t)(data & 0x1FFu);
        it->bit_offset = *used;
        it->bit_size = (uint16_t)p->g.report_size;
        it->count = (uint16_t)p->g.report_count;
        it->logical_min = p->g.logical_min;
        it->logical_max = resolve_max(p->g.logical_min, p->g.logical_max_s, p->g.logical_max_u);
        it->physical_min = p->g.physical_min;
        it->physical_max = resolve_max(p->g.physical_min, p->g.physical_max_s, p->g.physical_max_u);
        if (it->physical_min == 0 && it->physical_max == 0) { /* HID 1.11 §6.2.2.7: none given */
            it->physical_min = it->logical_min;
            it->physical_max = it->logical_max;
        }
        it->unit_exponent = p->g.unit_exponent;
        it->unit = p->g.unit;
        it->collection = p->open_n ? p->open[p->open_n - 1] : -1;
        stored = p->l.count < REPORT_ITEM_USAGES ? p->l.count : REPORT_ITEM_USAGES;
        for (i = 0; i < stored; i++) it->usages[i] = p->l.usages[i];
        it->usage_count = (uint16_t)stored;
        it->usages_truncated = p->l.count > REPORT_ITEM_USAGES;
        if (p->l.have_min) {
            it->usage_min = p->l.usage_min;
            it->usage_max = p->l.have_max ? p->l.usage_max : p->l.usage_min;
        } else if (stored) {
            it->usage_min = it->usage_max = it->usages[0];
        }
    }
    *used += bits;
    return 0;
}

static int main_item(parser *p, unsigned tag, uint32_t data)
{
    report_descriptor *d = p->out;
    report_collection *c;
    switch (tag) {
    case 8: if (main_data(p, REPORT_INPUT, data)) return -1; break;
    case 9: if (main_data(p, REPORT_OUTPUT, data)) return -1; break;
    case 11: if (main_data(p, REPORT_FEATURE, data)) return -1; break;
    case 10: /* Collection */
        if (p->open_n >= REPORT_MAX_DEPTH) return fail(p, "collections nested deeper than %lu", REPORT_MAX_DEPTH, 0);
        if (d->collection_count >= REPORT_MAX_COLLECTIONS) return fail(p, "more than %lu collections", REPORT_MAX_COLLECTIONS, 0);
        complete_usages(&p->l, p->g.usage_page);
        c = &d->collections[d->collection_count];
        c->usage = p->l.count ? p->l.usages[0] : 0;
        c->type = (uint8_t)data;
        c->parent = p->open_n ? p->open[p->open_n - 1] : -1;
        p->open_at[p->open_n] = p->at;
        p->open[p->open_n++] = (int16_t)d->collection_count++;
        break;
    case 12: /* End Collection */
        if (!p->open_n) return fail(p, "End Collection without a Collection", 0, 0);
        p->open_n--;
        break;
    default: break; /* reserved main tags carry nothing we read */
    }
    memset(&p->l, 0, sizeof p->l);
    return 0;
}

static int global_item(parser *p, unsigned tag, uint32_t u, int32_t s)
{
    globals *g = &p->g;
    switch (tag) {
    case 0:
        if (u > 0xFFFFu) return fail(p, "Usage Page 0x%lx is over 16 bits", u, 0);
        g->usage_page = u;
        break;
    case 1: g->logical_min = s; break;
    case 2: g->logical_max_s = s; g->logical_max_u = u; break;
    case 3: g->physical_min = s; break;
    case 4: g->physical_max_s = s; g->physical_max_u = u; break;
    case 5:
        if (u <= 15) g->unit_exponent = (int8_t)(u < 8 ? (int)u : (int)u - 16);
        else if (s >= -128 && s <= 127) g->unit_exponent = (int8_t)s;
        else return fail(p, "Unit Exponent 0x%lx is out of range", u, 0);
        break;
    case 6: g->unit = u; break;
    case 7: g->report_size = u; break;
    case 8:
        if (u == 0 || u > 255) return fail(p, "Report ID %lu is not 1..255", u, 0);
        if (p->items_without_id) return fail(p, "Report ID %lu after reports without an ID", u, 0);
        g->report_id = u;
        p->out->uses_report_ids = 1;
        break;
    case 9: g->report_count = u; break;
    case 10:
        if (p->depth >= REPORT_MAX_PUSH) return fail(p, "Push nested deeper than %lu", REPORT_MAX_PUSH, 0);
        p->stack[p->depth++] = *g;
        break;
    case 11:
        if (!p->depth) return fail(p, "Pop without a Push", 0, 0);
        *g = p->stack[--p->depth];
        break;
    default: return fail(p, "unknown global item tag %lu", tag, 0);
    }
    return 0;
}

static void local_item(parser *p, unsigned tag, uint32_t u, size_t size)
{
    locals *l = &p->l;
    int extended = size == 4;
    uint32_t usage = extended ? u : (p->g.usage_page << 16 | (u & 0xFFFFu));
    switch (tag) {
    case 0: add_usage(l, usage, extended); break;
    case 1:
        l->usage_min = usage;
        l->have_min = 1;
        l->min_extended = extended;
        break;
    case 2:
        l->usage_max = usage;
        l->have_max = 1;
        if (l->have_min && l->usage_max >= l->usage_min) { /* a range stands for its usages, in order */
            uint64_t n = (uint64_t)l->usage_max - l->usage_min + 1, k;
            for (k = 0; k < n && l->count < REPORT_ITEM_USAGES; k++) add_usage(l, l->usage_min + (uint32_t)k, l->min_extended);
            l->count += (uint32_t)(n - k < 0x100000u ? n - k : 0x100000u); /* the rest, counted only */
        }
        break;
    default: break; /* designators, strings, delimiters: nothing we read */
    }
}

int report_descriptor_parse(const uint8_t *bytes, size_t len, report_descriptor *out, char *msg, size_t cap)
{
    parser p;
    size_t i = 0;
    memset(out, 0, sizeof *out);
    memset(&p, 0, sizeof p);
    p.out = out;
    p.msg = msg;
    p.cap = cap;
    if (msg && cap) msg[0] = 0;
    if (!bytes || len == 0) { fail(&p, "the descriptor is empty", 0, 0); goto bad; }
    if (len > REPORT_DESCRIPTOR_MAX_BYTES) { fail(&p, "the descriptor is %lu bytes, over %lu", (unsigned long)len, REPORT_DESCRIPTOR_MAX_BYTES); goto bad; }
    while (i < len) {
        uint8_t b = bytes[i];
        size_t size = (size_t)(b & 3u) == 3 ? 4 : (size_t)(b & 3u), k;
        unsigned type = (b >> 2) & 3u, tag = b >> 4;
        uint32_t u = 0;
        int32_t s;
        p.at = i;
        if (b == 0xFE) { /* long item: size, tag, data */
            if (i + 3 > len || i + 3 + bytes[i + 1] > len) { fail(&p, "long item runs past the end", 0, 0); goto bad; }
            i += 3 + (size_t)bytes[i + 1];
            continue;
        }
        if (i + 1 + size > len) { fail(&p, "item 0x%02lx needs %lu data bytes past the end", b, (unsigned long)size); goto bad; }
        for (k = 0; k < size; k++) u |= (uint32_t)bytes[i + 1 + k] << (8 * k);
        if (size == 1) s = (int8_t)u;
        else if (size == 2) s = (int16_t)u;
        else s = (int32_t)u;
        i += 1 + size;
        if (type == 0) {
            if (main_item(&p, tag, u)) goto bad;
        } else if (type == 1) {
            if (global_item(&p, tag, u, s)) goto bad;
        } else if (type == 2) {
            local_item(&p, tag, u, size);
        } else {
            fail(&p, "reserved item type in 0x%02lx", b, 0);
            goto bad;
        }
    }
    if (p.open_n) {
        p.at = p.open_at[p.open_n - 1];
        fail(&p, "this Collection is never closed", 0, 0);
        goto bad;
    }
    return 0;
bad:
    memset(out, 0, sizeof *out);
    return -1;
}

uint32_t report_item_usage(const report_item *it, uint32_t index)
{
    if (it->usage_count == 0) return 0;
    if (index < it->usage_count) return it->usages[index];
    if (it->usages_truncated) return 0; /* declared, not stored: unknown rather than wrong */
    return it->usages[it->usage_count - 1];
}

size_t report_length(const report_descriptor *d, int kind, uint8_t report_id)
{
    uint32_t bits;
    if (kind < 0 || kind > 2) return 0;
    bits = d->report_bits[kind][report_id];
    if (!bits) return 0;
    return (bits + 7) / 8 + (d->uses_report_ids ? 1 : 0);
}

int report_field_from_item(const report_item *it, uint32_t index, report_field *out)
{
    memset(out, 0, sizeof *out);
    if (index >= it->count || it->bit_size == 0 || it->bit_size > 32) return -1;
    out->present = 1;
    out->report_id = it->report_id;
    out->is_signed = it->logical_min < 0;
    out->bit_size = (uint8_t)it->bit_size;
    out->bit_offset = it->bit_offset + index * it->bit_size;
    out->logical_min = it->logical_min;
    out->logical_max = it->logical_max;
    out->physical_min = it->physical_min;
    out->physical_max = it->physical_max;
    out->unit_exponent = it->unit_exponent;
    out->unit = it->unit;
    return 0;
}

int report_field_read(const report_field *f, int with_id, const uint8_t *rep, size_t len, int32_t *value)
{
    size_t start, end, bit;
    uint32_t v = 0, k;
    if (!f->present || f->bit_size == 0 || f->bit_size > 32 || !rep) return -1;
    start = (size_t)f->bit_offset + (with_id ? 8u : 0u);
    end = start + f->bit_size;
    if ((end + 7) / 8 > len) return -1;
    if (with_id && rep[0] != f->report_id) return -1;
    for (k = 0, bit = start; bit < end; bit++, k++)
        v |= (uint32_t)((rep[bit / 8] >> (bit % 8)) & 1u) << k;
    if (f->is_signed && f->bit_size < 32 && (v >> (f->bit_size - 1)) & 1u)
        v |= ~0u << f->bit_size; /* sign-extend */
    *value = (int32_t)v;
    return 0;
}

int report_field_write(const report_field *f, int with_id, uint8_t *buf, size_t len, int32_t value)
{
    size_t start, end, bit;
    uint32_t v = (uint32_t)value, k;
    if (!f->present || f->bit_size == 0 || f->bit_size > 32 || !buf) return -1;
    start = (size_t)f->bit_offset + (with_id ? 8u : 0u);
    end = start + f->bit_size;
    if ((end + 7) / 8 > len) return -1;
    if (with_id) buf[0] = f->report_id;
    for (k = 0, bit = start; bit < end; bit++, k++) {
        uint8_t m = (uint8_t)(1u << (bit % 8));
        if ((v >> k) & 1u) buf[bit / 8] |= m;
        else buf[bit / 8] &= (uint8_t)~m;
    }
    return 0;
}

float report_field_unit_interval(const report_field *f, int32_t value)
{
    double span = (double)f->logical_max - (double)f->logical_min, t;
    if (span <= 0) return 0;
    t = ((double)value - (double)f->logical_min) / span;
    return t < 0 ? 0.0f : t > 1 ? 1.0f : (float)t;
}

int report_item_read(const report_descriptor *d, const report_item *it, uint32_t index, const uint8_t *rep, size_t len,
                     int32_t *value)
{
    report_field f;
    if (report_field_from_item(it, index, &f)) return -1;
    return report_field_read(&f, d->uses_report_ids, rep, len, value);
}

int report_collection_within(const report_descriptor *d, int c, uint32_t usage)
{
    int guard = 0;
    while (c >= 0 && (uint32_t)c < d->collection_count && guard++ < REPORT_MAX_DEPTH) {
        if (d->collections[c].usage == usage) return 1;
        c = d->collections[c].parent;
    }
    return 0;
}

uint32_t report_collection_application(const report_descriptor *d, int c)
{
    uint32_t app = 0;
    int guard = 0;
    while (c >= 0 && (uint32_t)c < d->collection_count && guard++ < REPORT_MAX_DEPTH) {
        if (d->collections[c].type == 1) app = d->collections[c].usage;
        c = d->collections[c].parent;
    }
    return app;
}
