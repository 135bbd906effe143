/* Canopy types: the canopy modules the host has built in, and what the
 * loader makes of a module file (<type>.canopy.so, ABI 1.2: loader.h).
 * Each gives the laws that depend on the canopy and their constants with
 * sources (chute_canopy_constants). */
#ifndef CHUTEPERF_CANOPY_H
#define CHUTEPERF_CANOPY_H

#include "chuteperf/plugin.h"

#include <stddef.h>
#include <stdio.h>

typedef struct canopy_module {
    const char *id;      /* [canopy] type */
    const char *summary; /* one line, for `list` */
    int legacy_type;     /* chute_system.canopy_type for stages of ABI 1.0 and 1.1 */
    const chute_canopy_constants *constants;
    int slotted; /* a slotted canopy (ringslot, ringsail, ribbon); 0: solid cloth, or
                    not known (a module file's) */
} canopy_module;

/* The built-in canopy types, in the order of [canopy] type's choices (the
 * four of ABI 1.0 first, at their chute_canopy_type values). */
size_t canopy_count(void);
const canopy_module *canopy_at(size_t i);
/* Their ids, NULL-terminated: [canopy] type's choices. */
#define CANOPY_TYPES 10
extern const char *const canopy_type_ids[CANOPY_TYPES + 1];

/* The range of each constant a canopy module gives, as "min, max" (closed):
 * a module file's value must lie in it (plugins/checks.c), and the [canopy]
 * key that overrides the constant takes the same range (system/config_tables.c). */
#define CANOPY_RANGE_CD0 0.01, 3
#define CANOPY_RANGE_FILL_CONSTANT 1, 30
#define CANOPY_RANGE_GROWTH_EXPONENT 0.1, 12
#define CANOPY_RANGE_CX 1, 5
#define CANOPY_RANGE_ADDED_MASS 0, 10
#define CANOPY_RANGE_PROJECTED_DIAMETER_RATIO 0.05, 2

/* The built-in module of a canopy type, or NULL (loader_find_canopy also
 * looks for module files). */
const canopy_module *canopy_find(const char *id);

/* chute_system.canopy_type for stages of ABI 1.0 and 1.1 of a type with
 * these constants: FLAT_CIRCULAR when it fills by Eqn 18's constants,
 * EXTENDED_SKIRT by other Haak constants, RINGSLOT (no finite-mass law such
 * a stage knows) otherwise. */
int canopy_legacy_type(const chute_canopy_constants *c);

/* new's typical values of the [canopy] keys the type gives (C_D0, n, j, C_x,
 * k_a, D_p/D_o; j of a slotted type that gives none: 1, Knacke's Fig. 5-51
 * for slotted canopies), and the nominal diameter that gives its C_D0 the
 * T-10's drag area, as key, value, source triples, NULL-ended, into kv (at
 * most 7 triples: 22 pointers), their texts in buf (2,000 bytes are
 * enough).  A key the type gives no value keeps its generic typical value. */
void canopy_new_typicals(const canopy_module *m, const char **kv, char *buf, size_t len);

/* `describe canopy:<id>`: its constants and their sources, then an INI
 * template of [canopy] for the type. */
void canopy_describe(FILE *out, const canopy_module *m);

#endif
