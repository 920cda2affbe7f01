/* The variadic pieces of fmi2CallbackFunctions, which stable Rust cannot
 * define: the logger formats the FMU's printf-style message and hands the
 * finished text to the Rust sink stored at the start of the environment. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*kitesim_sink)(void *env, const char *instance, int status,
                             const char *category, const char *message);

/* The componentEnvironment always points at a struct whose first member is
 * the sink (see fmu.rs, LogEnv). */
struct kitesim_env {
    kitesim_sink sink;
};

void kitesim_logger(void *env, const char *instance, int status,
                    const char *category, const char *fmt, ...) {
    if (env == NULL || fmt == NULL) return;
    char small[1024];
    va_list ap, ap2;
    va_start(ap, fmt);
    va_copy(ap2, ap);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    char *text = small;
    char *big = NULL;
    if (n >= (int)sizeof small) {
        big = malloc((size_t)n + 1);
        if (big != NULL) {
            vsnprintf(big, (size_t)n + 1, fmt, ap2);
            text = big;
        }
    }
    va_end(ap2);
    if (n < 0) text = (char *)fmt;
    ((struct kitesim_env *)env)->sink(env, instance ? instance : "",
                                       status, category ? category : "", text);
    free(big);
}

void *kitesim_calloc(size_t n, size_t size) { return calloc(n, size); }
void kitesim_free(void *p) { free(p); }
