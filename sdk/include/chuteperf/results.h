/* chuteperf plugin ABI: results and contracts.  The built-in results and
 * the bits that say which a case has, the results a stage declares beside
 * them, the phases of a deployment, and the stage contract (what a stage
 * accepts, leaves, needs and provides), with the macros that define a
 * contract callback.  Included by <chuteperf/plugin.h>. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_RESULTS_H
#define CHUTEPERF_SDK_RESULTS_H

/* ---- Results ------------------------------------------------------------ */

/* The built-in results, one line each: id, name (the CSV column's stem and
 * the JSON key), symbol (the table's heading), dimension, the field of
 * chute_state, the place in the report's columns, help.  The list is the
 * order of the state's fields and of the CHUTE_HAVE_* bits, frozen with each
 * minor; a new result is appended (in a new list of its minor). */
#define CHUTE_RESULTS_1_0(X)                                                            \
    X(T_DT, t_dt, "t_Dt", CHUTE_DIM_TIME, t_dt_s, 2,                                  \
      "line deployment time: release to line stretch (Eqn 17)")                        \
    X(V_S, v_s, "V_s", CHUTE_DIM_SPEED, v_s_ms, 0,                                    \
      "snatch velocity: the load's speed at line stretch (Eqns 2a, 10, 13)")           \
    X(F_S, f_s, "F_s", CHUTE_DIM_FORCE, f_s_n, 6, "snatch force (Eqns 14-16)")        \
    X(T_F, t_f, "t_f", CHUTE_DIM_TIME, t_f_s, 3,                                      \
      "canopy filling time (Eqns 3, 18; Section XI)")                                  \
    X(F_O, f_o, "F_o", CHUTE_DIM_FORCE, f_o_n, 7, "opening force (Eqn 4)")            \
    X(T_O, t_o, "t_o", CHUTE_DIM_TIME, t_o_s, 4,                                      \
      "opening time: release to full open (Eqn 5)")                                    \
    X(V_E, v_e, "V_e", CHUTE_DIM_SPEED, v_e_ms, 1, "rate of descent (Eqn 6)")         \
    X(T_T, t_t, "t_T", CHUTE_DIM_TIME, t_t_s, 5, "total time down (Eqn 7)")

/* Every built-in result (1.1 adds none). */
#define CHUTE_RESULTS(X) CHUTE_RESULTS_1_0(X)

/* Index of each built-in result: CHUTE_RESULT_T_DT, ... */
enum {
#define CHUTE_X_INDEX(id, name, symbol, dim, field, column, help) CHUTE_RESULT_##id,
    CHUTE_RESULTS(CHUTE_X_INDEX)
#undef CHUTE_X_INDEX
    CHUTE_RESULT_COUNT
};

/* Bits of chute_state.have: which results have been computed
 * (CHUTE_HAVE_T_DT = 1 << CHUTE_RESULT_T_DT, ...; as in 1.0). */
enum {
#define CHUTE_X_BIT(id, name, symbol, dim, field, column, help) \
    CHUTE_HAVE_##id = 1u << CHUTE_RESULT_##id,
    CHUTE_RESULTS(CHUTE_X_BIT)
#undef CHUTE_X_BIT
    CHUTE_HAVE_NONE_ = 0
};

/* The load a declared result is on, for the margins of safety. */
typedef enum chute_member {
    CHUTE_MEMBER_NONE = 0,  /* not a load on a member: no margin */
    CHUTE_MEMBER_LINES = 1, /* the suspension lines, Z P' */
    CHUTE_MEMBER_RISERS = 2, /* the risers, [strength] riser_strength */
    CHUTE_MEMBER_OTHER = 3   /* another member: its strength is
                                [strength] <member>_strength */
} chute_member;

/* A result a stage adds to the built-in ones (chute_host.declare_result).
 * Its strings need live only during the call, anywhere in memory: the host
 * copies them.  A chain declares at most 64 results. */
typedef struct chute_result_decl {
    chute_abi_header hdr;
    const char *name;     /* [a-z0-9_]+, at most 64 bytes, unique in the chain: the
                             CSV column's stem (name_lbf, name_n, name_s, ...) and
                             the JSON key.  Not a built-in result's name, nor one of
                             the output's own columns or keys (file, error, x,
                             lines, ...), nor beginning "margin_", nor ending in a
                             unit suffix ("_lbf", "_s", ...) */
    const char *symbol;   /* the table's heading, at most 16 bytes, e.g.
                             "F_o,drogue" (NULL or "": the name) */
    chute_dimension dim;
    const char *help;     /* one line, at most 199 bytes, no trailing full stop */
    int member;           /* chute_member: a force on a member has a margin */
    const char *member_name; /* CHUTE_MEMBER_OTHER: [a-z0-9_]+, at most 64 bytes, not
                                a member the host's [strength] keys name (riser,
                                extraction_line, lines, ...) */
} chute_result_decl;

#define CHUTE_RESULT_DECL_SIZE_1_1 CHUTE_SIZE_THROUGH(chute_result_decl, member_name)

/* Deployment phase reached, in order. */
typedef enum chute_phase {
    CHUTE_PHASE_RELEASED = 0,     /* load just left the aircraft / system at V_o */
    CHUTE_PHASE_DEPLOYING = 1,    /* pack separated from the load, lines paying out */
    CHUTE_PHASE_LINE_STRETCH = 2, /* suspension lines taut: filling may begin */
    CHUTE_PHASE_OPEN = 3,         /* canopy fully inflated */
    CHUTE_PHASE_DOWN = 4          /* on the ground */
} chute_phase;

/* ---- The stage contract (ABI 1.1) ---------------------------------------- */

/* What a stage accepts and leaves, stated once after create, so that a chain
 * whose stages do not join is refused before any case runs (`check`).  The
 * host holds the stage to it in every case: a case whose stage leaves
 * another phase, or lacks a result it provides, fails.  Phases only
 * advance: `leaves` is no earlier than any phase it accepts. */
#if CHUTE_TARGET_MINOR >= 5
/* ABI 1.5: host inputs of the system file (a key no stage of the chain
 * reads is not required, and one given is warned about).  A stage says the
 * ones it does not read, so that a stage which says nothing (of an earlier
 * minor, or recompiled unchanged) reads them all.
 *
 * `ignores` and `replaces` are independent.  An input the chain reads is one
 * some stage does not ignore, before any stage earlier in the chain replaced
 * it: a stage that replaces an input takes it over for the stages after it,
 * which no longer count as its readers.  For the launch speed:
 *   - ignores SPEED, replaces SPEED (a free fall's computed terminal
 *     velocity): the stage neither reads the file's speeds nor needs them;
 *     unless a stage before it reads them, speeds are not required, each
 *     altitude is one case, v0_ms is NaN, a file that gives speeds is warned
 *     about, and the stage sets v0_used_ms to the speed it deploys at;
 *   - replaces SPEED without ignoring it: the stage reads the case's v0_ms
 *     (speeds stay required, one case per speed) and deploys at a speed of
 *     its own derived from it, which it sets in v0_used_ms; the report shows
 *     that as V_o and the file's speed beside it (v0_input);
 *   - ignores SPEED alone: it reads no speed and sets none (a stage after
 *     the hand-off, such as line_deployment).
 * A stage may set v0_used_ms only where its contract replaces SPEED, to a
 * speed above 0 and at most 2000 m/s; otherwise the case fails.  Replacing
 * CHUTE_INPUT_K_FACTOR has no field of its own: the stages after it then no
 * longer read the file's k_factor. */
#define CHUTE_INPUT_SPEED (1u << 0)    /* [conditions] speeds: the case's launch speed,
                                          chute_state.v0_ms, or the speeds of the
                                          released state (after a stage that replaced
                                          it, the speeds are that stage's) */
#define CHUTE_INPUT_K_FACTOR (1u << 1) /* [canopy] k_factor: Eqn 4's K */
#define CHUTE_INPUTS_ALL (CHUTE_INPUT_SPEED | CHUTE_INPUT_K_FACTOR)
#endif

typedef struct chute_contract {
    chute_abi_header hdr;
    unsigned accepts;   /* the phases it may start from: bits 1u << chute_phase */
    int leaves;         /* the phase it leaves (chute_phase) */
    unsigned needs;     /* CHUTE_HAVE_* bits it reads, computed by a stage before it */
    unsigned provides;  /* CHUTE_HAVE_* bits it sets in every computed case */
#if CHUTE_TARGET_MINOR >= 5
    /* ABI 1.5 (where hdr.size reaches them; zero, as the host leaves them:
     * reads every input, replaces none).  CHUTE_INPUT_* bits: the inputs it
     * does not read, and the ones it replaces (it sets the matching field
     * of the state: v0_used_ms for the speed). */
    unsigned ignores;
    unsigned replaces;
#endif
} chute_contract;

#define CHUTE_CONTRACT_SIZE_1_1 CHUTE_SIZE_THROUGH(chute_contract, provides)
#if CHUTE_TARGET_MINOR >= 5
#define CHUTE_CONTRACT_SIZE_1_5 CHUTE_SIZE_THROUGH(chute_contract, replaces)
#endif
#define CHUTE_PHASE_BIT(phase) (1u << (phase))

/* A contract by its named fields, those not named zero (as the host leaves
 * them: no results needed or provided, every input read):
 *     CHUTE_CONTRACT(sail_contract, .accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_LINE_STRETCH),
 *                    .leaves = CHUTE_PHASE_LINE_STRETCH, .needs = CHUTE_HAVE_V_S)
 * defines `static int sail_contract(void *self, chute_contract *out)`.
 * CHUTE_CONTRACT_OF(fn, type, s, ...) is the same for a contract that
 * depends on the instance, which the fields read as `const type *s`:
 *     CHUTE_CONTRACT_OF(ff_contract, free_fall, s, ...,
 *                       .replaces = s->computed ? CHUTE_INPUT_SPEED : 0)
 * The fields are written in one assignment that keeps the host's header. */
#define CHUTE_CONTRACT(fn, ...)                                                       \
    static int fn(void *self, chute_contract *out)                                   \
    {                                                                                \
        (void)self;                                                                  \
        *out = (chute_contract){.hdr = out->hdr, __VA_ARGS__};                       \
        return CHUTE_OK;                                                             \
    }
#define CHUTE_CONTRACT_OF(fn, type, s, ...)                                           \
    static int fn(void *self, chute_contract *out)                                   \
    {                                                                                \
        const type *s = self;                                                        \
        (void)s;                                                                     \
        *out = (chute_contract){.hdr = out->hdr, __VA_ARGS__};                       \
        return CHUTE_OK;                                                             \
    }

/* Defines `static int FN(void *self, chute_contract *out)` for a stage whose
 * contract does not depend on its instance:
 *     CHUTE_FIXED_CONTRACT(sail_contract, CHUTE_PHASE_BIT(CHUTE_PHASE_LINE_STRETCH),
 *                          CHUTE_PHASE_LINE_STRETCH, CHUTE_HAVE_V_S, 0)
 * (accepts, leaves, needs, provides, as in chute_contract; CHUTE_CONTRACT
 * names them). */
#if CHUTE_TARGET_MINOR >= 5
#define CHUTE_FIXED_CONTRACT(fn, accepts_, leaves_, needs_, provides_)                \
    CHUTE_FIXED_CONTRACT_INPUTS(fn, accepts_, leaves_, needs_, provides_, 0, 0)

/* ABI 1.5: the same with the host inputs it does not read (ignores_) and
 * the ones it replaces (replaces_), CHUTE_INPUT_* bits (CHUTE_FIXED_CONTRACT:
 * none, it reads every input). */
#define CHUTE_FIXED_CONTRACT_INPUTS(fn, accepts_, leaves_, needs_, provides_, ignores_,    \
                                    replaces_)                                             \
    static int fn(void *self, chute_contract *out)                                   \
    {                                                                                \
        (void)self;                                                                  \
        out->accepts = (accepts_);                                                   \
        out->leaves = (leaves_);                                                     \
        out->needs = (needs_);                                                       \
        out->provides = (provides_);                                                 \
        out->ignores = (ignores_);                                                   \
        out->replaces = (replaces_);                                                 \
        return CHUTE_OK;                                                             \
    }
#else
#define CHUTE_FIXED_CONTRACT(fn, accepts_, leaves_, needs_, provides_)                \
    CHUTE_CONTRACT(fn, .accepts = (accepts_), .leaves = (leaves_), .needs = (needs_),  \
                   .provides = (provides_))
#endif

#endif /* CHUTEPERF_SDK_RESULTS_H */
