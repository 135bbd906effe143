/* A system's chain of stages: created once per system, run once per case.
 *
 * chain_new creates every stage, takes the results they declare and their
 * contracts, and refuses a chain whose stages do not join before any case
 * runs.  chain_run runs one case; the case's events and the values of the
 * declared results are the chain's until the next chain_run. */
#ifndef CHUTEPERF_CHAIN_H
#define CHUTEPERF_CHAIN_H

#include "chuteperf/plugin.h"
#include "system/config.h"

#include <stddef.h>
#include <stdio.h>
#include <stdint.h>

typedef struct chain chain;

/* Results the stages of one chain may declare, and events one case may have
 * (a stage recording more fails its case, saying so). */
#define CHAIN_MAX_DECLARED 64
#define CHAIN_MAX_EVENTS 10000
#define CHAIN_MAX_SPEED_MS 2000.0 /* [conditions] speeds' range: a launch speed a stage may give */
/* An event's name is copied into the chain, cut at this many bytes. */
#define CHAIN_EVENT_NAME 128

/* A result a stage declared (chute_host.declare_result). */
typedef struct chain_declared {
    char name[65];
    char symbol[17];       /* at most 16 bytes: a column heading */
    chute_dimension dim;
    char help[200];
    int member;            /* chute_member */
    char member_name[65];  /* CHUTE_MEMBER_OTHER */
    const char *stage;     /* the id of the stage that declared it */
} chain_declared;

/* Create every stage of the system's chain.  Returns NULL with err
 * ("file:line: ..."). */
chain *chain_new(const config_system *cs, char *err, size_t errlen);
void chain_free(chain *c);

/* Run one case through the chain.  On failure returns the status and err
 * names the stage; the state then holds no results (have = 0) and no
 * declared value is set, only the events recorded before the failure. */
int chain_run(chain *c, double release_altitude_m, double landing_altitude_m, double v0_ms,
              chute_state *st, char *err, size_t errlen);

/* The last case's warnings (chute_host.case_warning): warning i, "<stage>:
 * <message>", or NULL past the last; *n kept, *dropped beyond them. */
#define CHAIN_WARNING 640
const char *chain_warning(const chain *c, size_t i, size_t *n, size_t *dropped);

/* The last case's events, in order. */
const chute_event *chain_events(const chain *c, size_t *n);

/* The declared results, and the last case's values of them (SI; bit i of
 * *have set where result i is). */
size_t chain_declared_count(const chain *c);
const chain_declared *chain_declared_at(const chain *c, size_t i);
const double *chain_declared_values(const chain *c, uint64_t *have);

/* The declared values of the last case, kept (chain_declared_keep) and put
 * back (chain_declared_restore), around a run whose values are not the
 * case's (a simulation's closed-form hand-over). */
typedef struct chain_declared_saved {
    double values[CHAIN_MAX_DECLARED];
    uint64_t have;
} chain_declared_saved;
void chain_declared_keep(const chain *c, chain_declared_saved *s);
void chain_declared_restore(chain *c, const chain_declared_saved *s);

/* The built-in results (CHUTE_HAVE_* bits) the chain's contracts say it
 * computes; every bit where a stage states no contract (ABI 1.0). */
unsigned chain_provides(const chain *c);

/* The host inputs (CHUTE_INPUT_*) the chain's stages read and replace (a
 * stage of ABI 1.0 to 1.4 reads them all), the first stage that reads or
 * replaces one (NULL: none), and the warnings for the inputs the file gives
 * that no stage reads, each naming the file, line and key. */
unsigned chain_inputs(const chain *c);
unsigned chain_replaces(const chain *c);
const char *chain_input_reader(const chain *c, unsigned bit);
const char *chain_input_replacer(const chain *c, unsigned bit);
void chain_warn_unread(const chain *c, FILE *out);

/* Atmosphere used by the host: US Standard Atmosphere 1976. */
double chain_density(double altitude_m);

/* The density of the chain's system's atmosphere at a geometric altitude:
 * the standard one, or with [atmosphere] temperature_offset, a day warmer by
 * that much at the standard pressure, rho = p / (R (T + dT)). */
double chain_system_density(chain *c, double altitude_m);
/* The altitudes (m) the system's atmosphere covers: the standard one's, or
 * its sounding's temperature and pressure; and what it is, for a message
 * ("the atmosphere model", "the sounding FILE"). */
void chain_air_span(const chain *c, double *lo_m, double *hi_m, const char **what);

/* chain_run, keeping in before[i] the state each stage i began from (the
 * closed form's hand-over), *reached of them: all of them where every stage
 * ran, whatever the case's status.  It stops, with CHUTE_OK, when it has
 * kept the state stage `stop` begins from, without running it or any after
 * it (stop >= the stage count: the whole chain). */
int chain_run_capture(chain *c, size_t stop, double release_altitude_m, double landing_altitude_m,
                      double v0_ms, chute_state *before, size_t *reached, chute_state *st,
                      char *err, size_t errlen);

/* The stages, for simulate: their number, ids, simulation callbacks (NULL
 * for a stage without: one of an ABI before 1.4, or that takes no part),
 * instances, and the phase each leaves (-1: no contract). */
size_t chain_stage_count(const chain *c);
const char *chain_stage_id(const chain *c, size_t i);
const chute_simulation *chain_stage_simulation(const chain *c, size_t i);
void *chain_stage_self(const chain *c, size_t i);
/* The file stage i's plugin was loaded from; NULL for a built-in stage. */
const char *chain_stage_file(const chain *c, size_t i);
/* What is wrong with a string stage i's plugin hands the host (NULL: it is
 * a readable string of the plugin's object or of libchuteperf, as every
 * name a plugin gives must be), as loader_text_problem says it. */
const char *chain_stage_text_problem(const chain *c, size_t i, const char *s);
int chain_stage_leaves(const chain *c, size_t i);

/* Whether the cases' events are kept (the default) for chain_events, or
 * only checked (Monte Carlo, which reports none of them). */
void chain_keep_events(chain *c, int keep);

/* Whether every stage has an update callback (ABI 1.3). */
int chain_updatable(const chain *c);

/* After the system's or a stage's config values changed in place (a Monte
 * Carlo sample): every stage's update.  Only where chain_updatable; the
 * other chains are made anew.  Returns CHUTE_OK, or the status with err
 * naming the stage. */
int chain_update(chain *c, char *err, size_t errlen);

#endif
