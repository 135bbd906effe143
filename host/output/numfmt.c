#include "output/numfmt.h"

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

/* The ten digits of n (below 10^10) into d, with two-digit pairs. */
static void ten_digits(char *d, uint64_t n)
{
    static const char pairs[] = "00010203040506070809101112131415161718192021222324252627282930"
                                "31323334353637383940414243444546474849505152535455565758596061"
                                "62636465666768697071727374757677787980818283848586878889909192"
                                "93949596979899";
    uint32_t half[2] = {(uint32_t)(n / 100000u), (uint32_t)(n % 100000u)};
    for (int h = 0; h < 2; h++) {
        uint32_t m = half[h], q = m / 100u, r = m % 100u, q2 = q / 100u, r2 = q % 100u;
        char *o = d + 5 * h;
        o[0] = (char)('0' + q2);
        memcpy(o + 1, pairs + 2 * r2, 2);
        memcpy(o + 3, pairs + 2 * r, 2);
    }
}

/* The decimal exponent X of a (normal, 1e-5 <= a < 1e15): 10^X <= a <
 * 10^(X+1), from the binary exponent (floor(e2 log10 2), or one less),
 * mended here and in ten_significant where a lies within an ulp of a
 * power */
static int decimal_exponent(double a)
{
    static const double p10[] = {1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5,
                                 1e6,  1e7,  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);
    int e2 = (int)(bits >> 52) - 1023; /* a is normal here: -17 to 49 */
    int x = (e2 * 1233 + 4096 * 64) / 4096 - 64;
    if (x < -5)
        x = -5;
    if (x + 6 <= 20 && a >= p10[x + 6])
        x++;
    return x;
}

/* a's ten significant digits, rounded, into *digits (from 10^9 to below
 * 10^10), *x mended where the guess was one off: 0, or -1 where printf is
 * to decide. */
static int ten_significant(double a, int *x, uint64_t *digits)
{
    uint64_t d = 0;
    for (int tries = 0; tries < 3; tries++) {
        int s = 9 - *x; /* a 10^s in [1e9, 1e10) */
        uint64_t whole;
        double frac;
        if (s >= 0) {
            /* 10^s (s <= 14) is a double exactly, and a 10^s = m + r
             * exactly (fma gives the product's rounding error r): the
             * fraction of m (exact: m's ulp is 2^-19 or finer) plus r */
            static const double p10s[] = {1e0, 1e1, 1e2, 1e3, 1e4,  1e5,  1e6, 1e7,
                                          1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14};
            double m = a * p10s[s], r = fma(a, p10s[s], -m);
            if (m < 1e9) {
                (*x)--;
                continue;
            }
            if (m >= 1e10) {
                (*x)++;
                continue;
            }
            whole = (uint64_t)m;
            frac = (m - (double)whole) + r;
        } else {
            long double m = (long double)a / pow10l_exact(-s);
            if (m < 1e9L) {
                (*x)--;
                continue;
            }
            if (m >= 1e10L) {
                (*x)++;
                continue;
            }
            whole = (uint64_t)m;
            frac = (double)(m - (long double)whole);
        }
        /* The fraction is within 2^-64 of a 10^s's: one that near a half
         * (or the rounding near 10^10) is printf's to decide. */
        if (fabs(frac - 0.5) < 1e-6)
            return -1;
        d = whole + (frac > 0.5);
        if (d == 10000000000ull) {
            d = 1000000000ull;
            (*x)++;
        }
        break;
    }
    if (d < 1000000000ull || d >= 10000000000ull)
        return -1;
    *digits = d;
    return 0;
}

/* v's ten digits (digits) with the decimal exponent x as "%.10g" writes
 * them into buf; returns the length. */
static size_t g10_layout(char *buf, double v, int x, uint64_t digits)
{
    /* the digits, with room after them for the fixed-size copies below */
    char d[32];
    ten_digits(d, digits);
    memset(d + 10, '0', sizeof d - 10);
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
        /* x + 1 digits before the point, the rest after it: every digit
         * copied, the point put in and the fraction's copied after it (at
         * most 1 + 10 + 1 + 10 bytes of the buffer's 32) */
        memcpy(p, d, 10);
        memcpy(p + x + 2, d + x + 1, 10);
        p[x + 1] = '.';
        p += last > x ? last + 2 : x + 1;
    } else {
        /* 0.000ddd: the zeros written whole, the digits after them */
        memcpy(p, "0.0000", 6);
        p += 1 - x;
        memcpy(p, d, 10);
        p += last + 1;
    }
    *p = '\0';
    return (size_t)(p - buf);
}

size_t numfmt_g10(char *buf, double v)
{
    double a = fabs(v);
    if (!(a >= 1e-5 && a < 1e15)) /* zero, NaN, infinities and the far ranges */
        return slow(buf, v);
    int x = decimal_exponent(a);
    uint64_t digits;
    if (ten_significant(a, &x, &digits) != 0)
        return slow(buf, v);
    return g10_layout(buf, v, x, digits);
}
