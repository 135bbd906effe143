/* The values the report's writers share (report_values.h): the built-in
 * results' table, a varied key's unit, a case's launch speed as used. */
#include "output/report_values.h"

#include <math.h>

/* ---- The results, from the table of plugin.h ------------------------- */

static const builtin_result builtin_table[CHUTE_RESULT_COUNT] = {
#define X(id, name, symbol, dim, field, column, help) \
    {#name, symbol, dim, offsetof(chute_state, field), CHUTE_HAVE_##id, column},
    CHUTE_RESULTS(X)
#undef X
};

/* The built-in results in the report's order (V_s, V_e, t_Dt, ...). */
const builtin_result *report_builtin(int column)
{
    static const builtin_result *const by_column[CHUTE_RESULT_COUNT] = {
#define X(id, name, symbol, dim, field, column, help) [column] = &builtin_table[CHUTE_RESULT_##id],
        CHUTE_RESULTS(X)
#undef X
    };
    return column >= 0 && column < CHUTE_RESULT_COUNT ? by_column[column] : NULL;
}

double report_builtin_value(const chute_state *st, const builtin_result *b)
{
    return *(const double *)((const char *)st + b->offset);
}

/* A varied key's value in the output's units: a temperature difference in
 * K, an angle in degrees (either system), else its dimension's unit. */
double report_input_factor(units_system us, const report_input *in)
{
    return in->temperature ? units_out_temp_factor(us)
           : in->angle     ? 180.0 / 3.14159265358979323846
                           : units_out_factor(us, in->dim);
}

const char *report_input_symbol(units_system us, const report_input *in)
{
    return in->temperature ? units_out_temp_symbol(us)
           : in->angle     ? "deg"
                           : units_out_symbol(us, in->dim);
}

double report_case_v0(const report_case *c)
{
    /* a stage's own launch speed (ABI 1.5), where one replaced the case's */
    return c->st.v0_used_ms > 0.0 && isfinite(c->st.v0_used_ms) ? c->st.v0_used_ms : c->v0_ms;
}
