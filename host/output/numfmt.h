/* Numbers as text for the CSV, fast: the bytes printf("%.10g") writes, in
 * a fraction of its time (printf's formatting cost more than a case's
 * physics).  Values whose rounding to 10 digits is not plain from a long
 * double product, and those outside 1e-5 to 1e15, go to snprintf itself. */
#ifndef CHUTEPERF_NUMFMT_H
#define CHUTEPERF_NUMFMT_H

#include <stddef.h>

/* Room for any "%.10g" of a double, with its NUL. */
#define NUMFMT_G10_SIZE 32

/* v as "%.10g" into buf (NUMFMT_G10_SIZE bytes); returns its length. */
size_t numfmt_g10(char *buf, double v);

#endif
