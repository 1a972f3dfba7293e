/*
 * firmware.c: bare-metal firmware for an emulated Cortex-M (QEMU mps2-an386, Cortex-M4F, and
 * mps2-an385 for the Cortex-M0+ build): no operating system, no heap, no C library beyond
 * memcpy/memset. It closes the loop between the PFC library and the emulated actuator
 * (actuator.c) from the 100 Hz SysTick interrupt for RUN_SAMPLES samples with each observer,
 * prints the u checksums through semihosting, then measures the instructions per
 * pfc_controller_step (QEMU -icount: one instruction is one nanosecond of virtual time, read
 * with SysTick) and the stack used, and exits through semihosting (status 0 on success).
 */
#include <stdint.h>

#include "actuator.h"
#include "control.h"

/* ---- semihosting (the debugger's console; QEMU's -semihosting) ---- */

static uint32_t semihost(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static void put(const char *s)
{
    semihost(0x04u, s); /* SYS_WRITE0 */
}

static void put_u32(uint32_t v)
{
    char buf[11];
    int i = 10;
    buf[i] = '\0';
    do {
        buf[--i] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u);
    put(&buf[i]);
}

static void put_hex64(uint64_t v)
{
    char buf[17];
    for (int i = 15; i >= 0; i--) {
        buf[i] = "0123456789abcdef"[v & 0xfu];
        v >>= 4;
    }
    buf[16] = '\0';
    put(buf);
}

static void __attribute__((noreturn)) exit_with(int failed)
{
    /* SYS_EXIT with ADP_Stopped_ApplicationExit (status 0) or RunTimeErrorUnknown (1). */
    semihost(0x18u, (const void *)(uintptr_t)(failed ? 0x20023u : 0x20026u));
    for (;;) {
    }
}

/* ---- the library's panic hook: the actuator's safe state, then stop ---- */

void pfc_panic(void)
{
    actuator_write_valve(0.0);
    put("pfc_panic: the library panicked\n");
    exit_with(1);
}

/* ---- SysTick ---- */

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SYST_ENABLE 1u
#define SYST_TICKINT 2u
#define SYST_CPU_CLOCK 4u
#define CPU_HZ 25000000u /* the MPS2 boards' system clock */
#define TICKS_MASK 0x00FFFFFFu

static void systick_start(uint32_t reload, uint32_t interrupt)
{
    SYST_CSR = 0u;
    SYST_RVR = reload;
    SYST_CVR = 0u;
    SYST_CSR = SYST_ENABLE | SYST_CPU_CLOCK | interrupt;
}

static void systick_stop(void)
{
    SYST_CSR = 0u;
}

/* SysTick counts down: the ticks from t0 to t1 (less than one wrap apart). */
static uint32_t ticks_between(uint32_t t0, uint32_t t1)
{
    return (t0 - t1) & TICKS_MASK;
}

/* ---- the closed loop from the interrupt ---- */

static const char *const observer_names[2] = {"reduced-order", "full-order"};
static const PfcObserverKind observers[2] = {PFC_OBSERVER_REDUCED_ORDER,
                                             PFC_OBSERVER_FULL_ORDER};

static int run_closed_loop(int which)
{
    if (control_init(observers[which]) != 0) {
        put("pfc_controller_init failed\n");
        return 1;
    }
    systick_start(CPU_HZ / 100u - 1u, SYST_TICKINT); /* 10 ms */
    while (control_k < RUN_SAMPLES) {
        __asm__ volatile("wfi");
    }
    systick_stop();
    put(observer_names[which]);
    put(": samples ");
    put_u32(actuator_samples());
    put(" faults ");
    put_u32(control_faults);
    put(" u checksum ");
    put_hex64(actuator_u_checksum());
    put("\n");
    return control_faults != 0u || actuator_samples() != RUN_SAMPLES;
}

/* ---- instructions per update ---- */

/* 2 n instructions (plus the call). */
static void __attribute__((noinline)) spin(uint32_t n)
{
    __asm__ volatile(".syntax unified\n1: subs %0, %0, #1\n\tbne 1b" : "+l"(n) : : "cc");
}

static uint32_t ticks_of_spin(uint32_t n)
{
    uint32_t t0 = SYST_CVR;
    spin(n);
    return ticks_between(t0, SYST_CVR);
}

static void paint_stack(void);
static uint32_t stack_used(void);

static int measure_updates(int which, uint32_t instr_per_tick_num, uint32_t instr_per_tick_den)
{
    if (control_init(observers[which]) != 0) {
        return 1;
    }
    paint_stack(); /* from here on: the stack of the update loop alone */
    uint64_t total = 0, baseline = 0;
    uint32_t worst = 0;
    int failed = 0;
    for (uint32_t k = 0; k < RUN_SAMPLES; k++) {
        double y = actuator_read_position();
        double u = 0.0;
        uint32_t t0 = SYST_CVR;
        uint32_t t1 = SYST_CVR;
        failed |= pfc_controller_step(pfc, setpoint_mm(k), y, &u) != PFC_OK;
        uint32_t t2 = SYST_CVR;
        uint32_t ticks = ticks_between(t1, t2);
        baseline += ticks_between(t0, t1);
        total += ticks;
        if (ticks > worst) {
            worst = ticks;
        }
        actuator_write_valve(u);
    }
    /* instructions = ticks * num / den; the baseline is one SYST_CVR read. */
    uint64_t mean = ((total - baseline) * instr_per_tick_num + RUN_SAMPLES * instr_per_tick_den / 2u) /
                    ((uint64_t)RUN_SAMPLES * instr_per_tick_den);
    uint64_t max = ((uint64_t)worst * instr_per_tick_num + instr_per_tick_den / 2u) / instr_per_tick_den;
    put(observer_names[which]);
    put(": instructions per update mean ");
    put_u32((uint32_t)mean);
    put(" max ");
    put_u32((uint32_t)max);
    put(" (");
    put_u32(RUN_SAMPLES);
    put(" updates, QEMU -icount), stack ");
    put_u32(stack_used());
    put(" bytes\n");
    return failed;
}

/* ---- stack use: painted at start, the untouched part counted at the end ---- */

extern uint32_t _sstack[], _estack[];
#define STACK_PAINT 0x5354434bu

static void paint_stack(void)
{
    uintptr_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (uint32_t *p = _sstack; (uintptr_t)p < sp - 64u; p++) {
        *p = STACK_PAINT;
    }
}

static uint32_t stack_used(void)
{
    uint32_t *p = _sstack;
    while (p < _estack && *p == STACK_PAINT) {
        p++;
    }
    return (uint32_t)((uintptr_t)_estack - (uintptr_t)p);
}

int main(void)
{
    paint_stack();
    uint32_t init_stack;
    put("PneumaticPFC ");
    put(pfc_version());
    put(" on ");
#if defined(__ARM_ARCH_7EM__)
    put("Cortex-M4F (thumbv7em-none-eabihf)");
#else
    put("Cortex-M0+ code (thumbv6m-none-eabi)");
#endif
    put(": controller storage ");
    put_u32((uint32_t)pfc_controller_size());
    put(" of ");
    put_u32((uint32_t)sizeof(PfcControllerStorage));
    put(" bytes\n");

    int failed = run_closed_loop(0);
    failed |= run_closed_loop(1);
    init_stack = stack_used(); /* pfc_controller_init's design dominates */

    /* SysTick free-running: instructions per tick from two spin loops (their difference
     * is exactly 2 * 400000 instructions). */
    systick_start(TICKS_MASK, 0u);
    uint32_t short_ticks = ticks_of_spin(100000u);
    uint32_t long_ticks = ticks_of_spin(500000u);
    uint32_t num = 2u * 400000u, den = long_ticks - short_ticks;
    failed |= measure_updates(0, num, den);
    failed |= measure_updates(1, num, den);
    systick_stop();

    put("stack used with pfc_controller_init: ");
    put_u32(init_stack);
    put(" of ");
    put_u32((uint32_t)((uintptr_t)_estack - (uintptr_t)_sstack));
    put(" bytes\n");
    exit_with(failed);
}

/* ---- start-up and vector table ---- */

extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[];

void reset_handler(void)
{
    for (uint32_t *src = _sidata, *dst = _sdata; dst < _edata;) {
        *dst++ = *src++;
    }
    for (uint32_t *dst = _sbss; dst < _ebss;) {
        *dst++ = 0u;
    }
#if defined(__ARM_FP)
    /* Full access to the FPU (coprocessors 10 and 11) before any floating-point code. */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    main();
}

static void fault_handler(void)
{
    put("fault: exception taken\n");
    exit_with(1);
}

typedef void (*vector)(void);

struct vector_table {
    uint32_t *initial_sp;
    vector handlers[15];
};

__attribute__((section(".vectors"), used)) static const struct vector_table vectors = {
    _estack,
    {
        reset_handler,
        fault_handler, /* NMI */
        fault_handler, /* HardFault */
        fault_handler, /* MemManage */
        fault_handler, /* BusFault */
        fault_handler, /* UsageFault */
        0,
        0,
        0,
        0,
        fault_handler,     /* SVCall */
        fault_handler,     /* DebugMonitor */
        0,
        fault_handler,     /* PendSV */
        control_interrupt, /* SysTick: the 100 Hz control loop */
    },
};
