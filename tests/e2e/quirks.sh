#!/bin/sh
# The quirks a hostile review found (issue 23, item 14), each a refusal or a
# message that says what is wrong, through the real program.
#
# usage: quirks.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
t10=$root/conf/systems/t10.ini
mc=$root/conf/examples/t10-montecarlo.ini
one="--altitude 6500ft --speed 90kt"

# empty file names
for o in "--history" "--raw" "--script" "-o"; do
    case $o in --history) cmd="simulate $t10 $one" ;; --raw) cmd="montecarlo $mc --samples 10" ;;
        --script) cmd="plot $t10 -o $work/c.svg" ;; *) cmd="run $t10" ;; esac
    # shellcheck disable=SC2086
    "$exe" $cmd "$o" '' >"$work/out" 2>"$work/err"
    [ $? -eq 2 ] && grep -q "needs a file name" "$work/err" && ok "$o '': refused, it needs a file name" || bad "$o '': $(cat "$work/err")"
done
# a value to an option that takes none; the short option with '='
expect 2 --help=x && has err "option '--help' takes no value" && ok "--help=x: it takes no value" || bad "--help=x"
expect 2 run "$t10" --quiet=yes && has err "option '--quiet' takes no value" && ok "--quiet=yes: it takes no value" || bad "--quiet=yes"
expect 2 run "$t10" -o=x.csv && has err "-o '=x.csv': a file name that begins with '=': give -o x.csv or --output=x.csv" &&
    [ ! -e "=x.csv" ] && ok "-o=x.csv: refused, saying what was meant" || bad "-o=x.csv"
# numbers that strtod takes and a user does not mean
for v in 0x1 0x1p-2 inf nan 1e 1.2.3 ' ' ''; do
    expect 2 run "$t10" --require-margin "$v" && has err "is not a margin of safety" && ok "--require-margin '$v': refused" || bad "--require-margin '$v'"
done
for v in 0x1p-30 1e-9x; do
    expect 2 simulate "$t10" $one --tolerance "$v" && has err "tolerance" && ok "--tolerance '$v': refused" || bad "--tolerance '$v'"
done
# a condition given twice, by its option and by --set
expect 2 run "$t10" --speeds '60 kt' --set 'conditions.speeds=90 kt' && has err "both give the case's launch speeds" &&
    ok "--speeds and --set conditions.speeds: refused" || bad "--speeds and --set conditions.speeds"
expect 2 run "$t10" --altitudes '6500 ft' --set 'conditions.release_altitudes=7000 ft' && has err "both give the case's release altitudes" &&
    ok "--altitudes and --set conditions.release_altitudes: refused" || bad "--altitudes and --set"
# one file twice, one of them on standard input
"$exe" run - "$t10" <"$t10" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && [ ! -s "$work/out" ] && has err "are the same file, given twice" && ok "run - B.ini < B.ini: the same file twice, refused" || bad "run - B.ini < B.ini: $(cat "$work/err")"
# duplicate cases on the command line
expect 2 run "$t10" --altitudes '6500 ft, 6500 ft' && has err "release altitudes 1 and 2 are both 6500 ft" &&
    ok "--altitudes with a duplicate: refused" || bad "--altitudes duplicate"
expect 2 run "$t10" --speeds '60 kt, 90 kt, 60 kt' && has err "speeds 1 and 3 are both 60 kt" &&
    ok "--speeds with a duplicate: refused" || bad "--speeds duplicate"
# the margin gate is said only of results that were written
if [ -c /dev/full ]; then
    "$exe" run "$t10" --fail-on-negative-margin --set 'lines.strength=10 lbf' -o /dev/full >"$work/out" 2>"$work/err"
    rc=$?
    [ $rc -eq 3 ] && ! grep -q "exit 4" "$work/err" && grep -q "No space left on device" "$work/err" &&
        ok "--fail-on-negative-margin -o /dev/full: exit 3, no 'exit 4' said" || bad "margin gate /dev/full: exit $rc, $(cat "$work/err")"
    "$exe" montecarlo "$mc" --samples 5000 --quiet --raw /dev/full >"$work/out" 2>"$work/err"
    rc=$?
    [ $rc -eq 3 ] && grep -q "the --raw file could not be written (No space left on device)" "$work/err" &&
        ok "--raw /dev/full: ENOSPC said as such, exit 3" || bad "--raw /dev/full: exit $rc, $(cat "$work/err")"
fi
# the path angle varies in a sweep (in degrees in every output)
expect 0 sweep "$t10" --vary 'conditions.path_angle=0 deg:10 deg:5 deg' --altitudes '6500 ft' --speeds '90 kt' --format csv &&
    [ "$(values() { awk -F, -v n=conditions_path_angle_deg 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next } { printf "%s ", $c }' "$1"; }; values "$work/out")" = "0 5 10 " ] &&
    ok "sweep --vary conditions.path_angle: three variants, in degrees" || bad "sweep path_angle: $(head -c 300 "$work/err")"
expect 0 sweep "$t10" --vary 'conditions.path_angle=0 deg:0.2 rad:5 deg' --altitudes '6500 ft' --speeds '90 kt' &&
    has out "variant: conditions.path_angle = 10 deg" && ok "sweep of the path angle in mixed units: degrees shown" || bad "sweep path_angle mixed"
# a key only the simulation reads is no sweep's or dispersion's
expect 2 sweep "$t10" --vary 'lines.damping_ratio=0.05:0.2:0.05' && has err "only simulate reads it" &&
    ok "sweep of lines.damping_ratio: refused, only simulate reads it" || bad "sweep damping_ratio"
for k in "lines.hysteresis = uniform(0.3, 0.6)" "canopy.added_mass_coefficient = uniform(0.2, 0.6)" "conditions.path_angle = uniform(0 deg, 5 deg)"; do
    { cat "$mc"; echo "$k"; } >"$work/disp.ini"
    expect 2 montecarlo "$work/disp.ini" --samples 10 && has err "\[dispersion\] '${k%% *}'" &&
        ok "[dispersion] ${k%% *}: refused, saying why" || bad "[dispersion] ${k%% *}: $(cat "$work/err")"
done
# staged reefing's first stage cannot be skipped: the hint says so (not 'stage 0')
staged=$root/conf/examples/cargo-reefed-staged.ini
if [ -f "$staged" ]; then
    expect 2 run "$staged" --set 'staged_reefing.cutter_times=0 s' && has err "stage 1's cutters fire at 0 s" &&
        ! has err "stage 0" && ok "staged reefing, first cutters at 0 s: refused without a 'stage 0'" ||
        bad "staged stage 1 hint: $(cat "$work/err")"
fi
# a gnuplot that hangs is stopped; one that exits 0 with nothing is no chart
mkdir "$work/gp"
printf '#!/bin/sh\nexec sleep 1000\n' >"$work/gp/gnuplot"
chmod +x "$work/gp/gnuplot"
PATH=$work/gp:$PATH CHUTEPERF_GNUPLOT_TIMEOUT=2 "$exe" plot "$t10" -o "$work/hang.svg" >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 3 ] && [ ! -e "$work/hang.svg" ] && grep -q "gnuplot gave no chart within 2 s: stopped" "$work/err" &&
    ok "a gnuplot that hangs: stopped after the timeout, exit 3, no chart" || bad "gnuplot hangs: exit $rc, $(cat "$work/err")"
printf '#!/bin/sh\ncat >/dev/null\nexit 0\n' >"$work/gp/gnuplot"
PATH=$work/gp:$PATH "$exe" plot "$t10" -o "$work/empty.svg" >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 3 ] && [ ! -e "$work/empty.svg" ] && grep -q "gnuplot exited 0 but wrote no chart" "$work/err" &&
    ok "a gnuplot that exits 0 with no chart: exit 3, said so" || bad "gnuplot empty: exit $rc, $(cat "$work/err")"

echo "quirks: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
