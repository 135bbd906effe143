/* Deployment method `static_line`: a static line anchored to the aircraft
 * pulls the pack open (AFFDL-TR-66-103, Eqns 1, 1a, 2).
 *
 * Two forms, as the report uses them:
 *  - bag_on_load: the bag stays with the jumper (T-10, Section II).  The
 *    jumper travels L_1 + L_s + D_o/2 under his own drag and gravity
 *    (Eqn 1a); that ends at line stretch with V_s = V_I,2 from Eqn 2a.  The
 *    snatch force is neglected (Section II-D, Assumption 1).
 *  - canopy_first: the static line pulls the canopy out first (T-7A, G-13,
 *    Sections VI and VII).  Eqn 1 over L_1 gives t_1 and Eqn 2 the
 *    deployment speed V_d; the suspension-line deployment that follows is
 *    the `line_deployment` stage's.
 * J_1 = rho (C_D S)_b / (2 m_{b+c}), m_{b+c} the load plus the complete
 * parachute (Appendix, Eqn 1).
 */
#include <chuteperf/stage.h>
#include <chuteperf/plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

enum { MODE_BAG_ON_LOAD = 0, MODE_CANOPY_FIRST = 1 };

typedef struct static_line_config {
    double length_m; /* L_1 */
    int mode;
} static_line_config;

static const char *const modes[] = {"bag_on_load", "canopy_first", NULL};

static const chute_param params[] = {
    {"length", "static line length, L_1", CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH,
     CHUTE_PARAM_REQUIRED, 0.01, 1000, 0, NULL, offsetof(static_line_config, length_m)},
    {"mode",
     "bag_on_load: the bag stays with the load, Eqn 1a to line stretch (T-10); "
     "canopy_first: Eqn 1 over L_1, then line deployment (T-7A, G-13)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 0, 1, 0, modes,
     offsetof(static_line_config, mode)},
    CHUTE_PARAM_END};

typedef struct static_line {
    chute_stage stage; /* the lifecycle helper's: the host, the system, the config */
    int mode;
    double path_m;        /* distance to cover: L_1, or L_1 + L_s + D_o/2 */
    double mass_kg;       /* m_{b+c} */
    double load_cds_m2;   /* (C_D S)_b */
    double pack_cds_m2;   /* (C_D S)_c */
    double pack_mass_kg;  /* W_p / g: what the lines deploy */
    double load_mass_kg;  /* W_b / g: the primary body of line deployment */
    /* simulate: the aircraft's path, from the release point at V_o */
    double sim_vx, sim_vz, sim_z0;
} static_line;

/* The checks and what is derived from the system and the config: from
 * create (host given) and update (host NULL: no service is called). */
static int sl_setup(static_line *s, const chute_host *host, char *err, size_t errlen)
{
    const static_line_config *c = s->stage.config;
    const chute_system *sys = s->stage.sys;
    (void)host;
    if (isnan(sys->load_mass_kg)) { /* no [load] */
        snprintf(err, errlen, "the static line pulls from a load: the file has no [load]");
        return CHUTE_ERR_INPUT;
    }
    s->mode = c->mode;
    /* Eqn 1a: L_1 + L_s + D_o/2 for the bag that stays with the jumper. */
    s->path_m = c->mode == MODE_BAG_ON_LOAD
                    ? c->length_m + sys->line_length_m + sys->nominal_diameter_m / 2.0
                    : c->length_m;
    s->mass_kg = sys->load_mass_kg + sys->parachute_mass_kg;
    s->load_cds_m2 = sys->load_drag_area_m2;
    s->pack_cds_m2 = sys->pack_drag_area_m2;
    s->pack_mass_kg = sys->parachute_mass_kg;
    s->load_mass_kg = sys->load_mass_kg;
    return CHUTE_OK;
}

/* create, update and destroy around the setup (<chuteperf/lifecycle.h>). */
CHUTE_STAGE_LIFECYCLE_EX(sl, static_line, sl_setup, CHUTE_STAGE_WORKSPACE, NULL)

static int sl_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const static_line *s = self;
    double j1 = chute_ballistic_j(st->rho_kgm3, s->load_cds_m2, s->mass_kg);
    double t;
    int rc = chute_eqn1_time(s->stage.ws, s->path_m, st->v0_ms, j1, CHUTE_G0, &t, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    double v = chute_decelerated_speed(st->v0_ms, j1, t); /* Eqn 2 / 2a */
    st->t_s = t;
    st->v_load_ms = v;
    if (s->mode == MODE_BAG_ON_LOAD) {
        st->t_dt_s = t;
        st->v_s_ms = v;
        st->v_pack_ms = v;
        st->phase = CHUTE_PHASE_LINE_STRETCH;
        st->have |= CHUTE_HAVE_T_DT | CHUTE_HAVE_V_S; /* F_s neglected */
        chute_record_event(st, "lines stretched (snatch force neglected)", t, v, v, NAN);
    } else {
        /* The canopy leaves the pack: line deployment (Eqn 9) separates the
         * load, J_b on the load alone (Appendix, Eqn 9: m_b), from the
         * parachute, J_c on (C_D S)_c and W_p. */
        st->v_pack_ms = v;
        st->v_deploy_ms = v; /* V_d = V_I,1 = V_II,1 */
        st->pack_drag_area_m2 = s->pack_cds_m2;
        st->pack_mass_kg = s->pack_mass_kg;
        st->primary_drag_area_m2 = s->load_cds_m2;
        st->primary_mass_kg = s->load_mass_kg;
        st->phase = CHUTE_PHASE_DEPLOYING;
        chute_record_event(st, "static line taut", t, v, v, NAN);
    }
    return CHUTE_OK;
}

/* simulate.  bag_on_load: the load falls away from the aircraft, which
 * holds the static line and the canopy's apex (the pack body, held at the
 * aircraft's speed), until L_1 + L_s + D_o/2 are out (Eqn 1a's length):
 * line stretch, where the canopy is let go at the lines' length from the
 * load, at the aircraft's speed.  canopy_first: the pack rides on the load
 * until the load is L_1 from the aircraft: the static line is taut, line
 * deployment next. */
static int sl_sim_begin(void *self, const chute_state *st, chute_sim_point *p, char *err,
                        size_t errlen)
{
    (void)st;
    (void)err;
    (void)errlen;
    static_line *s = self;
    s->sim_vx = p->load.vx_ms;
    s->sim_vz = p->load.vz_ms;
    s->sim_z0 = p->load.z_m;
    return CHUTE_OK;
}

static int sl_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b, char *err,
                         size_t errlen)
{
    (void)err;
    (void)errlen;
    const static_line *s = self;
    if (s->mode == MODE_BAG_ON_LOAD) {
        b->link = CHUTE_SIM_HELD;
        b->load_mass_kg = s->mass_kg;
        b->load_drag_area_m2 = s->load_cds_m2;
        b->pack_mass_kg = s->pack_mass_kg; /* held: no force moves it */
        b->event = chute_sim_distance(p) - s->path_m;
        b->event_name = "lines stretched";
    } else {
        b->link = CHUTE_SIM_TOGETHER;
        b->load_mass_kg = s->load_mass_kg;
        b->load_drag_area_m2 = s->load_cds_m2;
        b->pack_mass_kg = s->pack_mass_kg;
        double ax = s->sim_vx * p->t_s, az = s->sim_z0 + s->sim_vz * p->t_s; /* the aircraft */
        double dx = ax - p->load.x_m, dz = az - p->load.z_m;
        b->event = sqrt(dx * dx + dz * dz) - s->path_m;
        b->event_name = "static line taut";
    }
    return CHUTE_OK;
}

static int sl_sim_event(void *self, chute_sim_point *p, int *ends, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    const static_line *s = self;
    if (s->mode == MODE_BAG_ON_LOAD) {
        /* the canopy, let go at the lines' length from the load, toward the
         * aircraft, at the aircraft's speed */
        double d = chute_sim_distance(p);
        const chute_system *sys = s->stage.sys;
        double reach =
            sys->line_length_m + (sys->riser_length_m > 0.0 ? sys->riser_length_m : 0.0);
        if (d > 0.0 && reach < d) {
            p->pack.x_m = p->load.x_m + (p->pack.x_m - p->load.x_m) * reach / d;
            p->pack.z_m = p->load.z_m + (p->pack.z_m - p->load.z_m) * reach / d;
        }
    }
    *ends = 1;
    return CHUTE_OK;
}

static const chute_simulation sl_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                               .begin = sl_sim_begin,
                                               .bodies = sl_sim_bodies,
                                               .event = sl_sim_event};

/* At release; to line stretch with the bag on the load, or to the pack
 * leaving it (line deployment next). */
static int sl_contract(void *self, chute_contract *out)
{
    const static_line *s = self;
    out->accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_RELEASED);
    out->needs = 0;
    out->ignores = CHUTE_INPUT_K_FACTOR;
    if (s->mode == MODE_BAG_ON_LOAD) {
        out->leaves = CHUTE_PHASE_LINE_STRETCH;
        out->provides = CHUTE_HAVE_T_DT | CHUTE_HAVE_V_S;
    } else {
        out->leaves = CHUTE_PHASE_DEPLOYING;
        out->provides = 0;
    }
    return CHUTE_OK;
}

/* What describe and new say beyond the table: when a key becomes required,
 * a typical value and its source (ABI 1.5). */
static const chute_param_note sl_notes[] = {
    {"length", NULL, "15 ft",
     "Haak 1966, Section II-A (T-10)"},
    {"mode", NULL, "bag_on_load",
     "Haak 1966, Section II-C (T-10)"},
    CHUTE_NOTE_END};

CHUTE_PLUGIN_DEFINE(.id = "static_line",
                    .summary = "static line from the aircraft: Eqn 1a to line stretch (bag on "
                               "load) or Eqn 1 over L_1",
                    .params = params, .config_size = sizeof(static_line_config),
                    CHUTE_STAGE_CALLBACKS(sl), .run = sl_run,
                    .contract = sl_contract, .simulation = &sl_simulation, .notes = sl_notes);
