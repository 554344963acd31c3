/* A real variadic fmi2CallbackLogger for the FFI tests (build.rs compiles it into a static
   library linked into the test binaries only). It formats like an importer does, with
   vsnprintf, and hands the result to the Rust test through fmi2_test_record. The fmi2 types
   are spelled as their C equivalents so that no FMI header is needed here. */
#include <stdarg.h>
#include <stdio.h>

void fmi2_test_record(void *env, const char *instance, int status, const char *category,
                      const char *format, const char *text);

void fmi2_test_logger(void *env, const char *instance, int status, const char *category,
                      const char *message, ...) {
    char text[8192];
    va_list args;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    fmi2_test_record(env, instance, status, category, message, text);
}
