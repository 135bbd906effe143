/* What the files of config (system/README.md) share: the host-only kinds
 * of parameter, the INI document as read (config_doc.c), and the steps of
 * reading a system that one file does for another.  Internal to system/. */
#ifndef CHUTEPERF_CONFIG_INTERNAL_H
#define CHUTEPERF_CONFIG_INTERNAL_H

#include "system/config.h"

#include <stdio.h>

/* Host-only kinds, outside the ABI's enumeration on purpose (no plugin can
 * declare them): free text of the [system] table, parsed by hand; and
 * [canopy] type, a built-in type (`choices`) or a canopy module's, which
 * resolve_canopy looks up through the loader. */
#define CONFIG_PARAM_TEXT ((chute_param_kind)100)
#define CONFIG_PARAM_CANOPY ((chute_param_kind)101)
/* [conditions] path_angle: an angle with its unit (deg or rad), which no
 * plugin parameter has (the chute_dimension enumeration has no angle). */
#define CONFIG_PARAM_ANGLE ((chute_param_kind)102)
/* [atmosphere] temperature_offset: a temperature difference (K, degC, degF),
 * which the chute_dimension enumeration does not have either. */
#define CONFIG_PARAM_TEMPERATURE ((chute_param_kind)103)
/* [atmosphere] sounding, [wind] profile: a file's name (beside the system
 * file); [wind] from: one angle or a list of them (deg true); parsed by
 * hand (config_wind.c) */
#define CONFIG_PARAM_FILE ((chute_param_kind)104)
#define CONFIG_PARAM_DIRECTIONS ((chute_param_kind)105)

/* [conditions] landing_zone_elevation: its row in config.c's conditions
 * table */
#define CONDITIONS_ELEVATION 5

/* ---- The INI document (config_doc.c) ------------------------------------ */

typedef struct entry {
    char *section, *key, *value;
    int line;
    int consumed; /* taken by a parser other than its section's table */
} entry;

typedef struct section_rec {
    char *name;
    int line;
} section_rec;

/* Open-addressing doc_index of strings (entries by "section\0key", sections by
 * name), so that parsing stays linear however many keys a file holds: the
 * duplicate checks and every look-up are one probe sequence, not a scan. */
typedef struct doc_index {
    size_t *slot; /* position + 1 in the entries or sections, 0 = empty */
    size_t cap;   /* a power of two, at least twice the count */
} doc_index;

typedef struct ini_doc {
    const char *path;
    FILE *f;
    int line;         /* line the reader last returned */
    char *err;        /* first error, "path:line: ..." */
    size_t errlen;
    int failed;
    entry *entries;
    size_t n_entries, cap_entries;
    section_rec *sections;
    size_t n_sections, cap_sections;
    doc_index by_key, by_section;
    size_t text_bytes;     /* of the entries stored */
    size_t stage_sections; /* sections that are not the host's */
    /* --set: line -(k + 1) is the k-th of these, "section.key=VALUE" */
    const config_set *sets;
    size_t n_sets;
} ini_doc;

char *config_strdup(const char *s);
/* The first failure, "path:line: ..." (a --set's line is negative: the
 * option names it; 0: the file). */
void doc_fail(ini_doc *d, int line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Parse d->f (already open) into entries and sections. */
int doc_read(ini_doc *d);
/* --set section.key=VALUE, each read as a line of the file would be. */
int doc_apply_sets(ini_doc *d);
void doc_free(ini_doc *d);
const section_rec *doc_section(const ini_doc *d, const char *name);
entry *doc_get(ini_doc *d, const char *section, const char *key);
/* The entry of a required host key, or NULL with the failure recorded. */
entry *config_require(ini_doc *d, const char *section, const char *key);
int known_key(const chute_param *table, const char *key);
/* Any key of [section] that the table does not declare is an error. */
int reject_unknown_keys(ini_doc *d, const char *section, const chute_param *table);

/* ---- The host's sections (config.c) ------------------------------------- */

/* The host's own sections, in the order the did-you-means weigh them. */
size_t host_section_count(void);
const char *host_section_name(size_t i);
/* [strength] <member>_strength: a key of a member's strength. */
int is_member_key(const char *key);

/* ---- [conditions] (config_conditions.c) --------------------------------- */

/* The cases: release altitudes, speeds, the landing zone, combine, the
 * path angle.  Returns 0, or -1 with the failure recorded. */
int parse_conditions(ini_doc *d, units *u, config_system *cs);

/* ---- The day's air (config_wind.c) ------------------------------------- */

/* [atmosphere] sounding, then [wind] and [conditions] heading; 0, or -1
 * with the failure recorded. */
int parse_sounding(ini_doc *d, units *u, config_system *cs);
int parse_wind(ini_doc *d, units *u, config_system *cs);

/* ---- Values (config_values.c) ------------------------------------------- */

void format_si(char *buf, size_t len, double v, chute_dimension dim);
/* The next item of a comma-separated value (blanks trimmed); 0 after the
 * last. */
int config_next_item(const char **s, const char **item, size_t *len);
int parse_angle(const char *value, double *rad, char *msg, size_t msglen);
int parse_param_value(units *u, const chute_param *p, int minor, const char *value,
                      void *field, char *msg, size_t msglen);
/* A parameter's value where the file does not give it. */
void set_default(const chute_param *p, void *field);

#endif
