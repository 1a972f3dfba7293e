/*
 * fmu_load.h: how the C masters (tests/c/fmu_master.c, tests/c/fmu3_master.c,
 * tests/dist/fmu_trace.c) open an FMU's shared library and look up its functions, with
 * <dlfcn.h>: on Linux the system's, on Windows tests/dist/windows/dlfcn.h (LoadLibrary).
 *
 *   void *library = fmu_open(path);               NULL, with a message, when it fails
 *   FMU_LOAD(fmu, field, "fmi2DoStep")           1 when found, else 0 with a message
 *
 * FMU_LOAD expects `fmu->library` and stores into `fmu->field`, a function pointer.
 * Include once per test program.
 */
#ifndef PFC_TESTS_FMU_LOAD_H
#define PFC_TESTS_FMU_LOAD_H

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

/* Loads the library at `path` with its symbols resolved now and kept local. */
static void *fmu_open(const char *path) {
    void *library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (library == NULL) {
        fprintf(stderr, "dlopen %s: %s\n", path, dlerror());
    }
    return library;
}

/* dlsym returns an object pointer; ISO C has no conversion to a function pointer, so the
 * bytes are copied into *function_pointer (what POSIX guarantees to work). */
static int fmu_symbol(void *library, const char *name, void *function_pointer, size_t size) {
    void *p = dlsym(library, name);
    if (p == NULL) {
        fprintf(stderr, "missing symbol %s: %s\n", name, dlerror());
        return 0;
    }
    memcpy(function_pointer, &p, size);
    return 1;
}

#define FMU_LOAD(fmu, field, name) \
    fmu_symbol((fmu)->library, name, &(fmu)->field, sizeof (fmu)->field)

#endif
