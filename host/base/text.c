#include "base/text.h"

#include <string.h>

size_t text_utf8_length(const unsigned char *s, size_t avail)
{
    if (avail == 0)
        return 0;
    unsigned c = s[0];
    if (c < 0x80)
        return 1;
    size_t len;
    unsigned long min, code;
    if ((c & 0xE0) == 0xC0) {
        len = 2, min = 0x80, code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
        len = 3, min = 0x800, code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
        len = 4, min = 0x10000, code = c & 0x07;
    } else {
        return 0; /* a continuation byte, or 0xF8-0xFF */
    }
    if (avail < len)
        return 0;
    for (size_t i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        code = (code << 6) | (s[i] & 0x3F);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
        return 0;
    return len;
}

unsigned long text_utf8_code(const unsigned char *s, size_t len)
{
    if (len == 1)
        return s[0];
    unsigned long code = s[0] & (len == 2 ? 0x1F : len == 3 ? 0x0F : 0x07);
    for (size_t i = 1; i < len; i++)
        code = (code << 6) | (s[i] & 0x3F);
    return code;
}

int text_is_control(unsigned long code)
{
    return code < 0x20 || code == 0x7F || (code >= 0x80 && code < 0xA0) ||
           /* invisible formatting: zero-width and direction marks, line and
            * paragraph separators, bidirectional embeddings, overrides and
            * isolates (which reorder what a terminal shows), word joiners,
            * the byte-order mark inside text */
           (code >= 0x200B && code <= 0x200F) || (code >= 0x2028 && code <= 0x202E) ||
           (code >= 0x2060 && code <= 0x206F) || code == 0xFEFF ||
           /* and what shows as nothing while it is something (Unicode's
            * Default_Ignorable_Code_Point and the blank fillers): the soft
            * hyphen, the combining grapheme joiner, the Arabic letter mark,
            * the Hangul and Khmer fillers, the Mongolian separators and
            * variation selectors, the variation selectors, the interlinear
            * annotation marks, the tags */
           code == 0x00AD || code == 0x034F || code == 0x061C || code == 0x115F ||
           code == 0x1160 || code == 0x17B4 || code == 0x17B5 ||
           (code >= 0x180B && code <= 0x180F) || code == 0x3164 ||
           (code >= 0xFE00 && code <= 0xFE0F) || code == 0xFFA0 ||
           (code >= 0xFFF0 && code <= 0xFFFB) || (code >= 0xE0000 && code <= 0xE0FFF);
}

int text_is_clean(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    size_t avail = strlen(s);
    while (*p) {
        size_t n = text_utf8_length(p, avail);
        if (n == 0 || text_is_control(text_utf8_code(p, n)))
            return 0;
        p += n;
        avail -= n;
    }
    return 1;
}

void text_sanitize(char *s, int keep_tab)
{
    unsigned char *p = (unsigned char *)s;
    size_t avail = strlen(s);
    while (*p) {
        size_t n = text_utf8_length(p, avail);
        if (n == 0 || (text_is_control(text_utf8_code(p, n)) && !(keep_tab && *p == '\t'))) {
            *p = '?';
            n = 1;
        }
        p += n;
        avail -= n;
    }
}

void text_fputs_clean(const char *s, FILE *f)
{
    const unsigned char *p = (const unsigned char *)s;
    size_t avail = strlen(s);
    while (*p) {
        size_t n = text_utf8_length(p, avail);
        if (n == 0 || text_is_control(text_utf8_code(p, n))) {
            fputc('?', f);
            n = 1;
        } else {
            fwrite(p, 1, n, f);
        }
        p += n;
        avail -= n;
    }
}

void text_csv_field(FILE *out, const char *s)
{
    int quote = strpbrk(s, ",\"") != NULL;
    if (quote)
        fputc('"', out);
    /* A text a spreadsheet would take for a formula (=, +, -, @, a tab or a
     * carriage return first: OWASP's CSV injection) gets a ' before it, so
     * that it stays text; numbers are never written through here. */
    if (*s && strchr("=+-@\t\r", *s))
        fputc('\'', out);
    const unsigned char *p = (const unsigned char *)s;
    size_t avail = strlen(s);
    while (*p) {
        size_t n = text_utf8_length(p, avail);
        if (n == 0 || text_is_control(text_utf8_code(p, n))) {
            fputc('?', out);
            n = 1;
        } else {
            if (*p == '"')
                fputc('"', out);
            fwrite(p, 1, n, out);
        }
        p += n;
        avail -= n;
    }
    if (quote)
        fputc('"', out);
}
