/*
 * Stopper: a hand-written FMI 2.0 Co-Simulation FMU in C that ends the simulation itself, for
 * master/tests/fmu_requests_stop.rs. It checks how a master handles the statuses an FMU may
 * return from fmi2DoStep besides fmi2OK.
 *
 *     dx/dt = rate,  x(0) = 0          (exact: x = rate * t)
 *
 * x         output  Real, vr 0      [1]
 * count     output  Integer, vr 1   steps completed + base
 * base      input   Integer, vr 2   (held over the step)
 * done      output  Boolean, vr 0   true once the FMU has asked to terminate
 * armed     input   Boolean, vr 1   the output `done` is reported only while armed (default true)
 * rate      parameter Real, vr 1    [1/s]
 * stop_at   parameter Real, vr 2    [s]  time at which `behaviour` strikes
 * behaviour parameter Integer, vr 0:
 *   0  at stop_at the FMU asks to terminate: the step that would pass stop_at integrates up
 *      to stop_at, returns fmi2Discard, and fmi2GetBooleanStatus(fmi2Terminated) is true,
 *      fmi2GetRealStatus(fmi2LastSuccessfulTime) = stop_at (as FMI 2.0 section 4.2.3 says);
 *   1  the step that would pass stop_at is discarded without a terminate request;
 *   2  that step returns fmi2Pending (asynchronous doStep, which this FMU never announced);
 *   3  that step returns fmi2Error.
 * The FMI 2.0 platform types are written out so that the file compiles on its own.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum {
    fmi2DoStepStatus,
    fmi2PendingStatus,
    fmi2LastSuccessfulTime,
    fmi2Terminated
} fmi2StatusKind;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#define EXPORT __attribute__((visibility("default")))
#define GUID "{3f1d2c4b-7a58-4e0f-9b6c-2d8e1a5f7c30}"

typedef struct {
    fmi2CallbackFunctions cb;
    char name[64];
    double t, x, rate, stop_at;
    int behaviour;
    int terminated;
    int steps, base, armed;
    /* String input label; the output message is "<label> <count>", kept until the next get. */
    char label[64], message[96];
} Instance;

static void say(Instance *m, fmi2Status s, const char *msg) {
    if (m->cb.logger) m->cb.logger(m->cb.componentEnvironment, m->name, s, "logStatusError", "%s", msg);
}

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                                     fmi2String location, const fmi2CallbackFunctions *cb,
                                     fmi2Boolean visible, fmi2Boolean logging) {
    (void)location; (void)visible; (void)logging;
    if (!cb || type != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) return NULL;
    Instance *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    m->cb = *cb;
    strncpy(m->name, name ? name : "", sizeof m->name - 1);
    m->rate = 1.0;
    m->stop_at = 9.05;
    m->armed = 1;
    strcpy(m->label, "none");
    return m;
}

EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) {
    (void)c; (void)on; (void)n; (void)cats;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_on, fmi2Real tol,
                                      fmi2Real start, fmi2Boolean stop_on, fmi2Real stop) {
    (void)tol_on; (void)tol; (void)stop_on; (void)stop;
    ((Instance *)c)->t = start;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Instance *m = c;
    m->t = m->x = 0;
    m->terminated = m->steps = m->base = 0;
    m->armed = 1;
    strcpy(m->label, "none");
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        switch (vr[i]) {
        case 0: v[i] = m->x; break;
        case 1: v[i] = m->rate; break;
        case 2: v[i] = m->stop_at; break;
        default: say(m, fmi2Error, "fmi2GetReal: unknown value reference"); return fmi2Error;
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] == 1) m->rate = v[i];
        else if (vr[i] == 2) m->stop_at = v[i];
        else { say(m, fmi2Error, "fmi2SetReal: not a parameter"); return fmi2Error; }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        switch (vr[i]) {
        case 0: v[i] = m->behaviour; break;
        case 1: v[i] = m->steps + m->base; break;
        case 2: v[i] = m->base; break;
        default: say(m, fmi2Error, "fmi2GetInteger: unknown value reference"); return fmi2Error;
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] == 2) { m->base = v[i]; continue; }
        if (vr[i] != 0 || v[i] < 0 || v[i] > 3) { say(m, fmi2Error, "fmi2SetInteger: bad behaviour"); return fmi2Error; }
        m->behaviour = v[i];
    }
    return fmi2OK;
}

static fmi2Status unsupported(fmi2Component c, const char *fn) {
    say(c, fmi2Error, fn);
    return fmi2Error;
}

EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] == 0) v[i] = m->terminated && m->armed;
        else if (vr[i] == 1) v[i] = m->armed;
        else return unsupported(c, "fmi2GetBoolean: unknown value reference");
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] != 1) return unsupported(c, "fmi2SetBoolean: not an input");
        m->armed = v[i] != 0;
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] == 0) v[i] = m->label;
        else if (vr[i] == 1) {
            snprintf(m->message, sizeof m->message, "%s %d", m->label, m->steps + m->base);
            v[i] = m->message;
        } else return unsupported(c, "fmi2GetString: unknown value reference");
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] != 0 || !v[i] || strlen(v[i]) >= sizeof m->label)
            return unsupported(c, "fmi2SetString: label is the only String input (< 64 bytes)");
        strcpy(m->label, v[i]);
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return unsupported(c, "no FMU state"); }
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)s; return unsupported(c, "no FMU state"); }
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return unsupported(c, "no FMU state"); }
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)s; (void)n; return unsupported(c, "no FMU state");
}
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)s; (void)b; (void)n; return unsupported(c, "no FMU state");
}
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    (void)s; (void)b; (void)n; return unsupported(c, "no FMU state");
}
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                               const fmi2ValueReference k[], size_t nk,
                                               const fmi2Real dk[], fmi2Real du[]) {
    (void)u; (void)nu; (void)k; (void)nk; (void)dk; (void)du;
    return unsupported(c, "no directional derivatives");
}
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer o[], const fmi2Real v[]) {
    (void)vr; (void)o; (void)v;
    return n ? unsupported(c, "no inputs") : fmi2OK;
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer o[], fmi2Real v[]) {
    (void)vr; (void)o; (void)v;
    return n ? unsupported(c, "no output derivatives") : fmi2OK;
}
EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "no asynchronous steps"); }

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Instance *m = c;
    (void)no_prior;
    if (m->terminated) { say(m, fmi2Error, "fmi2DoStep: the FMU has asked to terminate"); return fmi2Error; }
    if (t + h <= m->stop_at + 1e-12) {
        m->steps++;
        m->t = t + h;
        m->x = m->rate * m->t;
        return fmi2OK;
    }
    switch (m->behaviour) {
    case 0:
        m->t = m->stop_at;
        m->x = m->rate * m->t;
        m->terminated = 1;
        say(m, fmi2Discard, "stop_at reached: the simulation is over");
        return fmi2Discard;
    case 1: say(m, fmi2Discard, "this step is too long"); return fmi2Discard;
    case 2: return fmi2Pending;
    default: say(m, fmi2Error, "stop_at reached: failure"); return fmi2Error;
    }
}

EXPORT fmi2Status fmi2GetStatus(fmi2Component c, fmi2StatusKind k, fmi2Status *v) {
    if (k != fmi2DoStepStatus) return unsupported(c, "fmi2GetStatus: kind");
    *v = fmi2OK;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, fmi2StatusKind k, fmi2Real *v) {
    if (k != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus: kind");
    *v = ((Instance *)c)->t;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, fmi2StatusKind k, fmi2Integer *v) {
    (void)k; (void)v; return unsupported(c, "fmi2GetIntegerStatus");
}
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, fmi2StatusKind k, fmi2Boolean *v) {
    if (k != fmi2Terminated) return unsupported(c, "fmi2GetBooleanStatus: kind");
    *v = ((Instance *)c)->terminated;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, fmi2StatusKind k, fmi2String *v) {
    (void)k; (void)v; return unsupported(c, "fmi2GetStringStatus");
}
