/* chuteperf plugin ABI: the version every boundary struct carries, the
 * status codes, the minor a plugin is built for (CHUTE_TARGET_MINOR) and the
 * deprecation markers.  Included by <chuteperf/plugin.h>, which defines
 * CHUTE_ABI_MAJOR and CHUTE_ABI_MINOR; the rules and the history of each
 * minor are in the project's docs/abi.md.
 *
 * Growth.  Every struct that crosses the boundary starts with a
 * `chute_abi_header` {major, minor, size}.  Within a major, fields are only
 * ever appended; each released size is frozen under a name
 * (CHUTE_PLUGIN_SIZE_1_0, ...).  The host accepts a plugin whose major equals
 * its own, whose minor is not newer, and whose size is at least the frozen
 * size of the minor it declares; a field appended after that minor is absent
 * from it (the host reads it as NULL).  So a plugin built against any
 * released header of this major keeps loading in every later host; the
 * headers of each release are kept verbatim in the project's tests/abi/. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_ABI_H
#define CHUTEPERF_SDK_ABI_H

#include <stddef.h>
#include <stdint.h>

/* The minor a plugin is built for: today's unless the author asks for an
 * older one (-DCHUTE_TARGET_MINOR=3: a plugin for a 1.3 host).  The plugin's
 * headers then say that minor, its structs have that minor's size, and what
 * a later minor added is not declared, so a use of it fails to compile
 * instead of failing to load.  1.0 is not a target: its lists and events
 * were laid out otherwise (build against 1.0's own header for it). */
#ifndef CHUTE_TARGET_MINOR
#define CHUTE_TARGET_MINOR CHUTE_ABI_MINOR
#endif
#if CHUTE_TARGET_MINOR < 1 || CHUTE_TARGET_MINOR > CHUTE_ABI_MINOR
#error "CHUTE_TARGET_MINOR must be between 1 and this SDK's CHUTE_ABI_MINOR"
#endif

/* Head of every boundary struct. */
typedef struct chute_abi_header {
    uint16_t major; /* CHUTE_ABI_MAJOR the struct was built against */
    uint16_t minor; /* the minor it was built for: CHUTE_TARGET_MINOR */
    uint32_t size;  /* sizeof the struct as its builder saw it, bytes */
} chute_abi_header;

#define CHUTE_ABI_HEADER(type) \
    { CHUTE_ABI_MAJOR, CHUTE_TARGET_MINOR, (uint32_t)sizeof(type) }

/* The size of a struct through `field`: what it measured in the minor that
 * ended with that field (fields are appended, never moved). */
#define CHUTE_SIZE_THROUGH(type, field) (offsetof(type, field) + sizeof(((type *)0)->field))

/* Status codes returned across the boundary. */
typedef enum chute_status {
    CHUTE_OK = 0,
    CHUTE_ERR_INPUT = 1,    /* the system cannot be modelled as described */
    CHUTE_ERR_PHYSICS = 2,  /* this case cannot happen as modelled (no root, ...) */
    CHUTE_ERR_NUMERIC = 3,  /* a solve failed to converge */
    CHUTE_ERR_MEMORY = 4
} chute_status;

#if defined(__GNUC__)
#define CHUTE_EXPORT __attribute__((visibility("default")))
#else
#define CHUTE_EXPORT
#endif

/* A callback's parameter it does not read (most stages never fail in run,
 * and never read err): `char *err CHUTE_UNUSED`, in place of a (void) line
 * per parameter. */
#if defined(__GNUC__)
#define CHUTE_UNUSED __attribute__((unused))
#else
#define CHUTE_UNUSED
#endif

/* ABI 1.0's leftovers stay declared, so that old sources build unchanged
 * and with -Werror.  An author who wants to find them in a plugin builds it
 * with -DCHUTE_WARN_DEPRECATED: each use is then a compiler warning (a
 * type, a field or a function: the deprecated attribute; a macro: a
 * warning where it is expanded). */
#if defined(CHUTE_WARN_DEPRECATED) && defined(__GNUC__)
#define CHUTE_DEPRECATED(why) __attribute__((deprecated(why)))
#else
#define CHUTE_DEPRECATED(why)
#endif
/* (A macro: GCC warns where the macro expands, by the pragma in it; clang,
 * whose -Werror leaves that pragma a warning, by its own pragma, which the
 * header of the macro gives: CHUTE_CLANG_DEPRECATED_MACROS.) */
#if defined(CHUTE_WARN_DEPRECATED) && defined(__GNUC__) && !defined(__clang__)
#define CHUTE_DEPRECATED_MACRO_(text) _Pragma(#text)
#define CHUTE_DEPRECATED_MACRO(why) CHUTE_DEPRECATED_MACRO_(GCC warning why)
#else
#define CHUTE_DEPRECATED_MACRO(why)
#endif
#if defined(CHUTE_WARN_DEPRECATED) && defined(__clang__) && __clang_major__ >= 14
#define CHUTE_CLANG_DEPRECATED_MACROS 1
#endif

#endif /* CHUTEPERF_SDK_ABI_H */
