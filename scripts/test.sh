#!/bin/sh
# Set up (scripts/setup.sh), then run every test in three builds, each with
# -Wall -Wextra -Werror: the gcc build (with valgrind memcheck over the
# end-to-end runs), a clang build with AddressSanitizer and
# UndefinedBehaviorSanitizer, and a clang libFuzzer build whose fuzz targets
# run for a bounded number of inputs.
set -eu
cd "$(dirname "$0")/.."
sh scripts/setup.sh

echo "== tests: gcc build (build/)"
(cd build && ctest --output-on-failure)

echo "== tests: clang build with ASan and UBSan (build-asan/)"
cmake -S . -B build-asan -DCMAKE_C_COMPILER=clang -DCHUTEPERF_SANITIZE=ON \
      -DCMAKE_BUILD_TYPE=Debug
cmake --build build-asan -j"$(nproc)"
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     LSAN_OPTIONS="suppressions=$PWD/../tests/fuzz/lsan.supp" ctest --output-on-failure)

echo "== tests: clang libFuzzer build (build-fuzz/), fuzz targets only"
cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCHUTEPERF_FUZZ=ON \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build-fuzz -j"$(nproc)"
(cd build-fuzz && ctest -R '^fuzz_' --output-on-failure)
