/* A real C-variadic fmi2CallbackLogger for the tests: formats like a typical importer
 * (vsnprintf with the format the FMU passes) and hands the text to a Rust callback. If the FMU
 * passed a message containing '%' as the format, vsnprintf would interpret it. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*push_fn)(void *user, const char *instance, int status, const char *category, const char *text);
typedef struct {
    push_fn push;
    void *user;
} sink_t;

void tandem_test_logger(void *env, const char *instance, int status, const char *category, const char *format, ...) {
    va_list ap, ap2;
    va_start(ap, format);
    va_copy(ap2, ap);
    int n = vsnprintf(NULL, 0, format, ap);
    va_end(ap);
    if (n < 0) {
        va_end(ap2);
        return;
    }
    char *buf = malloc((size_t)n + 1);
    vsnprintf(buf, (size_t)n + 1, format, ap2);
    va_end(ap2);
    sink_t *sink = env;
    if (sink && sink->push) {
        sink->push(sink->user, instance, status, category, buf);
    }
    free(buf);
}
