#!/bin/sh
# Install the Debian packages chuteperf needs (only those missing), then
# configure and build it with CMake in build/.  Run from the repository's top
# directory, as root or with sudo available.
set -eu
cd "$(dirname "$0")/.."

packages="build-essential cmake pkg-config clang libclang-rt-14-dev valgrind gnuplot-nox libjansson-dev libgsl-dev libinih-dev libudunits2-dev librandom123-dev parallel bsdutils"
missing=""
for p in $packages; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done
if [ -n "$missing" ]; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    echo "setup: installing$missing"
    $sudo apt-get update
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends $missing
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)"
