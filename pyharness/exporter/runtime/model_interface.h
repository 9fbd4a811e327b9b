/*
 * Contract between the C code generated for one Modelica model (model.c)
 * and the shared FMI 2.0 runtime (fmi2_runtime.c, integrator.c, linalg.c).
 *
 * The generated code knows the equations; the runtime knows FMI and time
 * stepping.  Neither includes the other's internals: everything crosses
 * this header.
 *
 * Storage: every model variable (Real, Integer or Boolean) lives in one
 * array of doubles, r[], indexed by its FMI value reference.  Integers and
 * Booleans are stored as exact whole numbers (Booleans as 0.0 / 1.0).
 */
#ifndef MODEL_INTERFACE_H
#define MODEL_INTERFACE_H

#include <stddef.h>

typedef struct ModelData {
    double time;
    double *r;          /* [model_n_vars] current values, index = value reference          */
    double *pre;        /* [model_n_vars] left limits pre(v), refreshed at each event step */
    int    *rel;        /* [model_n_relations] relation values, frozen between events      */
    int    *rel_pre;    /* [model_n_relations] relation values before the current event     */
    double *sample_next;/* [model_n_samples] next activation time of each sample() clock    */
    int     initializing;  /* 1 inside model_initialize: relations evaluated directly    */
    int     event_mode;    /* 1 inside model_event_update: relations evaluated directly  */
    char    error[512];    /* message set by the generated code when it returns nonzero */
} ModelData;

/* ---- sizes and tables provided by the generated code ---- */
extern const size_t model_n_vars;         /* length of r[] and pre[]                  */
extern const size_t model_n_states;       /* continuous states                        */
extern const size_t model_n_relations;    /* zero-crossing functions (event indicators) */
extern const size_t model_n_samples;      /* sample() clocks                           */
extern const unsigned int model_state_vr[];  /* [n_states] value reference of each state      */
extern const unsigned int model_deriv_vr[];  /* [n_states] value reference of der(state)      */
extern const char *model_guid;
extern const char *model_identifier;
extern const double model_default_tolerance; /* DefaultExperiment tolerance (rtol when the importer defines none) */

/* ---- functions provided by the generated code; return 0 on success ---- */

/* Put every start value / parameter default into m->r (no equations run). */
void model_set_start_values(ModelData *m);

/* Called once when leaving initialization mode, after the importer has set
 * parameters, inputs and start values.  Computes dependent parameters,
 * solves the initial equations, evaluates every variable, sets rel[] from
 * the relations' actual values, sets sample_next[] to the first activation
 * of each clock, and copies r[] into pre[]. */
int model_initialize(ModelData *m);

/* Continuous-time evaluation: from time, states, parameters, inputs,
 * discrete variables and the frozen rel[], compute every derivative and
 * every continuous algebraic variable (outputs included). */
int model_eval(ModelData *m);

/* Zero-crossing functions z[0..n_relations-1] of the relations, from the
 * values of the last model_eval (call model_eval first).  A relation's
 * value changes where its z changes sign. */
void model_zero_crossings(ModelData *m, double *z);

/* Event iteration step, called in event mode at m->time (after a state
 * event, a time event, or right after initialization).  It copies r[] into
 * pre[], re-evaluates the relations, fires active when-clauses and sample
 * clocks, updates discrete variables and re-evaluates the continuous part.
 *   *again      <- 1 if another event iteration is needed (a discrete value changed)
 *   *terminate  <- 1 if the model asked to stop (terminate())
 *   *next_time  <- next time event strictly after m->time, or a huge value (1e300) if none */
int model_event_update(ModelData *m, int *again, int *terminate, double *next_time);

/* ---- services provided by the runtime (linalg.c) to the generated code ---- */

/* Solve A x = b in place for a dense n x n row-major A (LU with partial
 * pivoting).  On return b holds x.  Returns 0, or 1 if A is singular. */
int rt_solve_linear(int n, double *A, double *b);

/* Solve F(x) = 0 by damped Newton with a finite-difference Jacobian.
 * x holds the start guess and receives the solution.  residual(ctx, x, F)
 * fills F[0..n-1] and returns 0 (nonzero aborts).  Returns 0 on convergence. */
typedef int (*rt_residual_fn)(void *ctx, const double *x, double *F);
int rt_solve_nonlinear(int n, double *x, rt_residual_fn residual, void *ctx,
                       double tol, int max_iter);

/* ---- services provided by the runtime (fmi2_runtime.c) to the generated code ---- */

/* 1: a pure function with loops called again with the inputs of its last call at the
 * same call site returns the outputs remembered from it (the default); 0 with
 * PYHARNESS_RT_SOLVER=legacy (read at fmi2Instantiate), for side-by-side benchmarks. */
extern int rt_function_memo;

/* Log a warning of the model (a failed assert with level = AssertionLevel.warning) through
 * the importer's logger; the same message is not repeated until another one was logged. */
void rt_log_warning(ModelData *m, const char *msg);

#endif
