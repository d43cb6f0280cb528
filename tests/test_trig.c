/* Tabulated trig against libm: the error bounds stated in hair.h (§8). */
#include "test.h"

static double max_err_sincos(double lo, double hi, long n, double *worst_x)
{
    double worst = 0;
    long i;
    for (i = 0; i <= n; i++) {
        float x = (float)(lo + (hi - lo) * (double)i / (double)n);
        float s, c;
        double es, ec;
        hair_sincosf(x, &s, &c);
        es = fabs((double)s - sin((double)x));
        ec = fabs((double)c - cos((double)x));
        if (es > worst) { worst = es; *worst_x = x; }
        if (ec > worst) { worst = ec; *worst_x = x; }
    }
    return worst;
}

static void trig_sincos_error_bound(void)
{
    double wx = 0, e;
    /* dense over a few periods, then spread over the whole stated domain */
    e = max_err_sincos(-4 * M_PI, 4 * M_PI, 2000000, &wx);
    CHECK_MSG(e <= HAIR_TRIG_SINCOS_MAX_ERROR, "sin/cos error %.3g at x = %.9g", e, wx);
    e = max_err_sincos(-16777216.0, 16777216.0, 1000003, &wx);
    CHECK_MSG(e <= HAIR_TRIG_SINCOS_MAX_ERROR, "sin/cos error %.3g at x = %.9g", e, wx);
    printf("  trig: max |sin, cos error| = %.3g (bound %.3g)\n", e, (double)HAIR_TRIG_SINCOS_MAX_ERROR);
}

static void trig_sin_cos_agree(void)
{
    int i;
    for (i = 0; i < 10000; i++) {
        float x = (float)(i - 5000) * 0.00137f, s, c;
        hair_sincosf(x, &s, &c);
        CHECK(s == hair_sinf(x) && c == hair_cosf(x));
        CHECK_NEAR(s * s + c * c, 1.0, 2 * HAIR_TRIG_SINCOS_MAX_ERROR);
        CHECK_NEAR(hair_sinf(-x), -s, 2 * HAIR_TRIG_SINCOS_MAX_ERROR);
    }
    CHECK(isnan(hair_sinf(NAN)));
    /* far beyond the stated domain: defined, in range */
    {
        static const float big[] = {1e20f, -1e20f, 1e30f, -3e38f, 16777216.0f * 4096.0f};
        size_t k;
        for (k = 0; k < sizeof big / sizeof big[0]; k++) {
            float s, c;
            hair_sincosf(big[k], &s, &c);
            CHECK(s >= -1 && s <= 1 && c >= -1 && c <= 1);
        }
    }
    CHECK(isnan(hair_cosf(INFINITY)));
}

static void trig_acos_whole_domain(void)
{
    double worst = 0, wx = 0;
    long i, n = 4000000;
    float x;
    for (i = 0; i <= n; i++) {
        double e;
        x = (float)(-1.0 + 2.0 * (double)i / (double)n);
        e = fabs((double)hair_acosf(x) - acos((double)x));
        if (e > worst) { worst = e; wx = x; }
    }
    /* every float in the last 2^-10 before +-1, where acos is steepest */
    for (x = 1.0f; x > 1.0f - 1.0f / 1024; x = nextafterf(x, 0)) {
        double e = fabs((double)hair_acosf(x) - acos((double)x));
        double e2 = fabs((double)hair_acosf(-x) - acos((double)-x));
        if (e > worst) { worst = e; wx = x; }
        if (e2 > worst) { worst = e2; wx = -x; }
    }
    CHECK_MSG(worst <= HAIR_TRIG_ACOS_MAX_ERROR, "acos error %.3g at x = %.9g", worst, wx);
    CHECK(hair_acosf(1.5f) == 0.0f);
    CHECK(fabs(hair_acosf(-2.0f) - M_PI) < 1e-6);
    CHECK(isnan(hair_acosf(NAN)));
    printf("  trig: max |acos error| = %.3g (bound %.3g)\n", worst, (double)HAIR_TRIG_ACOS_MAX_ERROR);
}

static void trig_atan2_all_quadrants(void)
{
    double worst = 0;
    unsigned seed = 12345;
    long i;
    for (i = 0; i < 2000000; i++) {
        float y, x, ey, ex;
        double e;
        /* random mantissas over a wide range of exponents and signs */
        seed = seed * 1103515245u + 12345u;
        ey = (float)((int)(seed >> 8) % 60 - 30);
        seed = seed * 1103515245u + 12345u;
        ex = (float)((int)(seed >> 8) % 60 - 30);
        seed = seed * 1103515245u + 12345u;
        y = ldexpf((float)(seed >> 9) / 8388608.0f - 1.0f, (int)ey);
        seed = seed * 1103515245u + 12345u;
        x = ldexpf((float)(seed >> 9) / 8388608.0f - 1.0f, (int)ex);
        e = fabs((double)hair_atan2f(y, x) - atan2((double)y, (double)x));
        if (e > worst) worst = e;
    }
    CHECK_MSG(worst <= HAIR_TRIG_ATAN2_MAX_ERROR, "atan2 error %.3g", worst);
    CHECK(hair_atan2f(0.0f, 0.0f) == 0.0f);
    CHECK(fabs(hair_atan2f(0.0f, -1.0f) - M_PI) < 1e-6);
    CHECK(fabs(hair_atan2f(-0.0f, -1.0f) + M_PI) < 1e-6);
    CHECK(fabs(hair_atan2f(INFINITY, 1.0f) - M_PI_2) < 1e-6);
    CHECK(fabs(hair_atan2f(-INFINITY, -INFINITY) + 0.75 * M_PI) < 1e-6);
    CHECK(isnan(hair_atan2f(NAN, 1.0f)));
    printf("  trig: max |atan2 error| = %.3g (bound %.3g)\n", worst, (double)HAIR_TRIG_ATAN2_MAX_ERROR);
}

const test_case trig_tests[] = {
    {"trig_sincos_error_bound", trig_sincos_error_bound},
    {"trig_sin_cos_agree", trig_sin_cos_agree},
    {"trig_acos_whole_domain", trig_acos_whole_domain},
    {"trig_atan2_all_quadrants", trig_atan2_all_quadrants},
    {NULL, NULL},
};
