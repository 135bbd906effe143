/* Formatting computed cases: an aligned table grouped by release altitude,
 * like the report's, or CSV.  Stages never print; only this module does. */
#ifndef CHUTEPERF_REPORT_H
#define CHUTEPERF_REPORT_H

#include "chuteperf/plugin.h"
#include "config.h"
#include "margin.h"
#include "units.h"

#include <stdio.h>

typedef enum report_format { REPORT_TABLE = 0, REPORT_CSV = 1, REPORT_JSON = 2 } report_format;

typedef struct report_case {
    double release_altitude_m;
    double landing_altitude_m;
    double v0_ms;
    int status;       /* CHUTE_OK or the failing status */
    char error[512];  /* why the case failed */
    chute_state st;
    margin_result margin; /* of a computed case */
} report_case;

/* CSV: one header line per run, then one row per case. */
void report_csv_header(FILE *out, units_system us);
void report_csv_rows(FILE *out, units_system us, const config_system *cs,
                     const report_case *cases, size_t n);

/* JSON: one document per run, self-describing: begin, one call per system
 * (the system's name, file, chain, every parameter as resolved, the cases
 * with their units), end. */
void report_json_begin(FILE *out, units_system us);
void report_json_system(FILE *out, units_system us, const config_system *cs,
                        const report_case *cases, size_t n, int first);
void report_json_end(FILE *out);

/* Warnings for the cases whose margins are negative, one line each,
 * "warning: FILE: case ...: F_o ... x 1.5 exceeds the suspension lines'
 * strength ... (MS -0.12)". */
void report_margin_warnings(FILE *out, const char *prefix, units_system us,
                            const config_system *cs, const report_case *cases, size_t n);

/* The events of one case: table (or CSV, or JSON). */
void report_timeline(FILE *out, report_format fmt, units_system us, const config_system *cs,
                     const report_case *c);

/* gnuplot scripts writing `path` (SVG, or PNG when png): the forces of the
 * cases (n_alt blocks of n_speed speeds) against launch speed, one curve
 * per release altitude, with the lines' strength as a reference; or the
 * speeds of load and canopy at the events of one case against time. */
void report_gnuplot_forces(FILE *out, int png, const char *path, units_system us,
                           const config_system *cs, const report_case *cases, size_t n_alt,
                           size_t n_speed);
void report_gnuplot_timeline(FILE *out, int png, const char *path, units_system us,
                             const config_system *cs, const report_case *c);

/* Table: a title per system, a block per release altitude. */
void report_table(FILE *out, units_system us, const config_system *cs,
                  const report_case *cases, size_t n);

/* "6500 ft, 60 kt" (imperial) or "1981.2 m, 30.9 m/s" (SI): names a case. */
void report_case_name(char *buf, size_t len, units_system us, const report_case *c);

#endif
