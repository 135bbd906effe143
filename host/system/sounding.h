/* The air of one day from data: a sounding's temperature, pressure (so
 * density) and wind by altitude, and a wind profile by layers.  The host's
 * atmosphere reads the density from it in place of the standard atmosphere
 * where [atmosphere] sounding names a file; the drift reads the wind
 * ([wind], else the sounding's).  The method, the formats and their checks:
 * docs/wind.md. */
#ifndef CHUTEPERF_SOUNDING_H
#define CHUTEPERF_SOUNDING_H

#include "system/units.h"

#include <stddef.h>

/* One quantity against geometric altitude above mean sea level, at levels
 * in increasing altitude, linear in between (the pressure: its logarithm);
 * the altitudes it covers are those of its first and last level. */
typedef struct sounding_series {
    size_t n;
    double *z_m;
    double *a, *b; /* thermodynamics: T_v (K), ln p (Pa); wind: east, north (m/s) */
    unsigned long *line; /* the file's line of each level (0: not from a file) */
} sounding_series;

typedef struct sounding {
    char *path; /* the file, as the system file names it (NULL: not from a file) */
    sounding_series thermo; /* temperature and pressure (empty: none given) */
    sounding_series wind;   /* the wind, toward east and north (empty: none) */
    int humidity;           /* 1: T_v from the mixing ratio, 0: dry air */
} sounding;

/* Read FILE: a University of Wyoming "Text: List" (PRES HGHT TEMP ... DRCT
 * SKNT; its HTML wrapper allowed) or a CSV whose header names each column
 * with its unit ("altitude (ft), pressure (hPa), temperature (degC),
 * wind_speed (kt), wind_direction (deg)"; docs/wind.md lists the names and
 * units).  want_thermo: temperature and pressure are required (an
 * [atmosphere] sounding), else only the wind (a [wind] profile).  NULL, and
 * "FILE:LINE: what" in err, on any fault. */
sounding *sounding_read(const char *path, units *u, int want_thermo, char *err,
                        size_t errlen);

/* A wind profile from lists of one value a level (the [wind] section's
 * layers; one level: a constant wind at every altitude): altitudes (m,
 * increasing), speeds (m/s, >= 0) and directions the wind blows FROM
 * (radians true, 0 to 2 pi).  NULL and why in err. */
sounding *sounding_wind_layers(const double *z_m, const double *speed_ms,
                               const double *from_rad, size_t n, char *err, size_t errlen);

void sounding_free(sounding *s);

/* Does the series cover geometric altitudes lo..hi (m)?  0, or -1 with
 * "FILE: its temperature and pressure cover 120 m to 3,047 m above mean
 * sea level, the drop 1,524 m to 3,962 m" (what names the quantity). */
int sounding_covers(const sounding *s, const sounding_series *q, const char *what,
                    double lo_m, double hi_m, char *err, size_t errlen);

/* Density (kg/m^3), and temperature (K) and pressure (Pa) where not NULL,
 * at geometric altitude z_m: NaN outside the sounding. */
double sounding_density(const sounding *s, double z_m, double *t_k, double *p_pa);

/* The wind toward east and north (m/s) at z_m: 0 and -1 outside the
 * profile (a profile of one level holds at every altitude). */
int sounding_wind(const sounding *s, double z_m, double *east_ms, double *north_ms);

/* sin and cos of an angle (radians), exact at the multiples of 90 degrees
 * (a wind from 270 degrees blows due east: no north component of 1e-16 of
 * it), the libm's elsewhere. */
void sounding_sincos(double rad, double *s, double *c);

/* Geometric altitude of a geopotential height (the Wyoming listing's HGHT),
 * with the standard atmosphere's r_0 (U.S. Standard Atmosphere, 1976). */
double sounding_geometric_m(double geopotential_m);

#endif
