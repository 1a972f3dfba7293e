/*
 * host_main.c: the firmware example's control loop on the host, linked with the host build
 * of the same library (libpneumatic_pfc_embedded.a for x86-64): runs control_interrupt
 * RUN_SAMPLES times for each observer and prints the u checksums in the firmware's format.
 */
#include <inttypes.h>
#include <stdio.h>

#include "actuator.h"
#include "control.h"

static int run(const char *name, PfcObserverKind observer)
{
    if (control_init(observer) != 0) {
        fprintf(stderr, "pfc_controller_init failed\n");
        return 1;
    }
    for (uint32_t k = 0; k < RUN_SAMPLES; k++) {
        control_interrupt();
    }
    printf("%s: samples %" PRIu32 " faults %" PRIu32 " u checksum %016" PRIx64 "\n", name,
           actuator_samples(), control_faults, actuator_u_checksum());
    return control_faults != 0;
}

int main(void)
{
    int failed = run("reduced-order", PFC_OBSERVER_REDUCED_ORDER);
    failed |= run("full-order", PFC_OBSERVER_FULL_ORDER);
    return failed;
}
