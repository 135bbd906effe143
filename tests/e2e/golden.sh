#!/bin/sh
# Golden outputs: every shipped system file (conf/systems/, conf/examples/,
# the SDK examples' sdk/examples/*/system.ini with their plugins, built in
# build/tests/examples/) and the test systems (tests/conf/) run as a table, CSV and JSON, in both
# unit systems, and every section's `describe`, compared byte for byte with
# tests/golden/.  Any number that
# moves -- in a system whose report table is withheld as much as in any
# other -- fails this test until the goldens are regenerated, in the same
# commit, whose message says why the numbers moved:
#
#   sh tests/e2e/golden.sh build/chuteperf . build/tests/broken --update
#
# usage: golden.sh CHUTEPERF REPO_ROOT BROKEN_PLUGIN_DIR [--update]
set -u
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$2
broken=$(cd "$3" && pwd)
update=${4:-}
cd "$root" || exit 2
golden=tests/golden
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
[ "$update" = --update ] && mkdir -p "$golden"

# The test systems' broken stages live beside the other test plugins, the
# SDK's examples beside them.
build_plugins=$(dirname "$exe")/plugins
examples=$(dirname "$broken")/examples
plugins=$build_plugins:$broken:$examples
files=$(ls conf/systems/*.ini conf/examples/*.ini sdk/examples/*/system.ini tests/conf/*.ini 2>/dev/null)
[ -n "$files" ] || { echo "FAIL no system files found under $root"; exit 1; }
for f in $files; do
    stem=$(echo "$f" | sed 's|\.ini$||; s|/|-|g')
    for units in imperial si; do
        for fmt in table csv json; do
            name=$stem.$units.$fmt
            # Paths are relative to the repository, so the 'file' fields are
            # the same on every machine; the exit status and the messages on
            # stderr (warnings, errors) are part of the golden output.
            CHUTEPERF_PLUGIN_PATH=$plugins "$exe" run "$f" --format "$fmt" --units "$units" \
                >"$work/$name.raw" 2>"$work/$name.err"
            { echo "exit $?"; echo "--- stderr"; cat "$work/$name.err"; } >>"$work/$name.raw"
            # the plugins' files (where each stage came from) by the
            # directory's part in the search path, the same on every machine
            sed "s|$build_plugins/|<build>/plugins/|g; s|$broken/|<broken>/|g; s|$examples/|<examples>/|g" \
                "$work/$name.raw" >"$work/$name"
            if [ "$update" = --update ]; then
                cp "$work/$name" "$golden/$name"
                continue
            fi
            if [ ! -f "$golden/$name" ]; then
                echo "FAIL $name: no golden output (regenerate: see tests/e2e/golden.sh)"
                fail=$((fail + 1))
            elif cmp -s "$work/$name" "$golden/$name"; then
                pass=$((pass + 1))
            else
                echo "FAIL $name differs from $golden/$name:"
                diff -u "$golden/$name" "$work/$name" | sed -n '3,14p'
                fail=$((fail + 1))
            fi
        done
    done
done
# Every section's parameter table as `describe` prints it: keys, help,
# dimensions, ranges and defaults are part of what a user relies on; and
# every canopy type's constants with their sources.
for section in system conditions atmosphere wind dispersion load canopy lines strength line_deployment inflation descent \
    static_line pilot_chute free_fall extraction reefed sail mortar \
    canopy:extended_skirt canopy:flat_circular canopy:hemispherical canopy:ringslot \
    canopy:extended_skirt_14 canopy:conical canopy:ringsail canopy:ribbon canopy:cross \
    canopy:annular; do
    name=describe-$(echo "$section" | tr : -).txt
    CHUTEPERF_PLUGIN_PATH=$plugins "$exe" describe "$section" >"$work/$name" 2>&1
    echo "exit $?" >>"$work/$name"
    if [ "$update" = --update ]; then
        cp "$work/$name" "$golden/$name"
    elif cmp -s "$work/$name" "$golden/$name"; then
        pass=$((pass + 1))
    else
        echo "FAIL $name differs from $golden/$name:"
        diff -u "$golden/$name" "$work/$name" 2>&1 | sed -n '3,14p'
        fail=$((fail + 1))
    fi
done
# Every other command's every column, in every format and unit system, on
# a few systems each: simulate (its own columns, events and peaks), timeline
# (closed form and simulated), sweep, montecarlo and merge of its shards,
# check, list and new.  Pinned as run's are: any number that moves fails.
cmdgold() { # cmdgold NAME ARGS...: chuteperf ARGS, compared with cmd-NAME
    name=cmd-$1
    shift
    if [ "$1" = --file ]; then # a file the commands before wrote
        cat "$2" >"$work/$name.raw"
        : >"$work/$name.err"
    else
        CHUTEPERF_PLUGIN_PATH=${gold_path:-$plugins} "$exe" "$@" >"$work/$name.raw" 2>"$work/$name.err"
    fi
    { echo "exit $?"; echo "--- stderr"; cat "$work/$name.err"; } >>"$work/$name.raw"
    # (and the addresses a refused plugin's message gives, which ASLR moves)
    sed "s|$build_plugins|<build>/plugins|g; s|$broken|<broken>|g; s|$examples|<examples>|g; s|$work/|<work>/|g; s|(0x[0-9a-f]\{8,\})|(<address>)|g" \
        "$work/$name.raw" >"$work/$name"
    if [ "$update" = --update ]; then
        cp "$work/$name" "$golden/$name"
    elif cmp -s "$work/$name" "$golden/$name"; then
        pass=$((pass + 1))
    else
        echo "FAIL $name differs from $golden/$name:"
        diff -u "$golden/$name" "$work/$name" 2>&1 | sed -n '3,14p'
        fail=$((fail + 1))
    fi
}
for units in imperial si; do
    for fmt in table csv json; do
        cmdgold simulate-t10.$units.$fmt simulate conf/systems/t10.ini --format $fmt --units $units
        cmdgold simulate-g11a.$units.$fmt simulate conf/systems/g11a.ini --altitude 6500ft --speed 90kt --format $fmt --units $units
        cmdgold simulate-ringsail.$units.$fmt simulate conf/examples/ringsail-3-stage.ini --format $fmt --units $units
        cmdgold simulate-extraction.$units.$fmt simulate conf/systems/extraction-22ft.ini --altitude 6500ft --speed 120kt --format $fmt --units $units
        cmdgold timeline-t10.$units.$fmt timeline conf/systems/t10.ini --format $fmt --units $units
        cmdgold timeline-sim-halo.$units.$fmt timeline conf/systems/halo.ini --simulate --format $fmt --units $units
        cmdgold sweep-t10.$units.$fmt sweep conf/systems/t10.ini --vary 'load.weight=200 lb:300 lb:100 lb' --altitudes '6500 ft' --format $fmt --units $units
        cmdgold montecarlo-t10.$units.$fmt montecarlo conf/examples/t10-montecarlo.ini --samples 9000 --seed 7 --quiet --format $fmt --units $units
    done
done
CHUTEPERF_PLUGIN_PATH=$plugins "$exe" simulate conf/systems/t10.ini --altitude 6500ft --speed 120kt -o /dev/null --history "$work/history.csv" 2>/dev/null
cmdgold simulate-history-t10.csv --file "$work/history.csv"
for k in 1 2; do
    CHUTEPERF_PLUGIN_PATH=$plugins "$exe" montecarlo conf/examples/t10-montecarlo.ini --samples 9000 --seed 7 --shard $k/2 -o "$work/shard$k.state" 2>/dev/null
done
cmdgold merge-t10.csv merge "$work/shard2.state" "$work/shard1.state" --format csv
cmdgold montecarlo-raw-t10.csv montecarlo conf/examples/t10-montecarlo.ini --samples 50 --seed 7 --quiet --raw /dev/stdout -o /dev/null
cmdgold check-all check conf/systems/t10.ini conf/systems/g11a.ini conf/examples/ringsail-3-stage.ini
# (the shipped plugins only: a broken test plugin's entry is padded by a
# sanitizer build, and its message gives the size)
gold_path=$build_plugins cmdgold list list
cmdgold new-static-line new --chain static_line,inflation,descent
cmdgold new-reefed new --chain extraction,line_deployment,reefed,descent --canopy ringslot
# The charts' gnuplot scripts (plot --script): every number, curve, label
# and placement of a chart pinned (the picture is gnuplot's).
plotgold() { # plotgold NAME OUTPUT ARGS...: plot ARGS -o OUTPUT, its script as cmd-plot-NAME.gp
    pname=$1
    pout=$2
    shift 2
    CHUTEPERF_PLUGIN_PATH=$plugins "$exe" plot "$@" --script "$work/$pname.gp" -o "$work/$pout" \
        >/dev/null 2>&1
    cmdgold "plot-$pname.gp" --file "$work/$pname.gp"
}
plotgold forces-t10-g11a forces.svg conf/systems/t10.ini conf/systems/g11a.ini
plotgold forces-g12d-si forces-si.png conf/systems/g12d-platform.ini --units si
# one launch speed: its curve is that speed's case alone
plotgold forces-t10-one-speed forces-one.svg conf/systems/t10.ini --set 'conditions.speeds=90 kt'
plotgold sweep-t10 sweep.svg conf/systems/t10.ini --vary 'load.weight=200 lb:300 lb:50 lb' \
    --x load.weight
plotgold opening-cargo opening.svg conf/examples/cargo-28ft-methods.ini --opening
plotgold timeline-t10 timeline.svg conf/systems/t10.ini --timeline
plotgold timeline-sim-t10-si timeline-sim.svg conf/systems/t10.ini --timeline --simulate --units si
if [ "$update" = --update ]; then
    echo "golden: regenerated $(ls "$golden" | wc -l) files in $golden"
    exit 0
fi
# No golden output without its system file.
for g in "$golden"/*; do
    case $g in */describe-* | */cmd-*) continue ;; esac
    stem=$(basename "$g" | sed 's/\.\(imperial\|si\)\.\(table\|csv\|json\)$//')
    src=$(echo "$stem" | sed 's|-|/|; s|-|/|').ini
    case $stem in tests-conf-*) src=tests/conf/$(echo "$stem" | sed 's/^tests-conf-//').ini ;; esac
    case $stem in conf-systems-*) src=conf/systems/$(echo "$stem" | sed 's/^conf-systems-//').ini ;; esac
    case $stem in conf-examples-*) src=conf/examples/$(echo "$stem" | sed 's/^conf-examples-//').ini ;; esac
    case $stem in sdk-examples-*-system) src=sdk/examples/$(echo "$stem" | sed 's/^sdk-examples-//; s/-system$//')/system.ini ;; esac
    if [ ! -f "$src" ]; then
        echo "FAIL $g: its system file $src is gone (regenerate)"
        fail=$((fail + 1))
    fi
done
echo "golden: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
