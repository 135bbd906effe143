#!/bin/sh
# libchuteperf's symbol versions (sdk/libchuteperf.map): every symbol the
# library exports is in the script, at the version of its node; each node
# holds the symbols its minor brought, as the releases' lists say
# (tests/abi/1.N/libchuteperf.symbols: a symbol first exported by 1.N is in
# CHUTEPERF_1.N, one no release exported in the node of plugin.h's minor);
# the library defines the nodes 1.0 to plugin.h's minor.  And the plugins
# built against the released headers reference libchuteperf without
# versions, as plugins built before the versions did (tests/e2e/abi_plugins.sh runs
# them in this host), while today's plugins record the versions they use.
#
# What the library means to export is what the same sources export without
# the script (UNVERSIONED_LIB, tests/CMakeLists.txt's chuteperf_unversioned:
# every function not hidden): a function the script leaves out would be
# local, and a plugin that calls it would not link.
#
# usage: symbols.sh LIBCHUTEPERF UNVERSIONED_LIB REPO_ROOT ABI_PLUGIN_DIR PLUGIN_DIR
set -u
lib=$1
unversioned=$2
root=$3
abi_plugins=$4
plugins=$5
map=$root/sdk/libchuteperf.map
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; sed 's/^/     /' "$work/err" | head -20; fail=$((fail + 1)); }
minor=$(sed -n 's/^#define CHUTE_ABI_MINOR \([0-9][0-9]*\)$/\1/p' \
    "$root/sdk/include/chuteperf/plugin.h")

# "symbol minor" for each symbol of the script, by its node.
sed 's,/\*.*\*/,,' "$map" | awk '
    /^CHUTEPERF_1\.[0-9]+ *\{/ { node = $1; sub(/^CHUTEPERF_1\./, "", node); next }
    /^\}/ { node = ""; next }
    node != "" && /^ +[a-z_0-9]+;$/ { gsub(/[ ;]/, ""); print $0, node }' |
    LC_ALL=C sort >"$work/script"
# "symbol minor" for each symbol the library exports, by its version.
readelf --dyn-syms -W "$lib" | awk '$7 != "UND" && $5 != "LOCAL" && $8 ~ /^chute_/ { print $8 }' |
    sed 's/@@*/ /' | LC_ALL=C sort >"$work/exported"
sed 's/ CHUTEPERF_1\./ /' "$work/exported" | LC_ALL=C sort >"$work/exported_minor"

: >"$work/err"
awk 'NF != 2 || $2 !~ /^CHUTEPERF_1\.[0-9]+$/ { print $1 ": exported without a version" }' \
    "$work/exported" >>"$work/err"
LC_ALL=C comm -23 "$work/exported_minor" "$work/script" |
    sed 's/ / at 1./; s/$/: exported, not so in the script/' >>"$work/err"
LC_ALL=C comm -13 "$work/exported_minor" "$work/script" |
    sed 's/ / (node 1./; s/$/): in the script, not exported/' >>"$work/err"
n=$(wc -l <"$work/exported" | tr -d ' ')
if [ ! -s "$work/err" ] && [ "$n" -ge 60 ]; then
    ok "the $n symbols libchuteperf exports are the script's, each at its node's version"
else
    echo "($n exported)" >>"$work/err"
    bad "libchuteperf's exports and sdk/libchuteperf.map differ"
fi

# What the sources export without the script, and every release exported,
# is in the script.
: >"$work/err"
readelf --dyn-syms -W "$unversioned" |
    awk '$7 != "UND" && $5 != "LOCAL" && $8 ~ /^chute_/ { print $8 }' | LC_ALL=C sort >"$work/meant"
cut -d' ' -f1 "$work/script" | LC_ALL=C sort >"$work/script_names"
LC_ALL=C comm -23 "$work/meant" "$work/script_names" |
    sed 's/$/: a function of the library not in sdk\/libchuteperf.map (it would be local)/' \
    >>"$work/err"
cat "$root"/tests/abi/1.*/libchuteperf.symbols | LC_ALL=C sort -u >"$work/released"
LC_ALL=C comm -23 "$work/released" "$work/script_names" |
    sed 's/$/: released, not in sdk\/libchuteperf.map/' >>"$work/err"
n=$(wc -l <"$work/meant" | tr -d ' ')
if [ ! -s "$work/err" ] && [ "$n" -ge 60 ]; then
    ok "the $n functions and data of the library's sources, and every released one, in the script"
else
    bad "symbols missing from sdk/libchuteperf.map"
fi

# Each symbol in the node of the minor that first exported it.
: >"$work/err"
released=-1
while [ -f "$root/tests/abi/1.$((released + 1))/libchuteperf.symbols" ]; do
    released=$((released + 1))
done
while read -r sym node; do
    first=
    m=0
    while [ "$m" -le "$released" ]; do
        if grep -qx "$sym" "$root/tests/abi/1.$m/libchuteperf.symbols"; then
            first=$m
            break
        fi
        m=$((m + 1))
    done
    if [ -n "$first" ] && [ "$first" != "$node" ]; then
        echo "$sym: in CHUTEPERF_1.$node, but 1.$first first exported it"
    elif [ -z "$first" ] && { [ "$node" != "$minor" ] || [ "$minor" -le "$released" ]; }; then
        echo "$sym: no release exported it: its node is the next minor's (1.$minor after" \
            "1.$released)"
    fi
done <"$work/script" >"$work/err"
if [ ! -s "$work/err" ]; then
    ok "each symbol in the node of the minor that brought it (releases 1.0 to 1.$released)"
else
    bad "a symbol in another node than its minor's"
fi

# The library defines every node to plugin.h's minor, and no other.
readelf -V -W "$lib" | sed -n '/Version definition/,/^$/p' |
    grep -o 'Name: CHUTEPERF_[0-9.]*' | sed 's/Name: //' | LC_ALL=C sort >"$work/defined"
m=0
: >"$work/want"
while [ "$m" -le "${minor:-0}" ]; do
    echo "CHUTEPERF_1.$m" >>"$work/want"
    m=$((m + 1))
done
LC_ALL=C sort -o "$work/want" "$work/want"
if cmp -s "$work/want" "$work/defined"; then
    ok "libchuteperf defines CHUTEPERF_1.0 to CHUTEPERF_1.$minor"
else
    diff "$work/want" "$work/defined" >"$work/err"
    bad "libchuteperf's version nodes are not 1.0 to 1.$minor"
fi

# Plugins of the released headers: no version needed of libchuteperf.
: >"$work/err"
count=0
for f in "$abi_plugins"/*.so; do
    count=$((count + 1))
    readelf -V -W "$f" | grep -q 'CHUTEPERF_' && echo "$f needs a CHUTEPERF_ version" >>"$work/err"
    readelf -d -W "$f" | grep -q 'NEEDED.*libchuteperf\.so' ||
        echo "$f does not link libchuteperf" >>"$work/err"
done
if [ ! -s "$work/err" ] && [ "$count" -ge 8 ]; then
    ok "the $count plugins of the released headers reference libchuteperf unversioned"
else
    echo "($count plugins in $abi_plugins, of 8 at least)" >>"$work/err"
    bad "the plugins of the released headers"
fi

# Today's plugins: the versions they use, the newest at most plugin.h's.
: >"$work/err"
for f in "$plugins"/*.so; do
    v=$(readelf -V -W "$f" | grep -o 'Name: CHUTEPERF_1\.[0-9]*' | sed 's/.*1\.//' | sort -n |
        tail -n 1)
    if [ -z "$v" ]; then
        echo "$f needs no CHUTEPERF_ version"
    elif [ "$v" -gt "$minor" ]; then
        echo "$f needs CHUTEPERF_1.$v, newer than 1.$minor"
    fi
done >>"$work/err"
readelf -V -W "$plugins/staged_reefing.so" | grep -o 'Name: CHUTEPERF_1\.[0-9]*' |
    grep -qx "Name: CHUTEPERF_1\.$minor" ||
    echo "staged_reefing.so needs no CHUTEPERF_1.$minor" >>"$work/err"
if [ ! -s "$work/err" ]; then
    ok "today's plugins record the versions they use (staged_reefing: 1.$minor's)"
else
    bad "today's plugins' versions"
fi

echo "abi_symbol_versions: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
