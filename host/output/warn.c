#include "output/warn.h"

#include "base/text.h"

#include <inttypes.h>
#include <string.h>

static warn_tally printed; /* the command's (one command a process) */
static uint64_t printed_order;

void warn_print(FILE *out, units_system us, const char *text)
{
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", text);
    warn_units_first(buf, sizeof buf, us);
    uint64_t n = warn_tally_add(&printed, buf, printed_order++);
    if (n > WARN_PRINTED_PER_KIND || n == 0)
        return;
    fputs("chuteperf: warning: ", out);
    text_fputs_clean(buf, out);
    fputc('\n', out);
}

void warn_summary(FILE *out)
{
    for (size_t i = 0; i < printed.n_kinds; i++) {
        const warn_kind *k = &printed.kinds[i];
        if (k->n <= WARN_PRINTED_PER_KIND)
            continue;
        char head[120];
        snprintf(head, sizeof head, "%s", k->text);
        if (strlen(k->text) >= sizeof head)
            memcpy(head + sizeof head - 4, "...", 4);
        fprintf(out, "chuteperf: warning: %" PRIu64 " more warnings like '", k->n - WARN_PRINTED_PER_KIND);
        text_fputs_clean(head, out);
        fprintf(out, "' (%" PRIu64 " in all; the first %d printed)\n", k->n, WARN_PRINTED_PER_KIND);
    }
    if (printed.others)
        fprintf(out, "chuteperf: warning: %" PRIu64 " more warnings of other kinds, not printed\n",
                printed.others);
    memset(&printed, 0, sizeof printed);
    printed_order = 0;
}
