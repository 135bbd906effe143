/* Fuzz target (d): merge's state reader.  The bytes are one or two state
 * files (split at a line "--\n"); each gets its checksum line made right
 * again, as someone who edits a state on purpose would, so that the input
 * reaches the reader behind the checksum.  Properties: no crash, no leak,
 * no allocation beyond what the file's size allows (libFuzzer's
 * -rss_limit_mb and -malloc_limit_mb), every refusal a status 2 with a
 * message naming a file; a merge that is accepted writes a report. */
#include "fuzz_common.h"

#include "engine/montecarlo.h"
#include "output/mc_report.h"

#include <inttypes.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A temporary file of the bytes, its end line the checksum of the others. */
static FILE *state_of(const uint8_t *p, size_t n)
{
    FILE *f = tmpfile();
    if (!f)
        abort();
    uint64_t h = MC_HASH_START;
    size_t i = 0;
    while (i < n) {
        size_t j = i;
        while (j < n && p[j] != '\n')
            j++;
        size_t len = j < n ? j - i + 1 : j - i;
        if (!(len == 21 && memcmp(p + i, "end ", 4) == 0)) {
            fwrite(p + i, 1, len, f);
            h = mc_hash(h, p + i, len);
        }
        i += len;
    }
    if (n && p[n - 1] != '\n') {
        fputc('\n', f);
        h = mc_hash(h, "\n", 1);
    }
    fprintf(f, "end %016" PRIx64 "\n", h);
    fflush(f);
    rewind(f);
    return f;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const uint8_t *split = NULL;
    for (size_t i = 0; i + 3 <= size; i++)
        if ((i == 0 || data[i - 1] == '\n') && memcmp(data + i, "--\n", 3) == 0) {
            split = data + i;
            break;
        }
    FILE *files[2];
    const char *names[2] = {"a.state", "b.state"};
    size_t n = 1;
    files[0] = state_of(data, split ? (size_t)(split - data) : size);
    if (split) {
        files[1] = state_of(split + 3, size - (size_t)(split + 3 - data));
        n = 2;
    }
    FILE *out = fopen("/dev/null", "w");
    if (!out)
        abort();
    mc_output mo = mc_report_output(out, (report_format)(size % 3), UNITS_IMPERIAL);
    char err[2048] = "";
    int rc = mc_merge(files, names, n, &mo, err, sizeof err);
    FUZZ_ASSERT(rc == 0 || rc == 1 || rc == 2, "merge status %d (%s)", rc, err);
    FUZZ_ASSERT(rc != 2 || *err, "a refusal with no message");
    FUZZ_ASSERT(rc != 2 || strstr(err, ".state") || strstr(err, "shard"),
                "a refusal naming no file: %s", err);
    FUZZ_ASSERT(rc == 2 || mo.begun, "an accepted merge wrote no report");
    fclose(out);
    for (size_t i = 0; i < n; i++)
        fclose(files[i]);
    return 0;
}
