/* A stand-in for bcryptprimitives.dll, for the wine test only (never packed into the FMU):
 * Wine 8 has no such DLL, and Rust's standard library imports ProcessPrng from it on Windows
 * (Windows 10 ships it). ProcessPrng fills the buffer from RtlGenRandom (advapi32's
 * SystemFunction036), and like the real one always returns TRUE. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, n))
            ExitProcess(3);
        data += n;
        length -= n;
    }
    return TRUE;
}
