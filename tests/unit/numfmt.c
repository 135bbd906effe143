/* numfmt_g10 writes the bytes of printf("%.10g"): against snprintf for
 * random doubles over every range, the numbers on and near a rounding
 * boundary, the integers, and the special values. */
#include "check.h"
#include "output/numfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static uint64_t state = 0x9E3779B97F4A7C15ull;
static uint64_t next(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
}

static long mismatches;
static void one(double v)
{
    char a[NUMFMT_G10_SIZE], b[64];
    size_t n = numfmt_g10(a, v);
    snprintf(b, sizeof b, "%.10g", v);
    if (strcmp(a, b) != 0 || n != strlen(b)) {
        if (mismatches++ < 10)
            fprintf(stderr, "  %.17g: numfmt '%s', printf '%s'\n", v, a, b);
    }
}

int main(void)
{
    /* random bit patterns: every exponent */
    for (long i = 0; i < 2000000; i++) {
        uint64_t bits = next();
        double v;
        memcpy(&v, &bits, sizeof v);
        one(v);
    }
    /* random values of the ranges results have, 1e-6 to 1e16 */
    for (long i = 0; i < 3000000; i++) {
        double e = -6.0 + 22.0 * (double)(next() >> 11) * 0x1p-53;
        one(pow(10.0, e) * ((next() & 1) ? 1 : -1));
    }
    /* decimal numbers of 10 and 11 significant digits and their neighbours:
     * the rounding boundaries (x.xxxxxxxxx5) */
    for (long i = 0; i < 1000000; i++) {
        int x = (int)(next() % 20) - 5;
        double m = (double)(1000000000ull + next() % 9000000000ull) + 0.5 * (double)(next() & 1);
        double v = m * pow(10.0, x - 9);
        one(v);
        one(nextafter(v, INFINITY));
        one(nextafter(v, -INFINITY));
    }
    for (long i = -100000; i <= 100000; i++) {
        one((double)i);
        one((double)i / 8.0);
        one((double)i * 1e5);
    }
    double special[] = {0.0, -0.0, 1e-5, 9.9999999995e-6, 1e15, 999999999999999.9, 9999999999.5,
                        9999999999.4, 99999.999995, 0.0001, 0.00009999999999, 1e10, 1e9,
                        123456789012345.0, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 1e300, NAN, INFINITY,
                        -INFINITY, 5e-324, 1.7976931348623157e308};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
        one(special[i]);
    CHECK(mismatches == 0, "numfmt_g10 writes what printf writes for every value tried");
    return check_summary("numfmt");
}
