#include "engine/validity.h"

#include "chuteperf/physics.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const char *const validity_reason_ids[VALIDITY_REASONS + 1] = {
    "",        "low_froude",         "gravity",         "low_froude+gravity",
    "below_weight", "low_froude+below_weight", "gravity+below_weight",
    "low_froude+gravity+below_weight", NULL};

/* A chain that starts in a free fall ends it on a vertical path (its
 * simulation starts it straight down: the fall has turned the path by the
 * time the ripcord is pulled). */
static int starts_in_free_fall(const chain *ch)
{
    return chain_stage_count(ch) > 0 && strcmp(chain_stage_id(ch, 0), "free_fall") == 0;
}

void validity_assess(const config_system *cs, const chain *ch, const chute_state *st,
                     validity *v)
{
    memset(v, 0, sizeof *v);
    v->froude = v->gravity_change = v->f_o_over_weight = NAN;
    const chute_system *sys = &cs->system;
    double cds = sys->cd0 * CHUTE_PI * sys->nominal_diameter_m * sys->nominal_diameter_m / 4.0;
    int held = st->primary_constant_speed;
    v->path_angle_rad = starts_in_free_fall(ch) ? CHUTE_PI / 2.0 : sys->path_angle_rad;
    if ((st->have & CHUTE_HAVE_V_S) && st->v_s_ms > 0.0) {
        v->assessed = 1;
        v->froude = chute_froude_number(st->v_s_ms, cds);
        if (!held && v->froude < VALIDITY_MIN_FROUDE)
            v->reasons |= VALIDITY_FROUDE;
        if ((st->have & CHUTE_HAVE_T_DT) && (st->have & CHUTE_HAVE_T_F)) {
            double x = CHUTE_G0 * (st->t_dt_s + st->t_f_s) / st->v_s_ms;
            double sn = sin(v->path_angle_rad);
            /* the size of the change: a climbing path loses speed to
             * gravity as a diving one gains it */
            v->gravity_change = fabs(sqrt(1.0 + 2.0 * x * sn + x * x) - 1.0);
            if (!held && v->gravity_change > VALIDITY_MAX_GRAVITY)
                v->reasons |= VALIDITY_GRAVITY;
        }
    }
    double w = (sys->load_mass_kg + sys->parachute_mass_kg) * CHUTE_G0;
    if ((st->have & CHUTE_HAVE_F_O) && isfinite(w) && w > 0.0) {
        v->assessed = 1;
        v->f_o_over_weight = st->f_o_n / w;
        if (v->f_o_over_weight < 1.0)
            v->reasons |= VALIDITY_WEIGHT;
    }
}

void validity_describe(const validity *v, char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    if (v->reasons & VALIDITY_FROUDE)
        n += (size_t)snprintf(buf + n, n < len ? len - n : 0,
                              "the Froude number V_s^2/(g sqrt((C_D S)_0)) %.3g is below %g",
                              v->froude, VALIDITY_MIN_FROUDE);
    if (v->reasons & VALIDITY_GRAVITY)
        n += (size_t)snprintf(buf + n, n < len ? len - n : 0,
                              "%sgravity changes the speed by %.0f %% (above %.0f %%) during the "
                              "deployment and the filling%s",
                              n ? "; " : "", 100.0 * v->gravity_change,
                              100.0 * VALIDITY_MAX_GRAVITY,
                              v->path_angle_rad > 0.5 ? ", along a steep path" : "");
    if (v->reasons & VALIDITY_WEIGHT)
        n += (size_t)snprintf(buf + n, n < len ? len - n : 0,
                              "%sF_o is %.2g times the suspended weight, below it", n ? "; " : "",
                              v->f_o_over_weight);
}

double validity_fall_to_open(const config_system *cs, const chain *ch, const chute_state *st)
{
    if (st->primary_constant_speed || !(st->have & CHUTE_HAVE_T_O) || !(st->t_o_s > 0.0))
        return NAN;
    const chute_system *sys = &cs->system;
    double t_o = st->t_o_s, g = CHUTE_G0;
    double v_e = st->have & CHUTE_HAVE_V_E ? st->v_e_ms : NAN;
    if (!(v_e > 0.0)) {
        /* no descent stage: the rate of descent of Eqn 6 at the release */
        double cds = sys->cd0 * CHUTE_PI * sys->nominal_diameter_m * sys->nominal_diameter_m / 4.0;
        double w = (sys->load_mass_kg + sys->parachute_mass_kg) * g;
        v_e = cds > 0.0 && st->rho_kgm3 > 0.0 && w > 0.0
                  ? chute_terminal_velocity(w, st->rho_kgm3, cds)
                  : 0.0;
    }
    double gamma = starts_in_free_fall(ch) ? CHUTE_PI / 2.0 : sys->path_angle_rad;
    double t_dt = st->have & CHUTE_HAVE_T_DT ? st->t_dt_s : 0.0;
    double v_s = st->have & CHUTE_HAVE_V_S ? st->v_s_ms : 0.0;
    if (!(t_dt >= 0.0 && t_dt <= t_o))
        t_dt = 0.0;
    double along = sin(gamma) * (v_s * t_dt + v_e * (t_o - t_dt));
    double across = g * t_o < v_e ? 0.5 * g * t_o * t_o
                                  : v_e * v_e / (2.0 * g) + v_e * (t_o - v_e / g);
    double fall = along > across ? along : across;
    return isfinite(fall) && fall > 0.0 ? fall : 0.0;
}

int validity_check_ground(const config_system *cs, const chain *ch, const chute_state *st,
                          char *err, size_t errlen)
{
    double fall = validity_fall_to_open(cs, ch, st);
    double height = st->release_altitude_m - st->landing_altitude_m;
    if (isnan(fall) || fall < height)
        return 0;
    const double ft = 0.3048;
    snprintf(err, errlen,
             "the canopy is not open before the load reaches the ground: by the closed form's "
             "own fall the load descends at least %.0f ft (%.0f m) by full open (t_o = %.3g s), "
             "and the release is %.0f ft (%.0f m) above the landing zone (%s; simulate gives "
             "the altitude lost)",
             fall / ft, fall, st->t_o_s, height / ft, height,
             isnan(cs->landing_elevation_m)
                 ? "give a greater height_above_ground"
                 : "release higher above [conditions] landing_zone_elevation");
    return -1;
}
