/* actuator.c: see actuator.h. */
#include "actuator.h"

#include <string.h>

#define ORDER PFC_MAX_ORDER

static double plant_a[ORDER], plant_b[ORDER];
static double y_past[ORDER], u_past[ORDER];
static uint64_t noise_state, checksum;
static uint32_t samples;

double setpoint_mm(uint32_t k)
{
    static const double profile[4] = {100.0, 20.0, 60.0, 0.0};
    return profile[(k / 500u) % 4u];
}

void actuator_reset(const PfcConfig *model)
{
    memcpy(plant_a, model->a, sizeof plant_a);
    memcpy(plant_b, model->b, sizeof plant_b);
    memset(y_past, 0, sizeof y_past);
    memset(u_past, 0, sizeof u_past);
    noise_state = 0x9e3779b97f4a7c15u;
    checksum = 0xcbf29ce484222325u;
    samples = 0;
}

static double plant_output(void)
{
    double y = 0.0;
    for (int i = 0; i < ORDER; i++) {
        y += plant_b[i] * u_past[i] - plant_a[i] * y_past[i];
    }
    return y;
}

/* Uniform in [-0.025, 0.025) mm: 53 bits of a 64-bit LCG (Knuth's MMIX constants). */
static double noise_mm(void)
{
    noise_state = noise_state * 6364136223846793005u + 1442695040888963407u;
    return ((double)(noise_state >> 11) * 0x1p-53 - 0.5) * 0.05;
}

double actuator_read_position(void)
{
    return plant_output() + noise_mm();
}

void actuator_write_valve(double u)
{
    double y = plant_output();
    uint64_t bits;
    memcpy(&bits, &u, sizeof bits);
    for (int i = 0; i < 8; i++) {
        checksum = (checksum ^ ((bits >> (8 * i)) & 0xffu)) * 0x100000001b3u;
    }
    memmove(&y_past[1], &y_past[0], (ORDER - 1) * sizeof y_past[0]);
    memmove(&u_past[1], &u_past[0], (ORDER - 1) * sizeof u_past[0]);
    y_past[0] = y;
    u_past[0] = u;
    samples++;
}

uint64_t actuator_u_checksum(void)
{
    return checksum;
}

uint32_t actuator_samples(void)
{
    return samples;
}
