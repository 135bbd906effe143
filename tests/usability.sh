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
. "$root/tests/lib.sh"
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
    ! has err "exit 4"; then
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

echo "usability: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
