/* chuteperf plugin ABI: what the host offers a stage (log, density,
 * declared results, refusals, warnings about a case).  Included by
 * <chuteperf/plugin.h>. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_HOST_H
#define CHUTEPERF_SDK_HOST_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

typedef enum chute_log_level {
    CHUTE_LOG_ERROR = 0,
    CHUTE_LOG_WARNING = 1,
    CHUTE_LOG_INFO = 2,
    CHUTE_LOG_DEBUG = 3
} chute_log_level;

/* What the host offers a plugin.  Passed to create(); valid until destroy().
 * A service appended in a later minor is there when the host's size reaches
 * it (the host is never older than the plugin it loads). */
typedef struct chute_host {
    chute_abi_header hdr;
    void *ctx; /* pass back as the first argument */
    /* A message for the user, prefixed with the system file and the stage's
     * id by the host, which ends and cleans it (at most a line).  From
     * create() and destroy() only: run() never logs. */
    void (*log)(void *ctx, int level, const char *message);
    /* Air density at a geometric altitude (m), kg/m^3, from the host's
     * atmosphere model.  Any time. */
    double (*density)(void *ctx, double altitude_m);
    /* ABI 1.1.  From create() only: declare a result of this stage's,
     * reported beside the built-in ones (the table, CSV, JSON, in the output's
     * units; a load on a member takes part in the margins).  Returns its
     * handle (>= 0), or -1 with the reason in err (a name another stage of
     * the chain declares, a bad name; err may be NULL, errlen then unread):
     * the system is then refused, whatever create returns, with the reason.
     * Called elsewhere, it fails the system or the case. */
    int (*declare_result)(void *ctx, const chute_result_decl *decl, char *err, size_t errlen);
    /* ABI 1.1.  From run() only, with a handle this stage's declare_result
     * returned: the value (SI) of the result for this case (finite; a time,
     * speed or force above zero); a result not set is not computed for the
     * case.  Called from create, or with another handle, it fails the
     * system or the case. */
    void (*set_result)(void *ctx, int handle, double value);
    /* ABI 1.1.  From create() only, before it fails: the key of the stage's
     * section the refusal is about (one of its parameters; another name is
     * ignored), so the message points at its line.  Called from run, it
     * fails the case. */
    void (*refuse_key)(void *ctx, const char *key);
#if CHUTE_TARGET_MINOR >= 2
    /* ABI 1.2.  From run() only: a warning about this case (a law or method
     * used outside the range of its data), at most a line; the host copies
     * it and prints it after the case with the file, the case and the
     * stage's id.  A case keeps its first CHUTE_CASE_WARNINGS warnings and
     * says how many more there were.  Called from create, it fails the
     * system. */
    void (*case_warning)(void *ctx, const char *message);
#endif
} chute_host;

#if CHUTE_TARGET_MINOR >= 3
/* ABI 1.3: refuse_key where there is a host to tell: the checks a stage's
 * create and update share pass NULL from update, which may call no host
 * service (the refusal's message is then the sample's error). */
#define CHUTE_REFUSE_KEY(host, key)                                                    \
    do {                                                                               \
        if (host)                                                                      \
            (host)->refuse_key((host)->ctx, (key));                                    \
    } while (0)
#endif

#define CHUTE_HOST_SIZE_1_0 CHUTE_SIZE_THROUGH(chute_host, density)
#define CHUTE_HOST_SIZE_1_1 CHUTE_SIZE_THROUGH(chute_host, refuse_key)
#if CHUTE_TARGET_MINOR >= 2
#define CHUTE_HOST_SIZE_1_2 CHUTE_SIZE_THROUGH(chute_host, case_warning)
#define CHUTE_CASE_WARNINGS 8
#endif

#if defined(__GNUC__)
#define CHUTE_PRINTF_(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define CHUTE_PRINTF_(fmt, args)
#endif

/* A refusal from create or update about one key, in one call: the key told
 * to the host where there is one (CHUTE_REFUSE_KEY: update passes NULL),
 * the message (printf-style) into err, and CHUTE_ERR_INPUT returned:
 *     return chute_refuse_key(host, "drag_area", err, errlen, "...", ...); */
static inline int chute_refuse_key(const chute_host *host, const char *key, char *err,
                                   size_t errlen, const char *fmt, ...) CHUTE_PRINTF_(5, 6);
static inline int chute_refuse_key(const chute_host *host, const char *key, char *err,
                                   size_t errlen, const char *fmt, ...)
{
    if (host)
        host->refuse_key(host->ctx, key);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return CHUTE_ERR_INPUT;
}

#if CHUTE_TARGET_MINOR >= 2
/* A warning about the case from run (printf-style, at most 255 bytes), where
 * the host has the service: a host is never older than the plugin, so from
 * ABI 1.2 it always has; the check keeps the header's promise for a plugin
 * that declares an older minor by hand. */
static inline void chute_case_warningf(const chute_host *host, const char *fmt, ...)
    CHUTE_PRINTF_(2, 3);
static inline void chute_case_warningf(const chute_host *host, const char *fmt, ...)
{
    if (!host || host->hdr.size < CHUTE_HOST_SIZE_1_2)
        return;
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    host->case_warning(host->ctx, msg);
}
#endif

#endif /* CHUTEPERF_SDK_HOST_H */
