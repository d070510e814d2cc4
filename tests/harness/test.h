/* SPDX-License-Identifier: MIT */
/*
 * test.h - luz's small test framework.
 *
 * A test is written   TEST(name) { CHECK(...); CHECK_NEAR(a, b, tol); }
 * at file scope in any tests/unit/ file listed in a module.mk's TEST_SRC;
 * tests/harness/registry.sh collects the names into a table at build time.
 * The runner forks one child a test, so a crash fails that test only, and
 * ends with the line "N passed, N failed".
 */
#ifndef LZ_TEST_H
#define LZ_TEST_H

#include <math.h>
#include <stdio.h>
#include <string.h>

void lz_test_fail(const char *file, int line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
extern int lz_test_failures;

#define TEST(name) void lz_test_##name(void); void lz_test_##name(void)

#define CHECK(cond)                                                                   \
    do {                                                                              \
        if (!(cond))                                                                  \
            lz_test_fail(__FILE__, __LINE__, "CHECK(%s) failed", #cond);              \
    } while (0)

#define CHECK_EQ(a, b)                                                                \
    do {                                                                              \
        long long lz_a_ = (long long)(a), lz_b_ = (long long)(b);                     \
        if (lz_a_ != lz_b_)                                                           \
            lz_test_fail(__FILE__, __LINE__, "CHECK_EQ(%s, %s): %lld != %lld", #a, #b, \
                         lz_a_, lz_b_);                                               \
    } while (0)

#define CHECK_NEAR(a, b, tol)                                                          \
    do {                                                                               \
        double lz_a_ = (double)(a), lz_b_ = (double)(b), lz_t_ = (double)(tol);        \
        if (!(fabs(lz_a_ - lz_b_) <= lz_t_))                                           \
            lz_test_fail(__FILE__, __LINE__, "CHECK_NEAR(%s, %s, %s): %.17g vs %.17g", \
                         #a, #b, #tol, lz_a_, lz_b_);                                  \
    } while (0)

#define CHECK_STR(a, b)                                                                  \
    do {                                                                                 \
        const char *lz_a_ = (a), *lz_b_ = (b);                                           \
        if (!lz_a_ || !lz_b_ || strcmp(lz_a_, lz_b_) != 0)                               \
            lz_test_fail(__FILE__, __LINE__, "CHECK_STR(%s, %s): \"%s\" != \"%s\"", #a, #b, \
                         lz_a_ ? lz_a_ : "(null)", lz_b_ ? lz_b_ : "(null)");             \
    } while (0)

/* Substring check, for messages. */
#define CHECK_CONTAINS(hay, needle)                                                    \
    do {                                                                               \
        const char *lz_h_ = (hay), *lz_n_ = (needle);                                  \
        if (!lz_h_ || !strstr(lz_h_, lz_n_))                                           \
            lz_test_fail(__FILE__, __LINE__, "CHECK_CONTAINS(%s, %s): \"%s\" lacks \"%s\"", \
                         #hay, #needle, lz_h_ ? lz_h_ : "(null)", lz_n_);              \
    } while (0)

#endif
