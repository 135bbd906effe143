/* chuteperf plugin ABI, version 1.
 *
 * A deployment-method plugin is a shared object that exports exactly one data
 * symbol, `chute_plugin_entry_v1`, of type `chute_plugin`.  The major version
 * is part of the symbol's name: a host of ABI 2 will never mistake a version-1
 * plugin for one of its own.
 *
 * Every struct that crosses the boundary starts with a `chute_abi_header`
 * {major, minor, size}.  The host accepts a plugin whose major equals its own
 * and whose minor is not newer, and whose `size` is at least the size of the
 * version-1.0 struct.  Within a major, fields are only ever appended, so a
 * reader uses `size` to know which appended fields are present.
 *
 * Lifetime:
 *   - the host dlopen()s the plugin, checks the header, then validates the
 *     parameter table; nothing else in the plugin is touched before that;
 *   - for every system file that names the method in its chain, the host
 *     parses and converts the method's INI section into a config struct of
 *     `config_size` bytes (laid out as the parameter table's offsets say),
 *     then calls `create` once.  `create` may allocate; it is the place for
 *     all work that depends only on the system;
 *   - `run` is called once per case (release altitude x launch speed) with a
 *     fresh state.  It must not allocate, print, or keep pointers into the
 *     state.  It is called from one thread at a time for a given instance;
 *   - `destroy` is called once per successful `create`.  The host never
 *     unloads a plugin while an instance of it lives.
 *
 * Units: everything crossing the boundary is SI (m, kg, s, N, Pa, kg/m^3).
 */
#ifndef CHUTEPERF_PLUGIN_H
#define CHUTEPERF_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CHUTE_ABI_MAJOR 1
#define CHUTE_ABI_MINOR 0

/* Head of every boundary struct. */
typedef struct chute_abi_header {
    uint16_t major; /* CHUTE_ABI_MAJOR the struct was built against */
    uint16_t minor; /* CHUTE_ABI_MINOR the struct was built against */
    uint32_t size;  /* sizeof the struct as its builder saw it, bytes */
} chute_abi_header;

#define CHUTE_ABI_HEADER(type) \
    { CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR, (uint32_t)sizeof(type) }

/* Status codes returned across the boundary. */
typedef enum chute_status {
    CHUTE_OK = 0,
    CHUTE_ERR_INPUT = 1,    /* the system cannot be modelled as described */
    CHUTE_ERR_PHYSICS = 2,  /* this case cannot happen as modelled (no root, ...) */
    CHUTE_ERR_NUMERIC = 3,  /* a solve failed to converge */
    CHUTE_ERR_MEMORY = 4
} chute_status;

/* ---- Parameters -------------------------------------------------------- */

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
    CHUTE_DIM_COUNT_    /* number of dimensions; not a dimension */
} chute_dimension;

typedef enum chute_param_kind {
    CHUTE_PARAM_REAL = 0, /* double at offset, in SI */
    CHUTE_PARAM_INT,      /* int at offset; min/max apply; dim must be NONE */
    CHUTE_PARAM_ENUM,     /* int at offset: index into `choices` */
    CHUTE_PARAM_BOOL,     /* int at offset: 0 or 1 ("yes"/"no", "true"/"false") */
    CHUTE_PARAM_LIST,     /* chute_list at offset: comma-separated values of `dim`,
                             each within [min, max]; REQUIRED or OPTIONAL (n = 0) */
    CHUTE_PARAM_KIND_COUNT_
} chute_param_kind;

/* Most values a LIST parameter holds. */
#define CHUTE_LIST_MAX 32

/* The field of a LIST parameter. */
typedef struct chute_list {
    int n;                     /* number of values */
    double v[CHUTE_LIST_MAX];  /* in SI */
} chute_list;

typedef enum chute_param_need {
    CHUTE_PARAM_REQUIRED = 0, /* the INI must give it */
    CHUTE_PARAM_DEFAULT,      /* `default_value` when absent */
    CHUTE_PARAM_OPTIONAL      /* REAL: NaN when absent (test with isnan); LIST: n = 0 */
} chute_param_need;

/* One INI key of a method's section.  A table is an array of these ended by
 * an entry whose `key` is NULL. */
typedef struct chute_param {
    const char *key;          /* [a-z0-9_]+, unique in the table */
    const char *help;         /* one line, no trailing full stop; cite the report */
    chute_param_kind kind;
    chute_dimension dim;
    chute_param_need need;
    double min;               /* inclusive, in SI */
    double max;               /* inclusive, in SI */
    double default_value;     /* in SI; for ENUM, the index; for BOOL, 0 or 1 */
    const char *const *choices; /* ENUM: NULL-terminated list of names */
    size_t offset;            /* offsetof() the field in the config struct */
} chute_param;

#define CHUTE_PARAM_END { NULL, NULL, CHUTE_PARAM_REAL, CHUTE_DIM_NONE, \
                          CHUTE_PARAM_REQUIRED, 0, 0, 0, NULL, 0 }

/* ---- The system, as the host parsed it --------------------------------- */

typedef enum chute_canopy_type {
    CHUTE_CANOPY_EXTENDED_SKIRT = 0, /* 10 % flat extended skirt: Eqn 3 */
    CHUTE_CANOPY_FLAT_CIRCULAR = 1,  /* circular flat: Eqn 18 */
    CHUTE_CANOPY_HEMISPHERICAL = 2,  /* filled by Eqn 3, as Section VII does */
    CHUTE_CANOPY_RINGSLOT = 3        /* extraction chutes: infinite mass only */
} chute_canopy_type;

/* Read-only description of the whole system, shared by every stage.  All
 * values SI.  Masses are weights / standard gravity. */
typedef struct chute_system {
    chute_abi_header hdr;
    const char *name;           /* the system's name, from [system] name */
    const char *file;           /* path of the system file */
    /* [load]: the suspended load (primary body).  NaN when the file gives
     * no [load] (an extraction chute, whose primary body is the aircraft):
     * a stage that needs them refuses the system in create. */
    double load_mass_kg;        /* W_b / g */
    double load_drag_area_m2;   /* (C_D S)_b */
    /* [canopy] */
    int canopy_type;            /* chute_canopy_type */
    double nominal_diameter_m;  /* D_o */
    double cd0;                 /* C_Do, on S_o */
    double canopy_mass_kg;      /* W_c / g, canopy only */
    double parachute_mass_kg;   /* W_p / g, complete parachute */
    double pack_drag_area_m2;   /* (C_D S)_c: deployment bag or uninflated canopy */
    double k_factor;            /* K of Eqn 4; NaN if not given (infinite mass
                                   gives x K as one number) */
    /* [lines] */
    int line_count;             /* Z */
    double line_strength_n;     /* P', breaking strength of one line */
    double line_length_m;       /* L_s */
    double line_elongation;     /* xi' at P', as a fraction (0.32) */
    double riser_length_m;      /* L_R, 0 where the system has none */
    double riser_elongation;    /* xi'_riser as a fraction, NaN if not given */
} chute_system;

/* ---- The state of one case ---------------------------------------------- */

/* Bits of chute_state.have: which results have been computed. */
enum {
    CHUTE_HAVE_T_DT = 1u << 0,
    CHUTE_HAVE_V_S = 1u << 1,
    CHUTE_HAVE_F_S = 1u << 2,
    CHUTE_HAVE_T_F = 1u << 3,
    CHUTE_HAVE_F_O = 1u << 4,
    CHUTE_HAVE_T_O = 1u << 5,
    CHUTE_HAVE_V_E = 1u << 6,
    CHUTE_HAVE_T_T = 1u << 7
};

/* Deployment phase reached, in order.  A stage checks the phase it needs. */
typedef enum chute_phase {
    CHUTE_PHASE_RELEASED = 0,     /* load just left the aircraft / system at V_o */
    CHUTE_PHASE_DEPLOYING = 1,    /* pack separated from the load, lines paying out */
    CHUTE_PHASE_LINE_STRETCH = 2, /* suspension lines taut: filling may begin */
    CHUTE_PHASE_OPEN = 3,         /* canopy fully inflated */
    CHUTE_PHASE_DOWN = 4          /* on the ground */
} chute_phase;

/* Most events one case records. */
#define CHUTE_MAX_EVENTS 16

/* One event of the deployment sequence, for `chuteperf timeline`.  A value
 * the method does not model at that instant is NaN (shown as not modelled). */
typedef struct chute_event {
    const char *what;    /* a static string: "lines stretched (snatch)" */
    double t_s;          /* time since release */
    double v_load_ms;    /* speed of the load (primary body) */
    double v_canopy_ms;  /* speed of the pack or canopy (secondary body) */
    double force_n;      /* force in the suspension lines */
} chute_event;

/* The two bodies of the method (load, deploying pack/canopy) and the results.
 * The host builds a fresh one per case; stages read and advance it. */
typedef struct chute_state {
    chute_abi_header hdr;
    /* Case conditions: set by the host, read-only for stages. */
    double release_altitude_m;  /* release (or opening) altitude, MSL */
    double landing_altitude_m;  /* landing-zone elevation, MSL */
    double v0_ms;               /* launch speed V_o, true airspeed */
    double rho_kgm3;            /* density at the release altitude */
    /* Kinematics: advanced by stages. */
    int phase;                  /* chute_phase reached */
    double t_s;                 /* time since release at the end of the last stage */
    double v_load_ms;           /* speed of the load (primary body) */
    double v_pack_ms;           /* speed of the deploying pack (secondary body) */
    double v_deploy_ms;         /* V_d: speed when line deployment began */
    double pack_drag_area_m2;   /* drag area of the deploying pack (J_c), m^2 */
    double pack_mass_kg;        /* mass of what is being deployed (J_c), kg */
    double primary_drag_area_m2; /* drag area of the primary body (J_b), m^2 */
    double primary_mass_kg;     /* mass of the primary body (J_b), kg */
    int primary_constant_speed; /* 1: the primary body is the aircraft, at V_o
                                   (J_b = 0, infinite mass: Section XI) */
    /* Results: valid where the matching CHUTE_HAVE_* bit is set. */
    unsigned have;
    double t_dt_s;              /* t_Dt: release to line stretch */
    double v_s_ms;              /* V_s: snatch velocity */
    double f_s_n;               /* F_s: snatch force */
    double t_f_s;               /* t_f: canopy filling time */
    double f_o_n;               /* F_o: opening force */
    double t_o_s;               /* t_o: opening time, release to full open */
    double v_e_ms;              /* V_e: rate of descent */
    double t_t_s;               /* t_T: total time down */
    double x_factor;            /* x of Eqn 4 as used (computed or given) */
    /* The events of the sequence, in order (chute_record_event). */
    int n_events;
    chute_event events[CHUTE_MAX_EVENTS];
} chute_state;

/* ---- Host services ------------------------------------------------------ */

typedef enum chute_log_level {
    CHUTE_LOG_ERROR = 0,
    CHUTE_LOG_WARNING = 1,
    CHUTE_LOG_INFO = 2,
    CHUTE_LOG_DEBUG = 3
} chute_log_level;

/* What the host offers a plugin.  Passed to create(); valid until destroy(). */
typedef struct chute_host {
    chute_abi_header hdr;
    void *ctx; /* pass back as the first argument */
    /* A message for the user, prefixed with the stage's id by the host.
     * Only from create() and destroy(): run() never logs. */
    void (*log)(void *ctx, int level, const char *message);
    /* Air density at a geometric altitude (m), kg/m^3, from the host's
     * atmosphere model. */
    double (*density)(void *ctx, double altitude_m);
} chute_host;

/* ---- The plugin --------------------------------------------------------- */

/* Every callback returns a chute_status; on failure it writes a message into
 * err (NUL-terminated, at most errlen bytes, no trailing full stop, no stage
 * name: the host adds that). */
typedef struct chute_plugin {
    chute_abi_header hdr;
    const char *id;      /* [a-z0-9_]+; equals the file name without ".so" */
    const char *summary; /* one line, shown by `chuteperf list` */
    const chute_param *params; /* NULL-key terminated; may be just the end */
    size_t config_size;  /* bytes of the config struct the params fill */
    /* Mandatory.  `config` holds the converted parameters; it stays valid
     * until destroy().  `*self` receives the instance. */
    int (*create)(const chute_host *host, const chute_system *system,
                  const void *config, void **self, char *err, size_t errlen);
    /* Mandatory.  Advance the state through this stage for one case. */
    int (*run)(void *self, chute_state *state, char *err, size_t errlen);
    /* Mandatory.  Free the instance. */
    void (*destroy)(void *self);
} chute_plugin;

/* The one symbol a plugin exports. */
#define CHUTE_PLUGIN_ENTRY chute_plugin_entry_v1

#if defined(__GNUC__)
#define CHUTE_EXPORT __attribute__((visibility("default")))
#else
#define CHUTE_EXPORT
#endif

#ifdef __cplusplus
}
#endif

#endif /* CHUTEPERF_PLUGIN_H */
