/* A small FMI Co-Simulation driver of our own, one source for two platforms: built with gcc for
 * Linux (dlopen) and with x86_64-w64-mingw32-gcc for Windows (LoadLibrary, run under wine) by
 * tests/python/test_windows.py, which compares the two runs of every FMU.
 *
 * It loads one FMU binary (FMI 2.0 or FMI 3.0), instantiates it for Co-Simulation, sets up and
 * initialises the experiment given on the command line, reads the requested Float64 (FMI 2.0:
 * Real) variables after initialisation and after every step, and prints one line per
 * communication point: the time and each value as the 16 hex digits of its IEEE 754 bits, so
 * that the output is exact and does not depend on the C library's printf.
 *
 * usage: loader 2|3 LIBRARY GUID START STOP STEP TOLERANCE VR...
 * exit status: 0 done, 1 a call failed (named on stderr), 2 bad usage or the library or one of
 * its functions could not be loaded.
 *
 * The FMI types and prototypes below are declared here from the FMI 2.0.4 and 3.0 standards'
 * function signatures (only the calls this driver makes). */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library;
static library library_open(const char *path) { return LoadLibraryA(path); }
static void *library_symbol(library lib, const char *name)
{
    FARPROC f = GetProcAddress(lib, name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}
static void library_close(library lib) { FreeLibrary(lib); }
static const char *library_error(void)
{
    static char text[64];
    snprintf(text, sizeof text, "Windows error %lu", (unsigned long)GetLastError());
    return text;
}
#else
#include <dlfcn.h>
typedef void *library;
static library library_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *library_symbol(library lib, const char *name) { return dlsym(lib, name); }
static void library_close(library lib) { dlclose(lib); }
static const char *library_error(void)
{
    const char *e = dlerror();
    return e ? e : "unknown dlopen error";
}
#endif

/* ---- FMI 2.0 ---- */
typedef void *fmi2Component;
typedef int fmi2Boolean;
typedef int fmi2Status; /* fmi2OK = 0, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending */
enum { fmi2CoSimulation = 1 };
typedef struct {
    void (*logger)(void *env, const char *instance, fmi2Status status, const char *category,
                   const char *message, ...);
    void *(*allocate_memory)(size_t count, size_t size);
    void (*free_memory)(void *p);
    void (*step_finished)(void *env, fmi2Status status);
    void *environment;
} fmi2Callbacks;
typedef const char *(*fmi2GetVersionF)(void);
typedef fmi2Component (*fmi2InstantiateF)(const char *name, int kind, const char *guid,
                                          const char *resources, const fmi2Callbacks *callbacks,
                                          fmi2Boolean visible, fmi2Boolean logging_on);
typedef fmi2Status (*fmi2SetupExperimentF)(fmi2Component c, fmi2Boolean tolerance_defined,
                                           double tolerance, double start,
                                           fmi2Boolean stop_defined, double stop);
typedef fmi2Status (*fmi2ComponentF)(fmi2Component c);
typedef void (*fmi2FreeInstanceF)(fmi2Component c);
typedef fmi2Status (*fmi2GetRealF)(fmi2Component c, const uint32_t *vr, size_t nvr,
                                   double *values);
typedef fmi2Status (*fmi2DoStepF)(fmi2Component c, double t, double h, fmi2Boolean no_prior);

/* ---- FMI 3.0 ---- */
typedef void *fmi3Instance;
typedef int fmi3Status; /* fmi3OK = 0, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal */
typedef void (*fmi3LogMessage)(void *env, fmi3Status status, const char *category,
                               const char *message);
typedef const char *(*fmi3GetVersionF)(void);
typedef fmi3Instance (*fmi3InstantiateCoSimulationF)(
    const char *name, const char *token, const char *resources, bool visible, bool logging_on,
    bool event_mode_used, bool early_return_allowed, const uint32_t *required_intermediate,
    size_t n_required_intermediate, void *env, fmi3LogMessage log, void *intermediate_update);
typedef fmi3Status (*fmi3EnterInitializationModeF)(fmi3Instance i, bool tolerance_defined,
                                                   double tolerance, double start,
                                                   bool stop_defined, double stop);
typedef fmi3Status (*fmi3InstanceF)(fmi3Instance i);
typedef void (*fmi3FreeInstanceF)(fmi3Instance i);
typedef fmi3Status (*fmi3GetFloat64F)(fmi3Instance i, const uint32_t *vr, size_t nvr,
                                      double *values, size_t nvalues);
typedef fmi3Status (*fmi3DoStepF)(fmi3Instance i, double t, double h, bool no_prior,
                                  bool *event_handling_needed, bool *terminate, bool *early_return,
                                  double *last_successful_time);

static void log_fmi2(void *env, const char *instance, fmi2Status status, const char *category,
                 const char *message, ...)
{
    va_list args;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", instance ? instance : "?", status, category ? category : "");
    va_start(args, message);
    vfprintf(stderr, message ? message : "", args);
    va_end(args);
    fputc('\n', stderr);
}

static void log_fmi3(void *env, fmi3Status status, const char *category, const char *message)
{
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", status, category ? category : "", message ? message : "");
}

static library lib;

static void *need(const char *name)
{
    void *f = library_symbol(lib, name);
    if (!f) {
        fprintf(stderr, "loader: the library exports no %s\n", name);
        exit(2);
    }
    return f;
}

static void put_bits(double x)
{
    static const char digits[] = "0123456789abcdef";
    uint64_t u;
    char text[17];
    int k;
    memcpy(&u, &x, sizeof u);
    for (k = 15; k >= 0; k--) {
        text[k] = digits[u & 15];
        u >>= 4;
    }
    text[16] = '\0';
    fputs(text, stdout);
}

static void put_row(double t, const double *values, size_t n)
{
    size_t k;
    put_bits(t);
    for (k = 0; k < n; k++) {
        fputc(' ', stdout);
        put_bits(values[k]);
    }
    fputc('\n', stdout);
}

static int failed(const char *call, int status, double t)
{
    fprintf(stderr, "loader: %s returned status %d at t = %.17g\n", call, status, t);
    return 1;
}

static double number(const char *text, const char *what)
{
    char *end;
    double x = strtod(text, &end);
    if (end == text || *end != '\0') {
        fprintf(stderr, "loader: %s is not a number: %s\n", what, text);
        exit(2);
    }
    return x;
}

int main(int argc, char **argv)
{
    int version, status;
    const char *guid;
    double start, stop, h, tolerance;
    size_t nvr, nvalues = 0, k;
    long steps, n;
    uint32_t *vr;
    double *values;

    if (argc < 9 || (strcmp(argv[1], "2") != 0 && strcmp(argv[1], "3") != 0)) {
        fprintf(stderr, "usage: loader 2|3 LIBRARY GUID START STOP STEP TOLERANCE VR[:COUNT]...\n"
                        "  (COUNT: the number of elements of an FMI 3.0 array, default 1)\n");
        return 2;
    }
    version = argv[1][0] - '0';
    guid = argv[3];
    start = number(argv[4], "START");
    stop = number(argv[5], "STOP");
    h = number(argv[6], "STEP");
    tolerance = number(argv[7], "TOLERANCE");
    if (!(h > 0.0) || !(stop >= start)) {
        fprintf(stderr, "loader: need STEP > 0 and STOP >= START\n");
        return 2;
    }
    nvr = (size_t)(argc - 8);
    vr = calloc(nvr, sizeof *vr);
    if (!vr)
        return 2;
    for (k = 0; k < nvr; k++) {
        char *end;
        unsigned long count = 1;
        vr[k] = (uint32_t)strtoul(argv[8 + k], &end, 10);
        if (*end == ':')
            count = strtoul(end + 1, &end, 10);
        if (*end != '\0' || count == 0 || (version == 2 && count != 1)) {
            fprintf(stderr, "loader: bad value reference %s\n", argv[8 + k]);
            return 2;
        }
        nvalues += count;
    }
    values = calloc(nvalues, sizeof *values);
    if (!values)
        return 2;
    /* The same step count and the same communication points on both platforms. */
    steps = (long)((stop - start) / h + 0.5);

    lib = library_open(argv[2]);
    if (!lib) {
        fprintf(stderr, "loader: cannot load %s: %s\n", argv[2], library_error());
        return 2;
    }

    if (version == 2) {
        fmi2Callbacks callbacks = {log_fmi2, calloc, free, NULL, NULL};
        fmi2GetVersionF get_version = (fmi2GetVersionF)need("fmi2GetVersion");
        fmi2InstantiateF instantiate = (fmi2InstantiateF)need("fmi2Instantiate");
        fmi2SetupExperimentF setup = (fmi2SetupExperimentF)need("fmi2SetupExperiment");
        fmi2ComponentF enter_init = (fmi2ComponentF)need("fmi2EnterInitializationMode");
        fmi2ComponentF exit_init = (fmi2ComponentF)need("fmi2ExitInitializationMode");
        fmi2GetRealF get_real = (fmi2GetRealF)need("fmi2GetReal");
        fmi2DoStepF do_step = (fmi2DoStepF)need("fmi2DoStep");
        fmi2ComponentF terminate = (fmi2ComponentF)need("fmi2Terminate");
        fmi2FreeInstanceF free_instance = (fmi2FreeInstanceF)need("fmi2FreeInstance");
        fmi2Component c;
        printf("# fmiVersion %s\n", get_version());
        c = instantiate("loader", fmi2CoSimulation, guid, "file:///nonexistent/resources",
                        &callbacks, 0, 0);
        if (!c) {
            fprintf(stderr, "loader: fmi2Instantiate failed\n");
            return 1;
        }
        if ((status = setup(c, 1, tolerance, start, 1, stop)) != 0)
            return failed("fmi2SetupExperiment", status, start);
        if ((status = enter_init(c)) != 0)
            return failed("fmi2EnterInitializationMode", status, start);
        if ((status = exit_init(c)) != 0)
            return failed("fmi2ExitInitializationMode", status, start);
        if ((status = get_real(c, vr, nvr, values)) != 0)
            return failed("fmi2GetReal", status, start);
        put_row(start, values, nvr);
        for (n = 0; n < steps; n++) {
            double t = start + (double)n * h;
            if ((status = do_step(c, t, h, 1)) != 0)
                return failed("fmi2DoStep", status, t);
            if ((status = get_real(c, vr, nvr, values)) != 0)
                return failed("fmi2GetReal", status, t + h);
            put_row(start + (double)(n + 1) * h, values, nvr);
        }
        if ((status = terminate(c)) != 0)
            return failed("fmi2Terminate", status, stop);
        free_instance(c);
    } else {
        fmi3GetVersionF get_version = (fmi3GetVersionF)need("fmi3GetVersion");
        fmi3InstantiateCoSimulationF instantiate =
            (fmi3InstantiateCoSimulationF)need("fmi3InstantiateCoSimulation");
        fmi3EnterInitializationModeF enter_init =
            (fmi3EnterInitializationModeF)need("fmi3EnterInitializationMode");
        fmi3InstanceF exit_init = (fmi3InstanceF)need("fmi3ExitInitializationMode");
        fmi3GetFloat64F get_float64 = (fmi3GetFloat64F)need("fmi3GetFloat64");
        fmi3DoStepF do_step = (fmi3DoStepF)need("fmi3DoStep");
        fmi3InstanceF terminate = (fmi3InstanceF)need("fmi3Terminate");
        fmi3FreeInstanceF free_instance = (fmi3FreeInstanceF)need("fmi3FreeInstance");
        fmi3Instance i;
        printf("# fmiVersion %s\n", get_version());
        i = instantiate("loader", guid, "/nonexistent/resources/", false, false, false, false,
                        NULL, 0, NULL, log_fmi3, NULL);
        if (!i) {
            fprintf(stderr, "loader: fmi3InstantiateCoSimulation failed\n");
            return 1;
        }
        if ((status = enter_init(i, true, tolerance, start, true, stop)) != 0)
            return failed("fmi3EnterInitializationMode", status, start);
        if ((status = exit_init(i)) != 0)
            return failed("fmi3ExitInitializationMode", status, start);
        if ((status = get_float64(i, vr, nvr, values, nvalues)) != 0)
            return failed("fmi3GetFloat64", status, start);
        put_row(start, values, nvalues);
        for (n = 0; n < steps; n++) {
            double t = start + (double)n * h;
            bool event = false, terminate_now = false, early = false;
            double last = t;
            if ((status = do_step(i, t, h, true, &event, &terminate_now, &early, &last)) != 0)
                return failed("fmi3DoStep", status, t);
            if (terminate_now) {
                fprintf(stderr, "loader: the FMU asked to terminate at t = %.17g\n", last);
                return 1;
            }
            if ((status = get_float64(i, vr, nvr, values, nvalues)) != 0)
                return failed("fmi3GetFloat64", status, t + h);
            put_row(start + (double)(n + 1) * h, values, nvalues);
        }
        if ((status = terminate(i)) != 0)
            return failed("fmi3Terminate", status, stop);
        free_instance(i);
    }
    library_close(lib);
    free(vr);
    free(values);
    printf("# steps %ld\n", steps);
    return 0;
}
