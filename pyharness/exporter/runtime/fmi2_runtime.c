/*
 * FMI 2.0 runtime shared by every generated model: Model Exchange and
 * Co-Simulation in one binary, unprefixed function names.  The model
 * itself is reached only through model_interface.h.
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "model_interface.h"
#include "integrator.h"

/* mode state machine (bit flags so a call can name the modes it allows) */
enum {
    ST_INSTANTIATED = 1 << 0,
    ST_INIT         = 1 << 1,
    ST_EVENT        = 1 << 2,  /* ME event mode           */
    ST_CONT         = 1 << 3,  /* ME continuous-time mode */
    ST_STEP         = 1 << 4,  /* CS step complete        */
    ST_TERMINATED   = 1 << 5,
    ST_ERROR        = 1 << 6
};
#define ST_ANY (ST_INSTANTIATED | ST_INIT | ST_EVENT | ST_CONT | ST_STEP | ST_TERMINATED | ST_ERROR)
#define ST_RUNNING (ST_EVENT | ST_CONT | ST_STEP)

typedef struct {
    ModelData m;
    fmi2Type type;
    char *name;
    fmi2CallbackFunctions cb;
    int state;
    int logging_on;
    int dirty;          /* r not consistent with time/states/inputs: re-run model_eval */
    int set_since_step; /* CS: values set since the last doStep */
    int terminated;     /* CS: model called terminate() */
    double rtol;
    double start_time;
    double *z;
    double me_next_time; /* ME: next time event reported by fmi2NewDiscreteStates */
    RtIntegrator it;
    const char *last_warning; /* rt_log_warning: the message logged last */
    double *dd_r;       /* [model_n_vars] fmi2GetDirectionalDerivative: r before it */
} Instance;

/* ---- logging ---------------------------------------------------------- */

static void logmsg(Instance *c, fmi2Status status, const char *category,
                   const char *fmt, ...)
{
    if (!c || !c->cb.logger) return;
    /* errors and warnings always go out; chatter only when logging is on */
    if (status == fmi2OK && !c->logging_on) return;
    char buf[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    /* pass the text as an argument so '%' in model messages stays literal */
    c->cb.logger(c->cb.componentEnvironment, c->name ? c->name : "?", status,
                 category, "%s", buf);
}

int rt_function_memo = 1;

void rt_log_warning(ModelData *m, const char *msg)
{
    Instance *c = (Instance *)m;   /* ModelData is the first member of Instance */
    if (!c || c->last_warning == msg) return;
    c->last_warning = msg;
    logmsg(c, fmi2Warning, "logStatusWarning", "t = %.17g: %s", m->time, msg);
}

static const char *state_name(int s)
{
    switch (s) {
    case ST_INSTANTIATED: return "instantiated";
    case ST_INIT:         return "initialization mode";
    case ST_EVENT:        return "event mode";
    case ST_CONT:         return "continuous-time mode";
    case ST_STEP:         return "step complete";
    case ST_TERMINATED:   return "terminated";
    case ST_ERROR:        return "error";
    default:              return "unknown";
    }
}

/* Returns nonzero (and logs) if fn may not be called now. */
static int bad_state(Instance *c, const char *fn, int allowed)
{
    if (!c) return 1;
    if (c->state & allowed) return 0;
    logmsg(c, fmi2Error, "logStatusError", "%s: not allowed in state '%s'",
           fn, state_name(c->state));
    return 1;
}

/* Report a failure of the generated code or of the solver and enter the error state. */
static fmi2Status fail(Instance *c, const char *fn, const char *what)
{
    logmsg(c, fmi2Error, "logStatusError", "%s: %s", fn, what);
    c->state = ST_ERROR;
    return fmi2Error;
}

static fmi2Status model_failed(Instance *c, const char *fn)
{
    char buf[700];
    snprintf(buf, sizeof buf, "model error at t = %.17g: %s", c->m.time,
             c->m.error[0] ? c->m.error : "(no message)");
    c->m.error[0] = '\0';
    return fail(c, fn, buf);
}

static int check_vrs(Instance *c, const char *fn, const fmi2ValueReference vr[],
                     size_t nvr)
{
    if (nvr > 0 && !vr) {
        logmsg(c, fmi2Error, "logStatusError", "%s: value reference array is NULL", fn);
        return 1;
    }
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] >= model_n_vars) {
            logmsg(c, fmi2Error, "logStatusError",
                   "%s: invalid value reference %u (the model has %u variables)",
                   fn, (unsigned)vr[i], (unsigned)model_n_vars);
            return 1;
        }
    }
    return 0;
}

/* Lazy evaluation, only where r is meant to be consistent.  In initialization
 * mode the initial system is solved from the current inputs and parameters, so
 * an importer (a co-simulation master) can read outputs before leaving it. */
static fmi2Status refresh(Instance *c, const char *fn)
{
    if (!c->dirty) return fmi2OK;
    if (c->state == ST_INIT) {
        ModelData *m = &c->m;
        m->time = c->start_time;
        m->initializing = 1;
        int rc = model_initialize(m);
        m->initializing = 0;
        if (rc) return model_failed(c, fn);
        c->dirty = 0;
        return fmi2OK;
    }
    if (!(c->state & (ST_RUNNING | ST_TERMINATED))) return fmi2OK;
    if (model_eval(&c->m)) {
        if (c->state == ST_CONT) {
            /* Model Exchange, continuous-time mode: the importer's solver asked for
             * a point where the model cannot be evaluated (an algebraic block
             * without solution, a function outside its domain), typically a trial
             * point of a too-long step.  FMI 2.0 (2.1.3): fmi2Discard, the
             * importer retries with a smaller step; the instance stays usable. */
            logmsg(c, fmi2Discard, "logStatusDiscard", "%s: model error at t = %.17g: %s",
                   fn, c->m.time, c->m.error[0] ? c->m.error : "(no message)");
            c->m.error[0] = '\0';
            return fmi2Discard;
        }
        return model_failed(c, fn);
    }
    c->dirty = 0;
    return fmi2OK;
}

static void *mem_alloc(Instance *c, size_t nobj, size_t size)
{
    return c->cb.allocateMemory(nobj ? nobj : 1, size);
}

static void reset_data(Instance *c)
{
    ModelData *m = &c->m;
    memset(m->r, 0, (model_n_vars ? model_n_vars : 1) * sizeof(double));
    memset(m->pre, 0, (model_n_vars ? model_n_vars : 1) * sizeof(double));
    memset(m->rel, 0, (model_n_relations ? model_n_relations : 1) * sizeof(int));
    memset(m->rel_pre, 0, (model_n_relations ? model_n_relations : 1) * sizeof(int));
    memset(m->sample_next, 0, (model_n_samples ? model_n_samples : 1) * sizeof(double));
    m->time = 0.0;
    m->initializing = 0;
    m->event_mode = 0;
    m->error[0] = '\0';
    c->last_warning = NULL;   /* a new run reports its warnings again */
    model_set_start_values(m);
    c->start_time = 0.0;
    c->rtol = model_default_tolerance;
    c->dirty = 1;
    c->set_since_step = 0;
    c->terminated = 0;
    rt_integrator_set_tolerance(&c->it, c->rtol);
    rt_integrator_restart(&c->it);
    c->it.next_time = 1e300;
    c->me_next_time = 1e300;
    c->state = ST_INSTANTIATED;
}

/* ---- common functions ------------------------------------------------- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean loggingOn,
                               size_t nCategories, const fmi2String categories[])
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2SetDebugLogging", ST_ANY)) return fmi2Error;
    (void)nCategories;
    (void)categories;   /* every category is treated alike */
    c->logging_on = loggingOn ? 1 : 0;
    return fmi2OK;
}

static void free_instance(Instance *c)
{
    fmi2CallbackFreeMemory f = c->cb.freeMemory;
    rt_integrator_free(&c->it, f);
    if (c->m.r) f(c->m.r);
    if (c->m.pre) f(c->m.pre);
    if (c->m.rel) f(c->m.rel);
    if (c->m.rel_pre) f(c->m.rel_pre);
    if (c->m.sample_next) f(c->m.sample_next);
    if (c->z) f(c->z);
    if (c->dd_r) f(c->dd_r);
    if (c->name) f(c->name);
    f(c);
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType,
                              fmi2String fmuGUID, fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)fmuResourceLocation;
    (void)visible;
    if (!functions || !functions->allocateMemory || !functions->freeMemory)
        return NULL;
    Instance *c = (Instance *)functions->allocateMemory(1, sizeof(Instance));
    if (!c) return NULL;
    memset(c, 0, sizeof *c);
    c->cb = *functions;
    c->type = fmuType;
    c->logging_on = loggingOn ? 1 : 0;
    c->name = (char *)mem_alloc(c, strlen(instanceName ? instanceName : "") + 1, 1);
    if (c->name) strcpy(c->name, instanceName ? instanceName : "");

    if (!instanceName || !instanceName[0]) {
        logmsg(c, fmi2Error, "logStatusError", "fmi2Instantiate: missing instance name");
        free_instance(c);
        return NULL;
    }
    if (fmuType != fmi2ModelExchange && fmuType != fmi2CoSimulation) {
        logmsg(c, fmi2Error, "logStatusError", "fmi2Instantiate: unknown FMU type %d", (int)fmuType);
        free_instance(c);
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, model_guid) != 0) {
        logmsg(c, fmi2Error, "logStatusError",
               "fmi2Instantiate: GUID '%s' does not match the model's '%s'",
               fmuGUID ? fmuGUID : "(null)", model_guid);
        free_instance(c);
        return NULL;
    }

    c->m.r = (double *)mem_alloc(c, model_n_vars, sizeof(double));
    c->m.pre = (double *)mem_alloc(c, model_n_vars, sizeof(double));
    c->m.rel = (int *)mem_alloc(c, model_n_relations, sizeof(int));
    c->m.rel_pre = (int *)mem_alloc(c, model_n_relations, sizeof(int));
    c->m.sample_next = (double *)mem_alloc(c, model_n_samples, sizeof(double));
    c->z = (double *)mem_alloc(c, model_n_relations, sizeof(double));
    c->dd_r = (double *)mem_alloc(c, model_n_vars, sizeof(double));
    {
        const char *mode = getenv("PYHARNESS_RT_SOLVER");
        rt_function_memo = !(mode != NULL && strcmp(mode, "legacy") == 0);
    }
    int bad = !c->name || !c->m.r || !c->m.pre || !c->m.rel || !c->m.rel_pre ||
              !c->m.sample_next || !c->z || !c->dd_r;
    if (!bad && fmuType == fmi2CoSimulation)
        bad = rt_integrator_init(&c->it, model_n_states, model_n_relations, 1e-6,
                                 c->cb.allocateMemory);
    if (bad) {
        logmsg(c, fmi2Error, "logStatusError", "fmi2Instantiate: out of memory");
        free_instance(c);
        return NULL;
    }
    reset_data(c);
    logmsg(c, fmi2OK, "logAll", "fmi2Instantiate: %s (%s), %u variables, %u states, "
           "%u event indicators", model_identifier,
           fmuType == fmi2CoSimulation ? "Co-Simulation" : "Model Exchange",
           (unsigned)model_n_vars, (unsigned)model_n_states, (unsigned)model_n_relations);
    return c;
}

void fmi2FreeInstance(fmi2Component comp)
{
    Instance *c = (Instance *)comp;
    if (!c) return;
    free_instance(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined,
                               fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2SetupExperiment", ST_INSTANTIATED)) return fmi2Error;
    c->rtol = (toleranceDefined && tolerance > 0.0) ? tolerance : model_default_tolerance;
    /* the solver may step past a communication point (dense output), never past this */
    c->it.t_stop = stopTimeDefined ? stopTime : 1e300;
    if (c->type == fmi2CoSimulation) rt_integrator_set_tolerance(&c->it, c->rtol);
    c->start_time = startTime;
    c->m.time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2EnterInitializationMode", ST_INSTANTIATED)) return fmi2Error;
    c->state = ST_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2ExitInitializationMode", ST_INIT)) return fmi2Error;
    ModelData *m = &c->m;
    m->time = c->start_time;
    m->initializing = 1;
    int rc = model_initialize(m);
    m->initializing = 0;
    if (rc) return model_failed(c, "fmi2ExitInitializationMode");
    c->dirty = 0;

    if (c->type == fmi2ModelExchange) {
        c->state = ST_EVENT;
        return fmi2OK;
    }

    /* CS: settle the discrete state so the first step starts consistent */
    int term = 0;
    double nt = 1e300;
    if (rt_event_iteration(m, &term, &nt, c->it.msg, sizeof c->it.msg))
        return fail(c, "fmi2ExitInitializationMode", c->it.msg);
    c->it.next_time = nt;
    rt_integrator_restart(&c->it);
    c->terminated = term;
    c->set_since_step = 0;
    c->state = ST_STEP;
    if (term) {
        logmsg(c, fmi2OK, "logEvents", "model requested termination at t = %.17g", m->time);
    }
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2Terminate", ST_INIT | ST_RUNNING)) return fmi2Error;
    if (c->type == fmi2CoSimulation) {
        logmsg(c, fmi2OK, "logAll",
               "integrator statistics: steps=%ld rejected=%ld (indicators %ld) rhs=%ld "
               "jacobians=%ld state_events=%ld time_events=%ld (continuous part unchanged "
               "%ld, passed inside a step %ld) redone=%ld%s",
               c->it.n_steps, c->it.n_rejected, c->it.n_zrejected, c->it.n_rhs, c->it.n_jac,
               c->it.n_state_events, c->it.n_time_events, c->it.n_quiet_events,
               c->it.n_passed_events, c->it.n_redone,
               c->it.legacy ? " [legacy solver]" : c->it.step_over ? "" : " [landing solver]");
    }
    c->state = ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2Reset", ST_ANY)) return fmi2Error;
    int logging = c->logging_on;
    reset_data(c);
    c->logging_on = logging;
    return fmi2OK;
}

/* ---- getters and setters ---------------------------------------------- */

static fmi2Status get_prepare(Instance *c, const char *fn,
                              const fmi2ValueReference vr[], size_t nvr, const void *value)
{
    if (bad_state(c, fn, ST_ANY)) return fmi2Error;
    if (nvr > 0 && !value) {
        logmsg(c, fmi2Error, "logStatusError", "%s: value array is NULL", fn);
        return fmi2Error;
    }
    if (check_vrs(c, fn, vr, nvr)) return fmi2Error;
    return refresh(c, fn);
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[])
{
    Instance *c = (Instance *)comp;
    fmi2Status s = get_prepare(c, "fmi2GetReal", vr, nvr, value);
    if (s != fmi2OK) return s;
    for (size_t i = 0; i < nvr; i++) value[i] = c->m.r[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[])
{
    Instance *c = (Instance *)comp;
    fmi2Status s = get_prepare(c, "fmi2GetInteger", vr, nvr, value);
    if (s != fmi2OK) return s;
    for (size_t i = 0; i < nvr; i++) value[i] = (fmi2Integer)lround(c->m.r[vr[i]]);
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[])
{
    Instance *c = (Instance *)comp;
    fmi2Status s = get_prepare(c, "fmi2GetBoolean", vr, nvr, value);
    if (s != fmi2OK) return s;
    for (size_t i = 0; i < nvr; i++) value[i] = c->m.r[vr[i]] != 0.0 ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[])
{
    Instance *c = (Instance *)comp;
    (void)vr;
    (void)value;
    if (nvr == 0) return fmi2OK;
    logmsg(c, fmi2Error, "logStatusError", "fmi2GetString: the model has no String variables");
    return fmi2Error;
}

static fmi2Status set_prepare(Instance *c, const char *fn,
                              const fmi2ValueReference vr[], size_t nvr, const void *value)
{
    if (bad_state(c, fn, ST_INSTANTIATED | ST_INIT | ST_RUNNING)) return fmi2Error;
    if (nvr > 0 && !value) {
        logmsg(c, fmi2Error, "logStatusError", "%s: value array is NULL", fn);
        return fmi2Error;
    }
    if (check_vrs(c, fn, vr, nvr)) return fmi2Error;
    if (nvr > 0) {
        c->dirty = 1;
        c->set_since_step = 1;
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[])
{
    Instance *c = (Instance *)comp;
    fmi2Status s = set_prepare(c, "fmi2SetReal", vr, nvr, value);
    if (s != fmi2OK) return s;
    for (size_t i = 0; i < nvr; i++) c->m.r[vr[i]] = value[i];
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[])
{
    Instance *c = (Instance *)comp;
    fmi2Status s = set_prepare(c, "fmi2SetInteger", vr, nvr, value);
    if (s != fmi2OK) return s;
    for (size_t i = 0; i < nvr; i++) c->m.r[vr[i]] = (double)value[i];
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[])
{
    Instance *c = (Instance *)comp;
    fmi2Status s = set_prepare(c, "fmi2SetBoolean", vr, nvr, value);
    if (s != fmi2OK) return s;
    for (size_t i = 0; i < nvr; i++) c->m.r[vr[i]] = value[i] ? 1.0 : 0.0;
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[])
{
    Instance *c = (Instance *)comp;
    (void)vr;
    (void)value;
    if (nvr == 0) return fmi2OK;
    logmsg(c, fmi2Error, "logStatusError", "fmi2SetString: the model has no String variables");
    return fmi2Error;
}

/* ---- unsupported optional features ------------------------------------ */

static fmi2Status unsupported(fmi2Component comp, const char *fn)
{
    logmsg((Instance *)comp, fmi2Error, "logStatusError", "%s: not supported", fn);
    return fmi2Error;
}

/* ---- FMU state: get/set, serialization ---------------------------------
 * A state is one block: a header (magic, model GUID, sizes) and the bytes of
 * everything that evolves: the instance's scalars (mode, flags, tolerance, times),
 * the model data (time, values, pre-values, relations, sample clocks, ME event
 * indicators) and the Co-Simulation solver (integrator.c).  Restoring it makes the
 * instance continue exactly as from the moment it was taken; the serialized form is
 * the same block, readable by any instance of the same FMU binary. */

#define STATE_MAGIC "ArmFMUs1"

typedef struct {
    char magic[8];
    char guid[64];
    size_t size;           /* of the whole block */
    size_t n_vars, n_states, n_relations, n_samples, solver_bytes;
    int type;
} StateHeader;

typedef struct {
    size_t size;
    unsigned char bytes[];  /* StateHeader, then the state */
} FMUState;

static size_t state_size(const Instance *c)
{
    size_t nv = model_n_vars ? model_n_vars : 1, nr = model_n_relations ? model_n_relations : 1;
    size_t ns = model_n_samples ? model_n_samples : 1;
    return sizeof(StateHeader) + sizeof(Instance) + 2 * nv * sizeof(double)
           + 2 * nr * sizeof(int) + ns * sizeof(double) + nr * sizeof(double)
           + rt_integrator_state_size(&c->it);
}

static void state_write(const Instance *c, unsigned char *p)
{
    size_t nv = model_n_vars ? model_n_vars : 1, nr = model_n_relations ? model_n_relations : 1;
    size_t ns = model_n_samples ? model_n_samples : 1;
    StateHeader h;
    memset(&h, 0, sizeof h);
    memcpy(h.magic, STATE_MAGIC, 8);
    strncpy(h.guid, model_guid, sizeof h.guid - 1);
    h.size = state_size(c);
    h.n_vars = model_n_vars;
    h.n_states = model_n_states;
    h.n_relations = model_n_relations;
    h.n_samples = model_n_samples;
    h.solver_bytes = rt_integrator_state_size(&c->it);
    h.type = (int)c->type;
    memcpy(p, &h, sizeof h);                         p += sizeof h;
    memcpy(p, c, sizeof *c);                         p += sizeof *c;
    memcpy(p, c->m.r, nv * sizeof(double));          p += nv * sizeof(double);
    memcpy(p, c->m.pre, nv * sizeof(double));        p += nv * sizeof(double);
    memcpy(p, c->m.rel, nr * sizeof(int));           p += nr * sizeof(int);
    memcpy(p, c->m.rel_pre, nr * sizeof(int));       p += nr * sizeof(int);
    memcpy(p, c->m.sample_next, ns * sizeof(double)); p += ns * sizeof(double);
    memcpy(p, c->z, nr * sizeof(double));            p += nr * sizeof(double);
    rt_integrator_state_write(&c->it, &p);
}

/* 0, or 1 with the reason in why */
static int state_check(const Instance *c, const unsigned char *bytes, size_t size,
                       const char **why)
{
    StateHeader h;
    if (size < sizeof h) { *why = "too short to be a state of this FMU"; return 1; }
    memcpy(&h, bytes, sizeof h);
    if (memcmp(h.magic, STATE_MAGIC, 8) != 0) { *why = "not a state of this FMU"; return 1; }
    if (strncmp(h.guid, model_guid, sizeof h.guid - 1) != 0) {
        *why = "a state of another model (GUID differs)";
        return 1;
    }
    if (h.type != (int)c->type) {
        *why = "a state of the other FMU type (Model Exchange / Co-Simulation)";
        return 1;
    }
    if (h.size != size || h.size != state_size(c) || h.n_vars != model_n_vars ||
        h.n_states != model_n_states || h.n_relations != model_n_relations ||
        h.n_samples != model_n_samples ||
        h.solver_bytes != rt_integrator_state_size(&c->it)) {
        *why = "sizes do not match this FMU";
        return 1;
    }
    return 0;
}

static void state_read(Instance *c, const unsigned char *p)
{
    size_t nv = model_n_vars ? model_n_vars : 1, nr = model_n_relations ? model_n_relations : 1;
    size_t ns = model_n_samples ? model_n_samples : 1;
    Instance saved;
    p += sizeof(StateHeader);
    memcpy(&saved, p, sizeof saved);                 p += sizeof saved;
    /* what evolves comes from the state; storage, callbacks, name and logging stay */
    c->m.time = saved.m.time;
    c->m.initializing = saved.m.initializing;
    c->m.event_mode = saved.m.event_mode;
    memcpy(c->m.error, saved.m.error, sizeof c->m.error);
    c->state = saved.state;
    c->dirty = saved.dirty;
    c->set_since_step = saved.set_since_step;
    c->terminated = saved.terminated;
    c->rtol = saved.rtol;
    c->start_time = saved.start_time;
    c->me_next_time = saved.me_next_time;
    c->last_warning = NULL;
    memcpy(c->m.r, p, nv * sizeof(double));          p += nv * sizeof(double);
    memcpy(c->m.pre, p, nv * sizeof(double));        p += nv * sizeof(double);
    memcpy(c->m.rel, p, nr * sizeof(int));           p += nr * sizeof(int);
    memcpy(c->m.rel_pre, p, nr * sizeof(int));       p += nr * sizeof(int);
    memcpy(c->m.sample_next, p, ns * sizeof(double)); p += ns * sizeof(double);
    memcpy(c->z, p, nr * sizeof(double));            p += nr * sizeof(double);
    rt_integrator_state_read(&c->it, &p);
}

static FMUState *state_alloc(Instance *c, size_t size)
{
    FMUState *st = (FMUState *)mem_alloc(c, 1, sizeof(FMUState) + size);
    if (st) st->size = size;
    return st;
}

fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *s)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetFMUstate", ST_ANY)) return fmi2Error;
    if (!s) {
        logmsg(c, fmi2Error, "logStatusError", "fmi2GetFMUstate: FMUstate pointer is NULL");
        return fmi2Error;
    }
    size_t size = state_size(c);
    FMUState *st = (FMUState *)*s;
    if (st && st->size != size) {       /* not one of ours: do not write into it */
        logmsg(c, fmi2Error, "logStatusError",
               "fmi2GetFMUstate: the FMUstate to overwrite is not a state of this FMU");
        return fmi2Error;
    }
    if (!st) st = state_alloc(c, size);
    if (!st) return fail(c, "fmi2GetFMUstate", "out of memory");
    state_write(c, st->bytes);
    *s = (fmi2FMUstate)st;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate s)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2SetFMUstate", ST_ANY)) return fmi2Error;
    const char *why = "FMUstate is NULL";
    FMUState *st = (FMUState *)s;
    if (!st || state_check(c, st->bytes, st->size, &why)) {
        logmsg(c, fmi2Error, "logStatusError", "fmi2SetFMUstate: %s", why);
        return fmi2Error;
    }
    state_read(c, st->bytes);
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *s)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2FreeFMUstate", ST_ANY)) return fmi2Error;
    if (!s || !*s) return fmi2OK;
    c->cb.freeMemory(*s);
    *s = NULL;
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate s, size_t *size)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2SerializedFMUstateSize", ST_ANY)) return fmi2Error;
    FMUState *st = (FMUState *)s;
    if (!st || !size) {
        logmsg(c, fmi2Error, "logStatusError", "fmi2SerializedFMUstateSize: NULL argument");
        return fmi2Error;
    }
    *size = st->size;
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate s, fmi2Byte b[], size_t size)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2SerializeFMUstate", ST_ANY)) return fmi2Error;
    FMUState *st = (FMUState *)s;
    if (!st || !b || size < st->size) {
        logmsg(c, fmi2Error, "logStatusError",
               "fmi2SerializeFMUstate: NULL argument or buffer of %zu bytes for a state of "
               "%zu", size, st ? st->size : (size_t)0);
        return fmi2Error;
    }
    memcpy(b, st->bytes, st->size);
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte b[], size_t size,
                                   fmi2FMUstate *s)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2DeSerializeFMUstate", ST_ANY)) return fmi2Error;
    const char *why = "NULL argument";
    if (!b || !s || state_check(c, (const unsigned char *)b, size, &why)) {
        logmsg(c, fmi2Error, "logStatusError", "fmi2DeSerializeFMUstate: %s", why);
        return fmi2Error;
    }
    FMUState *st = (FMUState *)*s;
    if (st && st->size != size) {
        logmsg(c, fmi2Error, "logStatusError",
               "fmi2DeSerializeFMUstate: the FMUstate to overwrite is not a state of this FMU");
        return fmi2Error;
    }
    if (!st) st = state_alloc(c, size);
    if (!st) return fail(c, "fmi2DeSerializeFMUstate", "out of memory");
    memcpy(st->bytes, b, size);
    *s = (fmi2FMUstate)st;
    return fmi2OK;
}

/* Directional derivative dvUnknown = (d unknowns / d knowns) dvKnown at the
 * current point (FMI 2.0, 2.1.9): central differences of the continuous-time
 * evaluation model_eval, the one the Co-Simulation solver's Jacobian
 * differences, with the relations frozen (the derivative of the present branch).
 * The step along dvKnown is h = cbrt(eps) (1 + max |known|) / max |dvKnown|, so
 * the result has about 10 correct digits on smooth equations.  Knowns are states
 * or inputs, unknowns derivatives or outputs; r is left as it was. */
fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp,
                                        const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    Instance *c = (Instance *)comp;
    const char *fn = "fmi2GetDirectionalDerivative";
    if (bad_state(c, fn, ST_RUNNING | ST_TERMINATED)) return fmi2Error;
    if (check_vrs(c, fn, vUnknown_ref, nUnknown) || check_vrs(c, fn, vKnown_ref, nKnown))
        return fmi2Error;
    if ((nKnown > 0 && !dvKnown) || (nUnknown > 0 && !dvUnknown)) {
        logmsg(c, fmi2Error, "logStatusError", "%s: value array is NULL", fn);
        return fmi2Error;
    }
    fmi2Status s = refresh(c, fn);
    if (s != fmi2OK) return s;
    ModelData *m = &c->m;
    double xmax = 0.0, vmax = 0.0;
    for (size_t j = 0; j < nKnown; j++) {
        xmax = fmax(xmax, fabs(m->r[vKnown_ref[j]]));
        vmax = fmax(vmax, fabs(dvKnown[j]));
    }
    if (!(vmax > 0.0)) {
        for (size_t i = 0; i < nUnknown; i++) dvUnknown[i] = 0.0;
        return fmi2OK;
    }
    double h = cbrt(DBL_EPSILON) * (1.0 + xmax) / vmax;
    memcpy(c->dd_r, m->r, model_n_vars * sizeof(double));
    int rc = 0;
    for (int side = 0; side < 2 && !rc; side++) {
        double sg = side == 0 ? 1.0 : -1.0;
        for (size_t j = 0; j < nKnown; j++)
            m->r[vKnown_ref[j]] = c->dd_r[vKnown_ref[j]] + sg * h * dvKnown[j];
        rc = model_eval(m);
        if (rc) break;
        for (size_t i = 0; i < nUnknown; i++) {
            double u = m->r[vUnknown_ref[i]];
            dvUnknown[i] = side == 0 ? u : (dvUnknown[i] - u) / (2.0 * h);
        }
        /* a known listed twice (or also as unknown) must not accumulate */
        for (size_t j = 0; j < nKnown; j++) m->r[vKnown_ref[j]] = c->dd_r[vKnown_ref[j]];
    }
    memcpy(m->r, c->dd_r, model_n_vars * sizeof(double));
    if (rc) {
        logmsg(c, fmi2Error, "logStatusError", "%s: model evaluation failed at t = %.17g: %s",
               fn, m->time, m->error[0] ? m->error : "(no message)");
        m->error[0] = '\0';
        return fmi2Error;
    }
    return fmi2OK;
}

/* ---- Model Exchange --------------------------------------------------- */

static int is_me(Instance *c, const char *fn)
{
    if (c->type == fmi2ModelExchange) return 1;
    logmsg(c, fmi2Error, "logStatusError", "%s: only for Model Exchange", fn);
    return 0;
}

fmi2Status fmi2EnterEventMode(fmi2Component comp)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2EnterEventMode", ST_EVENT | ST_CONT) ||
        !is_me(c, "fmi2EnterEventMode"))
        return fmi2Error;
    c->state = ST_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component comp, fmi2EventInfo *info)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2NewDiscreteStates", ST_EVENT) ||
        !is_me(c, "fmi2NewDiscreteStates"))
        return fmi2Error;
    if (!info) {
        logmsg(c, fmi2Error, "logStatusError", "fmi2NewDiscreteStates: eventInfo is NULL");
        return fmi2Error;
    }
    ModelData *m = &c->m;
    double xs[64];
    size_t nkeep = model_n_states < 64 ? model_n_states : 64;
    for (size_t i = 0; i < nkeep; i++) xs[i] = m->r[model_state_vr[i]];

    /* an importer whose time is a rounding error off the time event it was
     * given handles that event: evaluate it at its exact time (just before it,
     * a relation time >= t0 would not switch and the model would no longer
     * report t0 as a future event; just after it, a sampled expression would
     * read time a rounding error late) */
    if (m->time != c->me_next_time && fabs(c->me_next_time - m->time) <= RT_TIME_TOL(m->time)) {
        m->time = c->me_next_time;
        c->dirty = 1;
    }

    int again = 0, term = 0;
    double nt = 1e300;
    m->event_mode = 1;
    int rc = model_event_update(m, &again, &term, &nt);
    m->event_mode = 0;
    if (rc) return model_failed(c, "fmi2NewDiscreteStates");
    c->dirty = 0;

    int changed = model_n_states > nkeep;   /* not tracked beyond 64: say changed */
    for (size_t i = 0; i < nkeep && !changed; i++)
        changed = xs[i] != m->r[model_state_vr[i]];

    info->newDiscreteStatesNeeded = again ? fmi2True : fmi2False;
    info->terminateSimulation = term ? fmi2True : fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
    info->nextEventTimeDefined = nt < 1e299 ? fmi2True : fmi2False;
    info->nextEventTime = nt < 1e299 ? nt : 0.0;
    c->me_next_time = nt;
    if (term)
        logmsg(c, fmi2OK, "logEvents", "model requested termination at t = %.17g", m->time);
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component comp)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2EnterContinuousTimeMode", ST_EVENT) ||
        !is_me(c, "fmi2EnterContinuousTimeMode"))
        return fmi2Error;
    c->state = ST_CONT;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component comp,
                                       fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode,
                                       fmi2Boolean *terminateSimulation)
{
    Instance *c = (Instance *)comp;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (bad_state(c, "fmi2CompletedIntegratorStep", ST_CONT) ||
        !is_me(c, "fmi2CompletedIntegratorStep"))
        return fmi2Error;
    if (enterEventMode) *enterEventMode = fmi2False;
    if (terminateSimulation) *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component comp, fmi2Real time)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2SetTime", ST_EVENT | ST_CONT) || !is_me(c, "fmi2SetTime"))
        return fmi2Error;
    if (time != c->m.time) {
        c->m.time = time;
        c->dirty = 1;
    }
    return fmi2OK;
}

static int check_nx(Instance *c, const char *fn, size_t n, size_t expected, const void *p)
{
    if (n != expected) {
        logmsg(c, fmi2Error, "logStatusError", "%s: size %u given, the model has %u",
               fn, (unsigned)n, (unsigned)expected);
        return 1;
    }
    if (n > 0 && !p) {
        logmsg(c, fmi2Error, "logStatusError", "%s: array is NULL", fn);
        return 1;
    }
    return 0;
}

fmi2Status fmi2SetContinuousStates(fmi2Component comp, const fmi2Real x[], size_t nx)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2SetContinuousStates", ST_EVENT | ST_CONT) ||
        !is_me(c, "fmi2SetContinuousStates") ||
        check_nx(c, "fmi2SetContinuousStates", nx, model_n_states, x))
        return fmi2Error;
    for (size_t i = 0; i < nx; i++) c->m.r[model_state_vr[i]] = x[i];
    if (nx > 0) c->dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component comp, fmi2Real derivatives[], size_t nx)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetDerivatives", ST_ANY & ~ST_INSTANTIATED) ||
        !is_me(c, "fmi2GetDerivatives") ||
        check_nx(c, "fmi2GetDerivatives", nx, model_n_states, derivatives))
        return fmi2Error;
    fmi2Status s = refresh(c, "fmi2GetDerivatives");
    if (s != fmi2OK) {
        /* importers that do not stop on the status (fmpy's CVODE callback ignores
         * it) would integrate whatever the array held: give them NaN instead */
        for (size_t i = 0; i < nx; i++) derivatives[i] = NAN;
        return s;
    }
    for (size_t i = 0; i < nx; i++) derivatives[i] = c->m.r[model_deriv_vr[i]];
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component comp, fmi2Real eventIndicators[], size_t ni)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetEventIndicators", ST_ANY & ~ST_INSTANTIATED) ||
        !is_me(c, "fmi2GetEventIndicators") ||
        check_nx(c, "fmi2GetEventIndicators", ni, model_n_relations, eventIndicators))
        return fmi2Error;
    if (ni == 0) return fmi2OK;
    fmi2Status s = refresh(c, "fmi2GetEventIndicators");
    if (s != fmi2OK) {
        for (size_t i = 0; i < ni; i++) eventIndicators[i] = NAN;
        return s;
    }
    model_zero_crossings(&c->m, c->z);
    for (size_t i = 0; i < ni; i++) eventIndicators[i] = c->z[i];
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component comp, fmi2Real x[], size_t nx)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetContinuousStates", ST_ANY & ~ST_INSTANTIATED) ||
        !is_me(c, "fmi2GetContinuousStates") ||
        check_nx(c, "fmi2GetContinuousStates", nx, model_n_states, x))
        return fmi2Error;
    for (size_t i = 0; i < nx; i++) x[i] = c->m.r[model_state_vr[i]];
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component comp, fmi2Real x_nominal[], size_t nx)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetNominalsOfContinuousStates", ST_ANY) ||
        !is_me(c, "fmi2GetNominalsOfContinuousStates") ||
        check_nx(c, "fmi2GetNominalsOfContinuousStates", nx, model_n_states, x_nominal))
        return fmi2Error;
    for (size_t i = 0; i < nx; i++) x_nominal[i] = 1.0;
    return fmi2OK;
}

/* ---- Co-Simulation ---------------------------------------------------- */

static int is_cs(Instance *c, const char *fn)
{
    if (c->type == fmi2CoSimulation) return 1;
    logmsg(c, fmi2Error, "logStatusError", "%s: only for Co-Simulation", fn);
    return 0;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp, const fmi2ValueReference vr[],
                                       size_t nvr, const fmi2Integer order[],
                                       const fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(comp, "fmi2SetRealInputDerivatives");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[],
                                        fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(comp, "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    Instance *c = (Instance *)comp;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (bad_state(c, "fmi2DoStep", ST_STEP) || !is_cs(c, "fmi2DoStep")) return fmi2Error;
    ModelData *m = &c->m;
    char buf[1200];

    if (c->terminated) {
        logmsg(c, fmi2Error, "logStatusError",
               "fmi2DoStep: the model terminated at t = %.17g", m->time);
        return fmi2Error;
    }
    if (!(communicationStepSize > 0.0)) {
        logmsg(c, fmi2Error, "logStatusError",
               "fmi2DoStep: communication step size %.17g is not positive",
               communicationStepSize);
        return fmi2Error;
    }
    double dt = currentCommunicationPoint - m->time;
    if (fabs(dt) > 1e-9 * fmax(fabs(m->time), 1.0)) {
        logmsg(c, fmi2Error, "logStatusError",
               "fmi2DoStep: communication point %.17g differs from the FMU time %.17g",
               currentCommunicationPoint, m->time);
        return fmi2Error;
    }
    /* absorb rounding of the importer's time grid; within RT_TIME_TOL the FMU's
     * own time stays (it may be a time event the last step ended on, a rounding
     * error after the importer's point: going back would undo the event) */
    if (fabs(dt) > RT_TIME_TOL(m->time)) m->time = currentCommunicationPoint;

    /* inputs or parameters set at the communication point may switch
     * relations or fire when-clauses: settle them before integrating */
    if (c->set_since_step) {
        /* a time event a rounding error ahead is handled at its exact time */
        if (c->it.next_time > m->time && c->it.next_time - m->time <= RT_TIME_TOL(m->time)) {
            m->time = c->it.next_time;
            c->it.n_time_events++;
        }
        if (model_eval(m)) return model_failed(c, "fmi2DoStep");
        int term = 0;
        double nt;
        if (rt_event_iteration(m, &term, &nt, c->it.msg, sizeof c->it.msg))
            return fail(c, "fmi2DoStep", c->it.msg);
        c->set_since_step = 0;
        if (term) {
            c->terminated = 1;
            c->dirty = 0;
            logmsg(c, fmi2OK, "logEvents", "model requested termination at t = %.17g", m->time);
            return fmi2Discard;
        }
        c->it.next_time = nt;
        rt_integrator_restart(&c->it);
    }

    double t_end = currentCommunicationPoint + communicationStepSize;
    if (rt_integrate(&c->it, m, t_end)) {
        snprintf(buf, sizeof buf, "integration failed, reached t = %.17g: %s",
                 c->it.t_reached, c->it.msg);
        m->time = c->it.t_reached;
        return fail(c, "fmi2DoStep", buf);
    }
    c->dirty = 0;
    if (c->it.terminated) {
        c->terminated = 1;
        logmsg(c, fmi2OK, "logEvents", "model requested termination at t = %.17g", m->time);
        return fmi2Discard;
    }
    /* m->time is t_end, or a time event within RT_TIME_TOL of it that was
     * handled in this step */
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component comp)
{
    return unsupported(comp, "fmi2CancelStep");
}

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetStatus", ST_ANY) || !is_cs(c, "fmi2GetStatus")) return fmi2Error;
    if (s == fmi2DoStepStatus && value) {
        *value = c->state == ST_ERROR ? fmi2Error : c->terminated ? fmi2Discard : fmi2OK;
        return fmi2OK;
    }
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetRealStatus", ST_ANY) || !is_cs(c, "fmi2GetRealStatus")) return fmi2Error;
    if (s == fmi2LastSuccessfulTime && value) {
        *value = c->m.time;
        return fmi2OK;
    }
    return fmi2Discard;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)s;
    (void)value;
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetIntegerStatus", ST_ANY) || !is_cs(c, "fmi2GetIntegerStatus")) return fmi2Error;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value)
{
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetBooleanStatus", ST_ANY) || !is_cs(c, "fmi2GetBooleanStatus")) return fmi2Error;
    if (s == fmi2Terminated && value) {
        *value = c->terminated ? fmi2True : fmi2False;
        return fmi2OK;
    }
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value)
{
    (void)s;
    (void)value;
    Instance *c = (Instance *)comp;
    if (bad_state(c, "fmi2GetStringStatus", ST_ANY) || !is_cs(c, "fmi2GetStringStatus")) return fmi2Error;
    return fmi2Discard;
}
