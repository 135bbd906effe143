/* Suspension-line materials: the share of a load cycle's energy each does
 * not give back (its hysteresis), which sets the simulation's line damping
 * (chute_line_damping_of_hysteresis), with where the value comes from.
 * [lines] material selects one; [lines] hysteresis or damping_ratio take
 * its place. */
#ifndef CHUTEPERF_MATERIALS_H
#define CHUTEPERF_MATERIALS_H

enum { LINE_NYLON = 0, LINE_POLYESTER, LINE_KEVLAR, LINE_DYNEEMA, LINE_CUSTOM, LINE_MATERIALS };

/* [lines] material's choices, NULL-ended. */
extern const char *const line_material_ids[LINE_MATERIALS + 1];

typedef struct line_material {
    const char *id;
    double hysteresis;  /* NaN for custom */
    const char *source; /* one line */
    int measured;       /* 0: an estimate the project could not source (simulate warns) */
} line_material;

/* The material of index i (0 to LINE_MATERIALS - 1). */
const line_material *line_material_at(int i);

#endif
