/* A system's chain of stages: created once per system, run once per case. */
#ifndef CHUTEPERF_CHAIN_H
#define CHUTEPERF_CHAIN_H

#include "chuteperf/plugin.h"
#include "config.h"

#include <stddef.h>

typedef struct chain chain;

/* Create every stage of the system's chain.  Returns NULL with err. */
chain *chain_new(const config_system *cs, char *err, size_t errlen);
void chain_free(chain *c);

/* Run one case through the chain.  On failure returns the status and err
 * names the stage; the state then holds no results (have = 0), only the
 * events recorded before the failure. */
int chain_run(const chain *c, double release_altitude_m, double landing_altitude_m,
              double v0_ms, chute_state *st, char *err, size_t errlen);

/* Atmosphere used by the host: US Standard Atmosphere 1976. */
double chain_density(double altitude_m);

#endif
