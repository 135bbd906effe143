#!/bin/sh
# Throughput of the per-case path: every shipped system over a sweep of 64
# release altitudes x 64 launch speeds (4,096 cases each), CSV to /dev/null.
# Prints cases per second (start-up included) and peak memory per system.
# Run after setup.sh.
set -eu
cd "$(dirname "$0")/.."
exe=build/chuteperf
alts=$(i=0; while [ $i -lt 64 ]; do printf '%s%d ft' "${sep:-}" $((1000 + 500 * i)); sep=', '; i=$((i + 1)); done)
speeds=$(i=0; while [ $i -lt 64 ]; do printf '%s%d kt' "${sep:-}" $((40 + 5 * i)); sep=', '; i=$((i + 1)); done)
for f in conf/systems/*.ini; do
    case $f in *halo.ini) continue ;; esac # paired conditions: one speed per altitude
    rss=unknown
    start=$(date +%s.%N)
    if [ -x /usr/bin/time ]; then # Debian package "time"
        /usr/bin/time -f "%M" -o /tmp/chuteperf-bench.rss "$exe" run "$f" --altitudes "$alts" \
            --speeds "$speeds" --format csv >/dev/null 2>&1 || true
        rss="$(cat /tmp/chuteperf-bench.rss) KiB"
    else
        "$exe" run "$f" --altitudes "$alts" --speeds "$speeds" --format csv >/dev/null 2>&1 || true
    fi
    end=$(date +%s.%N)
    awk -v s="$start" -v e="$end" -v f="$f" -v rss="$rss" \
        'BEGIN { printf "%-40s 4096 cases in %.3f s (whole process): %6.0f cases/s, peak RSS %s\n", f, e - s, 4096 / (e - s), rss }'
done
