#include "engine/chain.h"

#include "engine/chain_internal.h"
#include "system/sounding.h"

#include "chuteperf/physics.h"
#include "base/text.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The largest fill distance n = V_s t_f / D_o a case may have.  Published
 * values lie between about 4 and 15 (Knacke, Parachute Recovery Systems
 * Design Manual, Sec. 5.6) for an unreefed canopy; a reefed one's t_f holds
 * its reefed stages too (Section X-D-5; a three-stage main's 20 s of holds
 * at 200 ft/s under a 116 ft canopy are 35 diameters), so 200 is far outside
 * any opening's, and a case beyond it is a filling no method describes. */
#define CHAIN_MAX_FILL_DISTANCE 200.0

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

/* ---- Contracts ---------------------------------------------------------- */

static const char *phase_name(int phase)
{
    static const char *const names[] = {"release", "line deployment (the pack off the load)",
                                        "line stretch", "full open",
                                        "the landing (the load on the ground)"};
    return phase >= 0 && phase <= CHUTE_PHASE_DOWN ? names[phase] : "an unknown phase";
}

static void phases_text(char *buf, size_t len, unsigned bits)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int p = 0; p <= CHUTE_PHASE_DOWN && n < len; p++)
        if (bits & CHUTE_PHASE_BIT(p))
            n += (size_t)snprintf(buf + n, len - n, "%s%s", n ? " or " : "", phase_name(p));
}

static void results_text(char *buf, size_t len, unsigned bits)
{
    static const char *const symbols[] = {
#define X(id, name, symbol, dim, field, column, help) symbol,
        CHUTE_RESULTS(X)
#undef X
    };
    size_t n = 0;
    buf[0] = '\0';
    for (int k = 0; k < CHUTE_RESULT_COUNT && n < len; k++)
        if (bits & (1u << k))
            n += (size_t)snprintf(buf + n, len - n, "%s%s", n ? ", " : "", symbols[k]);
}

/* "file:line", or "file: --set '...'" where the line is a --set's: a
 * compound literal lives to the end of the block that names it. */
#define WHERE(line) config_where(cs, (line), (char[4200]){0}, 4200)

/* The stages' contracts must join: each starts from a phase the one before
 * leaves and finds the results it needs.  A stage without a contract (ABI
 * 1.0) leaves the phase unknown: the next ones are checked as they run. */
static int check_contracts(chain *c, const config_system *cs, char *err, size_t errlen)
{
    int phase = CHUTE_PHASE_RELEASED, known = 1;
    unsigned have = 0;
    const char *before = NULL;
    c->provides = 0;
    for (size_t i = 0; i < c->n; i++) {
        const stage *s = &c->st[i];
        if (!s->has_contract) {
            known = 0;
            c->provides = ~0u;
            before = s->p->id;
            continue;
        }
        const chute_contract *k = &s->contract;
        char a[200], b[200];
        const unsigned all_phases = CHUTE_PHASE_BIT(CHUTE_PHASE_DOWN + 1) - 1u;
        const unsigned all_results = (1u << CHUTE_RESULT_COUNT) - 1u;
        const char *bad = NULL;
        if (k->accepts == 0 || (k->accepts & ~all_phases))
            bad = k->accepts ? "accepts phases that do not exist" : "accepts no phase";
        else if (k->leaves < CHUTE_PHASE_RELEASED || k->leaves > CHUTE_PHASE_DOWN)
            bad = "leaves a phase that does not exist";
        else if ((k->needs | k->provides) & ~all_results)
            bad = "needs or provides results that do not exist";
        else if (k->accepts >= CHUTE_PHASE_BIT(k->leaves + 1))
            bad = "leaves a phase before one it starts from (phases only advance)";
        if (bad) {
            snprintf(err, errlen, "%s: [system] 'chain': stage '%s' states a contract that "
                                  "%s (accepts 0x%x, leaves %d, needs 0x%x, provides 0x%x)",
                     WHERE(cs->stages[i].line), s->p->id, bad, k->accepts, k->leaves,
                     k->needs, k->provides);
            return -1;
        }
        if (known && !(k->accepts & CHUTE_PHASE_BIT(phase))) {
            phases_text(a, sizeof a, k->accepts);
            if (before)
                snprintf(err, errlen, "%s: [system] 'chain': '%s' cannot follow '%s': it "
                                      "starts from %s, and '%s' leaves %s",
                         WHERE(cs->stages[i].line), s->p->id, before, a, before, phase_name(phase));
            else
                snprintf(err, errlen, "%s: [system] 'chain': '%s' cannot come first: it "
                                      "starts from %s, and a case starts at release",
                         WHERE(cs->stages[i].line), s->p->id, a);
            return -1;
        }
        unsigned missing = k->needs & ~have;
        if (known && missing) {
            results_text(b, sizeof b, missing);
            snprintf(err, errlen, "%s: [system] 'chain': '%s' needs %s, which no stage "
                                  "before it computes", WHERE(cs->stages[i].line),
                     s->p->id, b);
            return -1;
        }
        phase = k->leaves;
        have |= k->provides;
        c->provides |= k->provides;
        before = s->p->id;
        known = 1;
    }
    return 0;
}

/* ---- The chain ----------------------------------------------------------- */

/* What the chain's checks take from the system. */
static void chain_derive(chain *c)
{
    const config_system *cs = c->cs;
    c->d_o_m = cs->system.nominal_diameter_m;
    c->weight_n = (cs->system.load_mass_kg + cs->system.parachute_mass_kg) * CHUTE_G0;
    c->cd0 = cs->system.cd0;
}

/* Stage i refused the system (msg its reason): err points at the line. */
static void refusal(const config_system *cs, const stage *s, size_t i, const char *msg,
                    char *err, size_t errlen)
{
    /* The key's line where the file gives it, else its section's. */
    int line = cs->stages[i].section_line;
    const char *key = s->refused_key;
    for (size_t k = 0; *key && k < s->cfg->n_keys; k++)
        if (strcmp(s->cfg->keys[k].key, key) == 0)
            line = s->cfg->keys[k].line;
    /* A refusal about a host section's key ("[canopy] 'type': ...")
     * points at that key's line. */
    char host_section[16], host_key[72];
    if (!*key && sscanf(msg, "[%15[a-z]] '%71[a-z0-9_]'", host_section, host_key) == 2) {
        int at = config_host_line(cs, host_section, host_key);
        if (at != 0)
            line = at;
    }
    if (*key)
        snprintf(err, errlen, "%s: [%s] '%s': stage '%s' refused the system: %s",
                 WHERE(line), s->p->id, key, s->p->id,
                 msg[0] ? msg : "no reason given");
    else
        snprintf(err, errlen, "%s: stage '%s' refused the system: %s",
                 WHERE(line), s->p->id, msg[0] ? msg : "no reason given");
}

/* Stage i created with the host's services: 0, or -1 with err (the stage
 * refused the system, or declared a result it may not, or called a service
 * where it may not). */
static int create_stage(chain *c, size_t i, char *err, size_t errlen)
{
    const config_system *cs = c->cs;
    stage *s = &c->st[i];
    s->p = cs->stages[i].plugin;
    s->c = c;
    s->cfg = &cs->stages[i];
    s->index = i;
    s->host = chain_host_of(s);
    char msg[512] = "";
    c->declare_error[0] = '\0';
    c->misuse[0] = '\0'; /* mutate: '0' -> '1' is the same program: misuse is clear here: a stage that set it refused the system */
    c->creating = s;
    int rc = s->p->create(&s->host, &cs->system, cs->stages[i].config, &s->self, msg,
                          sizeof msg);
    c->creating = NULL;
    clean_message(msg, sizeof msg);
    if (rc == CHUTE_OK && (c->declare_error[0] || c->misuse[0])) {
        /* A refused declaration, or a service called where it may not
         * be, refuses the system, whatever create made of it. */
        s->p->destroy(s->self);
        rc = CHUTE_ERR_INPUT;
        snprintf(msg, sizeof msg, "%s", c->declare_error[0] ? c->declare_error : c->misuse);
    } else if (rc != CHUTE_OK && !msg[0] && (c->declare_error[0] || c->misuse[0])) {
        /* create gave up without a word (its declaration had no buffer
         * for the reason): the host's reason */
        snprintf(msg, sizeof msg, "%s", c->declare_error[0] ? c->declare_error : c->misuse);
    }
    if (rc != CHUTE_OK) {
        refusal(cs, s, i, msg, err, errlen);
        return -1;
    }
    return 0;
}

/* Stage i's contract and the host inputs it reads and replaces: 0, or -1
 * with err. */
static int take_contract(chain *c, size_t i, char *err, size_t errlen)
{
    const config_system *cs = c->cs;
    stage *s = &c->st[i];
    /* The contract: from a plugin whose struct reaches the callback. */
    if (s->p->hdr.minor >= 1 && s->p->hdr.size >= CHUTE_PLUGIN_SIZE_1_1 && s->p->contract) {
        s->contract = (chute_contract){.hdr = CHUTE_ABI_HEADER(chute_contract)};
        c->misuse[0] = '\0';
        int crc = s->p->contract(s->self, &s->contract);
        if (crc != CHUTE_OK || c->misuse[0]) {
            if (crc != CHUTE_OK)
                snprintf(err, errlen, "%s: stage '%s': its contract callback failed "
                                      "(status %d)", WHERE(cs->stages[i].line), s->p->id,
                         crc);
            else
                snprintf(err, errlen, "%s: stage '%s': %s", WHERE(cs->stages[i].line),
                         s->p->id, c->misuse);
            return -1;
        }
        s->has_contract = 1;
    }
    /* The host inputs it reads and replaces (ABI 1.5): a stage of an
     * earlier minor, or without a contract, reads them all. */
    if (!s->has_contract || s->p->hdr.minor < 5) {
        s->contract.ignores = 0;
        s->contract.replaces = 0;
    }
    s->reads = CHUTE_INPUTS_ALL & ~s->contract.ignores;
    s->contract.replaces &= CHUTE_INPUTS_ALL;
    /* an input a stage before replaced is that stage's, not the file's
     * (a pilot chute after a free fall's own terminal velocity) */
    s->reads &= ~c->replaces;
    c->inputs |= s->reads;
    c->replaces |= s->contract.replaces;
    return 0;
}

/* A member's strength given for a load no stage declares: -1 with err. */
static int members_declared(const chain *c, const config_system *cs, char *err, size_t errlen)
{
    for (size_t m = 0; m < cs->n_members; m++) {
        int found = 0;
        for (size_t k = 0; k < c->n_declared; k++)
            found |= c->declared[k].member == CHUTE_MEMBER_OTHER &&
                     strcmp(c->declared[k].member_name, cs->members[m].name) == 0;
        if (!found) {
            snprintf(err, errlen, "%s: [strength] unknown key '%s_strength': no stage of the "
                                  "chain declares a load on a member '%s'", 
                     WHERE(cs->members[m].line), cs->members[m].name, cs->members[m].name);
            return -1;
        }
    }
    return 0;
}

chain *chain_new(const config_system *cs, char *err, size_t errlen)
{
    chain *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    c->cs = cs;
    c->ld = cs->loader;
    for (size_t i = 0; i < cs->n_stages; i++) {
        if (create_stage(c, i, err, errlen) != 0) {
            chain_free(c);
            return NULL;
        }
        c->n = i + 1;
        loader_instance_created(c->ld);
        if (take_contract(c, i, err, errlen) != 0) {
            chain_free(c);
            return NULL;
        }
    }
    /* The launch speed, where a stage reads it. */
    if ((c->inputs & CHUTE_INPUT_SPEED) && !cs->speeds_given) {
        snprintf(err, errlen, "%s: [conditions] 'speeds' is required: stage '%s' reads the launch "
                              "speed (give speeds = 90 kt, or --speeds)",
                 WHERE(cs->conditions_line), chain_input_reader(c, CHUTE_INPUT_SPEED));
        chain_free(c);
        return NULL;
    }
    if (members_declared(c, cs, err, errlen) != 0) {
        chain_free(c);
        return NULL;
    }
    if (check_contracts(c, cs, err, errlen) != 0) {
        chain_free(c);
        return NULL;
    }
    chain_derive(c);
    return c;
}

void chain_keep_events(chain *c, int keep)
{
    c->events_off = !keep;
}

int chain_updatable(const chain *c)
{
    for (size_t i = 0; i < c->n; i++) {
        const chute_plugin *p = c->st[i].p;
        if (!(p->hdr.minor >= 3 && p->hdr.size >= CHUTE_PLUGIN_SIZE_1_3 && p->update))
            return 0;
    }
    return 1;
}

int chain_update(chain *c, char *err, size_t errlen)
{
    chain_derive(c);
    for (size_t i = 0; i < c->n; i++) {
        stage *s = &c->st[i];
        char msg[512];
        msg[0] = '\0'; /* not the whole buffer: this runs for every stage of every sample */
        c->misuse[0] = '\0';
        int rc = s->p->update(s->self, msg, sizeof msg);
        if (msg[0])
            clean_message(msg, sizeof msg);
        if (c->misuse[0]) {
            snprintf(err, errlen, "%s: %s", s->p->id, c->misuse);
            return CHUTE_ERR_INPUT;
        }
        if (rc != CHUTE_OK) {
            snprintf(err, errlen, "%s: %s", s->p->id, msg[0] ? msg : "update failed, giving no "
                                                                     "reason");
            return rc;
        }
    }
    return CHUTE_OK;
}

void chain_free(chain *c)
{
    if (!c)
        return;
    for (size_t i = c->n; i-- > 0;) {
        c->st[i].p->destroy(c->st[i].self);
        loader_instance_destroyed(c->ld);
    }
    free(c->events);
    free(c->names);
    free(c);
}

const chute_event *chain_events(const chain *c, size_t *n)
{
    *n = c->events_off ? 0 : c->n_events;
    return c->events;
}

size_t chain_declared_count(const chain *c)
{
    return c->n_declared;
}

const chain_declared *chain_declared_at(const chain *c, size_t i)
{
    return i < c->n_declared ? &c->declared[i] : NULL;
}

const double *chain_declared_values(const chain *c, uint64_t *have)
{
    *have = c->values_have;
    return c->values;
}

void chain_declared_keep(const chain *c, chain_declared_saved *s)
{
    memcpy(s->values, c->values, sizeof s->values);
    s->have = c->values_have;
}

void chain_declared_restore(chain *c, const chain_declared_saved *s)
{
    memcpy(c->values, s->values, sizeof c->values);
    c->values_have = s->have;
}

unsigned chain_provides(const chain *c)
{
    return c->provides;
}

unsigned chain_inputs(const chain *c)
{
    return c->inputs;
}

unsigned chain_replaces(const chain *c)
{
    return c->replaces;
}

const char *chain_input_reader(const chain *c, unsigned bit)
{
    for (size_t i = 0; i < c->n; i++)
        if (c->st[i].reads & bit)
            return c->st[i].p->id;
    return NULL;
}

const char *chain_input_replacer(const chain *c, unsigned bit)
{
    for (size_t i = 0; i < c->n; i++)
        if (c->st[i].contract.replaces & bit)
            return c->st[i].p->id;
    return NULL;
}

void chain_warn_unread(const chain *c, FILE *out)
{
    const config_system *cs = c->cs;
    char where[4200];
    if (!(c->inputs & CHUTE_INPUT_SPEED) && cs->speeds_line) {
        const char *by = chain_input_replacer(c, CHUTE_INPUT_SPEED);
        fprintf(out, "chuteperf: warning: %s: [conditions] 'speeds' is ignored: no stage of the "
                     "chain reads the launch speed",
                config_where(cs, cs->speeds_line, where, sizeof where));
        if (by)
            fprintf(out, " (%s deploys at a speed of its own, which V_o shows)", by);
        fputc('\n', out);
    }
    /* [canopy] k_factor is the canopy table's key of that name */
    const chute_param *t = config_host_table("canopy");
    for (int k = 0; t[k].key && k < 16; k++)
        if (strcmp(t[k].key, "k_factor") == 0 && cs->canopy_key_line[k] &&
            !(c->inputs & CHUTE_INPUT_K_FACTOR))
            fprintf(out, "chuteperf: warning: %s: [canopy] 'k_factor' is ignored: no stage of the "
                         "chain uses Eqn 4's K\n",
                    config_where(cs, cs->canopy_key_line[k], where, sizeof where));
}

/* ---- A case ---------------------------------------------------------------- */

/* Every number a stage may have written must be finite, and physical: no
 * time, speed, drag area or mass below zero, no computed result (a time, a
 * speed, a force, a rate of descent, x; a declared time, speed or force) at
 * or below zero, and the times in their order.  Returns the offending field,
 * or NULL. */
/* The state's numbers first_unphysical checks: where each lies, and the
 * result bit that says it is set (0: always set, and only not negative). */
static const struct state_field {
    const char *name;
    size_t offset;
    unsigned bit;
} state_fields[] = {
    {"t_s", offsetof(chute_state, t_s), 0},
    {"v_load_ms", offsetof(chute_state, v_load_ms), 0},
    {"v_pack_ms", offsetof(chute_state, v_pack_ms), 0},
    {"v_deploy_ms", offsetof(chute_state, v_deploy_ms), 0},
    {"pack_drag_area_m2", offsetof(chute_state, pack_drag_area_m2), 0},
    {"pack_mass_kg", offsetof(chute_state, pack_mass_kg), 0},
    {"primary_drag_area_m2", offsetof(chute_state, primary_drag_area_m2), 0},
    {"primary_mass_kg", offsetof(chute_state, primary_mass_kg), 0},
#define X(id, name, symbol, dim, field, column, help)                                          \
    {#field, offsetof(chute_state, field), CHUTE_HAVE_##id},
    CHUTE_RESULTS(X)
#undef X
    {"x_factor", offsetof(chute_state, x_factor), CHUTE_HAVE_F_O}};

/* the runs first_unphysical reads at once */
_Static_assert(offsetof(chute_state, primary_mass_kg) - offsetof(chute_state, t_s) ==
                   7 * sizeof(double),
               "the kinematics are a run of 8 doubles");
_Static_assert(offsetof(chute_state, x_factor) - offsetof(chute_state, t_dt_s) ==
                   CHUTE_RESULT_COUNT * sizeof(double),
               "the results and x are a run of doubles");

static double state_field_value(const chute_state *st, size_t i)
{
    double v;
    memcpy(&v, (const char *)st + state_fields[i].offset, sizeof v);
    return v;
}

static const char *first_unphysical(const chain *c, const chute_state *st, const char **why)
{
    /* every field at once, without a branch per field (this runs after each
     * stage of each case): the kinematics and the results are each a run of
     * doubles; the first bad field is looked for only when there is one */
    /* On the bits: a double is finite and not negative when its bits, as an
     * unsigned integer, lie below those of infinity (-0 is passed to the
     * exact look, which lets it through); finite and positive when its bits
     * less one do. */
    const uint64_t inf_bits = 0x7FF0000000000000u;
    uint64_t kin[8], res[CHUTE_RESULT_COUNT + 1], top = 0;
    memcpy(kin, &st->t_s, sizeof kin);
    memcpy(res, (const char *)st + offsetof(chute_state, t_dt_s), sizeof res);
    for (size_t i = 0; i < 8; i++)
        top = kin[i] > top ? kin[i] : top;
    unsigned need = (st->have & ((1u << CHUTE_RESULT_COUNT) - 1)) |
                    ((st->have & CHUTE_HAVE_F_O) ? 1u << CHUTE_RESULT_COUNT : 0u);
    for (size_t i = 0; i <= CHUTE_RESULT_COUNT; i++) {
        uint64_t b = ((need >> i) & 1) ? res[i] - 1 : 0; /* +0 wraps round: bad */
        top = b > top ? b : top;
    }
    int bad = top >= inf_bits - 1; /* the kinematics' bound, or the results' less one */
    for (size_t i = 0; bad && i < sizeof state_fields / sizeof state_fields[0]; i++) {
        double v = state_field_value(st, i);
        unsigned bit = state_fields[i].bit;
        if (bit != 0 && !(st->have & bit))
            continue;
        if (!isfinite(v)) {
            *why = "a non-finite";
            return state_fields[i].name;
        }
        if (bit == 0 ? v < 0.0 : !(v > 0.0)) {
            *why = bit == 0 ? "a negative" : "a zero or negative";
            return state_fields[i].name;
        }
    }
    const unsigned dt_o = CHUTE_HAVE_T_DT | CHUTE_HAVE_T_O, o_t = CHUTE_HAVE_T_O | CHUTE_HAVE_T_T;
    *why = "an out-of-order";
    if ((st->have & dt_o) == dt_o && !(st->t_o_s > st->t_dt_s))
        return "t_o_s (not after t_dt_s)";
    if ((st->have & o_t) == o_t && !(st->t_t_s > st->t_o_s))
        return "t_t_s (not after t_o_s)";
    for (size_t k = 0; k < c->n_declared; k++) {
        if (!(c->values_have & ((uint64_t)1 << k)))
            continue;
        double v = c->values[k];
        /* an angle may be zero or negative (a path above the horizontal) */
        int positive = c->declared[k].dim != CHUTE_DIM_NONE && c->declared[k].dim != CHUTE_DIM_ANGLE;
        if (!isfinite(v) || (positive && !(v > 0.0))) {
            *why = isfinite(v) ? "a zero or negative" : "a non-finite";
            return c->declared[k].name;
        }
    }
    return NULL;
}

static int run_stages(chain *c, double release_altitude_m, double landing_altitude_m,
                      double v0_ms, chute_state *st, char *err, size_t errlen);

int chain_run(chain *c, double release_altitude_m, double landing_altitude_m, double v0_ms,
              chute_state *st, char *err, size_t errlen)
{
    int rc = run_stages(c, release_altitude_m, landing_altitude_m, v0_ms, st, err, errlen);
    c->current = NULL;
    /* A failed case has no results: what the stages computed before the
     * failure is no number to print (its events stay, for the timeline). */
    if (rc != CHUTE_OK) {
        st->have = 0;
        c->values_have = 0;
    }
    return rc;
}

/* A case's conditions, which are the host's: the stages may not write them. */
typedef struct case_conditions {
    double release_altitude_m, landing_altitude_m, v0_ms, rho_kgm3;
} case_conditions;

/* The state a case begins from, and the chain's record of the case cleared. */
static void case_state(chain *c, const case_conditions *k, chute_state *st)
{
    /* The conditions are const for stages: the state is made whole, all
     * but ABI 1.0's event array, which nothing reads (its count is zeroed). */
    memset(st, 0, offsetof(chute_state, events));
    st->hdr = (chute_abi_header)CHUTE_ABI_HEADER(chute_state);
    memcpy((char *)st + offsetof(chute_state, release_altitude_m), &k->release_altitude_m,
           sizeof(double));
    memcpy((char *)st + offsetof(chute_state, landing_altitude_m), &k->landing_altitude_m,
           sizeof(double));
    memcpy((char *)st + offsetof(chute_state, v0_ms), &k->v0_ms, sizeof(double));
    memcpy((char *)st + offsetof(chute_state, rho_kgm3), &k->rho_kgm3, sizeof(double));
    st->phase = CHUTE_PHASE_RELEASED;
    st->v_load_ms = st->v_pack_ms = st->v_deploy_ms = k->v0_ms;
    st->n_events = 0;
    st->event_sink = chain_host_event;
    st->event_ctx = c;
    st->v0_used_ms = NAN; /* the case's V_o, unless a stage replaces it */
    c->n_events = 0;
    c->last_event_t = 0.0;
    c->event_error = NULL;
    c->values_have = 0;
    c->current = NULL;
    c->misuse[0] = '\0';
    c->n_warnings = c->warnings_dropped = 0;
}

/* Whether stage s may start from the case's phase with its results. */
static int stage_may_start(const stage *s, const chute_state *st, int phase, char *err,
                           size_t errlen)
{
    char a[200], b[200];
    /* Checked before any case where the stages before it state theirs;
     * after one that states none (ABI 1.0), here. */
    if (s->has_contract && !(s->contract.accepts & CHUTE_PHASE_BIT(phase))) {
        phases_text(a, sizeof a, s->contract.accepts);
        snprintf(err, errlen, "%s: the stage starts from %s, and the case is at %s", s->p->id,
                 a, phase_name(phase));
        return CHUTE_ERR_INPUT;
    }
    if (s->has_contract && (s->contract.needs & ~st->have)) {
        results_text(b, sizeof b, s->contract.needs & ~st->have);
        snprintf(err, errlen, "%s: the stage needs %s, which no stage before it computed",
                 s->p->id, b);
        return CHUTE_ERR_INPUT;
    }
    return CHUTE_OK;
}

/* Stage s's run returned rc (msg its reason): the services it misused, its
 * bad events, the conditions it wrote, its failure. */
static int stage_ran(const chain *c, const stage *s, const chute_state *st,
                     const case_conditions *k, int rc, const char *msg, char *err, size_t errlen)
{
    if (c->misuse[0]) {
        snprintf(err, errlen, "%s: %s", s->p->id, c->misuse);
        return CHUTE_ERR_INPUT;
    }
    if (c->event_error) {
        snprintf(err, errlen, "%s: the stage recorded a bad event: %s", s->p->id,
                 c->event_error);
        return CHUTE_ERR_PHYSICS;
    }
    /* A stage built against ABI 1.0, whose conditions were not const,
     * may have written them. */
    /* (by their bits: a launch speed no stage reads is NaN) */
    if (memcmp(&st->release_altitude_m, &k->release_altitude_m, sizeof(double)) != 0 ||
        memcmp(&st->landing_altitude_m, &k->landing_altitude_m, sizeof(double)) != 0 ||
        memcmp(&st->v0_ms, &k->v0_ms, sizeof(double)) != 0 ||
        memcmp(&st->rho_kgm3, &k->rho_kgm3, sizeof(double)) != 0 ||
        st->hdr.size != sizeof(chute_state) || st->event_sink != chain_host_event ||
        st->event_ctx != c) {
        snprintf(err, errlen, "%s: the stage wrote the case's conditions, which are the "
                              "host's", s->p->id);
        return CHUTE_ERR_INPUT;
    }
    if (rc != CHUTE_OK) {
        snprintf(err, errlen, "%s: %s", s->p->id, msg[0] ? msg : "failed, giving no reason");
        return rc;
    }
    return CHUTE_OK;
}

/* The launch speed used in place of V_o is the stage's to set only
 * where its contract replaces the speed, and then a speed a
 * deployment can have (the conditions' own range). */
static int launch_speed_ok(const stage *s, const chute_state *st, double v0_used, char *err,
                           size_t errlen)
{
    if (memcmp(&st->v0_used_ms, &v0_used, sizeof(double)) != 0) {
        int replaces = s->has_contract && (s->contract.replaces & CHUTE_INPUT_SPEED);
        if (!replaces) {
            snprintf(err, errlen, "%s: the stage set the launch speed it deployed at "
                                  "(v0_used_ms), and its contract does not replace the "
                                  "speed", s->p->id);
            return CHUTE_ERR_INPUT;
        }
        if (!(st->v0_used_ms > 0.0 && st->v0_used_ms <= CHAIN_MAX_SPEED_MS)) {
            snprintf(err, errlen, "%s: the stage left the launch speed it deployed at "
                                  "(v0_used_ms) %g m/s, not a speed from 0 to %g m/s",
                     s->p->id, st->v0_used_ms, CHAIN_MAX_SPEED_MS);
            return CHUTE_ERR_PHYSICS;
        }
    }
    return CHUTE_OK;
}

/* What stage s left, from phase: the phase and results its contract
 * says, each number physical, a filling some opening has. */
static int stage_left(const chain *c, const stage *s, const chute_state *st, int phase,
                      unsigned had, char *err, size_t errlen)
{
    char b[200];
    /* Phases only advance; a stage does what its contract says. */
    if (st->phase < phase || st->phase > CHUTE_PHASE_DOWN) {
        snprintf(err, errlen, "%s: the stage left the case at phase %d, %s, after %s",
                 s->p->id, st->phase,
                 st->phase < phase ? "back before where it started" : "which does not exist",
                 phase_name(phase));
        return CHUTE_ERR_INPUT;
    }
    if (s->has_contract && st->phase != s->contract.leaves) {
        snprintf(err, errlen, "%s: the stage's contract says it leaves %s, but it left %s",
                 s->p->id, phase_name(s->contract.leaves), phase_name(st->phase));
        return CHUTE_ERR_INPUT;
    }
    if (s->has_contract && (s->contract.provides & ~st->have)) {
        results_text(b, sizeof b, s->contract.provides & ~st->have);
        snprintf(err, errlen, "%s: the stage's contract says it computes %s, but it did not",
                 s->p->id, b);
        return CHUTE_ERR_INPUT;
    }
    const char *why = NULL;
    const char *bad = first_unphysical(c, st, &why);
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
    return CHUTE_OK;
}

/* Eqn 2 and the filling equations carry no gravity: they describe a
 * system that drag slows, not one slower than its own rate of descent,
 * whose speed gravity sets (the T-10 at 0.2 kt). */
static int drag_slows(const chain *c, const chute_state *st, char *err, size_t errlen)
{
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

static int run_stages(chain *c, double release_altitude_m, double landing_altitude_m,
                      double v0_ms, chute_state *st, char *err, size_t errlen)
{
    double rho = chain_system_density(c, release_altitude_m);
    case_conditions k = {release_altitude_m, landing_altitude_m, v0_ms, rho};
    case_state(c, &k, st);
    const sounding *air = c->cs->sounding;
    if (air && sounding_covers(air, &air->thermo, "temperature and pressure",
                               landing_altitude_m, release_altitude_m, err, errlen) != 0)
        return CHUTE_ERR_INPUT; /* a case beyond the day's air (--altitudes, a sample) */
    if (!(st->rho_kgm3 > 0.0)) {
        snprintf(err, errlen, "no air density at %g m", release_altitude_m);
        return CHUTE_ERR_INPUT;
    }
    chute_record_event(st, "release", 0.0, v0_ms, v0_ms, NAN);
    for (size_t i = 0; i < c->n; i++) {
        const stage *s = &c->st[i];
        char msg[512];
        msg[0] = '\0'; /* not the whole buffer: this runs for every stage of every case */
        unsigned had = st->have;
        int phase = st->phase;
        double v0_used = st->v0_used_ms;
        int rc = stage_may_start(s, st, phase, err, errlen);
        if (rc != CHUTE_OK)
            return rc;
        if (c->capture) {
            memcpy(&c->capture[i], st, sizeof *st);
            c->captured = i + 1;
            if (i == c->capture_stop)
                return CHUTE_OK; /* the hand-over wanted ends here */
        }
        c->current = s;
        rc = s->p->run(s->self, st, msg, sizeof msg);
        c->current = NULL;
        if (msg[0])
            clean_message(msg, sizeof msg);
        if ((rc = stage_ran(c, s, st, &k, rc, msg, err, errlen)) != CHUTE_OK ||
            (rc = launch_speed_ok(s, st, v0_used, err, errlen)) != CHUTE_OK ||
            (rc = stage_left(c, s, st, phase, had, err, errlen)) != CHUTE_OK)
            return rc;
    }
    return drag_slows(c, st, err, errlen);
}

/* ---- For simulate ----------------------------------------------------------- */

int chain_run_capture(chain *c, size_t stop, double release_altitude_m, double landing_altitude_m,
                      double v0_ms, chute_state *before, size_t *reached, chute_state *st,
                      char *err, size_t errlen)
{
    c->capture = before;
    c->capture_stop = stop;
    c->captured = 0;
    int rc = chain_run(c, release_altitude_m, landing_altitude_m, v0_ms, st, err, errlen);
    *reached = c->captured;
    c->capture = NULL;
    return rc;
}

size_t chain_stage_count(const chain *c)
{
    return c->n;
}

const char *chain_stage_id(const chain *c, size_t i)
{
    return i < c->n ? c->st[i].p->id : NULL;
}

const chute_simulation *chain_stage_simulation(const chain *c, size_t i)
{
    if (i >= c->n)
        return NULL;
    const chute_plugin *p = c->st[i].p;
    return p->hdr.minor >= 4 && p->hdr.size >= CHUTE_PLUGIN_SIZE_1_4 ? p->simulation : NULL;
}

const char *chain_stage_file(const chain *c, size_t i)
{
    return i < c->n ? loader_plugin_path(c->ld, c->st[i].p) : NULL;
}

const char *chain_stage_text_problem(const chain *c, size_t i, const char *s)
{
    if (i >= c->n)
        return "is of no stage";
    return loader_text_problem(c->ld, c->st[i].p, s);
}

void *chain_stage_self(const chain *c, size_t i)
{
    return i < c->n ? c->st[i].self : NULL;
}

int chain_stage_leaves(const chain *c, size_t i)
{
    return i < c->n && c->st[i].has_contract ? c->st[i].contract.leaves : -1;
}
