/* staged_reefing's part in `chuteperf simulate` (ABI 1.4's simulation
 * callbacks): staged_reefing.c says what the stage is. */
#include "staged_reefing.h"

#include <math.h>

/* simulate: the stages' laws as the closed form has them, on the simulated
 * flight (the host's, with gravity and the air along the path: the
 * `gravity` key is the closed form's); each stage's t_f,i at the load's
 * speed when it begins, the first from the pack's drag area, the enclosed
 * air with the drag area, each stage's law on its own filling clock (the
 * distance flown through the air since it began, chute_sim_fill_clock);
 * each cutter an event that goes on to the next stage (a disreef,
 * CHUTE_SIM_EVENT_DISREEF); full open where the drag area first reaches
 * (C_D S)_0 (CHUTE_SIM_EVENT_FULL_OPEN where the last stage over-inflates:
 * the stage goes on until the over-inflation settles, so that F_o counts
 * it). */
/* The stage's law's ratio at time u from its start, for its clock. */
static double sr_law_ratio(double u, void *ctx)
{
    return sr_ratio_at(ctx, u);
}

static int sr_sim_enter(sr *s, int i, double t, double d, double v, double rho, double lambda,
                        char *err, size_t errlen)
{
    const chute_canopy_fill *f = &s->fill;
    for (; i < s->n_stages; i++) {
        const stage_params *p = &s->st[i];
        int last = i == s->n_stages - 1;
        /* a stage with no rise, or whose cutters fired before it began, is
         * passed over, as in the closed form */
        if (!last && (!(p->lambda > lambda) || !(p->cutter > t)))
            continue;
        /* the first stage's fill time from nothing, the closed form's */
        double from = sr_fill_from(s, i, lambda);
        piece_law law = {lambda, p->lambda, 0, p->e, p->o, 0, p->t_k};
        law.t_f = p->n * (f->d_o_m / FT) * sqrt(p->lambda - from) / pow(v / FT, p->k);
        law.t_grow = law.t_f * pow((p->o * p->lambda - lambda) / (p->lambda - lambda), 1.0 / p->e);
        if (!(law.t_f > 0.0) || isinf(law.t_f) || !(law.t_grow >= law.t_f) || isinf(law.t_grow))
            return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                                "stage %d has no fill time at the simulated %g m/s", i + 1, v);
        s->sim_i = i;
        s->sim_t0 = t;
        s->sim_d0 = d;
        s->sim_law = law;
        s->sim_settling = 0;
        /* the closed form's slowing over the stage: the load and the
         * parachute, the full-open drag area times the law's ratio */
        const chute_system *sys = s->stage.sys;
        double k = rho * f->cds_max_m2 / (2.0 * (sys->load_mass_kg + sys->parachute_mass_kg));
        if (chute_fill_clock_init(&s->sim_clock, sr_law_ratio, &s->sim_law,
                                  law.t_grow + law.t_k, v, k) != CHUTE_OK)
            return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                                "stage %d has no filling clock at the simulated %g m/s", i + 1, v);
        return CHUTE_OK;
    }
    return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS, "no stage left to open the canopy");
}

static double sim_speed(const chute_sim_body *b)
{
    return sqrt(b->vx_ms * b->vx_ms + b->vz_ms * b->vz_ms);
}

static int sr_sim_begin(void *self, const chute_state *st, chute_sim_point *p, char *err,
                        size_t errlen)
{
    (void)st;
    sr *s = self;
    const chute_system *sys = s->stage.sys;
    double full = s->fill.cds_max_m2;
    if (!(sys->pack_drag_area_m2 < s->st[0].lambda * full))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the pack's drag area (%.4g m^2) is not below the first stage's "
                            "(%.4g m^2): the canopy could not grow from it",
                            sys->pack_drag_area_m2, s->st[0].lambda * full);
    s->sim_load_mass = sys->load_mass_kg + sys->parachute_mass_kg - sys->canopy_mass_kg;
    if (!(s->sim_load_mass > 0.0) || !(sys->canopy_mass_kg > 0.0))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the simulation needs the load's and the canopy's masses");
    return sr_sim_enter(s, 0, 0.0, 0.0, sim_speed(&p->load), p->rho_load_kgm3,
                        sys->pack_drag_area_m2 / full, err, errlen);
}

/* The law's ratio's rate at u (that of sr_ratio_at). */
static double ratio_rate(const piece_law *p, double u)
{
    if (p->t_f <= 0.0)
        return 0.0;
    if (u <= p->t_grow)
        return u > 0.0 ? (p->l1 - p->l0) * p->e * pow(u / p->t_f, p->e) / u : 0.0;
    if (p->t_k > 0.0 && u < p->t_grow + p->t_k)
        return (p->l1 - p->o * p->l1) / p->t_k;
    return 0.0;
}

static int sr_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b, char *err,
                         size_t errlen)
{
    (void)err;
    (void)errlen;
    const sr *s = self;
    const chute_system *sys = s->stage.sys;
    const piece_law *law = &s->sim_law;
    /* the law's time: the filling's clock since the stage began
     * (chute_sim_fill_clock: the time at which a canopy slowing as the
     * closed form's would have flown the distance this one has flown
     * through the air, or the time) */
    double rate, full = s->fill.cds_max_m2;
    double u = chute_sim_fill_clock(sys, p, s->sim_t0, s->sim_d0, &s->sim_clock, &rate);
    if (u < 0.0)
        u = 0.0;
    double ratio = sr_ratio_at(law, u), per_fraction;
    double air = chute_sim_air_mass(sys, p->rho_pack_kgm3, ratio, &per_fraction);
    chute_sim_lines(sys, s->sim_load_mass, sys->canopy_mass_kg + air, b);
    b->load_mass_kg = s->sim_load_mass;
    b->load_drag_area_m2 = sys->load_drag_area_m2;
    b->pack_mass_kg = sys->canopy_mass_kg;
    b->pack_drag_area_m2 = ratio * full;
    b->air_mass_kg = air;
    b->air_mass_rate_kgs = per_fraction * ratio_rate(law, u) * rate;
    if (s->sim_i < s->n_stages - 1) {
        b->event = p->t_stage_s - s->st[s->sim_i].cutter;
        b->event_name = sr_cutter_names[s->sim_i];
        b->event_kind = CHUTE_SIM_EVENT_DISREEF;
    } else if (!s->sim_settling) {
        b->event = u - law->t_f;
        b->event_name = "canopy fully open: the drag area reaches (C_D S)_0";
        if (law->o > 1.0 && law->t_grow + law->t_k > law->t_f)
            b->event_kind = CHUTE_SIM_EVENT_FULL_OPEN; /* on through the over-inflation */
    } else {
        b->event = u - (law->t_grow + law->t_k);
        b->event_name = "the over-inflation settles at (C_D S)_0";
    }
    return CHUTE_OK;
}

static int sr_sim_event(void *self, chute_sim_point *p, int *ends, char *err, size_t errlen)
{
    sr *s = self;
    const piece_law *law = &s->sim_law;
    double u = chute_sim_fill_clock(s->stage.sys, p, s->sim_t0, s->sim_d0, &s->sim_clock, NULL);
    if (s->sim_i < s->n_stages - 1) {
        *ends = 0;
        return sr_sim_enter(s, s->sim_i + 1, p->t_stage_s, p->pack_air_distance_m,
                            sim_speed(&p->load), p->rho_load_kgm3,
                            sr_ratio_at(law, u > 0.0 ? u : 0.0), err, errlen);
    }
    /* (with o = 1 nothing over-inflates: the decay is of nothing) */
    if (!s->sim_settling && law->o > 1.0 && law->t_grow + law->t_k > law->t_f) {
        s->sim_settling = 1; /* on through the over-inflation */
        *ends = 0;
    }
    return CHUTE_OK;
}

const chute_simulation sr_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                        .begin = sr_sim_begin,
                                        .bodies = sr_sim_bodies,
                                        .event = sr_sim_event};
