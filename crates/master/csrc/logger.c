/* The FMI 2.0 logger callback (fmi2CallbackLogger, FMI 2.0.5 §2.1.5) is a printf-style
 * variadic function. Stable Rust can call but not define C variadic functions, so this
 * shim formats the message with vsnprintf and hands the finished text to a plain
 * (non-variadic) Rust function whose pointer sits at the start of the component
 * environment. An FMU that passes its message as the format string (no "%s") is still
 * formatted correctly; one that passes "%s" plus the text as well. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*curvebridge_log_sink)(void *env, const char *instance, int status,
                                     const char *category, const char *message);

/* The Rust side's #[repr(C)] environment starts with the sink pointer. */
struct curvebridge_log_env {
    curvebridge_log_sink sink;
};

void curvebridge_fmi2_logger(void *env, const char *instance, int status,
                             const char *category, const char *format, ...) {
    if (env == NULL) {
        return;
    }
    struct curvebridge_log_env *e = (struct curvebridge_log_env *)env;
    if (e->sink == NULL) {
        return;
    }
    if (format == NULL) {
        e->sink(env, instance, status, category, "");
        return;
    }
    char small[1024];
    va_list args;
    va_start(args, format);
    int n = vsnprintf(small, sizeof small, format, args);
    va_end(args);
    if (n < 0) {
        e->sink(env, instance, status, category, format);
        return;
    }
    if ((size_t)n < sizeof small) {
        e->sink(env, instance, status, category, small);
        return;
    }
    char *big = (char *)malloc((size_t)n + 1);
    if (big == NULL) {
        e->sink(env, instance, status, category, small);
        return;
    }
    va_start(args, format);
    vsnprintf(big, (size_t)n + 1, format, args);
    va_end(args);
    e->sink(env, instance, status, category, big);
    free(big);
}
