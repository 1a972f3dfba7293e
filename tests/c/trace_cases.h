/*
 * trace_cases.h: the closed loops whose every sample the trace masters print
 * (tests/dist/fmu_trace.c through FMI 2, tests/c/fmu3_master.c --trace through FMI 3), in
 * one format, so that their outputs can be compared byte for byte across FMI versions and
 * platforms. Value references are the same in both FMI versions' modelDescription.xml.
 * Include once per test program.
 */
#ifndef PFC_TESTS_TRACE_CASES_H
#define PFC_TESTS_TRACE_CASES_H

#include <stdint.h>
#include <stdio.h>
#include <string.h>

enum { PFC_SETPOINT = 1, PFC_POSITION = 2, PFC_U = 3, PFC_ALPHA = 13, PFC_N1 = 14,
       PFC_N1_USED = 15, PFC_OBSERVER = 16, PFC_OFFSET_FREE = 37 };
enum { IPA_U = 1, IPA_POSITION = 2, IPA_PRESET = 4 };

#define TRACE_TS 0.01
#define TRACE_STEPS 600

/* One closed loop: alpha, coincidence horizon (0 = automatic), observer (1 full, 2
 * reduced), offset-free or not (0, 1), plant preset (1 the paper's linear ARX, 2 realistic). */
typedef struct {
    double alpha;
    int n1, observer, preset, offset_free;
} TraceCase;

static const TraceCase trace_cases[] = {
    {0.90, 8, 2, 1, 0}, {0.95, 8, 1, 1, 0}, {0.99, 0, 2, 2, 0}, {0.97, 8, 1, 2, 1},
    {0.93, 0, 1, 2, 1},
};

#define TRACE_CASES (sizeof trace_cases / sizeof trace_cases[0])

/* The setpoint at sample k: a step to 100 mm, then down to 40 mm. */
static double trace_setpoint(int k) { return k < 350 ? 100.0 : 40.0; }

/* One sample's line: "<case> <k> <u bits> <y bits>" (hex bit patterns of the doubles). */
static void trace_print(int n, int k, double u, double y) {
    uint64_t bu, by;
    memcpy(&bu, &u, sizeof bu);
    memcpy(&by, &y, sizeof by);
    printf("%d %d %016llx %016llx\n", n, k, (unsigned long long)bu, (unsigned long long)by);
}

#endif
