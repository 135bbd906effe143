/* run's landing columns where the system has a wind: the closed form's
 * drift and landing point (engine/drift.c, docs/wind.md). */
#include "cli/cli_internal.h"
#include "engine/drift.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define LANDING(n, d, hide) .name = n, .dim = d, .table_hide = hide, .trailing = 1, \
                            .group = "landing"
const report_extra landing_extras[LANDING_EXTRAS] = {
    {LANDING("downrange", CHUTE_DIM_LENGTH, 0)},
    {LANDING("crossrange", CHUTE_DIM_LENGTH, 0)},
    {LANDING("drift", CHUTE_DIM_LENGTH, 1)},
    {LANDING("opening_drift", CHUTE_DIM_LENGTH, 1)},
    {LANDING("landing_speed", CHUTE_DIM_SPEED, 0)},
    {LANDING("landing_vertical_speed", CHUTE_DIM_SPEED, 1)},
    {LANDING("landing_horizontal_speed", CHUTE_DIM_SPEED, 1)},
    {LANDING("landing_energy", UNITS_DIM_ENERGY, 0)},
    {LANDING("landing_energy_vertical", UNITS_DIM_ENERGY, 1)},
    {LANDING("landing_energy_horizontal", UNITS_DIM_ENERGY, 1)}};
#undef LANDING

static double density(void *ctx, double altitude_m)
{
    return chain_system_density(ctx, altitude_m);
}

int case_landing(const config_system *cs, chain *ch, const report_case *c, double *values,
                 char *why, size_t why_len)
{
    for (int k = 0; k < LANDING_EXTRAS; k++)
        values[k] = NAN;
    const unsigned need = CHUTE_HAVE_T_O | CHUTE_HAVE_V_E;
    if (!cs->wind || c->status != CHUTE_OK || (c->st.have & need) != need)
        return 0; /* no wind, or no descent to drift in */
    const chute_system *sys = &cs->system;
    drift_case d = {.wind = cs->wind, .density = density, .density_ctx = ch,
                    .release_altitude_m = c->release_altitude_m,
                    .landing_altitude_m = c->landing_altitude_m, .t_o_s = c->st.t_o_s,
                    .weight_n = (sys->load_mass_kg + sys->parachute_mass_kg) * CHUTE_G0,
                    .d_o_m = sys->nominal_diameter_m, .cd0 = sys->cd0,
                    .load_mass_kg = sys->load_mass_kg, .heading_rad = cs->heading_rad};
    drift_result r;
    if (drift_closed_form(&d, &r, why, why_len) != 0)
        return -1;
    double v[LANDING_EXTRAS] = {r.downrange_m, r.crossrange_m, hypot(r.east_m, r.north_m),
                                r.opening_drift_m, r.v_landing_ms, r.v_vertical_ms,
                                r.v_horizontal_ms, r.energy_j, r.energy_vertical_j,
                                r.energy_horizontal_j};
    for (int k = 0; k < LANDING_EXTRAS; k++)
        values[k] = v[k] + 0.0; /* (-0, from a calm wind's components, printed as 0) */
    return 0;
}

void cli_case_fails(report_case *c, int rc, const char *why, double *values, size_t n)
{
    c->status = rc;
    size_t len = strnlen(why, sizeof c->error - 1); /* (cut at the row's field) */
    memcpy(c->error, why, len);
    c->error[len] = '\0';
    c->st.have = 0;
    for (size_t i = 0; i < n; i++)
        values[i] = NAN;
}

void cli_case_landing(const options *o, const config_system *cs, chain *ch, report_case *c,
                      double *values, size_t at, size_t n)
{
    char why[400];
    if (case_landing(cs, ch, c, values + at, why, sizeof why) == 0)
        return;
    char name[96], msg[900], said[420];
    report_case_name(name, sizeof name, o->units, c);
    snprintf(msg, sizeof msg, "chuteperf: %s: case %s: the drift: %s", cs->path, name, why);
    print_error(msg);
    snprintf(said, sizeof said, "the drift: %s", why);
    cli_case_fails(c, CHUTE_ERR_INPUT, said, values, n);
}
