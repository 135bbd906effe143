#!/bin/sh
# Install into a temporary prefix, build the SDK example out of tree against
# the installed pkg-config file, and run it in a chain with the installed
# program; the installed program also finds its installed plugins alone.
#
# usage: install.sh BUILD_DIR REPO_ROOT
set -eu
build=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset CHUTEPERF_PLUGIN_PATH || true

cmake --install "$build" --prefix "$work/prefix" >/dev/null
pc=$(dirname "$(find "$work/prefix" -name chuteperf-sdk.pc)")
test -n "$pc"
export PKG_CONFIG_PATH="$pc"
pkg-config --exists chuteperf-sdk

# Out of tree: a copy of sdk/examples/sail, built with its own Makefile.
cp -r "$root/sdk/examples/sail" "$work/sail"
make -s -C "$work/sail" CFLAGS="-O2 -Werror"
test -f "$work/sail/sail.so"

out=$(CHUTEPERF_PLUGIN_PATH="$work/sail" "$work/prefix/bin/chuteperf" run "$work/sail/system.ini" --format csv)
echo "$out"
echo "$out" | grep -q '^T-10 with a 0.3 s sail period,6500,5000,'
test "$(echo "$out" | wc -l)" -eq 3

# The installed program finds the installed plugins with no environment.
"$work/prefix/bin/chuteperf" list | grep -q '^static_line  *plugin'
"$work/prefix/bin/chuteperf" run "$work/prefix/share/chuteperf/conf/systems/t10.ini" --format csv >/dev/null
CHUTEPERF_PLUGIN_PATH="$work/sail" "$work/prefix/bin/chuteperf" describe sail | grep -q '^duration = 0.2 s$'
echo "install: 1 passed, 0 failed"
