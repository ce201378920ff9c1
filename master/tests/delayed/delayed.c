/*
 * Delayed: a hand-written FMI 2.0 Co-Simulation FMU in C for the delay-accuracy tests
 * (master/tests/delay_accuracy.rs): an integrator whose input the master feeds from a delay
 * buffer, so that x' = -x(t - 1) is one FMU and one [[delay]].
 *
 *     dx/dt = u,  x(0) = x0;   a = w t (an angle turning at w, for angle-defined delays)
 *
 * Real value references:
 *   0 x   output            1 dx  output, der(x) = u at the present time
 *   2 a   output, w t       3 da  output, der(a) = w
 *   4 u   input             5 x0  parameter      6 w parameter
 *
 * Compiled twice (the including file sets INTERPOLATES):
 *   INTERPOLATES 0  canInterpolateInputs = false: u is held over each step, x += u h (exact);
 *   INTERPOLATES 1  canInterpolateInputs = true, maxOutputDerivativeOrder = 2: the input over
 *                   the step is u(tau) = u0 + u1 tau + u2 tau^2 / 2 (fmi2SetRealInputDerivatives
 *                   orders 1 and 2), integrated by RK4 on SUBSTEPS sub-steps that evaluate u(tau)
 *                   at their nodes; after the step u0 takes u(h) and the derivatives are
 *                   cleared (the master sets them again for the next step).
 * The FMI 2.0 platform types are written out so that the file compiles on its own.
 */

#include <stdlib.h>
#include <string.h>

#ifndef INTERPOLATES
#error "define INTERPOLATES (0 or 1) before including delayed.c"
#endif

#define SUBSTEPS 8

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

typedef struct {
    fmi2CallbackFunctions cb;
    char name[64];
    double t, x, x0, w;
    double u, u1, u2; /* the input and its first and second time derivatives at the step start */
    int initialised;
} Instance;

static fmi2Status fail(fmi2Component c, const char *msg) {
    Instance *m = c;
    if (m->cb.logger) m->cb.logger(m->cb.componentEnvironment, m->name, fmi2Error, "logStatusError", "%s", msg);
    return fmi2Error;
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
    m->x0 = 1.0;
    m->w = 1.0;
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
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *m = c;
    m->x = m->x0;
    m->initialised = 1;
    return fmi2OK;
}
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Instance *m = c;
    m->t = m->x = m->u = m->u1 = m->u2 = 0;
    m->initialised = 0;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        switch (vr[i]) {
        case 0: v[i] = m->initialised ? m->x : m->x0; break;
        case 1: v[i] = m->u; break;
        case 2: v[i] = m->w * m->t; break;
        case 3: v[i] = m->w; break;
        case 4: v[i] = m->u; break;
        case 5: v[i] = m->x0; break;
        case 6: v[i] = m->w; break;
        default: return fail(c, "fmi2GetReal: unknown value reference");
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        switch (vr[i]) {
        case 4: m->u = v[i]; m->u1 = m->u2 = 0; break;
        case 5: m->x0 = v[i]; break;
        case 6: m->w = v[i]; break;
        default: return fail(c, "fmi2SetReal: not an input or parameter");
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2GetInteger: no Integer variables") : fmi2OK;
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2SetInteger: no Integer variables") : fmi2OK;
}
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2GetBoolean: no Boolean variables") : fmi2OK;
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2SetBoolean: no Boolean variables") : fmi2OK;
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2GetString: no String variables") : fmi2OK;
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2SetString: no String variables") : fmi2OK;
}

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return fail(c, "no FMU state"); }
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)s; return fail(c, "no FMU state"); }
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return fail(c, "no FMU state"); }
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)s; (void)n; return fail(c, "no FMU state");
}
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)s; (void)b; (void)n; return fail(c, "no FMU state");
}
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    (void)s; (void)b; (void)n; return fail(c, "no FMU state");
}
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                               const fmi2ValueReference k[], size_t nk,
                                               const fmi2Real dk[], fmi2Real du[]) {
    (void)u; (void)nu; (void)k; (void)nk; (void)dk; (void)du;
    return fail(c, "no directional derivatives");
}

EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer o[], const fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (!INTERPOLATES) return fail(c, "fmi2SetRealInputDerivatives: canInterpolateInputs is false");
        if (vr[i] != 4) return fail(c, "fmi2SetRealInputDerivatives: not an input");
        if (o[i] == 1) m->u1 = v[i];
        else if (o[i] == 2) m->u2 = v[i];
        else return fail(c, "fmi2SetRealInputDerivatives: order must be 1 or 2");
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer o[], fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (!INTERPOLATES) return fail(c, "fmi2GetRealOutputDerivatives: maxOutputDerivativeOrder is 0");
        /* d^k x / dt^k = d^(k-1) u / dt^(k-1) at the present time */
        if (vr[i] == 0 && o[i] == 1) v[i] = m->u;
        else if (vr[i] == 0 && o[i] == 2) v[i] = m->u1;
        else return fail(c, "fmi2GetRealOutputDerivatives: only x, orders 1 and 2");
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return fail(c, "no asynchronous steps"); }

/* The input over the step, tau in [0, h]. */
static double input_at(const Instance *m, double tau) {
    return m->u + m->u1 * tau + 0.5 * m->u2 * tau * tau;
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Instance *m = c;
    (void)no_prior;
    if (!(h > 0)) return fail(c, "fmi2DoStep: step must be > 0");
    if (INTERPOLATES) {
        /* RK4 on x' = u(tau): k2 = k3 (no x dependence), so each sub-step is Simpson's rule. */
        double dt = h / SUBSTEPS;
        for (int j = 0; j < SUBSTEPS; j++) {
            double tau = j * dt;
            double k1 = input_at(m, tau);
            double k2 = input_at(m, tau + 0.5 * dt);
            double k3 = k2;
            double k4 = input_at(m, tau + dt);
            m->x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        m->u = input_at(m, h);
        m->u1 = m->u2 = 0;
    } else {
        m->x += m->u * h;
    }
    m->t = t + h;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetStatus(fmi2Component c, fmi2StatusKind k, fmi2Status *v) {
    if (k != fmi2DoStepStatus) return fail(c, "fmi2GetStatus: kind");
    *v = fmi2OK;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, fmi2StatusKind k, fmi2Real *v) {
    if (k != fmi2LastSuccessfulTime) return fail(c, "fmi2GetRealStatus: kind");
    *v = ((Instance *)c)->t;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, fmi2StatusKind k, fmi2Integer *v) {
    (void)k; (void)v; return fail(c, "fmi2GetIntegerStatus");
}
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, fmi2StatusKind k, fmi2Boolean *v) {
    (void)k; (void)v; return fail(c, "fmi2GetBooleanStatus");
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, fmi2StatusKind k, fmi2String *v) {
    (void)k; (void)v; return fail(c, "fmi2GetStringStatus");
}
