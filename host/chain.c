#include "chain.h"

#include "chuteperf/physics.h"
#include "text.h"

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
    /* For the checks that a case is one the method describes */
    double d_o_m;      /* D_o, of the fill distance */
    double weight_n;   /* W_b + W_p, of Eqn 6; NaN without a [load] */
    double cd0;
};

/* The largest fill distance n = V_s t_f / D_o a case may have.  Published
 * values lie between about 4 and 15 (Knacke, Parachute Recovery Systems
 * Design Manual, Sec. 5.6); 50 is far outside any canopy's data, so a case
 * beyond it is a filling no opening the method describes. */
#define CHAIN_MAX_FILL_DISTANCE 50.0

/* A message a plugin wrote into a buffer of errlen bytes: ended by the host
 * (a plugin may leave it unterminated) and cleaned of control characters and
 * bytes that are not UTF-8 before it reaches a terminal or a JSON file. */
static void clean_message(char *msg, size_t len)
{
    msg[len - 1] = '\0';
    text_sanitize(msg, 0);
}

double chain_density(double altitude_m)
{
    return chute_density_ussa1976(altitude_m);
}

static void host_log(void *ctx, int level, const char *message)
{
    static const char *const names[] = {"error", "warning", "info", "debug"};
    const stage_ctx *c = ctx;
    const char *lv = level >= 0 && level <= CHUTE_LOG_DEBUG ? names[level] : "note";
    if (level > CHUTE_LOG_WARNING || !message)
        return;
    /* At most a line's worth of the plugin's text, ended and cleaned here. */
    char line[1024];
    size_t n = strnlen(message, sizeof line - 1);
    memcpy(line, message, n);
    line[n] = '\0';
    text_sanitize(line, 0);
    fputs("chuteperf: ", stderr);
    text_fputs_clean(c->file, stderr);
    fprintf(stderr, ": %s: %s: %s\n", c->id, lv, line);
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
        clean_message(msg, sizeof msg);
        if (rc != CHUTE_OK) {
            snprintf(err, errlen, "%s:%d: stage '%s' refused the system: %s", cs->path,
                     cs->stages[i].section_line, s->p->id, msg[0] ? msg : "no reason given");
            chain_free(c);
            return NULL;
        }
        c->n = i + 1;
        loader_instance_created(c->ld);
    }
    c->d_o_m = cs->system.nominal_diameter_m;
    c->weight_n = (cs->system.load_mass_kg + cs->system.parachute_mass_kg) * CHUTE_G0;
    c->cd0 = cs->system.cd0;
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

/* Every number a stage may have written must be finite, and physical: no
 * time, speed, drag area or mass below zero, no computed result (a time, a
 * speed, a force, a rate of descent, x) at or below zero, and the times in
 * their order.  Returns the offending field, or NULL. */
static const char *first_unphysical(const chute_state *st, const char **why)
{
    struct {
        const char *name;
        double v;
        unsigned bit; /* 0: always set; a result: set with its bit */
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
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
        if (f[i].bit != 0 && !(st->have & f[i].bit))
            continue;
        if (!isfinite(f[i].v)) {
            *why = "a non-finite";
            return f[i].name;
        }
        if (f[i].bit == 0 ? f[i].v < 0.0 : !(f[i].v > 0.0)) {
            *why = f[i].bit == 0 ? "a negative" : "a zero or negative";
            return f[i].name;
        }
    }
    const unsigned dt_o = CHUTE_HAVE_T_DT | CHUTE_HAVE_T_O, o_t = CHUTE_HAVE_T_O | CHUTE_HAVE_T_T;
    *why = "an out-of-order";
    if ((st->have & dt_o) == dt_o && !(st->t_o_s > st->t_dt_s))
        return "t_o_s (not after t_dt_s)";
    if ((st->have & o_t) == o_t && !(st->t_t_s > st->t_o_s))
        return "t_t_s (not after t_o_s)";
    return NULL;
}

/* The events a stage leaves, checked whether it succeeded or not (a failed
 * case's events still reach the timeline): as many as the array holds; the
 * ones recorded before the stage unchanged; each new one named by a string
 * in the stage's own object or libchuteperf's, at a time in order, speeds
 * and force at or above zero or NaN (not modelled).  On a bad one the
 * events are cut before it, so that nothing unchecked is printed.  Returns
 * the reason, or NULL. */
static const char *check_events(const chain *c, const stage *s, chute_state *st,
                                const char *const *known, int n_known, char *why, size_t len)
{
    if (st->n_events < n_known || st->n_events > CHUTE_MAX_EVENTS) {
        snprintf(why, len, "n_events = %d (between %d and %d)", st->n_events, n_known,
                 CHUTE_MAX_EVENTS);
        st->n_events = 0;
        return why;
    }
    for (int i = 0; i < st->n_events; i++) {
        const chute_event *e = &st->events[i];
        const char *problem = NULL;
        if (i < n_known ? e->what != known[i]
                        : (problem = loader_text_problem(c->ld, s->p, e->what)) != NULL) {
            snprintf(why, len, "event %d: its name %s", i + 1,
                     problem ? problem : "was changed by a later stage");
        } else if (!isfinite(e->t_s) || e->t_s < 0 || (i > 0 && e->t_s < e[-1].t_s)) {
            snprintf(why, len, "event %d: its time %g s is negative, not finite or before the "
                               "one before it", i + 1, e->t_s);
        } else if (isinf(e->v_load_ms) || isinf(e->v_canopy_ms) || isinf(e->force_n) ||
                   e->v_load_ms < 0 || e->v_canopy_ms < 0 || e->force_n < 0) {
            snprintf(why, len, "event %d: a speed or force is negative or infinite", i + 1);
        } else {
            continue;
        }
        st->n_events = i;
        return why;
    }
    return NULL;
}

static int run_stages(const chain *c, double release_altitude_m, double landing_altitude_m,
                      double v0_ms, chute_state *st, char *err, size_t errlen);

int chain_run(const chain *c, double release_altitude_m, double landing_altitude_m,
              double v0_ms, chute_state *st, char *err, size_t errlen)
{
    int rc = run_stages(c, release_altitude_m, landing_altitude_m, v0_ms, st, err, errlen);
    /* A failed case has no results: what the stages computed before the
     * failure is no number to print (its events stay, for the timeline). */
    if (rc != CHUTE_OK)
        st->have = 0;
    return rc;
}

static int run_stages(const chain *c, double release_altitude_m, double landing_altitude_m,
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
    const char *known[CHUTE_MAX_EVENTS]; /* the names of the events checked */
    for (size_t i = 0; i < c->n; i++) {
        const stage *s = &c->st[i];
        char msg[512] = "";
        unsigned had = st->have;
        int n_known = st->n_events;
        for (int k = 0; k < n_known; k++)
            known[k] = st->events[k].what;
        int rc = s->p->run(s->self, st, msg, sizeof msg);
        clean_message(msg, sizeof msg);
        char event_why[160];
        if (check_events(c, s, st, known, n_known, event_why, sizeof event_why)) {
            snprintf(err, errlen, "%s: the stage left a bad event in the state: %s", s->p->id,
                     event_why);
            return CHUTE_ERR_PHYSICS;
        }
        if (rc != CHUTE_OK) {
            snprintf(err, errlen, "%s: %s", s->p->id, msg[0] ? msg : "failed, giving no reason");
            return rc;
        }
        const char *why = NULL;
        const char *bad = first_unphysical(st, &why);
        if (bad) {
            snprintf(err, errlen, "%s: the stage left %s %s in the state", s->p->id, why, bad);
            return strcmp(why, "a non-finite") == 0 ? CHUTE_ERR_NUMERIC : CHUTE_ERR_PHYSICS;
        }
        /* A filling far longer than any canopy's: V_s t_f / D_o beyond the
         * bound (the T-10 just inside Eqn 3's limit fills in 1e16 s). */
        if ((st->have & CHUTE_HAVE_T_F) && !(had & CHUTE_HAVE_T_F) &&
            (st->have & CHUTE_HAVE_V_S)) {
            double n = st->v_s_ms * st->t_f_s / c->d_o_m;
            if (!(n <= CHAIN_MAX_FILL_DISTANCE)) {
                snprintf(err, errlen,
                         "%s: the canopy would fill over n = V_s t_f / D_o = %.4g diameters "
                         "(t_f = %.4g s at V_s = %.4g m/s), beyond %g: published fill "
                         "distances lie between about 4 and 15, so this is no opening the "
                         "method describes", s->p->id, n, st->t_f_s, st->v_s_ms,
                         CHAIN_MAX_FILL_DISTANCE);
                return CHUTE_ERR_PHYSICS;
            }
        }
    }
    /* Eqn 2 and the filling equations carry no gravity: they describe a
     * system that drag slows, not one slower than its own rate of descent,
     * whose speed gravity sets (the T-10 at 0.2 kt). */
    if ((st->have & CHUTE_HAVE_V_S) && !isnan(c->weight_n)) {
        double v_e = (st->have & CHUTE_HAVE_V_E)
                         ? st->v_e_ms
                         : chute_descent_velocity(c->weight_n, c->d_o_m, c->cd0, st->rho_kgm3);
        if (st->v_s_ms < v_e) {
            snprintf(err, errlen,
                     "the snatch velocity V_s = %.4g m/s is below the rate of descent V_e = "
                     "%.4g m/s: gravity, not drag, sets the speed of such a deployment, and "
                     "the method's deceleration model (Eqn 2 and the filling equations carry "
                     "no gravity) does not apply", st->v_s_ms, v_e);
            return CHUTE_ERR_PHYSICS;
        }
    }
    return CHUTE_OK;
}
