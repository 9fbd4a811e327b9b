/*
 * Co-Simulation solver of the FMI 2.0 runtime: a variable-step, L-stable
 * RODAS4 Rosenbrock method (order 4(3), L-stable, stiffly accurate) with a
 * finite-difference Jacobian, time-event landing and
 * state-event location on the step's continuous extension.
 *
 * Runtime-internal: generated model code only needs model_interface.h.
 */
#ifndef RT_INTEGRATOR_H
#define RT_INTEGRATOR_H

#include <math.h>
#include <stddef.h>
#include "model_interface.h"

/* Dense LU with partial pivoting (linalg.c).  A is n x n row-major and is
 * overwritten by its factors; returns 1 if A is singular. */
int  rt_lu_factor(int n, double *A, int *piv);
void rt_lu_solve(int n, const double *LU, const int *piv, double *b);

typedef void *(*rt_alloc_fn)(size_t nobj, size_t size);
typedef void  (*rt_free_fn)(void *obj);

typedef struct RtIntegrator {
    size_t n;           /* continuous states (model_n_states)          */
    size_t nz;          /* zero-crossing functions (model_n_relations) */
    double rtol;        /* relative tolerance                          */
    double atol;        /* absolute tolerance, rtol * nominal (= 1)    */
    double h;           /* step proposal kept across calls; 0 = choose a new one */
    double h_scale;     /* after an event: the step size before it, the cap of the new
                         * initial step (not the distance to the communication point,
                         * which would make the solution depend on the importer's grid) */
    double next_time;   /* next time event reported by model_event_update */
    int    terminated;  /* set when the model called terminate()       */
    double t_reached;   /* last time with an accepted, consistent solution */
    double t_stop;      /* never integrate past max(t_stop, communication point) */

    /* dense output: the last accepted step may end past the communication point;
     * the point itself is interpolated and the next doStep continues from t_int */
    int    ahead;       /* 1: y, f0, za hold the solution at t_int > m->time       */
    double t_int, t_prev;
    /* a state event located inside the last step but past the communication point:
     * the step's interpolant serves the communication points before it, and the next
     * doStep that reaches it handles it at t_event from yev, so the solution does not
     * depend on where the importer's communication points fall */
    int    ev_pending;
    double t_event;

    /* event indicators between step ends: a varying indicator is sampled on the
     * continuous extension at s = 1/4, 1/2, 3/4 of each step, so a step cannot
     * hide two crossings; curvature bounds the next step (see integrator.c) */
    double *zs;         /* [3 nz] indicators at the interior sample points       */
    double *zref;       /* [nz] first value seen; an indicator equal to it at every
                         * step end so far (time events: 1.0) is not sampled     */
    double *zcurv;      /* [nz] curvature estimate |z''| from the last sampled step */
    int    *zvar;       /* [nz] 1 once the indicator has changed                  */
    int     zref_set;

    int    legacy;      /* 1: a restart after every event, also after a time event that
                         * left states and derivatives unchanged (the solver before;
                         * PYHARNESS_RT_SOLVER=legacy, for side-by-side benchmarks) */
    int    jac_valid;   /* J, dfdt hold the Jacobian at the current (t, y): the retry of
                         * a rejected step reuses it */
    int    step_over;   /* 1: a step may pass time events while the last one was quiet
                         * (PYHARNESS_RT_SOLVER=land or legacy: 0, every step ends on
                         * the next time event) */
    int    last_quiet;  /* the last time event left states, derivatives and indicators
                         * unchanged: the next steps may pass time events */

    /* statistics */
    long n_steps, n_rejected, n_rhs, n_jac, n_state_events, n_time_events;
    long n_quiet_events;/* time events after which states and derivatives were unchanged */
    long n_zrejected;   /* steps rejected because the indicators were not resolved */
    long n_passed_events;  /* quiet time events a step passed (handled on its interpolant) */
    long n_redone;      /* steps that passed a time event and had to end on it instead
                         * (a state event in the same step) */

    /* work storage (one allocation of nblock doubles) */
    size_t nblock;
    double *block;
    double *y, *ynew, *f0, *f1, *f2, *k1, *k2, *k3, *k4, *kst, *dfdt, *ytmp, *ftmp;
    double *yprev, *fprev;   /* start of the last accepted step */
    double *yev;             /* [n] the state at t_event (ev_pending) */
    double *J, *W;
    double *za, *zb, *zlo, *zhi, *zmid, *yhi, *ymid;
    int    *piv;

    char msg[1024];     /* reason of the last failure */
} RtIntegrator;

int  rt_integrator_init(RtIntegrator *it, size_t n, size_t nz, double rtol,
                        rt_alloc_fn alloc);
void rt_integrator_free(RtIntegrator *it, rt_free_fn dealloc);
void rt_integrator_set_tolerance(RtIntegrator *it, double rtol);

/* FMU state (fmi2GetFMUstate and serialization): the bytes of the whole solver state
 * (step-size history, dense output, pending event, indicator history, work storage),
 * written to and read from *p, which advances.  A state is read back only into an
 * integrator of the same model (same n, nz). */
size_t rt_integrator_state_size(const RtIntegrator *it);
void   rt_integrator_state_write(const RtIntegrator *it, unsigned char **p);
void   rt_integrator_state_read(RtIntegrator *it, const unsigned char **p);

/* Forget the step-size history and any solution computed past the current
 * time (after an event, a reset, or inputs set by the importer). */
void rt_integrator_restart(RtIntegrator *it);

/* Event iteration at m->time: model_event_update until again == 0.
 * Returns 0, or 1 with a message in msg (model error, no convergence,
 * bad next time event).  *terminate is set if the model asked to stop. */
int rt_event_iteration(ModelData *m, int *terminate, double *next_time,
                       char *msg, size_t msg_len);

/* Time tolerance for comparing a communication point or an event iteration's
 * time with a time event: an importer whose time is a floating-point sum of
 * step sizes lands within a few ulps of the grid, and an event that near is
 * taken at its exact time.  Well below the generated code's sample-tick
 * tolerance (1e-10 (1 + |t|)) and above its "next time event" threshold
 * (1e-12 (1 + |t|)). */
#define RT_TIME_TOL(t) (1e-11 * (1.0 + fabs(t)))

/* Integrate from m->time to exactly t_end, handling time and state events.
 * A time event within RT_TIME_TOL of t_end is taken as the end point (the
 * event is handled there, in this call).  On return m->time and m->r are
 * consistent at the time reached, which is t_end (or that time event)
 * unless the model terminated (it->terminated) or an error occurred.
 * Returns 0 on success (also on termination), 1 on failure (it->msg). */
int rt_integrate(RtIntegrator *it, ModelData *m, double t_end);

#endif
