/* chuteperf plugin ABI: a stage's parameters, the keys of its INI section
 * (the parameter table), and the notes `describe` and `new` give on them.
 * Included by <chuteperf/plugin.h>. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_PARAMS_H
#define CHUTEPERF_SDK_PARAMS_H

#include <stddef.h>

/* Physical dimension of a parameter.  The host converts the INI value (which
 * must carry a unit when the dimension is not NONE) to the SI unit given. */
typedef enum chute_dimension {
    CHUTE_DIM_NONE = 0, /* dimensionless: "0.7", "32 %" */
    CHUTE_DIM_LENGTH,   /* m */
    CHUTE_DIM_AREA,     /* m^2 */
    CHUTE_DIM_MASS,     /* kg; a weight may be given as a force ("250 lbf"):
                           it is divided by standard gravity 9.80665 m/s^2 */
    CHUTE_DIM_FORCE,    /* N */
    CHUTE_DIM_SPEED,    /* m/s */
    CHUTE_DIM_TIME,     /* s */
#if CHUTE_TARGET_MINOR >= 4
    CHUTE_DIM_ANGLE,    /* ABI 1.4: rad (reported in degrees); a plugin of an
                           earlier minor may not declare it */
#endif
    CHUTE_DIM_COUNT_    /* number of dimensions; not a dimension */
} chute_dimension;

typedef enum chute_param_kind {
    CHUTE_PARAM_REAL = 0, /* double at offset, in SI */
    CHUTE_PARAM_INT,      /* int at offset; min/max apply; dim must be NONE */
    CHUTE_PARAM_ENUM,     /* int at offset: index into `choices` */
    CHUTE_PARAM_BOOL,     /* int at offset: 0 or 1 ("yes"/"no", "true"/"false") */
    CHUTE_PARAM_LIST,     /* chute_list at offset: comma-separated values of `dim`,
                             each within [min, max]; REQUIRED or OPTIONAL (n = 0) */
#if CHUTE_TARGET_MINOR >= 2
    CHUTE_PARAM_CHOICES,  /* ABI 1.2.  unsigned at offset: a set of `choices` (at most
                             32), bit i for choice i, given as a comma-separated list
                             of them or as "all"; min and max 0; REQUIRED or DEFAULT
                             (default_value the bits, not 0) */
#endif
    CHUTE_PARAM_KIND_COUNT_
} chute_param_kind;

/* The field of a LIST parameter: n values, in SI, in the host's storage,
 * valid until destroy.  As many as a line of the file holds. */
typedef struct chute_list {
    int n;            /* number of values */
    const double *v;  /* the values; NULL when n = 0 */
} chute_list;

/* Deprecated, ABI 1.0: the LIST field of a plugin that declares minor 0
 * (32 values in place), which the host still fills for such a plugin. */
#define CHUTE_LIST_MAX_1_0 32
typedef struct chute_list_1_0 {
    int n;
    double v[CHUTE_LIST_MAX_1_0];
} chute_list_1_0 CHUTE_DEPRECATED("ABI 1.0's list; a list is a chute_list from 1.1");

/* Deprecated (ABI 1.0's limit; a list is no longer limited). */
#define CHUTE_LIST_MAX \
    CHUTE_DEPRECATED_MACRO("CHUTE_LIST_MAX is ABI 1.0's limit; a list has none") \
    CHUTE_LIST_MAX_1_0
#ifdef CHUTE_CLANG_DEPRECATED_MACROS
#pragma clang deprecated(CHUTE_LIST_MAX, "ABI 1.0's limit; a list has none")
#endif

typedef enum chute_param_need {
    CHUTE_PARAM_REQUIRED = 0, /* the INI must give it */
    CHUTE_PARAM_DEFAULT,      /* `default_value` when absent */
    CHUTE_PARAM_OPTIONAL      /* REAL: NaN when absent (test with isnan); LIST: n = 0 */
} chute_param_need;

/* One INI key of a method's section.  A table is an array of these ended by
 * CHUTE_PARAM_END.  (No header of its own: its layout is part of the
 * plugin's, frozen with chute_plugin's minor.) */
typedef struct chute_param {
    const char *key;          /* [a-z0-9_]+, unique in the table */
    const char *help;         /* one line, no trailing full stop; cite the report */
    chute_param_kind kind;
    chute_dimension dim;
    chute_param_need need;
    double min;               /* inclusive, in SI; ENUM and BOOL: 0 */
    double max;               /* inclusive, in SI; ENUM: the last choice's index,
                                 BOOL: 1 (checked from ABI 1.1) */
    double default_value;     /* in SI; for ENUM, the index; for BOOL, 0 or 1;
                                 0 unless need is DEFAULT (checked from ABI 1.1) */
    const char *const *choices; /* ENUM, CHOICES: NULL-terminated list of names */
    size_t offset;            /* offsetof() the field in the config struct */
} chute_param;

#define CHUTE_PARAM_END { NULL, NULL, CHUTE_PARAM_REAL, CHUTE_DIM_NONE, \
                          CHUTE_PARAM_REQUIRED, 0, 0, 0, NULL, 0 }

/* An ENUM parameter by name: its choices a NULL-terminated array in scope
 * (its range 0 to the last choice's index is counted from it), its field
 * an int of the config struct `type`, need REQUIRED (default_index 0) or
 * DEFAULT:
 *     CHUTE_PARAM_CHOICE("mode", CHUTE_PARAM_REQUIRED, 0, modes, my_config, mode,
 *                        "bag_on_load: ...; canopy_first: ...") */
#define CHUTE_PARAM_CHOICE(key, need, default_index, choices, type, field, help)           \
    {(key), (help), CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, (need), 0,                             \
     (double)(sizeof(choices) / sizeof((choices)[0]) - 2), (default_index), (choices),       \
     offsetof(type, field)}

#if CHUTE_TARGET_MINOR >= 5
/* ABI 1.5: what `describe` and `new` say of a parameter beyond its table
 * entry (chute_plugin.notes): when an optional one becomes required, a
 * typical value as the system file writes it (with its unit), and where
 * that value comes from.  Each may be NULL.  A table of them is ended by
 * CHUTE_NOTE_END; a key must be one of the plugin's parameters. */
typedef struct chute_param_note {
    const char *key;
    const char *required_when; /* "role = platform", "filling_time = eqn8" */
    const char *typical;       /* "60 ft", "finite" */
    const char *source;        /* "Haak 1966, Table X (G-11A)" */
} chute_param_note;

#define CHUTE_NOTE_END { NULL, NULL, NULL, NULL }
#endif

#endif /* CHUTEPERF_SDK_PARAMS_H */
