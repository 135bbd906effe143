#include "numfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static size_t slow(char *buf, double v)
{
    int n = snprintf(buf, NUMFMT_G10_SIZE, "%.10g", v);
    return n > 0 ? (size_t)n : 0;
}

/* 10^k exactly, k = 0..27 (long double holds them all exactly). */
static long double pow10l_exact(int k)
{
    static long double table[28];
    static int ready;
    if (!ready) {
        long double p = 1.0L;
        for (int i = 0; i < 28; i++, p *= 10.0L)
            table[i] = p;
        ready = 1;
    }
    return table[k];
}

size_t numfmt_g10(char *buf, double v)
{
    double a = fabs(v);
    if (!(a >= 1e-5 && a < 1e15)) /* zero, NaN, infinities and the far ranges */
        return slow(buf, v);
    /* the decimal exponent X: 10^X <= a < 10^(X+1), from a table of the
     * powers (mended below where a lies within an ulp of one) */
    static const double p10[] = {1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5,
                                 1e6,  1e7,  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    int lo = 0, hi = 20; /* p10[lo] <= a < p10[hi] */
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (a >= p10[mid])
            lo = mid;
        else
            hi = mid;
    }
    int x = lo - 5;
    uint64_t digits = 0;
    for (int tries = 0; tries < 3; tries++) {
        int s = 9 - x; /* a 10^s in [1e9, 1e10) */
        long double m = s >= 0 ? (long double)a * pow10l_exact(s)
                               : (long double)a / pow10l_exact(-s);
        if (m < 1e9L) {
            x--;
            continue;
        }
        if (m >= 1e10L) {
            x++;
            continue;
        }
        uint64_t whole = (uint64_t)m;
        long double frac = m - (long double)whole;
        /* The product is within 2^-64 of a 10^s: a fraction that near a
         * half (or the rounding near 10^10) is printf's to decide. */
        if (fabsl(frac - 0.5L) < 1e-6L)
            return slow(buf, v);
        digits = whole + (frac > 0.5L);
        if (digits == 10000000000ull) {
            digits = 1000000000ull;
            x++;
        }
        break;
    }
    if (digits < 1000000000ull || digits >= 10000000000ull)
        return slow(buf, v);
    static const char pairs[] = "00010203040506070809101112131415161718192021222324252627282930"
                                "31323334353637383940414243444546474849505152535455565758596061"
                                "62636465666768697071727374757677787980818283848586878889909192"
                                "93949596979899";
    char d[10];
    for (int i = 8; i >= 0; i -= 2) {
        unsigned q = (unsigned)(digits % 100);
        digits /= 100;
        d[i] = pairs[2 * q];
        d[i + 1] = pairs[2 * q + 1];
    }
    int last = 9; /* the last digit that is not a trailing zero */
    while (last > 0 && d[last] == '0')
        last--;
    char *p = buf;
    if (v < 0)
        *p++ = '-';
    if (x < -4 || x >= 10) {
        *p++ = d[0];
        if (last > 0) {
            *p++ = '.';
            memcpy(p, d + 1, (size_t)last);
            p += last;
        }
        *p++ = 'e';
        *p++ = x < 0 ? '-' : '+';
        int e = x < 0 ? -x : x;
        if (e >= 100)
            *p++ = (char)('0' + e / 100);
        *p++ = (char)('0' + e / 10 % 10);
        *p++ = (char)('0' + e % 10);
    } else if (x >= 0) {
        /* x + 1 digits before the point, the rest after it */
        memcpy(p, d, (size_t)x + 1);
        p += x + 1;
        if (last > x) {
            *p++ = '.';
            memcpy(p, d + x + 1, (size_t)(last - x));
            p += last - x;
        }
    } else {
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -x - 1; i++)
            *p++ = '0';
        memcpy(p, d, (size_t)last + 1);
        p += last + 1;
    }
    *p = '\0';
    return (size_t)(p - buf);
}
