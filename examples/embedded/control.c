/*
 * control.c: the firmware example's control loop. control_interrupt runs every 10 ms from
 * the timer interrupt (SysTick) on the microcontroller, and in a plain loop on the host; it
 * is the same code on both, so both must produce the same u sequence, bit for bit.
 */
#include "control.h"

#include "actuator.h"

PfcControllerStorage pfc_storage;
PfcController *pfc;
volatile uint32_t control_k;
volatile uint32_t control_faults;

int control_init(PfcObserverKind observer)
{
    PfcConfig cfg;
    PfcError err;
    if (pfc_config_default(&cfg) != PFC_OK) {
        return 1;
    }
    cfg.observer = observer;
    pfc = pfc_controller_init(&pfc_storage, sizeof pfc_storage, &cfg, &err);
    if (pfc == NULL) {
        return 1;
    }
    actuator_reset(&cfg);
    control_k = 0;
    control_faults = 0;
    return 0;
}

/* The control interrupt (the README's snippet). */
void control_interrupt(void)
{
    double y = actuator_read_position(); /* sensor, mm */
    double u;
    if (pfc_controller_step(pfc, setpoint_mm(control_k), y, &u) != PFC_OK) {
        u = 0.0; /* a refused sample (NaN from the sensor): valve to neutral */
        control_faults++;
    }
    actuator_write_valve(u);
    control_k++;
}
