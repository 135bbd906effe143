/* The host's sections as the files of config read them (config_tables.c):
 * the host-only kinds of parameter, the rows and keys one file names for
 * another.  Internal to system/. */
#ifndef CHUTEPERF_CONFIG_TABLES_INTERNAL_H
#define CHUTEPERF_CONFIG_TABLES_INTERNAL_H

#include "system/config_tables.h"

#include <stddef.h>

/* Host-only kinds, outside the ABI's enumeration on purpose (no plugin can
 * declare them): free text of the [system] table, parsed by hand; and
 * [canopy] type, a built-in type (`choices`) or a canopy module's, which
 * resolve_canopy looks up through the loader. */
#define CONFIG_PARAM_TEXT ((chute_param_kind)100)
#define CONFIG_PARAM_CANOPY ((chute_param_kind)101)
/* [conditions] path_angle: an angle with its unit (deg or rad), which no
 * plugin parameter has (the chute_dimension enumeration has no angle). */
#define CONFIG_PARAM_ANGLE ((chute_param_kind)102)
/* [atmosphere] temperature_offset: a temperature difference (K, degC, degF),
 * which the chute_dimension enumeration does not have either. */
#define CONFIG_PARAM_TEMPERATURE ((chute_param_kind)103)
/* [atmosphere] sounding, [wind] profile: a file's name (beside the system
 * file); [wind] from: one angle or a list of them (deg true); parsed by
 * hand (config_wind.c) */
#define CONFIG_PARAM_FILE ((chute_param_kind)104)
#define CONFIG_PARAM_DIRECTIONS ((chute_param_kind)105)

/* [conditions] landing_zone_elevation: its row in config_tables.c's
 * conditions table */
#define CONDITIONS_ELEVATION 5

/* [strength] <member>_strength = FORCE: the strength of a member that a
 * stage's declared load is on; the chain checks that one is (chain_new). */
#define MEMBER_SUFFIX "_strength"

/* The host's own sections, in the order the did-you-means weigh them. */
size_t host_section_count(void);
const char *host_section_name(size_t i);
/* [strength] <member>_strength: a key of a member's strength. */
int is_member_key(const char *key);

int known_key(const chute_param *table, const char *key);

#endif
