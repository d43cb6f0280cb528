/* Atomic file writes: temporary file, fsync, rename, fsync of the directory. */
#define _POSIX_C_SOURCE 200809L
#include "atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void dir_of(const char *path, char *dir, size_t cap)
{
    const char *slash = strrchr(path, '/');
    size_t n;
    if (!slash) {
        snprintf(dir, cap, ".");
        return;
    }
    n = (size_t)(slash - path);
    if (n == 0) n = 1; /* the root directory */
    if (n >= cap) n = cap - 1;
    memcpy(dir, path, n);
    dir[n] = '\0';
}

int atomic_write_file(const char *path, const void *bytes, size_t len, char *err, size_t err_cap)
{
    char tmp[4096], dir[4096];
    const unsigned char *p = (const unsigned char *)bytes;
    size_t left = len;
    int fd, dfd;
    if (snprintf(tmp, sizeof tmp, "%s.tmp-%ld", path, (long)getpid()) >= (int)sizeof tmp) {
        snprintf(err, err_cap, "%s: path too long", path);
        return -1;
    }
    fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) {
        snprintf(err, err_cap, "%s: cannot create %s: %s", path, tmp, strerror(errno));
        return -1;
    }
    while (left) {
        ssize_t w = write(fd, p, left);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            snprintf(err, err_cap, "%s: write failed: %s", path, w < 0 ? strerror(errno) : "no progress");
            close(fd);
            unlink(tmp);
            return -1;
        }
        p += w;
        left -= (size_t)w;
    }
    if (fsync(fd) != 0) {
        snprintf(err, err_cap, "%s: fsync failed: %s", path, strerror(errno));
        close(fd);
        unlink(tmp);
        return -1;
    }
    close(fd);
    if (rename(tmp, path) != 0) {
        snprintf(err, err_cap, "%s: rename from %s failed: %s", path, tmp, strerror(errno));
        unlink(tmp);
        return -1;
    }
    dir_of(path, dir, sizeof dir);
    dfd = open(dir, O_RDONLY);
    if (dfd >= 0) {
        fsync(dfd); /* some file systems refuse; the rename itself stands */
        close(dfd);
    }
    return 0;
}
