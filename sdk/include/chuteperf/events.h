/* chuteperf plugin ABI: the events of a deployment, for `chuteperf
 * timeline`.  A stage records one with chute_record_event (<chuteperf/
 * stage.h>), which gives it to the host (ABI 1.1: every event, without a
 * limit).  Included by <chuteperf/plugin.h>. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_EVENTS_H
#define CHUTEPERF_SDK_EVENTS_H

/* One event of the deployment sequence, for `chuteperf timeline`.  A value
 * the method does not model at that instant is NaN (shown as not modelled). */
typedef struct chute_event {
    const char *what;    /* what happened: "lines stretched (snatch)" */
    double t_s;          /* time since release */
    double v_load_ms;    /* speed of the load (primary body) */
    double v_canopy_ms;  /* speed of the pack or canopy (secondary body) */
    double force_n;      /* force in the suspension lines */
} chute_event;

/* Deprecated, ABI 1.0: the size of the state's events array (16 in place,
 * the rest dropped).  From 1.1 chute_record_event gives every event to the
 * host, without a limit, and the host reads no array. */
#define CHUTE_EVENTS_1_0 16
#define CHUTE_MAX_EVENTS \
    CHUTE_DEPRECATED_MACRO("CHUTE_MAX_EVENTS is ABI 1.0's; events have no limit") \
    CHUTE_EVENTS_1_0
#ifdef CHUTE_CLANG_DEPRECATED_MACROS
#pragma clang deprecated(CHUTE_MAX_EVENTS, "ABI 1.0's; events have no limit")
#endif

#endif /* CHUTEPERF_SDK_EVENTS_H */
