/*
 * api_errors.c: the C API's refusals, from C. NULL arguments, invalid configurations (with
 * the message naming the parameter), non-finite inputs (refused, state unchanged), online
 * retuning refused and accepted, free(NULL). Run by `make c-test`, also under valgrind and
 * AddressSanitizer. Prints "api_errors: N passed, M failed" and exits non-zero on failure.
 */
#include "pneumatic_pfc.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"

/* The state estimate and position estimate, for before/after comparisons. */
typedef struct {
    double x_hat[PFC_MAX_ORDER];
    double y_hat;
} Estimate;

static int estimate_of(const PfcController *c, Estimate *e) {
    return pfc_controller_state_estimate(c, e->x_hat, &e->y_hat) == PFC_OK;
}

static int same_estimate(const Estimate *a, const Estimate *b) {
    return memcmp(a->x_hat, b->x_hat, sizeof a->x_hat) == 0 && a->y_hat == b->y_hat;
}

static PfcController *paper_controller(void) {
    PfcConfig cfg;
    if (pfc_config_default(&cfg) != PFC_OK) {
        return NULL;
    }
    return pfc_controller_new(&cfg, NULL);
}

/* A configuration refused with PFC_ERROR_INVALID_CONFIG and a message containing `word`. */
static void expect_refused(const PfcConfig *cfg, const char *word) {
    PfcError err;
    PfcController *c;
    memset(&err, 0x55, sizeof err); /* garbage: it must be overwritten */
    c = pfc_controller_new(cfg, &err);
    CHECK(c == NULL);
    CHECK(err.code == PFC_ERROR_INVALID_CONFIG);
    CHECK(memchr(err.message, '\0', sizeof err.message) != NULL);
    CHECK(strstr(err.message, word) != NULL);
    if (strstr(err.message, word) == NULL) {
        fprintf(stderr, "  message was: %s\n", err.message);
    }
    pfc_controller_free(c); /* NULL: no-op */
}

static void null_arguments(void) {
    PfcController *c = paper_controller();
    PfcError err;
    double u = 0.0, x[PFC_MAX_ORDER], y = 0.0;
    uint32_t n1 = 0;
    CHECK(c != NULL);

    CHECK(pfc_config_default(NULL) == PFC_ERROR_NULL_ARGUMENT);

    memset(&err, 0, sizeof err);
    CHECK(pfc_controller_new(NULL, &err) == NULL);
    CHECK(err.code == PFC_ERROR_NULL_ARGUMENT);
    CHECK(strstr(err.message, "cfg") != NULL);
    CHECK(pfc_controller_new(NULL, NULL) == NULL);

    CHECK(pfc_controller_step(NULL, 100.0, 0.0, &u) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_step(c, 100.0, 0.0, NULL) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_reset(NULL) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_set_alpha(NULL, 0.95, NULL) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_set_alpha(NULL, 0.95, &err) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(err.code == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_set_input_limits(NULL, -1.0, 1.0, NULL) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_state_estimate(NULL, x, &y) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_state_estimate(c, NULL, &y) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_state_estimate(c, x, NULL) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_disturbance_estimate(NULL, &y) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_disturbance_estimate(c, NULL) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_coincidence_horizon(NULL, &n1) == PFC_ERROR_NULL_ARGUMENT);
    CHECK(pfc_controller_coincidence_horizon(c, NULL) == PFC_ERROR_NULL_ARGUMENT);

    /* None of the refused calls touched the controller: it still starts from rest. */
    CHECK(pfc_controller_step(c, 100.0, 0.0, &u) == PFC_OK);
    CHECK(u == 315.0);

    pfc_controller_free(NULL); /* no-op */
    pfc_controller_free(c);
}

static void bad_configurations(void) {
    PfcConfig cfg;
    CHECK(pfc_config_default(&cfg) == PFC_OK);
    cfg.alpha = 2.0;
    expect_refused(&cfg, "alpha");
    cfg.alpha = NAN;
    expect_refused(&cfg, "alpha");

    pfc_config_default(&cfg);
    cfg.observer_pole = 1.0;
    expect_refused(&cfg, "observer_pole");

    pfc_config_default(&cfg);
    cfg.u_min = 10.0;
    cfg.u_max = -10.0;
    expect_refused(&cfg, "u_min");

    pfc_config_default(&cfg);
    cfg.sample_period = 0.0;
    expect_refused(&cfg, "sample_period");

    pfc_config_default(&cfg);
    cfg.coincidence_horizon = 5000;
    expect_refused(&cfg, "coincidence_horizon");

    pfc_config_default(&cfg);
    cfg.order = 2; /* the coefficients imply 3 */
    expect_refused(&cfg, "order");

    pfc_config_default(&cfg);
    cfg.a[5] = INFINITY;
    expect_refused(&cfg, "a[6]");

    pfc_config_default(&cfg);
    cfg.observer = (PfcObserverKind)7;
    expect_refused(&cfg, "observer");

    /* A zero-filled configuration is refused, not taken as some default (observer 0 is
       no PfcObserverKind, and alpha 0 is out of range too). */
    memset(&cfg, 0, sizeof cfg);
    expect_refused(&cfg, "observer");
    pfc_config_default(&cfg);
    cfg.alpha = 0.0;
    expect_refused(&cfg, "alpha");

    /* order 0 means "not checked". */
    pfc_config_default(&cfg);
    cfg.order = 0;
    {
        PfcError err;
        PfcController *c = pfc_controller_new(&cfg, &err);
        CHECK(c != NULL);
        CHECK(err.code == PFC_OK);
        CHECK(err.message[0] == '\0');
        pfc_controller_free(c);
    }
}

static void non_finite_inputs_leave_the_state_unchanged(void) {
    PfcController *c = paper_controller();
    PfcController *twin = paper_controller();
    const double bad[3] = {NAN, INFINITY, -INFINITY};
    Estimate before, after;
    double u = 0.0, u_twin = 0.0;
    int k, i;
    CHECK(c != NULL && twin != NULL);
    /* Move both off rest first, so that "unchanged" is not trivially zero. */
    for (k = 0; k < 20; k++) {
        double y = 0.5 * k;
        CHECK(pfc_controller_step(c, 100.0, y, &u) == PFC_OK);
        CHECK(pfc_controller_step(twin, 100.0, y, &u_twin) == PFC_OK);
    }
    CHECK(estimate_of(c, &before));
    for (i = 0; i < 3; i++) {
        double out = -12345.0;
        CHECK(pfc_controller_step(c, bad[i], 10.0, &out) == PFC_ERROR_INVALID_INPUT);
        CHECK(pfc_controller_step(c, 100.0, bad[i], &out) == PFC_ERROR_INVALID_INPUT);
        CHECK(out == -12345.0); /* not written */
    }
    /* Finite but so large that the update overflows: refused the same way. */
    {
        double out = -12345.0;
        CHECK(pfc_controller_step(c, 1e308, -1e308, &out) == PFC_ERROR_INVALID_INPUT);
        CHECK(pfc_controller_step(c, 1e308, 10.0, &out) == PFC_ERROR_INVALID_INPUT);
        CHECK(out == -12345.0);
    }
    CHECK(estimate_of(c, &after));
    CHECK(same_estimate(&before, &after));
    /* The next step is the one the twin, which never saw a bad input, computes. */
    CHECK(pfc_controller_step(c, 100.0, 10.0, &u) == PFC_OK);
    CHECK(pfc_controller_step(twin, 100.0, 10.0, &u_twin) == PFC_OK);
    CHECK(u == u_twin);
    CHECK(estimate_of(c, &before) && estimate_of(twin, &after));
    CHECK(same_estimate(&before, &after));
    pfc_controller_free(c);
    pfc_controller_free(twin);
}

static void online_retuning(void) {
    PfcController *c = paper_controller();
    PfcError err;
    double u = 0.0;
    CHECK(c != NULL);
    CHECK(pfc_controller_step(c, 100.0, 0.0, &u) == PFC_OK);

    memset(&err, 0, sizeof err);
    CHECK(pfc_controller_set_alpha(c, 2.0, &err) == PFC_ERROR_INVALID_CONFIG);
    CHECK(err.code == PFC_ERROR_INVALID_CONFIG);
    CHECK(strstr(err.message, "alpha") != NULL);
    CHECK(pfc_controller_set_alpha(c, 0.0, NULL) == PFC_ERROR_INVALID_CONFIG);
    CHECK(pfc_controller_set_alpha(c, NAN, NULL) == PFC_ERROR_INVALID_CONFIG);
    CHECK(pfc_controller_set_alpha(c, 0.95, &err) == PFC_OK);
    CHECK(err.code == PFC_OK && err.message[0] == '\0');

    CHECK(pfc_controller_set_input_limits(c, 1.0, -1.0, &err) == PFC_ERROR_INVALID_CONFIG);
    CHECK(strstr(err.message, "u_min") != NULL);
    CHECK(pfc_controller_set_input_limits(c, -50.0, 50.0, &err) == PFC_OK);
    CHECK(pfc_controller_reset(c) == PFC_OK);
    CHECK(pfc_controller_step(c, 100.0, 0.0, &u) == PFC_OK);
    CHECK(u == 50.0); /* the new limit clips the first step */
    pfc_controller_free(c);
}

static void static_strings(void) {
    const char *v = pfc_version();
    int code;
    CHECK(v != NULL && v[0] >= '0' && v[0] <= '9');
    for (code = PFC_OK; code <= PFC_ERROR_PANIC; code++) {
        const char *m = pfc_status_message(code);
        CHECK(m != NULL && m[0] != '\0');
        CHECK(strcmp(m, pfc_status_message(-1)) != 0);
    }
    CHECK(strcmp(pfc_status_message(PFC_OK), "success") == 0);
    CHECK(strstr(pfc_status_message(999), "unknown") != NULL);
}

int main(void) {
    null_arguments();
    bad_configurations();
    non_finite_inputs_leave_the_state_unchanged();
    online_retuning();
    static_strings();
    printf("api_errors: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
