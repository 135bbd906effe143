/* The system model as read (config_system) and the host's own sections'
 * tables (config_tables.c).  config.h has them for its users. */
#ifndef CHUTEPERF_CONFIG_TABLES_H
#define CHUTEPERF_CONFIG_TABLES_H

#include "chuteperf/plugin.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <stddef.h>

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

/* A value given on the command line: text "section.key=VALUE", and the
 * option that gave it ("--set"), for messages. */
typedef struct config_set {
    const char *text;
    const char *option;
} config_set;

/* The host sections: notes, and the list of them with a line each. */
const chute_param_note *config_host_notes(const char *section);
size_t config_host_section_count(void);
const char *config_host_section(size_t i, const char **summary);

/* The host's own sections, for `describe` and docs/ini-format.md. */
const chute_param *config_host_table(const char *section);

#endif
