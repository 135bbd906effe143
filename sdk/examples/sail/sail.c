/* Example chuteperf plugin: `sail`, a delay between line stretch and the
 * start of filling.
 *
 * The report neglects "a short period of time ... from when the canopy is
 * first out of the bag in the 'sail' shape until it aligns itself along the
 * trajectory" (AFFDL-TR-66-103, Section II-E-1).  This stage puts that
 * period back as a given duration: the load keeps decelerating under its own
 * drag (Eqn 2, with the load plus the parachute as the mass) and the canopy
 * begins to fill later and slower.  Chain it between the stage that ends at
 * line stretch and `inflation`:
 *
 *     [system]
 *     chain = static_line, sail, inflation, descent
 *     [sail]
 *     duration = 0.3 s
 *
 * Build it against the installed SDK with the Makefile beside this file.
 */
#include <chuteperf/plugin.h>

/* The config struct the host fills from [sail]: one field per parameter. */
typedef struct sail_config {
    double duration_s;
} sail_config;

/* The parameter table: key, help, kind, dimension, need, range (SI),
 * default, enum choices, offset.  The host parses and checks the INI value
 * ("0.3 s", "300 ms") and writes it, in seconds, at the offset. */
static const chute_param sail_params[] = {
    {"duration", "time from line stretch until the canopy starts to fill", CHUTE_PARAM_REAL,
     CHUTE_DIM_TIME, CHUTE_PARAM_DEFAULT, 0, 10, 0.2, NULL, offsetof(sail_config, duration_s)},
    CHUTE_PARAM_END};

/* The instance: the lifecycle helper's head first (the host, the system,
 * the config), then everything that depends only on the system, computed
 * once in setup. */
typedef struct sail {
    chute_stage stage;
    double duration_s;
    double mass_kg;     /* load plus complete parachute */
    double drag_m2;     /* drag area of the load */
} sail;

/* From create, with the host, and from update between two Monte Carlo
 * samples, with host NULL: no service may be called then. */
static int sail_setup(sail *s, const chute_host *host, char *err CHUTE_UNUSED,
                      size_t errlen CHUTE_UNUSED)
{
    const sail_config *c = s->stage.config;
    s->duration_s = c->duration_s;
    s->mass_kg = s->stage.sys->load_mass_kg + s->stage.sys->parachute_mass_kg;
    s->drag_m2 = s->stage.sys->load_drag_area_m2;
    if (host && c->duration_s > 2.0)
        host->log(host->ctx, CHUTE_LOG_WARNING, "a sail period over 2 s is unusual");
    return CHUTE_OK;
}

/* sail_create, sail_update and sail_destroy, written around sail_setup. */
CHUTE_STAGE_LIFECYCLE(sail, sail, sail_setup)

/* Once per case: no allocation, no printing.  The phase it starts from is
 * the host's to check (the contract below). */
static int sail_run(void *self, chute_state *st, char *err CHUTE_UNUSED,
                    size_t errlen CHUTE_UNUSED)
{
    const sail *s = self;
    double j = chute_ballistic_j(st->rho_kgm3, s->drag_m2, s->mass_kg);
    st->v_load_ms = chute_decelerated_speed(st->v_load_ms, j, s->duration_s); /* Eqn 2 */
    st->v_pack_ms = st->v_load_ms;
    st->t_s += s->duration_s;
    return CHUTE_OK;
}

/* Once, after create: from line stretch to line stretch (the canopy fills
 * later), so the chain is checked before any case runs. */
CHUTE_CONTRACT(sail_contract, .accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_LINE_STRETCH),
               .leaves = CHUTE_PHASE_LINE_STRETCH, .needs = CHUTE_HAVE_V_S)

/* The one exported symbol, declared the one documented way (fields appended
 * in later ABI minors start out NULL). */
CHUTE_PLUGIN_DEFINE(.id = "sail",
                    .summary = "example: a sail period between line stretch and filling "
                               "(Section II-E)",
                    .params = sail_params, .config_size = sizeof(sail_config),
                    CHUTE_STAGE_CALLBACKS(sail), .run = sail_run, .contract = sail_contract);
