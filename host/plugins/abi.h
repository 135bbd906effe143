/* The plugin ABI's version rules, in one place: what each minor of this
 * major froze (host/plugins/abi.c holds the table), and what follows from
 * a struct's header for the host that reads it.
 *
 * A struct that crosses the boundary with a header {major, minor, size}
 * was built against that minor: it is at least that minor's frozen size,
 * and a field appended after that minor is not there to read, whatever its
 * size (a plugin may be padded).  The loader asks here, never compares
 * minors itself. */
#ifndef CHUTEPERF_HOST_ABI_H
#define CHUTEPERF_HOST_ABI_H

#include "chuteperf/plugin.h"

#include <stddef.h>

/* The structs with a header of their own, whichever side allocates them. */
typedef enum abi_struct {
    ABI_SYSTEM = 0,        /* chute_system: the host's */
    ABI_HOST,              /* chute_host: the host's */
    ABI_STATE,             /* chute_state: the host's */
    ABI_PLUGIN,            /* chute_plugin: the plugin's */
    ABI_RESULT_DECL,       /* chute_result_decl (1.1): the plugin's */
    ABI_CONTRACT,          /* chute_contract (1.1): the host's, the plugin fills it */
    ABI_CANOPY_CONSTANTS,  /* chute_canopy_constants (1.2): a module's, or the host's */
    ABI_CANOPY_MODULE,     /* chute_canopy_module (1.2): a module's */
    ABI_SIMULATION,        /* chute_simulation (1.4): the plugin's */
    ABI_SIM_POINT,         /* chute_sim_point (1.4): the host's */
    ABI_SIM_BODIES,        /* chute_sim_bodies (1.4): the host's, the plugin fills it */
    ABI_STRUCT_COUNT
} abi_struct;

/* The frozen size of a struct in a minor of this major: what a struct of
 * that minor measures at least.  0 where the minor has none of it (it came
 * later) or the minor is newer than this host. */
size_t abi_size(unsigned minor, abi_struct which);

/* The struct's name, for messages and tests: "chute_plugin". */
const char *abi_struct_name(abi_struct which);

/* Whether a struct of today's sizeof(which) is what this host's own minor
 * froze (a field appended to it without a new minor's row is not). */
int abi_today_frozen(abi_struct which, size_t today_size);

/* A parameter kind a plugin of that minor may declare (CHUTE_PARAM_CHOICES
 * came with 1.2). */
int abi_param_kind_known(unsigned minor, int kind);

/* Whether a parameter table of that minor says what it means: no default
 * that is never used, a choice's or boolean's range its indices (from 1.1;
 * 1.0's tables are taken as they are, the fields were unused). */
int abi_params_mean_it(unsigned minor);

/* The size and alignment of a config field of a LIST parameter in a plugin
 * of that minor: 1.0's list held its values in place (chute_list_1_0). */
size_t abi_list_size(unsigned minor);
size_t abi_list_align(unsigned minor);

/* The fields chute_plugin gained after 1.0, where the plugin's header says
 * its minor has them and its size reaches them: NULL otherwise (a 1.0
 * plugin's struct ends before them, and nothing there is read). */
typedef int (*abi_contract_fn)(void *self, chute_contract *out);
typedef int (*abi_update_fn)(void *self, char *err, size_t errlen);
abi_contract_fn abi_plugin_contract(const chute_plugin *p);
abi_update_fn abi_plugin_update(const chute_plugin *p);
const chute_simulation *abi_plugin_simulation(const chute_plugin *p);
const chute_param_note *abi_plugin_notes(const chute_plugin *p);

/* The newest version of libchuteperf that the ELF shared object open on fd
 * needs (its version-needed section: CHUTEPERF_<major>.<minor>, which the
 * library's version script gives each symbol by the minor that brought
 * it), read from the file before it is loaded, so that a plugin of a newer
 * minor is refused by name instead of by the dynamic linker.  1 with the
 * newest in *major and *minor; 0 where it needs none, or the file is not an
 * ELF object of this machine's class whose tables can be read: dlopen then
 * says what is wrong with it, as before. */
int abi_needed_version(int fd, unsigned *major, unsigned *minor);

/* The header at the start of the data object `symbol` that the ELF shared
 * object open on fd defines (its entry: "chute_plugin_entry_v1"), read from
 * the file before it is loaded (a header's integers are in the file as
 * built; only pointers are relocated): 1 with it in *h, 0 where the file
 * defines no such object in a loadable segment, or its tables cannot be
 * read.  Nothing of it is trusted beyond a refusal: loading checks it all
 * again. */
int abi_entry_header(int fd, const char *symbol, chute_abi_header *h);

/* Whether the shared object open on fd, whose entry is entry_symbol, is of
 * a minor newer than this host's: by its entry's header, or by the newest
 * libchuteperf version it needs (a plugin that declares an older minor but
 * calls a newer function).  1 with why ("needs plugin ABI 1.7; this host
 * provides 1.6"), else 0: everything else is left to loading and its
 * checks, which say what they always said. */
int abi_newer_than_host(int fd, const char *entry_symbol, char *why, size_t len);

#endif /* CHUTEPERF_HOST_ABI_H */
