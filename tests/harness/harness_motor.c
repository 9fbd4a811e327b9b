/*
 * Hand-written test model with the interface of ArmTracking.Scenarios.MotorStep
 * (same parameter and output names), used by the harness tests when
 * fmus/*.fmu are not built.  Motor-side equations with a load torque on the
 * load side of a gear of ratio r:
 *   L di/dt = v - R i - K w,  Jm dw/dt = K i - Bm w - tau_L / r,  dphi/dt = w
 * v = step_v for time >= step_startTime, tau_L = load_tau for time >= load_startTime.
 * A fuse: the model reports an error when |i| exceeds i_max.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "model_interface.h"

enum { I, W, PHI, DER_I, DER_W, DER_PHI,
       THETA_M, W_M, I_A, TAU_M, V, TAU_L,
       P_R, P_L, P_K, P_JM, P_BM, P_RATIO, STEP_V, STEP_T0, LOAD_TAU, LOAD_T0, I_MAX,
       P_ML, W_NOLOAD, NVARS };

const size_t model_n_vars = NVARS;
const size_t model_n_states = 3;
const size_t model_n_relations = 2;
const size_t model_n_samples = 0;
const unsigned int model_state_vr[] = { I, W, PHI };
const unsigned int model_deriv_vr[] = { DER_I, DER_W, DER_PHI };
const char *model_guid = "{4a7e0c11-5b2d-4c3e-9f10-4a12e55b0001}";
const char *model_identifier = "HarnessMotor";
const double model_default_tolerance = 1e-6;

void model_set_start_values(ModelData *m)
{
    double *r = m->r;
    r[I] = 0.0; r[W] = 0.0; r[PHI] = 0.0;
    r[P_R] = 3.5; r[P_L] = 1.3e-3; r[P_K] = 0.047; r[P_JM] = 3.3e-6; r[P_BM] = 1e-4;
    r[P_RATIO] = 50.0; r[STEP_V] = 1.0; r[STEP_T0] = 0.0; r[LOAD_TAU] = 0.5;
    r[LOAD_T0] = 0.5; r[I_MAX] = 100.0; r[P_ML] = 0.0;
}

static int rel(ModelData *m, int k)
{
    return m->time >= m->r[k == 0 ? STEP_T0 : LOAD_T0];
}

int model_eval(ModelData *m)
{
    double *r = m->r;
    int direct = m->initializing || m->event_mode;
    int von = direct ? rel(m, 0) : m->rel[0];
    int lon = direct ? rel(m, 1) : m->rel[1];
    if (fabs(r[I]) > r[I_MAX]) {
        snprintf(m->error, sizeof m->error,
                 "armature current %g A exceeds i_max = %g A", r[I], r[I_MAX]);
        return 1;
    }
    r[V] = von ? r[STEP_V] : 0.0;
    r[TAU_L] = lon ? r[LOAD_TAU] : 0.0;
    r[DER_I] = (r[V] - r[P_R] * r[I] - r[P_K] * r[W]) / r[P_L];
    r[DER_W] = (r[P_K] * r[I] - r[P_BM] * r[W] - r[TAU_L] / r[P_RATIO]) / r[P_JM];
    r[DER_PHI] = r[W];
    r[THETA_M] = r[PHI]; r[W_M] = r[W]; r[I_A] = r[I]; r[TAU_M] = r[P_K] * r[I];
    return 0;
}

void model_zero_crossings(ModelData *m, double *z)
{
    z[0] = m->time - m->r[STEP_T0];
    z[1] = m->time - m->r[LOAD_T0];
}

int model_initialize(ModelData *m)
{
    double *r = m->r;
    r[W_NOLOAD] = r[P_K] * r[STEP_V] / (r[P_R] * r[P_BM] + r[P_K] * r[P_K]);
    m->rel[0] = rel(m, 0);
    m->rel[1] = rel(m, 1);
    if (model_eval(m)) return 1;
    memcpy(m->pre, m->r, NVARS * sizeof(double));
    return 0;
}

int model_event_update(ModelData *m, int *again, int *terminate, double *next_time)
{
    double t1 = m->r[STEP_T0], t2 = m->r[LOAD_T0], nt = 1e300;
    memcpy(m->pre, m->r, NVARS * sizeof(double));
    m->rel_pre[0] = m->rel[0];
    m->rel_pre[1] = m->rel[1];
    m->rel[0] = rel(m, 0);
    m->rel[1] = rel(m, 1);
    if (model_eval(m)) return 1;
    *again = m->rel[0] != m->rel_pre[0] || m->rel[1] != m->rel_pre[1];
    *terminate = 0;
    if (m->time < t1) nt = t1;
    if (m->time < t2 && t2 < nt) nt = t2;
    *next_time = nt;
    return 0;
}
