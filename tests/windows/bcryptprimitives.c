/* A stand-in for Windows' bcryptprimitives.dll, for the wine test only (never shipped).
 *
 * Rust's standard library for x86_64-pc-windows-gnu imports ProcessPrng from
 * bcryptprimitives.dll (its random source for HashMap keys), which every Windows since 10 ships
 * in System32, but wine 8.0 (Debian 12's) does not have: without this file beside loader.exe the
 * FMU DLLs fail to load under wine with error 126. ProcessPrng fills the buffer with random bytes
 * and always returns TRUE; here the bytes come from BCryptGenRandom, which wine 8 does have. */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T size)
{
    while (size > 0) {
        ULONG n = size > 0x40000000 ? 0x40000000 : (ULONG)size;
        if (BCryptGenRandom(NULL, data, n, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0)
            ExitProcess(3); /* ProcessPrng cannot fail; neither may its stand-in */
        data += n;
        size -= n;
    }
    return TRUE;
}
