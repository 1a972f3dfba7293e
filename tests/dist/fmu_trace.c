/*
 * fmu_trace.c: closed loops of the PneumaticPFC controller FMU on the PneumaticIPA plant FMU
 * (the paper's third-order ARX model, linear and with the realistic preset), through the
 * FMI 2.0 functions of the two FMUs' binaries, printing every sample's u and y as the bit
 * patterns of the doubles. Built for Linux (dlopen) and, with tests/dist/windows/dlfcn.h,
 * for Windows (LoadLibrary), so that the outputs of the host build, the portable linux64
 * binary and the win64 DLL can be compared byte for byte (tests/dist/run.sh).
 *
 * Usage: fmu_trace PFC_LIBRARY PFC_GUID IPA_LIBRARY IPA_GUID > trace.txt
 * Each line: "<case> <k> <u bits> <y bits>" (hex), then one "<case> n1_used <n>" line per
 * case. Exits non-zero, with a message on stderr, on any failed call.
 */
#include "fmi2Functions.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_load.h"
#include "trace_cases.h"

typedef struct {
    void *library;
    const char *guid;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *freeInstance;
    fmi2SetupExperimentTYPE *setupExperiment;
    fmi2EnterInitializationModeTYPE *enterInitializationMode;
    fmi2ExitInitializationModeTYPE *exitInitializationMode;
    fmi2TerminateTYPE *terminate;
    fmi2GetRealTYPE *getReal;
    fmi2SetRealTYPE *setReal;
    fmi2GetIntegerTYPE *getInteger;
    fmi2SetIntegerTYPE *setInteger;
    fmi2SetBooleanTYPE *setBoolean;
    fmi2DoStepTYPE *doStep;
} Fmu;

static int load(Fmu *fmu, const char *path, const char *guid) {
    memset(fmu, 0, sizeof *fmu);
    fmu->guid = guid;
    fmu->library = fmu_open(path);
    if (fmu->library == NULL) {
        return 0;
    }
    return FMU_LOAD(fmu, instantiate, "fmi2Instantiate") &&
           FMU_LOAD(fmu, freeInstance, "fmi2FreeInstance") &&
           FMU_LOAD(fmu, setupExperiment, "fmi2SetupExperiment") &&
           FMU_LOAD(fmu, enterInitializationMode, "fmi2EnterInitializationMode") &&
           FMU_LOAD(fmu, exitInitializationMode, "fmi2ExitInitializationMode") &&
           FMU_LOAD(fmu, terminate, "fmi2Terminate") && FMU_LOAD(fmu, getReal, "fmi2GetReal") &&
           FMU_LOAD(fmu, setReal, "fmi2SetReal") && FMU_LOAD(fmu, getInteger, "fmi2GetInteger") &&
           FMU_LOAD(fmu, setInteger, "fmi2SetInteger") &&
           FMU_LOAD(fmu, setBoolean, "fmi2SetBoolean") &&
           FMU_LOAD(fmu, doStep, "fmi2DoStep");
}

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[1024];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    if (status >= fmi2Error) {
        fprintf(stderr, "[%s] %s: %s\n", instance, category, text);
    }
}

static void *allocate(size_t n, size_t size) { return calloc(n, size); }

static const fmi2CallbackFunctions callbacks = {logger, allocate, free, NULL, NULL};

#define CALL(expr)                                                              \
    do {                                                                        \
        if ((expr) != fmi2OK) {                                                 \
            fprintf(stderr, "%s:%d: %s did not return fmi2OK\n", __FILE__, __LINE__, #expr); \
            return 0;                                                           \
        }                                                                       \
    } while (0)

static int run(const Fmu *pfc, const Fmu *ipa, fmi2Component c, fmi2Component p, int n,
               const TraceCase *cs) {
    const fmi2ValueReference in[2] = {PFC_SETPOINT, PFC_POSITION};
    const fmi2ValueReference u_vr = PFC_U, alpha_vr = PFC_ALPHA, n1_vr = PFC_N1,
                             n1_used_vr = PFC_N1_USED, observer_vr = PFC_OBSERVER,
                             offset_free_vr = PFC_OFFSET_FREE, ipa_u = IPA_U,
                             ipa_y = IPA_POSITION, preset_vr = IPA_PRESET;
    const fmi2Integer n1 = cs->n1, observer = cs->observer, preset = cs->preset;
    const fmi2Boolean offset_free = cs->offset_free ? fmi2True : fmi2False;
    fmi2Integer n1_used = -1;
    int k;
    CALL(pfc->setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
    CALL(ipa->setupExperiment(p, fmi2False, 0.0, 0.0, fmi2False, 0.0));
    CALL(pfc->enterInitializationMode(c));
    CALL(ipa->enterInitializationMode(p));
    CALL(pfc->setReal(c, &alpha_vr, 1, &cs->alpha));
    CALL(pfc->setInteger(c, &n1_vr, 1, &n1));
    CALL(pfc->setInteger(c, &observer_vr, 1, &observer));
    CALL(pfc->setBoolean(c, &offset_free_vr, 1, &offset_free));
    CALL(ipa->setInteger(p, &preset_vr, 1, &preset));
    CALL(pfc->exitInitializationMode(c));
    CALL(ipa->exitInitializationMode(p));
    for (k = 0; k < TRACE_STEPS; k++) {
        double values[2], u = 0.0, y = 0.0, t = k * TRACE_TS;
        CALL(ipa->getReal(p, &ipa_y, 1, &y));
        values[0] = trace_setpoint(k);
        values[1] = y;
        CALL(pfc->setReal(c, in, 2, values));
        CALL(pfc->doStep(c, t, TRACE_TS, fmi2True));
        CALL(pfc->getReal(c, &u_vr, 1, &u));
        CALL(ipa->setReal(p, &ipa_u, 1, &u));
        CALL(ipa->doStep(p, t, TRACE_TS, fmi2True));
        trace_print(n, k, u, y);
    }
    CALL(pfc->getInteger(c, &n1_used_vr, 1, &n1_used));
    printf("%d n1_used %d\n", n, (int)n1_used);
    CALL(pfc->terminate(c));
    CALL(ipa->terminate(p));
    return 1;
}

int main(int argc, char **argv) {
    Fmu pfc, ipa;
    size_t n;
    if (argc != 5) {
        fprintf(stderr, "usage: %s PFC_LIBRARY PFC_GUID IPA_LIBRARY IPA_GUID\n", argv[0]);
        return 2;
    }
    if (!load(&pfc, argv[1], argv[2]) || !load(&ipa, argv[3], argv[4])) {
        return 2;
    }
    for (n = 0; n < TRACE_CASES; n++) {
        fmi2Component c = pfc.instantiate("controller", fmi2CoSimulation, pfc.guid, NULL,
                                          &callbacks, fmi2False, fmi2False);
        fmi2Component p = ipa.instantiate("plant", fmi2CoSimulation, ipa.guid, NULL,
                                          &callbacks, fmi2False, fmi2False);
        int ok = c != NULL && p != NULL && run(&pfc, &ipa, c, p, (int)n, &trace_cases[n]);
        pfc.freeInstance(c);
        ipa.freeInstance(p);
        if (!ok) {
            fprintf(stderr, "fmu_trace: case %d failed\n", (int)n);
            return 1;
        }
    }
    if (dlclose(pfc.library) != 0 || dlclose(ipa.library) != 0) {
        fprintf(stderr, "fmu_trace: dlclose failed\n");
        return 1;
    }
    return 0;
}
