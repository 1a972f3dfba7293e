/*
 * fmi3_instructions.c: the FMI 3.0 twin of fmi_instructions.c, the smallest co-simulation
 * master, for counting the instructions of one communication cycle under valgrind
 * --tool=callgrind. It loads an FMI 3 FMU's shared library with dlopen (tests/c/fmu_load.h),
 * instantiates it for Co-Simulation (no event mode, no early return, NULL intermediate
 * update), initialises it (optionally with one Int64 parameter set, an Enumeration such as
 * the controller's observer), and runs N cycles of
 *
 *     fmi3SetFloat64(inputs) + fmi3DoStep(k * h, h) + fmi3GetFloat64(output)
 *
 * in the same closed loop as fmi_instructions.c (a one-line integrator; the last input is
 * the fed-back value, any other input is 100). tests/c/instructions.sh takes the difference
 * of two runs of N and 2N cycles, divided by N. Prints the last output; exits non-zero on
 * any non-OK status.
 *
 * Usage: fmi3_instructions LIB TOKEN CYCLES STEP OUTPUT_VR INPUT_VR... [--int64 VR=VALUE]
 */
#include "fmi3FunctionTypes.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_load.h"

typedef struct {
    void *library;
    fmi3InstantiateCoSimulationTYPE *instantiate;
    fmi3EnterInitializationModeTYPE *enter;
    fmi3ExitInitializationModeTYPE *leave;
    fmi3SetInt64TYPE *set_int64;
    fmi3SetFloat64TYPE *set_float64;
    fmi3GetFloat64TYPE *get_float64;
    fmi3DoStepTYPE *do_step;
    fmi3FreeInstanceTYPE *free_instance;
} Fmu;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    fprintf(stderr, "[%d|%s] %s\n", (int)status, category, message);
}

int main(int argc, char **argv) {
    fmi3ValueReference in[8];
    fmi3Float64 values[8];
    fmi3ValueReference out, int_vr = 0;
    long long int_value = 0;
    fmi3Int64 value64;
    int have_int = 0;
    size_t n_in = 0, i;
    long cycles, k;
    double h, y = 0.0;
    Fmu fmu;
    fmi3Instance c;
    if (argc < 7) {
        fprintf(stderr,
                "usage: %s LIB TOKEN CYCLES STEP OUTPUT_VR INPUT_VR... [--int64 VR=VALUE]\n",
                argv[0]);
        return 2;
    }
    cycles = strtol(argv[3], NULL, 10);
    h = strtod(argv[4], NULL);
    out = (fmi3ValueReference)strtoul(argv[5], NULL, 10);
    for (i = 6; i < (size_t)argc; i++) {
        if (strcmp(argv[i], "--int64") == 0 && i + 1 < (size_t)argc) {
            if (sscanf(argv[++i], "%u=%lld", &int_vr, &int_value) != 2) {
                return 2;
            }
            have_int = 1;
        } else if (n_in < 8) {
            in[n_in++] = (fmi3ValueReference)strtoul(argv[i], NULL, 10);
        }
    }
    memset(&fmu, 0, sizeof fmu);
    fmu.library = fmu_open(argv[1]);
    if (fmu.library == NULL || n_in == 0 || cycles < 1 || !(h > 0.0)) {
        fprintf(stderr, "fmi3_instructions: cannot load %s or bad arguments\n", argv[1]);
        return 2;
    }
    if (!(FMU_LOAD(&fmu, instantiate, "fmi3InstantiateCoSimulation") &&
          FMU_LOAD(&fmu, enter, "fmi3EnterInitializationMode") &&
          FMU_LOAD(&fmu, leave, "fmi3ExitInitializationMode") &&
          FMU_LOAD(&fmu, set_int64, "fmi3SetInt64") &&
          FMU_LOAD(&fmu, set_float64, "fmi3SetFloat64") &&
          FMU_LOAD(&fmu, get_float64, "fmi3GetFloat64") &&
          FMU_LOAD(&fmu, do_step, "fmi3DoStep") &&
          FMU_LOAD(&fmu, free_instance, "fmi3FreeInstance"))) {
        return 2;
    }
    value64 = (fmi3Int64)int_value;
    c = fmu.instantiate("icount", argv[2], NULL, fmi3False, fmi3False, fmi3False, fmi3False, NULL,
                        0, NULL, logger, NULL);
    if (c == NULL || fmu.enter(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) != fmi3OK ||
        (have_int && fmu.set_int64(c, &int_vr, 1, &value64, 1) != fmi3OK) ||
        fmu.leave(c) != fmi3OK) {
        fprintf(stderr, "fmi3_instructions: initialisation failed\n");
        return 1;
    }
    for (i = 0; i + 1 < n_in; i++) {
        values[i] = 100.0;
    }
    for (k = 0; k < cycles; k++) {
        fmi3Float64 u;
        fmi3Boolean event, stop, early;
        fmi3Float64 last;
        values[n_in - 1] = y;
        if (fmu.set_float64(c, in, n_in, values, n_in) != fmi3OK ||
            fmu.do_step(c, (double)k * h, h, fmi3True, &event, &stop, &early, &last) != fmi3OK ||
            fmu.get_float64(c, &out, 1, &u, 1) != fmi3OK) {
            fprintf(stderr, "fmi3_instructions: cycle %ld failed\n", k);
            return 1;
        }
        y += 0.01 * (u - 0.001 * y);
    }
    printf("%.17g\n", y);
    fmu.free_instance(c);
    return 0;
}
