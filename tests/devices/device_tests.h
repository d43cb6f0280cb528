/*
 * Shared by the device tests: the CHECK macros of tests/test.h and the
 * fixtures of tests/data/devices read into memory.
 */
#ifndef HAIR_DEVICE_TESTS_H
#define HAIR_DEVICE_TESTS_H

#include "../test.h"

#include "hid_recording.h"

#include <stddef.h>
#include <stdint.h>

#define FIXTURE_MAX_EVENTS 64

typedef struct fixture_event {
    double time;
    uint8_t bytes[64];
    size_t len;
} fixture_event;

typedef struct fixture {
    char name[RECORDING_MAX_TEXT];
    uint16_t vendor, product;
    uint8_t descriptor[RECORDING_MAX_BYTES];
    size_t descriptor_len;
    fixture_event events[FIXTURE_MAX_EVENTS];
    size_t event_count;
} fixture;

/* tests/data/devices/FILE read through the recording reader; 0, or -1
 * with the reason on stderr. */
int fixture_load(const char *file, fixture *out);
/* A copy of bytes at the very end of a malloc'd block, so a read past
 * the end trips the sanitizer. free() the result. */
uint8_t *at_end_of_block(const void *bytes, size_t len);

#endif
