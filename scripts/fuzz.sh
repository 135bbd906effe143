#!/bin/sh
# Long fuzzing campaigns (the CTest runs are short).  Builds build-fuzz/ with
# clang, libFuzzer, ASan and UBSan, then runs each target in turn and prints
# libFuzzer's figures (executions, speed, corpus, peak memory).
#
#   sh scripts/fuzz.sh -t 600            each target for 600 s
#   sh scripts/fuzz.sh -r 4000000 case   fuzz_case for 4 million inputs
#
# Targets: config (a whole system file), value (one value with its unit),
# case (a full case, parameters drawn inside every declared range), merge
# (shards' state files), sounding (a sounding or wind profile file).  New
# inputs go to build-fuzz/tests/fuzz-corpus/<target>; a crash is written to
# build-fuzz/tests/fuzz-crash-<target>-* and the script exits non-zero.
set -eu
cd "$(dirname "$0")/.."
limit="-max_total_time=300"
while getopts r:t: opt; do
    case $opt in
    r) limit="-runs=$OPTARG" ;;
    t) limit="-max_total_time=$OPTARG" ;;
    *) echo "usage: sh scripts/fuzz.sh [-r RUNS | -t SECONDS] [config|value|case|merge|sounding ...]" >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
targets=${*:-config value case merge sounding}

cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCHUTEPERF_FUZZ=ON \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)" >/dev/null

dir=build-fuzz/tests
export CHUTEPERF_PLUGIN_PATH="$PWD/build-fuzz/plugins"
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp"
status=0
for t in $targets; do
    seeds=""
    [ "$t" = config ] && seeds="conf/systems tests/conf"
    [ "$t" = merge ] && seeds="tests/fuzz/merge-seeds"
    [ "$t" = sounding ] && seeds="tests/fuzz/sounding-seeds"
    mkdir -p "$dir/fuzz-corpus/$t"
    echo "== fuzz_$t $limit"
    # shellcheck disable=SC2086
    if ! "$dir/fuzz_$t" $limit -max_len=8192 -print_final_stats=1 \
            -artifact_prefix="$dir/fuzz-crash-$t-" "$dir/fuzz-corpus/$t" $seeds \
            >"$dir/fuzz-$t.log" 2>&1; then
        status=1
        echo "fuzz_$t FOUND A PROBLEM: see $dir/fuzz-$t.log"
    fi
    grep -E '^(Done|stat::)|ERROR|fuzz: property' "$dir/fuzz-$t.log" || true
done
exit $status
