/* bcryptprimitives.dll for the Wine test only: Rust's standard library on Windows imports
   ProcessPrng from bcryptprimitives.dll (present on every Windows 10 and later) to seed its
   hash maps, and Debian 12's Wine 8.0 has no such DLL, so Chassis.dll would not load there.
   tests/python/test_platforms.py builds this beside the test driver, where the loader finds it
   first; it fills the buffer from Wine's own RtlGenRandom (advapi32's SystemFunction036). It is
   never packaged: the FMU's DLL imports the system's own. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        length -= n;
    }
    return TRUE;
}
