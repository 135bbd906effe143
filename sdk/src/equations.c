/* The report's equations as small pure functions.  Equation numbers are those
 * of AFFDL-TR-66-103; corrected forms follow the project's method notes
 * (docs/method-notes.md). */
#include "chuteperf/physics.h"
#include "internal.h"
#include "chuteperf/plugin.h"

#include <math.h>
#include <stdio.h>

double chute_ballistic_j(double rho_kgm3, double drag_area_m2, double mass_kg)
{
    /* Appendix, Eqn 1: J = rho (C_D S) / (2 m) */
    return rho_kgm3 * drag_area_m2 / (2.0 * mass_kg);
}

double chute_decelerated_speed(double v0_ms, double j_per_m, double t_s)
{
    /* Eqn 2: V = V_o / (J V_o t + 1) */
    return v0_ms / (j_per_m * v0_ms * t_s + 1.0);
}

double chute_drag_distance(double v0_ms, double j_per_m, double t_s)
{
    /* Eqns 1 and 9: distance ln(1 + J V t) / J flown in time t by a body
     * decelerated by its own drag; the limit V t for J = 0 (an aircraft, a
     * body of infinite mass: method notes, Eqn 9-13). */
    double u = j_per_m * v0_ms * t_s;
    if (u == 0.0)
        return v0_ms * t_s;
    return v0_ms * t_s * (log1p(u) / u);
}

/* V t - ln(1 + J V t) / J: how far a drag-decelerated body falls behind one
 * that keeps its speed (the aircraft, in Eqn 1).  For small u = J V t the
 * difference cancels every digit; the series of 1 - ln(1+u)/u keeps them. */
static double drag_lag(double v0_ms, double j_per_m, double t_s)
{
    double u = j_per_m * v0_ms * t_s;
    double vt = v0_ms * t_s;
    if (fabs(u) < 1e-3)
        return vt * u * (0.5 - u * (1.0 / 3.0 - u * (0.25 - u * (0.2 - u / 6.0))));
    return vt - log1p(u) / j_per_m;
}

double chute_eqn1_distance(double v0_ms, double j_per_m, double g_ms2, double t_s)
{
    /* Eqn 1: { (g t^2/2)^2 + [V_o t - ln(1 + J V_o t)/J]^2 }^(1/2) */
    return hypot(0.5 * g_ms2 * t_s * t_s, drag_lag(v0_ms, j_per_m, t_s));
}

struct eqn1_params {
    double length, v0, j, g;
};

/* Eqn 1's distance less the length, and its derivative, the speed along
 * the path: d/dt hypot(a, b) = (a a' + b b') / hypot(a, b), with a = g t^2/2
 * and b = V t - ln(1 + J V t)/J, b' = V - V/(1 + J V t). */
static double eqn1_residual(double t, void *p, double *df)
{
    const struct eqn1_params *e = p;
    double a = 0.5 * e->g * t * t, b = drag_lag(e->v0, e->j, t);
    /* a and b are lengths of a deployment, far from overflow: the root
     * without hypot's extra care (a fifth of a case's time) */
    double h = sqrt(a * a + b * b);
    double u = e->j * e->v0 * t;
    double db = e->v0 * u / (1.0 + u);
    *df = h > 0.0 ? (a * e->g * t + b * db) / h : 0.0;
    return h - e->length;
}

/* Whether Newton's iteration, converging quadratically, has converged with
 * this step: the next step, predicted from this one and the one before it
 * (the next is about step^3 / before^2), lies a thousand times below the
 * tolerance 1e-12 (1 + x), so x + step is the root to rounding and the
 * residual need not be evaluated again to show it. */
static int newton_done(double step, double before, double x)
{
    if (!(fabs(before) > 0.0) || !(fabs(step) < fabs(before)))
        return 0;
    double next = fabs(step) * (step / before) * (step / before);
    return next <= 1e-15 * (1.0 + x);
}

int chute_eqn1_time(chute_workspace *ws, double length_m, double v0_ms,
                    double j_per_m, double g_ms2, double *t_s, char *err,
                    size_t errlen)
{
    if (!(length_m > 0.0) || !(g_ms2 > 0.0) || !(v0_ms >= 0.0) || !(j_per_m >= 0.0)) {
        snprintf(err, errlen, "Eqn 1: needs a positive length and gravity, got L = %g m, g = %g m/s^2",
                 length_m, g_ms2);
        return CHUTE_ERR_INPUT;
    }
    struct eqn1_params p = {length_m, v0_ms, j_per_m, g_ms2};
    (void)ws;
    /* The distance is convex in t (the norm of two convex, rising,
     * non-negative terms) and rises from 0.  Its small-t form, t^2/2
     * hypot(g, J V_o^2) = L, bounds it from above (ln(1+u) >= u - u^2/2), so
     * that form's root x0 lies at or left of the root; one Newton step from
     * the left of a convex function lands right of the root, and from there
     * every step descends to it without a bracket.  Any sign of trouble (a
     * step to the right after the first, a slope not positive, a residual
     * not finite, 60 steps) hands over to the bracketed iteration. */
    double jv2 = j_per_m * v0_ms * v0_ms;
    double x0 = sqrt(2.0 * length_m / sqrt(g_ms2 * g_ms2 + jv2 * jv2));
    double x = x0, slope, before = NAN;
    for (int iter = 0; iter < 60 && x > 0.0 && isfinite(x); iter++) {
        double fx = eqn1_residual(x, &p, &slope);
        if (!(slope > 0.0) || !isfinite(fx))
            break;
        double step = -fx / slope;
        if ((fabs(step) <= 1e-12 + 1e-12 * x || newton_done(step, before, x)) &&
            x + step > 0.0) {
            *t_s = x + step;
            return CHUTE_OK;
        }
        if (step > 0.0 && iter > 0)
            break;
        x += step;
        before = step;
    }
    /* The bracketed way.  Free fall alone covers the length by sqrt(2 L /
     * g); in floating point that time can fall an ulp short of the root
     * (with no drag the distance is g t^2 / 2 exactly), so the bracket grows
     * until the residual has changed sign. */
    double hi = sqrt(2.0 * length_m / g_ms2);
    for (int grow = 0; eqn1_residual(hi, &p, &slope) < 0.0; grow++) {
        if (grow == 60) {
            snprintf(err, errlen, "Eqn 1: no bracket for t below %g s", hi);
            return CHUTE_ERR_NUMERIC;
        }
        hi *= 2.0;
    }
    int rc = chute_solve_newton(eqn1_residual, &p, 0.0, hi, x0, 1e-12, 1e-12, 200, t_s, err,
                                errlen);
    if (rc != CHUTE_OK) {
        char inner[160];
        snprintf(inner, sizeof inner, "%s", err);
        snprintf(err, errlen, "Eqn 1: %s", inner);
    }
    return rc;
}

/* ---- Eqns 3 and 18 ---- */

const chute_filling_model chute_filling_eqn3 = {
    "Eqn 3", 5.271, 2.597, 0.2587, 0.25, 0.009169, 0.00006478, 0.00647, 0.1445};

const chute_filling_model chute_filling_eqn18 = {
    "Eqn 18", 1.873, 2.96, 0.0886, 0.3, 0.020624, 0.0000264, 0.003733, 0.12237};

/* The model's terms at the nodes, into nd. */
static void filling_model_nodes(const chute_workspace *ws, const chute_filling_model *m,
                                chute_filling_nodes *nd)
{
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++) {
        double t, w;
        chute_gauss_legendre_point(ws, 0.0, m->t_end, i, &t, &w);
        nd->t[i] = t;
        nd->num[i] = w * ((m->a2 * t + m->a1) * t + m->a0);
        nd->k_t[i] = m->k_n * t + m->k_0;
    }
    nd->model = m;
}

/* The parts of the integrand that do not depend on V_s, at the nodes (the
 * model's own from nd). */
static void filling_altitude_terms(const chute_filling_model *m,
                                   const chute_filling_nodes *restrict nd, double total_mass_kg,
                                   double rho_kgm3, double d_o_m, double cds_max_m2,
                                   double cds_load_m2, chute_filling_cache *restrict k)
{
    double air = rho_kgm3 * d_o_m * d_o_m * d_o_m; /* rho D_o^3, kg */
    double n = m->k_n * air;                       /* N */
    double r = total_mass_kg + m->k_0 * air;       /* R = M at T = 0 */
    double p = m->p_coeff * cds_max_m2 + cds_load_m2; /* P */
    double s = m->s_coeff * cds_max_m2;            /* S */
    /* In loops of their own, so that the compiler does the divisions two at
     * a time; every value is the same expression as in one loop. */
    double mm_n[CHUTE_GL_POINTS], pt_r[CHUTE_GL_POINTS], per[CHUTE_GL_POINTS];
    double s_n = s / n;
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++) {
        double mm = total_mass_kg + air * nd->k_t[i]; /* M(T) */
        k->num[i] = nd->num[i];
        k->m_over_r[i] = mm / r;
        mm_n[i] = mm / n;
        pt_r[i] = p * nd->t[i] / r;
    }
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++) {
        /* rho/2 { S/N (M/N ln(M/R) - T) + P T / R }, the factor of t_f */
        k->den1[i] = 0.5 * rho_kgm3 * (s_n * (mm_n[i] * log(k->m_over_r[i]) - nd->t[i]) + pt_r[i]);
        per[i] = k->num[i] / k->m_over_r[i];
    }
    k->slope_per_speed = 0.0;
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++)
        k->slope_per_speed += per[i];
    k->limit = NAN; /* filling_limit, where it is needed */
    k->model = m;
    k->total_mass_kg = total_mass_kg;
    k->rho_kgm3 = rho_kgm3;
    k->d_o_m = d_o_m;
    k->cds_max_m2 = cds_max_m2;
    k->cds_load_m2 = cds_load_m2;
    k->valid = 1;
}

/* As t_f grows the right side of the filling equation tends to
 * sum(num/den1): where that does not exceed D_o, no filling time satisfies
 * it. */
static double filling_limit(chute_filling_cache *k)
{
    if (isnan(k->limit)) {
        double limit = 0.0;
        for (size_t i = 0; i < CHUTE_GL_POINTS; i++)
            limit += k->num[i] / k->den1[i];
        k->limit = limit;
    }
    return k->limit;
}

/* The cache of ws made from these inputs, made in the oldest slot where
 * none was (from the model's nodes, made where they were not). */
static chute_filling_cache *filling_cache(chute_workspace *ws, const chute_filling_model *m,
                                          double total_mass_kg, double rho_kgm3, double d_o_m,
                                          double cds_max_m2, double cds_load_m2)
{
    chute_filling_memo *memo = chute_workspace_filling_memo(ws);
    for (size_t i = 0; i < CHUTE_FILLING_SLOTS; i++) {
        chute_filling_cache *k = &memo->slot[i];
        if (k->valid && k->model == (const void *)m && k->rho_kgm3 == rho_kgm3 &&
            k->total_mass_kg == total_mass_kg && k->d_o_m == d_o_m &&
            k->cds_max_m2 == cds_max_m2 && k->cds_load_m2 == cds_load_m2)
            return k;
    }
    const chute_filling_nodes *nd = NULL;
    for (size_t i = 0; i < CHUTE_FILLING_MODELS && !nd; i++)
        if (memo->nodes[i].model == (const void *)m)
            nd = &memo->nodes[i];
    if (!nd) {
        chute_filling_nodes *fresh = &memo->nodes[memo->next_nodes];
        memo->next_nodes = (memo->next_nodes + 1) % CHUTE_FILLING_MODELS;
        filling_model_nodes(ws, m, fresh);
        nd = fresh;
    }
    chute_filling_cache *k = &memo->slot[memo->next];
    memo->next = (memo->next + 1) % CHUTE_FILLING_SLOTS;
    filling_altitude_terms(m, nd, total_mass_kg, rho_kgm3, d_o_m, cds_max_m2, cds_load_m2, k);
    return k;
}

static void filling_case(const chute_filling_cache *k, double v_s_ms, chute_filling_case *c)
{
    c->d_o_m = k->d_o_m;
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++) {
        c->num[i] = k->num[i];
        c->den0[i] = k->m_over_r[i] / v_s_ms;
        c->den1[i] = k->den1[i];
    }
}

void chute_filling_prepare(const chute_workspace *ws, const chute_filling_model *m,
                           double total_mass_kg, double rho_kgm3, double d_o_m,
                           double cds_max_m2, double cds_load_m2, double v_s_ms,
                           chute_filling_case *c)
{
    chute_filling_nodes nd;
    chute_filling_cache k;
    filling_model_nodes(ws, m, &nd);
    filling_altitude_terms(m, &nd, total_mass_kg, rho_kgm3, d_o_m, cds_max_m2, cds_load_m2, &k);
    filling_case(&k, v_s_ms, c);
}

double chute_filling_residual(const chute_filling_case *c, double t_f_s)
{
    double sum = 0.0;
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++)
        sum += c->num[i] / (c->den0[i] + t_f_s * c->den1[i]);
    return t_f_s * sum - c->d_o_m;
}

/* The residual and its derivative, sum num den0 / (den0 + t den1)^2 (> 0). */
static double filling_residual_cb(double t_f, void *p, double *df)
{
    const chute_filling_case *c = p;
    /* the divisions first, apart from the sums, whose order they keep: the
     * compiler does them two at a time */
    double q[CHUTE_GL_POINTS];
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++)
        q[i] = 1.0 / (c->den0[i] + t_f * c->den1[i]);
    double sum = 0.0, slope = 0.0;
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++) {
        sum += c->num[i] * q[i];
        slope += c->num[i] * c->den0[i] * q[i] * q[i];
    }
    *df = slope;
    return t_f * sum - c->d_o_m;
}

/* filling_residual_cb of the case made from k at the V_s of den0, read
 * from the cache itself (no copy of the case). */
static double filling_residual_cached(double t_f, const chute_filling_cache *restrict k,
                                      const double *restrict den0, double *df)
{
    double q[CHUTE_GL_POINTS];
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++)
        q[i] = 1.0 / (den0[i] + t_f * k->den1[i]);
    double sum = 0.0, slope = 0.0;
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++) {
        sum += k->num[i] * q[i];
        slope += k->num[i] * den0[i] * q[i] * q[i];
    }
    *df = slope;
    return t_f * sum - k->d_o_m;
}

int chute_filling_time(chute_workspace *ws, const chute_filling_model *m,
                       double total_mass_kg, double rho_kgm3, double d_o_m,
                       double cds_max_m2, double cds_load_m2, double v_s_ms,
                       double *t_f_s, char *err, size_t errlen)
{
    if (!(total_mass_kg > 0.0 && rho_kgm3 > 0.0 && d_o_m > 0.0 && cds_max_m2 > 0.0 &&
          cds_load_m2 >= 0.0 && v_s_ms > 0.0)) {
        snprintf(err, errlen, "%s: needs positive mass, density, D_o, drag area and V_s (V_s = %g m/s)",
                 m->equation, v_s_ms);
        return CHUTE_ERR_INPUT;
    }
    chute_filling_cache *k =
        filling_cache(ws, m, total_mass_kg, rho_kgm3, d_o_m, cds_max_m2, cds_load_m2);
    double den0[CHUTE_GL_POINTS]; /* the case's M/(R V_s): filling_case's */
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++)
        den0[i] = k->m_over_r[i] / v_s_ms;
    /* The residual is concave (den1 >= 0: (1+x) ln(1+x) >= x) and rises
     * from -D_o at t_f = 0, so Newton's iterates from the left stay on the
     * left and rise to the root: from the tangent at 0, t_f sum(num / den0)
     * = D_o, each step is Newton's, and no bracket is needed.  Any sign of
     * trouble (a residual above zero by more than rounding, one not
     * finite, no convergence in 60 steps) hands over to the bracketed
     * iteration, after the test for a root: where there is none, the
     * iterates rise without converging. */
    double slope0 = v_s_ms * k->slope_per_speed; /* sum num / den0 */
    double x = d_o_m / slope0, before = NAN;
    for (int iter = 0; iter < 60 && x > 0.0 && isfinite(x); iter++) {
        double df, fx = filling_residual_cached(x, k, den0, &df);
        if (!(df > 0.0) || !isfinite(fx))
            break; /* not finite: the bracketed way */
        double step = -fx / df;
        if (fx > 0.0) {
            /* Past the root, by rounding at the last step: the tangent of a
             * concave residual lies above it, so the root lies between
             * x + step and x.  A step of the tolerance is converged; a
             * larger one is trouble, for the bracketed way. */
            if (-step <= 1e-12 + 1e-12 * x) {
                *t_f_s = x + step;
                return CHUTE_OK;
            }
            break;
        }
        x += step;
        if (step <= 1e-12 + 1e-12 * x || newton_done(step, before, x)) {
            *t_f_s = x;
            return CHUTE_OK;
        }
        before = step;
    }
    chute_filling_case c;
    filling_case(k, v_s_ms, &c);
    double limit = filling_limit(k);
    if (!(limit > d_o_m)) {
        snprintf(err, errlen,
                 "%s has no root: the canopy (D_o = %.4g m) is larger than any filling time "
                 "can fill (limit %.4g m)", m->equation, d_o_m, limit);
        return CHUTE_ERR_PHYSICS;
    }
    double lo = d_o_m / slope0;
    if (!(lo > 0.0) || !isfinite(lo) || chute_filling_residual(&c, lo) > 0.0)
        lo = 0.0; /* rounding: the whole range */
    double hi = lo > 0.0 ? 2.0 * lo : 1.0;
    int grow = 0;
    while (chute_filling_residual(&c, hi) <= 0.0) {
        lo = hi;
        hi *= 2.0;
        if (++grow > 200) {
            snprintf(err, errlen, "%s: no bracket for t_f below %g s", m->equation, hi);
            return CHUTE_ERR_NUMERIC;
        }
    }
    char inner[160];
    int rc = chute_solve_newton(filling_residual_cb, &c, lo, hi, lo, 1e-12, 1e-12, 200, t_f_s,
                                inner, sizeof inner);
    if (rc != CHUTE_OK)
        snprintf(err, errlen, "%s: %s", m->equation, inner);
    return rc;
}

/* ---- Eqn 4 ---- */

double chute_ballistic_parameter(double mass_kg, double rho_kgm3,
                                 double cds_max_m2, double v_s_ms, double t_f_s)
{
    return 2.0 * mass_kg / (rho_kgm3 * cds_max_m2 * v_s_ms * t_f_s);
}

double chute_pflanz_x(double n, double a)
{
    if (!(n > 0.0) || !(a > 0.0))
        return NAN;
    double tau = pow((n + 1.0) * n * a / (n + 2.0), 1.0 / (n + 1.0));
    if (tau <= 1.0) {
        double f = (n + 2.0) / (2.0 * n + 2.0);
        return pow(tau, n) * f * f;
    }
    double d = 1.0 + 1.0 / ((n + 1.0) * a);
    return 1.0 / (d * d);
}

double chute_opening_force(double cds_max_m2, double rho_kgm3, double v_s_ms,
                           double x, double k)
{
    /* Eqn 4 with q_s = rho V_s^2 / 2 */
    return cds_max_m2 * 0.5 * rho_kgm3 * v_s_ms * v_s_ms * x * k;
}

/* ---- Eqns 6 and 7 ---- */

double chute_descent_velocity(double weight_n, double d_o_m, double cd0,
                              double rho_ave_kgm3)
{
    /* Eqn 6 */
    return 2.0 / d_o_m * sqrt(2.0 * weight_n / (CHUTE_PI * cd0 * rho_ave_kgm3));
}

double chute_time_down(double t_o_s, double height_m, double v_e_ms)
{
    /* Eqn 7, with the height between release and landing zone */
    return t_o_s + height_m / v_e_ms;
}

/* ---- Section V ---- */

double chute_terminal_velocity(double weight_n, double rho_kgm3, double drag_area_m2)
{
    return sqrt(2.0 * weight_n / (rho_kgm3 * drag_area_m2));
}

int chute_interpolate(const double *x, const double *y, int n, double xq, double *yq,
                      char *err, size_t errlen)
{
    if (n < 1 || !(xq >= x[0] && xq <= x[n - 1])) {
        snprintf(err, errlen, "%g is outside the table's range [%g, %g]", xq, n ? x[0] : NAN,
                 n ? x[n - 1] : NAN);
        return CHUTE_ERR_INPUT;
    }
    int i = 0;
    while (i < n - 1 && xq > x[i + 1])
        i++;
    if (i == n - 1 || x[i + 1] == x[i]) {
        *yq = y[i];
        return CHUTE_OK;
    }
    double f = (xq - x[i]) / (x[i + 1] - x[i]);
    *yq = y[i] + f * (y[i + 1] - y[i]);
    return CHUTE_OK;
}

/* ---- Eqn 8 ---- */

double chute_pilot_filling_time(double d_o_m, double v0_ms, double porosity)
{
    double k = 9.0 / 70.0 - porosity / 3.0;
    if (!(k > 0.0) || !(v0_ms > 0.0))
        return NAN;
    return 2.0 * d_o_m / (3.0 * CHUTE_PI * v0_ms * k);
}

/* ---- Eqns 9-16 ---- */

struct eqn9_params {
    double length, v1, jb, v2, jc;
};

static double eqn9_residual(double t, void *p)
{
    const struct eqn9_params *e = p;
    return chute_drag_distance(e->v1, e->jb, t) - chute_drag_distance(e->v2, e->jc, t) -
           e->length;
}

int chute_eqn9_time(chute_workspace *ws, double length_m, double v1_ms, double j_b,
                    double v2_ms, double j_c, double *t2_s, char *err, size_t errlen)
{
    if (!(length_m > 0.0) || !(v1_ms > 0.0) || !(v2_ms > 0.0) || !(j_b >= 0.0) ||
        !(j_c >= 0.0)) {
        snprintf(err, errlen, "Eqn 9: needs a positive line length and speeds, got L = %g m, "
                              "V = %g and %g m/s", length_m, v1_ms, v2_ms);
        return CHUTE_ERR_INPUT;
    }
    /* The separation grows without bound only if the pack falls behind: with
     * equal starting speeds that needs J_c > J_b (method notes, Eqn 9-13). */
    if (v2_ms >= v1_ms && j_c <= j_b) {
        snprintf(err, errlen,
                 "Eqn 9 has no root: the pack decelerates no faster than the load "
                 "(J_c = %.4g 1/m <= J_b = %.4g 1/m), so the lines never stretch", j_c, j_b);
        return CHUTE_ERR_PHYSICS;
    }
    struct eqn9_params p = {length_m, v1_ms, j_b, v2_ms, j_c};
    double hi = length_m / v1_ms;
    int grow = 0;
    while (eqn9_residual(hi, &p) <= 0.0) {
        hi *= 2.0;
        if (++grow > 60) {
            snprintf(err, errlen, "Eqn 9 has no root below %.3g s: the lines never stretch", hi);
            return CHUTE_ERR_PHYSICS;
        }
    }
    char inner[160];
    int rc = chute_solve_bracketed(ws, eqn9_residual, &p, 0.0, hi, 1e-12, 1e-12, 200, t2_s,
                                   inner, sizeof inner);
    if (rc != CHUTE_OK)
        snprintf(err, errlen, "Eqn 9: %s", inner);
    return rc;
}

double chute_snatch_tractive_force(double m_c_kg, double v_rel_ms, double total_strength_n,
                                   double stretch_m)
{
    /* Eqn 16, xi' as a fraction and Z P' the total strength (method notes) */
    return sqrt(m_c_kg * v_rel_ms * v_rel_ms * total_strength_n / stretch_m);
}

double chute_snatch_canopy_drag(double rho_kgm3, double cds_c_m2, double v_ii2_ms,
                                double v_ii3_ms)
{
    /* Eqn 15 */
    return 0.5 * rho_kgm3 * cds_c_m2 * 0.5 * (v_ii2_ms * v_ii2_ms + v_ii3_ms * v_ii3_ms);
}

/* ---- Section XI ---- */

double chute_filling_time_infinite_mass(double d_o_m, double rho_kgm3, double v_s_ms)
{
    double d_ft = d_o_m / 0.3048, v_fts = v_s_ms / 0.3048;
    return 8.0 * d_ft * (rho_kgm3 / CHUTE_RHO0) / pow(v_fts, 0.9);
}

