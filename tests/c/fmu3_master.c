/*
 * fmu3_master.c: a small FMI 3.0 Co-Simulation master in C99 that loads both FMUs' shared
 * libraries with dlopen (PneumaticPFC and PneumaticIPA of target/fmu/fmi3/, as a tool does
 * after unzipping them), for valgrind memcheck and AddressSanitizer + UBSan
 * (tests/c/fmu3_master.sh), and for the bit-for-bit comparisons across FMI versions and
 * platforms (tests/dist/run.sh). Every instance is made by fmi3InstantiateCoSimulation with
 * eventModeUsed false, earlyReturnAllowed false and a NULL intermediateUpdate callback.
 *
 * Usage: fmu3_master PFC_LIBRARY PFC_TOKEN IPA_LIBRARY IPA_TOKEN [cycles]
 *   `cycles` full life cycles: refused instantiations -> parameters -> initialise -> closed
 *   loop (every call fmi3OK, u moves) -> get FMU state -> serialize -> step on ->
 *   deserialize -> set FMU state -> replay (bitwise identical) -> hostile and cross-FMU
 *   bytes (refused) -> reset -> initialise -> step -> terminate -> free, then dlclose.
 *   Prints "fmu3_master: N passed, M failed"; exits non-zero on any failure.
 * Usage: fmu3_master --trace PFC_LIBRARY PFC_TOKEN IPA_LIBRARY IPA_TOKEN
 *   The closed loops of tests/c/trace_cases.h, every sample's u and y printed in the format
 *   of tests/dist/fmu_trace.c (the FMI 2 master), so that the two outputs are comparable
 *   with cmp; the summary goes to stderr.
 */
#include "fmi3Functions.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fmu_load.h"
#include "trace_cases.h"

/* The functions this master uses, looked up with dlsym. */
typedef struct {
    void *library;
    const char *token;
    fmi3GetVersionTYPE *getVersion;
    fmi3InstantiateCoSimulationTYPE *instantiate;
    fmi3FreeInstanceTYPE *freeInstance;
    fmi3EnterInitializationModeTYPE *enterInitializationMode;
    fmi3ExitInitializationModeTYPE *exitInitializationMode;
    fmi3TerminateTYPE *terminate;
    fmi3ResetTYPE *reset;
    fmi3GetFloat64TYPE *getFloat64;
    fmi3SetFloat64TYPE *setFloat64;
    fmi3GetInt32TYPE *getInt32;
    fmi3SetInt32TYPE *setInt32;
    fmi3SetInt64TYPE *setInt64;
    fmi3SetBooleanTYPE *setBoolean;
    fmi3GetFMUStateTYPE *getFMUState;
    fmi3SetFMUStateTYPE *setFMUState;
    fmi3FreeFMUStateTYPE *freeFMUState;
    fmi3SerializedFMUStateSizeTYPE *serializedFMUStateSize;
    fmi3SerializeFMUStateTYPE *serializeFMUState;
    fmi3DeserializeFMUStateTYPE *deserializeFMUState;
    fmi3DoStepTYPE *doStep;
} Fmu;

static int load(Fmu *fmu, const char *path, const char *token) {
    memset(fmu, 0, sizeof *fmu);
    fmu->token = token;
    fmu->library = fmu_open(path);
    if (fmu->library == NULL) {
        return 0;
    }
    return FMU_LOAD(fmu, getVersion, "fmi3GetVersion") &&
           FMU_LOAD(fmu, instantiate, "fmi3InstantiateCoSimulation") &&
           FMU_LOAD(fmu, freeInstance, "fmi3FreeInstance") &&
           FMU_LOAD(fmu, enterInitializationMode, "fmi3EnterInitializationMode") &&
           FMU_LOAD(fmu, exitInitializationMode, "fmi3ExitInitializationMode") &&
           FMU_LOAD(fmu, terminate, "fmi3Terminate") && FMU_LOAD(fmu, reset, "fmi3Reset") &&
           FMU_LOAD(fmu, getFloat64, "fmi3GetFloat64") &&
           FMU_LOAD(fmu, setFloat64, "fmi3SetFloat64") &&
           FMU_LOAD(fmu, getInt32, "fmi3GetInt32") && FMU_LOAD(fmu, setInt32, "fmi3SetInt32") &&
           FMU_LOAD(fmu, setInt64, "fmi3SetInt64") &&
           FMU_LOAD(fmu, setBoolean, "fmi3SetBoolean") &&
           FMU_LOAD(fmu, getFMUState, "fmi3GetFMUState") &&
           FMU_LOAD(fmu, setFMUState, "fmi3SetFMUState") &&
           FMU_LOAD(fmu, freeFMUState, "fmi3FreeFMUState") &&
           FMU_LOAD(fmu, serializedFMUStateSize, "fmi3SerializedFMUStateSize") &&
           FMU_LOAD(fmu, serializeFMUState, "fmi3SerializeFMUState") &&
           FMU_LOAD(fmu, deserializeFMUState, "fmi3DeserializeFMUState") &&
           FMU_LOAD(fmu, doStep, "fmi3DoStep");
}

/* The logger: counts the errors (the refusals below must be explained), prints the
 * messages when FMU_MASTER_VERBOSE is set, and the errors always in trace mode. */
static int logged_errors = 0;
static int print_errors = 0;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    const char *name = env != NULL ? (const char *)env : "?";
    if (status >= fmi3Error) {
        logged_errors++;
    }
    if ((print_errors && status >= fmi3Error) || getenv("FMU_MASTER_VERBOSE") != NULL) {
        fprintf(stderr, "[%s] %s (%d): %s\n", name, category, (int)status, message);
    }
}

/* Co-Simulation, no event mode, no early return, no intermediate update callback. */
static fmi3Instance instantiate(const Fmu *fmu, const char *name, const char *token) {
    return fmu->instantiate(name, token, NULL, fmi3False, fmi3False, fmi3False, fmi3False, NULL,
                            0, (fmi3InstanceEnvironment)name, logger, NULL);
}

static int initialise(const Fmu *fmu, fmi3Instance c, double t0) {
    return fmu->enterInitializationMode(c, fmi3False, 0.0, t0, fmi3False, 0.0) == fmi3OK &&
           fmu->exitInitializationMode(c) == fmi3OK;
}

/* One fmi3DoStep that must complete the whole step: no event, no termination request, no
 * early return, lastSuccessfulTime at its end. */
static int full_step(const Fmu *fmu, fmi3Instance c, double t, double h) {
    fmi3Boolean event = fmi3True, stop = fmi3True, early = fmi3True;
    fmi3Float64 last = -1.0;
    return fmu->doStep(c, t, h, fmi3True, &event, &stop, &early, &last) == fmi3OK && !event &&
           !stop && !early && last == t + h;
}

/* One closed-loop sample k (controller, then plant); returns 1 if every call succeeded,
 * with u and y in *u_out and *y_out. */
static int loop_step(const Fmu *pfc, const Fmu *ipa, fmi3Instance c, fmi3Instance p, double t,
                     double setpoint, double *u_out, double *y_out) {
    const fmi3ValueReference in[2] = {PFC_SETPOINT, PFC_POSITION};
    const fmi3ValueReference u_vr = PFC_U, ipa_u = IPA_U, ipa_y = IPA_POSITION;
    double values[2], u = 0.0, y = 0.0;
    int ok = 1;
    ok &= ipa->getFloat64(p, &ipa_y, 1, &y, 1) == fmi3OK;
    values[0] = setpoint;
    values[1] = y;
    ok &= pfc->setFloat64(c, in, 2, values, 2) == fmi3OK;
    ok &= full_step(pfc, c, t, TRACE_TS);
    ok &= pfc->getFloat64(c, &u_vr, 1, &u, 1) == fmi3OK;
    ok &= ipa->setFloat64(p, &ipa_u, 1, &u, 1) == fmi3OK;
    ok &= full_step(ipa, p, t, TRACE_TS);
    *u_out = u;
    *y_out = y;
    return ok;
}

/* Sets a trace case's parameters (in initialization mode). */
static int set_case(const Fmu *pfc, const Fmu *ipa, fmi3Instance c, fmi3Instance p,
                    const TraceCase *cs) {
    const fmi3ValueReference alpha_vr = PFC_ALPHA, n1_vr = PFC_N1, observer_vr = PFC_OBSERVER,
                             offset_free_vr = PFC_OFFSET_FREE, preset_vr = IPA_PRESET;
    const fmi3Int32 n1 = cs->n1;
    const fmi3Int64 observer = cs->observer, preset = cs->preset;
    const fmi3Boolean offset_free = cs->offset_free ? fmi3True : fmi3False;
    return pfc->setFloat64(c, &alpha_vr, 1, &cs->alpha, 1) == fmi3OK &&
           pfc->setInt32(c, &n1_vr, 1, &n1, 1) == fmi3OK &&
           pfc->setInt64(c, &observer_vr, 1, &observer, 1) == fmi3OK &&
           pfc->setBoolean(c, &offset_free_vr, 1, &offset_free, 1) == fmi3OK &&
           ipa->setInt64(p, &preset_vr, 1, &preset, 1) == fmi3OK;
}

/* The trace cases, printed as tests/dist/fmu_trace.c prints them. */
static void trace(const Fmu *pfc, const Fmu *ipa) {
    size_t n;
    for (n = 0; n < TRACE_CASES; n++) {
        const TraceCase *cs = &trace_cases[n];
        const fmi3ValueReference n1_used_vr = PFC_N1_USED;
        fmi3Instance c = instantiate(pfc, "controller", pfc->token);
        fmi3Instance p = instantiate(ipa, "plant", ipa->token);
        fmi3Int32 n1_used = -1;
        int k, steps_ok = 0;
        CHECK(c != NULL && p != NULL);
        if (c != NULL && p != NULL) {
            CHECK(pfc->enterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK);
            CHECK(ipa->enterInitializationMode(p, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK);
            CHECK(set_case(pfc, ipa, c, p, cs));
            CHECK(pfc->exitInitializationMode(c) == fmi3OK);
            CHECK(ipa->exitInitializationMode(p) == fmi3OK);
            for (k = 0; k < TRACE_STEPS; k++) {
                double u = 0.0, y = 0.0;
                steps_ok += loop_step(pfc, ipa, c, p, k * TRACE_TS, trace_setpoint(k), &u, &y);
                trace_print((int)n, k, u, y);
            }
            CHECK(steps_ok == TRACE_STEPS);
            CHECK(pfc->getInt32(c, &n1_used_vr, 1, &n1_used, 1) == fmi3OK);
            printf("%d n1_used %d\n", (int)n, (int)n1_used);
            CHECK(pfc->terminate(c) == fmi3OK && ipa->terminate(p) == fmi3OK);
        }
        pfc->freeInstance(c);
        ipa->freeInstance(p);
    }
}

/* Serializes `state` of `c` into a new malloc'd buffer; its size in *size. */
static unsigned char *serialize(const Fmu *fmu, fmi3Instance c, fmi3FMUState state,
                                size_t *size) {
    unsigned char *bytes;
    *size = 0;
    if (fmu->serializedFMUStateSize(c, state, size) != fmi3OK || *size == 0) {
        return NULL;
    }
    bytes = malloc(*size);
    if (bytes != NULL && fmu->serializeFMUState(c, state, bytes, *size) != fmi3OK) {
        free(bytes);
        bytes = NULL;
    }
    return bytes;
}

#define STEPS 400
#define SAVE_AT 150

/* From the state saved at SAVE_AT, through bytes and back, the replay is bitwise the same;
 * hostile and cross-FMU bytes are refused. */
static void state_round_trip(const Fmu *pfc, const Fmu *ipa, fmi3Instance c, fmi3Instance p,
                             fmi3FMUState pfc_state, fmi3FMUState ipa_state, double t0,
                             const double *trace_u) {
    double replay[STEPS];
    fmi3FMUState restored = NULL, none = NULL;
    unsigned char *pfc_bytes = NULL, *ipa_bytes = NULL, *bad;
    size_t pfc_size = 0, ipa_size = 0, i;
    int k, replay_ok = 0;
    pfc_bytes = serialize(pfc, c, pfc_state, &pfc_size);
    ipa_bytes = serialize(ipa, p, ipa_state, &ipa_size);
    CHECK(pfc_bytes != NULL && ipa_bytes != NULL);
    if (pfc_bytes != NULL && ipa_bytes != NULL) {
        CHECK(pfc->deserializeFMUState(c, pfc_bytes, pfc_size, &restored) == fmi3OK);
        CHECK(pfc->setFMUState(c, restored) == fmi3OK);
        /* Into the existing state, this time. */
        CHECK(ipa->deserializeFMUState(p, ipa_bytes, ipa_size, &ipa_state) == fmi3OK);
        CHECK(ipa->setFMUState(p, ipa_state) == fmi3OK);
        for (k = SAVE_AT; k < STEPS; k++) {
            double y = 0.0;
            replay_ok += loop_step(pfc, ipa, c, p, t0 + k * TRACE_TS, trace_setpoint(k),
                                   &replay[k], &y);
        }
        CHECK(replay_ok == STEPS - SAVE_AT);
        CHECK(memcmp(trace_u + SAVE_AT, replay + SAVE_AT, sizeof(double) * (STEPS - SAVE_AT)) ==
              0);

        /* Each FMU refuses the other's bytes, and truncated, flipped or padded ones. */
        CHECK(pfc->deserializeFMUState(c, ipa_bytes, ipa_size, &none) == fmi3Error);
        CHECK(ipa->deserializeFMUState(p, pfc_bytes, pfc_size, &none) == fmi3Error);
        CHECK(pfc->deserializeFMUState(c, pfc_bytes, pfc_size - 1, &none) == fmi3Error);
        bad = malloc(pfc_size + 64);
        if (bad != NULL) {
            for (i = 0; i < pfc_size; i += 7) {
                memcpy(bad, pfc_bytes, pfc_size);
                bad[i] ^= (unsigned char)(1u << (i % 8));
                CHECK(pfc->deserializeFMUState(c, bad, pfc_size, &none) == fmi3Error);
            }
            memset(bad + pfc_size, 0, 64);
            memcpy(bad, pfc_bytes, pfc_size);
            CHECK(pfc->deserializeFMUState(c, bad, pfc_size + 64, &none) == fmi3Error);
            free(bad);
        }
        CHECK(none == NULL);
        /* A too small buffer is refused, a NULL one too. */
        CHECK(pfc->serializeFMUState(c, pfc_state, pfc_bytes, pfc_size - 1) == fmi3Error);
        CHECK(pfc->serializeFMUState(c, pfc_state, NULL, pfc_size) == fmi3Error);
    }
    free(pfc_bytes);
    free(ipa_bytes);
    /* Free one state explicitly; leave the other ones to fmi3FreeInstance. */
    CHECK(pfc->freeFMUState(c, &restored) == fmi3OK && restored == NULL);
}

static void cycle(const Fmu *pfc, const Fmu *ipa, int n) {
    const TraceCase cs = {0.85 + 0.01 * (n % 10), n % 3 == 0 ? 0 : 8, 1 + n % 2, 1 + n % 2,
                          n % 2};
    const double t0 = 0.5 * n;
    double trace_u[STEPS];
    fmi3FMUState pfc_state = NULL, ipa_state = NULL;
    fmi3Instance c, p;
    int k, steps_ok = 0, moved = 0;

    /* Refused instantiations: wrong token, the other FMU's token. */
    CHECK(instantiate(pfc, "x", "{wrong}") == NULL);
    CHECK(instantiate(pfc, "x", ipa->token) == NULL);
    CHECK(instantiate(ipa, "x", pfc->token) == NULL);
    pfc->freeInstance(NULL); /* no-op */

    c = instantiate(pfc, "controller", pfc->token);
    p = instantiate(ipa, "plant", ipa->token);
    CHECK(c != NULL && p != NULL);
    if (c == NULL || p == NULL) {
        pfc->freeInstance(c);
        ipa->freeInstance(p);
        return;
    }
    CHECK(pfc->enterInitializationMode(c, fmi3False, 0.0, t0, fmi3False, 0.0) == fmi3OK);
    CHECK(ipa->enterInitializationMode(p, fmi3False, 0.0, t0, fmi3False, 0.0) == fmi3OK);
    CHECK(set_case(pfc, ipa, c, p, &cs));
    CHECK(pfc->exitInitializationMode(c) == fmi3OK && ipa->exitInitializationMode(p) == fmi3OK);

    for (k = 0; k < STEPS; k++) {
        double y = 0.0;
        if (k == SAVE_AT) {
            CHECK(pfc->getFMUState(c, &pfc_state) == fmi3OK && pfc_state != NULL);
            CHECK(ipa->getFMUState(p, &ipa_state) == fmi3OK && ipa_state != NULL);
        }
        steps_ok += loop_step(pfc, ipa, c, p, t0 + k * TRACE_TS, trace_setpoint(k), &trace_u[k],
                              &y);
        moved |= trace_u[k] != 0.0;
    }
    /* The replay comparison means something only if the steps ran and u moved. */
    CHECK(steps_ok == STEPS);
    CHECK(moved);
    if (pfc_state != NULL && ipa_state != NULL) {
        state_round_trip(pfc, ipa, c, p, pfc_state, ipa_state, t0, trace_u);
    }

    /* NULL instances and states are refused, not dereferenced. */
    CHECK(pfc->setFMUState(c, NULL) == fmi3Error);
    CHECK(pfc->getFMUState(c, NULL) == fmi3Error);
    CHECK(pfc->terminate(NULL) == fmi3Error);

    /* Reset, initialise again, a few steps, terminate; no step after that. */
    CHECK(pfc->reset(c) == fmi3OK && ipa->reset(p) == fmi3OK);
    CHECK(initialise(pfc, c, t0) && initialise(ipa, p, t0));
    for (k = 0; k < 50; k++) {
        double u = 0.0, y = 0.0;
        CHECK(loop_step(pfc, ipa, c, p, t0 + k * TRACE_TS, 100.0, &u, &y));
        CHECK(u > -1e299 && u < 1e299);
    }
    CHECK(pfc->terminate(c) == fmi3OK && ipa->terminate(p) == fmi3OK);
    CHECK(!full_step(pfc, c, t0 + 50 * TRACE_TS, TRACE_TS));
    pfc->freeInstance(c);
    ipa->freeInstance(p);
}

int main(int argc, char **argv) {
    Fmu pfc, ipa;
    int trace_mode = argc > 1 && strcmp(argv[1], "--trace") == 0;
    char **arg = argv + 1 + trace_mode;
    int nargs = argc - 1 - trace_mode, cycles, n;
    if (nargs < 4 || (trace_mode && nargs != 4)) {
        fprintf(stderr,
                "usage: %s [--trace] PFC_LIBRARY PFC_TOKEN IPA_LIBRARY IPA_TOKEN [cycles]\n",
                argv[0]);
        return 2;
    }
    cycles = nargs > 4 ? atoi(arg[4]) : 20;
    if (!load(&pfc, arg[0], arg[1]) || !load(&ipa, arg[2], arg[3])) {
        return 2;
    }
    CHECK(strcmp(pfc.getVersion(), "3.0") == 0 && strcmp(ipa.getVersion(), "3.0") == 0);
    if (trace_mode) {
        print_errors = 1;
        trace(&pfc, &ipa);
        CHECK(logged_errors == 0);
    } else {
        for (n = 0; n < cycles; n++) {
            cycle(&pfc, &ipa, n);
        }
        CHECK(cycles < 1 || logged_errors > 0); /* the refusals above were explained */
    }
    CHECK(dlclose(pfc.library) == 0);
    CHECK(dlclose(ipa.library) == 0);
    fprintf(trace_mode ? stderr : stdout, "fmu3_master: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
