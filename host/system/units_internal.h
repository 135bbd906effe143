/* What units.c and units_text.c share: the value being read and its
 * message, the factors of its unit, and the steps of reading its text.
 * Internal to system/. */
#ifndef CHUTEPERF_UNITS_INTERNAL_H
#define CHUTEPERF_UNITS_INTERNAL_H

#include <stddef.h>

/* The value being parsed, for messages. */
typedef struct value {
    const char *text;
    char q[88]; /* its excerpt */
    char *err;
    size_t errlen;
} value;

void value_init(value *v, const char *text, char *err, size_t errlen);
/* "'TEXT': " and the message; returns -1. */
int units_bad(value *v, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* A printable excerpt of s[0..len) for a message (control bytes as '?', a
 * long text cut and ending in "..."). */
const char *excerpt(char *buf, size_t cap, const char *s, size_t len);

enum { MAX_FACTORS = 8, MAX_NAME = 48, MAX_POWER = 4 };

typedef struct factor {
    const char *at;      /* where the factor starts in the text */
    size_t len;          /* its length there, power included */
    char name[MAX_NAME]; /* the unit name ("ft", "%"); "sq ft" is "ft" squared */
    int power;           /* never 0; negative after the '/' */
} factor;

/* A comment written without a blank before it: -1 with the message. */
int check_comment(value *v);
/* The number at the start of the text; *rest after it and its blanks. */
int parse_leading_number(value *val, double *value_out, const char **rest);
/* Splits the unit part of a value into factors. */
int units_tokenize(value *v, const char *s, factor *f, size_t *nf);

#endif
