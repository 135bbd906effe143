/* The plugin ABI's version rules (abi.h): one row per minor of this major
 * with every frozen size, and what the loader reads of a struct by its
 * header.  A new minor adds its row here; the static assert below keeps a
 * raised CHUTE_ABI_MINOR from compiling without it, and tests/unit/abi_layout.c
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
    int params_mean_it;            /* a parameter's unused default and a choice's range
                                      are checked (1.0's fields were unused) */
} abi_minor;

/* Sizes that did not change from the minor before are repeated, so that a
 * row reads whole. */
#define LIST_1_0 sizeof(chute_list_1_0), alignof(chute_list_1_0)
#define LIST_1_1 sizeof(chute_list), alignof(chute_list)
static const abi_minor rows[] = {
    /* 1.0: the system, the host's services, the state, the plugin. */
    {{CHUTE_SYSTEM_SIZE_1_0, CHUTE_HOST_SIZE_1_0, CHUTE_STATE_SIZE_1_0, CHUTE_PLUGIN_SIZE_1_0,
      0, 0, 0, 0, 0, 0, 0},
     CHUTE_PARAM_LIST + 1, LIST_1_0, 0},
#if CHUTE_ABI_MINOR >= 1
    /* 1.1: declared results, the contract; lists of any length. */
    {{CHUTE_SYSTEM_SIZE_1_0, CHUTE_HOST_SIZE_1_1, CHUTE_STATE_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_1,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_1, 0, 0, 0, 0, 0},
     CHUTE_PARAM_LIST + 1, LIST_1_1, 1},
#endif
#if CHUTE_ABI_MINOR >= 2
    /* 1.2: canopy types and modules, case warnings, CHUTE_PARAM_CHOICES. */
    {{CHUTE_SYSTEM_SIZE_1_2, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_1,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_1, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, 0, 0, 0},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1, 1},
#endif
#if CHUTE_ABI_MINOR >= 3
    /* 1.3: the per-sample update. */
    {{CHUTE_SYSTEM_SIZE_1_2, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_3,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_1, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, 0, 0, 0},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1, 1},
#endif
#if CHUTE_ABI_MINOR >= 4
    /* 1.4: the simulation. */
    {{CHUTE_SYSTEM_SIZE_1_2, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_4,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_1, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, CHUTE_SIMULATION_SIZE_1_4, CHUTE_SIM_POINT_SIZE_1_4,
      CHUTE_SIM_BODIES_SIZE_1_4},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1, 1},
#endif
#if CHUTE_ABI_MINOR >= 5
    /* 1.5: the inputs a stage ignores or replaces, v0_used_ms, notes. */
    {{CHUTE_SYSTEM_SIZE_1_2, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_5, CHUTE_PLUGIN_SIZE_1_5,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_5, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, CHUTE_SIMULATION_SIZE_1_4, CHUTE_SIM_POINT_SIZE_1_4,
      CHUTE_SIM_BODIES_SIZE_1_4},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1, 1},
#endif
#if CHUTE_ABI_MINOR >= 6
    /* 1.6: the lines' damping and the growth, the air distance, events of a kind. */
    {{CHUTE_SYSTEM_SIZE_1_6, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_5, CHUTE_PLUGIN_SIZE_1_5,
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_5, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, CHUTE_SIMULATION_SIZE_1_4, CHUTE_SIM_POINT_SIZE_1_6,
      CHUTE_SIM_BODIES_SIZE_1_6},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1, 1},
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

int abi_params_mean_it(unsigned minor)
{
    const abi_minor *r = row(minor);
    return r && r->params_mean_it;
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

/* ---- What a shared object says of itself, before it is loaded ------------ */

/* A file's tables are read with pread, every offset and count bounded by
 * the file and by these (a real plugin has some thirty sections, a few
 * libraries and versions needed, and a few dozen dynamic symbols). */
#define MAX_SECTIONS 4096
#define MAX_NEEDED 256
#define MAX_SYMBOLS (1u << 16)
#define MAX_SEGMENTS 64
#define VERSION_PREFIX "CHUTEPERF_"

typedef struct elf_file {
    int fd;
    uint64_t size;
    ElfW(Ehdr) eh;
} elf_file;

static int read_at(const elf_file *e, void *buf, size_t n, uint64_t off)
{
    if (off > e->size || n > e->size - off)
        return -1;
    return pread(e->fd, buf, n, (off_t)off) == (ssize_t)n ? 0 : -1;
}

/* An ELF object of this machine's class with section headers as they
 * should be: 0, else -1. */
static int elf_open(int fd, elf_file *e)
{
    off_t end = lseek(fd, 0, SEEK_END);
    if (end <= 0)
        return -1;
    e->fd = fd;
    e->size = (uint64_t)end;
    if (read_at(e, &e->eh, sizeof e->eh, 0) != 0 ||
        memcmp(e->eh.e_ident, ELFMAG, SELFMAG) != 0 ||
        e->eh.e_ident[EI_CLASS] != (sizeof(void *) == 8 ? ELFCLASS64 : ELFCLASS32) ||
        e->eh.e_shentsize != sizeof(ElfW(Shdr)) || e->eh.e_shnum == 0 ||
        e->eh.e_shnum > MAX_SECTIONS)
        return -1;
    return 0;
}

/* Section i, whose contents lie inside the file: 0, else -1. */
static int elf_section(const elf_file *e, unsigned i, ElfW(Shdr) *sh)
{
    if (i >= e->eh.e_shnum ||
        read_at(e, sh, sizeof *sh, e->eh.e_shoff + (uint64_t)i * sizeof *sh) != 0)
        return -1;
    if (sh->sh_type != SHT_NOBITS &&
        (sh->sh_offset > e->size || sh->sh_size > e->size - sh->sh_offset))
        return -1;
    return 0;
}

/* The string at off of string table strs, at most len - 1 bytes, into buf:
 * 0, else -1. */
static int elf_string(const elf_file *e, const ElfW(Shdr) *strs, uint64_t off, char *buf,
                      size_t len)
{
    if (off >= strs->sh_size)
        return -1;
    size_t n = strs->sh_size - off < len - 1 ? (size_t)(strs->sh_size - off) : len - 1;
    if (read_at(e, buf, n, strs->sh_offset + off) != 0)
        return -1;
    buf[n] = '\0';
    return 0;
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
    elf_file e;
    if (elf_open(fd, &e) != 0)
        return 0;
    int found = 0;
    for (unsigned i = 0; i < e.eh.e_shnum; i++) {
        ElfW(Shdr) vs, strs;
        if (elf_section(&e, i, &vs) != 0)
            return 0;
        if (vs.sh_type != SHT_GNU_verneed)
            continue;
        if (elf_section(&e, vs.sh_link, &strs) != 0 || strs.sh_type != SHT_STRTAB)
            return 0;
        /* Each file needed (Verneed) has its versions (Vernaux) in a chain;
         * the names are in the linked string table. */
        uint64_t at = vs.sh_offset, stop = vs.sh_offset + vs.sh_size;
        for (int n = 0; n < MAX_NEEDED; n++) {
            ElfW(Verneed) vn;
            if (at > stop || stop - at < sizeof vn || read_at(&e, &vn, sizeof vn, at) != 0)
                return 0;
            uint64_t aux_at = at + vn.vn_aux;
            for (unsigned k = 0; k < vn.vn_cnt && k < MAX_NEEDED; k++) {
                ElfW(Vernaux) va;
                char name[32];
                if (aux_at > stop || stop - aux_at < sizeof va ||
                    read_at(&e, &va, sizeof va, aux_at) != 0 ||
                    elf_string(&e, &strs, va.vna_name, name, sizeof name) != 0)
                    return 0;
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

/* The file offset of the n bytes at address vaddr of the object, inside a
 * loadable segment's file image: 0, else -1. */
static int elf_file_offset(const elf_file *e, uint64_t vaddr, size_t n, uint64_t *off)
{
    if (e->eh.e_phentsize != sizeof(ElfW(Phdr)) || e->eh.e_phnum > MAX_SEGMENTS)
        return -1;
    for (unsigned i = 0; i < e->eh.e_phnum; i++) {
        ElfW(Phdr) ph;
        if (read_at(e, &ph, sizeof ph, e->eh.e_phoff + (uint64_t)i * sizeof ph) != 0)
            return -1;
        if (ph.p_type != PT_LOAD || vaddr < ph.p_vaddr || ph.p_filesz > e->size ||
            vaddr - ph.p_vaddr > ph.p_filesz || n > ph.p_filesz - (vaddr - ph.p_vaddr))
            continue;
        *off = ph.p_offset + (vaddr - ph.p_vaddr);
        return 0;
    }
    return -1;
}

int abi_entry_header(int fd, const char *symbol, chute_abi_header *h)
{
    elf_file e;
    if (elf_open(fd, &e) != 0)
        return 0;
    for (unsigned i = 0; i < e.eh.e_shnum; i++) {
        ElfW(Shdr) syms, strs;
        if (elf_section(&e, i, &syms) != 0)
            return 0;
        if (syms.sh_type != SHT_DYNSYM)
            continue;
        if (elf_section(&e, syms.sh_link, &strs) != 0 || strs.sh_type != SHT_STRTAB ||
            syms.sh_entsize != sizeof(ElfW(Sym)))
            return 0;
        uint64_t count = syms.sh_size / sizeof(ElfW(Sym));
        for (uint64_t k = 0; k < count && k < MAX_SYMBOLS; k++) {
            ElfW(Sym) sym;
            char name[64];
            if (read_at(&e, &sym, sizeof sym, syms.sh_offset + k * sizeof sym) != 0)
                return 0;
            /* (a symbol's type is its info's low four bits in either class) */
            if (sym.st_shndx == SHN_UNDEF || (sym.st_info & 0xf) != STT_OBJECT ||
                sym.st_size < sizeof *h ||
                elf_string(&e, &strs, sym.st_name, name, sizeof name) != 0 ||
                strcmp(name, symbol) != 0)
                continue;
            uint64_t off;
            if (elf_file_offset(&e, sym.st_value, sizeof *h, &off) != 0 ||
                read_at(&e, h, sizeof *h, off) != 0)
                return 0;
            return 1;
        }
    }
    return 0;
}

int abi_newer_than_host(int fd, const char *entry_symbol, char *why, size_t len)
{
    chute_abi_header h;
    unsigned major, minor;
    if (abi_entry_header(fd, entry_symbol, &h) && h.major == CHUTE_ABI_MAJOR &&
        h.minor > CHUTE_ABI_MINOR) {
        snprintf(why, len, "needs plugin ABI %u.%u; this host provides %d.%d", h.major, h.minor,
                 CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR);
        return 1;
    }
    if (abi_needed_version(fd, &major, &minor) && major == CHUTE_ABI_MAJOR &&
        minor > CHUTE_ABI_MINOR) {
        snprintf(why, len, "needs plugin ABI %u.%u (it uses libchuteperf's %s%u.%u); this host "
                           "provides %d.%d", major, minor, VERSION_PREFIX, major, minor,
                 CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR);
        return 1;
    }
    return 0;
}
