/*
 * bench_common.h: what the C benchmark programs share — the paper's ARX plant written in
 * C, the setpoint schedule of the closed loops, a monotonic clock and the median.
 *
 *   plant:     y(k) = -sum_i a_i y(k-i) + sum_i b_i u(k-i),  i = 1..3
 *              a = {-1.932, 1.092, -0.1577},  b = {0.001269, 0.0004517, -0.0003498}
 *   setpoint:  100 mm for 500 samples, then 20 mm for 500 samples, and so on (so the
 *              position keeps moving and the input goes in and out of saturation).
 *
 * Every program is C99 plus POSIX clock_gettime; header-only (static functions).
 */
#ifndef PFC_BENCH_COMMON_H
#define PFC_BENCH_COMMON_H

#include <stdlib.h>
#include <string.h>
#include <time.h>

#define BENCH_PLANT_ORDER 3

/* The paper's model (Ts = 0.01 s). */
static const double BENCH_PAPER_A[BENCH_PLANT_ORDER] = {-1.932, 1.092, -0.1577};
static const double BENCH_PAPER_B[BENCH_PLANT_ORDER] = {0.001269, 0.0004517, -0.0003498};

/* The ARX plant, at rest at the start. */
typedef struct {
    double y_past[BENCH_PLANT_ORDER]; /* y(k-1) .. y(k-3) */
    double u_past[BENCH_PLANT_ORDER]; /* u(k-1) .. u(k-3) */
} BenchPlant;

static inline void bench_plant_init(BenchPlant *p) {
    memset(p, 0, sizeof *p);
}

/* y(k): depends on inputs up to u(k-1) only. */
static inline double bench_plant_output(const BenchPlant *p) {
    double y = 0.0;
    int i;
    for (i = 0; i < BENCH_PLANT_ORDER; i++) {
        y += BENCH_PAPER_B[i] * p->u_past[i] - BENCH_PAPER_A[i] * p->y_past[i];
    }
    return y;
}

/* Applies u(k) and moves to sample k + 1. */
static inline void bench_plant_advance(BenchPlant *p, double u) {
    double y = bench_plant_output(p);
    int i;
    for (i = BENCH_PLANT_ORDER - 1; i > 0; i--) {
        p->y_past[i] = p->y_past[i - 1];
        p->u_past[i] = p->u_past[i - 1];
    }
    p->y_past[0] = y;
    p->u_past[0] = u;
}

/* The setpoint r(k), mm. */
static inline double bench_setpoint(long k) {
    return ((k / 500) % 2 == 0) ? 100.0 : 20.0;
}

/* Monotonic time in nanoseconds. */
static inline double bench_now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static inline int bench_compare_doubles(const void *a, const void *b) {
    double x = *(const double *)a;
    double y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median of v[0..n) (sorts v). */
static inline double bench_median(double *v, size_t n) {
    if (n == 0) {
        return 0.0;
    }
    qsort(v, n, sizeof *v, bench_compare_doubles);
    return (n % 2 == 1) ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Keeps the timed loops' results alive. */
static volatile double bench_sink;

/* ns per sample of the benchmarks' closed loop with a fixed gain in place of the
 * controller: the plant's own cost, subtracted from the closed-loop figures. */
static inline double bench_time_plant(long steps) {
    BenchPlant plant;
    double sum = 0.0, t0, t1;
    long k;
    bench_plant_init(&plant);
    t0 = bench_now_ns();
    for (k = 0; k < steps; k++) {
        double y = bench_plant_output(&plant);
        double u = 1.5 * bench_setpoint(k);
        sum += u + y;
        bench_plant_advance(&plant, u);
    }
    t1 = bench_now_ns();
    bench_sink = sum;
    return (t1 - t0) / (double)steps;
}

#endif
