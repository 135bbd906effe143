#include "margin.h"

#include <math.h>

const char *margin_member_name(int member)
{
    static const char *const names[MARGIN_MEMBERS] = {"suspension lines", "risers",
                                                      "extraction line"};
    return member >= 0 && member < MARGIN_MEMBERS ? names[member] : "?";
}

static double ms(double strength, double factor, double load)
{
    return isnan(strength) || !(load > 0) ? NAN : strength / (factor * load) - 1.0;
}

void margin_compute(const config_system *cs, const chute_state *st, margin_result *m)
{
    m->computed = !isnan(cs->design_factor);
    m->design_factor = cs->design_factor;
    m->strength_n[MARGIN_LINES] = cs->system.line_count * cs->system.line_strength_n;
    m->strength_n[MARGIN_RISERS] = cs->riser_strength_n;
    m->strength_n[MARGIN_EXTRACTION_LINE] = cs->extraction_line_strength_n;
    m->min_f_s = m->min_f_o = NAN;
    m->negative = 0;
    double f_s = st->have & CHUTE_HAVE_F_S ? st->f_s_n : NAN;
    double f_o = st->have & CHUTE_HAVE_F_O ? st->f_o_n : NAN;
    for (int k = 0; k < MARGIN_MEMBERS; k++) {
        m->on_f_s[k] = m->computed ? ms(m->strength_n[k], m->design_factor, f_s) : NAN;
        m->on_f_o[k] = m->computed ? ms(m->strength_n[k], m->design_factor, f_o) : NAN;
        if (!isnan(m->on_f_s[k]) && !(m->on_f_s[k] >= m->min_f_s))
            m->min_f_s = m->on_f_s[k];
        if (!isnan(m->on_f_o[k]) && !(m->on_f_o[k] >= m->min_f_o))
            m->min_f_o = m->on_f_o[k];
        m->negative |= m->on_f_s[k] < 0 || m->on_f_o[k] < 0;
    }
}
