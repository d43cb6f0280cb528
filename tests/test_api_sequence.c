/* Sequences of public calls (tests/fuzz/api_sequence.c, the decoder of the
 * libFuzzer target fuzz_api): the seed corpus, then a few thousand random
 * inputs from a fixed seed, each checked call by call. make fuzz runs the
 * same decoder for as long as asked. */
#include "test.h"
#include "fuzz/api_sequence.h"

#include <dirent.h>

#define CORPUS "tests/fuzz/corpus/api"

/* Every file of the seed corpus passes (the reproductions of the crashes
 * the fuzzer was written after among them). */
static void api_sequence_seed_corpus(void)
{
    DIR *dir = opendir(CORPUS);
    struct dirent *e;
    char why[512], path[512];
    uint32_t files = 0;
    CHECK_MSG(dir != NULL, "no %s (run from the repository root)", CORPUS);
    while ((e = readdir(dir)) != NULL) {
        api_sequence_stats st;
        unsigned char *b;
        size_t n;
        int bad;
        if (e->d_name[0] == '.') continue;
        snprintf(path, sizeof path, "%s/%s", CORPUS, e->d_name);
        b = test_read_whole_file(path, &n);
        if (!b) continue;
        bad = api_sequence_run(b, n, &st, why, sizeof why);
        free(b);
        if (bad) {
            closedir(dir);
            CHECK_MSG(0, "%s: %s", e->d_name, why);
        }
        files++;
    }
    closedir(dir);
    CHECK(files >= 2);
}

static uint32_t pcg(uint64_t *state)
{
    uint64_t old = *state;
    uint32_t x, rot;
    *state = old * 6364136223846793005ull + 1442695040888963407ull;
    x = (uint32_t)(((old >> 18) ^ old) >> 27);
    rot = (uint32_t)(old >> 59);
    return (x >> rot) | (x << ((32 - rot) & 31));
}

/* Random inputs of 16..400 bytes: bounded in count and in time. */
static void api_sequence_random(void)
{
#ifdef HAIR_DEBUG_GUARDS
    const uint32_t runs = 1500; /* the sanitizer build is slower */
#else
    const uint32_t runs = 4000;
#endif
    uint64_t rng = 0x5eed2026ull;
    unsigned char buf[400];
    char why[512];
    uint32_t i, j, calls = 0, failed_calls = 0, updates = 0, undone = 0, exact = 0, brushed = 0;
    for (i = 0; i < runs; i++) {
        api_sequence_stats st;
        uint32_t n = 16 + pcg(&rng) % (sizeof buf - 15);
        for (j = 0; j < n; j++) buf[j] = (unsigned char)pcg(&rng);
        CHECK_MSG(!api_sequence_run(buf, n, &st, why, sizeof why), "random input %u (%u bytes): %s", i, n, why);
        calls += st.calls;
        failed_calls += st.failed_calls;
        updates += st.updates;
        undone += st.undone;
        exact += st.exact_end;
        brushed += st.brushed;
    }
    printf("  api sequences: %u random inputs, %u calls (%u refused), %u strand updates checked, %u steps undone at the end,"
           " %u back to the first state, %u brush samples that changed clusters\n",
           runs, calls, failed_calls, updates, undone, exact, brushed);
}

const test_case api_sequence_tests[] = {
    {"api_sequence_seed_corpus", api_sequence_seed_corpus},
    {"api_sequence_random", api_sequence_random},
    {NULL, NULL},
};
