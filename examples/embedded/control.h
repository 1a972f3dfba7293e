/* control.h: the control interrupt of the firmware example (control.c). */
#ifndef CONTROL_H
#define CONTROL_H

#include <stdint.h>

#include "pneumatic_pfc_embedded.h"

/* The controller, in storage of the firmware's own (no heap). */
extern PfcControllerStorage pfc_storage;
extern PfcController *pfc;
/* Sample counter k and the number of refused updates, written by the interrupt. */
extern volatile uint32_t control_k;
extern volatile uint32_t control_faults;

/* Makes the controller in pfc_storage with the paper's set-up and the given observer, and
 * puts the actuator at rest; returns 0 on success. */
int control_init(PfcObserverKind observer);

/* The 100 Hz control interrupt: one sample k of the loop. */
void control_interrupt(void);

#endif
