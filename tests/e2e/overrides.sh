#!/bin/sh
# --set, `run -` and the options a command does not take; `sweep` (its
# variants equal the runs of the same values).
#
# usage: overrides.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"

# run WANT_STATUS ARGS...: lib.sh's expect
run() { expect "$@"; }
# the CSV without its file column (the last but one)
nofile() { awk -F, 'BEGIN { OFS = "," } NR == 1 { for (i = 1; i <= NF; i++) if ($i == "file") f = i } { $f = ""; print }' "$1"; }

t10=$root/conf/systems/t10.ini

# --set gives what the same value in the file gives, in a host section and a stage's
sed 's/^weight = 250 lb/weight = 300 lb/' "$t10" >"$work/w300.ini"
sed 's/^pflanz_n = 2/pflanz_n = 3/' "$t10" >"$work/n3.ini"
run 0 run "$t10" --set 'load.weight=300 lb' --format csv && nofile "$work/out" >"$work/a" &&
    run 0 run "$work/w300.ini" --format csv && nofile "$work/out" >"$work/b" &&
    cmp -s "$work/a" "$work/b" && ok "--set load.weight equals the file's weight" ||
    bad "--set load.weight"
run 0 run "$t10" --set ' inflation.pflanz_n = 3 ' --format json &&
    sed 's/"file": "[^"]*"//' "$work/out" >"$work/a" &&
    run 0 run "$work/n3.ini" --format json && sed 's/"file": "[^"]*"//' "$work/out" >"$work/b" &&
    cmp -s "$work/a" "$work/b" && ok "--set of a stage's key, blanks trimmed at its ends and the '='" || bad "--set stage key"
for t in ' inflation . pflanz_n = 3' 'load .weight=300 lb' 'load. weight=300 lb'; do
    run 2 run "$t10" --set "$t" && grep -q "a blank around the '.' of section.key" "$work/err" &&
        ok "--set '$t': refused, a blank in section.key" || bad "--set '$t'"
done
# a key the file does not give, in a section it does not have
sed '/^\[strength\]/,$d' "$t10" >"$work/nostrength.ini"
run 0 run "$work/nostrength.ini" --set strength.design_factor=2 --format csv &&
    col "$work/out" design_factor 2 | grep -qx 2 && ok "--set adds a key and its section" ||
    bad "--set adds a key"
# the last of several --set of different keys all apply
run 0 run "$t10" --set 'load.weight=300 lb' --set inflation.pflanz_n=3 --format csv &&
    nofile "$work/out" >"$work/a" &&
    sed 's/^pflanz_n = 2/pflanz_n = 3/' "$work/w300.ini" >"$work/both.ini" &&
    run 0 run "$work/both.ini" --format csv && nofile "$work/out" >"$work/b" &&
    cmp -s "$work/a" "$work/b" && ok "two --set apply together" || bad "two --set"

# what the file's value would get, naming the option; exit 2, nothing on stdout
check_set() { # LABEL WANT_MESSAGE SET...
    label=$1
    expect=$2
    shift 2
    if run 2 run "$t10" "$@" && has err "$expect" && [ ! -s "$work/out" ]; then
        ok "$label"
    else
        echo "     stderr: $(cat "$work/err")"
        bad "$label"
    fi
}
check_set "--set: an unknown unit" "t10.ini: --set 'load.weight=3 lbx': \[load\] 'weight': .*did you mean 'lb'" --set 'load.weight=3 lbx'
check_set "--set: below the minimum" "--set 'load.weight=0 lb': \[load\] 'weight': '0 lb' is below the minimum" --set 'load.weight=0 lb'
check_set "--set: a misspelt section" "--set 'lod.weight=3 lb': unknown section \[lod\] (did you mean \[load\]?)" --set 'lod.weight=3 lb'
check_set "--set: a misspelt host key" "--set 'load.wieght=3 lb': \[load\] unknown key 'wieght' (did you mean 'weight'?)" --set 'load.wieght=3 lb'
check_set "--set: a misspelt stage key" "--set 'inflation.pflanz=3': \[inflation\] unknown key 'pflanz' (did you mean 'pflanz_n'?)" --set inflation.pflanz=3
check_set "--set: no section" "--set 'weight=3 lb': expected section.key=VALUE" --set 'weight=3 lb'
check_set "--set: no '='" "--set 'load.weight': expected section.key=VALUE" --set load.weight
check_set "--set: no value" "--set 'load.weight=': \[load\] 'weight': no value given" --set load.weight=
check_set "--set: the same key twice" "--set 'load.weight=2 lb': \[load\] 'weight' is set twice (first by --set 'load.weight=1 lb')" --set 'load.weight=1 lb' --set 'load.weight=2 lb'
check_set "--set: a control character" "--set .*control character" --set "$(printf 'load.weight=3\001 lb')"
check_set "--set: a stage's refusal names the option" "--set 'inflation.xk=1.05': \[inflation\] 'xk': stage 'inflation' refused the system" --set inflation.xk=1.05
check_set "--set: an enum's did-you-mean" "--set 'inflation.mass=finit': .*did you mean 'finite'" --set inflation.mass=finit
check_set "--set: a section of no stage" "--set 'reefed.ratio=1': section \[reefed\] configures a method that is not in the chain" --set reefed.ratio=1

# --set on check, timeline and plot's inputs
run 0 check "$t10" --set 'load.weight=300 lb' && has out "ok" && ok "check --set" || bad "check --set"
run 2 check "$t10" --set 'load.weight=3 lbx' && has err "check\|--set 'load.weight=3 lbx'" && ok "check --set refuses" || bad "check --set refuses"
run 0 timeline "$t10" --set 'load.weight=300 lb' --format csv && cp "$work/out" "$work/a" &&
    run 0 timeline "$work/w300.ini" --format csv && cmp -s "$work/a" "$work/out" &&
    ok "timeline --set" || bad "timeline --set"

# run - reads standard input, named <stdin>
"$exe" run - --format csv <"$t10" >"$work/a" 2>"$work/err" && nofile "$work/a" >"$work/a2" &&
    "$exe" run "$t10" --format csv >"$work/b" && nofile "$work/b" >"$work/b2" &&
    cmp -s "$work/a2" "$work/b2" && drop_closed_form "$work/a" && grep -q ',<stdin>,,[0-9.]*$' "$work/a" && ok "run - reads standard input" ||
    bad "run -"
printf '[system]\nname = x\n' | "$exe" run - >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "^<stdin>" "$work/err" && ok "run -: messages name <stdin>" || bad "run - messages"
"$exe" run - - <"$t10" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "given twice" "$work/err" && ok "run - -: refused" || bad "run - -"
"$exe" check - <"$t10" >"$work/out" 2>&1 && grep -q "^<stdin>: ok" "$work/out" && ok "check -" || bad "check -"

# options a command does not take are refused with the one it takes
run 2 run "$t10" --altitude '6500 ft' && has err "give --altitudes" && ok "run --altitude: refused with a hint" || bad "run --altitude"
run 2 run "$t10" --speed '90 kt' && has err "give --speeds" && ok "run --speed: refused with a hint" || bad "run --speed"
run 2 timeline "$t10" --altitudes '6500 ft' && has err "give --altitude H and --speed V" && ok "timeline --altitudes: refused" || bad "timeline --altitudes"
run 2 timeline "$t10" --speeds '90 kt' && has err "timeline computes one case" && ok "timeline --speeds: refused" || bad "timeline --speeds"

# standard input's file is an input: -o may not write over it; -o - is stdout
cp "$t10" "$work/victim.ini"
"$exe" run - -o "$work/victim.ini" <"$work/victim.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && cmp -s "$work/victim.ini" "$t10" && grep -q "refusing to write the results over it" "$work/err" &&
    ok "run - -o FILE < FILE: refused, the file intact" || bad "stdin file overwritten"
run 0 run "$t10" --format csv -o - && head -1 "$work/out" | grep -q '^system,' && [ ! -e ./- ] &&
    ok "-o -: standard output" || bad "-o -"
# options that do not apply, or given twice
run 2 run "$t10" --raw "$work/x.csv" && has err "\-\-raw does not apply to run" && ok "run --raw: refused" || bad "run --raw"
run 2 run "$t10" --format csv --format json && has err "'--format' is given twice" && ok "an option given twice: refused" || bad "option twice"
run 2 check "$t10" --vary 'load.weight=1 lb, 2 lb' && has err "\-\-vary does not apply to check" && ok "check --vary: refused" || bad "check --vary"
# a value list's item refused by its place: empty, or too long to be a value
run 2 sweep "$t10" --vary 'load.weight=200 lb, , 300 lb' && has err "empty value 2" &&
    ok "--vary: an empty value named by its place" || bad "--vary empty value"
long=$(awk 'BEGIN { s = ""; while (length(s) < 600) s = s "2"; print s }')
run 2 sweep "$t10" --vary "load.weight=200 lb, 250 lb, ${long} lb" && has err "value 3 is too long" &&
    ok "--vary: a value too long named by its place" || bad "--vary long value"
"$exe" --help >/dev/full 2>"$work/err"; [ $? -eq 3 ] && ok "--help into a full device: exit 3" || bad "--help /dev/full"
# a --set with a comment after a blank, as the file's line
run 0 run "$t10" --set 'load.weight=300 lb ; heavier' --format csv && nofile "$work/out" >"$work/a" &&
    run 0 run "$work/w300.ini" --format csv && nofile "$work/out" >"$work/b" && cmp -s "$work/a" "$work/b" &&
    ok "--set: a comment after the value, as in a file" || bad "--set comment"
# the temperature offset swept: its column in K (si) or degF (imperial)
run 0 sweep "$t10" --vary 'atmosphere.temperature_offset=-10 K:10 K:10 degC' --format csv --altitudes '6500 ft' --speeds '90 kt' --units si &&
    head -1 "$work/out" | grep -q ',atmosphere_temperature_offset_k$' &&
    [ "$(cut -d, -f24 "$work/out" | tail -n +2 | tr '\n' ' ')" = "-10 0 10 " ] &&
    run 0 sweep "$t10" --vary 'atmosphere.temperature_offset=-10 K:10 K:10 degC' --format csv --altitudes '6500 ft' --speeds '90 kt' &&
    head -1 "$work/out" | grep -q ',v0_kt,atmosphere_temperature_offset_degf$' &&
    [ "$(cut -d, -f25 "$work/out" | tail -n +2 | tr '\n' ' ')" = "-18 0 18 " ] &&
    ok "sweep of the temperature offset: mixed K and degC, a column in K (si) or degF (imperial)" || bad "sweep temperature"

# ---- sweep ----
# one key: each variant's rows equal run --set of that value, with the
# varied key's column after the contract's (its last is error)
run 0 sweep "$t10" --vary 'load.weight=200 lb:300 lb:50 lb' --format csv &&
    head -n 1 "$work/out" | grep -q ',file,error,v0_kt,load_weight_lb$' && cp "$work/out" "$work/sw" &&
    ok "sweep: the varied key's column follows the contract's" || bad "sweep column"
[ "$(wc -l <"$work/sw")" -eq 37 ] && ok "sweep: 3 variants x 12 cases" || bad "sweep row count"
same=1
for w in 200 250 300; do
    run 0 run "$t10" --set "load.weight=$w lb" --format csv || same=0
    awk -F, -v w="$w" 'NR > 1 && $NF == w' "$work/sw" | sed 's/,[^,]*$//' >"$work/a"
    tail -n +2 "$work/out" >"$work/b"
    cmp -s "$work/a" "$work/b" || same=0
done
[ $same -eq 1 ] && ok "sweep of one key equals the runs of the same values" || bad "sweep vs run"
run 0 sweep "$t10" --vary 'load.weight=200 lb:300 lb:40 lb' --format csv --altitudes '6500 ft' --speeds '90 kt' &&
    [ "$(cut -d, -f25 "$work/out" | tail -n +2 | tr '\n' ' ')" = "200 240 280 " ] &&
    ok "sweep: TO off the grid is left out" || bad "sweep off grid"
run 0 sweep "$t10" --vary 'canopy.drag_coefficient=0.8:0.6:-0.1' --format csv --altitudes '6500 ft' --speeds '90 kt' &&
    [ "$(cut -d, -f25 "$work/out" | tail -n +2 | tr '\n' ' ')" = "0.8 0.7 0.6 " ] &&
    ok "sweep: a falling range, dimensionless" || bad "sweep falling range"
run 0 sweep "$t10" --vary 'load.weight=250 lb, 120 kg' --format csv --altitudes '6500 ft' --speeds '90 kt' &&
    [ "$(cut -d, -f25 "$work/out" | tail -n +2 | tr '\n' ' ')" = "250 264.5547146 " ] &&
    ok "sweep: a list of values, each with its unit" || bad "sweep list"
run 0 sweep "$t10" --vary 'load.weight=113.398 kg:300 lb:50 lb' --format csv --units si --altitudes '6500 ft' --speeds '90 kt' &&
    head -n 1 "$work/out" | grep -q ',load_weight_kg$' &&
    [ "$(tail -n +2 "$work/out" | wc -l)" -eq 2 ] && ok "sweep: mixed units in SI; the column in the output's units" || bad "sweep mixed units"
run 0 sweep "$t10" --vary 'load.weight=200 lb, 300 lb' --vary 'inflation.pflanz_n=2:3:1' --format csv --altitudes '6500 ft' --speeds '90 kt' &&
    [ "$(tail -n +2 "$work/out" | cut -d, -f25,26 | tr '\n' ' ')" = "200,2 200,3 300,2 300,3 " ] &&
    ok "sweep: the full factorial, the first --vary the slowest" || bad "sweep factorial"
run 0 sweep "$t10" --vary 'load.weight=200 lb, 300 lb' --format json --altitudes '6500 ft' --speeds '90 kt' &&
    grep -q '"variant": {"load.weight": {"value": 300.0, "unit": "lb"}}' "$work/out" &&
    ok "sweep: JSON names each system's variant" || bad "sweep json"
run 0 sweep "$t10" --vary 'load.weight=200 lb, 300 lb' --altitudes '6500 ft' --speeds '90 kt' &&
    has out "^variant: load.weight = 300 lb" && ok "sweep: the table names each variant" || bad "sweep table"
"$exe" sweep - --vary 'load.weight=200 lb, 300 lb' --format csv <"$t10" >"$work/out" 2>"$work/err" &&
    [ "$(wc -l <"$work/out")" -eq 25 ] && ok "sweep -: the system from standard input" || bad "sweep -"
check_sweep() { # LABEL WANT_MESSAGE ARGS...
    label=$1
    expect=$2
    shift 2
    if run 2 sweep "$t10" "$@" && has err "$expect" && [ ! -s "$work/out" ]; then
        ok "$label"
    else
        echo "     stderr: $(cat "$work/err")"
        bad "$label"
    fi
}
check_sweep "sweep: no --vary" "give at least one --vary"
check_sweep "sweep: a misspelt key" "--vary 'load.wieght=1 lb:2 lb:1 lb': \[load\] unknown key 'wieght' (did you mean 'weight'?)" --vary 'load.wieght=1 lb:2 lb:1 lb'
check_sweep "sweep: a misspelt section" "unknown section \[lod\] (did you mean \[load\]?)" --vary 'lod.weight=1 lb:2 lb:1 lb'
check_sweep "sweep: a list key" "the cases' speeds are the grid every variant runs, not a key to vary: give them with --speeds" --vary 'conditions.speeds=1 kt, 2 kt'
check_sweep "sweep: a key that is not a number" "'mass' is not a number" --vary 'inflation.mass=finite, infinite'
check_sweep "sweep: a zero step" "STEP must be non-zero" --vary 'load.weight=1 lb:2 lb:0 lb'
check_sweep "sweep: a step the wrong way" "lead from FROM to TO" --vary 'load.weight=1 lb:2 lb:-1 lb'
check_sweep "sweep: two colons" "a range is FROM:TO:STEP" --vary 'load.weight=1 lb:2 lb'
check_sweep "sweep: a bad number" "TO 'x lb' is not a number" --vary 'load.weight=1 lb:x lb:1 lb'
check_sweep "sweep: a value out of range names the option" "--vary 'load.weight=0 lb': \[load\] 'weight': '0 lb' is below the minimum" --vary 'load.weight=0 lb, 1 lb'
check_sweep "sweep: a bad unit in a list" "--vary 'load.weight=1 lbx': .*unknown unit 'lbx'" --vary 'load.weight=1 lb, 1 lbx'
check_sweep "sweep: the same key twice" "load.weight is varied twice" --vary 'load.weight=1 lb, 2 lb' --vary 'load.weight=3 lb, 4 lb'
check_sweep "sweep: --set and --vary of one key" "is set twice (first by --set" --set 'load.weight=3 lb' --vary 'load.weight=1 lb, 2 lb'
check_sweep "sweep: --altitude refused" "give --altitudes" --vary 'load.weight=1 lb, 2 lb' --altitude '6500 ft'

# plot --x: a varied key on the x axis, one curve per case
if command -v gnuplot >/dev/null 2>&1; then
    run 0 plot "$t10" --vary 'load.weight=200 lb:300 lb:50 lb' --x load.weight --altitudes '6500 ft' --speeds '90 kt, 120 kt' -o "$work/w.svg" &&
        grep -q 'load.weight (lb)' "$work/w.svg" && [ "$(grep -c 'F_o, 6500 ft, [0-9]* kt' "$work/w.svg")" -eq 2 ] &&
        ok "plot --x: F_o against the varied key, a curve per case" || bad "plot --x"
    run 2 plot "$t10" --vary 'load.weight=200 lb:300 lb:50 lb' --x canopy.k_factor -o "$work/w.svg" &&
        has err "not a key of any --vary" && ok "plot --x of a key not varied: refused" || bad "plot --x not varied"
    run 2 plot "$t10" --vary 'load.weight=1 lb, 2 lb' --vary 'load.weight=3 lb, 4 lb' --x load.weight -o "$work/w.svg" &&
        has err "load.weight is varied twice" && ok "plot: a key varied twice, refused as sweep refuses it" ||
        bad "plot --vary twice"
    run 2 plot "$t10" --vary 'load.weight=200 lb:300 lb:50 lb' -o "$work/w.svg" && has err "with --x" &&
        ok "plot --vary without --x: refused" || bad "plot --vary without --x"
else
    bad "gnuplot is not installed: plot --x is not tested"
fi

echo "overrides: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
