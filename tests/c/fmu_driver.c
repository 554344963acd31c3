/* A minimal FMI 2.0 Co-Simulation master in C, for running a platform binary of Chassis.fmu
   (or any FMI 2.0 CS binary) outside fmpy: tests/python/test_platforms.py cross-compiles it
   with mingw-w64 and runs it under Wine on binaries/win64/Chassis.dll, and builds it natively
   for binaries/linux64/Chassis.so.

   Usage: fmu_driver LIBRARY GUID RESOURCE_URI STOP_TIME STEP [r:VR=BITS | i:VR=INT ...] -- VR...

   Reals travel as the 16 hex digits of their IEEE 754 bit pattern, both ways, so that no
   decimal conversion of either C runtime (glibc's or msvcrt's) stands between the two runs:
   STOP_TIME, STEP and r: values are given so, and each communication point is printed as one
   line "STATUS TIME_BITS VALUE_BITS..." with the outputs VR... after "--", from t = 0 (after
   initialisation) to STOP_TIME. An i: value is set with fmi2SetInteger (Integer and
   Enumeration variables). The FMU's log goes to stderr, one line a message, as
   "log STATUS CATEGORY: TEXT". The run stops at the first step that does not return fmi2OK
   and exits with that status; 0 when every call returned fmi2OK. */
#define __USE_MINGW_ANSI_STDIO 1
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library;
static library open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library lib, const char *name) { return (void *)GetProcAddress(lib, name); }
static void close_library(library lib) { FreeLibrary(lib); }
#else
#include <dlfcn.h>
typedef void *library;
static library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library lib, const char *name) { return dlsym(lib, name); }
static void close_library(library lib) { dlclose(lib); }
#endif

enum { MAX_SETS = 256, MAX_OUTPUTS = 512 };

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[8192];
    va_list args;
    (void)env;
    (void)instance;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    fprintf(stderr, "log %d %s: %s\n", (int)status, category ? category : "", text);
}

static double from_bits(const char *hex) {
    uint64_t bits = strtoull(hex, NULL, 16);
    double x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

static unsigned long long to_bits(double x) {
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return (unsigned long long)bits;
}

static int fail(const char *what) {
    fprintf(stderr, "fmu_driver: %s\n", what);
    return 100;
}

#define LOOKUP(type, name)                                                                   \
    type name = (type)symbol(lib, #name);                                                    \
    if (!name) return fail("missing export " #name)

int main(int argc, char **argv) {
    if (argc < 7) {
        return fail("usage: fmu_driver LIBRARY GUID RESOURCE_URI STOP_BITS STEP_BITS "
                    "[r:VR=BITS | i:VR=INT ...] -- VR...");
    }
    const char *path = argv[1], *guid = argv[2], *resources = argv[3];
    double stop = from_bits(argv[4]), h = from_bits(argv[5]);
    int a = 6;
    fmi2ValueReference real_vr[MAX_SETS], int_vr[MAX_SETS], out_vr[MAX_OUTPUTS];
    fmi2Real real_value[MAX_SETS], out_value[MAX_OUTPUTS];
    fmi2Integer int_value[MAX_SETS];
    size_t n_real = 0, n_int = 0, n_out = 0;
    for (; a < argc && strcmp(argv[a], "--") != 0; a++) {
        const char *arg = argv[a], *eq = strchr(arg, '=');
        if (!eq || arg[1] != ':' || n_real == MAX_SETS || n_int == MAX_SETS) {
            return fail("a start value is r:VR=BITS or i:VR=INT");
        }
        fmi2ValueReference vr = (fmi2ValueReference)strtoul(arg + 2, NULL, 10);
        if (arg[0] == 'r') {
            real_vr[n_real] = vr;
            real_value[n_real++] = from_bits(eq + 1);
        } else if (arg[0] == 'i') {
            int_vr[n_int] = vr;
            int_value[n_int++] = (fmi2Integer)strtol(eq + 1, NULL, 10);
        } else {
            return fail("a start value is r:VR=BITS or i:VR=INT");
        }
    }
    for (a++; a < argc && n_out < MAX_OUTPUTS; a++) {
        out_vr[n_out++] = (fmi2ValueReference)strtoul(argv[a], NULL, 10);
    }

    library lib = open_library(path);
    if (!lib) return fail("cannot load the library");
    LOOKUP(fmi2InstantiateTYPE *, fmi2Instantiate);
    LOOKUP(fmi2FreeInstanceTYPE *, fmi2FreeInstance);
    LOOKUP(fmi2SetupExperimentTYPE *, fmi2SetupExperiment);
    LOOKUP(fmi2EnterInitializationModeTYPE *, fmi2EnterInitializationMode);
    LOOKUP(fmi2ExitInitializationModeTYPE *, fmi2ExitInitializationMode);
    LOOKUP(fmi2SetRealTYPE *, fmi2SetReal);
    LOOKUP(fmi2SetIntegerTYPE *, fmi2SetInteger);
    LOOKUP(fmi2GetRealTYPE *, fmi2GetReal);
    LOOKUP(fmi2DoStepTYPE *, fmi2DoStep);
    LOOKUP(fmi2TerminateTYPE *, fmi2Terminate);
    LOOKUP(fmi2GetVersionTYPE *, fmi2GetVersion);
    LOOKUP(fmi2GetTypesPlatformTYPE *, fmi2GetTypesPlatform);
    if (strcmp(fmi2GetVersion(), "2.0") != 0 || strcmp(fmi2GetTypesPlatform(), "default") != 0) {
        return fail("fmi2GetVersion or fmi2GetTypesPlatform is not 2.0/default");
    }

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = fmi2Instantiate("driver", fmi2CoSimulation, guid, resources, &callbacks,
                                      fmi2False, fmi2False);
    if (!c) return fail("fmi2Instantiate returned NULL");
    fmi2Status s = fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, stop);
    if (s == fmi2OK && n_real) s = fmi2SetReal(c, real_vr, n_real, real_value);
    if (s == fmi2OK && n_int) s = fmi2SetInteger(c, int_vr, n_int, int_value);
    if (s == fmi2OK) s = fmi2EnterInitializationMode(c);
    if (s == fmi2OK) s = fmi2ExitInitializationMode(c);
    int status = (int)s;
    /* communication points t_k = k h, and steps t_(k+1) - t_k, as fmpy takes them */
    for (long k = 0; status == fmi2OK; k++) {
        double t = (double)k * h;
        s = fmi2GetReal(c, out_vr, n_out, out_value);
        if (s != fmi2OK) {
            status = (int)s;
            break;
        }
        printf("%d %016llx", status, to_bits(t));
        for (size_t i = 0; i < n_out; i++) printf(" %016llx", to_bits(out_value[i]));
        printf("\n");
        if (t + 0.5 * h > stop) break;
        status = (int)fmi2DoStep(c, t, (double)(k + 1) * h - t, fmi2True);
    }
    if (status != fmi2OK) printf("%d end\n", status);
    if (status == fmi2OK) status = (int)fmi2Terminate(c);
    fmi2FreeInstance(c);
    close_library(lib);
    return status;
}
