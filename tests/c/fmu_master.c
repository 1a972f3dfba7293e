/*
 * fmu_master.c: a small FMI 2.0 Co-Simulation master in C99 that loads both FMUs' shared
 * libraries with dlopen (PneumaticPFC and PneumaticIPA, as a tool does after unzipping
 * them) and runs full life cycles on them, for valgrind memcheck and AddressSanitizer +
 * UBSan (tests/c/reliability.sh):
 *
 *   instantiate (also refused ones) -> setup -> parameters -> initialise -> closed loop ->
 *   get FMU state -> serialize -> step on -> deserialize -> set FMU state -> replay (must be
 *   bitwise identical) -> hostile and cross-FMU blobs (refused) -> reset -> initialise ->
 *   step -> terminate -> free states -> free instances, `cycles` times, then dlclose.
 *
 * Usage: fmu_master PFC_SO PFC_GUID IPA_SO IPA_GUID [cycles]
 * Prints "fmu_master: N passed, M failed" and exits non-zero on any failure.
 */
#include "fmi2Functions.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fmu_load.h"

/* The functions this master uses, looked up with dlsym. */
typedef struct {
    void *library;
    const char *guid;
    fmi2GetVersionTYPE *getVersion;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *freeInstance;
    fmi2SetupExperimentTYPE *setupExperiment;
    fmi2EnterInitializationModeTYPE *enterInitializationMode;
    fmi2ExitInitializationModeTYPE *exitInitializationMode;
    fmi2TerminateTYPE *terminate;
    fmi2ResetTYPE *reset;
    fmi2GetRealTYPE *getReal;
    fmi2SetRealTYPE *setReal;
    fmi2SetIntegerTYPE *setInteger;
    fmi2GetFMUstateTYPE *getFMUstate;
    fmi2SetFMUstateTYPE *setFMUstate;
    fmi2FreeFMUstateTYPE *freeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *serializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *serializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *deSerializeFMUstate;
    fmi2DoStepTYPE *doStep;
    fmi2GetRealStatusTYPE *getRealStatus;
} Fmu;

static int load(Fmu *fmu, const char *path, const char *guid) {
    memset(fmu, 0, sizeof *fmu);
    fmu->guid = guid;
    fmu->library = fmu_open(path);
    if (fmu->library == NULL) {
        return 0;
    }
    return FMU_LOAD(fmu, getVersion, "fmi2GetVersion") &&
           FMU_LOAD(fmu, instantiate, "fmi2Instantiate") &&
           FMU_LOAD(fmu, freeInstance, "fmi2FreeInstance") &&
           FMU_LOAD(fmu, setupExperiment, "fmi2SetupExperiment") &&
           FMU_LOAD(fmu, enterInitializationMode, "fmi2EnterInitializationMode") &&
           FMU_LOAD(fmu, exitInitializationMode, "fmi2ExitInitializationMode") &&
           FMU_LOAD(fmu, terminate, "fmi2Terminate") && FMU_LOAD(fmu, reset, "fmi2Reset") &&
           FMU_LOAD(fmu, getReal, "fmi2GetReal") && FMU_LOAD(fmu, setReal, "fmi2SetReal") &&
           FMU_LOAD(fmu, setInteger, "fmi2SetInteger") &&
           FMU_LOAD(fmu, getFMUstate, "fmi2GetFMUstate") &&
           FMU_LOAD(fmu, setFMUstate, "fmi2SetFMUstate") &&
           FMU_LOAD(fmu, freeFMUstate, "fmi2FreeFMUstate") &&
           FMU_LOAD(fmu, serializedFMUstateSize, "fmi2SerializedFMUstateSize") &&
           FMU_LOAD(fmu, serializeFMUstate, "fmi2SerializeFMUstate") &&
           FMU_LOAD(fmu, deSerializeFMUstate, "fmi2DeSerializeFMUstate") &&
           FMU_LOAD(fmu, doStep, "fmi2DoStep") &&
           FMU_LOAD(fmu, getRealStatus, "fmi2GetRealStatus");
}

/* The logger: formats every message (so the FMU's arguments are read), counts the errors,
 * prints them when FMU_MASTER_VERBOSE is set. */
static int logged_errors = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[1024];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    if (status >= fmi2Error) {
        logged_errors++;
    }
    if (getenv("FMU_MASTER_VERBOSE") != NULL) {
        fprintf(stderr, "[%s] %s (%d): %s\n", instance, category, (int)status, text);
    }
}

static void *allocate(size_t n, size_t size) { return calloc(n, size); }

static const fmi2CallbackFunctions callbacks = {logger, allocate, free, NULL, NULL};

/* Value references (modelDescription.xml of each FMU). */
enum { PFC_SETPOINT = 1, PFC_POSITION = 2, PFC_U = 3, PFC_ALPHA = 13, PFC_N1 = 14 };
enum { IPA_U = 1, IPA_POSITION = 2, IPA_PRESET = 4 };

#define TS 0.01
#define STEPS 400
#define SAVE_AT 150

typedef struct {
    fmi2Component pfc;
    fmi2Component ipa;
    double t0;
} Loop;

/* One closed-loop step k: controller, then plant; returns u (NaN on a failed call). */
/* One sample of the loop; returns 1 if every call succeeded, and u in *u_out. */
static int loop_step(const Fmu *pfc, const Fmu *ipa, const Loop *l, int k, double setpoint,
                     double *u_out) {
    const fmi2ValueReference in[2] = {PFC_SETPOINT, PFC_POSITION};
    const fmi2ValueReference u_vr = PFC_U, ipa_u = IPA_U, ipa_y = IPA_POSITION;
    double values[2], u = 0.0, y = 0.0;
    double t = l->t0 + k * TS;
    int ok = 1;
    ok &= ipa->getReal(l->ipa, &ipa_y, 1, &y) == fmi2OK;
    values[0] = setpoint;
    values[1] = y;
    ok &= pfc->setReal(l->pfc, in, 2, values) == fmi2OK;
    ok &= pfc->doStep(l->pfc, t, TS, fmi2True) == fmi2OK;
    ok &= pfc->getReal(l->pfc, &u_vr, 1, &u) == fmi2OK;
    ok &= ipa->setReal(l->ipa, &ipa_u, 1, &u) == fmi2OK;
    ok &= ipa->doStep(l->ipa, t, TS, fmi2True) == fmi2OK;
    *u_out = u;
    return ok;
}

/* Serializes `state` of `c` into a new malloc'd buffer; its size in *size. */
static unsigned char *serialize(const Fmu *fmu, fmi2Component c, fmi2FMUstate state,
                                size_t *size) {
    unsigned char *bytes;
    *size = 0;
    if (fmu->serializedFMUstateSize(c, state, size) != fmi2OK || *size == 0) {
        return NULL;
    }
    bytes = malloc(*size);
    if (bytes != NULL && fmu->serializeFMUstate(c, state, (fmi2Byte *)bytes, *size) != fmi2OK) {
        free(bytes);
        bytes = NULL;
    }
    return bytes;
}

static fmi2Component instantiate(const Fmu *fmu, const char *name) {
    return fmu->instantiate(name, fmi2CoSimulation, fmu->guid, NULL, &callbacks, fmi2False,
                            fmi2False);
}

static int initialise(const Fmu *fmu, fmi2Component c, double t0) {
    return fmu->setupExperiment(c, fmi2False, 0.0, t0, fmi2False, 0.0) == fmi2OK &&
           fmu->enterInitializationMode(c) == fmi2OK && fmu->exitInitializationMode(c) == fmi2OK;
}

static void cycle(const Fmu *pfc, const Fmu *ipa, int n) {
    Loop l;
    double trace[STEPS], replay[STEPS], t = 0.0;
    fmi2FMUstate pfc_state = NULL, ipa_state = NULL, restored = NULL, none = NULL;
    unsigned char *pfc_bytes, *ipa_bytes, *bad;
    size_t pfc_size, ipa_size, i;
    const fmi2ValueReference alpha_vr = PFC_ALPHA, n1_vr = PFC_N1, preset_vr = IPA_PRESET;
    const double alpha = 0.85 + 0.01 * (n % 10);
    const fmi2Integer n1 = n % 3 == 0 ? 0 : 8, preset = 1 + n % 2;
    int k, steps_ok = 0, replay_ok = 0, moved = 0;

    /* Refused instantiations: wrong GUID, other FMU's GUID, model exchange, no callbacks. */
    CHECK(pfc->instantiate("x", fmi2CoSimulation, "{wrong}", NULL, &callbacks, 0, 0) == NULL);
    CHECK(pfc->instantiate("x", fmi2CoSimulation, ipa->guid, NULL, &callbacks, 0, 0) == NULL);
    CHECK(ipa->instantiate("x", fmi2ModelExchange, ipa->guid, NULL, &callbacks, 0, 0) == NULL);
    CHECK(ipa->instantiate("x", fmi2CoSimulation, ipa->guid, NULL, NULL, 0, 0) == NULL);
    pfc->freeInstance(NULL); /* no-op */

    l.t0 = 0.5 * n;
    l.pfc = instantiate(pfc, "controller");
    l.ipa = instantiate(ipa, "plant");
    CHECK(l.pfc != NULL && l.ipa != NULL);
    if (l.pfc == NULL || l.ipa == NULL) {
        pfc->freeInstance(l.pfc);
        ipa->freeInstance(l.ipa);
        return;
    }
    CHECK(pfc->setReal(l.pfc, &alpha_vr, 1, &alpha) == fmi2OK);
    CHECK(pfc->setInteger(l.pfc, &n1_vr, 1, &n1) == fmi2OK);
    CHECK(ipa->setInteger(l.ipa, &preset_vr, 1, &preset) == fmi2OK);
    CHECK(initialise(pfc, l.pfc, l.t0));
    CHECK(initialise(ipa, l.ipa, l.t0));

    for (k = 0; k < STEPS; k++) {
        if (k == SAVE_AT) {
            CHECK(pfc->getFMUstate(l.pfc, &pfc_state) == fmi2OK);
            CHECK(ipa->getFMUstate(l.ipa, &ipa_state) == fmi2OK);
        }
        steps_ok += loop_step(pfc, ipa, &l, k, k < 250 ? 100.0 : 40.0, &trace[k]);
        moved |= trace[k] != 0.0;
    }
    /* The replay comparison below means something only if the steps ran. */
    CHECK(steps_ok == STEPS);
    CHECK(moved);
    CHECK(pfc->getRealStatus(l.pfc, fmi2LastSuccessfulTime, &t) == fmi2OK);
    CHECK(t > l.t0 + (STEPS - 1) * TS && t < l.t0 + (STEPS + 1) * TS);

    /* Through bytes and back: the replay from SAVE_AT is bitwise the same. */
    pfc_bytes = serialize(pfc, l.pfc, pfc_state, &pfc_size);
    ipa_bytes = serialize(ipa, l.ipa, ipa_state, &ipa_size);
    CHECK(pfc_bytes != NULL && ipa_bytes != NULL);
    if (pfc_bytes != NULL && ipa_bytes != NULL) {
        CHECK(pfc->deSerializeFMUstate(l.pfc, (const fmi2Byte *)pfc_bytes, pfc_size, &restored) ==
              fmi2OK);
        CHECK(pfc->setFMUstate(l.pfc, restored) == fmi2OK);
        /* Into the existing state, this time. */
        CHECK(ipa->deSerializeFMUstate(l.ipa, (const fmi2Byte *)ipa_bytes, ipa_size, &ipa_state) ==
              fmi2OK);
        CHECK(ipa->setFMUstate(l.ipa, ipa_state) == fmi2OK);
        for (k = SAVE_AT; k < STEPS; k++) {
            replay_ok += loop_step(pfc, ipa, &l, k, k < 250 ? 100.0 : 40.0, &replay[k]);
        }
        CHECK(replay_ok == STEPS - SAVE_AT);
        CHECK(memcmp(trace + SAVE_AT, replay + SAVE_AT, sizeof(double) * (STEPS - SAVE_AT)) == 0);

        /* Each FMU refuses the other's bytes, and truncated or flipped ones. */
        CHECK(pfc->deSerializeFMUstate(l.pfc, (const fmi2Byte *)ipa_bytes, ipa_size, &none) ==
              fmi2Error);
        CHECK(ipa->deSerializeFMUstate(l.ipa, (const fmi2Byte *)pfc_bytes, pfc_size, &none) ==
              fmi2Error);
        CHECK(pfc->deSerializeFMUstate(l.pfc, (const fmi2Byte *)pfc_bytes, pfc_size - 1, &none) ==
              fmi2Error);
        bad = malloc(pfc_size + 64);
        if (bad != NULL) {
            for (i = 0; i < pfc_size; i += 7) {
                memcpy(bad, pfc_bytes, pfc_size);
                bad[i] ^= (unsigned char)(1u << (i % 8));
                CHECK(pfc->deSerializeFMUstate(l.pfc, (const fmi2Byte *)bad, pfc_size, &none) ==
                      fmi2Error);
            }
            memset(bad + pfc_size, 0, 64);
            memcpy(bad, pfc_bytes, pfc_size);
            CHECK(pfc->deSerializeFMUstate(l.pfc, (const fmi2Byte *)bad, pfc_size + 64, &none) ==
                  fmi2Error);
            free(bad);
        }
        CHECK(none == NULL);
        /* A too small buffer is refused, a NULL one too. */
        CHECK(pfc->serializeFMUstate(l.pfc, pfc_state, (fmi2Byte *)pfc_bytes, pfc_size - 1) ==
              fmi2Error);
        CHECK(pfc->serializeFMUstate(l.pfc, pfc_state, NULL, pfc_size) == fmi2Error);
    }
    free(pfc_bytes);
    free(ipa_bytes);

    /* NULL instances and states are refused, not dereferenced. */
    CHECK(pfc->doStep(NULL, 0.0, TS, fmi2True) == fmi2Error);
    CHECK(pfc->setFMUstate(l.pfc, NULL) == fmi2Error);
    CHECK(pfc->getFMUstate(l.pfc, NULL) == fmi2Error);

    /* Free one state explicitly; leave the other ones to fmi2FreeInstance. */
    CHECK(pfc->freeFMUstate(l.pfc, &restored) == fmi2OK && restored == NULL);

    /* Reset, initialise again, a few steps, terminate. */
    CHECK(pfc->reset(l.pfc) == fmi2OK && ipa->reset(l.ipa) == fmi2OK);
    CHECK(initialise(pfc, l.pfc, l.t0));
    CHECK(initialise(ipa, l.ipa, l.t0));
    for (k = 0; k < 50; k++) {
        double u = 0.0;
        CHECK(loop_step(pfc, ipa, &l, k, 100.0, &u));
        CHECK(u > -1e299 && u < 1e299);
    }
    CHECK(pfc->terminate(l.pfc) == fmi2OK && ipa->terminate(l.ipa) == fmi2OK);
    CHECK(pfc->doStep(l.pfc, l.t0 + 50 * TS, TS, fmi2True) == fmi2Error);
    pfc->freeInstance(l.pfc);
    ipa->freeInstance(l.ipa);
}

int main(int argc, char **argv) {
    Fmu pfc, ipa;
    int cycles, n;
    if (argc < 5) {
        fprintf(stderr, "usage: %s PFC_SO PFC_GUID IPA_SO IPA_GUID [cycles]\n", argv[0]);
        return 2;
    }
    cycles = argc > 5 ? atoi(argv[5]) : 20;
    if (!load(&pfc, argv[1], argv[2]) || !load(&ipa, argv[3], argv[4])) {
        return 2;
    }
    CHECK(strcmp(pfc.getVersion(), "2.0") == 0 && strcmp(ipa.getVersion(), "2.0") == 0);
    for (n = 0; n < cycles; n++) {
        cycle(&pfc, &ipa, n);
    }
    CHECK(logged_errors > 0); /* the refusals above were explained */
    CHECK(dlclose(pfc.library) == 0);
    CHECK(dlclose(ipa.library) == 0);
    printf("fmu_master: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
