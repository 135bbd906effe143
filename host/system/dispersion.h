/* [dispersion]: a distribution for any numeric parameter of a system, and
 * the draws of a Monte Carlo sample from counter-based random streams
 * (Random123's Philox4x32-10) keyed by (seed, sample index, parameter), so
 * that a draw does not depend on which thread makes it, or in what order. */
#ifndef CHUTEPERF_DISPERSION_H
#define CHUTEPERF_DISPERSION_H

#include "system/config.h"
#include "system/units.h"

#include <stddef.h>
#include <stdint.h>

typedef enum dispersion_kind {
    DIST_NORMAL,      /* normal(mean, sd) */
    DIST_UNIFORM,     /* uniform(min, max) */
    DIST_TRUNCNORMAL, /* truncnormal(mean, sd, min, max) */
    DIST_LOGNORMAL,   /* lognormal(median, sd of the natural log) */
    DIST_TRIANGULAR   /* triangular(min, mode, max) */
} dispersion_kind;

/* What a dispersed value replaces: a parameter's field, or one of the
 * case's conditions (the file's list of them is replaced: one case). */
enum { DISPERSE_FIELD = 0, DISPERSE_RELEASE_ALTITUDE = 1, DISPERSE_SPEED = 2 };

typedef struct dispersion_item {
    char name[160]; /* section.key or section.key[i], as [dispersion] gives it */
    char text[200]; /* the distribution as given, for messages */
    int line;       /* of the key in the system file (negative: a --set's) */
    dispersion_kind kind;
    double a, b, c, d; /* its parameters, SI (lognormal's b is dimensionless) */
    int what;          /* DISPERSE_* */
    int is_int;        /* an INT parameter: the draw is rounded */
    double lo, hi;     /* the parameter's declared range */
    chute_dimension dim;
    int temperature;   /* atmosphere.temperature_offset: kelvins */
    uint32_t stream;   /* the parameter's random stream: its place in [dispersion] */
    double pa, pb;     /* truncnormal: the normal's distribution function at min, max */
    char unit[32];     /* the unit the file gave its first argument in ("lb"; "": none) */
    double unit_si;    /* one of it in SI (NaN: the messages stay in SI) */
} dispersion_item;

typedef struct dispersion {
    dispersion_item *items;
    size_t n;
    int release_altitude, speed; /* a dispersion replaces that list */
} dispersion;

/* Read cs's [dispersion].  Returns 0 (n = 0 when the file has none), or -1
 * with "file:line: [dispersion] 'key': ..." in err. */
int dispersion_parse(config_system *cs, units *u, dispersion *d, char *err, size_t errlen);
void dispersion_free(dispersion *d);

/* The draw of item k of d for a sample under a seed (SI). */
double dispersion_draw(const dispersion_item *it, uint64_t seed, uint64_t sample);

/* Where item it's value goes in cs (a thread's copy of the system): its
 * field, NULL for a case condition.  Returns 0, or -1 with msg. */
int dispersion_field(const dispersion_item *it, config_system *cs, void **field, char *msg,
                     size_t msglen);

#endif
