/*
 * The output loop of pyharness.cs_loop in C: for every communication point one
 * fmi2DoStep and one getter call per variable type, the values written into the
 * caller's NumPy buffers.  The FMU's functions come in as pointers (from the FMU's
 * own library, already loaded by fmpy), so this file depends on nothing but C.
 */
#include <stddef.h>

typedef int (*do_step_fn)(void *c, double t, double h, int no_set_prior);
typedef int (*get_fn)(void *c, const unsigned int *vr, size_t nvr, void *values);

/* Returns 0 when every point was reached; 1 when fmi2DoStep returned a status worse
 * than warning (in *status) after reaching points[*last]; 2 when getter *which did. */
int cs_loop_run(void *comp, do_step_fn do_step, const double *points, long n, int ntypes,
                get_fn const *getters, const unsigned int *const *vrs, const size_t *nvr,
                char *const *bases, const size_t *strides, long *last, int *status,
                int *which)
{
    for (long k = 1; k < n; k++) {
        int st = do_step(comp, points[k - 1], points[k] - points[k - 1], 1);
        if (st > 1) { *last = k - 1; *status = st; return 1; }
        for (int j = 0; j < ntypes; j++) {
            st = getters[j](comp, vrs[j], nvr[j], bases[j] + (size_t)k * strides[j]);
            if (st > 1) { *last = k - 1; *status = st; *which = j; return 2; }
        }
    }
    *last = n - 1;
    return 0;
}
