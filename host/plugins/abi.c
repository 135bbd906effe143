/* The plugin ABI's version rules (abi.h): one row per minor of this major
 * with every frozen size, and what the loader reads of a struct by its
 * header.  A new minor adds its row here; the static assert below keeps a
 * raised CHUTE_ABI_MINOR from compiling without it, and tests/test_abi.c
 * checks that the newest row is today's sizeof of every struct. */
#include "plugins/abi.h"

#include <elf.h>
#include <link.h>
#include <stdalign.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

typedef struct abi_minor {
    size_t size[ABI_STRUCT_COUNT]; /* 0: none in this minor */
    int param_kinds;               /* the kinds before this: CHUTE_PARAM_REAL, ... */
    size_t list_size, list_align;  /* a LIST parameter's field */
} abi_minor;

/* Sizes that did not change from the minor before are repeated, so that a
 * row reads whole. */
#define LIST_1_0 sizeof(chute_list_1_0), alignof(chute_list_1_0)
#define LIST_1_1 sizeof(chute_list), alignof(chute_list)
static const abi_minor rows[] = {
    /* 1.0: the system, the host's services, the state, the plugin. */
    {{CHUTE_SYSTEM_SIZE_1_0, CHUTE_HOST_SIZE_1_0, CHUTE_STATE_SIZE_1_0, CHUTE_PLUGIN_SIZE_1_0,
      0, 0, 0, 0, 0, 0, 0},
     CHUTE_PARAM_LIST + 1, LIST_1_0},
#if CHUTE_ABI_MINOR >= 1
    /* 1.1: declared results, the contract; lists of any length. */
    {{CHUTE_SYSTEM_SIZE_1_0, CHUTE_HOST_SIZE_1_1, CHUTE_STATE_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_1,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_1, 0, 0, 0, 0, 0},
     CHUTE_PARAM_LIST + 1, LIST_1_1},
#endif
#if CHUTE_ABI_MINOR >= 2
    /* 1.2: canopy types and modules, case warnings, CHUTE_PARAM_CHOICES. */
    {{CHUTE_SYSTEM_SIZE_1_2, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_1,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_1, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, 0, 0, 0},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1},
#endif
#if CHUTE_ABI_MINOR >= 3
    /* 1.3: the per-sample update. */
    {{CHUTE_SYSTEM_SIZE_1_2, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_3,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_1, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, 0, 0, 0},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1},
#endif
#if CHUTE_ABI_MINOR >= 4
    /* 1.4: the simulation. */
    {{CHUTE_SYSTEM_SIZE_1_2, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_4,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_1, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, CHUTE_SIMULATION_SIZE_1_4, CHUTE_SIM_POINT_SIZE_1_4,
      CHUTE_SIM_BODIES_SIZE_1_4},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1},
#endif
#if CHUTE_ABI_MINOR >= 5
    /* 1.5: the inputs a stage ignores or replaces, v0_used_ms, notes. */
    {{CHUTE_SYSTEM_SIZE_1_2, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_5, CHUTE_PLUGIN_SIZE_1_5,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_5, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, CHUTE_SIMULATION_SIZE_1_4, CHUTE_SIM_POINT_SIZE_1_4,
      CHUTE_SIM_BODIES_SIZE_1_4},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1},
#endif
#if CHUTE_ABI_MINOR >= 6
    /* 1.6: the lines' damping and the growth, the air distance, events of a kind. */
    {{CHUTE_SYSTEM_SIZE_1_6, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_5, CHUTE_PLUGIN_SIZE_1_5,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_5, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, CHUTE_SIMULATION_SIZE_1_4, CHUTE_SIM_POINT_SIZE_1_6,
      CHUTE_SIM_BODIES_SIZE_1_6},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1},
#endif
    /* (the next minor's row here) */
};

_Static_assert(sizeof rows / sizeof rows[0] == CHUTE_ABI_MINOR + 1,
               "host/plugins/abi.c: every minor of this major up to CHUTE_ABI_MINOR needs its "
               "row of frozen sizes");

static const abi_minor *row(unsigned minor)
{
    return minor <= CHUTE_ABI_MINOR ? &rows[minor] : NULL;
}

size_t abi_size(unsigned minor, abi_struct which)
{
    const abi_minor *r = row(minor);
    return r && (unsigned)which < ABI_STRUCT_COUNT ? r->size[which] : 0;
}

const char *abi_struct_name(abi_struct which)
{
    static const char *const names[ABI_STRUCT_COUNT] = {
        "chute_system",           "chute_host",          "chute_state",
        "chute_plugin",           "chute_result_decl",   "chute_contract",
        "chute_canopy_constants", "chute_canopy_module", "chute_simulation",
        "chute_sim_point",        "chute_sim_bodies"};
    return (unsigned)which < ABI_STRUCT_COUNT ? names[which] : "?";
}

int abi_today_frozen(abi_struct which, size_t today_size)
{
    return abi_size(CHUTE_ABI_MINOR, which) == today_size;
}

int abi_param_kind_known(unsigned minor, int kind)
{
    const abi_minor *r = row(minor);
    return r && kind >= 0 && kind < r->param_kinds;
}

size_t abi_list_size(unsigned minor)
{
    const abi_minor *r = row(minor);
    return r ? r->list_size : sizeof(chute_list);
}

size_t abi_list_align(unsigned minor)
{
    const abi_minor *r = row(minor);
    return r ? r->list_align : alignof(chute_list);
}

/* A field of chute_plugin that came with `since`: there where the header's
 * minor has it and its size reaches that minor's frozen size. */
static int plugin_has(const chute_plugin *p, unsigned since)
{
    return p->hdr.minor >= since && p->hdr.size >= abi_size(since, ABI_PLUGIN) &&
           abi_size(since, ABI_PLUGIN) > 0;
}

abi_contract_fn abi_plugin_contract(const chute_plugin *p)
{
    return plugin_has(p, 1) ? p->contract : NULL;
}

abi_update_fn abi_plugin_update(const chute_plugin *p)
{
    return plugin_has(p, 3) ? p->update : NULL;
}

const chute_simulation *abi_plugin_simulation(const chute_plugin *p)
{
    return plugin_has(p, 4) ? p->simulation : NULL;
}

const chute_param_note *abi_plugin_notes(const chute_plugin *p)
{
    return plugin_has(p, 5) ? p->notes : NULL;
}

/* ---- What a shared object needs of libchuteperf ---------------------------- */

/* The version-needed tables of a file are read with pread, every offset
 * and count bounded by the file and by these (a real plugin needs a few
 * libraries and a few versions of each). */
#define MAX_SECTIONS 4096
#define MAX_NEEDED 256
#define VERSION_PREFIX "CHUTEPERF_"

static int read_at(int fd, void *buf, size_t n, uint64_t off, uint64_t file_size)
{
    if (off > file_size || n > file_size - off)
        return -1;
    return pread(fd, buf, n, (off_t)off) == (ssize_t)n ? 0 : -1;
}

/* "CHUTEPERF_1.6" into 1 and 6; 0 for another name. */
static int parse_version(const char *name, unsigned *major, unsigned *minor)
{
    size_t n = strlen(VERSION_PREFIX);
    if (strncmp(name, VERSION_PREFIX, n) != 0)
        return 0;
    char dot, end;
    return sscanf(name + n, "%u%c%u%c", major, &dot, minor, &end) == 3 && dot == '.';
}

int abi_needed_version(int fd, unsigned *major, unsigned *minor)
{
    off_t end = lseek(fd, 0, SEEK_END);
    if (end <= 0)
        return 0;
    uint64_t size = (uint64_t)end;
    ElfW(Ehdr) eh;
    if (read_at(fd, &eh, sizeof eh, 0, size) != 0 || memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 ||
        eh.e_ident[EI_CLASS] != (sizeof(void *) == 8 ? ELFCLASS64 : ELFCLASS32) ||
        eh.e_shentsize != sizeof(ElfW(Shdr)) || eh.e_shnum == 0 || eh.e_shnum > MAX_SECTIONS)
        return 0;
    int found = 0;
    for (unsigned i = 0; i < eh.e_shnum; i++) {
        ElfW(Shdr) vs, strs;
        if (read_at(fd, &vs, sizeof vs, eh.e_shoff + (uint64_t)i * sizeof vs, size) != 0)
            return 0;
        if (vs.sh_type != SHT_GNU_verneed)
            continue;
        if (vs.sh_link >= eh.e_shnum ||
            read_at(fd, &strs, sizeof strs, eh.e_shoff + (uint64_t)vs.sh_link * sizeof strs,
                    size) != 0 ||
            strs.sh_offset > size || strs.sh_size > size - strs.sh_offset ||
            vs.sh_offset > size || vs.sh_size > size - vs.sh_offset)
            return 0;
        /* Each file needed (Verneed) has its versions (Vernaux) in a chain;
         * the names are in the linked string table. */
        uint64_t at = vs.sh_offset, stop = vs.sh_offset + vs.sh_size;
        for (int n = 0; n < MAX_NEEDED; n++) {
            ElfW(Verneed) vn;
            if (at > stop || stop - at < sizeof vn || read_at(fd, &vn, sizeof vn, at, size) != 0)
                return 0;
            uint64_t aux_at = at + vn.vn_aux;
            for (unsigned k = 0; k < vn.vn_cnt && k < MAX_NEEDED; k++) {
                ElfW(Vernaux) va;
                char name[32] = "";
                if (aux_at > stop || stop - aux_at < sizeof va ||
                    read_at(fd, &va, sizeof va, aux_at, size) != 0 || va.vna_name >= strs.sh_size)
                    return 0;
                size_t len = strs.sh_size - va.vna_name;
                if (len > sizeof name - 1)
                    len = sizeof name - 1;
                if (read_at(fd, name, len, strs.sh_offset + va.vna_name, size) != 0)
                    return 0;
                name[len] = '\0';
                unsigned ma, mi;
                if (parse_version(name, &ma, &mi) &&
                    (!found || ma > *major || (ma == *major && mi > *minor))) {
                    *major = ma;
                    *minor = mi;
                    found = 1;
                }
                if (!va.vna_next)
                    break;
                aux_at += va.vna_next;
            }
            if (!vn.vn_next)
                break;
            at += vn.vn_next;
        }
    }
    return found;
}
