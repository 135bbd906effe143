#!/bin/sh
# What a new user trips over (issue 14): run's margin gate (exit 4, and 1
# winning over it), the messages for the common slips, describe's sections
# and its "required when", and `new`'s files for every chain shape shipped.
#
# usage: usability.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
t10=$root/conf/systems/t10.ini

# ---- --fail-on-negative-margin and --require-margin: exit 4 after printing
# everything; a failed case's 1 wins; a file without margins is refused ----
if expect 0 run "$t10" --fail-on-negative-margin --format csv && [ "$(wc -l <"$work/out")" -eq 13 ]; then
    ok "--fail-on-negative-margin, no margin negative: exit 0"
else
    bad "--fail-on-negative-margin on the T-10"
fi
weak="lines.strength=60 lbf"
if expect 4 run "$t10" --set "$weak" --fail-on-negative-margin --format csv -o "$work/weak.csv" &&
    [ "$(wc -l <"$work/weak.csv")" -eq 13 ] && has err "fail-on-negative-margin: [0-9]* of 12 cases have a margin of safety below 0" &&
    has err "exit 4"; then
    ok "lines of 60 lbf: exit 4, all 12 cases written to -o, the count on stderr"
else
    bad "exit 4 on negative margins"
fi
if expect 4 run "$t10" --require-margin 2 && has err "3 of 12 cases have a margin of safety below 2" &&
    expect 0 run "$t10" --require-margin 1.5; then
    ok "--require-margin 2: exit 4 (3 of 12 below); 1.5: exit 0"
else
    bad "--require-margin"
fi
if expect 1 run "$t10" --set "$weak" --speeds "1 kt, 150 kt" --fail-on-negative-margin &&
    ! has err "exit 4" && has err "cases have a margin of safety below 0 (the lowest .*): exit 1, for the failed case, wins"; then
    ok "a failed case and a negative margin: exit 1 wins"
else
    bad "1 over 4"
fi
awk '/^\[strength\]/ { skip = 1; next } /^\[/ { skip = 0 } !skip' "$t10" >"$work/nostrength.ini"
if expect 2 run "$work/nostrength.ini" --require-margin 0.5 && has err "no \[strength\] section" &&
    [ ! -s "$work/out" ]; then
    ok "no [strength]: nothing to gate on, exit 2"
else
    bad "gate without [strength]"
fi
for a in abc "" 1e9 nan "0.5 lbf"; do
    if expect 2 run "$t10" --require-margin "$a" && has err "require-margin"; then ok "--require-margin '$a': exit 2"; else bad "--require-margin '$a'"; fi
done
if expect 2 run "$t10" --require-margin 1 --fail-on-negative-margin && has err "give one of" &&
    expect 2 simulate "$t10" --fail-on-negative-margin && has err "does not apply to simulate"; then
    ok "the two gates together, or on simulate: exit 2"
else
    bad "gate misuse"
fi

# ---- the slips people make get a message naming the likely one ----
slip() { # NAME WANTED-TEXT ARGS...
    name=$1
    text=$2
    shift 2
    if expect 2 "$@" && has err "$text" && [ ! -s "$work/out" ]; then ok "$name"; else bad "$name (want: $text)"; fi
}
slip "--units metric: did you mean si" "'metric' is not one of: imperial, si (did you mean si?)" run "$t10" --units metric
slip "--units imperal: did you mean imperial" "(did you mean imperial?)" run "$t10" --units imperal
slip "--units SI: did you mean si" "(did you mean si?)" run "$t10" --units SI
slip "--units xyz: both systems named with their units" "imperial (ft, ft/s, lbf), si (m, m/s, N)" run "$t10" --units xyz
slip "--set without the dot: the spelling meant" "did you mean 'canopy.nominal_diameter=30 ft'?" run "$t10" --set "canopy_nominal_diameter=30 ft"
slip "--set a misspelt section" "unknown section \[cnopy\] (did you mean \[canopy\]?)" run "$t10" --set "cnopy.nominal_diameter=30 ft"
slip "--set a method not in the chain: the chain named" "not in the chain (static_line, inflation, descent)" run "$t10" --set "pilot_chute.diameter=3 ft"
slip "a file given twice" "t10.ini is given twice: give each system file once" run "$t10" "$t10"
ln -s "$t10" "$work/again.ini"
slip "a file given twice under two names" "are the same file, given twice" run "$t10" "$work/again.ini"
slip "--format cvs: did you mean csv" "(did you mean csv?)" run "$t10" --format cvs
slip "describe canpy: did you mean canopy" "(did you mean 'canopy'?)" describe canpy
slip "new --canopy flat: did you mean flat_circular" "new: --canopy: unknown canopy type 'flat'.*(did you mean 'flat_circular'?)" new --chain static_line,inflation,descent --canopy flat
slip "run of a chart's name" "'t10.png' is the name of a chart or a script, not of a system file" run t10.png
slip "run -o a chart's name" "-o 'out.png': a chart's or script's name, and this command writes text" run "$t10" -o out.png
slip "plot --script not .gp" "the script's file name ends in .gp" plot "$t10" -o "$work/s.svg" --script "$work/victim.ini"

# ---- describe: the sections with no argument; "required when" and typical
# values with their sources ----
if expect 0 describe && has out "^  conditions " && has out "^  canopy " && has out "^  static_line " &&
    has out "^  pilot_chute "; then
    ok "describe with no argument lists the host sections and the methods"
else
    bad "describe, no argument"
fi
if expect 0 describe pilot_chute && has out "optional; required when filling_time = eqn8" &&
    has out "typical: 0.07; source: " && expect 0 describe extraction &&
    has out "optional; required when role = platform" && expect 0 describe canopy &&
    has out "typical: 35 ft; source: Haak 1966, Section II-A (T-10)" &&
    expect 0 describe conditions && has out "required when a stage of the chain reads the launch speed"; then
    ok "describe: 'required when ...' and typical values with their sources"
else
    bad "describe notes"
fi

# ---- new: a file for every chain shape the project ships, each passing
# check and run as it stands ----
for f in "$root"/conf/systems/*.ini "$root"/conf/examples/*.ini; do
    sed -n 's/^chain = //p' "$f" | tr -d ' '
done | sort -u >"$work/shapes"
n=0
while read -r shape; do
    n=$((n + 1))
    if expect 0 new --chain "$shape" --canopy flat_circular -o "$work/new$n.ini" &&
        expect 0 check "$work/new$n.ini" && expect 0 run "$work/new$n.ini" &&
        ! grep -q "warning: .*ignored" "$work/err" &&
        for id in $(echo "$shape" | tr ',' ' '); do
            case $id in line_deployment | descent) ;; *) grep -q "^\[$id\]$" "$work/new$n.ini" || exit 1 ;; esac
        done; then
        ok "new --chain $shape: check and run accept it"
    else
        bad "new --chain $shape"
    fi
done <"$work/shapes"
[ "$n" -ge 9 ] && ok "new: $n chain shapes" || bad "new: only $n chain shapes"
# the keys a chain does not read are left out, with no warning
if expect 0 new --chain free_fall,pilot_chute,line_deployment,inflation,descent -o "$work/ff.ini" &&
    grep -q "^speeds = " "$work/ff.ini" &&
    sed 's/^terminal_velocity = .*/terminal_velocity = computed/' "$work/ff.ini" >"$work/ffc.ini" &&
    expect 0 new --chain extraction,line_deployment,inflation -o "$work/ex.ini"; then
    ok "new: a free fall's file gives speeds (it reads them, from_conditions)"
else
    bad "new free fall"
fi
slip "new without --chain" "new: give the chain" new
slip "new with an unknown method" "unknown method 'stati_line'" new --chain stati_line,inflation,descent
slip "new given a file" "new takes no file" new "$t10"

# ---- columns that say what was used: a free fall's own terminal velocity
# is V_o, the file's speed beside it; speeds not required; given, warned ----
halo=$root/conf/systems/halo.ini
sed 's/^terminal_velocity = .*/terminal_velocity = computed/' "$halo" >"$work/vt.ini"
if expect 0 run "$work/vt.ini" --format csv && head -1 "$work/out" | grep -q ',error,v0_kt,v0_input_fts$' &&
    sed 's/^"[^"]*"/name/' "$work/out" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "v0_input_fts") c = i; next }
        { if (!($4 > 200 && $4 < 260) || ($c != 125 && $c != 133.8 && $c != 155.4)) bad = 1; n++ } END { exit bad || n != 3 }'; then
    ok "free fall, computed V_T: v0_fts is the speed used (over 200 ft/s), v0_input_fts the file's"
else
    bad "free fall columns"
fi
if has err "vt.ini:[0-9]*: \[conditions\] 'speeds' is ignored: no stage of the chain reads the launch speed (free_fall deploys at a speed of its own"; then
    ok "the file's ignored speeds: a warning naming the file, line and key"
else
    bad "ignored speeds warning"
fi
sed '/^combine/d; s/^speeds = .*/speeds = 100 kt, 120 kt, 140 kt/' "$work/vt.ini" >"$work/vt3.ini"
if expect 0 run "$work/vt3.ini" --format csv && [ "$(wc -l <"$work/out")" -eq 4 ] &&
    expect 0 run "$work/vt3.ini" --speeds "100 kt, 200 kt" --format csv && [ "$(wc -l <"$work/out")" -eq 4 ] &&
    has err "warning: --speeds is ignored" &&
    printf '\n[dispersion]\nload.weight = normal(250 lb, 10 lb)\n' >>"$work/vt3.ini" &&
    expect 0 montecarlo "$work/vt3.ini" --samples 20 --quiet &&
    [ "$(grep -c '^Case [0-9]*: .*V_o the chain.s own' "$work/out")" -eq 3 ] &&
    expect 0 sweep "$work/vt3.ini" --vary 'load.weight=240 lb:260 lb:20 lb' --format csv &&
    [ "$(wc -l <"$work/out")" -eq 7 ]; then
    ok "ignored speeds (the file's, or --speeds) do not multiply the cases: one per altitude (run, montecarlo, sweep)"
else
    bad "ignored speeds multiply the cases"
fi
grep -v '^speeds\|^combine' "$work/vt.ini" >"$work/vt2.ini"
if expect 0 run "$work/vt2.ini" --format csv && ! has err "warning" && [ "$(wc -l <"$work/out")" -eq 4 ] &&
    sed 's/^"[^"]*"/name/' "$work/out" | awk -F, 'NR > 1 { if (!($4 > 200) || $NF != "") bad = 1 } END { exit bad }' &&
    expect 0 run "$work/vt2.ini" && has out "V_o: the speed free_fall deploys at"; then
    ok "no speeds, none needed: one case per altitude, V_o the free fall's, no warning"
else
    bad "free fall without speeds"
fi
grep -v '^speeds' "$t10" >"$work/nospeeds.ini"
slip "speeds left out where a stage reads them" "\[conditions\] 'speeds' is required: stage 'static_line' reads the launch speed" run "$work/nospeeds.ini"
if expect 0 run "$work/nospeeds.ini" --speeds "90 kt" && expect 0 timeline "$work/nospeeds.ini" --speed "90 kt"; then
    ok "... and --speeds or --speed gives them"
else
    bad "--speeds for a file without speeds"
fi
ex=$root/conf/systems/extraction-15ft.ini
sed 's/^type = ringslot/type = ringslot\nk_factor = 1.3/' "$ex" >"$work/exk.ini"
if expect 0 run "$work/exk.ini" && has err "exk.ini:[0-9]*: \[canopy\] 'k_factor' is ignored: no stage of the chain uses Eqn 4's K" &&
    expect 0 run "$t10" && ! has err "ignored"; then
    ok "a K no stage uses (an infinite-mass extraction chute): warned, naming the line"
else
    bad "ignored k_factor"
fi

echo "usability: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
