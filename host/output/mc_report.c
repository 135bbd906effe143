/* The Monte Carlo report: the statistics of each case and quantity, and
 * the probabilities of each member's load, as a table, CSV or JSON, a group
 * of cases at a time (engine/mc_state.h's results). */
#include "output/mc_report.h"

#include "engine/mc_state.h"

#include "base/text.h"

#include <inttypes.h>
#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *accuracy_text =
    "percentile p: the middle of the histogram bin of the order statistic x_(ceil(p N)), "
    "within 0.05 % (2^-11) of it, N the samples that computed the quantity (a failed sample "
    "has none); probabilities with Wilson's 95 % interval, over the samples that computed "
    "the load, then over every sample with the failed ones counted as not exceeding and as "
    "exceeding (a bound)";

static void case_name(char *buf, size_t len, const mc_state *s, size_t c, units_system us)
{
    const mc_case *k = &s->cases[c];
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    char alt[96], v0[96];
    if (isnan(k->release_m))
        snprintf(alt, sizeof alt, "release altitude dispersed");
    else if (isnan(k->landing_m))
        snprintf(alt, sizeof alt, "release %.0f %s, landing zone dispersed (each sample's "
                                  "own, drawn)", k->release_m * fl, ul);
    else
        snprintf(alt, sizeof alt, "release %.0f %s, landing zone %.0f %s", k->release_m * fl, ul,
                 k->landing_m * fl, ul);
    int speed_dispersed = 0; /* NaN: dispersed, or the chain's own (a computed free fall) */
    for (size_t i = 0; i < s->nd && !speed_dispersed; i++)
        speed_dispersed = strncmp(s->disp[i], "conditions.speed ", 17) == 0 ||
                          strncmp(s->disp[i], "conditions.speed=", 17) == 0;
    if (isnan(k->v0_ms))
        snprintf(v0, sizeof v0, speed_dispersed ? "V_o dispersed"
                                                : "V_o the chain's own (no stage reads the file's)");
    else if (us == UNITS_SI)
        snprintf(v0, sizeof v0, "V_o %.4g m/s", k->v0_ms);
    else
        snprintf(v0, sizeof v0, "V_o %.4g kt", k->v0_ms * units_knots_per_ms());
    snprintf(buf, len, "%s, %s", alt, v0);
}

static void table_number(FILE *out, double v)
{
    if (isnan(v))
        fprintf(out, " %10s", "-");
    else
        fprintf(out, " %10.5g", v);
}

static void table_begin(FILE *out, const mc_state *s)
{
    text_fputs_clean(s->system_name, out);
    fputs(" (", out);
    text_fputs_clean(s->path, out);
    fprintf(out, ")\nMonte Carlo: %" PRIu64 " samples per case, seed %" PRIu64 "\n", s->samples,
            s->seed);
    for (size_t k = 0; k < s->nd; k++) {
        fputs("  ", out);
        text_fputs_clean(s->disp[k], out);
        fputc('\n', out);
    }
    if (s->nd == 0)
        fputs("  no [dispersion]: every sample is the nominal case\n", out);
    fprintf(out, "%s\n", accuracy_text);
}

static void table_group(FILE *out, const mc_state *s, units_system us)
{
    for (size_t c = s->c0; c < s->c1; c++) {
        char name[256];
        case_name(name, sizeof name, s, c, us);
        uint64_t failed = s->fail[c - s->c0].n;
        fprintf(out, "\nCase %zu: %s (%" PRIu64 " of %" PRIu64 " samples failed, %.4g %%)\n", c + 1,
                name, failed, s->samples, s->samples ? 100.0 * (double)failed / (double)s->samples : 0.0);
        if (s->fail[c - s->c0].n) {
            fprintf(out, "  first failure, sample %" PRIu64 ": ", s->fail[c - s->c0].first);
            text_fputs_clean(s->fail[c - s->c0].msg, out);
            fputc('\n', out);
        }
        fprintf(out, "%-20s %10s %10s %10s", "quantity", "mean", "sd", "min");
        for (int p = 0; p < N_PERCENTILES; p++)
            fprintf(out, " %10s", mc_percentile_names[p]);
        fprintf(out, " %10s\n", "max");
        int few = 0;
        size_t short_q[4], n_short = 0;
        for (size_t k = 0; k < s->nq; k++) {
            const quantity *q = &s->q[k];
            mc_stats st;
            mc_stats_of(s, c, k, &st);
            double f = units_out_factor(us, q->dim);
            char label[64];
            const char *u = units_out_symbol(us, q->dim);
            snprintf(label, sizeof label, "%s%s%s%s", q->symbol, *u ? " " : "", u,
                     st.n < FEW_SAMPLES ? " *" : "");
            few |= st.n < FEW_SAMPLES;
            /* a quantity some computed samples have no value of (a method
             * outside its range): said, as the failures are */
            if (st.n + failed < s->samples && n_short < 4)
                short_q[n_short++] = k;
            fprintf(out, "%-20s", label);
            table_number(out, st.mean * f);
            table_number(out, st.sd * f);
            table_number(out, st.min * f);
            for (int p = 0; p < N_PERCENTILES; p++)
                table_number(out, st.pct[p] * f);
            table_number(out, st.max * f);
            fputc('\n', out);
        }
        if (few)
            fprintf(out, "*: over fewer than %d samples: its percentiles are little more than "
                         "single samples\n", FEW_SAMPLES);
        for (size_t j = 0; j < n_short; j++) {
            mc_stats st;
            mc_stats_of(s, c, short_q[j], &st);
            fprintf(out, "%s: over %" PRIu64 " of the %" PRIu64 " samples that computed: %" PRIu64
                         " have no value of it (a method outside its range: see the warnings)\n",
                    s->q[short_q[j]].symbol, st.n, s->samples - failed,
                    s->samples - failed - st.n);
        }
        for (size_t k = 0; k < s->ne; k++) {
            const event *e = &s->e[k];
            const counts *n = &s->cnt[(c - s->c0) * s->ne + k];
            double p, lo, hi;
            mc_wilson(n->exceed, n->trials, &p, &lo, &hi);
            if (n->trials == 0) {
                fprintf(out, "P(%s > strength of the %s): no sample computed it\n",
                        s->q[e->q].symbol, e->member);
                continue;
            }
            fprintf(out, "P(%s > strength of the %s, nominal %.6g %s) = %.6g [%.6g, %.6g]",
                    s->q[e->q].symbol, e->member,
                    e->strength_n * units_out_factor(us, CHUTE_DIM_FORCE),
                    units_out_symbol(us, CHUTE_DIM_FORCE), p, lo, hi);
            if (!isnan(s->design_factor)) {
                mc_wilson(n->negative, n->trials, &p, &lo, &hi);
                fprintf(out, "; P(MS < 0) = %.6g [%.6g, %.6g]", p, lo, hi);
            }
            fprintf(out, " over the %" PRIu64 " samples that computed it\n", n->trials);
            if (failed) {
                mc_bound b = mc_bound_with_failures(n->exceed, n->trials, failed);
                fprintf(out, "  with the %" PRIu64 " failed samples as not exceeding / as "
                             "exceeding: P(%s > strength) = %.6g to %.6g [%.6g, %.6g]",
                        failed, s->q[e->q].symbol, b.low, b.high, b.lo95, b.hi95);
                if (!isnan(s->design_factor)) {
                    b = mc_bound_with_failures(n->negative, n->trials, failed);
                    fprintf(out, "; P(MS < 0) = %.6g to %.6g [%.6g, %.6g]", b.low, b.high,
                            b.lo95, b.hi95);
                }
                fputc('\n', out);
            }
        }
    }
}

static void csv_num(FILE *out, double v)
{
    fputc(',', out);
    if (isfinite(v))
        fprintf(out, "%.10g", v);
}

static void csv_begin(FILE *out, units_system us)
{
    const char *l = units_column_suffix(us, CHUTE_DIM_LENGTH);
    const char *v = units_column_suffix(us, CHUTE_DIM_SPEED);
    fprintf(out, "system,case,release_altitude_%s,landing_altitude_%s,v0_%s,quantity,unit,"
                 "samples,failed,failed_fraction,under_100_samples,mean,sd,min",
            l, l, v);
    for (int p = 0; p < N_PERCENTILES; p++)
        fprintf(out, ",%s", mc_percentile_names[p]);
    fprintf(out, ",max,member,strength_%s,p_exceed,p_exceed_lo95,p_exceed_hi95,"
                 "p_negative_margin,p_negative_margin_lo95,p_negative_margin_hi95,"
                 "p_exceed_failed_as_not,p_exceed_failed_as_exceeding,p_exceed_all_lo95,"
                 "p_exceed_all_hi95,p_negative_margin_failed_as_not,"
                 "p_negative_margin_failed_as_negative,p_negative_margin_all_lo95,"
                 "p_negative_margin_all_hi95\n",
            units_column_suffix(us, CHUTE_DIM_FORCE));
}

static void csv_group(FILE *out, const mc_state *s, units_system us)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    for (size_t c = s->c0; c < s->c1; c++) {
        const mc_case *k = &s->cases[c];
        for (size_t j = 0; j < s->nq + s->ne; j++) {
            text_csv_field(out, s->system_name);
            fprintf(out, ",%zu", c + 1);
            csv_num(out, k->release_m * fl);
            csv_num(out, k->landing_m * fl);
            csv_num(out, k->v0_ms * fv);
            const quantity *q = &s->q[j < s->nq ? j : (size_t)s->e[j - s->nq].q];
            fprintf(out, ",%s,%s", q->name, units_out_symbol(us, q->dim));
            if (j < s->nq) {
                mc_stats st;
                mc_stats_of(s, c, j, &st);
                double f = units_out_factor(us, q->dim);
                fprintf(out, ",%" PRIu64 ",%" PRIu64, st.n, s->fail[c - s->c0].n);
                csv_num(out, mc_failed_fraction(s, c));
                fputs(st.n < FEW_SAMPLES ? ",yes" : ",no", out);
                csv_num(out, st.mean * f);
                csv_num(out, st.sd * f);
                csv_num(out, st.min * f);
                for (int p = 0; p < N_PERCENTILES; p++)
                    csv_num(out, st.pct[p] * f);
                csv_num(out, st.max * f);
                fputs(",,,,,,,,,,,,,,,,\n", out);
            } else {
                const event *e = &s->e[j - s->nq];
                const counts *n = &s->cnt[(c - s->c0) * s->ne + (j - s->nq)];
                fprintf(out, ",%" PRIu64 ",%" PRIu64, n->trials, s->fail[c - s->c0].n);
                csv_num(out, mc_failed_fraction(s, c));
                fputs(",,,,,,,,,,,,", out); /* under_100_samples, mean ... max: none */
                fputc(',', out);
                text_csv_field(out, e->member);
                csv_num(out, e->strength_n * units_out_factor(us, CHUTE_DIM_FORCE));
                double p, lo, hi;
                mc_wilson(n->exceed, n->trials, &p, &lo, &hi);
                csv_num(out, p);
                csv_num(out, lo);
                csv_num(out, hi);
                if (isnan(s->design_factor))
                    fputs(",,,", out);
                else {
                    mc_wilson(n->negative, n->trials, &p, &lo, &hi);
                    csv_num(out, p);
                    csv_num(out, lo);
                    csv_num(out, hi);
                }
                mc_bound b = mc_bound_with_failures(n->exceed, n->trials, s->fail[c - s->c0].n);
                csv_num(out, b.low);
                csv_num(out, b.high);
                csv_num(out, b.lo95);
                csv_num(out, b.hi95);
                if (isnan(s->design_factor))
                    fputs(",,,,", out);
                else {
                    b = mc_bound_with_failures(n->negative, n->trials, s->fail[c - s->c0].n);
                    csv_num(out, b.low);
                    csv_num(out, b.high);
                    csv_num(out, b.lo95);
                    csv_num(out, b.hi95);
                }
                fputc('\n', out);
            }
        }
    }
}

#define JSON_FLAGS (JSON_ENCODE_ANY | JSON_REAL_PRECISION(10) | JSON_INDENT(2))

static json_t *jnum(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}

static json_t *jtext(const char *s)
{
    json_t *j = json_string(s);
    if (!j) {
        char *copy = strdup(s);
        if (copy)
            text_sanitize(copy, 0);
        j = json_string(copy ? copy : "?");
        free(copy);
    }
    return j;
}

static json_t *jprob(uint64_t k, uint64_t n)
{
    double p, lo, hi;
    mc_wilson(k, n, &p, &lo, &hi);
    return json_pack("{s:o, s:o, s:o}", "p", jnum(p), "lo95", jnum(lo), "hi95", jnum(hi));
}

/* Over every sample, the failed ones counted as not and as exceeding. */
static json_t *jbound(uint64_t k, uint64_t trials, uint64_t failed)
{
    mc_bound b = mc_bound_with_failures(k, trials, failed);
    return json_pack("{s:o, s:o, s:o, s:o}", "failed_as_not", jnum(b.low), "failed_as_exceeding",
                     jnum(b.high), "lo95", jnum(b.lo95), "hi95", jnum(b.hi95));
}

static int json_begin(FILE *out, const mc_state *s, units_system us)
{
    json_t *doc = json_object();
    json_object_set_new(doc, "format", json_string("chuteperf-montecarlo"));
    json_object_set_new(doc, "units", json_string(us == UNITS_SI ? "si" : "imperial"));
    json_object_set_new(doc, "system", jtext(s->system_name));
    json_object_set_new(doc, "file", jtext(s->path));
    json_object_set_new(doc, "seed", json_integer((json_int_t)s->seed));
    json_object_set_new(doc, "samples", json_integer((json_int_t)s->samples));
    json_object_set_new(doc, "accuracy", json_string(accuracy_text));
    json_t *disp = json_array();
    for (size_t k = 0; k < s->nd; k++)
        json_array_append_new(disp, jtext(s->disp[k]));
    json_object_set_new(doc, "dispersion", disp);
    /* the document up to its cases, which follow one group at a time, as
     * json_dumpf would have written them inside it */
    char *text = json_dumps(doc, JSON_FLAGS);
    json_decref(doc);
    if (!text)
        return -1;
    size_t n = strlen(text);
    if (n < 2 || strcmp(text + n - 2, "\n}") != 0) {
        free(text);
        return -1;
    }
    fwrite(text, 1, n - 2, out);
    fputs(",\n  \"cases\": [", out);
    free(text);
    return 0;
}

static int json_group(FILE *out, const mc_state *s, units_system us, int *first)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH), *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    for (size_t c = s->c0; c < s->c1; c++) {
        const mc_case *k = &s->cases[c];
        json_t *jc = json_object();
        json_object_set_new(jc, "release_altitude",
                            json_pack("{s:o, s:s}", "value", jnum(k->release_m * fl), "unit", ul));
        json_object_set_new(jc, "landing_altitude",
                            json_pack("{s:o, s:s}", "value", jnum(k->landing_m * fl), "unit", ul));
        json_object_set_new(jc, "v0", json_pack("{s:o, s:s}", "value", jnum(k->v0_ms * fv), "unit", uv));
        json_object_set_new(jc, "failed", json_integer((json_int_t)s->fail[c - s->c0].n));
        json_object_set_new(jc, "failed_fraction", jnum(mc_failed_fraction(s, c)));
        json_object_set_new(jc, "first_failure",
                            s->fail[c - s->c0].n ? json_pack("{s:I, s:o}", "sample",
                                                     (json_int_t)s->fail[c - s->c0].first, "error",
                                                     jtext(s->fail[c - s->c0].msg))
                                         : json_null());
        json_t *qs = json_object();
        for (size_t j = 0; j < s->nq; j++) {
            const quantity *q = &s->q[j];
            mc_stats st;
            mc_stats_of(s, c, j, &st);
            double f = units_out_factor(us, q->dim);
            json_t *pct = json_object();
            for (int p = 0; p < N_PERCENTILES; p++)
                json_object_set_new(pct, mc_percentile_names[p] + 1, jnum(st.pct[p] * f));
            json_object_set_new(
                qs, q->name,
                json_pack("{s:s, s:I, s:b, s:o, s:o, s:o, s:o, s:o}", "unit",
                          units_out_symbol(us, q->dim), "samples", (json_int_t)st.n,
                          "under_100_samples", st.n < FEW_SAMPLES, "mean",
                          jnum(st.mean * f), "sd", jnum(st.sd * f), "min", jnum(st.min * f),
                          "max", jnum(st.max * f), "percentiles", pct));
        }
        json_object_set_new(jc, "quantities", qs);
        json_t *ms = json_array();
        for (size_t j = 0; j < s->ne; j++) {
            const event *e = &s->e[j];
            const counts *n = &s->cnt[(c - s->c0) * s->ne + j];
            uint64_t failed = s->fail[c - s->c0].n;
            json_array_append_new(
                ms, json_pack("{s:s, s:o, s:o, s:I, s:o, s:o, s:o, s:o}", "load", s->q[e->q].name,
                              "member", jtext(e->member), "strength",
                              json_pack("{s:o, s:s}", "value",
                                        jnum(e->strength_n * units_out_factor(us, CHUTE_DIM_FORCE)),
                                        "unit", units_out_symbol(us, CHUTE_DIM_FORCE)),
                              "samples", (json_int_t)n->trials, "p_exceed",
                              jprob(n->exceed, n->trials), "p_negative_margin",
                              isnan(s->design_factor) ? json_null()
                                                      : jprob(n->negative, n->trials),
                              "p_exceed_all_samples", jbound(n->exceed, n->trials, failed),
                              "p_negative_margin_all_samples",
                              isnan(s->design_factor) ? json_null()
                                                      : jbound(n->negative, n->trials, failed)));
        }
        json_object_set_new(jc, "members", ms);
        /* the case as an element of "cases", two levels in */
        char *text = json_dumps(jc, JSON_FLAGS);
        json_decref(jc);
        if (!text)
            return -1;
        fputs(*first ? "\n    " : ",\n    ", out);
        *first = 0;
        for (const char *p = text; *p; p++) {
            fputc(*p, out);
            if (*p == '\n')
                fputs("    ", out);
        }
        free(text);
    }
    return 0;
}

static void json_end(FILE *out, int first)
{
    fputs(first ? "]\n}\n" : "\n  ]\n}\n", out);
}

/* ---- The writer ------------------------------------------------------------- */

static int write_group(mc_output *o, const mc_state *s)
{
    if (!o->begun) {
        o->begun = 1;
        if (o->fmt == REPORT_CSV)
            csv_begin(o->f, o->us);
        else if (o->fmt == REPORT_JSON) {
            if (json_begin(o->f, s, o->us) != 0)
                return -1;
        } else
            table_begin(o->f, s);
    }
    int rc = 0;
    if (o->fmt == REPORT_CSV) {
        csv_group(o->f, s, o->us);
    } else if (o->fmt == REPORT_JSON) {
        int first = o->cases == 0;
        rc = json_group(o->f, s, o->us, &first);
    } else {
        table_group(o->f, s, o->us);
    }
    return rc;
}

static int write_end(mc_output *o, const mc_state *s)
{
    (void)s;
    if (o->fmt == REPORT_JSON)
        json_end(o->f, o->cases == 0);
    return 0;
}

mc_output mc_report_output(FILE *f, report_format fmt, units_system us)
{
    mc_output o = {.f = f, .on_group = write_group, .on_end = write_end,
                   .fmt = (int)fmt, .us = us};
    return o;
}
