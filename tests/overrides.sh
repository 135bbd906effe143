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
. "$root/tests/lib.sh"

# run WANT_STATUS ARGS...: stdout to $work/out, stderr to $work/err
run() {
    want=$1
    shift
    "$exe" "$@" >"$work/out" 2>"$work/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then return 0; fi
    echo "     chuteperf $*: exit $rc, want $want; stderr: $(cat "$work/err")"
    return 1
}
has() { grep -q -- "$2" "$work/$1"; }
# the CSV without its file column (the last but one)
nofile() { awk -F, 'BEGIN { OFS = "," } { $(NF - 1) = ""; print }' "$1"; }

t10=$root/conf/systems/t10.ini

# --set gives what the same value in the file gives, in a host section and a stage's
sed 's/^weight = 250 lb/weight = 300 lb/' "$t10" >"$work/w300.ini"
sed 's/^pflanz_n = 2/pflanz_n = 3/' "$t10" >"$work/n3.ini"
run 0 run "$t10" --set 'load.weight=300 lb' --format csv && nofile "$work/out" >"$work/a" &&
    run 0 run "$work/w300.ini" --format csv && nofile "$work/out" >"$work/b" &&
    cmp -s "$work/a" "$work/b" && ok "--set load.weight equals the file's weight" ||
    bad "--set load.weight"
run 0 run "$t10" --set ' inflation . pflanz_n = 3 ' --format json &&
    sed 's/"file": "[^"]*"//' "$work/out" >"$work/a" &&
    run 0 run "$work/n3.ini" --format json && sed 's/"file": "[^"]*"//' "$work/out" >"$work/b" &&
    cmp -s "$work/a" "$work/b" && ok "--set of a stage's key, blanks trimmed" || bad "--set stage key"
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
    cmp -s "$work/a2" "$work/b2" && grep -q ',<stdin>,$' "$work/a" && ok "run - reads standard input" ||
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

echo "overrides: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
