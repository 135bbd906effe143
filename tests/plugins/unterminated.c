/* A plugin whose id runs, with no NUL, to the very end of its last loadable
 * segment: a host that looks for the end with strlen reads past what is
 * mapped.  Built with -fcommon: the linker puts COMMON symbols after all of
 * .bss, so the tentative `unterminated_tail` ends where the segment ends.  A
 * constructor checks that it does before it fills the tail and points the id
 * at it; where the toolchain lays the object out otherwise, the summary says
 * so and the test is skipped rather than passed. */
#define _GNU_SOURCE
#include <chuteperf/plugin.h>

#include <dlfcn.h>
#include <link.h>
#include <stdint.h>
#include <string.h>

/* Tentative, not static: a COMMON symbol under -fcommon. */
char unterminated_tail[4096];

static int u_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    (void)host, (void)sys, (void)config, (void)err, (void)errlen;
    *self = NULL;
    return CHUTE_OK;
}

static int u_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)self, (void)st, (void)err, (void)errlen;
    return CHUTE_OK;
}

static void u_destroy(void *self)
{
    (void)self;
}

static const chute_param u_params[] = {CHUTE_PARAM_END};

/* Writable: the constructor sets the id. */
CHUTE_EXPORT chute_plugin chute_plugin_entry_v1 = {
    .hdr = CHUTE_ABI_HEADER(chute_plugin), .id = "unterminated",
    .summary = "not arranged: the tail does not end its segment", .params = u_params,
    .config_size = 0, .create = u_create, .run = u_run, .destroy = u_destroy};

struct search {
    uintptr_t base, tail_end;
    int ends_segment;
};

static int find_segment(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size;
    struct search *s = data;
    if ((uintptr_t)info->dlpi_addr != s->base)
        return 0;
    for (size_t i = 0; i < info->dlpi_phnum; i++) {
        const ElfW(Phdr) *ph = &info->dlpi_phdr[i];
        if (ph->p_type == PT_LOAD &&
            s->base + (uintptr_t)ph->p_vaddr + (uintptr_t)ph->p_memsz == s->tail_end)
            s->ends_segment = 1;
    }
    return 1;
}

__attribute__((constructor)) static void arrange(void)
{
    Dl_info info;
    struct link_map *self = NULL;
    if (!dladdr1(unterminated_tail, &info, (void **)&self, RTLD_DL_LINKMAP) || !self)
        return;
    struct search s = {(uintptr_t)self->l_addr,
                       (uintptr_t)unterminated_tail + sizeof unterminated_tail, 0};
    dl_iterate_phdr(find_segment, &s);
    if (!s.ends_segment)
        return;
    memset(unterminated_tail, 'u', sizeof unterminated_tail);
    chute_plugin_entry_v1.id = unterminated_tail;
    chute_plugin_entry_v1.summary = "an id without a NUL up to the end of its segment";
}
