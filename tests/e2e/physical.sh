#!/bin/sh
# Results are physical, and no spurious failures: a deployment slower than
# the system's rate of descent and a filling longer than any canopy's are
# errors of their case (named, exit 1, no numbers printed for it); Eqn 1
# solves at every static-line length without drag; a reefing delay of 0 s
# never fills a canopy faster than no reefing.
#
# usage: physical.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
sys=$root/conf/systems
base=$root/tests/conf/base.ini

# The T-10 at 0.2 kt: V_s far below V_e.  Exit 1, the reason, no numbers.
"$exe" run "$sys/t10.ini" --altitudes "6500 ft" --speeds "0.2 kt, 60 kt" --format csv >"$work/out" 2>"$work/err"
rc=$?
row=$(sed -n 2p "$work/out")
[ $rc -eq 1 ] && grep -q "case 6500 ft, 0.2 kt: the snatch velocity V_s = 0.1028 m/s is below the rate of descent V_e = 6.032 m/s: gravity, not drag" "$work/err" &&
    [ "$(echo "$row" | cut -d, -f5-12)" = ",,,,,,," ] && [ "$(wc -l <"$work/out")" -eq 3 ] &&
    sed -n 3p "$work/out" | grep -q '^T-10 personnel parachute,6500,5000,101.2685914,8' &&
    ok "T-10 at 0.2 kt: refused as slower than its rate of descent, the other case computed" ||
    bad "T-10 at 0.2 kt: exit $rc, $(cat "$work/err")"
# Without a descent stage V_e is the host's, from the load and the whole
# parachute, W_b + W_p: at 12 kt V_s = 6.008 m/s lies below it (6.103 m/s)
# though above the V_e of the load less the parachute (5.77 m/s).
sed 's/^chain = .*/chain = static_line, inflation/' "$sys/t10.ini" >"$work/nodescent.ini"
"$exe" run "$work/nodescent.ini" --altitudes "6500 ft" --speeds "12 kt, 13 kt" --format csv >"$work/out" 2>"$work/err"
[ $? -eq 1 ] && grep -q "case 6500 ft, 12 kt: the snatch velocity V_s = 6.008 m/s is below the rate of descent V_e = 6.103 m/s" "$work/err" &&
    ! grep -q "13 kt: the snatch velocity" "$work/err" &&
    ok "no descent stage: V_e from W_b + W_p refuses 12 kt, not 13 kt" || bad "host V_e: $(cat "$work/err")"

# Just inside Eqn 3's limit the filling takes 1e5 s and more: beyond the
# fill distance any canopy has.
sed 's/^weight = 250 lb/weight = 1 lb/; s/^nominal_diameter = 35 ft/nominal_diameter = 59.7 ft/' "$base" >"$work/slow_fill.ini"
"$exe" run "$work/slow_fill.ini" --altitudes "6500 ft" --speeds "60 kt" --format csv >"$work/out" 2>"$work/err"
[ $? -eq 1 ] && grep -q "case 6500 ft, 60 kt: inflation: the canopy would fill over n = V_s t_f / D_o = 3.139e+05 diameters (t_f = 5.198e+05 s at V_s = 10.99 m/s), beyond 200" "$work/err" &&
    ok "a filling of 5e5 s: refused by its fill distance" || bad "slow filling: $(cat "$work/err")"

# Eqn 1 without drag: every canopy-first T-7A case computes at the lengths
# whose bracket fell an ulp short.
for l1 in 12 15.5 16 33; do
    sed "s/^drag_area = .*/drag_area = 0 ft^2/; /^\[static_line\]/,/^\[/ s/^length = .*/length = $l1 ft/" "$sys/t7a.ini" >"$work/t7a_$l1.ini"
    "$exe" run "$work/t7a_$l1.ini" --format csv >"$work/out" 2>"$work/err"
    [ $? -eq 0 ] && [ "$(wc -l <"$work/out")" -eq 13 ] && ok "T-7A, no drag, L_1 = $l1 ft: every case" ||
        bad "T-7A L_1 = $l1 ft: $(cat "$work/err")"
done

# A reefing delay of 0 s: the canopy fills no faster than an unreefed one.
sed 's/^delay = 2 s/delay = 0 s/' "$sys/g11a.ini" >"$work/g11a_0.ini"
sed 's/^chain = extraction, line_deployment, reefed, descent/chain = extraction, line_deployment, inflation, descent/; /^\[reefed\]/,/^\[strength\]/{/^\[strength\]/!d}' \
    "$sys/g11a.ini" >"$work/g11a_unreefed.ini"
"$exe" run "$work/g11a_0.ini" --format csv >"$work/reefed.csv" 2>"$work/err" &&
    "$exe" run "$work/g11a_unreefed.ini" --format csv >"$work/unreefed.csv" 2>>"$work/err" &&
    awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) if ($i == "t_f_s") c = i; next }
             NR == FNR { tf[FNR] = $c; next }
             { n++; if (tf[FNR] + 1e-9 < $c) bad++ } END { exit !(n == 12 && bad == 0) }' \
        "$work/reefed.csv" "$work/unreefed.csv" &&
    ok "reefed with delay 0 s: t_f no shorter than unreefed, every case" || bad "reefed delay 0: $(cat "$work/err")"
"$exe" timeline "$work/g11a_0.ini" --format csv >"$work/tl.csv" 2>"$work/err" &&
    awk -F, 'NR > 1 { if ($3 + 0 < last) bad = 1; last = $3 } END { exit bad }' "$work/tl.csv" &&
    ok "reefed with delay 0 s: events in time order" || bad "reefed delay 0 timeline"

# An opening the load cannot finish above the ground: for every shipped
# system whose chain opens a canopy (the aircraft-held extractions aside),
# a height above the landing zone below the closed form's own fall fails
# each case (exit 1, named, no numbers); the file's own height fails none.
for f in "$sys"/*.ini "$root"/conf/examples/*.ini; do
    name=$(basename "$f")
    "$exe" run "$f" --format csv >"$work/own.csv" 2>"$work/err"
    own=$?
    [ $own -eq 0 ] && ! grep -q "not open before the load reaches the ground" "$work/err" ||
        { bad "$name at its own height: exit $own $(grep -m1 'not open' "$work/err")"; continue; }
    "$exe" run "$f" --set 'conditions.height_above_ground=1 ft' --format csv >"$work/low.csv" 2>"$work/err"
    rc=$?
    n=$(($(wc -l <"$work/low.csv") - 1))
    # (staged reefing flies its own fall, and says so in its words)
    k=$(grep -c "the canopy is not open before the load reaches the ground: by the closed form's own fall\|the load reaches the ground before the canopy is open" "$work/err")
    held=$(grep -c '^role *= *extraction_chute' "$f")
    if [ "$held" -gt 0 ]; then
        [ $rc -eq 0 ] && [ "$k" -eq 0 ] && ok "$name at 1 ft: the aircraft holds the primary body, no fall" || bad "$name held at 1 ft: exit $rc, $k"
    else
        [ $rc -eq 1 ] && [ "$k" -eq "$n" ] && ok "$name at 1 ft: each of its $n cases fails, exit 1" ||
            bad "$name at 1 ft: exit $rc, $k of $n cases failed"
    fi
done

echo "physical: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
