/*
 * Hand-written test model: a sample clock.
 *   when sample(period, period) then count = pre(count) + 1;  der(x) = count
 *   when stop_count > 0 and count >= stop_count then terminate()
 */
#include <math.h>
#include <string.h>
#include "model_interface.h"

enum { X, DER_X, COUNT, PERIOD, STOP_COUNT, NVARS };

const size_t model_n_vars = NVARS;
const size_t model_n_states = 1;
const size_t model_n_relations = 0;
const size_t model_n_samples = 1;
const unsigned int model_state_vr[] = { X };
const unsigned int model_deriv_vr[] = { DER_X };
const char *model_guid = "{c0a7e500-1111-4222-8333-5a3p1ec10c00}";
const char *model_identifier = "SampleCounter";
const double model_default_tolerance = 1e-6;

void model_set_start_values(ModelData *m)
{
    m->r[X] = 0.0; m->r[COUNT] = 0; m->r[PERIOD] = 0.1; m->r[STOP_COUNT] = 0;
}

int model_eval(ModelData *m)
{
    m->r[DER_X] = m->r[COUNT];
    return 0;
}

void model_zero_crossings(ModelData *m, double *z) { (void)m; (void)z; }

int model_initialize(ModelData *m)
{
    if (!(m->r[PERIOD] > 0.0)) {
        strcpy(m->error, "period must be positive");
        return 1;
    }
    m->sample_next[0] = m->r[PERIOD];
    model_eval(m);
    memcpy(m->pre, m->r, NVARS * sizeof(double));
    return 0;
}

int model_event_update(ModelData *m, int *again, int *terminate, double *next_time)
{
    double *r = m->r, p = r[PERIOD];
    memcpy(m->pre, r, NVARS * sizeof(double));
    *again = 0;
    if (m->time >= m->sample_next[0] - 1e-9 * p) {
        r[COUNT] = m->pre[COUNT] + 1;
        /* next tick from its index, so rounding does not accumulate */
        double k = floor(m->sample_next[0] / p + 0.5);
        m->sample_next[0] = (k + 1.0) * p;
        *again = 1;
    }
    model_eval(m);
    *terminate = r[STOP_COUNT] > 0 && r[COUNT] >= r[STOP_COUNT];
    *next_time = m->sample_next[0];
    return 0;
}
