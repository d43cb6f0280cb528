/*
 * A bounded slice of a libFuzzer target for `make test`, without clang's
 * libFuzzer: linked with one tests/fuzz/fuzz_NAME.c under ASan+UBSan, it
 * runs LLVMFuzzerTestOneInput on every seed in a corpus directory and then
 * on N mutations of them (bytes flipped, set, inserted, deleted, cut,
 * pieces of two seeds spliced) from a fixed random sequence, so every run
 * tries the same inputs. A crash or sanitizer report stops the process
 * and fails the test; `make fuzz` does the open-ended search.
 *
 *   fuzz-slice CORPUS_DIR MUTATIONS
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_SEEDS 256
#define SLICE_MAX_INPUT 16384

typedef struct seed {
    uint8_t *bytes;
    size_t len;
} seed;

static uint64_t rng = 0x9E3779B97F4A7C15ull;

static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)(rng >> 16);
}

static int read_seeds(const char *dir, seed *out)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[1024];
    int n = 0;
    if (!d) return -1;
    while ((e = readdir(d)) != NULL && n < MAX_SEEDS) {
        FILE *f;
        if (e->d_name[0] == '.') continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (!(f = fopen(path, "rb"))) continue;
        out[n].bytes = malloc(SLICE_MAX_INPUT);
        out[n].len = out[n].bytes ? fread(out[n].bytes, 1, SLICE_MAX_INPUT, f) : 0;
        fclose(f);
        if (out[n].bytes) n++;
    }
    closedir(d);
    return n;
}

/* One input in buf from the seeds; its length. */
static size_t mutate(const seed *seeds, int n, uint8_t *buf)
{
    const seed *s = &seeds[next() % (uint32_t)n], *o = &seeds[next() % (uint32_t)n];
    size_t len = s->len, k, count = 1 + next() % 8;
    memcpy(buf, s->bytes, len);
    for (k = 0; k < count; k++) {
        size_t at = len ? next() % len : 0;
        switch (next() % 7) {
        case 0: if (len) buf[at] ^= (uint8_t)(1u << (next() % 8)); break;
        case 1: if (len) buf[at] = (uint8_t)next(); break;
        case 2: if (len) buf[at] = (uint8_t)(next() % 2 ? 0xFF : 0x00); break;
        case 3: /* insert a byte */
            if (len < SLICE_MAX_INPUT) {
                memmove(buf + at + 1, buf + at, len - at);
                buf[at] = (uint8_t)next();
                len++;
            }
            break;
        case 4: /* delete a run */
            if (len) {
                size_t run = 1 + next() % 8;
                if (run > len - at) run = len - at;
                memmove(buf + at, buf + at + run, len - at - run);
                len -= run;
            }
            break;
        case 5: len = at; break; /* cut */
        default: /* splice the other seed's tail in */
            if (o->len) {
                size_t from = next() % o->len, take = o->len - from;
                if (at + take > SLICE_MAX_INPUT) take = SLICE_MAX_INPUT - at;
                memcpy(buf + at, o->bytes + from, take);
                len = at + take;
            }
            break;
        }
    }
    return len;
}

int main(int argc, char **argv)
{
    static seed seeds[MAX_SEEDS];
    static uint8_t buf[SLICE_MAX_INPUT + 1];
    long mutations = argc > 2 ? atol(argv[2]) : 1000, m;
    int n = argc > 1 ? read_seeds(argv[1], seeds) : -1, i;
    if (n <= 0) {
        fprintf(stderr, "fuzz-slice: no seeds in %s\n", argc > 1 ? argv[1] : "(no directory given)");
        return 2;
    }
    for (i = 0; i < n; i++) {
        uint8_t *copy = malloc(seeds[i].len ? seeds[i].len : 1); /* exactly its size: over-reads trip ASan */
        memcpy(copy, seeds[i].bytes, seeds[i].len);
        LLVMFuzzerTestOneInput(copy, seeds[i].len);
        free(copy);
    }
    for (m = 0; m < mutations; m++) {
        size_t len = mutate(seeds, n, buf);
        uint8_t *copy = malloc(len ? len : 1);
        memcpy(copy, buf, len);
        LLVMFuzzerTestOneInput(copy, len);
        free(copy);
    }
    printf("%s: %d seeds and %ld mutations, no crash\n", argv[1], n, mutations);
    for (i = 0; i < n; i++) free(seeds[i].bytes);
    return 0;
}
