/*
 * Test-only stand-in for Windows' bcryptprimitives.dll, for Wine versions that lack it
 * (Debian 12's Wine 8.0). Rust's standard library on x86_64-pc-windows-gnu imports
 * ProcessPrng from it, which every Windows 10 and later has. This DLL exports the same
 * function, forwarding to BCryptGenRandom with the system RNG. tests/dist/run.sh places it
 * next to the test programs only: the FMU's DLL is unchanged and never ships with it.
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000u ? 0x40000000u : (ULONG)length;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
