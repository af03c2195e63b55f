/*
 * Tiny checking helpers shared by the C API conformance programs. Each failed check prints one line
 * naming the check, the expected and the actual value; a program exits non-zero if any check failed.
 */
#ifndef FIXPIPE_TESTS_API_CHECK_H
#define FIXPIPE_TESTS_API_CHECK_H

#include <stdio.h>
#include <string.h>

static int api_failures = 0;
static int api_checks = 0;

/* Stop printing after this many failures so one broken feature does not flood the log. */
#define API_MAX_REPORTS 60

static inline void api_fail_line(const char *what) {
    ++api_failures;
    if (api_failures <= API_MAX_REPORTS) {
        fprintf(stderr, "FAIL %s\n", what);
    }
}

static inline int check_int(const char *what, long long expected, long long got) {
    ++api_checks;
    if (expected != got) {
        char line[512];
        snprintf(line, sizeof line, "%s: expected %lld (0x%llx), got %lld (0x%llx)", what, expected,
                 (unsigned long long)expected, got, (unsigned long long)got);
        api_fail_line(line);
        return 0;
    }
    return 1;
}

/* Exact float comparison by bits (distinguishes -0 from +0). */
static inline int check_float_exact(const char *what, float expected, float got) {
    ++api_checks;
    if (memcmp(&expected, &got, sizeof got) != 0) {
        char line[512];
        snprintf(line, sizeof line, "%s: expected %.9g (%a), got %.9g (%a)", what, (double)expected,
                 (double)expected, (double)got, (double)got);
        api_fail_line(line);
        return 0;
    }
    return 1;
}

static inline int check_double_exact(const char *what, double expected, double got) {
    ++api_checks;
    if (memcmp(&expected, &got, sizeof got) != 0) {
        char line[512];
        snprintf(line, sizeof line, "%s: expected %.17g (%a), got %.17g (%a)", what, expected, expected, got, got);
        api_fail_line(line);
        return 0;
    }
    return 1;
}

static inline int check_true(const char *what, int condition) {
    ++api_checks;
    if (!condition) {
        api_fail_line(what);
        return 0;
    }
    return 1;
}

static inline int api_finish(const char *program) {
    if (api_failures) {
        fprintf(stderr, "%s: %d of %d checks failed\n", program, api_failures, api_checks);
        return 1;
    }
    printf("%s: all %d checks passed\n", program, api_checks);
    return 0;
}

#endif
