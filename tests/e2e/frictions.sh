#!/bin/sh
# A new user's frictions (issue 24, items 8 to 18), through the real
# program: each is a message, a warning or an option that says what a user
# would otherwise have to guess.
#
# usage: frictions.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
unset CHUTEPERF_PLUGIN_PATH || true
t10=$root/conf/systems/t10.ini
mc=$root/conf/examples/t10-montecarlo.ini

# ---- item 8: the cases' grid is --speeds/--altitudes, which take FROM:TO:STEP
for k in conditions.speeds conditions.speed; do
    expect 2 sweep "$t10" --vary "$k=100 kt:140 kt:20 kt" &&
        has err "not a key to vary: give them with --speeds '100 kt:140 kt:20 kt' (FROM:TO:STEP as --vary takes it" &&
        ok "sweep --vary $k: the message names --speeds and its range" || bad "--vary $k: $(cat "$work/err")"
done
for k in conditions.release_altitudes conditions.release_altitude; do
    expect 2 sweep "$t10" --vary "$k=5000 ft:9000 ft:2000 ft" && has err "give them with --altitudes" &&
        ok "sweep --vary $k: the message names --altitudes" || bad "--vary $k: $(cat "$work/err")"
done
expect 0 run "$t10" --speeds '100 kt:140 kt:20 kt' --altitudes '6500 ft:8500 ft:1000 ft' --format csv &&
    [ "$(awk -F, 'NR > 1 { printf "%s/%s ", $2, $24 }' "$work/out")" = "6500/100 6500/120 6500/140 7500/100 7500/120 7500/140 8500/100 8500/120 8500/140 " ] &&
    ok "--speeds and --altitudes FROM:TO:STEP: the grid, TO included" || bad "ranges: $(awk -F, 'NR > 1 { printf "%s/%s ", $2, $24 }' "$work/out")"
expect 0 run "$t10" --speeds '100 kt:140 kt:20 kt' --format csv && cp "$work/out" "$work/range.csv" &&
    expect 0 run "$t10" --speeds '100 kt, 120 kt, 140 kt' --format csv && cmp -s "$work/out" "$work/range.csv" &&
    ok "--speeds FROM:TO:STEP: the same bytes as its list" || bad "range against list"
expect 0 sweep "$t10" --vary 'load.weight=200 lb:300 lb:50 lb' --speeds '100 kt:120 kt:20 kt' --format csv &&
    [ "$(tail -n +2 "$work/out" | wc -l)" -eq 18 ] && ok "sweep with --speeds FROM:TO:STEP: 3 variants x 2 speeds x the file's 3 altitudes" ||
    bad "sweep --speeds range: $(cat "$work/err")"
expect 2 run "$t10" --speeds '100 kt:140 kt:0 kt' && has err "--speeds: '100 kt:140 kt:0 kt': STEP must be non-zero" &&
    ok "--speeds with a zero step: refused" || bad "zero step"
expect 2 run "$t10" --speeds '100 kt:140 kt' && has err "--speeds: '100 kt:140 kt': a range is FROM:TO:STEP" &&
    ok "--speeds FROM:TO without a step: refused" || bad "no step: $(cat "$work/err")"
expect 2 run "$t10" --altitudes '1000 ft:2000 kt:100 ft' && has err "^chuteperf: --altitudes: " &&
    ok "--altitudes with a speed in its range: refused, naming the option" || bad "range unit: $(cat "$work/err")"

# ---- item 18: --set dispersion.<key>=DISTRIBUTION
expect 0 montecarlo "$mc" --samples 200 --set 'dispersion.load.weight=normal(300 lb, 10 lb)' --format csv --raw "$work/raw.csv" ||
    bad "--set dispersion with --raw"
expect 0 montecarlo "$mc" --samples 200 --set 'dispersion.load.weight=normal(300 lb, 10 lb)' &&
    grep -q '^  load.weight = normal(300 lb, 10 lb)$' "$work/out" && ! grep -q 'normal(250 lb' "$work/out" &&
    awk -F, 'NR > 1 { s += $3; n++ } END { m = s / n; exit !(m > 297 && m < 303) }' "$work/raw.csv" &&
    ok "--set dispersion.load.weight: the distribution replaced (mean of the draws near 300 lb)" || bad "--set dispersion: $(head -5 "$work/out")"
expect 0 montecarlo "$t10" --samples 50 --set 'dispersion.canopy.drag_coefficient=uniform(0.6, 0.8)' &&
    grep -q '^  canopy.drag_coefficient = uniform(0.6, 0.8)$' "$work/out" &&
    ok "--set dispersion.KEY on a file with no [dispersion]: added" || bad "--set dispersion added: $(cat "$work/err")"
expect 2 montecarlo "$mc" --samples 50 --set 'dispersion.load.weightt=normal(300 lb, 10 lb)' &&
    has err "--set 'dispersion.load.weightt=normal(300 lb, 10 lb)': \[dispersion\] 'load.weightt': \[load\] unknown key 'weightt' (did you mean 'weight'?)" &&
    ok "--set dispersion of an unknown key: refused, naming the option" || bad "--set dispersion unknown: $(cat "$work/err")"
expect 2 run "$t10" --set 'load.weight.x=3' && has err "expected section.key=VALUE" &&
    ok "a dotted key outside [dispersion]: still refused" || bad "dotted key"

# ---- item 12: run --ground-check gives t_T with the height the opening lost
"$exe" run "$t10" --ground-check --altitudes '6500 ft' --speeds '120 kt' --format csv >"$work/gc.csv" 2>"$work/err" &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
        { H = $h["release_altitude_ft"] - $h["landing_altitude_ft"]; loss = $h["altitude_loss_ft"]
          to = $h["t_o_s"]; tt = $h["t_t_s"]; g = $h["t_t_ground_checked_s"]
          want = to + (tt - to) * (H - loss) / H; d = g - want; if (d < 0) d = -d
          exit !(loss > 0 && g < tt && g > to && d < 1e-6 * want) }' "$work/gc.csv" &&
    ok "--ground-check: t_t_ground_checked = t_o + (t_T - t_o)(H - loss)/H ($(col "$work/gc.csv" t_t_ground_checked_s) s against t_T $(col "$work/gc.csv" t_t_s) s)" ||
    bad "t_t_ground_checked: $(cat "$work/gc.csv")"
"$exe" run "$t10" --format csv >"$work/nogc.csv" 2>/dev/null && [ "$(col "$work/nogc.csv" t_t_ground_checked_s)" = NO_COLUMN ] &&
    ok "without --ground-check: no t_t_ground_checked column" || bad "t_t_ground_checked without --ground-check"

# ---- item 13: the landing zone as an elevation; below sea level warned
expect 0 run "$t10" --altitudes '1000 ft' &&
    has err "warning: .*t10.ini: the release at 1000 ft, 1500 ft above its landing zone (\[conditions\] height_above_ground), puts the landing zone at -500 ft, below sea level" &&
    ok "a landing zone below sea level from height_above_ground: a warning naming landing_zone_elevation" || bad "below sea level: $(cat "$work/err")"
expect 0 run "$t10" --altitudes '1000 ft' --units si && has err "puts the landing zone at -152.4 m, below sea level" &&
    ! grep -q ' ft' "$work/err" && ok "... in the units of the output (si: m)" || bad "below sea level si: $(cat "$work/err")"
expect 0 run "$t10" && ! has err "below sea level" && ok "the T-10's file: no sea-level warning" || bad "sea level warning spurious"
sed 's/^height_above_ground = 1500 ft/landing_zone_elevation = 500 ft/' "$t10" >"$work/elev.ini"
expect 0 run "$work/elev.ini" --altitudes '1000 ft:5000 ft:2000 ft' --format csv &&
    [ "$(awk -F, 'NR > 1 { printf "%s/%s ", $2, $3 }' "$work/out" | tr ' ' '\n' | sort -u | tr '\n' ' ')" = "1000/500 3000/500 5000/500 " ] &&
    ok "landing_zone_elevation: the drop zone fixed as the release altitude changes" || bad "elevation: $(cat "$work/out")"
expect 0 run "$work/elev.ini" && has out "landing zone 500 ft (landing_zone_elevation)" &&
    ok "the table says the landing zone is the fixed elevation" || bad "elevation table"
expect 0 sweep "$work/elev.ini" --vary 'load.weight=200 lb, 300 lb' --altitudes '2000 ft, 4000 ft' --format csv &&
    [ "$(awk -F, 'NR > 1 { print $3 }' "$work/out" | sort -u)" = 500 ] &&
    ok "a sweep over release altitudes keeps the drop zone at its elevation" || bad "sweep elevation"
expect 2 run "$work/elev.ini" --altitudes '400 ft' &&
    has err "a release at 400 ft (121.92 m) MSL is not above the landing zone at 500 ft (152.4 m) (\[conditions\] landing_zone_elevation)" &&
    ok "a release below the landing zone's elevation: refused" || bad "release below elevation: $(cat "$work/err")"
sed 's/^height_above_ground = 1500 ft/height_above_ground = 1500 ft\nlanding_zone_elevation = 500 ft/' "$t10" >"$work/both.ini"
expect 2 check "$work/both.ini" && has err "both.ini:15: \[conditions\] 'landing_zone_elevation': give it or height_above_ground (line 14), not both" &&
    ok "landing_zone_elevation and height_above_ground both: refused at the line" || bad "both: $(cat "$work/err")"
expect 0 montecarlo "$work/elev.ini" --samples 30 --altitudes '6500 ft' --speeds '120 kt' --set 'dispersion.conditions.landing_zone_elevation=uniform(0 ft, 1000 ft)' &&
    has out "landing zone dispersed" && ok "landing_zone_elevation dispersed" || bad "elevation dispersed: $(cat "$work/err")"
expect 2 montecarlo "$work/elev.ini" --samples 30 --set 'dispersion.conditions.height_above_ground=uniform(100 ft, 1000 ft)' &&
    has err "the file gives the landing zone by 'landing_zone_elevation'" &&
    ok "height_above_ground dispersed where the file gives the elevation: refused" || bad "hag dispersed with elevation"
expect 0 run "$work/elev.ini" --format json && grep -q '"landing_zone_elevation": {"value": 500' "$work/out" &&
    ok "JSON: the conditions give landing_zone_elevation" || bad "json elevation"

# ---- item 9: more shards than blocks warn; the shards still merge to the run
expect 0 montecarlo "$mc" --samples 5000 --seed 4 --format csv && cp "$work/out" "$work/one.csv"
for k in 1 2 3; do
    expect 0 montecarlo "$mc" --samples 5000 --seed 4 --shard $k/3 -o "$work/e$k.state" --quiet || bad "shard $k/3"
    cp "$work/err" "$work/err$k"
done
grep -q "warning: --shard 1/3: 3 shards for 2 blocks of 4096 samples: 1 shard holds no sample, this one among them; give at most 2 shards" "$work/err1" &&
    grep -q "warning: --shard 2/3: 3 shards for 2 blocks" "$work/err2" && ! grep -q "this one among them" "$work/err2" &&
    expect 0 merge "$work/e1.state" "$work/e2.state" "$work/e3.state" --format csv && cmp -s "$work/out" "$work/one.csv" &&
    ok "3 shards of 2 blocks: each warns (the empty one says so), and they merge to the run" || bad "empty shards: $(cat "$work/err1")"
expect 0 montecarlo "$mc" --samples 9000 --seed 4 --shard 1/3 -o "$work/f1.state" --quiet && ! has err "warning" &&
    ok "3 shards of 3 blocks: no warning" || bad "shards = blocks warned"
grep -q "## How many shards" "$root/docs/cluster.md" && grep -q "about 30 ms a" "$root/docs/cluster.md" &&
    ok "docs/cluster.md says how to size shards, with the measured cost" || bad "cluster.md sizing"

# ---- item 11: warnings in the output's units, counted past a few of a kind
cargo=$root/conf/examples/cargo-reefed-staged.ini
expect 0 run "$cargo" && has err "staged_reefing: the opening lost [0-9]* ft ([0-9]* m) of the 1500 ft (457 m)" &&
    ok "an imperial run's warning leads with ft" || bad "imperial warning: $(cat "$work/err")"
expect 0 run "$cargo" --units si && has err "staged_reefing: the opening lost [0-9]* m ([0-9]* ft) of the 457 m (1500 ft)" &&
    ok "an SI run's warning leads with m" || bad "si warning: $(cat "$work/err")"
expect 0 sweep "$cargo" --vary 'load.weight=1000 lb:3000 lb:250 lb' --format csv &&
    [ "$(grep -v 'more warnings like' "$work/err" | grep -c 'staged_reefing: the opening lost')" -eq 3 ] &&
    has err "^chuteperf: warning: 15 more warnings like '.*' (18 in all; the first 3 printed)$" &&
    ok "18 warnings of a kind in a sweep: 3 printed, then one line counting the rest" || bad "capped warnings: $(cat "$work/err")"
grep -v '^chuteperf: warning: ' "$work/err" | grep -qi 'warning' &&
    bad "a warning line that does not begin 'chuteperf: warning:': $(grep -v '^chuteperf: warning: ' "$work/err" | grep -i warning)" ||
    ok "every warning line begins 'chuteperf: warning:'"
expect 0 montecarlo "$cargo" --samples 300 &&
    has err "^chuteperf: warning: .*cargo-reefed-staged.ini: 600 warnings over the samples like the first, case 1, sample 0: staged_reefing: the opening lost [0-9]* ft" &&
    [ "$(grep -c 'the opening lost' "$work/err")" -eq 1 ] &&
    ok "montecarlo: the samples' warnings as one count per kind, the first by sample" || bad "montecarlo warnings: $(cat "$work/err")"
{ sed '/^\[dispersion\]/,$d' "$mc"; printf '[dispersion]\nload.weight = normal(250 lb, 200 lb)\n'; } >"$work/wide.ini"
expect 2 montecarlo "$work/wide.ini" --samples 1000 &&
    has err "'load.weight' = normal(250 lb, 200 lb): sample [0-9]* (seed 1) drew -[0-9.]* lb (-[0-9.]* kg), outside the parameter's range [0-9.e+-]* to [0-9.e+-]* lb" &&
    ok "a draw outside the range: in the file's unit (lb), then SI" || bad "draw units: $(cat "$work/err")"

# ---- item 14: plausible-looking mistakes warned
expect 0 run "$cargo" --set 'canopy.nominal_diameter=64 m' --set 'load.weight=1500 lb' &&
    has err "warning: .*cargo-reefed-staged.ini: \[canopy\] nominal_diameter 210 ft under a load of 1500 lb is a canopy loading W / S_o of 0.0433 lb/ft^2, below the shipped systems' 0.26 to 0.81 lb/ft^2" &&
    ok "64 m for 1,500 lb: a canopy loading far below the shipped systems', warned" || bad "loading: $(cat "$work/err")"
expect 1 run "$t10" --set 'canopy.nominal_diameter=3 ft' && has err "nominal_diameter 3 ft under a load of 250 lb is a canopy loading .* above the shipped" &&
    ok "a 3 ft canopy for 250 lb: warned as above the range" || bad "loading high: $(cat "$work/err")"
expect 0 run "$t10" --set 'lines.elongation=1.5' &&
    has err "warning: .*t10.ini: \[lines\] elongation 1.5 is 150 %: textile lines stretch some 10 to 40 % at their rated strength (did you mean 1.5 %?)" &&
    ok "an elongation above 1: warned as a per cent slip" || bad "elongation 1.5: $(cat "$work/err")"
expect 2 run "$t10" --set 'lines.elongation=32' && has err "'32' is above the maximum 2 (a fraction: did you mean '32 %'?)" &&
    ok "elongation = 32: refused, suggesting 32 %" || bad "elongation 32: $(cat "$work/err")"
quiet=1
for f in "$root"/conf/systems/*.ini "$root"/conf/examples/*.ini; do
    "$exe" run "$f" >/dev/null 2>"$work/err"
    grep -q 'canopy loading\|textile lines stretch' "$work/err" && { quiet=0; echo "     $f: $(grep 'loading\|stretch some' "$work/err")"; }
done
[ $quiet -eq 1 ] && ok "no shipped file warns of a loading or an elongation" || bad "shipped files warn"

# ---- the review's follow-ups
expect 2 sweep "$t10" --vary 'conditions.speeds=80 kt, 95 kt' && has err "give them with --speeds '80 kt, 95 kt'" &&
    ok "sweep --vary conditions.speeds: the refusal echoes the user's own values" || bad "echo values: $(cat "$work/err")"
expect 1 run "$t10" --set 'canopy.nominal_diameter=3 ft' --units si --altitudes '6500 ft' --speeds '60 kt'
has err "canopy loading W / S_o of [0-9.e+]* N/m^2, above the shipped systems' 12.4 to 38.8 N/m^2" && ! has err "lb/ft^2" &&
    ok "the loading warning in SI: N/m^2 throughout" || bad "loading si: $(cat "$work/err")"
{ sed '/^\[dispersion\]/,$d' "$root/conf/examples/cargo-28ft-methods.ini"; printf '[dispersion]\nload.weight = uniform(500 lb, 8000 lb)\n'; } >"$work/mi.ini"
expect 0 montecarlo "$work/mi.ini" --samples 300 --set 'conditions.path_angle=-80 deg' --set 'conditions.speeds=60 kt' &&
    has out "^F_o,MI lbf \*" && has out "^F_o,MI: over 0 of the [0-9]* samples that computed: [0-9]* have no value of it" &&
    expect 0 montecarlo "$work/mi.ini" --samples 300 --set 'conditions.path_angle=-80 deg' --set 'conditions.speeds=60 kt' --format csv &&
    [ "$(awk -F, '$6 == "f_o_momentum_impulse" && $23 == "" { print $11 }' "$work/out")" = yes ] &&
    ok "a quantity no computed sample has a value of: marked under 100 and said in a note" || bad "short quantity: $(grep -i 'MI' "$work/out" | head -3)"
sed 's/^height_above_ground = 1500 ft/landing_zone_elevation = 6480 ft/' "$t10" >"$work/low.ini"
expect 1 run "$work/low.ini" --altitudes '6500 ft' --speeds '60 kt' &&
    has err "release higher above \[conditions\] landing_zone_elevation" && ! has err "give a greater height_above_ground" &&
    ok "too low a release above a fixed landing zone: the advice names landing_zone_elevation" || bad "elevation advice: $(cat "$work/err")"

echo "frictions: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
