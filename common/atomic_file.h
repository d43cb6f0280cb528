/*
 * Writing a file so that a crash never leaves a half-written one in its
 * place: the bytes go to a temporary file in the same directory, which is
 * flushed to disk and renamed over the target, then the directory is
 * flushed. Returns 0, or -1 with a message naming the path and the reason.
 */
#ifndef HAIR_COMMON_ATOMIC_FILE_H
#define HAIR_COMMON_ATOMIC_FILE_H

#include <stddef.h>

int atomic_write_file(const char *path, const void *bytes, size_t len, char *err, size_t err_cap);

#endif
