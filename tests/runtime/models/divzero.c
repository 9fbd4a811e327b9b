/*
 * Hand-written test model that fails: der(x) = -1 from x = 1 and
 * y = 1/x, reported as an error once x reaches zero (t = 1).
 */
#include <stdio.h>
#include <string.h>
#include "model_interface.h"

enum { X, DER_X, Y, NVARS };

const size_t model_n_vars = NVARS;
const size_t model_n_states = 1;
const size_t model_n_relations = 0;
const size_t model_n_samples = 0;
const unsigned int model_state_vr[] = { X };
const unsigned int model_deriv_vr[] = { DER_X };
const char *model_guid = "{d1v0d1v0-0000-4000-8000-000000000000}";
const char *model_identifier = "DivZero";
const double model_default_tolerance = 1e-6;

void model_set_start_values(ModelData *m) { m->r[X] = 1.0; }

int model_eval(ModelData *m)
{
    double x = m->r[X];
    m->r[DER_X] = -1.0;
    if (x <= 1e-12) {
        snprintf(m->error, sizeof m->error, "division by zero in y = 1/x (x = %g)", x);
        return 1;
    }
    m->r[Y] = 1.0 / x;
    return 0;
}

void model_zero_crossings(ModelData *m, double *z) { (void)m; (void)z; }

int model_initialize(ModelData *m)
{
    if (model_eval(m)) return 1;
    memcpy(m->pre, m->r, NVARS * sizeof(double));
    return 0;
}

int model_event_update(ModelData *m, int *again, int *terminate, double *next_time)
{
    memcpy(m->pre, m->r, NVARS * sizeof(double));
    *again = 0;
    *terminate = 0;
    *next_time = 1e300;
    return model_eval(m);
}
