/* System files: INI text -> a validated, SI-converted system description.
 * Every diagnostic is "file:line: message" (file alone where no line is at
 * fault, such as a missing section). */
#ifndef CHUTEPERF_CONFIG_H
#define CHUTEPERF_CONFIG_H

#include "chuteperf/plugin.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <stddef.h>
#include <stdio.h>

#define CONFIG_MAX_CHAIN 16  /* stages in one chain */
#define CONFIG_MAX_LINE 65536 /* characters on one line of a system file */
#define CONFIG_MAX_LINES 1000000 /* lines of a system file */
#define CONFIG_MAX_TEXT (16 << 20) /* bytes of keys and values a file stores */
/* Items of a list given on the command line (a list in a file holds as many
 * as its line does). */
#define CONFIG_MAX_ITEMS 1000000
/* The lowest land on Earth, the shore of the Dead Sea (about -430 m): no
 * landing zone lies below it. */
#define CONFIG_LOWEST_LAND_M (-430.0)

/* A key of a stage's section and its line, so that a refusal can point at it. */
typedef struct config_key {
    char key[72];
    int line;
} config_key;

typedef struct config_stage {
    char id[72];
    const chute_plugin *plugin;
    void *config;  /* config_size bytes, filled from [<id>] */
    int line;      /* line of the chain key, for messages */
    int section_line; /* line of its [id] section, or of the chain key if none */
    config_key *keys; /* the keys its section gives */
    size_t n_keys;
    double **lists;   /* the values of its LIST parameters (ABI 1.1 lists point here) */
    size_t n_lists;
} config_stage;

/* [strength] <member>_strength: the strength of a member a stage's declared
 * load is on (checked against the declarations once the chain exists). */
typedef struct config_member {
    char name[72];
    double strength_n;
    int line;
} config_member;

/* A key of [dispersion] as the file gives it. */
typedef struct config_entry {
    char *key, *value;
    int line;
} config_entry;

typedef struct config_system {
    char *path;
    char *name;
    chute_system system;
    double *release_altitudes_m;
    size_t n_altitudes;
    double height_above_ground_m; /* release altitude minus landing zone (NaN: the next) */
    double landing_elevation_m;   /* [conditions] landing_zone_elevation: the landing zone
                                     fixed above MSL (NaN: release - height_above_ground) */
    double *speeds_ms;
    size_t n_speeds;
    /* [conditions] speeds given (by the file, or --speeds, --speed): 0 where
     * no stage of the chain reads the launch speed and none is given, when
     * each altitude has one speed, NaN (the chain's own: a free fall's
     * computed terminal velocity); the lines of [conditions] and of speeds
     * (0: none) */
    int speeds_given;
    int conditions_line, speeds_line;
    int paired; /* 0: every altitude with every speed; 1: pairwise */
    config_stage stages[CONFIG_MAX_CHAIN];
    size_t n_stages;
    /* [strength]: the structural margins (NaN where not given) */
    double design_factor;
    double riser_strength_n;           /* all risers together */
    double extraction_line_strength_n;
    config_member *members;
    size_t n_members;
    loader *loader; /* that loaded the chain's plugins: it counts their instances */
    /* [canopy] fill_constant: as the file gives it while the file is read,
     * then as used (NaN where the type's law takes none); and the canopy
     * type's constants with it in place: system.canopy points here */
    const struct canopy_module *canopy_module; /* [canopy] type: built in or a module file */
    int canopy_line;  /* of [canopy], and of each key of its table it gives (0: not given) */
    int canopy_key_line[16];
    double canopy_fill_constant;
    double canopy_growth_exponent, canopy_cx; /* [canopy] growth_exponent, cx; NaN if not given */
    /* [canopy] added_mass_coefficient, projected_diameter_ratio; NaN if not given */
    double canopy_added_mass, canopy_dp_ratio;
    char canopy_source[64], canopy_source_j[64], canopy_source_cx[64];
    char canopy_source_ka[64], canopy_source_dp[64];
    /* [lines] material (materials.h), hysteresis and damping_ratio (NaN
     * where not given): chute_system.line_damping_ratio follows from them
     * (config_refresh); line_damping_estimated where it rests on a
     * material's estimate alone */
    int line_material;
    double line_hysteresis, line_damping_ratio;
    int line_damping_estimated;
    chute_canopy_constants canopy;
    /* [atmosphere] temperature_offset, K (0: the standard day); the line
     * of [atmosphere], 0 if the file has none */
    double temperature_offset_k;
    int atmosphere_line;
    /* [atmosphere] sounding (NULL: the standard atmosphere); the wind
     * ([wind], else the sounding's; NULL: still air), owned when it is
     * [wind]'s, and the line of [wind] (0: none); [conditions] heading, the
     * aircraft's ground track, radians true (NaN: not given) (docs/wind.md) */
    struct sounding *sounding;
    struct sounding *wind;
    int wind_owned, wind_line;
    double heading_rad;
    /* [dispersion], as given (montecarlo reads it; dispersion.c) */
    config_entry *dispersion;
    size_t n_dispersion;
    /* --set: the values given in place of the file's, as "--set 'text'";
     * a line -(k + 1) in the records above is sets[k]'s (config_where) */
    char **sets;
    size_t n_sets;
} config_system;

/* Read, parse and validate one system file.  Returns NULL with the message in
 * err on any problem. */
config_system *config_load(const char *path, units *u, loader *ld, char *err, size_t errlen);

/* The same from an open stream; `path` names it in messages. */
config_system *config_load_stream(const char *path, FILE *f, units *u, loader *ld, char *err,
                                  size_t errlen);
void config_free(config_system *cs);

/* A value given on the command line: text "section.key=VALUE", and the
 * option that gave it ("--set"), for messages. */
typedef struct config_set {
    const char *text;
    const char *option;
} config_set;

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

/* The host sections: notes, and the list of them with a line each. */
const chute_param_note *config_host_notes(const char *section);
size_t config_host_section_count(void);
const char *config_host_section(size_t i, const char **summary);

/* The host's own sections, for `describe` and docs/ini-format.md. */
const chute_param *config_host_table(const char *section);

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
