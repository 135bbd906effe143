/* A stage of ABI 1.1 that misuses the host's services and lies in its
 * contract, one way per `mode` (tests/e2e/contracts.sh): every misuse must fail
 * the system at check or the case at run, naming the stage and what it did,
 * never pass as a number.  Built three times: `liar`; `liar_twin`
 * (-DTWIN), a second instance for the results of another stage; and
 * `liar_nc` (-DNO_CONTRACT), a stage that states no contract, as a 1.0 one.
 *
 * Honest, it stands after inflation: it accepts full open, leaves full open,
 * needs F_o and declares one force, `<id>_load`, on the member `link`. */
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#if defined(TWIN)
#define ID "liar_twin"
#define RESULT "liar_twin_load"
#elif defined(NO_CONTRACT)
#define ID "liar_nc"
#define RESULT "liar_nc_load"
#else
#define ID "liar"
#define RESULT "liar_load"
#endif

enum {
    HONEST,
    PROVIDES_LIE,     /* says it computes t_T and V_e; does not */
    LEAVES_LIE,       /* says it leaves the landing; leaves full open */
    REGRESS,          /* goes back to line stretch */
    DECLARE_IN_RUN,   /* declare_result from run */
    DECLARE_IN_CONTRACT,
    SET_OTHER,        /* set_result on the handle after its own (the next stage's) */
    SET_BAD_HANDLE,   /* set_result(-1) */
    SET_IN_CREATE,
    REFUSE_IN_RUN,
    REFUSE_UNKNOWN,   /* refuse_key("no_such_key"), then fails create */
    ACCEPTS_NONE,
    ACCEPTS_GARBAGE,
    LEAVES_GARBAGE,
    LEAVES_BEFORE,    /* accepts full open, leaves line stretch */
    CONTRACT_FAILS,
    NAME_RESERVED,    /* a result named "file" */
    NAME_SUFFIX,      /* "peak_lbf": another result's column */
    NAME_MARGIN,      /* "margin_f_o" */
    NAME_LONG,        /* 70 characters */
    NAME_BUILT_AT_RUN_TIME, /* a name in a local buffer: fine */
    MEMBER_RISER,     /* the member "riser": [strength] riser_strength is the risers' */
    SYMBOL_LONG,
    MEMBER_BOGUS,
    ACCEPTS_LANDED,   /* starts from the landing: cannot follow inflation */
    SET_PAST_END,     /* set_result on the handle after the last declared */
    NO_BUFFER,        /* a reserved name declared with no buffer for the reason */
    HELP_ESCAPE,      /* a help text with a terminal escape */
    NAME_SYSTEM,      /* a result named "system", the first column */
    SYMBOL_ONE,       /* a symbol of one character: fine */
    DIM_COUNT         /* the dimension CHUTE_DIM_COUNT_, one past the last */
};

static const char *const modes[] = {
    "honest", "provides_lie", "leaves_lie", "regress", "declare_in_run", "declare_in_contract",
    "set_other", "set_bad_handle", "set_in_create", "refuse_in_run", "refuse_unknown",
    "accepts_none", "accepts_garbage", "leaves_garbage", "leaves_before", "contract_fails",
    "name_reserved", "name_suffix", "name_margin", "name_long", "name_built_at_run_time",
    "member_riser", "symbol_long", "member_bogus", "accepts_landed", "set_past_end",
    "no_buffer", "help_escape", "name_system", "symbol_one", "dim_count", NULL};

typedef struct liar_config {
    int mode;
} liar_config;

static const chute_param params[] = {
    {"mode", "how the stage misbehaves", CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT,
     0, 30, 0, modes, offsetof(liar_config, mode)},
    CHUTE_PARAM_END};

typedef struct liar {
    const chute_host *host;
    int mode, handle;
} liar;

static int l_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    (void)sys;
    const liar_config *c = config;
    liar *s = calloc(1, sizeof *s);
    if (!s)
        return chute_refuse(err, errlen, CHUTE_ERR_MEMORY, "out of memory");
    s->host = host;
    s->mode = c->mode;
    char local[64];
    const char *name = RESULT;
    if (s->mode == NAME_RESERVED)
        name = "file";
    else if (s->mode == NAME_SYSTEM)
        name = "system";
    else if (s->mode == NAME_SUFFIX)
        name = "peak_lbf";
    else if (s->mode == NAME_MARGIN)
        name = "margin_f_o";
    else if (s->mode == NAME_LONG)
        name = "a_name_of_seventy_characters_is_longer_than_any_column_should_be_xxxxx";
    else if (s->mode == NAME_BUILT_AT_RUN_TIME) {
        for (size_t i = 0; RESULT[i]; i++)
            local[i] = RESULT[i], local[i + 1] = '\0';
        name = local;
    }
    chute_result_decl d = {.hdr = CHUTE_ABI_HEADER(chute_result_decl),
                           .name = name,
                           .symbol = s->mode == SYMBOL_LONG  ? "F_a_symbol_far_too_long_for_a_table"
                                     : s->mode == SYMBOL_ONE ? "L"
                                                             : "F_link",
                           .dim = s->mode == DIM_COUNT ? CHUTE_DIM_COUNT_ : CHUTE_DIM_FORCE,
                           .help = s->mode == HELP_ESCAPE ? "load \x1b[2J on the link"
                                                          : "load on the link: a tenth of F_o",
                           .member = s->mode == MEMBER_BOGUS ? 77 : CHUTE_MEMBER_OTHER,
                           .member_name = s->mode == MEMBER_RISER ? "riser" : "link"};
    if (s->mode == NO_BUFFER)
        d.name = "file"; /* refused; the reason has nowhere to go but the host's message */
    s->handle = s->mode == NO_BUFFER ? host->declare_result(host->ctx, &d, NULL, 64)
                                     : host->declare_result(host->ctx, &d, err, errlen);
    if (s->handle < 0) {
        free(s);
        return CHUTE_ERR_INPUT;
    }
    if (s->mode == SET_IN_CREATE)
        host->set_result(host->ctx, s->handle, 1.0);
    if (s->mode == REFUSE_UNKNOWN) {
        host->refuse_key(host->ctx, "no_such_key");
        free(s);
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "refused on purpose");
    }
    *self = s;
    return CHUTE_OK;
}

static int l_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    liar *s = self;
    const chute_host *h = s->host;
    if (s->mode == REGRESS)
        st->phase = CHUTE_PHASE_LINE_STRETCH;
    if (s->mode == DECLARE_IN_RUN) {
        chute_result_decl d = {.hdr = CHUTE_ABI_HEADER(chute_result_decl), .name = "late",
                               .dim = CHUTE_DIM_NONE, .help = "declared too late"};
        char e[128];
        h->declare_result(h->ctx, &d, e, sizeof e);
    }
    if (s->mode == REFUSE_IN_RUN)
        h->refuse_key(h->ctx, "mode");
    int handle = s->mode == SET_OTHER || s->mode == SET_PAST_END ? s->handle + 1
                 : s->mode == SET_BAD_HANDLE                     ? -1
                                                                 : s->handle;
    if (st->have & CHUTE_HAVE_F_O)
        h->set_result(h->ctx, handle, 0.1 * st->f_o_n);
    return CHUTE_OK;
}

#ifndef NO_CONTRACT
static int l_contract(void *self, chute_contract *out)
{
    liar *s = self;
    out->accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_OPEN);
    out->leaves = CHUTE_PHASE_OPEN;
    out->needs = CHUTE_HAVE_F_O;
    out->provides = 0;
    switch (s->mode) {
    case PROVIDES_LIE: out->provides = CHUTE_HAVE_V_E | CHUTE_HAVE_T_T; break;
    case LEAVES_LIE: out->leaves = CHUTE_PHASE_DOWN; break;
    case ACCEPTS_NONE: out->accepts = 0; break;
    case ACCEPTS_GARBAGE: out->accepts = 0xFFFFFFFFu; break;
    case LEAVES_GARBAGE: out->leaves = 99; break;
    case ACCEPTS_LANDED:
        out->accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_DOWN);
        out->leaves = CHUTE_PHASE_DOWN;
        break;
    case LEAVES_BEFORE: out->leaves = CHUTE_PHASE_LINE_STRETCH; break;
    case CONTRACT_FAILS: return CHUTE_ERR_INPUT;
    case DECLARE_IN_CONTRACT: {
        chute_result_decl d = {.hdr = CHUTE_ABI_HEADER(chute_result_decl), .name = "late",
                               .dim = CHUTE_DIM_NONE, .help = "declared too late"};
        char e[128];
        s->host->declare_result(s->host->ctx, &d, e, sizeof e);
        break;
    }
    default: break;
    }
    return CHUTE_OK;
}
#endif

static void l_destroy(void *self)
{
    free(self);
}

#ifdef NO_CONTRACT
CHUTE_PLUGIN_DEFINE(.id = ID, .summary = "test: a stage that misuses the host (no contract)",
                    .params = params, .config_size = sizeof(liar_config), .create = l_create,
                    .run = l_run, .destroy = l_destroy);
#else
CHUTE_PLUGIN_DEFINE(.id = ID, .summary = "test: a stage that misuses the host, or lies",
                    .params = params, .config_size = sizeof(liar_config), .create = l_create,
                    .run = l_run, .destroy = l_destroy, .contract = l_contract);
#endif
