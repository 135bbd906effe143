#!/bin/sh
# The simulation's opening force as a number to sign (issue 22), and the
# closed form's own range:
#   - F_o, F_s and f_max of every case of every shipped system and example
#     change by less than 0.2 % between --tolerance 1e-8 and 1e-12, and by
#     less than 1 % when the launch speed changes by 1e-6 relative;
#   - halving or doubling the lines' damping moves no case's F_o by 10 %;
#   - run's closed_form_valid: no (with its reasons) for a payload whose F_o
#     is below its weight, for the rocket example; yes for the T-10 at 120 kt;
#     the warning once per system; sweep has the columns too;
#   - run --ground-check keeps the declared results; simulate carries them;
#   - [lines] material, hysteresis, damping_ratio and [canopy] growth_by,
#     added_mass_coefficient refused where wrong, naming file, line and key;
#   - a terminal velocity given that the load's drag area does not give is
#     warned about (the HALO file), naming both;
#   - the history's velocity components are its speeds'.
#
# usage: simulate_fidelity.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
unset CHUTEPERF_PLUGIN_PATH || true

# plain FILE: the CSV with a quoted first field (a name may hold commas) set
# aside, so that awk -F, reads it
plain() { sed -E 's/^"([^"]|"")*"/name/' "$1"; }
# values FILE COLUMN: that column of every row, one per line
values() { plain "$1" | awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next } { print (c ? $c : "NO_COLUMN") }'; }
# worst A B: the largest |a/b - 1| over the rows of two one-column files
worst() { paste "$1" "$2" | awk '{ if ($1 == "" && $2 == "") next; if ($2 == 0 || $2 == "") { w = 1e9; next }
    d = $1 / $2 - 1; if (d < 0) d = -d; if (d > w) w = d } END { printf "%.3g\n", w + 0 }'; }

files=$(ls "$root"/conf/systems/*.ini "$root"/conf/examples/*.ini)
tol_worst=0
speed_worst=0
damp_worst=0
for f in $files; do
    b=$(basename "$f" .ini)
    "$exe" simulate "$f" --format csv >"$work/$b.base" 2>/dev/null &&
        "$exe" simulate "$f" --format csv --tolerance 1e-8 >"$work/$b.t8" 2>/dev/null &&
        "$exe" simulate "$f" --format csv --tolerance 1e-12 >"$work/$b.t12" 2>/dev/null
    rc=$?
    # the file's speeds, each raised by 1e-6 relative (in ft/s, as run's JSON gives them)
    speeds=$("$exe" run "$f" --format json 2>/dev/null |
        sed -n 's/.*"speeds": {"value": \[\([^]]*\)\], "unit": "ft\/s"}.*/\1/p' | head -1 |
        awk -F', *' '{ for (i = 1; i <= NF; i++) printf "%s%.12g ft/s", (i > 1 ? ", " : ""), $i * (1 + 1e-6) }')
    if [ -n "$speeds" ]; then
        "$exe" simulate "$f" --format csv --speeds "$speeds" >"$work/$b.v" 2>/dev/null || rc=1
    else
        cp "$work/$b.base" "$work/$b.v"
    fi
    "$exe" simulate "$f" --format csv --set lines.damping_ratio=0.05925 >"$work/$b.dlo" 2>/dev/null &&
        "$exe" simulate "$f" --format csv --set lines.damping_ratio=0.237 >"$work/$b.dhi" 2>/dev/null || rc=1
    if [ $rc -ne 0 ]; then
        bad "$b: a simulation failed"
        continue
    fi
    rows=$(($(wc -l <"$work/$b.base") - 1))
    # (every case has its forces: no check below passes on empty columns)
    plain "$work/$b.base" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { if (!($c["f_o_lbf"] > 0 && $c["f_s_lbf"] > 0 && $c["f_max_lbf"] >= $c["f_o_lbf"])) bad = 1 }
        END { exit bad || NR < 2 }' || bad "$b: a case without F_o, F_s or f_max >= F_o"
    for q in f_o_lbf f_s_lbf f_max_lbf; do
        values "$work/$b.t8" $q >"$work/a"
        values "$work/$b.t12" $q >"$work/c"
        w=$(worst "$work/a" "$work/c")
        tol_worst=$(awk -v a="$w" -v b="$tol_worst" 'BEGIN { print (a > b ? a : b) }')
        values "$work/$b.v" $q >"$work/a"
        values "$work/$b.base" $q >"$work/c"
        w2=$(worst "$work/a" "$work/c")
        speed_worst=$(awk -v a="$w2" -v b="$speed_worst" 'BEGIN { print (a > b ? a : b) }')
        if awk -v a="$w" -v b="$w2" 'BEGIN { exit !(a < 0.002 && b < 0.01) }' && [ "$rows" -gt 0 ]; then
            :
        else
            bad "$b: $q moves $w between --tolerance 1e-8 and 1e-12, $w2 with the speed 1e-6 higher"
        fi
    done
    values "$work/$b.base" f_o_lbf >"$work/c"
    for d in dlo dhi; do
        values "$work/$b.$d" f_o_lbf >"$work/a"
        w=$(worst "$work/a" "$work/c")
        damp_worst=$(awk -v a="$w" -v b="$damp_worst" 'BEGIN { print (a > b ? a : b) }')
        awk -v a="$w" 'BEGIN { exit !(a < 0.1) }' || bad "$b: the damping halved or doubled moves F_o by $w"
    done
done
ok "every shipped case: F_o, F_s, f_max within $tol_worst between tolerances 1e-8 and 1e-12, $speed_worst with the speed 1e-6 higher; the damping halved or doubled moves F_o by at most $damp_worst"

# ---- where the closed form holds ----
cat >"$work/payload.ini" <<'INI'
[system]
name = 10 kg payload, 2 m hemispherical canopy
chain = free_fall, pilot_chute, line_deployment, inflation, descent
[conditions]
release_altitudes = 4000 ft
height_above_ground = 3000 ft
speeds = 10 m/s
[load]
weight = 10 kg
drag_area = 0.01 m^2
[canopy]
type = hemispherical
nominal_diameter = 2 m
drag_coefficient = 0.6
k_factor = 1.0
canopy_weight = 0.3 kg
parachute_weight = 0.4 kg
pack_drag_area = 0.01 m^2
growth_exponent = 2
[lines]
count = 8
strength = 550 lbf
length = 2 m
elongation = 30 %
[free_fall]
terminal_velocity = from_conditions
[pilot_chute]
diameter = 18 in
filling_time = neglected
drag_joins_pack = no
[line_deployment]
snatch_force = yes
INI
"$exe" run "$work/payload.ini" --format csv >"$work/p.csv" 2>"$work/err"
if [ $? -eq 0 ] && [ "$(values "$work/p.csv" closed_form_valid)" = no ] &&
    values "$work/p.csv" closed_form_reason | grep -q below_weight &&
    values "$work/p.csv" closed_form_reason | grep -q low_froude &&
    awk -v f="$(values "$work/p.csv" f_o_over_weight)" 'BEGIN { exit !(f < 1) }' &&
    [ "$(grep -c 'outside the range where the closed form holds' "$work/err")" -eq 1 ] &&
    has err 'F_o is 0.[0-9]* times the suspended weight, below it' && has err 'chuteperf simulate'; then
    ok "a 10 kg payload whose F_o is below its weight: closed_form_valid no, its reasons, one warning"
else
    bad "payload below its weight: $(head -2 "$work/p.csv" | tail -1 | cut -c1-200)"
fi
"$exe" run "$work/payload.ini" >"$work/p.table" 2>/dev/null
grep -q '^ *closed form outside its range: .*below it' "$work/p.table" &&
    ok "the table says so under the case" || bad "table note"
"$exe" run "$root/conf/examples/rocket-apogee.ini" --format json >"$work/r.json" 2>"$work/err"
if grep -q '"closed_form_valid": false' "$work/r.json" && grep -q '"closed_form_reason": "low_froude+gravity"' "$work/r.json" &&
    grep -q '"froude_number": {"value": 10\.' "$work/r.json"; then
    ok "the rocket example: closed_form_valid false (JSON), low Froude number and gravity"
else
    bad "rocket example: $(grep -o '"closed_form": {[^}]*}' "$work/r.json" | head -1)"
fi
"$exe" run "$root/conf/systems/t10.ini" --altitudes 6500ft --speeds '60 kt, 120 kt' --format csv >"$work/t.csv" 2>"$work/err"
if [ "$(values "$work/t.csv" closed_form_valid | tr '\n' ' ')" = "no yes " ] &&
    [ "$(grep -c 'warning: .*t10.ini: 1 of 2 cases lie outside' "$work/err")" -eq 1 ]; then
    ok "the T-10: outside at 60 kt (gravity, Froude number), within at 120 kt"
else
    bad "T-10 validity: $(values "$work/t.csv" closed_form_valid | tr '\n' ' ') $(cat "$work/err")"
fi
if "$exe" sweep "$root/conf/systems/t10.ini" --vary 'load.weight=200 lb, 300 lb' --altitudes 6500ft --speeds 60kt --format csv >"$work/s.csv" 2>"$work/err" &&
    [ "$(values "$work/s.csv" closed_form_valid | tr '\n' ' ')" = "no no " ] && has err '2 of 2 cases lie outside'; then
    ok "sweep: the closed form's columns and one warning"
else
    bad "sweep validity"
fi

# ---- declared results: --ground-check keeps them, simulate carries them ----
for ex in cargo-28ft-methods ringsail-3-stage; do
    f=$root/conf/examples/$ex.ini
    "$exe" run "$f" --format csv >"$work/a.csv" 2>/dev/null
    "$exe" run "$f" --ground-check --format csv >"$work/g.csv" 2>/dev/null
    "$exe" simulate "$f" --format csv >"$work/s.csv" 2>/dev/null
    cols=$(head -1 "$work/a.csv" | tr ',' '\n' | awk 'f { print } /^v0_kt$/ { f = 1 }' | grep -v -e froude_number -e gravity_speed_change -e f_o_over_weight -e closed_form)
    n=0
    miss=""
    for c in $cols; do
        a=$(values "$work/a.csv" "$c" | head -1)
        g=$(values "$work/g.csv" "$c" | head -1)
        s=$(values "$work/s.csv" "$c" | head -1)
        n=$((n + 1))
        [ "$a" = "$g" ] && [ "$a" = "$s" ] || miss="$miss $c($a/$g/$s)"
    done
    if [ "$n" -gt 3 ] && [ -z "$miss" ] && [ "$(values "$work/g.csv" opens_above_ground | head -1)" = yes ]; then
        ok "$ex: --ground-check keeps its $n declared results, simulate carries them"
    else
        bad "$ex: declared results:$miss"
    fi
done
f=$root/conf/examples/ringsail-3-stage.ini
"$exe" simulate "$f" --format csv >"$work/s.csv" 2>/dev/null
if plain "$work/s.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { for (k = 1; k <= 3; k++) if (!($c["reefed_stage_" k "_load_lbf"] > 0)) bad = 1
          for (k = 1; k <= 2; k++) if (!($c["tension_at_cut_" k "_lbf"] > 0)) bad = 1
          if (!($c["t_reefed_stage_2_load_from_line_stretch_s"] > $c["t_reefed_stage_1_load_from_line_stretch_s"])) bad = 1
          if ($c["f_o_lbf"] + 0 < $c["reefed_stage_1_load_lbf"] - 1e-6) bad = 1 }
        END { exit bad }'; then
    ok "simulate: each reefed stage's load, its time from line stretch, the tension at each cut"
else
    bad "reefed stages' columns: $(head -1 "$work/s.csv" | tr ',' '\n' | grep -c reefed_stage)"
fi

# ---- the keys of the simulation's models ----
t10=$root/conf/systems/t10.ini
model_bad() {
    name=$1
    shift
    awk -v add="$1" '{ print } /^\[lines\]$/ && add != "" { print add }' "$t10" >"$work/$name.ini"
    shift
    "$exe" check "$work/$name.ini" >"$work/out" 2>"$work/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -qF -- "$work/$name.ini:$1" "$work/err"; then ok "$name: exit 2, $1"; else bad "$name: exit $rc"; fi
}
line=$(awk '/^\[lines\]$/ { print NR + 1 }' "$t10")
model_bad custom_bare 'material = custom' "$line: [lines] 'material': custom needs 'hysteresis'"
model_bad material_typo 'material = nylom' "$line: [lines] 'material':"
model_bad both 'hysteresis = 0.5
damping_ratio = 0.2' "$((line + 1)): [lines] 'damping_ratio' and 'hysteresis' both"
model_bad hysteresis_high 'hysteresis = 1.2' "$line: [lines] 'hysteresis':"
model_bad damping_zero 'damping_ratio = 0' "$line: [lines] 'damping_ratio':"
awk '{ print } /^\[canopy\]$/ { print "growth_by = clock" }' "$t10" >"$work/gb.ini"
"$exe" check "$work/gb.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && has err "gb.ini:[0-9]*: \[canopy\] 'growth_by':" && ok "growth_by = clock: refused" || bad "growth_by"
awk '{ print } /^\[canopy\]$/ { print "added_mass_coefficient = -1" }' "$t10" >"$work/ka.ini"
"$exe" check "$work/ka.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && has err "ka.ini:[0-9]*: \[canopy\] 'added_mass_coefficient':" && ok "added_mass_coefficient -1: refused" || bad "k_a"
# a hysteresis given is the damping's: 0.5, nylon's, gives its F_s; a custom
# material with it the same
one="--altitude 6500ft --speed 120kt --format csv"
"$exe" simulate "$t10" $one >"$work/a.csv" 2>"$work/err.a"
"$exe" simulate "$t10" $one --set lines.material=custom --set lines.hysteresis=0.5 >"$work/b.csv" 2>"$work/err.b"
"$exe" simulate "$t10" $one --set lines.material=kevlar >"$work/c.csv" 2>/dev/null
if [ "$(col "$work/a.csv" f_s_lbf)" = "$(col "$work/b.csv" f_s_lbf)" ] &&
    [ "$(col "$work/a.csv" f_s_lbf)" != "$(col "$work/c.csv" f_s_lbf)" ] &&
    grep -q 'material nylon: its hysteresis 0.50 .* is an estimate' "$work/err.a" && ! grep -q estimate "$work/err.b"; then
    ok "nylon's estimate warned of; a measured hysteresis given is not, and gives the same damping"
else
    bad "materials: $(col "$work/a.csv" f_s_lbf) $(col "$work/b.csv" f_s_lbf) $(col "$work/c.csv" f_s_lbf)"
fi
"$exe" simulate "$root/conf/systems/extraction-15ft.ini" $one >/dev/null 2>"$work/err"
grep -q "type ringslot gives no added-mass coefficient k_a: the air the canopy encloses is not counted" "$work/err" &&
    ok "a slotted canopy without k_a: the simulation says the air is not counted" || bad "k_a warning"

# ---- a terminal velocity the drag area does not give ----
"$exe" run "$root/conf/systems/halo.ini" >/dev/null 2>"$work/err"
[ "$(grep -c "free_fall: the terminal velocity given as the case's speed, [0-9.]* ft/s ([0-9.]* m/s), differs by -4[0-9] % from the [0-9.]* ft/s" "$work/err")" -eq 3 ] &&
    ok "HALO: each case warns that its V_T is not the drag area's, naming both" || bad "HALO V_T warning"
sed 's/^terminal_velocity = .*/terminal_velocity = computed/' "$root/conf/systems/halo.ini" >"$work/vt.ini"
"$exe" run "$work/vt.ini" >/dev/null 2>"$work/err"
! grep -q "differs by" "$work/err" && ok "a computed V_T: no such warning" || bad "computed V_T warned"

# ---- the history's velocity components ----
"$exe" simulate "$t10" --altitude 6500ft --speed 120kt --history "$work/h.csv" -o /dev/null 2>/dev/null
if awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { d = sqrt($c["vx_load_fts"]^2 + $c["vz_load_fts"]^2) - $c["v_load_fts"]
          e = sqrt($c["vx_canopy_fts"]^2 + $c["vz_canopy_fts"]^2) - $c["v_canopy_fts"]
          if (d * d > 1e-12 * (1 + $c["v_load_fts"]^2) || e * e > 1e-12 * (1 + $c["v_canopy_fts"]^2)) bad = 1; n++ }
        END { exit bad || n < 100 }' "$work/h.csv"; then
    ok "--history: vx and vz of load and canopy give their speeds"
else
    bad "--history velocity components"
fi

# ---- f_max is the largest tension of all: no force simulate reports above
# it (F_s, F_o, each stage's peak tension, each reefed stage's load), at the
# lines' own damping and at the ends of its range (heavily damped lines jump
# to their largest tension the instant they go taut: no local maximum) ----
above=0
for f in $files; do
    b=$(basename "$f" .ini)
    for set in "" "lines.damping_ratio=0.9" "lines.hysteresis=0.95" "lines.damping_ratio=0.001"; do
        if [ -n "$set" ]; then
            "$exe" simulate "$f" --format csv --set "$set" >"$work/fm.csv" 2>/dev/null || { bad "$b $set: simulate failed"; continue; }
        else
            cp "$work/$b.base" "$work/fm.csv"
        fi
        n=$(plain "$work/fm.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "f_max_lbf") m = i;
                else if ($i == "f_s_lbf" || $i == "f_o_lbf" || $i ~ /^peak_tension_.*_lbf$/ || $i ~ /^reefed_stage_[0-9]*_load_lbf$/) c[i] = 1; next }
            { for (i in c) if ($i != "" && $i > $m * (1 + 1e-9)) { bad++; print FILENAME, NR, i > "/dev/stderr" } ; rows++ }
            END { print (m && rows ? bad + 0 : -1) }')
        if [ "$n" != 0 ]; then
            bad "$b ${set:-(its own lines)}: $n cases report a tension above f_max"
            above=1
        fi
    done
done
[ $above -eq 0 ] && ok "every shipped case, 4 dampings: no reported tension above f_max"
# one of them checked by hand: the T-10 with hysteresis 0.95 at 60 kt, where
# f_max is the jump at line stretch, the snatch
"$exe" simulate "$t10" --altitude 6500ft --speed 60kt --set lines.hysteresis=0.95 --format csv >"$work/j.csv" 2>/dev/null
fm=$(values "$work/j.csv" f_max_lbf) pi=$(values "$work/j.csv" peak_tension_inflation_lbf) cause=$(values "$work/j.csv" f_max_cause)
fs=$(values "$work/j.csv" f_s_lbf) ms=$(values "$work/j.csv" margin_f_o)
awk -v a="$fm" -v b="$pi" -v s="$fs" 'BEGIN { exit !(a == b && a == s && a > 1000) }' && [ "$cause" = snatch ] &&
    ok "T-10, hysteresis 0.95: f_max = F_s = the jump at line stretch ($fm lbf), margin against it ($ms)" ||
    bad "T-10 hysteresis 0.95: f_max $fm, peak $pi, F_s $fs, cause $cause"

# ---- a climbing path loses speed to gravity: outside the closed form too ----
"$exe" run "$t10" --altitudes 6500ft --speeds 150kt --set 'conditions.path_angle=-90 deg' --format csv >"$work/out" 2>"$work/err" &&
    [ "$(values "$work/out" closed_form_valid)" = no ] && values "$work/out" closed_form_reason | grep -q gravity &&
    awk -v g="$(values "$work/out" gravity_speed_change)" 'BEGIN { exit !(g > 0.4) }' &&
    ok "a release climbing at 90 degrees: gravity_speed_change $(values "$work/out" gravity_speed_change) > 0.4, not valid" ||
    bad "climbing path: valid '$(values "$work/out" closed_form_valid)', change '$(values "$work/out" gravity_speed_change)'"

echo "fidelity: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
