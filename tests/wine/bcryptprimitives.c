/* A stand-in for Windows' bcryptprimitives.dll for the wine test only (never part of an
 * FMU): Rust's standard library on Windows imports ProcessPrng from it, which wine 8.0
 * (Debian 12) does not provide. ProcessPrng fills a buffer with random bytes; this one
 * asks RtlGenRandom (advapi32's SystemFunction036), which wine has. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk))
            return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
