#include "report.h"

#include <math.h>
#include <string.h>

#define KNOT_MS (1852.0 / 3600.0)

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
    if (us == UNITS_SI)
        fputs("system,release_altitude_m,landing_altitude_m,v0_ms,v_s_ms,v_e_ms,t_dt_s,t_f_s,"
              "t_o_s,t_t_s,f_s_n,f_o_n,x,file,error\n", out);
    else
        fputs("system,release_altitude_ft,landing_altitude_ft,v0_fts,v_s_fts,v_e_fts,t_dt_s,"
              "t_f_s,t_o_s,t_t_s,f_s_lbf,f_o_lbf,x,file,error\n", out);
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
        csv_value(out, st, CHUTE_HAVE_F_O, st->x_factor, 1.0);
        fputc(',', out);
        csv_string(out, cs->path);
        fputc(',', out);
        if (c->status != CHUTE_OK)
            csv_string(out, c->error);
        fputc('\n', out);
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
            fprintf(out, "%9s %10s %10s %8s %8s %8s %8s %9s %9s\n", h[0], h[1], h[2], "t_Dt s",
                    "t_f s", "t_o s", "t_T s", h[3], h[4]);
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
        fputc('\n', out);
    }
    int neglected = 0;
    for (size_t i = 0; i < n; i++)
        neglected |= cases[i].status == CHUTE_OK && !(cases[i].st.have & CHUTE_HAVE_F_S);
    if (neglected)
        fputs("F_s '-': not computed by this chain (the method neglects it)\n", out);
    fputc('\n', out);
}
