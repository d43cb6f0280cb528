/*
 * HID report descriptors (Device Class Definition for HID 1.11, §6.2.2):
 * the bytes a device sends to say how its reports are laid out, parsed into
 * a list of report items (one per Input, Output or Feature main item) with
 * their report ID, bit offset, size, count, usages, logical and physical
 * ranges, unit and enclosing collection. The pen and 3D-mouse layers find
 * their fields in it; report_item_read takes one value out of a report.
 *
 * Pure C99, no allocation: the caller owns the report_descriptor (about
 * 30 KB; keep it off small stacks). Input is untrusted: every malformed
 * descriptor is rejected with a message naming the byte offset and what
 * was wrong, and a report too short for a field is never read past its end.
 */
#ifndef HAIR_DEVICES_REPORT_DESCRIPTOR_H
#define HAIR_DEVICES_REPORT_DESCRIPTOR_H

#include <stddef.h>
#include <stdint.h>

#define REPORT_DESCRIPTOR_MAX_BYTES 4096 /* HID_MAX_DESCRIPTOR_SIZE of Linux */
#define REPORT_MAX_BYTES 4096            /* one report's data, the ID byte excluded */
#define REPORT_MAX_ITEMS 192
#define REPORT_MAX_COLLECTIONS 64
#define REPORT_MAX_DEPTH 16              /* nested collections */
#define REPORT_MAX_PUSH 8                /* Push items without a Pop */
#define REPORT_ITEM_USAGES 16            /* usages stored per item; later elements read as usage 0 */

/* report kinds */
#define REPORT_INPUT 0
#define REPORT_OUTPUT 1
#define REPORT_FEATURE 2

/* main item data bits (HID 1.11 §6.2.2.5) */
#define REPORT_FLAG_CONSTANT 0x001u
#define REPORT_FLAG_VARIABLE 0x002u      /* else an array of usage indices */
#define REPORT_FLAG_RELATIVE 0x004u
#define REPORT_FLAG_NULL_STATE 0x040u

typedef struct report_collection {
    uint32_t usage;   /* page << 16 | id; 0 when the collection names none */
    uint8_t type;     /* 0 physical, 1 application, 2 logical, ... */
    int16_t parent;   /* index of the enclosing collection, -1 at top level */
} report_collection;

typedef struct report_item {
    uint8_t kind;          /* REPORT_INPUT, REPORT_OUTPUT, REPORT_FEATURE */
    uint8_t report_id;     /* 0 when the descriptor uses no report IDs */
    uint16_t flags;        /* REPORT_FLAG_* */
    uint32_t bit_offset;   /* of element 0 in the report's data (after the ID byte) */
    uint16_t bit_size;     /* per element, 1..256 (values of 1..32 bits can be read) */
    uint16_t count;        /* elements */
    int32_t logical_min, logical_max;
    int32_t physical_min, physical_max; /* equal to the logical range when the descriptor gave none */
    int8_t unit_exponent;  /* value x 10^unit_exponent is in `unit` */
    uint32_t unit;
    int16_t collection;    /* innermost enclosing collection, -1 for none */
    uint16_t usage_count;  /* usages stored below */
    uint8_t usages_truncated; /* the item declared more usages than REPORT_ITEM_USAGES */
    uint32_t usages[REPORT_ITEM_USAGES]; /* element i has usages[min(i, usage_count - 1)] */
    uint32_t usage_min, usage_max;       /* array items: usage of value v is usage_min + v - logical_min */
} report_item;

typedef struct report_descriptor {
    uint32_t item_count, collection_count;
    int uses_report_ids;
    report_item items[REPORT_MAX_ITEMS];
    report_collection collections[REPORT_MAX_COLLECTIONS];
    uint32_t report_bits[3][256]; /* data bits of each (kind, report ID) */
} report_descriptor;

/* Parses len bytes. Returns 0, or -1 with msg (cap bytes, may be NULL)
 * saying what was wrong and where ("byte 17: Report Size 300 is over
 * 256"); *out is then empty. */
int report_descriptor_parse(const uint8_t *bytes, size_t len, report_descriptor *out, char *msg, size_t cap);

/* The usage of element index of an item (0 when unknown). */
uint32_t report_item_usage(const report_item *it, uint32_t index);

/* Bytes of a report of this kind and ID, the ID byte included when the
 * descriptor uses IDs; 0 when the descriptor declares no such report. */
size_t report_length(const report_descriptor *d, int kind, uint8_t report_id);

/* Element index of item it from report rep (len bytes, as hidraw gives it:
 * the report ID at rep[0] when the descriptor uses IDs), sign-extended when
 * the logical minimum is negative. Returns 0, or -1 when the report is
 * too short for the element, the element is over 32 bits or index is past
 * the item's count. Never reads past rep[len - 1]. */
int report_item_read(const report_descriptor *d, const report_item *it, uint32_t index, const uint8_t *rep, size_t len,
                     int32_t *value);

/* One element of an item, standing alone (a layout keeps these and can
 * drop the descriptor): where its bits are and how to read them. */
typedef struct report_field {
    uint8_t present;       /* 0: the device has no such field */
    uint8_t report_id;
    uint8_t is_signed;     /* logical minimum < 0: sign-extend */
    uint8_t bit_size;      /* 1..32 */
    uint32_t bit_offset;   /* in the report's data, after the ID byte */
    int32_t logical_min, logical_max;
    int32_t physical_min, physical_max;
    int8_t unit_exponent;
    uint32_t unit;
} report_field;

/* Element index of it as a field; -1 when it cannot be read (over 32
 * bits, index past the count). */
int report_field_from_item(const report_item *it, uint32_t index, report_field *out);
/* The field's value from report rep (len bytes; with_id: rep[0] is the
 * report ID, which must be the field's). 0, or -1 when too short. */
int report_field_read(const report_field *f, int with_id, const uint8_t *rep, size_t len, int32_t *value);
/* Sets the field's bits in a report being built (a feature report to
 * send). 0, or -1 when buf is too short. */
int report_field_write(const report_field *f, int with_id, uint8_t *buf, size_t len, int32_t value);
/* (value - logical_min) / (logical_max - logical_min), clamped to [0, 1]. */
float report_field_unit_interval(const report_field *f, int32_t value);

/* 1 when collection c or one enclosing it has this usage. */
int report_collection_within(const report_descriptor *d, int c, uint32_t usage);
/* The usage of the outermost application collection enclosing c, 0 for none. */
uint32_t report_collection_application(const report_descriptor *d, int c);

#endif
