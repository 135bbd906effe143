#!/bin/sh
# One version number.  Its source is CHUTE_ABI_MAJOR and CHUTE_ABI_MINOR in
# sdk/include/chuteperf/plugin.h, from which CMakeLists.txt makes the
# project's version (major.minor.patch).  Every other place that names the
# version must name that one: the program's --version, plugin.h's first
# line, the CMake package as built (its usage line and its version file),
# the pkg-config file, the examples' find_package, the README, docs/plugins.md
# and docs/cli.md; and no find_package(chuteperf X.Y) anywhere in the sources
# asks for another.
#
# usage: versions.sh CHUTEPERF REPO_ROOT BUILD_DIR
set -u
exe=$1
root=$2
build=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
: >"$work/err"
header=$root/sdk/include/chuteperf/plugin.h

major=$(sed -n 's/^#define CHUTE_ABI_MAJOR \([0-9][0-9]*\)$/\1/p' "$header")
minor=$(sed -n 's/^#define CHUTE_ABI_MINOR \([0-9][0-9]*\)$/\1/p' "$header")
abi=$major.$minor
# the program's version, the project's: the ABI's and a patch number
full=$("$exe" --version | sed -n "s/^chuteperf \($major\.$minor\.[0-9][0-9]*\) (plugin ABI $major\.$minor)\$/\1/p")
if [ -n "$major" ] && [ -n "$minor" ] && [ -n "$full" ]; then
    ok "plugin.h's ABI $abi is the program's --version ($full)"
else
    bad "plugin.h's ABI '$abi' and --version '$("$exe" --version)' differ"
    echo "versions: $pass passed, $fail failed"
    exit 1
fi

# has_text FILE TEXT WHAT: FILE holds TEXT (fixed string)
has_text() {
    if grep -qF -- "$2" "$1"; then ok "$3 names $full / $abi"; else bad "$3: no '$2' in $1"; fi
}
[ "$(head -n 1 "$header")" = "/* chuteperf plugin ABI, version $abi." ] &&
    ok "plugin.h's first line names ABI $abi" ||
    bad "plugin.h's first line '$(head -n 1 "$header")' does not name ABI $abi"
config=$(find "$build" -name chuteperfConfig.cmake -path '*sdk*' | head -n 1)
version_file=$(dirname "$config")/chuteperfConfigVersion.cmake
if [ -f "$config" ] && [ -f "$version_file" ]; then
    has_text "$config" "find_package(chuteperf $abi REQUIRED)   # this SDK: $full" "chuteperfConfig.cmake"
    has_text "$version_file" "set(PACKAGE_VERSION \"$full\")" "chuteperfConfigVersion.cmake"
else
    bad "no chuteperfConfig.cmake and chuteperfConfigVersion.cmake in $build"
fi
pc=$(find "$build" -name chuteperf-sdk.pc | head -n 1)
[ -f "$pc" ] && has_text "$pc" "Version: $full" "chuteperf-sdk.pc" || bad "no chuteperf-sdk.pc in $build"
has_text "$root/sdk/examples/mortar/CMakeLists.txt" "find_package(chuteperf $abi REQUIRED)" "the mortar example"
has_text "$root/README.md" "one version, $full, plugin ABI $abi" "the README"
has_text "$root/docs/plugins.md" "$full is plugin ABI $abi" "docs/plugins.md"
has_text "$root/docs/plugins.md" "(plugin ABI $abi;" "docs/plugins.md's header line"
has_text "$root/docs/plugins.md" "find_package(chuteperf $abi)" "docs/plugins.md's build lines"
has_text "$root/docs/cli.md" "chuteperf $full (plugin ABI $abi)" "docs/cli.md's --version"
has_text "$root/docs/cli.md" "this host provides $abi" "docs/cli.md's message"

# No source asks find_package for another version (the released headers of
# tests/abi/ aside, which are never edited).
(cd "$root" && grep -rnoE 'find_package\(chuteperf [0-9]+(\.[0-9]+)*' \
    README.md docs sdk plugins host conf 2>/dev/null) >"$work/asks"
others=$(grep -vE "find_package\(chuteperf ($abi|$full)\$" "$work/asks")
[ -z "$others" ] && ok "every find_package(chuteperf X.Y) of the sources asks for $abi" ||
    bad "find_package asking for another version: $others"

echo "versions: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
