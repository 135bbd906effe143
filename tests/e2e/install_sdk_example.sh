#!/bin/sh
# Install into a temporary prefix, build the SDK example out of tree against
# the installed pkg-config file, and run it in a chain with the installed
# program; the installed program also finds its installed plugins alone.
#
# usage: install_sdk_example.sh BUILD_DIR REPO_ROOT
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

# Every SDK header is installed, and each compiles alone (it includes what
# it needs) with the installed pkg-config flags.
for h in "$root"/sdk/include/chuteperf/*.h; do
    name=$(basename "$h")
    installed=$(find "$work/prefix" -path "*/include/chuteperf/$name")
    test -n "$installed"
    cmp -s "$h" "$installed"
    printf '#include <chuteperf/%s>\n' "$name" >"$work/alone.c"
    cc -std=c11 -Wall -Wextra -Werror $(pkg-config --cflags chuteperf-sdk) -c "$work/alone.c" \
       -o "$work/alone.o"
done

# The smallest plugin, as plugin.h gives it between BEGIN EXAMPLE and END
# EXAMPLE, built from the installed header by the command the header says
# and run in a chain: its hold of 0.3 s adds 0.3 s to t_o and nothing else.
header=$(find "$work/prefix" -path '*/include/chuteperf/plugin.h')
mkdir "$work/hold"
sed -n '/^ \* BEGIN EXAMPLE hold.c$/,/^ \* END EXAMPLE$/p' "$header" | sed '1d;$d' \
    >"$work/hold/hold.c"
test "$(wc -l <"$work/hold/hold.c")" -gt 20
cc -shared -fPIC -Wall -Wextra -Werror "$work/hold/hold.c" -o "$work/hold/hold.so" \
   $(pkg-config --cflags --libs chuteperf-sdk)
sed -e 's/^chain = static_line, sail,/chain = static_line, hold,/' -e 's/^\[sail\]$/[hold]/' \
    "$root/sdk/examples/sail/system.ini" >"$work/hold/system.ini"
sed 's/^duration = 0.3 s$/duration = 0 s/' "$work/hold/system.ini" >"$work/hold/zero.ini"
t_o() {
    CHUTEPERF_PLUGIN_PATH="$work/hold" "$work/prefix/bin/chuteperf" run "$1" --format csv |
        awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "t_o_s") c = i }
                 NR == 2 { print $c }'
}
held=$(t_o "$work/hold/system.ini")
none=$(t_o "$work/hold/zero.ini")
echo "hold: t_o $held s with the hold, $none s without"
awk -v a="$held" -v b="$none" 'BEGIN { d = a - b - 0.3; exit !(b > 0 && d < 1e-6 && d > -1e-6) }'

# Out of tree: a copy of sdk/examples/sail, built with its own Makefile.
cp -r "$root/sdk/examples/sail" "$work/sail"
make -s -C "$work/sail" CFLAGS="-O2 -Werror"
test -f "$work/sail/sail.so"

out=$(CHUTEPERF_PLUGIN_PATH="$work/sail" "$work/prefix/bin/chuteperf" run "$work/sail/system.ini" --format csv)
echo "$out"
echo "$out" | grep -q '^T-10 with a 0.3 s sail period,6500,5000,'
test "$(echo "$out" | wc -l)" -eq 3

# Out of tree: the example canopy module, with its own Makefile, used by its
# system file through the installed program (t_f = n D_o / V_s, n = 10).
cp -r "$root/sdk/examples/triconical" "$work/triconical"
make -s -C "$work/triconical" CFLAGS="-O2 -Werror"
test -f "$work/triconical/triconical.canopy.so"
out=$(CHUTEPERF_PLUGIN_PATH="$work/triconical" "$work/prefix/bin/chuteperf" run "$work/triconical/system.ini" --format csv)
echo "$out"
echo "$out" | grep -q '^28 ft triconical cargo canopy (example canopy module),1000,0,'
test "$(echo "$out" | wc -l)" -eq 2
CHUTEPERF_PLUGIN_PATH="$work/triconical" "$work/prefix/bin/chuteperf" list | grep -q '^triconical  *module '

# Out of tree through the CMake package: the mortar example, with
# find_package(chuteperf) and chute_add_plugin, from the installed examples.
mortar_src=$(find "$work/prefix" -type d -path '*examples/mortar' | head -n 1)
test -n "$mortar_src"
cp -r "$mortar_src" "$work/mortar"
cmake -S "$work/mortar" -B "$work/mortar/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_C_FLAGS="-Wall -Wextra -Werror" >/dev/null
cmake --build "$work/mortar/build" >/dev/null
test -f "$work/mortar/build/mortar.so"
out=$(CHUTEPERF_PLUGIN_PATH="$work/mortar/build" "$work/prefix/bin/chuteperf" run "$work/mortar/system.ini" --format csv)
echo "$out"
echo "$out" | grep -q '^"drone recovery, mortar-deployed 1.2 m canopy",656.167979,164.0419948,49.21259843,'
test "$(echo "$out" | wc -l)" -eq 3
# Its optional callbacks: the simulation's (begin, bodies, event) under
# simulate, the canopy open above the ground in both cases, and update
# between Monte Carlo samples of its own parameter and the load's.
out=$(CHUTEPERF_PLUGIN_PATH="$work/mortar/build" "$work/prefix/bin/chuteperf" simulate "$work/mortar/system.ini" --format csv 2>/dev/null)
echo "$out"
test "$(echo "$out" | grep -c '^"drone recovery, mortar-deployed 1.2 m canopy",.*,yes$')" -eq 2
{ cat "$work/mortar/system.ini"
  printf '[dispersion]\nmortar.ejection_speed = uniform(8 m/s, 14 m/s)\nload.weight = normal(4 kg, 0.2 kg)\n'
} >"$work/mortar/mc.ini"
CHUTEPERF_PLUGIN_PATH="$work/mortar/build" "$work/prefix/bin/chuteperf" montecarlo "$work/mortar/mc.ini" \
    --samples 500 --quiet --format csv >"$work/mc.csv"
grep -q '^"drone recovery, mortar-deployed 1.2 m canopy",1,.*,f_s,lbf,500,0,' "$work/mc.csv"
# The examples are installed where the README says.
test -f "$work/prefix/share/doc/chuteperf/examples/mortar/mortar.c"
test -f "$work/prefix/share/doc/chuteperf/examples/sail/sail.c"
test -f "$work/prefix/share/doc/chuteperf/examples/triconical/triconical.c"
# A find_package asking for another major finds none.
mkdir "$work/other"
printf 'cmake_minimum_required(VERSION 3.20)\nproject(x C)\nfind_package(chuteperf 2 REQUIRED)\n' >"$work/other/CMakeLists.txt"
if cmake -S "$work/other" -B "$work/other/build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null 2>&1; then
    echo "FAIL find_package(chuteperf 2) accepted a major-1 SDK"; exit 1
fi

# One version number: the program's, the .pc's and libchuteperf's.
version=$("$work/prefix/bin/chuteperf" --version | sed -n 's/^chuteperf \([0-9.]*\) (plugin ABI \([0-9.]*\))$/\1 \2/p')
test -n "$version"
test "$(pkg-config --modversion chuteperf-sdk)" = "${version% *}"
test "${version#* }" = "$(echo "${version% *}" | cut -d. -f1,2)"
test -n "$(find "$work/prefix" -name "libchuteperf.so.${version% *}")"

# The installed program finds the installed plugins with no environment.
"$work/prefix/bin/chuteperf" list | grep -q '^static_line  *plugin'
"$work/prefix/bin/chuteperf" run "$work/prefix/share/chuteperf/conf/systems/t10.ini" --format csv >/dev/null
CHUTEPERF_PLUGIN_PATH="$work/sail" "$work/prefix/bin/chuteperf" describe sail | grep -q '^duration = 0.2 s$'
echo "install: 1 passed, 0 failed"
