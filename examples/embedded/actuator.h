/*
 * actuator.h: the hardware the firmware example talks to, emulated: the position sensor
 * and the valve of the paper's actuator are its third-order ARX model (Ts = 0.01 s),
 *   y(k) = -sum_i a_i y(k-i) + sum_i b_i u(k-i),   i = 1..3
 *   a = {-1.932, 1.092, -0.1577},  b = {0.001269, 0.0004517, -0.0003498},
 * with a small deterministic measurement noise. The same code runs on the emulated
 * Cortex-M4 and on the host; the sums are written in the order of pfc_core::sim::ArxPlant,
 * so every double is rounded the same way everywhere.
 */
#ifndef ACTUATOR_H
#define ACTUATOR_H

#include <stdint.h>

#include "pneumatic_pfc_embedded.h"

/* Samples of one closed-loop run (20 s at 100 Hz). */
#define RUN_SAMPLES 2000u

/* The setpoint profile r(k), mm: 100, 20, 60 and 0 mm, 500 samples each. */
double setpoint_mm(uint32_t k);

/* Puts the actuator at rest at 0 mm and restarts the noise and the u checksum. */
void actuator_reset(const PfcConfig *model);
/* The measured position y(k), mm (the ARX output plus noise). */
double actuator_read_position(void);
/* Applies the valve command u(k) and moves the plant to sample k + 1. */
void actuator_write_valve(double u);

/* FNV-1a (64 bit) over the IEEE-754 bit patterns of every u written, little-endian. */
uint64_t actuator_u_checksum(void);
/* Number of valve commands written since actuator_reset. */
uint32_t actuator_samples(void);

#endif
