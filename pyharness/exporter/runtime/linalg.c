/* Dense linear and nonlinear solvers offered to the generated code. */
#include <math.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>
#include "model_interface.h"
#include "integrator.h"

int rt_lu_factor(int n, double *A, int *piv)
{
    for (int k = 0; k < n; k++) {
        int p = k;
        double amax = fabs(A[k * n + k]);
        for (int i = k + 1; i < n; i++) {
            double a = fabs(A[i * n + k]);
            if (a > amax) { amax = a; p = i; }
        }
        piv[k] = p;
        if (amax == 0.0 || !isfinite(amax))
            return 1;
        if (p != k) {
            for (int j = 0; j < n; j++) {
                double t = A[k * n + j];
                A[k * n + j] = A[p * n + j];
                A[p * n + j] = t;
            }
        }
        double inv = 1.0 / A[k * n + k];
        for (int i = k + 1; i < n; i++) {
            double l = A[i * n + k] * inv;
            A[i * n + k] = l;
            if (l != 0.0)
                for (int j = k + 1; j < n; j++)
                    A[i * n + j] -= l * A[k * n + j];
        }
    }
    return 0;
}

void rt_lu_solve(int n, const double *LU, const int *piv, double *b)
{
    for (int k = 0; k < n; k++) {
        int p = piv[k];
        if (p != k) { double t = b[k]; b[k] = b[p]; b[p] = t; }
    }
    for (int i = 1; i < n; i++) {
        double s = b[i];
        for (int j = 0; j < i; j++) s -= LU[i * n + j] * b[j];
        b[i] = s;
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int j = i + 1; j < n; j++) s -= LU[i * n + j] * b[j];
        b[i] = s / LU[i * n + i];
    }
}

int rt_solve_linear(int n, double *A, double *b)
{
    if (n <= 0) return 0;
    int small[16];
    int *piv = n <= 16 ? small : (int *)malloc((size_t)n * sizeof(int));
    if (!piv) return 1;
    /* only an exactly zero (or non-finite) pivot counts as singular: the
     * generated systems are badly scaled by nature, so a relative pivot
     * threshold would reject legitimate ones */
    int singular = rt_lu_factor(n, A, piv);
    if (!singular) rt_lu_solve(n, A, piv, b);
    if (piv != small) free(piv);
    return singular;
}

static double max_norm(int n, const double *v)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) {
        double a = fabs(v[i]);
        if (!(a <= s)) s = a;          /* also propagates NaN */
    }
    return s;
}

/* Damped Newton with a forward-difference Jacobian.
 *
 * Convergence is decided on the Newton step, scaled by the variables:
 * converged once a full step with |dx_i| <= tol * max(|x_i|, 1) has been
 * applied.  Newton contracts the error by far more than that step, so the
 * result is accurate to roundoff and, above all, does not depend on the
 * start guess (a residual test |F| <= tol would return the start guess
 * unchanged whenever it is already good enough, making the solution a
 * staircase function of the block's inputs; an importer's finite-difference
 * Jacobian of the derivatives would then see garbage).  A residual
 * tolerance would also depend on how the equation happens to be scaled.
 *
 * At least one Newton step is always taken.  The function never reports
 * success for a value that has not converged: after max_iter iterations,
 * a singular Jacobian, or a residual that the damped step cannot reduce,
 * it returns 1 with x back at the start guess, passed once more to the
 * residual (which stores its argument in the model's variables, so the
 * next attempt, e.g. after the integrator shortened its step, starts from
 * the last solution rather than from the last trial point). */
int rt_solve_nonlinear(int n, double *x, rt_residual_fn residual, void *ctx,
                       double tol, int max_iter)
{
    if (n <= 0) return 0;
    if (!(tol > 0.0)) tol = 1e-10;
    if (tol < 1e-14) tol = 1e-14;          /* below roundoff the step test could never pass */
    if (max_iter <= 0) max_iter = 50;

    size_t nn = (size_t)n;
    double *mem = (double *)malloc((nn * nn + 5 * nn) * sizeof(double));
    int *piv = (int *)malloc(nn * sizeof(int));
    if (!mem || !piv) { free(mem); free(piv); return 1; }
    double *J = mem, *F = J + nn * nn, *Ft = F + nn, *dx = Ft + nn, *xt = dx + nn;
    double *x0 = xt + nn;
    memcpy(x0, x, nn * sizeof(double));
    int rc = 1;
    double fnorm;

    if (residual(ctx, x, F)) goto done;
    fnorm = max_norm(n, F);
    if (!isfinite(fnorm)) goto done;

    for (int iter = 0; iter < max_iter; iter++) {
        /* forward-difference Jacobian, column j */
        memcpy(xt, x, nn * sizeof(double));
        for (int j = 0; j < n; j++) {
            double d = sqrt(DBL_EPSILON) * fmax(fabs(x[j]), 1.0);
            xt[j] = x[j] + d;
            d = xt[j] - x[j];            /* exactly representable step */
            if (residual(ctx, xt, Ft)) goto done;
            for (int i = 0; i < n; i++) J[i * n + j] = (Ft[i] - F[i]) / d;
            xt[j] = x[j];
        }
        for (int i = 0; i < n; i++) dx[i] = -F[i];
        if (rt_lu_factor(n, J, piv)) goto done;
        rt_lu_solve(n, J, piv, dx);

        /* the Newton step relative to the variables' scale */
        double snorm = 0.0;
        for (int i = 0; i < n; i++) {
            double s = fabs(dx[i]) / (tol * fmax(fabs(x[i]), 1.0));
            if (!(s <= snorm)) snorm = s;      /* also propagates NaN */
        }
        if (!isfinite(snorm)) goto done;

        /* damping: halve the step until the residual decreases; a step below
         * the tolerance is taken in full (the residual is at roundoff there
         * and need not decrease) */
        double lambda = 1.0;
        int improved = 0;
        for (int k = 0; k < 30; k++) {
            for (int i = 0; i < n; i++) xt[i] = x[i] + lambda * dx[i];
            if (residual(ctx, xt, Ft) == 0) {
                double fn = max_norm(n, Ft);
                if (isfinite(fn) && (fn < fnorm || (k == 0 && snorm <= 1.0))) {
                    memcpy(x, xt, nn * sizeof(double));
                    memcpy(F, Ft, nn * sizeof(double));
                    fnorm = fn;
                    improved = 1;
                    break;
                }
            }
            lambda *= 0.5;
        }
        if (!improved) break;                  /* stuck: not a solution */
        if (lambda == 1.0 && snorm <= 1.0) {   /* a full step below the tolerance */
            rc = 0;
            break;
        }
    }
done:
    if (rc) {
        memcpy(x, x0, nn * sizeof(double));
        (void)residual(ctx, x, F);
    }
    free(mem);
    free(piv);
    return rc;
}
