/* Where the report's closed forms stop holding: the indicators of their
 * assumptions for one computed case, and which of them lie outside the
 * range where the simulation agrees with the closed form
 * (docs/simulation.md, "Where the closed form holds").  The closed forms
 * (Haak 1966, Sections II-XI) fly the deployment and the filling along a
 * horizontal path with no gravity (Eqns 2, 3, 4, 9-11; Eqn 1 alone keeps
 * the static line's fall) and let the canopy decelerate the load:
 *   - the Froude number Fr = V_s^2 / (g sqrt((C_D S)_0)) measures the
 *     canopy's drag against the system's weight at line stretch (Knacke
 *     1991, 5.5; docs/opening-methods.md): below VALIDITY_MIN_FROUDE gravity,
 *     which the filling equations leave out, sets the opening;
 *   - the speed gravity adds over the deployment and the filling, t =
 *     t_Dt + t_f, along the path of angle theta below the horizontal:
 *     |sqrt(1 + 2 x sin(theta) + x^2) - 1| with x = g t / V_s (a free fall
 *     ends on a vertical path: theta = 90 degrees; a climbing path, theta
 *     below zero, loses speed as a diving one gains it), above
 *     VALIDITY_MAX_GRAVITY;
 *   - F_o below the suspended weight W (load and parachute): a canopy that
 *     opens holds at least the weight, so a smaller F_o is outside the
 *     method.
 * A case whose primary body is the aircraft (an extraction chute's own
 * deployment) is held at V_o: gravity does not slow or speed it, and the
 * first two do not apply. */
#ifndef CHUTEPERF_VALIDITY_H
#define CHUTEPERF_VALIDITY_H

#include "engine/chain.h"
#include "system/config.h"

#define VALIDITY_MIN_FROUDE 15.0
#define VALIDITY_MAX_GRAVITY 0.4

enum { VALIDITY_FROUDE = 1u, VALIDITY_GRAVITY = 2u, VALIDITY_WEIGHT = 4u, VALIDITY_REASONS = 8 };

typedef struct validity {
    double froude;          /* V_s^2 / (g sqrt((C_D S)_0)), NaN where not computed */
    double gravity_change;  /* the relative speed change above, NaN where not computed */
    double f_o_over_weight; /* F_o / W, NaN where no load or no F_o */
    double path_angle_rad;  /* the path's angle the gravity term took */
    unsigned reasons;       /* VALIDITY_* bits of the indicators out of range */
    int assessed;           /* 0: the case has none of V_s, t_f (nothing to say) */
} validity;

/* The indicators of a computed case of cs (chain ch, its state st). */
void validity_assess(const config_system *cs, const chain *ch, const chute_state *st,
                     validity *v);

/* The reasons' ids, by the bits (0: "", 1: "low_froude", 2: "gravity",
 * 3: "low_froude+gravity", ...): the CSV's closed_form_reason. */
extern const char *const validity_reason_ids[VALIDITY_REASONS + 1];

/* What is out of range, in words, into buf ("the Froude number 9.5 is
 * below 15; gravity changes the speed by 76 %, above 40 %, during the
 * deployment and the filling"). */
void validity_describe(const validity *v, char *buf, size_t len);

/* The closed form's own fall to full open (m): at least what the load
 * descends by t_o, as its quantities bound it, or NaN where the case has no
 * t_o (or the aircraft holds the primary body):
 *   - along the path of angle theta: sin(theta) (V_s t_Dt + V_e (t_o -
 *     t_Dt)), the load no slower than V_s during the deployment (Eqn 2
 *     slows it to V_s) and no slower than its rate of descent V_e (Eqn 6)
 *     during the filling;
 *   - across a horizontal path: the fall gravity gives a body whose vertical
 *     speed grows at g up to V_e and no further: g t_o^2 / 2 while
 *     g t_o < V_e, else V_e^2 / (2 g) + V_e (t_o - V_e / g);
 * whichever is the more.  Both count the load slower than it flies, so the
 * estimate errs toward an opening above the ground; the simulation gives
 * the altitude lost (simulate, run --ground-check). */
double validity_fall_to_open(const config_system *cs, const chain *ch, const chute_state *st);

/* 0 when the canopy is open, by validity_fall_to_open, before the load
 * reaches the landing zone; -1 with the reason in err ("the canopy is not
 * open before the load reaches the ground: ..."). */
int validity_check_ground(const config_system *cs, const chain *ch, const chute_state *st,
                          char *err, size_t errlen);

#endif
