/* libchuteperf's stage kit (chuteperf/stage.h): what the stages share
 * besides the equations: the canopy's finite-mass filling worked out from
 * the system, the opened canopy, events, refusals. */
#include "chuteperf/stage.h"
#include "chuteperf/plugin.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* The canopy type's constants, where the system has them (a host of 1.2). */
static const chute_canopy_constants *canopy_of(const struct chute_system *sys)
{
    if (sys->hdr.size < CHUTE_SYSTEM_SIZE_1_2 || !sys->canopy ||
        sys->canopy->hdr.size < CHUTE_CANOPY_CONSTANTS_SIZE_1_2)
        return NULL;
    return sys->canopy;
}

void chute_canopy_fill_init(chute_canopy_fill *f, const struct chute_system *sys)
{
    const chute_canopy_constants *c = canopy_of(sys);
    if (c)
        f->model = c->fill_law == CHUTE_FILL_HAAK ? c->filling : NULL;
    else
        f->model = sys->canopy_type == CHUTE_CANOPY_FLAT_CIRCULAR ? &chute_filling_eqn18
                                                                  : &chute_filling_eqn3;
    f->total_mass_kg = sys->load_mass_kg + sys->parachute_mass_kg; /* W_total / g */
    f->d_o_m = sys->nominal_diameter_m;
    f->cds_max_m2 = sys->cd0 * CHUTE_PI * f->d_o_m * f->d_o_m / 4.0;
    f->cds_load_m2 = sys->load_drag_area_m2;
    f->k = sys->k_factor;
}

int chute_canopy_filling_time(chute_workspace *ws, const chute_canopy_fill *f,
                              double rho_kgm3, double v_s_ms, double *t_f_s, char *err,
                              size_t errlen)
{
    if (!f->model)
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the canopy type fills by a law other than Haak's equation, which "
                            "this stage (built before plugin ABI 1.2) does not know");
    return chute_filling_time(ws, f->model, f->total_mass_kg, rho_kgm3, f->d_o_m, f->cds_max_m2,
                              f->cds_load_m2, v_s_ms, t_f_s, err, errlen);
}

int chute_system_filling_time(chute_workspace *ws, const chute_canopy_fill *f,
                              const struct chute_system *sys, double rho_kgm3, double v_s_ms,
                              double *t_f_s, char *err, size_t errlen)
{
    const chute_canopy_constants *c = canopy_of(sys);
    if (!c || c->fill_law == CHUTE_FILL_HAAK)
        return chute_canopy_filling_time(ws, f, rho_kgm3, v_s_ms, t_f_s, err, errlen);
    if (c->fill_law != CHUTE_FILL_CONSTANT_N)
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "canopy type '%s' has no finite-mass filling law", c->id);
    double n = c->fill_constant.value;
    if (isnan(n))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "canopy type '%s' gives no fill constant n (%s): give [canopy] "
                            "fill_constant",
                            c->id, c->fill_constant.source);
    *t_f_s = chute_filling_time_constant_n(n, f->d_o_m, v_s_ms);
    if (!(*t_f_s > 0.0) || isinf(*t_f_s))
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "t_f = n D_o / V_s has no value at V_s = %g m/s", v_s_ms);
    return CHUTE_OK;
}

double chute_canopy_x(const chute_canopy_fill *f, double rho_kgm3, double v_s_ms, double t_f_s,
                      double pflanz_n, double x_given)
{
    if (!isnan(x_given))
        return x_given;
    return chute_pflanz_x(pflanz_n, chute_ballistic_parameter(f->total_mass_kg, rho_kgm3,
                                                              f->cds_max_m2, v_s_ms, t_f_s));
}

void chute_canopy_opened(struct chute_state *st, double t_f_s, double x, double f_o_n)
{
    st->t_f_s = t_f_s;
    st->x_factor = x;
    st->f_o_n = f_o_n;
    st->t_o_s = st->t_s + t_f_s; /* Eqn 5 */
    /* The filling models give the peak force, not the speeds at full open. */
    chute_record_event(st, "canopy fully open (F_o: the peak of the filling)", st->t_o_s, NAN,
                       NAN, f_o_n);
    st->t_s = st->t_o_s;
    st->phase = CHUTE_PHASE_OPEN;
    st->have |= CHUTE_HAVE_T_F | CHUTE_HAVE_F_O | CHUTE_HAVE_T_O;
}

const char *chute_finite_mass_refusal(const struct chute_system *sys)
{
    if (isnan(sys->load_mass_kg))
        return "finite-mass filling needs the load: the file has no [load]";
    if (isnan(sys->k_factor))
        return "[canopy] 'k_factor': K of Eqn 4 is required for finite-mass filling";
    const chute_canopy_constants *c = canopy_of(sys);
    if (c ? c->fill_law == CHUTE_FILL_NONE : sys->canopy_type == CHUTE_CANOPY_RINGSLOT)
        return !c || strcmp(c->id, "ringslot") == 0
                   ? "[canopy] 'type': the report has no finite-mass filling equation for a "
                     "ringslot canopy (use inflation with mass = infinite)"
                   : "[canopy] 'type': the canopy type has no finite-mass filling law (use "
                     "inflation with mass = infinite)";
    if (c && c->fill_law == CHUTE_FILL_CONSTANT_N && isnan(c->fill_constant.value))
        return "[canopy] 'type': the canopy type gives no fill constant n for its filling "
               "law t_f = n D_o / V_s: give [canopy] fill_constant (published values 4 to "
               "14; describe canopy:<type> shows the type's constants)";
    return NULL;
}

void chute_record_event(struct chute_state *st, const char *what, double t_s,
                        double v_load_ms, double v_canopy_ms, double force_n)
{
    chute_event e = {what, t_s, v_load_ms, v_canopy_ms, force_n};
    /* A host of ABI 1.1 takes every event; a state without the sink (built
     * by an application of 1.0's) keeps the first CHUTE_MAX_EVENTS. */
    if (st->hdr.size >= CHUTE_STATE_SIZE_1_1 && st->event_sink) {
        st->event_sink(st->event_ctx, &e);
        return;
    }
    if (st->n_events >= 0 && st->n_events < CHUTE_MAX_EVENTS)
        st->events[st->n_events++] = e;
}

int chute_refuse(char *err, size_t errlen, int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (err && errlen)
        vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return status;
}
