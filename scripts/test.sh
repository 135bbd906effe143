#!/bin/sh
# Set up (scripts/setup.sh), then run every test twice: in the gcc build, and
# in a clang build with AddressSanitizer and UndefinedBehaviorSanitizer.  Both
# builds use -Wall -Wextra -Werror.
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
     ctest --output-on-failure)
