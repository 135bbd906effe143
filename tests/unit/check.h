/* A minimal test harness: every check counts, the summary line is the plain
 * "N passed, N failed" that CI reads, and the exit status is non-zero when a
 * check failed. */
#ifndef CHUTEPERF_TEST_CHECK_H
#define CHUTEPERF_TEST_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_passed, check_failed;

#define CHECK(cond, ...)                                                    \
    do {                                                                    \
        if (cond) {                                                         \
            check_passed++;                                                 \
        } else {                                                            \
            check_failed++;                                                 \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                     \
            printf(__VA_ARGS__);                                            \
            printf("\n");                                                   \
        }                                                                   \
    } while (0)

/* |got - want| <= rel |want| */
#define CHECK_REL(got, want, rel, what)                                       \
    do {                                                                      \
        double g_ = (got), w_ = (want);                                       \
        CHECK(isfinite(g_) && fabs(g_ - w_) <= (rel) * fabs(w_),              \
              "%s: got %.9g, want %.9g (rel. tolerance %g, off by %.3g %%)", \
              what, g_, w_, (double)(rel), 100.0 * (g_ - w_) / w_);           \
    } while (0)

#define CHECK_CONTAINS(haystack, needle, what)                                   \
    CHECK(strstr((haystack), (needle)) != NULL, "%s: '%s' does not contain '%s'", \
          what, (haystack), (needle))

static int check_summary(const char *name)
{
    printf("%s: %d passed, %d failed\n", name, check_passed, check_failed);
    return check_failed ? 1 : 0;
}

#endif
