#!/bin/sh
# Writes docs/simulation.md: for every shipped system (conf/systems/,
# conf/examples/), `run` (the closed forms) against `simulate` (the time
# domain) at each of the file's cases, each quantity's difference, and the
# discussion of where the closed form holds.  The test simulation_doc fails
# when the file is stale.
#
#   sh scripts/simulation_doc.sh build/chuteperf . docs/simulation.md
set -eu
exe=$1
root=$2
out=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset CHUTEPERF_PLUGIN_PATH || true

# csv_rows FILE: the CSV without its first field (a name may hold commas)
csv_rows() { sed -E 's/^("([^"]|"")*"|[^,]*),//' "$1"; }

# The tables first (and each case's altitude loss), then the page with the
# range of the losses in its discussion.
: >"$work/loss.$$"
{
for f in "$root"/conf/systems/*.ini "$root"/conf/examples/*.ini; do
    rel=${f#"$root"/}
    name=$(sed -n 's/^name = //p' "$f" | head -1)
    printf '## %s\n\n`%s`\n\n' "$name" "$rel"
    if ! "$exe" simulate "$f" --format csv >"$work/sim.csv" 2>"$work/err"; then
        echo "simulation_doc: $rel: simulate failed: $(head -1 "$work/err")" >&2
        exit 1
    fi
    "$exe" run "$f" --format csv >"$work/run.csv" 2>/dev/null || true
    csv_rows "$work/run.csv" >"$work/run.rows"
    csv_rows "$work/sim.csv" >"$work/sim.rows"
    paste -d'|' "$work/run.rows" "$work/sim.rows" | awk -F'|' -v lossfile="$work/loss.$$" -v name="$name" '
        function cell(r, s,    d) {
            if (r == "" && s == "") return "-"
            if (r == "") return "- / " sprintf("%.4g", s)
            if (s == "") return sprintf("%.4g", r) " / -"
            d = (r != 0) ? 100 * (s - r) / r : 0
            return sprintf("%.4g / %.4g (%+.1f %%)", r, s, d)
        }
        NR == 1 {
            n = split($1, h, ",")
            for (i = 1; i <= n; i++) idx[h[i]] = i
            m = split($2, hs, ",")
            for (i = 1; i <= m; i++) sidx[hs[i]] = i
            print "| case | V_s ft/s | t_Dt s | t_f s | t_o s | F_s lbf | F_o lbf | f_max lbf (cause) | V_e ft/s | t_T s | altitude lost to full open, ft | opens above ground | closed form valid |"
            print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
            next
        }
        {
            split($1, r, ","); ns = split($2, s, ",")
            rel = r[idx["release_altitude_ft"]]; v0 = r[idx["v0_fts"]]
            line = sprintf("| %s ft, %.4g kt |", rel, v0 / 1.6878098571)
            k = split("v_s_fts t_dt_s t_f_s t_o_s f_s_lbf f_o_lbf", q, " ")
            for (j = 1; j <= k; j++)
                line = line " " cell(r[idx[q[j]]], s[sidx[q[j]]]) " |"
            fm = s[sidx["f_max_lbf"]]
            line = line " " (fm == "" ? "-" : sprintf("%.4g (%s)", fm, s[sidx["f_max_cause"]])) " |"
            k = split("v_e_fts t_t_s", q, " ")
            for (j = 1; j <= k; j++)
                line = line " " cell(r[idx[q[j]]], s[sidx[q[j]]]) " |"
            loss = s[sidx["altitude_loss_ft"]]
            valid = r[idx["closed_form_valid"]]
            why = r[idx["closed_form_reason"]]
            line = line " " (loss == "" ? "-" : sprintf("%.4g", loss)) " | " s[sidx["opens_above_ground"]] " | " (valid == "" ? "-" : valid) (why == "" ? "" : " (" why ")") " |"
            print line
            if (loss != "" && loss > 0) printf "%s|%s\n", loss, name >>lossfile
        }'
    printf '\n'
done
} >"$work/tables"
# the range of the altitude losses above zero, with the systems
loss=$(sort -t'|' -g -k1,1 "$work/loss.$$" | awk -F'|' 'NR == 1 { lo = $1; lon = $2 } { hi = $1; hin = $2 }
    END { printf "from %.3g ft (the %s) to %.4g ft (the %s)", lo, lon, hi, hin }')
# the enclosed air's effect on F_o: each shipped case with and without it
: >"$work/air"
for f in "$root"/conf/systems/*.ini "$root"/conf/examples/*.ini; do
    name=$(sed -n 's/^name = //p' "$f" | head -1)
    "$exe" simulate "$f" --format csv >"$work/a.csv" 2>/dev/null || continue
    "$exe" simulate "$f" --format csv --set canopy.added_mass_coefficient=0 >"$work/b.csv" 2>/dev/null || continue
    csv_rows "$work/a.csv" >"$work/a.rows"
    csv_rows "$work/b.csv" >"$work/b.rows"
    paste -d'|' "$work/a.rows" "$work/b.rows" | awk -F'|' -v name="$name" '
        NR == 1 { n = split($1, h, ","); for (i = 1; i <= n; i++) if (h[i] == "f_o_lbf") c = i; next }
        { split($1, a, ","); split($2, b, ",")
          if (c && a[c] != "" && b[c] != "" && a[c] != b[c]) printf "%.6f|%s\n", 100 * (a[c] - b[c]) / b[c], name }' >>"$work/air"
done
air=$(sort -t'|' -g -k1,1 "$work/air" | awk -F'|' 'NR == 1 { lo = $1; lon = $2 } { hi = $1; hin = $2 }
    END { printf "from %+.1f %% (the %s) to %+.1f %% (the %s)", lo, lon, hi, hin }')
# the one-body model with rigid lines against the simulation (the test
# simulate_rigid_lines, built beside the program)
rigid=$(dirname "$exe")/tests/test_rigid_lines
if [ ! -x "$rigid" ]; then
    echo "simulation_doc: $rigid is not built" >&2
    exit 1
fi
"$rigid" "$(cd "$(dirname "$exe")" && pwd)/plugins" "$root" >"$work/rigid.out" || {
    echo "simulation_doc: $rigid failed: $(grep FAIL "$work/rigid.out" | head -3)" >&2
    exit 1
}
grep -v '^test_rigid_lines:' "$work/rigid.out" |
    sed 's|^conf/|- `conf/|; s|\.ini: |.ini`: |; s|^T-10 at|- the T-10 at|' >"$work/rigid"
{
cat <<'HEAD' | sed "s|@LOSS@|$loss|; s|@AIR@|$air|" | awk -v f="$work/rigid" '/^@RIGID@$/ { while ((getline l < f) > 0) print l; next } { print }'
# The closed forms against the simulation

Generated by `sh scripts/simulation_doc.sh build/chuteperf . docs/simulation.md`
(the test `simulation_doc` fails when this file is stale). For every shipped system,
each case of its file is computed by `chuteperf run` (Haak's closed forms) and by
`chuteperf simulate` (the two bodies integrated in the vertical plane), and each
quantity is printed as closed form / simulation and the simulation's difference in
per cent.

## Running simulate

`chuteperf simulate FILE` integrates the two bodies of the method, the load
and the pack that becomes the canopy, in the vertical plane, through every
stage of the chain (GSL's adaptive Runge-Kutta-Prince-Dormand (8, 9) stepper;
each event located by bisection to 1e-6 s). It adds what the report's
closed forms leave out: gravity throughout; the standard atmosphere at each
body's altitude; the path angle at release (`[conditions] path_angle`,
degrees below the horizontal, default 0, `--set conditions.path_angle='90 deg'`
for a vertical deployment); the lines and risers as a spring that pulls only
when stretched and a damper whose snatch of two free bodies loses the
hysteresis of the lines' material (`[lines] material = nylon | polyester |
kevlar | dyneema | custom`, nylon by default; the materials' figures are the
project's estimates, and simulate says so; or `[lines] hysteresis` or
`damping_ratio` from a test of your lines); the canopy's drag area growing
from the pack's on the clock of the distance it has flown (`[canopy]
growth_by = time`: the time always); the air the canopy encloses (k_a and
D_p/D_o are the canopy type's, `describe canopy:TYPE`; a slotted type gives
no k_a, and simulate says so; `[canopy] added_mass_coefficient` and
`projected_diameter_ratio` replace them); after full open, the lines settle
before the canopy and the load fly on as one body. Each model, its source and
its checks are under [The model](#the-model) below. `run` never integrates:
it stays the report's method.

```
chuteperf simulate conf/systems/t10.ini --altitude 6500ft --speed 120kt
chuteperf simulate conf/examples/cargo-low-altitude.ini --format csv
chuteperf simulate conf/examples/rocket-apogee.ini --history rocket.csv
```

The stages keep their meaning:
- the static line holds the canopy at the aircraft until the line is out;
- a free fall starts straight down at its terminal speed (whatever the path
  angle: the fall has turned the path vertical by the time the ripcord is
  pulled);
- a pilot chute fills with the pack on the load;
- `line_deployment` lets the pack fly off on its own drag;
- an extraction chute's own deployment (`extraction`, `role =
  extraction_chute`) flies behind the aircraft, which is held at V_o as the
  closed form's J_b = 0 has it: the bag extends the extraction line under its
  drag and weight, and from the taut line's far end (held at the aircraft's
  velocity) the lines pay out; the load columns of the history are the
  aircraft's, and the altitude loss is the aircraft's (0 on a level path). A
  descent after it is refused case by case: nothing descends under an
  extraction chute. With `role = platform` the platform leaves the ramp at time
  0 with the bag and the open extraction chute apart from it;
- `reefed` fills as an unreefed canopy to the reefed inlet, holds its drag
  area there until the cutters fire `delay` after line stretch (cutters that
  fire before the canopy reaches the inlet do not hold it), then fills to
  full open;
- `staged_reefing` follows each stage's law (drag-area ratio, fill time at the
  load's speed as the stage begins, over-inflation and its decay), each
  cutter an event at its time after line stretch, each stage's filling on
  the clock of the distance flown from its own start; the `gravity` key is
  the closed form's (the simulation always has gravity). Where the last
  stage over-inflates, full open (t_o) is where the drag area first reaches
  (C_D S)_0 and F_o's search goes on to where the over-inflation settles;
- `descent` keeps the lines a spring until their oscillation after full open
  has settled (ln 1000 of their damping's decay times), then flies the canopy
  and load as one body to the ground; the history draws the canopy trailing
  the load by the lines' length, and its tension is the load's share of the
  forces (its weight, in a steady descent).

Every case of the file's grid is simulated (or `--altitudes`/`--speeds`, or
the one case of `--altitude` and `--speed`; `--altitude` alone takes the
file's first speed, and `--speed` alone its first altitude). `--tolerance REL`
sets the integrator's relative tolerance (default 1e-10) and `--max-steps N`
the steps a case may take (default 1000000; a case that needs more fails,
naming its stage). The output is run's: the CSV has the contract's columns
first, then:

- `f_max_lbf`, `f_max_cause` and `t_f_max_from_release_s`: the largest line
  tension of the whole deployment, what it is (snatch, re_snatch after slack
  lines, ringing, inflation, disreef, over_inflation, full_open, after_open)
  and when;
- `altitude_loss_ft` (release to full open);
- `path_angle_line_stretch_deg` and `path_angle_open_deg` (the load's path
  below the horizontal);
- for each stage, `peak_tension_<stage>_lbf` and
  `t_peak_tension_<stage>_from_release_s`;
- for a reefed canopy, each stage's largest load `reefed_stage_<k>_load_lbf`
  and its time from line stretch, and the tension where each stage's cutters
  fire, `tension_at_cut_<k>_lbf`;
- `opens_above_ground` (`yes`/`no`);
- the results a stage declares, as its closed form gives them.

The table gives a line under each case and JSON a `simulation` object. In the
contract's columns:

| column | in the simulation |
| --- | --- |
| V_s | the load's speed at line stretch |
| F_s | the first peak of the line tension after line stretch |
| F_o | the largest load the inflation puts on the lines, line stretch to the end of the opening: the tension rigid lines would carry, about which the elastic lines' tension oscillates after a snatch (to the ground where the canopy is not open before it) |
| MS F_o | against f_max, the largest line tension of the deployment |
| t_f, t_o | to where the drag area first reaches (C_D S)_0 |
| V_e | the speed at touchdown (none where the canopy did not open) |
| t_T | the time of touchdown |
| x | F_o / ((C_D S)_0 q_s), q_s at V_s: the simulated opening force as Eqn 4's factor |

`timeline --simulate` lists every peak of the line tension above a tenth of
F_o, with its cause, among the events.

A case whose canopy is not open before the load reaches the ground exits 0,
with `no` and a warning naming the case. The closed form gives each stage up
to the one that opens the canopy its starting masses and drag areas; the
opening stage's own closed form is not run, so a case `run` fails because its
canopy would reach the ground first is still simulated. Its altitude loss is
empty (there is no full open), and t_T is the time the load reaches the
ground. The history of a case that fails is not written. `--history` may not
name the report's own file (the same name, a link to it, or `-` while the
report goes to standard output).

`--history FILE` (one case) writes the time history as CSV:

    t_from_release_s, x_load_ft, z_load_ft, v_load_fts, x_canopy_ft, z_canopy_ft, v_canopy_fts, tension_lbf, drag_area_ft2, q_psf, vx_load_fts, vz_load_fts, vx_canopy_fts, vz_canopy_fts

With `--units si` the names and values are SI: `_m`, `_ms`, `_n`, `_m2`,
`q_pa`.

`run --ground-check` adds `altitude_loss_ft`, `opens_above_ground` and
`t_t_ground_checked_s` from a simulation of each case to run's output (every
column run gives stays), so the fast path can flag unsafe cases:
`t_t_ground_checked` is the time down without descending again the height
the opening lost, t_o + (t_T - t_o)(H - altitude_loss)/H with H the release
above the landing zone (Eqn 7's t_T counts the whole H at V_e). `timeline --simulate` lists the
simulated events and `plot --timeline --simulate` draws the line tension
against time, each event named and the peaks marked, above the simulated
speeds. Without `--simulate` the timeline chart draws the closed form's
events as points only, because the method models nothing between them.

A chain with a stage that has no simulation callbacks (ABI 1.4) is refused
with exit 2, naming the stage; `run` still computes it. Every shipped stage
has them, and so does the SDK's `mortar` example ([plugins.md](plugins.md)).
The examples `conf/examples/rocket-apogee.ini` (a vertical deployment) and
`conf/examples/cargo-low-altitude.ini` (a 300 ft drop) have their altitude
losses in the tables below.

## The model

The simulation integrates two bodies, the load and the pack that becomes the canopy,
in the vertical plane (GSL's Runge-Kutta-Prince-Dormand (8, 9), each event located to
1e-6 s), through every stage of the chain, with gravity, the US Standard Atmosphere
1976 at each body's altitude, the path angle at release and the air at rest. Its
models, each a function of libchuteperf's stage kit (`<chuteperf/stage.h>`) with its
source:

- **The lines and risers** are a spring that pulls only when stretched, of stiffness
  Z P' / (L_s xi' + L_R xi'_riser) (the stretch of Haak's Eqn 16 at the lines'
  strength), and a damper c = 2 zeta sqrt(k mu), mu the two bodies' reduced mass.
  zeta is the one whose snatch of two free bodies keeps 1 - h of its energy, h the
  hysteresis of the lines' material (`chute_line_damping_of_hysteresis`; the
  restitution `chute_line_restitution` is checked against a direct integration of the
  contact). `[lines] material` gives h: nylon 0.50 (zeta 0.1185), polyester 0.35,
  Kevlar 0.20, Dyneema 0.25. **These are the project's estimates**: McCarty
  (AFFDL-TR-78-169, 1978) measured nylon's dynamic load-elongation and Knacke (NWC TP
  6575, 1991, 6.6) ranks the fibres (nylon stretching 20 to 40 % at break and
  absorbing the most energy, aramid about 5 %), but no figure for the loss of a load
  cycle could be read from them here, so simulate warns of an estimate once per
  system. `[lines] hysteresis` or `damping_ratio` give a measured value. F_o hardly
  depends on it (the damping halved or doubled moves no shipped case's F_o by more than
  1.7 %, the test `simulate_fidelity` holds it under 10 %); F_s does, by some 5 to 10 %.
- **The drag area** grows from the pack's to the inflated canopy's (C_D S)_0 as
  (c / t_f)^j, j the canopy type's growth exponent, t_f the canopy type's filling law
  at the simulated V_s, on past (C_D S)_0 to C_x (C_D S)_0, the type's opening-force
  coefficient at infinite mass, and back to (C_D S)_0 in as long again: Ludtke's
  over-inflation (NOLTR 72-146, 1972; `chute_growth_law`), so that an infinitely heavy
  load meets C_x q (C_D S)_0 (Knacke 1991, 5.5) as the closed forms' infinite-mass
  force has it. Full open (t_o, t_f, the altitude loss) is where the drag area first
  reaches (C_D S)_0; F_o is searched on until the over-inflation settles.
- **The filling's clock** c is not the time but the distance the canopy has flown
  through the air: the time at which a canopy slowing as the closed forms' equation of
  motion says (dV/dt = -rho V^2 (C_D S)(t) / (2 m), no gravity, Pflanz's) would have
  flown as far (`chute_fill_clock`). A canopy fills by the air it takes in (Knacke's
  fill constant n = V_s t_f / D_o is a distance; Haak's Eqns 3 and 18 integrate the
  inflow), so a canopy that has nearly stopped after a snatch, its lines slack, does
  not fill on. At constant speed, and wherever the canopy slows as Pflanz's does, the
  clock is the time, and the drag area (t/t_f)^j exactly: with `[canopy] growth_by =
  time` it is the time always. The test `simulate_verification` puts the simulated F_o
  within 0.61 % of Pflanz's and Ludtke's closed forms (C_k for j and A; C_x 1 and
  1.4) over A from 0.05 to 20, with stiff well-damped lines, no gravity, a horizontal
  path, both clocks.
- **The enclosed and added air**, k_a rho (pi / 6) D_p^3 f^(3/2) (f the drag area's
  share of (C_D S)_0), moves with the canopy and the momentum of the air it takes in
  acts on it. k_a is Ibrahim's apparent mass of a cup without porosity (1965), as
  Guglieri (Int. J. Aerospace Eng., 2012, 182907) gives it: 1.068 rho (2/3) pi R_p^3,
  0.534 on this volume; D_p / D_o is Knacke's (Tables 5-1, 5-2, the midpoint of each
  range as printed). A slotted canopy's k_a depends on its porosity, which the type does
  not fix: the ringslot, ringsail and ribbon types give none, the simulation then
  counts no air and says so, and `[canopy] added_mass_coefficient` (Ibrahim's law
  0.534 (1 - 1.465 p - 0.25975 p^2 + 1.2626 p^3) at its geometric porosity p) gives it.
  Other sources put it lower (0.5 rho (2/3) pi R^3 for a hemisphere, 0.25 on this
  volume): the larger is taken for the loads. Against the same case without it, the air
  changes F_o @AIR@: a canopy whose enclosed air weighs as much as its load or more
  (the G-11A's, 110 to 180 slug from 20,000 to 6,500 ft, against its load's 109 slug)
  spends much of its drag on that air,
  which the lines need not decelerate, where a light canopy's air adds the momentum it
  takes in to the lines' load.
- **After full open** the lines settle for ln(1000) of their damping's decay times
  before the canopy and the load fly on as one body to the ground.

Not modelled: wind, the canopy's oscillation and breathing, its shape (each body a
point), the lines' own mass paying out, friction in the deployment, the porosity's
change with pressure, textile stiffness that is not linear or that changes with the
strain rate, the reefing line's load.

## What simulate reports

- **F_s** is the first peak of the line tension after line stretch, refined within its
  step (not a sample).
- **F_o**, the opening force, is the largest load the inflation puts on the lines from
  line stretch to the end of the opening (the over-inflation settled): the tension
  rigid lines would carry, the two bodies one at their centre of mass's velocity,
  about which the elastic lines' tension oscillates after a snatch (no more than the
  lines carry in the opening where they are too soft to carry it). It is a number of
  the opening, not of the lines' ringing: it moves by at most 3.1e-4 between
  `--tolerance` 1e-8 and 1e-12 and by 2e-5 when the speed moves by 1e-6, over every
  shipped case (the test `simulate_fidelity` holds them under 0.2 % and 1 %).
- **f_max** is the largest line tension of the whole deployment, whatever its cause,
  with its cause (`f_max_cause`: snatch, re_snatch after slack lines, ringing of the
  lines after a snatch, inflation, disreef, over_inflation, full_open, after_open).
  The margins of safety are taken against it. Every peak above a tenth of F_o is an
  event (`timeline --simulate`, JSON) with its cause.
- For a reefed canopy, each stage's largest load (`reefed_stage_<k>_load`, its time
  from line stretch) and the line tension where each stage's cutters fire
  (`tension_at_cut_<k>`).

## Against rigid lines

A second model of the same opening, the load and the canopy one body from line stretch
(the snatch plastic, the lines rigid) on the same laws, integrated apart by RK4 at a
fixed step (the test `simulate_rigid_lines`, `tests/unit/simulate_rigid_lines.c`), gives these
differences of simulate's F_o from its own (the test holds each within 15 %):

@RIGID@

The elastic lines' F_o lies above: after the snatch their lines bounce and go slack,
the canopy flies ahead of the load or falls back, and its drag area has grown by the
time the lines are taut again, so the load meets a larger canopy a little faster than
a canopy that was never let go of. The more so where the canopy is let go of ahead of
the load at the aircraft's speed (the T-10 and the 500 lb cargo bundle on their static
lines: 4 to 7 %), the least where the pilot chute or the free fall leaves the two
together (the T-10 reserve and the HALO: about 1 %); the G-12D platform's heavy load
at 60 kt, whose canopy is snatched off an extraction bag at a third of the platform's
speed, meets it 10 % harder.

## Where the closed form holds

The closed forms fly the deployment and the filling along a horizontal path without
gravity (Eqns 2, 3, 4, 9-11; Eqn 1 alone keeps the static line's fall). `run` gives,
for every case, the indicators of those assumptions and whether the case lies within
the range where the simulation agrees with them (`closed_form_valid`, with
`closed_form_reason`; the JSON's `closed_form` object; a line under the case in the
table; one warning per system naming the first case and the advice to run `simulate`
or `run --ground-check`):

- `froude_number`, V_s^2 / (g sqrt((C_D S)_0)): the canopy's drag against the weight
  at line stretch. Below **15**, `low_froude`.
- `gravity_speed_change`, |sqrt(1 + 2 x sin(theta) + x^2) - 1| with x = g (t_Dt + t_f) /
  V_s: the speed gravity adds (or, on a climbing path, takes) over the deployment and
  the filling along the path (theta the file's path angle; a free fall ends on a
  vertical path). Above **40 %**, `gravity`.
- `f_o_over_weight`, F_o over the suspended weight (load and parachute): below **1**,
  `below_weight`, an opening force the canopy's own steady drag exceeds.

A case whose primary body is the aircraft (an extraction chute) is held at V_o: the
first two do not apply. The thresholds come from the tables below: every shipped
case whose simulated F_o exceeds the closed form's by more than 15 % lies outside them
(the G-11A at 60 and 90 kt; the G-12D on its platform and in its A-22 container, the
T-10, T-7A, G-13 and maneuverable canopy at 60 kt; the HALO's free fall, the rocket and
the staged ringsail), and inside them the simulated F_o is 14 % above the closed
form's at most (the low-altitude cargo bundle at 110 kt).
Inside them the closed form is the higher, by up to half for the heavy platforms at
120 and 150 kt (G-12D, G-11A) and a third for the T-10 reserve: Eqn 4's K (1.3 to 1.4)
multiplies the Pflanz x at every mass ratio, where the over-inflation it stands for
counts only where the load still flies fast at full open, which a light load does not.
The design example with `design_load = max` (the 28 ft cargo canopy) reports the
infinite-mass force as its F_o, 9 times the simulation's.

## What the tables show

- **The snatch velocity** agrees within a few per cent at 120 kt and above. Below, the
  load's fall under gravity during the deployment adds to it: a third more at 60 kt for
  the cargo systems. **The time to line stretch** agrees within about 7 % (the
  extraction chutes at 60 kt aside: below).
- **The filling time** is the simulated one, from line stretch to where the drag area
  first reaches (C_D S)_0: the law's at the simulated V_s where the canopy slows as
  the closed form's, longer where the snatch and slack lines slow it first.
- **The opening force**: see above. The closed form is far below the simulation at
  low speed, where gravity drives the opening (outside its range), and above it for
  light loads at high speed (K).
- **The snatch force** is the first peak of the tension after line stretch. The closed
  form's Eqns 14-16 put the lines' whole energy into it; the simulation's damped lines
  take it more gently. Where the method neglects it (the T-10's bag on the load), the
  simulation still gives one. A re-snatch after slack lines is often the largest
  tension of the deployment (f_max).
- **The rate of descent** agrees within 1 to 4 %. Both balance the weight by drag: the
  closed form by the canopy's alone at the mean density of the drop, the simulation by
  the canopy's and the load's at the landing zone's density. **The time down** is
  shorter in the simulation: it counts the height lost while the canopy opens, which
  Eqn 7 does not.
- **The extraction chutes** fly behind an aircraft held at V_o, as Section XI's J_b = 0
  has it; the lines pay out from the taut extraction line's end. Their F_o is within a
  few per cent of Eqn 4's (x K 1.05 against the ringslot's C_x 1.05) at 90 kt and
  above. Their altitude loss is the aircraft's: 0 on a level path.
- **The reefed canopies** disreef at their cutter times after the simulated line
  stretch, their drag area held at the reefed stage's in between (the G-11A's at the
  reefed inlet of its inlet curve, the staged canopies' at lambda_i (C_D S)_0), each
  stage's filling on its own clock from the speed it began at.
- **The altitude lost to full open**, the first number a low-level drop needs, is the
  simulation's alone: @LOSS@ in the tables below, for each system the most at its
  lowest speed.

HEAD
cat "$work/tables"
} >"$out"
