/* The case conditions are read-only to stages by type: built with
 * -DWRITE_CONDITIONS this must not compile (tests/abi/conditions.sh); built
 * without, it must. */
#include <chuteperf/plugin.h>

double read_conditions(chute_state *st);

double read_conditions(chute_state *st)
{
#ifdef WRITE_CONDITIONS
    st->v0_ms = 1.0;
#endif
    st->t_s = 0.5; /* the kinematics are the stage's */
    return st->release_altitude_m + st->landing_altitude_m + st->v0_ms + st->rho_kgm3;
}
