/* What chain.c and its host services (chain_host.c) share: a stage as the
 * host holds it, and the chain.  Internal to engine/. */
#ifndef CHUTEPERF_CHAIN_INTERNAL_H
#define CHUTEPERF_CHAIN_INTERNAL_H

#include "engine/chain.h"

#include "chuteperf/plugin.h"
#include "system/config.h"

#include <stddef.h>
#include <stdint.h>

struct chain;

/* What the host gives one stage: its context is the stage itself. */
typedef struct stage {
    const chute_plugin *p;
    void *self;
    struct chain *c;
    const config_stage *cfg;
    chute_host host;
    size_t index;                      /* its place in the chain */
    char refused_key[72];              /* refuse_key from create, or "" */
    int has_contract;
    chute_contract contract;
    unsigned reads; /* the host inputs it reads (CHUTE_INPUT_*) */
} stage;

#define CHAIN_ATM_MEMO 4

/* The name an event slot shows, with the string it was made from: the next
 * case's event in that slot, from the same stage, the same pointer and the
 * same bytes, is the same name, and is neither checked nor copied again (a
 * case records the same few literals every time). */
typedef struct event_name {
    char shown[CHAIN_EVENT_NAME];
    char raw[CHAIN_EVENT_NAME]; /* the bytes it was made from ("" when cut: no memo) */
    const char *src;
    const void *by; /* the stage that recorded it */
} event_name;

struct chain {
    size_t n;
    loader *ld; /* counts the instances, so it never unloads a plugin under one */
    const config_system *cs;
    stage st[CONFIG_MAX_CHAIN];
    chain_declared declared[CHAIN_MAX_DECLARED];
    size_t n_declared;
    char declare_error[256]; /* a declaration refused, for chain_new */
    const stage *creating;   /* the stage whose create (or contract) runs */
    size_t owner[CHAIN_MAX_DECLARED]; /* the stage that declared each result */
    unsigned provides;
    /* For the checks that a case is one the method describes */
    double d_o_m;      /* D_o, of the fill distance */
    double weight_n;   /* W_b + W_p, of Eqn 6; NaN without a [load] */
    double cd0;
    /* The case being run: its stage, events and declared values. */
    const stage *current;
    chute_event *events;
    event_name *names; /* each event's name, as shown, and where it came from */
    size_t n_events, cap_events;
    const char *event_error; /* why the events are bad: the case fails */
    char event_why[200];
    char misuse[200]; /* a host service called where it may not be: the case fails */
    double values[CHAIN_MAX_DECLARED];
    uint64_t values_have;
    int events_off;      /* chain_keep_events(c, 0): the events are counted, not kept */
    double last_event_t; /* the time of the last event, while they are off */
    unsigned inputs, replaces; /* the stages' host inputs (CHUTE_INPUT_*) */
    /* chain_run_capture: where each stage's state before it goes, or NULL */
    chute_state *capture;
    size_t captured, capture_stop;
    /* system_density's memo: the standard atmosphere at recent altitudes */
    double atm_alt[CHAIN_ATM_MEMO], atm_t[CHAIN_ATM_MEMO], atm_p[CHAIN_ATM_MEMO];
    size_t atm_n, atm_next;
    /* The case's warnings (chute_host.case_warning), "<stage>: <message>". */
    char warnings[CHUTE_CASE_WARNINGS][CHAIN_WARNING];
    size_t n_warnings, warnings_dropped;
};

/* The host's services to stage s (chute_host), s their context. */
chute_host chain_host_of(stage *s);

/* The sink of chute_record_event (its context the chain). */
void chain_host_event(void *ctx, const chute_event *e);

#endif
