/* Numerics wrappers over GSL: a preallocated Brent solver and the 24-point
 * Gauss-Legendre table, so that the per-case path allocates nothing. */
#include "chuteperf/physics.h"
#include "internal.h"
#include "chuteperf/plugin.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

struct chute_workspace {
    gsl_root_fsolver *brent;
    gsl_integration_glfixed_table *gl;
    /* the Gauss-Legendre nodes and weights on [0, 1], worked out once */
    double gl_x[CHUTE_GL_POINTS], gl_w[CHUTE_GL_POINTS];
    /* ABI 1.3: what the filling equation's integrand last took that does
     * not depend on V_s (equations.c), so that the cases of one altitude
     * share it */
    chute_filling_memo fill;
};

void chute_numerics_init(void)
{
    /* GSL's default handler aborts; every GSL status is checked instead. */
    gsl_set_error_handler_off();
}

chute_workspace *chute_workspace_new(void)
{
    chute_workspace *ws = calloc(1, sizeof *ws);
    if (!ws)
        return NULL;
    ws->brent = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    ws->gl = gsl_integration_glfixed_table_alloc(CHUTE_GL_POINTS);
    if (!ws->brent || !ws->gl) {
        chute_workspace_free(ws);
        return NULL;
    }
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++)
        gsl_integration_glfixed_point(0.0, 1.0, i, &ws->gl_x[i], &ws->gl_w[i], ws->gl);
    /* the filling memo's slots and nodes start empty: calloc's zeros */
    return ws;
}

chute_filling_memo *chute_workspace_filling_memo(chute_workspace *ws)
{
    return &ws->fill;
}

void chute_workspace_free(chute_workspace *ws)
{
    if (!ws)
        return;
    if (ws->brent)
        gsl_root_fsolver_free(ws->brent);
    if (ws->gl)
        gsl_integration_glfixed_table_free(ws->gl);
    free(ws);
}

void chute_gauss_legendre_point(const chute_workspace *ws, double a, double b,
                                size_t i, double *x, double *w)
{
    /* the nodes on [0, 1] scaled: what gsl_integration_glfixed_point gives,
     * without its work per call */
    *x = a + (b - a) * ws->gl_x[i];
    *w = (b - a) * ws->gl_w[i];
}

/* What the values at a bracket's ends say before any iteration: a root at
 * an end (CHUTE_OK, *root set), no root or no finite values (an error with
 * err), or BRACKET_SEARCH: a sign change inside. */
enum { BRACKET_SEARCH = -1000 };
static int bracket_ends(double lo, double hi, double flo, double fhi, double *root, char *err,
                        size_t errlen)
{
    if (!isfinite(flo) || !isfinite(fhi)) {
        snprintf(err, errlen, "equation is not finite at the ends of the bracket [%g, %g]", lo, hi);
        return CHUTE_ERR_NUMERIC;
    }
    if (flo == 0.0) {
        *root = lo;
        return CHUTE_OK;
    }
    if (fhi == 0.0) {
        *root = hi;
        return CHUTE_OK;
    }
    if ((flo < 0.0) == (fhi < 0.0)) {
        snprintf(err, errlen, "no root in [%g, %g]", lo, hi);
        return CHUTE_ERR_PHYSICS;
    }
    return BRACKET_SEARCH;
}

int chute_solve_newton(double (*f)(double, void *, double *), void *params, double lo,
                       double hi, double x0, double abs_tol, double rel_tol, int max_iter,
                       double *root, char *err, size_t errlen)
{
    double dlo, dhi;
    double flo = f(lo, params, &dlo), fhi = f(hi, params, &dhi);
    int ends = bracket_ends(lo, hi, flo, fhi, root, err, errlen);
    if (ends != BRACKET_SEARCH)
        return ends;
    /* a: the end where f < 0, b: where f > 0 (either may be the larger) */
    double a = flo < 0.0 ? lo : hi, b = flo < 0.0 ? hi : lo;
    double x, df, fx;
    if (x0 == lo || x0 == hi) { /* from an end: its value is known */
        x = x0;
        fx = x0 == lo ? flo : fhi;
        df = x0 == lo ? dlo : dhi;
    } else {
        x = x0 > fmin(lo, hi) && x0 < fmax(lo, hi) ? x0 : 0.5 * (lo + hi);
        fx = f(x, params, &df);
    }
    double step = fabs(hi - lo), step_before = step;
    for (int iter = 0; iter < max_iter; iter++) {
        if (!isfinite(fx) || !isfinite(df)) {
            snprintf(err, errlen, "equation is not finite at %g", x);
            return CHUTE_ERR_NUMERIC;
        }
        if (fx == 0.0) {
            *root = x;
            return CHUTE_OK;
        }
        if (fx < 0.0)
            a = x;
        else
            b = x;
        /* Newton's step where it lands inside the bracket and the one before
         * it shrank the steps by half at least; else bisection. */
        double next = x - fx / df;
        if (df == 0.0 || !(next > fmin(a, b) && next < fmax(a, b)) ||
            fabs(2.0 * fx) > fabs(step_before * df)) {
            step_before = step;
            next = 0.5 * (a + b);
        } else {
            step_before = step;
        }
        step = fabs(next - x);
        x = next;
        if (step <= abs_tol + rel_tol * fabs(x)) {
            *root = x;
            return CHUTE_OK;
        }
        fx = f(x, params, &df);
    }
    snprintf(err, errlen, "Newton's iteration did not converge in %d iterations", max_iter);
    return CHUTE_ERR_NUMERIC;
}

int chute_solve_bracketed(chute_workspace *ws, double (*f)(double, void *),
                          void *params, double lo, double hi, double abs_tol,
                          double rel_tol, int max_iter, double *root,
                          char *err, size_t errlen)
{
    double flo = f(lo, params), fhi = f(hi, params);
    int ends = bracket_ends(lo, hi, flo, fhi, root, err, errlen);
    if (ends != BRACKET_SEARCH)
        return ends;
    gsl_function fn = {f, params};
    if (gsl_root_fsolver_set(ws->brent, &fn, lo, hi) != GSL_SUCCESS) {
        snprintf(err, errlen, "root solver refused the bracket [%g, %g]", lo, hi);
        return CHUTE_ERR_NUMERIC;
    }
    for (int iter = 0; iter < max_iter; iter++) {
        if (gsl_root_fsolver_iterate(ws->brent) != GSL_SUCCESS) {
            snprintf(err, errlen, "root solver failed in [%g, %g]", lo, hi);
            return CHUTE_ERR_NUMERIC;
        }
        double a = gsl_root_fsolver_x_lower(ws->brent);
        double b = gsl_root_fsolver_x_upper(ws->brent);
        if (gsl_root_test_interval(a, b, abs_tol, rel_tol) == GSL_SUCCESS) {
            *root = gsl_root_fsolver_root(ws->brent);
            return CHUTE_OK;
        }
    }
    snprintf(err, errlen, "root solver did not converge in %d iterations", max_iter);
    return CHUTE_ERR_NUMERIC;
}
