/* Deliberately broken plugins for the loader tests: one source, compiled once
 * per defect with -DDEFECT_<NAME> and -DPLUGIN_ID="\"<name>\"" (and
 * -DDECLARED_ID="\"<id>\"" to declare another id than the file's).  The
 * pointer defects point outside the plugin (a small address, or libc's
 * `environ`) or at the wrong kind of memory; the text defects put what must
 * not reach a terminal into a string the host prints. */
#include <chuteperf/plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

/* Data of libc (or of the program, after a copy relocation): mapped and
 * readable, but not the plugin's. */
extern char **environ;
#define OUTSIDE_DATA ((const void *)&environ)

typedef int (*create_fn)(const chute_host *, const chute_system *, const void *, void **, char *,
                         size_t);
typedef int (*run_fn)(void *, chute_state *, char *, size_t);

/* Unused where a defect puts something else in its place. */
#define MAYBE_UNUSED __attribute__((unused))

typedef struct cfg {
    double a;
    int mode;
    unsigned set; /* a CHUTE_PARAM_CHOICES (ABI 1.2) */
} cfg;

#if defined(DEFECT_CHOICE_OUTSIDE)
MAYBE_UNUSED static const char *const choices[] = {"one", (const char *)0x1000, NULL};
#elif defined(DEFECT_CHOICE_ESCAPE)
MAYBE_UNUSED static const char *const choices[] = {"one", "t\x1b]0;pwned\x07", NULL};
#else
MAYBE_UNUSED static const char *const choices[] = {"one", "two", NULL};
#endif

#if defined(DEFECT_SET_ALL)
MAYBE_UNUSED static const char *const set_choices[] = {"red", "all", NULL};
#elif defined(DEFECT_SET_TOO_MANY)
MAYBE_UNUSED static const char *const set_choices[] = {
    "c0",  "c1",  "c2",  "c3",  "c4",  "c5",  "c6",  "c7",  "c8",  "c9",  "c10",
    "c11", "c12", "c13", "c14", "c15", "c16", "c17", "c18", "c19", "c20", "c21",
    "c22", "c23", "c24", "c25", "c26", "c27", "c28", "c29", "c30", "c31", "c32", NULL};
#else
MAYBE_UNUSED static const char *const set_choices[] = {"red", "green", NULL};
#endif
#if defined(DEFECT_SET_DEFAULT_EMPTY)
#define SET_DEFAULT 0
#elif defined(DEFECT_SET_DEFAULT_BEYOND)
#define SET_DEFAULT 4
#else
#define SET_DEFAULT 3
#endif
#ifdef DEFECT_SET_RANGE
#define SET_MAX 1
#else
#define SET_MAX 0
#endif

#if defined(DEFECT_CHOICES_OUTSIDE)
#define CHOICES ((const char *const *)0x3000)
#elif defined(DEFECT_CHOICES_LIBC)
#define CHOICES ((const char *const *)OUTSIDE_DATA)
#elif defined(DEFECT_CHOICES_MISALIGNED)
#define CHOICES ((const char *const *)((const char *)choices + 1))
#else
#define CHOICES choices
#endif

#if defined(DEFECT_KEY_OUTSIDE)
#define KEY_A ((const char *)0x2000)
#elif defined(DEFECT_KEY_ESCAPE)
#define KEY_A "a\x1b[2J"
#else
#define KEY_A "a"
#endif

#if defined(DEFECT_HELP_OUTSIDE)
#define HELP_A ((const char *)OUTSIDE_DATA)
#elif defined(DEFECT_HELP_NEWLINE)
#define HELP_A "a length\nsecond line"
#elif defined(DEFECT_HELP_ESCAPE)
#define HELP_A "a length \x1b[31mred"
#elif defined(DEFECT_HELP_TRUNCATED_UTF8)
#define HELP_A "a length \xe2\x82"
#else
#define HELP_A "a length"
#endif

MAYBE_UNUSED static const chute_param params[] = {
    {KEY_A, HELP_A, CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH, CHUTE_PARAM_DEFAULT, 0, 10,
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
#ifdef DEFECT_UNUSED_DEFAULT
    {"b", "a required value with a default", CHUTE_PARAM_REAL, CHUTE_DIM_NONE,
     CHUTE_PARAM_REQUIRED, 0, 10, 5, NULL, offsetof(cfg, a)},
#endif
    {"mode", "a choice", CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0,
#ifdef DEFECT_CHOICE_RANGE
     2,
#else
     1,
#endif
#ifdef DEFECT_BAD_ENUM_DEFAULT
     2,
#else
     0,
#endif
     CHOICES, offsetof(cfg, mode)},
    {"set", "a set of choices", CHUTE_PARAM_CHOICES, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0,
     SET_MAX, SET_DEFAULT, set_choices, offsetof(cfg, set)},
    CHUTE_PARAM_END};

MAYBE_UNUSED static int b_create(const chute_host *host, const chute_system *sys,
                                 const void *config, void **self, char *err, size_t errlen)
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
MAYBE_UNUSED static int b_run(void *self, chute_state *st, char *err, size_t errlen)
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

MAYBE_UNUSED static void b_destroy(void *self)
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

#if defined(DEFECT_WRONG_ID)
#define ID "another_id"
#elif defined(DECLARED_ID)
#define ID DECLARED_ID
#elif defined(DEFECT_ID_OUTSIDE)
#define ID ((const char *)0x1000)
#elif defined(DEFECT_ID_BINARY)
/* In the plugin and terminated, but no id: and not to be printed raw. */
static const unsigned char binary_id[] = {0x1b, '[', '2', 'J', 0xff, 'x', 0};
#define ID ((const char *)binary_id)
#else
#define ID PLUGIN_ID
#endif

#if defined(DEFECT_SUMMARY_LIBC)
#define SUMMARY ((const char *)OUTSIDE_DATA)
#elif defined(DEFECT_SUMMARY_ESCAPE)
#define SUMMARY "a summary that clears the screen \x1b[2J"
#elif defined(DEFECT_SUMMARY_TAB)
#define SUMMARY "a summary\twith a tab"
#elif defined(DEFECT_SUMMARY_DEL)
#define SUMMARY "a summary with DEL \x7f"
#elif defined(DEFECT_SUMMARY_C1)
#define SUMMARY "a summary with CSI \xc2\x9b"
#elif defined(DEFECT_SUMMARY_BAD_UTF8)
#define SUMMARY "a summary in Latin-1: caf\xe9"
#elif defined(DEFECT_SUMMARY_OVERLONG)
#define SUMMARY "an overlong slash \xc0\xaf"
#elif defined(DEFECT_SUMMARY_SURROGATE)
#define SUMMARY "a surrogate \xed\xa0\x80"
#elif defined(DEFECT_SUMMARY_BIDI)
#define SUMMARY "a summary that reverses \xe2\x80\xae what follows"
#elif defined(DEFECT_SUMMARY_ISOLATE)
#define SUMMARY "a summary that isolates \xe2\x81\xa7 what follows"
#elif defined(DEFECT_UTF8_OK)
/* Not a defect: UTF-8 the checks must let through. */
#define SUMMARY "valid UTF-8: 10 % flat \xe2\x80\x94 Haak \xc2\xa7 4, \xc2\xbd ft, \xf0\x9f\xaa\x82, " \
                "the least of three and four bytes: \xe0\xa0\x80 \xf0\x90\x80\x80"
#else
#define SUMMARY "a deliberately broken plugin for the loader tests"
#endif

#if defined(DEFECT_PARAMS_OUTSIDE)
#define PARAMS ((const chute_param *)0x1000)
#elif defined(DEFECT_PARAMS_LIBC)
#define PARAMS ((const chute_param *)OUTSIDE_DATA)
#elif defined(DEFECT_PARAMS_MISALIGNED)
#define PARAMS ((const chute_param *)((const char *)params + 4))
#else
#define PARAMS params
#endif

#if defined(DEFECT_CONFIG_HUGE)
#define CONFIG_SIZE ((size_t)1 << 40)
#else
#define CONFIG_SIZE sizeof(cfg)
#endif

#if defined(DEFECT_CREATE_LIBC)
#define CREATE ((create_fn)(uintptr_t)OUTSIDE_DATA)
#elif defined(DEFECT_CREATE_SMALL)
#define CREATE ((create_fn)(uintptr_t)0x1000)
#else
#define CREATE b_create
#endif

#if defined(DEFECT_NO_RUN)
#define RUN NULL
#elif defined(DEFECT_RUN_DATA)
/* A callback that points at the plugin's own data, not its code. */
#define RUN ((run_fn)(uintptr_t)params)
#else
#define RUN b_run
#endif

#if defined(DEFECT_DESTROY_FREE)
/* Code, but libc's: a callback must be the plugin's own. */
#define DESTROY free
#else
#define DESTROY b_destroy
#endif

/* ABI 1.4's simulation: a struct without its begin, one with a 1.3 header,
 * one outside the plugin. */
#if defined(DEFECT_SIM_NO_BEGIN) || defined(DEFECT_SIM_OLD_HEADER)
static int b_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b, char *err,
                        size_t errlen)
{
    (void)self, (void)p, (void)b, (void)err, (void)errlen;
    return CHUTE_OK;
}
static int b_sim_event(void *self, chute_sim_point *p, int *ends, char *err, size_t errlen)
{
    (void)self, (void)p, (void)ends, (void)err, (void)errlen;
    return CHUTE_OK;
}
static const chute_simulation b_simulation = {
#if defined(DEFECT_SIM_OLD_HEADER)
    .hdr = {CHUTE_ABI_MAJOR, 3, (uint32_t)sizeof(chute_simulation)},
#else
    .hdr = CHUTE_ABI_HEADER(chute_simulation),
#endif
    .bodies = b_sim_bodies,
    .event = b_sim_event};
#define SIMULATION (&b_simulation)
#elif defined(DEFECT_SIM_OUTSIDE)
#define SIMULATION ((const chute_simulation *)0x10)
#else
#define SIMULATION NULL
#endif

/* ABI 1.5's notes: one on a key the plugin does not have, one whose typical
 * value holds an escape, a table outside the plugin. */
#if defined(DEFECT_NOTE_UNKNOWN_KEY)
static const chute_param_note b_notes[] = {{"no_such_key", NULL, "1", "here"}, CHUTE_NOTE_END};
#define NOTES b_notes
#elif defined(DEFECT_NOTE_ESCAPE)
static const chute_param_note b_notes[] = {{"a", NULL, "1\033[2J", "here"}, CHUTE_NOTE_END};
#define NOTES b_notes
#elif defined(DEFECT_NOTE_OUTSIDE)
#define NOTES ((const chute_param_note *)0x10)
#else
#define NOTES NULL
#endif

/* Not CHUTE_PLUGIN_DEFINE: the header and the symbol's name are what the
 * defects change. */
CHUTE_EXPORT const chute_plugin ENTRY_NAME = {
    .hdr = {PLUGIN_MAJOR, PLUGIN_MINOR, (uint32_t)PLUGIN_SIZE},
    .id = ID,
    .summary = SUMMARY,
    .params = PARAMS,
    .config_size = CONFIG_SIZE,
    .create = CREATE,
    .run = RUN,
    .destroy = DESTROY,
    .simulation = SIMULATION,
    .notes = NOTES};
