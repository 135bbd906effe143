/* chuteperf plugin ABI: the system as the host parsed it, read-only for
 * every stage from create to destroy.  Included by <chuteperf/plugin.h>. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_SYSTEM_H
#define CHUTEPERF_SDK_SYSTEM_H

/* Deprecated, ABI 1.0: the four canopy types 1.0 knew (chute_system's
 * canopy_type).  From 1.2 a stage reads the canopy type's laws and
 * constants, chute_system.canopy. */
typedef enum chute_canopy_type {
    CHUTE_CANOPY_EXTENDED_SKIRT = 0, /* 10 % flat extended skirt: Eqn 3 */
    CHUTE_CANOPY_FLAT_CIRCULAR = 1,  /* circular flat: Eqn 18 */
    CHUTE_CANOPY_HEMISPHERICAL = 2,  /* filled by Eqn 3, as Section VII does */
    CHUTE_CANOPY_RINGSLOT = 3        /* extraction chutes: infinite mass only */
} chute_canopy_type;

/* (Deprecated where `canopy` is declared: for a plugin built for 1.1 the
 * type is all it has of the canopy.) */
#if CHUTE_TARGET_MINOR >= 2
#define CHUTE_CANOPY_TYPE_DEPRECATED_ \
    CHUTE_DEPRECATED("ABI 1.0's canopy type: read chute_system.canopy (ABI 1.2)")
#else
#define CHUTE_CANOPY_TYPE_DEPRECATED_
#endif

/* Read-only description of the whole system, shared by every stage.  All
 * values SI.  Masses are weights / standard gravity.  Valid from create to
 * destroy. */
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
    int canopy_type CHUTE_CANOPY_TYPE_DEPRECATED_; /* chute_canopy_type (deprecated) */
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
#if CHUTE_TARGET_MINOR >= 2
    /* ABI 1.2: the canopy type's laws and constants as resolved for this
     * system (its module's, with [canopy] growth_exponent, cx and
     * fill_constant applied).  canopy_type above stays what 1.0 and 1.1
     * stages know: the four types of 1.0 as they were; for another type
     * FLAT_CIRCULAR when it fills by Eqn 18's constants, EXTENDED_SKIRT by
     * other Haak constants, and RINGSLOT (no finite-mass filling a 1.1
     * stage knows) for any other law.  A 1.2 stage reads `canopy`. */
    const chute_canopy_constants *canopy;
    /* ABI 1.2: [conditions] path_angle, the flight path's angle below the
     * horizontal at release, radians (0 when the file gives none): the
     * report's closed-form stages fly horizontally; momentum_impulse (M4)
     * counts the gravity along the path with it. */
    double path_angle_rad;
#endif
#if CHUTE_TARGET_MINOR >= 6
    /* ABI 1.6: the simulation's models as resolved for this system.  What
     * drives the canopy's drag-area growth in the simulation:
     * chute_growth_by ([canopy] growth_by; chute_sim_fill_clock reads it). */
    int growth_by;
    /* The lines' equivalent viscous damping ratio zeta: the one whose
     * snatch bounce of two free bodies returns 1 - h of the energy, h the
     * hysteresis of [lines] material (or [lines] hysteresis), or [lines]
     * damping_ratio as given (chute_sim_lines uses it). */
    double line_damping_ratio;
#endif
} chute_system;

#define CHUTE_SYSTEM_SIZE_1_0 CHUTE_SIZE_THROUGH(chute_system, riser_elongation)
#if CHUTE_TARGET_MINOR >= 2
#define CHUTE_SYSTEM_SIZE_1_2 CHUTE_SIZE_THROUGH(chute_system, path_angle_rad)
#endif
#if CHUTE_TARGET_MINOR >= 6
#define CHUTE_SYSTEM_SIZE_1_6 CHUTE_SIZE_THROUGH(chute_system, line_damping_ratio)

/* ABI 1.6: what drives a canopy's drag-area growth in the simulation
 * (chute_sim_fill_clock, <chuteperf/stage.h>). */
typedef enum chute_growth_by {
    CHUTE_GROWTH_BY_DISTANCE = 0, /* the distance the canopy has flown through the air
                                     since its filling began (the filling-distance form:
                                     at constant speed, and where the canopy slows as the
                                     closed form's, the time) */
    CHUTE_GROWTH_BY_TIME = 1      /* the time since the filling began (the closed forms'
                                     assumption: Pflanz, Haak's Eqn 4) */
} chute_growth_by;
#endif

#endif /* CHUTEPERF_SDK_SYSTEM_H */
