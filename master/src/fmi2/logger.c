/* The logger drillcosim hands to FMUs. FMI 2.0 declares it variadic, printf-style (the message
 * is a format string, its arguments follow), and Rust cannot define variadic functions on
 * stable: this shim formats with vsnprintf and passes the finished text to Rust. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

extern void drillcosim_log_sink(void *env, const char *instance, int status,
                                const char *category, const char *text);

void drillcosim_logger(void *env, const char *instance, int status, const char *category,
                       const char *message, ...) {
    char small[1024];
    va_list args, again;
    if (message == NULL) {
        drillcosim_log_sink(env, instance, status, category, "");
        return;
    }
    va_start(args, message);
    va_copy(again, args);
    int n = vsnprintf(small, sizeof small, message, args);
    va_end(args);
    if (n < 0) {
        /* Not a valid format: pass the text as it is. */
        drillcosim_log_sink(env, instance, status, category, message);
    } else if ((size_t)n < sizeof small) {
        drillcosim_log_sink(env, instance, status, category, small);
    } else {
        char *big = malloc((size_t)n + 1);
        if (big != NULL) {
            vsnprintf(big, (size_t)n + 1, message, again);
            drillcosim_log_sink(env, instance, status, category, big);
            free(big);
        } else {
            drillcosim_log_sink(env, instance, status, category, small); /* truncated */
        }
    }
    va_end(again);
}
