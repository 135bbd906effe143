#include "output/report.h"
#include "output/report_json.h"

#include "output/numfmt.h"
#include "base/text.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The lines of one case's warnings: up to two forces on each member, and
 * the declared loads. */
enum {
    WARN_LINE = 320,
    WARN_LINES = REPORT_MAX_WARNED * (2 * MARGIN_MEMBERS + CHAIN_MAX_DECLARED)
};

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

static int input_has_unit(const report_input *in)
{
    return in->temperature || in->angle || in->dim != CHUTE_DIM_NONE;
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
        const builtin_result *b = report_builtin(k);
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
        const builtin_result *b = report_builtin(k);
        row_num(&w, st->have & b->bit
                        ? report_builtin_value(st, b) * units_out_factor(r->us, b->dim)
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
        row_num(&w, r->input_values[k] * report_input_factor(r->us, &r->inputs[k]));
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
                r->input_values[k] * report_input_factor(r->us, in),
                input_has_unit(in) ? " " : "", report_input_symbol(r->us, in));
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
            const builtin_result *b = report_builtin(k);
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
        const builtin_result *b = report_builtin(k);
        int width, prec;
        cell_format(b, b->dim, &width, &prec);
        table_cell(out, st->have & b->bit,
                   report_builtin_value(st, b) * units_out_factor(us, b->dim), width, prec);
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
        report_json_begin(out, us); /* the CSV's header waits for report_set_extras: csv_begun */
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
        report_json_system_begin(r->out, r->us, r->inputs, r->n_inputs, r->input_values, cs,
                                 r->ch, r->n_systems == 0);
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
        report_json_case(r->out, r->us, c, r->n_cases == 0, r->extras, r->n_extras, r->v0_input);
    warn_margins(r, c);
    r->n_cases++;
}

void report_system_end(report *r)
{
    warn_end(r);
    if (r->fmt == REPORT_TABLE)
        table_end(r);
    else if (r->fmt == REPORT_JSON)
        report_json_system_end(r->out);
    r->n_systems++;
}

void report_end(report *r)
{
    if (!r)
        return;
    csv_begun(r);
    if (r->fmt == REPORT_JSON)
        report_json_end(r->out);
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
        report_json_begin(out, us);
        report_json_system_begin(out, us, NULL, 0, NULL, cs, NULL, 1);
        report_json_case(out, us, c, 1, NULL, 0, 0);
        report_json_system_end(out);
        report_json_end(out);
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
