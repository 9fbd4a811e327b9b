/*
 * Hand-written test model implementing model_interface.h: DC motor
 *   L di/dt = V - R i - Kb w,  Jm dw/dt = Km i - Bm w - tauL,  dtheta/dt = w
 * with tauL = if time >= t_step then tau_step else 0.  The relation is a
 * time event (next_time) and also has a zero-crossing function.
 */
#include <string.h>
#include "model_interface.h"

enum { I, W, THETA, DER_I, DER_W, DER_THETA, TAUL, V, R, L, KB, KM, JM, BM,
       TAU_STEP, T_STEP, SPEED, NVARS };

const size_t model_n_vars = NVARS;
const size_t model_n_states = 3;
const size_t model_n_relations = 1;
const size_t model_n_samples = 0;
const unsigned int model_state_vr[] = { I, W, THETA };
const unsigned int model_deriv_vr[] = { DER_I, DER_W, DER_THETA };
const char *model_guid = "{6a0d3c1e-0b7e-4d55-9a61-dcm0t0r00001}";
const char *model_identifier = "DCMotor";
const double model_default_tolerance = 1e-6;

void model_set_start_values(ModelData *m)
{
    double *r = m->r;
    r[I] = 0.0; r[W] = 0.0; r[THETA] = 0.0;
    r[V] = 1.0; r[R] = 3.5; r[L] = 1.3e-3; r[KB] = 0.047; r[KM] = 0.047;
    r[JM] = 3.3e-6; r[BM] = 1e-4; r[TAU_STEP] = 0.01; r[T_STEP] = 0.5;
}

static int rel_step(ModelData *m) { return m->time >= m->r[T_STEP]; }

int model_eval(ModelData *m)
{
    double *r = m->r;
    int on = (m->initializing || m->event_mode) ? rel_step(m) : m->rel[0];
    r[TAUL] = on ? r[TAU_STEP] : 0.0;
    r[DER_I] = (r[V] - r[R] * r[I] - r[KB] * r[W]) / r[L];
    r[DER_W] = (r[KM] * r[I] - r[BM] * r[W] - r[TAUL]) / r[JM];
    r[DER_THETA] = r[W];
    r[SPEED] = r[W];
    return 0;
}

void model_zero_crossings(ModelData *m, double *z)
{
    z[0] = m->time - m->r[T_STEP];
}

int model_initialize(ModelData *m)
{
    m->rel[0] = rel_step(m);
    if (model_eval(m)) return 1;
    memcpy(m->pre, m->r, NVARS * sizeof(double));
    return 0;
}

int model_event_update(ModelData *m, int *again, int *terminate, double *next_time)
{
    memcpy(m->pre, m->r, NVARS * sizeof(double));
    m->rel_pre[0] = m->rel[0];
    m->rel[0] = rel_step(m);
    if (model_eval(m)) return 1;
    *again = m->rel[0] != m->rel_pre[0];
    *terminate = 0;
    *next_time = m->time < m->r[T_STEP] ? m->r[T_STEP] : 1e300;
    return 0;
}
