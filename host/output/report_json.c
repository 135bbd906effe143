/* The report as JSON (report_json.h): the document's head, each
 * system's and each case's objects. */
#include "output/report_json.h"
#include "system/sounding.h"

#include "plugins/canopy.h"

#include "base/text.h"

#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef CHUTEPERF_VERSION
#define CHUTEPERF_VERSION "0.0.0"
#endif

/* The document is written with jansson, streamed: the punctuation of the
 * document and of each system by hand, every value (and each case, whole)
 * by json_dumpf, so that memory holds one case at a time.  Numbers with
 * 10 significant digits, as the CSV. */
#define JSON_FLAGS (JSON_ENCODE_ANY | JSON_REAL_PRECISION(10))

/* A text that may hold bytes that are not UTF-8 (a file name from the
 * command line): jansson takes UTF-8 only, so those become U+FFFD. */
static json_t *json_text(const char *s)
{
    json_t *j = json_string(s);
    if (j)
        return j;
    size_t n = strlen(s);
    char *clean = malloc(3 * n + 1);
    if (!clean)
        return json_null();
    size_t o = 0;
    const unsigned char *p = (const unsigned char *)s;
    while (*p) {
        size_t k = text_utf8_length(p, strlen((const char *)p));
        if (k == 0) {
            memcpy(clean + o, "\xEF\xBF\xBD", 3);
            o += 3;
            k = 1;
        } else {
            memcpy(clean + o, p, k);
            o += k;
        }
        p += k;
    }
    clean[o] = '\0';
    j = json_string(clean);
    free(clean);
    return j ? j : json_null();
}

static void json_put(FILE *out, json_t *value)
{
    if (value)
        json_dumpf(value, out, JSON_FLAGS);
    else
        fputs("null", out);
    json_decref(value);
}

/* A number, or null where it is NaN (not computed). */
static json_t *json_num(double v)
{
    return isnan(v) ? json_null() : json_real(v);
}

/* {"value": v, "unit": "u"}, or null where v is NaN (not computed). */
static json_t *json_qty(double v, const char *unit)
{
    if (isnan(v))
        return json_null();
    return json_pack("{s:f, s:s}", "value", v, "unit", unit);
}

void report_json_begin(FILE *out, units_system us)
{
    fputs("{\n  \"program\": \"chuteperf\",\n  \"version\": ", out);
    json_put(out, json_string(CHUTEPERF_VERSION));
    fputs(",\n  \"method\": ", out);
    json_put(out, json_string("E. L. Haak, AFFDL-TR-66-103 (1966)"));
    fputs(",\n  \"atmosphere\": ", out);
    json_put(out, json_string("US Standard Atmosphere 1976, density at geometric altitude"));
    fputs(",\n  \"units\": ", out);
    /* one unit system for every number of the output: said once here, and
     * beside each value */
    json_put(out, json_pack("{s:s, s:s, s:s, s:s, s:s, s:s, s:s, s:s, s:s}", "system",
                            us == UNITS_SI ? "si" : "imperial", "length",
                            units_out_symbol(us, CHUTE_DIM_LENGTH), "area",
                            units_out_symbol(us, CHUTE_DIM_AREA), "mass",
                            units_out_symbol(us, CHUTE_DIM_MASS), "force",
                            units_out_symbol(us, CHUTE_DIM_FORCE), "speed",
                            units_out_symbol(us, CHUTE_DIM_SPEED), "time", "s", "angle",
                            units_out_symbol(us, CHUTE_DIM_ANGLE), "temperature_difference",
                            units_out_temp_symbol(us)));
    fputs(",\n  \"systems\": [", out);
}

void report_json_end(FILE *out)
{
    fputs("\n  ]\n}\n", out);
}

/* One parameter table's values, read from base through its offsets, in the
 * output's units (a LIST field in the layout of the plugin's minor). */
static json_t *json_params(const chute_param *t, const void *base, int minor, units_system us)
{
    json_t *o = json_object();
    for (const chute_param *p = t; p->key; p++) {
        const char *field = (const char *)base + p->offset;
        const char *unit = p->dim == CHUTE_DIM_NONE ? "" : units_out_symbol(us, p->dim);
        double f = p->dim == CHUTE_DIM_NONE ? 1.0 : units_out_factor(us, p->dim);
        json_t *v;
        switch (p->kind) {
        case CHUTE_PARAM_REAL:
            v = json_qty(*(const double *)field * f, unit);
            break;
        case CHUTE_PARAM_INT:
            v = json_integer(*(const int *)field);
            break;
        case CHUTE_PARAM_ENUM:
            v = json_string(p->choices[*(const int *)field]);
            break;
        case CHUTE_PARAM_BOOL:
            v = json_boolean(*(const int *)field);
            break;
        case CHUTE_PARAM_CHOICES: {
            unsigned bits = *(const unsigned *)field;
            v = json_array();
            for (int i = 0; p->choices[i] && i < 32; i++)
                if (bits & (1u << i))
                    json_array_append_new(v, json_string(p->choices[i]));
            break;
        }
        case CHUTE_PARAM_LIST: {
            const chute_list *l = (const chute_list *)field;
            const double *values = minor ? l->v : ((const chute_list_1_0 *)field)->v;
            json_t *a = json_array();
            for (int i = 0; i < l->n; i++)
                json_array_append_new(a, json_real(values[i] * f));
            v = json_pack("{s:o, s:s}", "value", a, "unit", unit);
            break;
        }
        default:
            v = json_null();
        }
        json_object_set_new(o, p->key, v);
    }
    return o;
}

static json_t *json_list(const double *v, size_t n, double factor, const char *unit)
{
    json_t *a = json_array();
    for (size_t i = 0; i < n; i++)
        json_array_append_new(a, json_real(v[i] * factor));
    return json_pack("{s:o, s:s}", "value", a, "unit", unit);
}

static double have(const chute_state *st, unsigned bit, double v)
{
    return st->have & bit ? v : NAN;
}

/* The system's conditions: its release altitudes, landing zone, speeds,
 * how they combine and the path angle. */
static json_t *json_conditions(units_system us, const config_system *cs)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH), *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    return json_pack("{s:o, s:o, s:o, s:s, s:o}", "release_altitudes",
                     json_list(cs->release_altitudes_m, cs->n_altitudes, fl, ul),
                     isnan(cs->landing_elevation_m) ? "height_above_ground"
                                                    : "landing_zone_elevation",
                     json_qty((isnan(cs->landing_elevation_m) ? cs->height_above_ground_m
                                                              : cs->landing_elevation_m) *
                                  fl,
                              ul),
                     "speeds", json_list(cs->speeds_ms, cs->n_speeds, fv, uv), "combine",
                     cs->paired ? "paired" : "cross", "path_angle",
                     json_qty(cs->system.path_angle_rad * units_out_factor(us, CHUTE_DIM_ANGLE),
                              units_out_symbol(us, CHUTE_DIM_ANGLE)));
}

/* The wind a system's landing is computed in: where it comes from, and its
 * levels (altitude, speed, the direction it blows from), or the constant
 * wind's speed and direction; the aircraft's track. */
static json_t *json_wind(units_system us, const config_system *cs)
{
    const sounding *w = cs->wind;
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    double fa = units_out_factor(us, CHUTE_DIM_ANGLE);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH), *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    const char *ua = units_out_symbol(us, CHUTE_DIM_ANGLE);
    json_t *levels = json_array();
    for (size_t i = 0; i < w->wind.n; i++) {
        double e = w->wind.a[i], n = w->wind.b[i], v = hypot(e, n);
        double from = v > 0.0 ? atan2(-e, -n) : 0.0; /* from: opposite its motion */
        if (from < 0.0)
            from += 2.0 * CHUTE_PI;
        json_t *l = json_pack("{s:o, s:o}", "speed", json_qty(v * fv, uv), "from",
                              json_qty(from * fa, ua));
        if (w->path || w->wind.n > 1)
            json_object_set_new(l, "altitude", json_qty(w->wind.z_m[i] * fl, ul));
        json_array_append_new(levels, l);
    }
    return json_pack("{s:s, s:o, s:o}", "source",
                     w->path ? w->path : cs->wind_line ? "[wind]" : "",
                     "levels", levels, "heading",
                     json_qty(cs->heading_rad * fa, ua));
}

/* [strength]: its keys, and each member's strength. */
static json_t *json_strength(units_system us, const config_system *cs)
{
    json_t *strength = json_params(config_host_table("strength"), cs, 1, us);
    for (size_t i = 0; i < cs->n_members; i++) {
        char key[96];
        snprintf(key, sizeof key, "%s_strength", cs->members[i].name);
        json_object_set_new(strength, key,
                            json_qty(cs->members[i].strength_n *
                                         units_out_factor(us, CHUTE_DIM_FORCE),
                                     units_out_symbol(us, CHUTE_DIM_FORCE)));
    }
    return strength;
}

/* The system's parameters: the host's sections, then each stage's. */
static json_t *json_parameters(units_system us, const config_system *cs)
{
    json_t *params = json_object();
    if (!isnan(cs->system.load_mass_kg))
        json_object_set_new(params, "load",
                            json_params(config_host_table("load"), &cs->system, 1, us));
    json_t *canopy = json_params(config_host_table("canopy"), cs, 1, us);
    json_object_set_new(canopy, "type", json_string(cs->canopy_module->id));
    json_object_set_new(params, "canopy", canopy);
    json_object_set_new(params, "lines",
                        json_params(config_host_table("lines"), cs, 1, us));
    if (cs->atmosphere_line != 0 || cs->temperature_offset_k != 0.0) {
        json_t *atm = json_pack("{s:o}", "temperature_offset",
                                json_qty(cs->temperature_offset_k * units_out_temp_factor(us),
                                         units_out_temp_symbol(us)));
        /* the day's air in place of the standard atmosphere (docs/wind.md) */
        if (cs->sounding)
            json_object_set_new(atm, "sounding", json_string(cs->sounding->path));
        json_object_set_new(params, "atmosphere", atm);
    }
    if (cs->wind)
        json_object_set_new(params, "wind", json_wind(us, cs));
    if (!isnan(cs->design_factor))
        json_object_set_new(params, "strength", json_strength(us, cs));
    for (size_t i = 0; i < cs->n_stages; i++) {
        const chute_plugin *p = cs->stages[i].plugin;
        if (p->params[0].key)
            json_object_set_new(params, cs->stages[i].id,
                                json_params(p->params, cs->stages[i].config, p->hdr.minor, us));
    }
    return params;
}

/* in[0..n_in-1]: a sweep's varied keys, with their values */
void report_json_system_begin(FILE *out, units_system us, const report_input *in, size_t n_in,
                              const double *values, const config_system *cs, const chain *ch,
                              int first)
{
    fputs(first ? "\n    {\n      \"name\": " : ",\n    {\n      \"name\": ", out);
    json_put(out, json_text(cs->name));
    fputs(",\n      \"file\": ", out);
    json_put(out, json_text(cs->path));
    json_t *stages = json_array();
    for (size_t i = 0; i < cs->n_stages; i++)
        json_array_append_new(stages, json_string(cs->stages[i].id));
    fputs(",\n      \"chain\": ", out);
    json_put(out, stages);
    if (ch) {
        /* each stage's file: a plugin's path, null for a built-in one */
        json_t *files = json_object();
        for (size_t i = 0; i < chain_stage_count(ch); i++) {
            const char *file = chain_stage_file(ch, i);
            json_object_set_new(files, chain_stage_id(ch, i), file ? json_text(file) : json_null());
        }
        fputs(",\n      \"stage_files\": ", out);
        json_put(out, files);
    }
    fputs(",\n      \"conditions\": ", out);
    json_put(out, json_conditions(us, cs));
    json_t *params = json_parameters(us, cs);
    fputs(",\n      \"parameters\": ", out);
    json_put(out, params);
    if (n_in) {
        /* a sweep's variant: the varied keys' values, in the output's units */
        json_t *v = json_object();
        for (size_t k = 0; k < n_in; k++)
            json_object_set_new(v, in[k].key,
                                json_qty(values[k] * report_input_factor(us, &in[k]),
                                         report_input_symbol(us, &in[k])));
        fputs(",\n      \"variant\": ", out);
        json_put(out, v);
    }
    fputs(",\n      \"cases\": [", out);
}

/* A case's results: the built-in ones, X, and the chain's declared ones. */
static json_t *json_results(units_system us, const report_case *c)
{
    const chute_state *st = &c->st;
    int ok = c->status == CHUTE_OK;
    json_t *results = json_object();
    for (int k = 0; k < CHUTE_RESULT_COUNT; k++) {
        const builtin_result *b = report_builtin(k);
        json_object_set_new(results, b->name,
                            json_qty(have(st, b->bit,
                                          report_builtin_value(st, b) * units_out_factor(us, b->dim)),
                                     units_out_symbol(us, b->dim)));
    }
    json_object_set_new(results, "x", json_qty(have(st, CHUTE_HAVE_F_O, st->x_factor), ""));
    uint64_t dh = 0;
    const double *values = c->ch ? chain_declared_values(c->ch, &dh) : NULL;
    for (size_t k = 0; c->ch && k < chain_declared_count(c->ch); k++) {
        const chain_declared *d = chain_declared_at(c->ch, k);
        json_object_set_new(results, d->name,
                            json_qty(ok && ((dh >> k) & 1) ? values[k] * units_out_factor(us, d->dim)
                                                          : NAN,
                                     units_out_symbol(us, d->dim)));
    }
    return results;
}

/* A case's margins of safety (null where it failed or has none). */
static json_t *json_margins(units_system us, const report_case *c)
{
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    const margin_result *m = &c->margin;
    if (c->status != CHUTE_OK || !m->computed)
        return json_null();
    json_t *margins = json_pack("{s:f, s:o}", "design_factor", m->design_factor, "line_strength",
                                json_qty(m->strength_n[MARGIN_LINES] * ff, uf));
    static const char *const members[MARGIN_MEMBERS] = {"lines", "risers",
                                                        "extraction_line"};
    for (int k = 0; k < MARGIN_MEMBERS; k++)
        if (!isnan(m->strength_n[k]))
            json_object_set_new(margins, members[k],
                                json_pack("{s:o, s:o, s:o}", "strength",
                                          json_qty(m->strength_n[k] * ff, uf), "f_s",
                                          json_num(m->on_f_s[k]), "f_o",
                                          json_num(m->on_f_o[k])));
    for (size_t k = 0; c->ch && k < chain_declared_count(c->ch); k++) {
        const chain_declared *d = chain_declared_at(c->ch, k);
        if (d->member)
            json_object_set_new(margins, d->name,
                                json_pack("{s:o, s:o}", "strength",
                                          json_qty(m->declared_strength_n[k] * ff, uf),
                                          "margin", json_num(m->on_declared[k])));
    }
    json_object_set_new(margins, "negative", json_boolean(m->negative));
    return margins;
}

/* A case's events: its own (simulate's) or its chain's. */
static json_t *json_events(units_system us, const report_case *c)
{
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    json_t *events = json_array();
    size_t n_events = 0;
    const chute_event *ev = c->events ? c->events : c->ch ? chain_events(c->ch, &n_events) : NULL;
    if (c->events)
        n_events = c->n_events;
    for (size_t e = 0; e < n_events; e++)
        json_array_append_new(events,
                              json_pack("{s:o, s:o, s:o, s:o, s:o}", "what", json_text(ev[e].what),
                                        "t_from_release", json_qty(ev[e].t_s, "s"), "v_load",
                                        json_qty(ev[e].v_load_ms * fv, uv), "v_canopy",
                                        json_qty(ev[e].v_canopy_ms * fv, uv), "force",
                                        json_qty(ev[e].force_n * ff, uf)));
    return events;
}

/* The case's extra quantities, each in its group's object (NULL where the
 * run has none). */
static json_t *json_extras(units_system us, const report_case *c, const report_extra *extras,
                           size_t n_extras)
{
    json_t *groups = n_extras ? json_object() : NULL;
    for (size_t k = 0; k < n_extras; k++) {
        double v = c->extra ? c->extra[k] : NAN;
        const char *g = extras[k].group ? extras[k].group : "simulation";
        json_t *extra = json_object_get(groups, g);
        if (!extra) {
            extra = json_object();
            json_object_set_new(groups, g, extra);
        }
        json_object_set_new(extra, extras[k].name,
                            extras[k].yes_no
                                ? (isnan(v) ? json_null() : json_boolean(v != 0.0))
                            : extras[k].labels
                                ? (isnan(v) ? json_null()
                                            : json_string(extras[k].labels[(size_t)v]))
                                : json_qty(v * units_out_factor(us, extras[k].dim),
                                           units_out_symbol(us, extras[k].dim)));
    }
    return groups;
}

void report_json_case(FILE *out, units_system us, const report_case *c, int first,
                      const report_extra *extras, size_t n_extras, int v0_input)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    const char *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    int ok = c->status == CHUTE_OK;
    json_t *results = json_results(us, c);
    json_t *margins = json_margins(us, c);
    json_t *events = json_events(us, c);
    json_t *groups = json_extras(us, c, extras, n_extras);
    json_t *one = json_pack("{s:o, s:o, s:o, s:s, s:o, s:o, s:o, s:o}", "release_altitude",
                            json_qty(c->release_altitude_m * fl, ul), "landing_altitude",
                            json_qty(c->landing_altitude_m * fl, ul), "v0",
                            json_qty(report_case_v0(c) * fv, uv), "status", ok ? "ok" : "failed",
                            "error", ok ? json_null() : json_text(c->error), "results", results,
                            "margins", margins, "events", events);
    if (us == UNITS_IMPERIAL) /* the table's knots, as the CSV's v0_kt */
        json_object_set_new(one, "v0_kt", json_qty(report_case_v0(c) * units_knots_per_ms(), "kt"));
    if (v0_input) /* the file's speed (null: none given), where a stage replaced it */
        json_object_set_new(one, "v0_input", json_qty(c->v0_ms * fv, uv));
    if (groups)
        json_object_update(one, groups);
    json_decref(groups);
    fputs(first ? "\n        " : ",\n        ", out);
    json_put(out, one);
}

void report_json_system_end(FILE *out)
{
    fputs("\n      ]\n    }", out);
}
