#include "report.h"

#include <math.h>
#include <string.h>

#define KNOT_MS (1852.0 / 3600.0)

#ifndef CHUTEPERF_VERSION
#define CHUTEPERF_VERSION "0.0.0"
#endif
#define CHUTEPERF_VERSION_STRING CHUTEPERF_VERSION

static void csv_string(FILE *out, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, out);
        return;
    }
    fputc('"', out);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', out);
        fputc(*s, out);
    }
    fputc('"', out);
}

void report_csv_header(FILE *out, units_system us)
{
    const int si = us == UNITS_SI;
    fprintf(out,
            "system,release_altitude_%s,landing_altitude_%s,v0_%s,v_s_%s,v_e_%s,t_dt_s,t_f_s,"
            "t_o_s,t_t_s,f_s_%s,f_o_%s,line_strength_%s,margin_f_s,margin_f_o,"
            "riser_margin_f_s,riser_margin_f_o,extraction_line_margin_f_s,"
            "extraction_line_margin_f_o,design_factor,x,file,error\n",
            si ? "m" : "ft", si ? "m" : "ft", si ? "ms" : "fts", si ? "ms" : "fts",
            si ? "ms" : "fts", si ? "n" : "lbf", si ? "n" : "lbf", si ? "n" : "lbf");
}

/* A number or an empty field where it is NaN (not computed). */
static void csv_number(FILE *out, double v)
{
    fputc(',', out);
    if (!isnan(v))
        fprintf(out, "%.10g", v);
}

/* A result field: empty where the system does not compute it. */
static void csv_value(FILE *out, const chute_state *st, unsigned bit, double v, double factor)
{
    fputc(',', out);
    if (st->have & bit)
        fprintf(out, "%.10g", v * factor);
}

void report_csv_rows(FILE *out, units_system us, const config_system *cs,
                     const report_case *cases, size_t n)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    for (size_t i = 0; i < n; i++) {
        const report_case *c = &cases[i];
        const chute_state *st = &c->st;
        csv_string(out, cs->name);
        fprintf(out, ",%.10g,%.10g,%.10g", c->release_altitude_m * fl,
                c->landing_altitude_m * fl, c->v0_ms * fv);
        csv_value(out, st, CHUTE_HAVE_V_S, st->v_s_ms, fv);
        csv_value(out, st, CHUTE_HAVE_V_E, st->v_e_ms, fv);
        csv_value(out, st, CHUTE_HAVE_T_DT, st->t_dt_s, 1.0);
        csv_value(out, st, CHUTE_HAVE_T_F, st->t_f_s, 1.0);
        csv_value(out, st, CHUTE_HAVE_T_O, st->t_o_s, 1.0);
        csv_value(out, st, CHUTE_HAVE_T_T, st->t_t_s, 1.0);
        csv_value(out, st, CHUTE_HAVE_F_S, st->f_s_n, ff);
        csv_value(out, st, CHUTE_HAVE_F_O, st->f_o_n, ff);
        const margin_result *m = &c->margin;
        int ok = c->status == CHUTE_OK;
        csv_number(out, ok ? m->strength_n[MARGIN_LINES] * ff : NAN);
        for (int k = 0; k < MARGIN_MEMBERS; k++) {
            csv_number(out, ok ? m->on_f_s[k] : NAN);
            csv_number(out, ok ? m->on_f_o[k] : NAN);
        }
        csv_number(out, m->design_factor);
        csv_value(out, st, CHUTE_HAVE_F_O, st->x_factor, 1.0);
        fputc(',', out);
        csv_string(out, cs->path);
        fputc(',', out);
        if (c->status != CHUTE_OK)
            csv_string(out, c->error);
        fputc('\n', out);
    }
}

void report_margin_warnings(FILE *out, const char *prefix, units_system us,
                            const config_system *cs, const report_case *cases, size_t n)
{
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    /* A line per negative margin, for the first MAX_WARNED cases: a sweep
     * may have thousands; the margins themselves are all in the output. */
    enum { MAX_WARNED = 20 };
    size_t warned = 0, more = 0;
    for (size_t i = 0; i < n; i++) {
        const report_case *c = &cases[i];
        if (c->status != CHUTE_OK || !c->margin.negative)
            continue;
        if (warned++ == MAX_WARNED) {
            for (size_t j = i; j < n; j++)
                more += cases[j].status == CHUTE_OK && cases[j].margin.negative;
            fprintf(out, "%swarning: %s: %zu more cases with a negative margin of safety\n",
                    prefix, cs->path, more);
            break;
        }
        char name[96];
        report_case_name(name, sizeof name, us, c);
        for (int k = 0; k < MARGIN_MEMBERS; k++)
            for (int which = 0; which < 2; which++) {
                double ms = which ? c->margin.on_f_o[k] : c->margin.on_f_s[k];
                if (!(ms < 0))
                    continue;
                double f = which ? c->st.f_o_n : c->st.f_s_n;
                fprintf(out,
                        "%swarning: %s: case %s: %s %.0f %s x design factor %g exceeds the "
                        "strength of the %s, %.0f %s (margin of safety %+.3f)\n",
                        prefix, cs->path, name, which ? "F_o" : "F_s", f * ff, uf,
                        c->margin.design_factor, margin_member_name(k),
                        c->margin.strength_n[k] * ff, uf, ms);
            }
    }
}

void report_case_name(char *buf, size_t len, units_system us, const report_case *c)
{
    if (us == UNITS_SI)
        snprintf(buf, len, "%g m, %g m/s", c->release_altitude_m, c->v0_ms);
    else
        snprintf(buf, len, "%.0f ft, %.4g kt", c->release_altitude_m / 0.3048,
                 c->v0_ms / KNOT_MS);
}

static void table_cell(FILE *out, const chute_state *st, unsigned bit, double v, int width,
                       int prec)
{
    if (st->have & bit)
        fprintf(out, " %*.*f", width, prec, v);
    else
        fprintf(out, " %*s", width, "-");
}

void report_table(FILE *out, units_system us, const config_system *cs,
                  const report_case *cases, size_t n)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    const char *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    const char *u0 = us == UNITS_SI ? "m/s" : "kt";
    double f0 = us == UNITS_SI ? 1.0 : 1.0 / KNOT_MS;
    fprintf(out, "%s (%s)\n", cs->name, cs->path);
    fprintf(out, "chain: ");
    for (size_t i = 0; i < cs->n_stages; i++)
        fprintf(out, "%s%s", i ? ", " : "", cs->stages[i].id);
    fputc('\n', out);
    double last_alt = NAN;
    for (size_t i = 0; i < n; i++) {
        const report_case *c = &cases[i];
        const chute_state *st = &c->st;
        if (c->release_altitude_m != last_alt) {
            last_alt = c->release_altitude_m;
            fprintf(out, "\nRelease altitude %.0f %s, landing zone %.0f %s\n",
                    c->release_altitude_m * fl, ul, c->landing_altitude_m * fl, ul);
            char h[8][16];
            snprintf(h[0], 16, "V_o %s", u0);
            snprintf(h[1], 16, "V_s %s", uv);
            snprintf(h[2], 16, "V_e %s", uv);
            snprintf(h[3], 16, "F_s %s", uf);
            snprintf(h[4], 16, "F_o %s", uf);
            fprintf(out, "%9s %10s %10s %8s %8s %8s %8s %9s %9s", h[0], h[1], h[2], "t_Dt s",
                    "t_f s", "t_o s", "t_T s", h[3], h[4]);
            if (cs->design_factor == cs->design_factor) /* margins computed */
                fprintf(out, " %8s %8s", "MS F_s", "MS F_o");
            fputc('\n', out);
        }
        fprintf(out, "%9.4g", c->v0_ms * f0);
        if (c->status != CHUTE_OK) {
            fprintf(out, "  error: %s\n", c->error);
            continue;
        }
        table_cell(out, st, CHUTE_HAVE_V_S, st->v_s_ms * fv, 10, 1);
        table_cell(out, st, CHUTE_HAVE_V_E, st->v_e_ms * fv, 10, 1);
        table_cell(out, st, CHUTE_HAVE_T_DT, st->t_dt_s, 8, 3);
        table_cell(out, st, CHUTE_HAVE_T_F, st->t_f_s, 8, 2);
        table_cell(out, st, CHUTE_HAVE_T_O, st->t_o_s, 8, 2);
        table_cell(out, st, CHUTE_HAVE_T_T, st->t_t_s, 8, 2);
        table_cell(out, st, CHUTE_HAVE_F_S, st->f_s_n * ff, 9, 0);
        table_cell(out, st, CHUTE_HAVE_F_O, st->f_o_n * ff, 9, 0);
        if (c->margin.computed) {
            double m2[2] = {c->margin.min_f_s, c->margin.min_f_o};
            for (int k = 0; k < 2; k++) {
                if (isnan(m2[k]))
                    fprintf(out, " %8s", "-");
                else
                    fprintf(out, " %7.2f%c", m2[k], m2[k] < 0 ? '!' : ' ');
            }
        }
        fputc('\n', out);
    }
    int neglected = 0;
    for (size_t i = 0; i < n; i++)
        neglected |= cases[i].status == CHUTE_OK && !(cases[i].st.have & CHUTE_HAVE_F_S);
    if (neglected)
        fputs("F_s '-': not computed by this chain (the method neglects it)\n", out);
    if (cs->design_factor == cs->design_factor) {
        fprintf(out, "MS: margin of safety of the weakest member given ([strength]) = strength / "
                     "(design factor %g x force) - 1; '!' marks a negative margin\n",
                cs->design_factor);
        report_margin_warnings(out, "", us, cs, cases, n);
    } else {
        fputs("no [strength] section: margins of safety not computed\n", out);
    }
    fputc('\n', out);
}

/* ---- JSON ---------------------------------------------------------------- */

static void json_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\')
            fprintf(out, "\\%c", *p);
        else if (*p < 0x20)
            fprintf(out, "\\u%04x", *p);
        else
            fputc(*p, out);
    }
    fputc('"', out);
}

/* A number, or null where it is NaN (not computed). */
static void json_number(FILE *out, double v)
{
    if (isnan(v))
        fputs("null", out);
    else
        fprintf(out, "%.10g", v);
}

/* {"value": v, "unit": "u"}, or null where v is NaN (not computed). */
static void json_quantity(FILE *out, double v, const char *unit)
{
    if (isnan(v)) {
        fputs("null", out);
        return;
    }
    fprintf(out, "{\"value\": %.10g, \"unit\": ", v);
    json_string(out, unit);
    fputc('}', out);
}

void report_json_begin(FILE *out, units_system us)
{
    fprintf(out, "{\n  \"program\": \"chuteperf\",\n  \"version\": ");
    json_string(out, CHUTEPERF_VERSION_STRING);
    fprintf(out, ",\n  \"method\": \"E. L. Haak, AFFDL-TR-66-103 (1966)\",\n"
                 "  \"atmosphere\": \"US Standard Atmosphere 1976, density at geometric "
                 "altitude\",\n  \"units\": {\"length\": ");
    json_string(out, units_out_symbol(us, CHUTE_DIM_LENGTH));
    fprintf(out, ", \"speed\": ");
    json_string(out, units_out_symbol(us, CHUTE_DIM_SPEED));
    fprintf(out, ", \"time\": \"s\", \"force\": ");
    json_string(out, units_out_symbol(us, CHUTE_DIM_FORCE));
    fprintf(out, ", \"parameters\": \"SI, as resolved\"},\n  \"systems\": [");
}

void report_json_end(FILE *out)
{
    fputs("\n  ]\n}\n", out);
}

/* One parameter table's values, read from base through its offsets, in SI. */
static void json_params(FILE *out, const chute_param *t, const void *base)
{
    fputc('{', out);
    for (const chute_param *p = t; p->key; p++) {
        const char *field = (const char *)base + p->offset;
        fprintf(out, "%s", p == t ? "" : ", ");
        json_string(out, p->key);
        fputs(": ", out);
        const char *unit = p->dim == CHUTE_DIM_NONE ? "" : units_si_symbol(p->dim);
        switch (p->kind) {
        case CHUTE_PARAM_REAL:
            json_quantity(out, *(const double *)field, unit);
            break;
        case CHUTE_PARAM_INT:
            fprintf(out, "%d", *(const int *)field);
            break;
        case CHUTE_PARAM_ENUM:
            json_string(out, p->choices[*(const int *)field]);
            break;
        case CHUTE_PARAM_BOOL:
            fputs(*(const int *)field ? "true" : "false", out);
            break;
        case CHUTE_PARAM_LIST: {
            const chute_list *l = (const chute_list *)field;
            fputs("{\"value\": [", out);
            for (int i = 0; i < l->n; i++)
                fprintf(out, "%s%.10g", i ? ", " : "", l->v[i]);
            fputs("], \"unit\": ", out);
            json_string(out, unit);
            fputc('}', out);
            break;
        }
        default:
            fputs("null", out);
        }
    }
    fputc('}', out);
}

static void json_list(FILE *out, const double *v, size_t n, double factor, const char *unit)
{
    fputs("{\"value\": [", out);
    for (size_t i = 0; i < n; i++)
        fprintf(out, "%s%.10g", i ? ", " : "", v[i] * factor);
    fputs("], \"unit\": ", out);
    json_string(out, unit);
    fputc('}', out);
}

static double have(const chute_state *st, unsigned bit, double v)
{
    return st->have & bit ? v : NAN;
}

void report_json_system(FILE *out, units_system us, const config_system *cs,
                        const report_case *cases, size_t n, int first)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    const char *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    fprintf(out, "%s\n    {\n      \"name\": ", first ? "" : ",");
    json_string(out, cs->name);
    fputs(",\n      \"file\": ", out);
    json_string(out, cs->path);
    fputs(",\n      \"chain\": [", out);
    for (size_t i = 0; i < cs->n_stages; i++) {
        fputs(i ? ", " : "", out);
        json_string(out, cs->stages[i].id);
    }
    fputs("],\n      \"conditions\": {\"release_altitudes\": ", out);
    json_list(out, cs->release_altitudes_m, cs->n_altitudes, 1.0, "m");
    fputs(", \"height_above_ground\": ", out);
    json_quantity(out, cs->height_above_ground_m, "m");
    fputs(", \"speeds\": ", out);
    json_list(out, cs->speeds_ms, cs->n_speeds, 1.0, "m/s");
    fprintf(out, ", \"combine\": \"%s\"},\n      \"parameters\": {", cs->paired ? "paired" : "cross");
    static const char *const host[] = {"load", "canopy", "lines", "strength"};
    int any = 0;
    for (size_t i = 0; i < 4; i++) {
        if (i == 0 && isnan(cs->system.load_mass_kg))
            continue; /* no [load] */
        if (i == 3 && isnan(cs->design_factor))
            continue; /* no [strength] */
        fprintf(out, "%s\n        ", any++ ? "," : "");
        json_string(out, host[i]);
        fputs(": ", out);
        json_params(out, config_host_table(host[i]), i == 3 ? (const void *)cs : (const void *)&cs->system);
    }
    for (size_t i = 0; i < cs->n_stages; i++) {
        if (!cs->stages[i].plugin->params[0].key)
            continue;
        fprintf(out, "%s\n        ", any++ ? "," : "");
        json_string(out, cs->stages[i].id);
        fputs(": ", out);
        json_params(out, cs->stages[i].plugin->params, cs->stages[i].config);
    }
    fputs("\n      },\n      \"cases\": [", out);
    for (size_t i = 0; i < n; i++) {
        const report_case *c = &cases[i];
        const chute_state *st = &c->st;
        int ok = c->status == CHUTE_OK;
        fprintf(out, "%s\n        {\"release_altitude\": ", i ? "," : "");
        json_quantity(out, c->release_altitude_m * fl, ul);
        fputs(", \"landing_altitude\": ", out);
        json_quantity(out, c->landing_altitude_m * fl, ul);
        fputs(", \"v0\": ", out);
        json_quantity(out, c->v0_ms * fv, uv);
        fprintf(out, ",\n         \"status\": \"%s\", \"error\": ", ok ? "ok" : "failed");
        if (ok)
            fputs("null", out);
        else
            json_string(out, c->error);
        const struct {
            const char *name;
            unsigned bit;
            double value;
            const char *unit;
        } res[] = {{"v_s", CHUTE_HAVE_V_S, st->v_s_ms * fv, uv},
                   {"v_e", CHUTE_HAVE_V_E, st->v_e_ms * fv, uv},
                   {"t_dt", CHUTE_HAVE_T_DT, st->t_dt_s, "s"},
                   {"t_f", CHUTE_HAVE_T_F, st->t_f_s, "s"},
                   {"t_o", CHUTE_HAVE_T_O, st->t_o_s, "s"},
                   {"t_t", CHUTE_HAVE_T_T, st->t_t_s, "s"},
                   {"f_s", CHUTE_HAVE_F_S, st->f_s_n * ff, uf},
                   {"f_o", CHUTE_HAVE_F_O, st->f_o_n * ff, uf},
                   {"x", CHUTE_HAVE_F_O, st->x_factor, ""}};
        fputs(",\n         \"results\": {", out);
        for (size_t k = 0; k < sizeof res / sizeof res[0]; k++) {
            fprintf(out, "%s\"%s\": ", k ? ", " : "", res[k].name);
            json_quantity(out, have(st, res[k].bit, res[k].value), res[k].unit);
        }
        fputs("},\n         \"margins\": ", out);
        const margin_result *m = &c->margin;
        if (!ok || !m->computed) {
            fputs("null", out);
        } else {
            fprintf(out, "{\"design_factor\": %.10g, \"line_strength\": ", m->design_factor);
            json_quantity(out, m->strength_n[MARGIN_LINES] * ff, uf);
            static const char *const members[MARGIN_MEMBERS] = {"lines", "risers",
                                                                "extraction_line"};
            for (int k = 0; k < MARGIN_MEMBERS; k++) {
                if (isnan(m->strength_n[k]))
                    continue;
                fprintf(out, ", \"%s\": {\"strength\": ", members[k]);
                json_quantity(out, m->strength_n[k] * ff, uf);
                fputs(", \"f_s\": ", out);
                json_number(out, m->on_f_s[k]);
                fputs(", \"f_o\": ", out);
                json_number(out, m->on_f_o[k]);
                fputc('}', out);
            }
            fprintf(out, ", \"negative\": %s}", m->negative ? "true" : "false");
        }
        fputs(",\n         \"events\": [", out);
        for (int e = 0; e < st->n_events; e++) {
            const chute_event *ev = &st->events[e];
            fputs(e ? ", " : "", out);
            fputs("{\"what\": ", out);
            json_string(out, ev->what);
            fputs(", \"t\": ", out);
            json_quantity(out, ev->t_s, "s");
            fputs(", \"v_load\": ", out);
            json_quantity(out, ev->v_load_ms * fv, uv);
            fputs(", \"v_canopy\": ", out);
            json_quantity(out, ev->v_canopy_ms * fv, uv);
            fputs(", \"force\": ", out);
            json_quantity(out, ev->force_n * ff, uf);
            fputc('}', out);
        }
        fputs("]}", out);
    }
    fputs("\n      ]\n    }", out);
}

/* ---- Timeline ------------------------------------------------------------ */

static void cell_or_dash(FILE *out, double v, int width, int prec)
{
    if (isnan(v))
        fprintf(out, " %*s", width, "-");
    else
        fprintf(out, " %*.*f", width, prec, v);
}

void report_timeline(FILE *out, report_format fmt, units_system us, const config_system *cs,
                     const report_case *c)
{
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    const chute_state *st = &c->st;
    if (fmt == REPORT_JSON) {
        /* The run document, with this one case. */
        report_json_begin(out, us);
        report_json_system(out, us, cs, c, 1, 1);
        report_json_end(out);
        return;
    }
    if (fmt == REPORT_CSV) {
        fprintf(out, "system,event,t_s,v_load_%s,v_canopy_%s,force_%s\n",
                us == UNITS_SI ? "ms" : "fts", us == UNITS_SI ? "ms" : "fts",
                us == UNITS_SI ? "n" : "lbf");
        for (int i = 0; i < st->n_events; i++) {
            const chute_event *e = &st->events[i];
            csv_string(out, cs->name);
            fputc(',', out);
            csv_string(out, e->what);
            fprintf(out, ",%.10g", e->t_s);
            csv_number(out, e->v_load_ms * fv);
            csv_number(out, e->v_canopy_ms * fv);
            csv_number(out, e->force_n * ff);
            fputc('\n', out);
        }
        return;
    }
    char name[96];
    report_case_name(name, sizeof name, us, c);
    fprintf(out, "%s (%s)\ncase %s, landing zone %.0f %s\n\n", cs->name, cs->path, name,
            c->landing_altitude_m * units_out_factor(us, CHUTE_DIM_LENGTH),
            units_out_symbol(us, CHUTE_DIM_LENGTH));
    char hl[24], hc[24], hf[24];
    snprintf(hl, sizeof hl, "V load %s", uv);
    snprintf(hc, sizeof hc, "V canopy %s", uv);
    snprintf(hf, sizeof hf, "force %s", uf);
    fprintf(out, "%9s  %-50s %14s %16s %12s\n", "t s", "event", hl, hc, hf);
    for (int i = 0; i < st->n_events; i++) {
        const chute_event *e = &st->events[i];
        fprintf(out, "%9.3f  %-50s", e->t_s, e->what);
        cell_or_dash(out, e->v_load_ms * fv, 14, 1);
        cell_or_dash(out, e->v_canopy_ms * fv, 16, 1);
        cell_or_dash(out, e->force_n * ff, 12, 0);
        fputc('\n', out);
    }
    if (c->status != CHUTE_OK)
        fprintf(out, "error: %s\n", c->error);
    fputs("'-': not modelled by the method at that instant\n", out);
}

/* ---- gnuplot ------------------------------------------------------------- */

static void gp_string(FILE *out, const char *s)
{
    /* gnuplot's double-quoted strings: escape backslash and quote; enhanced
     * text mode treats _ ^ @ & { } specially, so titles are printed noenhanced. */
    fputc('"', out);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fputc('\\', out);
        fputc(*s, out);
    }
    fputc('"', out);
}

static void gp_terminal(FILE *out, int png, const char *path)
{
    if (png)
        fputs("set terminal pngcairo size 1000,650 font 'DejaVu Sans,11' noenhanced\n", out);
    else
        fputs("set terminal svg size 1000,650 font 'DejaVu Sans,11' noenhanced\n", out);
    fprintf(out, "set output '%s'\nset grid\nset key left top box opaque\n", path);
}

void report_gnuplot_forces(FILE *out, int png, const char *path, units_system us,
                           const config_system *cs, const report_case *cases, size_t n_alt,
                           size_t n_speed)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    double f0 = us == UNITS_SI ? 1.0 : 1.0 / KNOT_MS;
    const char *u0 = us == UNITS_SI ? "m/s" : "kt";
    gp_terminal(out, png, path);
    char title[512];
    snprintf(title, sizeof title, "%s: opening and snatch forces", cs->name);
    fputs("set title ", out);
    gp_string(out, title);
    fprintf(out, "\nset xlabel 'launch speed V_o (%s, true airspeed)'\n", u0);
    fprintf(out, "set ylabel 'force (%s)'\nset yrange [0:*]\n", uf);
    /* One data block per release altitude: speed, F_o, F_s (NaN = gap). */
    int any_fs = 0;
    for (size_t a = 0; a < n_alt; a++) {
        fprintf(out, "$alt%zu << EOD\n", a);
        for (size_t k = 0; k < n_speed; k++) {
            const report_case *c = &cases[a * n_speed + k];
            int ok = c->status == CHUTE_OK;
            double fo = ok && (c->st.have & CHUTE_HAVE_F_O) ? c->st.f_o_n * ff : NAN;
            double fs = ok && (c->st.have & CHUTE_HAVE_F_S) ? c->st.f_s_n * ff : NAN;
            any_fs |= !isnan(fs);
            fprintf(out, "%.8g %.8g %.8g\n", c->v0_ms * f0, fo, fs);
        }
        fputs("EOD\n", out);
    }
    double strength = cs->system.line_count * cs->system.line_strength_n * ff;
    fputs("plot ", out);
    for (size_t a = 0; a < n_alt; a++) {
        double alt = cases[a * n_speed].release_altitude_m * fl;
        fprintf(out, "%s$alt%zu using 1:2 with lines lw 2 lc %zu title 'F_o, release at %.0f %s'",
                a ? ", " : "", a, a + 1, alt, ul);
        if (any_fs)
            fprintf(out, ", $alt%zu using 1:3 with lines lw 2 dt 2 lc %zu title 'F_s, release at "
                         "%.0f %s'", a, a + 1, alt, ul);
    }
    fprintf(out, ", %.8g with lines lw 2 lc rgb 'black' title 'line strength Z P'' = %.0f %s'",
            strength, strength, uf);
    if (cs->design_factor == cs->design_factor)
        fprintf(out, ", %.8g with lines lw 1 dt 3 lc rgb 'black' title 'Z P'' / design factor %g'",
                strength / cs->design_factor, cs->design_factor);
    fputs("\n", out);
}

void report_gnuplot_timeline(FILE *out, int png, const char *path, units_system us,
                             const config_system *cs, const report_case *c)
{
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    const char *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    gp_terminal(out, png, path);
    char name[96], title[640];
    report_case_name(name, sizeof name, us, c);
    snprintf(title, sizeof title, "%s: speeds of load and canopy, case %s", cs->name, name);
    fputs("set title ", out);
    gp_string(out, title);
    fprintf(out, "\nset xlabel 'time since release (s)'\nset ylabel 'speed (%s)'\n"
                 "set yrange [0:*]\n",
            uv);
    /* The events where the method gives the speeds; a marker at each. */
    fputs("$events << EOD\n", out);
    for (int i = 0; i < c->st.n_events; i++) {
        const chute_event *e = &c->st.events[i];
        fprintf(out, "%.8g %.8g %.8g\n", e->t_s, e->v_load_ms * fv, e->v_canopy_ms * fv);
    }
    fputs("EOD\nset datafile missing 'NaN'\n", out);
    fputs("plot $events using 1:2 with linespoints lw 2 pt 7 title 'load (primary body)', "
          "$events using 1:3 with linespoints lw 2 pt 5 dt 2 title 'pack and canopy'\n", out);
}
