/*
 * The test runner: runs every test of the tables in tests/suites.h, prints
 * one line per failure ("FAIL name (file:line): ...") and per skip ("SKIP
 * name: reason"), and the closing line "N passed, N failed, N skipped".
 * An optional argument runs only the tests whose name contains it. With
 * HAIR_TEST_NO_SKIP=1 in the environment (CI, where the shared data is
 * present) a skip counts as a failure.
 */
#include "test.h"
#include "context.h" /* hair__guards_check */

#include <stdarg.h>

int test__failed;
static int skipped;
static char skip_reason[256];
static const char *current;

void test__fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    test__failed = 1;
    fprintf(stderr, "FAIL %s (%s:%d): ", current, file, line);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n");
}

void test__skip(const char *fmt, ...)
{
    va_list ap;
    skipped = 1;
    va_start(ap, fmt);
    vsnprintf(skip_reason, sizeof skip_reason, fmt, ap);
    va_end(ap);
}

void test__check_guards(const hair_ctx *ctx, const char *call, const char *file, int line)
{
    char msg[256];
    if (!ctx || hair__guards_check(ctx, msg, sizeof msg) == HAIR_OK) return;
    fprintf(stderr, "FAIL %s (%s:%d): after %s: %s\n", current, file, line, call, msg);
    fprintf(stderr, "the context's memory is corrupt: stopping\n");
    abort();
}

hair_result test_guards_result(hair_result r, const hair_ctx *ctx, const char *call, const char *file, int line)
{
    test__check_guards(ctx, call, file, line);
    return r;
}

void test_guards_after(const hair_ctx *ctx, const char *call, const char *file, int line)
{
    test__check_guards(ctx, call, file, line);
}

static int skips_fail(void)
{
    const char *v = getenv("HAIR_TEST_NO_SKIP");
    return v && *v && strcmp(v, "0") != 0;
}

#define SUITE(name) extern const test_case name[];
#include "suites.h"
#undef SUITE

int main(int argc, char **argv)
{
    const test_case *suites[] = {
#define SUITE(name) name,
#include "suites.h"
#undef SUITE
        NULL};
    const char *filter = argc > 1 ? argv[1] : NULL;
    const int no_skip = skips_fail();
    int passed = 0, failed = 0, skips = 0, i, j;
    for (i = 0; suites[i]; i++) {
        for (j = 0; suites[i][j].name; j++) {
            if (filter && !strstr(suites[i][j].name, filter)) continue;
            current = suites[i][j].name;
            test__failed = 0;
            skipped = 0;
            suites[i][j].fn();
            test_ctx_free_all();
            if (test__failed) {
                failed++;
            } else if (skipped && no_skip) {
                fprintf(stderr, "FAIL %s: skipped (%s), and HAIR_TEST_NO_SKIP is set\n", current, skip_reason);
                failed++;
            } else if (skipped) {
                printf("SKIP %s: %s\n", current, skip_reason);
                skips++;
            } else {
                passed++;
            }
        }
    }
    printf("%d passed, %d failed, %d skipped\n", passed, failed, skips);
    return failed ? 1 : 0;
}
