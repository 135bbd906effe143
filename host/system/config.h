/* System files: INI text -> a validated, SI-converted system description.
 * Every diagnostic is "file:line: message" (file alone where no line is at
 * fault, such as a missing section). */
#ifndef CHUTEPERF_CONFIG_H
#define CHUTEPERF_CONFIG_H

#include "chuteperf/plugin.h"
#include "plugins/loader.h"
#include "system/units.h"
#include "system/config_tables.h"

#include <stddef.h>
#include <stdio.h>

/* Read, parse and validate one system file.  Returns NULL with the message in
 * err on any problem. */
config_system *config_load(const char *path, units *u, loader *ld, char *err, size_t errlen);

/* The same from an open stream; `path` names it in messages. */
config_system *config_load_stream(const char *path, FILE *f, units *u, loader *ld, char *err,
                                  size_t errlen);
void config_free(config_system *cs);

/* The same with --set values: each "section.key=VALUE" is read as a line of
 * the file would be, in place of the file's value of that key (or beside
 * the file's keys), and its messages name the option.  f NULL: open path. */
config_system *config_load_with(const char *path, FILE *f, const config_set *sets,
                                size_t n_sets, units *u, loader *ld, char *err, size_t errlen);

/* Where a recorded line is, for a message: "file:line", or "file: --set
 * 'section.key=VALUE'" for a --set's (line < 0), or "file" (0). */
const char *config_where(const config_system *cs, int line, char *buf, size_t len);

/* The cases of a system, in the order altitude then speed (or pairwise with
 * combine = paired). */
size_t config_case_count(const config_system *cs);
void config_case_at(const config_system *cs, size_t i, double *release_altitude_m,
                    double *landing_altitude_m, double *v0_ms);

/* Parse a comma-separated list of quantities of one dimension ("60 kt, 90 kt")
 * into out[0..cap-1].  Returns the count, or -1 with err. */
int config_parse_list(units *u, const char *text, chute_dimension dim, double min,
                      double max, double *out, size_t cap, char *err, size_t errlen);

/* The same into a new array (*out, to be freed), of at most max_items
 * items.  Returns the count, or -1 with err. */
long config_parse_list_alloc(units *u, const char *text, chute_dimension dim, double min,
                             double max, size_t max_items, double **out, char *err,
                             size_t errlen);

/* Convert one value of a parameter (the text after "key =") into its field,
 * checking its unit and range as the file's value is, for a plugin of ABI
 * minor `minor` (a LIST field of minor 0 is chute_list_1_0; of 1 and later
 * a chute_list whose values are a new array, which the caller frees).
 * Returns 0, or -1 with the reason (without file or key) in msg. */
int config_parse_param(units *u, const chute_param *p, int minor, const char *value,
                       void *field, char *msg, size_t msglen);

/* Whether a release altitude and a height of release above the landing zone
 * describe a landing zone on Earth: the height positive, the landing zone
 * not below CONFIG_LOWEST_LAND_M.  Returns 0, or -1 with the reason. */
/* The cases of cs's grid each once: no release altitude or speed given
 * twice (paired: no pair twice).  0, or -1 with the reason. */
int config_check_duplicate_cases(const config_system *cs, char *err, size_t errlen);

int config_check_landing(double release_altitude_m, double height_above_ground_m, char *err,
                         size_t errlen);

/* The landing zone of a release at release_altitude_m: the fixed
 * landing_zone_elevation, or release - height_above_ground; checked as
 * config_check_landing does (and the release above it).  0, or -1 with the
 * reason. */
int config_landing(const config_system *cs, double release_altitude_m, double *landing_m,
                   char *err, size_t errlen);

/* A temperature difference ("5 K", "-9 degF") in kelvins.  Returns 0, or
 * -1 with the reason in msg. */
int config_parse_temperature_difference(const char *value, double *k, char *msg,
                                        size_t msglen);

/* Whether a host parameter is a temperature difference (K; its dim is NONE). */
int config_param_is_temperature(const chute_param *p);
/* 1 for a key only the simulation reads (the lines' damping and material,
 * the enclosed air, the growth's driver): a sweep or a dispersion of it
 * would vary nothing the closed form computes. */
int config_simulate_only(const char *section, const char *key);
/* 1 for [conditions] path_angle: an angle with its unit (deg, rad). */
int config_param_is_angle(const chute_param *p);
int config_parse_angle(const char *value, double *rad, char *msg, size_t msglen);

/* The line of a host section's key in the system file, or of the section
 * when the file does not give the key; 0 when neither is known ([canopy]
 * only, for now: the section stages' refusals name). */
int config_host_line(const config_system *cs, const char *section, const char *key);

/* What `new` writes into a template: values[] the keys given (key, value
 * pairs, NULL-ended: the chain, the canopy type), include[] and omit[] keys
 * written or commented out whatever their notes say (NULL-ended). */
typedef struct config_template {
    const char *const *values;
    const char *const *include;
    const char *const *omit;
    /* typical values in place of the notes' (key, value, source triples,
     * NULL-ended: a canopy type's own), or NULL */
    const char *const *typical;
    /* new --units si: every quantity the template writes (values, typical
     * values, help) in SI units, read through si; NULL: as written */
    units *si;
} config_template;

/* text with each quantity in an imperial unit ("35 ft", "60 kt", "375 lbf",
 * "6.0 ft^2", "250 lb") written in SI ("10.668 m", ...; six significant
 * digits) into out. */
void config_si_text(units *u, const char *text, char *out, size_t len);

/* The INI template of a section: each key with its help, range, need (and
 * when it becomes required, from notes), typical value and source; t NULL:
 * describe's (key = default); else new's, a file to start from (required
 * keys with their typical values, the rest commented out). */
void config_describe(FILE *out, const char *section, const char *summary,
                     const chute_param *params, const chute_param_note *notes,
                     const config_template *t);

/* The canopy type closest to id (built in, or a module's), or NULL. */
const char *config_canopy_suggest(loader *ld, const char *id);

/* The names of the set `bits` of a CHUTE_PARAM_CHOICES parameter, comma-
 * separated, into buf (cut to len). */
void choices_text(char *buf, size_t len, const chute_param *p, unsigned bits);


/* ---- Keys addressed from the command line (--vary, [dispersion]) ---------- */

/* Where a numeric key "section.key" (or a list item, "section.key[i]") of a
 * loaded system lives: its parameter and its field. */
typedef struct config_target {
    char section[64], key[72];
    const chute_param *param; /* REAL or INT, or a LIST's item */
    int minor;                /* of the parameter's table (1 for the host's) */
    int stage;                /* index of the stage whose section it is; -1: the host's */
    long item;                /* -1: the whole value; else the list item */
    void *field;              /* the double (int for INT) in cs the value is read into */
    int whole_list;           /* set before the call: a list without [i] is found (item -1,
                                 field its chute_list) rather than refused */
} config_target;

/* Find "section.key" or "section.key[i]" (text, blanks trimmed, up to len
 * bytes) in cs (t->whole_list set or cleared by the caller).  Returns 0, or -1 with the reason (a did-you-mean, a key
 * that is not a number) in msg. */
int config_find_target(config_system *cs, const char *text, size_t len, config_target *t,
                       char *msg, size_t msglen);

/* After values were written into targets' fields: what the host derives
 * from them (the canopy's constants with [canopy] growth_exponent, cx and
 * fill_constant in place), and the checks across keys the file's values
 * get.  Returns 0, or -1 with the reason. */
int config_refresh(config_system *cs, char *msg, size_t msglen);

#endif
