/* Numerics wrappers over GSL: a preallocated Brent solver and the 24-point
 * Gauss-Legendre table, so that the per-case path allocates nothing. */
#include "chuteperf/physics.h"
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
    return ws;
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
    gsl_integration_glfixed_point(a, b, i, x, w, ws->gl);
}

int chute_solve_bracketed(chute_workspace *ws, double (*f)(double, void *),
                          void *params, double lo, double hi, double abs_tol,
                          double rel_tol, int max_iter, double *root,
                          char *err, size_t errlen)
{
    double flo = f(lo, params), fhi = f(hi, params);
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
