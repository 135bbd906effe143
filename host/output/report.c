#include "output/report.h"

#include "plugins/canopy.h"

#include "output/numfmt.h"
#include "base/text.h"

#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>


#ifndef CHUTEPERF_VERSION
#define CHUTEPERF_VERSION "0.0.0"
#endif

/* The lines of one case's warnings: up to two forces on each member, and
 * the declared loads. */
enum {
    WARN_LINE = 320,
    WARN_LINES = REPORT_MAX_WARNED * (2 * MARGIN_MEMBERS + CHAIN_MAX_DECLARED)
};

/* ---- The results, from the table of plugin.h ------------------------- */

typedef struct builtin_result {
    const char *name, *symbol;
    chute_dimension dim;
    size_t offset; /* of its field in chute_state */
    unsigned bit;
    int column;    /* its place in the report's columns */
} builtin_result;

static const builtin_result builtin_table[CHUTE_RESULT_COUNT] = {
#define X(id, name, symbol, dim, field, column, help) \
    {#name, symbol, dim, offsetof(chute_state, field), CHUTE_HAVE_##id, column},
    CHUTE_RESULTS(X)
#undef X
};

/* The built-in results in the report's order (V_s, V_e, t_Dt, ...). */
static const builtin_result *builtin(int column)
{
    static const builtin_result *const by_column[CHUTE_RESULT_COUNT] = {
#define X(id, name, symbol, dim, field, column, help) [column] = &builtin_table[CHUTE_RESULT_##id],
        CHUTE_RESULTS(X)
#undef X
    };
    return column >= 0 && column < CHUTE_RESULT_COUNT ? by_column[column] : NULL;
}

static double builtin_value(const chute_state *st, const builtin_result *b)
{
    return *(const double *)((const char *)st + b->offset);
}

/* The table's width and decimals of a result's cell. */
static void cell_format(const builtin_result *b, chute_dimension dim, int *width, int *prec)
{
    /* The report's own columns: t_Dt to the ms, other times to 10 ms. */
    static const struct {
        const char *name;
        int width, prec;
    } fixed[] = {{"v_s", 10, 1}, {"v_e", 10, 1}, {"t_dt", 8, 3}, {"t_f", 8, 2},
                 {"t_o", 8, 2},  {"t_t", 8, 2},  {"f_s", 9, 0},  {"f_o", 9, 0}};
    for (size_t i = 0; b && i < sizeof fixed / sizeof fixed[0]; i++)
        if (strcmp(fixed[i].name, b->name) == 0) {
            *width = fixed[i].width;
            *prec = fixed[i].prec;
            return;
        }
    *width = dim == CHUTE_DIM_FORCE ? 9 : 10;
    *prec = dim == CHUTE_DIM_FORCE ? 0 : dim == CHUTE_DIM_TIME ? 2 : dim == CHUTE_DIM_NONE ? 3 : 1;
}

/* A declared result's column: its heading "symbol unit", and as wide as
 * that heading where it is wider than the number. */
static void declared_format(const chain_declared *d, units_system us, char *h, size_t hlen,
                            int *width, int *prec)
{
    cell_format(NULL, d->dim, width, prec);
    int n = snprintf(h, hlen, "%s %s", d->symbol, units_out_symbol(us, d->dim));
    if (n > *width)
        *width = n;
}

struct report {
    FILE *out;
    FILE *warn;
    report_format fmt;
    units_system us;
    size_t n_systems;
    /* The CSV's columns of declared results: those of every system of the
     * run, in the order first seen */
    report_column *cols;
    size_t n_cols;
    /* A sweep's varied keys, and their values in the system being written */
    report_input *inputs;
    size_t n_inputs;
    const double *input_values;
    /* simulate's quantities beyond the contract */
    report_extra *extras;
    size_t n_extras;
    int v0_input; /* report_set_v0_input: the file's launch speed beside the one used */
    const char *margin_note; /* report_set_margin_note's, or NULL */
    int header_done; /* CSV: the header is written */
    /* The system being written, its name and path as CSV fields, and the
     * declared result of each column (-1: none) */
    char *csv_name, *csv_path;
    size_t csv_name_len, csv_path_len;
    int *col_index;
    const config_system *cs;
    const chain *ch;
    size_t n_cases;
    double last_alt;     /* table: the block being written */
    int neglected_f_s;   /* table: a computed case without F_s */
    size_t warned, more; /* cases with a negative margin: warned of, and beyond */
    size_t n_lines;      /* table: warning lines kept for the system's end */
    char lines[WARN_LINES][WARN_LINE];
    /* CSV: the text of each column's last number, which the next row
     * copies when its number is the same (a sweep's rows repeat most) */
    struct num_memo *memo;
};

#define ROW_MEMO_COLUMNS 256
typedef struct num_memo {
    uint64_t bits;
    unsigned char len; /* 0: none yet (a number is never empty) */
    char s[NUMFMT_G10_SIZE];
} num_memo;

/* The declared result of the system being written with the name and
 * dimension of column k of the run, or -1. */
static int declared_index(const report *r, const report_column *col)
{
    for (size_t i = 0; r->ch && i < chain_declared_count(r->ch); i++) {
        const chain_declared *d = chain_declared_at(r->ch, i);
        if (strcmp(d->name, col->name) == 0 && d->dim == col->dim)
            return (int)i;
    }
    return -1;
}

/* ---- Text ------------------------------------------------------------ */

#define suffix units_column_suffix
#define csv_string text_csv_field

/* A varied key's value in the output's units: a temperature difference in
 * K, an angle in degrees (either system), else its dimension's unit. */
static double input_factor(units_system us, const report_input *in)
{
    return in->temperature ? units_out_temp_factor(us)
           : in->angle     ? 180.0 / 3.14159265358979323846
                           : units_out_factor(us, in->dim);
}

static const char *input_symbol(units_system us, const report_input *in)
{
    return in->temperature ? units_out_temp_symbol(us)
           : in->angle     ? "deg"
                           : units_out_symbol(us, in->dim);
}

static int input_has_unit(const report_input *in)
{
    return in->temperature || in->angle || in->dim != CHUTE_DIM_NONE;
}

double report_case_v0(const report_case *c)
{
    /* a stage's own launch speed (ABI 1.5), where one replaced the case's */
    return c->st.v0_used_ms > 0.0 && isfinite(c->st.v0_used_ms) ? c->st.v0_used_ms : c->v0_ms;
}

void report_case_name(char *buf, size_t len, units_system us, const report_case *c)
{
    /* the case as the file gives it: no speed where it gives none */
    if (isnan(c->v0_ms)) {
        if (us == UNITS_SI)
            snprintf(buf, len, "%g m", c->release_altitude_m);
        else
            snprintf(buf, len, "%.0f ft",
                     c->release_altitude_m * units_out_factor(UNITS_IMPERIAL, CHUTE_DIM_LENGTH));
    } else if (us == UNITS_SI) {
        snprintf(buf, len, "%g m, %g m/s", c->release_altitude_m, c->v0_ms);
    } else {
        snprintf(buf, len, "%.0f ft, %.4g kt",
                 c->release_altitude_m * units_out_factor(UNITS_IMPERIAL, CHUTE_DIM_LENGTH),
                 c->v0_ms * units_knots_per_ms());
    }
}

/* ---- Margin warnings ------------------------------------------------- */

static void warn_line(report *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#include <stdarg.h>
static void warn_line(report *r, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (r->fmt == REPORT_TABLE) {
        if (r->n_lines < WARN_LINES)
            vsnprintf(r->lines[r->n_lines++], WARN_LINE, fmt, ap);
    } else {
        char line[WARN_LINE];
        vsnprintf(line, sizeof line, fmt, ap);
        fputs("chuteperf: ", r->warn);
        text_fputs_clean(line, r->warn);
        fputc('\n', r->warn);
    }
    va_end(ap);
}

/* A line per negative margin, for the first REPORT_MAX_WARNED cases of a
 * system; the rest are counted (a sweep may have thousands; the margins
 * themselves are all in the output). */
static void warn_margins(report *r, const report_case *c)
{
    if (c->status != CHUTE_OK || !c->margin.negative)
        return;
    if (r->warned == REPORT_MAX_WARNED) {
        r->more++;
        return;
    }
    r->warned++;
    double ff = units_out_factor(r->us, CHUTE_DIM_FORCE);
    const char *uf = units_out_symbol(r->us, CHUTE_DIM_FORCE);
    char name[96];
    report_case_name(name, sizeof name, r->us, c);
    for (int k = 0; k < MARGIN_MEMBERS; k++)
        for (int which = 0; which < 2; which++) {
            double ms = which ? c->margin.on_f_o[k] : c->margin.on_f_s[k];
            if (!(ms < 0))
                continue;
            double f = which ? c->st.f_o_n : c->st.f_s_n;
            warn_line(r,
                      "warning: %s: case %s: %s %.0f %s x design factor %g exceeds the "
                      "strength of the %s, %.0f %s (margin of safety %+.3f)",
                      r->cs->path, name, which ? "F_o" : "F_s", f * ff, uf,
                      c->margin.design_factor, margin_member_name(k),
                      c->margin.strength_n[k] * ff, uf, ms);
        }
    uint64_t have = 0;
    const double *values = c->ch ? chain_declared_values(c->ch, &have) : NULL;
    for (size_t k = 0; c->ch && k < chain_declared_count(c->ch); k++) {
        double ms = c->margin.on_declared[k];
        if (!(ms < 0))
            continue;
        const chain_declared *d = chain_declared_at(c->ch, k);
        const char *member = d->member == CHUTE_MEMBER_LINES    ? "suspension lines"
                             : d->member == CHUTE_MEMBER_RISERS ? "risers"
                                                                : d->member_name;
        warn_line(r,
                  "warning: %s: case %s: %s %.0f %s x design factor %g exceeds the strength "
                  "of the %s, %.0f %s (margin of safety %+.3f)",
                  r->cs->path, name, d->symbol, values[k] * ff, uf, c->margin.design_factor,
                  member, c->margin.declared_strength_n[k] * ff, uf, ms);
    }
}

static void warn_end(report *r)
{
    if (r->more)
        warn_line(r, "warning: %s: %zu more cases with a negative margin of safety", r->cs->path,
                  r->more);
}

/* ---- CSV ------------------------------------------------------------- */

static void csv_header(const report *r)
{
    FILE *out = r->out;
    units_system us = r->us;
    const char *l = suffix(us, CHUTE_DIM_LENGTH), *f = suffix(us, CHUTE_DIM_FORCE);
    fprintf(out, "system,release_altitude_%s,landing_altitude_%s,v0_%s", l, l,
            suffix(us, CHUTE_DIM_SPEED));
    for (int k = 0; k < CHUTE_RESULT_COUNT; k++) {
        const builtin_result *b = builtin(k);
        fprintf(out, ",%s%s%s", b->name, b->dim == CHUTE_DIM_NONE ? "" : "_", suffix(us, b->dim));
    }
    fprintf(out, ",line_strength_%s,margin_f_s,margin_f_o,riser_margin_f_s,riser_margin_f_o,"
                 "extraction_line_margin_f_s,extraction_line_margin_f_o,design_factor,x,file,"
                 "error", f);
    /* After the contract's columns, imperial's launch speed in knots, as the
     * table has it (the contract's v0_fts holds it in ft/s) */
    if (us == UNITS_IMPERIAL)
        fputs(",v0_kt", out);
    /* the file's launch speed, where a stage deploys at one of its own */
    if (r->v0_input)
        fprintf(out, ",v0_input_%s", suffix(us, CHUTE_DIM_SPEED));
    /* then a sweep's varied keys */
    for (size_t k = 0; k < r->n_inputs; k++) {
        const report_input *in = &r->inputs[k];
        fprintf(out, ",%s%s%s", in->name, input_has_unit(in) ? "_" : "",
                in->temperature ? units_out_temp_suffix(us)
                : in->angle     ? "deg"
                                : suffix(us, in->dim));
    }
    /* then the extra quantities (simulate's), then the declared results of
     * every system, then the trailing extra quantities (run's closed-form
     * indicators: appended, so that the columns before them keep their
     * places). */
    for (int trailing = 0; trailing < 2; trailing++) {
        for (size_t k = 0; k < r->n_extras; k++) {
            const report_extra *e = &r->extras[k];
            if (e->trailing != trailing)
                continue;
            int bare = e->yes_no || e->labels || e->dim == CHUTE_DIM_NONE;
            fprintf(out, ",%s%s%s", e->name, bare ? "" : "_", bare ? "" : suffix(us, e->dim));
        }
        for (size_t k = 0; !trailing && k < r->n_cols; k++) {
            const report_column *c = &r->cols[k];
            fprintf(out, ",%s%s%s", c->name, c->dim == CHUTE_DIM_NONE ? "" : "_",
                    suffix(us, c->dim));
            if (c->member)
                fprintf(out, ",margin_%s", c->name);
        }
    }
    fputc('\n', out);
}

/* ",v" as "%.10g" writes v (numfmt: the same bytes, faster). */
static void csv_put(FILE *out, double v, int comma)
{
    char buf[NUMFMT_G10_SIZE + 1];
    buf[0] = ',';
    size_t n = numfmt_g10(buf + 1, v);
    fwrite(comma ? buf : buf + 1, 1, n + (comma != 0), out);
}

/* A number or an empty field where it is NaN (not computed). */
static void csv_number(FILE *out, double v)
{
    if (isnan(v))
        fputc(',', out);
    else
        csv_put(out, v, 1);
}


/* A CSV row built in memory and written at once. */
typedef struct row {
    FILE *out;
    num_memo *memo; /* ROW_MEMO_COLUMNS of them, or NULL */
    size_t col;     /* the numbers written so far */
    size_t n;
    char b[8192];
} row;

static void row_flush(row *w)
{
    fwrite(w->b, 1, w->n, w->out);
    w->n = 0;
}

static void row_bytes(row *w, const char *s, size_t n)
{
    if (w->n + n > sizeof w->b) {
        row_flush(w);
        if (n > sizeof w->b) {
            fwrite(s, 1, n, w->out);
            return;
        }
    }
    memcpy(w->b + w->n, s, n);
    w->n += n;
}

/* ",v", or "," alone where v is NaN (not computed) */
static void row_num(row *w, double v)
{
    if (w->n + NUMFMT_G10_SIZE + 1 > sizeof w->b)
        row_flush(w);
    w->b[w->n++] = ',';
    size_t col = w->col++;
    if (isnan(v))
        return;
    if (!w->memo || col >= ROW_MEMO_COLUMNS) {
        w->n += numfmt_g10(w->b + w->n, v);
        return;
    }
    num_memo *m = &w->memo[col];
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    if (m->len == 0 || m->bits != bits) {
        m->len = (unsigned char)numfmt_g10(m->s, v);
        m->bits = bits;
    }
    memcpy(w->b + w->n, m->s, sizeof m->s); /* the buffer has the room */
    w->n += m->len;
}

static void csv_row(const report *r, const report_case *c)
{
    row w;
    w.out = r->out;
    w.memo = r->memo;
    w.col = 0;
    w.n = 0;
    double fl = units_out_factor(r->us, CHUTE_DIM_LENGTH);
    double fv = units_out_factor(r->us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(r->us, CHUTE_DIM_FORCE);
    const chute_state *st = &c->st;
    row_bytes(&w, r->csv_name, r->csv_name_len);
    row_num(&w, c->release_altitude_m * fl);
    row_num(&w, c->landing_altitude_m * fl);
    row_num(&w, report_case_v0(c) * fv); /* the speed used */
    for (int k = 0; k < CHUTE_RESULT_COUNT; k++) {
        const builtin_result *b = builtin(k);
        row_num(&w, st->have & b->bit ? builtin_value(st, b) * units_out_factor(r->us, b->dim)
                                      : NAN);
    }
    const margin_result *m = &c->margin;
    int ok = c->status == CHUTE_OK;
    row_num(&w, ok ? m->strength_n[MARGIN_LINES] * ff : NAN);
    for (int k = 0; k < MARGIN_MEMBERS; k++) {
        row_num(&w, ok ? m->on_f_s[k] : NAN);
        row_num(&w, ok ? m->on_f_o[k] : NAN);
    }
    row_num(&w, m->design_factor);
    row_num(&w, st->have & CHUTE_HAVE_F_O ? st->x_factor : NAN);
    row_bytes(&w, ",", 1);
    row_bytes(&w, r->csv_path, r->csv_path_len);
    row_bytes(&w, ",", 1);
    if (c->status != CHUTE_OK) {
        row_flush(&w);
        csv_string(r->out, c->error);
    }
    if (r->us == UNITS_IMPERIAL)
        row_num(&w, report_case_v0(c) * units_knots_per_ms());
    if (r->v0_input)
        row_num(&w, c->v0_ms * fv); /* the file's, where a stage replaced it */
    for (size_t k = 0; k < r->n_inputs; k++)
        row_num(&w, r->input_values[k] * input_factor(r->us, &r->inputs[k]));
    uint64_t have = 0;
    const double *values = r->ch ? chain_declared_values(r->ch, &have) : NULL;
    for (int trailing = 0; trailing < 2; trailing++) {
        for (size_t k = 0; k < r->n_extras; k++) {
            if (r->extras[k].trailing != trailing)
                continue;
            double v = c->extra ? c->extra[k] : NAN;
            if (r->extras[k].yes_no) {
                row_bytes(&w, isnan(v) ? "," : v != 0.0 ? ",yes" : ",no",
                          isnan(v) ? 1 : v != 0.0 ? 4 : 3);
                w.col++;
            } else if (r->extras[k].labels) {
                const char *word = isnan(v) ? "" : r->extras[k].labels[(size_t)v];
                row_bytes(&w, ",", 1);
                row_bytes(&w, word, strlen(word));
                w.col++;
            } else {
                row_num(&w, v * units_out_factor(r->us, r->extras[k].dim));
            }
        }
        for (size_t k = 0; !trailing && k < r->n_cols; k++) {
            int i = c->status == CHUTE_OK ? r->col_index[k] : -1;
            int set = i >= 0 && (have & ((uint64_t)1 << i));
            row_num(&w, set ? values[i] * units_out_factor(r->us, r->cols[k].dim) : NAN);
            if (r->cols[k].member)
                row_num(&w, set ? m->on_declared[i] : NAN);
        }
    }
    row_bytes(&w, "\n", 1);
    row_flush(&w);
}

/* ---- Table ----------------------------------------------------------- */

/* Whether the chain declares a load on a member (a margin of its own). */
static int declared_loads(const chain *ch)
{
    for (size_t k = 0; ch && k < chain_declared_count(ch); k++)
        if (chain_declared_at(ch, k)->member)
            return 1;
    return 0;
}

static void table_cell(FILE *out, int have, double v, int width, int prec)
{
    if (have)
        fprintf(out, " %*.*f", width, prec, v);
    else
        fprintf(out, " %*s", width, "-");
}

static void table_begin(const report *r, const config_system *cs)
{
    FILE *out = r->out;
    text_fputs_clean(cs->name, out);
    fputs(" (", out);
    text_fputs_clean(cs->path, out);
    fputs(")\nchain: ", out);
    for (size_t i = 0; i < cs->n_stages; i++)
        fprintf(out, "%s%s", i ? ", " : "", cs->stages[i].id);
    fputc('\n', out);
    /* where each plugin stage came from (the built-in ones are the
     * program's) */
    size_t n_files = 0;
    for (size_t i = 0; r->ch && i < chain_stage_count(r->ch); i++) {
        const char *file = chain_stage_file(r->ch, i);
        if (!file)
            continue;
        fputs(n_files++ ? ", " : "stages loaded: ", out);
        fprintf(out, "%s from ", chain_stage_id(r->ch, i));
        text_fputs_clean(file, out);
    }
    if (n_files)
        fputc('\n', out);
    const char *own = r->ch ? chain_input_replacer(r->ch, CHUTE_INPUT_SPEED) : NULL;
    if (own)
        fprintf(out, "V_o: the speed %s deploys at, in place of the file's launch speed\n", own);
    for (size_t k = 0; k < r->n_inputs; k++) {
        const report_input *in = &r->inputs[k];
        fprintf(out, "%s%s = %.10g%s%s", k ? ", " : "variant: ", in->key,
                r->input_values[k] * input_factor(r->us, in), input_has_unit(in) ? " " : "",
                input_symbol(r->us, in));
    }
    if (r->n_inputs)
        fputc('\n', out);
}

static void table_row(report *r, const report_case *c)
{
    FILE *out = r->out;
    const config_system *cs = r->cs;
    units_system us = r->us;
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    const char *u0 = us == UNITS_SI ? "m/s" : "kt";
    double f0 = us == UNITS_SI ? 1.0 : units_knots_per_ms();
    const chute_state *st = &c->st;
    if (r->n_cases == 0 || c->release_altitude_m != r->last_alt) {
        r->last_alt = c->release_altitude_m;
        const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
        fprintf(out, "\nRelease altitude %.0f %s, landing zone %.0f %s%s\n",
                c->release_altitude_m * fl, ul, c->landing_altitude_m * fl, ul,
                r->cs && !isnan(r->cs->landing_elevation_m) ? " (landing_zone_elevation)" : "");
        char h[96];
        snprintf(h, sizeof h, "V_o %s", u0);
        fprintf(out, "%9s", h);
        for (int k = 0; k < CHUTE_RESULT_COUNT; k++) {
            const builtin_result *b = builtin(k);
            int width, prec;
            cell_format(b, b->dim, &width, &prec);
            snprintf(h, sizeof h, "%s %s", b->symbol, units_out_symbol(us, b->dim));
            fprintf(out, " %*s", width, h);
        }
        for (size_t k = 0; r->ch && k < chain_declared_count(r->ch); k++) {
            const chain_declared *d = chain_declared_at(r->ch, k);
            int width, prec;
            declared_format(d, us, h, sizeof h, &width, &prec);
            fprintf(out, " %*s", width, h);
        }
        if (!isnan(cs->design_factor)) /* margins computed */
            fprintf(out, " %8s %8s", "MS F_s", "MS F_o");
        if (!isnan(cs->design_factor) && declared_loads(r->ch))
            fprintf(out, " %8s", "MS other");
        fputc('\n', out);
    }
    fprintf(out, "%9.4g", report_case_v0(c) * f0);
    if (c->status != CHUTE_OK) {
        fputs("  error: ", out);
        text_fputs_clean(c->error, out);
        fputc('\n', out);
        return;
    }
    r->neglected_f_s |= !(st->have & CHUTE_HAVE_F_S);
    for (int k = 0; k < CHUTE_RESULT_COUNT; k++) {
        const builtin_result *b = builtin(k);
        int width, prec;
        cell_format(b, b->dim, &width, &prec);
        table_cell(out, st->have & b->bit, builtin_value(st, b) * units_out_factor(us, b->dim),
                   width, prec);
    }
    uint64_t have = 0;
    const double *values = r->ch ? chain_declared_values(r->ch, &have) : NULL;
    for (size_t k = 0; r->ch && k < chain_declared_count(r->ch); k++) {
        const chain_declared *d = chain_declared_at(r->ch, k);
        int width, prec;
        char h[96];
        declared_format(d, us, h, sizeof h, &width, &prec);
        table_cell(out, (have >> k) & 1, values[k] * units_out_factor(us, d->dim), width, prec);
    }
    if (c->margin.computed) {
        double m2[3] = {c->margin.min_f_s, c->margin.min_f_o, c->margin.min_declared};
        for (int k = 0; k < (declared_loads(r->ch) ? 3 : 2); k++) {
            if (isnan(m2[k]))
                fprintf(out, " %8s", "-");
            else
                fprintf(out, " %7.2f%c", m2[k], m2[k] < 0 ? '!' : ' ');
        }
    }
    fputc('\n', out);
}

static void table_end(report *r)
{
    FILE *out = r->out;
    const config_system *cs = r->cs;
    if (r->neglected_f_s)
        fputs("F_s '-': not computed by this chain (the method neglects it)\n", out);
    /* each time column's origin (issue 24: a time says where it counts from) */
    fputs("times: t_Dt, t_o and t_T from release, t_f a duration from line stretch", out);
    static const char stretch[] = "_from_line_stretch", from_release[] = "_from_release";
    for (size_t k = 0; r->ch && k < chain_declared_count(r->ch); k++) {
        const chain_declared *d = chain_declared_at(r->ch, k);
        size_t n = strlen(d->name);
        if (d->dim != CHUTE_DIM_TIME)
            continue;
        const char *origin = "a duration";
        if (n > sizeof stretch - 1 && !strcmp(d->name + n - (sizeof stretch - 1), stretch))
            origin = "from line stretch";
        else if (n > sizeof from_release - 1 &&
                 !strcmp(d->name + n - (sizeof from_release - 1), from_release))
            origin = "from release";
        fputs(", ", out);
        text_fputs_clean(d->symbol, out);
        fprintf(out, " %s", origin);
    }
    fputc('\n', out);
    if (!isnan(cs->design_factor)) {
        fprintf(out, "MS: margin of safety of the weakest member given ([strength]) = strength / "
                     "(design factor %g x force) - 1; '!' marks a negative margin\n",
                cs->design_factor);
        if (r->margin_note)
            fprintf(out, "%s\n", r->margin_note);
        for (size_t i = 0; i < r->n_lines; i++) {
            text_fputs_clean(r->lines[i], out);
            fputc('\n', out);
        }
    } else {
        fputs("no [strength] section: margins of safety not computed\n", out);
    }
    fputc('\n', out);
}

/* ---- JSON ------------------------------------------------------------ */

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

static void json_begin(FILE *out, units_system us)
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

static void json_end(FILE *out)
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

/* in[0..n_in-1]: a sweep's varied keys, with their values */
static void json_system_begin(FILE *out, units_system us, const report_input *in, size_t n_in,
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
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH), *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    json_put(out, json_pack("{s:o, s:o, s:o, s:s, s:o}", "release_altitudes",
                            json_list(cs->release_altitudes_m, cs->n_altitudes, fl, ul),
                            isnan(cs->landing_elevation_m) ? "height_above_ground"
                                                           : "landing_zone_elevation",
                            json_qty((isnan(cs->landing_elevation_m) ? cs->height_above_ground_m
                                                                     : cs->landing_elevation_m) *
                                         fl,
                                     ul),
                            "speeds", json_list(cs->speeds_ms, cs->n_speeds, fv, uv), "combine",
                            cs->paired ? "paired" : "cross", "path_angle",
                            json_qty(cs->system.path_angle_rad *
                                         units_out_factor(us, CHUTE_DIM_ANGLE),
                                     units_out_symbol(us, CHUTE_DIM_ANGLE))));
    json_t *params = json_object();
    if (!isnan(cs->system.load_mass_kg))
        json_object_set_new(params, "load",
                            json_params(config_host_table("load"), &cs->system, 1, us));
    json_t *canopy = json_params(config_host_table("canopy"), cs, 1, us);
    json_object_set_new(canopy, "type", json_string(cs->canopy_module->id));
    json_object_set_new(params, "canopy", canopy);
    json_object_set_new(params, "lines",
                        json_params(config_host_table("lines"), cs, 1, us));
    if (cs->atmosphere_line != 0 || cs->temperature_offset_k != 0.0)
        json_object_set_new(params, "atmosphere",
                            json_pack("{s:o}", "temperature_offset",
                                      json_qty(cs->temperature_offset_k * units_out_temp_factor(us),
                                               units_out_temp_symbol(us))));
    if (!isnan(cs->design_factor)) {
        json_t *strength = json_params(config_host_table("strength"), cs, 1, us);
        for (size_t i = 0; i < cs->n_members; i++) {
            char key[96];
            snprintf(key, sizeof key, "%s_strength", cs->members[i].name);
            json_object_set_new(strength, key,
                                json_qty(cs->members[i].strength_n *
                                             units_out_factor(us, CHUTE_DIM_FORCE),
                                         units_out_symbol(us, CHUTE_DIM_FORCE)));
        }
        json_object_set_new(params, "strength", strength);
    }
    for (size_t i = 0; i < cs->n_stages; i++) {
        const chute_plugin *p = cs->stages[i].plugin;
        if (p->params[0].key)
            json_object_set_new(params, cs->stages[i].id,
                                json_params(p->params, cs->stages[i].config, p->hdr.minor, us));
    }
    fputs(",\n      \"parameters\": ", out);
    json_put(out, params);
    if (n_in) {
        /* a sweep's variant: the varied keys' values, in the output's units */
        json_t *v = json_object();
        for (size_t k = 0; k < n_in; k++)
            json_object_set_new(v, in[k].key,
                                json_qty(values[k] * input_factor(us, &in[k]),
                                         input_symbol(us, &in[k])));
        fputs(",\n      \"variant\": ", out);
        json_put(out, v);
    }
    fputs(",\n      \"cases\": [", out);
}

static void json_case(FILE *out, units_system us, const report_case *c, int first,
                      const report_extra *extras, size_t n_extras, int v0_input)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    const char *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    const chute_state *st = &c->st;
    int ok = c->status == CHUTE_OK;
    json_t *results = json_object();
    for (int k = 0; k < CHUTE_RESULT_COUNT; k++) {
        const builtin_result *b = builtin(k);
        json_object_set_new(results, b->name,
                            json_qty(have(st, b->bit,
                                          builtin_value(st, b) * units_out_factor(us, b->dim)),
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
    const margin_result *m = &c->margin;
    json_t *margins;
    if (!ok || !m->computed) {
        margins = json_null();
    } else {
        margins = json_pack("{s:f, s:o}", "design_factor", m->design_factor, "line_strength",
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
    }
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
    json_t *groups = n_extras ? json_object() : NULL;
    if (n_extras) {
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
    }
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

static void json_system_end(FILE *out)
{
    fputs("\n      ]\n    }", out);
}

/* ---- The streamed report --------------------------------------------- */

report *report_begin(FILE *out, FILE *warn, report_format fmt, units_system us,
                     const report_column *cols, size_t n_cols)
{
    return report_begin_inputs(out, warn, fmt, us, cols, n_cols, NULL, 0);
}

void report_variant(report *r, const double *values)
{
    r->input_values = values;
}

report *report_begin_inputs(FILE *out, FILE *warn, report_format fmt, units_system us,
                            const report_column *cols, size_t n_cols, const report_input *in,
                            size_t n_in)
{
    report *r = calloc(1, sizeof *r);
    if (!r)
        return NULL;
    if (fmt == REPORT_CSV)
        r->memo = calloc(ROW_MEMO_COLUMNS, sizeof *r->memo); /* none: every number formatted */
    if (n_in) {
        r->inputs = malloc(n_in * sizeof *r->inputs);
        if (!r->inputs) {
            free(r);
            return NULL;
        }
        memcpy(r->inputs, in, n_in * sizeof *r->inputs);
        r->n_inputs = n_in;
    }
    r->out = out;
    r->warn = warn;
    r->fmt = fmt;
    r->us = us;
    if (n_cols) {
        r->cols = malloc(n_cols * sizeof *r->cols);
        if (!r->cols) {
            free(r->inputs);
            free(r);
            return NULL;
        }
        memcpy(r->cols, cols, n_cols * sizeof *r->cols);
        r->n_cols = n_cols;
    }
    r->col_index = calloc(n_cols ? n_cols : 1, sizeof *r->col_index);
    if (!r->col_index) {
        free(r->cols);
        free(r->inputs);
        free(r);
        return NULL;
    }
    if (fmt == REPORT_JSON)
        json_begin(out, us); /* the CSV's header waits for report_set_extras: csv_begun */
    return r;
}

/* The CSV's header, once, before the first system (or at the end of a run
 * of none). */
static void csv_begun(report *r)
{
    if (r->fmt == REPORT_CSV && !r->header_done)
        csv_header(r);
    r->header_done = 1;
}

size_t report_columns_add(report_column **cols, size_t n, const chain *ch)
{
    for (size_t k = 0; ch && k < chain_declared_count(ch); k++) {
        const chain_declared *d = chain_declared_at(ch, k);
        int seen = 0;
        for (size_t i = 0; i < n && !seen; i++)
            seen = strcmp((*cols)[i].name, d->name) == 0 && (*cols)[i].dim == d->dim;
        if (seen)
            continue;
        report_column *more = realloc(*cols, (n + 1) * sizeof *more);
        if (!more)
            return n;
        *cols = more;
        snprintf(more[n].name, sizeof more[n].name, "%s", d->name);
        more[n].dim = d->dim;
        more[n].member = d->member != CHUTE_MEMBER_NONE;
        n++;
    }
    return n;
}

/* s as a CSV field, in a new string (NULL out of memory). */
static char *csv_field(const char *s, size_t *len)
{
    char *buf = NULL;
    FILE *f = open_memstream(&buf, len);
    if (!f)
        return NULL;
    csv_string(f, s);
    if (fclose(f) != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

void report_system_begin(report *r, const config_system *cs, const chain *ch)
{
    csv_begun(r);
    r->cs = cs;
    r->ch = ch;
    if (r->fmt == REPORT_CSV) {
        free(r->csv_name);
        free(r->csv_path);
        r->csv_name = csv_field(cs->name, &r->csv_name_len);
        r->csv_path = csv_field(cs->path, &r->csv_path_len);
        if (!r->csv_name)
            r->csv_name_len = 0;
        if (!r->csv_path)
            r->csv_path_len = 0;
        for (size_t k = 0; k < r->n_cols; k++)
            r->col_index[k] = declared_index(r, &r->cols[k]);
    }
    r->n_cases = 0;
    r->neglected_f_s = 0;
    r->warned = r->more = r->n_lines = 0;
    if (r->fmt == REPORT_TABLE)
        table_begin(r, cs);
    else if (r->fmt == REPORT_JSON)
        json_system_begin(r->out, r->us, r->inputs, r->n_inputs, r->input_values, cs, r->ch,
                          r->n_systems == 0);
}

/* The table's line of a case's extra quantities. */
static void table_extras(const report *r, const report_case *c)
{
    if (c->note) {
        fputs("          ", r->out);
        text_fputs_clean(c->note, r->out);
        fputc('\n', r->out);
    }
    if (!r->n_extras || !c->extra || c->status != CHUTE_OK)
        return;
    size_t shown = 0;
    for (size_t k = 0; k < r->n_extras; k++)
        shown += !r->extras[k].table_hide && !isnan(c->extra[k]);
    if (!shown)
        return;
    fputs("         ", r->out);
    int first = 1; /* the comma goes between the quantities given */
    for (size_t k = 0; k < r->n_extras; k++) {
        const report_extra *e = &r->extras[k];
        double v = c->extra[k];
        if (isnan(v) || e->table_hide)
            continue;
        const char *sep = first ? "" : ",";
        first = 0;
        if (e->yes_no)
            fprintf(r->out, "%s %s: %s", sep, e->name, v != 0.0 ? "yes" : "no");
        else if (e->labels)
            fprintf(r->out, "%s %s: %s", sep, e->name, e->labels[(size_t)v]);
        else
            fprintf(r->out, "%s %s %.4g%s%s", sep, e->name,
                    v * units_out_factor(r->us, e->dim), e->dim == CHUTE_DIM_NONE ? "" : " ",
                    units_out_symbol(r->us, e->dim));
    }
    fputc('\n', r->out);
}

void report_set_margin_note(report *r, const char *note)
{
    r->margin_note = note;
}

void report_set_v0_input(report *r)
{
    r->v0_input = 1;
}

int report_set_extras(report *r, const report_extra *extras, size_t n)
{
    free(r->extras);
    r->extras = n ? malloc(n * sizeof *extras) : NULL;
    if (n && !r->extras) {
        r->n_extras = 0;
        return -1;
    }
    if (n)
        memcpy(r->extras, extras, n * sizeof *extras);
    r->n_extras = n;
    return 0;
}

void report_case_row(report *r, const report_case *c)
{
    if (r->fmt == REPORT_TABLE) {
        table_row(r, c);
        table_extras(r, c);
    }
    else if (r->fmt == REPORT_CSV)
        csv_row(r, c);
    else
        json_case(r->out, r->us, c, r->n_cases == 0, r->extras, r->n_extras, r->v0_input);
    warn_margins(r, c);
    r->n_cases++;
}

void report_system_end(report *r)
{
    warn_end(r);
    if (r->fmt == REPORT_TABLE)
        table_end(r);
    else if (r->fmt == REPORT_JSON)
        json_system_end(r->out);
    r->n_systems++;
}

void report_end(report *r)
{
    if (!r)
        return;
    csv_begun(r);
    if (r->fmt == REPORT_JSON)
        json_end(r->out);
    free(r->cols);
    free(r->inputs);
    free(r->col_index);
    free(r->csv_name);
    free(r->csv_path);
    free(r->memo);
    free(r->extras);
    free(r);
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
    if (fmt == REPORT_JSON) {
        /* The run document, with this one case. */
        json_begin(out, us);
        json_system_begin(out, us, NULL, 0, NULL, cs, NULL, 1);
        json_case(out, us, c, 1, NULL, 0, 0);
        json_system_end(out);
        json_end(out);
        return;
    }
    size_t n_events = 0;
    const chute_event *events = c->events ? c->events : c->ch ? chain_events(c->ch, &n_events) : NULL;
    if (c->events)
        n_events = c->n_events;
    if (fmt == REPORT_CSV) {
        fprintf(out, "system,event,t_from_release_s,v_load_%s,v_canopy_%s,force_%s\n",
                suffix(us, CHUTE_DIM_SPEED), suffix(us, CHUTE_DIM_SPEED),
                suffix(us, CHUTE_DIM_FORCE));
        for (size_t i = 0; i < n_events; i++) {
            const chute_event *e = &events[i];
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
    text_fputs_clean(cs->name, out);
    fputs(" (", out);
    text_fputs_clean(cs->path, out);
    fprintf(out, ")\ncase %s, landing zone %.0f %s\n\n", name,
            c->landing_altitude_m * units_out_factor(us, CHUTE_DIM_LENGTH),
            units_out_symbol(us, CHUTE_DIM_LENGTH));
    char hl[24], hc[24], hf[24];
    snprintf(hl, sizeof hl, "V load %s", uv);
    snprintf(hc, sizeof hc, "V canopy %s", uv);
    snprintf(hf, sizeof hf, "force %s", uf);
    fprintf(out, "%9s  %-50s %14s %16s %12s\n", "t s", "event", hl, hc, hf);
    for (size_t i = 0; i < n_events; i++) {
        const chute_event *e = &events[i];
        char what[CHAIN_EVENT_NAME];
        snprintf(what, sizeof what, "%s", e->what);
        text_sanitize(what, 0);
        fprintf(out, "%9.3f  %-50s", e->t_s, what);
        cell_or_dash(out, e->v_load_ms * fv, 14, 1);
        cell_or_dash(out, e->v_canopy_ms * fv, 16, 1);
        cell_or_dash(out, e->force_n * ff, 12, 0);
        fputc('\n', out);
    }
    if (c->status != CHUTE_OK) {
        fputs("error: ", out);
        text_fputs_clean(c->error, out);
        fputc('\n', out);
    }
    fputs("t: seconds from release; '-': not modelled by the method at that instant\n", out);
}

/* ---- gnuplot ------------------------------------------------------------- */

/* gnuplot substitutes backquotes (a shell command) and @macros, and reads
 * backslash escapes, inside double-quoted strings; a single-quoted string is
 * taken literally.  Its own escape for a quote, two quotes, fails when two
 * such pairs follow each other (gnuplot 5.4 ends the string there), and a
 * line break cannot stand in one at all; so each quote and line break is
 * joined in as a double-quoted string of that one character, "'" or "\n",
 * with gnuplot's string concatenation '.': 'it'."'".'s'.  Other control
 * characters never reach here (system files are checked); they are
 * replaced, to be safe.  Terminals are noenhanced, so _ ^ @ & { } print as
 * themselves. */
void report_gnuplot_string(FILE *out, const char *s)
{
    fputc('\'', out);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '\'')
            fputs("'.\"'\".'", out);
        else if (ch == '\n')
            fputs("'.\"\\n\".'", out);
        else if (ch < 0x20 || ch == 0x7F)
            fputc('?', out);
        else
            fputc(ch, out);
    }
    fputc('\'', out);
}

/* A chart's canvas: its size in pixels and its font, whose size follows the
 * canvas's width (an em of a 62nd of it, 16 to 22 px: 12 pt on 1000 px),
 * so that the chart shown at any width reads as one of 1000 px does.
 * pngcairo reads a font's size in points (4/3 px each), svg in pixels: the
 * same em on either.  The canvas grows by the legend's rows below the chart
 * and the lines above it, so that the plot area keeps its size; its
 * terminal is written last (gp_emit_terminal), when those are known. */
typedef struct gp_canvas {
    int png, w, h;      /* h: before the legend's rows and the lines above */
    double em;          /* px */
    double hchar, vchar; /* gnuplot's character width and line height, px */
    int font;           /* the terminal's font size: pt (png) or px (svg) */
    int small;          /* the small labels' (the pairs' altitudes, the events) */
    int key;            /* GP_KEY_BELOW or GP_KEY_ABOVE */
    int key_rows, key_cols; /* the legend's rows and columns (below the chart) */
    int bottom_lines;   /* the margin below the chart, in lines */
    int title_lines;    /* the title's lines (gp_title) */
    double extra_lines; /* lines above the chart beyond the title's first */
} gp_canvas;

enum { GP_KEY_BELOW, GP_KEY_ABOVE };

static gp_canvas gp_canvas_of(int png, int w, int h, int key)
{
    double em = w / 62.0;
    em = em < 16.0 ? 16.0 : em > 22.0 ? 22.0 : em;
    /* gnuplot's own character cell (GPVAL_TERM_HCHAR, _VCHAR of 5.4) */
    gp_canvas cv = {.png = png, .w = w, .h = h, .em = em, .hchar = (png ? 0.64 : 0.72) * em,
                    .vchar = (png ? 1.2 : 1.55) * em, .key = key, .bottom_lines = 4,
                    .title_lines = 1};
    cv.font = (int)lround(png ? 0.75 * em : em);
    cv.small = (int)lround(0.8 * cv.font);
    return cv;
}

/* The characters (not bytes) of a UTF-8 text. */
static size_t gp_chars(const char *s)
{
    size_t n = 0;
    for (; *s; s++)
        n += ((unsigned char)*s & 0xC0) != 0x80;
    return n;
}

/* The width in pixels of a text of n characters, as gnuplot estimates it. */
static double gp_text_px(const gp_canvas *cv, size_t n)
{
    return cv->hchar * (double)n;
}

/* The width of the chart's plot area, px (the canvas less the margins of
 * the y axis' tics and label). */
static double gp_plot_px(const gp_canvas *cv)
{
    return cv->w - 12.0 * cv->hchar;
}

/* The legend below the chart: `entries` entries, the longest `longest`
 * characters, in as many columns as the plot's width holds (a column: the
 * text, the sample and the gaps, a little wider than gnuplot's own: it
 * is given these columns as its most, and so makes these rows). */
static void gp_key_below(gp_canvas *cv, size_t entries, size_t longest)
{
    double col = gp_text_px(cv, longest + 8);
    int cols = (int)((cv->w - 4.0 * cv->hchar) / col);
    cols = cols < 1 ? 1 : cols;
    cv->key_cols = cols;
    cv->key_rows = (int)((entries + (size_t)cols - 1) / (size_t)cols);
    cv->bottom_lines = 5 + cv->key_rows;
}

/* The terminal of the chart and its legend: below the chart (the canvas
 * taller by its rows and the bottom margin deeper: the legend at the
 * canvas's foot, under the x axis' label), or above each panel (the panels
 * of a multiplot, under the title): off the data and off the title either
 * way.  The lines above the chart make the canvas taller too. */
static void gp_emit_terminal(FILE *out, const gp_canvas *cv)
{
    int h = cv->h + (int)lround(cv->vchar * ((double)cv->bottom_lines - 4.0 + cv->extra_lines));
    /* No `set output`: the chart goes to gnuplot's standard output, which
     * the host reads; gnuplot is given no file name at all. */
    fprintf(out, "set terminal %s size %d,%d font 'DejaVu Sans,%d' noenhanced\n",
            cv->png ? "pngcairo" : "svg", cv->w, h, cv->font);
    fputs("set grid\n", out);
    if (cv->key == GP_KEY_ABOVE)
        fputs("set key outside top center horizontal box noopaque\n", out);
    else
        fprintf(out, "set key at screen 0.5, screen %.4f center bottom horizontal box "
                     "noopaque maxcols %d\nset bmargin %d\n",
                0.4 * cv->vchar / h, cv->key_cols > 0 ? cv->key_cols : 1, cv->bottom_lines);
}

static void gp_set(FILE *out, const char *what, const char *text)
{
    fprintf(out, "set %s ", what);
    report_gnuplot_string(out, text);
    fputc('\n', out);
}

/* The x axis' label: `text`, then `more` (a text that starts with "; ") on
 * the same line where it fits under the chart, on a second line where it
 * does not (the bottom margin a line deeper). */
static void gp_xlabel(FILE *out, gp_canvas *cv, const char *text, const char *more)
{
    char line[480]; /* text (a label under 400) and more (under 80) */
    if (gp_text_px(cv, gp_chars(text) + gp_chars(more)) > gp_plot_px(cv)) {
        snprintf(line, sizeof line, "%s\n%s", text, more + strspn(more, "; "));
        cv->bottom_lines++;
    } else {
        snprintf(line, sizeof line, "%s%s", text, more);
    }
    gp_set(out, "xlabel", line);
}

/* A title that starts with the system's name: the name joined whole (it may
 * be as long as a line of the file) to the rest, and then `more` (NULL, or
 * a text that starts with a space) on the same line where the line fits
 * over the chart, on a second line of its own where it does not: a title
 * never runs off the canvas where it can be helped. */
static void gp_title(FILE *out, gp_canvas *cv, const char *name, const char *rest,
                     const char *more)
{
    fputs("set title ", out);
    report_gnuplot_string(out, name);
    fputc('.', out);
    report_gnuplot_string(out, rest);
    if (more && *more) {
        size_t n = gp_chars(name) + gp_chars(rest) + gp_chars(more);
        fputc('.', out);
        if (gp_text_px(cv, n) > gp_plot_px(cv)) {
            char line[400];
            snprintf(line, sizeof line, "\n%s", more + (*more == ' '));
            report_gnuplot_string(out, line);
            cv->title_lines = 2;
            cv->extra_lines += 1.0;
        } else {
            report_gnuplot_string(out, more);
        }
    }
    fputc('\n', out);
}

/* The charts' styles, readable in greyscale and by colour-blind readers:
 * the Okabe-Ito colours, each curve with its own dash pattern and point
 * shape as well (F_o solid-ish and filled points, F_s dotted and open). */
static const char *const gp_colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                         "#E69F00", "#56B4E9", "#000000"};
static const char *const gp_dash_fo[] = {"1", "(16,5)", "(16,4,4,4)", "(8,4,2,4,2,4)",
                                         "(24,6)"};
static const char *const gp_dash_fs[] = {"(4,4)", "(2,3)", "(6,3,1,3)", "(1,2)", "(10,3,1,3,1,3)"};
static const int gp_point_fo[] = {7, 5, 9, 11, 13};
static const int gp_point_fs[] = {6, 4, 8, 10, 12};
#define GP_N(a) (sizeof a / sizeof a[0])

/* A reference force (a strength, or a strength over the design factor). */
typedef struct gp_ref {
    double value; /* in the output's units */
    int dashed;
    char text[200];
} gp_ref;

/* The y range [0, top], top 15 % above the largest of the data (so that the
 * data fill the chart), and the references: each inside the range a
 * labelled line across it; each above it, and each whose label finds no
 * free place by its line, a label in the margin above the chart (with an
 * arrow up for those above), the value said, under the title (the top
 * margin and the canvas made for the title's lines and these).  A line's
 * label goes just above it at the left, where the forces are low; where
 * another reference's line would strike it or another label is there, at
 * the right, then just below the line (left, right).  No data: gnuplot's
 * own range. */
static void gp_range_and_refs(FILE *out, gp_canvas *cv, double ymax, const gp_ref *refs,
                              size_t n)
{
    double top = ymax > 0.0 && isfinite(ymax) ? 1.15 * ymax : NAN;
    if (isnan(top))
        fputs("set yrange [0:*]\n", out);
    else
        fprintf(out, "set yrange [0:%.6g]\n", top);
    /* a label's height in the data's units: the plot area's height (the
     * canvas grows by the lines above and below it, the plot keeps it) */
    double plot_h = cv->h - cv->vchar * 9.0;
    double band = isnan(top) || !(plot_h > 0.0) ? 0.0 : 1.5 * cv->em / plot_h * top;
    double plot_w = gp_plot_px(cv);
    enum { MAX_REFS = 64 };
    /* where each goes: -1 none, 0..3 by its line (left above, right above,
     * left below, right below), 4 in the margin above the chart */
    int where[MAX_REFS];
    struct { double lo, hi, px; int right; } placed[MAX_REFS];
    size_t n_placed = 0, n_margin = 0;
    n = n > MAX_REFS ? MAX_REFS : n;
    for (size_t i = 0; i < n; i++) {
        const gp_ref *r = &refs[i];
        where[i] = -1;
        if (!(r->value > 0.0))
            continue;
        if (!isnan(top) && r->value > top) {
            where[i] = 4;
            n_margin++;
            continue;
        }
        double px = gp_text_px(cv, gp_chars(r->text));
        for (int c = 0; c < 4 && where[i] < 0; c++) {
            int right = c & 1, below = c >= 2;
            double lo = below ? r->value - band : r->value, hi = below ? r->value : r->value + band;
            int clash = below && lo < 0.0; /* below the axis */
            for (size_t j = 0; j < n && !clash; j++)
                clash = j != i && refs[j].value > lo && refs[j].value < hi;
            for (size_t j = 0; j < n_placed && !clash; j++)
                clash = placed[j].lo < hi && lo < placed[j].hi &&
                        (placed[j].right == right || placed[j].px + px > plot_w - 2.0 * cv->em);
            if (!clash) {
                where[i] = c;
                placed[n_placed].lo = lo;
                placed[n_placed].hi = hi;
                placed[n_placed].px = px;
                placed[n_placed++].right = right;
            }
        }
        if (where[i] < 0) { /* no free place: said above the chart */
            where[i] = band > 0.0 ? 4 : 0;
            n_margin += band > 0.0;
        }
    }
    if (n_margin) { /* the title at the top, then a line per reference above the chart */
        fprintf(out, "set tmargin %.1f\nset title offset 0,%.1f\n",
                3.0 + (double)cv->title_lines + 1.3 * (double)n_margin, 1.3 * (double)n_margin);
        cv->extra_lines += 1.3 * (double)n_margin;
    }
    size_t above = 0;
    for (size_t i = 0; i < n; i++) {
        const gp_ref *r = &refs[i];
        if (where[i] < 0)
            continue;
        if (where[i] < 4 || r->value <= top)
            fprintf(out, "set arrow from graph 0, first %.8g to graph 1, first %.8g nohead front "
                         "lw %s lc rgb '#000000' dt %s\n",
                    r->value, r->value, r->dashed ? "1.5" : "2", r->dashed ? "(8,4)" : "1");
        if (where[i] < 4) {
            int right = where[i] & 1, below = where[i] >= 2;
            fputs("set label ", out);
            report_gnuplot_string(out, r->text);
            fprintf(out, " at graph %s, first %.8g offset 0,%s %s front\n",
                    right ? "0.99" : "0.01", r->value, below ? "-0.8" : "0.7",
                    right ? "right" : "left");
        } else {
            /* in the margin over the chart: with an arrow up where it is
             * above the chart, said to be a line in it where it is not */
            char text[260];
            if (r->value > top)
                snprintf(text, sizeof text, "\xe2\x86\x91 %s (above the chart)", r->text);
            else
                snprintf(text, sizeof text, "\xe2\x80\x94 %s (a line in the chart)", r->text);
            fputs("set label ", out);
            report_gnuplot_string(out, text);
            fprintf(out, " at graph 0, graph 1 offset 0,%.1f left front\n",
                    1.0 + 1.3 * (double)(n_margin - 1 - above++));
        }
    }
}

/* The strength references of a system: Z P' and Z P' / design factor, the
 * risers' and the extraction line's strengths where given, into refs (at
 * most 4), named with the system where several are drawn. */
static size_t gp_strength_refs(const config_system *cs, units_system us, int named, gp_ref *refs)
{
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    double strength = cs->system.line_count * cs->system.line_strength_n * ff;
    char who[120] = "";
    if (named)
        snprintf(who, sizeof who, "%.100s: ", cs->name);
    size_t n = 0;
    refs[n] = (gp_ref){.value = strength};
    snprintf(refs[n++].text, sizeof refs[0].text, "%sline strength Z P' = %.0f %s", who, strength,
             uf);
    if (!isnan(cs->design_factor)) {
        refs[n] = (gp_ref){.value = strength / cs->design_factor, .dashed = 1};
        snprintf(refs[n++].text, sizeof refs[0].text, "%sZ P' / design factor %g = %.0f %s", who,
                 cs->design_factor, strength / cs->design_factor, uf);
    }
    /* the other members the margins are taken on, where the file gives them */
    const double members[2] = {cs->riser_strength_n, cs->extraction_line_strength_n};
    static const char *const names[2] = {"riser strength", "extraction line strength"};
    for (int m = 0; m < 2; m++)
        if (members[m] > 0.0 && isfinite(members[m])) {
            refs[n] = (gp_ref){.value = members[m] * ff};
            snprintf(refs[n++].text, sizeof refs[0].text, "%s%s = %.0f %s", who, names[m],
                     members[m] * ff, uf);
        }
    return n;
}

/* One curve's style: colour, dash and point by its index k. */
static void gp_style(FILE *out, size_t k, int fs, int points)
{
    const char *c = gp_colours[k % GP_N(gp_colours)];
    if (points)
        fprintf(out, "pt %d ps 1.3 lc rgb '%s'", fs ? gp_point_fs[k % GP_N(gp_point_fs)]
                                                   : gp_point_fo[k % GP_N(gp_point_fo)], c);
    else
        fprintf(out, "lw %s lc rgb '%s' dt %s", fs ? "1.5" : "2.5", c,
                fs ? gp_dash_fs[k % GP_N(gp_dash_fs)] : gp_dash_fo[k % GP_N(gp_dash_fo)]);
}

static void gp_key_entry(FILE *out, size_t k, int fs, int points_only, const char *title)
{
    int pt = fs ? gp_point_fs[k % GP_N(gp_point_fs)] : gp_point_fo[k % GP_N(gp_point_fo)];
    fputs(", keyentry with ", out);
    if (points_only) {
        fprintf(out, "points pt %d ps 1.3 lc rgb '%s'", pt, gp_colours[k % GP_N(gp_colours)]);
    } else {
        fputs("linespoints ", out);
        gp_style(out, k, fs, 0);
        fprintf(out, " pt %d ps 1.3", pt);
    }
    fputs(" title ", out);
    report_gnuplot_string(out, title);
}

void report_gnuplot_forces(FILE *out, int png, units_system us, const report_series *series,
                           size_t n_series)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    double f0 = us == UNITS_SI ? 1.0 : units_knots_per_ms();
    const char *u0 = us == UNITS_SI ? "m/s" : "kt";
    /* the legend's entries: beside a chart of one system, below one of several */
    /* each system's F_s where any of its points has one */
    int fs_of[64] = {0};
    int curves = 0;
    for (size_t si = 0; si < n_series; si++) {
        const report_series *sr = &series[si];
        curves |= sr->curve != NULL;
        for (size_t k = 0; sr->curve && k < sr->n_alt * sr->n_speed; k++)
            fs_of[si % 64] |= !isnan(sr->curve[k].f_s_n);
        for (size_t k = 0; k < sr->n_cases; k++)
            fs_of[si % 64] |= !isnan(sr->cases[k].f_s_n);
    }
    size_t entries = 0, longest = 0;
    for (size_t si = 0; si < n_series; si++) {
        entries += (size_t)(1 + fs_of[si % 64]) * (series[si].curve ? series[si].n_alt : 1);
        /* "F_o, NAME, 20000 ft" (the name cut at 120 bytes), "F_o, the file's pairs" */
        size_t name = n_series > 1 ? gp_chars(series[si].cs->name) : 0;
        size_t len = 5 + (name > 120 ? 120 : name) + 2 + (series[si].curve ? 9 : 16) +
                     (n_series > 1 ? 0 : strlen("release at "));
        longest = len > longest ? len : longest;
    }
    /* the legend below the chart, in as many columns as the width holds:
     * the chart keeps the canvas's width, its axis' label too */
    int w = n_series == 1 ? 1100 : 1200;
    gp_canvas cv = gp_canvas_of(png, w, 700, GP_KEY_BELOW);
    gp_key_below(&cv, entries, longest);
    char text[400];
    if (n_series == 1)
        gp_title(out, &cv, series[0].cs->name, ": opening and snatch forces", NULL);
    else {
        snprintf(text, sizeof text, "opening and snatch forces of %zu systems", n_series);
        gp_set(out, "title", text);
    }
    snprintf(text, sizeof text, "launch speed V_o (%s, true airspeed)", u0);
    gp_xlabel(out, &cv, text,
              curves ? "; lines: the method between the cases, points: the file's cases"
                     : "; points: the file's cases");
    snprintf(text, sizeof text, "force (%s)", uf);
    gp_set(out, "ylabel", text);
    /* The data: per system, one block per release altitude of the curves
     * (speed, F_o, F_s; NaN a gap) and one of the file's cases (speed,
     * F_o, F_s, altitude). */
    double ymax = 0.0, xmin = INFINITY, xmax = -INFINITY;
    for (size_t si = 0; si < n_series; si++) {
        const report_series *sr = &series[si];
        for (size_t a = 0; sr->curve && a < sr->n_alt; a++) {
            fprintf(out, "$s%zua%zu << EOD\n", si, a);
            for (size_t k = 0; k < sr->n_speed; k++) {
                const report_point *p = &sr->curve[a * sr->n_speed + k];
                ymax = fmax(ymax, fmax(isnan(p->f_o_n) ? 0.0 : p->f_o_n * ff,
                                       isnan(p->f_s_n) ? 0.0 : p->f_s_n * ff));
                fprintf(out, "%.8g %.8g %.8g\n", p->v0_ms * f0, p->f_o_n * ff, p->f_s_n * ff);
            }
            fputs("EOD\n", out);
        }
        for (size_t a = 0; a < (sr->curve ? sr->n_alt : 1); a++) {
            fprintf(out, "$s%zuc%zu << EOD\n", si, a);
            for (size_t k = 0; k < sr->n_cases; k++) {
                const report_point *p = &sr->cases[k];
                if (sr->curve && p->release_altitude_m != sr->curve[a * sr->n_speed].release_altitude_m)
                    continue;
                ymax = fmax(ymax, fmax(isnan(p->f_o_n) ? 0.0 : p->f_o_n * ff,
                                       isnan(p->f_s_n) ? 0.0 : p->f_s_n * ff));
                fprintf(out, "%.8g %.8g %.8g %.0f\n", p->v0_ms * f0, p->f_o_n * ff,
                        p->f_s_n * ff, p->release_altitude_m * fl);
                if (isfinite(p->v0_ms)) {
                    xmin = fmin(xmin, p->v0_ms * f0);
                    xmax = fmax(xmax, p->v0_ms * f0);
                }
            }
            fputs("EOD\n", out);
        }
    }
    /* The references: each system's, the same values once. */
    gp_ref refs[4 * 8];
    size_t n_refs = 0;
    for (size_t si = 0; si < n_series && n_refs + 4 <= GP_N(refs); si++) {
        gp_ref mine[4];
        size_t m = gp_strength_refs(series[si].cs, us, n_series > 1, mine);
        for (size_t k = 0; k < m; k++) {
            int dup = 0;
            for (size_t j = 0; j < n_refs; j++)
                dup |= fabs(refs[j].value - mine[k].value) <= 1e-9 * mine[k].value;
            if (!dup)
                refs[n_refs++] = mine[k];
        }
    }
    gp_range_and_refs(out, &cv, ymax, refs, n_refs);
    if (xmin == xmax) /* one speed: a range around it (gnuplot's own would be empty) */
        fprintf(out, "set xrange [%.8g:%.8g]\n", 0.9 * xmin, 1.1 * xmax);
    else if (!curves) /* pairs only: room at the sides for the labels of the outer points */
        fputs("set offsets graph 0.04, graph 0.04, 0, 0\n", out);
    gp_emit_terminal(out, &cv);
    fputs("plot ", out);
    int first = 1;
    size_t k = 0; /* the curve's index: its style */
    for (size_t si = 0; si < n_series; si++) {
        const report_series *sr = &series[si];
        char who[160] = "";
        if (n_series > 1)
            snprintf(who, sizeof who, "%.120s, ", sr->cs->name);
        if (!sr->curve) {
            /* a paired file: its pairs only, each labelled with its altitude */
            for (int fs = 0; fs <= fs_of[si % 64]; fs++) {
                fprintf(out, "%s$s%zuc0 using 1:%d with points ", first ? "" : ", ", si, 2 + fs);
                first = 0;
                gp_style(out, k, fs, 1);
                fputs(" notitle", out);
                fprintf(out, ", $s%zuc0 using 1:%d:(sprintf('%%.0f %s', $4)) with labels offset "
                             "char 0,1 font ',%d' notitle", si, 2 + fs, ul, cv.small);
                snprintf(text, sizeof text, "%s, %sthe file's pairs", fs ? "F_s" : "F_o", who);
                gp_key_entry(out, k, fs, 1, text);
            }
            k++;
            continue;
        }
        for (size_t a = 0; a < sr->n_alt; a++, k++) {
            double alt = sr->curve[a * sr->n_speed].release_altitude_m * fl;
            for (int fs = 0; fs <= fs_of[si % 64]; fs++) {
                fprintf(out, "%s$s%zua%zu using 1:%d with lines ", first ? "" : ", ", si, a,
                        2 + fs);
                first = 0;
                gp_style(out, k, fs, 0);
                fputs(" notitle", out);
                fprintf(out, ", $s%zuc%zu using 1:%d with points ", si, a, 2 + fs);
                gp_style(out, k, fs, 1);
                fputs(" notitle", out);
                snprintf(text, sizeof text, "%s, %s%.0f %s", fs ? "F_s" : "F_o",
                         n_series > 1 ? who : "release at ", alt, ul);
                gp_key_entry(out, k, fs, 0, text);
            }
        }
    }
    fputs("\n", out);
}

void report_gnuplot_sweep(FILE *out, int png, units_system us, const config_system *cs,
                          const char *x_label, const double *x, size_t n_x, const double *f_o,
                          const double *f_s, const char *const *titles, size_t n_curves)
{
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    int any_fs = 0;
    for (size_t k = 0; k < n_curves * n_x; k++)
        any_fs |= !isnan(f_s[k]);
    size_t longest = 0;
    for (size_t c = 0; c < n_curves; c++)
        longest = 5 + gp_chars(titles[c]) > longest ? 5 + gp_chars(titles[c]) : longest;
    gp_canvas cv = gp_canvas_of(png, 1000, 700, GP_KEY_BELOW);
    gp_key_below(&cv, n_curves * (size_t)(1 + any_fs), longest);
    char text[200];
    gp_title(out, &cv, cs->name, ": opening and snatch forces against a varied key", NULL);
    gp_set(out, "xlabel", x_label);
    snprintf(text, sizeof text, "force (%s)", uf);
    gp_set(out, "ylabel", text);
    double ymax = 0.0;
    for (size_t c = 0; c < n_curves; c++) {
        fprintf(out, "$curve%zu << EOD\n", c);
        for (size_t k = 0; k < n_x; k++) {
            double fo = f_o[c * n_x + k], fs = f_s[c * n_x + k];
            ymax = fmax(ymax, fmax(isnan(fo) ? 0.0 : fo * ff, isnan(fs) ? 0.0 : fs * ff));
            fprintf(out, "%.8g %.8g %.8g\n", x[k], fo * ff, fs * ff);
        }
        fputs("EOD\n", out);
    }
    /* the strengths as references, as the forces chart has them (the
     * nominal system's: a varied key may change them) */
    gp_ref refs[4];
    size_t n_refs = gp_strength_refs(cs, us, 0, refs);
    for (size_t i = 0; i < n_refs; i++) {
        size_t len = strlen(refs[i].text);
        snprintf(refs[i].text + len, sizeof refs[i].text - len, " (nominal)");
    }
    gp_range_and_refs(out, &cv, ymax, refs, n_refs);
    gp_emit_terminal(out, &cv);
    fputs("plot ", out);
    for (size_t c = 0; c < n_curves; c++) {
        for (int fs = 0; fs <= any_fs; fs++) {
            fprintf(out, "%s$curve%zu using 1:%d with linespoints ", c || fs ? ", " : "", c, 2 + fs);
            gp_style(out, c, fs, 0);
            fprintf(out, " pt %d ps 1.3 title ",
                    fs ? gp_point_fs[c % GP_N(gp_point_fs)] : gp_point_fo[c % GP_N(gp_point_fo)]);
            report_gnuplot_string(out, fs ? "F_s, " : "F_o, ");
            fputc('.', out);
            report_gnuplot_string(out, titles[c]);
        }
    }
    fputs("\n", out);
}

void report_gnuplot_opening(FILE *out, int png, const config_system *cs,
                            const report_opening_point *p, size_t n, report_ck_curves curves)
{
    static const char *const titles[CHUTE_OPENING_METHOD_COUNT_] = {
        "haak (Eqn 4: x K)", "infinite_mass (M1: C_x)", "pflanz (M2: C_x X_1)",
        "ludtke (M3)", "momentum_impulse (M4)"};
    const double j = cs->canopy.growth_exponent.value, cx = cs->canopy.cx.value;
    double lo = INFINITY, hi = 0.0;
    for (size_t i = 0; i < n; i++)
        if (p[i].a > 0.0) {
            lo = p[i].a < lo ? p[i].a : lo;
            hi = p[i].a > hi ? p[i].a : hi;
        }
    if (!(hi > 0.0))
        lo = 0.01, hi = 100.0;
    lo = fmax(lo / 10.0, 1e-3);
    hi = fmin(fmax(hi * 10.0, 100.0), 1e3); /* on to where the methods meet C_x */
    /* the legend's entries: the curves, then each method's cases */
    size_t entries = isnan(cx) ? 0 : isnan(j) ? 1 : 3;
    for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++) {
        int any = 0;
        for (size_t i = 0; i < n; i++)
            any |= !isnan(p[i].ck[m]);
        entries += (size_t)any;
    }
    gp_canvas cv = gp_canvas_of(png, 1000, 700, GP_KEY_BELOW);
    gp_key_below(&cv, entries, strlen("momentum_impulse (M4), the file's cases"));
    char text[200];
    snprintf(text, sizeof text, " (canopy type %s, j = %g, C_x = %g)", cs->canopy.id, j, cx);
    gp_title(out, &cv, cs->name, ": opening-shock factor by method", text);
    gp_set(out, "xlabel", "Pflanz's ballistic parameter A = 2 m / (rho (C_D S)_0 V_s t_f)");
    gp_set(out, "ylabel", "C_k = F_o / (q_s (C_D S)_0)");
    double top = isnan(cx) ? 0.0 : cx;
    for (size_t i = 0; i < n; i++)
        for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++)
            top = p[i].ck[m] > top ? p[i].ck[m] : top;
    fprintf(out, "set logscale x\nset xrange [%.8g:%.8g]\nset yrange [0:%.8g]\n", lo, hi,
            top > 0.0 ? 1.15 * top : 1.0); /* the key below the chart: the data fill it */
    /* The curves of the closed forms for the type's constants (where given). */
    enum { CURVE = 200 };
    fputs("$curves << EOD\n", out);
    for (int k = 0; k <= CURVE; k++) {
        double a = lo * pow(hi / lo, (double)k / CURVE), ck[3];
        curves(j, cx, a, ck);
        fprintf(out, "%.8g %.8g %.8g %.8g\n", a, ck[0], ck[1], ck[2]);
    }
    fputs("EOD\n$cases << EOD\n", out);
    for (size_t i = 0; i < n; i++) {
        fprintf(out, "%.8g", p[i].a);
        for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++)
            fprintf(out, " %.8g", p[i].ck[m]);
        fputc('\n', out);
    }
    fputs("EOD\n", out);
    gp_emit_terminal(out, &cv);
    fputs("plot ", out);
    int first = 1;
    for (int m = 1; m <= 3 && !isnan(cx); m++) {
        if (m > 1 && isnan(j))
            break;
        fprintf(out, "%s$curves using 1:%d with lines lw 2 lc %d title ", first ? "" : ", ",
                m + 1, m + 1);
        snprintf(text, sizeof text, "%s", titles[m]);
        report_gnuplot_string(out, text);
        first = 0;
    }
    for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++) {
        int any = 0;
        for (size_t i = 0; i < n; i++)
            any |= !isnan(p[i].ck[m]);
        if (!any)
            continue;
        fprintf(out, "%s$cases using 1:%d with points pt %d ps 1.5 lc %d title ", first ? "" : ", ",
                m + 2, m + 4, m + 1);
        snprintf(text, sizeof text, "%s, the file's cases", titles[m]);
        report_gnuplot_string(out, text);
        first = 0;
    }
    fputs("\n", out);
}

/* The terminal, title and axes of a chart of the speeds of load and canopy
 * against time for case c (`how`: "", or "simulated, "). */
static gp_canvas gp_speeds_chart(FILE *out, int png, units_system us, const config_system *cs,
                                 const report_case *c, const char *how)
{
    gp_canvas cv = gp_canvas_of(png, 1000, 700, GP_KEY_BELOW);
    gp_key_below(&cv, 2, strlen("load (primary body), at the events the method models"));
    char name[96], text[200];
    report_case_name(name, sizeof name, us, c);
    snprintf(text, sizeof text, ", %scase %s", how, name);
    gp_title(out, &cv, cs->name, ": speeds of load and canopy", text);
    gp_set(out, "xlabel", "time since release (s)");
    snprintf(text, sizeof text, "speed (%s)", units_out_symbol(us, CHUTE_DIM_SPEED));
    gp_set(out, "ylabel", text);
    fputs("set yrange [0:*]\n", out);
    return cv;
}

void report_gnuplot_timeline(FILE *out, int png, units_system us, const config_system *cs,
                             const report_case *c)
{
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    gp_canvas cv = gp_speeds_chart(out, png, us, cs, c, "");
    /* The events where the method gives the speeds; a marker at each. */
    fputs("$events << EOD\n", out);
    size_t n_events = 0;
    const chute_event *events = c->events ? c->events : c->ch ? chain_events(c->ch, &n_events) : NULL;
    if (c->events)
        n_events = c->n_events;
    for (size_t i = 0; i < n_events; i++) {
        const chute_event *e = &events[i];
        fprintf(out, "%.8g %.8g %.8g\n", e->t_s, e->v_load_ms * fv, e->v_canopy_ms * fv);
    }
    fputs("EOD\nset datafile missing 'NaN'\n", out);
    /* points only: between two events the closed form models nothing (the
     * descent's speed is not a straight line from full open to touchdown):
     * plot --timeline --simulate draws the history */
    gp_emit_terminal(out, &cv);
    fputs("plot $events using 1:2 with points pt 7 ps 1.2 title 'load (primary body), at "
          "the events the method models', "
          "$events using 1:3 with points pt 5 ps 1.2 title 'pack and canopy'\n", out);
}

void report_gnuplot_history(FILE *out, int png, units_system us, const config_system *cs,
                            const report_case *c, const char *rows)
{
    double fv = units_out_factor(us, CHUTE_DIM_SPEED), ff = units_out_factor(us, CHUTE_DIM_FORCE);
    /* two panels on one time axis: the line tension above, with each event
     * named where it falls and the tension's peaks marked; the speeds of
     * load and canopy below */
    gp_canvas cv = gp_canvas_of(png, 1100, 900, GP_KEY_ABOVE);
    gp_emit_terminal(out, &cv);
    fputs("$history << EOD\n", out);
    /* The history's rows are numbers; anything else (none is written) would
     * be gnuplot's to read, so only a number's characters pass. */
    for (const char *p = rows; *p; p++)
        fputc(*p == ',' ? ' ' : strchr("0123456789.eE+-\n", *p) ? *p : '?', out);
    /* the stage's events (speeds given) and the tension's peaks (a force
     * alone), apart */
    fputs("EOD\n$events << EOD\n", out);
    for (size_t i = 0; c->events && i < c->n_events; i++)
        if (isfinite(c->events[i].v_load_ms))
            fprintf(out, "%.8g %.8g %.8g\n", c->events[i].t_s, c->events[i].v_load_ms * fv,
                    c->events[i].v_canopy_ms * fv);
    fputs("EOD\n$peaks << EOD\n", out);
    for (size_t i = 0; c->events && i < c->n_events; i++)
        if (!isfinite(c->events[i].v_load_ms) && isfinite(c->events[i].force_n))
            fprintf(out, "%.8g %.8g\n", c->events[i].t_s, c->events[i].force_n * ff);
    fputs("EOD\nset datafile missing 'NaN'\n", out);
    /* the time axis to the opening (and a little after): the descent that
     * follows is steady, and its end is said in the axis' label */
    double t_end = 0.0, t_open = (c->st.have & CHUTE_HAVE_T_O) ? c->st.t_o_s : NAN;
    for (size_t i = 0; c->events && i < c->n_events; i++)
        if (isfinite(c->events[i].t_s) && c->events[i].t_s > t_end)
            t_end = c->events[i].t_s;
    double t_max = isfinite(t_open) ? t_open + fmax(2.0, 0.5 * t_open) : t_end;
    if (!(t_max < t_end))
        t_max = t_end;
    char name[96], text[200];
    report_case_name(name, sizeof name, us, c);
    fputs("set multiplot layout 2,1 title ", out);
    report_gnuplot_string(out, cs->name);
    fputc('.', out);
    snprintf(text, sizeof text, ": simulated, case %s", name);
    report_gnuplot_string(out, text);
    fprintf(out, " font ',%d'\n", (int)lround(1.15 * cv.font));
    /* the tension: each event a dotted line with its name (the first 40,
     * where there are more), the peaks (force, no speeds) as points */
    if (t_max < t_end)
        snprintf(text, sizeof text, "time since release (s); to the ground at %.1f s", t_end);
    else
        snprintf(text, sizeof text, "time since release (s)");
    gp_set(out, "xlabel", text);
    fprintf(out, "set xrange [0:%.8g]\n", t_max > 0.0 ? t_max : 1.0);
    snprintf(text, sizeof text, "line tension (%s)", units_out_symbol(us, CHUTE_DIM_FORCE));
    gp_set(out, "ylabel", text);
    fputs("set yrange [0:*]\nset offsets 0, 0, graph 0.6, 0\n", out);
    /* named: the stages' events and the peaks that are F_s, F_o or f_max
     * (the others are points alone), within the axis */
    for (size_t i = 0; c->events && i < c->n_events && i < 60; i++) {
        const chute_event *e = &c->events[i];
        const char *w = e->what ? e->what : "";
        int named = isfinite(e->v_load_ms) || strstr(w, "F_s") || strstr(w, "F_o") ||
                    strstr(w, "f_max");
        if (!isfinite(e->t_s) || !named || e->t_s > t_max)
            continue;
        fprintf(out, "set arrow %zu from first %.8g, graph 0 to first %.8g, graph 1 nohead dt 3 "
                     "lc rgb '#999999'\n",
                i + 1, e->t_s, e->t_s);
        fprintf(out, "set label %zu ", i + 1);
        report_gnuplot_string(out, e->what ? e->what : "");
        fprintf(out, " at first %.8g, graph 0.99 rotate by 90 right font ',%d' front\n", e->t_s,
                (int)lround(0.65 * cv.font));
    }
    fputs("plot $history using 1:8 with lines lw 2 lc rgb '#0072B2' title 'line tension', "
          "$peaks using 1:2 with points pt 7 ps 1.3 lc rgb '#D55E00' "
          "title 'its peaks (F_s, F_o, f_max among them)'\n",
          out);
    fputs("unset arrow\nunset label\nset offsets 0, 0, 0, 0\n", out);
    snprintf(text, sizeof text, "speed (%s)", units_out_symbol(us, CHUTE_DIM_SPEED));
    gp_set(out, "ylabel", text);
    fputs("set yrange [0:*]\n", out);
    fputs("plot $history using 1:4 with lines lw 2 title 'load (primary body)', "
          "$history using 1:7 with lines lw 2 dt 2 title 'pack and canopy', "
          "$events using 1:2 with points pt 7 title 'events'\n", out);
    fputs("unset multiplot\n", out);
}
