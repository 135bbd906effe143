#!/bin/sh
# Opening-force methods side by side ([inflation] opening_force,
# design_load), through the real program: every method's F_o and C_k and
# the regime indicators in the CSV and JSON; Haak's F_o bit for bit what
# the default gives; design_load picks the table's F_o and the margins'
# load; a constant the canopy type does not give fails the case, naming
# it, until [canopy] gives it; bad input is file:line, exit 2; a law used
# outside the range of its data warns, naming the case.
#
# usage: opening_methods.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
unset CHUTEPERF_PLUGIN_PATH || true
ex=$root/conf/examples/cargo-28ft-methods.ini
check_base=$ex
# without [inflation]'s two keys: the report's method alone
sed '/^opening_force/d; /^design_load/d' "$ex" >"$work/haak.ini"

"$exe" run "$ex" --format csv >"$work/all.csv" 2>"$work/err"
"$exe" run "$work/haak.ini" --format csv >"$work/haak.csv" 2>>"$work/err"
missing=""
for c in f_o_haak_lbf ck_haak f_o_infinite_mass_lbf ck_infinite_mass f_o_pflanz_lbf ck_pflanz \
         f_o_ludtke_lbf ck_ludtke f_o_momentum_impulse_lbf ck_momentum_impulse mass_ratio_a \
         mass_ratio_rm fill_distance_n froude; do
    v=$(col "$work/all.csv" $c)
    case $v in NO_COLUMN | "") missing="$missing $c" ;; esac
done
[ -z "$missing" ] && ok "opening_force = all: F_o and C_k of five methods and four regime indicators" ||
    bad "missing columns:$missing"
[ "$(col "$work/all.csv" f_o_haak_lbf)" = "$(col "$work/haak.csv" f_o_lbf)" ] &&
    [ "$(col "$work/all.csv" t_f_s)" = "$(col "$work/haak.csv" t_f_s)" ] &&
    ok "haak's F_o beside the others is the default's, digit for digit" || bad "haak differs"
[ "$(col "$work/haak.csv" f_o_pflanz_lbf)" = NO_COLUMN ] && [ "$(col "$work/haak.csv" froude)" = NO_COLUMN ] &&
    ok "the default (haak) adds no column" || bad "default columns"
# design_load = max: the contract's f_o and the margin are the largest method's.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i }
    NR == 2 { m = 0; split("f_o_haak_lbf f_o_infinite_mass_lbf f_o_pflanz_lbf f_o_ludtke_lbf f_o_momentum_impulse_lbf", k, " ");
              for (j in k) if ($h[k[j]] + 0 > m) m = $h[k[j]] + 0;
              ms = $h["line_strength_lbf"] / (1.5 * m) - 1;
              d = ms - $h["margin_f_o"];
              exit !($h["f_o_lbf"] + 0 == m && d < 1e-9 && d > -1e-9) }' "$work/all.csv" &&
    ok "design_load = max: F_o and the lines' margin are the largest method's" || bad "design_load max"
# The methods' own arithmetic, from the columns: pflanz = C_x X_1 with
# X_1 = Haak's x (K = 1, j = pflanz_n = 2); C_k = F_o / (q S): the same
# ratio for every method.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i }
    NR == 2 { r1 = $h["f_o_pflanz_lbf"] / $h["f_o_haak_lbf"]; r2 = $h["ck_pflanz"] / $h["ck_haak"];
              exit !(r1 - 1.7 < 1e-9 && r1 - 1.7 > -1e-9 && r2 - r1 < 1e-9 && r2 - r1 > -1e-9 &&
                     $h["ck_infinite_mass"] == 1.7) }' "$work/all.csv" &&
    ok "pflanz = 1.7 x haak's (C_x X_1, X_1 = Pflanz x), infinite_mass C_k = C_x" || bad "method ratios"
# design_load = pflanz: the table's F_o is pflanz's.
sed 's/^design_load = max/design_load = pflanz/' "$ex" >"$work/pflanz.ini"
"$exe" run "$work/pflanz.ini" --format csv >"$work/p.csv" 2>"$work/err" &&
    [ "$(col "$work/p.csv" f_o_lbf)" = "$(col "$work/p.csv" f_o_pflanz_lbf)" ] &&
    ok "design_load = pflanz: F_o is pflanz's" || bad "design_load pflanz"
# JSON: every method's force and C_k, with units
"$exe" run "$ex" --format json --units si >"$work/all.json" 2>"$work/err" &&
    grep -q '"f_o_ludtke": {"value": [0-9.e+]*, "unit": "N"}' "$work/all.json" &&
    grep -q '"ck_momentum_impulse": {"value": [0-9.e+]*, "unit": ""}' "$work/all.json" &&
    grep -q '"opening_force": \["haak", "infinite_mass", "pflanz", "ludtke", "momentum_impulse"\], "design_load": "max"' "$work/all.json" &&
    ok "JSON: per-method F_o (N) and C_k; the parameters as given" || bad "JSON methods"

# [conditions] path_angle: momentum_impulse counts the gravity along the
# path, C_k += A g t_f sin(theta) / (V_s I_F) (I_F = 0.5 at this R_m > 0.1);
# no other method moves.
sed 's/^speeds = 130 kt/speeds = 130 kt\npath_angle = 30 deg/' "$ex" >"$work/angle.ini"
"$exe" run "$work/angle.ini" --format csv >"$work/angle.csv" 2>"$work/err" &&
    awk -F, -v z="$(col "$work/all.csv" ck_momentum_impulse)" -v w="$(col "$work/angle.csv" ck_momentum_impulse)" \
        -v a="$(col "$work/all.csv" mass_ratio_a)" -v tf="$(col "$work/all.csv" t_f_s)" -v vs="$(col "$work/all.csv" v_s_fts)" \
        'BEGIN { d = a * 9.80665 * tf * 0.5 / (vs * 0.3048 * 0.5); e = w - z - d; exit !(e < 1e-9 && e > -1e-9 && d > 0.01) }' &&
    [ "$(col "$work/angle.csv" f_o_pflanz_lbf)" = "$(col "$work/all.csv" f_o_pflanz_lbf)" ] &&
    [ "$(col "$work/angle.csv" f_o_haak_lbf)" = "$(col "$work/all.csv" f_o_haak_lbf)" ] &&
    ok "path_angle = 30 deg: momentum_impulse gains A g t_f sin(theta) / (V_s I_F), the others unchanged" ||
    bad "path_angle: $(col "$work/angle.csv" ck_momentum_impulse) vs $(col "$work/all.csv" ck_momentum_impulse)"
# The range warning is the filling law's, whichever stage fills by it: the
# G-11A as a ringsail (n = 7) warns at the cases below 150 ft/s only.
sed 's/^type = flat_circular/type = ringsail\nfill_constant = 7/' "$root/conf/systems/g11a.ini" >"$work/g11a_rs.ini"
"$exe" run "$work/g11a_rs.ini" --format csv >"$work/rs.csv" 2>"$work/err"
slow=$(awk -F, 'NR > 1 && $5 < 150' "$work/rs.csv" | wc -l)
# (the first 3 of a kind printed, the rest counted: issue 24)
shown=$((slow < 3 ? slow : 3))
[ "$slow" -gt 3 ] && [ "$(grep -v 'more warnings like' "$work/err" | grep -c "reefed: t_f = n D_o / V_s (Knacke 1991, 5.5) at V_s = [0-9]* ft/s, outside the 150-500 ft/s")" -eq "$shown" ] &&
    grep -q "^chuteperf: warning: $((slow - 3)) more warnings like '.*reefed: t_f = n D_o / V_s .*' ($slow in all; the first 3 printed)" "$work/err" &&
    ok "reefed with t_f = n D_o / V_s: a warning for each of its $slow cases below 150 ft/s (3 printed, the rest counted)" || bad "reefed range warning"

# [reefed] takes the methods too, under finite mass (the G-11A).
sed 's/^delay = 2 s/delay = 2 s\nopening_force = all/' "$root/conf/systems/g11a.ini" >"$work/g11a_all.ini"
"$exe" run "$work/g11a_all.ini" --format csv >"$work/g.csv" 2>"$work/err"
[ "$(col "$work/g.csv" f_o_haak_lbf)" = "$(col "$work/g.csv" f_o_lbf)" ] &&
    [ "$(col "$work/g.csv" mass_ratio_a)" != NO_COLUMN ] && [ -n "$(col "$work/g.csv" f_o_ludtke_lbf)" ] &&
    ok "[reefed] opening_force = all: every method beside haak's F_o, and the regime" || bad "reefed methods"

# Bad input: file:line, exit 2 (check_bad, tests/e2e/lib.sh)
check_bad angle_no_unit 's/^speeds = 130 kt/speeds = 130 kt\npath_angle = 30/' \
    "15: [conditions] 'path_angle': '30': an angle needs its unit: deg or rad (30 deg, 0.5 rad)"
check_bad angle_far 's/^speeds = 130 kt/speeds = 130 kt\npath_angle = 100 deg/' \
    "15: [conditions] 'path_angle': '100 deg' is outside -90 deg to 90 deg below the horizontal"
check_bad angle_unit 's/^speeds = 130 kt/speeds = 130 kt\npath_angle = 30 ft/' \
    "15: [conditions] 'path_angle': '30 ft': an angle's unit is deg or rad"
check_bad unknown_method 's/^opening_force = all/opening_force = haak, pflans/' \
    "43: [inflation] 'opening_force': 'pflans' is not one of: haak, infinite_mass, pflanz, ludtke, momentum_impulse, or all (did you mean 'pflanz'?)"
check_bad twice 's/^opening_force = all/opening_force = haak, pflanz, haak/' \
    "43: [inflation] 'opening_force': 'haak' is given twice"
check_bad empty_item 's/^opening_force = all/opening_force = haak,, pflanz/' \
    "43: [inflation] 'opening_force': an empty item"
check_bad design_not_listed 's/^opening_force = all/opening_force = haak, ludtke/; s/^design_load = max/design_load = pflanz/' \
    "44: [inflation] 'design_load': stage 'inflation' refused the system: 'pflanz' is not one of the methods opening_force computes"
# design_load left out is haak: with opening_force lacking haak, said so,
# at the section's line (the key is not in the file).
check_bad design_default 's/^opening_force = all/opening_force = ludtke/; /^design_load/d' \
    "42: [inflation] 'design_load': stage 'inflation' refused the system: 'haak' (design_load's default) is not one of the methods opening_force computes: add it there, or give design_load one of them, max or max_finite"
# An item longer than a choice can be is quoted cut at 64 characters.
check_bad long_item 's/^opening_force = all/opening_force = pppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppp/' \
    "43: [inflation] 'opening_force': 'pppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppp' is not one of"
check_bad all_in_list 's/^opening_force = all/opening_force = pflanz, all/' \
    "43: [inflation] 'opening_force': 'all' stands alone: it means every one of them"
check_bad upper_case 's/^opening_force = all/opening_force = ALL/' \
    "43: [inflation] 'opening_force': 'ALL' is not one of: haak, infinite_mass, pflanz, ludtke, momentum_impulse, or all (did you mean 'all'?)"
check_bad design_upper 's/^design_load = max/design_load = MAX/' \
    "44: [inflation] 'design_load': 'MAX' is not one of: haak, infinite_mass, pflanz, ludtke, momentum_impulse, max, max_finite (did you mean 'max'?)"
check_bad design_unknown 's/^design_load = max/design_load = biggest/' \
    "44: [inflation] 'design_load': 'biggest' is not one of: haak, infinite_mass, pflanz, ludtke, momentum_impulse, max, max_finite"
check_bad cx_low 's/^pack_drag_area = 1.5 ft^2/pack_drag_area = 1.5 ft^2\ncx = 0.9/' \
    "28: [canopy] 'cx': '0.9' is below the minimum 1"

# A constant the type does not give: the case fails naming it; [canopy]
# growth_exponent gives it (and its source is the file's line).
sed 's/^type = flat_circular/type = ringsail\nfill_constant = 7/' "$ex" >"$work/ringsail.ini"
"$exe" run "$work/ringsail.ini" --format csv >"$work/out" 2>"$work/err"
[ $? -eq 1 ] && grep -q "opening_force = pflanz needs the growth exponent j, which canopy type 'ringsail' does not give (Knacke 1991 gives no j for the ringsail canopy): give \[canopy\] growth_exponent" "$work/err" &&
    ok "ringsail without j: the case fails, naming the constant and the key" || bad "j not given"
sed 's/^type = flat_circular/type = ringsail\nfill_constant = 7\ngrowth_exponent = 1/' "$ex" >"$work/ringsail_j.ini"
"$exe" run "$work/ringsail_j.ini" --format csv >"$work/rj.csv" 2>"$work/err" &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i }
        NR == 2 { exit !($h["ck_infinite_mass"] == 1.1 && $h["f_o_ludtke_lbf"] > 0) }' "$work/rj.csv" &&
    ok "[canopy] growth_exponent = 1 for a ringsail: computed, C_x 1.1 the type's" || bad "j given"
sed 's/^pack_drag_area = 1.5 ft^2/pack_drag_area = 1.5 ft^2\ncx = 1.2/' "$ex" >"$work/cx.ini"
"$exe" run "$work/cx.ini" --format csv >"$work/cx.csv" 2>"$work/err" &&
    [ "$(col "$work/cx.csv" ck_infinite_mass)" = 1.2 ] &&
    [ "$(col "$work/cx.csv" f_o_haak_lbf)" = "$(col "$work/all.csv" f_o_haak_lbf)" ] &&
    ok "[canopy] cx = 1.2 replaces the type's 1.7; haak's F_o unchanged" || bad "cx given"
# mass = infinite: only the methods without a load mass
sed 's/^\[inflation\]/[inflation]\nmass = infinite\nxk = 1.05/; /^k_factor/d' "$ex" >"$work/inf.ini"
"$exe" check "$work/inf.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "mass = infinite has no load whose mass slows the opening: its methods are haak and infinite_mass" "$work/err" &&
    ok "mass = infinite with opening_force = all: refused" || bad "infinite mass methods"

# Knacke's t_f = n D_o / V_s outside 150-500 ft/s: a warning naming the
# case and the law, the numbers still given.
sed 's/^type = flat_circular/type = ringsail\nfill_constant = 7\ngrowth_exponent = 1/; s/^speeds = 130 kt/speeds = 60 kt, 130 kt/' "$ex" >"$work/slow.ini"
"$exe" run "$work/slow.ini" --format csv >"$work/out" 2>"$work/err"
[ $? -eq 0 ] && [ "$(grep -c 'warning' "$work/err")" -ge 1 ] &&
    grep -q "chuteperf: warning: $work/slow.ini: case 1000 ft, 60 kt: inflation: t_f = n D_o / V_s (Knacke 1991, 5.5) at V_s = [0-9]* ft/s, outside the 150-500 ft/s its constants are given for" "$work/err" &&
    ! grep -q "case 1000 ft, 130 kt: inflation: t_f" "$work/err" &&
    ok "V_s below 150 ft/s with t_f = n D_o / V_s: a warning for that case only" || bad "range warning"

# design_load = max_finite: the largest method but infinite mass's, which
# bounds the others and would always win max (issue 24).
sed 's/^design_load = max/design_load = max_finite/' "$ex" >"$work/maxf.ini"
"$exe" run "$work/maxf.ini" --format csv >"$work/maxf.csv" 2>"$work/err" &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i }
        NR == 2 { m = 0; split("f_o_haak_lbf f_o_pflanz_lbf f_o_ludtke_lbf f_o_momentum_impulse_lbf", k, " ");
                  for (j = 1; j <= 4; j++) if ($h[k[j]] + 0 > m) m = $h[k[j]] + 0
                  exit !($h["f_o_lbf"] + 0 == m && m < $h["f_o_infinite_mass_lbf"] + 0) }' "$work/maxf.csv" &&
    ok "design_load = max_finite: F_o is the largest finite-mass method's ($(col "$work/maxf.csv" f_o_lbf) lbf, infinite mass $(col "$work/maxf.csv" f_o_infinite_mass_lbf))" ||
    bad "max_finite: $(cat "$work/maxf.csv")"
check_bad max_finite_none 's/^opening_force = all/opening_force = infinite_mass/; s/^design_load = max/design_load = max_finite/' \
    "44: [inflation] 'design_load': stage 'inflation' refused the system: max_finite is the largest of the finite-mass methods, and opening_force computes none"
# Infinite mass does not bound haak where K > C_x (docs/opening-loads.md): a
# ribbon canopy (C_x 1.05) with K = 1.3 and x = 1 gives haak K / C_x times M1,
# and max takes it.
sed 's/^type = flat_circular/type = ribbon/; s/^k_factor = 1.0/k_factor = 1.3/; s/^drag_coefficient = 0.75/drag_coefficient = 0.5/' "$ex" >"$work/rib.ini"
printf 'x = 1\n' >>"$work/rib.ini"
"$exe" run "$work/rib.ini" --format csv >"$work/rib.csv" 2>"$work/err" &&
    rel "$(col "$work/rib.csv" f_o_haak_lbf)" "$(awk -v m="$(col "$work/rib.csv" f_o_infinite_mass_lbf)" 'BEGIN { printf "%.12g", m * 1.3 / 1.05 }')" &&
    [ "$(col "$work/rib.csv" f_o_lbf)" = "$(col "$work/rib.csv" f_o_haak_lbf)" ] &&
    ok "K 1.3 > C_x 1.05: haak is 1.3/1.05 of infinite mass, and max takes it" || bad "haak above infinite mass: $(cat "$work/err")"
# A method outside its range (momentum-impulse's C_k not positive for a
# heavy load climbing): its column empty and a warning naming the method and
# the path angle; the other methods and the design load stand.  As the
# design load, the case fails, naming it.
sed 's/^speeds = 130 kt/speeds = 60 kt\npath_angle = -80 deg/; s/^weight = 500 lb/weight = 5000 lb/' "$ex" >"$work/climb.ini"
"$exe" run "$work/climb.ini" --format csv >"$work/climb.csv" 2>"$work/err"
rc=$?
[ $rc -eq 0 ] && [ -z "$(col "$work/climb.csv" f_o_momentum_impulse_lbf)" ] && [ -z "$(col "$work/climb.csv" ck_momentum_impulse)" ] &&
    [ -n "$(col "$work/climb.csv" f_o_pflanz_lbf)" ] && [ -n "$(col "$work/climb.csv" f_o_lbf)" ] && [ -z "$(col "$work/climb.csv" error)" ] &&
    grep -q "warning: .*climb.ini: case 1000 ft, 60 kt: inflation: opening_force = momentum_impulse has no value: C_k = .* path angle theta = -80 deg below the horizontal (climbing" "$work/err" &&
    ok "momentum-impulse outside its range: an empty column and a warning naming the path angle; the case computed" ||
    bad "momentum-impulse out of range (exit $rc): $(cat "$work/climb.csv")"
sed 's/^design_load = max/design_load = momentum_impulse/' "$work/climb.ini" >"$work/climb_mi.ini"
"$exe" run "$work/climb_mi.ini" --format csv >"$work/climb_mi.csv" 2>"$work/err"
[ $? -eq 1 ] && grep -q "inflation: design_load = momentum_impulse: opening_force = momentum_impulse has no value" "$work/err" &&
    ok "momentum-impulse as the design load outside its range: the case fails, saying why" || bad "design load momentum-impulse: $(cat "$work/err")"
echo "opening: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
