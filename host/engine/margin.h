/* Structural margins: the snatch and opening forces of a case against the
 * strength of the suspension lines (Z P'), and of the risers and the
 * extraction line where the system file gives them, and each load a stage
 * declares (chute_result_decl.member) against its member's strength:
 *     MS = strength / (design factor x load) - 1. */
#ifndef CHUTEPERF_MARGIN_H
#define CHUTEPERF_MARGIN_H

#include "engine/chain.h"
#include "chuteperf/plugin.h"
#include "system/config.h"

enum { MARGIN_LINES = 0, MARGIN_RISERS = 1, MARGIN_EXTRACTION_LINE = 2, MARGIN_MEMBERS = 3 };

typedef struct margin_result {
    int computed;                    /* the file has a [strength] section */
    double design_factor;
    double strength_n[MARGIN_MEMBERS]; /* NaN where not given */
    double on_f_s[MARGIN_MEMBERS];   /* MS against F_s, NaN where not computed */
    double on_f_o[MARGIN_MEMBERS];   /* MS against F_o */
    /* The declared results, by index below chain_declared_count (the rest
     * are not written): the strength of the member a load is on (NaN where
     * none, or not given) and its margin (NaN where none). */
    double declared_strength_n[CHAIN_MAX_DECLARED];
    double on_declared[CHAIN_MAX_DECLARED];
    double min_f_s, min_f_o;         /* smallest over the members, NaN if none */
    double min_declared;             /* smallest over the declared loads, NaN if none */
    int negative;                    /* some margin is below zero */
} margin_result;

/* Margins of one computed case of the chain ch (its declared values). */
void margin_compute(const config_system *cs, const chain *ch, const chute_state *st,
                    margin_result *m);

/* The margins of a simulated case: those of F_o taken against f_max_n, the
 * largest line tension of the whole deployment, where it is the larger
 * (NaN: F_o's). */
void margin_compute_peak(const config_system *cs, const chain *ch, const chute_state *st,
                         double f_max_n, margin_result *m);

/* "suspension lines", "risers", "extraction line" */
const char *margin_member_name(int member);

/* The strength of the member a declared result is a load on, NaN if none. */
double margin_declared_strength(const config_system *cs, const chain_declared *d);

#endif
