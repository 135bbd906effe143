/* Fuzz target (b): one value with its unit, and a list of them.  The first
 * byte picks the dimension; the rest is the text of the value. */
#include "fuzz_common.h"

#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_setup();
    if (size < 1 || size > 4096)
        return 0;
    chute_dimension dim = (chute_dimension)(data[0] % CHUTE_DIM_COUNT_);
    char text[4097];
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';
    char err[1024] = "";
    double v = 0;
    if (units_parse_quantity(fuzz_units, text, dim, &v, err, sizeof err) == 0)
        FUZZ_ASSERT(isfinite(v), "'%s' parsed to %g", text, v);
    else
        FUZZ_ASSERT(err[0] != '\0', "'%s' refused without a message", text);
    double list[CONFIG_MAX_LIST];
    err[0] = '\0';
    int n = config_parse_list(fuzz_units, text, dim, -1e300, 1e300, list, CONFIG_MAX_LIST, err,
                              sizeof err);
    if (n >= 0)
        for (int i = 0; i < n; i++)
            FUZZ_ASSERT(isfinite(list[i]), "list item %d of '%s' is %g", i, text, list[i]);
    else
        FUZZ_ASSERT(err[0] != '\0', "list '%s' refused without a message", text);
    return 0;
}
