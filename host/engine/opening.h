/* The closed forms of the opening-shock factor that a chart draws as
 * curves (docs/opening-loads.md): C_k = F_o / (q_s (C_D S)_0) at Pflanz's
 * ballistic parameter A for a canopy's growth exponent j and C_x. */
#ifndef CHUTEPERF_OPENING_H
#define CHUTEPERF_OPENING_H

/* ck[0]: infinite mass, C_x (Knacke 1991, Sec. 5); ck[1]: Pflanz's C_x
 * X_1(j, A) (Pflanz 1942, Knacke 1991 Fig. 5-53); ck[2]: Ludtke's, with
 * over-inflation (Ludtke 1986).  NaN where j or C_x is not given. */
void opening_ck_closed_forms(double j, double cx, double a, double ck[3]);

#endif
