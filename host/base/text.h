/* Text that reaches a terminal, a CSV or a JSON document: valid UTF-8 with no
 * control characters.  System files are checked when read (config); text
 * from elsewhere (file names from the command line, messages and event names
 * from plugins) is cleaned where it is printed. */
#ifndef CHUTEPERF_TEXT_H
#define CHUTEPERF_TEXT_H

#include <stddef.h>
#include <stdio.h>

/* Length of the valid UTF-8 sequence at s (1 to 4 bytes; at most `avail`
 * bytes are read), or 0 where s holds no valid sequence (a stray
 * continuation byte, an overlong form, a surrogate, beyond U+10FFFF, or cut
 * short). */
size_t text_utf8_length(const unsigned char *s, size_t avail);

/* The code point of a valid sequence of that length. */
unsigned long text_utf8_code(const unsigned char *s, size_t len);

/* 1 for a control character: C0 (tab included), DEL and C1, and the
 * invisible characters that change what a terminal shows or show as
 * nothing (bidirectional overrides and isolates, zero-width characters,
 * line and paragraph separators, U+FEFF, the soft hyphen, the Arabic letter
 * mark, fillers, variation selectors, interlinear annotation, tags): the
 * one definition of printable text, for system files and plugins' strings
 * alike. */
int text_is_control(unsigned long code);

/* 1 if s is valid UTF-8 without control characters (tab included). */
int text_is_clean(const char *s);

/* Replace in place every control character and every byte of invalid UTF-8
 * with '?' (tab too, unless keep_tab). */
void text_sanitize(char *s, int keep_tab);

/* fputs of s with the same replacement, s unchanged. */
void text_fputs_clean(const char *s, FILE *f);

/* s as a CSV field, quoted where it holds a comma or a quote; control
 * characters and bytes that are not UTF-8 become '?' (a line break too, so
 * a row is always one line); a text that begins with =, +, -, @, a tab or
 * a carriage return begins with ' (a spreadsheet's formula otherwise). */
void text_csv_field(FILE *out, const char *s);

#endif
