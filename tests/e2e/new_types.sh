#!/bin/sh
# new takes each typical value from the canopy type first, and --units si
# writes SI values: for every canopy type `chuteperf list` names, both unit
# systems and every chain shape the project ships, the file new writes
# passes check and run; a ringsail file has the ringsail's C_D0 and growth
# exponent (1: slotted), not the T-10's 0.70 and the solid cloth's 2; an SI
# file has no quantity in an imperial unit, and runs to the same forces as
# the imperial one.
#
# usage: new_types.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
unset CHUTEPERF_PLUGIN_PATH || true

# the canopy types, as list names them
"$exe" list >"$work/list" 2>"$work/err"
types=$(sed -n '/^canopy types/,/^$/p' "$work/list" | awk 'NR > 1 && NF { print $1 }')
[ "$(echo "$types" | wc -w)" -ge 10 ] && ok "list: $(echo "$types" | wc -w) canopy types" ||
    bad "list: canopy types '$types'"

# the chain shapes the project ships
for f in "$root"/conf/systems/*.ini "$root"/conf/examples/*.ini; do
    sed -n 's/^chain = //p' "$f" | tr -d ' '
done | sort -u >"$work/shapes"

# an imperial quantity: a number and one of the units the notes write in
imperial='[0-9.] *(ft|ft\^2|ft/s|in|lb|lbf|lbs|kt|kts|knots|mph|slug)([^A-Za-z0-9_^/]|$)'

for shape in $(cat "$work/shapes"); do
    for type in $types; do
        for units in imperial si; do
            f=$work/new.ini
            rm -f "$f"
            "$exe" new --chain "$shape" --canopy "$type" --units "$units" -o "$f" >"$work/out" 2>"$work/err"
            rc=$?
            if [ $rc -eq 2 ] && [ ! -e "$f" ] && [ "$type" = ringslot ] &&
                grep -q "no file for --chain $shape --canopy ringslot passes check" "$work/err"; then
                # a ringslot canopy has no finite-mass filling law: a chain
                # that deploys the lines before a finite-mass inflation has
                # no file for it (new says so; nothing is written)
                ok "new $shape $type $units: refused, nothing written (no finite-mass law)"
                continue
            fi
            why=""
            [ $rc -eq 0 ] || why="new exit $rc"
            [ -z "$why" ] && ! "$exe" check "$f" >"$work/out" 2>"$work/err" && why="check failed"
            [ -z "$why" ] && ! "$exe" run "$f" >"$work/out" 2>"$work/err" && why="run failed"
            if [ -z "$why" ] && [ "$units" = si ]; then
                hit=$(grep -E "$imperial" "$f" | head -n 1)
                [ -n "$hit" ] && why="an imperial unit in the SI file: $hit"
            fi
            if [ -z "$why" ]; then
                ok "new $shape $type $units: check and run accept it"
            else
                bad "new $shape $type $units: $why"
            fi
        done
    done
done

# the ringsail's own typical values, with their sources
if expect 0 new --chain static_line,inflation,descent --canopy ringsail -o "$work/rs.ini"; then
    cd0=$(sed -n 's/^drag_coefficient = //p' "$work/rs.ini")
    j=$(sed -n 's/^;* *growth_exponent = //p' "$work/rs.ini")
    if [ "$cd0" = 0.8 ] && [ "$j" = 1 ] &&
        grep -q "^;   typical: 0.8; source: Knacke 1991, Table 5-2.*(canopy type ringsail)$" "$work/rs.ini" &&
        grep -q "^;   typical: 1; source: Knacke 1991, Fig. 5-51: 1 for slotted canopies" "$work/rs.ini" &&
        grep -q "^; fill_constant = 7$" "$work/rs.ini" && grep -q "^; cx = 1.1$" "$work/rs.ini"; then
        ok "new --canopy ringsail: C_D0 0.8 and j = 1, the ringsail's, with their sources"
    else
        bad "new --canopy ringsail: drag_coefficient '$cd0', growth_exponent '$j'"
    fi
else
    bad "new --canopy ringsail"
fi
# staged reefing reads j: the ringsail's, given, in the file's [canopy]
if expect 0 new --chain extraction,line_deployment,staged_reefing,descent --canopy ringsail -o "$work/rs3.ini" &&
    expect 0 run "$work/rs3.ini" && grep -q "^drag_coefficient = 0.8$" "$work/rs3.ini"; then
    ok "new staged reefing --canopy ringsail: runs, the ringsail's C_D0"
else
    bad "new staged reefing ringsail"
fi
# a type that gives no value keeps the generic typical value and its source
if expect 0 new --chain static_line,inflation,descent --canopy hemispherical -o "$work/hs.ini" &&
    grep -q "^;   typical: 7; source: Knacke 1991, Table 5-6 (ringsail)$" "$work/hs.ini"; then
    ok "new --canopy hemispherical: no fill constant of its own, the generic one with its source"
else
    bad "new hemispherical: $(grep -A3 'fill constant' "$work/hs.ini" | head -4)"
fi

# SI: SI units, and the same system: the forces of the two files agree
if expect 0 new --chain static_line,inflation,descent --canopy ringsail --units si -o "$work/si.ini" &&
    grep -q "^nominal_diameter = [0-9.]* m$" "$work/si.ini" && grep -q "^weight = [0-9.]* kg$" "$work/si.ini" &&
    grep -q "^strength = [0-9.]* N$" "$work/si.ini" && grep -q "^speeds = [0-9.]* m/s, " "$work/si.ini" &&
    grep -q "^drag_area = [0-9.]* m^2$" "$work/si.ini" &&
    expect 0 run "$work/si.ini" --format csv && cp "$work/out" "$work/si.csv" &&
    expect 0 run "$work/rs.ini" --format csv; then
    f_si=$(col "$work/si.csv" f_o_lbf 2)
    f_im=$(col "$work/out" f_o_lbf 2)
    if awk -v a="$f_si" -v b="$f_im" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b > 0 && d <= 1e-4 * b) }'; then
        ok "new --units si: metres, kilograms, newtons, m/s; the same F_o as the imperial file ($f_im lbf)"
    else
        bad "new --units si: F_o $f_si against $f_im"
    fi
else
    bad "new --units si"
fi

echo "new_types: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
