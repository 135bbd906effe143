/* describe and new: a section's INI template, each key with its help,
 * range, need, typical value and source; quantities in SI units on
 * request. */
#include "system/config_internal.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- describe ----------------------------------------------------------- */

void choices_text(char *buf, size_t len, const chute_param *p, unsigned bits)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; p->choices[i] && i < 32 && n < len; i++)
        if (bits & (1u << i))
            n += (size_t)snprintf(buf + n, len - n, "%s%s", n ? ", " : "", p->choices[i]);
}

static const chute_param_note *note_of(const chute_param_note *notes, const char *key)
{
    for (const chute_param_note *n = notes; n && n->key; n++)
        if (strcmp(n->key, key) == 0)
            return n;
    return NULL;
}

static const char *given_value(const char *const *values, const char *key)
{
    for (size_t i = 0; values && values[i]; i += 2)
        if (strcmp(values[i], key) == 0)
            return values[i + 1];
    return NULL;
}

static int listed(const char *const *keys, const char *key)
{
    for (size_t i = 0; keys && keys[i]; i++)
        if (strcmp(keys[i], key) == 0)
            return 1;
    return 0;
}

/* A "key = value" condition of a note (required_when), held where the
 * section's written value of key is that value. */
static int condition_holds(const char *cond, const chute_param *params,
                           const chute_param_note *notes, const char *const *values)
{
    char key[64], want[96];
    if (cond && sscanf(cond, " %63[a-z0-9_] is give%1[n]", key, want) == 2) {
        /* "key is given": where new writes it (given, or typical with no
         * condition of its own) */
        const chute_param_note *kn = note_of(notes, key);
        return given_value(values, key) || (kn && kn->typical && !kn->required_when);
    }
    if (!cond || sscanf(cond, " %63[a-z0-9_] = %95[^\n]", key, want) != 2)
        return 0;
    size_t n = strlen(want);
    while (n && (want[n - 1] == ' ' || want[n - 1] == '\t'))
        want[--n] = '\0';
    const chute_param *p = NULL;
    for (const chute_param *q = params; q->key; q++)
        if (strcmp(q->key, key) == 0)
            p = q;
    if (!p)
        return 0;
    const char *v = given_value(values, key);
    const chute_param_note *nt = note_of(notes, key);
    if (!v && nt && nt->typical)
        v = nt->typical;
    char def[96] = "";
    if (!v && p->need == CHUTE_PARAM_DEFAULT) {
        if (p->kind == CHUTE_PARAM_ENUM)
            v = p->choices[(int)p->default_value];
        else if (p->kind == CHUTE_PARAM_BOOL)
            v = p->default_value != 0 ? "yes" : "no";
        else {
            snprintf(def, sizeof def, "%g", p->default_value);
            v = def;
        }
    }
    return v && strcmp(v, want) == 0;
}

/* The imperial units the notes and the help write quantities in, and their
 * dimensions (the longest spelling first where one begins another). */
static const struct {
    const char *unit;
    chute_dimension dim;
} imperial_units[] = {
    {"ft^2", CHUTE_DIM_AREA}, {"ft/s", CHUTE_DIM_SPEED}, {"ft", CHUTE_DIM_LENGTH},
    {"in", CHUTE_DIM_LENGTH}, {"lbf", CHUTE_DIM_FORCE},  {"lb", CHUTE_DIM_MASS},
    {"kt", CHUTE_DIM_SPEED},  {"mph", CHUTE_DIM_SPEED},
};

void config_si_text(units *u, const char *text, char *out, size_t len)
{
    size_t n = 0;
    if (!len)
        return;
    for (const char *p = text; *p && n + 1 < len;) {
        /* a number that starts a word, one blank, an imperial unit that ends one */
        int starts = p == text || !(isalnum((unsigned char)p[-1]) || p[-1] == '_' ||
                                    p[-1] == '.' || p[-1] == '-');
        char *end = NULL;
        double v = starts && (isdigit((unsigned char)*p) ||
                              (*p == '.' && isdigit((unsigned char)p[1])))
                       ? strtod(p, &end)
                       : NAN;
        size_t k = 0;
        int found = 0;
        if (end && end > p && *end == ' ' && isfinite(v)) {
            for (; k < sizeof imperial_units / sizeof imperial_units[0]; k++) {
                size_t ul = strlen(imperial_units[k].unit);
                if (strncmp(end + 1, imperial_units[k].unit, ul) != 0)
                    continue;
                /* read past the unit only once it matched: the text may end in it */
                char after = end[1 + ul];
                if (!(isalnum((unsigned char)after) || after == '^' || after == '/' ||
                      after == '_')) {
                    found = 1;
                    break;
                }
            }
        }
        double si;
        char q[96], err[256];
        if (found) {
            size_t ul = strlen(imperial_units[k].unit);
            snprintf(q, sizeof q, "%.*s", (int)(end + 1 + ul - p), p);
            if (units_parse_quantity(u, q, imperial_units[k].dim, &si, err, sizeof err) == 0) {
                int w = snprintf(out + n, len - n, "%.6g %s", si,
                                 units_si_symbol(imperial_units[k].dim));
                n = w < 0 ? n : n + (size_t)w >= len ? len - 1 : n + (size_t)w;
                p = end + 1 + ul;
                continue;
            }
        }
        out[n++] = *p++;
    }
    out[n] = '\0';
}

/* The range of a key's value, for its help ("" for choices: they are
 * printed whole). */
static void range_text(char *range, size_t len, const chute_param *p)
{
    char lo[64], hi[64];
    if (p->kind == CHUTE_PARAM_REAL || p->kind == CHUTE_PARAM_INT ||
        p->kind == CHUTE_PARAM_LIST) {
        format_si(lo, sizeof lo, p->min, p->dim);
        format_si(hi, sizeof hi, p->max, p->dim);
        if (p->kind == CHUTE_PARAM_LIST)
            snprintf(range, len, "comma-separated list of %s values, each from %s "
                                 "to %s", units_dimension_name(p->dim), lo, hi);
        else
            snprintf(range, len, "%s, from %s to %s",
                     p->kind == CHUTE_PARAM_INT ? "whole number"
                                                : units_dimension_name(p->dim),
                     lo, hi);
    } else if (p->kind == CHUTE_PARAM_ENUM || p->kind == CONFIG_PARAM_CANOPY ||
               p->kind == CHUTE_PARAM_CHOICES) {
        range[0] = '\0'; /* the choices are printed whole, below */
    } else if (p->kind == CONFIG_PARAM_TEXT) {
        snprintf(range, len, "text");
    } else if (p->kind == CONFIG_PARAM_FILE) {
        snprintf(range, len, "a file's name, relative to the system file's folder");
    } else if (p->kind == CONFIG_PARAM_DIRECTIONS) {
        snprintf(range, len, "angle, or comma-separated angles (deg or rad), each from 0 deg "
                             "to 360 deg");
    } else if (p->kind == CONFIG_PARAM_ANGLE) {
        snprintf(range, len, "angle (deg or rad), from %g deg to %g deg", p->min,
                 p->max);
    } else if (p->kind == CONFIG_PARAM_TEMPERATURE) {
        snprintf(range, len, "temperature difference (K, degC or degF), from %g K "
                             "to %g K", p->min, p->max);
    } else {
        snprintf(range, len, "yes or no");
    }
}

/* A key's default as the template writes it ("" where it has none). */
static void default_text(char *def, size_t len, const chute_param *p)
{
    if (p->need != CHUTE_PARAM_DEFAULT)
        def[0] = '\0';
    else if (p->kind == CHUTE_PARAM_ENUM)
        snprintf(def, len, "%s", p->choices[(int)p->default_value]);
    else if (p->kind == CHUTE_PARAM_CHOICES)
        choices_text(def, len, p, (unsigned)p->default_value);
    else if (p->kind == CONFIG_PARAM_ANGLE)
        snprintf(def, len, "%g deg", p->default_value);
    else if (p->kind == CONFIG_PARAM_TEMPERATURE)
        snprintf(def, len, "%g K", p->default_value);
    else if (p->kind == CHUTE_PARAM_BOOL)
        snprintf(def, len, "%s", p->default_value != 0 ? "yes" : "no");
    else
        format_si(def, len, p->default_value, p->dim);
}

/* a text of the template, in SI units where they are asked for */
#define SI(text) (si ? (config_si_text(si, (text), conv, sizeof conv), conv) : (text))

/* A key's help: what it is, then its range or its choices and its need. */
static void describe_help(FILE *out, const chute_param *p, const chute_param_note *nt,
                          const config_template *t, units *si)
{
    char conv[2048];
    char range[320] = "";
    range_text(range, sizeof range, p);
    char need_text[300];
    snprintf(need_text, sizeof need_text, "%s%s%s",
             p->need == CHUTE_PARAM_REQUIRED   ? "required"
             : p->need == CHUTE_PARAM_OPTIONAL ? "optional"
                                               : t ? "default" : "default below",
             nt && nt->required_when ? "; required when " : "",
             nt && nt->required_when ? nt->required_when : "");
    const char *need = need_text;
    fprintf(out, "; %s\n", SI(p->help));
    if (p->kind == CHUTE_PARAM_ENUM || p->kind == CONFIG_PARAM_CANOPY ||
        p->kind == CHUTE_PARAM_CHOICES) {
        fputs(p->kind == CHUTE_PARAM_CHOICES ? ";   (comma-separated, any of:" : ";   (one of:",
              out);
        for (int i = 0; p->choices[i]; i++)
            fprintf(out, "%s %s", i ? "," : "", p->choices[i]);
        fprintf(out, "%s; %s)\n",
                p->kind == CONFIG_PARAM_CANOPY    ? ", or a canopy module's type"
                : p->kind == CHUTE_PARAM_CHOICES ? "; or all"
                                                 : "",
                SI(need));
    } else {
        fprintf(out, ";   (%s; %s)\n", range, SI(need));
    }
}

/* The typical value and its source: the template's (a canopy type's own),
 * else the notes'; printed, and the typical value returned (NULL: none;
 * in SI units into typ_si where they are asked for). */
static const char *describe_typical(FILE *out, const chute_param *p,
                                    const chute_param_note *nt, const config_template *t,
                                    units *si, char *typ_si, size_t len)
{
    char conv[2048];
    const char *typ = nt ? nt->typical : NULL, *src = nt ? nt->source : NULL;
    for (size_t i = 0; t && t->typical && t->typical[i]; i += 3)
        if (strcmp(t->typical[i], p->key) == 0) {
            typ = t->typical[i + 1];
            src = t->typical[i + 2];
        }
    if (typ && si) {
        config_si_text(si, typ, typ_si, len);
        typ = typ_si;
    }
    if (typ)
        fprintf(out, ";   typical: %s%s%s\n", typ, src ? "; source: " : "", src ? SI(src) : "");
    return typ;
}

/* One key of the template: its help, its typical value, and the key with
 * its value (describe: the default; new: see below). */
static void describe_key(FILE *out, const chute_param *p, const chute_param *params,
                         const chute_param_note *notes, const config_template *t)
{
    const chute_param_note *nt = note_of(notes, p->key);
    units *si = t ? t->si : NULL;
    describe_help(out, p, nt, t, si);
    char def[96];
    default_text(def, sizeof def, p);
    char typ_si[512];
    const char *typ = describe_typical(out, p, nt, t, si, typ_si, sizeof typ_si);
    if (!t) {
        fprintf(out, "%s = %s\n", p->key, def);
        return;
    }
    /* new: the value given, or a required key's (or one whose condition
     * holds) typical value; the rest commented out */
    const char *v = given_value(t->values, p->key);
    /* given; required; required by a condition that holds; or an
     * optional key with a typical value and no condition (a staged
     * canopy's stages: what makes the method itself) */
    int wanted = v || listed(t->include, p->key) ||
                 ((p->need == CHUTE_PARAM_REQUIRED ||
                   condition_holds(nt ? nt->required_when : NULL, params, notes, t->values) ||
                   (p->need == CHUTE_PARAM_OPTIONAL && nt && nt->typical &&
                    !nt->required_when)) &&
                  !listed(t->omit, p->key));
    if (!v)
        v = typ ? typ : def;
    fprintf(out, "%s%s = %s\n", wanted && !listed(t->omit, p->key) ? "" : "; ", p->key, v);
}

void config_describe(FILE *out, const char *section, const char *summary,
                     const chute_param *params, const chute_param_note *notes,
                     const config_template *t)
{
    fprintf(out, "[%s]\n", section);
    units *si = t ? t->si : NULL;
    char conv[2048];
    if (summary)
        fprintf(out, "; %s\n", SI(summary));
    for (const chute_param *p = params; p->key; p++)
        describe_key(out, p, params, notes, t);
}
#undef SI
