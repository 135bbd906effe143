/* Fuzz target (e): a sounding or wind profile file (host/system/sounding.c:
 * the Wyoming listing and the CSV).  Whatever the bytes, the reader either
 * refuses them with a message naming the file, or gives series in strictly
 * increasing altitude whose every value is finite, whose density is
 * positive and finite inside them and NaN outside.  Seeds: the shipped
 * soundings (conf/examples/standard-sounding.*). */
#include "fuzz_common.h"
#include "system/sounding.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_series(const sounding_series *q)
{
    for (size_t i = 0; i < q->n; i++) {
        FUZZ_ASSERT(isfinite(q->z_m[i]) && isfinite(q->a[i]) && isfinite(q->b[i]),
                    "level %zu not finite", i);
        FUZZ_ASSERT(i == 0 || q->z_m[i] > q->z_m[i - 1], "altitudes not increasing at %zu", i);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_setup();
    if (size > 64 * 1024)
        return 0;
    static char path[64];
    if (!path[0])
        snprintf(path, sizeof path, "/tmp/fuzz-sounding-%ld.txt", (long)getpid());
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    for (int thermo = 0; thermo < 2; thermo++) {
        char err[1024] = "";
        sounding *s = sounding_read(path, fuzz_units, thermo, err, sizeof err);
        if (!s) {
            FUZZ_ASSERT(strncmp(err, path, strlen(path)) == 0, "a refusal without the file: %s",
                        err);
            continue;
        }
        check_series(&s->thermo);
        check_series(&s->wind);
        FUZZ_ASSERT(!thermo || s->thermo.n > 0, "an atmosphere without levels");
        FUZZ_ASSERT(thermo || s->wind.n > 0, "a wind profile without levels");
        if (s->thermo.n) {
            double lo = s->thermo.z_m[0], hi = s->thermo.z_m[s->thermo.n - 1];
            for (int k = 0; k <= 8; k++) {
                double z = lo + (hi - lo) * k / 8.0;
                double rho = sounding_density(s, z, NULL, NULL);
                FUZZ_ASSERT(rho > 0.0 && isfinite(rho), "density %g at %g m", rho, z);
            }
            FUZZ_ASSERT(isnan(sounding_density(s, hi + 1.0 + fabs(hi) * 1e-9, NULL, NULL)),
                        "a density above the sounding");
        }
        if (s->wind.n) {
            double e, n, z = 0.5 * (s->wind.z_m[0] + s->wind.z_m[s->wind.n - 1]);
            FUZZ_ASSERT(sounding_wind(s, z, &e, &n) == 0 && isfinite(e) && isfinite(n),
                        "the wind inside the profile");
        }
        sounding_free(s);
    }
    return 0;
}
