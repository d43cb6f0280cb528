/*
 * The input of the device fuzz targets: a selector byte, a descriptor of
 * length d (2 bytes, little-endian), d descriptor bytes, then reports, each
 * a length byte and that many bytes (the last one cut where the input
 * ends). Each piece is copied into a block of exactly its size, so an
 * over-read trips ASan. Seeds: tests/fuzz/corpus/NAME, made from the
 * fixtures in tests/data/devices.
 */
#ifndef HAIR_FUZZ_DEVICE_INPUT_H
#define HAIR_FUZZ_DEVICE_INPUT_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct device_input {
    const uint8_t *data;
    size_t size, pos;
} device_input;

/* The selector and the descriptor (a malloc'd copy, NULL when empty). */
static inline uint8_t *device_input_begin(device_input *in, const uint8_t *data, size_t size, uint8_t *selector, size_t *desc_len)
{
    uint8_t *d = NULL;
    size_t n = 0;
    in->data = data;
    in->size = size;
    in->pos = size;
    *selector = size > 0 ? data[0] : 0;
    *desc_len = 0;
    if (size < 3) return NULL;
    n = (size_t)(data[1] | data[2] << 8);
    if (n > size - 3) n = size - 3;
    in->pos = 3 + n;
    if (n && (d = malloc(n)) != NULL) {
        memcpy(d, data + 3, n);
        *desc_len = n;
    }
    return d;
}

/* The next report (a malloc'd copy of *len bytes, possibly 0), NULL at the end. */
static inline uint8_t *device_input_next(device_input *in, size_t *len)
{
    size_t n;
    uint8_t *r;
    if (in->pos >= in->size) return NULL;
    n = in->data[in->pos++];
    if (n > in->size - in->pos) n = in->size - in->pos;
    r = malloc(n ? n : 1);
    if (!r) return NULL;
    memcpy(r, in->data + in->pos, n);
    in->pos += n;
    *len = n;
    return r;
}

#endif
