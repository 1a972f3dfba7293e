/*
 * core_trace.c: the Rust core's u sequence for the closed loops of floor.c, through the
 * C API (pfc_controller_step of libpneumatic_pfc, which is PfcController::update).
 * Prints "CONFIG k u(k)" (%.17g), the format of `floor --trace`; bench/report.py checks
 * that the two agree to 1e-9, so the floor computes what the core computes.
 *
 * Build: gcc -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -Iinclude bench/c/core_trace.c \
 *            -Ltarget/release -lpneumatic_pfc -Wl,-rpath,$PWD/target/release -lm
 */
#define _POSIX_C_SOURCE 199309L

#include "bench_common.h"
#include "pneumatic_pfc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *name;
    PfcObserverKind observer;
    bool offset_free;
} Variant;

static const Variant VARIANTS[] = {
    {"reduced", PFC_OBSERVER_REDUCED_ORDER, false},
    {"full", PFC_OBSERVER_FULL_ORDER, false},
    {"reduced_offset_free", PFC_OBSERVER_REDUCED_ORDER, true},
    {"full_offset_free", PFC_OBSERVER_FULL_ORDER, true},
};

int main(int argc, char **argv) {
    long steps = 2000;
    size_t v;
    if (argc == 3 && strcmp(argv[1], "--steps") == 0) {
        steps = strtol(argv[2], NULL, 10);
    } else if (argc != 1) {
        fprintf(stderr, "usage: %s [--steps N]\n", argv[0]);
        return 2;
    }
    for (v = 0; v < sizeof VARIANTS / sizeof VARIANTS[0]; v++) {
        PfcConfig cfg;
        PfcError err;
        PfcController *pfc;
        BenchPlant plant;
        long k;
        int i;
        pfc_config_default(&cfg);
        cfg.alpha = 0.9;
        cfg.coincidence_horizon = 8;
        cfg.observer = VARIANTS[v].observer;
        cfg.observer_pole = 0.5;
        cfg.u_min = -315.0;
        cfg.u_max = 315.0;
        cfg.offset_free = VARIANTS[v].offset_free;
        for (i = 0; i < PFC_MAX_ORDER; i++) {
            cfg.a[i] = i < BENCH_PLANT_ORDER ? BENCH_PAPER_A[i] : 0.0;
            cfg.b[i] = i < BENCH_PLANT_ORDER ? BENCH_PAPER_B[i] : 0.0;
        }
        pfc = pfc_controller_new(&cfg, &err);
        if (pfc == NULL) {
            fprintf(stderr, "core_trace: %s\n", err.message);
            return 1;
        }
        bench_plant_init(&plant);
        for (k = 0; k < steps; k++) {
            double y = bench_plant_output(&plant);
            double u = 0.0;
            if (pfc_controller_step(pfc, bench_setpoint(k), y, &u) != PFC_OK) {
                fprintf(stderr, "core_trace: step refused\n");
                pfc_controller_free(pfc);
                return 1;
            }
            printf("%s %ld %.17g\n", VARIANTS[v].name, k, u);
            bench_plant_advance(&plant, u);
        }
        pfc_controller_free(pfc);
    }
    return 0;
}
