/* The C tests' check macro: counts passed and failed checks and reports each failure with
 * its file, line and condition. Include once per test program. */
#ifndef PFC_TESTS_CHECK_H
#define PFC_TESTS_CHECK_H

#include <stdio.h>

static int passed = 0;
static int failed = 0;

#define CHECK(cond)                                                                  \
    do {                                                                             \
        if (cond) {                                                                  \
            passed++;                                                                \
        } else {                                                                     \
            failed++;                                                                \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                            \
    } while (0)

#endif
