#!/bin/sh
# The benchmark: figures, printed, never asserted (run by hand, after
# setup.sh, on an otherwise idle machine: sh scripts/bench.sh):
#  0. the per-case path in-process (build/tests/chuteperf_bench): microseconds
#     per case and cases per second on one core for t10, g11a, halo and
#     extraction-15ft; the whole-process time of a default run and of a
#     one-case run (start-up); CSV rows per second (1,000,000 rows to
#     /dev/null); Monte Carlo samples per second of
#     conf/examples/t10-montecarlo.ini with 1 and 2 threads, and 10,000,000
#     samples with 2 threads, with peak resident memory (and at 1,000,000,
#     to show it does not grow);
#  1. throughput of the per-case path: every shipped system over a sweep of
#     64 release altitudes x 64 launch speeds (4,096 cases each), CSV to
#     /dev/null, cases per second (start-up included) and peak memory;
#  2. streamed output: peak memory of JSON runs of 100,000 cases in one file
#     (under 32 MB), of 131,072 (32 files of 4,096) and of 200 files, which
#     must not grow with the cases;
#  3. linear parsing: the time to refuse a file of 80,000 keys and one of
#     80,000 sections;
#  4. simulate: milliseconds per case of every shipped system (8 altitudes
#     x 8 speeds, 1500 ft above the ground, whole process; a case that fails
#     is counted and said), and
#     peak memory of 64 and 4,096 cases of the T-10.
set -eu
cd "$(dirname "$0")/.."
exe=build/chuteperf
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
alts=$(i=0; while [ $i -lt 64 ]; do printf '%s%d ft' "${sep:-}" $((1000 + 500 * i)); sep=', '; i=$((i + 1)); done)
speeds=$(i=0; while [ $i -lt 64 ]; do printf '%s%d kt' "${sep:-}" $((40 + 5 * i)); sep=', '; i=$((i + 1)); done)

# measure LABEL COMMAND...: whole-process time and peak resident memory
measure() {
    label=$1
    shift
    start=$(date +%s.%N)
    if [ -x /usr/bin/time ]; then # Debian package "time"
        /usr/bin/time -f "%M" -o "$work/rss" "$@" >/dev/null 2>&1 || true
        rss="$(tail -n 1 "$work/rss") KiB"
    else
        "$@" >/dev/null 2>&1 || true
        rss=unknown
    fi
    end=$(date +%s.%N)
    awk -v s="$start" -v e="$end" -v l="$label" -v rss="$rss" \
        'BEGIN { printf "%-58s %8.3f s, peak RSS %s\n", l, e - s, rss }'
}

# rate LABEL COUNT UNIT COMMAND...: whole-process time, COUNT/time and peak RSS
rate() {
    label=$1 count=$2 unit=$3
    shift 3
    start=$(date +%s.%N)
    if [ -x /usr/bin/time ]; then
        /usr/bin/time -f "%M" -o "$work/rss" "$@" >/dev/null 2>&1 || true
        rss="$(tail -n 1 "$work/rss") KiB"
    else
        "$@" >/dev/null 2>&1 || true
        rss=unknown
    fi
    end=$(date +%s.%N)
    awk -v s="$start" -v e="$end" -v l="$label" -v n="$count" -v u="$unit" -v rss="$rss" \
        'BEGIN { t = e - s; printf "%-58s %8.3f s, %12.0f %s/s, peak RSS %s\n", l, t, n / t, u, rss }'
}

echo "== 0. the targets' figures"
bench=build/tests/chuteperf_bench
if [ -x "$bench" ]; then
    CHUTEPERF_PLUGIN_PATH="$PWD/build/plugins" "$bench" conf/systems/t10.ini conf/systems/g11a.ini \
        conf/systems/halo.ini conf/systems/extraction-15ft.ini
else
    echo "($bench is not built: cmake --build build)"
fi
# start-up: the mean of 50 whole-process runs (the clock read outside them)
for what in default one; do
    start=$(date +%s%N)
    i=0
    while [ $i -lt 50 ]; do
        if [ $what = default ]; then
            "$exe" run conf/systems/t10.ini >/dev/null
        else
            "$exe" run conf/systems/t10.ini --altitudes '6500 ft' --speeds '90 kt' >/dev/null
        fi
        i=$((i + 1))
    done
    end=$(date +%s%N)
    awk -v s="$start" -v e="$end" -v w=$what 'BEGIN { printf "%-58s %8.2f ms (mean of 50)\n",
        "whole process, " (w == "default" ? "a default run of t10.ini (12 cases)" : "a one-case run of t10.ini"),
        (e - s) / 50 / 1e6 }'
done
a1000=$(i=0; while [ $i -lt 1000 ]; do printf '%s%d ft' "${sep:-}" $((1000 + 10 * i)); sep=', '; i=$((i + 1)); done)
s1000=$(i=0; while [ $i -lt 1000 ]; do printf '%s%d.%d kt' "${sep:-}" $((60 + i / 10)) $((i % 10)); sep=', '; i=$((i + 1)); done)
rate "CSV: t10.ini, 1,000 x 1,000 cases to /dev/null" 1000000 rows \
    "$exe" run conf/systems/t10.ini --altitudes "$a1000" --speeds "$s1000" --format csv -o /dev/null
mc=conf/examples/t10-montecarlo.ini
rate "montecarlo t10-montecarlo.ini, 2,000,000 samples, 1 thread" 2000000 samples \
    "$exe" montecarlo $mc --samples 2000000 --seed 1 --threads 1 --quiet -o /dev/null
rate "montecarlo t10-montecarlo.ini, 2,000,000 samples, 2 threads" 2000000 samples \
    "$exe" montecarlo $mc --samples 2000000 --seed 1 --threads 2 --quiet -o /dev/null
rate "montecarlo t10-montecarlo.ini, 1,000,000 samples, 2 threads" 1000000 samples \
    "$exe" montecarlo $mc --samples 1000000 --seed 1 --threads 2 --quiet -o /dev/null
rate "montecarlo t10-montecarlo.ini, 10,000,000 samples, 2 threads" 10000000 samples \
    "$exe" montecarlo $mc --samples 10000000 --seed 1 --threads 2 --quiet -o /dev/null

echo "== 1. 4,096 cases per system, CSV"
for f in conf/systems/*.ini; do
    case $f in *halo.ini) continue ;; esac # paired conditions: one speed per altitude
    start=$(date +%s.%N)
    measure "$f" "$exe" run "$f" --altitudes "$alts" --speeds "$speeds" --format csv
    end=$(date +%s.%N)
    awk -v s="$start" -v e="$end" 'BEGIN { printf "%58s %8.0f cases/s\n", "", 4096 / (e - s) }'
done

echo "== 2. streamed output: memory does not grow with the cases"
one="conf/systems/t10.ini"
files32=$(i=0; while [ $i -lt 32 ]; do printf '%s ' "$one"; i=$((i + 1)); done)
files200=$(i=0; while [ $i -lt 200 ]; do printf '%s ' "$one"; i=$((i + 1)); done)
# shellcheck disable=SC2086
measure "JSON, 1 file x 4,096 cases" "$exe" run $one --altitudes "$alts" --speeds "$speeds" --format json
alts100=$(i=0; while [ $i -lt 100 ]; do printf '%s%d ft' "${sep:-}" $((1000 + 300 * i)); sep=', '; i=$((i + 1)); done)
speeds1000=$(i=0; while [ $i -lt 1000 ]; do printf '%s%d.%d kt' "${sep:-}" $((50 + i / 10)) $((i % 10)); sep=', '; i=$((i + 1)); done)
measure "JSON, 1 file x 100,000 cases (100 x 1,000)" "$exe" run $one --altitudes "$alts100" --speeds "$speeds1000" --format json
# shellcheck disable=SC2086
measure "JSON, 32 files x 4,096 cases (131,072)" "$exe" run $files32 --altitudes "$alts" --speeds "$speeds" --format json
# shellcheck disable=SC2086
measure "JSON, 200 files x 4,096 cases (819,200)" "$exe" run $files200 --altitudes "$alts" --speeds "$speeds" --format json
# shellcheck disable=SC2086
measure "table, 200 files x 4,096 cases" "$exe" run $files200 --altitudes "$alts" --speeds "$speeds"

echo "== 3. linear parsing: large files refused"
awk 'BEGIN { print "[system]\nname = x\nchain = inflation"; for (i = 0; i < 80000; i++) printf "k%d = %d\n", i, i }' >"$work/keys.ini"
measure "80,000 keys (unknown): refused" "$exe" run "$work/keys.ini"
awk 'BEGIN { print "[system]"; for (i = 0; i < 80000; i++) printf "k%d = %d\n", i, i; print "k79999 = 1" }' >"$work/dup.ini"
measure "80,000 keys, the last a duplicate: refused" "$exe" run "$work/dup.ini"
awk 'BEGIN { for (i = 0; i < 80000; i++) printf "[s%d]\n", i; print "[s0]" }' >"$work/sections.ini"
measure "80,000 sections, the last a duplicate: refused" "$exe" run "$work/sections.ini"
ls -l "$work/keys.ini" | awk '{ printf "(the file of 80,000 keys is %d bytes)\n", $5 }'

echo "== 4. simulate: milliseconds per case"
a8=$(i=0; while [ $i -lt 8 ]; do printf '%s%d ft' "${sep:-}" $((2000 + 1500 * i)); sep=', '; i=$((i + 1)); done)
sep=
s8=$(i=0; while [ $i -lt 8 ]; do printf '%s%d kt' "${sep:-}" $((70 + 15 * i)); sep=', '; i=$((i + 1)); done)
sep=
a64p=$(i=0; while [ $i -lt 64 ]; do printf '%s%d ft' "${sep:-}" $((9000 + 500 * (i % 8))); sep=', '; i=$((i + 1)); done)
sep=
s64p=$(i=0; while [ $i -lt 64 ]; do printf '%s%d ft/s' "${sep:-}" $((110 + i)); sep=', '; i=$((i + 1)); done)
for f in conf/systems/*.ini conf/examples/*.ini; do
    # one height above the ground for all, under the grid's lowest release
    agl="conditions.height_above_ground=1500 ft"
    if ! "$exe" simulate "$f" --altitude 6500ft --speed 120kt --set "$agl" -o /dev/null 2>/dev/null; then
        echo "$f: does not simulate at 6500 ft, 120 kt"
        continue
    fi
    # 64 cases: 8 altitudes x 8 speeds, or 64 pairs for a paired file
    n=64
    set -- --altitudes "$a8" --speeds "$s8"
    if grep -q '^combine *= *paired' "$f"; then
        set -- --altitudes "$a64p" --speeds "$s64p"
    fi
    start=$(date +%s.%N)
    failed=$("$exe" simulate "$f" "$@" --set "$agl" --format csv -o /dev/null 2>&1 >/dev/null | grep -v '^chuteperf: warning:' | grep -c ': case ' || true)
    end=$(date +%s.%N)
    awk -v s="$start" -v e="$end" -v f="$f" -v n="$n" -v k="$failed" 'BEGIN { printf "%-58s %8.3f ms per case (%d cases%s)\n", f, (e - s) * 1000 / n, n, (k > 0 ? sprintf(", %d failed", k) : "") }'
done
sep=
a64=$(i=0; while [ $i -lt 64 ]; do printf '%s%d ft' "${sep:-}" $((1500 + 500 * i)); sep=', '; i=$((i + 1)); done)
sep=
s64=$(i=0; while [ $i -lt 64 ]; do printf '%s%d kt' "${sep:-}" $((60 + 3 * i)); sep=', '; i=$((i + 1)); done)
measure "simulate t10.ini, 64 cases" "$exe" simulate conf/systems/t10.ini --altitudes "$a8" --speeds "$s8" --format csv
measure "simulate t10.ini, 4,096 cases" "$exe" simulate conf/systems/t10.ini --altitudes "$a64" --speeds "$s64" --format csv
