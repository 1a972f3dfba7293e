/*
 * closed_loop.c: the paper's PFC position controller, through the C API, against the
 * paper's ARX model of the pneumatic actuator written here in C.
 *
 *   plant:  y(k) = -sum_i a_i y(k-i) + sum_i b_i u(k-i),   i = 1..3
 *           a = {-1.932, 1.092, -0.1577},  b = {0.001269, 0.0004517, -0.0003498}
 *   run:    0 -> 100 mm step, 2001 samples at Ts = 0.01 s, alpha = 0.90; then alpha is
 *           retuned online to 0.95 (pfc_controller_set_alpha), the controller reset and
 *           the step run again.
 *
 * Prints rise time Tr, 2 % settling time Ts, overshoot and steady-state error Sse of each
 * run (MATLAB stepinfo semantics, as core/src/metrics.rs), and a checksum of u(k).
 * With --trace it prints instead every sample as "k y(k) u(k)" (%.17g) and the metrics:
 * the format of `cargo run -p pneumatic-pfc-core --example closed_loop_reference`, which
 * `make c-test` compares with this program's output to 1e-12.
 *
 * Build (see `make c-test`):
 *   gcc -std=c99 -Iinclude examples/c/closed_loop.c target/release/libpneumatic_pfc.a \
 *       -lpthread -ldl -lm -o closed_loop
 */
#include "pneumatic_pfc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SAMPLES 2001
#define SETPOINT_MM 100.0
#define PLANT_ORDER 3

/* The ARX plant, at rest at the start. */
typedef struct {
    double a[PLANT_ORDER];
    double b[PLANT_ORDER];
    double y_past[PLANT_ORDER]; /* y(k-1) .. y(k-3) */
    double u_past[PLANT_ORDER]; /* u(k-1) .. u(k-3) */
} ArxPlant;

static void plant_init(ArxPlant *p) {
    static const double a[PLANT_ORDER] = {-1.932, 1.092, -0.1577};
    static const double b[PLANT_ORDER] = {0.001269, 0.0004517, -0.0003498};
    memcpy(p->a, a, sizeof a);
    memcpy(p->b, b, sizeof b);
    memset(p->y_past, 0, sizeof p->y_past);
    memset(p->u_past, 0, sizeof p->u_past);
}

/* y(k): depends on inputs up to u(k-1) only. */
static double plant_output(const ArxPlant *p) {
    double y = 0.0;
    int i;
    for (i = 0; i < PLANT_ORDER; i++) {
        y += p->b[i] * p->u_past[i] - p->a[i] * p->y_past[i];
    }
    return y;
}

/* Applies u(k) and moves to sample k + 1. */
static void plant_advance(ArxPlant *p, double u) {
    double y = plant_output(p);
    int i;
    for (i = PLANT_ORDER - 1; i > 0; i--) {
        p->y_past[i] = p->y_past[i - 1];
        p->u_past[i] = p->u_past[i - 1];
    }
    p->y_past[0] = y;
    p->u_past[0] = u;
}

/* Step-response metrics, MATLAB stepinfo semantics (a port of core/src/metrics.rs). */
typedef struct {
    double rise_time;          /* 10 % -> 90 %, s */
    double settling_time;      /* 2 % band, s */
    double overshoot_percent;  /* of the final change */
    double steady_state_error; /* setpoint - final value, mm */
} StepMetrics;

/* The normalised response s(i) = (y(i) - y(0)) / (y(N-1) - y(0)). */
static double normalised(const double *y, size_t i, double change) {
    return (y[i] - y[0]) / change;
}

/* The time of the first crossing of `level` by s, interpolated between samples. */
static double crossing(const double *y, size_t n, double change, double ts, double level) {
    size_t i;
    for (i = 1; i < n; i++) {
        if (normalised(y, i, change) >= level) {
            double s0 = normalised(y, i - 1, change);
            double s1 = normalised(y, i, change);
            double frac = s1 > s0 ? (level - s0) / (s1 - s0) : 0.0;
            return ((double)(i - 1) + frac) * ts;
        }
    }
    return (double)(n - 1) * ts;
}

static StepMetrics step_metrics(const double *y, size_t n, double ts, double setpoint) {
    StepMetrics m = {0.0, 0.0, 0.0, setpoint};
    const double band = 0.02;
    double change, peak;
    size_t i, last_outside = 0;
    int any_outside = 0;
    if (n == 0) {
        return m;
    }
    change = y[n - 1] - y[0];
    m.steady_state_error = setpoint - y[n - 1];
    if (fabs(change) <= 1e-9 * (1.0 + fabs(setpoint))) {
        return m; /* at rest: Tr = Ts = %OS = 0 */
    }
    m.rise_time = crossing(y, n, change, ts, 0.9) - crossing(y, n, change, ts, 0.1);

    for (i = n; i-- > 0;) {
        if (fabs(normalised(y, i, change) - 1.0) > band) {
            last_outside = i;
            any_outside = 1;
            break;
        }
    }
    if (!any_outside) {
        m.settling_time = 0.0;
    } else if (last_outside + 1 >= n) {
        m.settling_time = (double)last_outside * ts;
    } else {
        double e0 = fabs(normalised(y, last_outside, change) - 1.0);
        double e1 = fabs(normalised(y, last_outside + 1, change) - 1.0);
        double frac = e0 > e1 ? (e0 - band) / (e0 - e1) : 1.0;
        m.settling_time = ((double)last_outside + frac) * ts;
    }

    peak = -HUGE_VAL;
    for (i = 0; i < n; i++) {
        peak = fmax(peak, normalised(y, i, change));
    }
    m.overshoot_percent = fmax((peak - 1.0) * 100.0, 0.0);
    return m;
}

/* Runs one step response; returns 0 on success. */
static int run(PfcController *c, double alpha, double ts, int trace, double *u_checksum,
               StepMetrics *metrics) {
    static double y[SAMPLES];
    ArxPlant plant;
    size_t k;
    plant_init(&plant);
    *u_checksum = 0.0;
    if (trace) {
        printf("run %.17g\n", alpha);
    }
    for (k = 0; k < SAMPLES; k++) {
        double position = plant_output(&plant);
        double u = 0.0;
        PfcStatus status = pfc_controller_step(c, SETPOINT_MM, position, &u);
        if (status != PFC_OK) {
            fprintf(stderr, "pfc_controller_step: %s\n", pfc_status_message((int)status));
            return 1;
        }
        if (trace) {
            printf("%lu %.17g %.17g\n", (unsigned long)k, position, u);
        }
        y[k] = position;
        *u_checksum += u;
        plant_advance(&plant, u);
    }
    *metrics = step_metrics(y, SAMPLES, ts, SETPOINT_MM);
    if (trace) {
        printf("metrics %.17g %.17g %.17g %.17g %.17g\n", alpha, metrics->rise_time,
               metrics->settling_time, metrics->overshoot_percent,
               metrics->steady_state_error);
    }
    return 0;
}

int main(int argc, char **argv) {
    static const double alphas[2] = {0.90, 0.95};
    int trace = argc > 1 && strcmp(argv[1], "--trace") == 0;
    PfcConfig cfg;
    PfcError err;
    PfcController *c;
    uint32_t n1 = 0;
    int i, failed = 0;

    if (argc > 1 && !trace) {
        fprintf(stderr, "usage: %s [--trace]\n", argv[0]);
        return 2;
    }
    if (pfc_config_default(&cfg) != PFC_OK) {
        return 1;
    }
    cfg.alpha = alphas[0];
    c = pfc_controller_new(&cfg, &err);
    if (c == NULL) {
        fprintf(stderr, "pfc_controller_new: %s (%s)\n", err.message,
                pfc_status_message((int)err.code));
        return 1;
    }
    if (pfc_controller_coincidence_horizon(c, &n1) != PFC_OK) {
        failed = 1;
    }
    if (!trace) {
        printf("PneumaticPFC %s: paper model, reduced-order observer, n1 = %lu, "
               "0 -> %.0f mm step, %d samples at %.2f s\n",
               pfc_version(), (unsigned long)n1, SETPOINT_MM, SAMPLES, cfg.sample_period);
    }
    for (i = 0; i < 2 && !failed; i++) {
        double checksum = 0.0;
        StepMetrics m;
        if (i > 0) {
            /* Retune online, then restart from rest for a second step response. */
            if (pfc_controller_set_alpha(c, alphas[i], &err) != PFC_OK) {
                fprintf(stderr, "pfc_controller_set_alpha: %s\n", err.message);
                failed = 1;
                break;
            }
            if (pfc_controller_reset(c) != PFC_OK) {
                failed = 1;
                break;
            }
        }
        if (run(c, alphas[i], cfg.sample_period, trace, &checksum, &m) != 0) {
            failed = 1;
            break;
        }
        if (!trace) {
            printf("alpha %.2f: Tr = %.4f s  Ts = %.4f s  %%OS = %.4f %%  Sse = %.3g mm  "
                   "sum u(k) = %.17g\n",
                   alphas[i], m.rise_time, m.settling_time, m.overshoot_percent,
                   m.steady_state_error, checksum);
        }
    }
    pfc_controller_free(c);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
