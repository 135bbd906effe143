/* A plugin built against the released ABI 1.0 headers (tests/abi/1.0/,
 * verbatim), as the shipped 1.0 plugins were written: a positional entry
 * struct, a LIST parameter in 1.0's in-place layout, events recorded with
 * chute_record_event (more than 1.0's 16), libchuteperf's helpers
 * (chute_canopy_fill_init, chute_canopy_filling_time, chute_canopy_x,
 * chute_canopy_opened) and equations (Eqn 2, Eqn 4), its phase checked in
 * run.  It must load and run in every 1.x host.
 *
 * `abi_1_0` stands where `inflation` would, for a finite-mass canopy:
 * after `hold` (the sum of the list `holds`, a wait after line stretch
 * during which the load slows by Eqn 2), the canopy fills by Eqn 3/18 and
 * opens with the Pflanz x and Eqn 4.  With `holds = 0 s` it is `inflation`
 * exactly. */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#if CHUTE_ABI_MINOR != 0
#error "plugin_1_0.c must be built against the ABI 1.0 headers of tests/abi/1.0"
#endif

typedef struct abi_config {
    chute_list holds; /* 1.0: int n; double v[32] */
    double pflanz_n;
} abi_config;

static const chute_param params[] = {
    {"holds", "waits after line stretch before filling, added up", CHUTE_PARAM_LIST,
     CHUTE_DIM_TIME, CHUTE_PARAM_REQUIRED, 0, 10, 0, NULL, offsetof(abi_config, holds)},
    {"pflanz_n", "exponent n of the drag-area growth for the Pflanz x", CHUTE_PARAM_REAL,
     CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0.5, 10, 2, NULL, offsetof(abi_config, pflanz_n)},
    CHUTE_PARAM_END};

typedef struct abi_stage {
    chute_workspace *ws;
    chute_canopy_fill fill;
    double hold_s, n, mass_kg, load_cds_m2;
    int n_holds;
} abi_stage;

static int a_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    const abi_config *c = config;
    const char *why = chute_finite_mass_refusal(sys);
    if (why) {
        snprintf(err, errlen, "%s", why);
        return CHUTE_ERR_INPUT;
    }
    abi_stage *s = calloc(1, sizeof *s);
    if (!s || !(s->ws = chute_workspace_new())) {
        free(s);
        snprintf(err, errlen, "out of memory");
        return CHUTE_ERR_MEMORY;
    }
    for (int i = 0; i < c->holds.n; i++)
        s->hold_s += c->holds.v[i];
    s->n_holds = c->holds.n;
    s->n = c->pflanz_n;
    chute_canopy_fill_init(&s->fill, sys);
    s->mass_kg = sys->load_mass_kg + sys->parachute_mass_kg;
    s->load_cds_m2 = sys->load_drag_area_m2;
    if (s->n_holds > 3)
        host->log(host->ctx, CHUTE_LOG_WARNING, "more than three holds");
    *self = s;
    return CHUTE_OK;
}

static int a_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const abi_stage *s = self;
    if (st->phase != CHUTE_PHASE_LINE_STRETCH) { /* 1.0: a stage checks its phase */
        snprintf(err, errlen, "abi_1_0 fills after line stretch");
        return CHUTE_ERR_INPUT;
    }
    /* 20 events: more than the 16 a 1.0 state holds. */
    for (int i = 0; i < 20; i++)
        chute_record_event(st, "abi 1.0 plugin: a tick of the hold", st->t_s, st->v_load_ms,
                           st->v_pack_ms, NAN);
    if (s->hold_s > 0) {
        double j = chute_ballistic_j(st->rho_kgm3, s->load_cds_m2, s->mass_kg);
        st->v_load_ms = chute_decelerated_speed(st->v_load_ms, j, s->hold_s); /* Eqn 2 */
        st->v_pack_ms = st->v_load_ms;
        st->t_s += s->hold_s;
    }
    double v = st->v_load_ms, t_f;
    int rc = chute_canopy_filling_time(s->ws, &s->fill, st->rho_kgm3, v, &t_f, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    double x = chute_canopy_x(&s->fill, st->rho_kgm3, v, t_f, s->n, NAN);
    chute_canopy_opened(st, t_f, x,
                        chute_opening_force(s->fill.cds_max_m2, st->rho_kgm3, v, x, s->fill.k));
    return CHUTE_OK;
}

static void a_destroy(void *self)
{
    abi_stage *s = self;
    if (!s)
        return;
    chute_workspace_free(s->ws);
    free(s);
}

/* 1.0's way: positional, the struct as 1.0 had it. */
CHUTE_EXPORT const chute_plugin CHUTE_PLUGIN_ENTRY = {
    CHUTE_ABI_HEADER(chute_plugin),
    "abi_1_0",
    "a plugin built against the released ABI 1.0 headers (tests/abi/1.0)",
    params,
    sizeof(abi_config),
    a_create,
    a_run,
    a_destroy};
