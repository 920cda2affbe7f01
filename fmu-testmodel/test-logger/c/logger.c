/* fmi2CallbackLogger for tests: formats the message like a master would
 * (vsnprintf on the FMU's format and arguments) and hands the text to the
 * sink that the component environment names. */
#include <stdarg.h>
#include <stdio.h>

typedef void (*fmi_test_sink)(void *ctx, const char *instance, int status,
                              const char *category, const char *message);

typedef struct {
    fmi_test_sink sink;
    void *ctx;
} fmi_test_env;

void fmi_test_logger(void *env, const char *instance, int status,
                     const char *category, const char *format, ...) {
    char text[8192];
    va_list args;
    va_start(args, format);
    vsnprintf(text, sizeof text, format ? format : "(NULL format)", args);
    va_end(args);
    fmi_test_env *e = (fmi_test_env *)env;
    if (e && e->sink) {
        e->sink(e->ctx, instance, status, category, text);
    }
}
