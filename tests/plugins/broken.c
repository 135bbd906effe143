/* Deliberately broken plugins for the loader tests: one source, compiled once
 * per defect with -DDEFECT_<NAME> and -DPLUGIN_ID="\"<name>\"". */
#include <chuteperf/plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct cfg {
    double a;
    int mode;
} cfg;

static const char *const choices[] = {"one", "two", NULL};

static const chute_param params[] = {
    {"a", "a length", CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH, CHUTE_PARAM_DEFAULT, 0, 10,
#ifdef DEFECT_BAD_DEFAULT
     50,
#else
     1,
#endif
     NULL,
#ifdef DEFECT_BAD_OFFSET
     sizeof(cfg)
#else
     offsetof(cfg, a)
#endif
    },
#ifdef DEFECT_DUP_KEY
    {"a", "the same key again", CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, 0,
     NULL, offsetof(cfg, a)},
#endif
    {"mode", "a choice", CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 0,
#ifdef DEFECT_BAD_ENUM_DEFAULT
     2,
#else
     0,
#endif
     choices, offsetof(cfg, mode)},
    CHUTE_PARAM_END};

static int b_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    (void)host;
    (void)sys;
    (void)config;
#ifdef DEFECT_CREATE_ERROR
    (void)self;
    snprintf(err, errlen, "this plugin refuses every system");
    return CHUTE_ERR_INPUT;
#else
    (void)err;
    (void)errlen;
    *self = malloc(1);
    return *self ? CHUTE_OK : CHUTE_ERR_MEMORY;
#endif
}

#ifndef DEFECT_NO_RUN
static int b_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)self;
#if defined(DEFECT_RUN_ERROR)
    (void)st;
    snprintf(err, errlen, "deliberate failure for the test");
    return CHUTE_ERR_PHYSICS;
#elif defined(DEFECT_WRITES_NAN)
    (void)err;
    (void)errlen;
    st->v_load_ms = NAN;
    return CHUTE_OK;
#else
    (void)err;
    (void)errlen;
    (void)st;
    return CHUTE_OK;
#endif
}
#endif

static void b_destroy(void *self)
{
    free(self);
}

#if defined(DEFECT_NO_ENTRY)
#define ENTRY_NAME chute_plugin_entry
#elif defined(DEFECT_V2_SYMBOL)
#define ENTRY_NAME chute_plugin_entry_v2
#else
#define ENTRY_NAME chute_plugin_entry_v1
#endif

#ifndef PLUGIN_MAJOR
#define PLUGIN_MAJOR CHUTE_ABI_MAJOR
#endif
#ifndef PLUGIN_MINOR
#define PLUGIN_MINOR CHUTE_ABI_MINOR
#endif
#ifndef PLUGIN_SIZE
#define PLUGIN_SIZE sizeof(chute_plugin)
#endif

CHUTE_EXPORT const chute_plugin ENTRY_NAME = {
    {PLUGIN_MAJOR, PLUGIN_MINOR, (uint32_t)PLUGIN_SIZE},
#ifdef DEFECT_WRONG_ID
    "another_id",
#else
    PLUGIN_ID,
#endif
    "a deliberately broken plugin for the loader tests",
    params,
    sizeof(cfg),
    b_create,
#ifdef DEFECT_NO_RUN
    NULL,
#else
    b_run,
#endif
    b_destroy};
