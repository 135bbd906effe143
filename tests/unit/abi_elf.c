/* What the host reads of a plugin's file before loading it
 * (host/plugins/abi.c: its entry's header, the libchuteperf versions it
 * needs) from files that are not as the linker wrote them.  The intact
 * files give what they hold (a plugin of today: its minor, and the newest
 * version it uses; one of 1.0 linked without versions: 1.0 and none);
 * every truncation gives that or nothing; and 20,000 corruptions from a
 * fixed seed (bytes of the ELF header, the section headers, the version
 * and symbol tables) are read without a fault (AddressSanitizer in the
 * sanitizer build): what they give is not checked, as a corrupt file is
 * the checks' after loading to refuse.
 *
 * usage: test_abi_elf TODAY_PLUGIN OLD_PLUGIN */
#include "check.h"

#include "plugins/abi.h"

#include <elf.h>
#include <link.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define ENTRY "chute_plugin_entry_v1"
#define CORRUPTIONS 20000

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    CHECK(f != NULL, "%s: cannot open", path);
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    rewind(f);
    unsigned char *b = len > 0 ? malloc((size_t)len) : NULL;
    *n = b && fread(b, 1, (size_t)len, f) == (size_t)len ? (size_t)len : 0;
    fclose(f);
    CHECK(*n > 0, "%s: cannot read", path);
    return b;
}

/* One temporary file, rewritten for each reading. */
static FILE *scratch;

/* The bytes as the whole of the scratch file: its descriptor, or -1. */
static int as_file(const unsigned char *b, size_t n)
{
    int fd = fileno(scratch);
    if (ftruncate(fd, 0) != 0 || (n && pwrite(fd, b, n, 0) != (ssize_t)n))
        return -1;
    return fd;
}

typedef struct reading {
    int has_header, has_version;
    chute_abi_header h;
    unsigned major, minor;
} reading;

static int read_fd(int fd, reading *r)
{
    memset(r, 0, sizeof *r);
    r->has_header = abi_entry_header(fd, ENTRY, &r->h);
    r->has_version = abi_needed_version(fd, &r->major, &r->minor);
    return 0;
}

static reading read_file(const unsigned char *b, size_t n)
{
    reading r = {0};
    int fd = as_file(b, n);
    CHECK(fd >= 0, "a temporary file");
    if (fd >= 0)
        read_fd(fd, &r);
    return r;
}

/* The ranges a corruption aims at: [start, end) pairs. */
typedef struct span {
    size_t start, end;
} span;

static size_t spans_of(const unsigned char *b, size_t n, span *s, size_t max)
{
    const ElfW(Ehdr) *eh = (const ElfW(Ehdr) *)b;
    size_t k = 0;
    s[k++] = (span){0, sizeof *eh};
    size_t sh_end = eh->e_shoff + (size_t)eh->e_shnum * sizeof(ElfW(Shdr));
    if (sh_end <= n)
        s[k++] = (span){eh->e_shoff, sh_end};
    for (unsigned i = 0; i < eh->e_shnum && sh_end <= n && k < max; i++) {
        const ElfW(Shdr) *sh = (const ElfW(Shdr) *)(b + eh->e_shoff) + i;
        if ((sh->sh_type == SHT_GNU_verneed || sh->sh_type == SHT_DYNSYM ||
             sh->sh_type == SHT_STRTAB) && sh->sh_offset + sh->sh_size <= n && sh->sh_size)
            s[k++] = (span){sh->sh_offset, sh->sh_offset + sh->sh_size};
    }
    return k;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: test_abi_elf TODAY_PLUGIN OLD_PLUGIN\n");
        return 2;
    }
    scratch = tmpfile();
    if (!scratch) {
        fprintf(stderr, "test_abi_elf: no temporary file\n");
        return 2;
    }
    size_t n_today = 0, n_old = 0;
    unsigned char *today = slurp(argv[1], &n_today), *old = slurp(argv[2], &n_old);
    if (!today || !old)
        return check_summary("test_abi_elf");

    reading t = read_file(today, n_today), o = read_file(old, n_old);
    CHECK(t.has_header && t.h.major == CHUTE_ABI_MAJOR && t.h.minor == CHUTE_ABI_MINOR &&
              t.h.size == sizeof(chute_plugin),
          "%s: its entry's header %d: %u.%u, %u bytes", argv[1], t.has_header, t.h.major,
          t.h.minor, t.h.size);
    CHECK(t.has_version && t.major == CHUTE_ABI_MAJOR && t.minor == CHUTE_ABI_MINOR,
          "%s: needs CHUTEPERF_%u.%u (%d)", argv[1], t.major, t.minor, t.has_version);
    CHECK(o.has_header && o.h.major == 1 && o.h.minor == 0 && o.h.size == CHUTE_PLUGIN_SIZE_1_0,
          "%s: its entry's header %d: %u.%u, %u bytes", argv[2], o.has_header, o.h.major,
          o.h.minor, o.h.size);
    CHECK(!o.has_version, "%s: needs CHUTEPERF_%u.%u, linked without versions", argv[2],
          o.major, o.minor);
    printf("%s: ABI %u.%u, needs CHUTEPERF_%u.%u; %s: ABI %u.%u, needs no version\n", argv[1],
           t.h.major, t.h.minor, t.major, t.minor, argv[2], o.h.major, o.h.minor);

    /* Truncations, from the end down: what is read is the intact file's,
     * or nothing. */
    int truncations = 0, fd = as_file(today, n_today);
    CHECK(fd >= 0, "a temporary file");
    for (size_t len = n_today; fd >= 0 && len-- > 0; len -= len > 4096 ? 60 : 0) {
        reading r;
        truncations++;
        CHECK(ftruncate(fd, (off_t)len) == 0, "truncate to %zu", len);
        read_fd(fd, &r);
        CHECK(!r.has_header || memcmp(&r.h, &t.h, sizeof r.h) == 0,
              "cut at %zu: a header %u.%u", len, r.h.major, r.h.minor);
        CHECK(!r.has_version || (r.major == t.major && r.minor == t.minor),
              "cut at %zu: CHUTEPERF_%u.%u", len, r.major, r.minor);
    }
    printf("%d truncations read\n", truncations);

    /* Corruptions. */
    span s[64];
    size_t n_spans = spans_of(today, n_today, s, 64);
    /* Each corruption written into the intact file and undone after. */
    fd = as_file(today, n_today);
    CHECK(fd >= 0, "a temporary file");
    srand(25);
    int read_header = 0, read_version = 0, written = 1;
    for (int i = 0; fd >= 0 && i < CORRUPTIONS; i++) {
        size_t at[8];
        int bytes = 1 + rand() % 8;
        for (int k = 0; k < bytes; k++) {
            const span *sp = &s[(size_t)rand() % n_spans];
            at[k] = sp->start + (size_t)rand() % (sp->end - sp->start);
            unsigned char c = (unsigned char)(rand() % 4 == 0 ? 0xff : rand());
            written &= pwrite(fd, &c, 1, (off_t)at[k]) == 1;
        }
        reading r;
        read_fd(fd, &r);
        read_header += r.has_header;
        read_version += r.has_version;
        for (int k = bytes; k-- > 0;)
            written &= pwrite(fd, today + at[k], 1, (off_t)at[k]) == 1;
    }
    CHECK(written, "the corruptions written and undone");
    printf("%d corruptions read (%d gave a header, %d a version)\n", CORRUPTIONS, read_header,
           read_version);
    free(today);
    free(old);
    fclose(scratch);
    return check_summary("test_abi_elf");
}
