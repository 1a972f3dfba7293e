/*
 * fmi_cycle.c: a minimal FMI 2.0 co-simulation master in C that loads the controller's
 * shared library with dlopen, as an FMI importer does, and times
 *
 *   1. the cycle of one communication step: fmi2SetReal(setpoint, position) +
 *      fmi2DoStep(t, Ts) + fmi2GetReal(u), in a closed loop against the paper's ARX plant
 *      (bench_common.h); the plant alone is timed with the same loop and subtracted
 *      ("cycle_ns"). Also open loop, fed the sawtooth position of the criterion benches
 *      ("open_loop_cycle_ns"): there the next cycle need not wait for this one's u;
 *   2. fmi2Instantiate + fmi2SetupExperiment + fmi2EnterInitializationMode +
 *      fmi2SetInteger(coincidence_horizon) + fmi2ExitInitializationMode, with the default
 *      n1 = 8 and with the automatic search (n1 = 0); fmi2FreeInstance is not timed.
 *
 * The function types are the official ones (fmi2FunctionTypes.h of the FMI 2.0 standard).
 * The GUID and the value references are read from modelDescription.xml. Prints one JSON
 * object; with --trace it prints instead "reduced k u(k)" (%.17g) for the closed loop of
 * floor.c and core_trace.c, so bench/report.py can check that the FMU computes the same.
 *
 * Usage: fmi_cycle --lib target/release/libpneumatic_pfc.so --md modelDescription.xml
 *                  [--steps N] [--batches B] [--init-repeats R] [--trace]
 *
 * Build: gcc -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -isystem FMI2_HEADERS \
 *            bench/c/fmi_cycle.c -ldl -o fmi_cycle
 */
#define _POSIX_C_SOURCE 200809L

#include "bench_common.h"
#include "fmi2FunctionTypes.h"

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- the FMU's functions */

typedef struct {
    void *handle;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2SetupExperimentTYPE *setup_experiment;
    fmi2EnterInitializationModeTYPE *enter_initialization_mode;
    fmi2ExitInitializationModeTYPE *exit_initialization_mode;
    fmi2SetRealTYPE *set_real;
    fmi2GetRealTYPE *get_real;
    fmi2SetIntegerTYPE *set_integer;
    fmi2GetIntegerTYPE *get_integer;
    fmi2DoStepTYPE *do_step;
} Fmu;

/* dlsym's object pointer copied into a function pointer (ISO C has no cast between them). */
static void bind(void *handle, const char *name, void *slot, size_t size) {
    void *p = dlsym(handle, name);
    if (p == NULL) {
        fprintf(stderr, "fmi_cycle: %s not found: %s\n", name, dlerror());
        exit(1);
    }
    memcpy(slot, &p, size);
}

#define BIND(fmu, field, name) bind((fmu)->handle, name, &(fmu)->field, sizeof (fmu)->field)

static void load(Fmu *fmu, const char *path) {
    fmu->handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (fmu->handle == NULL) {
        fprintf(stderr, "fmi_cycle: cannot load %s: %s\n", path, dlerror());
        exit(1);
    }
    BIND(fmu, instantiate, "fmi2Instantiate");
    BIND(fmu, free_instance, "fmi2FreeInstance");
    BIND(fmu, setup_experiment, "fmi2SetupExperiment");
    BIND(fmu, enter_initialization_mode, "fmi2EnterInitializationMode");
    BIND(fmu, exit_initialization_mode, "fmi2ExitInitializationMode");
    BIND(fmu, set_real, "fmi2SetReal");
    BIND(fmu, get_real, "fmi2GetReal");
    BIND(fmu, set_integer, "fmi2SetInteger");
    BIND(fmu, get_integer, "fmi2GetInteger");
    BIND(fmu, do_step, "fmi2DoStep");
}

/* ---------------------------------------------------------------- the logger */

static int messages;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    messages++;
    fprintf(stderr, "[%s|%d|%s] ", instance ? instance : "?", (int)status,
            category ? category : "?");
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static const fmi2CallbackFunctions CALLBACKS = {logger, calloc, free, NULL, NULL};

/* ---------------------------------------------------------------- modelDescription.xml */

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    char *text;
    long size;
    if (f == NULL || fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0 ||
        fseek(f, 0, SEEK_SET) != 0) {
        fprintf(stderr, "fmi_cycle: cannot read %s\n", path);
        exit(1);
    }
    text = malloc((size_t)size + 1);
    if (text == NULL || fread(text, 1, (size_t)size, f) != (size_t)size) {
        fprintf(stderr, "fmi_cycle: cannot read %s\n", path);
        exit(1);
    }
    text[size] = '\0';
    fclose(f);
    return text;
}

/* The value of attribute `name` in the element starting at `element` (up to its '>'),
 * copied into out[0..size); 0 if absent. */
static int attribute(const char *element, const char *name, char *out, size_t size) {
    const char *end = strchr(element, '>');
    size_t len = strlen(name);
    const char *p = element;
    while ((p = strstr(p, name)) != NULL && (end == NULL || p < end)) {
        if ((p[-1] == ' ' || p[-1] == '\n' || p[-1] == '\t') && p[len] == '=' &&
            p[len + 1] == '"') {
            const char *v = p + len + 2;
            const char *q = strchr(v, '"');
            if (q == NULL || (size_t)(q - v) >= size) {
                return 0;
            }
            memcpy(out, v, (size_t)(q - v));
            out[q - v] = '\0';
            return 1;
        }
        p += len;
    }
    return 0;
}

static fmi2ValueReference value_reference(const char *xml, const char *variable) {
    const char *p = xml;
    char name[128], vr[32];
    while ((p = strstr(p, "<ScalarVariable")) != NULL) {
        if (attribute(p, "name", name, sizeof name) && strcmp(name, variable) == 0 &&
            attribute(p, "valueReference", vr, sizeof vr)) {
            return (fmi2ValueReference)strtoul(vr, NULL, 10);
        }
        p++;
    }
    fprintf(stderr, "fmi_cycle: no variable %s in modelDescription.xml\n", variable);
    exit(1);
}

/* ---------------------------------------------------------------- measurements */

typedef struct {
    char guid[128];
    fmi2ValueReference setpoint, position, u, n1, n1_used;
} Interface;

#define TS 0.01

static fmi2Component instantiate(const Fmu *fmu, const Interface *itf, fmi2Integer n1) {
    fmi2Component c = fmu->instantiate("bench", fmi2CoSimulation, itf->guid, NULL, &CALLBACKS,
                                       fmi2False, fmi2False);
    if (c == NULL || fmu->setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
        fmu->enter_initialization_mode(c) != fmi2OK ||
        fmu->set_integer(c, &itf->n1, 1, &n1) != fmi2OK ||
        fmu->exit_initialization_mode(c) != fmi2OK) {
        fprintf(stderr, "fmi_cycle: instantiation/initialization failed\n");
        exit(1);
    }
    return c;
}

/* The median, over `repeats`, of the initialization time in microseconds; *used is the
 * coincidence horizon the FMU reports. */
static double time_init(const Fmu *fmu, const Interface *itf, fmi2Integer n1, int repeats,
                        fmi2Integer *used) {
    double *us = malloc(sizeof *us * (size_t)repeats);
    double median;
    int r;
    if (us == NULL) {
        exit(1);
    }
    for (r = 0; r < repeats; r++) {
        double t0 = bench_now_ns();
        fmi2Component c = instantiate(fmu, itf, n1);
        double t1 = bench_now_ns();
        us[r] = (t1 - t0) / 1e3;
        if (fmu->get_integer(c, &itf->n1_used, 1, used) != fmi2OK) {
            exit(1);
        }
        fmu->free_instance(c);
    }
    median = bench_median(us, (size_t)repeats);
    free(us);
    return median;
}


/* ns per sample of `steps` closed-loop samples through the FMI cycle; the plant and the
 * time index continue from the previous batch. */
static double time_cycles(const Fmu *fmu, const Interface *itf, fmi2Component c,
                          BenchPlant *plant, long *k, long steps, int trace) {
    const fmi2ValueReference inputs[2] = {itf->setpoint, itf->position};
    double sum = 0.0, t0, t1;
    int status = fmi2OK;
    long i;
    t0 = bench_now_ns();
    for (i = 0; i < steps; i++, (*k)++) {
        double values[2];
        double u = 0.0;
        values[0] = bench_setpoint(*k);
        values[1] = bench_plant_output(plant);
        status |= fmu->set_real(c, inputs, 2, values);
        status |= fmu->do_step(c, (double)*k * TS, TS, fmi2True);
        status |= fmu->get_real(c, &itf->u, 1, &u);
        if (trace) {
            printf("reduced %ld %.17g\n", *k, u);
        }
        sum += u;
        bench_plant_advance(plant, u);
    }
    t1 = bench_now_ns();
    if (status != fmi2OK) {
        fprintf(stderr, "fmi_cycle: a call failed\n");
        exit(1);
    }
    bench_sink = sum;
    return (t1 - t0) / (double)steps;
}

/* ns per cycle with the sawtooth position of core/benches/update.rs and no plant: the next
 * cycle's input does not wait for this cycle's u, so cycles may overlap in the CPU (what
 * an in-process criterion loop measures); the closed loop above cannot. */
static double time_open_cycles(const Fmu *fmu, const Interface *itf, fmi2Component c, long *k,
                               long steps) {
    const fmi2ValueReference inputs[2] = {itf->setpoint, itf->position};
    double sum = 0.0, position = 0.0, t0, t1;
    int status = fmi2OK;
    long i;
    t0 = bench_now_ns();
    for (i = 0; i < steps; i++, (*k)++) {
        double values[2];
        double u = 0.0;
        position += 0.37;
        if (position >= 100.0) {
            position -= 100.0;
        }
        values[0] = 100.0;
        values[1] = position;
        status |= fmu->set_real(c, inputs, 2, values);
        status |= fmu->do_step(c, (double)*k * TS, TS, fmi2True);
        status |= fmu->get_real(c, &itf->u, 1, &u);
        sum += u;
    }
    t1 = bench_now_ns();
    if (status != fmi2OK) {
        fprintf(stderr, "fmi_cycle: a call failed\n");
        exit(1);
    }
    bench_sink = sum;
    return (t1 - t0) / (double)steps;
}


#define MAX_BATCHES 101

int main(int argc, char **argv) {
    const char *lib = "target/release/libpneumatic_pfc.so";
    const char *md = "modelDescription.xml";
    long steps = 1000000;
    int batches = 15, init_repeats = 200, trace = 0, i;
    Fmu fmu;
    Interface itf;
    char *xml;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--lib") == 0 && i + 1 < argc) {
            lib = argv[++i];
        } else if (strcmp(argv[i], "--md") == 0 && i + 1 < argc) {
            md = argv[++i];
        } else if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc) {
            steps = strtol(argv[++i], NULL, 10);
        } else if (strcmp(argv[i], "--batches") == 0 && i + 1 < argc) {
            batches = (int)strtol(argv[++i], NULL, 10);
        } else if (strcmp(argv[i], "--init-repeats") == 0 && i + 1 < argc) {
            init_repeats = (int)strtol(argv[++i], NULL, 10);
        } else if (strcmp(argv[i], "--trace") == 0) {
            trace = 1;
        } else {
            fprintf(stderr,
                    "usage: %s [--lib SO] [--md XML] [--steps N] [--batches B] "
                    "[--init-repeats R] [--trace]\n",
                    argv[0]);
            return 2;
        }
    }
    if (steps < 1 || batches < 1 || batches > MAX_BATCHES || init_repeats < 1) {
        fprintf(stderr, "fmi_cycle: --steps >= 1, 1 <= --batches <= %d, --init-repeats >= 1\n",
                MAX_BATCHES);
        return 2;
    }

    xml = read_file(md);
    {
        const char *root = strstr(xml, "<fmiModelDescription");
        if (root == NULL || !attribute(root, "guid", itf.guid, sizeof itf.guid)) {
            fprintf(stderr, "fmi_cycle: no guid in %s\n", md);
            return 1;
        }
    }
    itf.setpoint = value_reference(xml, "setpoint");
    itf.position = value_reference(xml, "position");
    itf.u = value_reference(xml, "u");
    itf.n1 = value_reference(xml, "coincidence_horizon");
    itf.n1_used = value_reference(xml, "coincidence_horizon_used");
    free(xml);
    load(&fmu, lib);

    if (trace) {
        BenchPlant plant;
        long k = 0;
        fmi2Component c = instantiate(&fmu, &itf, 8);
        bench_plant_init(&plant);
        time_cycles(&fmu, &itf, c, &plant, &k, steps, 1);
        fmu.free_instance(c);
        return messages == 0 ? 0 : 1;
    }

    {
        static double loop_ns[MAX_BATCHES], plant_ns[MAX_BATCHES], diff_ns[MAX_BATCHES];
        static double open_ns[MAX_BATCHES];
        BenchPlant plant;
        long k = 0;
        int b;
        fmi2Integer n1_fixed = 0, n1_auto = 0;
        double init_fixed, init_auto;
        fmi2Component c = instantiate(&fmu, &itf, 8);
        bench_plant_init(&plant);
        bench_time_plant(steps / 10 + 1); /* warm-up */
        time_cycles(&fmu, &itf, c, &plant, &k, steps / 10 + 1, 0);
        for (b = 0; b < batches; b++) {
            plant_ns[b] = bench_time_plant(steps);
            loop_ns[b] = time_cycles(&fmu, &itf, c, &plant, &k, steps, 0);
            diff_ns[b] = loop_ns[b] - plant_ns[b];
            open_ns[b] = time_open_cycles(&fmu, &itf, c, &k, steps);
        }
        fmu.free_instance(c);

        fmu.free_instance(instantiate(&fmu, &itf, 0)); /* warm-up */
        init_fixed = time_init(&fmu, &itf, 8, init_repeats, &n1_fixed);
        init_auto = time_init(&fmu, &itf, 0, init_repeats, &n1_auto);

        printf("{\"cycle_ns\": %.4f, \"loop_ns\": %.4f, \"plant_ns\": %.4f, "
               "\"open_loop_cycle_ns\": %.4f, \"steps\": %ld, "
               "\"batches\": %d, \"init_us_fixed\": %.4f, \"n1_fixed\": %d, "
               "\"init_us_auto\": %.4f, \"n1_auto\": %d, \"init_repeats\": %d, "
               "\"log_messages\": %d}\n",
               bench_median(diff_ns, (size_t)batches), bench_median(loop_ns, (size_t)batches),
               bench_median(plant_ns, (size_t)batches), bench_median(open_ns, (size_t)batches),
               steps, batches, init_fixed,
               (int)n1_fixed, init_auto, (int)n1_auto, init_repeats, messages);
    }
    return messages == 0 ? 0 : 1;
}
