/*
 * Co-Simulation solver: RODAS4 (Hairer & Wanner), a six-stage Rosenbrock
 * method of order 4 with an embedded order-3 solution, L-stable and stiffly
 * accurate, so the error estimate stays meaningful on stiff components such
 * as the motor's electrical pole (about -2.5e3 1/s).  One LU of
 * (1/(gamma h)) I - J per step and a finite-difference Jacobian; the
 * method's continuous extension locates state events.
 *
 * Error control: per state e_i = |k6_i| weighted by
 * sc_i = atol + rtol * max(|y_i|, |ynew_i|) with atol = rtol * nominal and
 * nominal = 1 (the interface has no nominals).  A step is accepted when
 * max_i e_i / sc_i <= 1; the next step is h * min(4, max(0.2, 0.9 err^-1/4)).
 *
 * Event indicators: an indicator that has varied is also evaluated on the
 * continuous extension at s = 1/4, 1/2, 3/4 of every step, and the first
 * sign change among the five samples is located.  Two crossings can still
 * hide between two samples of equal sign when the indicator bends back
 * across zero there; with d = h/4 and D the largest second (plus third)
 * difference of the samples (D ~ |z''| d^2), |z| between two samples a, b
 * of equal sign is at least a (1-s) + b s - (D/kappa)/2 s (1-s) (kappa = 1/4,
 * a safety margin for the curvature estimate).  A step where that bound
 * dips below -zt, zt = rtol (1 + max |z|) being the indicator resolution,
 * is rejected and retried shorter, and the curvature |z''| ~ 16 D / h^2
 * caps the next step at sqrt(128 kappa max(|z|, zt) / |z''|).
 * So grazing crossings deeper than about zt are found, also in models
 * without continuous states, where the step would otherwise span the whole
 * communication interval.
 */
#include <math.h>
#include <float.h>
#include <stdio.h>
#include <string.h>
#include <stddef.h>
#include <stdlib.h>
#include "integrator.h"

#define RT_EVENT_ITER_MAX 100
#define RT_LOCATE_ITER_MAX 200
/* a model that needs more steps than this in one communication step is ill-posed
 * or far stiffer than its tolerance allows: fail (with the time reached) rather
 * than appear to hang */
#define RT_MAX_STEPS_PER_CALL 100000L
/* indicator resolution: safety factor of the curvature test (see the top) */
#define RT_ZKAPPA 0.25

/* RODAS4 (Hairer & Wanner, Solving ODEs II, section IV.7): six stages,
 * order 4 with an embedded order-3 solution, L-stable and stiffly accurate,
 * in the transformed form
 *   (1/(gamma h) I - J) k_i = f(t + c_i h, y + sum_j a_ij k_j)
 *                              + sum_j (C_ij / h) k_j + d_i h df/dt,
 * y_new = y + sum_j a_6j k_j + k6 ... (the last two stages end at t + h);
 * the error estimate is k6 itself. */
#define NSTAGE 6
static const double RG = 0.25;
static const double RA[NSTAGE][NSTAGE] = {
    {0, 0, 0, 0, 0, 0},
    {1.544000000000000, 0, 0, 0, 0, 0},
    {0.9466785280815826, 0.2557011698983284, 0, 0, 0, 0},
    {3.314825187068521, 2.896124015972201, 0.9986419139977817, 0, 0, 0},
    {1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950, 0, 0},
    {1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950, 1, 0}};
static const double RC[NSTAGE][NSTAGE] = {
    {0, 0, 0, 0, 0, 0},
    {-5.668800000000000, 0, 0, 0, 0, 0},
    {-2.430093356833875, -0.2063599157091915, 0, 0, 0, 0},
    {-0.1073529058151375, -9.594562251023355, -20.47028614809616, 0, 0, 0},
    {7.496443313967647, -10.24680431464352, -33.99990352819905, 11.70890893206160, 0, 0},
    {8.083246795921522, -7.981132988064893, -31.52159432874371, 16.31930543123136,
     -6.058818238834054, 0}};
static const double RCT[NSTAGE] = {0, 0.386, 0.21, 0.63, 1, 1};
static const double RD[NSTAGE] = {0.25, -0.1043, 0.1035, -0.0362, 0, 0};
/* RODAS4's continuous extension (order 3) from the first five stages:
 *   y(s) = (1-s) y0 + s (y1 + (1-s) (kd1 + s kd2)),  kd_r = sum_j RH[r][j] k_j */
static const double RH[2][5] = {
    {10.12623508344586, -7.487995877610167, -34.80091861555747, -7.992771707568823,
     1.025137723295662},
    {-0.6762803392801253, 6.087714651680015, 16.43084320892478, 24.76722511418386,
     -6.594389125716872}};

int rt_integrator_init(RtIntegrator *it, size_t n, size_t nz, double rtol,
                       rt_alloc_fn alloc)
{
    memset(it, 0, sizeof *it);
    it->n = n;
    it->nz = nz;
    rt_integrator_set_tolerance(it, rtol);
    it->next_time = 1e300;
    it->t_stop = 1e300;
    /* PYHARNESS_RT_SOLVER=legacy: a restart after every event, also one that left
     * the continuous part unchanged (the solver before; side-by-side benchmarks) */
    const char *mode = getenv("PYHARNESS_RT_SOLVER");
    it->legacy = mode != NULL && strcmp(mode, "legacy") == 0;
    /* PYHARNESS_RT_SOLVER=land: every step ends on the next time event (the solver
     * before steps passed quiet time events) */
    it->step_over = !it->legacy && !(mode != NULL && strcmp(mode, "land") == 0);

    size_t nd = (22 + NSTAGE) * n + 10 * nz + 2 * n * n + 2;
    it->nblock = nd;
    it->block = (double *)alloc(nd, sizeof(double));
    it->piv = (int *)alloc(n + 1, sizeof(int));
    it->zvar = (int *)alloc(nz + 1, sizeof(int));
    if (!it->block || !it->piv || !it->zvar) return 1;
    memset(it->block, 0, nd * sizeof(double));
    memset(it->zvar, 0, (nz + 1) * sizeof(int));

    double *p = it->block;
    it->y = p;    p += n;  it->ynew = p; p += n;
    it->f0 = p;   p += n;  it->f1 = p;   p += n;  it->f2 = p;  p += n;
    it->k1 = p;   p += n;  it->k2 = p;   p += n;  it->k3 = p;  p += n;  it->k4 = p; p += n;
    it->yprev = p; p += n; it->fprev = p; p += n;
    it->yev = p;  p += n;
    it->kst = p; p += NSTAGE * n;
    it->dfdt = p; p += n;  it->ytmp = p; p += n;  it->ftmp = p; p += n;
    it->yhi = p;  p += n;  it->ymid = p; p += n;
    it->J = p;    p += n * n;
    it->W = p;    p += n * n;
    it->za = p;   p += nz; it->zb = p;   p += nz;
    it->zlo = p;  p += nz; it->zhi = p;  p += nz; it->zmid = p; p += nz;
    it->zs = p;   p += 3 * nz;
    it->zref = p; p += nz; it->zcurv = p; p += nz;
    return 0;
}

void rt_integrator_free(RtIntegrator *it, rt_free_fn dealloc)
{
    if (it->block) dealloc(it->block);
    if (it->piv) dealloc(it->piv);
    if (it->zvar) dealloc(it->zvar);
    it->block = NULL;
    it->piv = NULL;
    it->zvar = NULL;
}

size_t rt_integrator_state_size(const RtIntegrator *it)
{
    if (!it->block) return 0;
    return sizeof *it + it->nblock * sizeof(double) + (it->n + 1 + it->nz + 1) * sizeof(int);
}

void rt_integrator_state_write(const RtIntegrator *it, unsigned char **p)
{
    if (!it->block) return;
    memcpy(*p, it, sizeof *it);                       *p += sizeof *it;
    memcpy(*p, it->block, it->nblock * sizeof(double)); *p += it->nblock * sizeof(double);
    memcpy(*p, it->piv, (it->n + 1) * sizeof(int));   *p += (it->n + 1) * sizeof(int);
    memcpy(*p, it->zvar, (it->nz + 1) * sizeof(int)); *p += (it->nz + 1) * sizeof(int);
}

void rt_integrator_state_read(RtIntegrator *it, const unsigned char **p)
{
    if (!it->block) return;
    RtIntegrator saved;
    memcpy(&saved, *p, sizeof saved);                 *p += sizeof saved;
    /* the scalars come from the state; the storage stays this integrator's, and the
     * pointers into it keep their offsets from its start */
    double *block = it->block;
    int *piv = it->piv, *zvar = it->zvar;
    double **ptrs[] = {&it->y, &it->ynew, &it->f0, &it->f1, &it->f2, &it->k1, &it->k2,
                       &it->k3, &it->k4, &it->kst, &it->dfdt, &it->ytmp, &it->ftmp,
                       &it->yprev, &it->fprev, &it->yev, &it->J, &it->W, &it->za, &it->zb,
                       &it->zlo, &it->zhi, &it->zmid, &it->yhi, &it->ymid, &it->zs,
                       &it->zref, &it->zcurv};
    size_t nptr = sizeof ptrs / sizeof ptrs[0];
    ptrdiff_t off[sizeof ptrs / sizeof ptrs[0]];
    for (size_t i = 0; i < nptr; i++) off[i] = *ptrs[i] - block;
    *it = saved;
    it->block = block;
    it->piv = piv;
    it->zvar = zvar;
    for (size_t i = 0; i < nptr; i++) *ptrs[i] = block + off[i];
    memcpy(it->block, *p, it->nblock * sizeof(double)); *p += it->nblock * sizeof(double);
    memcpy(it->piv, *p, (it->n + 1) * sizeof(int));   *p += (it->n + 1) * sizeof(int);
    memcpy(it->zvar, *p, (it->nz + 1) * sizeof(int)); *p += (it->nz + 1) * sizeof(int);
}

void rt_integrator_set_tolerance(RtIntegrator *it, double rtol)
{
    if (!(rtol > 0.0) || !isfinite(rtol)) rtol = 1e-6;
    if (rtol < 1e-12) rtol = 1e-12;   /* below this the finite-difference Jacobian limits accuracy */
    it->rtol = rtol;
    it->atol = rtol * 1.0;            /* rtol * max(1, |nominal|), nominal = 1 */
}

void rt_integrator_restart(RtIntegrator *it)
{
    it->h = 0.0;
    it->h_scale = 0.0;
    it->ahead = 0;
    it->ev_pending = 0;
    it->jac_valid = 0;
}

int rt_event_iteration(ModelData *m, int *terminate, double *next_time,
                       char *msg, size_t msg_len)
{
    *terminate = 0;
    *next_time = 1e300;
    for (int k = 0; k < RT_EVENT_ITER_MAX; k++) {
        int again = 0, term = 0;
        double nt = 1e300;
        m->event_mode = 1;
        int rc = model_event_update(m, &again, &term, &nt);
        m->event_mode = 0;
        if (rc) {
            snprintf(msg, msg_len, "event update failed at t = %.17g: %s",
                     m->time, m->error);
            return 1;
        }
        if (term) { *terminate = 1; return 0; }
        if (!again) {
            if (nt <= m->time) {
                snprintf(msg, msg_len, "model reported next time event %.17g, "
                         "not after the current time %.17g", nt, m->time);
                return 1;
            }
            *next_time = nt;
            return 0;
        }
    }
    snprintf(msg, msg_len, "event iteration did not converge after %d "
             "iterations at t = %.17g", RT_EVENT_ITER_MAX, m->time);
    return 1;
}

/* ---- helpers -------------------------------------------------------- */

static void put_states(ModelData *m, size_t n, const double *y)
{
    for (size_t i = 0; i < n; i++) m->r[model_state_vr[i]] = y[i];
}

static void get_states(const ModelData *m, size_t n, double *y)
{
    for (size_t i = 0; i < n; i++) y[i] = m->r[model_state_vr[i]];
}

/* f = der(x) at (t, y); leaves m->r consistent with (t, y). */
static int rhs(RtIntegrator *it, ModelData *m, double t, const double *y,
               double *f)
{
    m->time = t;
    put_states(m, it->n, y);
    it->n_rhs++;
    if (model_eval(m)) {
        snprintf(it->msg, sizeof it->msg,
                 "model evaluation failed at t = %.17g: %s", t, m->error);
        return 1;
    }
    for (size_t i = 0; i < it->n; i++) f[i] = m->r[model_deriv_vr[i]];
    return 0;
}

/* Domain of an event indicator as FMI defines it (z > 0 or not); zero
 * belongs to z <= 0, also at the start of a step: an indicator left exactly
 * at zero by an event (a hand-written h <= 0 without hysteresis) that then
 * becomes positive has changed its relation's value, which is an event. */
static int crossed(double zl, double zr)
{
    return (zl > 0.0) != (zr > 0.0);
}

static int any_crossed(size_t nz, const double *zl, const double *zr)
{
    for (size_t i = 0; i < nz; i++)
        if (crossed(zl[i], zr[i])) return 1;
    return 0;
}

/* Remember which indicators ever change: one that has kept its first value
 * at every evaluation (a time-event relation's constant 1.0) is not sampled
 * inside the steps. */
static void note_indicators(RtIntegrator *it, const double *z)
{
    if (!it->zref_set) {
        memcpy(it->zref, z, it->nz * sizeof(double));
        it->zref_set = 1;
        return;
    }
    for (size_t i = 0; i < it->nz; i++)
        if (z[i] != it->zref[i]) it->zvar[i] = 1;
}

static int any_varying(const RtIntegrator *it)
{
    for (size_t i = 0; i < it->nz; i++)
        if (it->zvar[i]) return 1;
    return 0;
}

/* Forward-difference Jacobian J = df/dy and time derivative df/dt at (t, y). */
static int jacobian(RtIntegrator *it, ModelData *m, double t, const double *y,
                    const double *f0)
{
    size_t n = it->n;
    double sq = sqrt(DBL_EPSILON);
    memcpy(it->ytmp, y, n * sizeof(double));
    for (size_t j = 0; j < n; j++) {
        double d = sq * fmax(fabs(y[j]), it->atol / it->rtol);
        it->ytmp[j] = y[j] + d;
        d = it->ytmp[j] - y[j];
        if (rhs(it, m, t, it->ytmp, it->ftmp)) {
            /* the model may be undefined just past y (a domain limit, an
             * algebraic block without solution): difference backwards */
            it->ytmp[j] = y[j] - d;
            d = it->ytmp[j] - y[j];
            if (rhs(it, m, t, it->ytmp, it->ftmp)) return 1;
        }
        for (size_t i = 0; i < n; i++) it->J[i * n + j] = (it->ftmp[i] - f0[i]) / d;
        it->ytmp[j] = y[j];
    }
    double dt = sq * fmax(fabs(t), 1.0);
    double t1 = t + dt;
    dt = t1 - t;
    if (rhs(it, m, t1, y, it->ftmp)) {
        t1 = t - dt;
        dt = t1 - t;
        if (rhs(it, m, t1, y, it->ftmp)) return 1;
    }
    for (size_t i = 0; i < n; i++) it->dfdt[i] = (it->ftmp[i] - f0[i]) / dt;
    it->n_jac++;
    return 0;
}

/* Starting step: h ~ 0.8 rtol^(1/3) / |f/y| (cautious; the controller grows it). */
static double initial_step(const RtIntegrator *it, const double *y,
                           const double *f, double span)
{
    double thr = it->atol / it->rtol, rh = 0.0;
    for (size_t i = 0; i < it->n; i++) {
        double r = fabs(f[i]) / fmax(fabs(y[i]), thr);
        if (r > rh) rh = r;
    }
    rh = rh / 0.8 / cbrt(it->rtol);
    double h = span;
    if (h * rh > 1.0) h = 1.0 / rh;
    return h;
}

/* RODAS4's continuous extension of the step [t, t + h] from y0 to y1, the
 * stages being in kst, at tau; exact at both ends. */
static void dense(const RtIntegrator *it, const double *y0, const double *y1,
                  double t, double h, double tau, double *yout)
{
    size_t n = it->n;
    double s = (tau - t) / h;
    for (size_t i = 0; i < n; i++) {
        double kd1 = 0.0, kd2 = 0.0;
        for (int j = 0; j < 5; j++) {
            kd1 += RH[0][j] * it->kst[(size_t)j * n + i];
            kd2 += RH[1][j] * it->kst[(size_t)j * n + i];
        }
        yout[i] = (1.0 - s) * y0[i] + s * (y1[i] + (1.0 - s) * (kd1 + s * kd2));
    }
}

/* Locate the first zero crossing in the bracket (tlo, thi] of the step
 * [t, t + h] (it->y -> it->ynew) by Illinois-modified regula falsi on the
 * continuous extension (the scheme CVODE uses).  On entry zlo, zhi hold
 * the indicators at the bracket ends and yhi the states at thi.  On return
 * *tev is just past the crossing and it->yhi holds the states there. */
static int locate_event(RtIntegrator *it, ModelData *m, double t, double h,
                        double tlo, double thi, double *tev)
{
    size_t nz = it->nz, n = it->n;
    double ttol = 100.0 * DBL_EPSILON * (fabs(thi) + fabs(h));

    double alpha = 1.0;
    int side = 0, sideprev = -1;
    for (int iter = 0; iter < RT_LOCATE_ITER_MAX && thi - tlo > ttol; iter++) {
        if (sideprev == side) alpha = (side == 2) ? alpha * 2.0 : alpha * 0.5;
        else alpha = 1.0;

        /* earliest secant estimate among the indicators that changed */
        double best = -1.0;
        size_t imax = 0;
        for (size_t i = 0; i < nz; i++) {
            if (!crossed(it->zlo[i], it->zhi[i])) continue;
            double den = it->zhi[i] - alpha * it->zlo[i];
            double frac = den != 0.0 ? fabs(it->zhi[i] / den) : 0.5;
            if (frac > best) { best = frac; imax = i; }
        }
        if (best < 0.0) break;
        double den = it->zhi[imax] - alpha * it->zlo[imax];
        double tmid = den != 0.0
            ? thi - (thi - tlo) * it->zhi[imax] / den
            : 0.5 * (tlo + thi);
        if (!(tmid > tlo && tmid < thi)) tmid = 0.5 * (tlo + thi);

        /* keep the trial point away from the bracket ends */
        if (tmid - tlo < 0.5 * ttol) {
            double fi = (thi - tlo) / ttol;
            tmid = tlo + ((fi > 5.0) ? 0.1 : 0.5 / fi) * (thi - tlo);
        }
        if (thi - tmid < 0.5 * ttol) {
            double fi = (thi - tlo) / ttol;
            tmid = thi - ((fi > 5.0) ? 0.1 : 0.5 / fi) * (thi - tlo);
        }

        dense(it, it->y, it->ynew, t, h, tmid, it->ymid);
        if (rhs(it, m, tmid, it->ymid, it->ftmp)) return 1;
        model_zero_crossings(m, it->zmid);

        sideprev = side;
        if (any_crossed(nz, it->zlo, it->zmid)) {
            thi = tmid;
            memcpy(it->zhi, it->zmid, nz * sizeof(double));
            memcpy(it->yhi, it->ymid, n * sizeof(double));
            side = 1;
        } else {
            tlo = tmid;
            memcpy(it->zlo, it->zmid, nz * sizeof(double));
            side = 2;
        }
    }
    *tev = thi;
    return 0;
}

/* The indicators of an accepted step [t, t + h]: samples S[k] at s = k/4
 * (za, the three interior samples zs, zb).  *kfirst <- the first
 * sub-interval k holding a sign change (4 if none).  Returns 1 if an
 * indicator may cross twice unseen before or inside that sub-interval (see
 * the top of the file), with the step reduction in *fac; refreshes the
 * curvature estimates zcurv. */
static int check_indicators(RtIntegrator *it, double h, int *kfirst, double *fac)
{
    size_t nz = it->nz;
    const double *S[5] = {it->za, it->zs, it->zs + nz, it->zs + 2 * nz, it->zb};
    int kf = 4;
    for (size_t i = 0; i < nz; i++)
        for (int k = 0; k < kf; k++)
            if (crossed(S[k][i], S[k + 1][i])) { kf = k; break; }
    *kfirst = kf;

    double f = 1.0;
    int reject = 0;
    for (size_t i = 0; i < nz; i++) {
        if (!it->zvar[i]) continue;
        double z[5], zmax = 0.0;
        for (int k = 0; k < 5; k++) {
            z[k] = S[k][i];
            zmax = fmax(zmax, fabs(z[k]));
        }
        double d2 = 0.0;
        for (int k = 1; k < 4; k++) d2 = fmax(d2, fabs(z[k - 1] - 2.0 * z[k] + z[k + 1]));
        double d3 = fmax(fabs(z[3] - 3.0 * z[2] + 3.0 * z[1] - z[0]),
                         fabs(z[4] - 3.0 * z[3] + 3.0 * z[2] - z[1]));
        double D = d2 + d3;
        if (!isfinite(D)) continue;
        it->zcurv[i] = 16.0 * D / (h * h);
        double zt = it->rtol * (1.0 + zmax);
        double De = D / RT_ZKAPPA;          /* curvature bound with a safety margin */
        if (De / 8.0 <= zt) continue;       /* no dip deeper than the resolution */
        for (int k = 0; k <= kf && k < 4; k++) {
            if (crossed(z[k], z[k + 1])) continue;
            /* |z| between the samples is at least the chord minus the curvature
             * term, a (1-s) + b s - De/2 s (1-s); it dips below -zt only near a
             * sample that is small compared with the curvature */
            double a = fabs(z[k]), b = fabs(z[k + 1]);
            double sm = 0.5 - (b - a) / De;
            if (!(sm > 0.0 && sm < 1.0)) continue;
            double gmin = a + (b - a) * sm - 0.5 * De * sm * (1.0 - sm);
            if (gmin < -zt) {
                reject = 1;
                double mk = fmin(a, b);
                f = fmin(f, 0.9 * sqrt(fmax(mk, zt) / (De / 8.0)));
            }
        }
    }
    *fac = fmin(0.7, fmax(0.1, f));
    return reject;
}

/* Largest step from the current indicator values za and the last curvature
 * estimates that keeps every varying indicator resolved (see the top). */
static double indicator_cap(const RtIntegrator *it)
{
    double hz = HUGE_VAL;
    for (size_t i = 0; i < it->nz; i++) {
        if (!it->zvar[i] || !(it->zcurv[i] > 0.0)) continue;
        double za = fabs(it->za[i]);
        double zt = it->rtol * (1.0 + za);
        double hi = 0.8 * sqrt(128.0 * RT_ZKAPPA * fmax(za, zt) / it->zcurv[i]);
        if (hi < hz) hz = hi;
    }
    return hz;
}

/* A NaN indicator would silently count as z <= 0: treat it as a failed
 * evaluation (the step is retried shorter, then the failure is reported). */
static int indicators_finite(RtIntegrator *it, const double *z, double t)
{
    for (size_t i = 0; i < it->nz; i++) {
        if (!isfinite(z[i])) {
            snprintf(it->msg, sizeof it->msg,
                     "event indicator %u is not finite at t = %.17g", (unsigned)i, t);
            return 0;
        }
    }
    return 1;
}

/* Evaluate the varying indicators at s = 1/4, 1/2, 3/4 of the step on the
 * continuous extension (r is left at the last sample).  Returns 1 if the
 * model cannot be evaluated there (it->msg). */
static int sample_indicators(RtIntegrator *it, ModelData *m, double t, double h)
{
    for (int j = 1; j <= 3; j++) {
        double tj = t + 0.25 * j * h;
        dense(it, it->y, it->ynew, t, h, tj, it->ymid);
        if (rhs(it, m, tj, it->ymid, it->ftmp)) return 1;
        double *zj = it->zs + (size_t)(j - 1) * it->nz;
        model_zero_crossings(m, zj);
        if (!indicators_finite(it, zj, tj)) return 1;
        note_indicators(it, zj);
    }
    return 0;
}

/* After an event: take the states the event iteration left in r, refresh
 * f0 and the indicator baseline, forget the step history. */
static int restart_after_event(RtIntegrator *it, ModelData *m, double t)
{
    get_states(m, it->n, it->y);
    if (rhs(it, m, t, it->y, it->f0)) return 1;
    model_zero_crossings(m, it->za);
    note_indicators(it, it->za);
    double h_before = it->h;
    rt_integrator_restart(it);
    it->h_scale = h_before;
    return 0;
}

/* Restart at t from the state y, derivative f and indicators z (consistent in r):
 * the solution past t is discarded, the step-size history forgotten. */
static void restart_at(RtIntegrator *it, double t, const double *y, const double *f,
                       const double *z)
{
    if (it->y != y) memcpy(it->y, y, it->n * sizeof(double));
    if (it->f0 != f) memcpy(it->f0, f, it->n * sizeof(double));
    if (it->nz > 0 && it->za != z) memcpy(it->za, z, it->nz * sizeof(double));
    note_indicators(it, it->za);
    double h_before = it->h;
    rt_integrator_restart(it);
    it->h_scale = h_before;
    it->t_reached = t;
    it->last_quiet = 0;
}

/* The time events strictly inside the accepted step [t0, t1] (yprev -> y, the stages
 * in kst, f0 = f(t1, y), za = z(t1)) and not after t_upto, in order, each handled on
 * the step's continuous extension at its exact time te: the state there y(te), the
 * derivatives and indicators before the event iteration, the iteration, and the same
 * after it, and the step's end again under the discrete values the event left.  An
 * event that left all of them unchanged bit for bit was quiet and the step stands; the
 * first that changed one restarts the solution at te from the state the iteration left
 * (the rest of the step is discarded).
 * Returns 1 on failure (it->msg); *restarted and *t_new tell where the solution
 * continues; it->terminated if the model asked to stop (at m->time). */
static int pass_time_events(RtIntegrator *it, ModelData *m, double t0, double t1,
                            double t_upto, int *restarted, double *t_new)
{
    size_t n = it->n, nz = it->nz;
    size_t bn = n * sizeof(double), bz = nz * sizeof(double);
    *restarted = 0;
    *t_new = t1;
    while (it->next_time > t0 && it->next_time < t1 && it->next_time <= t_upto) {
        double te = it->next_time;
        dense(it, it->yprev, it->y, t0, t1 - t0, te, it->ymid);
        if (rhs(it, m, te, it->ymid, it->k3)) return 1;
        if (nz > 0) model_zero_crossings(m, it->zlo);
        it->n_time_events++;
        int term = 0;
        double nt;
        if (rt_event_iteration(m, &term, &nt, it->msg, sizeof it->msg)) return 1;
        if (term) {
            memcpy(it->y, it->ymid, bn);
            it->terminated = 1;
            it->t_reached = te;
            it->ahead = 0;
            return 0;
        }
        it->next_time = nt;
        get_states(m, n, it->yhi);
        if (rhs(it, m, te, it->yhi, it->k4)) return 1;
        if (nz > 0) model_zero_crossings(m, it->zhi);
        int changed = memcmp(it->yhi, it->ymid, bn) != 0 || memcmp(it->k4, it->k3, bn) != 0
                      || (nz > 0 && memcmp(it->zhi, it->zlo, bz) != 0);
        if (!changed) {
            /* the step's end under the discrete values this event left (before the
             * next event changes them again): a discrete value the derivatives read
             * only past te shows there */
            if (rhs(it, m, t1, it->y, it->ftmp)) return 1;
            if (nz > 0) model_zero_crossings(m, it->zmid);
            changed = memcmp(it->ftmp, it->f0, bn) != 0
                      || (nz > 0 && memcmp(it->zmid, it->za, bz) != 0);
            if (changed) {
                /* r back to te under the new discrete values */
                if (rhs(it, m, te, it->yhi, it->k4)) return 1;
                if (nz > 0) model_zero_crossings(m, it->zhi);
            }
        }
        if (changed) {
            restart_at(it, te, it->yhi, it->k4, it->zhi);
            *restarted = 1;
            *t_new = te;
            return 0;
        }
        it->n_quiet_events++;
        it->n_passed_events++;
        it->last_quiet = 1;
    }
    return 0;
}

static int handle_event(RtIntegrator *it, ModelData *m, double t)
{
    int term = 0;
    double nt;
    /* a time event a rounding error away is taken at its exact time (the model
     * would not report it as a future event any more, and a relation
     * time >= t0 evaluated just before t0 would not switch) */
    if (it->next_time > t && it->next_time - t <= RT_TIME_TOL(t)) t = it->next_time;
    m->time = t;
    put_states(m, it->n, it->y);
    if (model_eval(m)) {
        snprintf(it->msg, sizeof it->msg,
                 "model evaluation failed at t = %.17g: %s", t, m->error);
        return 1;
    }
    if (rt_event_iteration(m, &term, &nt, it->msg, sizeof it->msg)) return 1;
    if (term) { it->terminated = 1; it->t_reached = t; return 0; }
    it->next_time = nt;
    it->t_reached = t;
    return restart_after_event(it, m, t);
}

int rt_integrate(RtIntegrator *it, ModelData *m, double t_end)
{
    size_t n = it->n, nz = it->nz;
    int ni = (int)n;
    double t = m->time;
    it->terminated = 0;
    it->msg[0] = '\0';

    if (!(t_end >= t)) {
        snprintf(it->msg, sizeof it->msg,
                 "end time %.17g is before the current time %.17g", t_end, t);
        return 1;
    }

    int fresh = 1;      /* r holds the evaluation at (t, y) */
    long steps = 0;
    int n_near_events = 0;
    int land_next = 0;  /* the step that passed a time event met a state event: redo it */
    double t_last_event = -HUGE_VAL;
    if (it->ahead && it->ev_pending) {
        /* a state event located past the previous communication point */
        if (t_end < it->t_event) {
            /* this communication point also comes before it: the same interpolant */
            dense(it, it->yprev, it->y, it->t_prev, it->t_int - it->t_prev, t_end, it->ytmp);
            if (rhs(it, m, t_end, it->ytmp, it->ftmp)) return 1;
            it->t_reached = t_end;
            return 0;
        }
        it->ev_pending = 0;
        it->ahead = 0;
        t = it->t_event;
        memcpy(it->y, it->yev, n * sizeof(double));
        it->t_reached = t;
        it->n_state_events++;
        if (handle_event(it, m, t)) return 1;
        if (it->terminated) return 0;
        t = m->time;
    } else if (it->ahead) {
        /* the last step already passed the previous communication point */
        t = it->t_int;
        fresh = 0;
        if (it->next_time > it->t_prev && it->next_time < t) {
            /* time events that step passed after the previous communication point:
             * those up to this one now (one within rounding of it is the end point) */
            if (fabs(it->next_time - t_end) <= RT_TIME_TOL(t_end)) t_end = it->next_time;
            int restarted;
            if (pass_time_events(it, m, it->t_prev, t, t_end, &restarted, &t)) return 1;
            if (it->terminated) { m->time = it->t_reached; return 0; }
        }
    } else {
        it->t_reached = t;
        get_states(m, n, it->y);
        if (rhs(it, m, t, it->y, it->f0)) return 1;
        model_zero_crossings(m, it->za);
        note_indicators(it, it->za);
    }
    it->ahead = 0;

    for (;;) {
        /* a time event within rounding of the end point is the end point: the
         * event is handled in this call, at its exact time, whether the
         * importer's time grid lands just before or just after it */
        if (it->next_time != t_end && fabs(it->next_time - t_end) <= RT_TIME_TOL(t_end)
            && it->next_time >= t)
            t_end = it->next_time;
        if (t > t_end) break;             /* deliver t_end before anything after it */
        if (it->next_time <= t + RT_TIME_TOL(t)) {
            /* time events a rounding error apart, without end: the model is ill-posed */
            if (t > t_last_event + RT_TIME_TOL(t)) n_near_events = 0;
            t_last_event = t;
            if (++n_near_events > RT_EVENT_ITER_MAX) {
                snprintf(it->msg, sizeof it->msg,
                         "more than %d time events within %.3g s at t = %.17g",
                         RT_EVENT_ITER_MAX, RT_TIME_TOL(t), t);
                return 1;
            }
            it->n_time_events++;
            /* the solution and its derivative just before the event (f0 is f(t, y)
             * unless a gap below time resolution was skipped: then the comparison
             * below fails and the solver restarts, as after any event) */
            double h_keep = it->h, t_keep = t;
            memcpy(it->k1, it->y, n * sizeof(double));
            memcpy(it->k2, it->f0, n * sizeof(double));
            if (handle_event(it, m, t)) return 1;   /* at next_time if just ahead */
            if (it->terminated) return 0;
            t = m->time;
            fresh = 1;
            if (!it->legacy && t == t_keep && h_keep > 0.0
                && memcmp(it->k1, it->y, n * sizeof(double)) == 0
                && memcmp(it->k2, it->f0, n * sizeof(double)) == 0) {
                /* the event changed only discrete variables the continuous part does
                 * not see here (the same states, the same derivatives, bit for bit):
                 * the step-size history stays */
                it->h = h_keep;
                it->h_scale = 0.0;
                it->n_quiet_events++;
                it->last_quiet = 1;
            } else {
                it->last_quiet = 0;
            }
            continue;                     /* the next time event may be near t_end */
        }
        if (t >= t_end) break;
        /* steps may run past t_end (dense output) but never past the stop time */
        double t_clip = it->t_stop > t_end ? it->t_stop : t_end;

        /* after a quiet time event a step may pass the next ones (pass_time_events
         * handles them on its continuous extension); else it ends on the next */
        int over = it->step_over && it->last_quiet && !land_next;
        double target = (over || t_clip < it->next_time) ? t_clip : it->next_time;
        double tiny = 64.0 * DBL_EPSILON * fmax(fabs(t), 1.0);
        if (target - t <= tiny) {
            /* gap below time resolution (rounded communication points); no step
             * was taken, so do not pass t_end (the dense output needs a step) */
            t = target < t_end ? target : t_end;
            it->t_reached = t;
            fresh = 0;
            continue;
        }

        /* one accepted step, possibly after rejections */
        double hmin = 16.0 * DBL_EPSILON * fmax(fabs(t), 1.0);
        int rejected = 0;
        double h, tnew, err;
        char reason[640];
        int sample = nz > 0 && any_varying(it);   /* indicators inside the step */
        double hz = sample ? indicator_cap(it) : HUGE_VAL;
        int kfirst = 4;                           /* sub-interval of the first crossing */
        for (;;) {
            if (++steps > RT_MAX_STEPS_PER_CALL) {
                snprintf(it->msg, sizeof it->msg,
                         "more than %ld steps in one communication step (step size %.3g): "
                         "the model is ill-posed or extremely stiff here; reached t = %.17g",
                         RT_MAX_STEPS_PER_CALL, it->h, t);
                return 1;
            }
            if (!(it->h > 0.0)) {
                double span = it->h_scale > 0.0 ? it->h_scale : t_end - t;
                it->h = initial_step(it, it->y, it->f0, span);
                it->h_scale = 0.0;
            }
            if (it->h < hmin) it->h = hmin;
            h = it->h;
            /* the indicators' curvature bounds the step (not the proposal) */
            int capped = 0;
            if (h > hz) { h = fmax(hz, hmin); capped = 1; }
            int clipped = 0;
            if (t + 1.1 * h >= target) { h = target - t; clipped = 1; capped = 0; }
            tnew = clipped ? target : t + h;

            if (!it->jac_valid) {
                if (jacobian(it, m, t, it->y, it->f0)) return 1;
                it->jac_valid = 1;
            }

            /* W = (1/(gamma h)) I - J */
            for (size_t i = 0; i < n * n; i++) it->W[i] = -it->J[i];
            for (size_t i = 0; i < n; i++) it->W[i * n + i] += 1.0 / (RG * h);
            int singular = rt_lu_factor(ni, it->W, it->piv);

            /* a failing evaluation inside a trial step is treated like a
             * too-large step: the model may be undefined past a limit the
             * step overshot (e.g. sqrt of a negative trial value) */
            int stage_failed = 0;
            err = 0.0;
            for (int st = 0; st < NSTAGE && !singular && !stage_failed; st++) {
                double *k = it->kst + (size_t)st * n;
                const double *fs = it->f0;
                if (st > 0) {
                    for (size_t i = 0; i < n; i++) {
                        double acc = it->y[i];
                        for (int j = 0; j < st; j++) acc += RA[st][j] * it->kst[(size_t)j * n + i];
                        it->ytmp[i] = acc;
                    }
                    double ts = (RCT[st] == 1.0) ? tnew : t + RCT[st] * h;
                    stage_failed = rhs(it, m, ts, it->ytmp, it->f1);
                    if (stage_failed) break;
                    fs = it->f1;
                }
                for (size_t i = 0; i < n; i++) {
                    double acc = fs[i] + RD[st] * h * it->dfdt[i];
                    for (int j = 0; j < st; j++) acc += RC[st][j] / h * it->kst[(size_t)j * n + i];
                    k[i] = acc;
                }
                rt_lu_solve(ni, it->W, it->piv, k);
            }
            if (!singular && !stage_failed) {
                const double *k6 = it->kst + (size_t)(NSTAGE - 1) * n;
                for (size_t i = 0; i < n; i++) {
                    /* stiffly accurate: the last stage's point plus k6 is the solution */
                    it->ynew[i] = it->ytmp[i] + k6[i];
                    double sc = it->atol + it->rtol * fmax(fabs(it->y[i]), fabs(it->ynew[i]));
                    double e = fabs(k6[i]) / sc;
                    if (!(e <= err)) err = e;   /* NaN propagates */
                }
                /* the end point's derivative: next step's f0, interpolant, indicators */
                if (isfinite(err) && err <= 1.0)
                    stage_failed = rhs(it, m, tnew, it->ynew, it->f2);
            }
            int nonfinite = !singular && !stage_failed && !isfinite(err);

            /* the event indicators over the step: at its end and, for those that
             * vary, at interior points; an unresolved indicator rejects the step */
            int zreject = 0;
            double zfac = 1.0;
            kfirst = 4;
            if (nz > 0 && !singular && !stage_failed && !nonfinite && err <= 1.0) {
                model_zero_crossings(m, it->zb);   /* r is at (tnew, ynew) */
                /* an indicator that crosses has changed, so it is sampled */
                note_indicators(it, it->zb);
                if (!sample && any_varying(it)) sample = 1;
                if (!indicators_finite(it, it->zb, tnew)) {
                    stage_failed = 1;
                } else if (sample) {
                    stage_failed = sample_indicators(it, m, t, h);
                    if (!stage_failed) {
                        zreject = check_indicators(it, h, &kfirst, &zfac);
                        /* below this the indicators cannot be resolved further */
                        if (zreject && h * zfac < 100.0 * hmin) zreject = 0;
                    }
                }
            }
            int bad = singular || stage_failed || nonfinite;
            if (stage_failed) {
                memcpy(reason, it->msg, sizeof reason - 1);
                reason[sizeof reason - 1] = '\0';
            }

            if (bad || err > 1.0 || zreject) {
                it->n_rejected++;
                if (!bad && err <= 1.0) it->n_zrejected++;
                double fac = bad ? 0.25 : err > 1.0 ? fmax(0.2, 0.9 * pow(err, -1.0 / 3.0)) : zfac;
                if (rejected) fac = fmin(fac, 0.5);
                rejected = 1;
                it->h = h * fac;
                if (it->h < hmin) {
                    snprintf(it->msg, sizeof it->msg,
                             "step size too small (h = %.3g) at t = %.17g: %s", it->h, t,
                             singular ? "singular iteration matrix" :
                             stage_failed ? reason :
                             nonfinite ? "non-finite solution" : "error test failed");
                    return 1;
                }
                continue;
            }

            /* accepted */
            it->n_steps++;
            double fac = err > 0.0 ? fmin(4.0, fmax(0.2, 0.9 * pow(err, -0.25))) : 4.0;
            if (rejected) fac = fmin(fac, 1.0);
            double hnext = h * fac;
            /* a step shortened to hit a target or to resolve the indicators
             * says little about the scale */
            if ((clipped || capped) && hnext < it->h && fac >= 1.0) hnext = it->h;
            it->h = hnext;
            break;
        }

        if (kfirst < 4 && over && it->next_time <= tnew) {
            /* a state event in a step that passed a time event: the step is taken
             * again, ending on the time event (the events in their order, the time
             * event at its landed state); the Jacobian at t still holds */
            it->h = h;
            it->n_redone++;
            land_next = 1;
            continue;
        }
        land_next = 0;

        if (kfirst < 4) {
            /* a crossing in the sub-interval [k/4, (k+1)/4] of the step */
            size_t k = (size_t)kfirst;
            double tlo = k == 0 ? t : t + 0.25 * (double)k * h;
            double thi = k == 3 ? tnew : t + 0.25 * (double)(k + 1) * h;
            const double *S[5] = {it->za, it->zs, it->zs + nz, it->zs + 2 * nz, it->zb};
            memcpy(it->zlo, S[k], nz * sizeof(double));
            memcpy(it->zhi, S[k + 1], nz * sizeof(double));
            if (k == 3) memcpy(it->yhi, it->ynew, n * sizeof(double));
            else dense(it, it->y, it->ynew, t, h, thi, it->yhi);
            double tev;
            if (locate_event(it, m, t, h, tlo, thi, &tev)) return 1;
            if (tev > t_end) {
                /* the crossing lies past the communication point: deliver t_end on
                 * this step's interpolant (below) and keep the located crossing for
                 * the doStep that reaches it (ev_pending); re-integrating from t_end
                 * would make the solution depend on the communication grid */
                memcpy(it->yev, it->yhi, n * sizeof(double));
                it->t_event = tev;
                it->ev_pending = 1;
                memcpy(it->yprev, it->y, n * sizeof(double));
                memcpy(it->fprev, it->f0, n * sizeof(double));
                it->t_prev = t;
                memcpy(it->y, it->ynew, n * sizeof(double));
                t = tnew;
                break;
            }
            t = tev;
            it->t_reached = t;
            memcpy(it->y, it->yhi, n * sizeof(double));
            it->n_state_events++;
            if (handle_event(it, m, t)) return 1;   /* may move t onto a time event */
            if (it->terminated) return 0;
            t = m->time;
            it->jac_valid = 0;
            fresh = 1;
            continue;
        }

        memcpy(it->yprev, it->y, n * sizeof(double));
        memcpy(it->fprev, it->f0, n * sizeof(double));
        it->t_prev = t;
        t = tnew;
        it->t_reached = t < t_end ? t : t_end;
        memcpy(it->y, it->ynew, n * sizeof(double));
        memcpy(it->f0, it->f2, n * sizeof(double));
        if (nz > 0) memcpy(it->za, it->zb, nz * sizeof(double));
        /* RODAS4's order conditions and its error estimate need the Jacobian at
         * the step's start: a Jacobian one step old multiplied the steps by 4-6 on
         * the arm scenarios (most of them rejected), so every step gets its own */
        it->jac_valid = 0;
        fresh = !sample;   /* sampling left r at an interior point */
        if (over && it->next_time < t) {
            /* the step passed time events: those up to the communication point now,
             * the rest in the doStep that reaches them */
            int restarted;
            if (pass_time_events(it, m, it->t_prev, t, t_end, &restarted, &t)) return 1;
            if (it->terminated) { m->time = it->t_reached; return 0; }
            fresh = 0;
        }
    }

    if (t > t_end) {
        /* dense output: interpolate the step [t_prev, t] at t_end with the method's
         * own continuous extension and keep the solution at t for the next step */
        dense(it, it->yprev, it->y, it->t_prev, t - it->t_prev, t_end, it->ytmp);
        if (rhs(it, m, t_end, it->ytmp, it->ftmp)) return 1;
        it->ahead = 1;
        it->t_int = t;
        it->t_reached = t_end;
        return 0;
    }
    /* leave r consistent at exactly t_end */
    if (!fresh || m->time != t_end)
        if (rhs(it, m, t_end, it->y, it->f0)) return 1;
    return 0;
}
