#include "output/sim_history.h"

#include "output/numfmt.h"

void sim_history_header(FILE *out, units_system us)
{
    if (us == UNITS_SI)
        fputs("t_from_release_s,x_load_m,z_load_m,v_load_ms,x_canopy_m,z_canopy_m,v_canopy_ms,tension_n,"
              "drag_area_m2,q_pa,vx_load_ms,vz_load_ms,vx_canopy_ms,vz_canopy_ms\n", out);
    else
        fputs("t_from_release_s,x_load_ft,z_load_ft,v_load_fts,x_canopy_ft,z_canopy_ft,v_canopy_fts,"
              "tension_lbf,drag_area_ft2,q_psf,vx_load_fts,vz_load_fts,vx_canopy_fts,"
              "vz_canopy_fts\n", out);
}

void sim_history_row(void *ctx, const double row[SIM_HISTORY_COLUMNS])
{
    const sim_history_csv *h = ctx;
    double fl = units_out_factor(h->us, CHUTE_DIM_LENGTH);
    double fv = units_out_factor(h->us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(h->us, CHUTE_DIM_FORCE);
    double fa = units_out_factor(h->us, CHUTE_DIM_AREA);
    /* t, then x, z, v of the load and the canopy, tension, drag area, q,
     * and the two bodies' vx, vz */
    double v[SIM_HISTORY_COLUMNS] = {row[0],      row[1] * fl, row[2] * fl,      row[3] * fv,
                                     row[4] * fl, row[5] * fl, row[6] * fv,      row[7] * ff,
                                     row[8] * fa, row[9] * ff / fa, row[10] * fv, row[11] * fv,
                                     row[12] * fv, row[13] * fv};
    char buf[NUMFMT_G10_SIZE];
    for (int k = 0; k < SIM_HISTORY_COLUMNS; k++) {
        numfmt_g10(buf, v[k]);
        fputs(buf, h->f);
        fputc(k == SIM_HISTORY_COLUMNS - 1 ? '\n' : ',', h->f);
    }
}
