#include "chain.h"

#include "chuteperf/physics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct stage_ctx {
    const char *file;
    const char *id;
} stage_ctx;

typedef struct stage {
    const chute_plugin *p;
    void *self;
    stage_ctx ctx;
    chute_host host;
} stage;

struct chain {
    size_t n;
    loader *ld; /* counts the instances, so it never unloads a plugin under one */
    stage st[CONFIG_MAX_CHAIN];
};

double chain_density(double altitude_m)
{
    return chute_density_ussa1976(altitude_m);
}

static void host_log(void *ctx, int level, const char *message)
{
    static const char *const names[] = {"error", "warning", "info", "debug"};
    const stage_ctx *c = ctx;
    const char *lv = level >= 0 && level <= CHUTE_LOG_DEBUG ? names[level] : "note";
    if (level <= CHUTE_LOG_WARNING)
        fprintf(stderr, "chuteperf: %s: %s: %s: %s\n", c->file, c->id, lv, message);
}

static double host_density(void *ctx, double altitude_m)
{
    (void)ctx;
    return chain_density(altitude_m);
}

chain *chain_new(const config_system *cs, char *err, size_t errlen)
{
    chain *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    for (size_t i = 0; i < cs->n_stages; i++) {
        stage *s = &c->st[i];
        s->p = cs->stages[i].plugin;
        s->ctx.file = cs->path;
        s->ctx.id = s->p->id;
        s->host = (chute_host){CHUTE_ABI_HEADER(chute_host), &s->ctx, host_log, host_density};
        c->ld = cs->loader;
        char msg[512] = "";
        int rc = s->p->create(&s->host, &cs->system, cs->stages[i].config, &s->self, msg,
                              sizeof msg);
        if (rc != CHUTE_OK) {
            snprintf(err, errlen, "%s:%d: stage '%s' refused the system: %s", cs->path,
                     cs->stages[i].section_line, s->p->id, msg[0] ? msg : "no reason given");
            chain_free(c);
            return NULL;
        }
        c->n = i + 1;
        loader_instance_created(c->ld);
    }
    return c;
}

void chain_free(chain *c)
{
    if (!c)
        return;
    for (size_t i = c->n; i-- > 0;) {
        c->st[i].p->destroy(c->st[i].self);
        loader_instance_destroyed(c->ld);
    }
    free(c);
}

/* Every number a stage may have written must be finite. */
static const char *first_non_finite(const chute_state *st)
{
    struct {
        const char *name;
        double v;
        unsigned bit;
    } f[] = {{"t_s", st->t_s, 0},
             {"v_load_ms", st->v_load_ms, 0},
             {"v_pack_ms", st->v_pack_ms, 0},
             {"v_deploy_ms", st->v_deploy_ms, 0},
             {"pack_drag_area_m2", st->pack_drag_area_m2, 0},
             {"pack_mass_kg", st->pack_mass_kg, 0},
             {"primary_drag_area_m2", st->primary_drag_area_m2, 0},
             {"primary_mass_kg", st->primary_mass_kg, 0},
             {"t_dt_s", st->t_dt_s, CHUTE_HAVE_T_DT},
             {"v_s_ms", st->v_s_ms, CHUTE_HAVE_V_S},
             {"f_s_n", st->f_s_n, CHUTE_HAVE_F_S},
             {"t_f_s", st->t_f_s, CHUTE_HAVE_T_F},
             {"f_o_n", st->f_o_n, CHUTE_HAVE_F_O},
             {"t_o_s", st->t_o_s, CHUTE_HAVE_T_O},
             {"v_e_ms", st->v_e_ms, CHUTE_HAVE_V_E},
             {"t_t_s", st->t_t_s, CHUTE_HAVE_T_T},
             {"x_factor", st->x_factor, CHUTE_HAVE_F_O}};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if ((f[i].bit == 0 || (st->have & f[i].bit)) && !isfinite(f[i].v))
            return f[i].name;
    /* Events: a time, a name; speeds and force finite or NaN (not modelled). */
    if (st->n_events < 0 || st->n_events > CHUTE_MAX_EVENTS)
        return "n_events";
    for (int i = 0; i < st->n_events; i++) {
        const chute_event *e = &st->events[i];
        if (!e->what || !isfinite(e->t_s) || isinf(e->v_load_ms) || isinf(e->v_canopy_ms) ||
            isinf(e->force_n))
            return "event";
    }
    return NULL;
}

int chain_run(const chain *c, double release_altitude_m, double landing_altitude_m,
              double v0_ms, chute_state *st, char *err, size_t errlen)
{
    memset(st, 0, sizeof *st);
    st->hdr = (chute_abi_header)CHUTE_ABI_HEADER(chute_state);
    st->release_altitude_m = release_altitude_m;
    st->landing_altitude_m = landing_altitude_m;
    st->v0_ms = v0_ms;
    st->rho_kgm3 = chain_density(release_altitude_m);
    st->phase = CHUTE_PHASE_RELEASED;
    st->v_load_ms = v0_ms;
    st->v_pack_ms = v0_ms;
    st->v_deploy_ms = v0_ms;
    if (!(st->rho_kgm3 > 0.0)) {
        snprintf(err, errlen, "no air density at %g m", release_altitude_m);
        return CHUTE_ERR_INPUT;
    }
    chute_record_event(st, "release", 0.0, v0_ms, v0_ms, NAN);
    for (size_t i = 0; i < c->n; i++) {
        const stage *s = &c->st[i];
        char msg[512] = "";
        int rc = s->p->run(s->self, st, msg, sizeof msg);
        if (rc != CHUTE_OK) {
            snprintf(err, errlen, "%s: %s", s->p->id, msg[0] ? msg : "failed, giving no reason");
            return rc;
        }
        const char *bad = first_non_finite(st);
        if (bad) {
            snprintf(err, errlen, "%s: the stage left a non-finite %s in the state", s->p->id,
                     bad);
            return CHUTE_ERR_NUMERIC;
        }
    }
    return CHUTE_OK;
}
