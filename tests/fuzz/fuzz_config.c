/* Fuzz target (a): a whole system file through inih, config validation and
 * units, then its chain and up to 4 cases.  Seeds: conf/systems. */
#include "fuzz_common.h"

#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_setup();
    if (size > 64 * 1024)
        return 0;
    fuzz_system_text((const char *)data, size, 4, 0);
    return 0;
}
