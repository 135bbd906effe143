#!/bin/sh
# valgrind memcheck over the end-to-end runs: every shipped system, every
# command, bad input, a failing case and -o.  Each must exit as it does
# without valgrind, with zero memcheck errors and zero leaks (definite,
# indirect or possible; memory still reachable at exit is not a leak).
#
# usage: memcheck.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"

# check WANT_STATUS ARGS...
check() {
    want=$1
    shift
    valgrind --quiet --error-exitcode=99 --leak-check=full \
        --errors-for-leak-kinds=definite,indirect,possible \
        --suppressions="$root/tests/e2e/valgrind.supp" "$exe" "$@" >"$work/out" 2>"$work/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then
        echo "ok   chuteperf $*"
        pass=$((pass + 1))
    else
        echo "FAIL chuteperf $*: exit $rc, want $want"
        sed 's/^/     /' "$work/err" | head -40
        fail=$((fail + 1))
    fi
}

check 0 run "$root"/conf/systems/*.ini
check 0 run "$root"/conf/systems/*.ini --format csv --units si
check 0 check "$root"/conf/systems/*.ini
check 0 list
check 0 describe static_line
check 0 describe canopy
check 0 --help
check 0 run "$root/conf/systems/t10.ini" --format csv -o "$work/out.csv"
sed 's/^weight = 250 lb/weight = 250 lbz/' "$root/tests/conf/base.ini" >"$work/bad_unit.ini"
check 2 run "$work/bad_unit.ini"
sed 's/^drag_area = 6.0 ft^2/drag_area 6.0/' "$root/tests/conf/base.ini" >"$work/syntax.ini"
check 2 run "$work/syntax.ini"
check 2 run "$root/tests/conf/no_such_file.ini"
sed 's/^chain = .*/chain = static_lnie, inflation, descent/' "$root/tests/conf/base.ini" >"$work/method.ini"
check 2 run "$work/method.ini"
sed 's/^mode = bag_on_load/mode = canopy_first/' "$root/tests/conf/base.ini" >"$work/no_stretch.ini"
check 2 run "$work/no_stretch.ini"
sed 's/^weight = 250 lb/weight = 0.5 lb/; s/^nominal_diameter = 35 ft/nominal_diameter = 300 ft/' \
    "$root/tests/conf/base.ini" >"$work/no_fill.ini"
check 1 run "$work/no_fill.ini"
check 2 frobnicate
# The output paths and the charts.
check 0 run "$root/conf/systems/g11a.ini" --format json -o /dev/null
check 3 run "$root/conf/systems/t10.ini" -o /dev/full
cp "$root/conf/systems/t10.ini" "$work/input.ini"
check 2 run "$work/input.ini" -o "$work/input.ini"
ln -s "$work/out.csv" "$work/link.csv"
check 0 run "$root/conf/systems/t10.ini" --format csv -o "$work/link.csv"
check 1 run "$work/no_fill.ini" --format csv -o "$work/failed.csv"
check 0 timeline "$root/conf/systems/g11a.ini" --format json
if command -v gnuplot >/dev/null 2>&1; then
    check 0 plot "$root/conf/systems/t10.ini" -o "$work/chart.svg"
    check 0 plot "$root/conf/systems/g11a.ini" --timeline -o "$work/timeline.png"
fi
yes ';' | head -n 1000001 >"$work/long.ini"
check 2 run "$work/long.ini"

echo "memcheck: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
