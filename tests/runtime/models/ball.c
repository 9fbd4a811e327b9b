/*
 * Hand-written test model: bouncing ball, a state event with a velocity
 * reset.  when h <= 0 then reinit(v, -e*pre(v)); n = pre(n)+1; tb = time.
 */
#include <string.h>
#include "model_interface.h"

enum { H, V, DER_H, DER_V, G, E, NB, TB, NVARS };

const size_t model_n_vars = NVARS;
const size_t model_n_states = 2;
const size_t model_n_relations = 1;
const size_t model_n_samples = 0;
const unsigned int model_state_vr[] = { H, V };
const unsigned int model_deriv_vr[] = { DER_H, DER_V };
const char *model_guid = "{0b1c2d3e-4f50-4a6b-8c7d-ba11ba11ba11}";
const char *model_identifier = "BouncingBall";
const double model_default_tolerance = 1e-6;

void model_set_start_values(ModelData *m)
{
    double *r = m->r;
    r[H] = 1.0; r[V] = 0.0; r[G] = 9.81; r[E] = 0.8; r[NB] = 0; r[TB] = 0.0;
}

int model_eval(ModelData *m)
{
    m->r[DER_H] = m->r[V];
    m->r[DER_V] = -m->r[G];
    return 0;
}

void model_zero_crossings(ModelData *m, double *z)
{
    z[0] = m->r[H];
}

int model_initialize(ModelData *m)
{
    m->rel[0] = m->r[H] <= 0.0;
    model_eval(m);
    memcpy(m->pre, m->r, NVARS * sizeof(double));
    return 0;
}

int model_event_update(ModelData *m, int *again, int *terminate, double *next_time)
{
    double *r = m->r;
    memcpy(m->pre, r, NVARS * sizeof(double));
    m->rel_pre[0] = m->rel[0];
    m->rel[0] = r[H] <= 0.0;
    *again = 0;
    if (m->rel[0] && !m->rel_pre[0]) {
        r[V] = -r[E] * m->pre[V];
        r[NB] = m->pre[NB] + 1;
        r[TB] = m->time;
        *again = 1;
    }
    model_eval(m);
    *terminate = 0;
    *next_time = 1e300;
    return 0;
}
