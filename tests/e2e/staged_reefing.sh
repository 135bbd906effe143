#!/bin/sh
# Staged reefing (staged_reefing, M6 of docs/opening-methods.md) through the
# real program: one stage without gravity is the unreefed opening of
# Pflanz-Ludtke (o = C_x) and Pflanz (o = 1); the three-stage example gives
# every stage's peak, its time and fill, the disreef peak, and the largest as
# F_o and the margins' load; a skipped stage gives a higher peak after it; a
# cutter that fires early cuts its stage's fill short; bad input is
# file:line, exit 2.
#
# usage: staged_reefing.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
unset CHUTEPERF_PLUGIN_PATH || true
three=$root/conf/examples/ringsail-3-stage.ini
check_base=$three
methods=$root/conf/examples/cargo-28ft-methods.ini

# One stage (no reefing), no gravity: the unreefed opening.  The same case
# through inflation with t_f = n D_o / V_s (a ringsail, n = 7, j given).
sed 's/^type = flat_circular/type = ringsail\nfill_constant = 7\ngrowth_exponent = 2/; s/^opening_force = all/opening_force = ludtke, pflanz/; s/^design_load = max/design_load = ludtke/' "$methods" >"$work/inflation.ini"
sed 's/^chain = .*/chain = static_line, staged_reefing, descent/; /^\[inflation\]/,$d' "$work/inflation.ini" >"$work/one.ini"
printf '[staged_reefing]\ngravity = no\noverinflation = 1.1\n' >>"$work/one.ini"
sed 's/^overinflation = 1.1/overinflation = 1/' "$work/one.ini" >"$work/one_o1.ini"
"$exe" run "$work/inflation.ini" --format csv >"$work/i.csv" 2>"$work/err" &&
    "$exe" run "$work/one.ini" --format csv >"$work/s.csv" 2>>"$work/err" &&
    "$exe" run "$work/one_o1.ini" --format csv >"$work/s1.csv" 2>>"$work/err" &&
    rel "$(col "$work/s.csv" f_o_lbf)" "$(col "$work/i.csv" f_o_ludtke_lbf)" &&
    rel "$(col "$work/s.csv" t_f_s)" "$(col "$work/i.csv" t_f_s)" &&
    rel "$(awk -v a="$(col "$work/s1.csv" f_o_lbf)" 'BEGIN { printf "%.12g", a * 1.1 }')" "$(col "$work/i.csv" f_o_pflanz_lbf)" &&
    ok "one stage without gravity: Pflanz-Ludtke's F_o with o = C_x, Pflanz's X_1 with o = 1 (1e-6)" ||
    bad "one stage: $(col "$work/s.csv" f_o_lbf) vs $(col "$work/i.csv" f_o_ludtke_lbf)"
[ "$(col "$work/s.csv" f_disreef_lbf)" = NO_COLUMN ] &&
    ok "without reefing no stage columns" || bad "one-stage columns"
# With gravity (the default) the path turns down during the filling: not the same number.
sed '/^gravity = no/d' "$work/one.ini" >"$work/one_g.ini"
"$exe" run "$work/one_g.ini" --format csv >"$work/g.csv" 2>"$work/err" &&
    ! rel "$(col "$work/g.csv" f_o_lbf)" "$(col "$work/s.csv" f_o_lbf)" &&
    ok "gravity = yes (the default): a number of its own" || bad "gravity"

# The three-stage example: every stage's peak, its time and fill; F_o the largest.
"$exe" run "$three" --format csv >"$work/3.csv" 2>"$work/err"
rc=$?
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i }
    NR == 2 { m = 0; split("f_reefed_1_lbf f_reefed_2_lbf f_disreef_lbf", k, " ");
              for (j = 1; j <= 3; j++) { if (!($h[k[j]] > 0)) exit 1; if ($h[k[j]] + 0 > m) m = $h[k[j]] + 0 }
              if (!($h["t_peak_reefed_1_from_line_stretch_s"] < $h["t_peak_reefed_2_from_line_stretch_s"] && $h["t_peak_reefed_2_from_line_stretch_s"] < $h["t_peak_disreef_from_line_stretch_s"])) exit 1
              if (!($h["t_fill_reefed_1_s"] > 0 && $h["t_fill_reefed_2_s"] > 0 && $h["t_fill_disreef_s"] > 0)) exit 1
              ms = $h["line_strength_lbf"] / (1.5 * m) - 1; d = ms - $h["margin_f_o"]
              exit !($h["f_o_lbf"] + 0 == m && d < 1e-9 && d > -1e-9) }' "$work/3.csv"
[ $rc -eq 0 ] && [ $? -eq 0 ] &&
    ok "three stages: each peak, in time order, with its fill; F_o and the margin the largest" ||
    bad "three stages: $(cat "$work/3.csv")"
"$exe" run "$three" >"$work/table" 2>"$work/err" &&
    grep -q 'F_r1 lbf  *t_pk,r1 s  *t_f,r1 s F_cut,r1 lbf  *F_r2 lbf  *t_pk,r2 s  *t_f,r2 s F_cut,r2 lbf F_disreef lbf' "$work/table" &&
    ok "the table shows every stage's peak" || bad "three-stage table"
"$exe" timeline "$three" --altitude '10000 ft' --speed '150 kt' >"$work/tl" 2>"$work/err" &&
    grep -q 'peak force of reefed stage 1$\|peak force of reefed stage 1 ' "$work/tl" &&
    grep -q 'peak force of reefed stage 2 ' "$work/tl" &&
    grep -q "disreef: reefed stage 1's cutters fire" "$work/tl" &&
    grep -q "disreef: reefed stage 2's cutters fire" "$work/tl" &&
    [ "$(grep -c 'reefed stage [12] filled to its drag area' "$work/tl")" -eq 2 ] &&
    grep -q 'peak force after disreef' "$work/tl" &&
    grep -q 'canopy fully open: the drag area reaches' "$work/tl" &&
    ok "the timeline lists each stage's fill, peak and cutters, by stage" || bad "timeline"
# With gravity the opening loses height, which the closed-form descent does
# not count: a warning names the case and the height.
"$exe" run "$three" --format csv >/dev/null 2>"$work/err" &&
    grep -q "warning: $three: case 10000 ft, 150 kt: staged_reefing: the opening lost [0-9]* ft ([0-9]* m) of the 10000 ft (3048 m) to the ground" "$work/err" &&
    ok "the height lost in the opening: a warning" || bad "height warning"
# Over-inflation of the last stage after (C_D S)_0 is reached: its peak may
# come after full open, and the events stay in order.
sed 's/^growth_exponents = 1, 1, 1/growth_exponents = 1, 1, 1\nfill_constants = 7, 7, 0.2/; s/^overinflation = 1.1, 1.1, 1.1/overinflation = 1.1, 1.1, 1.01/' "$three" >"$work/late_peak.ini"
"$exe" timeline "$work/late_peak.ini" >"$work/tlp" 2>"$work/err" &&
    awk '/peak force after disreef/ { p = $1 } /canopy fully open/ { o = $1 } END { exit !(p > o) }' "$work/tlp" &&
    ok "a disreef peak in the over-inflation after full open: computed, events in order" || bad "late peak"

# The reefed drag areas in place of the ratios: lambda_i = (C_D S)_i / (C_Do S_o),
# here 0.06 and 0.20 of 0.80 pi (116 ft)^2 / 4.
areas=$(awk 'BEGIN { s = 0.80 * 3.14159265358979 * 116 * 116 / 4; printf "%.9g ft^2, %.9g ft^2", 0.06 * s, 0.20 * s }')
sed "s|^drag_area_ratios = 0.06, 0.20|reefed_drag_areas = $areas|" "$three" >"$work/areas.ini"
"$exe" run "$work/areas.ini" --format csv >"$work/areas.csv" 2>"$work/err" &&
    rel "$(col "$work/areas.csv" f_reefed_2_lbf)" "$(col "$work/3.csv" f_reefed_2_lbf)" &&
    rel "$(col "$work/areas.csv" f_disreef_lbf)" "$(col "$work/3.csv" f_disreef_lbf)" &&
    ok "reefed_drag_areas in place of the ratios: the same stages (1e-6)" || bad "reefed drag areas"
sed "s|^drag_area_ratios = 0.06, 0.20|drag_area_ratios = 0.06, 0.20\nreefed_drag_areas = $areas|" "$three" >"$work/both.ini"
"$exe" check "$work/both.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "both.ini:46: \[staged_reefing\] 'reefed_drag_areas': stage 'staged_reefing' refused the system: give drag_area_ratios or reefed_drag_areas, not both" "$work/err" &&
    ok "both the ratios and the areas: refused at the line" || bad "ratios and areas"
sed "s|^drag_area_ratios = 0.06, 0.20|reefed_drag_areas = 500 ft^2, 9000 ft^2|" "$three" >"$work/big.ini"
"$exe" check "$work/big.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "big.ini:45: \[staged_reefing\] 'reefed_drag_areas': stage 'staged_reefing' refused the system: stage 2's drag area 836.1[0-9]* m^2 is not below the full-open C_Do S_o" "$work/err" &&
    ok "a reefed drag area as large as full open: refused" || bad "area too large"

# A skipped stage (its ratio the one before's): no fill of its own, and a
# higher peak after it (full open starts at a higher speed from a smaller area).
sed 's/^drag_area_ratios = 0.06, 0.20/drag_area_ratios = 0.06, 0.06/' "$three" >"$work/skip.ini"
"$exe" run "$work/skip.ini" --format csv >"$work/skip.csv" 2>"$work/err" &&
    [ -z "$(col "$work/skip.csv" t_fill_reefed_2_s)" ] && [ -z "$(col "$work/skip.csv" f_reefed_2_lbf)" ] &&
    awk -v a="$(col "$work/skip.csv" f_disreef_lbf)" -v b="$(col "$work/3.csv" f_disreef_lbf)" 'BEGIN { exit !(a > b) }' &&
    ok "a skipped stage: no fill, and a higher disreef peak ($(col "$work/skip.csv" f_disreef_lbf) > $(col "$work/3.csv" f_disreef_lbf) lbf)" ||
    bad "skipped stage"
# A cutter that fires before its stage has filled: the stage's fill is cut
# short (no "filled" event for it) and the next stage starts sooner.
sed 's/^cutter_times = 10 s, 16 s/cutter_times = 0.5 s, 16 s/' "$three" >"$work/early.ini"
"$exe" timeline "$work/early.ini" --altitude '10000 ft' --speed '150 kt' >"$work/tle" 2>"$work/err" &&
    [ "$(grep -c 'reefed stage [12] filled to its drag area' "$work/tle")" -eq 1 ] &&
    ! grep -q 'reefed stage 1 filled' "$work/tle" &&
    "$exe" run "$work/early.ini" --format csv >"$work/early.csv" 2>>"$work/err" &&
    awk -v a="$(col "$work/early.csv" f_reefed_2_lbf)" -v b="$(col "$work/3.csv" f_reefed_2_lbf)" 'BEGIN { exit !(a > b) }' &&
    [ -z "$(col "$work/early.csv" t_fill_reefed_1_s)" ] && [ -n "$(col "$work/early.csv" f_reefed_1_lbf)" ] &&
    ok "a cutter firing early: stage 1 never fills (no fill time), stage 2 peaks higher" || bad "early cutter"

# Each stage's peak is its inflation's, after the cut that opens it, not the
# force as the cutters fire (issue 24): the cargo example's force falls after
# its disreef and rises again to a lower peak.  The force at each cut is its
# own column, the timeline's cutter force; the peak's time counts from line
# stretch, the timeline's from release.
cargo=$root/conf/examples/cargo-reefed-staged.ini
"$exe" run "$cargo" --format csv >"$work/cargo.csv" 2>"$work/err" &&
    "$exe" timeline "$cargo" --speed '120 kt' --format csv >"$work/cargo_tl.csv" 2>>"$work/err" &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
        FNR == 1 { next }
        FILENAME ~ /cargo.csv$/ && $h["v0_kt"] == 120 { fd = $h["f_disreef_lbf"]; fc = $h["f_cut_reefed_1_lbf"];
            tp = $h["t_peak_disreef_from_line_stretch_s"]; tdt = $h["t_dt_s"]; fo = $h["f_o_lbf"]; fr = $h["f_reefed_1_lbf"] }
        FILENAME ~ /tl.csv$/ && $2 ~ /cutters fire/ { tc = $3; ftc = $6 }
        FILENAME ~ /tl.csv$/ && $2 == "peak force after disreef" { tpd = $3; fpd = $6 }
        END { r = fc / fd; d = tp + tdt - tpd; if (d < 0) d = -d
              exit !(fd > 0 && r > 1.02 && ftc + 0 == fc + 0 && fpd + 0 == fd + 0 && d < 1e-6 && tpd > tc &&
                     fo + 0 == (fr > fd ? fr : fd) + 0) }' "$work/cargo.csv" "$work/cargo_tl.csv" &&
    ok "disreef peak: the inflation after the cut ($(col "$work/cargo.csv" f_disreef_lbf) lbf), below the force at the cut ($(col "$work/cargo.csv" f_cut_reefed_1_lbf) lbf); t_pk from line stretch" ||
    bad "disreef peak after the cut: $(head -3 "$work/cargo.csv")"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
    { if (!($h["f_reefed_2_lbf"] > $h["f_cut_reefed_1_lbf"] && $h["f_disreef_lbf"] > $h["f_cut_reefed_2_lbf"] &&
            $h["f_cut_reefed_1_lbf"] > 0 && $h["f_cut_reefed_2_lbf"] > 0)) exit 1 }' "$work/3.csv" &&
    ok "three stages: each cut's force its own column, each next inflation peaking above it" || bad "cut forces: $(cat "$work/3.csv")"
"$exe" run "$cargo" >"$work/cargo.table" 2>"$work/err" &&
    grep -q '^times: t_Dt, t_o and t_T from release, t_f a duration from line stretch, t_pk,r1 from line stretch, t_f,r1 a duration, t_pk,disreef from line stretch' "$work/cargo.table" &&
    ok "the table says where each time counts from" || bad "time origins: $(grep times "$work/cargo.table")"

# After an early cut, stage 2's fill time reads CPAS's formula as written,
# n D_o sqrt(lambda_2 - lambda_1), not the ratio the cut left (which gives
# the longer fill and a lower peak): the conservative reading.  With k = 0
# the fill time is independent of the speed: 0.05 s/ft x 116 ft x sqrt(0.14).
sed 's/^cutter_times = 10 s, 16 s/cutter_times = 0.5 s, 16 s\nfill_constants = 0.05, 0.05, 0.05\nfill_exponents = 0, 0, 0/' "$three" >"$work/early0.ini"
"$exe" run "$work/early0.ini" --format csv >"$work/early0.csv" 2>"$work/err" &&
    [ -z "$(col "$work/early0.csv" t_fill_reefed_1_s)" ] &&
    rel "$(col "$work/early0.csv" t_fill_reefed_2_s)" "$(awk 'BEGIN { printf "%.12g", 0.05 * 116 * sqrt(0.20 - 0.06) }')" &&
    ok "an early cut: stage 2 fills in n D_o sqrt(lambda_2 - lambda_1) ($(col "$work/early0.csv" t_fill_reefed_2_s) s), the conservative reading" ||
    bad "early cut fill time: $(col "$work/early0.csv" t_fill_reefed_2_s)"

# opening_force beside the staged law (issue 24, item 7): the methods for the
# whole opening, V_s at line stretch and the staged time to (C_D S)_0 as t_f;
# design_load picks staged (the default), a method, max or max_finite.
"$exe" run "$cargo" --format csv >"$work/none.csv" 2>"$work/err" &&
    [ "$(col "$work/none.csv" f_o_pflanz_lbf)" = NO_COLUMN ] &&
    "$exe" run "$cargo" --set 'staged_reefing.opening_force=all' --format csv >"$work/all.csv" 2>>"$work/err" &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
        { inf = $h["f_o_infinite_mass_lbf"]; qs = inf / $h["ck_infinite_mass"]
          if ($h["ck_infinite_mass"] != 1.7) exit 1
          split("pflanz ludtke momentum_impulse", m, " ")
          for (j = 1; j <= 3; j++) { f = $h["f_o_" m[j] "_lbf"]; k = $h["ck_" m[j]]; d = f / k - qs; if (d < 0) d = -d
                                     if (!(f > 0 && f < inf && d < 1e-6 * qs)) exit 1 }
          if ($h["f_o_lbf"] != $h["f_reefed_1_lbf"] && $h["f_o_lbf"] != $h["f_disreef_lbf"]) exit 1
          if ("f_o_haak_lbf" in h) exit 1 }' "$work/all.csv" &&
    [ "$(col "$work/all.csv" f_o_lbf)" = "$(col "$work/none.csv" f_o_lbf)" ] &&
    ok "staged_reefing opening_force = all: M1 at C_x 1.7, M2-M4 below it on one q (C_D S)_0; F_o still the staged law's" ||
    bad "staged opening_force: $(cat "$work/err")"
"$exe" run "$cargo" --set 'staged_reefing.opening_force=all' --set 'staged_reefing.design_load=max_finite' --format csv >"$work/mf.csv" 2>"$work/err" &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
        { m = $h["f_reefed_1_lbf"] > $h["f_disreef_lbf"] ? $h["f_reefed_1_lbf"] : $h["f_disreef_lbf"]
          split("pflanz ludtke momentum_impulse", k, " ")
          for (j = 1; j <= 3; j++) if ($h["f_o_" k[j] "_lbf"] + 0 > m) m = $h["f_o_" k[j] "_lbf"] + 0
          if ($h["f_o_lbf"] + 0 != m || m >= $h["f_o_infinite_mass_lbf"] + 0) exit 1 }' "$work/mf.csv" &&
    "$exe" run "$cargo" --set 'staged_reefing.opening_force=pflanz' --set 'staged_reefing.design_load=pflanz' --format csv >"$work/pf.csv" 2>>"$work/err" &&
    [ "$(col "$work/pf.csv" f_o_lbf)" = "$(col "$work/pf.csv" f_o_pflanz_lbf)" ] &&
    ok "staged_reefing design_load = max_finite: the largest of the staged law's and M2-M4; = pflanz: Pflanz's" ||
    bad "staged design_load: $(cat "$work/err")"
"$exe" run "$cargo" --set 'staged_reefing.opening_force=haak' >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "'opening_force': 'haak' is not one of: none, infinite_mass, pflanz, ludtke, momentum_impulse" "$work/err" &&
    ok "staged_reefing opening_force = haak: refused (Eqn 4 is the report's law, not the staged one)" || bad "staged haak: $(cat "$work/err")"
"$exe" run "$cargo" --set 'staged_reefing.opening_force=pflanz' --set 'staged_reefing.design_load=ludtke' >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "'design_load': stage 'staged_reefing' refused the system: 'ludtke' is not one of the methods opening_force computes" "$work/err" &&
    ok "staged_reefing design_load not among opening_force: refused at the key" || bad "staged design not listed: $(cat "$work/err")"

# Bad input: file:line, exit 2 (check_bad, tests/e2e/lib.sh)
check_bad decreasing 's/^drag_area_ratios = 0.06, 0.20/drag_area_ratios = 0.20, 0.06/' \
    "45: [staged_reefing] 'drag_area_ratios': stage 'staged_reefing' refused the system: stage 2's ratio 0.06 is below stage 1's 0.2"
check_bad negative_cutter 's/^cutter_times = 10 s, 16 s/cutter_times = -1 s, 16 s/' \
    "46: [staged_reefing] 'cutter_times': '-1 s' is below the minimum 0 s"
check_bad cutter_order 's/^cutter_times = 10 s, 16 s/cutter_times = 16 s, 10 s/' \
    "46: [staged_reefing] 'cutter_times': stage 'staged_reefing' refused the system: stage 2's cutters fire at 10 s, before stage 1's at 16 s"
check_bad cutter_count 's/^cutter_times = 10 s, 16 s/cutter_times = 10 s/' \
    "46: [staged_reefing] 'cutter_times': stage 'staged_reefing' refused the system: 2 drag-area ratios and 1 cutter time: one of each per reefed stage"
check_bad cutter_with_previous 's/^cutter_times = 10 s, 16 s/cutter_times = 10 s, 10 s/' \
    "46: [staged_reefing] 'cutter_times': stage 'staged_reefing' refused the system: stage 2's cutters fire at 10 s, as the stage begins: it would not fill at all (to skip it, give it stage 1's ratio)"
check_bad cutter_at_stretch 's/^cutter_times = 10 s, 16 s/cutter_times = 0 s, 16 s/' \
    "46: [staged_reefing] 'cutter_times': stage 'staged_reefing' refused the system: stage 1's cutters fire at 0 s, as the stage begins"
check_bad overinflated 's/^drag_area_ratios = 0.06, 0.20/drag_area_ratios = 0.06, 0.5/; s/^overinflation = 1.1, 1.1, 1.1/overinflation = 1.1, 2.5, 1.1/' \
    "48: [staged_reefing] 'overinflation': stage 'staged_reefing' refused the system: reefed stage 2 over-inflates to 2.5 x 0.5 = 1.25 of (C_D S)_0"
check_bad ratio_full 's/^drag_area_ratios = 0.06, 0.20/drag_area_ratios = 0.06, 1.0/' \
    "45: [staged_reefing] 'drag_area_ratios': '1.0' is above the maximum 0.999999"
check_bad stage_values 's/^growth_exponents = 1, 1, 1/growth_exponents = 1, 1/' \
    "47: [staged_reefing] 'growth_exponents': stage 'staged_reefing' refused the system: 2 values for 3 stages"
check_bad no_exponent '/^growth_exponents/d' \
    "44: [staged_reefing] 'growth_exponents': stage 'staged_reefing' refused the system: not given, and canopy type 'ringsail' gives no growth exponent j (Knacke 1991 gives no j for the ringsail canopy): give growth_exponents, or [canopy] growth_exponent"

echo "staged: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
