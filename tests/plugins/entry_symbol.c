/* Plugins whose entry symbol itself is wrong: one source, compiled once per
 * variant with -DENTRY_<NAME>.  The host must refuse each with a message
 * before it reads (or follows) anything the symbol holds that the symbol's
 * ELF size and type do not vouch for. */
#include <chuteperf/plugin.h>

#include <stdint.h>

#if defined(ENTRY_GARBAGE)
/* Bytes of no meaning where the struct should be: the header already
 * fails. */
CHUTE_EXPORT const unsigned char chute_plugin_entry_v1[64] = {
    0xde, 0xad, 0xbe, 0xef, 0x13, 0x37, 0xc0, 0xde, 0x41, 0x41, 0x41, 0x41, 0x41,
    0x41, 0x41, 0x41, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f, 0x01, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x55, 0xaa, 0x55, 0xaa, 0x55, 0xaa, 0x55, 0xaa, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x80, 0xff, 0xff, 0x1b, 0x5b, 0x32, 0x4a, 0x07, 0x00, 0x00, 0x00};

#elif defined(ENTRY_GARBAGE_BODY)
/* A correct header over garbage: every pointer field is 0x4141414141414141
 * or the like, and config_size is huge. */
CHUTE_EXPORT _Alignas(chute_plugin) const struct {
    chute_abi_header hdr;
    unsigned char rest[sizeof(chute_plugin) - sizeof(chute_abi_header)];
} chute_plugin_entry_v1 = {
    CHUTE_ABI_HEADER(chute_plugin),
    {0x41, 0x41, 0x41, 0x41, 0x41, 0x41, 0x41, 0x41, 0x42, 0x42, 0x42, 0x42, 0x42, 0x42,
     0x42, 0x42, 0x43, 0x43, 0x43, 0x43, 0x43, 0x43, 0x43, 0x43, 0x44, 0x44, 0x44, 0x44,
     0x44, 0x44, 0x44, 0x44, 0x45, 0x45, 0x45, 0x45, 0x45, 0x45, 0x45, 0x45, 0x46, 0x46,
     0x46, 0x46, 0x46, 0x46, 0x46, 0x46, 0x47, 0x47, 0x47, 0x47, 0x47, 0x47, 0x47, 0x47}};

#elif defined(ENTRY_TINY)
/* Smaller than even the header. */
CHUTE_EXPORT const unsigned char chute_plugin_entry_v1[4] = {1, 0, 64, 0};

#elif defined(ENTRY_HEADER_ONLY)
/* A header that claims a whole struct, and nothing after it. */
CHUTE_EXPORT const chute_abi_header chute_plugin_entry_v1 = CHUTE_ABI_HEADER(chute_plugin);

#elif defined(ENTRY_FUNCTION)
/* The right name on code. */
CHUTE_EXPORT void chute_plugin_entry_v1(void);
CHUTE_EXPORT void chute_plugin_entry_v1(void)
{
}

#elif defined(ENTRY_TLS)
/* A thread-local: dlsym gives this thread's copy, which lies in no
 * segment of the plugin. */
static int t_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    (void)host, (void)sys, (void)config, (void)self, (void)err, (void)errlen;
    return CHUTE_OK;
}
static int t_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)self, (void)st, (void)err, (void)errlen;
    return CHUTE_OK;
}
static void t_destroy(void *self)
{
    (void)self;
}
static const chute_param t_params[] = {CHUTE_PARAM_END};
CHUTE_EXPORT _Thread_local chute_plugin chute_plugin_entry_v1 = {
    .hdr = CHUTE_ABI_HEADER(chute_plugin), .id = PLUGIN_ID, .summary = "a thread-local entry",
    .params = t_params, .config_size = 0, .create = t_create, .run = t_run,
    .destroy = t_destroy};

#else
#error "entry_symbol.c: define one ENTRY_<NAME>"
#endif
