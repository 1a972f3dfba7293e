/*
 * fmi_instructions.c: the smallest FMI 2.0 co-simulation master, for counting the
 * instructions of one communication cycle under valgrind --tool=callgrind. It loads an
 * FMU's shared library with dlopen, initialises one instance (optionally with one Integer
 * parameter set), and runs N cycles of
 *
 *     fmi2SetReal(inputs) + fmi2DoStep(k * h, h) + fmi2GetReal(output)
 *
 * in a closed loop through a one-line integrator (so the inputs change every cycle). The
 * last input is the fed-back value, any other input is 100 (the controller's setpoint).
 * The instructions of one cycle are the difference between two runs of N and 2N cycles,
 * divided by N (tests/c/instructions.sh): startup and initialisation cancel out, the
 * master's loop is included. Prints the last output; exits non-zero on any non-OK status.
 *
 * Usage: fmi_instructions LIB GUID CYCLES STEP OUTPUT_VR INPUT_VR... [--int VR=VALUE]
 */
#include "fmi2FunctionTypes.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    fprintf(stderr, "[%s|%d|%s] %s\n", instance, (int)status, category, message);
}

static const fmi2CallbackFunctions CALLBACKS = {logger, calloc, free, NULL, NULL};

static void *sym(void *handle, const char *name) {
    void *p = dlsym(handle, name);
    if (p == NULL) {
        fprintf(stderr, "fmi_instructions: %s not found\n", name);
        exit(2);
    }
    return p;
}

#define BIND(type, var, name) \
    type *var; \
    { void *p_ = sym(handle, name); memcpy(&var, &p_, sizeof var); }

int main(int argc, char **argv) {
    fmi2ValueReference in[8];
    fmi2Real values[8];
    fmi2ValueReference out, int_vr = 0;
    fmi2Integer int_value = 0;
    int have_int = 0;
    size_t n_in = 0, i;
    long cycles, k;
    double h, y = 0.0;
    void *handle;
    fmi2Component c;
    if (argc < 7) {
        fprintf(stderr, "usage: %s LIB GUID CYCLES STEP OUTPUT_VR INPUT_VR... [--int VR=VALUE]\n",
                argv[0]);
        return 2;
    }
    cycles = strtol(argv[3], NULL, 10);
    h = strtod(argv[4], NULL);
    out = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
    for (i = 6; i < (size_t)argc; i++) {
        if (strcmp(argv[i], "--int") == 0 && i + 1 < (size_t)argc) {
            if (sscanf(argv[++i], "%u=%d", &int_vr, &int_value) != 2) {
                return 2;
            }
            have_int = 1;
        } else if (n_in < 8) {
            in[n_in++] = (fmi2ValueReference)strtoul(argv[i], NULL, 10);
        }
    }
    handle = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (handle == NULL || n_in == 0 || cycles < 1 || !(h > 0.0)) {
        fprintf(stderr, "fmi_instructions: cannot load %s or bad arguments\n", argv[1]);
        return 2;
    }
    {
        BIND(fmi2InstantiateTYPE, instantiate, "fmi2Instantiate")
        BIND(fmi2SetupExperimentTYPE, setup, "fmi2SetupExperiment")
        BIND(fmi2EnterInitializationModeTYPE, enter, "fmi2EnterInitializationMode")
        BIND(fmi2ExitInitializationModeTYPE, leave, "fmi2ExitInitializationMode")
        BIND(fmi2SetIntegerTYPE, set_integer, "fmi2SetInteger")
        BIND(fmi2SetRealTYPE, set_real, "fmi2SetReal")
        BIND(fmi2GetRealTYPE, get_real, "fmi2GetReal")
        BIND(fmi2DoStepTYPE, do_step, "fmi2DoStep")
        BIND(fmi2FreeInstanceTYPE, free_instance, "fmi2FreeInstance")
        c = instantiate("icount", fmi2CoSimulation, argv[2], NULL, &CALLBACKS, fmi2False,
                        fmi2False);
        if (c == NULL || setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
            enter(c) != fmi2OK ||
            (have_int && set_integer(c, &int_vr, 1, &int_value) != fmi2OK) ||
            leave(c) != fmi2OK) {
            fprintf(stderr, "fmi_instructions: initialisation failed\n");
            return 1;
        }
        for (i = 0; i + 1 < n_in; i++) {
            values[i] = 100.0;
        }
        for (k = 0; k < cycles; k++) {
            fmi2Real u;
            values[n_in - 1] = y;
            if (set_real(c, in, n_in, values) != fmi2OK ||
                do_step(c, (double)k * h, h, fmi2True) != fmi2OK ||
                get_real(c, &out, 1, &u) != fmi2OK) {
                fprintf(stderr, "fmi_instructions: cycle %ld failed\n", k);
                return 1;
            }
            y += 0.01 * (u - 0.001 * y);
        }
        printf("%.17g\n", y);
        free_instance(c);
    }
    return 0;
}
