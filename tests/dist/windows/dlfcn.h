/*
 * The four <dlfcn.h> functions the C masters use (through tests/c/fmu_load.h:
 * tests/c/fmu_master.c, tests/c/fmu3_master.c, tests/dist/fmu_trace.c), on Windows:
 * LoadLibraryA, GetProcAddress, FreeLibrary and GetLastError. Put this directory on the
 * include path of a mingw-w64 build (tests/dist/run.sh) to build those masters unchanged
 * for x86-64 Windows.
 */
#ifndef PFC_TESTS_WINDOWS_DLFCN_H
#define PFC_TESTS_WINDOWS_DLFCN_H

#include <stdio.h>
#include <string.h>
#include <windows.h>

#define RTLD_NOW 2
#define RTLD_LOCAL 0

static void *dlopen(const char *path, int flags) {
    (void)flags;
    return (void *)LoadLibraryA(path);
}

/* GetProcAddress returns a function pointer; the masters copy it back into one. */
static void *dlsym(void *library, const char *name) {
    FARPROC p = GetProcAddress((HMODULE)library, name);
    void *object;
    if (p == NULL) {
        return NULL;
    }
    memcpy(&object, &p, sizeof object);
    return object;
}

static int dlclose(void *library) { return FreeLibrary((HMODULE)library) ? 0 : 1; }

static const char *dlerror(void) {
    static char text[64];
    snprintf(text, sizeof text, "Windows error %lu", (unsigned long)GetLastError());
    return text;
}

#endif
