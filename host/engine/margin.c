#include "engine/margin.h"

#include <math.h>
#include <string.h>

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

double margin_declared_strength(const config_system *cs, const chain_declared *d)
{
    switch (d->member) {
    case CHUTE_MEMBER_LINES:
        return cs->system.line_count * cs->system.line_strength_n;
    case CHUTE_MEMBER_RISERS:
        return cs->riser_strength_n;
    case CHUTE_MEMBER_OTHER:
        for (size_t i = 0; i < cs->n_members; i++)
            if (strcmp(cs->members[i].name, d->member_name) == 0)
                return cs->members[i].strength_n;
        return NAN;
    default:
        return NAN;
    }
}

/* The smaller of two margins, NaN counting as none. */
static double lower(double a, double b)
{
    return isnan(b) || b >= a ? a : b;
}

void margin_compute(const config_system *cs, const chain *ch, const chute_state *st,
                    margin_result *m)
{
    m->computed = !isnan(cs->design_factor);
    m->design_factor = cs->design_factor;
    m->strength_n[MARGIN_LINES] = cs->system.line_count * cs->system.line_strength_n;
    m->strength_n[MARGIN_RISERS] = cs->riser_strength_n;
    m->strength_n[MARGIN_EXTRACTION_LINE] = cs->extraction_line_strength_n;
    m->min_f_s = m->min_f_o = m->min_declared = NAN;
    m->negative = 0;
    double f_s = st->have & CHUTE_HAVE_F_S ? st->f_s_n : NAN;
    double f_o = st->have & CHUTE_HAVE_F_O ? st->f_o_n : NAN;
    for (int k = 0; k < MARGIN_MEMBERS; k++) {
        m->on_f_s[k] = m->computed ? ms(m->strength_n[k], m->design_factor, f_s) : NAN;
        m->on_f_o[k] = m->computed ? ms(m->strength_n[k], m->design_factor, f_o) : NAN;
        m->min_f_s = isnan(m->min_f_s) ? m->on_f_s[k] : lower(m->min_f_s, m->on_f_s[k]);
        m->min_f_o = isnan(m->min_f_o) ? m->on_f_o[k] : lower(m->min_f_o, m->on_f_o[k]);
        m->negative |= m->on_f_s[k] < 0 || m->on_f_o[k] < 0;
    }
    uint64_t have = 0;
    const double *values = ch ? chain_declared_values(ch, &have) : NULL;
    size_t n = ch ? chain_declared_count(ch) : 0;
    for (size_t k = 0; k < n; k++) { /* the declared results' entries only */
        m->declared_strength_n[k] = margin_declared_strength(cs, chain_declared_at(ch, k));
        double load = have & ((uint64_t)1 << k) ? values[k] : NAN;
        m->on_declared[k] =
            m->computed ? ms(m->declared_strength_n[k], m->design_factor, load) : NAN;
        m->min_declared = isnan(m->min_declared) ? m->on_declared[k]
                                                 : lower(m->min_declared, m->on_declared[k]);
        m->negative |= m->on_declared[k] < 0;
    }
}

void margin_compute_peak(const config_system *cs, const chain *ch, const chute_state *st,
                         double f_max_n, margin_result *m)
{
    chute_state peak;
    memcpy(&peak, st, sizeof peak);
    if ((peak.have & CHUTE_HAVE_F_O) && f_max_n > peak.f_o_n)
        peak.f_o_n = f_max_n;
    margin_compute(cs, ch, &peak, m);
}
