/* The line materials' hysteresis.  No measured value of the energy a
 * suspension line loses in a snatch was in the project's references: the
 * dynamic load-elongation measurements are McCarty, AFFDL-TR-78-169 (1978)
 * for nylon, and the materials chapter of Knacke, NWC TP 6575 (1991), 6.6,
 * which ranks the fibres (nylon stretches 20 to 40 % at break and absorbs
 * the most energy; polyester less; aramid, about 5 % at break, and HMPE
 * little), but neither gave a figure that could be read here.  The values
 * are the project's estimates in that order, each marked so: simulate says
 * so once per system, and docs/simulation.md gives the opening force's
 * sensitivity to them (the test damping_sensitivity holds it under 10 % for
 * the damping halved or doubled). */
#include "system/materials.h"

#include <math.h>
#include <stddef.h>

#define ESTIMATE "an estimate (no measured value in the project's references: McCarty, " \
                 "AFFDL-TR-78-169, 1978, and Knacke 1991, 6.6, rank the fibres but give none)"

static const line_material materials[LINE_MATERIALS] = {
    {"nylon", 0.50, ESTIMATE, 0},
    {"polyester", 0.35, ESTIMATE, 0},
    {"kevlar", 0.20, ESTIMATE, 0},
    {"dyneema", 0.25, ESTIMATE, 0},
    {"custom", NAN, "the file's [lines] hysteresis or damping_ratio", 1},
};

const char *const line_material_ids[LINE_MATERIALS + 1] = {"nylon", "polyester", "kevlar",
                                                           "dyneema", "custom", NULL};

const line_material *line_material_at(int i)
{
    return i >= 0 && i < LINE_MATERIALS ? &materials[i] : NULL;
}
